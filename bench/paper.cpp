// SPDX-License-Identifier: MIT
// The paper's comparison: every variant of variants.hpp (the textbook A*,
// librsr's A*, the four RSR variants) on the same instances, 4- and
// 8-connected, with every cost checked against librsr's A*.
#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>

#include <sys/stat.h>

#include "bench.hpp"
#include "bench_c.h" // evict_caches
#include "instances.hpp"
#include "textbook_astar.hpp"
#include "variants.hpp"

namespace bench {

namespace {

// Published optima are rounded, and on long maze paths summed in floats:
// 5e-3 absolute, plus 1e-5 relative (0.02 on a 2,000-long path).
constexpr double kPublishedTolerance = 5e-3;
constexpr double kPublishedRelative = 1e-5;

// The paper's three sets appear twice in a full run: as published and x3.
const std::vector<std::string> kDefaultSets = {"dao",       "bg512",      "rooms",
                                               "random",    "mazes",      "adaptive-depth",
                                               "bgmaps",    "rooms256",   "adaptive-depth:x3",
                                               "bgmaps:x3", "rooms256:x3"};

// Everything measured for one (set, neighbourhood).
struct Tally {
    std::vector<double> time[kNumVariants];      // us, every instance
    std::vector<double> time_excl[kNumVariants]; // us, without same-rectangle ones
    double expanded[kNumVariants] = {};
    size_t same_rect = 0;
    size_t unsolvable = 0; // published unsolvable rows, checked but not timed
    size_t maps = 0;
    double prep_ms = 0, prep_max_ms = 0, rects = 0, retained = 0, retained_nopr = 0;
    double memory = 0, grid_memory = 0, free_cells = 0, cells = 0;
};

// One map in one neighbourhood: the preprocessed map, and a copy with its
// own options for each variant that is not on_base_map (the ERR variants).
struct Prepared {
    MapPtr base;
    MapPtr copies[kNumVariants];
    double prep_ms = 0;
    const rsr_map *map(size_t v) const {
        return on_base_map(kVariants[v]) ? base.get() : copies[v].get();
    }
};

// A variant without perimeter reduction, whose map counts the retained
// nodes before that reduction; kNumVariants when there is none.
constexpr size_t no_pr_variant() {
    for (size_t v = 0; v < kNumVariants; ++v)
        if (!kVariants[v].textbook && !kVariants[v].pr) return v;
    return kNumVariants;
}

uint64_t retained_nopr(const Prepared &p) {
    constexpr size_t v = no_pr_variant();
    return v < kNumVariants ? map_stat(p.map(v), RSR_MAP_STAT_RETAINED) : 0;
}

bool prepare(const Cells &cells, rsr_neighborhood nb, Prepared &p, Tally &t, std::string &error) {
    MapPtr base(make_map(cells, nb));
    if (!base) {
        error = std::string("rsr_map_create: ") + rsr_last_error();
        return false;
    }
    const uint64_t grid_memory = map_stat(base.get(), RSR_MAP_STAT_MEMORY_BYTES);
    const uint64_t t0 = bench_build_now();
    if (rsr_preprocess(base.get()) != RSR_OK) {
        error = std::string("rsr_preprocess: ") + rsr_last_error();
        return false;
    }
    p.prep_ms = bench_build_us(t0) / 1e3;
    for (size_t v = 0; v < kNumVariants; ++v) {
        if (on_base_map(kVariants[v])) continue;
        rsr_map *copy = nullptr;
        if (rsr_map_copy(base.get(), &copy) != RSR_OK ||
            rsr_map_set_option(copy, RSR_OPTION_PERIMETER_REDUCTION, kVariants[v].pr) != RSR_OK ||
            rsr_map_set_option(copy, RSR_OPTION_ONLINE_PRUNING, kVariants[v].op) != RSR_OK) {
            rsr_map_destroy(copy);
            error = std::string("variant ") + kVariants[v].key + ": " + rsr_last_error();
            return false;
        }
        p.copies[v].reset(copy);
    }
    ++t.maps;
    t.prep_ms += p.prep_ms;
    if (p.prep_ms > t.prep_max_ms) t.prep_max_ms = p.prep_ms;
    p.base = std::move(base);
    t.rects += double(map_stat(p.base.get(), RSR_MAP_STAT_RECTANGLES));
    t.retained += double(map_stat(p.base.get(), RSR_MAP_STAT_RETAINED));
    t.retained_nopr += double(retained_nopr(p));
    t.memory += double(map_stat(p.base.get(), RSR_MAP_STAT_MEMORY_BYTES));
    t.grid_memory += double(grid_memory);
    t.free_cells += double(map_stat(p.base.get(), RSR_MAP_STAT_FREE_CELLS));
    t.cells += double(cells.width) * double(cells.height);
    return true;
}

struct Answer {
    double us = 0, cost = -1;
    uint64_t expanded = 0;
};

Answer run_variant(size_t v, const Prepared &p, const Cells &cells, bool eight, const Query &q,
                   rsr_path *path) {
    Answer a;
    if (kVariants[v].textbook) {
        const uint64_t t0 = bench_now();
        const TextbookResult r = textbook_astar(cells, eight, q.sx, q.sy, q.gx, q.gy);
        a.us = bench_us(t0);
        a.cost = r.found ? r.cost : -1;
        a.expanded = r.expanded;
        return a;
    }
    const uint64_t t0 = bench_now();
    const rsr_status st =
        rsr_find_path_with(p.map(v), q.sx, q.sy, q.gx, q.gy, kVariants[v].algorithm, path);
    a.us = bench_us(t0);
    a.cost = st == RSR_OK ? rsr_path_cost(path) : -1;
    a.expanded = rsr_path_nodes_expanded(path);
    return a;
}

bool unsolvable_row(const Query &q) { return q.optimum == 0.0 && (q.sx != q.gx || q.sy != q.gy); }

// One untimed query per variant (the farthest pair, see farthest()) keeps
// the one-off growth of each path's scratch out of the per-query times.
// The textbook A* allocates afresh on every query: nothing to warm.
void warm_up(const Prepared &p, const Cells &cells, bool eight, const std::vector<Query> &qs,
             PathPtr *paths) {
    if (const Query *far = farthest(qs))
        for (size_t v = 0; v < kNumVariants; ++v)
            if (!kVariants[v].textbook) run_variant(v, p, cells, eight, *far, paths[v].get());
}

// Context of one map for the error message of a wrong answer.
struct Where {
    const BenchSet *set;
    const MapJob *job;
    bool eight;
};

int wrong_answer(const Where &w, const Query &q, const std::string &who, double got, double want) {
    const std::string what = "set " + w.set->name + ", map " + w.job->name + " (" + w.job->path +
                             "), " + who + ", " + (w.eight ? "8" : "4") + "-connected";
    return bench::wrong_answer(what, q, got, want);
}

// The cyclic order the variants run in (rotated from map to map). The two
// families of searches that share code, the RSR variants and the jump
// searches (the default among them: on most maps it is one), alternate,
// so that no block follows one that ran the same code on the same queries:
// whatever it inherits (caches, branch predictors), it does not inherit
// its own work.
constexpr std::array<size_t, kNumVariants> run_order() {
    constexpr const char *kOrder[] = {"err",      "jps",        "err_pr", "jps_plus",
                                      "err_op",   "jps_pruned", "rsr",    "default",
                                      "textbook", "landmarks",  "astar",  "wavefront"};
    static_assert(std::size(kOrder) == kNumVariants, "run_order() lists every variant");
    std::array<size_t, kNumVariants> order{};
    for (size_t n = 0; n < kNumVariants; ++n) order[n] = variant_index(kOrder[n]);
    return order;
}

// Every variant's answer to every query of a map. Interleaved: each query
// by every variant in turn (starting with a different variant each time,
// so no variant always meets warm or cold caches). Otherwise in blocks:
// each variant answers all the queries in a row, from cold caches, in
// run_order() rotated from map to map.
std::vector<std::array<Answer, kNumVariants>> answer_all(const std::vector<Query> &qs,
                                                         const Prepared &p, const Cells &cells,
                                                         bool eight, PathPtr *paths,
                                                         bool interleave, size_t map_index) {
    std::vector<std::array<Answer, kNumVariants>> ans(qs.size());
    if (interleave) {
        for (size_t qi = 0; qi < qs.size(); ++qi)
            for (size_t k = 0; k < kNumVariants; ++k) {
                const size_t v = (qi + k) % kNumVariants;
                ans[qi][v] = run_variant(v, p, cells, eight, qs[qi], paths[v].get());
            }
        return ans;
    }
    constexpr std::array<size_t, kNumVariants> order = run_order();
    for (size_t k = 0; k < kNumVariants; ++k) {
        const size_t v = order[(map_index + k) % kNumVariants];
        evict_caches(); // each block starts cold
        std::vector<double *> samples;
        const uint64_t block = begin_block();
        for (size_t qi = 0; qi < qs.size(); ++qi) {
            ans[qi][v] = run_variant(v, p, cells, eight, qs[qi], paths[v].get());
            samples.push_back(&ans[qi][v].us);
        }
        end_block(block, samples);
    }
    return ans;
}

// Checks the costs of every variant's answer to one query and records the
// times. Returns kExitOk or kExitMismatch.
int record_query(const Where &w, const Query &q, const std::array<Answer, kNumVariants> &ans,
                 const Prepared &p, Tally &t, FILE *inst) {
    const double want = ans[kBaseline].cost;
    if (want < 0) {
        // A few Moving AI rows (dao brc000d, for one) join disconnected
        // cells and publish length 0: every variant must then agree there
        // is no path, and the row is left out of the timings.
        if (!unsolvable_row(q)) return wrong_answer(w, q, "librsr A* (no path)", want, q.optimum);
        for (size_t v = 0; v < kNumVariants; ++v)
            if (ans[v].cost >= 0)
                return wrong_answer(w, q, variant_label(v, w.eight), ans[v].cost, -1);
        ++t.unsolvable;
        return kExitOk;
    }
    if (w.eight && q.optimum >= 0 &&
        std::fabs(want - q.optimum) > kPublishedTolerance + kPublishedRelative * q.optimum)
        return wrong_answer(w, q, "librsr A* vs the published optimum", want, q.optimum);
    for (size_t v = 0; v < kNumVariants; ++v)
        if (!same_cost(ans[v].cost, want))
            return wrong_answer(w, q, variant_label(v, w.eight), ans[v].cost, want);

    const rsr_map *m = p.base.get();
    const int32_t rs = rsr_map_rectangle_at(m, q.sx, q.sy);
    const bool same = rs >= 0 && rs == rsr_map_rectangle_at(m, q.gx, q.gy);
    t.same_rect += same;
    for (size_t v = 0; v < kNumVariants; ++v) {
        t.time[v].push_back(ans[v].us);
        if (!same) t.time_excl[v].push_back(ans[v].us);
        t.expanded[v] += double(ans[v].expanded);
    }
    if (inst) {
        std::fprintf(inst, "%s,%s,%d,%d,%d,%d,%d,%.6f,%d", w.set->name.c_str(), w.job->name.c_str(),
                     w.eight ? 8 : 4, q.sx, q.sy, q.gx, q.gy, want, int(same));
        for (size_t v = 0; v < kNumVariants; ++v) std::fprintf(inst, ",%.3f", ans[v].us);
        for (size_t v = 0; v < kNumVariants; ++v)
            std::fprintf(inst, ",%llu", (unsigned long long)ans[v].expanded);
        std::fputc('\n', inst);
    }
    return kExitOk;
}

void print_tally(const BenchSet &set, bool eight, const Tally &t) {
    const size_t n = t.time[0].size();
    if (n == 0) return;
    const double m = double(t.maps);
    std::printf("\n== %s, %d-connected: %zu maps, %zu instances (%.1f%% start and goal in one "
                "rectangle) ==\n",
                set.name.c_str(), eight ? 8 : 4, t.maps, n,
                100.0 * double(t.same_rect) / double(n));
    if (t.unsolvable)
        std::printf("(%zu published unsolvable rows: every variant agreed, left out)\n",
                    t.unsolvable);
    std::printf("%-12s %10s %10s %8s %12s %12s\n", "variant", "avg_us", "median_us", "speedup",
                "speedup_excl", "expanded");
    const double base = mean(t.time[kBaseline]), base_excl = mean(t.time_excl[kBaseline]);
    for (size_t v = 0; v < kNumVariants; ++v) {
        const double avg = mean(t.time[v]), avg_excl = mean(t.time_excl[v]);
        std::printf("%-12s %10.1f %10.1f %8.2f %12.2f %12.0f\n", variant_label(v, eight).c_str(),
                    avg, median(t.time[v]), base / avg, avg_excl > 0 ? base_excl / avg_excl : 0.0,
                    t.expanded[v] / double(n));
    }
    std::printf("per map: %.0f cells, %.0f free; preprocess %.3f ms avg, %.3f ms max; %.0f "
                "rectangles; %.0f retained nodes (%.0f without PR); memory %.1f KiB (grid alone "
                "%.1f KiB)\n",
                t.cells / m, t.free_cells / m, t.prep_ms / m, t.prep_max_ms, t.rects / m,
                t.retained / m, t.retained_nopr / m, t.memory / m / 1024.0,
                t.grid_memory / m / 1024.0);
    std::fflush(stdout);
}

void write_summary_header(FILE *f) {
    std::fprintf(f, "set,base,scale,nb,variant,maps,instances,same_rect,avg_us,median_us,"
                    "avg_us_excl,speedup,speedup_excl,expanded,prep_ms,prep_max_ms,rectangles,"
                    "retained,retained_nopr,memory_bytes,grid_memory_bytes,cells,free_cells\n");
}

void write_summary(FILE *f, const BenchSet &set, bool eight, const Tally &t) {
    const size_t n = t.time[0].size();
    if (!f || n == 0) return;
    const double m = double(t.maps);
    const double base = mean(t.time[kBaseline]), base_excl = mean(t.time_excl[kBaseline]);
    for (size_t v = 0; v < kNumVariants; ++v) {
        const double avg = mean(t.time[v]), avg_excl = mean(t.time_excl[v]);
        std::fprintf(f,
                     "%s,%s,%d,%d,%s,%zu,%zu,%zu,%.3f,%.3f,%.3f,%.4f,%.4f,%.1f,%.4f,%.4f,%.1f,"
                     "%.1f,%.1f,%.0f,%.0f,%.0f,%.0f\n",
                     set.name.c_str(), set.base.c_str(), set.scale, eight ? 8 : 4, kVariants[v].key,
                     t.maps, n, t.same_rect, avg, median(t.time[v]), avg_excl, base / avg,
                     avg_excl > 0 ? base_excl / avg_excl : 0.0, t.expanded[v] / double(n),
                     t.prep_ms / m, t.prep_max_ms, t.rects / m, t.retained / m, t.retained_nopr / m,
                     t.memory / m, t.grid_memory / m, t.cells / m, t.free_cells / m);
    }
    std::fflush(f);
}

struct Outputs {
    FILE *summary = nullptr, *maps = nullptr, *instances = nullptr;
    ~Outputs() {
        for (FILE *f : {summary, maps, instances})
            if (f) std::fclose(f);
    }
};

bool open_outputs(const BenchOptions &opts, Outputs &o, std::string &error) {
    if (opts.out.empty()) return true;
    o.summary = open_result(opts, "summary.csv", error);
    if (o.summary) o.maps = open_result(opts, "maps.csv", error);
    if (o.maps) o.instances = open_result(opts, "instances.csv", error);
    if (!o.instances) return false;
    write_summary_header(o.summary);
    std::fprintf(o.maps, "set,map,nb,width,height,free_cells,prep_ms,prep_stat_ms,rectangles,"
                         "retained,retained_nopr,memory_bytes\n");
    std::fprintf(o.instances, "set,map,nb,sx,sy,gx,gy,cost,same_rect");
    for (const char *kind : {"t_", "e_"})
        for (const Variant &v : kVariants) std::fprintf(o.instances, ",%s%s", kind, v.key);
    std::fputc('\n', o.instances);
    return true;
}

void write_map_row(FILE *f, const BenchSet &set, const MapJob &job, bool eight, const Cells &c,
                   const Prepared &p) {
    if (!f) return;
    const rsr_map *m = p.base.get();
    std::fprintf(f, "%s,%s,%d,%d,%d,%llu,%.4f,%.4f,%llu,%llu,%llu,%llu\n", set.name.c_str(),
                 job.name.c_str(), eight ? 8 : 4, c.width, c.height,
                 (unsigned long long)map_stat(m, RSR_MAP_STAT_FREE_CELLS), p.prep_ms,
                 double(map_stat(m, RSR_MAP_STAT_PREPROCESS_NS)) / 1e6,
                 (unsigned long long)map_stat(m, RSR_MAP_STAT_RECTANGLES),
                 (unsigned long long)map_stat(m, RSR_MAP_STAT_RETAINED),
                 (unsigned long long)retained_nopr(p),
                 (unsigned long long)map_stat(m, RSR_MAP_STAT_MEMORY_BYTES));
}

// Rough cost of a map's work for the time-left estimate: the A* searches
// dominate and grow with the cells, so instances times cells.
double job_work(const MapJob &job, const BenchOptions &opts, int scale) {
    double n = job.queries.empty() || scale > 1 ? opts.instances : double(job.queries.size());
    if (opts.max_queries > 0) n = std::min(n, double(opts.max_queries));
    return n * std::max(job.cells, 1.0) * double(scale) * double(scale);
}

// mkdir -p of a folder and its parent.
bool make_dirs(const std::string &folder) {
    const size_t slash = folder.find_last_of('/');
    if (slash != std::string::npos && slash > 0) {
        const std::string parent = folder.substr(0, slash);
        if (mkdir(parent.c_str(), 0777) != 0 && errno != EEXIST) return false;
    }
    return mkdir(folder.c_str(), 0777) == 0 || errno == EEXIST;
}

// --scen-out: the map as searched (scaled) and its instances with the
// baseline's costs, as Moving AI files, under dir/<set>/ (':' in a set's
// name becomes '_').
bool write_instances(const std::string &dir, const BenchSet &set, const MapJob &job,
                     const Cells &cells, const std::vector<Query> &queries,
                     const std::vector<std::array<Answer, kNumVariants>> &answers,
                     std::string &error) {
    std::string name = set.name;
    std::replace(name.begin(), name.end(), ':', '_');
    std::replace(name.begin(), name.end(), '/', '_');
    const std::string folder = dir + "/" + name;
    if (!make_dirs(folder)) {
        error = "--scen-out: cannot create " + folder;
        return false;
    }
    const std::string map_path = folder + "/" + job.name;
    std::FILE *m = std::fopen(map_path.c_str(), "w");
    std::FILE *s = std::fopen((map_path + ".scen").c_str(), "w");
    bool ok = m && s;
    if (ok) {
        std::fprintf(m, "type octile\nheight %d\nwidth %d\nmap\n", cells.height, cells.width);
        std::string row(size_t(cells.width) + 1, '\n');
        for (int32_t y = 0; y < cells.height && ok; ++y) {
            for (int32_t x = 0; x < cells.width; ++x) row[size_t(x)] = cells.at(x, y) ? '@' : '.';
            ok = std::fwrite(row.data(), 1, row.size(), m) == row.size();
        }
        std::fprintf(s, "version 1\n");
        for (size_t qi = 0; qi < queries.size() && ok; ++qi) {
            const Query &q = queries[qi];
            ok = std::fprintf(s, "0\t%s\t%d\t%d\t%d\t%d\t%d\t%d\t%.8f\n", job.name.c_str(),
                              cells.width, cells.height, q.sx, q.sy, q.gx, q.gy,
                              answers[qi][kBaseline].cost) > 0;
        }
    }
    if (m && std::fclose(m) != 0) ok = false;
    if (s && std::fclose(s) != 0) ok = false;
    if (!ok) error = "--scen-out: cannot write " + map_path + " and its .scen";
    return ok;
}

} // namespace

int bench_paper(const BenchOptions &options) {
    const BenchOptions opts =
        with_defaults(options, options.quick ? 8 : 100, options.quick ? 1 : 0);
    std::vector<BenchSet> sets;
    std::vector<std::vector<MapJob>> jobs;
    std::string error;
    if (!load_sets(opts, kDefaultSets, sets, jobs, error)) return fail(kProgram, error);
    double total = 0;
    const int nbs = int(opts.nb4) + int(opts.nb8);
    for (size_t si = 0; si < sets.size(); ++si)
        for (const MapJob &job : jobs[si]) total += job_work(job, opts, sets[si].scale) * nbs;
    Outputs out;
    if (!open_outputs(opts, out, error)) return fail(kProgram, error);
    PathPtr paths[kNumVariants];
    for (PathPtr &p : paths)
        if (!(p = new_path())) return fail(kProgram, "rsr_path_create", true);
    Progress progress(total);
    for (size_t si = 0; si < sets.size(); ++si) {
        const BenchSet &set = sets[si];
        Tally tally[2]; // [0] 4-connected, [1] 8-connected
        for (size_t mi = 0; mi < jobs[si].size(); ++mi) {
            const MapJob &job = jobs[si][mi];
            Cells cells;
            if (!load_cells(job, set.scale, cells, error)) return fail(kProgram, error);
            const std::vector<Query> queries = job_queries(opts, set, job, cells);
            for (int e = 0; e < 2; ++e) {
                const bool eight = e == 1;
                if (!opts.wants(eight)) continue;
                Prepared p;
                if (!prepare(cells, eight ? RSR_NEIGHBORHOOD_8 : RSR_NEIGHBORHOOD_4, p, tally[e],
                             error))
                    return fail(kProgram, job.path + ": " + error);
                write_map_row(out.maps, set, job, eight, cells, p);
                warm_up(p, cells, eight, queries, paths);
                const Where where{&set, &job, eight};
                const auto answers =
                    answer_all(queries, p, cells, eight, paths, opts.interleave, mi);
                for (size_t qi = 0; qi < queries.size(); ++qi)
                    if (record_query(where, queries[qi], answers[qi], p, tally[e], out.instances) !=
                        kExitOk)
                        return kExitMismatch;
                if (eight && !opts.scen_out.empty() &&
                    !write_instances(opts.scen_out, set, job, cells, queries, answers, error))
                    return fail(kProgram, error);
                progress.add(job_work(job, opts, set.scale));
                progress.report(set.name + (eight ? " 8-conn" : " 4-conn") + ": map " +
                                std::to_string(mi + 1) + "/" + std::to_string(jobs[si].size()) +
                                " (" + job.name + ")");
            }
        }
        for (int e = 0; e < 2; ++e) {
            print_tally(set, e == 1, tally[e]);
            write_summary(out.summary, set, e == 1, tally[e]);
        }
    }
    progress.report("done", true);
    return kExitOk;
}

} // namespace bench
