// SPDX-License-Identifier: MIT
// The A* loop every search shares. A search supplies only its expansion.
#pragma once

#include <cstdint>
#include <type_traits>

#include "grid.hpp"
#include "path.hpp"
#include "rsr.h"
#include "scratch.hpp"

namespace rsr {

// Pops the best open cell, stops at the goal (filling result), and
// otherwise calls expand(u, ux, uy, g, parent, relax), which generates
// successors through relax(v, vx, vy, g_v). Records is the table that holds
// the search's records (PagedRecords or HashedRecords, see scratch.hpp). The
// heuristic is computed only for a move that improves on what is known: most do not. On 4-connected maps (integer
// f) the open list is the bucket queue; max_step bounds any one edge's cost
// there. links says how to unpack the parent links into the path. kEight
// is grid.eight (see by_neighbourhood). Returns RSR_OK or
// RSR_ERR_NO_PATH.
template <bool kEight, class Records, class Expand>
rsr_status best_first_search(const Grid &grid, uint32_t start, uint32_t goal, int64_t max_step,
                             SearchScratch &scratch, SearchResult &result, Expand &&expand,
                             PathLinks links = PathLinks::kInsideRectangle) {
    // 4-connected costs and heuristics are integers: the bucket queue.
    constexpr bool kIntegerF = !kEight;
    SearchSpace<Records> space(scratch, grid.cells());
    const int32_t gx = grid.x_of(goal), gy = grid.y_of(goal);
    uint64_t expanded = 0, generated = 1;
    uint32_t u = start;
    auto relax = [&](uint32_t v, int32_t vx, int32_t vy, double g) {
        NodeRecord &r = space.record(v);
        if (!space.improves(r, g)) return;
        space.template update<kIntegerF>(r, v, g, grid_distance(vx - gx, vy - gy, kEight), u);
        ++generated;
    };
    const double h0 = grid_distance(grid.x_of(start) - gx, grid.y_of(start) - gy, kEight);
    if (kIntegerF) scratch.buckets.start(int64_t(h0), 2 * max_step);
    space.template update<kIntegerF>(space.record(start), start, 0.0, h0, start);
    rsr_status status = RSR_ERR_NO_PATH;
    while (kIntegerF ? !scratch.buckets.empty() : !scratch.open.empty()) {
        NodeRecord *r = space.template pop<kIntegerF>(u);
        if (!r) continue; // a stale bucket entry
        space.close(*r);
        ++expanded;
        if (u == goal) {
            status = RSR_OK;
            break;
        }
        expand(u, grid.x_of(u), grid.y_of(u), r->g, r->parent, relax);
    }
    result.expanded = expanded;
    result.generated = generated;
    if (status == RSR_OK) build_path(grid, start, goal, space, result, links);
    return status;
}

// Calls f(std::true_type{}) on 8-connected grids, f(std::false_type{}) on
// 4-connected ones: a search instantiates its expansion per neighbourhood,
// so the neighbourhood's tests fold away in the inner loops.
template <class F>
decltype(auto) by_neighbourhood(const Grid &grid, F &&f) {
    return grid.eight ? f(std::true_type{}) : f(std::false_type{});
}

} // namespace rsr
