// SPDX-License-Identifier: MIT
// From a finished search's parent links to the cells of the path.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "grid.hpp"
#include "scratch.hpp"

namespace rsr {

// Appends the cells of a straight-line-optimal walk from a to b that stays
// inside their bounding box (diagonal steps first on 8-connected maps),
// excluding a, including b. Legal whenever the box is free, as inside one
// rectangle of the decomposition.
void append_walk(const Grid &grid, uint32_t a, uint32_t b, std::vector<rsr_point> &points);

// What a parent link stands for: a grid move or a macro edge inside one
// empty rectangle (any straight-line-optimal walk will do), or a jump link
// (jump point search), legal only as the search made it: from the parent,
// diagonal steps first, then straight (8-connected), or horizontal steps
// first, then vertical (4-connected).
enum class PathLinks { kInsideRectangle, kJump };

// Appends the cells of the jump link parent -> child walked backwards, from
// child to parent (excluding child, including parent): the straight
// (vertical) part first.
void append_jump_link(const Grid &grid, uint32_t child, uint32_t parent,
                      std::vector<rsr_point> &points);

// Fills result.points and result.cost from the parent links of a finished
// search (space: a SearchSpace), unpacking each link into grid steps.
// Walks from goal to start, then reverses: result.points keeps its capacity
// across queries, so nothing is allocated once it has held the longest path.
// (Each link inside a rectangle is walked child to parent; reversed, that is
// another optimal walk inside the same rectangle. A jump link is walked as
// the search made it.)
template <class Space>
void build_path(const Grid &grid, uint32_t start, uint32_t goal, const Space &space,
                SearchResult &result, PathLinks links = PathLinks::kInsideRectangle) {
    result.points.clear();
    result.points.push_back({grid.x_of(goal), grid.y_of(goal)});
    for (uint32_t c = goal; c != start; c = space.parent(c)) {
        if (links == PathLinks::kJump) append_jump_link(grid, c, space.parent(c), result.points);
        else append_walk(grid, c, space.parent(c), result.points);
    }
    std::reverse(result.points.begin(), result.points.end());
    result.cost = space.g(goal);
}

// The answer when start and goal share an empty rectangle (or are one
// cell): the straight-line-optimal walk, no search.
void straight_path(const Grid &grid, uint32_t start, uint32_t goal, SearchResult &result);

} // namespace rsr
