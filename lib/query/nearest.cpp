// SPDX-License-Identifier: MIT
#include "query/nearest.hpp"

#include <algorithm>
#include <cstdlib>
#include <utility>
#include <vector>

#include "base/error.hpp"

namespace rsr {

namespace {

// A path's cost as its straight and diagonal moves: an optimal cost is
// a + b*sqrt(2), so two costs compare exactly, with integers.
struct MoveCounts {
    int64_t straight = 0, diagonal = 0;
};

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

rsr_status nearest(const rsr_map &map, const Query &q, SearchScratch &scratch,
                   SearchResult &result, bool &partial) {
    // Everything but the goal is checked as a query from the start to
    // itself would be: the algorithm, the start, RSR's structures.
    Query to_start = q;
    to_start.gx = q.sx;
    to_start.gy = q.sy;
    const rsr_map *view;
    int algorithm;
    if (rsr_status st = check_query(map, to_start, view, algorithm)) return st;
    const Grid &g = map.grid;
    if (!g.inside(q.gx, q.gy))
        return fail(RSR_ERR_OUT_OF_BOUNDS, "rsr_find_path_nearest: goal (%d, %d) is outside the %dx%d map",
                    int(q.gx), int(q.gy), int(g.width), int(g.height));
    const uint32_t start = g.index(q.sx, q.sy);
    const uint32_t component = map.components.label(g, start);
    if (g.free_at(q.gx, q.gy) && map.components.label(g, g.index(q.gx, q.gy)) == component)
        return find_path(map, q, scratch, result);

    // The reachable cells at the smallest squared distance, ring by ring.
    // The start is one, so some ring within the map finds a candidate.
    const int64_t gx = q.gx, gy = q.gy;
    const int64_t max_r = std::max({gx, gy, int64_t(g.width) - 1 - gx, int64_t(g.height) - 1 - gy});
    int64_t best = INT64_MAX;
    std::vector<rsr_point> tied;
    auto consider = [&](int64_t x, int64_t y) {
        if (!g.free_at(int32_t(x), int32_t(y))) return;
        if (map.components.label(g, g.index(int32_t(x), int32_t(y))) != component) return;
        const int64_t d2 = (x - gx) * (x - gx) + (y - gy) * (y - gy);
        if (d2 > best) return;
        if (d2 < best) best = d2, tied.clear();
        tied.push_back({int32_t(x), int32_t(y)});
    };
    for (int64_t r = 0; r <= max_r && r * r <= best; ++r) {
        const int64_t x0 = std::max<int64_t>(0, gx - r), x1 = std::min<int64_t>(g.width - 1, gx + r);
        const int64_t y0 = std::max<int64_t>(0, gy - r), y1 = std::min<int64_t>(g.height - 1, gy + r);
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

    // One search per tied candidate, cheapest lower bound (the octile or
    // Manhattan distance from the start, exact like the costs) first: once
    // a path found costs less than a candidate's bound, that candidate and
    // every later one cannot win, so on open ground usually one search is
    // enough.
    struct Candidate {
        rsr_point at;
        MoveCounts bound;
    };
    std::vector<Candidate> order;
    order.reserve(tied.size());
    for (const rsr_point &c : tied) {
        const int64_t dx = std::llabs(int64_t(c.x) - q.sx), dy = std::llabs(int64_t(c.y) - q.sy);
        MoveCounts bound;
        if (g.eight) bound.diagonal = std::min(dx, dy), bound.straight = std::max(dx, dy) - bound.diagonal;
        else bound.straight = dx + dy;
        order.push_back({c, bound});
    }
    auto row_major_before = [](const rsr_point &a, const rsr_point &b) {
        return a.y != b.y ? a.y < b.y : a.x < b.x;
    };
    std::sort(order.begin(), order.end(), [&](const Candidate &a, const Candidate &b) {
        if (cheaper(a.bound, b.bound)) return true;
        if (cheaper(b.bound, a.bound)) return false;
        return row_major_before(a.at, b.at);
    });
    SearchResult candidate;
    MoveCounts best_moves;
    rsr_point best_at{};
    bool found = false;
    uint64_t expanded = 0, generated = 0;
    for (const Candidate &c : order) {
        if (found) {
            // Its cost is at least its bound: it wins only below the best
            // cost, or at it from an earlier cell in row-major order.
            if (cheaper(best_moves, c.bound)) break;
            if (!cheaper(c.bound, best_moves) && !row_major_before(c.at, best_at)) continue;
        }
        Query to = q;
        to.gx = c.at.x;
        to.gy = c.at.y;
        if (rsr_status st = find_path(map, to, scratch, candidate)) return st;
        expanded += candidate.expanded;
        generated += candidate.generated;
        const MoveCounts moves = count_moves(candidate.points);
        const bool same = !cheaper(moves, best_moves) && !cheaper(best_moves, moves);
        if (!found || cheaper(moves, best_moves) || (same && row_major_before(c.at, best_at))) {
            found = true;
            best_moves = moves;
            best_at = c.at;
            std::swap(result, candidate);
        }
    }
    result.expanded = expanded;
    result.generated = generated;
    partial = true;
    return RSR_OK;
}

} // namespace

rsr_status find_path_nearest(const rsr_map &map, const Query &q, SearchScratch &scratch,
                             SearchResult &result, bool &partial) noexcept {
    partial = false;
    result.clear();
    const rsr_status st = guarded([&] { return nearest(map, q, scratch, result, partial); });
    if (st != RSR_OK) {
        partial = false;
        // find_path leaves NO_PATH's counters; nothing else here does.
        if (st != RSR_ERR_NO_PATH) result.clear();
    }
    return st;
}

} // namespace rsr
