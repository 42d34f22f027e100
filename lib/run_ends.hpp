// SPDX-License-Identifier: MIT
// How every straight run of jump point search ends, precomputed: for each
// cell and each of the four straight directions, one bit saying whether the
// run from that cell stops at a jump point (a forced neighbour) rather than
// at a wall; and four bits for the diagonal steps it may take. The JPS+
// idea reduced to a byte a cell: a search that knows a run dies skips its
// scan, and most runs of a diagonal (8-connected) or horizontal
// (4-connected) sweep die. doc/design.md, "Jump point search
// with run ends", has the rule and why repairs stay local.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "bitgrid.hpp"
#include "grid.hpp"

namespace rsr {

class RunEnds {
public:
    // The bit of the run in direction (dx, dy), one of them 0.
    static constexpr uint8_t bit(int32_t dx, int32_t dy) {
        return dy == 0 ? (dx > 0 ? 1 : 2) : (dy > 0 ? 4 : 8);
    }
    // The bit saying that the diagonal step (dx, dy) from a free cell is
    // legal: the cell it reaches and both it passes beside are free (no
    // corner cutting). With the four above, a diagonal run of 8-connected
    // jump point search reads one byte a step.
    static constexpr uint8_t diagonal_bit(int32_t dx, int32_t dy) {
        return uint8_t(16u << ((dx > 0 ? 1 : 0) + (dy > 0 ? 2 : 0)));
    }

    // Every cell of the padded grid: four sweeps, O(cells). `lines` is the
    // grid's bit grid, current (the row sweeps read its stops).
    void build(const Grid &grid, const BitGrid &lines);
    // Cells of the box x0..x1, y0..y1 (padded coordinates) changed, and
    // grid and its bit grid `lines` already hold their new state:
    // recomputes the runs that can end differently, the lines through the
    // box and its two neighbour lines, outwards from the box until a bit
    // comes out as it was. Cannot fail (no allocation).
    void update(const Grid &grid, const BitGrid &lines, int32_t x0, int32_t y0, int32_t x1,
                int32_t y1) noexcept;

    // Bits of padded cell c, as bit() names them.
    const uint8_t *data() const { return bits_.data(); }
    bool built() const { return !bits_.empty(); }
    bool same_as(const RunEnds &o) const { return bits_ == o.bits_ && stops_ == o.stops_; }
    size_t memory_bytes() const { return bits_.capacity() + stops_.capacity() * sizeof(uint64_t); }

    // The diagonal steps from padded cell (x, y) in direction (dx, dy) to
    // the first cell of the run where anything happens: a straight scan
    // from it can find a jump point, or the run cannot step on from it.
    // Every cell before it is quiet, so a diagonal run hops there in one go,
    // 64 cells a word (the stop lines below, built on 8-connected maps
    // only). The blocked border is a stop, so there always is one.
    int32_t steps_to_stop(int32_t x, int32_t y, int32_t dx, int32_t dy) const {
        const size_t step = lines_; // from a word of a line to its next
        const int32_t p = by_y_ ? y : x, dp = by_y_ ? dy : dx;
        const uint32_t q = uint32_t(p + dp) + kLead;
        size_t j = q >> 6;
        const uint64_t *w = stops_.data() + word_index(x, y, dx, dy, j);
        if (dp > 0) {
            uint64_t bits = *w & (~uint64_t(0) << (q & 63));
            for (; !bits; bits = *w) w += step, ++j;
            return int32_t(j * 64 + size_t(__builtin_ctzll(bits))) - int32_t(kLead) - p;
        }
        uint64_t bits = *w & (~uint64_t(0) >> (63 - (q & 63)));
        for (; !bits; bits = *w) w -= step, --j;
        return p - (int32_t(j * 64 + 63 - size_t(__builtin_clzll(bits))) - int32_t(kLead));
    }

private:
    // Stop lines: per diagonal direction, one bit line per diagonal of the
    // padded grid (x + y constant for north-east and south-west runs,
    // x - y for the other two), a bit per cell set where a run in that
    // direction stops (positions off the grid too), positions numbered by
    // the grid's shorter side (x on a tall map, y on a wide one) so that
    // lines are no longer than needed: (width + height) x min(width,
    // height) bits a direction. A lead word and a slack word either side,
    // as in the bit grid, so hops never test bounds.
    //
    // Stored word-major: word j of every line of a direction, then word
    // j + 1. Cells of one row or one column lie on consecutive diagonals at
    // nearby positions, so the stop bits a straight run's repair rewrites
    // share cache lines, eight lines a cache line (line-major, each was a
    // cache line of its own: most of an update on a large open map). A hop
    // rarely leaves its first word, so it pays little for the stride.
    static constexpr uint32_t kLead = 64;
    static int family(int32_t dx, int32_t dy) { return (dx > 0 ? 1 : 0) + (dy > 0 ? 2 : 0); }
    static size_t diagonal_of(int32_t x, int32_t y, int32_t dx, int32_t dy, int32_t rows) {
        return size_t(dx == -dy ? x + y : x - y + rows - 1);
    }
    // Word j of the line through (x, y) in direction (dx, dy).
    size_t word_index(int32_t x, int32_t y, int32_t dx, int32_t dy, size_t j) const {
        return (size_t(family(dx, dy)) * per_line_ + j) * lines_ + diagonal_of(x, y, dx, dy, rows_);
    }
    void set_stop(int32_t x, int32_t y, int32_t dx, int32_t dy, bool stop) {
        const uint32_t p = uint32_t(by_y_ ? y : x) + kLead;
        uint64_t &w = stops_[word_index(x, y, dx, dy, p >> 6)];
        const uint64_t b = uint64_t(1) << (p & 63);
        w = stop ? (w | b) : (w & ~b);
    }
    // Writes the byte of cell c, at (x, y), and the stop bits of the
    // diagonal directions that read a bit of `changed` (the bits that may
    // differ from before).
    void put(uint32_t c, int32_t x, int32_t y, uint8_t byte, uint8_t changed);
    template <bool kColumn>
    void refresh_line(const JumpLines &lines, int32_t l, int32_t from, bool ahead,
                      int32_t forced) noexcept;

    std::vector<uint8_t> bits_;
    std::vector<uint64_t> stops_;
    int32_t stride_ = 0, rows_ = 0;
    bool by_y_ = false; // positions along a line are rows, not columns
    size_t lines_ = 0, per_line_ = 0;
};

} // namespace rsr
