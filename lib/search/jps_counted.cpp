// SPDX-License-Identifier: MIT
// The jump searches' counting instances, for the probes that choose a
// map's default (lib/map/probes.cpp): a file of their own, so that the
// queries' instances (lib/search/jps_search.cpp) compile as without them.
#include "search/jps_loop.hpp"

namespace rsr {

rsr_status jps_resume_counted(const Grid &grid, const BitGrid &bits, const RunEnds *ends,
                              SearchScratch &scratch, SearchResult &result, uint64_t budget,
                              const BlockPruning *prune) {
    return jump::jps_resume_dispatch<true>(grid, bits, ends, scratch, result, budget, prune);
}

} // namespace rsr
