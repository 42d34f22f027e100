// SPDX-License-Identifier: MIT
// Waypoints and string-pulled (any-angle) paths, both derived from an
// optimal grid path after the search. Nothing here allocates.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "base/grid.hpp"
#include "base/points.hpp"
#include "rsr.h"

namespace rsr {

// Whether the straight segment between the centres of cells a and b is
// clear: every cell whose interior it crosses is free, and where it passes
// exactly through a cell corner the two cells beside that corner are not
// both blocked. Both cells inside the map.
bool line_of_sight(const Grid &grid, int32_t ax, int32_t ay, int32_t bx, int32_t by);

// The cells of points where the direction changes, the first and last
// included; writes up to capacity of them to out and returns how many
// there are.
size_t waypoints(const PointList &points, rsr_point *out, size_t capacity);

// String pulling over the waypoints: from each kept point, the farthest
// later waypoint in line of sight (consecutive waypoints always are, on
// the map the path was found on). Writes up to capacity points, returns
// how many there are, and sets *length (if not null) to the Euclidean
// length of the polyline, at most the grid path's cost.
size_t smoothed(const Grid &grid, const PointList &points, rsr_point *out, size_t capacity,
                double *length);

} // namespace rsr
