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

// The benchmark clocks. A sample (one query, one update) is timed by the
// steady clock, which the C library reads without entering the kernel
// (vDSO), its own cost subtracted. The thread's CPU clock cannot be read
// without a system call, and on a kernel that isolates its page tables
// (PTI, as on this project's benchmark machine) every system call empties
// the TLB: read around each sample, it cost 1.25 us a read and slowed the
// sample after it by as much again on large maps. So the CPU clock times
// blocks of samples (a variant's queries on a map, a run of updates)
// instead, and end_block() takes off the samples what the block's wall
// time exceeds its CPU time by: on a shared machine a preempted sample is
// charged for its own work only.
// `wall` makes both clocks the steady one (nothing is taken off).
void use_bench_clock(bool wall);
bool bench_clock_is_wall();
uint64_t bench_now();
// Microseconds from `t0` (a bench_now() value) to now, minus the clock cost.
double bench_us(uint64_t t0);
// A block of samples: begin_block() before the first, end_block() after
// the last with the block's samples (us, as bench_us measured them), which
// it corrects for preemption: when they add up to more than the thread ran
// in the block (less the timing loop's own cost), the excess comes off the
// longest samples, none below the block's median.
uint64_t begin_block();
void end_block(uint64_t block_t0, std::vector<double *> &samples);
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
