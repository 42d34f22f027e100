// SPDX-License-Identifier: MIT
// A* over the reduced graph: retained perimeter cells joined by
// inter-rectangle grid edges and macro edges, with the start and goal
// inserted for this query only (in the scratch, never in the shared map).
#include <cstdlib>

#include "decomposition.hpp"
#include "macro_edges.hpp"
#include "search.hpp"

namespace rsr {

rsr_status rsr_search(const Grid &grid, const Decomposition &dec, bool eight,
                      RsrSearchOptions options, uint32_t start, uint32_t goal,
                      SearchScratch &scratch, SearchResult &result) {
    const int32_t gx = grid.x_of(goal), gy = grid.y_of(goal);
    const int32_t goal_rect = dec.rect_of[goal];
    if (dec.rect_of[start] == goal_rect) {
        // An empty rectangle holds a straight-line-optimal walk: no search.
        result.points.clear();
        result.points.push_back({grid.x_of(start), grid.y_of(start)});
        append_walk(grid, eight, start, goal, result.points);
        result.cost = grid_distance(gx - grid.x_of(start), gy - grid.y_of(start), eight);
        result.expanded = 0;
        result.generated = 0;
        return RSR_OK;
    }

    const int32_t *rect_of = dec.rect_of.data();
    // The costliest edge: a macro edge across the largest rectangle side to
    // side, or a goal edge (both within width + height of the map).
    const int64_t max_step = int64_t(grid.width) + int64_t(grid.height);
    return best_first_search(
        grid, eight, start, goal, max_step, scratch, result,
        [&](uint32_t u, int32_t ux, int32_t uy, double g, auto &relax) {
            const int32_t id = rect_of[u];
            // Grid moves into other rectangles, precomputed per entrance.
            for (uint32_t moves = dec.crossings[u]; moves != 0; moves &= moves - 1) {
                const int bit = __builtin_ctz(moves);
                const int32_t vx = ux + kMoveDx[bit], vy = uy + kMoveDy[bit];
                relax(grid.index(vx, vy), vx, vy, g + (bit < 4 ? 1.0 : kSqrt2));
            }
            // The goal, from every node of its rectangle; never pruned.
            if (id == goal_rect) relax(goal, gx, gy, g + grid_distance(gx - ux, gy - uy, eight));
            // Macro edges. Online pruning: a node entered from inside its
            // own rectangle only follows primary edges.
            const uint32_t parent = scratch.nodes[u].parent;
            const bool entry = u == start || rect_of[parent] != id;
            const Rect &r = dec.rects[size_t(id)];
            if (!entry && options.online_pruning) {
                // Only targets ahead of the move from the parent c: a target
                // n with d(c, n) < d(c, u) + d(u, n) is reached from c's
                // side at least as cheaply, because inside a rectangle the
                // search reaches every retained cell from every expanded one
                // at no more than their distance. Ahead is a wedge of
                // directions (the quadrant, or the half-plane, of the move);
                // its bounding box within the rectangle is a safe superset.
                const int32_t cx = grid.x_of(parent), cy = grid.y_of(parent);
                Box keep{r.x0, r.y0, r.x1, r.y1};
                if (cx < ux) keep.x0 = ux;
                if (cx > ux) keep.x1 = ux;
                if (cy < uy) keep.y0 = uy;
                if (cy > uy) keep.y1 = uy;
                for_each_macro_edge(dec, r, keep, ux, uy, eight, true, [&](int32_t x, int32_t y, bool) {
                    relax(grid.index(x, y), x, y, g + grid_distance(x - ux, y - uy, eight));
                });
                return;
            }
            // Directional pruning of an entry u, entered by a grid move
            // from p outside the rectangle: when p also moves into the
            // rectangle cell u + e next to u, every target n beyond u in
            // direction e, (n - u) . e > 0, is left to that cell. p -> (u + e)
            // -> n is then shorter than p -> u -> n, or as short with u
            // entered straight and u + e diagonally: ties go to the diagonal,
            // as in jump point search. p generated all its moves when it was
            // expanded, so u + e is on the open or closed list already.
            Box keep{r.x0, r.y0, r.x1, r.y1};
            if (u != start && options.online_pruning && eight) {
                const int32_t px = grid.x_of(parent), py = grid.y_of(parent);
                for (uint32_t moves = dec.crossings[parent]; moves != 0; moves &= moves - 1) {
                    const int bit = __builtin_ctz(moves);
                    const int32_t vx = px + kMoveDx[bit], vy = py + kMoveDy[bit];
                    if (std::abs(vx - ux) + std::abs(vy - uy) != 1) continue;
                    if (rect_of[grid.index(vx, vy)] != id) continue;
                    if (vx > ux) keep.x1 = ux;
                    if (vx < ux) keep.x0 = ux;
                    if (vy > uy) keep.y1 = uy;
                    if (vy < uy) keep.y0 = uy;
                }
            }
            for_each_macro_edge(dec, r, keep, ux, uy, eight, false, [&](int32_t x, int32_t y, bool) {
                relax(grid.index(x, y), x, y, g + grid_distance(x - ux, y - uy, eight));
            });
        });
}

} // namespace rsr
