// SPDX-License-Identifier: MIT
// The grid's blocked cells as bits, row by row and (a transposed copy)
// column by column, each with where a straight jump in either direction
// along the line stops, so that a jump reads one word per 64 cells of its
// own line and nothing of the lines beside it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "base/grid.hpp"

namespace rsr {

// One family of lines (the rows, or the columns) of the padded grid: line
// `l`, position `p` is padded cell (p, l) for rows, (l, p) for columns.
// A line is a run of blocks of 64 positions, each block three words side by
// side (one cache line holds a scan's reads): the blocked bits, the stops
// ahead (towards higher positions) and the stops back. A position stops a
// straight run passing along the line when it is blocked (the run dies
// there) or when a line beside it is blocked just before it and free at it
// (a forced neighbour: the run's jump point). The grid's own blocked border
// (positions 0 and length - 1) stops every scan before the line ends, so a
// scan never tests bounds; the last block's positions past the end are
// blocked too. Nothing pads a line beyond its last block: on a small map
// padding was most of the map's memory (a line of 24 cells took three
// blocks, 72 bytes, for 6 bytes of bits).
struct JumpLines {
    static constexpr size_t kWall = 0, kAhead = 1, kBack = 2, kWords = 3;
    const uint64_t *words = nullptr;
    size_t per_line = 0; // blocks

    const uint64_t *line(int32_t l) const { return words + size_t(l) * per_line * kWords; }
};

class BitGrid {
public:
    // Sizes and fills both copies from the grid: 6 bits per cell.
    void build(const Grid &grid);
    // Cell c (a padded index of `grid`) became blocked or free, grid holds
    // its new state: O(1) (its bits, and the stops of the lines beside it).
    void set(const Grid &grid, uint32_t c, bool blocked);
    // The cells `changed` (padded indices) flipped, grid holds their new
    // state: as set() for each, the stops refreshed once over their
    // bounding box when that is fewer blocks than one cell at a time.
    void set_cells(const Grid &grid, const std::vector<uint32_t> &changed);
    // Asks for the words set(grid, c) reads and writes (see RunEnds::prefetch).
    void prefetch(const Grid &grid, uint32_t c) const noexcept {
        const size_t px = c % uint32_t(grid.stride), py = c / uint32_t(grid.stride);
        for (size_t k = 0; k < 3; ++k) {
            __builtin_prefetch(
                rows_.data() + ((py + k - 1) * row_blocks_ + px / 64) * JumpLines::kWords, 1);
            __builtin_prefetch(
                cols_.data() + ((px + k - 1) * col_blocks_ + py / 64) * JumpLines::kWords, 1);
        }
    }
    JumpLines rows() const { return {rows_.data(), row_blocks_}; }
    JumpLines cols() const { return {cols_.data(), col_blocks_}; }
    // Both copies equal (the churn test compares with a fresh build).
    bool same_as(const BitGrid &o) const { return rows_ == o.rows_ && cols_ == o.cols_; }
    size_t memory_bytes() const { return (rows_.capacity() + cols_.capacity()) * sizeof(uint64_t); }

private:
    std::vector<uint64_t> rows_, cols_;
    size_t row_blocks_ = 0, col_blocks_ = 0;
};

} // namespace rsr
