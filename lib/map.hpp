// SPDX-License-Identifier: MIT
// The map behind an rsr_map handle: the grid and what librsr builds on it,
// with everything that changes them (lib/map.cpp). Copying an rsr_map
// copies all of it.
#pragma once

#include <cstdint>
#include <optional>

#include "components.hpp"
#include "decomposition.hpp"
#include "grid.hpp"
#include "rsr.h"

namespace rsr {

// The per-map switches of rsr_option.
struct MapOptions {
    bool perimeter_reduction = true;
    bool online_pruning = true;
    bool merge = true;
};

} // namespace rsr

struct rsr_map {
    rsr::Grid grid; // with its neighbourhood
    rsr::MapOptions options;
    uint64_t free_cells = 0;
    uint64_t preprocess_ns = 0;
    // Local repairs since the last full build: rsr_preprocess rebuilds from
    // scratch when there were any (compaction).
    uint64_t updates_since_build = 0;
    // Empty until rsr_preprocess; queries then search the reduced graph.
    std::optional<rsr::Decomposition> dec;
    // Connected components of the free cells (lib/components.hpp).
    rsr::Components components;
    // Changes whenever anything a search reads changes (cells, structures,
    // options); unique across maps, so a copy shares it until either
    // changes. A time-sliced search checks it between steps.
    uint64_t version;

    explicit rsr_map(rsr::Grid g);

    // Builds the decomposition, or rebuilds it after updates; a no-op on a
    // map already built and unchanged. On failure (it may throw) the map is
    // as it was.
    void preprocess();

    // The option's slot, nullptr for a key rsr_option does not have.
    bool *option(int key);
    const bool *option(int key) const { return const_cast<rsr_map *>(this)->option(key); }
    // Sets a known option. One the decomposition depends on rebuilds it
    // first, so a failure (it may throw) leaves option and map as they were.
    void set_option(int key, bool value);

    // Sets a width x height block of cells at (x, y), inside the map, from
    // row-major bytes (nonzero = blocked), and repairs what depends on them.
    // Everything is allocated before anything changes, so a failure (it
    // may throw) leaves the map exactly as it was.
    void update(int32_t x, int32_t y, int32_t width, int32_t height, const uint8_t *blocked);

    // Bytes held: the grid and everything built on it.
    uint64_t memory_bytes() const;

private:
    rsr::DecompositionOptions decomposition_options() const {
        return {options.perimeter_reduction, options.merge};
    }
    // Builds a decomposition with opts aside, then puts it in place.
    void rebuild(rsr::DecompositionOptions opts);
};
