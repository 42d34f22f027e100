// SPDX-License-Identifier: MIT
// A deliberately plain A*, the "simple textbook A*" our own A* is measured
// against: std::priority_queue of (f, cell), g and closed arrays allocated
// per query, no tie-breaking, stale heap entries skipped on pop. It shares
// no code with the library, so it also cross-checks the library's costs.
#pragma once

#include <cstdint>
#include <vector>

#include "measure.hpp"

namespace bench {

struct TextbookResult {
    bool found = false;
    double cost = 0.0;
    uint64_t expanded = 0;
    std::vector<rsr_point> path; // start first
};

// Same move rules as librsr: 4 or 8 neighbours, diagonal sqrt(2), never
// cutting a corner. Start and goal must be free cells of `cells`.
TextbookResult textbook_astar(const Cells &cells, bool eight, int32_t sx, int32_t sy, int32_t gx,
                              int32_t gy);

} // namespace bench
