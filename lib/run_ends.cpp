// SPDX-License-Identifier: MIT
#include "run_ends.hpp"

#include <algorithm>

namespace rsr {

namespace {

// Whether the straight run from cell c, one cell per step s, stops at a
// jump point: the same rule as the bit scan of lib/jps_search.cpp. The next
// cell p is a wall (the run dies), or a side line (perp either side)
// changes from blocked at c to free at p (a forced neighbour: the run
// stops at p), or the run goes on from p and ends as p's does.
inline bool live_from(const uint8_t *blocked, uint32_t c, int32_t s, int32_t perp,
                      bool live_next) {
    const uint32_t p = c + uint32_t(s);
    if (blocked[p]) return false;
    const bool forced = (blocked[c + uint32_t(perp)] && !blocked[p + uint32_t(perp)]) ||
                        (blocked[c - uint32_t(perp)] && !blocked[p - uint32_t(perp)]);
    return forced || live_next;
}

// Recomputes the bit of direction s for the cells from, from - s, from - 2s,
// ... (against the run, so that each one's successor is already current):
// at most n cells, the first `forced` of them whatever they held, the rest
// until one comes out as it was (every cell behind it then would too).
void refresh(uint8_t *bits, const uint8_t *blocked, uint32_t from, int32_t s, int32_t perp,
             uint8_t bit, int64_t forced, int64_t n) {
    uint32_t c = from;
    for (int64_t k = 0; k < n; ++k, c -= uint32_t(s)) {
        const uint8_t now = live_from(blocked, c, s, perp, bits[c + uint32_t(s)] & bit) ? bit : 0;
        if (k >= forced && (bits[c] & bit) == now) return;
        bits[c] = uint8_t((bits[c] & ~bit) | now);
    }
}

// The diagonal bits of free cell c (blocked cells keep none).
inline uint8_t diagonal_bits(const uint8_t *blocked, uint32_t c, int32_t stride) {
    if (blocked[c]) return 0;
    uint8_t bits = 0;
    for (int32_t dy = -1; dy <= 1; dy += 2)
        for (int32_t dx = -1; dx <= 1; dx += 2) {
            const uint32_t v = uint32_t(dy * stride);
            if (!blocked[c + uint32_t(dx)] && !blocked[c + v] && !blocked[c + v + uint32_t(dx)])
                bits |= RunEnds::diagonal_bit(dx, dy);
        }
    return bits;
}

constexpr uint8_t kDiagonalBits = 0xf0;

} // namespace

void RunEnds::build(const Grid &grid) {
    const int32_t stride = grid.stride, rows = grid.height + 2;
    const uint8_t *blocked = grid.blocked.data();
    bits_.assign(size_t(stride) * size_t(rows), 0);
    uint8_t *bits = bits_.data();
    // Rows: east runs swept from the east, west runs from the west. The
    // border cells keep 0 (their runs leave the map) and no search reads them.
    for (int32_t y = 1; y <= grid.height; ++y) {
        const uint32_t row = uint32_t(y) * uint32_t(stride);
        for (int32_t x = stride - 2; x >= 0; --x) {
            const uint32_t c = row + uint32_t(x);
            if (live_from(blocked, c, 1, stride, bits[c + 1] & bit(1, 0))) bits[c] |= bit(1, 0);
        }
        for (int32_t x = 1; x < stride; ++x) {
            const uint32_t c = row + uint32_t(x);
            if (live_from(blocked, c, -1, stride, bits[c - 1] & bit(-1, 0))) bits[c] |= bit(-1, 0);
        }
    }
    // Columns, a row at a time so the sweeps read memory in order: south
    // runs from the south edge up, north runs from the north edge down.
    for (int32_t y = grid.height; y >= 0; --y)
        for (int32_t x = 1; x < stride - 1; ++x) {
            const uint32_t c = uint32_t(y) * uint32_t(stride) + uint32_t(x);
            if (live_from(blocked, c, stride, 1, bits[c + uint32_t(stride)] & bit(0, 1)))
                bits[c] |= bit(0, 1);
        }
    for (int32_t y = 1; y < rows; ++y)
        for (int32_t x = 1; x < stride - 1; ++x) {
            const uint32_t c = uint32_t(y) * uint32_t(stride) + uint32_t(x);
            if (live_from(blocked, c, -stride, 1, bits[c - uint32_t(stride)] & bit(0, -1)))
                bits[c] |= bit(0, -1);
        }
    for (int32_t y = 1; y <= grid.height; ++y)
        for (int32_t x = 1; x <= grid.width; ++x) {
            const uint32_t c = uint32_t(y) * uint32_t(stride) + uint32_t(x);
            bits[c] |= diagonal_bits(blocked, c, stride);
        }
}

void RunEnds::update(const Grid &grid, int32_t x0, int32_t y0, int32_t x1, int32_t y1) noexcept {
    const int32_t stride = grid.stride, rows = grid.height + 2;
    const uint8_t *blocked = grid.blocked.data();
    uint8_t *bits = bits_.data();
    auto at = [&](int32_t x, int32_t y) { return uint32_t(y) * uint32_t(stride) + uint32_t(x); };
    // A run from x' reads the cells at x' and x' + 1 of its line and of the
    // lines either side, so the changed cells alter the runs starting in the
    // box or one cell before it, on the box's lines and their neighbours;
    // further back a run changes only through the run after it.
    for (int32_t y = y0 - 1; y <= y1 + 1; ++y) {
        if (y < 1 || y > grid.height) continue;
        // East runs: from x1 westwards (x1 - x0 + 2 forced), down to x = 0.
        refresh(bits, blocked, at(x1, y), 1, stride, bit(1, 0), x1 - x0 + 2, x1 + 1);
        // West runs: from x0 eastwards, up to x = stride - 1.
        refresh(bits, blocked, at(x0, y), -1, stride, bit(-1, 0), x1 - x0 + 2, stride - x0);
    }
    for (int32_t x = x0 - 1; x <= x1 + 1; ++x) {
        if (x < 1 || x > stride - 2) continue;
        refresh(bits, blocked, at(x, y1), stride, 1, bit(0, 1), y1 - y0 + 2, y1 + 1);
        refresh(bits, blocked, at(x, y0), -stride, 1, bit(0, -1), y1 - y0 + 2, rows - y0);
    }
    // A diagonal step reads the cell and its eight neighbours.
    for (int32_t y = std::max(y0 - 1, 1); y <= std::min(y1 + 1, grid.height); ++y)
        for (int32_t x = std::max(x0 - 1, 1); x <= std::min(x1 + 1, grid.width); ++x) {
            const uint32_t c = at(x, y);
            bits[c] = uint8_t((bits[c] & ~kDiagonalBits) | diagonal_bits(blocked, c, stride));
        }
}

} // namespace rsr
