// SPDX-License-Identifier: MIT
// rsr bench: option parsing, benchmark sets, and the main comparison of the
// textbook A*, librsr's A* and the four RSR variants on the same instances.
#include "bench.hpp"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <sys/stat.h>
#include <unistd.h>

#include "commands.hpp"
#include "textbook_astar.hpp"

#ifndef RSR_DEFAULT_DATA
#define RSR_DEFAULT_DATA "../shared/data"
#endif

namespace tools {

namespace {

const char kBenchHelp[] =
    "usage: rsr bench [MODE] [OPTIONS]\n"
    "\n"
    "Modes (default: the paper's comparison):\n"
    "  (none)      per set, neighbourhood and variant (textbook A*, librsr's A*,\n"
    "              ERR, ERR+PR, ERR+OP, RSR), on the same instances: average and\n"
    "              median search time, speedup over librsr's A* (with and without\n"
    "              same-rectangle instances), nodes expanded, preprocessing time,\n"
    "              rectangles, retained nodes, memory. Every cost is checked\n"
    "              against librsr's A* (exit 1 on any difference).\n"
    "  --scaling   maps scaled x1 x2 x4 x8: query time, preprocessing, memory\n"
    "  --updates   rsr_update_cell against a full rsr_preprocess on 512x512 maps\n"
    "  --threads   rsr_find_paths throughput on 1 and 2 threads\n"
    "\n"
    "Options:\n"
    "  --data DIR        benchmark data (default $RSR_DATA, else " RSR_DEFAULT_DATA ")\n"
    "  --sets A,B,...    sets: dao bg512 rooms random mazes (Moving AI),\n"
    "                    adaptive-depth bgmaps rooms256 (the paper's); NAME:xK\n"
    "                    scales that set by K with fresh instances, NAME/M\n"
    "                    keeps every Mth map of it (default: all eight, plus\n"
    "                    the paper's three at x3)\n"
    "  --scale K         scale every set without its own :xK (default 1)\n"
    "  --every N         Moving AI scenario rows: every Nth (default 20)\n"
    "  --instances N     generated instances per map (default 100; --scaling 20,\n"
    "                    --updates 200 queries after the churn)\n"
    "  --maps-every N    every Nth map of each set (default 1)\n"
    "  --max-maps N      at most N maps per set (default: all; --scaling 1,\n"
    "                    --updates 3 nearest 512x512, --threads 10)\n"
    "  --scales A,B,...  --scaling factors (default 1,2,4,8)\n"
    "  --toggles N       --updates: random cell toggles per map (default 1000)\n"
    "  --4, --8          one neighbourhood only (default both)\n"
    "  --seed N          instance generator seed (default 2011)\n"
    "  --clock cpu|wall  time queries, updates and preprocessing by the thread's\n"
    "                    CPU time (default: robust on a shared machine) or by\n"
    "                    wall time (--threads always uses wall time)\n"
    "  --quick           a few maps and instances: under a minute, for CI\n"
    "  --interleave      run every variant on each instance in turn (default: each\n"
    "                    variant answers all of a map's instances in a row)\n"
    "  --out DIR         write CSV results into DIR (for tools/plot/all.sh)\n"
    "\n"
    "Progress goes to stderr, tables to stdout.\n";

// The paper's three sets appear twice in a full run: as published and x3.
const char *const kDefaultSets[] = {"dao",           "bg512",       "rooms",
                                    "random",        "mazes",       "adaptive-depth",
                                    "bgmaps",        "rooms256",    "adaptive-depth:x3",
                                    "bgmaps:x3",     "rooms256:x3"};

std::vector<std::string> split_list(const std::string &s) {
    std::vector<std::string> out;
    size_t start = 0;
    while (start <= s.size()) {
        const size_t comma = s.find(',', start);
        const std::string item = s.substr(start, comma == std::string::npos ? std::string::npos
                                                                            : comma - start);
        if (!item.empty()) out.push_back(item);
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    return out;
}

bool dir_exists(const std::string &path) {
    struct stat st;
    return stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

// Parses every option into `opts`; returns "" or the error to print.
std::string parse_options(const Args &args, BenchOptions &opts) {
    const std::string bad = args.unknown({"--scaling", "--updates", "--threads", "--data", "--sets",
                                          "--scale", "--every", "--instances", "--maps-every",
                                          "--max-maps", "--scales", "--4", "--8", "--seed",
                                          "--quick", "--out", "--toggles", "--clock",
                                          "--interleave"});
    if (!bad.empty()) return "unknown option " + bad + " (see rsr bench --help)";
    if (!args.positional().empty())
        return "unexpected argument '" + args.positional()[0] + "' (see rsr bench --help)";
    const char *env = std::getenv("RSR_DATA");
    opts.data = args.get("--data", env && *env ? env : RSR_DEFAULT_DATA);
    opts.out = args.get("--out", "");
    opts.quick = args.has("--quick");
    opts.interleave = args.has("--interleave");
    if (opts.quick) {
        opts.max_queries = 10;
        opts.scales = {1, 2};
    }
    bool ok = true;
    opts.every = int(args.get_long("--every", opts.every, ok));
    opts.instances = int(args.get_long("--instances", opts.instances, ok));
    opts.maps_every = int(args.get_long("--maps-every", opts.maps_every, ok));
    opts.max_maps = int(args.get_long("--max-maps", opts.max_maps, ok));
    opts.toggles = int(args.get_long("--toggles", opts.toggles, ok));
    opts.scale = int(args.get_long("--scale", opts.scale, ok));
    opts.seed = uint64_t(args.get_long("--seed", long(opts.seed), ok));
    if (!ok || opts.every < 1 || opts.maps_every < 1 || opts.scale < 1)
        return "--every, --maps-every and --scale need positive integers";
    if (args.has("--4") && args.has("--8")) return "--4 and --8 together: leave both out for both";
    opts.nb4 = !args.has("--8");
    opts.nb8 = !args.has("--4");
    if (args.has("--scales")) {
        opts.scales.clear();
        for (const std::string &s : split_list(args.get("--scales", ""))) {
            int32_t k = 0;
            if (!parse_int(s, k) || k < 1 || k > 64) return "--scales needs factors from 1 to 64";
            opts.scales.push_back(k);
        }
    }
    if (opts.scales.empty()) opts.scales = {1, 2, 4, 8};
    const std::string clock = args.get("--clock", "cpu");
    if (clock != "cpu" && clock != "wall") return "--clock is cpu or wall";
    use_bench_clock(clock == "wall");
    if (args.has("--sets")) {
        opts.sets = split_list(args.get("--sets", ""));
        opts.sets_given = true;
        if (opts.sets.empty()) return "--sets needs at least one set";
    } else {
        for (const char *s : kDefaultSets) opts.sets.push_back(s);
    }
    if (!dir_exists(opts.data))
        return "no benchmark data at " + opts.data + " (use --data DIR or RSR_DATA)";
    return "";
}

// Width * height from a Moving AI map header, 0 if unreadable: only the
// progress estimate uses it, so a bad map fails later, when loaded.
double header_cells(const std::string &path) {
    FILE *f = std::fopen(path.c_str(), "r");
    if (!f) return 0;
    char line[256], key[16];
    long value = 0;
    double cells = 1;
    int found = 0;
    for (int i = 0; i < 4 && std::fgets(line, sizeof line, f); ++i)
        if (std::sscanf(line, "%15s %ld", key, &value) == 2 &&
            (!std::strcmp(key, "width") || !std::strcmp(key, "height"))) {
            cells *= double(value);
            ++found;
        }
    std::fclose(f);
    return found == 2 ? cells : 0;
}

} // namespace

BenchOptions with_defaults(BenchOptions opts, int instances, int max_maps, int toggles) {
    if (opts.instances == 0) opts.instances = instances;
    if (opts.max_maps == 0) opts.max_maps = max_maps;
    if (opts.toggles == 0) opts.toggles = toggles;
    return opts;
}

bool find_set(const BenchOptions &opts, const std::string &spec, BenchSet &set,
              std::string &error) {
    set = BenchSet{};
    set.scale = opts.scale;
    set.maps_every = opts.maps_every;
    std::string name = spec;
    const size_t slash = name.find('/');
    if (slash != std::string::npos) {
        int32_t m = 0;
        if (!parse_int(name.substr(slash + 1), m) || m < 1) {
            error = "set '" + spec + "': the map stride after / must be a positive integer";
            return false;
        }
        set.maps_every = m;
        name = name.substr(0, slash);
    }
    set.name = name;
    set.base = name;
    const size_t colon = name.find(":x");
    if (colon != std::string::npos) {
        set.base = name.substr(0, colon);
        int32_t k = 0;
        if (!parse_int(name.substr(colon + 2), k) || k < 1 || k > 64) {
            error = "set '" + spec + "': the scale after :x must be 1 to 64";
            return false;
        }
        set.scale = k;
    } else if (set.scale > 1) {
        set.name = name + ":x" + std::to_string(set.scale);
    }
    const std::string &b = set.base;
    if (b == "dao" || b == "bg512" || b == "rooms" || b == "random" || b == "mazes") {
        set.kind = SetKind::MovingAi;
        set.maps_dir = opts.data + "/movingai/" + b + "/maps";
        set.scen_dir = opts.data + "/movingai/" + b + "/scen";
    } else if (b == "adaptive-depth") {
        set.kind = SetKind::Hog;
        set.maps_dir = opts.data + "/rsr2011/" + b + "/maps";
        set.scen_dir = opts.data + "/rsr2011/" + b + "/scen";
    } else if (b == "bgmaps" || b == "rooms256") {
        set.kind = SetKind::Generated;
        set.maps_dir = opts.data + "/rsr2011/" + b + "/maps";
    } else {
        error = "unknown set '" + b + "' (see rsr bench --help)";
        return false;
    }
    if (!dir_exists(set.maps_dir)) {
        error = "set '" + b + "': no folder " + set.maps_dir;
        return false;
    }
    return true;
}

bool set_jobs(const BenchOptions &opts, const BenchSet &set, std::vector<MapJob> &jobs,
              std::string &error) {
    jobs.clear();
    std::vector<MapJob> all;
    if (set.kind == SetKind::Generated) {
        for (const std::string &m : list_files(set.maps_dir, ".map"))
            all.push_back({m, set.maps_dir + "/" + m, {}});
    } else {
        const std::string suffix = set.kind == SetKind::MovingAi ? ".scen" : ".scenario";
        for (const std::string &f : list_files(set.scen_dir, suffix)) {
            std::vector<MapQueries> rows;
            // HOG scenarios are short (100 rows per map): keep them all.
            const int every = set.kind == SetKind::MovingAi ? opts.every : 1;
            if (!read_scenarios(set.scen_dir + "/" + f, every, rows, error)) return false;
            for (MapQueries &mq : rows)
                all.push_back({mq.map, set.maps_dir + "/" + mq.map, std::move(mq.queries)});
        }
    }
    for (size_t i = 0; i < all.size(); i += size_t(set.maps_every)) {
        if (opts.max_maps > 0 && jobs.size() >= size_t(opts.max_maps)) break;
        all[i].cells = header_cells(all[i].path);
        jobs.push_back(std::move(all[i]));
    }
    if (jobs.empty()) {
        error = "set '" + set.name + "': no maps under " + set.maps_dir;
        return false;
    }
    return true;
}

bool load_cells(const MapJob &job, int scale, Cells &cells, std::string &error) {
    rsr_map *map = nullptr;
    if (rsr_map_load(job.path.c_str(), RSR_NEIGHBORHOOD_8, &map) != RSR_OK) {
        const std::string detail = rsr_last_error();
        // I/O and parse errors usually name the file already.
        error = detail.find(job.path) == std::string::npos ? job.path + ": " + detail : detail;
        return false;
    }
    cells = read_cells(map);
    rsr_map_destroy(map);
    if (scale > 1) cells = scale_cells(cells, scale);
    return true;
}

std::vector<Query> job_queries(const BenchOptions &opts, const BenchSet &set, const MapJob &job,
                               const Cells &cells) {
    if (set.scale == 1 && !job.queries.empty()) {
        const size_t n = job.queries.size(), cap = size_t(opts.max_queries);
        if (cap == 0 || n <= cap) return job.queries;
        std::vector<Query> evenly; // spread over the file's buckets, short to long
        for (size_t i = 0; i < cap; ++i) evenly.push_back(job.queries[i * n / cap]);
        return evenly;
    }
    const uint64_t seed = opts.seed ^ hash_string(set.base + "/" + job.name) ^
                          (uint64_t(set.scale) * 0x9e3779b97f4a7c15ULL);
    return random_instances(cells, size_t(opts.instances), seed);
}

FILE *open_result(const BenchOptions &opts, const std::string &name, std::string &error) {
    if (opts.out.empty()) return nullptr;
    if (mkdir(opts.out.c_str(), 0777) != 0 && errno != EEXIST) {
        error = opts.out + ": " + std::strerror(errno);
        return nullptr;
    }
    const std::string path = opts.out + "/" + name;
    FILE *f = std::fopen(path.c_str(), "w");
    if (!f) error = path + ": " + std::strerror(errno);
    return f;
}

void Progress::report(const std::string &what, bool force) {
    const uint64_t now = now_ns();
    if (!force && now - last_ < 2000000000ULL) return;
    last_ = now;
    const double elapsed = double(now - start_) / 1e9;
    const double frac = total_ > 0 ? done_ / total_ : 1.0;
    const double left = frac > 0.001 ? elapsed * (1.0 - frac) / frac : 0.0;
    std::fprintf(stderr, "[bench %5.1f%%, %4.0fs elapsed, ~%4.0fs left] %s\n", 100.0 * frac,
                 elapsed, left, what.c_str());
}

int cmd_bench(int argc, char **argv) {
    const Args args(argc, argv,
                    {"--data", "--sets", "--scale", "--every", "--instances", "--maps-every",
                     "--max-maps", "--scales", "--seed", "--out", "--toggles", "--clock"});
    if (args.has("--help")) {
        std::fputs(kBenchHelp, stdout);
        return kExitOk;
    }
    BenchOptions opts;
    const std::string error = parse_options(args, opts);
    if (!error.empty()) return fail("bench", error);
    std::printf("# rsr bench, librsr %s, times by %s, %s\n", rsr_version(),
                bench_clock_is_wall() ? "wall clock" : "thread CPU time",
                opts.interleave ? "variants interleaved per instance"
                                : "each variant over a map's instances in a row");
    const int modes = args.has("--scaling") + args.has("--updates") + args.has("--threads");
    if (modes > 1) return fail("bench", "pick one of --scaling, --updates, --threads");
    if (args.has("--scaling")) return bench_scaling(opts);
    if (args.has("--updates")) return bench_updates(opts);
    if (args.has("--threads")) return bench_threads(opts);
    return bench_paper(opts);
}

} // namespace tools
