// SPDX-License-Identifier: MIT
// Dynamic maps: set cells and repair the decomposition locally. Every
// rectangle within kRepairMargin cells of a changed cell is rebuilt: the
// margin lets the repair re-merge what a change split, which bounds the
// drift from a fresh decomposition (doc/dynamic.md has the measurements).
// The update is planned and all memory allocated before anything changes,
// so an allocation failure leaves the map exactly as it was.
#include <algorithm>
#include <vector>

#include "map.hpp"

namespace rsr {

namespace {

constexpr int32_t kRepairMargin = 4;

} // namespace

void update_cells(rsr_map &map, int32_t x, int32_t y, int32_t width, int32_t height,
                  const uint8_t *blocked) {
    Grid &grid = map.grid;
    Decomposition *dec = map.dec.get();

    // Plan: which cells change, which rectangles go, the box to cover.
    std::vector<uint32_t> changed;
    std::vector<int32_t> doomed;
    for (int32_t j = 0; j < height; ++j)
        for (int32_t i = 0; i < width; ++i) {
            const uint8_t want = blocked[size_t(j) * size_t(width) + size_t(i)] ? 1 : 0;
            const uint32_t c = grid.index(x + i, y + j);
            if (grid.blocked[c] == want) continue;
            changed.push_back(c);
            if (!dec) continue;
            const int32_t cx = x + i, cy = y + j;
            for (int32_t yy = std::max(0, cy - kRepairMargin);
                 yy <= std::min(grid.height - 1, cy + kRepairMargin); ++yy)
                for (int32_t xx = std::max(0, cx - kRepairMargin);
                     xx <= std::min(grid.width - 1, cx + kRepairMargin); ++xx) {
                    const int32_t id = dec->rect_of[grid.index(xx, yy)];
                    if (id >= 0) doomed.push_back(id);
                }
        }
    if (changed.empty()) return;
    std::sort(doomed.begin(), doomed.end());
    doomed.erase(std::unique(doomed.begin(), doomed.end()), doomed.end());
    Box box{x, y, x + width - 1, y + height - 1};
    for (int32_t id : doomed) {
        const Rect &r = dec->rects[size_t(id)];
        box = Box{std::min(box.x0, r.x0), std::min(box.y0, r.y0), std::max(box.x1, r.x1),
                  std::max(box.y1, r.y1)};
    }
    CoverScratch scratch;
    if (dec) dec->prepare_repair(box, scratch);

    // Apply: from here on nothing allocates or throws.
    for (uint32_t c : changed) {
        grid.blocked[c] ^= 1;
        map.bits.set(grid, c, grid.blocked[c]);
        map.free_cells += grid.blocked[c] ? uint64_t(-1) : 1;
    }
    if (!dec) return;
    for (int32_t id : doomed) dec->remove_rect(grid, id);
    dec->repair(grid, box, scratch);
    ++map.updates_since_build;
}

} // namespace rsr
