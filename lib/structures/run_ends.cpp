// SPDX-License-Identifier: MIT
#include "structures/run_ends.hpp"

#include <algorithm>
#include <array>
#include <cstring>
#include <type_traits>

namespace rsr {

namespace {

// Whether the straight run from the cell at `c` (its blocked byte), one
// cell per step s, stops at a jump point: the same rule as the bit scan of
// lib/search/jps_search.cpp. The next cell p is a wall (the run dies), or a side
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

// Per byte of a cell, what the runs of each diagonal direction find
// there, three bits a direction (the tile order of the build: north-east,
// south-west, south-east, north-west): the straight run along x lives, the
// straight run along y lives, the diagonal step is not legal (an end).
constexpr int32_t kFamilies[4][2] = {{1, -1}, {-1, 1}, {1, 1}, {-1, -1}};
const std::array<uint16_t, 256> kEventBits = [] {
    std::array<uint16_t, 256> t{};
    for (int b = 0; b < 256; ++b)
        for (int k = 0; k < 4; ++k) {
            const int32_t dx = kFamilies[k][0], dy = kFamilies[k][1];
            t[size_t(b)] |=
                uint16_t((((b & RunEnds::bit(dx, 0)) != 0) | ((b & RunEnds::bit(0, dy)) != 0) << 1 |
                          ((b & RunEnds::diagonal_bit(dx, dy)) == 0) << 2)
                         << (3 * k));
        }
    return t;
}();

} // namespace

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
    const int32_t dx = kColumn ? 0 : (ahead ? 1 : -1), dy = kColumn ? (ahead ? 1 : -1) : 0;
    const size_t stop_word = ahead ? JumpLines::kAhead : JumpLines::kBack;
    const uint64_t *line = lines.line(l);
    const int32_t length = kColumn ? rows_ : stride_;
    const int32_t last = ahead ? 0 : length - 1; // the line's end cell
    // 8-connected, the two directions whose event lines hold this run's
    // bit (one of x + y lines, one of x - y), and its kind.
    const bool events = !events_.empty();
    const int32_t anti_dx = dy == 0 ? dx : -dy, main_dx = dy == 0 ? dx : dy;
    const size_t anti_first = first_group(anti_dx, -anti_dx);
    const size_t main_first = first_group(main_dx, main_dx);
    const uint32_t anti_shift = uint32_t(shift(anti_dx, -anti_dx));
    const uint32_t main_shift = uint32_t(shift(main_dx, main_dx));
    const size_t kind = kind_index(dy == 0 ? kAlongX : kAlongY);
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
        const size_t q = size_t(p);
        return ahead ? (blocks - 1 - q / 64) * 64 + (63 - q % 64) : q;
    };
    auto position = [&](size_t v) {
        const size_t k = v / 64, i = v % 64;
        return ahead ? int32_t((blocks - 1 - k) * 64 + 63 - i) : int32_t(v);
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
    // Past the forced visits the stops are as they were, so the visits up
    // to the end lie in one segment between stops before and after the
    // change: their runs all meet the same stop ahead, and they all keep
    // their bit or all flip. The first that keeps it ends the repair.
    const size_t settled = v0 + size_t(forced);
    // The chain starts at the visit before v0, the cell before it, whose
    // bit stays: it is the carry into that visit's bit.
    const size_t m = v0 - 1;
    const int32_t pm = position(m);
    const int32_t xm = kColumn ? l : pm, ym = kColumn ? pm : l;
    uint64_t carry = events ? live(xm, ym, dx, dy) : (bytes_[cell(pm)] & bit(dx, dy)) != 0;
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
        if (events) {
            // The cell's bit in the two event lines that hold it: a step
            // along the line moves to the next event line of the group
            // (kKinds words on), and, when the line runs along the event
            // lines' positions, moves the bit too (a block of visits is one
            // group of positions). Computed once a
            // block, not a cell: the index arithmetic was most of the time
            // a long flipping stretch took.
            const int32_t p0 = position(k * 64 + lo);
            const int32_t x0 = kColumn ? l : p0, y0 = kColumn ? p0 : l;
            const uint32_t pe = uint32_t(by_y_ ? y0 : x0);
            const bool along = kColumn == by_y_;
            const ptrdiff_t dp = ahead ? -1 : 1, words = ptrdiff_t(kKinds);
            const ptrdiff_t anti_step = words * dp, main_step = along ? -words * dp : words * dp;
            ptrdiff_t anti = ptrdiff_t(group_of(anti_first, true, x0, y0, pe >> 6) + kind);
            ptrdiff_t main = ptrdiff_t(group_of(main_first, false, x0, y0, pe >> 6) + kind);
            // The bit in each (packed, the two sit apart).
            uint64_t mask = uint64_t(1) << ((pe + anti_shift) & 63);
            uint64_t main_mask = uint64_t(1) << ((pe + main_shift) & 63);
            // On a large map every line of a long stretch is a cache miss,
            // and the hardware's prefetcher does not see a stride of three
            // words coming soon enough: each cell asks for the one 16 on.
            const uintptr_t base = uintptr_t(events_.data());
            constexpr ptrdiff_t kAhead = 16;
            // (A template on whether to ask: the test stays out of the
            // loop on the small maps, where it cost 2% of an update.)
            auto visit = [&](auto ask) -> bool { // true: the rest is settled
                for (size_t i = lo; i < hi; ++i, anti += anti_step, main += main_step,
                            mask = !along           ? mask
                                            : ahead ? mask >> 1
                                                    : mask << 1,
                            main_mask = !along      ? main_mask
                                            : ahead ? main_mask >> 1
                                                    : main_mask << 1) {
                    if constexpr (decltype(ask)::value)
                        for (ptrdiff_t at : {anti + kAhead * anti_step, main + kAhead * main_step})
                            __builtin_prefetch(reinterpret_cast<const void *>(
                                                   base + uintptr_t(at) * sizeof(uint64_t)),
                                               1);
                    if ((walls >> i) & 1) continue; // blocked cells hold nothing
                    uint64_t &first = events_[size_t(anti)];
                    if (((first & mask) != 0) == bool((live >> i) & 1)) {
                        if (k * 64 + i >= settled) return true;
                        continue;
                    }
                    first ^= mask;
                    events_[size_t(main)] ^= main_mask;
                }
                return false;
            };
            if (large_ ? visit(std::true_type{}) : visit(std::false_type{})) return;
            continue;
        }
        // Down a column of bytes each cell is a row of its own, a cache
        // miss the hardware does not see coming: all asked for at once,
        // they overlap.
        if (kColumn)
            for (size_t i = lo; i < hi; ++i)
                __builtin_prefetch(bytes_.data() + cell(position(k * 64 + i)), 1);
        const uint8_t b = bit(dx, dy);
        for (size_t i = lo; i < hi; ++i) {
            uint8_t &byte = bytes_[cell(position(k * 64 + i))];
            if (((byte & b) != 0) != bool((live >> i) & 1)) {
                byte ^= b;
            } else if (k * 64 + i >= settled) {
                return;
            }
        }
    }
}

void RunEnds::build(const Grid &grid, const BitGrid &lines) {
    const int32_t stride = grid.stride, rows = grid.height + 2;
    const uint8_t *blocked = grid.blocked.data();
    // The bytes first (a 4-connected map keeps them; an 8-connected one
    // spreads them into its event lines, then lets them go).
    bytes_.clear();
    events_.clear();
    std::vector<uint8_t> spread_out;
    std::vector<uint8_t> &all = grid.eight ? spread_out : bytes_;
    assign_cells(all, size_t(stride) * size_t(rows), uint8_t(0));
    uint8_t *bits = all.data();
    // Rows, 64 cells a step from the bit grid's row lines. A run west from
    // x lives exactly when the first stop back of x (a wall, or a free
    // cell with a forced neighbour: the same rule as live_from) is free:
    // live(x) = G(x - 1) | P(x - 1) & live(x - 1), with G the free stops and
    // P the cells that are no stop. That is the carry of a binary addition
    // whose generate bits are G and propagate bits P, so one add gives 64
    // cells, the carry going on into the next block. East runs the same
    // towards lower positions: on bit-reversed words. Positions past
    // stride - 1 (the last block's tail) are walls and come out 0.
    const uint8_t east = bit(1, 0), west = bit(-1, 0), south = bit(0, 1), north = bit(0, -1);
    const JumpLines row_lines = lines.rows();
    // Bit i of `live` into cells 64 (j - 1) + i of the row (only those on
    // it: the block's first cell may be before the row, its last after).
    auto spread = [&](uint8_t *row, size_t j, uint64_t live, uint8_t bit) {
        if (!live) return;
        for (int32_t i = 0; i < 64; ++i) {
            const int32_t x = int32_t(j) * 64 + i;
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
        if (y > grid.height || !grid.eight) continue;
        const uint8_t *north_row = here - stride, *south_row = here + stride;
        for (int32_t x = 1; x < stride - 1; ++x)
            cell[x] |= diagonal_bits_at(north_row, here, south_row, x);
    }
    // The event lines, for the diagonal runs of 8-connected maps only:
    // zero, then each free cell's events set.
    stride_ = stride;
    rows_ = rows;
    large_ = grid.cells() >= kLargeMapCells;
    if (!grid.eight) return;
    by_y_ = rows < stride;
    const int32_t positions = by_y_ ? rows : stride, others = by_y_ ? stride : rows;
    groups_ = (size_t(positions) + 63) / 64;
    reach_ = std::min(63, positions - 1);
    span_ = size_t(others) + size_t(reach_);
    const bool packed = positions <= kPackedPositions;
    for (int32_t dx = -1; dx <= 1; dx += 2)
        for (int32_t dy = -1; dy <= 1; dy += 2) {
            const int f = family(dx, dy);
            first_[f] = size_t(packed ? (anti(dx, dy) ? 1 : 0) : f) * groups_;
            shift_[f] = packed && dy > 0 ? kPackedPositions : 0;
        }
    assign_cells(events_, (packed ? 2 : 4) * groups_ * span_ * kKinds, uint64_t(0));
    // In tiles of one group (64 positions) by 512 cells along the other
    // axis, read row by row while the tile's events gather in
    // accumulators, three words per line and direction; then each word is
    // written once. Line by line down the diagonals, each cell read was an
    // L1 miss (the rows of a band map to a few cache sets), and each band of
    // 64 rows wrote every line's words again, a miss each: 1.6 s for an
    // 8192^2 map, two thirds of it here. Quiet cells (most of an open map)
    // have no event to gather, blocked ones none stored (a diagonal run
    // never reaches them: the step into one is not legal): skipped eight
    // at a time.
    constexpr int32_t kAlong = 512, kTileLines = kAlong + 63;
    // By direction (the order of kFamilies), line index in the group less
    // o0 (o + r or o - r + reach_: 0..kTileLines - 1), kind.
    std::vector<uint64_t> tile(4 * size_t(kTileLines) * kKinds);
    constexpr uint64_t kQuietEight = 0xf0f0f0f0f0f0f0f0u, kBlockedEight = 0x0101010101010101u;
    for (int32_t o0 = 1; o0 <= others - 2; o0 += kAlong) {
        const int32_t o1 = std::min(others - 2, o0 + kAlong - 1);
        for (size_t j = 0; j < groups_; ++j) {
            const int32_t p0 = int32_t(j * 64);
            const int32_t pa = std::max(1, p0), pb = std::min(positions - 2, p0 + 63);
            if (pa > pb) continue;
            std::fill(tile.begin(), tile.end(), uint64_t(0));
            for (int32_t y = by_y_ ? pa : o0; y <= (by_y_ ? pb : o1); ++y) {
                const uint8_t *row = bits + size_t(y) * size_t(stride);
                const uint8_t *walls = blocked + size_t(y) * size_t(stride);
                const int32_t x1 = by_y_ ? o1 : pb;
                for (int32_t x = by_y_ ? o0 : pa; x <= x1; ++x) {
                    for (uint64_t ends, wall; x + 8 <= x1 + 1; x += 8) {
                        std::memcpy(&ends, row + x, 8);
                        std::memcpy(&wall, walls + x, 8);
                        if (ends != kQuietEight && wall != kBlockedEight) break;
                    }
                    if (x > x1) break;
                    if (walls[x]) continue;
                    const uint32_t e = kEventBits[row[x]];
                    if (!e) continue;
                    const int32_t p = by_y_ ? y : x, o = by_y_ ? x : y, r = p - p0;
                    const size_t up = size_t(line_in_group(true, o - o0, r)) * kKinds;
                    const size_t down = size_t(line_in_group(false, o - o0, r)) * kKinds;
                    uint64_t *at[4] = {tile.data() + up, tile.data() + kTileLines * kKinds + up,
                                       tile.data() + 2 * kTileLines * kKinds + down,
                                       tile.data() + 3 * kTileLines * kKinds + down};
                    for (int d = 0; d < 4; ++d) {
                        const int32_t b = r + shift(kFamilies[d][0], kFamilies[d][1]);
                        at[d][0] |= uint64_t((e >> (3 * d)) & 1) << b;
                        at[d][1] |= uint64_t((e >> (3 * d + 1)) & 1) << b;
                        at[d][2] |= uint64_t((e >> (3 * d + 2)) & 1) << b;
                    }
                }
            }
            const size_t n = size_t(o1 - o0 + reach_) + 1; // lines the tile crosses
            for (int d = 0; d < 4; ++d) {
                const uint64_t *acc = tile.data() + size_t(d) * kTileLines * kKinds;
                const size_t first = first_group(kFamilies[d][0], kFamilies[d][1]);
                uint64_t *w = events_.data() + line_word(first, j, size_t(o0));
                for (size_t k = 0; k < n * kKinds; ++k) w[k] |= acc[k];
            }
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
    if (events_.empty()) return; // 4-connected: no diagonal steps
    for (int32_t y = std::max(y0 - 1, 1); y <= std::min(y1 + 1, grid.height); ++y)
        for (int32_t x = std::max(x0 - 1, 1); x <= std::min(x1 + 1, grid.width); ++x) {
            const uint32_t c = at(x, y);
            const uint8_t legal = diagonal_bits(blocked, c, stride);
            for (const auto &d : kFamilies) {
                set_event(x, y, d[0], d[1], kEnd,
                          !blocked[c] && !(legal & diagonal_bit(d[0], d[1])));
                if (!blocked[c]) continue; // a blocked cell holds nothing
                set_event(x, y, d[0], d[1], kAlongX, false);
                set_event(x, y, d[0], d[1], kAlongY, false);
            }
        }
}

} // namespace rsr
