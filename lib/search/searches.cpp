// SPDX-License-Identifier: MIT
#include "search/searches.hpp"

#include "base/error.hpp"
#include "search/astar.hpp"
#include "search/jps.hpp"
#include "search/rsr_search.hpp"
#include "search/wavefront.hpp"

namespace rsr {

namespace {

// Each search's entry points over a view: what it reads of the view, in
// the shape its own file takes.

rsr_status astar_find(const SearchView &v, uint32_t start, uint32_t goal, SearchScratch &scratch,
                      SearchResult &result) {
    return astar_search(v.grid, start, goal, scratch, result);
}
rsr_status astar_start(const SearchView &v, uint32_t start, uint32_t goal, SearchScratch &scratch,
                       SearchResult &) {
    astar_begin(v.grid, start, goal, scratch);
    return RSR_IN_PROGRESS;
}
rsr_status astar_step(const SearchView &v, SearchScratch &scratch, SearchResult &result,
                      uint64_t budget) {
    return astar_resume(v.grid, scratch, result, budget);
}

rsr_status rsr_find(const SearchView &v, uint32_t start, uint32_t goal, SearchScratch &scratch,
                    SearchResult &result) {
    return rsr_search(v.grid, v.bits, *v.dec, {v.online_pruning}, start, goal, scratch, result);
}
rsr_status rsr_start(const SearchView &v, uint32_t start, uint32_t goal, SearchScratch &scratch,
                     SearchResult &result) {
    return rsr_search_begin(v.grid, *v.dec, start, goal, scratch, result);
}
rsr_status rsr_step(const SearchView &v, SearchScratch &scratch, SearchResult &result,
                    uint64_t budget) {
    return rsr_search_resume(v.grid, v.bits, *v.dec, {v.online_pruning}, scratch, result, budget);
}

// The jump searches differ in what they read: JPS the bits, JPS+ the run
// ends too, JPS pruned the block tree as well, and with landmarks those.
enum class Jump { kPlain, kPlus, kPruned, kLandmarks };

template <Jump kind>
const RunEnds *ends_of(const SearchView &v) {
    return kind == Jump::kPlain ? nullptr : &v.run_ends;
}
template <Jump kind>
BlockPruning pruning_of(const SearchView &v) {
    return {v.dec, &v.blocks, v.steer, kind == Jump::kLandmarks ? &v.landmarks : nullptr};
}

template <Jump kind>
rsr_status jps_find(const SearchView &v, uint32_t start, uint32_t goal, SearchScratch &scratch,
                    SearchResult &result) {
    if constexpr (kind == Jump::kPruned || kind == Jump::kLandmarks) {
        const BlockPruning prune = pruning_of<kind>(v);
        return jps_search(v.grid, v.bits, ends_of<kind>(v), start, goal, scratch, result, &prune);
    } else {
        return jps_search(v.grid, v.bits, ends_of<kind>(v), start, goal, scratch, result);
    }
}
template <Jump kind>
rsr_status jps_start(const SearchView &v, uint32_t start, uint32_t goal, SearchScratch &scratch,
                     SearchResult &result) {
    if constexpr (kind == Jump::kPruned || kind == Jump::kLandmarks) {
        const BlockPruning prune = pruning_of<kind>(v);
        return jps_begin(v.grid, v.bits, ends_of<kind>(v), start, goal, scratch, result, &prune);
    } else {
        return jps_begin(v.grid, v.bits, ends_of<kind>(v), start, goal, scratch, result);
    }
}
template <Jump kind>
rsr_status jps_step(const SearchView &v, SearchScratch &scratch, SearchResult &result,
                    uint64_t budget) {
    if constexpr (kind == Jump::kPruned || kind == Jump::kLandmarks) {
        // The block tree and the landmarks are as the search began: a
        // sliced query checks their version between steps.
        const BlockPruning prune = pruning_of<kind>(v);
        return jps_resume(v.grid, v.bits, ends_of<kind>(v), scratch, result, budget, &prune);
    } else {
        return jps_resume(v.grid, v.bits, ends_of<kind>(v), scratch, result, budget);
    }
}

rsr_status wave_find(const SearchView &v, uint32_t start, uint32_t goal, SearchScratch &scratch,
                     SearchResult &result) {
    return wavefront_search(v.grid, v.bits, start, goal, scratch, result);
}
rsr_status wave_start(const SearchView &v, uint32_t start, uint32_t goal, SearchScratch &scratch,
                      SearchResult &) {
    wavefront_begin(v.grid, v.bits, start, goal, scratch);
    return RSR_IN_PROGRESS;
}
rsr_status wave_step(const SearchView &v, SearchScratch &scratch, SearchResult &result,
                     uint64_t budget) {
    return wavefront_resume(v.grid, v.bits, scratch, result, budget);
}

constexpr unsigned kBoth = kFourConnected | kEightConnected;
constexpr unsigned kPruning = kRunEnds | kRectangles | kBlockTree;

// By rsr_algorithm value, from 1 (RSR_ALGORITHM_AUTO, 0, is no search).
// A search pruned by the block tree needs run ends and rectangles; without
// the tree (cleared by an update until rsr_preprocess) it is JPS+, and
// with no landmarks in use the landmarks' search is JPS pruned. The
// wavefront needs integer f, so a 4-connected map.
constexpr Search kSearches[] = {
    {RSR_ALGORITHM_ASTAR, "A*", kBoth, 0, 0, 0, RSR_ALGORITHM_AUTO, true, false, false, astar_find,
     astar_start, astar_step},
    {RSR_ALGORITHM_RSR, "RSR", kBoth, kRectangles, kRectangles, 0, RSR_ALGORITHM_AUTO, true, false,
     false, rsr_find, rsr_start, rsr_step},
    {RSR_ALGORITHM_JPS, "JPS", kBoth, 0, 0, 0, RSR_ALGORITHM_AUTO, true, false, false,
     jps_find<Jump::kPlain>, jps_start<Jump::kPlain>, jps_step<Jump::kPlain>},
    {RSR_ALGORITHM_JPS_PLUS, "JPS+", kBoth, kRunEnds, kRunEnds, 0, RSR_ALGORITHM_AUTO, true, false,
     false, jps_find<Jump::kPlus>, jps_start<Jump::kPlus>, jps_step<Jump::kPlus>},
    {RSR_ALGORITHM_JPS_PRUNED, "JPS pruned", kBoth, kPruning, kRunEnds | kRectangles, kBlockTree,
     RSR_ALGORITHM_JPS_PLUS, true, false, false, jps_find<Jump::kPruned>, jps_start<Jump::kPruned>,
     jps_step<Jump::kPruned>},
    {RSR_ALGORITHM_WAVEFRONT, "wavefront", kFourConnected, 0, 0, 0, RSR_ALGORITHM_JPS, true, false,
     false, wave_find, wave_start, wave_step},
    {RSR_ALGORITHM_JPS_LANDMARKS, "JPS with landmarks", kBoth, kPruning | kLandmarks,
     kRunEnds | kRectangles, kLandmarks, RSR_ALGORITHM_JPS_PRUNED, true, false, false,
     jps_find<Jump::kLandmarks>, jps_start<Jump::kLandmarks>, jps_step<Jump::kLandmarks>},
};
constexpr int kSearchCount = int(sizeof kSearches / sizeof kSearches[0]);

constexpr bool in_value_order() {
    for (int i = 0; i < kSearchCount; ++i)
        if (kSearches[i].algorithm != i + 1) return false;
    return true;
}
static_assert(in_value_order(), "kSearches[i] is the search of rsr_algorithm value i + 1");

} // namespace

bool Search::has(const SearchView &view, unsigned data) {
    if ((data & kRectangles) && !view.rectangles()) return false;
    if ((data & kRunEnds) && !view.run_ends.built()) return false;
    if ((data & kBlockTree) && !view.blocks.built()) return false;
    if ((data & kLandmarks) && !view.landmarks.built()) return false;
    return true;
}

const Search *find_search(int algorithm) {
    return algorithm >= 1 && algorithm <= kSearchCount ? &kSearches[algorithm - 1] : nullptr;
}

int resolve_search(int algorithm, const SearchView &view) {
    for (const Search *s = find_search(algorithm); s && !s->runs_as_itself(view);
         s = find_search(s->fallback))
        algorithm = s->fallback;
    return algorithm;
}

rsr_status check_required(const Search &search, const SearchView &view) {
    if (Search::has(view, search.required)) return RSR_OK;
    // Run ends first: a map with none may lack rectangles too.
    if ((search.required & kRunEnds) && !view.run_ends.built())
        return fail(RSR_ERR_NOT_PREPROCESSED,
                    "rsr_find_path: %s requested but the map has no run ends (rsr_preprocess "
                    "builds them while RSR_OPTION_RUN_ENDS is on)",
                    search.name);
    if (!view.dec)
        return fail(RSR_ERR_NOT_PREPROCESSED,
                    "rsr_find_path: %s requested but the map is not preprocessed", search.name);
    const bool marks = Search::has(view, search.required & ~kLandmarks);
    return fail(RSR_ERR_NOT_PREPROCESSED,
                "rsr_find_path: %s requested but the map has no %s (rsr_preprocess builds them "
                "while RSR_OPTION_%s is on)",
                search.name,
                marks               ? "landmarks"
                : view.rectangles() ? "block tree"
                                    : "rectangles",
                marks ? "LANDMARKS" : "RECTANGLES");
}

} // namespace rsr
