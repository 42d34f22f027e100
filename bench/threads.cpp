// SPDX-License-Identifier: MIT
// rsr-bench --threads: rsr_find_paths throughput on 1 and 2 threads, by
// wall time. rsr_find_paths picks its search by the map (A* on a plain map,
// RSR on a preprocessed one), so each map is loaded twice.
#include <cstdio>

#include "bench.hpp"
#include "instances.hpp"

namespace bench {

namespace {

struct BatchMap {
    rsr_map *plain = nullptr, *rsr = nullptr;
    std::vector<rsr_query> queries;
};

// Wall time (s) of answering every batch on `threads` threads; fills costs.
double run_batches(const std::vector<BatchMap> &maps, bool use_rsr, unsigned threads,
                   std::vector<std::vector<double>> &costs, bool &ok) {
    const uint64_t t0 = now_ns();
    costs.resize(maps.size());
    for (size_t i = 0; i < maps.size(); ++i) {
        const BatchMap &m = maps[i];
        std::vector<rsr_status> st(m.queries.size());
        costs[i].assign(m.queries.size(), 0.0);
        if (rsr_find_paths(use_rsr ? m.rsr : m.plain, m.queries.data(), m.queries.size(), nullptr,
                           costs[i].data(), st.data(), threads) != RSR_OK)
            ok = false;
        for (rsr_status s : st) ok = ok && s == RSR_OK;
    }
    return double(now_ns() - t0) / 1e9;
}

bool same_costs(const std::vector<std::vector<double>> &a,
                const std::vector<std::vector<double>> &b) {
    for (size_t i = 0; i < a.size(); ++i)
        for (size_t j = 0; j < a[i].size(); ++j)
            if (!same_cost(b[i][j], a[i][j])) return false;
    return true;
}

// Preprocessed and plain copies of every map of a job list, with queries.
bool batch_maps(const BenchOptions &opts, const BenchSet &set, const std::vector<MapJob> &jobs,
                rsr_neighborhood nb, std::vector<BatchMap> &maps, size_t &n, std::string &error) {
    n = 0;
    for (const MapJob &job : jobs) {
        Cells cells;
        if (!load_cells(job, set.scale, cells, error)) return false;
        BatchMap bm;
        bm.plain = make_map(cells, nb);
        if (bm.plain) rsr_map_copy(bm.plain, &bm.rsr);
        if (!bm.rsr || rsr_preprocess(bm.rsr) != RSR_OK) {
            error = std::string("map setup: ") + rsr_last_error();
            rsr_map_destroy(bm.plain);
            rsr_map_destroy(bm.rsr);
            return false;
        }
        for (const Query &q : job_queries(opts, set, job, cells))
            bm.queries.push_back({q.sx, q.sy, q.gx, q.gy});
        n += bm.queries.size();
        maps.push_back(std::move(bm));
    }
    return true;
}

void free_batch_maps(std::vector<BatchMap> &maps) {
    for (BatchMap &m : maps) {
        rsr_map_destroy(m.plain);
        rsr_map_destroy(m.rsr);
    }
    maps.clear();
}

// A* and RSR throughput on 1 and 2 threads for one set and neighbourhood.
int threads_rows(const std::string &set, int nb, const std::vector<BatchMap> &maps, size_t n,
                 FILE *csv) {
    for (int alg = 0; alg < 2; ++alg) {
        std::vector<std::vector<double>> one, two;
        bool ok = true;
        const double ts[2] = {run_batches(maps, alg == 1, 1, one, ok),
                              run_batches(maps, alg == 1, 2, two, ok)};
        if (!ok || !same_costs(one, two)) {
            std::fprintf(stderr,
                         "%s: %s: batch answers failed or differ between 1 and 2 "
                         "threads (a librsr bug)\n",
                         kProgram, set.c_str());
            return kExitMismatch;
        }
        const char *name = alg ? "RSR" : "A*";
        for (int t = 0; t < 2; ++t) {
            std::printf("%-8s %2d %-6s %7d %8zu %10.3f %12.0f %8.2f\n", set.c_str(), nb, name,
                        t + 1, n, ts[t], double(n) / ts[t], ts[0] / ts[t]);
            if (csv)
                std::fprintf(csv, "%s,%d,%s,%d,%zu,%.4f,%.1f\n", set.c_str(), nb, name, t + 1, n,
                             ts[t], double(n) / ts[t]);
        }
        std::fflush(stdout);
    }
    return kExitOk;
}

} // namespace

int bench_threads(const BenchOptions &options) {
    const BenchOptions opts = with_defaults(options, 100, options.quick ? 1 : 10);
    std::vector<BenchSet> sets;
    std::vector<std::vector<MapJob>> jobs;
    std::string error;
    if (!load_sets(opts, {"bg512", "rooms"}, sets, jobs, error)) return fail(kProgram, error);
    FILE *csv = open_result(opts, "threads.csv", error);
    if (!opts.out.empty() && !csv) return fail(kProgram, error);
    if (csv) std::fprintf(csv, "set,nb,algorithm,threads,queries,seconds,queries_per_s\n");
    std::printf("%-8s %2s %-6s %7s %8s %10s %12s %8s\n", "set", "nb", "alg", "threads", "queries",
                "wall_s", "queries/s", "scaling");
    int rc = kExitOk;
    for (size_t si = 0; si < sets.size() && rc == kExitOk; ++si)
        for (int e = 0; e < 2 && rc == kExitOk; ++e) {
            if (!opts.wants(e == 1)) continue;
            std::vector<BatchMap> maps;
            size_t n = 0;
            const rsr_neighborhood nb = e ? RSR_NEIGHBORHOOD_8 : RSR_NEIGHBORHOOD_4;
            if (!batch_maps(opts, sets[si], jobs[si], nb, maps, n, error))
                rc = fail(kProgram, error);
            else rc = threads_rows(sets[si].name, e ? 8 : 4, maps, n, csv);
            free_batch_maps(maps);
        }
    if (csv) std::fclose(csv);
    return rc;
}

} // namespace bench
