// SPDX-License-Identifier: MIT
#include "query/find_path.hpp"

#include "map/agents.hpp"
#include "base/error.hpp"
#include "search/searches.hpp"

namespace rsr {

rsr_status check_query(const rsr_map &whole, const Query &q, const rsr_map *&view, int &algorithm) {
    algorithm = q.algorithm;
    // The search asked for, none for AUTO (the table, lib/search/searches.hpp).
    const Search *asked = find_search(algorithm);
    if (algorithm != RSR_ALGORITHM_AUTO && !asked)
        return fail(RSR_ERR_INVALID_ARGUMENT, "rsr_find_path: unknown algorithm %d", algorithm);
    // A larger agent searches its size's view, an ordinary map.
    view = &whole;
    if (q.agent_size != 1) {
        if (rsr_status st = agent_view_for(whole, q.agent_size, q.sx, q.sy, q.gx, q.gy, &view))
            return st;
        if (asked && !asked->agent_sizes)
            return fail(RSR_ERR_INVALID_ARGUMENT,
                        "rsr_find_path_sized: %s does not serve agents larger than one cell",
                        asked->name);
    }
    const rsr_map &map = *view;
    const Grid &g = map.grid;
    for (int end = 0; end < 2; ++end) {
        const int32_t x = end ? q.gx : q.sx, y = end ? q.gy : q.sy;
        const char *what = end ? "goal" : "start";
        if (!g.inside(x, y))
            return fail(RSR_ERR_OUT_OF_BOUNDS,
                        "rsr_find_path: %s (%d, %d) is outside the %dx%d map", what, int(x), int(y),
                        int(g.width), int(g.height));
        if (!g.free_at(x, y))
            return fail(RSR_ERR_BLOCKED, "rsr_find_path: %s (%d, %d) is blocked", what, int(x),
                        int(y));
    }
    // What the search needs built: a query that asks for it fails without.
    if (asked)
        if (rsr_status st = check_required(*asked, map.search_view())) return st;
    algorithm = map.resolve(algorithm);
    const uint32_t start = g.index(q.sx, q.sy), goal = g.index(q.gx, q.gy);
    // Different components: no search can connect them (lib/structures/components.hpp).
    // A view's components are those of its own grid, the anchors usable by
    // its agent size, kept by its own updates.
    if (!map.components.connected(g, start, goal))
        return fail(RSR_ERR_NO_PATH, "rsr_find_path: (%d, %d) and (%d, %d) are not connected",
                    int(q.sx), int(q.sy), int(q.gx), int(q.gy));
    return RSR_OK;
}

namespace {

rsr_status answer(const rsr_map &whole, const Query &q, SearchScratch &scratch,
                  SearchResult &result) {
    const rsr_map *view;
    int algorithm;
    if (rsr_status st = check_query(whole, q, view, algorithm)) return st;
    const rsr_map &map = *view;
    const Grid &g = map.grid;
    const uint32_t start = g.index(q.sx, q.sy), goal = g.index(q.gx, q.gy);
    if (start == goal) {
        result.points.push_back({q.sx, q.sy});
        return RSR_OK;
    }
    const rsr_status st =
        find_search(algorithm)->find(map.search_view(), start, goal, scratch, result);
    if (st != RSR_OK)
        return fail(st, "rsr_find_path: no path from (%d, %d) to (%d, %d)", int(q.sx), int(q.sy),
                    int(q.gx), int(q.gy));
    return RSR_OK;
}

} // namespace

rsr_status find_path(const rsr_map &map, const Query &q, SearchScratch &scratch,
                     SearchResult &result) noexcept {
    result.clear();
    const rsr_status status = guarded([&] { return answer(map, q, scratch, result); });
    if (status == RSR_ERR_NO_PATH) {
        result.points.clear();
        result.cost = 0.0;
    } else if (status != RSR_OK) {
        // Also what an exception part-way through (out of memory) left.
        result.clear();
    }
    return status;
}

} // namespace rsr
