// SPDX-License-Identifier: MIT
// Moving AI .map text to a Grid.
#pragma once

#include <cstddef>

#include "base/grid.hpp"
#include "rsr.h"

namespace rsr {

// Checks a width and height against RSR_MAX_SIDE / RSR_MAX_CELLS. Returns
// nullptr when acceptable, else a static description of what is wrong.
const char *check_dimensions(long long width, long long height);

// Parses Moving AI map text into *grid. On failure returns RSR_ERR_PARSE
// (or RSR_ERR_OUT_OF_MEMORY) with the line in rsr_last_error(); *grid is
// untouched.
rsr_status parse_map(const char *text, size_t length, Grid *grid);

} // namespace rsr
