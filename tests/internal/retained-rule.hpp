// SPDX-License-Identifier: MIT
// The retained rule straight from its definition, for the tests that read
// the library's retained cells back (lib/structures/retained.hpp reads them off the
// bit lines instead): a cell of r's perimeter is retained when a legal move
// leaves r from it, and every perimeter cell is without perimeter reduction.
#pragma once

#include "base/grid.hpp"

inline bool retained_by_definition(const rsr::Grid &g, bool reduce, const rsr::Rect &r, int32_t x,
                                   int32_t y) {
    if (!r.contains(x, y) || !r.on_perimeter(x, y)) return false;
    if (!reduce) return true;
    bool out = false;
    auto leaves = [&](int m) {
        if (!r.contains(x + rsr::kMoveDx[m], y + rsr::kMoveDy[m])) out = true;
    };
    if (g.eight) g.for_each_legal_move<true>(g.index(x, y), leaves);
    else g.for_each_legal_move<false>(g.index(x, y), leaves);
    return out;
}
