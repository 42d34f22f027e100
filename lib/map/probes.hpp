// SPDX-License-Identifier: MIT
// How a map chooses what RSR_ALGORITHM_AUTO runs: probe queries on the
// structures rsr_preprocess (or rsr_map_maintain) has built, their work
// counted and its cost modelled by fixed weights, never timed.
#pragma once

#include <cstdint>
#include <functional>

#include "base/grid.hpp"
#include "search/scratch.hpp"
#include "search/view.hpp"
#include "structures/blocks.hpp"
#include "structures/components.hpp"

namespace rsr {

// What a probe query's modelled cost is counted in: one each, the nodes
// expanded and generated, and the work the searches count when asked
// (WorkCounts, lib/search/scratch.hpp).
enum ProbeFeature { kQuery, kExpanded, kGenerated, kScans, kWords, kSteps, kPoints, kFeatures };
using ProbeWork = uint64_t[kFeatures];

// The candidates for RSR_ALGORITHM_AUTO, and the weights their modelled
// cost is fitted with (lib/map/probes.cpp says how).
enum ProbeCandidateId {
    kJpsPruned,
    kJpsPrunedPlain, // JPS pruned not steered: whether the tree keeps steering
    kJpsLandmarks,
    kJpsPlus,
    kJps,
    kRsr,
    kWavefront, // from here on, searches cut short once they cost too much
    kAstar,
    kCandidates
};
constexpr int kJumpers = kWavefront;
// What each candidate runs: a search of the table, steered by the
// corridor's bound or not (kJpsPrunedPlain), the expansions of a slice
// for the ones cut short, and what each unit of its counted work
// (ProbeFeature) costs, in ps, on 4-connected maps (ps[0]) and 8-connected
// ones (ps[1]), whose loops differ (the bucket queue and integer f, the
// 4-ary heap and octile f, the runs they scan): ps[n][k] a unit of
// feature k, plus ps[n][kFeatures + k] times the bits of the map's padded
// cell count (a larger map's data sits farther out in the caches).
constexpr int kWeights = 2 * kFeatures;
struct ProbeCandidate {
    const char *name;
    int algorithm;
    bool steer;
    uint64_t slice;
    uint64_t ps[2][kWeights];
};
extern const ProbeCandidate kProbeCandidate[kCandidates];

// Candidate c's answer to one probe query on view, counted: its work in
// `work`, its modelled cost in ps returned. Runs to completion. May throw.
uint64_t probe_work(const SearchView &view, int c, uint32_t start, uint32_t goal,
                    SearchScratch &scratch, SearchResult &result, ProbeWork &work);
// The modelled cost of candidate c's counted work on grid, in ps.
uint64_t modelled_ps(int c, const Grid &grid, const ProbeWork &work);
// The bits of grid's padded cell count, what the weights scale with.
int size_bits(const Grid &grid);

// The probe queries RSR_ALGORITHM_AUTO is chosen by, run a query at a time
// so that rsr_map_maintain can spread them over its calls: the same pairs
// of free cells every time (a fixed generator, one component each), each
// candidate answering all of them in a row, every query's work counted and
// its cost modelled from the counts (never timed: the choice is the same
// on every machine and under any load, however the queries are spread).
class ProbeRun {
public:
    // Picks the probes on grid as it is now (its components), expecting a
    // probe query to take up to longest_ns. May throw (the labels).
    void start(const Grid &grid, const Components &components, uint64_t longest_ns = 0);
    bool started() const { return started_; }
    // Runs probes on view (the grid start saw, with its decomposition,
    // block tree, run ends and landmarks, installed or not), while more(ns)
    // says there is time for one more that takes about ns (the longest
    // yet, by the thread's clock: what decides when, never what is
    // chosen); true once all have run. May throw (the probes' scratch):
    // then start again.
    bool run(const SearchView &view, const std::function<bool(uint64_t)> &more);
    // After run returned true: the cheapest of JPS, JPS+, JPS pruned by the
    // block tree (with the landmarks or not), RSR, A* or (4-connected) the
    // wavefront, the lowest modelled cost over the probes (and the rules in
    // lib/map/probes.cpp); and blocks stops steering by the corridor's
    // bound where that does not pay. Changes nothing else.
    int choose(BlockTree &blocks) const;
    // The longest probe query yet, over every run of this object.
    uint64_t longest_ns() const { return longest_ns_; }
    // What the probes' searches hold (their scratch, kept between calls).
    size_t memory_bytes() const { return sizeof *this + scratch_.memory_bytes(); }
    // The probe pairs start picked (padded cell indices).
    int probes() const { return n_; }
    uint32_t probe_start(int i) const { return probe_[i][0]; }
    uint32_t probe_goal(int i) const { return probe_[i][1]; }
    // After run returned true: candidate c's modelled cost over the probes
    // (UINT64_MAX where it was not available or was cut short) and its
    // expansions.
    uint64_t cost(int c) const { return in_[c] ? cost_[c] : UINT64_MAX; }
    uint64_t expanded(int c) const { return expanded_[c]; }

private:
    static constexpr int kProbes = 16;
    uint32_t probe_[kProbes][2] = {};
    int n_ = 0;
    uint64_t cost_[kCandidates] = {};     // modelled ps over the probes
    uint64_t expanded_[kCandidates] = {}; // over the probes
    bool in_[kCandidates] = {};           // available, and not dropped
    // Where the run is: the candidate, its next probe, the least cost of a
    // jumper before it.
    int c_ = 0, i_ = 0;
    bool begun_ = false;
    uint64_t lead_ = UINT64_MAX;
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
