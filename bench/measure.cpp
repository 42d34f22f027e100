// SPDX-License-Identifier: MIT
#include "measure.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <time.h>

namespace bench {

namespace {

bool g_wall = false;
double g_overhead_us = 0.0; // a bench_now() / bench_us() pair
double g_loop_us = 0.0;     // what a sample costs the block beyond its reading

uint64_t read_clock(clockid_t id) {
    timespec ts;
    clock_gettime(id, &ts);
    return uint64_t(ts.tv_sec) * 1000000000ULL + uint64_t(ts.tv_nsec);
}

// The block clock: the thread's CPU time (a system call), or wall time.
uint64_t block_clock() { return read_clock(g_wall ? CLOCK_MONOTONIC : CLOCK_THREAD_CPUTIME_ID); }

constexpr double kCostTolerance = 1e-6;

} // namespace

void use_bench_clock(bool wall) {
    g_wall = wall;
    g_overhead_us = 0.0;
    std::vector<double> empty(201);
    for (double &e : empty) {
        const uint64_t t0 = bench_now();
        e = double(bench_now() - t0) / 1e3;
    }
    g_overhead_us = median(empty);
    // A block of empty samples: what the block clock counts that the
    // samples do not (the clock reads themselves, the loop).
    constexpr size_t kSamples = 2000;
    std::vector<double> samples(kSamples);
    const uint64_t b0 = block_clock();
    for (double &e : samples) e = bench_us(bench_now());
    const double block = double(block_clock() - b0) / 1e3;
    double sum = 0;
    for (double e : samples) sum += e;
    g_loop_us = std::max(0.0, (block - sum) / double(kSamples));
}

bool bench_clock_is_wall() { return g_wall; }

uint64_t bench_now() { return read_clock(CLOCK_MONOTONIC); }

double bench_us(uint64_t t0) {
    const double us = double(read_clock(CLOCK_MONOTONIC) - t0) / 1e3 - g_overhead_us;
    return us > 0.0 ? us : 0.0;
}

uint64_t begin_block() { return block_clock(); }

void end_block(uint64_t block_t0, std::vector<double *> &samples) {
    const double ran = double(block_clock() - block_t0) / 1e3 - g_loop_us * double(samples.size());
    double sum = 0;
    for (const double *s : samples) sum += *s;
    // Below 1% (and 2 us) the difference is the clocks' noise, not preemption.
    double excess = sum - ran;
    if (samples.empty() || excess <= std::max(2.0, 0.01 * ran)) return;
    std::vector<double> values;
    for (const double *s : samples) values.push_back(*s);
    const double floor = median(values);
    std::sort(samples.begin(), samples.end(),
              [](const double *a, const double *b) { return *a > *b; });
    for (double *s : samples) {
        if (excess <= 0 || *s <= floor) break;
        const double take = std::min(excess, *s - floor);
        *s -= take;
        excess -= take;
    }
}

uint64_t bench_build_now() {
    return read_clock(g_wall ? CLOCK_MONOTONIC : CLOCK_PROCESS_CPUTIME_ID);
}

double bench_build_us(uint64_t t0) { return double(bench_build_now() - t0) / 1e3; }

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
    double expanded = 0;
    std::vector<double> us(qs.size());
    const uint64_t block = begin_block();
    for (size_t i = 0; i < qs.size(); ++i) {
        const Query &q = qs[i];
        const uint64_t t0 = bench_now();
        const rsr_status st = rsr_find_path_with(map, q.sx, q.sy, q.gx, q.gy, alg, path);
        us[i] = bench_us(t0);
        expanded += double(rsr_path_nodes_expanded(path));
        const double c = st == RSR_OK ? rsr_path_cost(path) : -1.0;
        if (!check) costs.push_back(c);
        else if (st != RSR_OK || !same_cost(c, costs[i])) {
            wrong_answer(what, q, c, costs[i]);
            return false;
        }
    }
    std::vector<double *> samples;
    for (double &u : us) samples.push_back(&u);
    end_block(block, samples);
    out.avg_us = qs.empty() ? 0 : std::accumulate(us.begin(), us.end(), 0.0) / double(qs.size());
    out.expanded = qs.empty() ? 0 : expanded / double(qs.size());
    return true;
}

} // namespace bench
