// SPDX-License-Identifier: MIT
// Time-sliced queries: a search begun on an rsr_path, advanced by at most
// N expansions per step, resumed or cancelled by the caller; and the
// queries made of several searches (nearest goals) or bounded by a budget,
// which one-shot calls run through the same steps. The search's
// whole state is the path's scratch (lib/search/best_first.hpp keeps the loop's
// counters there), so a step is the one-shot loop with a budget.
#pragma once

#include <cstdint>

#include "map/map.hpp"
#include "query/query.hpp"
#include "rsr.h"

namespace rsr {

// Validates q as rsr_find_path does and starts the search in path.
// Returns RSR_IN_PROGRESS, or the final answer when no search is needed
// (RSR_OK, RSR_ERR_NO_PATH between components, any validation failure).
rsr_status begin_search(const rsr_map &map, const Query &q, rsr_path &path) noexcept;

// Advances the search begun in path by at most budget expansions (> 0),
// and when max_ns is not kNoDeadline, for about max_ns nanoseconds at
// most (the clock is read every kClockEvery expansions, lib/search/best_first.hpp).
// RSR_ERR_MAP_CHANGED when map is not the map it began on as it was then
// (or the agent size's view was rebuilt or disabled).
constexpr uint64_t kNoDeadline = UINT64_MAX;
rsr_status step_search(const rsr_map &map, rsr_path &path, uint64_t budget,
                       uint64_t max_ns = kNoDeadline) noexcept;

// Ends a search under way, if any; the path is left empty.
void cancel_search(rsr_path &path) noexcept;

// A whole query (rsr_request) on path: its nearest goal's candidates
// searched in turn, its expansion budget kept across them and across the
// steps. begin_query validates q and begins its first search (RSR_IN_PROGRESS,
// or the answer when none is needed); step_query advances it by at most
// budget expansions (> 0) and, unless max_ns is kNoDeadline, for about
// max_ns; answer_query runs it to its end at once (a plain query as
// find_path does). RSR_ERR_BUDGET when the query's searches together
// reach q.max_expansions without an answer. Never throw.
rsr_status begin_query(const rsr_map &map, const Query &q, rsr_path &path) noexcept;
rsr_status step_query(const rsr_map &map, rsr_path &path, uint64_t budget,
                      uint64_t max_ns = kNoDeadline) noexcept;
rsr_status answer_query(const rsr_map &map, const Query &q, rsr_path &path) noexcept;

} // namespace rsr
