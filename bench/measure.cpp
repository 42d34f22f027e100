// SPDX-License-Identifier: MIT
#include "measure.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <time.h>

namespace bench {

namespace {

bool g_wall = false;
double g_overhead_us = 0.0;

uint64_t read_clock(clockid_t cpu = CLOCK_THREAD_CPUTIME_ID) {
    if (g_wall) return now_ns();
    timespec ts;
    clock_gettime(cpu, &ts);
    return uint64_t(ts.tv_sec) * 1000000000ULL + uint64_t(ts.tv_nsec);
}

constexpr double kCostTolerance = 1e-6;

} // namespace

void use_bench_clock(bool wall) {
    g_wall = wall;
    g_overhead_us = 0.0;
    std::vector<double> empty(201);
    for (double &e : empty) {
        const uint64_t t0 = read_clock();
        e = double(read_clock() - t0) / 1e3;
    }
    g_overhead_us = median(empty);
}

bool bench_clock_is_wall() { return g_wall; }

uint64_t bench_now() { return read_clock(); }

double bench_us(uint64_t t0) {
    const double us = double(read_clock() - t0) / 1e3 - g_overhead_us;
    return us > 0.0 ? us : 0.0;
}

uint64_t bench_build_now() { return read_clock(CLOCK_PROCESS_CPUTIME_ID); }

double bench_build_us(uint64_t t0) {
    return double(read_clock(CLOCK_PROCESS_CPUTIME_ID) - t0) / 1e3;
}

double mean(const std::vector<double> &values) {
    if (values.empty()) return 0.0;
    return std::accumulate(values.begin(), values.end(), 0.0) / double(values.size());
}

PathPtr new_path() {
    rsr_path *p = nullptr;
    if (rsr_path_create(&p) != RSR_OK) return nullptr;
    return PathPtr(p);
}

uint64_t map_stat(const rsr_map *m, rsr_map_stat key) {
    uint64_t v = 0;
    rsr_map_get_stat(m, key, &v);
    return v;
}

bool same_cost(double a, double b) { return std::fabs(a - b) <= kCostTolerance * (1.0 + b); }

const Query *farthest(const std::vector<Query> &qs) {
    const auto spread = [](const Query &q) {
        return std::abs(q.gx - q.sx) + std::abs(q.gy - q.sy);
    };
    const Query *far = nullptr;
    for (const Query &q : qs)
        if (!far || spread(q) > spread(*far)) far = &q;
    return far;
}

int wrong_answer(const std::string &what, const Query &q, double got, double want) {
    std::fprintf(stderr,
                 "\nWRONG ANSWER (a librsr bug, please report it): %s, query (%d, %d) -> (%d, %d): "
                 "cost %.9f, expected %.9f\n",
                 what.c_str(), q.sx, q.sy, q.gx, q.gy, got, want);
    return kExitMismatch;
}

bool time_queries(const rsr_map *map, const std::vector<Query> &qs, rsr_algorithm alg,
                  rsr_path *path, std::vector<double> &costs, bool check, const std::string &what,
                  Timed &out) {
    if (const Query *far = farthest(qs))
        rsr_find_path_with(map, far->sx, far->sy, far->gx, far->gy, alg, path);
    double total = 0, expanded = 0;
    for (size_t i = 0; i < qs.size(); ++i) {
        const Query &q = qs[i];
        const uint64_t t0 = bench_now();
        const rsr_status st = rsr_find_path_with(map, q.sx, q.sy, q.gx, q.gy, alg, path);
        total += bench_us(t0);
        expanded += double(rsr_path_nodes_expanded(path));
        const double c = st == RSR_OK ? rsr_path_cost(path) : -1.0;
        if (!check)
            costs.push_back(c);
        else if (st != RSR_OK || !same_cost(c, costs[i])) {
            wrong_answer(what, q, c, costs[i]);
            return false;
        }
    }
    out.avg_us = qs.empty() ? 0 : total / double(qs.size());
    out.expanded = qs.empty() ? 0 : expanded / double(qs.size());
    return true;
}

} // namespace bench
