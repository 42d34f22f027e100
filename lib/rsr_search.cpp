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

    scratch.begin(grid.cells());
    NodeRecord *nodes = scratch.nodes.data();
    const int32_t *rect_of = dec.rect_of.data();
    const uint32_t closed_stamp = scratch.closed_stamp;
    uint64_t expanded = 0, generated = 1;

    // The heuristic is computed only for a move that improves: most do not.
    auto relax = [&](uint32_t v, int32_t vx, int32_t vy, double g, uint32_t parent) {
        if (!scratch.improves(v, g)) return;
        scratch.update(v, g, grid_distance(vx - gx, vy - gy, eight), parent);
        ++generated;
    };

    scratch.update(start, 0.0, grid_distance(grid.x_of(start) - gx, grid.y_of(start) - gy, eight),
                   start);
    while (!scratch.open.empty()) {
        const uint32_t u = scratch.open.pop(nodes);
        nodes[u].stamp = closed_stamp;
        ++expanded;
        if (u == goal) {
            result.expanded = expanded;
            result.generated = generated;
            build_path(grid, eight, start, goal, scratch, result);
            return RSR_OK;
        }
        const double g = nodes[u].g;
        const int32_t ux = grid.x_of(u), uy = grid.y_of(u);
        const int32_t id = rect_of[u];

        // Grid moves into other rectangles, precomputed per entrance.
        for (uint32_t moves = dec.crossings[u]; moves != 0; moves &= moves - 1) {
            const int bit = __builtin_ctz(moves);
            const int32_t vx = ux + kMoveDx[bit], vy = uy + kMoveDy[bit];
            relax(grid.index(vx, vy), vx, vy, g + (bit < 4 ? 1.0 : kSqrt2), u);
        }

        // The goal, from every node of its rectangle; never pruned.
        if (id == goal_rect) relax(goal, gx, gy, g + grid_distance(gx - ux, gy - uy, eight), u);

        // Macro edges. Online pruning: a node entered from inside its own
        // rectangle only follows primary edges.
        const bool all = u == start || rect_of[nodes[u].parent] != id || !options.online_pruning;
        for_each_macro_edge(dec, dec.rects[size_t(id)], ux, uy, eight, !all,
                            [&](int32_t x, int32_t y, bool) {
                                relax(grid.index(x, y), x, y,
                                      g + grid_distance(x - ux, y - uy, eight), u);
                            });
    }
    result.expanded = expanded;
    result.generated = generated;
    return RSR_ERR_NO_PATH;
}

} // namespace rsr
