// SPDX-License-Identifier: MIT
// The grid's blocked cells as bits, row by row and (a transposed copy)
// column by column, so that a straight jump in any of the four directions
// reads 64 cells of a line and its two neighbour lines per step.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "grid.hpp"

namespace rsr {

// One family of lines (the rows, or the columns) of the padded grid: line
// `l`, position `p` is padded cell (p, l) for rows, (l, p) for columns.
// Every line carries a word of blocked bits before position 0 and slack
// after its end, so a scan may read the words either side of the one it is
// in without a bounds test; the grid's own blocked border stops every scan
// before the line ends.
struct JumpLines {
    static constexpr uint32_t kLead = 64; // position p is stored bit p + kLead
    const uint64_t *words = nullptr;
    size_t per_line = 0;

    const uint64_t *line(int32_t l) const { return words + size_t(l) * per_line; }
};

class BitGrid {
public:
    // Sizes and fills both copies from the grid: 2 bits per cell.
    void build(const Grid &grid);
    // Cell c (a padded index of `grid`) became blocked or free: O(1).
    void set(const Grid &grid, uint32_t c, bool blocked) {
        const uint32_t px = c % uint32_t(grid.stride), py = c / uint32_t(grid.stride);
        put(rows_, row_words_, py, px, blocked);
        put(cols_, col_words_, px, py, blocked);
    }
    JumpLines rows() const { return {rows_.data(), row_words_}; }
    JumpLines cols() const { return {cols_.data(), col_words_}; }
    // Both copies equal (the churn test compares with a fresh build).
    bool same_as(const BitGrid &o) const { return rows_ == o.rows_ && cols_ == o.cols_; }
    size_t memory_bytes() const {
        return (rows_.capacity() + cols_.capacity()) * sizeof(uint64_t);
    }

private:
    static void put(std::vector<uint64_t> &w, size_t per_line, uint32_t line, uint32_t pos,
                    bool on) {
        uint64_t &word = w[size_t(line) * per_line + ((pos + 64) >> 6)];
        const uint64_t bit = uint64_t(1) << ((pos + 64) & 63);
        word = on ? (word | bit) : (word & ~bit);
    }
    std::vector<uint64_t> rows_, cols_;
    size_t row_words_ = 0, col_words_ = 0;
};

} // namespace rsr
