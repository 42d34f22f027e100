// SPDX-License-Identifier: MIT
// Agent views (lib/map/agents.hpp): building the inflated grids, keeping them
// in step with the map, and picking the one a query searches.
#include "map/agents.hpp"

#include <algorithm>

#include "base/error.hpp"
#include "map/map.hpp"

using rsr::Grid;
using rsr::Rect;

namespace {

// Writes to out, row-major over box, whether each anchor in box is
// unusable for size k (1) or usable (0). blocked_at(x, y) gives the state
// of a map cell; only cells of box grown by k - 1 to the right and below
// are read. Two passes of run lengths: across[] says the k cells from an
// anchor rightwards are free and on the map, then k such rows downwards
// make the square. O(cells read), independent of k.
template <class Blocked>
void inflate(const Grid &raw, int k, Rect box, Blocked blocked_at, std::vector<uint8_t> &out) {
    const int32_t xe = std::min(box.x1 + k - 1, raw.width - 1);
    const int32_t ye = std::min(box.y1 + k - 1, raw.height - 1);
    const size_t w = size_t(box.width());
    std::vector<uint8_t> across(w * size_t(ye - box.y0 + 1));
    for (int32_t y = box.y0; y <= ye; ++y) {
        int32_t run = 0;
        for (int32_t x = xe; x >= box.x0; --x) {
            run = blocked_at(x, y) ? 0 : run + 1;
            if (x <= box.x1) across[size_t(y - box.y0) * w + size_t(x - box.x0)] = run >= k;
        }
    }
    out.assign(box.cells(), 1);
    for (size_t i = 0; i < w; ++i) {
        int32_t run = 0;
        for (int32_t y = ye; y >= box.y0; --y) {
            run = across[size_t(y - box.y0) * w + i] ? run + 1 : 0;
            if (y <= box.y1) out[size_t(y - box.y0) * w + i] = run < k;
        }
    }
}

} // namespace

namespace rsr {

int AgentViews::slot(int k) const {
    for (size_t i = 0; i < sizes.size(); ++i)
        if (sizes[i] == k) return int(i);
    return -1;
}

uint64_t AgentViews::memory_bytes() const {
    uint64_t n = sizes.capacity() * sizeof(int);
    // Each view's own count starts with sizeof(rsr_map): the vector's slots.
    for (const rsr_map &v : views) n += v.memory_bytes();
    n += (views.capacity() - views.size()) * sizeof(rsr_map);
    return n;
}

bool agent_fits(const rsr_map &map, int32_t x, int32_t y, int k) {
    const Grid &g = map.grid;
    if (!g.inside(x, y) || int64_t(x) + k > g.width || int64_t(y) + k > g.height) return false;
    for (int32_t j = 0; j < k; ++j)
        for (int32_t i = 0; i < k; ++i)
            if (!g.free_at(x + i, y + j)) return false;
    return true;
}

rsr_status agent_view_for(const rsr_map &map, int k, int32_t sx, int32_t sy, int32_t gx, int32_t gy,
                          const rsr_map **view) {
    *view = &map;
    if (k < 1 || k > RSR_MAX_AGENT_SIZE)
        return fail(RSR_ERR_INVALID_ARGUMENT, "rsr_find_path_sized: agent size %d is not in 1..%d",
                    k, RSR_MAX_AGENT_SIZE);
    if (k == 1) return RSR_OK;
    const int i = map.agents.slot(k);
    if (i < 0)
        return fail(RSR_ERR_INVALID_ARGUMENT,
                    "rsr_find_path_sized: agent size %d is not enabled on this map "
                    "(rsr_map_enable_agent_size)",
                    k);
    const Grid &g = map.grid;
    for (int end = 0; end < 2; ++end) {
        const int32_t x = end ? gx : sx, y = end ? gy : sy;
        const char *what = end ? "goal" : "start";
        if (!g.inside(x, y))
            return fail(RSR_ERR_OUT_OF_BOUNDS,
                        "rsr_find_path_sized: %s (%d, %d) is outside the %dx%d map", what, int(x),
                        int(y), int(g.width), int(g.height));
        if (int64_t(x) + k > g.width || int64_t(y) + k > g.height)
            return fail(RSR_ERR_BLOCKED,
                        "rsr_find_path_sized: %s (%d, %d): the %dx%d square anchored there "
                        "leaves the %dx%d map",
                        what, int(x), int(y), k, k, int(g.width), int(g.height));
        for (int32_t j = 0; j < k; ++j)
            for (int32_t ii = 0; ii < k; ++ii)
                if (!g.free_at(x + ii, y + j))
                    return fail(RSR_ERR_BLOCKED,
                                "rsr_find_path_sized: %s (%d, %d): the %dx%d square anchored "
                                "there covers blocked cell (%d, %d)",
                                what, int(x), int(y), k, k, int(x + ii), int(y + j));
    }
    *view = &map.agents.views[size_t(i)];
    return RSR_OK;
}

} // namespace rsr

// ------------------------------------------------ rsr_map's agent members

void rsr_map::enable_agent_size(int k) {
    if (k == 1 || agents.slot(k) >= 0) return;
    Grid inflated(grid.width, grid.height);
    inflated.eight = grid.eight;
    std::vector<uint8_t> bytes;
    inflate(
        grid, k, grid.bounds(), [&](int32_t x, int32_t y) { return !grid.free_at(x, y); }, bytes);
    for (int32_t y = 0; y < grid.height; ++y)
        std::copy_n(&bytes[size_t(y) * size_t(grid.width)], grid.width,
                    &inflated.blocked[inflated.index(0, y)]);
    rsr_map view(std::move(inflated));
    view.options = options;
    if (dec) view.install(view.build_aside(build_options()));
    // Room first, so that the insertions below cannot fail.
    agents.sizes.reserve(agents.sizes.size() + 1);
    agents.views.reserve(agents.views.size() + 1);
    agents.sizes.push_back(k);
    agents.views.push_back(std::move(view));
}

bool rsr_map::disable_agent_size(int k) {
    const int i = agents.slot(k);
    if (i < 0) return false;
    agents.sizes.erase(agents.sizes.begin() + i);
    agents.views.erase(agents.views.begin() + i);
    return true;
}

const rsr_map *rsr_map::agent_view(int k) const {
    if (k == 1) return this;
    const int i = agents.slot(k);
    return i < 0 ? nullptr : &agents.views[size_t(i)];
}

std::vector<std::optional<rsr_map::Fresh>> rsr_map::build_agent_views(rsr::BuildOptions opts,
                                                                      bool all) const {
    std::vector<std::optional<Fresh>> fresh(agents.views.size());
    for (size_t i = 0; i < fresh.size(); ++i)
        if (all || agents.views[i].needs_build()) fresh[i] = agents.views[i].build_aside(opts);
    return fresh;
}

void rsr_map::install_agent_views(std::vector<std::optional<Fresh>> &fresh) noexcept {
    for (size_t i = 0; i < fresh.size(); ++i)
        if (fresh[i]) agents.views[i].install(std::move(*fresh[i]));
}

// The anchors a changed cell can affect are those whose square covers it:
// for a width x height block at (x, y), the anchors in the block grown by
// k - 1 up and to the left. Recomputing them reads the block grown by
// k - 1 on every side, so one cell costs O(k^2) here plus a k x k region
// update of the view.
std::vector<rsr_map::UpdatePlan> rsr_map::plan_agent_updates(int32_t x, int32_t y, int32_t width,
                                                             int32_t height,
                                                             const uint8_t *blocked) {
    std::vector<UpdatePlan> plans(agents.views.size());
    const Rect block{x, y, x + width - 1, y + height - 1};
    // The map's cells as they will be after the update.
    auto blocked_at = [&](int32_t cx, int32_t cy) -> bool {
        if (block.contains(cx, cy))
            return blocked[size_t(cy - y) * size_t(width) + size_t(cx - x)] != 0;
        return !grid.free_at(cx, cy);
    };
    std::vector<uint8_t> bytes;
    for (size_t i = 0; i < plans.size(); ++i) {
        const int k = agents.sizes[i];
        const Rect anchors = grid.clip(Rect{x - k + 1, y - k + 1, block.x1, block.y1});
        inflate(grid, k, anchors, blocked_at, bytes);
        agents.views[i].plan_update(anchors.x0, anchors.y0, anchors.width(), anchors.height(),
                                    bytes.data(), plans[i]);
    }
    return plans;
}

void rsr_map::apply_agent_updates(std::vector<UpdatePlan> &plans) noexcept {
    // An empty plan (no anchor of that size changed) applies as nothing.
    for (size_t i = 0; i < plans.size(); ++i)
        if (!plans[i].changed.empty()) agents.views[i].apply_update(plans[i]);
}
