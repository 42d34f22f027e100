// SPDX-License-Identifier: MIT
// The RSR expansion. Each online pruning rule is a function below; its
// comment states the rule, and doc/design.md ("The search", the section
// named by its label) proves that it keeps optimality.
#include "search/rsr_search.hpp"

#include <cstdlib>

#include "search/best_first.hpp"
#include "structures/macro_edges.hpp"

namespace rsr {

namespace {

// Rules for a node u entered from a parent p inside u's rectangle r.

// P2, the quadrant ahead: only targets in the quadrant (or half-plane) of
// the move p -> u are kept; the rest are reached at least as cheaply from
// p's side.
Rect quadrant_ahead(Rect keep, int32_t px, int32_t py, int32_t ux, int32_t uy) {
    if (px < ux) keep.x0 = ux;
    if (px > ux) keep.x1 = ux;
    if (py < uy) keep.y0 = uy;
    if (py > uy) keep.y1 = uy;
    return keep;
}

// P3, the narrow wedge (8-connected): a move p -> u closer to one axis than
// to the diagonal, with u on the side of r that move points at, leaves no
// macro target at all.
bool narrow_wedge_is_empty(const Rect &r, int32_t px, int32_t py, int32_t ux, int32_t uy) {
    const int32_t dx = ux - px, dy = uy - py;
    if (std::abs(dx) == std::abs(dy)) return false;
    return std::abs(dx) > std::abs(dy) ? ux == (dx > 0 ? r.x1 : r.x0)
                                       : uy == (dy > 0 ? r.y1 : r.y0);
}

// P4, no diagonal back: a diagonal move out of r with a component towards p
// is dropped (the cell one step along that component is closer to p and
// moves straight on to the same target).
uint32_t drop_diagonals_back(uint32_t moves, int32_t px, int32_t py, int32_t ux, int32_t uy) {
    if (px < ux) moves &= ~(1u << kNorthWest | 1u << kSouthWest);
    if (px > ux) moves &= ~(1u << kNorthEast | 1u << kSouthEast);
    if (py < uy) moves &= ~(1u << kNorthWest | 1u << kNorthEast);
    if (py > uy) moves &= ~(1u << kSouthWest | 1u << kSouthEast);
    return moves;
}

// Rules for an entrance u entered by a grid move from p in another
// rectangle pr.

// P5 and P6: the moves of u worth making: none back into pr (P5, never back
// into the parent's rectangle), none onto a cell next to p that p moves
// onto itself (P6, not the parent's own move).
uint32_t moves_past_parent(uint32_t moves, const Rect &pr, uint32_t parent_moves, int32_t px,
                           int32_t py, int32_t ux, int32_t uy) {
    for (uint32_t m = moves; m != 0; m &= m - 1) {
        const int bit = __builtin_ctz(m);
        const int32_t vx = ux + kMoveDx[bit], vy = uy + kMoveDy[bit];
        const int32_t ex = vx - px, ey = vy - py;
        if (pr.contains(vx, vy) || (std::abs(ex) <= 1 && std::abs(ey) <= 1 &&
                                    (parent_moves >> kMoveOf[ey + 1][ex + 1] & 1u)))
            moves &= ~(1u << bit);
    }
    return moves;
}

// P7, leave it to the neighbouring entrance (8-connected): when p also
// moves into the cell u + e of r next to u, every target beyond u in
// direction e is left to that cell.
Rect leave_to_neighbouring_entrances(Rect keep, const Rect &r, uint32_t parent_moves, int32_t px,
                                     int32_t py, int32_t ux, int32_t uy) {
    for (uint32_t m = parent_moves; m != 0; m &= m - 1) {
        const int bit = __builtin_ctz(m);
        const int32_t vx = px + kMoveDx[bit], vy = py + kMoveDy[bit];
        if (std::abs(vx - ux) + std::abs(vy - uy) != 1 || !r.contains(vx, vy)) continue;
        if (vx > ux) keep.x1 = ux;
        if (vx < ux) keep.x0 = ux;
        if (vy > uy) keep.y1 = uy;
        if (vy < uy) keep.y0 = uy;
    }
    return keep;
}

} // namespace

rsr_status rsr_search_begin(const Grid &grid, const Decomposition &dec, uint32_t start,
                            uint32_t goal, SearchScratch &scratch, SearchResult &result) {
    if (dec.owner(grid, grid.x_of(start), grid.y_of(start)) ==
        dec.owner(grid, grid.x_of(goal), grid.y_of(goal))) {
        // An empty rectangle holds a straight-line-optimal walk: no search.
        straight_path(grid, start, goal, result);
        return RSR_OK;
    }
    // The costliest edge: a macro edge across the largest rectangle side to
    // side, or a goal edge (both within width + height of the map).
    const int64_t max_step = int64_t(grid.width) + int64_t(grid.height);
    by_neighbourhood(grid, [&](auto eight) {
        best_first_begin<decltype(eight)::value, HashedRecords>(grid, start, goal, max_step,
                                                                scratch);
    });
    return RSR_IN_PROGRESS;
}

rsr_status rsr_search_resume(const Grid &grid, const BitGrid &bits, const Decomposition &dec,
                             RsrSearchOptions options, SearchScratch &scratch, SearchResult &result,
                             uint64_t budget) {
    const uint32_t start = scratch.start, goal = scratch.goal;
    const int32_t goal_rect = dec.owner(grid, grid.x_of(goal), grid.y_of(goal));
    const int32_t gx = grid.x_of(goal), gy = grid.y_of(goal);
    const RectLabels &rect_of = dec.rect_of;
    return by_neighbourhood(grid, [&](auto neighbourhood) {
        constexpr bool eight = decltype(neighbourhood)::value;
        // Retained nodes lie scattered over the map: the hashed table.
        return best_first_resume<eight, HashedRecords>(
            grid, scratch, result, budget,
            [&](uint32_t u, int32_t ux, int32_t uy, double g, uint32_t parent, auto &relax) {
                // Exact on the perimeter; the start may be inside.
                int32_t id = rect_of[u];
                if (!dec.rects[size_t(id)].contains(ux, uy)) id = dec.owner(grid, ux, uy);
                const Rect r = dec.rects[size_t(id)];
                const int32_t px = grid.x_of(parent), py = grid.y_of(parent);
                // Entered from another rectangle (or the start): all of E(u).
                const bool entrance = u == start || !r.contains(px, py);
                const bool pruning = options.online_pruning && u != start;

                uint32_t moves = moves_out<eight>(grid, u, ux, uy, r);
                Rect keep = r;
                bool macro = true;
                if (pruning && !entrance) {
                    keep = quadrant_ahead(keep, px, py, ux, uy);
                    macro = !(eight && narrow_wedge_is_empty(r, px, py, ux, uy));
                    moves = drop_diagonals_back(moves, px, py, ux, uy);
                } else if (pruning) {
                    const Rect pr = dec.rects[size_t(dec.owner(grid, px, py))];
                    const uint32_t parent_moves = moves_out<eight>(grid, parent, px, py, pr);
                    moves = moves_past_parent(moves, pr, parent_moves, px, py, ux, uy);
                    if (eight)
                        keep =
                            leave_to_neighbouring_entrances(keep, r, parent_moves, px, py, ux, uy);
                }

                // Grid moves into other rectangles.
                for (; moves != 0; moves &= moves - 1) {
                    const int bit = __builtin_ctz(moves);
                    const int32_t vx = ux + kMoveDx[bit], vy = uy + kMoveDy[bit];
                    relax(grid.index(vx, vy), vx, vy, g + kMoveCost[bit]);
                }
                // The goal, from every node of its rectangle; never pruned.
                if (id == goal_rect)
                    relax(goal, gx, gy, g + grid_distance(gx - ux, gy - uy, eight));
                // Macro edges; P1, primary edges only: a node entered from
                // inside its rectangle generates no secondary ones.
                if (macro)
                    for_each_macro_edge(
                        dec, bits, r, keep, ux, uy, /*primary_only=*/pruning && !entrance,
                        [&](int32_t x, int32_t y, bool) {
                            relax(grid.index(x, y), x, y, g + grid_distance(x - ux, y - uy, eight));
                        });
            });
    });
}

rsr_status rsr_search(const Grid &grid, const BitGrid &bits, const Decomposition &dec,
                      RsrSearchOptions options, uint32_t start, uint32_t goal,
                      SearchScratch &scratch, SearchResult &result) {
    const rsr_status st = rsr_search_begin(grid, dec, start, goal, scratch, result);
    if (st != RSR_IN_PROGRESS) return st;
    return rsr_search_resume(grid, bits, dec, options, scratch, result, kUnlimited);
}

} // namespace rsr
