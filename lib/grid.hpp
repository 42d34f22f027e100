// SPDX-License-Identifier: MIT
// The raw grid: blocked bytes in a padded, row-major array.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace rsr {

constexpr double kSqrt2 = 1.4142135623730951;

// The grid carries a one-cell blocked border so that every neighbour of a
// map cell is an array element: searches never test bounds.
// Cell (x, y) lives at index (y + 1) * stride + (x + 1).
struct Grid {
    int32_t width = 0;
    int32_t height = 0;
    int32_t stride = 0; // width + 2
    std::vector<uint8_t> blocked;

    Grid() = default;
    Grid(int32_t w, int32_t h) : width(w), height(h), stride(w + 2),
        blocked(size_t(w + 2) * size_t(h + 2), 1) {}

    uint32_t index(int32_t x, int32_t y) const {
        return uint32_t(y + 1) * uint32_t(stride) + uint32_t(x + 1);
    }
    int32_t x_of(uint32_t c) const { return int32_t(c % uint32_t(stride)) - 1; }
    int32_t y_of(uint32_t c) const { return int32_t(c / uint32_t(stride)) - 1; }
    bool inside(int32_t x, int32_t y) const {
        return x >= 0 && y >= 0 && x < width && y < height;
    }
    bool free_at(int32_t x, int32_t y) const { return !blocked[index(x, y)]; }
    size_t cells() const { return blocked.size(); }
};

// Exact distance between two cells on an empty grid: octile on 8-connected
// maps, Manhattan on 4-connected ones. Also the A* heuristic.
inline double grid_distance(int32_t dx, int32_t dy, bool eight) {
    if (dx < 0) dx = -dx;
    if (dy < 0) dy = -dy;
    if (!eight) return double(dx + dy);
    int32_t lo = dx < dy ? dx : dy;
    return double(dx + dy) + (kSqrt2 - 2.0) * double(lo);
}

} // namespace rsr
