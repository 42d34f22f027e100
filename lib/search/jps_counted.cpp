// SPDX-License-Identifier: MIT
// The jump searches' counting instances, for the probes that choose a
// map's default (lib/map/probes.cpp): a file of their own, so that the
// queries' instances (lib/search/jps_search.cpp) compile as without them.
#include "search/jps_loop.hpp"

namespace rsr {

using jump::jps_resume_with;

rsr_status jps_resume_counted(const Grid &grid, const BitGrid &bits, const RunEnds *ends,
                              SearchScratch &scratch, SearchResult &result, uint64_t budget,
                              const BlockPruning *prune) {
    constexpr bool K = true;
    if (ends && prune) {
        // Without waypoints the bound is the grid distance: the plain
        // heuristic, without the lookups; likewise without landmarks that
        // reach the goal.
        const bool waypoints = scratch.corridor.waypoints() != 0;
        if (prune->landmarks && scratch.landmarks.n > 0)
            return waypoints ? jps_resume_with<true, true, true, true, K>(grid, bits, ends, scratch,
                                                                          result, budget, prune)
                             : jps_resume_with<true, true, false, true, K>(
                                   grid, bits, ends, scratch, result, budget, prune);
        return waypoints ? jps_resume_with<true, true, true, false, K>(grid, bits, ends, scratch,
                                                                       result, budget, prune)
                         : jps_resume_with<true, true, false, false, K>(grid, bits, ends, scratch,
                                                                        result, budget, prune);
    }
    return ends ? jps_resume_with<true, false, false, false, K>(grid, bits, ends, scratch, result,
                                                                budget)
                : jps_resume_with<false, false, false, false, K>(grid, bits, nullptr, scratch,
                                                                 result, budget);
}

} // namespace rsr
