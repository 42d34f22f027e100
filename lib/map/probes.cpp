// SPDX-License-Identifier: MIT
#include "map/probes.hpp"

#include <algorithm>
#include <ctime>

#include "search/searches.hpp"

namespace rsr {

namespace {

// CPU time of the calling thread: how long a probe takes, for
// rsr_map_maintain's planning only.
uint64_t thread_ns() {
    timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return uint64_t(ts.tv_sec) * 1000000000u + uint64_t(ts.tv_nsec);
}

} // namespace

// Work between two looks at the modelled cost for the searches cut short:
// A*'s expansions, the wavefront's layers.
constexpr uint64_t kAstarSlice = 256, kWaveSlice = 16;

// The weights (ProbeCandidate::ps: ps a unit of each ProbeFeature, a
// query, an expansion, a generation, a scan, a word read past a scan's
// first, a run step or hop, a jump point found; then the same a bit of the
// map's size), fitted to the probes' thread-CPU times on the Moving AI
// maps, on a 2-core x86-64 machine, by two runs of
//   build/bench/rsr-bench-calibrate-probes ../shared/data/movingai 3 7 > runN
// and then
//   build/bench/rsr-bench-calibrate-probes --fit run1 run2
// (bench/rsr_bench_calibrate_probes.cpp: every 3rd map of each set, both
// neighbourhoods, the least of 7 rounds, per candidate and neighbourhood
// the least squares of the relative error, every weight at least 0).
// They are constants: the same counts give the same choice everywhere.
// CALIBRATED-WEIGHTS-BEGIN
// clang-format off
const ProbeCandidate kProbeCandidate[kCandidates] = {
    // mean relative error: 4-connected 0.269 (198 maps), 8-connected 0.314 (198 maps)
    {"JPS pruned", RSR_ALGORITHM_JPS_PRUNED, true, 0,
     {{0, 0, 0, 0, 0, 0, 0, 5365, 2619, 0, 0, 2732, 305, 2645},
      {0, 0, 0, 0, 0, 0, 0, 4898, 8470, 0, 0, 2517, 0, 2407}}},
    // mean relative error: 4-connected 0.187 (198 maps), 8-connected 0.266 (198 maps)
    {"JPS pruned plain", RSR_ALGORITHM_JPS_PRUNED, false, 0,
     {{0, 0, 0, 0, 17608, 2778, 0, 5772, 1616, 0, 0, 0, 173, 2328},
      {0, 33089, 0, 0, 0, 0, 0, 5183, 2983, 0, 0, 0, 0, 2662}}},
    // mean relative error: 4-connected 0.264 (198 maps), 8-connected 0.282 (192 maps)
    {"JPS landmarks", RSR_ALGORITHM_JPS_LANDMARKS, true, 0,
     {{0, 0, 0, 0, 0, 0, 0, 4873, 2778, 0, 0, 2971, 186, 3046},
      {0, 0, 0, 0, 0, 0, 0, 4387, 8078, 0, 0, 3175, 0, 2856}}},
    // mean relative error: 4-connected 0.136 (198 maps), 8-connected 0.156 (198 maps)
    {"JPS+", RSR_ALGORITHM_JPS_PLUS, true, 0,
     {{0, 0, 0, 0, 7763, 2584, 0, 6179, 1406, 0, 0, 129, 181, 1956},
      {0, 0, 0, 0, 0, 0, 0, 5407, 6902, 0, 0, 978, 0, 1796}}},
    // mean relative error: 4-connected 0.134 (198 maps), 8-connected 0.166 (198 maps)
    {"JPS", RSR_ALGORITHM_JPS, true, 0,
     {{0, 0, 0, 1703, 347, 0, 0, 6138, 1733, 0, 0, 14, 208, 1680},
      {0, 0, 0, 0, 0, 0, 0, 5907, 6725, 0, 226, 80, 0, 1794}}},
    // mean relative error: 4-connected 0.223 (198 maps), 8-connected 0.194 (198 maps)
    {"RSR", RSR_ALGORITHM_RSR, true, 0,
     {{0, 16440, 0, 0, 0, 0, 0, 0, 5355, 0, 0, 0, 0, 0},
      {0, 0, 0, 0, 0, 0, 0, 0, 12777, 78, 0, 0, 0, 0}}},
    // mean relative error: 4-connected 0.122 (198 maps), 8-connected 0.000 (0 maps)
    {"wavefront", RSR_ALGORITHM_WAVEFRONT, true, kWaveSlice,
     {{0, 3663, 0, 20791, 1939, 0, 0, 10652, 2013, 19, 98, 0, 0, 0},
      {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}}},
    // mean relative error: 4-connected 0.172 (198 maps), 8-connected 0.125 (198 maps)
    {"A*", RSR_ALGORITHM_ASTAR, true, kAstarSlice,
     {{221188, 0, 0, 0, 0, 0, 0, 0, 1914, 367, 0, 0, 0, 0},
      {0, 60915, 0, 0, 0, 0, 0, 0, 5405, 0, 0, 0, 0, 0}}},
};
// clang-format on
// CALIBRATED-WEIGHTS-END

namespace {

// The counted work of the query scratch has run (or is running).
void work_of(const SearchScratch &scratch, uint64_t expanded, uint64_t generated, ProbeWork &work) {
    work[kQuery] = 1;
    work[kExpanded] = expanded;
    work[kGenerated] = generated;
    work[kScans] = scratch.work.scans;
    work[kWords] = scratch.work.words;
    work[kSteps] = scratch.work.steps;
    work[kPoints] = scratch.work.points;
}

} // namespace

int size_bits(const Grid &grid) { return 64 - __builtin_clzll(uint64_t(grid.cells()) | 1); }

uint64_t modelled_ps(int c, const Grid &grid, const ProbeWork &work) {
    const uint64_t *w = kProbeCandidate[c].ps[grid.eight];
    const uint64_t bits = uint64_t(size_bits(grid));
    uint64_t ps = 0;
    for (int k = 0; k < kFeatures; ++k) ps += (w[k] + w[kFeatures + k] * bits) * work[k];
    return ps;
}

uint64_t probe_work(const SearchView &view, int c, uint32_t start, uint32_t goal,
                    SearchScratch &scratch, SearchResult &result, ProbeWork &work) {
    const Search &search = *find_search(kProbeCandidate[c].algorithm);
    SearchView v = view;
    v.steer = kProbeCandidate[c].steer;
    scratch.count_work = true;
    scratch.work = {};
    result.clear();
    try {
        search.find(v, start, goal, scratch, result);
    } catch (...) {
        scratch.count_work = false;
        throw;
    }
    scratch.count_work = false;
    work_of(scratch, result.expanded, result.generated, work);
    return modelled_ps(c, view.grid, work);
}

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
    for (int c = 0; c < kCandidates; ++c) cost_[c] = 0, expanded_[c] = 0, in_[c] = false;
    c_ = 0, i_ = 0, begun_ = false, lead_ = UINT64_MAX;
    started_ = true;
}

bool ProbeRun::run(const SearchView &view, const std::function<bool(uint64_t)> &more) {
    // Candidates: JPS, JPS+, RSR, and A* (which wins on some 4-connected
    // maps, such as random ones, where jumps are short); the wavefront
    // (4-connected maps only), the fastest on random maps and slower than
    // A* on mazes. JPS pruned runs twice, steered by the corridor's bound
    // and not (kJpsPrunedPlain, never chosen itself: it decides whether
    // the tree keeps steering). JPS with landmarks runs as JPS pruned
    // does, steered or not as the tree is when it runs.
    // Each query's work is counted (the searches' counting instances) and
    // its cost modelled by the candidate's weights: the same cells give
    // the same counts, so one round says all that rounds of timings did.
    // The jump searches run in the order of the enum; JPS+, JPS and RSR
    // are dropped once their cost passes the least of a jumper before them
    // (they can no longer be the cheapest: on a 1-wide maze the three cost
    // 20 times what the pruned ones do). The wavefront and A* run after
    // them in slices, and are dropped once their cost passes the least
    // jumper's: on large open maps one A* probe would otherwise cost more
    // than the whole preprocessing. The pruned ones are never dropped: the
    // rules of choose() take them by their expansions too.
    // A candidate is available where its search has all it reads, on a
    // neighbourhood it runs on as itself (lib/search/searches.cpp).
    if (!begun_) {
        for (int c = 0; c < kCandidates; ++c)
            in_[c] = find_search(kProbeCandidate[c].algorithm)->complete_on(view);
        begun_ = true;
    }
    while (c_ < kCandidates) {
        if (!in_[c_] || i_ == n_) {
            if (c_ < kJumpers && in_[c_] && n_ > 0) lead_ = std::min(lead_, cost_[c_]);
            ++c_;
            i_ = 0;
            continue;
        }
        if (!more(longest_ns_)) return false;
        const int c = c_, i = i_++;
        const uint64_t t0 = thread_ns();
        ProbeWork work;
        if (c < kJumpers) {
            cost_[c] += probe_work(view, c, probe_[i][0], probe_[i][1], scratch_, result_, work);
            expanded_[c] += work[kExpanded];
            const bool may_drop = c == kJpsPlus || c == kJps || c == kRsr;
            if (may_drop && cost_[c] > lead_) in_[c] = false;
        } else {
            // The sliced ones, against the cheapest jumper, slice by slice.
            const Search &search = *find_search(kProbeCandidate[c].algorithm);
            SearchView v = view;
            v.steer = kProbeCandidate[c].steer;
            scratch_.count_work = true;
            scratch_.work = {};
            result_.clear();
            uint64_t ps = 0;
            try {
                rsr_status st = search.begin(v, probe_[i][0], probe_[i][1], scratch_, result_);
                while (st == RSR_IN_PROGRESS) {
                    st = search.resume(v, scratch_, result_, kProbeCandidate[c].slice);
                    work_of(scratch_, scratch_.expanded, scratch_.generated, work);
                    ps = modelled_ps(c, view.grid, work);
                    if (cost_[c] + ps > lead_) break;
                }
            } catch (...) {
                scratch_.count_work = false;
                throw;
            }
            scratch_.count_work = false;
            cost_[c] += ps;
            expanded_[c] += work[kExpanded];
            if (cost_[c] > lead_) in_[c] = false;
        }
        // The clock says only how long a probe takes, for rsr_map_maintain
        // to plan by: nothing chosen reads it.
        longest_ns_ = std::max(longest_ns_, thread_ns() - t0);
    }
    return true;
}

int ProbeRun::choose(BlockTree &blocks) const {
    if (n_ == 0) return RSR_ALGORITHM_JPS;
    int fastest = kJps;
    uint64_t fastest_sum = UINT64_MAX, sums[kCandidates] = {};
    for (int c = 0; c < kCandidates; ++c) sums[c] = cost(c);
    // The bound steers the pruned search where it saves 5% of its
    // expansions on the probes or more and costs no more: on dao and bg512
    // it saved 20-30% of the expansions, on rooms and mazes under 1%,
    // where its lookups cost 3-7%; and on brc202d, saving 8%, it took 30%
    // more time (its nodes' jumps are longer: doc/benchmarks.md).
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
    // more), within 5% of JPS+'s cost is within the model's error, and it
    // keeps the pruned search: on dao, every 20th row, it answered 4%
    // faster on the maps a plain comparison gave JPS+. Where it prunes
    // nothing (rooms of several doors each, one block) the tests are all it
    // adds, and the cheaper wins.
    if (fastest == kJpsPlus && in_[kJpsPruned] &&
        expanded_[kJpsPruned] * 20 <= expanded_[kJpsPlus] * 19 &&
        sums[kJpsPruned] * 20 <= sums[kJpsPlus] * 21)
        fastest = kJpsPruned;
    // The landmarks over any other jump search wherever they save 5% of
    // its expansions on the probes: the probes are short (on open bg512
    // maps most answer with no expansion at all), while the rows that
    // dominate a mean are long, and there the landmarks save most. On
    // bg512 and dao, every 20th row, this rule came within 0.2% of the best
    // choice map by map, and a plain comparison of probe times lost 7% on
    // bg512 (it kept JPS pruned on 43 maps, 36 of which the landmarks
    // answered faster).
    if ((fastest == kJps || fastest == kJpsPlus || fastest == kJpsPruned) && in_[kJpsLandmarks] &&
        expanded_[kJpsLandmarks] * 20 <= expanded_[fastest] * 19)
        fastest = kJpsLandmarks;
    return kProbeCandidate[fastest].algorithm;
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
