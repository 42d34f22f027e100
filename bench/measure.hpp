// SPDX-License-Identifier: MIT
// What every benchmark mode measures with: the benchmark clock, owning
// handles, map statistics, the cost comparison and the report of a wrong
// answer.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "common.hpp"

namespace bench {

using namespace tools; // the helpers rsr-bench shares with rsr (tools/common.hpp)

// Prefix of every message rsr-bench prints.
constexpr const char *kProgram = "rsr-bench";

// The benchmark clock. On a shared machine wall time charges a query for
// every preemption, so by default benchmarks read the thread's CPU time;
// `wall` selects the steady clock. Either way the clock's own cost,
// measured once, is subtracted from each reading.
void use_bench_clock(bool wall);
bool bench_clock_is_wall();
uint64_t bench_now();
// Microseconds from `t0` (a bench_now() value) to now, minus the clock cost.
double bench_us(uint64_t t0);
// The same for rsr_preprocess, which may build on a second thread
// (RSR_OPTION_PARALLEL_PREPROCESS): the process's CPU time, all threads,
// instead of the calling thread's (or wall time, as above).
uint64_t bench_build_now();
double bench_build_us(uint64_t t0);

double mean(const std::vector<double> &values);

struct MapDeleter {
    void operator()(rsr_map *m) const { rsr_map_destroy(m); }
};
using MapPtr = std::unique_ptr<rsr_map, MapDeleter>;
struct PathDeleter {
    void operator()(rsr_path *p) const { rsr_path_destroy(p); }
};
using PathPtr = std::unique_ptr<rsr_path, PathDeleter>;

// A new path; empty (with rsr_last_error set) on failure.
PathPtr new_path();

// A map statistic; 0 when the map does not keep it.
uint64_t map_stat(const rsr_map *m, rsr_map_stat key);

// Whether two optimal costs agree, up to the rounding of summed sqrt(2)s.
bool same_cost(double a, double b);

// The query whose start and goal lie farthest apart (nullptr when `qs` is
// empty). Each mode answers it once, untimed, before timing: a path's first
// search on a larger map allocates its scratch, and the farthest pair surely
// searches (a short pair may be answered inside one rectangle and grow
// nothing).
const Query *farthest(const std::vector<Query> &qs);

// The average time and nodes expanded of one algorithm over a query list.
struct Timed {
    double avg_us = 0, expanded = 0;
};

// Times `alg` on every query of `qs` (after the untimed farthest one).
// With `check` false it records each cost in `costs`; with `check` true it
// compares each cost with `costs` instead and, on a difference or a failed
// query, reports it as wrong_answer(`what`, ...) and returns false.
bool time_queries(const rsr_map *map, const std::vector<Query> &qs, rsr_algorithm alg,
                  rsr_path *path, std::vector<double> &costs, bool check, const std::string &what,
                  Timed &out);

// Prints a wrong answer (`what` names the set, map, variant and
// neighbourhood) and returns kExitMismatch: a wrong cost is a librsr bug.
int wrong_answer(const std::string &what, const Query &q, double got, double want);

} // namespace bench
