// SPDX-License-Identifier: MIT
// Agents of several sizes. A size-k agent occupies a k x k square of cells
// and is named by the square's top-left cell, its anchor: the agent at
// (x, y) covers [x, x + k) x [y, y + k). An anchor is usable when that
// square lies inside the map and every cell of it is free.
//
// A size-k agent moves over usable anchors exactly as a one-cell agent
// moves over free cells: the same moves and costs, and the same
// no-corner-cutting rule (a diagonal needs both orthogonal anchors usable,
// which is the (k+1) x (k+1) box the move sweeps being free). So its view
// is an ordinary rsr_map: the inflated grid (same width and height,
// blocked = unusable) with its own decomposition, and every search serves
// it unchanged. Views are built when the caller enables a size, under
// exclusive access, so queries on a const map never build anything.
#pragma once

#include <cstdint>

#include "map/map.hpp"
#include "rsr.h"

namespace rsr {

// 1 when the size-k agent anchored at (x, y) fits: the square is on the
// map and free. Reads the raw grid (O(k^2)).
bool agent_fits(const rsr_map &map, int32_t x, int32_t y, int k);

// Checks a query's agent size k against map and its end points against
// that size, recording why in rsr_last_error() when they fail, and points
// *view at the map that answers it (map itself for k = 1, whose end points
// the caller checks).
rsr_status agent_view_for(const rsr_map &map, int k, int32_t sx, int32_t sy, int32_t gx, int32_t gy,
                          const rsr_map **view);

} // namespace rsr
