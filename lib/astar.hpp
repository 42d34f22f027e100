// SPDX-License-Identifier: MIT
// Plain A* on the raw grid: the baseline every other search must beat.
#pragma once

#include <cstdint>

#include "grid.hpp"
#include "rsr.h"
#include "scratch.hpp"

namespace rsr {

// Assumes validated, free, distinct start and goal cells (padded indices);
// returns RSR_OK or RSR_ERR_NO_PATH.
rsr_status astar_search(const Grid &grid, uint32_t start, uint32_t goal, SearchScratch &scratch,
                        SearchResult &result);

} // namespace rsr
