// SPDX-License-Identifier: MIT
#include "map/probes.hpp"

#include <algorithm>
#include <ctime>

#include "search/searches.hpp"

namespace rsr {

namespace {

// CPU time of the calling thread: what the probes compare (immune to the
// thread being descheduled on a shared machine).
uint64_t thread_ns() {
    timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return uint64_t(ts.tv_sec) * 1000000000u + uint64_t(ts.tv_nsec);
}

} // namespace

// Work between two looks at the clock (a system call: on a kernel with
// page-table isolation, 1.2 us) for the searches run in slices: A*'s
// expansions, the wavefront's layers (one a slice, 150 a query on a 40%
// random map, made it lose to JPS pruned there by the clock's cost alone).
constexpr uint64_t kAstarSlice = 256, kWaveSlice = 16;

const ProbeRun::Candidate ProbeRun::kCandidate[kCandidates] = {
    {RSR_ALGORITHM_JPS_PRUNED, true, 0},         // kJpsPruned
    {RSR_ALGORITHM_JPS_PRUNED, false, 0},        // kJpsPrunedPlain
    {RSR_ALGORITHM_JPS_LANDMARKS, true, 0},      // kJpsLandmarks
    {RSR_ALGORITHM_JPS_PLUS, true, 0},           // kJpsPlus
    {RSR_ALGORITHM_JPS, true, 0},                // kJps
    {RSR_ALGORITHM_RSR, true, 0},                // kRsr
    {RSR_ALGORITHM_WAVEFRONT, true, kWaveSlice}, // kWavefront
    {RSR_ALGORITHM_ASTAR, true, kAstarSlice},    // kAstar
};

void ProbeRun::start(const Grid &g, const Components &components, uint64_t longest_ns) {
    longest_ns_ = std::max(longest_ns_, longest_ns);
    n_ = 0;
    uint64_t state = 2011;
    auto random_free = [&](uint32_t &cell) {
        for (int tries = 0; tries < 64; ++tries) {
            state = state * 6364136223846793005u + 1442695040888963407u;
            const int32_t x = int32_t((state >> 33) % uint64_t(g.width));
            const int32_t y = int32_t((state >> 11) % uint64_t(g.height));
            if (g.free_at(x, y)) {
                cell = g.index(x, y);
                return true;
            }
        }
        return false;
    };
    // Pairs in one component only: a query between components never
    // searches (the labels answer it), and a probe that searched a whole
    // component would weigh what no query does (on dao maps of many
    // islands it picked JPS where JPS+ answers 10% faster).
    for (int i = 0, tries = 0; i < kProbes && tries < 4 * kProbes; ++tries)
        if (random_free(probe_[n_][0]) && random_free(probe_[n_][1]) &&
            probe_[n_][0] != probe_[n_][1] && components.connected(g, probe_[n_][0], probe_[n_][1]))
            ++n_, ++i;
    for (int i = 0; i < n_; ++i)
        for (int c = 0; c < kCandidates; ++c) best_[i][c] = UINT64_MAX;
    for (int c = 0; c < kCandidates; ++c) expanded_[c] = 0, in_[c] = false;
    round_ = 0, c_ = 0, i_ = 0, total_ = 0, lead_ = UINT64_MAX;
    started_ = true;
}

bool ProbeRun::run(const SearchView &view, const std::function<bool(uint64_t)> &more) {
    const Grid &g = view.grid;
    // Candidates: JPS, JPS+, RSR, and A* (which wins on some 4-connected
    // maps, such as random ones, where jumps are short). A* runs after the
    // others, in slices, and is dropped as soon as its time in the round
    // exceeds twice the fastest other's on all the probes (eight times in
    // a 4-connected map's first round): on large open maps one A* probe
    // would otherwise cost more than the whole preprocessing. The first
    // round is cold for A*, and the first map a process preprocessed lost
    // A* there: random512-10-0, 4-connected, went to JPS+, which answers it
    // half as fast. On 8-connected maps, where A* never came within 2x of
    // JPS on any benchmark set, the leniency only cost preprocessing time
    // (8% on bg512 and dao). The wavefront (4-connected maps only) runs
    // the same way, before A*: it is the fastest on random maps and
    // slower than A* on mazes, where a probe of it took milliseconds.
    // JPS pruned runs twice, steered by the corridor's bound and not
    // (kJpsPrunedPlain, never chosen itself: it decides whether the tree
    // keeps steering).
    // JPS with landmarks runs as JPS pruned does, steered or not as the
    // tree is when it runs (after both pruned runs of the round).
    // The jump searches run in the order of the enum, and JPS+, JPS and
    // RSR (which cannot be cut short) are dropped after a probe that takes
    // their time in the round past twice the least round of a jumper
    // before them: on a 1-wide maze, where the pruned searches answer 20
    // times as fast, the three took 150 of the probes' 160 ms. The pruned
    // ones are never dropped: the rules of choose() take them by their
    // expansions too.
    // A candidate is available where its search has all it reads, on a
    // neighbourhood it runs on as itself (lib/search/searches.cpp).
    if (round_ == 0 && c_ == 0 && i_ == 0)
        for (int c = 0; c < kCandidates; ++c)
            in_[c] = find_search(kCandidate[c].algorithm)->complete_on(view);
    // Each candidate answers every probe in a row, as the chosen one will
    // answer every query, so that each is timed on its own working set:
    // probe by probe, a candidate ran on caches the previous one had
    // filled with its own data, which cost JPS+ (more to read than JPS)
    // 10-20% on dao maps where it answers their queries 15-25% faster.
    auto next_candidate = [&] {
        if (++c_ == kCandidates) {
            c_ = 0;
            ++round_;
            lead_ = UINT64_MAX;
        }
        i_ = 0;
        total_ = 0;
    };
    while (round_ < kProbeRounds) {
        if (!in_[c_] || i_ == n_) {
            if (c_ < kJumpers && in_[c_] && n_ > 0) lead_ = std::min(lead_, total_);
            next_candidate();
            continue;
        }
        if (!more(longest_ns_)) return false;
        const int c = c_, i = i_++;
        const Search &search = *find_search(kCandidate[c].algorithm);
        SearchView v = view;
        v.steer = kCandidate[c].steer;
        const uint64_t t0 = thread_ns();
        if (c < kJumpers) {
            search.find(v, probe_[i][0], probe_[i][1], scratch_, result_);
            const uint64_t t = thread_ns() - t0;
            best_[i][c] = std::min(best_[i][c], t);
            if (round_ == 0) expanded_[c] += result_.expanded;
            total_ += t;
            longest_ns_ = std::max(longest_ns_, t);
            const bool may_drop = c == kJpsPlus || c == kJps || c == kRsr;
            if (may_drop && lead_ != UINT64_MAX && total_ > 2 * lead_) in_[c] = false;
            continue;
        }
        // The sliced ones, against the fastest jumper's time, probe by probe.
        uint64_t fastest_total = 0;
        for (int k = 0; k < n_; ++k) {
            uint64_t fastest_here = UINT64_MAX;
            for (int j = 0; j < kJumpers; ++j) fastest_here = std::min(fastest_here, best_[k][j]);
            fastest_total += fastest_here;
        }
        const uint64_t limit = (round_ == 0 && !g.eight ? 8 : 2) * fastest_total;
        auto too_slow = [&] { return total_ + (thread_ns() - t0) > limit; };
        search.begin(v, probe_[i][0], probe_[i][1], scratch_, result_);
        while (search.resume(v, scratch_, result_, kCandidate[c].slice) == RSR_IN_PROGRESS)
            if (too_slow()) break;
        if (too_slow()) in_[c] = false;
        const uint64_t t = thread_ns() - t0;
        total_ += t;
        longest_ns_ = std::max(longest_ns_, t);
        best_[i][c] = std::min(best_[i][c], t);
    }
    return true;
}

int ProbeRun::choose(BlockTree &blocks) const {
    if (n_ == 0) return RSR_ALGORITHM_JPS;
    int fastest = kJps;
    uint64_t fastest_sum = UINT64_MAX, sums[kCandidates] = {};
    for (int c = 0; c < kCandidates; ++c)
        if (in_[c])
            for (int i = 0; i < n_; ++i) sums[c] += best_[i][c];
    // The bound steers the pruned search where it saves 5% of its
    // expansions on the probes or more and answers them no slower: on dao
    // and bg512 it saved 20-30% of the expansions, on rooms and mazes under
    // 1%, where its lookups cost 3-7%; and on brc202d, saving 8%, it took
    // 30% more time (its nodes' jumps are longer: doc/benchmarks.md).
    if (expanded_[kJpsPruned] * 20 > expanded_[kJpsPrunedPlain] * 19 ||
        sums[kJpsPruned] > sums[kJpsPrunedPlain]) {
        blocks.stop_steering();
        sums[kJpsPruned] = sums[kJpsPrunedPlain];
    }
    for (int c = 0; c < kCandidates; ++c) {
        if (!in_[c] || c == kJpsPrunedPlain) continue;
        if (sums[c] < fastest_sum) fastest_sum = sums[c], fastest = c;
    }
    // JPS pruned is JPS+ less the nodes off the corridor, plus a test per
    // jump point. Where it prunes (5% fewer expansions on the probes or
    // more), within 5% of JPS+'s time is within the probes' noise, and it
    // keeps the pruned search: on dao, every 20th row, it answered 4%
    // faster on the maps the plain comparison gave JPS+. Where it prunes
    // nothing (rooms of several doors each, one block) the tests are all it
    // adds, and the faster wins.
    if (fastest == kJpsPlus && in_[kJpsPruned] &&
        expanded_[kJpsPruned] * 20 <= expanded_[kJpsPlus] * 19 &&
        sums[kJpsPruned] * 20 <= sums[kJpsPlus] * 21)
        fastest = kJpsPruned;
    // The landmarks over any other jump search wherever they save 5% of
    // its expansions on the probes: the probes are short (on open bg512
    // maps most answer with no expansion at all) and their times too close
    // to tell, while the rows that dominate a mean are long, and there the
    // landmarks save most. On bg512 and dao, every 20th row, this rule
    // came within 0.2% of the best choice map by map, and the plain
    // comparison of times lost 7% on bg512 (it kept JPS pruned on 43 maps,
    // 36 of which the landmarks answered faster).
    if ((fastest == kJps || fastest == kJpsPlus || fastest == kJpsPruned) &&
        in_[kJpsLandmarks] && expanded_[kJpsLandmarks] * 20 <= expanded_[fastest] * 19)
        fastest = kJpsLandmarks;
    return kCandidate[fastest].algorithm;
}

int fastest_algorithm(const SearchView &view, const Components &components, BlockTree &blocks,
                      uint64_t *longest_ns) {
    ProbeRun probes;
    probes.start(view.grid, components);
    probes.run(view, [](uint64_t) { return true; });
    if (longest_ns) *longest_ns = probes.longest_ns();
    return probes.choose(blocks);
}

} // namespace rsr
