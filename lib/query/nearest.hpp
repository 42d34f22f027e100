// SPDX-License-Identifier: MIT
// The nearest reachable goal: when a query's goal is blocked or cut off
// from its start, the optimal path to the reachable cell closest to it.
#pragma once

#include "query/find_path.hpp"

namespace rsr {

// Answers q as find_path does when its goal is reachable (partial false).
// Otherwise the goal need only be inside the map: among the cells of the
// start's component, the one with the smallest squared Euclidean distance
// to the goal, ties by the smallest path cost, then by row-major order
// (smallest y, then smallest x), and result holds the optimal path to it
// (partial true). Candidates come from rings of growing Chebyshev radius r
// around the goal (a cell on ring r is at squared distance r^2 .. 2r^2),
// scanned until r^2 exceeds the best squared distance found. The tied
// candidates' paths come from find_path, cheapest lower bound first,
// skipping those whose octile (Manhattan) distance from the start already
// exceeds the best cost found. result's counters add up every search run.
// Never throws.
rsr_status find_path_nearest(const rsr_map &map, const Query &q, SearchScratch &scratch,
                             SearchResult &result, bool &partial) noexcept;

} // namespace rsr
