// SPDX-License-Identifier: MIT
#include "run_ends.hpp"

#include <algorithm>
#include <array>

namespace rsr {

namespace {

// Whether the straight run from the cell at `c` (its blocked byte), one
// cell per step s, stops at a jump point: the same rule as the bit scan of
// lib/jps_search.cpp. The next cell p is a wall (the run dies), or a side
// line (perp either side) changes from blocked at c to free at p (a forced
// neighbour: the run stops at p), or the run goes on from p and ends as
// p's does (live_next). Branch-free on 0/1 bytes, and on a pointer with
// signed offsets, so that the build's sweeps across rows vectorise (with
// unsigned cell indices, which may wrap, the compiler could not).
inline uint8_t live_from(const uint8_t *c, ptrdiff_t s, ptrdiff_t perp, bool live_next) {
    const uint8_t *p = c + s;
    const uint8_t forced = uint8_t((c[perp] & ~p[perp]) | (c[-perp] & ~p[-perp]));
    return uint8_t((*p ^ 1) & (forced | uint8_t(live_next)) & 1);
}

// The diagonal bits of cell x of row `here` (rows north and south of it
// beside): none when it is blocked.
inline uint8_t diagonal_bits_at(const uint8_t *north, const uint8_t *here, const uint8_t *south,
                                int32_t x) {
    const uint8_t west = here[x] | here[x - 1], east = here[x] | here[x + 1];
    auto legal = [](uint32_t any_blocked) { return (any_blocked ^ 1) & 1; };
    return uint8_t(legal(west | north[x] | north[x - 1]) * RunEnds::diagonal_bit(-1, -1) |
                   legal(east | north[x] | north[x + 1]) * RunEnds::diagonal_bit(1, -1) |
                   legal(west | south[x] | south[x - 1]) * RunEnds::diagonal_bit(-1, 1) |
                   legal(east | south[x] | south[x + 1]) * RunEnds::diagonal_bit(1, 1));
}

// The diagonal bits of padded cell c.
inline uint8_t diagonal_bits(const uint8_t *blocked, uint32_t c, int32_t stride) {
    const uint8_t *here = blocked + (c - c % uint32_t(stride));
    const int32_t x = int32_t(c % uint32_t(stride));
    return diagonal_bits_at(here - stride, here, here + stride, x);
}

constexpr uint8_t kDiagonalBits = 0xf0;

inline uint64_t reverse_bits(uint64_t v) {
    v = ((v >> 1) & 0x5555555555555555u) | ((v & 0x5555555555555555u) << 1);
    v = ((v >> 2) & 0x3333333333333333u) | ((v & 0x3333333333333333u) << 2);
    v = ((v >> 4) & 0x0f0f0f0f0f0f0f0fu) | ((v & 0x0f0f0f0f0f0f0f0fu) << 4);
    return __builtin_bswap64(v);
}

// The runs of 64 positions of a line (bit i position i), towards lower
// positions, as the carry of a binary addition: a run from position p
// lives exactly when the first stop before p is free, live(p) = G(p - 1) |
// P(p - 1) & live(p - 1), with G the free stops and P the positions that
// are no stop: the carry into bit p of a + g, with a = G | P and g = G.
// `carry` is the carry into bit 0 and comes out as the carry out of bit 63.
inline uint64_t carry_into(uint64_t a, uint64_t g, uint64_t &carry) {
    uint64_t partial, sum;
    const bool out = __builtin_add_overflow(a, g, &partial);
    carry = uint64_t(out | __builtin_add_overflow(partial, carry, &sum));
    return sum ^ a ^ g;
}

// The same from a block of the bit grid's stop (ahead or back) and wall
// words, walls and stops whose runs die.
inline uint64_t live_words(uint64_t stops, uint64_t walls, uint64_t &carry) {
    return carry_into(~(stops & walls), stops & ~walls, carry);
}

// Whether a diagonal run in direction (dx, dy) stops at a cell with this
// byte: it cannot step on, or a straight scan from it can find something.
inline bool stops_at(uint8_t byte, int32_t dx, int32_t dy) {
    return !(byte & RunEnds::diagonal_bit(dx, dy)) ||
           (byte & (RunEnds::bit(dx, 0) | RunEnds::bit(0, dy)));
}

// Per byte of a cell, the diagonal directions whose runs do not stop
// there (bit 0 north-east, 1 south-west, 2 south-east, 3 north-west).
const std::array<uint8_t, 256> kQuiet = [] {
    constexpr int32_t kDirections[4][2] = {{1, -1}, {-1, 1}, {1, 1}, {-1, -1}};
    std::array<uint8_t, 256> t{};
    for (int b = 0; b < 256; ++b)
        for (int k = 0; k < 4; ++k)
            if (!stops_at(uint8_t(b), kDirections[k][0], kDirections[k][1]))
                t[size_t(b)] |= uint8_t(1u << k);
    return t;
}();

} // namespace

void RunEnds::put(uint32_t c, int32_t x, int32_t y, uint8_t byte, uint8_t changed) {
    bits_[c] = byte;
    if (stops_.empty()) return; // a 4-connected map
    // A diagonal family reads its own diagonal bit and the straight bits of
    // its two components: the others' stop lines cannot change.
    for (int32_t dy = -1; dy <= 1; dy += 2)
        for (int32_t dx = -1; dx <= 1; dx += 2)
            if (changed & (diagonal_bit(dx, dy) | bit(dx, 0) | bit(0, dy)))
                set_stop(x, y, dx, dy, stops_at(byte, dx, dy));
}

// Recomputes the bit of the straight runs along line l (row l, or column l
// when kColumn) towards higher positions (`ahead`) or lower ones, for the
// positions from `from` against the run (each one's successor is current
// before it): the first `forced` of them whatever they held, then up to the
// first one whose inputs are unchanged and whose run's next cell is a stop,
// which comes out as it was (and every one behind it too). 64 positions at
// a time, as the build does (the carry chain over the bit grid's stop
// words); only the cells whose bit flips are written. Cell by cell down a
// column each step was a row of its own, a cache miss on the grid and on
// the bytes in a chain of dependent steps: most of an update on a large
// open map.
template <bool kColumn>
void RunEnds::refresh_line(const JumpLines &lines, int32_t l, int32_t from, bool ahead,
                           int32_t forced) noexcept {
    const uint8_t b = kColumn ? bit(0, ahead ? 1 : -1) : bit(ahead ? 1 : -1, 0);
    const size_t stop_word = ahead ? JumpLines::kAhead : JumpLines::kBack;
    const uint64_t *line = lines.line(l);
    const int32_t last = ahead ? 0 : (kColumn ? rows_ : stride_) - 1; // the line's end cell
    auto cell = [&](int32_t p) {
        return kColumn ? uint32_t(p) * uint32_t(stride_) + uint32_t(l)
                       : uint32_t(l) * uint32_t(stride_) + uint32_t(p);
    };
    // Positions in visiting order: visit v is bit v % 64 of oriented word
    // v / 64, words and bits reversed for runs ahead (visited downwards).
    const size_t blocks = lines.per_line;
    auto word = [&](size_t k, size_t which) {
        const uint64_t w = line[(ahead ? blocks - 1 - k : k) * JumpLines::kWords + which];
        return ahead ? reverse_bits(w) : w;
    };
    auto visit_of = [&](int32_t p) {
        const size_t q = size_t(p + int32_t(JumpLines::kLead));
        return ahead ? (blocks - 1 - q / 64) * 64 + (63 - q % 64) : q;
    };
    auto position = [&](size_t v) {
        const size_t k = v / 64, i = v % 64;
        return ahead ? int32_t((blocks - 1 - k) * 64 + 63 - i) - int32_t(JumpLines::kLead)
                     : int32_t(v) - int32_t(JumpLines::kLead);
    };
    const size_t v0 = visit_of(from);
    // The end: one past the first stop at or after the last forced visit
    // (the border is a stop, so there is one on the line).
    size_t end;
    {
        const size_t s0 = v0 + size_t(forced) - 1;
        size_t k = s0 / 64;
        uint64_t w = word(k, stop_word) & (~uint64_t(0) << (s0 % 64));
        while (!w) w = word(++k, stop_word);
        end = std::min(k * 64 + size_t(__builtin_ctzll(w)), visit_of(last)) + 1;
    }
    // The chain starts at the visit before v0, the cell before it, whose
    // bit stays: it is the carry into that visit's bit.
    const size_t m = v0 - 1;
    uint64_t carry = (bits_[cell(position(m))] & b) != 0;
    for (size_t k = m / 64; k * 64 < end; ++k) {
        const size_t lo = k * 64 < v0 ? v0 - k * 64 : 0, hi = std::min<size_t>(64, end - k * 64);
        const uint64_t stops = word(k, stop_word), walls = word(k, JumpLines::kWall);
        uint64_t a = ~(stops & walls), g = stops & ~walls;
        if (k == m / 64 && m % 64 > 0) { // bit m - 1 generates the carry into m
            const uint64_t keep = ~uint64_t(0) << (m % 64), at = carry << (m % 64 - 1);
            a = (a & keep) | at;
            g = (g & keep) | at;
            carry = 0;
        }
        const uint64_t live = carry_into(a, g, carry);
        // Down a column each cell is a row of its own, a cache miss the
        // hardware does not see coming: all asked for at once, they overlap.
        if (kColumn)
            for (size_t i = lo; i < hi; ++i)
                __builtin_prefetch(bits_.data() + cell(position(k * 64 + i)), 1);
        for (size_t i = lo; i < hi; ++i) {
            const int32_t p = position(k * 64 + i);
            const uint32_t c = cell(p);
            const uint8_t now = uint8_t(((live >> i) & 1) * b);
            if ((bits_[c] & b) == now) continue;
            put(c, kColumn ? l : p, kColumn ? p : l, uint8_t(bits_[c] ^ b), b);
        }
    }
}

void RunEnds::build(const Grid &grid, const BitGrid &lines) {
    const int32_t stride = grid.stride, rows = grid.height + 2;
    const uint8_t *blocked = grid.blocked.data();
    assign_cells(bits_, size_t(stride) * size_t(rows), uint8_t(0));
    uint8_t *bits = bits_.data();
    // Rows, 64 cells a step from the bit grid's row lines. A run west from
    // x lives exactly when the first stop back of x (a wall, or a free
    // cell with a forced neighbour: the same rule as live_from) is free:
    // live(x) = G(x - 1) | P(x - 1) & live(x - 1), with G the free stops and
    // P the cells that are no stop. That is the carry of a binary addition
    // whose generate bits are G and propagate bits P, so one add gives 64
    // cells, the carry going on into the next block. East runs the same
    // towards lower positions: on bit-reversed words. Positions outside
    // 0..stride - 1 (the lead block and the slack) are walls and come out 0.
    const uint8_t east = bit(1, 0), west = bit(-1, 0), south = bit(0, 1), north = bit(0, -1);
    const JumpLines row_lines = lines.rows();
    // Bit i of `live` into cells 64 (j - 1) + i of the row (only those on
    // it: the block's first cell may be before the row, its last after).
    auto spread = [&](uint8_t *row, size_t j, uint64_t live, uint8_t bit) {
        if (!live) return;
        for (int32_t i = 0; i < 64; ++i) {
            const int32_t x = int32_t(j) * 64 - int32_t(JumpLines::kLead) + i;
            if ((live >> i) & 1 && x >= 0 && x < stride) row[x] |= bit;
        }
    };
    for (int32_t y = 1; y <= grid.height; ++y) {
        const uint64_t *line = row_lines.line(y);
        uint8_t *row = bits + size_t(y) * size_t(stride);
        uint64_t carry = 0;
        for (size_t j = 0; j < row_lines.per_line; ++j) {
            const uint64_t *b = line + j * JumpLines::kWords;
            spread(row, j, live_words(b[JumpLines::kBack], b[JumpLines::kWall], carry), west);
        }
        carry = 0;
        for (size_t j = row_lines.per_line; j-- > 0;) {
            const uint64_t *b = line + j * JumpLines::kWords;
            const uint64_t live = live_words(reverse_bits(b[JumpLines::kAhead]),
                                             reverse_bits(b[JumpLines::kWall]), carry);
            spread(row, j, reverse_bits(live), east);
        }
    }
    // Columns, a row at a time so the sweeps read memory in order (and
    // vectorise: a cell's bit depends on the row before, not the cell
    // before): south runs from the south edge up, north runs from the north
    // edge down, with the diagonal bits on the way. (Cell by cell through
    // unsigned indices these two sweeps were half of a large map's build.)
    for (int32_t y = grid.height; y >= 0; --y) {
        uint8_t *cell = bits + size_t(y) * size_t(stride);
        const uint8_t *below = cell + stride;
        const uint8_t *here = blocked + size_t(y) * size_t(stride);
        for (int32_t x = 1; x < stride - 1; ++x)
            cell[x] |= uint8_t(live_from(here + x, stride, 1, below[x] & south) * south);
    }
    for (int32_t y = 1; y < rows; ++y) {
        uint8_t *cell = bits + size_t(y) * size_t(stride);
        const uint8_t *above = cell - stride;
        const uint8_t *here = blocked + size_t(y) * size_t(stride);
        for (int32_t x = 1; x < stride - 1; ++x)
            cell[x] |= uint8_t(live_from(here + x, -stride, 1, above[x] & north) * north);
        if (y > grid.height) continue;
        const uint8_t *north_row = here - stride, *south_row = here + stride;
        for (int32_t x = 1; x < stride - 1; ++x)
            cell[x] |= diagonal_bits_at(north_row, here, south_row, x);
    }
    // The stop lines, for the diagonal runs of 8-connected maps only: every
    // position a stop, then the quiet free cells cleared.
    stride_ = stride;
    rows_ = rows;
    stops_.clear();
    if (!grid.eight) return;
    by_y_ = rows < stride;
    lines_ = size_t(stride) + size_t(rows) - 1;
    per_line_ = (size_t(by_y_ ? rows : stride) + 63) / 64 + 2;
    assign_cells(stops_, 4 * lines_ * per_line_, ~uint64_t(0));
    // In tiles 64 positions across (one stop word of each line through the
    // tile) and 512 cells along the other axis, read row by row while the
    // tile's quiet bits gather in accumulators on the stack, one word per
    // line and direction; then each word is written once. Line by line down
    // the diagonals, each cell read was an L1 miss (the rows of a band map
    // to a few cache sets), and each band of 64 rows wrote every line's
    // word again, a miss each: 1.6 s for an 8192^2 map, two thirds of it here.
    constexpr int32_t kAcross = 64, kAlong = 512, kTileLines = kAcross + kAlong - 1;
    uint64_t quiet[4][kTileLines]; // NE, SW (x + y), SE, NW (x - y), by line - first line
    const int32_t width = grid.width, height = grid.height;
    const int32_t positions = by_y_ ? height : width, others = by_y_ ? width : height;
    for (int32_t o0 = 1; o0 <= others; o0 += kAlong) {
        const int32_t o1 = std::min(others, o0 + kAlong - 1);
        // Padded positions p0..p0 + 63 share word (p0 + kLead) / 64 of a line.
        for (int32_t p0 = 0; p0 <= positions; p0 += kAcross) {
            const int32_t pa = std::max(1, p0), pb = std::min(positions, p0 + kAcross - 1);
            const int32_t xa = by_y_ ? o0 : pa, xb = by_y_ ? o1 : pb;
            const int32_t ya = by_y_ ? pa : o0, yb = by_y_ ? pb : o1;
            const int32_t anti0 = xa + ya, diag0 = xa - yb + rows - 1;
            const int32_t anti_n = xb + yb - anti0 + 1, diag_n = xb - ya + rows - 1 - diag0 + 1;
            for (int f = 0; f < 4; ++f) std::fill_n(quiet[f], f < 2 ? anti_n : diag_n, uint64_t(0));
            for (int32_t y = ya; y <= yb; ++y) {
                const uint8_t *row = bits + size_t(y) * size_t(stride) + xa;
                uint64_t *ne = quiet[0] + (xa + y - anti0), *sw = quiet[1] + (xa + y - anti0);
                uint64_t *se = quiet[2] + (xa - y + rows - 1 - diag0);
                uint64_t *nw = quiet[3] + (xa - y + rows - 1 - diag0);
                const uint32_t row_shift = (uint32_t(y) + kLead) & 63;
                for (int32_t k = 0; k <= xb - xa; ++k) {
                    const uint32_t q = kQuiet[row[k]];
                    const uint32_t shift = by_y_ ? row_shift : (uint32_t(xa + k) + kLead) & 63;
                    ne[k] |= uint64_t(q & 1) << shift;
                    sw[k] |= uint64_t((q >> 1) & 1) << shift;
                    se[k] |= uint64_t((q >> 2) & 1) << shift;
                    nw[k] |= uint64_t((q >> 3) & 1) << shift;
                }
            }
            const size_t word = (uint32_t(p0) + kLead) >> 6;
            auto clear = [&](int32_t dx, int32_t dy, const uint64_t *q, int32_t first, int32_t n) {
                uint64_t *w = stops_.data() + (size_t(family(dx, dy)) * per_line_ + word) * lines_ +
                              size_t(first);
                for (int32_t k = 0; k < n; ++k) w[k] &= ~q[k];
            };
            clear(1, -1, quiet[0], anti0, anti_n);
            clear(-1, 1, quiet[1], anti0, anti_n);
            clear(1, 1, quiet[2], diag0, diag_n);
            clear(-1, -1, quiet[3], diag0, diag_n);
        }
    }
}

void RunEnds::update(const Grid &grid, const BitGrid &lines, int32_t x0, int32_t y0, int32_t x1,
                     int32_t y1) noexcept {
    const int32_t stride = grid.stride;
    const uint8_t *blocked = grid.blocked.data();
    auto at = [&](int32_t x, int32_t y) { return uint32_t(y) * uint32_t(stride) + uint32_t(x); };
    // A run from x' reads the cells at x' and x' + 1 of its line and of the
    // lines either side, so the changed cells alter the runs starting in the
    // box or one cell before it, on the box's lines and their neighbours;
    // further back a run changes only through the run after it.
    for (int32_t y = y0 - 1; y <= y1 + 1; ++y) {
        if (y < 1 || y > grid.height) continue;
        // East runs: from x1 westwards (x1 - x0 + 2 forced); west runs from x0 eastwards.
        refresh_line<false>(lines.rows(), y, x1, true, x1 - x0 + 2);
        refresh_line<false>(lines.rows(), y, x0, false, x1 - x0 + 2);
    }
    for (int32_t x = x0 - 1; x <= x1 + 1; ++x) {
        if (x < 1 || x > stride - 2) continue;
        refresh_line<true>(lines.cols(), x, y1, true, y1 - y0 + 2);
        refresh_line<true>(lines.cols(), x, y0, false, y1 - y0 + 2);
    }
    // A diagonal step reads the cell and its eight neighbours.
    for (int32_t y = std::max(y0 - 1, 1); y <= std::min(y1 + 1, grid.height); ++y)
        for (int32_t x = std::max(x0 - 1, 1); x <= std::min(x1 + 1, grid.width); ++x) {
            const uint32_t c = at(x, y);
            put(c, x, y, uint8_t((bits_[c] & ~kDiagonalBits) | diagonal_bits(blocked, c, stride)),
                kDiagonalBits);
        }
}

} // namespace rsr
