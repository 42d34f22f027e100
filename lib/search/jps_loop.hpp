// SPDX-License-Identifier: MIT
// The jump searches' loop (lib/search/jps_search.cpp has what it does),
// shared by the queries' instances (lib/search/jps_search.cpp) and the
// probes' counting ones (lib/search/jps_counted.cpp). The counting ones
// live in a file of their own: in the same file they changed how the
// compiler inlined the queries' loop.
#pragma once

#include <cstdlib>

#include "search/best_first.hpp"
#include "search/jps.hpp"

namespace rsr {

// jps_resume, counting the work into scratch.work (the probes': scratch.count_work).
rsr_status jps_resume_counted(const Grid &grid, const BitGrid &bits, const RunEnds *ends,
                              SearchScratch &scratch, SearchResult &result, uint64_t budget,
                              const BlockPruning *prune);

// Internal to each file that includes it, as it was to one file: the
// compiler inlines a loop called from one place.
namespace jump {
namespace {

// The first position after `from` along `line`, in direction kDir, whose
// bit in word kWord of its block (JumpLines) is set, and that block in
// `at`. One word per 64 cells; the grid's blocked border guarantees a set
// bit (a wall, which is also a stop) before the line ends.
template <int kDir, size_t kWord>
int32_t next_bit(const uint64_t *line, int32_t from, const uint64_t *&at) {
    const uint32_t q = uint32_t(from + kDir); // stored bit of the first cell
    const uint64_t *b = line + (q >> 6) * JumpLines::kWords;
    int k;
    if (kDir > 0) {
        uint64_t bits = b[kWord] & (~uint64_t(0) << (q & 63));
        while (!bits) bits = (b += JumpLines::kWords)[kWord];
        k = __builtin_ctzll(bits);
    } else {
        uint64_t bits = b[kWord] & (~uint64_t(0) >> (63 - (q & 63)));
        while (!bits) bits = (b -= JumpLines::kWords)[kWord];
        k = 63 - __builtin_clzll(bits);
    }
    at = b;
    const size_t j = size_t(b - line) / JumpLines::kWords;
    return int32_t(j * 64 + size_t(k));
}

// The first position after `from` along `line`, in direction kDir, where a
// straight run stops (JumpLines): the line is blocked there (dead = true),
// or it is the run's jump point (dead = false).
template <int kDir>
int32_t scan_line(const uint64_t *line, int32_t from, bool &dead) {
    const uint64_t *b;
    constexpr size_t kStops = kDir > 0 ? JumpLines::kAhead : JumpLines::kBack;
    const int32_t p = next_bit<kDir, kStops>(line, from, b);
    dead = (b[JumpLines::kWall] >> (uint32_t(p) & 63)) & 1;
    return p;
}

// The first blocked position after `from` along `line` in direction dir.
inline int32_t next_wall(const uint64_t *line, int32_t from, int32_t dir) {
    const uint64_t *b;
    return dir > 0 ? next_bit<1, JumpLines::kWall>(line, from, b)
                   : next_bit<-1, JumpLines::kWall>(line, from, b);
}

// Straight jumps on one map towards one goal, in padded coordinates.
class Jumper {
public:
    Jumper(const Grid &grid, const BitGrid &bits, uint32_t goal)
        : rows_(bits.rows()), cols_(bits.cols()), gx_(grid.x_of(goal) + 1),
          gy_(grid.y_of(goal) + 1) {}

    int32_t goal_x() const { return gx_; }
    int32_t goal_y() const { return gy_; }
    // Whether the goal lies ahead of (x, y) on the line of direction (dx, dy).
    bool goal_ahead(int32_t x, int32_t y, int32_t dx, int32_t dy) const {
        return dy == 0 ? y == gy_ && (gx_ - x) * dx > 0 : x == gx_ && (gy_ - y) * dy > 0;
    }

    // Jumps from (x, y) in direction (dx, dy), one of them 0: true with the
    // jump point (or the goal, when the run passes it) in (jx, jy); false
    // when the run dies at an obstacle.
    bool straight(int32_t x, int32_t y, int32_t dx, int32_t dy, int32_t &jx, int32_t &jy) const {
        bool dead;
        if (dy == 0) {
            const int32_t s = run(rows_, y, x, dx, dead);
            jy = y;
            if (y == gy_ && (dx > 0 ? gx_ > x && gx_ <= s : gx_ < x && gx_ >= s)) {
                jx = gx_;
                return true;
            }
            jx = s;
            return !dead;
        }
        const int32_t s = run(cols_, x, y, dy, dead);
        jx = x;
        if (x == gx_ && (dy > 0 ? gy_ > y && gy_ <= s : gy_ < y && gy_ >= s)) {
            jy = gy_;
            return true;
        }
        jy = s;
        return !dead;
    }

private:
    static int32_t run(const JumpLines &lines, int32_t l, int32_t from, int32_t dir, bool &dead) {
        const uint64_t *line = lines.line(l);
        return dir > 0 ? scan_line<1>(line, from, dead) : scan_line<-1>(line, from, dead);
    }
    JumpLines rows_, cols_;
    int32_t gx_, gy_;
};

inline int32_t sign(int32_t v) { return (v > 0) - (v < 0); }

// kEnds: run_ends holds the run ends of lib/structures/run_ends.hpp: a straight jump
// whose run is known to die (with no goal ahead on its line) is not
// scanned, and a diagonal run hops from stop to stop instead of reading
// three cells and scanning twice a step. kPrune: prune and the scratch's
// corridor say which rectangles may hold a node (lib/structures/blocks.hpp); a jump
// point found in another is dropped, the goal never. kBound: the
// corridor's waypoints bound the distance left from a node's segment
// (lib/structures/corridor.hpp), the search's heuristic. A jump point has a blocked
// cell beside it (diagonally behind it: that is its forced neighbour), so
// it lies on its rectangle's perimeter, whose labels are exact
// (Decomposition::rect_of): its label is its rectangle, with no walk.
// kLandmarks: the landmarks' bound (scratch.landmarks) too, the larger of
// the two the heuristic (both are consistent, so their maximum is).
// kCount: the scans, the words they read, the run steps and the jump points
// found are added to scratch.work (the probes' instances only).
template <bool kEnds, bool kPrune = false, bool kBound = false, bool kLandmarks = false,
          bool kCount = false>
rsr_status jps_resume_with(const Grid &grid, const BitGrid &bits, const RunEnds *run_ends,
                           SearchScratch &scratch, SearchResult &result, uint64_t budget,
                           const BlockPruning *prune = nullptr) {
    const CorridorBound::View bound = scratch.corridor.view();
    const Landmarks::Goal marks = scratch.landmarks;
    size_t hint = 0; // where BlockTree::segment last answered
    const uint8_t *ends = kEnds ? run_ends->bytes() : nullptr; // 4-connected
    const uint32_t start = scratch.start, goal = scratch.goal;
    const Jumper jump(grid, bits, goal);
    const uint8_t *blocked = grid.blocked.data();
    const int32_t stride = grid.stride;
    WorkCounts work;
    const rsr_status status = by_neighbourhood(grid, [&](auto neighbourhood) {
        constexpr bool eight = decltype(neighbourhood)::value;
        // Jump points are few and far apart: hashed records.
        return best_first_resume<eight, HashedRecords>(
            grid, scratch, result, budget,
            [&](uint32_t u, int32_t ux, int32_t uy, double g, uint32_t parent, auto &relax) {
                const int32_t x = ux + 1, y = uy + 1; // padded
                const uint8_t *here = blocked + u;
                // A straight jump from (sx, sy), reached at cost g0: its jump
                // point or the goal relaxed.
                auto scan = [&](int32_t sx, int32_t sy, int32_t dx, int32_t dy, double g0) {
                    int32_t jx, jy;
                    const bool found = jump.straight(sx, sy, dx, dy, jx, jy);
                    if constexpr (kCount) {
                        const int32_t first = dy == 0 ? sx + dx : sy + dy, stop = dy == 0 ? jx : jy;
                        ++work.scans;
                        work.words += uint64_t(std::abs((stop >> 6) - (first >> 6)));
                        work.points += found;
                    }
                    if (!found) return;
                    const uint32_t v = uint32_t(jy * stride + jx);
                    const double gv = g0 + double(std::abs(jx - sx) + std::abs(jy - sy));
                    if constexpr (kBound) {
                        if (v != goal) {
                            const int32_t seg =
                                prune->tree->segment(bound, prune->dec->rect_of[v], hint);
                            if (seg < 0) return;
                            relax(v, jx - 1, jy - 1, gv, [&] {
                                const double h = bound.from(size_t(seg), jx - 1, jy - 1, eight);
                                return kLandmarks ? std::max(h, marks.from(v)) : h;
                            });
                            return;
                        }
                    } else if constexpr (kPrune) {
                        if (v != goal && !prune->tree->allowed(bound.ends, prune->dec->rect_of[v]))
                            return;
                        if constexpr (kLandmarks) {
                            relax(v, jx - 1, jy - 1, gv, [&] {
                                const double h =
                                    grid_distance(jx - jump.goal_x(), jy - jump.goal_y(), eight);
                                return std::max(h, marks.from(v));
                            });
                            return;
                        }
                    }
                    relax(v, jx - 1, jy - 1, gv);
                };
                // The same, skipped when the run is known to die short of the goal.
                auto straight = [&](int32_t sx, int32_t sy, int32_t dx, int32_t dy, double g0) {
                    if constexpr (kEnds) {
                        const bool lives =
                            eight ? run_ends->live(sx, sy, dx, dy)
                                  : (ends[sy * stride + sx] & RunEnds::bit(dx, dy)) != 0;
                        if (!lives && !jump.goal_ahead(sx, sy, dx, dy)) return;
                    }
                    scan(sx, sy, dx, dy, g0);
                };
                // 8-connected: a diagonal run from u, both straight jumps from
                // each of its cells; no corner cutting.
                auto diagonal = [&](int32_t dx, int32_t dy) {
                    const int32_t dv = dy * stride;
                    int32_t cx = x, cy = y;
                    if constexpr (kEnds) {
                        // Hops from stop to stop (RunEnds::next_stop): the
                        // cells between are quiet, no scan from them finds
                        // anything and the run steps on. The goal's row and
                        // column are stops too: a scan from there may find it
                        // (and the cells before the next stop are quiet).
                        const int32_t k_row = (jump.goal_y() - y) * dy,
                                      k_col = (jump.goal_x() - x) * dx;
                        if (!run_ends->legal(x, y, dx, dy)) return;
                        for (int32_t k = 0;;) {
                            if constexpr (kCount) ++work.steps;
                            RunEnds::Stop stop = run_ends->next_stop(cx, cy, dx, dy);
                            int32_t next = k + stop.steps;
                            if (k_row > k && k_row < next) next = k_row, stop.what = 0;
                            if (k_col > k && k_col < next) next = k_col, stop.what = 0;
                            k = next;
                            cx = x + k * dx;
                            cy = y + k * dy;
                            const uint32_t c = uint32_t(cy * stride + cx);
                            const double gk = g + double(k) * kSqrt2;
                            if (c == goal) {
                                relax(goal, cx - 1, cy - 1, gk);
                                return;
                            }
                            if ((stop.what & RunEnds::kAlongX) || k == k_row)
                                scan(cx, cy, dx, 0, gk);
                            if ((stop.what & RunEnds::kAlongY) || k == k_col)
                                scan(cx, cy, 0, dy, gk);
                            if (stop.what & RunEnds::kEnd) return;
                        }
                    }
                    const uint8_t *c = here;
                    for (int32_t k = 1;; ++k) {
                        if constexpr (kCount) ++work.steps;
                        if (c[dx] | c[dv] | c[dv + dx]) return;
                        c += dv + dx;
                        cx += dx;
                        cy += dy;
                        const double gk = g + double(k) * kSqrt2;
                        if (c == blocked + goal) {
                            relax(goal, cx - 1, cy - 1, gk);
                            return;
                        }
                        // A scan whose first cell is blocked finds nothing;
                        // either one blocked also ends the run.
                        const bool along_x = !c[dx], along_y = !c[dv];
                        if (along_x) scan(cx, cy, dx, 0, gk);
                        if (along_y) scan(cx, cy, 0, dy, gk);
                        if (!(along_x && along_y)) return;
                    }
                };
                // 4-connected: a horizontal run from u, both vertical jumps from
                // each of its cells.
                auto horizontal = [&](int32_t dx) {
                    const uint8_t *c = here;
                    int32_t cx = x;
                    for (int32_t k = 1;; ++k) {
                        if constexpr (kCount) ++work.steps;
                        if (c[dx]) return;
                        c += dx;
                        cx += dx;
                        const double gk = g + double(k);
                        if (c == blocked + goal) {
                            relax(goal, cx - 1, uy, gk);
                            return;
                        }
                        if (!c[-stride]) straight(cx, y, 0, -1, gk);
                        if (!c[stride]) straight(cx, y, 0, 1, gk);
                    }
                };
                if (u == start) {
                    for (int32_t d = -1; d <= 1; d += 2) {
                        straight(x, y, 0, d, g);
                        if (eight) {
                            straight(x, y, d, 0, g);
                            diagonal(d, -1);
                            diagonal(d, 1);
                        } else {
                            horizontal(d);
                        }
                    }
                    return;
                }
                // Every node but the start and the goal was reached by a
                // straight move: 8-connected, along the longer axis of its
                // parent link; 4-connected, vertically (a link's last part).
                const int32_t ddx = ux - grid.x_of(parent), ddy = uy - grid.y_of(parent);
                if (eight && std::abs(ddx) > std::abs(ddy)) {
                    const int32_t dx = sign(ddx);
                    straight(x, y, dx, 0, g);
                    for (int32_t s = -1; s <= 1; s += 2)
                        if (here[s * stride - dx] && !here[s * stride]) {
                            straight(x, y, 0, s, g);
                            diagonal(dx, s);
                        }
                    return;
                }
                const int32_t dy = sign(ddy);
                straight(x, y, 0, dy, g);
                for (int32_t s = -1; s <= 1; s += 2)
                    if (here[s - dy * stride] && !here[s]) {
                        if (eight) {
                            straight(x, y, s, 0, g);
                            diagonal(s, dy);
                        } else {
                            horizontal(s);
                        }
                    }
            },
            PathLinks::kJump);
    });
    if constexpr (kCount) {
        WorkCounts &w = scratch.work;
        w.scans += work.scans, w.words += work.words, w.steps += work.steps;
        w.points += work.points;
    }
    return status;
}

// The instance of jps_resume_with for what a query reads: the run ends,
// the block tree's pruning, the corridor's waypoints and the landmarks.
// Without waypoints the bound is the grid distance: the plain heuristic,
// without the lookups; likewise without landmarks that reach the goal.
template <bool kCount>
rsr_status jps_resume_dispatch(const Grid &grid, const BitGrid &bits, const RunEnds *ends,
                               SearchScratch &scratch, SearchResult &result, uint64_t budget,
                               const BlockPruning *prune) {
    constexpr bool K = kCount;
    if (ends && prune) {
        const bool waypoints = scratch.corridor.waypoints() != 0;
        if (prune->landmarks && scratch.landmarks.n > 0)
            return waypoints ? jps_resume_with<true, true, true, true, K>(grid, bits, ends, scratch,
                                                                          result, budget, prune)
                             : jps_resume_with<true, true, false, true, K>(
                                   grid, bits, ends, scratch, result, budget, prune);
        return waypoints ? jps_resume_with<true, true, true, false, K>(grid, bits, ends, scratch,
                                                                       result, budget, prune)
                         : jps_resume_with<true, true, false, false, K>(grid, bits, ends, scratch,
                                                                        result, budget, prune);
    }
    return ends ? jps_resume_with<true, false, false, false, K>(grid, bits, ends, scratch, result,
                                                                budget)
                : jps_resume_with<false, false, false, false, K>(grid, bits, nullptr, scratch,
                                                                 result, budget);
}

} // namespace
} // namespace jump

} // namespace rsr
