// SPDX-License-Identifier: MIT
#include "search/path.hpp"

#include <algorithm>
#include <cstdlib>

namespace rsr {

namespace {

// Writes the n cells (x + i sx, y + i sy), i = 0 .. n - 1, downwards from
// end (the first at end - 1) and returns the new end. In ascending order of
// address, so that the loop vectorises: a scaled map's paths run to
// thousands of cells, and writing them a cell at a time was a seventh of
// a JPS+ query there.
rsr_point *write_run(rsr_point *end, int32_t x, int32_t y, int32_t sx, int32_t sy, int32_t n) {
    rsr_point *p = end - n;
    const int32_t lx = x + (n - 1) * sx, ly = y + (n - 1) * sy; // the cell at p[0]
    for (int32_t j = 0; j < n; ++j) p[j] = rsr_point{lx - j * sx, ly - j * sy};
    return p;
}

} // namespace

rsr_point *write_walk(const Grid &grid, uint32_t child, uint32_t parent, rsr_point *end) {
    int32_t x = grid.x_of(child), y = grid.y_of(child);
    const int32_t bx = grid.x_of(parent), by = grid.y_of(parent);
    const int32_t sx = (bx > x) - (bx < x), sy = (by > y) - (by < y);
    const int32_t ax = std::abs(bx - x), ay = std::abs(by - y);
    if (grid.eight) {
        const int32_t d = std::min(ax, ay);
        end = write_run(end, x, y, sx, sy, d);
        x += d * sx;
        y += d * sy;
    }
    end = write_run(end, x, y, sx, 0, std::abs(bx - x));
    x = bx;
    return write_run(end, x, y, 0, sy, std::abs(by - y));
}

rsr_point *write_jump_link(const Grid &grid, uint32_t child, uint32_t parent, rsr_point *end) {
    const int32_t x = grid.x_of(child), y = grid.y_of(child);
    const int32_t px = grid.x_of(parent), py = grid.y_of(parent);
    const int32_t sx = (px > x) - (px < x), sy = (py > y) - (py < y);
    const int32_t ax = std::abs(px - x), ay = std::abs(py - y);
    // From the child, the straight tail first: 8-connected, the excess of
    // the longer axis; 4-connected, the whole vertical part.
    if (grid.eight) {
        const int32_t tx = ax > ay ? ax - ay : 0, ty = ay > ax ? ay - ax : 0;
        end = write_run(end, x, y, sx, 0, tx);
        end = write_run(end, x + tx * sx, y, 0, sy, ty);
        return write_run(end, x + tx * sx, y + ty * sy, sx, sy, std::min(ax, ay));
    }
    end = write_run(end, x, y, 0, sy, ay);
    return write_run(end, x, y + ay * sy, sx, 0, ax);
}

void straight_path(const Grid &grid, uint32_t start, uint32_t goal, SearchResult &result,
                   PathLinks shape) {
    const size_t cells = 1 + link_steps(grid, start, goal);
    result.points.clear();
    result.points.resize(cells);
    rsr_point *const last = result.points.data() + cells;
    rsr_point *end = shape == PathLinks::kJump ? write_jump_link(grid, goal, start, last)
                                               : write_walk(grid, goal, start, last);
    *--end = {grid.x_of(start), grid.y_of(start)};
    result.cost =
        grid.distance(grid.x_of(goal) - grid.x_of(start), grid.y_of(goal) - grid.y_of(start));
    result.expanded = 0;
    result.generated = 0;
}

} // namespace rsr
