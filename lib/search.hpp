// SPDX-License-Identifier: MIT
// Per-query search state, owned by an rsr_path and reused across queries.
#pragma once

#include <cstdint>
#include <vector>

#include "grid.hpp"
#include "rsr.h"

namespace rsr {

struct Decomposition;

// Per-cell search record. A cell's record is meaningful only when its stamp
// equals the current search's open or closed stamp, so a new search starts
// by bumping the stamp instead of clearing the array.
struct NodeRecord {
    double g;
    uint32_t parent;
    uint32_t stamp;
    uint32_t heap_pos; // index in the open list while open
};

// Indexed 4-ary min-heap of open cells on f, with decrease-key: the heap
// holds each open cell once, so it stays as small as the search frontier.
// Ties on f go to the larger g, the deeper node, which on grids avoids
// expanding whole plateaus of equal f; g is a float here because it only
// breaks ties. 16-byte entries: the four children compared at each level
// share one cache line.
class OpenList {
public:
    struct Entry {
        double f;
        float g;
        uint32_t cell;
    };
    void clear() { heap_.clear(); }
    bool empty() const { return heap_.empty(); }
    // Inserts cell, or lowers its key if it is already in the heap.
    void push(NodeRecord *nodes, bool was_open, double f, double g, uint32_t cell);
    uint32_t pop(NodeRecord *nodes);

private:
    static bool before(const Entry &a, const Entry &b) {
        return a.f < b.f || (a.f == b.f && a.g > b.g);
    }
    void sift_up(NodeRecord *nodes, size_t i, Entry e);
    std::vector<Entry> heap_;
};

// The open list on 4-connected maps, where every cost and the Manhattan
// heuristic are integers, so f is too: a bucket of cells per f value,
// circular over the span f can grow by in one step (the costliest edge,
// twice: the heuristic may drop by as much as the cost). O(1) push and pop;
// within a bucket the newest cell, usually the deepest, comes first, which
// is what the heap's tie-break on larger g does. Improved cells are pushed
// again; the stale entry is skipped once the cell is closed.
class BucketQueue {
public:
    // Empties the queue for a search whose f starts at f and grows by at
    // most span per step.
    void start(int64_t f, int64_t span) {
        // What the last search left lies in buckets f_ .. top_.
        if (count_ > 0)
            for (int64_t k = f_; k <= top_ && k - f_ <= int64_t(mask_); ++k)
                buckets_[size_t(k) & mask_].clear();
        size_t n = 4;
        while (n < size_t(span) + 1) n *= 2;
        if (buckets_.size() < n) buckets_.resize(n);
        mask_ = buckets_.size() - 1;
        f_ = top_ = f;
        count_ = 0;
    }
    bool empty() const { return count_ == 0; }
    void push(int64_t f, uint32_t cell) {
        buckets_[size_t(f) & mask_].push_back(cell);
        if (f > top_) top_ = f;
        ++count_;
    }
    uint32_t pop() {
        while (buckets_[size_t(f_) & mask_].empty()) ++f_;
        std::vector<uint32_t> &b = buckets_[size_t(f_) & mask_];
        const uint32_t cell = b.back();
        b.pop_back();
        --count_;
        return cell;
    }

private:
    std::vector<std::vector<uint32_t>> buckets_;
    size_t mask_ = 0;
    int64_t f_ = 0, top_ = 0; // the lowest f that may be non-empty, the highest pushed
    size_t count_ = 0;
};

struct SearchScratch {
    std::vector<NodeRecord> nodes;
    OpenList open;       // 8-connected maps
    BucketQueue buckets; // 4-connected maps
    uint32_t open_stamp = 0;
    uint32_t closed_stamp = 0;

    // Prepares for a search over `cells` cells: grows the array only when a
    // larger map comes along, otherwise just advances the stamps.
    void begin(size_t cells);

    // Whether reaching cell v at cost g would improve on what the search
    // has: v is neither closed nor open with g at most this.
    bool improves(uint32_t v, double g) const {
        const NodeRecord &r = nodes[v];
        return r.stamp != closed_stamp && (r.stamp != open_stamp || g < r.g);
    }

    // Records g and parent for cell v (improves(v, g) holds) and puts it on
    // the open list with priority g + h: the heap, or the buckets when f is
    // an integer (4-connected maps).
    template <bool kIntegerF>
    void update(uint32_t v, double g, double h, uint32_t parent) {
        NodeRecord &r = nodes[v];
        const bool was_open = r.stamp == open_stamp;
        r.g = g;
        r.parent = parent;
        r.stamp = open_stamp;
        if (kIntegerF) buckets.push(int64_t(g + h), v);
        else open.push(nodes.data(), was_open, g + h, g, v);
    }
};

struct SearchResult {
    std::vector<rsr_point> points;
    double cost = 0.0;
    uint64_t expanded = 0;
    uint64_t generated = 0;
    void clear() {
        points.clear();
        cost = 0.0;
        expanded = 0;
        generated = 0;
    }
};

// What a parent link stands for: a grid move or a macro edge inside one
// empty rectangle (any optimal walk will do), or a jump link, legal only
// walked forwards from the parent (lib/jps.hpp).
enum class PathLinks { kInsideRectangle, kJump };

// Fills result.points and result.cost from the parent links of a finished
// search, unpacking each link into grid steps.
void build_path(const Grid &grid, bool eight, uint32_t start, uint32_t goal,
                const SearchScratch &scratch, SearchResult &result,
                PathLinks links = PathLinks::kInsideRectangle);

template <bool kIntegerF, class Expand>
rsr_status best_first(const Grid &grid, uint32_t start, uint32_t goal, int64_t max_step,
                      SearchScratch &scratch, SearchResult &result, Expand &expand,
                      PathLinks links) {
    constexpr bool eight = !kIntegerF;
    scratch.begin(grid.cells());
    NodeRecord *nodes = scratch.nodes.data();
    const int32_t gx = grid.x_of(goal), gy = grid.y_of(goal);
    uint64_t expanded = 0, generated = 1;
    uint32_t u = start;
    auto relax = [&](uint32_t v, int32_t vx, int32_t vy, double g) {
        if (!scratch.improves(v, g)) return;
        scratch.update<kIntegerF>(v, g, grid_distance(vx - gx, vy - gy, eight), u);
        ++generated;
    };
    const double h0 = grid_distance(grid.x_of(start) - gx, grid.y_of(start) - gy, eight);
    if (kIntegerF) scratch.buckets.start(int64_t(h0), 2 * max_step);
    scratch.update<kIntegerF>(start, 0.0, h0, start);
    rsr_status status = RSR_ERR_NO_PATH;
    while (kIntegerF ? !scratch.buckets.empty() : !scratch.open.empty()) {
        u = kIntegerF ? scratch.buckets.pop() : scratch.open.pop(nodes);
        if (nodes[u].stamp == scratch.closed_stamp) continue; // a stale bucket entry
        nodes[u].stamp = scratch.closed_stamp;
        ++expanded;
        if (u == goal) {
            status = RSR_OK;
            break;
        }
        expand(u, grid.x_of(u), grid.y_of(u), nodes[u].g, relax);
    }
    result.expanded = expanded;
    result.generated = generated;
    if (status == RSR_OK) build_path(grid, eight, start, goal, scratch, result, links);
    return status;
}

// The A* loop both searches share: pops the best open cell, stops at the
// goal (filling result), and otherwise calls expand(u, ux, uy, g, relax),
// which generates successors through relax(v, vx, vy, g_v). The heuristic
// is computed only for a move that improves on what is known: most do not.
// On 4-connected maps (integer f) the open list is the bucket queue;
// max_step bounds any one edge's cost there.
template <class Expand>
rsr_status best_first_search(const Grid &grid, bool eight, uint32_t start, uint32_t goal,
                             int64_t max_step, SearchScratch &scratch, SearchResult &result,
                             Expand &&expand,
                             PathLinks links = PathLinks::kInsideRectangle) {
    return eight ? best_first<false>(grid, start, goal, 0, scratch, result, expand, links)
                 : best_first<true>(grid, start, goal, max_step, scratch, result, expand, links);
}

// Both searches assume validated, free, distinct start and goal cells
// (padded indices) and return RSR_OK or RSR_ERR_NO_PATH.
rsr_status astar_search(const Grid &grid, bool eight, uint32_t start, uint32_t goal,
                        SearchScratch &scratch, SearchResult &result);

struct RsrSearchOptions {
    bool online_pruning;
};
rsr_status rsr_search(const Grid &grid, const Decomposition &dec, bool eight,
                      RsrSearchOptions options, uint32_t start, uint32_t goal,
                      SearchScratch &scratch, SearchResult &result);

// Appends the cells of a straight-line-optimal walk from a to b that stays
// inside their bounding box (diagonal steps first on 8-connected maps),
// excluding a, including b.
void append_walk(const Grid &grid, bool eight, uint32_t a, uint32_t b,
                 std::vector<rsr_point> &points);

} // namespace rsr
