// SPDX-License-Identifier: MIT
// What the query layer passes around: a query's arguments, and the
// rsr_path handle that holds a query's answer and a sliced search's state.
#pragma once

#include <cstdint>

#include "rsr.h"
#include "search/scratch.hpp"

namespace rsr {

struct Query {
    int32_t sx, sy, gx, gy;
    int algorithm; // an rsr_algorithm value, not yet checked
    int agent_size = 1; // the agent's side in cells (lib/map/agents.hpp), not yet checked
};

// What an rsr_path remembers of the search under way.
struct Slice {
    bool active = false;
    int algorithm = 0;    // resolved (never AUTO)
    uint64_t version = 0; // rsr_map::version when it began
    int agent_size = 1;   // the search runs on that size's view (lib/map/agents.hpp)
    uint64_t view_version = 0; // the view's version when it began
    uint64_t pruning_version = 0; // the view's rsr_map::pruning_version when it began
};

} // namespace rsr

struct rsr_path {
    rsr::SearchScratch scratch;
    rsr::SearchResult result;
    rsr::Slice slice; // a time-sliced search under way (lib/query/slicing.hpp)
};
