// SPDX-License-Identifier: MIT
// rsr-bench --updates: random cell toggles through rsr_update_cell on the
// maps nearest 512x512, timed one by one against a full rsr_preprocess;
// then RSR on the churned map against RSR on a fresh preprocess of the same
// grid (queries and reduced graph), both checked against librsr's A*.
#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "bench.hpp"
#include "instances.hpp"

namespace bench {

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
        const MapPtr m(make_map(cells, nb));
        if (!m) return -1;
        const uint64_t t0 = bench_build_now();
        const rsr_status st = rsr_preprocess(m.get());
        ms.push_back(bench_build_us(t0) / 1e3);
        if (st != RSR_OK) return -1;
    }
    return median(ms);
}

struct UpdateRow {
    std::vector<double> block_us, free_us, all_us;
    double prep_ms = 0;
    // rsr_map_maintain after the churn: what the updates left of the
    // landmarks' repairs, finished before the queries are timed.
    double maintain_ms = 0;
    uint64_t retained_churned = 0, retained_fresh = 0, rects_churned = 0, rects_fresh = 0;
    Timed astar, churned, fresh;
    // The default search (RSR_ALGORITHM_AUTO) on both maps.
    Timed churned_default, fresh_default;
    // What RSR_ALGORITHM_AUTO runs on each (probed by rsr_preprocess: the
    // churned map's was chosen before the churn).
    uint64_t default_churned = 0, default_fresh = 0;
};

// The slower of churned against fresh, as a ratio of average query times
// (1.10 = churned 10% slower); both timed twice, alternating, best kept, so
// that a noisy neighbour on the machine does not decide it.
bool time_pair(const rsr_map *churned, const rsr_map *fresh, const std::vector<Query> &qs,
               rsr_algorithm alg, rsr_path *path, std::vector<double> &costs,
               const std::string &what, Timed &out_churned, Timed &out_fresh) {
    for (int round = 0; round < 2; ++round) {
        Timed c, f;
        if (!time_queries(churned, qs, alg, path, costs, true, what + " after churn", c) ||
            !time_queries(fresh, qs, alg, path, costs, true, what + " fresh", f))
            return false;
        if (round == 0 || c.avg_us < out_churned.avg_us) out_churned = c;
        if (round == 0 || f.avg_us < out_fresh.avg_us) out_fresh = f;
    }
    return true;
}

// Toggles random cells of `map` (mirrored in `cells`), timing each update.
bool churn(rsr_map *map, Cells &cells, int toggles, uint64_t seed, UpdateRow &row) {
    Rng rng(seed);
    std::vector<double> us;
    std::vector<uint8_t> blocking;
    us.reserve(size_t(toggles));
    const uint64_t block = begin_block();
    for (int i = 0; i < toggles; ++i) {
        const int32_t x = int32_t(rng.below(uint64_t(cells.width)));
        const int32_t y = int32_t(rng.below(uint64_t(cells.height)));
        uint8_t &cell = cells.blocked[size_t(y) * size_t(cells.width) + size_t(x)];
        const int want = !cell;
        const uint64_t t0 = bench_now();
        const rsr_status st = rsr_update_cell(map, x, y, want);
        const double t = bench_us(t0);
        if (st != RSR_OK) return false;
        cell = uint8_t(want);
        us.push_back(t);
        blocking.push_back(uint8_t(want));
    }
    std::vector<double *> samples;
    for (double &u : us) samples.push_back(&u);
    end_block(block, samples);
    for (size_t i = 0; i < us.size(); ++i) {
        (blocking[i] ? row.block_us : row.free_us).push_back(us[i]);
        row.all_us.push_back(us[i]);
    }
    return true;
}

// Churns one map, then compares queries and the reduced graph with a fresh
// preprocess of the same grid. Returns kExitOk, kExitMismatch or kExitUsage.
int update_map(const BenchOptions &opts, const std::string &what, Cells cells, rsr_neighborhood nb,
               rsr_path *path, UpdateRow &row) {
    row.prep_ms = fresh_preprocess_ms(cells, nb, opts.quick ? 1 : 5);
    const MapPtr map(make_map(cells, nb));
    if (!map || row.prep_ms < 0 || rsr_preprocess(map.get()) != RSR_OK)
        return fail(kProgram, what + ": preprocess", true);
    if (!churn(map.get(), cells, opts.toggles, opts.seed ^ hash_string(what), row))
        return fail(kProgram, what + ": rsr_update_cell", true);
    const uint64_t t0 = bench_build_now();
    if (rsr_map_maintain(map.get(), UINT64_MAX) != RSR_OK)
        return fail(kProgram, what + ": rsr_map_maintain", true);
    row.maintain_ms = bench_build_us(t0) / 1e3;
    const MapPtr fresh(make_map(cells, nb));
    if (!fresh || rsr_preprocess(fresh.get()) != RSR_OK)
        return fail(kProgram, what + ": fresh preprocess", true);
    row.retained_churned = map_stat(map.get(), RSR_MAP_STAT_RETAINED);
    row.retained_fresh = map_stat(fresh.get(), RSR_MAP_STAT_RETAINED);
    row.rects_churned = map_stat(map.get(), RSR_MAP_STAT_RECTANGLES);
    row.rects_fresh = map_stat(fresh.get(), RSR_MAP_STAT_RECTANGLES);
    row.default_churned = map_stat(map.get(), RSR_MAP_STAT_DEFAULT_ALGORITHM);
    row.default_fresh = map_stat(fresh.get(), RSR_MAP_STAT_DEFAULT_ALGORITHM);
    const std::vector<Query> qs =
        random_instances(cells, size_t(opts.instances), opts.seed ^ hash_string(what + "/q"));
    std::vector<double> costs;
    const bool ok =
        time_queries(fresh.get(), qs, RSR_ALGORITHM_ASTAR, path, costs, false, what, row.astar) &&
        time_pair(map.get(), fresh.get(), qs, RSR_ALGORITHM_RSR, path, costs, what, row.churned,
                  row.fresh) &&
        time_pair(map.get(), fresh.get(), qs, RSR_ALGORITHM_AUTO, path, costs, what + " default",
                  row.churned_default, row.fresh_default);
    return ok ? kExitOk : kExitMismatch;
}

char algorithm_letter(uint64_t a) {
    switch (a) {
    case RSR_ALGORITHM_ASTAR: return 'A';
    case RSR_ALGORITHM_RSR: return 'R';
    case RSR_ALGORITHM_JPS: return 'J';
    case RSR_ALGORITHM_JPS_PLUS: return 'P';
    case RSR_ALGORITHM_JPS_PRUNED: return 'B'; // pruned by the block tree
    case RSR_ALGORITHM_WAVEFRONT: return 'W';
    case RSR_ALGORITHM_JPS_LANDMARKS: return 'L';
    }
    return '?';
}

void print_update_row(const std::string &set, const std::string &map, int nb, const UpdateRow &r,
                      FILE *csv) {
    const double med = median(r.all_us), p99 = percentile(r.all_us, 99.0);
    std::printf(
        "%-8s %-22s %2d %9.2f %9.2f %9.2f %9.2f %10.3f %9.0fx %8llu %8llu %8.2f %8.2f "
        "%7.3f %7.3f %7.3f %c/%c %8.3f\n",
        set.c_str(), map.c_str(), nb, med, p99, median(r.block_us), median(r.free_us), r.prep_ms,
        med > 0 ? r.prep_ms * 1e3 / med : 0.0, (unsigned long long)r.retained_churned,
        (unsigned long long)r.retained_fresh, r.astar.avg_us / r.churned.avg_us,
        r.astar.avg_us / r.fresh.avg_us, r.churned.avg_us / r.fresh.avg_us,
        r.fresh.expanded > 0 ? r.churned.expanded / r.fresh.expanded : 0.0,
        r.churned_default.avg_us / r.fresh_default.avg_us, algorithm_letter(r.default_churned),
        algorithm_letter(r.default_fresh), r.maintain_ms);
    std::fflush(stdout);
    if (!csv) return;
    std::fprintf(csv,
                 "%s,%s,%d,%zu,%.3f,%.3f,%.3f,%.3f,%.3f,%.4f,%llu,%llu,%llu,%llu,%.3f,%.3f,"
                 "%.3f,%.3f,%.3f,%.3f\n",
                 set.c_str(), map.c_str(), nb, r.all_us.size(), med, p99, median(r.block_us),
                 median(r.free_us), mean(r.all_us), r.prep_ms,
                 (unsigned long long)r.retained_churned, (unsigned long long)r.retained_fresh,
                 (unsigned long long)r.rects_churned, (unsigned long long)r.rects_fresh,
                 r.astar.avg_us, r.churned.avg_us, r.fresh.avg_us, r.churned_default.avg_us,
                 r.fresh_default.avg_us, r.maintain_ms);
}

} // namespace

int bench_updates(const BenchOptions &options) {
    const BenchOptions opts = with_defaults(options, options.quick ? 20 : 200,
                                            options.quick ? 1 : 3, options.quick ? 100 : 1000);
    std::vector<BenchSet> sets;
    std::vector<std::vector<MapJob>> jobs;
    std::string error;
    BenchOptions all_maps = opts;
    all_maps.max_maps = 0; // choose the maps nearest 512x512 below, not the first ones
    if (!load_sets(all_maps, {"dao", "bg512", "rooms", "random", "mazes"}, sets, jobs, error))
        return fail(kProgram, error);
    FILE *csv = open_result(opts, "updates.csv", error);
    if (!opts.out.empty() && !csv) return fail(kProgram, error);
    if (csv)
        std::fprintf(csv, "set,map,nb,updates,median_us,p99_us,median_block_us,median_free_us,"
                          "mean_us,preprocess_ms,retained_churned,retained_fresh,rects_churned,"
                          "rects_fresh,astar_us,rsr_churned_us,rsr_fresh_us,default_churned_us,"
                          "default_fresh_us,maintain_ms\n");
    for (auto &j : jobs) j = maps_near_512(std::move(j), size_t(opts.max_maps));
    double total = 0;
    for (const auto &j : jobs) total += double(j.size());
    Progress progress(total * (int(opts.nb4) + int(opts.nb8)));
    std::printf("%d random toggles per map; query speedups over librsr's A* on %d random "
                "instances after the churn\n",
                opts.toggles, opts.instances);
    std::printf("drift: churned over fresh query time, RSR (time, nodes expanded) and the "
                "default search (dflt: what it runs, churned/fresh: A*, RSR, JPS, P = JPS+,\n"
                "B = JPS pruned by the block tree, L = JPS with landmarks, W = wavefront);\n"
                "maint_ms: rsr_map_maintain after the churn, before the queries\n");
    std::printf("%-8s %-22s %2s %9s %9s %9s %9s %10s %10s %8s %8s %8s %8s %7s %7s %7s %s %8s\n",
                "set", "map", "nb", "med_us", "p99_us", "block_us", "free_us", "prep_ms",
                "prep/upd", "ret_chn", "ret_new", "spd_chn", "spd_new", "drift", "dr_exp",
                "dr_dflt", "dflt", "maint_ms");
    const PathPtr path = new_path();
    if (!path) return fail(kProgram, "rsr_path_create", true);
    int rc = kExitOk;
    for (size_t si = 0; si < sets.size() && rc == kExitOk; ++si) {
        std::vector<double> pooled[2];
        for (const MapJob &job : jobs[si]) {
            Cells cells;
            if (!load_cells(job, sets[si].scale, cells, error)) {
                rc = fail(kProgram, error);
                break;
            }
            for (int e = 0; e < 2 && rc == kExitOk; ++e) {
                if (!opts.wants(e == 1)) continue;
                UpdateRow row;
                const std::string what =
                    sets[si].name + " " + job.name + (e ? " 8-conn" : " 4-conn");
                rc = update_map(opts, what, cells, e ? RSR_NEIGHBORHOOD_8 : RSR_NEIGHBORHOOD_4,
                                path.get(), row);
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

} // namespace bench
