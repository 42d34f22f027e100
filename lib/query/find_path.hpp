// SPDX-License-Identifier: MIT
// One query, from its arguments to its answer: the one place that checks a
// query against its map and picks the search that answers it. The C entry
// points and the batch workers all come through here.
#pragma once

#include <cstdint>
#include <functional>

#include "search/jps.hpp"
#include "map/map.hpp"
#include "rsr.h"
#include "search/scratch.hpp"
#include "query/slicing.hpp"

struct rsr_path {
    rsr::SearchScratch scratch;
    rsr::SearchResult result;
    rsr::Slice slice; // a time-sliced search under way (lib/query/slicing.hpp)
};

namespace rsr {

struct Query {
    int32_t sx, sy, gx, gy;
    int algorithm; // an rsr_algorithm value, not yet checked
    int agent_size = 1; // the agent's side in cells (lib/map/agents.hpp), not yet checked
};

// Checks q against map: the algorithm, the agent size, both cells inside
// and free, RSR only on a preprocessed map, both cells in one component.
// Sets view to the map the search runs on (map itself, or the agent
// size's view) and algorithm to the search that answers it (AUTO resolved
// to the view's default_algorithm). Returns RSR_OK or the failure
// (message in rsr_last_error()). May throw bad_alloc.
rsr_status check_query(const rsr_map &map, const Query &q, const rsr_map *&view, int &algorithm);

// What the pruned jump searches read besides the grid on map (a search's
// view, preprocessed with rectangles): the decomposition and its block
// tree, and for RSR_ALGORITHM_JPS_LANDMARKS the landmarks.
inline BlockPruning pruning_for(const rsr_map &map, int algorithm) {
    return {&*map.dec, &map.blocks, true,
            algorithm == RSR_ALGORITHM_JPS_LANDMARKS ? &map.landmarks : nullptr};
}

// Answers q on map into result, using scratch. On success result holds the
// path; on RSR_ERR_NO_PATH it is empty but keeps the search's counters;
// on any other failure it is cleared. The status's message is in
// rsr_last_error(). Never throws.
rsr_status find_path(const rsr_map &map, const Query &q, SearchScratch &scratch,
                     SearchResult &result) noexcept;

// The probe queries RSR_ALGORITHM_AUTO is chosen by, run a query at a time
// so that rsr_map_maintain can spread them over its calls: the same pairs
// of free cells every time (a fixed generator, one component each), each
// candidate answering all of them in a row, two rounds, every query timed
// by the thread's CPU time.
class ProbeRun {
public:
    // Picks the probes on map as it is now, expecting a probe query to take
    // up to longest_ns. May throw (the labels).
    void start(const rsr_map &map, uint64_t longest_ns = 0);
    bool started() const { return started_; }
    // Runs probes, on map's grid with dec, its block tree, run ends and
    // landmarks (built for it, installed or not), while more(ns) says there
    // is time for one more that takes about ns (the longest yet); true once
    // all have run. May throw (the probes' scratch): then start again.
    bool run(const rsr_map &map, const Decomposition &dec, BlockTree &blocks,
             const RunEnds &run_ends, const Landmarks &landmarks,
             const std::function<bool(uint64_t)> &more);
    // After run returned true: the fastest of JPS, JPS+, JPS pruned by the
    // block tree (with the landmarks or not), RSR, A* or (4-connected) the
    // wavefront, the lowest sum of per-query minimums over the rounds (and
    // the rules in lib/query/find_path.cpp); and blocks stops steering by the
    // corridor's bound where that does not pay. Changes nothing else.
    int choose(BlockTree &blocks) const;
    // The longest probe query yet, over every run of this object.
    uint64_t longest_ns() const { return longest_ns_; }
    // What the probes' searches hold (their scratch, kept between calls).
    size_t memory_bytes() const { return sizeof *this + scratch_.memory_bytes(); }

private:
    static constexpr int kProbes = 16, kProbeRounds = 2;
    enum {
        kJpsPruned,
        kJpsPrunedPlain, // JPS pruned not steered: whether the tree keeps steering
        kJpsLandmarks,
        kJpsPlus,
        kJps,
        kRsr,
        kWavefront, // from here on, searches cut short once they are too slow
        kAstar,
        kCandidates
    };
    static constexpr int kJumpers = kWavefront;
    uint32_t probe_[kProbes][2] = {};
    int n_ = 0;
    uint64_t best_[kProbes][kCandidates] = {};
    uint64_t expanded_[kCandidates] = {}; // over the first round (every round's alike)
    bool in_[kCandidates] = {};           // available, and not dropped
    // Where the run is: the round, the candidate, its next probe, its time
    // in the round so far, the least round of a jumper before it.
    int round_ = 0, c_ = 0, i_ = 0;
    uint64_t total_ = 0, lead_ = UINT64_MAX;
    uint64_t longest_ns_ = 0;
    bool started_ = false;
    SearchScratch scratch_;
    SearchResult result_;
};

// A ProbeRun's choice with nothing spread out: rsr_preprocess's. Sets
// *longest_ns (if not null) to the longest probe query. May throw.
int fastest_algorithm(const rsr_map &map, const Decomposition &dec, BlockTree &blocks,
                      const RunEnds &run_ends, const Landmarks &landmarks,
                      uint64_t *longest_ns = nullptr);

} // namespace rsr
