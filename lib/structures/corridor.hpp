// SPDX-License-Identifier: MIT
// A query's corridor through the block tree (lib/structures/blocks.hpp), and the lower
// bound on the distance to the goal that its waypoints give: the cut
// rectangles every walk from the start to the goal crosses, in order.
// doc/design.md, "The corridor's bound", has why the bound is admissible
// and consistent.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "base/geometry.hpp"
#include "base/grid.hpp"

namespace rsr {

// The part of the block tree between the nodes of two rectangles: the tree
// path from u to w, and lca their lowest common ancestor. `all` when the
// two are not in one tree (nothing is pruned). `above`: the set above the
// lca when the lca hangs from a cut there, whose rectangle is then in the
// lca's block (else UINT32_MAX).
struct Corridor {
    uint32_t u = 0, w = 0, lca = 0, above = UINT32_MAX;
    bool all = true;
};

// The waypoints of a corridor and, for each stretch between two of them
// (a segment: segment s has passed waypoints 1..s), the distance still to
// go from a cell there, bounded below one axis at a time.
//
// Along one axis, a walk from coordinate v that must pass the waypoints'
// intervals s + 1..k in turn, then reach the goal's coordinate, moves at
// least cost + (its distance from [lo, hi]) (the intervals are folded from
// the goal backwards, each fold O(1): BlockTree::waypoints). The two axes'
// bounds lx and ly hold together, and a move of (dx, dy) costs at least
// max(|dx| + (sqrt 2 - 1) |dy|, (sqrt 2 - 1) |dx| + |dy|) on 8-connected
// maps and |dx| + |dy| on 4-connected ones, so the walk costs at least the
// grid distance of (lx, ly): the octile heuristic when there is no
// waypoint, and up to several times it down a corridor that winds.
struct CorridorBound {
    // A corridor with more waypoints has none: a maze's corridor is its
    // path, pruning leaves nothing for the bound to steer, and the fold
    // and the lookups cost (doc/design.md, the corridor bound).
    static constexpr size_t kMost = 128;
    struct Axis {
        int32_t cost, lo, hi;
        [[gnu::always_inline]] int32_t at(int32_t v) const {
            const int32_t out = v < lo ? lo - v : v > hi ? v - hi : 0;
            return cost + out;
        }
    };
    // What a search reads of it, by value: the search writes its records
    // beside the bound in its scratch, and through a reference the compiler
    // would read the bound again after every write.
    struct View {
        Corridor ends;
        const uint32_t *nodes;
        size_t near, count;
        const Axis *x, *y;
        // The bound from map cell (cx, cy) in segment s.
        [[gnu::always_inline]] double from(size_t s, int32_t cx, int32_t cy, bool eight) const {
            return grid_distance(x[s].at(cx), y[s].at(cy), eight);
        }
    };
    View view() const { return {ends, nodes.data(), near, nodes.size(), x.data(), y.data()}; }

    Corridor ends;
    // The waypoints' tree nodes: the first `near` on the way up from u to
    // the lca (preorder numbers falling), the rest on the way down to w
    // (rising), which is how BlockTree::segment finds a node's segment.
    std::vector<uint32_t> nodes;
    std::vector<int32_t> rects; // the waypoints' rectangles, in order
    size_t near = 0;
    std::vector<Axis> x, y; // by segment, 0..waypoints

    size_t waypoints() const { return nodes.size(); }
    size_t memory_bytes() const {
        return nodes.capacity() * sizeof(uint32_t) + rects.capacity() * sizeof(int32_t) +
               (x.capacity() + y.capacity()) * sizeof(Axis);
    }
};

} // namespace rsr
