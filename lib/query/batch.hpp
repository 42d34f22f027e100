// SPDX-License-Identifier: MIT
// Many queries on one map, spread over worker threads: what
// rsr_find_paths_request and the plain batch calls run.
#pragma once

#include <cstddef>

#include "map/map.hpp"
#include "query/query.hpp"
#include "rsr.h"

namespace rsr {

// Answers queries[0..n) on map with up to threads workers (0: one per
// hardware thread), each query as answer_query does (lib/query/slicing.hpp):
// its status in statuses[i], its cost in costs[i] (when costs is not
// null), its path in paths[i] (when paths and paths[i] are not null).
// Returns RSR_OK (every query has its own status). May throw bad_alloc
// (then no query has run).
rsr_status run_batch(const rsr_map &map, const Query *queries, size_t n, rsr_path *const *paths,
                     double *costs, rsr_status *statuses, unsigned threads);

} // namespace rsr
