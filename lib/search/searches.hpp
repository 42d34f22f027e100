// SPDX-License-Identifier: MIT
// The table of searches: each rsr_algorithm says once what it is, where it
// runs, what map data it needs and how it is called. One-shot queries,
// sliced ones, batches, nearest-goal queries and the probes that choose a
// map's default all go through it, so adding a search is its own file and
// one entry in lib/search/searches.cpp.
#pragma once

#include <cstdint>

#include "rsr.h"
#include "search/scratch.hpp"
#include "search/view.hpp"

namespace rsr {

// What a search may read of a map besides the grid and its bits.
enum MapData : unsigned {
    kRectangles = 1u << 0, // the decomposition (RSR_OPTION_RECTANGLES)
    kRunEnds = 1u << 1,    // the run ends (RSR_OPTION_RUN_ENDS)
    kBlockTree = 1u << 2,  // the decomposition's block tree
    kLandmarks = 1u << 3,  // the landmarks in use (RSR_OPTION_LANDMARKS)
};

// The neighbourhoods a search runs on as itself.
enum Neighbourhoods : unsigned {
    kFourConnected = 1u << 0,
    kEightConnected = 1u << 1,
};

struct Search {
    int algorithm;    // its rsr_algorithm value
    const char *name; // as error messages call it
    unsigned neighbourhoods;
    // The MapData it reads; of those, what a query that asks for it fails
    // without (RSR_ERR_NOT_PREPROCESSED), and what it answers as fallback
    // without (so does a map of a neighbourhood it does not run on).
    unsigned reads, required, wanted;
    int fallback;     // an rsr_algorithm in the table, or RSR_ALGORITHM_AUTO for none
    bool agent_sizes; // a larger agent's view may run it
    // Properties later searches bring: terrain costs, many goals at once.
    bool weighted_costs = false;
    bool many_goals = false;

    // The entry points. All assume validated, free, distinct start and
    // goal cells (padded indices) of view, with what the search requires
    // built and current. One-shot: RSR_OK (the path in result) or
    // RSR_ERR_NO_PATH. Sliced: begin starts the search in scratch and
    // returns RSR_IN_PROGRESS, or the answer when it needs no search;
    // resume then advances it by at most budget expansions (and the
    // scratch's deadline), on the view it began on, unchanged.
    rsr_status (*find)(const SearchView &view, uint32_t start, uint32_t goal,
                       SearchScratch &scratch, SearchResult &result);
    rsr_status (*begin)(const SearchView &view, uint32_t start, uint32_t goal,
                        SearchScratch &scratch, SearchResult &result);
    rsr_status (*resume)(const SearchView &view, SearchScratch &scratch, SearchResult &result,
                         uint64_t budget);

    // Whether view has every MapData in data.
    static bool has(const SearchView &view, unsigned data);
    // Whether it runs as itself on view, rather than as its fallback.
    bool runs_as_itself(const SearchView &view) const {
        const unsigned mine = view.grid.eight ? kEightConnected : kFourConnected;
        return (neighbourhoods & mine) && has(view, wanted);
    }
    // Whether view has all it reads and is a neighbourhood it runs on:
    // it can answer there exactly as itself (what the probes try).
    bool complete_on(const SearchView &view) const {
        return runs_as_itself(view) && has(view, reads);
    }
};

// The entry for an rsr_algorithm value, nullptr for RSR_ALGORITHM_AUTO or
// a value that names no search.
const Search *find_search(int algorithm);

// The search that answers a query asking for algorithm (not AUTO) on view:
// itself, or its fallback, in turn, until one runs as itself.
int resolve_search(int algorithm, const SearchView &view);

// RSR_OK when view has everything search requires; otherwise
// RSR_ERR_NOT_PREPROCESSED, with what is missing in rsr_last_error().
rsr_status check_required(const Search &search, const SearchView &view);

} // namespace rsr
