// SPDX-License-Identifier: MIT
// Per-query state, owned by an rsr_path (or a batch worker) and reused
// across queries: the search records and open lists, and the answer.
#pragma once

#include <cstdint>
#include <vector>

#include "open_list.hpp"
#include "rsr.h"

namespace rsr {

struct SearchScratch {
    std::vector<NodeRecord> nodes;
    OpenList open;       // 8-connected maps
    BucketQueue buckets; // 4-connected maps
    uint32_t open_stamp = 0;
    uint32_t closed_stamp = 0;
    // The best-first loop's own state, so that a search can stop after a
    // number of expansions and resume later (lib/best_first.hpp).
    uint32_t start = 0, goal = 0;
    uint64_t expanded = 0, generated = 0;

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

// A query's answer. On failure the points are empty; the counters say what
// the search did.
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

} // namespace rsr
