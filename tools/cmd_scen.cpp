// SPDX-License-Identifier: MIT
// rsr scen: runs Moving AI scenario files, checks every published optimum
// and prints per-map timings.
#include <cmath>
#include <cstdio>

#include "commands.hpp"
#include "common.hpp"

namespace tools {

namespace {

const char kScenHelp[] =
    "usage: rsr scen FILE... [--4] [--astar | --jps | --jps-plus | --jps-pruned | --wavefront]\n"
    "                [--maps DIR] [--every N]\n"
    "\n"
    "Runs every row of the Moving AI .scen files FILE... (or HOG .scenario\n"
    "files) and checks each answer: 8-connected against the published optimum\n"
    "(tolerance 5e-3), 4-connected and HOG rows (no usable optima) against\n"
    "librsr's plain A*. Prints one line per map.\n"
    "A scenario's map is found by file name: in DIR with --maps, else in\n"
    "../maps/ beside the scenario file, else beside it.\n"
    "\n"
    "  --4        4-connected moves only\n"
    "  --astar    answer with plain A* instead of RSR\n"
    "  --jps      answer with jump point search (no preprocessing) instead of RSR\n"
    "  --jps-plus answer with jump point search and the run ends rsr_preprocess builds\n"
    "  --jps-pruned  the same, generating no node in a rectangle off every shortest path\n"
    "  --wavefront  answer with A* in waves of equal f (4-connected; JPS on 8)\n"
    "  --maps DIR folder holding the maps\n"
    "  --every N  run rows 0, N, 2N, ... of each file only (default 1: all)\n"
    "\n"
    "Exit status: 0 all correct, 1 any wrong answer, 2 usage or input error.\n";

constexpr double kTolerance = 5e-3;

struct MapRun {
    int checked = 0;
    int wrong = 0;
    double total_us = 0.0;
    double max_us = 0.0;
};

// Answers one map's queries; prints each wrong answer to stderr.
MapRun run_map(const rsr_map *map, const MapQueries &mq, rsr_algorithm alg, bool eight,
               rsr_path *path, rsr_path *check) {
    MapRun r;
    const bool astar = alg == RSR_ALGORITHM_ASTAR;
    for (const Query &q : mq.queries) {
        const uint64_t t0 = now_ns();
        const rsr_status st = rsr_find_path_with(map, q.sx, q.sy, q.gx, q.gy, alg, path);
        const double us = double(now_ns() - t0) / 1e3;
        r.total_us += us;
        if (us > r.max_us) r.max_us = us;
        // Published optima are 8-connected; HOG .scenario rows carry none.
        const bool published = eight && q.optimum >= 0;
        if (!published && astar) continue; // nothing independent to compare with
        ++r.checked;
        // Expected cost, or -1 for "no path": Moving AI publishes length 0
        // for the odd row whose cells are not connected.
        double want = q.optimum;
        if (want == 0.0 && (q.sx != q.gx || q.sy != q.gy)) want = -1.0;
        if (!published) {
            const rsr_status cs =
                rsr_find_path_with(map, q.sx, q.sy, q.gx, q.gy, RSR_ALGORITHM_ASTAR, check);
            want = cs == RSR_OK ? rsr_path_cost(check) : -1.0;
        }
        const double got = st == RSR_OK ? rsr_path_cost(path) : -1.0;
        const bool right =
            want < 0 ? st == RSR_ERR_NO_PATH : st == RSR_OK && std::fabs(got - want) <= kTolerance;
        if (!right) {
            ++r.wrong;
            std::fprintf(stderr, "WRONG %s (%d, %d) -> (%d, %d): got %.6f (%s), expected %.6f\n",
                         mq.map.c_str(), q.sx, q.sy, q.gx, q.gy, got, rsr_status_string(st), want);
        }
    }
    return r;
}

} // namespace

int cmd_scen(int argc, char **argv) {
    const Args args(argc, argv, {"--maps", "--every"});
    if (args.has("--help")) {
        std::fputs(kScenHelp, stdout);
        return kExitOk;
    }
    const std::string bad = args.unknown({"--4", "--astar", "--jps", "--jps-plus", "--jps-pruned",
                                          "--wavefront", "--maps", "--every"});
    if (!bad.empty()) return fail("rsr scen", "unknown option " + bad + " (see rsr scen --help)");
    if (args.positional().empty())
        return fail("rsr scen", "no scenario file (see rsr scen --help)");
    bool ok = true;
    const long every = args.get_long("--every", 1, ok);
    if (!ok || every < 1) return fail("rsr scen", "--every needs a positive integer");
    const bool eight = !args.has("--4");
    rsr_algorithm alg;
    std::string error;
    if (!algorithm_flag(args, alg, error)) return fail("rsr scen", error);
    const rsr_neighborhood nb = eight ? RSR_NEIGHBORHOOD_8 : RSR_NEIGHBORHOOD_4;

    rsr_path *path = nullptr, *check = nullptr;
    if (rsr_path_create(&path) != RSR_OK || rsr_path_create(&check) != RSR_OK) {
        rsr_path_destroy(path);
        return fail("rsr scen", "cannot create a path", true);
    }
    std::printf("%-28s %7s %10s %10s %10s %7s\n", "map", "queries", "prep_ms", "avg_us", "max_us",
                "wrong");
    int rc = kExitOk, total = 0, wrong = 0;
    for (const std::string &file : args.positional()) {
        std::vector<MapQueries> maps;
        std::string read_error;
        if (!read_scenarios(file, int(every), maps, read_error)) {
            rc = fail("rsr scen", read_error);
            break;
        }
        for (const MapQueries &mq : maps) {
            const std::string map_path = resolve_map(file, mq.map, args.get("--maps", ""));
            rsr_map *map = nullptr;
            if (rsr_map_load(map_path.c_str(), nb, &map) != RSR_OK) {
                rc = fail("rsr scen", "cannot load map", true); // the error names the file
                break;
            }
            const uint64_t t0 = now_ns();
            if (needs_preprocess(alg) && rsr_preprocess(map) != RSR_OK) {
                rsr_map_destroy(map);
                rc = fail("rsr scen", "cannot preprocess " + map_path, true);
                break;
            }
            const double prep_ms = double(now_ns() - t0) / 1e6;
            const MapRun r = run_map(map, mq, alg, eight, path, check);
            rsr_map_destroy(map);
            std::printf("%-28s %7zu %10.2f %10.1f %10.1f %7d\n", mq.map.c_str(), mq.queries.size(),
                        prep_ms, mq.queries.empty() ? 0.0 : r.total_us / double(mq.queries.size()),
                        r.max_us, r.wrong);
            total += r.checked;
            wrong += r.wrong;
        }
        if (rc != kExitOk) break;
    }
    rsr_path_destroy(path);
    rsr_path_destroy(check);
    if (rc != kExitOk) return rc;
    std::printf("%d answers checked, %d wrong\n", total, wrong);
    return wrong ? kExitMismatch : kExitOk;
}

} // namespace tools
