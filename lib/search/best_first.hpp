// SPDX-License-Identifier: MIT
// The A* loop every search shares. A search supplies only its expansion.
#pragma once

#include <cstdint>
#include <ctime>
#include <type_traits>
#include <utility>

#include "base/grid.hpp"
#include "search/path.hpp"
#include "rsr.h"
#include "search/scratch.hpp"

namespace rsr {

// No limit on the expansions of a step: a one-shot search.
constexpr uint64_t kUnlimited = UINT64_MAX;

// A step with a deadline (SearchScratch::deadline_ns) reads the clock once
// every this many expansions, so that the clock costs little next to them.
constexpr uint64_t kClockEvery = 32;

// CLOCK_MONOTONIC in ns: what step deadlines are measured on.
inline uint64_t monotonic_ns() {
    timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return uint64_t(ts.tv_sec) * 1000000000u + uint64_t(ts.tv_nsec);
}

// Starts a search from start to goal in scratch, through the record table
// Records (PagedRecords or HashedRecords, see scratch.hpp): the stamps
// advance and the open list holds the start. On 4-connected maps (integer
// f) the open list is the bucket queue; max_step bounds any one edge's
// cost there. kEight is grid.eight (see by_neighbourhood). h0 is the
// start's heuristic when the search's is not the grid distance (below 0:
// it is).
template <bool kEight, class Records>
void best_first_begin(const Grid &grid, uint32_t start, uint32_t goal, int64_t max_step,
                      SearchScratch &scratch, double h0 = -1) {
    constexpr bool kIntegerF = !kEight;
    SearchSpace<Records> space(scratch, grid.cells());
    scratch.start = start;
    scratch.goal = goal;
    scratch.expanded = 0;
    scratch.generated = 1;
    if (h0 < 0)
        h0 = grid_distance(grid.x_of(start) - grid.x_of(goal), grid.y_of(start) - grid.y_of(goal),
                           kEight);
    if (kIntegerF) scratch.buckets.start(int64_t(h0), 2 * max_step);
    space.template update<kIntegerF>(space.record(start), start, 0.0, h0, start);
}

// The loop of best_first_resume; kBudgeted is false for a one-shot search,
// whose loop then has no budget test.
template <bool kEight, class Records, bool kBudgeted, class Expand>
rsr_status best_first_loop(const Grid &grid, SearchScratch &scratch, SearchResult &result,
                           uint64_t budget, Expand &expand, PathLinks links) {
    constexpr bool kIntegerF = !kEight;
    SearchSpace<Records> space(scratch, ResumeSearch{});
    const uint32_t goal = scratch.goal;
    const int32_t gx = grid.x_of(goal), gy = grid.y_of(goal);
    uint64_t expanded = scratch.expanded, generated = scratch.generated;
    const uint64_t limit = budget >= kUnlimited - expanded ? kUnlimited : expanded + budget;
    const uint64_t deadline = scratch.deadline_ns; // 0: none
    uint64_t next_clock = expanded + kClockEvery;
    uint32_t u = scratch.start;
    // relax(v, vx, vy, g), or relax(v, vx, vy, g, h) with h() the search's
    // own heuristic at v (consistent, and 0 at the goal).
    auto relax = [&](uint32_t v, int32_t vx, int32_t vy, double g, auto &&...h) {
        NodeRecord &r = space.record(v);
        if (!space.improves(r, g)) return;
        double hv;
        if constexpr (sizeof...(h) == 0) hv = grid_distance(vx - gx, vy - gy, kEight);
        else (void)vx, (void)vy, hv = (h(), ...);
        space.template update<kIntegerF>(r, v, g, hv, u);
        ++generated;
    };
    rsr_status status = RSR_ERR_NO_PATH;
    while (kIntegerF ? !scratch.buckets.empty() : !scratch.open.empty()) {
        if (kBudgeted && expanded == limit) {
            status = RSR_IN_PROGRESS;
            break;
        }
        if (kBudgeted && deadline && expanded == next_clock) {
            if (monotonic_ns() >= deadline) {
                status = RSR_IN_PROGRESS;
                break;
            }
            next_clock += kClockEvery;
        }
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
    scratch.expanded = result.expanded = expanded;
    scratch.generated = result.generated = generated;
    if (status == RSR_OK) build_path(grid, scratch.start, goal, space, result, links);
    return status;
}

// Runs the search begun in scratch (same Records) for at most budget more
// expansions (and, when scratch.deadline_ns is set and budget is not
// kUnlimited, until the clock passes it, read every kClockEvery): pops the best open cell, stops at
// the goal (filling result), and otherwise calls expand(u, ux, uy, g, parent, relax), which
// generates successors through relax(v, vx, vy, g_v). The heuristic is computed only for a move
// that improves on what is known: most do not. All the loop's state lives in scratch (its
// SearchSpace attaches without advancing the stamps), so a later call resumes exactly where this
// one stopped, and a one-shot search is one call with kUnlimited. links says how to unpack the
// parent links into the path. Returns RSR_OK, RSR_ERR_NO_PATH, or RSR_IN_PROGRESS when the budget
// ran out first.
template <bool kEight, class Records, class Expand>
rsr_status best_first_resume(const Grid &grid, SearchScratch &scratch, SearchResult &result,
                             uint64_t budget, Expand &&expand,
                             PathLinks links = PathLinks::kInsideRectangle) {
    return budget == kUnlimited ? best_first_loop<kEight, Records, false>(grid, scratch, result,
                                                                          budget, expand, links)
                                : best_first_loop<kEight, Records, true>(grid, scratch, result,
                                                                         budget, expand, links);
}

// A whole search at once: begin, then resume without a budget. Searches
// that also run time-sliced (lib/query/slicing.cpp) call the two halves apart.
template <bool kEight, class Records, class Expand>
rsr_status best_first_search(const Grid &grid, uint32_t start, uint32_t goal, int64_t max_step,
                             SearchScratch &scratch, SearchResult &result, Expand &&expand,
                             PathLinks links = PathLinks::kInsideRectangle) {
    best_first_begin<kEight, Records>(grid, start, goal, max_step, scratch);
    return best_first_resume<kEight, Records>(grid, scratch, result, kUnlimited,
                                              std::forward<Expand>(expand), links);
}

// Calls f(std::true_type{}) on 8-connected grids, f(std::false_type{}) on
// 4-connected ones: a search instantiates its expansion per neighbourhood,
// so the neighbourhood's tests fold away in the inner loops.
template <class F>
decltype(auto) by_neighbourhood(const Grid &grid, F &&f) {
    return grid.eight ? f(std::true_type{}) : f(std::false_type{});
}

} // namespace rsr
