// SPDX-License-Identifier: MIT
// Jump point search on the raw grid, block-based: straight jumps read the
// stops of 64 cells of a line per step from the bit grid, and only straight
// jump points become search nodes (Harabor and Grastien's 2014
// improvement): a diagonal run, or on 4-connected maps a horizontal run,
// generates the jump points its straight scans find directly, with the
// run's cell in the cost and the run's origin as parent.
// The rules and their optimality argument are in doc/design.md, "Jump point search".
#include "search/jps_loop.hpp"

namespace rsr {

namespace {

using jump::next_wall;
using jump::sign;

// Whether a walk from start to goal as short as on an empty grid is free,
// and which: the shape a jump link has (8-connected: the diagonal steps,
// then the straight rest; 4-connected: horizontal, then vertical) or the
// other way round (straight first: what write_walk gives from the goal).
// Such a walk is optimal: no path is shorter than the grid distance.
// Straight parts read the bit grid's blocked words, 64 cells a word; the
// diagonal part reads the run ends' legal-step words when there are any,
// and the grid cell by cell when not.
bool direct_walk(const Grid &grid, const BitGrid &bits, const RunEnds *ends, uint32_t start,
                 uint32_t goal, PathLinks &shape) {
    const int32_t sx = grid.x_of(start) + 1, sy = grid.y_of(start) + 1; // padded
    const int32_t gx = grid.x_of(goal) + 1, gy = grid.y_of(goal) + 1;
    const int32_t ux = sign(gx - sx), uy = sign(gy - sy);
    const int32_t ax = std::abs(gx - sx), ay = std::abs(gy - sy);
    const JumpLines rows = bits.rows(), cols = bits.cols();
    // The n cells after (x, y) in direction (dx, dy), one of them 0, are free.
    auto straight_free = [&](int32_t x, int32_t y, int32_t dx, int32_t dy, int32_t n) {
        if (n == 0) return true;
        if (dy == 0) return (next_wall(rows.line(y), x, dx) - x) * dx > n;
        return (next_wall(cols.line(x), y, dy) - y) * dy > n;
    };
    if (!grid.eight) {
        // Along the start's row, then the goal's column; or the start's
        // column, then the goal's row.
        shape = PathLinks::kJump;
        if (straight_free(sx, sy, ux, 0, ax) && straight_free(gx, sy, 0, uy, ay)) return true;
        shape = PathLinks::kInsideRectangle;
        return straight_free(sx, sy, 0, uy, ay) && straight_free(sx, gy, ux, 0, ax);
    }
    // n legal diagonal steps (ux, uy) from (x, y), a free cell.
    auto diagonal_free = [&](int32_t x, int32_t y, int32_t n) {
        if (n == 0) return true;
        if (ends) return ends->legal_steps(x, y, ux, uy) >= n;
        const uint8_t *c = grid.blocked.data() + y * grid.stride + x;
        const int32_t dv = uy * grid.stride;
        for (int32_t k = 0; k < n; ++k, c += dv + ux)
            if (c[ux] | c[dv] | c[dv + ux]) return false;
        return true;
    };
    const int32_t d = std::min(ax, ay), rest = std::abs(ax - ay);
    const int32_t tx = ax > ay ? ux : 0, ty = ax > ay ? 0 : uy; // the straight part's step
    // The straight parts first: a word tells more than a diagonal step.
    shape = PathLinks::kJump;
    if (straight_free(sx + d * ux, sy + d * uy, tx, ty, rest) && diagonal_free(sx, sy, d))
        return true;
    shape = PathLinks::kInsideRectangle;
    return rest > 0 && d > 0 && straight_free(sx, sy, tx, ty, rest) &&
           diagonal_free(sx + rest * tx, sy + rest * ty, d);
}

} // namespace

rsr_status jps_begin(const Grid &grid, const BitGrid &bits, const RunEnds *ends, uint32_t start,
                     uint32_t goal, SearchScratch &scratch, SearchResult &result,
                     const BlockPruning *prune) {
    PathLinks shape;
    if (direct_walk(grid, bits, ends, start, goal, shape)) {
        straight_path(grid, start, goal, result, shape);
        return RSR_OK;
    }
    double h0 = -1; // the grid distance
    if (prune) {
        // The corridor of this search's ends, its waypoints and their
        // bound: a walk up the tree and one fold, once a search.
        CorridorBound &bound = scratch.corridor;
        const int32_t sx = grid.x_of(start), sy = grid.y_of(start);
        const int32_t gx = grid.x_of(goal), gy = grid.y_of(goal);
        const BlockTree &tree = *prune->tree;
        const Decomposition &dec = *prune->dec;
        tree.waypoints(dec.owner(grid, sx, sy), dec.owner(grid, gx, gy), dec, gx, gy, bound,
                       prune->steer);
        h0 = bound.view().from(0, sx, sy, grid.eight);
        scratch.landmarks = prune->landmarks ? prune->landmarks->towards(goal) : Landmarks::Goal{};
        h0 = std::max(h0, scratch.landmarks.from(start));
    }
    // The costliest link: a run along the map and a scan across it.
    const int64_t max_step = int64_t(grid.width) + int64_t(grid.height);
    by_neighbourhood(grid, [&](auto eight) {
        best_first_begin<decltype(eight)::value, HashedRecords>(grid, start, goal, max_step,
                                                                scratch, h0);
    });
    return RSR_IN_PROGRESS;
}

rsr_status jps_resume(const Grid &grid, const BitGrid &bits, const RunEnds *ends,
                      SearchScratch &scratch, SearchResult &result, uint64_t budget,
                      const BlockPruning *prune) {
    if (scratch.count_work)
        return jps_resume_counted(grid, bits, ends, scratch, result, budget, prune);
    return jump::jps_resume_dispatch<false>(grid, bits, ends, scratch, result, budget, prune);
}

rsr_status jps_search(const Grid &grid, const BitGrid &bits, const RunEnds *ends, uint32_t start,
                      uint32_t goal, SearchScratch &scratch, SearchResult &result,
                      const BlockPruning *prune) {
    const rsr_status begun = jps_begin(grid, bits, ends, start, goal, scratch, result, prune);
    if (begun != RSR_IN_PROGRESS) return begun;
    return jps_resume(grid, bits, ends, scratch, result, kUnlimited, prune);
}

} // namespace rsr
