// SPDX-License-Identifier: MIT
#include "path.hpp"

#include <algorithm>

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

// Walks parent links from goal to start, unpacking each link into grid
// steps, then reverses: result.points keeps its capacity across queries, so
// nothing is allocated once it has held the longest path. (Each link is
// walked child to parent; reversed, that is another optimal walk inside the
// same rectangle.)
void build_path(const Grid &grid, uint32_t start, uint32_t goal, const SearchScratch &scratch,
                SearchResult &result) {
    result.points.clear();
    result.points.push_back({grid.x_of(goal), grid.y_of(goal)});
    for (uint32_t c = goal; c != start; c = scratch.nodes[c].parent)
        append_walk(grid, c, scratch.nodes[c].parent, result.points);
    std::reverse(result.points.begin(), result.points.end());
    result.cost = scratch.nodes[goal].g;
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
