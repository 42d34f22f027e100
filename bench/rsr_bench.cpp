// SPDX-License-Identifier: MIT
// rsr-bench: the benchmark program of librsr (built in the source tree, not
// installed). Parses the options, finds the benchmark data and runs a mode.
#include <cstdlib>
#include <cstring>
#include <sys/stat.h>
#include <unistd.h>

#include "bench.hpp"

namespace bench {

namespace {

const char kBenchHelp[] =
    "usage: rsr-bench [MODE] [OPTIONS]\n"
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
    "  --data DIR        the benchmark data (movingai/, rsr2011/). Default:\n"
    "                    $RSR_SHARED_DATA, else ../shared/data beside the source\n"
    "                    tree, which is looked for upwards from this program's\n"
    "                    folder, then from the current folder\n"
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
    "  --clock cpu|wall  cpu (default, robust on a shared machine): each query\n"
    "                    and update by the steady clock (no system call), each\n"
    "                    block of them by the thread's CPU time, which takes a\n"
    "                    preemption off the samples it fell in; preprocessing by\n"
    "                    the process's CPU time (it counts the second thread of\n"
    "                    a large map's build). wall: wall time throughout\n"
    "                    (--threads always uses wall time)\n"
    "  --quick           a few maps and instances: under a minute, for CI\n"
    "  --interleave      run every variant on each instance in turn (default: each\n"
    "                    variant answers all of a map's instances in a row)\n"
    "  --out DIR         write CSV results into DIR (for bench/plot/all.sh)\n"
    "  --scen-out DIR    also write every 8-connected map as it was searched\n"
    "                    (scaled) and its instances, with librsr A*'s costs, as\n"
    "                    Moving AI .map and .scen files under DIR/SET/, so that\n"
    "                    another library can answer the same queries\n"
    "\n"
    "Progress goes to stderr, tables to stdout. Exit status: 0 done, 1 a wrong\n"
    "answer, 2 usage error or missing data.\n";

std::vector<std::string> split_list(const std::string &s) {
    std::vector<std::string> out;
    size_t start = 0;
    while (start <= s.size()) {
        const size_t comma = s.find(',', start);
        const std::string item =
            s.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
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

// The nearest folder at or above `dir` (an absolute path) that is librsr's
// source tree, or "" when there is none.
std::string source_root_above(std::string dir) {
    while (!dir.empty()) {
        if (file_exists(dir + "/include/rsr.h") && file_exists(dir + "/bench/rsr_bench.cpp"))
            return dir;
        if (dir == "/") break;
        dir = dir_name(dir);
    }
    return "";
}

// The benchmark data folder: --data, else $RSR_SHARED_DATA, else
// ../shared/data beside the source tree that holds this program's build
// (a build folder sits inside the tree) or the current folder. Returns ""
// or the error to print.
std::string find_data(const Args &args, std::string &data) {
    if (args.has("--data")) {
        data = args.get("--data", "");
        return dir_exists(data) ? "" : "--data " + data + ": no such folder";
    }
    const char *env = std::getenv("RSR_SHARED_DATA");
    if (env && *env) {
        data = env;
        return dir_exists(data) ? "" : "RSR_SHARED_DATA=" + data + ": no such folder";
    }
    char buf[4096];
    std::vector<std::string> starts;
    const ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
    if (n > 0) starts.push_back(dir_name(std::string(buf, size_t(n))));
    if (getcwd(buf, sizeof buf)) starts.push_back(buf);
    std::string tried;
    for (const std::string &start : starts) {
        const std::string root = source_root_above(start);
        if (root.empty()) continue;
        data = root + "/../shared/data";
        if (dir_exists(data)) return "";
        tried += (tried.empty() ? "" : ", ") + data;
    }
    return "no benchmark data: give --data DIR or set RSR_SHARED_DATA (" +
           (tried.empty() ? std::string("no librsr source tree above this program or the "
                                        "current folder to find ../shared/data from")
                          : "not found: " + tried) +
           ")";
}

// Parses every option into `opts`; returns "" or the error to print.
std::string parse_options(const Args &args, BenchOptions &opts) {
    const std::string bad =
        args.unknown({"--scaling", "--updates",  "--threads",   "--data",       "--sets",
                      "--scale",   "--every",    "--instances", "--maps-every", "--max-maps",
                      "--scales",  "--4",        "--8",         "--seed",       "--quick",
                      "--out",     "--scen-out", "--toggles",   "--clock",      "--interleave"});
    if (!bad.empty()) return "unknown option " + bad + " (see rsr-bench --help)";
    if (!args.positional().empty())
        return "unexpected argument '" + args.positional()[0] + "' (see rsr-bench --help)";
    opts.out = args.get("--out", "");
    opts.scen_out = args.get("--scen-out", "");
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
        if (opts.sets.empty()) return "--sets needs at least one set";
    }
    return find_data(args, opts.data);
}

} // namespace

} // namespace bench

int main(int argc, char **argv) {
    using namespace bench;
    const Args args(argc - 1, argv + 1,
                    {"--data", "--sets", "--scale", "--every", "--instances", "--maps-every",
                     "--max-maps", "--scales", "--seed", "--out", "--scen-out", "--toggles",
                     "--clock"});
    if (args.has("--help")) {
        std::fputs(kBenchHelp, stdout);
        return kExitOk;
    }
    BenchOptions opts;
    const std::string error = parse_options(args, opts);
    if (!error.empty()) return fail(kProgram, error);
    const int modes = args.has("--scaling") + args.has("--updates") + args.has("--threads");
    if (modes > 1) return fail(kProgram, "pick one of --scaling, --updates, --threads");
    std::printf("# rsr-bench, librsr %s, times by %s, %s\n# data: %s\n", rsr_version(),
                bench_clock_is_wall() ? "wall clock"
                                      : "steady clock, preemption taken off by thread CPU time",
                opts.interleave ? "variants interleaved per instance"
                                : "each variant over a map's instances in a row",
                opts.data.c_str());
    if (args.has("--scaling")) return bench_scaling(opts);
    if (args.has("--updates")) return bench_updates(opts);
    if (args.has("--threads")) return bench_threads(opts);
    return bench_paper(opts);
}
