// SPDX-License-Identifier: MIT
#include "query/slicing.hpp"

#include "search/best_first.hpp"
#include "base/error.hpp"
#include "query/find_path.hpp"
#include "query/nearest.hpp"
#include "search/searches.hpp"

#include <algorithm>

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
        const rsr_status begun = find_search(algorithm)->begin(view->search_view(), start, goal,
                                                               path.scratch, path.result);
        if (begun == RSR_IN_PROGRESS)
            path.slice = Slice{true,         algorithm,     map.version,
                               q.agent_size, view->version, view->pruning_version};
        return begun;
    });
    return finish(path, st);
}

rsr_status step_search(const rsr_map &whole, rsr_path &path, uint64_t budget,
                       uint64_t max_ns) noexcept {
    if (!path.slice.active)
        return fail(RSR_ERR_INVALID_ARGUMENT,
                    "rsr_find_path_step: no search under way on this path");
    // The view the search began on: the map itself for size 1, else a view
    // with a version of its own (a size disabled and enabled again is a
    // new view, whose decomposition the search's records do not know).
    const rsr_map *view = whole.agent_view(path.slice.agent_size);
    // A search pruned by the block tree holds its corridor as the tree's
    // nodes, and its landmarks' values at the goal: a tree built again or
    // a landmark computed again by rsr_map_maintain is a change for it.
    const Search &search = *find_search(path.slice.algorithm);
    const bool reads_tree = (search.reads & (kBlockTree | kLandmarks)) != 0;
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
        // The block tree and the landmarks a pruned search steers by are
        // as it began: an update since is a version change, maintenance a
        // pruning_version change, both caught above (a landmark that
        // maintenance brings back is not one the search uses).
        rsr_status got = search.resume(map.search_view(), path.scratch, path.result, budget);
        if (got == RSR_ERR_NO_PATH) got = fail(got, "rsr_find_path_step: no path");
        return got;
    });
    path.scratch.deadline_ns = 0;
    return finish(path, st);
}

void cancel_search(rsr_path &path) noexcept {
    path.slice.active = false;
    path.run.nearest = false;
    path.result.clear();
}

namespace {

// Ends the query on path with st: a failure empties the path.
rsr_status end_query(rsr_path &path, rsr_status st) {
    if (st == RSR_OK || st == RSR_IN_PROGRESS) return st;
    // A query's RSR_ERR_NO_PATH keeps its counters, as a one-shot one's does.
    const bool no_path = st == RSR_ERR_NO_PATH;
    const uint64_t expanded = path.result.expanded, generated = path.result.generated;
    cancel_search(path);
    if (no_path) {
        path.result.expanded = expanded;
        path.result.generated = generated;
    }
    return st;
}

// Begins the search of the next nearest candidate worth one; the
// candidates whose search ends at once (none expands) are offered at once.
rsr_status next_candidate(const rsr_map &map, rsr_path &path) {
    QueryRun &run = path.run;
    for (;;) {
        const rsr_point *goal = run.candidates.next_goal();
        if (!goal) {
            run.nearest = false;
            run.candidates.finish(path.result);
            return RSR_OK;
        }
        Query to = run.q;
        to.gx = goal->x;
        to.gy = goal->y;
        const rsr_status st = begin_search(map, to, path);
        if (st != RSR_OK) return st; // under way, or a failure
        run.candidates.offer(path.result);
    }
}

rsr_status over_budget(rsr_path &path) {
    end_query(path, RSR_ERR_BUDGET);
    return fail(RSR_ERR_BUDGET, "rsr_find_path: the search spent its %llu expansions",
                static_cast<unsigned long long>(path.run.q.max_expansions));
}

} // namespace

rsr_status begin_query(const rsr_map &map, const Query &q, rsr_path &path) noexcept {
    cancel_search(path);
    path.run.q = q;
    path.run.spent = 0;
    if (!q.nearest) return begin_search(map, q, path);
    const rsr_status st = guarded([&] {
        bool direct = false;
        if (rsr_status bad = plan_nearest(map, q, path.run.candidates, direct)) return bad;
        if (direct) return begin_search(map, q, path);
        path.run.nearest = true;
        path.run.version = map.version;
        return next_candidate(map, path);
    });
    return end_query(path, st);
}

rsr_status step_query(const rsr_map &map, rsr_path &path, uint64_t budget,
                      uint64_t max_ns) noexcept {
    QueryRun &run = path.run;
    if (run.nearest && map.version != run.version) {
        end_query(path, RSR_ERR_MAP_CHANGED);
        return fail(RSR_ERR_MAP_CHANGED,
                    "rsr_find_path_step: the map changed since the search began; begin again");
    }
    const uint64_t limit = run.q.max_expansions;
    const uint64_t deadline =
        max_ns == kNoDeadline ? kNoDeadline : monotonic_ns() + std::min(max_ns, kNoDeadline / 2);
    for (;;) {
        if (!path.slice.active) return step_search(map, path, budget); // says none is under way
        uint64_t allowed = budget;
        if (limit) {
            const uint64_t used = run.spent + path.result.expanded;
            if (used >= limit) return over_budget(path);
            allowed = std::min(allowed, limit - used);
        }
        uint64_t ns = kNoDeadline;
        if (deadline != kNoDeadline) {
            const uint64_t now = monotonic_ns();
            ns = now >= deadline ? 0 : deadline - now;
        }
        const uint64_t before = path.result.expanded;
        rsr_status st = step_search(map, path, allowed, ns);
        if (budget != kUnlimited) budget -= std::min(budget, path.result.expanded - before);
        if (st == RSR_IN_PROGRESS) {
            if (limit && run.spent + path.result.expanded >= limit) return over_budget(path);
            return st; // this step's budget or time is spent
        }
        if (!run.nearest || st != RSR_OK) return st == RSR_OK ? st : end_query(path, st);
        run.spent += path.result.expanded;
        st = guarded([&] {
            run.candidates.offer(path.result);
            return next_candidate(map, path);
        });
        if (st != RSR_IN_PROGRESS) return end_query(path, st);
        if (budget == 0 || (deadline != kNoDeadline && monotonic_ns() >= deadline))
            return RSR_IN_PROGRESS;
    }
}

rsr_status answer_query(const rsr_map &map, const Query &q, rsr_path &path) noexcept {
    if (!q.nearest && !q.max_expansions) {
        cancel_search(path);
        return find_path(map, q, path.scratch, path.result);
    }
    rsr_status st = begin_query(map, q, path);
    while (st == RSR_IN_PROGRESS) st = step_query(map, path, kUnlimited);
    return st;
}

} // namespace rsr
