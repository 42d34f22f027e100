// SPDX-License-Identifier: MIT
// What a map does: construction, preprocessing, options, updates.
#include "map.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <vector>

using rsr::Decomposition;
using rsr::Rect;

namespace {

uint64_t next_version() {
    static std::atomic<uint64_t> counter{0};
    return counter.fetch_add(1, std::memory_order_relaxed) + 1;
}

} // namespace

rsr_map::rsr_map(rsr::Grid g)
    : grid(std::move(g)), free_cells(grid.count_free()), version(next_version()) {
    components.build(grid);
}

void rsr_map::rebuild(rsr::DecompositionOptions opts) {
    const auto t0 = std::chrono::steady_clock::now();
    Decomposition fresh;
    fresh.build(grid, opts);
    dec = std::move(fresh);
    version = next_version();
    updates_since_build = 0;
    preprocess_ns = uint64_t(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                 std::chrono::steady_clock::now() - t0)
                                 .count());
}

void rsr_map::preprocess() {
    // Updates keep the structures current; after any, a second call
    // rebuilds from scratch to undo the drift of local repairs.
    if (dec && updates_since_build == 0) return;
    rebuild(decomposition_options());
}

bool *rsr_map::option(int key) {
    switch (key) {
    case RSR_OPTION_PERIMETER_REDUCTION: return &options.perimeter_reduction;
    case RSR_OPTION_ONLINE_PRUNING: return &options.online_pruning;
    case RSR_OPTION_MERGE_RECTANGLES: return &options.merge;
    }
    return nullptr;
}

void rsr_map::set_option(int key, bool value) {
    bool *slot = option(key);
    if (*slot == value) return;
    if (key != RSR_OPTION_ONLINE_PRUNING && dec) {
        // The decomposition depends on this option.
        rsr::DecompositionOptions opts = decomposition_options();
        (key == RSR_OPTION_PERIMETER_REDUCTION ? opts.perimeter_reduction : opts.merge) = value;
        rebuild(opts);
    }
    *slot = value;
    version = next_version();
}

namespace {

// Every rectangle within this many cells of a changed cell is rebuilt: the
// margin lets the repair re-merge what a change split, which bounds the
// drift from a fresh decomposition (doc/dynamic.md has the measurements).
constexpr int32_t kRepairMargin = 4;

} // namespace

void rsr_map::update(int32_t x, int32_t y, int32_t width, int32_t height, const uint8_t *blocked) {
    Decomposition *d = dec ? &*dec : nullptr;

    // Plan: which cells change, which rectangles go, the box to cover.
    std::vector<uint32_t> changed;
    std::vector<int32_t> doomed;
    for (int32_t j = 0; j < height; ++j)
        for (int32_t i = 0; i < width; ++i) {
            const uint8_t want = blocked[size_t(j) * size_t(width) + size_t(i)] ? 1 : 0;
            const uint32_t c = grid.index(x + i, y + j);
            if (grid.blocked[c] == want) continue;
            changed.push_back(c);
            if (!d) continue;
            const Rect near = grid.clip(Rect{x + i, y + j, x + i, y + j}.grown(kRepairMargin));
            for (int32_t yy = near.y0; yy <= near.y1; ++yy)
                for (int32_t xx = near.x0; xx <= near.x1; ++xx) {
                    const int32_t id = d->rect_of[grid.index(xx, yy)];
                    if (id >= 0) doomed.push_back(id);
                }
        }
    if (changed.empty()) return;
    std::sort(doomed.begin(), doomed.end());
    doomed.erase(std::unique(doomed.begin(), doomed.end()), doomed.end());
    Rect box{x, y, x + width - 1, y + height - 1};
    for (int32_t id : doomed) box = hull(box, d->rects[size_t(id)]);
    rsr::CoverScratch scratch;
    if (d) d->prepare_repair(box, scratch);

    // Apply: from here on nothing allocates or throws.
    for (uint32_t c : changed) {
        grid.blocked[c] ^= 1;
        free_cells += grid.blocked[c] ? uint64_t(-1) : 1;
    }
    version = next_version();
    components.after_update(grid, changed);
    if (!d) return;
    for (int32_t id : doomed) d->remove_rect(grid, id);
    d->repair(grid, box, scratch);
    ++updates_since_build;
}

uint64_t rsr_map::memory_bytes() const {
    return sizeof(rsr_map) + grid.blocked.capacity() + (dec ? dec->memory_bytes() : 0) +
           components.memory_bytes();
}
