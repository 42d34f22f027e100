// SPDX-License-Identifier: MIT
// RSR: A* over the reduced graph of a decomposition.
#pragma once

#include <cstdint>

#include "decomposition.hpp"
#include "grid.hpp"
#include "rsr.h"
#include "scratch.hpp"

namespace rsr {

struct RsrSearchOptions {
    bool online_pruning;
};

// Retained perimeter cells joined by grid edges between rectangles and
// macro edges inside them, with the start and goal inserted for this query
// only (in the scratch, never in the shared map). Assumes validated, free,
// distinct start and goal cells (padded indices); returns RSR_OK or
// RSR_ERR_NO_PATH.
rsr_status rsr_search(const Grid &grid, const Decomposition &dec, RsrSearchOptions options,
                      uint32_t start, uint32_t goal, SearchScratch &scratch, SearchResult &result);

} // namespace rsr
