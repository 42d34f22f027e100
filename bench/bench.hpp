// SPDX-License-Identifier: MIT
// rsr-bench, the benchmark program: its options, the benchmark sets and
// their maps (sets.cpp) and the four modes. rsr_bench.cpp parses the options and
// finds the data; paper.cpp is the paper's comparison of every variant
// (variants.hpp); scaling.cpp, updates.cpp and threads.cpp the other modes.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "measure.hpp"

namespace bench {

struct BenchOptions {
    std::string data;              // folder holding movingai/ and rsr2011/ (rsr_bench.cpp finds it)
    std::string out;               // results folder ("" = none)
    std::string scen_out;          // folder for each map's instances as .map + .scen ("" = none)
    std::vector<std::string> sets; // --sets; empty: each mode's own list
    int every = 20;                // Moving AI scenario rows: keep every Nth
    int maps_every = 1;            // keep every Nth map of a set
    // 0 below means "the mode's default" (see with_defaults).
    int max_maps = 0;        // at most this many maps per set (0 = all)
    int instances = 0;       // generated instances per map
    int toggles = 0;         // --updates: random cell toggles per map
    int max_queries = 0;     // at most this many scenario rows per map (0 = all; --quick)
    int scale = 1;           // default scale for set names without ":xK"
    std::vector<int> scales; // --scaling factors
    bool nb4 = true, nb8 = true;
    bool quick = false;
    // Timing order: false (default) lets each variant answer all of a map's
    // instances in a row, as a game issuing many queries would and as the
    // paper timed them; true runs every variant on each instance in turn,
    // so each query starts with caches full of the other variants' data.
    bool interleave = false;
    uint64_t seed = 2011;

    // Whether the 8-connected (else the 4-connected) neighbourhood runs.
    bool wants(bool eight) const { return eight ? nb8 : nb4; }
};

// How a set gets its instances.
enum class SetKind { MovingAi, Hog, Generated };

struct BenchSet {
    std::string name; // as on the command line, e.g. "bgmaps:x3"
    std::string base; // "bgmaps"
    int scale = 1;
    int maps_every = 1; // from "NAME/M", else --maps-every
    SetKind kind = SetKind::Generated;
    std::string maps_dir;
    std::string scen_dir;
};

// One map of a set with its instances (scaled map: generated afresh).
struct MapJob {
    std::string name;
    std::string path;
    std::vector<Query> queries; // empty: generate on the loaded (scaled) map
    double cells = 0;           // width * height from the map's header (unscaled)
};

// `opts` with the mode's defaults in place of the options left at 0.
BenchOptions with_defaults(BenchOptions opts, int instances, int max_maps, int toggles = 0);

// Resolves "name", "name:xK", "name/M" or "name:xK/M" (every Mth map) to a
// set under opts.data; false with `error`.
bool find_set(const BenchOptions &opts, const std::string &spec, BenchSet &set, std::string &error);
// The maps of a set after --maps-every / --max-maps, with scenario rows
// after --every; false with `error`.
bool set_jobs(const BenchOptions &opts, const BenchSet &set, std::vector<MapJob> &jobs,
              std::string &error);
// find_set and set_jobs for each set of --sets, or of `defaults` (the
// mode's own list) without it; false with `error` at the first bad one.
bool load_sets(const BenchOptions &opts, const std::vector<std::string> &defaults,
               std::vector<BenchSet> &sets, std::vector<std::vector<MapJob>> &jobs,
               std::string &error);
// Loads a job's map (scaled) as cells; false with `error`.
bool load_cells(const MapJob &job, int scale, Cells &cells, std::string &error);
// The job's instances: its scenario rows, or `opts.instances` generated
// ones, seeded by set, map and scale.
std::vector<Query> job_queries(const BenchOptions &opts, const BenchSet &set, const MapJob &job,
                               const Cells &cells);

// Opens opts.out/NAME for writing (creating opts.out); nullptr when no
// --out was given. Fails loudly (returns nullptr and sets `error`) otherwise.
FILE *open_result(const BenchOptions &opts, const std::string &name, std::string &error);

// Progress on stderr: what runs, how far, time left, at most every 2 s.
class Progress {
public:
    explicit Progress(double total_work) : total_(total_work), start_(now_ns()) {}
    void add(double work) { done_ += work; }
    void report(const std::string &what, bool force = false);

private:
    double total_, done_ = 0.0;
    uint64_t start_, last_ = 0;
};

int bench_paper(const BenchOptions &opts);
int bench_scaling(const BenchOptions &opts);
int bench_updates(const BenchOptions &opts);
int bench_threads(const BenchOptions &opts);

} // namespace bench
