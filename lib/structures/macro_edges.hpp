// SPDX-License-Identifier: MIT
// The macro edges E(m) of a cell inside its rectangle, generated on the fly
// from the rectangle's bounds and its retained cells (read off the grid's
// bit lines, lib/structures/retained.hpp; nothing is stored per edge). doc/design.md,
// "The reduced graph", defines E(m) (every retained cell of the rectangle
// not dominated through another retained cell from which the rest of the
// way is a primary edge) and derives the closed forms used here. This
// generator yields a superset of E(m) (supersets are safe; a missing edge
// is not); tests/internal/test-macro-edges.cpp checks it against E(m)
// computed from the definition.
#pragma once

#include <cstdint>
#include <cstdlib>

#include "base/bitgrid.hpp"
#include "structures/decomposition.hpp"
#include "structures/retained.hpp"

namespace rsr {

// emit(x, y, primary) for each candidate n. An edge (m, n) is secondary when
// n lies on exactly one side, shares no side with m, and that side is
// opposite to a side of m; online pruning drops secondary edges of a node
// whose parent is in the same rectangle. With primary_only, secondary
// candidates are not generated at all: a side opposite to m then offers
// only its two corners, emitted whenever retained (a superset again).
//
// Only the candidates inside `keep` (a box within r) are emitted: the
// search's directional pruning (rsr_search.cpp, P2 and P7) cuts whole
// half-planes, and clipping the scans skips them at no cost. The
// neighbourhood is the one the decomposition was built for, `bits` the
// grid's bit lines.
template <class Emit>
void for_each_macro_edge(const Decomposition &dec, const BitGrid &bits, const Rect &r,
                         const Rect &keep, int32_t mx, int32_t my, bool primary_only, Emit &&emit) {
    const bool eight = dec.eight, reduce = dec.options.perimeter_reduction;
    const int32_t w = r.width(), h = r.height();
    if (w == 1 || h == 1) {
        // A line: everything beyond the next retained cell each way is
        // reached through it. Every cell lies on two sides, so all primary.
        if (h == 1) {
            const SideBits line(bits, reduce, r, kTop);
            int32_t v = line.next(mx + 1, keep.x1);
            if (v >= 0) emit(v, my, true);
            v = line.prev(mx - 1, keep.x0);
            if (v >= 0) emit(v, my, true);
        } else {
            const SideBits line(bits, reduce, r, kLeft);
            int32_t v = line.next(my + 1, keep.y1);
            if (v >= 0) emit(mx, v, true);
            v = line.prev(my - 1, keep.y0);
            if (v >= 0) emit(mx, v, true);
        }
        return;
    }

    const bool on[4] = {my == r.y0, my == r.y1, mx == r.x0, mx == r.x1};
    for (int s = 0; s < 4; ++s) {
        // Side s is a line of cells: row `fixed` (top, bottom) or column
        // `fixed` (left, right), positions v in [lo, hi] along it.
        const bool horizontal = s < 2;
        const int32_t fixed = s == kTop ? r.y0 : s == kBottom ? r.y1 : s == kLeft ? r.x0 : r.x1;
        const int32_t lo = horizontal ? r.x0 : r.y0, hi = horizontal ? r.x1 : r.y1;
        // The part of the side inside `keep`: where the scans look.
        if (horizontal ? (fixed < keep.y0 || fixed > keep.y1)
                       : (fixed < keep.x0 || fixed > keep.x1))
            continue;
        const SideBits side(bits, reduce, r, s);
        const int32_t keep_lo = horizontal ? keep.x0 : keep.y0,
                      keep_hi = horizontal ? keep.x1 : keep.y1;
        const int32_t p = horizontal ? mx : my;
        const int32_t D = horizontal ? std::abs(my - fixed) : std::abs(mx - fixed);
        const bool m_opposite = on[s ^ 1];
        auto put = [&](int32_t v) {
            const bool corner = v == lo || v == hi;
            const bool primary = corner || !m_opposite;
            horizontal ? emit(v, fixed, primary) : emit(fixed, v, primary);
        };
        // The first retained cell at offset >= j from p in direction dir.
        auto first_from = [&](int32_t dir, int32_t j) {
            const int32_t v = dir > 0 ? side.next(p + j, keep_hi) : side.prev(p - j, keep_lo);
            if (v >= 0) put(v);
        };
        // Every retained cell at offsets j0..j1 from p in direction dir.
        auto all_in = [&](int32_t dir, int32_t j0, int32_t j1) {
            if (dir > 0) {
                const int32_t end = std::min(p + j1, keep_hi);
                for (int32_t v = side.next(p + j0, end); v >= 0; v = side.next(v + 1, end)) put(v);
            } else {
                const int32_t end = std::max(p - j1, keep_lo);
                for (int32_t v = side.prev(p - j0, end); v >= 0; v = side.prev(v - 1, end)) put(v);
            }
        };

        if (primary_only && m_opposite) {
            if (keep_lo == lo && side.get(lo)) put(lo);
            if (keep_hi == hi && side.get(hi)) put(hi);
            continue;
        }
        if (on[s]) {
            // m's own side: the next retained cell each way.
            first_from(+1, 1);
            first_from(-1, 1);
            continue;
        }
        // The side of m orthogonal to s, if any: closed form (b) in doc/design.md.
        int orth = -1;
        if (horizontal) orth = on[kLeft] ? kLeft : on[kRight] ? kRight : -1;
        else orth = on[kTop] ? kTop : on[kBottom] ? kBottom : -1;
        if (orth >= 0) {
            // m and side s meet at the corner v == p; walk away from it.
            const int32_t dir = (orth == kLeft || orth == kTop) ? +1 : -1;
            // k: distance from m along its own side, towards s, to the
            // first retained cell (D + 1 when there is none).
            const bool toward_up = s == kTop || s == kLeft;
            const SideBits own(bits, reduce, r, orth);
            const int32_t at = horizontal ? my : mx;
            const int32_t hit = toward_up ? own.prev(at - 1, at - D) : own.next(at + 1, at + D);
            const int32_t k = hit < 0 ? D + 1 : std::abs(hit - at);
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
        } else if (side.get(p)) {
            if (p >= keep_lo && p <= keep_hi) put(p);
        } else {
            first_from(+1, 1);
            first_from(-1, 1);
        }
    }
}

template <class Emit>
void for_each_macro_edge(const Decomposition &dec, const BitGrid &bits, const Rect &r, int32_t mx,
                         int32_t my, bool primary_only, Emit &&emit) {
    for_each_macro_edge(dec, bits, r, r, mx, my, primary_only, emit);
}

} // namespace rsr
