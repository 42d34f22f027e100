// SPDX-License-Identifier: MIT
#include "query/slicing.hpp"

#include "search/astar.hpp"
#include "search/best_first.hpp"
#include "base/error.hpp"
#include "query/find_path.hpp"
#include "search/jps.hpp"
#include "search/rsr_search.hpp"
#include "search/wavefront.hpp"

namespace rsr {

namespace {

// A finished search (any status but RSR_IN_PROGRESS) leaves the path as a
// one-shot query would: the answer on success, empty with its counters on
// RSR_ERR_NO_PATH, cleared on anything else.
rsr_status finish(rsr_path &path, rsr_status st) {
    if (st == RSR_IN_PROGRESS) return st;
    path.slice.active = false;
    if (st == RSR_ERR_NO_PATH) {
        path.result.points.clear();
        path.result.cost = 0.0;
    } else if (st != RSR_OK) {
        path.result.clear();
    }
    return st;
}

} // namespace

rsr_status begin_search(const rsr_map &map, const Query &q, rsr_path &path) noexcept {
    path.slice.active = false;
    path.result.clear();
    const rsr_status st = guarded([&] {
        // A larger agent's search runs on its size's view, an ordinary map.
        const rsr_map *view;
        int algorithm;
        if (rsr_status bad = check_query(map, q, view, algorithm)) return bad;
        const Grid &g = view->grid;
        const uint32_t start = g.index(q.sx, q.sy), goal = g.index(q.gx, q.gy);
        if (start == goal) {
            path.result.points.push_back({q.sx, q.sy});
            return RSR_OK;
        }
        rsr_status begun = RSR_IN_PROGRESS;
        switch (algorithm) {
        case RSR_ALGORITHM_RSR:
            begun = rsr_search_begin(g, *view->dec, start, goal, path.scratch, path.result);
            break;
        case RSR_ALGORITHM_JPS:
        case RSR_ALGORITHM_JPS_PLUS:
        case RSR_ALGORITHM_JPS_PRUNED:
        case RSR_ALGORITHM_JPS_LANDMARKS: {
            const RunEnds *ends = algorithm == RSR_ALGORITHM_JPS ? nullptr : &view->run_ends;
            const bool pruned = algorithm == RSR_ALGORITHM_JPS_PRUNED ||
                                algorithm == RSR_ALGORITHM_JPS_LANDMARKS;
            const BlockPruning prune = pruned ? pruning_for(*view, algorithm) : BlockPruning{};
            begun = jps_begin(g, view->bits, ends, start, goal, path.scratch, path.result,
                              pruned ? &prune : nullptr);
            break;
        }
        case RSR_ALGORITHM_WAVEFRONT: wavefront_begin(g, view->bits, start, goal, path.scratch); break;
        default: astar_begin(g, start, goal, path.scratch); break;
        }
        if (begun == RSR_IN_PROGRESS)
            path.slice = Slice{true, algorithm, map.version, q.agent_size, view->version,
                               view->pruning_version};
        return begun;
    });
    return finish(path, st);
}

rsr_status step_search(const rsr_map &whole, rsr_path &path, uint64_t budget,
                       uint64_t max_ns) noexcept {
    if (!path.slice.active)
        return fail(RSR_ERR_INVALID_ARGUMENT, "rsr_find_path_step: no search under way on this path");
    // The view the search began on: the map itself for size 1, else a view
    // with a version of its own (a size disabled and enabled again is a
    // new view, whose decomposition the search's records do not know).
    const rsr_map *view = whole.agent_view(path.slice.agent_size);
    // A search pruned by the block tree holds its corridor as the tree's
    // nodes, and its landmarks' values at the goal: a tree built again or
    // a landmark computed again by rsr_map_maintain is a change for it.
    const bool reads_tree = path.slice.algorithm == RSR_ALGORITHM_JPS_PRUNED ||
                            path.slice.algorithm == RSR_ALGORITHM_JPS_LANDMARKS;
    if (whole.version != path.slice.version || !view || view->version != path.slice.view_version ||
        (reads_tree && view->pruning_version != path.slice.pruning_version)) {
        finish(path, RSR_ERR_MAP_CHANGED);
        return fail(RSR_ERR_MAP_CHANGED,
                    "rsr_find_path_step: the map changed since the search began; begin again");
    }
    const rsr_map &map = *view;
    // The deadline is this step's only: the scratch forgets it after.
    if (max_ns != kNoDeadline) {
        const uint64_t now = monotonic_ns();
        path.scratch.deadline_ns = max_ns >= kNoDeadline - now ? kNoDeadline : now + max_ns;
        // kUnlimited would run the one-shot loop, which has no clock.
        if (budget == kUnlimited) budget = kUnlimited - 1;
    }
    const rsr_status st = guarded([&] {
        const Grid &g = map.grid;
        rsr_status got;
        switch (path.slice.algorithm) {
        case RSR_ALGORITHM_RSR:
            got = rsr_search_resume(g, map.bits, *map.dec, {map.options.online_pruning}, path.scratch,
                                    path.result, budget);
            break;
        case RSR_ALGORITHM_JPS:
        case RSR_ALGORITHM_JPS_PLUS:
            got = jps_resume(g, map.bits,
                             path.slice.algorithm == RSR_ALGORITHM_JPS ? nullptr : &map.run_ends,
                             path.scratch, path.result, budget);
            break;
        case RSR_ALGORITHM_JPS_PRUNED:
        case RSR_ALGORITHM_JPS_LANDMARKS: {
            // The block tree and the landmarks the search steers by are as
            // it began: an update since is a version change, maintenance a
            // pruning_version change, both caught above (a landmark that
            // maintenance brings back is not one the search uses).
            const BlockPruning prune = pruning_for(map, path.slice.algorithm);
            got = jps_resume(g, map.bits, &map.run_ends, path.scratch, path.result, budget, &prune);
            break;
        }
        case RSR_ALGORITHM_WAVEFRONT:
            got = wavefront_resume(g, map.bits, path.scratch, path.result, budget);
            break;
        default: got = astar_resume(g, path.scratch, path.result, budget); break;
        }
        if (got == RSR_ERR_NO_PATH) got = fail(got, "rsr_find_path_step: no path");
        return got;
    });
    path.scratch.deadline_ns = 0;
    return finish(path, st);
}

void cancel_search(rsr_path &path) noexcept {
    path.slice.active = false;
    path.result.clear();
}

} // namespace rsr
