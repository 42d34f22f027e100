// SPDX-License-Identifier: MIT
// How a map chooses what RSR_ALGORITHM_AUTO runs: probe queries, timed,
// on the structures rsr_preprocess (or rsr_map_maintain) has built.
#pragma once

#include <cstdint>
#include <functional>

#include "base/grid.hpp"
#include "search/scratch.hpp"
#include "search/view.hpp"
#include "structures/blocks.hpp"
#include "structures/components.hpp"

namespace rsr {

// The probe queries RSR_ALGORITHM_AUTO is chosen by, run a query at a time
// so that rsr_map_maintain can spread them over its calls: the same pairs
// of free cells every time (a fixed generator, one component each), each
// candidate answering all of them in a row, two rounds, every query timed
// by the thread's CPU time.
class ProbeRun {
public:
    // Picks the probes on grid as it is now (its components), expecting a
    // probe query to take up to longest_ns. May throw (the labels).
    void start(const Grid &grid, const Components &components, uint64_t longest_ns = 0);
    bool started() const { return started_; }
    // Runs probes on view (the grid start saw, with its decomposition,
    // block tree, run ends and landmarks, installed or not), while more(ns)
    // says there is time for one more that takes about ns (the longest
    // yet); true once all have run. May throw (the probes' scratch): then
    // start again.
    bool run(const SearchView &view, const std::function<bool(uint64_t)> &more);
    // After run returned true: the fastest of JPS, JPS+, JPS pruned by the
    // block tree (with the landmarks or not), RSR, A* or (4-connected) the
    // wavefront, the lowest sum of per-query minimums over the rounds (and
    // the rules in lib/map/probes.cpp); and blocks stops steering by the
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
    // What each candidate runs: a search of the table, steered by the
    // corridor's bound or not (kJpsPrunedPlain), and the expansions
    // between two looks at the clock for the ones run in slices.
    struct Candidate {
        int algorithm;
        bool steer;
        uint64_t slice;
    };
    static const Candidate kCandidate[kCandidates];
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

// A ProbeRun's choice with nothing spread out: rsr_preprocess's, on view
// (whose block tree is blocks) and the grid's components. Sets
// *longest_ns (if not null) to the longest probe query. May throw.
int fastest_algorithm(const SearchView &view, const Components &components, BlockTree &blocks,
                      uint64_t *longest_ns = nullptr);

} // namespace rsr
