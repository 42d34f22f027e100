// SPDX-License-Identifier: MIT
// One query, from its arguments to its answer: the one place that checks a
// query against its map and picks the search that answers it. The C entry
// points and the batch workers all come through here.
#pragma once

#include <cstdint>

#include "map/map.hpp"
#include "rsr.h"
#include "search/scratch.hpp"
#include "query/query.hpp"

namespace rsr {

// Checks q against map: the algorithm, the agent size, both cells inside
// and free, what the search requires built (lib/search/searches.hpp),
// both cells in one component.
// Sets view to the map the search runs on (map itself, or the agent
// size's view) and algorithm to the search that answers it (AUTO resolved
// to the view's default_algorithm). Returns RSR_OK or the failure
// (message in rsr_last_error()). May throw bad_alloc.
rsr_status check_query(const rsr_map &map, const Query &q, const rsr_map *&view, int &algorithm);

// Answers q on map into result, using scratch. On success result holds the
// path; on RSR_ERR_NO_PATH it is empty but keeps the search's counters;
// on any other failure it is cleared. The status's message is in
// rsr_last_error(). Never throws.
rsr_status find_path(const rsr_map &map, const Query &q, SearchScratch &scratch,
                     SearchResult &result) noexcept;

} // namespace rsr
