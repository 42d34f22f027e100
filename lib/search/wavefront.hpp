// SPDX-License-Identifier: MIT
// A* on a 4-connected grid in waves of equal f, 64 cells a word
// (RSR_ALGORITHM_WAVEFRONT; doc/design.md, "Wavefront search", has why
// every answer is optimal).
//
// With the Manhattan distance h to the goal, a move on a 4-connected grid
// changes f = g + h by 0 (a step towards the goal) or by 2 (a step away).
// So A*'s cells fall into layers of equal f: layer k holds every cell with
// g + h = h(start) + 2k, and it is the closure, under steps towards the
// goal, of its seeds (the cells one step away from the goal beside layer
// k - 1 that no earlier layer reached). In each quadrant around the goal a
// step towards it is one of two fixed directions, so a quadrant's closure
// is one sweep over its rows towards the goal's row, each row flooded along
// itself 64 cells a word: a carry runs east, a ladder of shifts west. The
// layers stop at the goal's, and the path is walked back from the goal,
// each step onto a neighbour one less in g, which its layer says (two bits
// a cell keep the layer number mod 4).
//
// Where h is a good guess (open maps, few detours), a layer is a region
// flooded at 64 cells an instruction or two; where paths wind (a maze, 40%
// random obstacles) the layers are thin and many, a cell or two a row, and
// the search is only 1.1-1.4x faster than A*.
#pragma once

#include <cstdint>

#include "base/bitgrid.hpp"
#include "base/grid.hpp"
#include "rsr.h"
#include "search/scratch.hpp"

namespace rsr {

// Assumes a 4-connected grid, validated, free, distinct start and goal
// cells (padded indices) and bits current with grid; returns RSR_OK or
// RSR_ERR_NO_PATH (or throws std::bad_alloc at a first query that cannot
// allocate the scratch). An expansion is one layer; the cells they reach
// count as generated.
rsr_status wavefront_search(const Grid &grid, const BitGrid &bits, uint32_t start, uint32_t goal,
                            SearchScratch &scratch, SearchResult &result);
// The same search in steps (lib/query/slicing.cpp): wavefront_begin, then
// wavefront_resume with at most budget layers per call until it returns
// something other than RSR_IN_PROGRESS, with bits unchanged.
void wavefront_begin(const Grid &grid, const BitGrid &bits, uint32_t start, uint32_t goal,
                     SearchScratch &scratch);
rsr_status wavefront_resume(const Grid &grid, const BitGrid &bits, SearchScratch &scratch,
                            SearchResult &result, uint64_t budget);

} // namespace rsr
