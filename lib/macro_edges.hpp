// SPDX-License-Identifier: MIT
// The macro edges E(m) of a cell inside its rectangle, generated on the fly
// from the rectangle's bounds and the retained flags (nothing is stored per
// edge). See ../shared/design/rsr-algorithm.md, section 3: E(m) is every
// retained cell of the rectangle not dominated through another retained cell
// from which the rest of the way is a primary edge. This generator yields a
// superset of E(m) (supersets are safe; a missing edge is not); the tests
// check it against E(m) computed from the definition.
#pragma once

#include <cstdint>
#include <cstdlib>

#include "decomposition.hpp"

namespace rsr {

enum Side { kTop = 0, kBottom = 1, kLeft = 2, kRight = 3 };

// emit(x, y, primary) for each candidate n. An edge (m, n) is secondary when
// n lies on exactly one side, shares no side with m, and that side is
// opposite to a side of m; online pruning drops secondary edges of a node
// whose parent is in the same rectangle. With primary_only, secondary
// candidates are not generated at all: a side opposite to m then offers
// only its two corners, emitted whenever retained (a superset again).
template <class Emit>
void for_each_macro_edge(const Grid &grid, const Decomposition &dec, const Rect &r, int32_t mx,
                         int32_t my, bool eight, bool primary_only, Emit &&emit) {
    const uint8_t *retained = dec.retained.data();
    const int32_t w = r.width(), h = r.height();
    if (w == 1 || h == 1) {
        // A line: everything beyond the next retained cell each way is
        // reached through it. Every cell lies on two sides, so all primary.
        const bool row = h == 1;
        const int32_t p = row ? mx : my, lo = row ? r.x0 : r.y0, hi = row ? r.x1 : r.y1;
        auto at = [&](int32_t v) { return row ? grid.index(v, my) : grid.index(mx, v); };
        for (int32_t v = p + 1; v <= hi; ++v)
            if (retained[at(v)]) { row ? emit(v, my, true) : emit(mx, v, true); break; }
        for (int32_t v = p - 1; v >= lo; --v)
            if (retained[at(v)]) { row ? emit(v, my, true) : emit(mx, v, true); break; }
        return;
    }

    const bool on[4] = {my == r.y0, my == r.y1, mx == r.x0, mx == r.x1};
    for (int s = 0; s < 4; ++s) {
        const bool horizontal = s < 2;
        const int32_t fixed = s == kTop ? r.y0 : s == kBottom ? r.y1 : s == kLeft ? r.x0 : r.x1;
        const int32_t lo = horizontal ? r.x0 : r.y0, hi = horizontal ? r.x1 : r.y1;
        const int32_t p = horizontal ? mx : my;
        const int32_t D = horizontal ? std::abs(my - fixed) : std::abs(mx - fixed);
        const bool m_opposite = on[s ^ 1];
        auto cell = [&](int32_t v) { return horizontal ? grid.index(v, fixed) : grid.index(fixed, v); };
        auto put = [&](int32_t v) {
            const bool corner = v == lo || v == hi;
            const bool primary = corner || !m_opposite;
            horizontal ? emit(v, fixed, primary) : emit(fixed, v, primary);
        };
        // Offsets j along the side from p in direction dir, within the side.
        auto inside = [&](int32_t dir, int32_t j) {
            int32_t v = p + dir * j;
            return v >= lo && v <= hi;
        };
        auto first_from = [&](int32_t dir, int32_t j) {
            for (; inside(dir, j); ++j)
                if (retained[cell(p + dir * j)]) { put(p + dir * j); return; }
        };
        auto all_in = [&](int32_t dir, int32_t j0, int32_t j1) {
            for (int32_t j = j0; j <= j1 && inside(dir, j); ++j)
                if (retained[cell(p + dir * j)]) put(p + dir * j);
        };

        if (primary_only && m_opposite) {
            if (retained[cell(lo)]) put(lo);
            if (retained[cell(hi)]) put(hi);
            continue;
        }
        if (on[s]) {
            // m's own side: the next retained cell each way.
            first_from(+1, 1);
            first_from(-1, 1);
            continue;
        }
        // The side of m orthogonal to s, if any: (b) in the design note.
        int orth = -1;
        if (horizontal) orth = on[kLeft] ? kLeft : on[kRight] ? kRight : -1;
        else orth = on[kTop] ? kTop : on[kBottom] ? kBottom : -1;
        if (orth >= 0) {
            // m and side s meet at the corner v == p; walk away from it.
            const int32_t dir = (orth == kLeft || orth == kTop) ? +1 : -1;
            // k: distance from m along its own side, towards s, to the
            // first retained cell (D + 1 when there is none).
            const int32_t toward = (s == kBottom || s == kRight) ? +1 : -1;
            int32_t k = 1;
            for (; k <= D; ++k) {
                uint32_t c = horizontal ? grid.index(mx, my + toward * k)
                                        : grid.index(mx + toward * k, my);
                if (retained[c]) break;
            }
            if (eight) {
                all_in(dir, std::max(D - k + 1, 0), D - 1);
                first_from(dir, D);
            } else if (k > D) {
                first_from(dir, 0);
            }
            continue;
        }
        // m interior, or on the side opposite s: the cone of 45-degree
        // reach, then the first retained cell beyond each end.
        if (eight) {
            all_in(+1, 0, D - 1);
            all_in(-1, 1, D - 1);
            first_from(+1, D);
            first_from(-1, D);
        } else if (retained[cell(p)]) {
            put(p);
        } else {
            first_from(+1, 1);
            first_from(-1, 1);
        }
    }
}

} // namespace rsr
