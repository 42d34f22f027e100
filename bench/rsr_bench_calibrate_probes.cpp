// SPDX-License-Identifier: MIT
// Fits the weights of the probes' cost model (lib/map/probes.cpp,
// kProbeCandidate): on Moving AI maps, each candidate for the default
// answers the probe queries of rsr_preprocess in a row, timed (the thread's
// CPU time, the least of several rounds, the candidates in turn in each)
// and counted (probe_work); then,
// candidate by candidate, the weights (ps a unit of counted work, at least
// 0) that fit the times best in relative error, least squares over the
// maps. Prints the table to paste into lib/map/probes.cpp, and how often
// the modelled choice picks what the timed one picks.
//
//   rsr-bench-calibrate-probes MOVINGAI_DIR [EVERY [ROUNDS]]
//   rsr-bench-calibrate-probes --fit OUTPUT...
//
// MOVINGAI_DIR holds the sets (dao, bg512, rooms, random, mazes), each
// with maps/*.map; every EVERYth map of each set (default 3) is used, both
// neighbourhoods, ROUNDS timed rounds (default 7). Each map's measures are
// printed as a `row` line; --fit reads the row lines of earlier runs'
// OUTPUT files and fits them all together, measuring nothing (several runs
// average out more of a shared machine's noise). Links the library's
// internals (not the public API alone): it reads the probes' own tables.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <dirent.h>
#include <string>
#include <vector>

#include "map/map.hpp"
#include "map/probes.hpp"
#include "rsr.h"
#include "search/searches.hpp"

namespace {

uint64_t thread_ns() {
    timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return uint64_t(ts.tv_sec) * 1000000000u + uint64_t(ts.tv_nsec);
}

struct Row {
    std::string set, map;
    int nb, c;
    double ns;               // the probes' time, least over the rounds
    double f[rsr::kWeights]; // their counted work, then times the map's size bits
};

std::vector<std::string> maps_of(const std::string &dir) {
    std::vector<std::string> out;
    if (DIR *d = opendir(dir.c_str())) {
        while (dirent *e = readdir(d)) {
            const std::string n = e->d_name;
            if (n.size() > 4 && n.compare(n.size() - 4, 4, ".map") == 0) out.push_back(n);
        }
        closedir(d);
    }
    std::sort(out.begin(), out.end());
    return out;
}

// Least squares of sum ((f . w) / ns - 1)^2 over rows, w >= 0, by
// coordinate descent on the normal equations.
std::vector<double> fit(const std::vector<const Row *> &rows) {
    constexpr int n = rsr::kWeights;
    double a[n][n] = {}, b[n] = {};
    for (const Row *r : rows) {
        double x[n];
        for (int k = 0; k < n; ++k) x[k] = r->f[k] / r->ns;
        for (int i = 0; i < n; ++i) {
            b[i] += x[i];
            for (int j = 0; j < n; ++j) a[i][j] += x[i] * x[j];
        }
    }
    std::vector<double> w(n, 0.0);
    for (int it = 0; it < 200000; ++it) {
        double moved = 0;
        for (int k = 0; k < n; ++k) {
            if (a[k][k] <= 0) continue;
            double s = b[k];
            for (int j = 0; j < n; ++j)
                if (j != k) s -= a[k][j] * w[j];
            const double v = std::max(0.0, s / a[k][k]);
            moved = std::max(moved, std::fabs(v - w[k]) * std::sqrt(a[k][k]));
            w[k] = v;
        }
        if (moved < 1e-12) break;
    }
    return w; // ns a unit
}

} // namespace

int main(int argc, char **argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: rsr-bench-calibrate-probes MOVINGAI_DIR [EVERY [ROUNDS]]\n");
        return 2;
    }
    const bool fit_only = std::string(argv[1]) == "--fit";
    const std::string root = argv[1];
    const int every = argc > 2 ? std::max(1, std::atoi(argv[2])) : 3;
    const int rounds = argc > 3 ? std::max(1, std::atoi(argv[3])) : 7;
    const char *sets[] = {"dao", "bg512", "rooms", "random", "mazes"};
    std::vector<Row> rows;
    rsr::SearchScratch scratch;
    rsr::SearchResult result;
    for (int a = 2; fit_only && a < argc; ++a) {
        FILE *f = std::fopen(argv[a], "r");
        if (!f) {
            std::perror(argv[a]);
            return 2;
        }
        char line[4096];
        while (std::fgets(line, sizeof line, f)) {
            // row SET MAP NB NAME (words) NS F...: the numbers from the end.
            std::vector<std::string> t;
            for (char *w = std::strtok(line, " \n"); w; w = std::strtok(nullptr, " \n"))
                t.push_back(w);
            if (t.size() < size_t(6 + rsr::kWeights) || t[0] != "row") continue;
            Row r{t[1], t[2], std::atoi(t[3].c_str()), -1, 0, {}};
            const size_t ns_at = t.size() - 1 - size_t(rsr::kWeights);
            std::string name;
            for (size_t i = 4; i < ns_at; ++i) name += (i > 4 ? " " : "") + t[i];
            for (int c = 0; c < rsr::kCandidates; ++c)
                if (name == rsr::kProbeCandidate[c].name) r.c = c;
            if (r.c < 0) continue;
            r.ns = std::atof(t[ns_at].c_str());
            for (int k = 0; k < rsr::kWeights; ++k)
                r.f[k] = std::atof(t[ns_at + 1 + size_t(k)].c_str());
            rows.push_back(r);
        }
        std::fclose(f);
    }
    for (const char *set : sets) {
        if (fit_only) break;
        const std::vector<std::string> maps = maps_of(root + "/" + set + "/maps");
        for (size_t m = 0; m < maps.size(); m += size_t(every))
            for (int nb : {8, 4}) {
                const std::string path = root + "/" + set + "/maps/" + maps[m];
                rsr_map *map = nullptr;
                if (rsr_map_load(path.c_str(), nb == 8 ? RSR_NEIGHBORHOOD_8 : RSR_NEIGHBORHOOD_4,
                                 &map) != RSR_OK ||
                    rsr_preprocess(map) != RSR_OK) {
                    std::fprintf(stderr, "%s: %s\n", path.c_str(), rsr_last_error());
                    rsr_map_destroy(map);
                    continue;
                }
                const rsr::SearchView view = map->search_view();
                rsr::ProbeRun probes;
                probes.start(map->grid, map->components);
                // The candidates available, each timed in every round in
                // turn (a noisy moment of the machine then falls on one
                // round of each, not on all the rounds of one), the least
                // round kept; then counted once.
                std::vector<Row> mine;
                for (int c = 0; c < rsr::kCandidates; ++c)
                    if (rsr::find_search(rsr::kProbeCandidate[c].algorithm)->complete_on(view) &&
                        probes.probes() > 0)
                        mine.push_back(Row{set, maps[m], nb, c, 1e300, {}});
                double least_jumper = 1e300;
                for (int r = 0; r < rounds; ++r)
                    for (Row &row : mine) {
                        const rsr::ProbeCandidate &cand = rsr::kProbeCandidate[row.c];
                        // The ones far behind a jumper are never chosen: one round.
                        if (r > 0 && row.c >= rsr::kJumpers && row.ns > 20 * least_jumper) continue;
                        const rsr::Search &search = *rsr::find_search(cand.algorithm);
                        rsr::SearchView v = view;
                        v.steer = cand.steer;
                        const uint64_t t0 = thread_ns();
                        for (int i = 0; i < probes.probes(); ++i)
                            search.find(v, probes.probe_start(i), probes.probe_goal(i), scratch,
                                        result);
                        row.ns = std::min(row.ns, double(thread_ns() - t0));
                        if (row.c < rsr::kJumpers) least_jumper = std::min(least_jumper, row.ns);
                    }
                for (Row &row : mine) {
                    for (int i = 0; i < probes.probes(); ++i) {
                        rsr::ProbeWork work;
                        rsr::probe_work(view, row.c, probes.probe_start(i), probes.probe_goal(i),
                                        scratch, result, work);
                        for (int k = 0; k < rsr::kFeatures; ++k) {
                            row.f[k] += double(work[k]);
                            row.f[rsr::kFeatures + k] +=
                                double(work[k]) * rsr::size_bits(map->grid);
                        }
                    }
                    rows.push_back(row);
                    std::printf("row %s %s %d %s %.0f", set, maps[m].c_str(), nb,
                                rsr::kProbeCandidate[row.c].name, row.ns);
                    for (double f : row.f) std::printf(" %.0f", f);
                    std::printf("\n");
                    std::fflush(stdout);
                }
                rsr_map_destroy(map);
            }
    }
    // The weights, candidate by candidate, neighbourhood by neighbourhood.
    double w[rsr::kCandidates][2][rsr::kWeights] = {};
    std::printf("const ProbeCandidate kProbeCandidate[kCandidates] = {\n");
    for (int c = 0; c < rsr::kCandidates; ++c) {
        const rsr::ProbeCandidate &cand = rsr::kProbeCandidate[c];
        std::string line[2];
        for (int eight = 0; eight <= 1; ++eight) {
            std::vector<const Row *> mine;
            for (const Row &r : rows)
                if (r.c == c && r.ns > 0 && (r.nb == 8) == bool(eight)) mine.push_back(&r);
            const std::vector<double> fitted = fit(mine);
            double err = 0;
            for (int k = 0; k < rsr::kWeights; ++k)
                w[c][eight][k] = std::round(fitted[size_t(k)] * 1000); // ps
            for (const Row *r : mine) {
                double p = 0;
                for (int k = 0; k < rsr::kWeights; ++k) p += w[c][eight][k] / 1000 * r->f[k];
                err += std::fabs(p / r->ns - 1);
            }
            char buf[512];
            int n = std::snprintf(buf, sizeof buf, "{");
            for (int k = 0; k < rsr::kWeights; ++k)
                n += std::snprintf(buf + n, sizeof buf - size_t(n), "%s%.0f", k ? ", " : "",
                                   w[c][eight][k]);
            std::snprintf(buf + n, sizeof buf - size_t(n),
                          "} /* %d-connected: %zu maps, mean "
                          "relative error %.3f */",
                          eight ? 8 : 4, mine.size(),
                          mine.empty() ? 0.0 : err / double(mine.size()));
            line[eight] = buf;
        }
        std::printf("    {\"%s\", %d, %s, %llu,\n     {%s,\n      %s}},\n", cand.name,
                    cand.algorithm, cand.steer ? "true" : "false", (unsigned long long)cand.slice,
                    line[0].c_str(), line[1].c_str());
    }
    std::printf("};\n");
    // How the modelled choice (the cheapest, plain comparison) fares on the
    // timed probes against the fastest, set by set: the sum of the chosen
    // ones' times over the fastest ones'.
    for (const char *set : sets)
        for (int nb : {8, 4}) {
            double chosen = 0, best = 0;
            int maps = 0, same = 0;
            for (size_t i = 0; i < rows.size();) {
                size_t j = i;
                double tmin = 1e300, cmin = 1e300, tchosen = 0;
                int fastest = -1, cheapest = -1;
                for (; j < rows.size() && rows[j].map == rows[i].map && rows[j].nb == rows[i].nb &&
                       rows[j].set == rows[i].set;
                     ++j) {
                    const Row &r = rows[j];
                    if (r.c == rsr::kJpsPrunedPlain) continue;
                    double p = 0;
                    for (int k = 0; k < rsr::kWeights; ++k) p += w[r.c][r.nb == 8][k] * r.f[k];
                    if (r.ns < tmin) tmin = r.ns, fastest = r.c;
                    if (p < cmin) cmin = p, cheapest = r.c, tchosen = r.ns;
                }
                if (rows[i].set == set && rows[i].nb == nb) {
                    ++maps;
                    same += fastest == cheapest;
                    chosen += tchosen;
                    best += tmin;
                }
                i = j;
            }
            if (maps)
                std::printf("set %s %d-connected: %d maps, same choice on %d, chosen/fastest "
                            "probe time %.3f\n",
                            set, nb, maps, same, chosen / best);
        }
    return 0;
}
