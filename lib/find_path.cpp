// SPDX-License-Identifier: MIT
#include "find_path.hpp"

#include "astar.hpp"
#include "error.hpp"
#include "rsr_search.hpp"

namespace rsr {

rsr_status check_query(const rsr_map &map, const Query &q, int &algorithm) {
    algorithm = q.algorithm;
    if (algorithm != RSR_ALGORITHM_AUTO && algorithm != RSR_ALGORITHM_ASTAR &&
        algorithm != RSR_ALGORITHM_RSR)
        return fail(RSR_ERR_INVALID_ARGUMENT, "rsr_find_path: unknown algorithm %d", algorithm);
    const Grid &g = map.grid;
    for (int end = 0; end < 2; ++end) {
        const int32_t x = end ? q.gx : q.sx, y = end ? q.gy : q.sy;
        const char *what = end ? "goal" : "start";
        if (!g.inside(x, y))
            return fail(RSR_ERR_OUT_OF_BOUNDS, "rsr_find_path: %s (%d, %d) is outside the %dx%d map",
                        what, int(x), int(y), int(g.width), int(g.height));
        if (!g.free_at(x, y))
            return fail(RSR_ERR_BLOCKED, "rsr_find_path: %s (%d, %d) is blocked", what, int(x),
                        int(y));
    }
    if (algorithm == RSR_ALGORITHM_RSR && !map.dec)
        return fail(RSR_ERR_NOT_PREPROCESSED,
                    "rsr_find_path: RSR requested but the map is not preprocessed");
    if (algorithm == RSR_ALGORITHM_AUTO) algorithm = map.dec ? RSR_ALGORITHM_RSR : RSR_ALGORITHM_ASTAR;
    const uint32_t start = g.index(q.sx, q.sy), goal = g.index(q.gx, q.gy);
    // Different components: no search can connect them (lib/components.hpp).
    if (!map.components.connected(g, start, goal))
        return fail(RSR_ERR_NO_PATH, "rsr_find_path: (%d, %d) and (%d, %d) are not connected",
                    int(q.sx), int(q.sy), int(q.gx), int(q.gy));
    return RSR_OK;
}

namespace {

rsr_status answer(const rsr_map &map, const Query &q, SearchScratch &scratch,
                  SearchResult &result) {
    int algorithm;
    if (rsr_status st = check_query(map, q, algorithm)) return st;
    const Grid &g = map.grid;
    const uint32_t start = g.index(q.sx, q.sy), goal = g.index(q.gx, q.gy);
    if (start == goal) {
        result.points.push_back({q.sx, q.sy});
        return RSR_OK;
    }
    const rsr_status st =
        algorithm == RSR_ALGORITHM_RSR
            ? rsr_search(g, *map.dec, {map.options.online_pruning}, start, goal, scratch, result)
            : astar_search(g, start, goal, scratch, result);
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
