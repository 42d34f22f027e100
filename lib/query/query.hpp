// SPDX-License-Identifier: MIT
// What the query layer passes around: a query's arguments, and the
// rsr_path handle that holds a query's answer and the state of a query
// under way (time-sliced, or one-shot with a budget or nearest goal).
#pragma once

#include <cstdint>
#include <vector>

#include "rsr.h"
#include "search/scratch.hpp"

namespace rsr {

// A query as rsr_request describes it, read at the C boundary.
struct Query {
    int32_t sx, sy, gx, gy;
    int algorithm;               // an rsr_algorithm value, not yet checked
    int agent_size = 1;          // the agent's side in cells (lib/map/agents.hpp), not yet checked
    bool nearest = false;        // RSR_REQUEST_NEAREST
    uint64_t max_expansions = 0; // the whole query's expansions at most; 0: no limit
};

// What an rsr_path remembers of the search under way.
struct Slice {
    bool active = false;
    int algorithm = 0;            // resolved (never AUTO)
    uint64_t version = 0;         // rsr_map::version when it began
    int agent_size = 1;           // the search runs on that size's view (lib/map/agents.hpp)
    uint64_t view_version = 0;    // the view's version when it began
    uint64_t pruning_version = 0; // the view's rsr_map::pruning_version when it began
};

// A path's cost as its straight and diagonal moves: an optimal cost is
// a + b*sqrt(2), so two costs compare exactly, with integers.
struct MoveCounts {
    int64_t straight = 0, diagonal = 0;
};

// A nearest query whose goal cannot be reached: the candidate cells at the
// smallest distance from it, searched in turn (lib/query/nearest.hpp).
struct NearestRun {
    struct Candidate {
        rsr_point at;
        MoveCounts bound; // the octile (Manhattan) distance from the start
    };
    std::vector<Candidate> order; // cheapest bound first, then row-major
    size_t next = 0;              // the candidate searched now or next
    bool found = false;           // best holds a path
    MoveCounts best_moves;
    rsr_point best_at{};
    SearchResult best;
    uint64_t expanded = 0, generated = 0; // of every search run so far

    // The next candidate that can still win, nullptr when none is left.
    const rsr_point *next_goal();
    // A candidate's search ended with its path in result (taken when it wins).
    void offer(SearchResult &result);
    // The winner into result, with every search's counters, partial.
    void finish(SearchResult &result);
};

// A query under way through its searches: one, or one per candidate of a
// nearest goal, all within the query's expansion budget.
struct QueryRun {
    Query q;
    uint64_t spent = 0;   // expansions of its searches already ended
    bool nearest = false; // searching nearest's candidates in turn
    uint64_t version = 0; // rsr_map::version when the candidates were found
    NearestRun candidates;
};

} // namespace rsr

struct rsr_path {
    rsr::SearchScratch scratch;
    rsr::SearchResult result;
    rsr::Slice slice;  // the search under way (lib/query/slicing.hpp)
    rsr::QueryRun run; // the query it belongs to
};
