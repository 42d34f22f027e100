// SPDX-License-Identifier: MIT
// From a finished search's parent links to the cells of the path.
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "base/grid.hpp"
#include "search/scratch.hpp"

namespace rsr {

// What a parent link stands for: a grid move or a macro edge inside one
// empty rectangle (any straight-line-optimal walk will do), or a jump link
// (jump point search), legal only as the search made it: from the parent,
// diagonal steps first, then straight (8-connected), or horizontal steps
// first, then vertical (4-connected).
enum class PathLinks { kInsideRectangle, kJump };

// The grid steps of a link from a to b: a straight-line-optimal walk's.
inline size_t link_steps(const Grid &grid, uint32_t a, uint32_t b) {
    const int32_t ax = std::abs(grid.x_of(a) - grid.x_of(b)),
                  ay = std::abs(grid.y_of(a) - grid.y_of(b));
    return size_t(grid.eight ? std::max(ax, ay) : ax + ay);
}

// Writes the cells of the link parent -> child backwards below `end` (child
// at end - 1, down to the cell after parent) and returns the new end.
// write_walk walks from the child, diagonal steps first on 8-connected
// maps, staying inside the link's bounding box: legal whenever the box is
// free, as inside one rectangle of the decomposition. write_jump_link
// walks the link as the search made it.
rsr_point *write_walk(const Grid &grid, uint32_t child, uint32_t parent, rsr_point *end);
rsr_point *write_jump_link(const Grid &grid, uint32_t child, uint32_t parent, rsr_point *end);

// Fills result.points and result.cost from the parent links of a finished
// search (space: a SearchSpace), unpacking each link into grid steps. The
// links are walked twice, from goal to start: once to size the path, once
// to write it back to front, so that it is neither zeroed nor reversed,
// and result.points keeps its capacity across queries: nothing is
// allocated once it has held the longest path. (A link inside a rectangle
// is walked from the child; in the path's order that is another optimal
// walk inside the same rectangle.)
template <class Space>
void build_path(const Grid &grid, uint32_t start, uint32_t goal, const Space &space,
                SearchResult &result, PathLinks links = PathLinks::kInsideRectangle) {
    size_t cells = 1; // the start
    for (uint32_t c = goal; c != start; c = space.parent(c))
        cells += link_steps(grid, c, space.parent(c));
    result.points.clear();
    result.points.resize(cells);
    rsr_point *end = result.points.data() + cells;
    for (uint32_t c = goal; c != start; c = space.parent(c))
        end = links == PathLinks::kJump ? write_jump_link(grid, c, space.parent(c), end)
                                        : write_walk(grid, c, space.parent(c), end);
    *--end = {grid.x_of(start), grid.y_of(start)};
    result.cost = space.g(goal);
}

// The answer when a straight-line-optimal walk from start to goal is free
// (as when they share an empty rectangle), no search: the walk shaped as
// `shape` says, kInsideRectangle the one write_walk takes from the goal,
// kJump a jump link's from the start.
void straight_path(const Grid &grid, uint32_t start, uint32_t goal, SearchResult &result,
                   PathLinks shape = PathLinks::kInsideRectangle);

} // namespace rsr
