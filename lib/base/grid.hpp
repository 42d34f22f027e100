// SPDX-License-Identifier: MIT
// The raw grid: blocked bytes in a padded, row-major array, its
// neighbourhood, and the moves that are legal on it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "base/huge_pages.hpp"

#include "base/geometry.hpp"

namespace rsr {

// From this many cells on, a map's structures do not stay cached between
// updates (16 bytes a cell exceed the last-level cache), and an update asks
// for the cache lines it will touch before it reads them; below, asking
// costs more than it saves (3% on a 512x512 map, paired).
constexpr size_t kLargeMapCells = size_t(1) << 22;

constexpr double kSqrt2 = 1.4142135623730951;

// The eight grid moves, as bits of a move mask. Straight moves first: on
// 4-connected maps only bits 0-3 are ever set.
enum Move { kNorth, kSouth, kWest, kEast, kNorthWest, kNorthEast, kSouthWest, kSouthEast };
constexpr int32_t kMoveDx[8] = {0, 0, -1, 1, -1, 1, -1, 1};
constexpr int32_t kMoveDy[8] = {-1, 1, 0, 0, -1, -1, 1, 1};
constexpr double kMoveCost[8] = {1.0, 1.0, 1.0, 1.0, kSqrt2, kSqrt2, kSqrt2, kSqrt2};

// The move to the neighbour at offset (dx, dy), each in -1..1, by
// [dy + 1][dx + 1]; the centre (no move) maps to bit 8, which no mask has.
constexpr int kMoveOf[3][3] = {
    {kNorthWest, kNorth, kNorthEast}, {kWest, 8, kEast}, {kSouthWest, kSouth, kSouthEast}};

// Exact distance between two cells on an empty grid: octile on 8-connected
// maps, Manhattan on 4-connected ones. Also the A* heuristic. (A free
// function of `eight` so that searches templated on the neighbourhood fold
// it away; Grid::distance is the same for a given grid.)
inline double grid_distance(int32_t dx, int32_t dy, bool eight) {
    if (dx < 0) dx = -dx;
    if (dy < 0) dy = -dy;
    if (!eight) return double(dx + dy);
    int32_t lo = dx < dy ? dx : dy;
    return double(dx + dy) + (kSqrt2 - 2.0) * double(lo);
}

// The grid carries a one-cell blocked border so that every neighbour of a
// map cell is an array element: searches never test bounds.
// Cell (x, y) lives at index (y + 1) * stride + (x + 1).
struct Grid {
    int32_t width = 0;
    int32_t height = 0;
    int32_t stride = 0; // width + 2
    // ceil(2^64 / stride): a padded index's row is (index * row_magic) >> 64,
    // exact for every 32-bit index (the rounding error stays below
    // 1 / stride). A multiplication instead of a division: searches and
    // path writing split an index per node, and a 32-bit division costs
    // 10-40 cycles depending on the processor (on the benchmark machine's
    // EPYC, where it is cheap, the two measured alike).
    uint64_t row_magic = 0;
    // 8-connected (diagonal moves allowed, no corner cutting) or 4-connected.
    bool eight = true;
    std::vector<uint8_t> blocked;

    Grid() = default;
    Grid(int32_t w, int32_t h)
        : width(w), height(h), stride(w + 2), row_magic(~uint64_t(0) / uint64_t(w + 2) + 1) {
        assign_cells(blocked, size_t(w + 2) * size_t(h + 2), uint8_t(1));
    }

    uint32_t index(int32_t x, int32_t y) const {
        return uint32_t(y + 1) * uint32_t(stride) + uint32_t(x + 1);
    }
    uint32_t row_of(uint32_t c) const { return uint32_t((unsigned __int128)c * row_magic >> 64); }
    int32_t x_of(uint32_t c) const { return int32_t(c - row_of(c) * uint32_t(stride)) - 1; }
    int32_t y_of(uint32_t c) const { return int32_t(row_of(c)) - 1; }
    bool inside(int32_t x, int32_t y) const { return x >= 0 && y >= 0 && x < width && y < height; }
    bool free_at(int32_t x, int32_t y) const { return !blocked[index(x, y)]; }
    size_t cells() const { return blocked.size(); }
    Rect bounds() const { return Rect{0, 0, width - 1, height - 1}; }
    // The part of box that lies on the map.
    Rect clip(const Rect &box) const { return intersection(box, bounds()); }
    // Index offset of a move.
    int32_t offset(int move) const { return kMoveDy[move] * stride + kMoveDx[move]; }
    double distance(int32_t dx, int32_t dy) const { return grid_distance(dx, dy, eight); }
    uint64_t count_free() const;

    // Calls f(move) for each legal move from cell c: a straight move onto a
    // free cell; on 8-connected maps also a diagonal onto a free cell whose
    // two orthogonal neighbours on the way are free (no corner cutting).
    // This is the one statement of that rule. The neighbourhood is a
    // template argument, and f is inlined with a constant move, so a
    // search's inner loop becomes one test per move.
    template <bool kEight, class F>
    void for_each_legal_move(uint32_t c, F &&f) const {
        const uint8_t *b = blocked.data();
        const uint32_t s = uint32_t(stride);
        const bool n = !b[c - s], so = !b[c + s], w = !b[c - 1], e = !b[c + 1];
        if (n) f(kNorth);
        if (so) f(kSouth);
        if (w) f(kWest);
        if (e) f(kEast);
        if (!kEight) return;
        if (n && w && !b[c - s - 1]) f(kNorthWest);
        if (n && e && !b[c - s + 1]) f(kNorthEast);
        if (so && w && !b[c + s - 1]) f(kSouthWest);
        if (so && e && !b[c + s + 1]) f(kSouthEast);
    }
};

inline uint64_t Grid::count_free() const {
    uint64_t n = 0;
    for (int32_t y = 0; y < height; ++y)
        for (int32_t x = 0; x < width; ++x) n += free_at(x, y);
    return n;
}

} // namespace rsr
