// SPDX-License-Identifier: MIT
#include "path.hpp"

#include <algorithm>
#include <cstdlib>

namespace rsr {

rsr_point *write_walk(const Grid &grid, uint32_t child, uint32_t parent, rsr_point *end) {
    int32_t x = grid.x_of(child), y = grid.y_of(child);
    const int32_t bx = grid.x_of(parent), by = grid.y_of(parent);
    const int32_t sx = (bx > x) - (bx < x), sy = (by > y) - (by < y);
    if (grid.eight)
        for (; x != bx && y != by; x += sx, y += sy) *--end = {x, y};
    for (; x != bx; x += sx) *--end = {x, y};
    for (; y != by; y += sy) *--end = {x, y};
    return end;
}

rsr_point *write_jump_link(const Grid &grid, uint32_t child, uint32_t parent, rsr_point *end) {
    int32_t x = grid.x_of(child), y = grid.y_of(child);
    const int32_t px = grid.x_of(parent), py = grid.y_of(parent);
    const int32_t sx = (px > x) - (px < x), sy = (py > y) - (py < y);
    int32_t ax = std::abs(px - x), ay = std::abs(py - y);
    // From the child, the straight tail first: 8-connected, the excess of
    // the longer axis; 4-connected, the whole vertical part.
    if (grid.eight) {
        for (; ax > ay; --ax, x += sx) *--end = {x, y};
        for (; ay > ax; --ay, y += sy) *--end = {x, y};
        for (; ax > 0; --ax, x += sx, y += sy) *--end = {x, y};
        return end;
    }
    for (; ay > 0; --ay, y += sy) *--end = {x, y};
    for (; ax > 0; --ax, x += sx) *--end = {x, y};
    return end;
}

void straight_path(const Grid &grid, uint32_t start, uint32_t goal, SearchResult &result) {
    const size_t cells = 1 + link_steps(grid, start, goal);
    result.points.clear();
    result.points.resize(cells);
    rsr_point *end = write_walk(grid, goal, start, result.points.data() + cells);
    *--end = {grid.x_of(start), grid.y_of(start)};
    result.cost = grid.distance(grid.x_of(goal) - grid.x_of(start), grid.y_of(goal) - grid.y_of(start));
    result.expanded = 0;
    result.generated = 0;
}

} // namespace rsr
