// SPDX-License-Identifier: MIT
// How every straight run of jump point search ends, precomputed: for each
// cell and each of the four straight directions, whether the run from that
// cell stops at a jump point (a forced neighbour) rather than at a wall;
// and whether each diagonal step from it is legal. The JPS+ idea reduced
// to a few bits a cell: a search that knows a run dies skips its scan, and
// most runs of a diagonal (8-connected) or horizontal (4-connected) sweep
// die. doc/design.md, "Jump point search with run ends", has the rule and
// why repairs stay local.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "base/bitgrid.hpp"
#include "base/grid.hpp"

namespace rsr {

class RunEnds {
public:
    // A cell's bits as a byte (a 4-connected map stores this byte a cell;
    // the build computes it for every map): the bit of the straight run in
    // direction (dx, dy), one of them 0...
    static constexpr uint8_t bit(int32_t dx, int32_t dy) {
        return dy == 0 ? (dx > 0 ? 1 : 2) : (dy > 0 ? 4 : 8);
    }
    // ... and, 8-connected, the bit saying that the diagonal step (dx, dy)
    // from a free cell is legal: the cell it reaches and both it passes
    // beside are free (no corner cutting).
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

    // Asks for the cache lines an update of the padded cell (x, y) will
    // read and write, all at once, so that their misses overlap rather
    // than come one after another (on a large map each is a miss).
    void prefetch(int32_t x, int32_t y) const noexcept {
        if (!large_) return;
        if (events_.empty()) {
            if (!bytes_.empty())
                for (int32_t k = -1; k <= 1; ++k)
                    __builtin_prefetch(bytes_.data() + size_t(y + k) * size_t(stride_) + size_t(x),
                                       1);
            return;
        }
        for (int32_t dx = -1; dx <= 1; dx += 2)
            for (int32_t dy = -1; dy <= 1; dy += 2)
                for (int32_t k = -1; k <= 1; ++k) {
                    const int32_t cx = x + k, cy = y + (dx == dy ? -k : k); // across the line
                    __builtin_prefetch(events_.data() + event_index(cx, cy, dx, dy, kAlongX), 1);
                }
    }
    bool built() const { return !bytes_.empty() || !events_.empty(); }
    bool same_as(const RunEnds &o) const { return bytes_ == o.bytes_ && events_ == o.events_; }
    size_t memory_bytes() const {
        return bytes_.capacity() + events_.capacity() * sizeof(uint64_t);
    }

    // 4-connected maps: the byte of each padded cell.
    const uint8_t *bytes() const { return bytes_.data(); }
    // 8-connected maps: whether the straight run from padded cell (x, y) in
    // direction (dx, dy), one of them 0, ends at a jump point...
    bool live(int32_t x, int32_t y, int32_t dx, int32_t dy) const {
        return dy == 0 ? event(x, y, dx, -1, kAlongX) : event(x, y, 1, dy, kAlongY);
    }
    // ... and whether the diagonal step (dx, dy) from it is legal.
    bool legal(int32_t x, int32_t y, int32_t dx, int32_t dy) const {
        return !event(x, y, dx, dy, kEnd);
    }

    // What a diagonal run finds at a stop: the straight run along x, or
    // along y, lives there (a scan from it can find a jump point); the run
    // cannot step on from it.
    static constexpr uint32_t kAlongX = 1, kAlongY = 2, kEnd = 4;
    struct Stop {
        int32_t steps;
        uint32_t what; // kAlongX | kAlongY | kEnd, at least one
    };
    // 8-connected: the diagonal steps from padded cell (x, y) in direction
    // (dx, dy), a legal step, to the first cell of the run where anything
    // happens, and what. Every cell before it is quiet, so a diagonal run
    // hops there in one go, 64 cells a word. The run cannot leave the map,
    // so there always is one.
    [[gnu::always_inline]] Stop next_stop(int32_t x, int32_t y, int32_t dx, int32_t dy) const {
        int32_t steps, i;
        const uint64_t *w = first_event<false>(x + dx, y + dy, dx, dy, steps, i);
        const uint32_t what = uint32_t((w[0] >> i) & 1) | uint32_t((w[1] >> i) & 1) << 1 |
                              uint32_t((w[2] >> i) & 1) << 2;
        return {steps + 1, what};
    }
    // 8-connected: how many legal diagonal steps (dx, dy) a run from the
    // free padded cell (x, y) can take in a row, 64 cells a word.
    int32_t legal_steps(int32_t x, int32_t y, int32_t dx, int32_t dy) const {
        int32_t steps, i;
        first_event<true>(x, y, dx, dy, steps, i);
        return steps;
    }

private:
    // Event lines, 8-connected: per diagonal direction, one line per
    // diagonal of the padded grid (x + y constant for north-east and
    // south-west runs, x - y for the other two), three bits per cell (what
    // a run in that direction finds there: kAlongX, kAlongY, kEnd).
    // Positions along a line are numbered by the grid's shorter side (x on
    // a tall map, y on a wide one), the other coordinate o is the offset.
    // Blocked cells (the border too) hold nothing: a diagonal run never
    // reaches one, since the step into it is not legal, so a hop stops
    // before any and needs no bounds test.
    //
    // Stored in groups: the three words of 64 positions side by side (a
    // hop reads one cache line), group j of every line crossing positions
    // 64 j..64 j + 63 together (others + reach_ lines, `span_`, reach_ = 63
    // unless the map is narrower than a group), then group j +
    // 1: only lines that cross the group's band are stored in it, so the
    // lines take a bit a cell and kind, not twice that for the corners the
    // diagonals of a square spend off the grid. Cells of one row or one
    // column lie on consecutive lines of a group, so the bits a straight
    // run's repair rewrites share cache lines. Each straight bit is stored
    // in the two directions that read it (the run east in north-east's and
    // south-east's lines), a cell's events in the lines themselves: a hop
    // learns what its stop holds without reading a byte there, and a
    // repair down a column writes bits a few to a cache line, not a byte a
    // row (a cache miss each: most of an update on a large open map).
    static constexpr size_t kKinds = 3; // words of a group: along x, along y, end
    static size_t kind_index(uint32_t kind) {
        return kind == kAlongX ? 0 : kind == kAlongY ? 1 : 2;
    }
    static int family(int32_t dx, int32_t dy) { return (dx > 0 ? 1 : 0) + (dy > 0 ? 2 : 0); }
    // x + y constant along the line (north-east, south-west) or x - y.
    static bool anti(int32_t dx, int32_t dy) { return dx == -dy; }
    // Packed (a map whose lines have at most 32 positions): the two
    // directions of one kind of line share its words, the southward one 32
    // bits up, so that a small map's lines do not spend two thirds of
    // their words on positions it does not have (a 30x21 map held 8.2
    // bytes a cell of event lines, 4.1 packed). A hop never reads the other
    // direction's bits: it meets an event of its own first (its run's last
    // cell holds kEnd).
    static constexpr int32_t kPackedPositions = 32;
    // The direction's first group in events_ (its family's, or packed, the
    // family of its kind of line), and how far up its bits sit: tables, so
    // that a hop pays a load for it, not a test.
    size_t first_group(int32_t dx, int32_t dy) const { return first_[family(dx, dy)]; }
    int32_t shift(int32_t dx, int32_t dy) const { return shift_[family(dx, dy)]; }
    // The bit a cell's position takes in direction (dx, dy)'s words, past
    // the bits of the groups before (its group is that of the position
    // itself: packed, always 0).
    uint32_t bit_position(int32_t x, int32_t y, int32_t dx, int32_t dy) const {
        return uint32_t((by_y_ ? y : x) + shift(dx, dy));
    }
    // The first word of group j (that of the cell's position) of the line
    // through (x, y) in direction (dx, dy).
    size_t group(int32_t x, int32_t y, int32_t dx, int32_t dy, size_t j) const {
        return group_of(first_group(dx, dy), anti(dx, dy), x, y, j);
    }
    // The same from the direction's first group and whether its lines are
    // x + y lines (the repair's inner loop, with both known beforehand).
    size_t group_of(size_t first, bool x_plus_y, int32_t x, int32_t y, size_t j) const {
        const int32_t p = by_y_ ? y : x, o = by_y_ ? x : y;
        return line_word(first, j, line_in_group(x_plus_y, o, p - int32_t(j * 64)));
    }
    // In a group, the index of the line through the cell at offset o and
    // position 64 j + r (the cell's own position, not its bit's): the same
    // for every cell of the line, 0 to span_ - 1.
    int32_t line_in_group(bool x_plus_y, int32_t o, int32_t r) const {
        return x_plus_y ? o + r : o - r + reach_;
    }
    // The first word of line `in` of group j of the direction whose first
    // group is `first`.
    size_t line_word(size_t first, size_t j, size_t in) const {
        return ((first + j) * span_ + in) * kKinds;
    }
    // Words from a line's group j to its group j + 1 (positions 64 on,
    // where o has moved 64 along the line).
    ptrdiff_t line_step(int32_t dx, int32_t dy) const {
        return ptrdiff_t(span_ + (anti(dx, dy) ? -64 : 64)) * ptrdiff_t(kKinds);
    }
    // The first cell from the free padded cell (x, y) on, itself included,
    // along its line in direction (dx, dy) where a run finds an event (of
    // any kind, or kEnd only): how many steps on in `steps`, its bit in
    // `bit`, the first of its group's words returned. A run's last cell
    // holds kEnd, so there is one.
    template <bool kEndOnly>
    const uint64_t *first_event(int32_t x, int32_t y, int32_t dx, int32_t dy, int32_t &steps,
                                int32_t &bit) const {
        // The group from the position itself (packed, both are group 0),
        // so that the shift is not on the way to the load.
        const int32_t p = by_y_ ? y : x, dp = by_y_ ? dy : dx, q = p + shift(dx, dy);
        size_t j = size_t(p) >> 6;
        const uint64_t *w = events_.data() + group(x, y, dx, dy, j);
        const ptrdiff_t step = line_step(dx, dy);
        auto events = [](const uint64_t *g) { return kEndOnly ? g[2] : g[0] | g[1] | g[2]; };
        int32_t i;
        if (dp > 0) {
            uint64_t any = events(w) & (~uint64_t(0) << (q & 63));
            for (; !any; any = events(w)) w += step, ++j;
            i = __builtin_ctzll(any);
        } else {
            uint64_t any = events(w) & (~uint64_t(0) >> (63 - (q & 63)));
            for (; !any; any = events(w)) w -= step, --j;
            i = 63 - __builtin_clzll(any);
        }
        const int32_t at = int32_t(j * 64) + i; // in bits, as q
        steps = dp > 0 ? at - q : q - at;
        bit = i;
        return w;
    }
    // The word holding (x, y)'s bit of `kind` in direction (dx, dy), and
    // the bit.
    size_t event_index(int32_t x, int32_t y, int32_t dx, int32_t dy, uint32_t kind) const {
        return group(x, y, dx, dy, uint32_t(by_y_ ? y : x) >> 6) + kind_index(kind);
    }
    uint64_t event_mask(int32_t x, int32_t y, int32_t dx, int32_t dy) const {
        return uint64_t(1) << (bit_position(x, y, dx, dy) & 63);
    }
    bool event(int32_t x, int32_t y, int32_t dx, int32_t dy, uint32_t kind) const {
        return (events_[event_index(x, y, dx, dy, kind)] & event_mask(x, y, dx, dy)) != 0;
    }
    void set_event(int32_t x, int32_t y, int32_t dx, int32_t dy, uint32_t kind, bool on) {
        uint64_t &w = events_[event_index(x, y, dx, dy, kind)];
        const uint64_t mask = event_mask(x, y, dx, dy);
        w = on ? (w | mask) : (w & ~mask);
    }
    template <bool kColumn>
    void refresh_line(const JumpLines &lines, int32_t l, int32_t from, bool ahead,
                      int32_t forced) noexcept;

    std::vector<uint8_t> bytes_;   // 4-connected maps only
    std::vector<uint64_t> events_; // 8-connected maps only
    int32_t stride_ = 0, rows_ = 0;
    bool by_y_ = false;            // positions along a line are rows, not columns
    size_t groups_ = 0, span_ = 0; // groups of 64 positions; lines a group
    int32_t reach_ = 0;            // the last r of a group: min(63, positions - 1)
    bool large_ = false;           // a map of kLargeMapCells or more: prefetch (update)
    // By family: first_group and shift (packed: at most kPackedPositions positions).
    size_t first_[4] = {};
    int32_t shift_[4] = {};
};

} // namespace rsr
