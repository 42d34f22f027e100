// SPDX-License-Identifier: MIT
#include "query/batch.hpp"

#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

#include "base/error.hpp"
#include "query/find_path.hpp"

namespace {

// Each worker owns one scratch and takes query indices from a shared
// counter, so uneven queries balance themselves. A query's answer goes to
// its rsr_path when the caller gave one, else to the worker's own result.
// find_path never throws, so neither does a worker.
void work(const rsr_map *map, const rsr_query *queries, size_t n, int agent_size,
          rsr_path *const *paths, double *costs, rsr_status *statuses,
          std::atomic<size_t> *next) noexcept {
    rsr::SearchScratch scratch;
    rsr::SearchResult own;
    for (size_t i; (i = next->fetch_add(1, std::memory_order_relaxed)) < n;) {
        const rsr_query &q = queries[i];
        rsr::SearchResult &out = paths && paths[i] ? paths[i]->result : own;
        const rsr_status st = rsr::find_path(
            *map, rsr::Query{q.sx, q.sy, q.gx, q.gy, RSR_ALGORITHM_AUTO, agent_size}, scratch, out);
        statuses[i] = st;
        if (costs) costs[i] = st == RSR_OK ? out.cost : 0.0;
    }
}

} // namespace

namespace rsr {

rsr_status run_batch(const char *fn, const rsr_map *map, const rsr_query *queries, size_t n,
                     int agent_size, rsr_path *const *paths, double *costs, rsr_status *statuses,
                     unsigned threads) {
    if (!map) return fail(RSR_ERR_INVALID_ARGUMENT, "%s: map is NULL", fn);
    // A size is checked once for the batch, not as every query's failure.
    if (agent_size < 1 || agent_size > RSR_MAX_AGENT_SIZE || !map->agent_view(agent_size))
        return fail(RSR_ERR_INVALID_ARGUMENT, "%s: agent size %d is not enabled on the map", fn,
                    agent_size);
    if (n == 0) return RSR_OK;
    if (!queries || !statuses)
        return fail(RSR_ERR_INVALID_ARGUMENT, "%s: %s is NULL", fn,
                    queries ? "statuses" : "queries");
    return guarded([&] {
        if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
        threads = unsigned(std::min<size_t>(threads, n));
        std::atomic<size_t> next{0};
        std::vector<std::thread> pool;
        pool.reserve(threads - 1);
        try {
            for (unsigned t = 1; t < threads; ++t)
                pool.emplace_back(work, map, queries, n, agent_size, paths, costs, statuses, &next);
        } catch (...) {
            // Fewer threads than asked for (no thread or no memory for one):
            // the ones running, and this one, still finish the batch, and
            // every started thread is joined before the pool goes away.
        }
        work(map, queries, n, agent_size, paths, costs, statuses, &next);
        for (std::thread &t : pool) t.join();
        return RSR_OK;
    });
}

} // namespace rsr
