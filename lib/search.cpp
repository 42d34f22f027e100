// SPDX-License-Identifier: MIT
// The open list, the scratch, path unpacking and the plain grid A*.
#include "search.hpp"

#include <algorithm>
#include <cstdlib>

#include "grid.hpp"
#include "jps.hpp"

namespace rsr {

void OpenList::sift_up(NodeRecord *nodes, size_t i, Entry e) {
    while (i > 0) {
        const size_t parent = (i - 1) / 4;
        if (!before(e, heap_[parent])) break;
        heap_[i] = heap_[parent];
        nodes[heap_[i].cell].heap_pos = uint32_t(i);
        i = parent;
    }
    heap_[i] = e;
    nodes[e.cell].heap_pos = uint32_t(i);
}

void OpenList::push(NodeRecord *nodes, bool was_open, double f, double g, uint32_t cell) {
    const Entry e{f, float(g), cell};
    if (was_open) {
        // A lower g means a lower f (h is fixed): the entry can only rise.
        sift_up(nodes, nodes[cell].heap_pos, e);
        return;
    }
    heap_.push_back(e);
    sift_up(nodes, heap_.size() - 1, e);
}

uint32_t OpenList::pop(NodeRecord *nodes) {
    const uint32_t top = heap_[0].cell;
    const Entry last = heap_.back();
    heap_.pop_back();
    const size_t n = heap_.size();
    if (n == 0) return top;
    size_t i = 0;
    for (;;) {
        const size_t first = 4 * i + 1;
        if (first >= n) break;
        size_t best = first;
        const size_t end = first + 4 < n ? first + 4 : n;
        for (size_t c = first + 1; c < end; ++c)
            if (before(heap_[c], heap_[best])) best = c;
        if (!before(heap_[best], last)) break;
        heap_[i] = heap_[best];
        nodes[heap_[i].cell].heap_pos = uint32_t(i);
        i = best;
    }
    heap_[i] = last;
    nodes[last.cell].heap_pos = uint32_t(i);
    return top;
}

void SearchScratch::begin(size_t cells) {
    if (nodes.size() < cells) nodes.resize(cells, NodeRecord{0.0, 0, 0, 0});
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
// steps, then reverses: result.points keeps its capacity across queries, so
// nothing is allocated once it has held the longest path. (Each link is
// walked child to parent; reversed, that is another optimal walk inside the
// same rectangle.)
void build_path(const Grid &grid, bool eight, uint32_t start, uint32_t goal,
                const SearchScratch &scratch, SearchResult &result, PathLinks links) {
    result.points.clear();
    result.points.push_back({grid.x_of(goal), grid.y_of(goal)});
    for (uint32_t c = goal; c != start; c = scratch.nodes[c].parent)
        if (links == PathLinks::kJump) append_jump_link(grid, eight, c, scratch.nodes[c].parent, result.points);
        else append_walk(grid, eight, c, scratch.nodes[c].parent, result.points);
    std::reverse(result.points.begin(), result.points.end());
    result.cost = scratch.nodes[goal].g;
}

rsr_status astar_search(const Grid &grid, bool eight, uint32_t start, uint32_t goal,
                        SearchScratch &scratch, SearchResult &result) {
    const uint8_t *blocked = grid.blocked.data();
    const uint32_t stride = uint32_t(grid.stride);
    return best_first_search(
        grid, eight, start, goal, 1, scratch, result,
        [&](uint32_t u, int32_t ux, int32_t uy, double g, auto &relax) {
            const bool n = !blocked[u - stride], s = !blocked[u + stride];
            const bool w = !blocked[u - 1], e = !blocked[u + 1];
            if (n) relax(u - stride, ux, uy - 1, g + 1.0);
            if (s) relax(u + stride, ux, uy + 1, g + 1.0);
            if (w) relax(u - 1, ux - 1, uy, g + 1.0);
            if (e) relax(u + 1, ux + 1, uy, g + 1.0);
            if (!eight) return;
            // Diagonals need both orthogonal cells free: no corner cutting.
            const double gd = g + kSqrt2;
            if (n && w && !blocked[u - stride - 1]) relax(u - stride - 1, ux - 1, uy - 1, gd);
            if (n && e && !blocked[u - stride + 1]) relax(u - stride + 1, ux + 1, uy - 1, gd);
            if (s && w && !blocked[u + stride - 1]) relax(u + stride - 1, ux - 1, uy + 1, gd);
            if (s && e && !blocked[u + stride + 1]) relax(u + stride + 1, ux + 1, uy + 1, gd);
        });
}

} // namespace rsr
