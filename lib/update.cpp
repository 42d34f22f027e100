// SPDX-License-Identifier: MIT
// Dynamic maps: set cells and repair the decomposition locally. Only the
// rectangles holding or touching a changed cell are rebuilt, then merged
// with their neighbours where they line up, and retained flags are
// recomputed in and one cell around what changed.
#include <algorithm>
#include <vector>

#include "map.hpp"

namespace rsr {

void update_cells(rsr_map &map, int32_t x, int32_t y, int32_t width, int32_t height,
                  const uint8_t *blocked) {
    Grid &grid = map.grid;
    Decomposition *dec = map.dec.get();
    std::vector<int32_t> doomed; // rectangles to rebuild
    std::vector<uint32_t> changed;
    for (int32_t j = 0; j < height; ++j)
        for (int32_t i = 0; i < width; ++i) {
            const uint8_t want = blocked[size_t(j) * size_t(width) + size_t(i)] ? 1 : 0;
            const uint32_t c = grid.index(x + i, y + j);
            if (grid.blocked[c] == want) continue;
            changed.push_back(c);
            if (!dec) continue;
            if (want) {
                doomed.push_back(dec->rect_of[c]);
            } else {
                // A freed cell joins whatever rectangles border it.
                const uint32_t around[4] = {c - 1, c + 1, c - uint32_t(grid.stride),
                                            c + uint32_t(grid.stride)};
                for (uint32_t v : around)
                    if (dec->rect_of[v] >= 0) doomed.push_back(dec->rect_of[v]);
            }
        }
    if (changed.empty()) return;
    std::sort(doomed.begin(), doomed.end());
    doomed.erase(std::unique(doomed.begin(), doomed.end()), doomed.end());

    for (uint32_t c : changed) {
        grid.blocked[c] ^= 1;
        map.free_cells += grid.blocked[c] ? uint64_t(-1) : 1;
    }
    if (!dec) return;

    int32_t x0 = x, y0 = y, x1 = x + width - 1, y1 = y + height - 1;
    for (int32_t id : doomed) {
        const Rect r = dec->rects[size_t(id)];
        x0 = std::min(x0, r.x0);
        y0 = std::min(y0, r.y0);
        x1 = std::max(x1, r.x1);
        y1 = std::max(y1, r.y1);
        dec->remove_rect(grid, id);
    }
    // A newly blocked cell may still be labelled if its rectangle was not
    // doomed (it was: every blocked cell's rectangle is); clear defensively.
    for (uint32_t c : changed)
        if (grid.blocked[c]) dec->rect_of[c] = -1;
    dec->cover_region(grid, x0, y0, x1, y1);
    if (dec->options.merge) dec->merge_around(grid, x0, y0, x1, y1);
    dec->refresh_retained(grid, x0 - 1, y0 - 1, x1 + 1, y1 + 1);
}

} // namespace rsr
