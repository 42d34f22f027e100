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
inline uint8_t live_from(const uint8_t *blocked, uint32_t c, int32_t s, int32_t perp,
                         uint8_t live_next) {
    // Branch-free on 0/1 bytes: the build sweeps every cell of the map.
    const uint32_t p = c + uint32_t(s), up = uint32_t(perp);
    const uint8_t forced = uint8_t((blocked[c + up] & ~blocked[p + up]) |
                                   (blocked[c - up] & ~blocked[p - up]));
    return uint8_t((blocked[p] ^ 1) & (forced | live_next) & 1);
}

// The diagonal bits of cell c: none when it is blocked.
inline uint8_t diagonal_bits(const uint8_t *blocked, uint32_t c, int32_t stride) {
    const uint32_t n = c - uint32_t(stride), s = c + uint32_t(stride);
    const uint8_t here = blocked[c];
    const uint8_t west = here | blocked[c - 1], east = here | blocked[c + 1];
    auto legal = [](uint32_t any_blocked) { return (any_blocked ^ 1) & 1; };
    return uint8_t(legal(west | blocked[n] | blocked[n - 1]) * RunEnds::diagonal_bit(-1, -1) |
                   legal(east | blocked[n] | blocked[n + 1]) * RunEnds::diagonal_bit(1, -1) |
                   legal(west | blocked[s] | blocked[s - 1]) * RunEnds::diagonal_bit(-1, 1) |
                   legal(east | blocked[s] | blocked[s + 1]) * RunEnds::diagonal_bit(1, 1));
}

constexpr uint8_t kDiagonalBits = 0xf0;

// Whether a diagonal run in direction (dx, dy) stops at a cell with this
// byte: it cannot step on, or a straight scan from it can find something.
inline bool stops_at(uint8_t byte, int32_t dx, int32_t dy) {
    return !(byte & RunEnds::diagonal_bit(dx, dy)) ||
           (byte & (RunEnds::bit(dx, 0) | RunEnds::bit(0, dy)));
}

} // namespace

void RunEnds::put(uint32_t c, uint8_t byte) {
    bits_[c] = byte;
    if (stops_.empty()) return; // a 4-connected map
    const int32_t x = int32_t(c % uint32_t(stride_)), y = int32_t(c / uint32_t(stride_));
    for (int32_t dy = -1; dy <= 1; dy += 2)
        for (int32_t dx = -1; dx <= 1; dx += 2) set_stop(x, y, dx, dy, stops_at(byte, dx, dy));
}

// Recomputes the bit of direction s for the cells from, from - s, from - 2s,
// ... (against the run, so that each one's successor is already current):
// at most n cells, the first `forced` of them whatever they held, the rest
// until one comes out as it was (every cell behind it then would too).
void RunEnds::refresh(const uint8_t *blocked, uint32_t from, int32_t s, int32_t perp, uint8_t bit,
                      int64_t forced, int64_t n) {
    uint32_t c = from;
    for (int64_t k = 0; k < n; ++k, c -= uint32_t(s)) {
        const uint8_t now =
            uint8_t(live_from(blocked, c, s, perp, (bits_[c + uint32_t(s)] & bit) != 0) * bit);
        if (k >= forced && (bits_[c] & bit) == now) return;
        put(c, uint8_t((bits_[c] & ~bit) | now));
    }
}

void RunEnds::build(const Grid &grid) {
    const int32_t stride = grid.stride, rows = grid.height + 2;
    const uint8_t *blocked = grid.blocked.data();
    assign_cells(bits_, size_t(stride) * size_t(rows), uint8_t(0));
    uint8_t *bits = bits_.data();
    // Rows: east runs swept from the east, west runs from the west. The
    // border cells keep 0 (their runs leave the map) and no search reads them.
    const uint8_t east = bit(1, 0), west = bit(-1, 0), south = bit(0, 1), north = bit(0, -1);
    for (int32_t y = 1; y <= grid.height; ++y) {
        const uint32_t row = uint32_t(y) * uint32_t(stride);
        uint8_t live = 0;
        for (int32_t x = stride - 2; x >= 0; --x) {
            live = live_from(blocked, row + uint32_t(x), 1, stride, live);
            bits[row + uint32_t(x)] = uint8_t(live * east);
        }
        live = 0;
        for (int32_t x = 1; x < stride; ++x) {
            live = live_from(blocked, row + uint32_t(x), -1, stride, live);
            bits[row + uint32_t(x)] |= uint8_t(live * west);
        }
    }
    // Columns, a row at a time so the sweeps read memory in order (and
    // vectorise: a cell's bit depends on the row before, not the cell
    // before): south runs from the south edge up, north runs from the north
    // edge down, with the diagonal bits on the way.
    for (int32_t y = grid.height; y >= 0; --y) {
        uint8_t *cell = bits + uint32_t(y) * uint32_t(stride);
        const uint8_t *below = cell + stride;
        for (int32_t x = 1; x < stride - 1; ++x) {
            const uint32_t c = uint32_t(y) * uint32_t(stride) + uint32_t(x);
            cell[x] |= uint8_t(live_from(blocked, c, stride, 1, (below[x] & south) != 0) * south);
        }
    }
    for (int32_t y = 1; y < rows; ++y) {
        uint8_t *cell = bits + uint32_t(y) * uint32_t(stride);
        const uint8_t *above = cell - stride;
        const bool interior = y <= grid.height;
        for (int32_t x = 1; x < stride - 1; ++x) {
            const uint32_t c = uint32_t(y) * uint32_t(stride) + uint32_t(x);
            cell[x] |= uint8_t(live_from(blocked, c, -stride, 1, (above[x] & north) != 0) * north);
            if (interior) cell[x] |= diagonal_bits(blocked, c, stride);
        }
    }
    // The stop lines, for the diagonal runs of 8-connected maps only: every
    // position a stop, then the quiet free cells cleared.
    stops_.clear();
    if (!grid.eight) return;
    stride_ = stride;
    rows_ = rows;
    by_y_ = rows < stride;
    lines_ = size_t(stride) + size_t(rows) - 1;
    per_line_ = (size_t(by_y_ ? rows : stride) + 63) / 64 + 2;
    assign_cells(stops_, 4 * lines_ * per_line_, ~uint64_t(0));
    // In bands of 64 rows, line by line within a band: a line's piece of
    // the band is read down its diagonal and written into one or two words,
    // and the band's rows stay in the caches and the TLB (cell by cell
    // across rows, the writes were a miss each; line by line across the
    // whole map, the reads were).
    constexpr int32_t kBand = 64;
    const int32_t width = grid.width;
    for (int32_t top = 1; top <= grid.height; top += kBand) {
        const int32_t bottom = std::min(grid.height, top + kBand - 1);
        // The two directions along a line share its cells: NE and SW the
        // anti-diagonals (x + y constant), SE and NW the diagonals.
        for (int anti = 0; anti < 2; ++anti) {
            const int32_t dx = 1, dy = anti ? -1 : 1; // and (-dx, -dy)
            // One position further along the line: x + 1 (y - 1 or y + 1),
            // or y + 1 (x - 1 or x + 1).
            const int32_t step = by_y_ ? (anti ? stride - 1 : stride + 1) : dx + dy * stride;
            for (size_t l = 0; l < lines_; ++l) {
                const int32_t line = int32_t(l);
                // The band's interior cells of the line (top..bottom,
                // x within 1..width), as a range of positions; y = line - x
                // or y = x - line + rows - 1.
                const int32_t shift = line - rows + 1; // x - y on a diagonal
                int32_t p0, p1;
                if (!by_y_) {
                    p0 = std::max(1, anti ? line - bottom : shift + top);
                    p1 = std::min(width, anti ? line - top : shift + bottom);
                } else {
                    p0 = std::max(top, anti ? line - width : 1 - shift);
                    p1 = std::min(bottom, anti ? line - 1 : width - shift);
                }
                if (p0 > p1) continue;
                const int32_t x0 = by_y_ ? (anti ? line - p0 : p0 + shift) : p0;
                const int32_t y0 = by_y_ ? p0 : (anti ? line - p0 : p0 - shift);
                uint64_t *ahead = stops_.data() + line_offset(x0, y0, dx, dy);
                uint64_t *back = stops_.data() + line_offset(x0, y0, -dx, -dy);
                const uint8_t *cell = bits + uint32_t(y0) * uint32_t(stride) + uint32_t(x0);
                // Quiet bits gathered in registers a word at a time (a
                // read-modify-write per cell would chain every cell of a
                // word through the store buffer).
                for (int32_t p = p0; p <= p1;) {
                    const uint32_t word = (uint32_t(p) + kLead) >> 6;
                    const int32_t last = std::min(p1, int32_t(word * 64 + 63 - kLead));
                    uint64_t quiet_ahead = 0, quiet_back = 0;
                    for (; p <= last; ++p, cell += step) {
                        const uint64_t b = uint64_t(1) << ((uint32_t(p) + kLead) & 63);
                        quiet_ahead |= stops_at(*cell, dx, dy) ? 0 : b;
                        quiet_back |= stops_at(*cell, -dx, -dy) ? 0 : b;
                    }
                    ahead[word] &= ~quiet_ahead;
                    back[word] &= ~quiet_back;
                }
            }
        }
    }
}

void RunEnds::update(const Grid &grid, int32_t x0, int32_t y0, int32_t x1, int32_t y1) noexcept {
    const int32_t stride = grid.stride, rows = grid.height + 2;
    const uint8_t *blocked = grid.blocked.data();
    auto at = [&](int32_t x, int32_t y) { return uint32_t(y) * uint32_t(stride) + uint32_t(x); };
    // A run from x' reads the cells at x' and x' + 1 of its line and of the
    // lines either side, so the changed cells alter the runs starting in the
    // box or one cell before it, on the box's lines and their neighbours;
    // further back a run changes only through the run after it.
    for (int32_t y = y0 - 1; y <= y1 + 1; ++y) {
        if (y < 1 || y > grid.height) continue;
        // East runs: from x1 westwards (x1 - x0 + 2 forced), down to x = 0.
        refresh(blocked, at(x1, y), 1, stride, bit(1, 0), x1 - x0 + 2, x1 + 1);
        // West runs: from x0 eastwards, up to x = stride - 1.
        refresh(blocked, at(x0, y), -1, stride, bit(-1, 0), x1 - x0 + 2, stride - x0);
    }
    for (int32_t x = x0 - 1; x <= x1 + 1; ++x) {
        if (x < 1 || x > stride - 2) continue;
        refresh(blocked, at(x, y1), stride, 1, bit(0, 1), y1 - y0 + 2, y1 + 1);
        refresh(blocked, at(x, y0), -stride, 1, bit(0, -1), y1 - y0 + 2, rows - y0);
    }
    // A diagonal step reads the cell and its eight neighbours.
    for (int32_t y = std::max(y0 - 1, 1); y <= std::min(y1 + 1, grid.height); ++y)
        for (int32_t x = std::max(x0 - 1, 1); x <= std::min(x1 + 1, grid.width); ++x) {
            const uint32_t c = at(x, y);
            put(c, uint8_t((bits_[c] & ~kDiagonalBits) | diagonal_bits(blocked, c, stride)));
        }
}

} // namespace rsr
