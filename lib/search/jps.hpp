// SPDX-License-Identifier: MIT
// Online jump point search on the raw grid (doc/design.md, "Jump point search", has the rules and
// why they keep every answer optimal).
#pragma once

#include <cstdint>

#include "base/bitgrid.hpp"
#include "structures/blocks.hpp"
#include "structures/decomposition.hpp"
#include "base/grid.hpp"
#include "structures/landmarks.hpp"
#include "rsr.h"
#include "structures/run_ends.hpp"
#include "search/scratch.hpp"

namespace rsr {

// What a jump search pruned by the block tree reads besides the grid: the
// decomposition (a node's rectangle) and its block tree, both current.
struct BlockPruning {
    const Decomposition *dec;
    const BlockTree *tree;
    bool steer = true; // by the corridor's bound, where the tree is steering
    // Landmarks whose differential heuristic bounds the distance left too
    // (RSR_ALGORITHM_JPS_LANDMARKS), or nullptr.
    const Landmarks *landmarks = nullptr;
};

// Assumes validated, free, distinct start and goal cells (padded indices)
// and bits current with grid; returns RSR_OK or RSR_ERR_NO_PATH. With ends
// (current with grid too) it skips the scans of runs known to die: the
// same search, the same answer, fewer reads (RSR_ALGORITHM_JPS_PLUS). With
// ends and prune (RSR_ALGORITHM_JPS_PRUNED) it also generates no node in a
// rectangle the block tree rules out between start and goal: an optimal
// answer from fewer expansions.
rsr_status jps_search(const Grid &grid, const BitGrid &bits, const RunEnds *ends, uint32_t start,
                      uint32_t goal, SearchScratch &scratch, SearchResult &result,
                      const BlockPruning *prune = nullptr);

// The same search in steps (lib/query/slicing.cpp): jps_begin, then, while it
// or the last call returned RSR_IN_PROGRESS, jps_resume with at most budget
// expansions per call, with bits unchanged. jps_begin answers at once
// (RSR_OK, the path in result, no expansion) when a walk as short as on an
// empty grid is free. A pruned search passes prune to both (jps_begin
// finds the corridor, jps_resume reads it from scratch).
rsr_status jps_begin(const Grid &grid, const BitGrid &bits, const RunEnds *ends, uint32_t start,
                     uint32_t goal, SearchScratch &scratch, SearchResult &result,
                     const BlockPruning *prune = nullptr);
rsr_status jps_resume(const Grid &grid, const BitGrid &bits, const RunEnds *ends,
                      SearchScratch &scratch, SearchResult &result, uint64_t budget,
                      const BlockPruning *prune = nullptr);

} // namespace rsr
