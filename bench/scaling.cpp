// SPDX-License-Identifier: MIT
// rsr-bench --scaling: the same maps scaled up (every cell a k x k block),
// fresh instances at each scale; the variants marked in_scaling timed on
// each, with preprocessing time and memory.
#include <cstdio>

#include "bench.hpp"
#include "instances.hpp"
#include "variants.hpp"

namespace bench {

namespace {

// One scaled map in one neighbourhood: preprocess, then each in_scaling
// variant on the same instances (each checked against the baseline). Prints
// a table row and a CSV row. Returns kExitOk, kExitMismatch or kExitUsage.
int scaling_row(const std::string &set, const std::string &map_name, int k, bool eight,
                const Cells &cells, const std::vector<Query> &qs, rsr_path *path, FILE *csv) {
    MapPtr map(make_map(cells, eight ? RSR_NEIGHBORHOOD_8 : RSR_NEIGHBORHOOD_4));
    if (!map) return fail(kProgram, "rsr_map_create", true);
    const uint64_t grid_mem = map_stat(map.get(), RSR_MAP_STAT_MEMORY_BYTES);
    const uint64_t t0 = bench_build_now();
    if (rsr_preprocess(map.get()) != RSR_OK) return fail(kProgram, "rsr_preprocess", true);
    const double prep_ms = bench_build_us(t0) / 1e3;
    const std::string what =
        set + " " + map_name + " x" + std::to_string(k) + (eight ? " 8-conn" : " 4-conn");
    // The baseline first: it records the costs the others are checked against.
    std::vector<double> costs;
    Timed timed[kNumVariants];
    if (!time_queries(map.get(), qs, kVariants[kBaseline].algorithm, path, costs, false, what,
                      timed[kBaseline]))
        return kExitMismatch;
    for (size_t v = 0; v < kNumVariants; ++v)
        if (kVariants[v].in_scaling && v != kBaseline &&
            !time_queries(map.get(), qs, kVariants[v].algorithm, path, costs, true,
                          what + " " + kVariants[v].label, timed[v]))
            return kExitMismatch;
    const unsigned long long mem = map_stat(map.get(), RSR_MAP_STAT_MEMORY_BYTES);
    const unsigned long long retained = map_stat(map.get(), RSR_MAP_STAT_RETAINED);
    const unsigned long long rects = map_stat(map.get(), RSR_MAP_STAT_RECTANGLES);
    const unsigned long long free_cells = map_stat(map.get(), RSR_MAP_STAT_FREE_CELLS);
    const double n = double(cells.width) * double(cells.height);
    const double speedup =
        timed[kRsr].avg_us > 0 ? timed[kBaseline].avg_us / timed[kRsr].avg_us : 0.0;
    std::printf("%-10s %-22s %2d %5d %10.0f %10.2f %10.2f %10llu", set.c_str(), map_name.c_str(),
                eight ? 8 : 4, k, n, prep_ms, double(mem) / 1048576.0, retained);
    for (size_t v = 0; v < kNumVariants; ++v)
        if (kVariants[v].in_scaling) std::printf(" %10.1f", timed[v].avg_us);
    std::printf(" %8.2f\n", speedup);
    std::fflush(stdout);
    if (csv) {
        std::fprintf(csv, "%s,%s,%d,%d,%d,%d,%.0f,%llu,%.4f,%llu,%llu,%llu,%llu,%zu,%.4f",
                     set.c_str(), map_name.c_str(), eight ? 8 : 4, k, cells.width, cells.height, n,
                     free_cells, prep_ms, rects, retained, mem, (unsigned long long)grid_mem,
                     qs.size(), speedup);
        for (size_t v = 0; v < kNumVariants; ++v)
            if (kVariants[v].in_scaling)
                std::fprintf(csv, ",%.3f,%.1f", timed[v].avg_us, timed[v].expanded);
        std::fputc('\n', csv);
    }
    return kExitOk;
}

void print_headers(FILE *csv) {
    if (csv) {
        std::fprintf(csv, "set,map,nb,scale,width,height,cells,free_cells,prep_ms,rectangles,"
                          "retained,memory_bytes,grid_memory_bytes,instances,speedup");
        for (const Variant &v : kVariants)
            if (v.in_scaling) std::fprintf(csv, ",%s_us,%s_expanded", v.key, v.key);
        std::fputc('\n', csv);
    }
    std::printf("%-10s %-22s %2s %5s %10s %10s %10s %10s", "set", "map", "nb", "scale", "cells",
                "prep_ms", "memory_MiB", "retained");
    for (const Variant &v : kVariants)
        if (v.in_scaling) std::printf(" %10s", (std::string(v.key) + "_us").c_str());
    std::printf(" %8s\n", "speedup");
}

} // namespace

int bench_scaling(const BenchOptions &options) {
    const BenchOptions opts = with_defaults(options, options.quick ? 3 : 20, 1);
    std::vector<BenchSet> sets;
    std::vector<std::vector<MapJob>> jobs;
    std::string error;
    if (!load_sets(opts, {"bg512", "rooms", "random"}, sets, jobs, error))
        return fail(kProgram, error);
    FILE *csv = open_result(opts, "scaling.csv", error);
    if (!opts.out.empty() && !csv) return fail(kProgram, error);
    print_headers(csv);
    double total = 0;
    for (const auto &j : jobs)
        for (int k : opts.scales) total += double(j.size()) * k * k;
    Progress progress(total * (int(opts.nb4) + int(opts.nb8)));
    const PathPtr path = new_path();
    if (!path) return fail(kProgram, "rsr_path_create", true);
    int rc = kExitOk;
    for (size_t si = 0; si < sets.size() && rc == kExitOk; ++si)
        for (const MapJob &job : jobs[si]) {
            Cells base;
            if (!load_cells(job, 1, base, error)) {
                rc = fail(kProgram, error);
                break;
            }
            for (size_t ki = 0; ki < opts.scales.size() && rc == kExitOk; ++ki) {
                const int k = opts.scales[ki];
                const Cells cells = k > 1 ? scale_cells(base, k) : base;
                const std::vector<Query> qs = random_instances(
                    cells, size_t(opts.instances), instance_seed(opts.seed, job.name, k));
                for (int e = 0; e < 2 && rc == kExitOk; ++e) {
                    if (!opts.wants(e == 1)) continue;
                    rc =
                        scaling_row(sets[si].name, job.name, k, e == 1, cells, qs, path.get(), csv);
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

} // namespace bench
