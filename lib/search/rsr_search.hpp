// SPDX-License-Identifier: MIT
// RSR: A* over the reduced graph of a decomposition.
#pragma once

#include <cstdint>

#include "base/bitgrid.hpp"
#include "structures/decomposition.hpp"
#include "base/grid.hpp"
#include "rsr.h"
#include "search/scratch.hpp"

namespace rsr {

struct RsrSearchOptions {
    bool online_pruning;
};

// Retained perimeter cells joined by grid edges between rectangles and
// macro edges inside them, with the start and goal inserted for this query
// only (in the scratch, never in the shared map). Assumes validated, free,
// distinct start and goal cells (padded indices); returns RSR_OK or
// RSR_ERR_NO_PATH. `bits` is the grid's bit lines, which say which cells
// are retained (lib/structures/retained.hpp).
rsr_status rsr_search(const Grid &grid, const BitGrid &bits, const Decomposition &dec,
                      RsrSearchOptions options, uint32_t start, uint32_t goal,
                      SearchScratch &scratch, SearchResult &result);

// The same search in steps (lib/query/slicing.cpp). rsr_search_begin returns
// RSR_OK when it answered at once (start and goal in one rectangle: the
// result holds the path), else RSR_IN_PROGRESS; then rsr_search_resume
// with at most budget expansions per call, on the unchanged map, until it
// returns something other than RSR_IN_PROGRESS.
rsr_status rsr_search_begin(const Grid &grid, const Decomposition &dec, uint32_t start,
                            uint32_t goal, SearchScratch &scratch, SearchResult &result);
rsr_status rsr_search_resume(const Grid &grid, const BitGrid &bits, const Decomposition &dec,
                             RsrSearchOptions options, SearchScratch &scratch, SearchResult &result,
                             uint64_t budget);

} // namespace rsr
