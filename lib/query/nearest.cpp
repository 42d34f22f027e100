// SPDX-License-Identifier: MIT
#include "query/nearest.hpp"

#include <algorithm>
#include <cstdlib>
#include <utility>
#include <vector>

#include "base/error.hpp"
#include "query/find_path.hpp"

namespace rsr {

namespace {

MoveCounts count_moves(const PointList &points) {
    MoveCounts m;
    for (size_t i = 1; i < points.size(); ++i) {
        const int64_t dx = std::llabs(int64_t(points[i].x) - points[i - 1].x);
        const int64_t dy = std::llabs(int64_t(points[i].y) - points[i - 1].y);
        m.diagonal += std::min(dx, dy);
        m.straight += std::max(dx, dy) - std::min(dx, dy);
    }
    return m;
}

// a.straight + a.diagonal*sqrt2 < b.straight + b.diagonal*sqrt2, exactly:
// p < q*sqrt2 with p, q the differences.
bool cheaper(const MoveCounts &a, const MoveCounts &b) {
    const int64_t p = a.straight - b.straight, q = b.diagonal - a.diagonal;
    if (q >= 0) return p < 0 || p * p < 2 * q * q;
    return p < 0 && p * p > 2 * q * q;
}

bool row_major_before(const rsr_point &a, const rsr_point &b) {
    return a.y != b.y ? a.y < b.y : a.x < b.x;
}

} // namespace

rsr_status plan_nearest(const rsr_map &map, const Query &q, NearestRun &run, bool &direct) {
    direct = false;
    run = NearestRun{};
    // Everything but the goal is checked as a query from the start to
    // itself would be: the algorithm, the agent size, the start, RSR's
    // structures.
    Query to_start = q;
    to_start.gx = q.sx;
    to_start.gy = q.sy;
    const rsr_map *view;
    int algorithm;
    if (rsr_status st = check_query(map, to_start, view, algorithm)) return st;
    const Grid &g = view->grid;
    if (!g.inside(q.gx, q.gy))
        return fail(RSR_ERR_OUT_OF_BOUNDS,
                    "rsr_find_path_nearest: goal (%d, %d) is outside the %dx%d map", int(q.gx),
                    int(q.gy), int(g.width), int(g.height));
    const Components &components = view->components;
    const uint32_t component = components.label(g, g.index(q.sx, q.sy));
    if (g.free_at(q.gx, q.gy) && components.label(g, g.index(q.gx, q.gy)) == component) {
        direct = true;
        return RSR_OK;
    }

    // The reachable cells at the smallest squared distance, ring by ring.
    // The start is one, so some ring within the map finds a candidate.
    const int64_t gx = q.gx, gy = q.gy;
    const int64_t max_r = std::max({gx, gy, int64_t(g.width) - 1 - gx, int64_t(g.height) - 1 - gy});
    int64_t best = INT64_MAX;
    std::vector<rsr_point> tied;
    auto consider = [&](int64_t x, int64_t y) {
        if (!g.free_at(int32_t(x), int32_t(y))) return;
        if (components.label(g, g.index(int32_t(x), int32_t(y))) != component) return;
        const int64_t d2 = (x - gx) * (x - gx) + (y - gy) * (y - gy);
        if (d2 > best) return;
        if (d2 < best) best = d2, tied.clear();
        tied.push_back({int32_t(x), int32_t(y)});
    };
    for (int64_t r = 0; r <= max_r && r * r <= best; ++r) {
        const int64_t x0 = std::max<int64_t>(0, gx - r),
                      x1 = std::min<int64_t>(g.width - 1, gx + r);
        const int64_t y0 = std::max<int64_t>(0, gy - r),
                      y1 = std::min<int64_t>(g.height - 1, gy + r);
        for (int64_t x = x0; x <= x1; ++x) {
            if (gy - r >= 0) consider(x, gy - r);
            if (r > 0 && gy + r < g.height) consider(x, gy + r);
        }
        for (int64_t y = std::max(y0, gy - r + 1); y <= std::min(y1, gy + r - 1); ++y) {
            if (gx - r >= 0) consider(gx - r, y);
            if (r > 0 && gx + r < g.width) consider(gx + r, y);
        }
    }
    if (tied.empty())
        return fail(RSR_ERR_INTERNAL, "rsr_find_path_nearest: the start's component has no cell");

    // Cheapest lower bound (the octile or Manhattan distance from the
    // start, exact like the costs) first: once a path found costs less
    // than a candidate's bound, that candidate and every later one cannot
    // win, so on open ground usually one search is enough.
    run.order.reserve(tied.size());
    for (const rsr_point &c : tied) {
        const int64_t dx = std::llabs(int64_t(c.x) - q.sx), dy = std::llabs(int64_t(c.y) - q.sy);
        MoveCounts bound;
        if (g.eight)
            bound.diagonal = std::min(dx, dy), bound.straight = std::max(dx, dy) - bound.diagonal;
        else bound.straight = dx + dy;
        run.order.push_back({c, bound});
    }
    std::sort(run.order.begin(), run.order.end(),
              [&](const NearestRun::Candidate &a, const NearestRun::Candidate &b) {
                  if (cheaper(a.bound, b.bound)) return true;
                  if (cheaper(b.bound, a.bound)) return false;
                  return row_major_before(a.at, b.at);
              });
    return RSR_OK;
}

const rsr_point *NearestRun::next_goal() {
    for (; next < order.size(); ++next) {
        const Candidate &c = order[next];
        if (!found) return &c.at;
        // Its cost is at least its bound: it wins only below the best
        // cost, or at it from an earlier cell in row-major order.
        if (cheaper(best_moves, c.bound)) break;
        if (!cheaper(c.bound, best_moves) && !row_major_before(c.at, best_at)) continue;
        return &c.at;
    }
    next = order.size();
    return nullptr;
}

void NearestRun::offer(SearchResult &result) {
    const rsr_point at = order[next++].at;
    expanded += result.expanded;
    generated += result.generated;
    const MoveCounts moves = count_moves(result.points);
    const bool same = !cheaper(moves, best_moves) && !cheaper(best_moves, moves);
    if (!found || cheaper(moves, best_moves) || (same && row_major_before(at, best_at))) {
        found = true;
        best_moves = moves;
        best_at = at;
        std::swap(best, result);
    }
}

void NearestRun::finish(SearchResult &result) {
    std::swap(result, best);
    result.expanded = expanded;
    result.generated = generated;
    result.partial = true;
}

} // namespace rsr
