// SPDX-License-Identifier: MIT
// A* over the reduced graph: retained perimeter cells joined by
// inter-rectangle grid edges and macro edges, with the start and goal
// inserted for this query only (in the scratch, never in the shared map).
#include <cstdlib>

#include "decomposition.hpp"
#include "macro_edges.hpp"
#include "search.hpp"

namespace rsr {

namespace {

// The Move from a cell to its neighbour at offset (dx, dy), by [dy + 1][dx + 1]
// (the centre, no move, maps to a bit no cell has: 8).
constexpr int kMoveOf[3][3] = {{kNorthWest, kNorth, kNorthEast},
                               {kWest, 8, kEast},
                               {kSouthWest, kSouth, kSouthEast}};

} // namespace

rsr_status rsr_search(const Grid &grid, const Decomposition &dec, bool eight,
                      RsrSearchOptions options, uint32_t start, uint32_t goal,
                      SearchScratch &scratch, SearchResult &result) {
    const int32_t gx = grid.x_of(goal), gy = grid.y_of(goal);
    const int32_t goal_rect = dec.rect_of[goal];
    if (dec.rect_of[start] == goal_rect) {
        // An empty rectangle holds a straight-line-optimal walk: no search.
        result.points.clear();
        result.points.push_back({grid.x_of(start), grid.y_of(start)});
        append_walk(grid, eight, start, goal, result.points);
        result.cost = grid_distance(gx - grid.x_of(start), gy - grid.y_of(start), eight);
        result.expanded = 0;
        result.generated = 0;
        return RSR_OK;
    }

    const int32_t *rect_of = dec.rect_of.data();
    // The costliest edge: a macro edge across the largest rectangle side to
    // side, or a goal edge (both within width + height of the map).
    const int64_t max_step = int64_t(grid.width) + int64_t(grid.height);
    return best_first_search(
        grid, eight, start, goal, max_step, scratch, result,
        [&](uint32_t u, int32_t ux, int32_t uy, double g, auto &relax) {
            const int32_t id = rect_of[u];
            const Rect &r = dec.rects[size_t(id)];
            const uint32_t parent = scratch.nodes[u].parent;
            const int32_t px = grid.x_of(parent), py = grid.y_of(parent);
            // Entered from another rectangle (or the start): all of E(u).
            // Otherwise, with online pruning, only primary edges.
            const bool entry = u == start || !r.contains(px, py);
            const bool pruning = options.online_pruning && u != start;

            // Which targets to keep (doc/design.md, "The search", has the argument).
            uint32_t moves = dec.crossings[u];
            Box keep{r.x0, r.y0, r.x1, r.y1};
            bool macro = true;
            if (pruning && !entry) {
                // Parent c in the rectangle. Inside a rectangle the search
                // reaches every retained cell from every expanded one at no
                // more than their distance, so a target n with
                // d(c, n) < d(c, u) + d(u, n) is reached from c's side at
                // least as cheaply. What is left, the targets ahead of the
                // move c -> u, lies in the quadrant (or half-plane) of that
                // move: its box within the rectangle.
                if (px < ux) keep.x0 = ux;
                if (px > ux) keep.x1 = ux;
                if (py < uy) keep.y0 = uy;
                if (py > uy) keep.y1 = uy;
                // 8-connected, the wedge is narrower when the move is
                // closer to one axis than to the diagonal: it holds no cell
                // in line with u across that axis, so on the side the move
                // points at it holds nothing at all.
                const int32_t dx = ux - px, dy = uy - py;
                if (eight && std::abs(dx) != std::abs(dy)) {
                    const bool along_x = std::abs(dx) > std::abs(dy);
                    if (along_x ? ux == (dx > 0 ? r.x1 : r.x0) : uy == (dy > 0 ? r.y1 : r.y0))
                        macro = false;
                }
                // Likewise a diagonal move out of the rectangle with a
                // component towards c: the cell w one step along that
                // component lies in the rectangle, is closer to c than u by
                // sqrt 2 - 1 at least, and moves straight on to the same
                // target: d(c, w) + 1 < d(c, u) + sqrt 2.
                if (px < ux) moves &= ~(1u << kNorthWest | 1u << kSouthWest);
                if (px > ux) moves &= ~(1u << kNorthEast | 1u << kSouthEast);
                if (py < uy) moves &= ~(1u << kNorthWest | 1u << kNorthEast);
                if (py > uy) moves &= ~(1u << kSouthWest | 1u << kSouthEast);
            } else if (pruning) {
                // Parent p outside, u entered by a grid move. A move back
                // into p's rectangle is never worth it: that rectangle
                // reaches the target from p in at most 2, while p -> u ->
                // target costs more (the three cells are never in a row
                // inside one rectangle, which would hold u).
                const Rect &pr = dec.rects[size_t(rect_of[parent])];
                const uint32_t parent_moves = dec.crossings[parent];
                for (uint32_t m = moves; m != 0; m &= m - 1) {
                    const int bit = __builtin_ctz(m);
                    const int32_t vx = ux + kMoveDx[bit], vy = uy + kMoveDy[bit];
                    if (pr.contains(vx, vy)) {
                        moves &= ~(1u << bit);
                        continue;
                    }
                    // Likewise a cell next to p that p moves onto itself:
                    // sqrt 2 at most, against 2 at least through u. (p made
                    // that move, or dropped it for a cheaper way.)
                    const int32_t ex = vx - px, ey = vy - py;
                    if (std::abs(ex) <= 1 && std::abs(ey) <= 1 &&
                        (parent_moves >> kMoveOf[ey + 1][ex + 1] & 1u))
                        moves &= ~(1u << bit);
                }
                // When p also moves into the rectangle cell u + e next to
                // u, every target n beyond u in direction e, (n - u) . e > 0,
                // is left to that cell: p -> (u + e) -> n is shorter than
                // p -> u -> n, or as short with u entered straight and u + e
                // diagonally (ties go to the diagonal, as in jump point
                // search). p generated that move when it was expanded, or
                // dropped it for a strictly cheaper way onto u + e (above).
                for (uint32_t m = parent_moves; eight && m != 0; m &= m - 1) {
                    const int bit = __builtin_ctz(m);
                    const int32_t vx = px + kMoveDx[bit], vy = py + kMoveDy[bit];
                    if (std::abs(vx - ux) + std::abs(vy - uy) != 1 || !r.contains(vx, vy)) continue;
                    if (vx > ux) keep.x1 = ux;
                    if (vx < ux) keep.x0 = ux;
                    if (vy > uy) keep.y1 = uy;
                    if (vy < uy) keep.y0 = uy;
                }
            }

            // Grid moves into other rectangles, precomputed per entrance.
            for (; moves != 0; moves &= moves - 1) {
                const int bit = __builtin_ctz(moves);
                const int32_t vx = ux + kMoveDx[bit], vy = uy + kMoveDy[bit];
                relax(grid.index(vx, vy), vx, vy, g + (bit < 4 ? 1.0 : kSqrt2));
            }
            // The goal, from every node of its rectangle; never pruned.
            if (id == goal_rect) relax(goal, gx, gy, g + grid_distance(gx - ux, gy - uy, eight));
            // Macro edges.
            if (macro)
                for_each_macro_edge(dec, r, keep, ux, uy, eight, pruning && !entry,
                                [&](int32_t x, int32_t y, bool) {
                                    relax(grid.index(x, y), x, y,
                                          g + grid_distance(x - ux, y - uy, eight));
                                });
        });
}

} // namespace rsr
