// SPDX-License-Identifier: MIT
// Plain A* on the raw grid: the baseline every other search must beat.
#pragma once

#include <cstdint>

#include "base/grid.hpp"
#include "rsr.h"
#include "search/scratch.hpp"

namespace rsr {

// Assumes validated, free, distinct start and goal cells (padded indices);
// returns RSR_OK or RSR_ERR_NO_PATH.
rsr_status astar_search(const Grid &grid, uint32_t start, uint32_t goal, SearchScratch &scratch,
                        SearchResult &result);

// The same search in steps (lib/query/slicing.cpp): astar_begin, then
// astar_resume with at most budget expansions per call until it returns
// something other than RSR_IN_PROGRESS.
void astar_begin(const Grid &grid, uint32_t start, uint32_t goal, SearchScratch &scratch);
rsr_status astar_resume(const Grid &grid, SearchScratch &scratch, SearchResult &result,
                        uint64_t budget);

} // namespace rsr
