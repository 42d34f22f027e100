// SPDX-License-Identifier: MIT
#include "textbook_astar.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <queue>

namespace bench {

namespace {

struct Entry {
    double f;
    uint32_t cell;
    // Orders on f alone: equal-f entries come out in whatever order the heap
    // leaves them, the textbook behaviour.
    bool operator>(const Entry &o) const { return f > o.f; }
};

double heuristic(int32_t x, int32_t y, int32_t gx, int32_t gy, bool eight) {
    const int32_t dx = std::abs(x - gx), dy = std::abs(y - gy);
    if (!eight) return double(dx + dy);
    return double(std::max(dx, dy)) + (std::sqrt(2.0) - 1.0) * double(std::min(dx, dy));
}

} // namespace

TextbookResult textbook_astar(const Cells &cells, bool eight, int32_t sx, int32_t sy, int32_t gx,
                              int32_t gy) {
    const int32_t w = cells.width, h = cells.height;
    const size_t n = size_t(w) * size_t(h);
    std::vector<double> g(n, HUGE_VAL);
    std::vector<uint32_t> parent(n, 0);
    std::vector<bool> closed(n, false);
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
    auto free_at = [&](int32_t x, int32_t y) {
        return x >= 0 && y >= 0 && x < w && y < h && !cells.at(x, y);
    };

    TextbookResult res;
    const uint32_t start = uint32_t(sy) * uint32_t(w) + uint32_t(sx);
    const uint32_t goal = uint32_t(gy) * uint32_t(w) + uint32_t(gx);
    g[start] = 0.0;
    open.push({heuristic(sx, sy, gx, gy, eight), start});
    static const int dxs[8] = {0, 0, -1, 1, -1, 1, -1, 1};
    static const int dys[8] = {-1, 1, 0, 0, -1, -1, 1, 1};
    const int moves = eight ? 8 : 4;
    while (!open.empty()) {
        const uint32_t u = open.top().cell;
        open.pop();
        if (closed[u]) continue;
        closed[u] = true;
        ++res.expanded;
        if (u == goal) break;
        const int32_t ux = int32_t(u % uint32_t(w)), uy = int32_t(u / uint32_t(w));
        for (int k = 0; k < moves; ++k) {
            const int32_t vx = ux + dxs[k], vy = uy + dys[k];
            if (!free_at(vx, vy)) continue;
            const bool diagonal = k >= 4;
            if (diagonal && (!free_at(vx, uy) || !free_at(ux, vy))) continue;
            const uint32_t v = uint32_t(vy) * uint32_t(w) + uint32_t(vx);
            const double gv = g[u] + (diagonal ? std::sqrt(2.0) : 1.0);
            if (closed[v] || gv >= g[v]) continue;
            g[v] = gv;
            parent[v] = u;
            open.push({gv + heuristic(vx, vy, gx, gy, eight), v});
        }
    }
    if (!closed[goal]) return res;
    res.found = true;
    res.cost = g[goal];
    for (uint32_t c = goal;; c = parent[c]) {
        res.path.push_back({int32_t(c % uint32_t(w)), int32_t(c / uint32_t(w))});
        if (c == start) break;
    }
    std::reverse(res.path.begin(), res.path.end());
    return res;
}

} // namespace bench
