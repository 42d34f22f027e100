// SPDX-License-Identifier: MIT
// What the opaque handles hold.
#pragma once

#include <cstdint>
#include <memory>

#include "bitgrid.hpp"
#include "decomposition.hpp"
#include "grid.hpp"
#include "rsr.h"
#include "search.hpp"

struct rsr_map {
    rsr::Grid grid;
    rsr::BitGrid bits; // the grid as bit lines, for jump point search
    bool eight = true;
    bool perimeter_reduction = true;
    bool online_pruning = true;
    bool merge = true;
    uint64_t free_cells = 0;
    uint64_t preprocess_ns = 0;
    // Local repairs since the last full build: rsr_preprocess rebuilds from
    // scratch when there were any (compaction).
    uint64_t updates_since_build = 0;
    // Null until rsr_preprocess; queries then search the reduced graph.
    std::unique_ptr<rsr::Decomposition> dec;

    rsr::DecompositionOptions decomposition_options() const {
        return {eight, perimeter_reduction, merge};
    }
};

struct rsr_path {
    rsr::SearchScratch scratch;
    rsr::SearchResult result;
};

namespace rsr {
// Sets one cell and repairs the decomposition around it (lib/update.cpp).
void update_cells(rsr_map &map, int32_t x, int32_t y, int32_t width, int32_t height,
                  const uint8_t *blocked);
} // namespace rsr
