// SPDX-License-Identifier: MIT
#include "query/batch.hpp"

#include <algorithm>
#include <atomic>
#include <thread>
#include <utility>
#include <vector>

#include "query/find_path.hpp"
#include "query/slicing.hpp"

namespace rsr {

namespace {

// Each worker owns one scratch (and the state of a query made of several
// searches) and takes query indices from a shared counter, so uneven
// queries balance themselves. A query's answer goes to its rsr_path when
// the caller gave one, else to the worker's own result. Neither find_path
// nor answer_query throws, so neither does a worker.
void work(const rsr_map *map, const Query *queries, size_t n, rsr_path *const *paths, double *costs,
          rsr_status *statuses, std::atomic<size_t> *next) noexcept {
    rsr_path own;
    for (size_t i; (i = next->fetch_add(1, std::memory_order_relaxed)) < n;) {
        const Query &q = queries[i];
        rsr_path *target = paths ? paths[i] : nullptr;
        rsr_status st;
        if (!q.nearest && !q.max_expansions) {
            st = find_path(*map, q, own.scratch, target ? target->result : own.result);
        } else {
            st = answer_query(*map, q, own);
            if (target) std::swap(target->result, own.result);
        }
        statuses[i] = st;
        if (costs) costs[i] = st == RSR_OK ? (target ? target->result : own.result).cost : 0.0;
    }
}

} // namespace

rsr_status run_batch(const rsr_map &map, const Query *queries, size_t n, rsr_path *const *paths,
                     double *costs, rsr_status *statuses, unsigned threads) {
    if (n == 0) return RSR_OK;
    if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
    threads = unsigned(std::min<size_t>(threads, n));
    std::atomic<size_t> next{0};
    std::vector<std::thread> pool;
    pool.reserve(threads - 1);
    try {
        for (unsigned t = 1; t < threads; ++t)
            pool.emplace_back(work, &map, queries, n, paths, costs, statuses, &next);
    } catch (...) {
        // Fewer threads than asked for (no thread or no memory for one):
        // the ones running, and this one, still finish the batch, and
        // every started thread is joined before the pool goes away.
    }
    work(&map, queries, n, paths, costs, statuses, &next);
    for (std::thread &t : pool) t.join();
    return RSR_OK;
}

} // namespace rsr
