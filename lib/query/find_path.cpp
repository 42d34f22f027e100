// SPDX-License-Identifier: MIT
#include "query/find_path.hpp"

#include <algorithm>
#include <ctime>

#include "map/agents.hpp"
#include "search/astar.hpp"
#include "base/error.hpp"
#include "search/jps.hpp"
#include "search/rsr_search.hpp"
#include "search/wavefront.hpp"

namespace rsr {

rsr_status check_query(const rsr_map &whole, const Query &q, const rsr_map *&view,
                       int &algorithm) {
    algorithm = q.algorithm;
    if (algorithm != RSR_ALGORITHM_AUTO && algorithm != RSR_ALGORITHM_ASTAR &&
        algorithm != RSR_ALGORITHM_RSR && algorithm != RSR_ALGORITHM_JPS &&
        algorithm != RSR_ALGORITHM_JPS_PLUS && algorithm != RSR_ALGORITHM_JPS_PRUNED &&
        algorithm != RSR_ALGORITHM_WAVEFRONT && algorithm != RSR_ALGORITHM_JPS_LANDMARKS)
        return fail(RSR_ERR_INVALID_ARGUMENT, "rsr_find_path: unknown algorithm %d", algorithm);
    // A larger agent searches its size's view, an ordinary map.
    view = &whole;
    if (q.agent_size != 1)
        if (rsr_status st = agent_view_for(whole, q.agent_size, q.sx, q.sy, q.gx, q.gy, &view))
            return st;
    const rsr_map &map = *view;
    const Grid &g = map.grid;
    for (int end = 0; end < 2; ++end) {
        const int32_t x = end ? q.gx : q.sx, y = end ? q.gy : q.sy;
        const char *what = end ? "goal" : "start";
        if (!g.inside(x, y))
            return fail(RSR_ERR_OUT_OF_BOUNDS, "rsr_find_path: %s (%d, %d) is outside the %dx%d map",
                        what, int(x), int(y), int(g.width), int(g.height));
        if (!g.free_at(x, y))
            return fail(RSR_ERR_BLOCKED, "rsr_find_path: %s (%d, %d) is blocked", what, int(x),
                        int(y));
    }
    if (algorithm == RSR_ALGORITHM_RSR && !map.rectangles())
        return fail(RSR_ERR_NOT_PREPROCESSED,
                    map.dec ? "rsr_find_path: RSR requested but the map has no rectangles "
                              "(rsr_preprocess builds them while RSR_OPTION_RECTANGLES is on)"
                            : "rsr_find_path: RSR requested but the map is not preprocessed");
    if (algorithm == RSR_ALGORITHM_JPS_PLUS && !map.run_ends.built())
        return fail(RSR_ERR_NOT_PREPROCESSED,
                    "rsr_find_path: JPS+ requested but the map has no run ends (rsr_preprocess "
                    "builds them while RSR_OPTION_RUN_ENDS is on)");
    if ((algorithm == RSR_ALGORITHM_JPS_PRUNED || algorithm == RSR_ALGORITHM_JPS_LANDMARKS) &&
        (!map.run_ends.built() || !map.rectangles()))
        return fail(RSR_ERR_NOT_PREPROCESSED,
                    "rsr_find_path: %s requested but the map has no %s (rsr_preprocess "
                    "builds them while RSR_OPTION_%s is on)",
                    algorithm == RSR_ALGORITHM_JPS_PRUNED ? "JPS pruned" : "JPS with landmarks",
                    map.run_ends.built() ? "rectangles" : "run ends",
                    map.run_ends.built() ? "RECTANGLES" : "RUN_ENDS");
    algorithm = map.resolve(algorithm);
    const uint32_t start = g.index(q.sx, q.sy), goal = g.index(q.gx, q.gy);
    // Different components: no search can connect them (lib/structures/components.hpp).
    // A view's components are those of its own grid, the anchors usable by
    // its agent size, kept by its own updates.
    if (!map.components.connected(g, start, goal))
        return fail(RSR_ERR_NO_PATH, "rsr_find_path: (%d, %d) and (%d, %d) are not connected",
                    int(q.sx), int(q.sy), int(q.gx), int(q.gy));
    return RSR_OK;
}

namespace {

rsr_status answer(const rsr_map &whole, const Query &q, SearchScratch &scratch,
                  SearchResult &result) {
    const rsr_map *view;
    int algorithm;
    if (rsr_status st = check_query(whole, q, view, algorithm)) return st;
    const rsr_map &map = *view;
    const Grid &g = map.grid;
    const uint32_t start = g.index(q.sx, q.sy), goal = g.index(q.gx, q.gy);
    if (start == goal) {
        result.points.push_back({q.sx, q.sy});
        return RSR_OK;
    }
    rsr_status st;
    switch (algorithm) {
    case RSR_ALGORITHM_RSR:
        st = rsr_search(g, map.bits, *map.dec, {map.options.online_pruning}, start, goal, scratch, result);
        break;
    case RSR_ALGORITHM_JPS: st = jps_search(g, map.bits, nullptr, start, goal, scratch, result); break;
    case RSR_ALGORITHM_JPS_PLUS:
        st = jps_search(g, map.bits, &map.run_ends, start, goal, scratch, result);
        break;
    case RSR_ALGORITHM_JPS_PRUNED:
    case RSR_ALGORITHM_JPS_LANDMARKS: {
        const BlockPruning prune = pruning_for(map, algorithm);
        st = jps_search(g, map.bits, &map.run_ends, start, goal, scratch, result, &prune);
        break;
    }
    case RSR_ALGORITHM_WAVEFRONT:
        st = wavefront_search(g, map.bits, start, goal, scratch, result);
        break;
    default: st = astar_search(g, start, goal, scratch, result); break;
    }
    if (st != RSR_OK)
        return fail(st, "rsr_find_path: no path from (%d, %d) to (%d, %d)", int(q.sx), int(q.sy),
                    int(q.gx), int(q.gy));
    return RSR_OK;
}

// CPU time of the calling thread: what the probes compare (immune to the
// thread being descheduled on a shared machine).
uint64_t thread_ns() {
    timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return uint64_t(ts.tv_sec) * 1000000000u + uint64_t(ts.tv_nsec);
}

} // namespace

void ProbeRun::start(const rsr_map &map, uint64_t longest_ns) {
    const Grid &g = map.grid;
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
            probe_[n_][0] != probe_[n_][1] && map.components.connected(g, probe_[n_][0], probe_[n_][1]))
            ++n_, ++i;
    for (int i = 0; i < n_; ++i)
        for (int c = 0; c < kCandidates; ++c) best_[i][c] = UINT64_MAX;
    for (int c = 0; c < kCandidates; ++c) expanded_[c] = 0, in_[c] = false;
    round_ = 0, c_ = 0, i_ = 0, total_ = 0, lead_ = UINT64_MAX;
    started_ = true;
}

bool ProbeRun::run(const rsr_map &map, const Decomposition &dec, BlockTree &blocks,
                   const RunEnds &run_ends, const Landmarks &landmarks,
                   const std::function<bool(uint64_t)> &more) {
    const Grid &g = map.grid;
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
    auto available = [&](int c) {
        if (c == kJpsPlus) return run_ends.built();
        if (c == kJpsPruned || c == kJpsPrunedPlain) return run_ends.built() && blocks.built();
        if (c == kJpsLandmarks) return run_ends.built() && blocks.built() && landmarks.built();
        if (c == kRsr) return dec.built();
        if (c == kWavefront) return !g.eight;
        return true;
    };
    if (round_ == 0 && c_ == 0 && i_ == 0)
        for (int c = 0; c < kCandidates; ++c) in_[c] = available(c);
    const BlockPruning prune{&dec, &blocks}, prune_plain{&dec, &blocks, false},
        prune_marks{&dec, &blocks, true, &landmarks};
    // Work between two looks at the clock (a system call: on a kernel with
    // page-table isolation, 1.2 us): A*'s expansions, the wavefront's
    // layers (one a slice, 150 a query on a 40% random map, made it lose
    // to JPS pruned there by the clock's cost alone).
    constexpr uint64_t kAstarSlice = 256, kWaveSlice = 16;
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
        const uint64_t t0 = thread_ns();
        if (c < kJumpers) {
            const bool pruned = c == kJpsPruned || c == kJpsPrunedPlain || c == kJpsLandmarks;
            if (c == kRsr)
                rsr_search(g, map.bits, dec, {map.options.online_pruning}, probe_[i][0],
                           probe_[i][1], scratch_, result_);
            else
                jps_search(g, map.bits, c == kJps ? nullptr : &run_ends, probe_[i][0],
                           probe_[i][1], scratch_, result_,
                           !pruned              ? nullptr
                           : c == kJpsPruned    ? &prune
                           : c == kJpsLandmarks ? &prune_marks
                                                : &prune_plain);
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
        if (c == kAstar) {
            astar_begin(g, probe_[i][0], probe_[i][1], scratch_);
            while (astar_resume(g, scratch_, result_, kAstarSlice) == RSR_IN_PROGRESS)
                if (too_slow()) break;
        } else {
            wavefront_begin(g, map.bits, probe_[i][0], probe_[i][1], scratch_);
            while (wavefront_resume(g, map.bits, scratch_, result_, kWaveSlice) == RSR_IN_PROGRESS)
                if (too_slow()) break;
        }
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
    // 30% more time (its nodes' jumps are longer: doc/benchmarks.md,
    // session 12).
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
    switch (fastest) {
    case kRsr: return RSR_ALGORITHM_RSR;
    case kAstar: return RSR_ALGORITHM_ASTAR;
    case kWavefront: return RSR_ALGORITHM_WAVEFRONT;
    case kJpsPlus: return RSR_ALGORITHM_JPS_PLUS;
    case kJpsPruned: return RSR_ALGORITHM_JPS_PRUNED;
    case kJpsLandmarks: return RSR_ALGORITHM_JPS_LANDMARKS;
    default: return RSR_ALGORITHM_JPS;
    }
}

int fastest_algorithm(const rsr_map &map, const Decomposition &dec, BlockTree &blocks,
                      const RunEnds &run_ends, const Landmarks &landmarks, uint64_t *longest_ns) {
    ProbeRun probes;
    probes.start(map);
    probes.run(map, dec, blocks, run_ends, landmarks, [](uint64_t) { return true; });
    if (longest_ns) *longest_ns = probes.longest_ns();
    return probes.choose(blocks);
}

rsr_status find_path(const rsr_map &map, const Query &q, SearchScratch &scratch,
                     SearchResult &result) noexcept {
    result.clear();
    const rsr_status status = guarded([&] { return answer(map, q, scratch, result); });
    if (status == RSR_ERR_NO_PATH) {
        result.points.clear();
        result.cost = 0.0;
    } else if (status != RSR_OK) {
        // Also what an exception part-way through (out of memory) left.
        result.clear();
    }
    return status;
}

} // namespace rsr
