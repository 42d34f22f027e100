// SPDX-License-Identifier: MIT
// The nearest reachable goal: when a query's goal is blocked or cut off
// from its start, the optimal path to the reachable cell closest to it.
#pragma once

#include "map/map.hpp"
#include "query/query.hpp"

namespace rsr {

// Checks a nearest query q on map as find_path checks a query from its
// start to itself (the algorithm, the agent size, the start, what the
// search requires), and its goal inside the map. When the goal is
// reachable, sets direct: q is then answered as a plain query. Otherwise
// fills run with the candidates: among the cells of the start's component
// (on the agent size's view), those with the smallest squared Euclidean
// distance to the goal, found on rings of growing Chebyshev radius r
// around it (a cell on ring r is at squared distance r^2 .. 2r^2) until
// r^2 exceeds the best distance found, cheapest lower bound first. Their
// searches then run in turn (NearestRun::next_goal skips those whose bound
// already exceeds the best cost found), and the winner is the cheapest,
// ties by row-major order (smallest y, then smallest x). Returns RSR_OK or
// the failure (message in rsr_last_error()). May throw bad_alloc.
rsr_status plan_nearest(const rsr_map &map, const Query &q, NearestRun &run, bool &direct);

} // namespace rsr
