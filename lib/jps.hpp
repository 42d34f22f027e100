// SPDX-License-Identifier: MIT
// Online jump point search on the raw grid (doc/jps.md has the rules and
// why they keep every answer optimal).
#pragma once

#include <cstdint>
#include <vector>

#include "bitgrid.hpp"
#include "grid.hpp"
#include "rsr.h"
#include "search.hpp"

namespace rsr {

// Assumes validated, free, distinct start and goal cells (padded indices)
// and bits current with grid; returns RSR_OK or RSR_ERR_NO_PATH.
rsr_status jps_search(const Grid &grid, const BitGrid &bits, bool eight, uint32_t start,
                      uint32_t goal, SearchScratch &scratch, SearchResult &result);

// Appends the cells of the jump link parent -> child walked backwards, from
// child to parent (excluding child, including parent). A jump link is legal
// forwards only: diagonal steps first, then straight (8-connected), or
// horizontal steps first, then vertical (4-connected); so walked backwards,
// the straight (vertical) part comes first.
void append_jump_link(const Grid &grid, bool eight, uint32_t child, uint32_t parent,
                      std::vector<rsr_point> &points);

} // namespace rsr
