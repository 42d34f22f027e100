// SPDX-License-Identifier: MIT
// rsr path: one query on one map, printed with its statistics and cells.
#include <cstdio>
#include <vector>

#include "commands.hpp"
#include "common.hpp"

namespace tools {

namespace {

const char kPathHelp[] =
    "usage: rsr path MAP SX SY GX GY [--4] [--astar | --jps | --jps-plus | --jps-pruned |\n"
    "                --wavefront] [--no-pr] [--no-op] [--nearest] [--repeat N]\n"
    "\n"
    "Finds an optimal path from (SX, SY) to (GX, GY) on the Moving AI map MAP\n"
    "(x is the column, y the row, (0, 0) the top-left cell) and prints its cost,\n"
    "its length in cells, the nodes expanded, the search time (wall clock) and\n"
    "what that time is, then one \"x y\" line per cell.\n"
    "\n"
    "  --4         4-connected moves only (default: 8-connected, no corner cutting)\n"
    "  --astar     plain A* on the grid instead of RSR\n"
    "  --jps       jump point search on the grid (no preprocessing) instead of RSR\n"
    "  --jps-plus  jump point search with the run ends rsr_preprocess builds\n"
    "  --jps-pruned  JPS+ generating no node in a rectangle off every shortest path\n"
    "  --wavefront  A* in waves of equal f, 64 cells a word (4-connected; JPS on 8)\n"
    "  --no-pr     RSR without perimeter reduction\n"
    "  --no-op     RSR without online pruning\n"
    "  --nearest   when the goal is blocked or cannot be reached, the optimal path\n"
    "              to the reachable cell nearest to it (straight-line distance;\n"
    "              ties by cost, then row, then column) instead of \"no path\";\n"
    "              prints \"partial 1\" then, \"partial 0\" when the goal was reached\n"
    "  --repeat N  time the query N more times after the first and print their\n"
    "              median: the first query of a process is cold (it allocates the\n"
    "              search's memory and faults its pages in), the repeats are warm\n"
    "              (default 0: the first query's time)\n"
    "\n"
    "Exit status: 0 path found, 1 no path, 2 usage or input error.\n";

} // namespace

int cmd_path(int argc, char **argv) {
    const Args args(argc, argv, {"--repeat"});
    if (args.has("--help")) {
        std::fputs(kPathHelp, stdout);
        return kExitOk;
    }
    const std::string bad =
        args.unknown({"--4", "--astar", "--jps", "--jps-plus", "--jps-pruned", "--wavefront",
                      "--no-pr", "--no-op", "--nearest", "--repeat"});
    if (!bad.empty()) return fail("rsr path", "unknown option " + bad + " (see rsr path --help)");
    const auto &pos = args.positional();
    if (pos.size() != 5) return fail("rsr path", "expected MAP SX SY GX GY (see rsr path --help)");
    int32_t c[4];
    for (int i = 0; i < 4; ++i)
        if (!parse_int(pos[size_t(i) + 1], c[i]))
            return fail("rsr path", "'" + pos[size_t(i) + 1] + "' is not a coordinate");
    bool ok = true;
    const long repeat = args.get_long("--repeat", 0, ok);
    if (!ok || repeat > 1000000)
        return fail("rsr path", "--repeat needs an integer from 0 to 1000000");

    rsr_algorithm alg;
    std::string error;
    if (!algorithm_flag(args, alg, error)) return fail("rsr path", error);
    const char *label = algorithm_label(alg);
    rsr_map *map = nullptr;
    rsr_path *path = nullptr;
    int rc = kExitOk;
    const rsr_neighborhood nb = args.has("--4") ? RSR_NEIGHBORHOOD_4 : RSR_NEIGHBORHOOD_8;
    if (rsr_map_load(pos[0].c_str(), nb, &map) != RSR_OK)
        return fail("rsr path", "cannot load map", true);
    if (needs_preprocess(alg) &&
        (rsr_map_set_option(map, RSR_OPTION_PERIMETER_REDUCTION, !args.has("--no-pr")) ||
         rsr_map_set_option(map, RSR_OPTION_ONLINE_PRUNING, !args.has("--no-op")) ||
         rsr_preprocess(map))) {
        rc = fail("rsr path", "cannot preprocess the map", true);
    } else if (rsr_path_create(&path) != RSR_OK) {
        rc = fail("rsr path", "cannot create a path", true);
    } else {
        const bool nearest = args.has("--nearest");
        int partial = 0;
        auto query = [&] {
            return nearest ? rsr_find_path_nearest(map, c[0], c[1], c[2], c[3], alg, path, &partial)
                           : rsr_find_path_with(map, c[0], c[1], c[2], c[3], alg, path);
        };
        // The first query doubles as the warm-up of the repeats.
        uint64_t t0 = now_ns();
        const rsr_status st = query();
        double us = double(now_ns() - t0) / 1e3;
        std::vector<double> warm;
        for (long i = 0; st == RSR_OK && i < repeat; ++i) {
            t0 = now_ns();
            query();
            warm.push_back(double(now_ns() - t0) / 1e3);
        }
        if (!warm.empty()) us = median(warm);
        if (st == RSR_ERR_NO_PATH) {
            std::printf("no path\nexpanded %llu\n",
                        (unsigned long long)rsr_path_nodes_expanded(path));
            rc = kExitMismatch;
        } else if (st != RSR_OK) {
            rc = fail("rsr path", "query failed", true);
        } else {
            std::printf("algorithm %s\ncost %.6f\nlength %zu\nexpanded %llu\ntime_us %.1f\n", label,
                        rsr_path_cost(path), rsr_path_size(path),
                        (unsigned long long)rsr_path_nodes_expanded(path), us);
            if (nearest) std::printf("partial %d\n", partial);
            if (warm.empty())
                std::printf("timed the first query (cold: it allocates the search's memory)\n");
            else std::printf("timed median of %zu warm queries after the first\n", warm.size());
            std::printf("path\n");
            const rsr_point *p = rsr_path_points(path);
            for (size_t i = 0; i < rsr_path_size(path); ++i) std::printf("%d %d\n", p[i].x, p[i].y);
        }
    }
    rsr_path_destroy(path);
    rsr_map_destroy(map);
    return rc;
}

} // namespace tools
