// SPDX-License-Identifier: MIT
// What a search reads of a map: the grid and the structures built on it.
// A map hands out its own (rsr_map::search_view); the probes that choose
// its default search pass ones built aside, not yet installed.
#pragma once

#include "base/bitgrid.hpp"
#include "base/grid.hpp"
#include "structures/blocks.hpp"
#include "structures/decomposition.hpp"
#include "structures/landmarks.hpp"
#include "structures/run_ends.hpp"

namespace rsr {

// Each structure may be unbuilt: a search checks what it needs
// (lib/search/searches.hpp says which).
struct SearchView {
    const Grid &grid;
    const BitGrid &bits;      // current with grid
    const Decomposition *dec; // nullptr until rsr_preprocess
    const RunEnds &run_ends;
    const BlockTree &blocks; // dec's block tree
    const Landmarks &landmarks;
    bool online_pruning = true; // RSR_OPTION_ONLINE_PRUNING, read by RSR
    // Whether a search pruned by the block tree steers by the corridor's
    // bound where the tree steers (the probes try it without).
    bool steer = true;

    // The decomposition with its rectangles, or nullptr.
    const Decomposition *rectangles() const { return dec && dec->built() ? dec : nullptr; }
};

} // namespace rsr
