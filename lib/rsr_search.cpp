// SPDX-License-Identifier: MIT
// A* over the reduced graph: retained perimeter cells joined by
// inter-rectangle grid edges and macro edges, with the start and goal
// inserted for this query only (in the scratch, never in the shared map).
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
            const bool all =
                u == start || rect_of[scratch.nodes[u].parent] != id || !options.online_pruning;
            for_each_macro_edge(dec, dec.rects[size_t(id)], ux, uy, eight, !all,
                                [&](int32_t x, int32_t y, bool) {
                                    relax(grid.index(x, y), x, y,
                                          g + grid_distance(x - ux, y - uy, eight));
                                });
        });
}

} // namespace rsr
