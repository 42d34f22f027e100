// SPDX-License-Identifier: MIT
// The paper's comparison: on the same instances, the textbook A*, librsr's
// A*, the four RSR variants and jump point search, 4- and 8-connected, with every cost checked.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <memory>

#include "bench.hpp"
#include "textbook_astar.hpp"

namespace tools {

namespace {

struct Variant {
    const char *key;   // CSV column stem
    const char *label; // table label; "ERR" reads 4ERR or 8ERR by neighbourhood
    bool textbook;
    int pr, op;        // RSR options; -1 for the A* variants
};

const Variant kVariants[] = {
    {"textbook", "textbook A*", true, -1, -1}, {"astar", "librsr A*", false, -1, -1},
    {"err", "ERR", false, 0, 0},               {"err_pr", "ERR+PR", false, 1, 0},
    {"err_op", "ERR+OP", false, 0, 1},         {"rsr", "RSR", false, 1, 1},
    {"jps", "JPS", false, -1, -1},
};
constexpr size_t kNumVariants = sizeof kVariants / sizeof kVariants[0];
constexpr size_t kAstar = 1; // the baseline every speedup divides by
constexpr double kCostTolerance = 1e-6;
constexpr double kPublishedTolerance = 5e-3;

std::string variant_label(size_t v, bool eight) {
    const std::string l = kVariants[v].label;
    return l.compare(0, 3, "ERR") == 0 ? (eight ? "8" : "4") + l : l;
}

struct MapDeleter {
    void operator()(rsr_map *m) const { rsr_map_destroy(m); }
};
using MapPtr = std::unique_ptr<rsr_map, MapDeleter>;
struct PathDeleter {
    void operator()(rsr_path *p) const { rsr_path_destroy(p); }
};
using PathPtr = std::unique_ptr<rsr_path, PathDeleter>;

uint64_t stat(const rsr_map *m, rsr_map_stat key) {
    uint64_t v = 0;
    rsr_map_get_stat(m, key, &v);
    return v;
}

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

// One map in one neighbourhood: the preprocessed map for librsr's A* and RSR,
// and copies with the other option pairs for the ERR variants.
struct Prepared {
    MapPtr maps[kNumVariants];
    double prep_ms = 0;
};

bool prepare(const Cells &cells, rsr_neighborhood nb, Prepared &p, Tally &t, std::string &error) {
    MapPtr base(make_map(cells, nb));
    if (!base) {
        error = std::string("rsr_map_create: ") + rsr_last_error();
        return false;
    }
    const uint64_t grid_memory = stat(base.get(), RSR_MAP_STAT_MEMORY_BYTES);
    const uint64_t t0 = bench_now();
    if (rsr_preprocess(base.get()) != RSR_OK) {
        error = std::string("rsr_preprocess: ") + rsr_last_error();
        return false;
    }
    p.prep_ms = bench_us(t0) / 1e3;
    for (size_t v = 2; v < kNumVariants; ++v) {
        if (kVariants[v].pr < 0 || (kVariants[v].pr == 1 && kVariants[v].op == 1)) continue;
        rsr_map *copy = nullptr;
        if (rsr_map_copy(base.get(), &copy) != RSR_OK ||
            rsr_map_set_option(copy, RSR_OPTION_PERIMETER_REDUCTION, kVariants[v].pr) != RSR_OK ||
            rsr_map_set_option(copy, RSR_OPTION_ONLINE_PRUNING, kVariants[v].op) != RSR_OK) {
            rsr_map_destroy(copy);
            error = std::string("variant ") + kVariants[v].key + ": " + rsr_last_error();
            return false;
        }
        p.maps[v].reset(copy);
    }
    ++t.maps;
    t.prep_ms += p.prep_ms;
    if (p.prep_ms > t.prep_max_ms) t.prep_max_ms = p.prep_ms;
    t.rects += double(stat(base.get(), RSR_MAP_STAT_RECTANGLES));
    t.retained += double(stat(base.get(), RSR_MAP_STAT_RETAINED));
    t.retained_nopr += double(stat(p.maps[2].get(), RSR_MAP_STAT_RETAINED));
    t.memory += double(stat(base.get(), RSR_MAP_STAT_MEMORY_BYTES));
    t.grid_memory += double(grid_memory);
    t.free_cells += double(stat(base.get(), RSR_MAP_STAT_FREE_CELLS));
    t.cells += double(cells.width) * double(cells.height);
    p.maps[kAstar] = std::move(base);
    return true;
}

const rsr_map *variant_map(const Prepared &p, size_t v) {
    const bool rsr_default = kVariants[v].pr == 1 && kVariants[v].op == 1;
    return (kVariants[v].pr < 0 || rsr_default) ? p.maps[kAstar].get() : p.maps[v].get();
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
    const rsr_algorithm alg = v == kAstar          ? RSR_ALGORITHM_ASTAR
                              : kVariants[v].pr < 0 ? RSR_ALGORITHM_JPS
                                                    : RSR_ALGORITHM_RSR;
    const uint64_t t0 = bench_now();
    const rsr_status st = rsr_find_path_with(variant_map(p, v), q.sx, q.sy, q.gx, q.gy, alg, path);
    a.us = bench_us(t0);
    a.cost = st == RSR_OK ? rsr_path_cost(path) : -1;
    a.expanded = rsr_path_nodes_expanded(path);
    return a;
}

bool unsolvable_row(const Query &q) {
    return q.optimum == 0.0 && (q.sx != q.gx || q.sy != q.gy);
}

// An rsr_path grows its scratch on its first search on a larger map (an
// allocation proportional to the map); one untimed query per variant keeps
// that one-off cost out of the per-query times. The query is the map's
// farthest pair: a short one may be answered inside one rectangle without
// any search, and then grows nothing.
void warm_up(const Prepared &p, const Cells &cells, bool eight, const std::vector<Query> &qs,
             PathPtr *paths) {
    if (qs.empty()) return;
    const auto spread = [](const Query &q) { return std::abs(q.gx - q.sx) + std::abs(q.gy - q.sy); };
    const Query *far = &qs[0];
    for (const Query &q : qs)
        if (spread(q) > spread(*far)) far = &q;
    for (size_t v = 1; v < kNumVariants; ++v) run_variant(v, p, cells, eight, *far, paths[v].get());
}

// Context of one map for the error message of a wrong answer.
struct Where {
    const BenchSet *set;
    const MapJob *job;
    bool eight;
};

int wrong_answer(const Where &w, const Query &q, const std::string &who, double got, double want) {
    std::fprintf(stderr,
                 "\nWRONG ANSWER (a librsr bug, please report it): set %s, map %s (%s), %s, "
                 "%d-connected, query (%d, %d) -> (%d, %d): cost %.9f, expected %.9f\n",
                 w.set->name.c_str(), w.job->name.c_str(), w.job->path.c_str(), who.c_str(),
                 w.eight ? 8 : 4, q.sx, q.sy, q.gx, q.gy, got, want);
    return kExitMismatch;
}

// Every variant's answer to every query of a map. Interleaved: each query
// by every variant in turn (starting with a different variant each time,
// so no variant always meets warm or cold caches). Otherwise in blocks:
// each variant answers all the queries in a row, the order of the variants
// rotated from map to map for the same reason.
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
    for (size_t k = 0; k < kNumVariants; ++k) {
        const size_t v = (map_index + k) % kNumVariants;
        for (size_t qi = 0; qi < qs.size(); ++qi)
            ans[qi][v] = run_variant(v, p, cells, eight, qs[qi], paths[v].get());
    }
    return ans;
}

// Checks the costs of every variant's answer to one query and records the
// times. Returns kExitOk or kExitMismatch.
int record_query(const Where &w, const Query &q, const std::array<Answer, kNumVariants> &ans,
                 const Prepared &p, Tally &t, FILE *inst) {
    const double want = ans[kAstar].cost;
    if (want < 0) {
        // A few Moving AI rows (dao brc000d, for one) join disconnected
        // cells and publish length 0: every variant must then agree there
        // is no path, and the row is left out of the timings.
        if (!unsolvable_row(q)) return wrong_answer(w, q, "librsr A* (no path)", want, q.optimum);
        for (size_t v = 0; v < kNumVariants; ++v)
            if (ans[v].cost >= 0) return wrong_answer(w, q, variant_label(v, w.eight), ans[v].cost, -1);
        ++t.unsolvable;
        return kExitOk;
    }
    if (w.eight && q.optimum >= 0 && std::fabs(want - q.optimum) > kPublishedTolerance)
        return wrong_answer(w, q, "librsr A* vs the published optimum", want, q.optimum);
    for (size_t v = 0; v < kNumVariants; ++v)
        if (std::fabs(ans[v].cost - want) > kCostTolerance * (1.0 + want))
            return wrong_answer(w, q, variant_label(v, w.eight), ans[v].cost, want);

    const rsr_map *m = p.maps[kAstar].get();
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
                set.name.c_str(), eight ? 8 : 4, t.maps, n, 100.0 * double(t.same_rect) / double(n));
    if (t.unsolvable)
        std::printf("(%zu published unsolvable rows: every variant agreed, left out)\n",
                    t.unsolvable);
    std::printf("%-12s %10s %10s %8s %12s %12s\n", "variant", "avg_us", "median_us", "speedup",
                "speedup_excl", "expanded");
    const double base = mean(t.time[kAstar]), base_excl = mean(t.time_excl[kAstar]);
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
    const double base = mean(t.time[kAstar]), base_excl = mean(t.time_excl[kAstar]);
    for (size_t v = 0; v < kNumVariants; ++v) {
        const double avg = mean(t.time[v]), avg_excl = mean(t.time_excl[v]);
        std::fprintf(f, "%s,%s,%d,%d,%s,%zu,%zu,%zu,%.3f,%.3f,%.3f,%.4f,%.4f,%.1f,%.4f,%.4f,%.1f,"
                        "%.1f,%.1f,%.0f,%.0f,%.0f,%.0f\n",
                     set.name.c_str(), set.base.c_str(), set.scale, eight ? 8 : 4, kVariants[v].key,
                     t.maps, n, t.same_rect, avg, median(t.time[v]), avg_excl, base / avg,
                     avg_excl > 0 ? base_excl / avg_excl : 0.0, t.expanded[v] / double(n),
                     t.prep_ms / m, t.prep_max_ms, t.rects / m, t.retained / m,
                     t.retained_nopr / m, t.memory / m, t.grid_memory / m, t.cells / m,
                     t.free_cells / m);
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
    const rsr_map *m = p.maps[kAstar].get();
    std::fprintf(f, "%s,%s,%d,%d,%d,%llu,%.4f,%.4f,%llu,%llu,%llu,%llu\n", set.name.c_str(),
                 job.name.c_str(), eight ? 8 : 4, c.width, c.height,
                 (unsigned long long)stat(m, RSR_MAP_STAT_FREE_CELLS), p.prep_ms,
                 double(stat(m, RSR_MAP_STAT_PREPROCESS_NS)) / 1e6,
                 (unsigned long long)stat(m, RSR_MAP_STAT_RECTANGLES),
                 (unsigned long long)stat(m, RSR_MAP_STAT_RETAINED),
                 (unsigned long long)stat(p.maps[2].get(), RSR_MAP_STAT_RETAINED),
                 (unsigned long long)stat(m, RSR_MAP_STAT_MEMORY_BYTES));
}

// Rough cost of a map's work for the time-left estimate: the A* searches
// dominate and grow with the cells, so instances times cells.
double job_work(const MapJob &job, const BenchOptions &opts, int scale) {
    double n = job.queries.empty() || scale > 1 ? opts.instances : double(job.queries.size());
    if (opts.max_queries > 0) n = std::min(n, double(opts.max_queries));
    return n * std::max(job.cells, 1.0) * double(scale) * double(scale);
}

} // namespace

int bench_paper(const BenchOptions &options) {
    const BenchOptions opts = with_defaults(options, options.quick ? 8 : 100, options.quick ? 1 : 0);
    std::vector<BenchSet> sets;
    std::vector<std::vector<MapJob>> jobs;
    std::string error;
    double total = 0;
    const int nbs = int(opts.nb4) + int(opts.nb8);
    for (const std::string &spec : opts.sets) {
        BenchSet s;
        std::vector<MapJob> j;
        if (!find_set(opts, spec, s, error) || !set_jobs(opts, s, j, error))
            return fail("bench", error);
        for (const MapJob &job : j) total += job_work(job, opts, s.scale) * nbs;
        sets.push_back(s);
        jobs.push_back(std::move(j));
    }
    Outputs out;
    if (!open_outputs(opts, out, error)) return fail("bench", error);
    PathPtr paths[kNumVariants];
    for (PathPtr &p : paths) {
        rsr_path *raw = nullptr;
        if (rsr_path_create(&raw) != RSR_OK) return fail("bench", "rsr_path_create", true);
        p.reset(raw);
    }
    Progress progress(total);
    for (size_t si = 0; si < sets.size(); ++si) {
        const BenchSet &set = sets[si];
        Tally tally[2]; // [0] 4-connected, [1] 8-connected
        for (size_t mi = 0; mi < jobs[si].size(); ++mi) {
            const MapJob &job = jobs[si][mi];
            Cells cells;
            if (!load_cells(job, set.scale, cells, error)) return fail("bench", error);
            const std::vector<Query> queries = job_queries(opts, set, job, cells);
            for (int e = 0; e < 2; ++e) {
                const bool eight = e == 1;
                if (eight ? !opts.nb8 : !opts.nb4) continue;
                Prepared p;
                if (!prepare(cells, eight ? RSR_NEIGHBORHOOD_8 : RSR_NEIGHBORHOOD_4, p, tally[e],
                             error))
                    return fail("bench", job.path + ": " + error);
                write_map_row(out.maps, set, job, eight, cells, p);
                warm_up(p, cells, eight, queries, paths);
                const Where where{&set, &job, eight};
                const auto answers =
                    answer_all(queries, p, cells, eight, paths, opts.interleave, mi);
                for (size_t qi = 0; qi < queries.size(); ++qi)
                    if (record_query(where, queries[qi], answers[qi], p, tally[e],
                                     out.instances) != kExitOk)
                        return kExitMismatch;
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

} // namespace tools
