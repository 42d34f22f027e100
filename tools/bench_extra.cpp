// SPDX-License-Identifier: MIT
// rsr bench --scaling, --updates and --threads.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "bench.hpp"

namespace tools {

namespace {

constexpr double kCostTolerance = 1e-6;

uint64_t stat(const rsr_map *m, rsr_map_stat key) {
    uint64_t v = 0;
    rsr_map_get_stat(m, key, &v);
    return v;
}

// The sets a mode runs when --sets is absent.
std::vector<std::string> mode_sets(const BenchOptions &opts, std::vector<std::string> fallback) {
    return opts.sets_given ? opts.sets : fallback;
}

// Times `alg` on every query; false (after printing the culprit) when a
// cost differs from `want` or a query fails.
struct Timed {
    double avg_us = 0, expanded = 0;
};

bool time_queries(const rsr_map *map, const std::vector<Query> &qs, rsr_algorithm alg,
                  rsr_path *path, std::vector<double> &costs, bool check, const std::string &what,
                  Timed &out) {
    double total = 0, expanded = 0;
    // Untimed: the path's first search on a larger map allocates its
    // scratch, and the farthest pair surely searches.
    const Query *far = qs.empty() ? nullptr : &qs[0];
    for (const Query &q : qs)
        if (std::abs(q.gx - q.sx) + std::abs(q.gy - q.sy) >
            std::abs(far->gx - far->sx) + std::abs(far->gy - far->sy))
            far = &q;
    if (far) rsr_find_path_with(map, far->sx, far->sy, far->gx, far->gy, alg, path);
    for (size_t i = 0; i < qs.size(); ++i) {
        const Query &q = qs[i];
        const uint64_t t0 = bench_now();
        const rsr_status st = rsr_find_path_with(map, q.sx, q.sy, q.gx, q.gy, alg, path);
        total += bench_us(t0);
        expanded += double(rsr_path_nodes_expanded(path));
        const double c = st == RSR_OK ? rsr_path_cost(path) : -1.0;
        if (!check) {
            costs.push_back(c);
        } else if (st != RSR_OK || std::fabs(c - costs[i]) > kCostTolerance * (1.0 + costs[i])) {
            std::fprintf(stderr,
                         "\nWRONG ANSWER (a librsr bug, please report it): %s, query (%d, %d) -> "
                         "(%d, %d): cost %.9f, A* says %.9f\n",
                         what.c_str(), q.sx, q.sy, q.gx, q.gy, c, costs[i]);
            return false;
        }
    }
    out.avg_us = qs.empty() ? 0 : total / double(qs.size());
    out.expanded = qs.empty() ? 0 : expanded / double(qs.size());
    return true;
}

// Loads the sets of a mode with their jobs, failing on the first bad one.
bool load_sets(const BenchOptions &opts, const std::vector<std::string> &specs,
               std::vector<BenchSet> &sets, std::vector<std::vector<MapJob>> &jobs,
               std::string &error) {
    for (const std::string &spec : specs) {
        BenchSet s;
        std::vector<MapJob> j;
        if (!find_set(opts, spec, s, error) || !set_jobs(opts, s, j, error)) return false;
        sets.push_back(s);
        jobs.push_back(std::move(j));
    }
    return true;
}

struct PathHolder {
    rsr_path *p = nullptr;
    PathHolder() { rsr_path_create(&p); }
    ~PathHolder() { rsr_path_destroy(p); }
};

const rsr_neighborhood kNbs[2] = {RSR_NEIGHBORHOOD_4, RSR_NEIGHBORHOOD_8};

bool nb_enabled(const BenchOptions &opts, int e) { return e ? opts.nb8 : opts.nb4; }

} // namespace

// ---------------------------------------------------------------- scaling

namespace {

// One scaled map in one neighbourhood: preprocess, then A* and RSR on the
// same instances (RSR checked against A*). Prints a table row and a CSV
// row. Returns kExitOk, kExitMismatch or kExitUsage.
int scaling_row(const std::string &set, const std::string &map_name, int k, int e,
                const Cells &cells, const std::vector<Query> &qs, rsr_path *path, FILE *csv) {
    rsr_map *map = make_map(cells, kNbs[e]);
    if (!map) return fail("bench", "rsr_map_create", true);
    const uint64_t grid_mem = stat(map, RSR_MAP_STAT_MEMORY_BYTES);
    const uint64_t t0 = bench_now();
    if (rsr_preprocess(map) != RSR_OK) {
        rsr_map_destroy(map);
        return fail("bench", "rsr_preprocess", true);
    }
    const double prep_ms = bench_us(t0) / 1e3;
    std::vector<double> costs;
    Timed a, r;
    const std::string what =
        set + " " + map_name + " x" + std::to_string(k) + (e ? " 8-conn" : " 4-conn");
    const bool ok = time_queries(map, qs, RSR_ALGORITHM_ASTAR, path, costs, false, what, a) &&
                    time_queries(map, qs, RSR_ALGORITHM_RSR, path, costs, true, what, r);
    const unsigned long long mem = stat(map, RSR_MAP_STAT_MEMORY_BYTES);
    const unsigned long long retained = stat(map, RSR_MAP_STAT_RETAINED);
    const unsigned long long rects = stat(map, RSR_MAP_STAT_RECTANGLES);
    const unsigned long long free_cells = stat(map, RSR_MAP_STAT_FREE_CELLS);
    rsr_map_destroy(map);
    if (!ok) return kExitMismatch;
    const double n = double(cells.width) * double(cells.height);
    const double speedup = r.avg_us > 0 ? a.avg_us / r.avg_us : 0.0;
    std::printf("%-10s %-22s %2d %5d %10.0f %10.2f %10.2f %10llu %10.1f %10.1f %8.2f\n",
                set.c_str(), map_name.c_str(), e ? 8 : 4, k, n, prep_ms, double(mem) / 1048576.0,
                retained, a.avg_us, r.avg_us, speedup);
    std::fflush(stdout);
    if (csv)
        std::fprintf(csv, "%s,%s,%d,%d,%d,%d,%.0f,%llu,%.4f,%llu,%llu,%llu,%llu,%zu,%.3f,%.3f,"
                          "%.4f,%.1f,%.1f\n",
                     set.c_str(), map_name.c_str(), e ? 8 : 4, k, cells.width, cells.height, n,
                     free_cells, prep_ms, rects, retained, mem, (unsigned long long)grid_mem,
                     qs.size(), a.avg_us, r.avg_us, speedup, a.expanded, r.expanded);
    return kExitOk;
}

} // namespace

int bench_scaling(const BenchOptions &options) {
    const BenchOptions opts = with_defaults(options, options.quick ? 3 : 20, 1);
    std::vector<BenchSet> sets;
    std::vector<std::vector<MapJob>> jobs;
    std::string error;
    if (!load_sets(opts, mode_sets(opts, {"bg512", "rooms", "random"}), sets, jobs, error))
        return fail("bench", error);
    FILE *csv = open_result(opts, "scaling.csv", error);
    if (!opts.out.empty() && !csv) return fail("bench", error);
    if (csv)
        std::fprintf(csv, "set,map,nb,scale,width,height,cells,free_cells,prep_ms,rectangles,"
                          "retained,memory_bytes,grid_memory_bytes,instances,astar_us,rsr_us,"
                          "speedup,astar_expanded,rsr_expanded\n");
    double total = 0;
    for (const auto &j : jobs)
        for (int k : opts.scales) total += double(j.size()) * k * k;
    Progress progress(total * (int(opts.nb4) + int(opts.nb8)));
    PathHolder path;
    std::printf("%-10s %-22s %2s %5s %10s %10s %10s %10s %10s %10s %8s\n", "set", "map", "nb",
                "scale", "cells", "prep_ms", "memory_MiB", "retained", "astar_us", "rsr_us",
                "speedup");
    int rc = kExitOk;
    for (size_t si = 0; si < sets.size() && rc == kExitOk; ++si)
        for (const MapJob &job : jobs[si]) {
            Cells base;
            if (!load_cells(job, 1, base, error)) {
                rc = fail("bench", error);
                break;
            }
            for (size_t ki = 0; ki < opts.scales.size() && rc == kExitOk; ++ki) {
                const int k = opts.scales[ki];
                const Cells cells = k > 1 ? scale_cells(base, k) : base;
                const std::vector<Query> qs = random_instances(
                    cells, size_t(opts.instances),
                    opts.seed ^ hash_string(job.name) ^ (uint64_t(k) * 0x9e3779b97f4a7c15ULL));
                for (int e = 0; e < 2 && rc == kExitOk; ++e) {
                    if (!nb_enabled(opts, e)) continue;
                    rc = scaling_row(sets[si].name, job.name, k, e, cells, qs, path.p, csv);
                    progress.add(double(k) * k);
                    progress.report("scaling " + sets[si].name + " " + job.name + " x" +
                                    std::to_string(k));
                }
            }
            if (rc != kExitOk) break;
        }
    if (csv) std::fclose(csv);
    if (rc == kExitOk) progress.report("done", true);
    return rc;
}

// ---------------------------------------------------------------- updates

namespace {

// The maps of a set nearest to 512x512 (dao has none of exactly that size).
std::vector<MapJob> maps_near_512(std::vector<MapJob> jobs, size_t count) {
    std::vector<std::pair<long, size_t>> order;
    for (size_t i = 0; i < jobs.size(); ++i) {
        Cells c;
        std::string error;
        if (!load_cells(jobs[i], 1, c, error)) continue;
        order.push_back({std::labs(c.width - 512L) + std::labs(c.height - 512L), i});
    }
    std::stable_sort(order.begin(), order.end());
    std::vector<MapJob> out;
    for (size_t i = 0; i < order.size() && out.size() < count; ++i)
        out.push_back(jobs[order[i].second]);
    return out;
}

// Median time (ms) of rsr_preprocess on fresh maps of `cells`.
double fresh_preprocess_ms(const Cells &cells, rsr_neighborhood nb, int reps) {
    std::vector<double> ms;
    for (int i = 0; i < reps; ++i) {
        rsr_map *m = make_map(cells, nb);
        if (!m) return -1;
        const uint64_t t0 = bench_now();
        const rsr_status st = rsr_preprocess(m);
        ms.push_back(bench_us(t0) / 1e3);
        rsr_map_destroy(m);
        if (st != RSR_OK) return -1;
    }
    return median(ms);
}

struct UpdateRow {
    std::vector<double> block_us, free_us, all_us;
    double prep_ms = 0;
    uint64_t retained_churned = 0, retained_fresh = 0, rects_churned = 0, rects_fresh = 0;
    Timed astar, churned, fresh;
};

// Toggles random cells of `map` (mirrored in `cells`), timing each update.
bool churn(rsr_map *map, Cells &cells, int toggles, uint64_t seed, UpdateRow &row) {
    Rng rng(seed);
    for (int i = 0; i < toggles; ++i) {
        const int32_t x = int32_t(rng.below(uint64_t(cells.width)));
        const int32_t y = int32_t(rng.below(uint64_t(cells.height)));
        uint8_t &cell = cells.blocked[size_t(y) * size_t(cells.width) + size_t(x)];
        const int want = !cell;
        const uint64_t t0 = bench_now();
        const rsr_status st = rsr_update_cell(map, x, y, want);
        const double us = bench_us(t0);
        if (st != RSR_OK) return false;
        cell = uint8_t(want);
        (want ? row.block_us : row.free_us).push_back(us);
        row.all_us.push_back(us);
    }
    return true;
}

// Churns one map, then compares queries and the reduced graph with a fresh
// preprocess of the same grid. Returns kExitOk, kExitMismatch or kExitUsage.
int update_map(const BenchOptions &opts, const std::string &what, Cells cells, rsr_neighborhood nb,
               rsr_path *path, UpdateRow &row) {
    row.prep_ms = fresh_preprocess_ms(cells, nb, opts.quick ? 1 : 5);
    rsr_map *map = make_map(cells, nb);
    if (!map || row.prep_ms < 0 || rsr_preprocess(map) != RSR_OK) {
        rsr_map_destroy(map);
        return fail("bench", what + ": preprocess", true);
    }
    if (!churn(map, cells, opts.toggles, opts.seed ^ hash_string(what), row)) {
        rsr_map_destroy(map);
        return fail("bench", what + ": rsr_update_cell", true);
    }
    rsr_map *fresh = make_map(cells, nb);
    if (!fresh || rsr_preprocess(fresh) != RSR_OK) {
        rsr_map_destroy(map);
        rsr_map_destroy(fresh);
        return fail("bench", what + ": fresh preprocess", true);
    }
    row.retained_churned = stat(map, RSR_MAP_STAT_RETAINED);
    row.retained_fresh = stat(fresh, RSR_MAP_STAT_RETAINED);
    row.rects_churned = stat(map, RSR_MAP_STAT_RECTANGLES);
    row.rects_fresh = stat(fresh, RSR_MAP_STAT_RECTANGLES);
    const std::vector<Query> qs =
        random_instances(cells, size_t(opts.instances), opts.seed ^ hash_string(what + "/q"));
    std::vector<double> costs;
    const bool ok =
        time_queries(fresh, qs, RSR_ALGORITHM_ASTAR, path, costs, false, what, row.astar) &&
        time_queries(map, qs, RSR_ALGORITHM_RSR, path, costs, true, what + " after churn",
                     row.churned) &&
        time_queries(fresh, qs, RSR_ALGORITHM_RSR, path, costs, true, what + " fresh", row.fresh);
    rsr_map_destroy(map);
    rsr_map_destroy(fresh);
    return ok ? kExitOk : kExitMismatch;
}

void print_update_row(const std::string &set, const std::string &map, int nb, const UpdateRow &r,
                      FILE *csv) {
    const double med = median(r.all_us), p99 = percentile(r.all_us, 99.0);
    std::printf("%-8s %-22s %2d %9.2f %9.2f %9.2f %9.2f %10.3f %9.0fx %8llu %8llu %8.2f %8.2f\n",
                set.c_str(), map.c_str(), nb, med, p99, median(r.block_us), median(r.free_us),
                r.prep_ms, med > 0 ? r.prep_ms * 1e3 / med : 0.0,
                (unsigned long long)r.retained_churned, (unsigned long long)r.retained_fresh,
                r.astar.avg_us / r.churned.avg_us, r.astar.avg_us / r.fresh.avg_us);
    std::fflush(stdout);
    if (!csv) return;
    std::fprintf(csv, "%s,%s,%d,%zu,%.3f,%.3f,%.3f,%.3f,%.3f,%.4f,%llu,%llu,%llu,%llu,%.3f,%.3f,"
                      "%.3f\n",
                 set.c_str(), map.c_str(), nb, r.all_us.size(), med, p99,
                 median(r.block_us), median(r.free_us), mean(r.all_us), r.prep_ms,
                 (unsigned long long)r.retained_churned, (unsigned long long)r.retained_fresh,
                 (unsigned long long)r.rects_churned, (unsigned long long)r.rects_fresh,
                 r.astar.avg_us, r.churned.avg_us, r.fresh.avg_us);
}

} // namespace

int bench_updates(const BenchOptions &options) {
    const BenchOptions opts =
        with_defaults(options, options.quick ? 20 : 200, options.quick ? 1 : 3,
                      options.quick ? 100 : 1000);
    std::vector<BenchSet> sets;
    std::vector<std::vector<MapJob>> jobs;
    std::string error;
    BenchOptions all_maps = opts;
    all_maps.max_maps = 0; // choose the maps nearest 512x512 below, not the first ones
    if (!load_sets(all_maps, mode_sets(opts, {"dao", "bg512", "rooms", "random", "mazes"}), sets,
                   jobs, error))
        return fail("bench", error);
    FILE *csv = open_result(opts, "updates.csv", error);
    if (!opts.out.empty() && !csv) return fail("bench", error);
    if (csv)
        std::fprintf(csv, "set,map,nb,updates,median_us,p99_us,median_block_us,median_free_us,"
                          "mean_us,preprocess_ms,retained_churned,retained_fresh,rects_churned,"
                          "rects_fresh,astar_us,rsr_churned_us,rsr_fresh_us\n");
    for (auto &j : jobs) j = maps_near_512(std::move(j), size_t(opts.max_maps));
    double total = 0;
    for (const auto &j : jobs) total += double(j.size());
    Progress progress(total * (int(opts.nb4) + int(opts.nb8)));
    std::printf("%d random toggles per map; query speedups over librsr's A* on %d random "
                "instances after the churn\n",
                opts.toggles, opts.instances);
    std::printf("%-8s %-22s %2s %9s %9s %9s %9s %10s %10s %8s %8s %8s %8s\n", "set", "map", "nb",
                "med_us", "p99_us", "block_us", "free_us", "prep_ms", "prep/upd", "ret_chn",
                "ret_new", "spd_chn", "spd_new");
    PathHolder path;
    int rc = kExitOk;
    for (size_t si = 0; si < sets.size() && rc == kExitOk; ++si) {
        std::vector<double> pooled[2];
        for (const MapJob &job : jobs[si]) {
            Cells cells;
            if (!load_cells(job, sets[si].scale, cells, error)) {
                rc = fail("bench", error);
                break;
            }
            for (int e = 0; e < 2 && rc == kExitOk; ++e) {
                if (!nb_enabled(opts, e)) continue;
                UpdateRow row;
                const std::string what =
                    sets[si].name + " " + job.name + (e ? " 8-conn" : " 4-conn");
                rc = update_map(opts, what, cells, kNbs[e], path.p, row);
                if (rc != kExitOk) break;
                print_update_row(sets[si].name, job.name, e ? 8 : 4, row, csv);
                pooled[e].insert(pooled[e].end(), row.all_us.begin(), row.all_us.end());
                progress.add(1);
                progress.report("updates " + what);
            }
            if (rc != kExitOk) break;
        }
        for (int e = 0; e < 2 && rc == kExitOk; ++e)
            if (!pooled[e].empty())
                std::printf("%-8s %-22s %2d %9.2f %9.2f   (all %zu updates of the set)\n",
                            sets[si].name.c_str(), "ALL", e ? 8 : 4, median(pooled[e]),
                            percentile(pooled[e], 99.0), pooled[e].size());
    }
    if (csv) std::fclose(csv);
    if (rc == kExitOk) progress.report("done", true);
    return rc;
}

// ---------------------------------------------------------------- threads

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

bool same_costs(const std::vector<std::vector<double>> &a, const std::vector<std::vector<double>> &b) {
    for (size_t i = 0; i < a.size(); ++i)
        for (size_t j = 0; j < a[i].size(); ++j)
            if (std::fabs(a[i][j] - b[i][j]) > kCostTolerance * (1.0 + a[i][j])) return false;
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
            std::fprintf(stderr, "rsr bench: %s: batch answers failed or differ between 1 and 2 "
                                 "threads (a librsr bug)\n",
                         set.c_str());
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
    if (!load_sets(opts, mode_sets(opts, {"bg512", "rooms"}), sets, jobs, error))
        return fail("bench", error);
    FILE *csv = open_result(opts, "threads.csv", error);
    if (!opts.out.empty() && !csv) return fail("bench", error);
    if (csv) std::fprintf(csv, "set,nb,algorithm,threads,queries,seconds,queries_per_s\n");
    std::printf("%-8s %2s %-6s %7s %8s %10s %12s %8s\n", "set", "nb", "alg", "threads", "queries",
                "wall_s", "queries/s", "scaling");
    int rc = kExitOk;
    for (size_t si = 0; si < sets.size() && rc == kExitOk; ++si)
        for (int e = 0; e < 2 && rc == kExitOk; ++e) {
            if (!nb_enabled(opts, e)) continue;
            std::vector<BatchMap> maps;
            size_t n = 0;
            if (!batch_maps(opts, sets[si], jobs[si], kNbs[e], maps, n, error))
                rc = fail("bench", error);
            else
                rc = threads_rows(sets[si].name, e ? 8 : 4, maps, n, csv);
            free_batch_maps(maps);
        }
    if (csv) std::fclose(csv);
    return rc;
}

} // namespace tools
