// SPDX-License-Identifier: MIT
// The open list, the scratch, path unpacking and the plain grid A*.
#include "search.hpp"

#include <algorithm>

#include "grid.hpp"

namespace rsr {

void OpenList::push(double f, double g, uint32_t cell) {
    heap_.push_back({f, g, cell});
    size_t i = heap_.size() - 1;
    Entry e = heap_[i];
    while (i > 0) {
        size_t parent = (i - 1) / 2;
        if (!before(e, heap_[parent])) break;
        heap_[i] = heap_[parent];
        i = parent;
    }
    heap_[i] = e;
}

OpenList::Entry OpenList::pop() {
    Entry top = heap_[0];
    Entry last = heap_.back();
    heap_.pop_back();
    size_t n = heap_.size();
    if (n == 0) return top;
    size_t i = 0;
    for (;;) {
        size_t child = 2 * i + 1;
        if (child >= n) break;
        if (child + 1 < n && before(heap_[child + 1], heap_[child])) ++child;
        if (!before(heap_[child], last)) break;
        heap_[i] = heap_[child];
        i = child;
    }
    heap_[i] = last;
    return top;
}

void SearchScratch::begin(size_t cells) {
    if (nodes.size() < cells) nodes.resize(cells, NodeRecord{0.0, 0, 0});
    // Stamps advance by two per search; on wrap-around, forget everything.
    if (closed_stamp >= UINT32_MAX - 2) {
        for (NodeRecord &n : nodes) n.stamp = 0;
        closed_stamp = 0;
    }
    open_stamp = closed_stamp + 1;
    closed_stamp = closed_stamp + 2;
    open.clear();
}

void append_walk(const Grid &grid, bool eight, uint32_t a, uint32_t b,
                 std::vector<rsr_point> &points) {
    int32_t x = grid.x_of(a), y = grid.y_of(a);
    const int32_t bx = grid.x_of(b), by = grid.y_of(b);
    const int32_t sx = bx > x ? 1 : (bx < x ? -1 : 0);
    const int32_t sy = by > y ? 1 : (by < y ? -1 : 0);
    if (eight) {
        while (x != bx && y != by) {
            x += sx;
            y += sy;
            points.push_back({x, y});
        }
    }
    while (x != bx) {
        x += sx;
        points.push_back({x, y});
    }
    while (y != by) {
        y += sy;
        points.push_back({x, y});
    }
}

// Walks parent links from goal to start, unpacking each link into grid
// steps, and fills result.points start-first.
void build_path(const Grid &grid, bool eight, uint32_t start, uint32_t goal,
                const SearchScratch &scratch, SearchResult &result) {
    std::vector<uint32_t> chain;
    for (uint32_t c = goal; c != start; c = scratch.nodes[c].parent) chain.push_back(c);
    result.points.clear();
    result.points.push_back({grid.x_of(start), grid.y_of(start)});
    uint32_t prev = start;
    for (size_t i = chain.size(); i-- > 0;) {
        append_walk(grid, eight, prev, chain[i], result.points);
        prev = chain[i];
    }
    result.cost = scratch.nodes[goal].g;
}

rsr_status astar_search(const Grid &grid, bool eight, uint32_t start, uint32_t goal,
                        SearchScratch &scratch, SearchResult &result) {
    scratch.begin(grid.cells());
    NodeRecord *nodes = scratch.nodes.data();
    const uint8_t *blocked = grid.blocked.data();
    const int32_t stride = grid.stride;
    const int32_t gx = grid.x_of(goal), gy = grid.y_of(goal);
    const uint32_t open_stamp = scratch.open_stamp, closed_stamp = scratch.closed_stamp;
    uint64_t expanded = 0, generated = 1;

    auto relax = [&](uint32_t v, int32_t vx, int32_t vy, double g, uint32_t parent) {
        NodeRecord &r = nodes[v];
        if (r.stamp == closed_stamp) return;
        if (r.stamp == open_stamp && r.g <= g) return;
        r.g = g;
        r.parent = parent;
        r.stamp = open_stamp;
        scratch.open.push(g + grid_distance(vx - gx, vy - gy, eight), g, v);
        ++generated;
    };

    nodes[start] = {0.0, start, open_stamp};
    scratch.open.push(grid_distance(grid.x_of(start) - gx, grid.y_of(start) - gy, eight), 0.0,
                      start);
    while (!scratch.open.empty()) {
        OpenList::Entry e = scratch.open.pop();
        const uint32_t u = e.cell;
        if (nodes[u].stamp == closed_stamp) continue;
        nodes[u].stamp = closed_stamp;
        ++expanded;
        if (u == goal) {
            result.expanded = expanded;
            result.generated = generated;
            build_path(grid, eight, start, goal, scratch, result);
            return RSR_OK;
        }
        const double g = nodes[u].g;
        const int32_t ux = grid.x_of(u), uy = grid.y_of(u);
        const bool n = !blocked[u - stride], s = !blocked[u + stride];
        const bool w = !blocked[u - 1], east = !blocked[u + 1];
        if (n) relax(u - stride, ux, uy - 1, g + 1.0, u);
        if (s) relax(u + stride, ux, uy + 1, g + 1.0, u);
        if (w) relax(u - 1, ux - 1, uy, g + 1.0, u);
        if (east) relax(u + 1, ux + 1, uy, g + 1.0, u);
        if (eight) {
            const double gd = g + kSqrt2;
            if (n && w && !blocked[u - stride - 1]) relax(u - stride - 1, ux - 1, uy - 1, gd, u);
            if (n && east && !blocked[u - stride + 1]) relax(u - stride + 1, ux + 1, uy - 1, gd, u);
            if (s && w && !blocked[u + stride - 1]) relax(u + stride - 1, ux - 1, uy + 1, gd, u);
            if (s && east && !blocked[u + stride + 1]) relax(u + stride + 1, ux + 1, uy + 1, gd, u);
        }
    }
    result.expanded = expanded;
    result.generated = generated;
    return RSR_ERR_NO_PATH;
}

} // namespace rsr
