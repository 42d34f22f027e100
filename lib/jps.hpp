// SPDX-License-Identifier: MIT
// Online jump point search on the raw grid (doc/design.md, "Jump point search", has the rules and
// why they keep every answer optimal).
#pragma once

#include <cstdint>

#include "bitgrid.hpp"
#include "grid.hpp"
#include "rsr.h"
#include "scratch.hpp"

namespace rsr {

// Assumes validated, free, distinct start and goal cells (padded indices)
// and bits current with grid; returns RSR_OK or RSR_ERR_NO_PATH.
rsr_status jps_search(const Grid &grid, const BitGrid &bits, uint32_t start, uint32_t goal,
                      SearchScratch &scratch, SearchResult &result);

} // namespace rsr
