// SPDX-License-Identifier: MIT
// rsr_find_paths: many queries on one map, spread over worker threads.
#include <algorithm>
#include <atomic>
#include <memory>
#include <thread>
#include <vector>

#include "error.hpp"
#include "export.h"
#include "map.hpp"

namespace {

// Each worker owns one rsr_path as scratch and takes query indices from a
// shared counter, so uneven queries balance themselves.
void work(const rsr_map *map, const rsr_query *queries, size_t n, rsr_path *const *paths,
          double *costs, rsr_status *statuses, std::atomic<size_t> *next) {
    rsr_path scratch;
    for (size_t i; (i = next->fetch_add(1, std::memory_order_relaxed)) < n;) {
        const rsr_query &q = queries[i];
        rsr_path *out = paths && paths[i] ? paths[i] : &scratch;
        if (out != &scratch) std::swap(out->scratch, scratch.scratch);
        rsr_status st = rsr_find_path(map, q.sx, q.sy, q.gx, q.gy, out);
        if (out != &scratch) std::swap(out->scratch, scratch.scratch);
        statuses[i] = st;
        if (costs) costs[i] = st == RSR_OK ? rsr_path_cost(out) : 0.0;
    }
}

} // namespace

extern "C" RSR_EXPORT rsr_status rsr_find_paths(const rsr_map *map, const rsr_query *queries,
                                                size_t n, rsr_path *const *paths, double *costs,
                                                rsr_status *statuses, unsigned threads) {
    using rsr::fail;
    if (!map) return fail(RSR_ERR_INVALID_ARGUMENT, "rsr_find_paths: map is NULL");
    if (n == 0) return RSR_OK;
    if (!queries || !statuses)
        return fail(RSR_ERR_INVALID_ARGUMENT, "rsr_find_paths: %s is NULL",
                    queries ? "statuses" : "queries");
    try {
        if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
        threads = unsigned(std::min<size_t>(threads, n));
        std::atomic<size_t> next{0};
        std::vector<std::thread> pool;
        pool.reserve(threads - 1);
        try {
            for (unsigned t = 1; t < threads; ++t)
                pool.emplace_back(work, map, queries, n, paths, costs, statuses, &next);
        } catch (...) {
            // Fewer threads than asked for (no thread or no memory for one):
            // the ones running, and this one, still finish the batch, and
            // every started thread is joined before the pool goes away.
        }
        work(map, queries, n, paths, costs, statuses, &next);
        for (std::thread &t : pool) t.join();
        return RSR_OK;
    } catch (const std::bad_alloc &) {
        return fail(RSR_ERR_OUT_OF_MEMORY, "rsr_find_paths: out of memory");
    } catch (...) {
        return fail(RSR_ERR_INTERNAL, "rsr_find_paths: internal error");
    }
}
