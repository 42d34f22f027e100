// SPDX-License-Identifier: MIT
#include "bitgrid.hpp"

namespace rsr {

namespace {

// Words per line of `length` positions: the leading word, the positions,
// and a word of slack for the backward scan's look at the word above.
size_t words_for(int32_t length) { return (size_t(length) + 63) / 64 + 2; }

} // namespace

void BitGrid::build(const Grid &grid) {
    const uint32_t w = uint32_t(grid.stride), h = uint32_t(grid.height + 2);
    row_words_ = words_for(int32_t(w));
    col_words_ = words_for(int32_t(h));
    // Everything starts blocked (the slack included); free cells are cleared.
    assign_cells(rows_, size_t(h) * row_words_, ~uint64_t(0));
    assign_cells(cols_, size_t(w) * col_words_, ~uint64_t(0));
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x)
            if (!grid.blocked[size_t(y) * w + x]) {
                put(rows_, row_words_, y, x, false);
                put(cols_, col_words_, x, y, false);
            }
}

} // namespace rsr
