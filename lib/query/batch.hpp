// SPDX-License-Identifier: MIT
// Many queries on one map, spread over worker threads: what
// rsr_find_paths and rsr_find_paths_sized run.
#pragma once

#include <cstddef>

#include "rsr.h"

struct rsr_map;
struct rsr_path;

namespace rsr {

// Answers queries[0..n) for agent_size on map (checked once for the whole
// batch) with up to threads workers (0: one per hardware thread), each
// query as find_path does: its status in statuses[i], its cost in
// costs[i] (when costs is not null), its path in paths[i] (when paths and
// paths[i] are not null). fn names the entry point in error messages.
// Never throws.
rsr_status run_batch(const char *fn, const rsr_map *map, const rsr_query *queries, size_t n,
                     int agent_size, rsr_path *const *paths, double *costs, rsr_status *statuses,
                     unsigned threads);

} // namespace rsr
