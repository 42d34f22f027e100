// SPDX-License-Identifier: MIT
#include "base/bitgrid.hpp"

#include "base/huge_pages.hpp"

#include <algorithm>

namespace rsr {

namespace {

// Blocks per line of `length` positions.
size_t blocks_for(int32_t length) { return (size_t(length) + 63) / 64; }

uint64_t *block(std::vector<uint64_t> &w, size_t per_line, size_t line, size_t j) {
    return w.data() + (line * per_line + j) * JumpLines::kWords;
}

// The stop words of block j of line l from the blocked words of l and of
// the lines either side (l is neither the first nor the last line).
void refresh_stops(std::vector<uint64_t> &w, size_t per_line, size_t l, size_t j) {
    constexpr size_t kW = JumpLines::kWall;
    uint64_t *here = block(w, per_line, l, j);
    const uint64_t *a = block(w, per_line, l - 1, j), *b = block(w, per_line, l + 1, j);
    const uint64_t wall = here[kW], sa = a[kW], sb = b[kW];
    // Ahead, a side cell's predecessor is one bit lower; back, one higher.
    // The first and last blocks see blocked positions beyond them.
    constexpr size_t kStep = JumpLines::kWords; // to the next block
    const uint64_t a_lo = j ? (a - kStep)[kW] : ~uint64_t(0);
    const uint64_t b_lo = j ? (b - kStep)[kW] : ~uint64_t(0);
    const uint64_t a_hi = j + 1 < per_line ? (a + kStep)[kW] : ~uint64_t(0);
    const uint64_t b_hi = j + 1 < per_line ? (b + kStep)[kW] : ~uint64_t(0);
    const uint64_t pa = (sa << 1) | (a_lo >> 63), pb = (sb << 1) | (b_lo >> 63);
    here[JumpLines::kAhead] = wall | (pa & ~sa) | (pb & ~sb);
    const uint64_t qa = (sa >> 1) | (a_hi << 63), qb = (sb >> 1) | (b_hi << 63);
    here[JumpLines::kBack] = wall | (qa & ~sa) | (qb & ~sb);
}

void put_wall(std::vector<uint64_t> &w, size_t per_line, uint32_t line, uint32_t pos, bool on) {
    uint64_t &word = block(w, per_line, line, pos >> 6)[JumpLines::kWall];
    const uint64_t bit = uint64_t(1) << (pos & 63);
    word = on ? (word | bit) : (word & ~bit);
}

// Every stop of a family of `lines` lines; the first and last lines (the
// grid's blocked border) stop everywhere.
void build_stops(std::vector<uint64_t> &w, size_t per_line, size_t lines) {
    for (size_t l = 0; l < lines; ++l)
        for (size_t j = 0; j < per_line; ++j) {
            if (l == 0 || l + 1 == lines) {
                uint64_t *here = block(w, per_line, l, j);
                here[JumpLines::kAhead] = here[JumpLines::kBack] = ~uint64_t(0);
            } else {
                refresh_stops(w, per_line, l, j);
            }
        }
}

// Position pos of line `line` changed: the stops at pos - 1 .. pos + 1 of
// the lines beside it, and at pos of its own line.
void refresh_around(std::vector<uint64_t> &w, size_t per_line, size_t lines, uint32_t line,
                    uint32_t pos) {
    const size_t j_lo = (pos - 1) >> 6, j_hi = (pos + 1) >> 6;
    for (size_t l = line - 1; l <= size_t(line) + 1; ++l) {
        if (l == 0 || l + 1 >= lines) continue;
        for (size_t j = j_lo; j <= j_hi; ++j) refresh_stops(w, per_line, l, j);
    }
}

} // namespace

void BitGrid::build(const Grid &grid) {
    const uint32_t w = uint32_t(grid.stride), h = uint32_t(grid.height + 2);
    row_blocks_ = blocks_for(int32_t(w));
    col_blocks_ = blocks_for(int32_t(h));
    // Everything starts blocked (the last block's tail too); free cells are
    // cleared.
    assign_cells(rows_, size_t(h) * row_blocks_ * JumpLines::kWords, ~uint64_t(0));
    assign_cells(cols_, size_t(w) * col_blocks_ * JumpLines::kWords, ~uint64_t(0));
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x)
            if (!grid.blocked[size_t(y) * w + x]) {
                put_wall(rows_, row_blocks_, y, x, false);
                put_wall(cols_, col_blocks_, x, y, false);
            }
    build_stops(rows_, row_blocks_, h);
    build_stops(cols_, col_blocks_, w);
}

void BitGrid::set(const Grid &grid, uint32_t c, bool blocked) {
    const uint32_t px = c % uint32_t(grid.stride), py = c / uint32_t(grid.stride);
    const size_t w = size_t(grid.stride), h = size_t(grid.height) + 2;
    put_wall(rows_, row_blocks_, py, px, blocked);
    put_wall(cols_, col_blocks_, px, py, blocked);
    refresh_around(rows_, row_blocks_, h, py, px);
    refresh_around(cols_, col_blocks_, w, px, py);
}

void BitGrid::set_cells(const Grid &grid, const std::vector<uint32_t> &changed) {
    const uint32_t stride = uint32_t(grid.stride);
    const size_t w = size_t(grid.stride), h = size_t(grid.height) + 2;
    uint32_t x0 = UINT32_MAX, y0 = UINT32_MAX, x1 = 0, y1 = 0;
    for (uint32_t c : changed) {
        const uint32_t px = c % stride, py = c / stride;
        x0 = std::min(x0, px), x1 = std::max(x1, px);
        y0 = std::min(y0, py), y1 = std::max(y1, py);
    }
    // Blocks to refresh: by the box, or 2 x 3 x (1 or 2) a cell.
    const size_t row_blocks = size_t(y1 - y0 + 3) * (((x1 + 1) >> 6) - ((x0 - 1) >> 6) + 1);
    const size_t col_blocks = size_t(x1 - x0 + 3) * (((y1 + 1) >> 6) - ((y0 - 1) >> 6) + 1);
    if (row_blocks + col_blocks > 8 * changed.size()) {
        for (uint32_t c : changed) set(grid, c, grid.blocked[c] != 0);
        return;
    }
    for (uint32_t c : changed) {
        const uint32_t px = c % stride, py = c / stride;
        const bool on = grid.blocked[c] != 0;
        put_wall(rows_, row_blocks_, py, px, on);
        put_wall(cols_, col_blocks_, px, py, on);
    }
    for (size_t l = y0 - 1; l <= size_t(y1) + 1; ++l) {
        if (l == 0 || l + 1 >= h) continue;
        for (size_t j = (x0 - 1) >> 6; j <= size_t(x1 + 1) >> 6; ++j)
            refresh_stops(rows_, row_blocks_, l, j);
    }
    for (size_t l = x0 - 1; l <= size_t(x1) + 1; ++l) {
        if (l == 0 || l + 1 >= w) continue;
        for (size_t j = (y0 - 1) >> 6; j <= size_t(y1 + 1) >> 6; ++j)
            refresh_stops(cols_, col_blocks_, l, j);
    }
}

} // namespace rsr
