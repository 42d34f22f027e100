// SPDX-License-Identifier: MIT
#include "path.hpp"

#include <algorithm>
#include <cstdlib>

namespace rsr {

void append_walk(const Grid &grid, uint32_t a, uint32_t b, std::vector<rsr_point> &points) {
    int32_t x = grid.x_of(a), y = grid.y_of(a);
    const int32_t bx = grid.x_of(b), by = grid.y_of(b);
    const int32_t sx = bx > x ? 1 : (bx < x ? -1 : 0);
    const int32_t sy = by > y ? 1 : (by < y ? -1 : 0);
    if (grid.eight) {
        while (x != bx && y != by) {
            x += sx;
            y += sy;
            points.push_back({x, y});
        }
    }
    while (x != bx) {
        x += sx;
        points.push_back({x, y});
    }
    while (y != by) {
        y += sy;
        points.push_back({x, y});
    }
}

void append_jump_link(const Grid &grid, uint32_t child, uint32_t parent,
                      std::vector<rsr_point> &points) {
    int32_t x = grid.x_of(child), y = grid.y_of(child);
    const int32_t px = grid.x_of(parent), py = grid.y_of(parent);
    const int32_t sx = (px > x) - (px < x), sy = (py > y) - (py < y);
    int32_t ax = std::abs(px - x), ay = std::abs(py - y);
    // Sized once, then written: links are long, and a push_back a cell
    // was a quarter of a short jump point search.
    const size_t at = points.size();
    points.resize(at + size_t(grid.eight ? std::max(ax, ay) : ax + ay));
    rsr_point *p = points.data() + at;
    // The straight tail first: 8-connected, the excess of the longer axis;
    // 4-connected, the whole vertical part.
    if (grid.eight) {
        for (; ax > ay; --ax) *p++ = {x += sx, y};
        for (; ay > ax; --ay) *p++ = {x, y += sy};
        for (; ax > 0; --ax) *p++ = {x += sx, y += sy};
        return;
    }
    for (; ay > 0; --ay) *p++ = {x, y += sy};
    for (; ax > 0; --ax) *p++ = {x += sx, y};
}

void straight_path(const Grid &grid, uint32_t start, uint32_t goal, SearchResult &result) {
    result.points.clear();
    result.points.push_back({grid.x_of(start), grid.y_of(start)});
    append_walk(grid, start, goal, result.points);
    result.cost = grid.distance(grid.x_of(goal) - grid.x_of(start), grid.y_of(goal) - grid.y_of(start));
    result.expanded = 0;
    result.generated = 0;
}

} // namespace rsr
