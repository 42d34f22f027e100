// SPDX-License-Identifier: MIT
// Which perimeter cells of a rectangle the reduced graph retains, and the
// grid moves that leave a rectangle, read off the grid itself: nothing
// about them is stored, so nothing about them needs repairing when the
// map changes (doc/design.md, "Retained cells, read off the grid").
#pragma once

#include <cstdint>

#include "base/bitgrid.hpp"
#include "base/geometry.hpp"
#include "base/grid.hpp"

namespace rsr {

enum Side { kTop = 0, kBottom = 1, kLeft = 2, kRight = 3 };

// The legal moves from cell c, at (x, y) in rectangle r, that leave r.
// Every free cell lies in some rectangle, so these are the moves into
// another one: the grid moves of an RSR node.
template <bool kEight>
[[gnu::always_inline]] inline uint8_t moves_out(const Grid &grid, uint32_t c, int32_t x, int32_t y,
                                                const Rect &r) {
    const bool n = y == r.y0, s = y == r.y1, w = x == r.x0, e = x == r.x1;
    if (!(n | s | w | e)) return 0; // inside: every move stays in r
    uint32_t out =
        uint32_t(n) << kNorth | uint32_t(s) << kSouth | uint32_t(w) << kWest | uint32_t(e) << kEast;
    if (kEight)
        out |= uint32_t(n | w) << kNorthWest | uint32_t(n | e) << kNorthEast |
               uint32_t(s | w) << kSouthWest | uint32_t(s | e) << kSouthEast;
    uint32_t legal = 0;
    grid.for_each_legal_move<kEight>(c, [&](int m) { legal |= 1u << m; });
    return uint8_t(legal & out);
}

// The retained cells of one side of a rectangle, as positions along it (x
// for the top and bottom sides, y for the left and right ones). With
// perimeter reduction a perimeter cell is retained when a legal move leaves
// the rectangle from it. A diagonal move out needs the straight move out
// beside it (no corner is cut), so that is when a cell across one of the
// cell's own sides is free: across this side for the cells between its
// corners, across the opposite side too when the rectangle is one cell
// thick (the two sides are one line), and, at a corner, the cell beyond it
// along the side's own line. Those are bits of the grid's own lines, so a
// scan reads a word for 64 cells, as it would of stored flags. Without
// perimeter reduction every perimeter cell is retained.
class SideBits {
public:
    SideBits(const BitGrid &bits, bool reduce, const Rect &r, int side) {
        const bool horizontal = side == kTop || side == kBottom;
        const JumpLines lines = horizontal ? bits.rows() : bits.cols();
        // In map coordinates: the side's own line, the line across it, and
        // the line across the opposite side.
        const int32_t first = horizontal ? r.y0 : r.x0, last = horizontal ? r.y1 : r.x1;
        const bool low = side == kTop || side == kLeft;
        const int32_t own = low ? first : last;
        const int32_t across = low ? first - 1 : last + 1, beyond = low ? last + 1 : first - 1;
        lo_ = horizontal ? r.x0 : r.y0;
        hi_ = horizontal ? r.x1 : r.y1;
        all_ = !reduce;
        across_ = lines.line(across + 1) + JumpLines::kWall;
        other_ = first == last ? lines.line(beyond + 1) + JumpLines::kWall : across_;
        side_line_ = lines.line(own + 1) + JumpLines::kWall;
    }

    [[gnu::always_inline]] bool get(int32_t v) const {
        if (v < lo_ || v > hi_) return false;
        return all_ || free_word_at(v) || (v == lo_ && lo_on()) || (v == hi_ && hi_on());
    }
    // The first retained position in [from, to] (clipped to the side), or -1.
    [[gnu::always_inline]] int32_t next(int32_t from, int32_t to) const {
        from = from > lo_ ? from : lo_;
        to = to < hi_ ? to : hi_;
        if (from > to) return -1;
        if (all_ || (from == lo_ && lo_on())) return from;
        const uint32_t q = bit_of(from), end = bit_of(to);
        size_t k = q >> 6;
        uint64_t w = free_word(k) & (~uint64_t(0) << (q & 63));
        while (!w && ++k <= (end >> 6)) w = free_word(k);
        if (w) {
            const uint32_t at = uint32_t(k << 6) + uint32_t(__builtin_ctzll(w));
            if (at <= end) return position_of(at);
        }
        return to == hi_ && hi_on() ? hi_ : -1;
    }
    // The last retained position in [to, from] (scanning down from `from`,
    // clipped to the side), or -1.
    [[gnu::always_inline]] int32_t prev(int32_t from, int32_t to) const {
        from = from < hi_ ? from : hi_;
        to = to > lo_ ? to : lo_;
        if (from < to) return -1;
        if (all_ || (from == hi_ && hi_on())) return from;
        const uint32_t q = bit_of(from), end = bit_of(to);
        size_t k = q >> 6;
        uint64_t w = free_word(k) & (~uint64_t(0) >> (63 - (q & 63)));
        while (!w && k-- > (end >> 6)) w = free_word(k);
        if (w) {
            const uint32_t at = uint32_t(k << 6) + uint32_t(63 - __builtin_clzll(w));
            if (at >= end) return position_of(at);
        }
        return to == lo_ && lo_on() ? lo_ : -1;
    }

    // How many positions of [from, to] (clipped to the side) are retained.
    uint32_t count(int32_t from, int32_t to) const {
        from = from > lo_ ? from : lo_;
        to = to < hi_ ? to : hi_;
        if (from > to) return 0;
        if (all_) return uint32_t(to - from + 1);
        const uint32_t q = bit_of(from), end = bit_of(to);
        uint32_t n = 0;
        for (size_t k = q >> 6; k <= (end >> 6); ++k) {
            uint64_t w = free_word(k);
            if (k == (q >> 6)) w &= ~uint64_t(0) << (q & 63);
            if (k == (end >> 6)) w &= ~uint64_t(0) >> (63 - (end & 63));
            n += uint32_t(__builtin_popcountll(w));
        }
        // A corner retained only through the cell beyond it.
        if (from == lo_ && !free_word_at(lo_) && lo_on()) ++n;
        if (to == hi_ && hi_ != lo_ && !free_word_at(hi_) && hi_on()) ++n;
        if (to == hi_ && hi_ == lo_ && !free_word_at(hi_) && !lo_on() && hi_on()) ++n;
        return n;
    }

private:
    // Map position v is padded position v + 1, bit v + 1 of its line.
    static uint32_t bit_of(int32_t v) { return uint32_t(v + 1); }
    static int32_t position_of(uint32_t bit) { return int32_t(bit) - 1; }
    static bool free_in(const uint64_t *wall, int32_t v) {
        const uint32_t b = bit_of(v);
        return ((wall[(b >> 6) * JumpLines::kWords] >> (b & 63)) & 1) == 0;
    }
    // Positions 64 k .. 64 k + 63 (as bits) where a cell across is free.
    uint64_t free_word(size_t k) const {
        return ~(across_[k * JumpLines::kWords] & other_[k * JumpLines::kWords]);
    }
    // A corner's extra way out: the cell beyond it along the side's line.
    bool lo_on() const { return free_in(side_line_, lo_ - 1); }
    bool hi_on() const { return free_in(side_line_, hi_ + 1); }
    bool free_word_at(int32_t v) const {
        const uint32_t b = bit_of(v);
        return (free_word(b >> 6) >> (b & 63)) & 1;
    }

    const uint64_t *across_ = nullptr, *other_ = nullptr, *side_line_ = nullptr; // wall words
    int32_t lo_ = 0, hi_ = -1;
    bool all_ = false;
};

// Whether map cell (x, y), in rectangle r, is retained.
inline bool is_retained(const Grid &grid, bool reduce, const Rect &r, int32_t x, int32_t y) {
    if (!r.contains(x, y) || !r.on_perimeter(x, y)) return false;
    if (!reduce) return true;
    const uint32_t c = grid.index(x, y);
    return (grid.eight ? moves_out<true>(grid, c, x, y, r) : moves_out<false>(grid, c, x, y, r)) !=
           0;
}

} // namespace rsr
