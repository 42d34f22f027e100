// SPDX-License-Identifier: MIT
// The block tree of the rectangle graph: which rectangles a shortest path
// between two cells can cross. Rectangles are the graph's vertices, and two
// are joined when a legal move leads from one into the other (straight
// moves are enough: lib/blocks.cpp says why). A shortest
// path crosses each rectangle in one stretch (doc/design.md, "Pruning by
// the block tree"), so the rectangles it crosses are a simple path of the
// graph, and a simple path between two vertices stays inside the blocks
// (biconnected components) on the block tree's path between them. A jump
// search prunes every node outside: dead-end rooms and side branches.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "bitgrid.hpp"
#include "decomposition.hpp"
#include "grid.hpp"

namespace rsr {

class BlockTree {
public:
    // From a decomposition current with grid: O(cells on the rectangles'
    // perimeters + rectangles).
    void build(const Grid &grid, const Decomposition &dec);
    bool built() const { return built_; }
    // Forgets the tree (an update made it stale), memory and all.
    void clear() noexcept;
    size_t memory_bytes() const {
        return (node_of_.capacity() + up_.capacity() + end_.capacity()) * sizeof(uint32_t);
    }

    // The part of the tree between the nodes of two rectangles: the tree
    // path from u to w, and lca their lowest common ancestor. `all` when
    // the two are not in one tree (nothing is pruned).
    struct Corridor {
        uint32_t u = 0, w = 0, lca = 0;
        bool all = true;
    };
    Corridor corridor(int32_t from_rect, int32_t to_rect) const;
    // Whether rectangle `rect` can hold a cell of a shortest path between
    // the corridor's two ends.
    bool allowed(const Corridor &c, int32_t rect) const {
        if (c.all) return true;
        const uint32_t x = node_of_[size_t(rect)];
        if (x == c.u || x == c.w || on_path(c, x)) return true; // the ends' own first: most nodes
        // A cut rectangle is also in its parent block and in its child
        // blocks: allowed when the path crosses one of them. A child block
        // on the path with x off it is the path's top, the lca.
        return cut(x) && (on_path(c, parent(x)) || parent(c.lca) == x);
    }

private:
    // Nodes are numbered in preorder, so a subtree is a range.
    bool ancestor(uint32_t a, uint32_t b) const { return a <= b && b < end_[a]; }
    static constexpr uint32_t kCut = uint32_t(1) << 31;
    uint32_t parent(uint32_t x) const { return up_[x] & ~kCut; }
    bool cut(uint32_t x) const { return (up_[x] & kCut) != 0; }
    bool on_path(const Corridor &c, uint32_t x) const {
        return (ancestor(x, c.u) || ancestor(x, c.w)) && ancestor(c.lca, x);
    }
    std::vector<uint32_t> node_of_; // by rectangle id: its block, or its own node if it is a cut
    // By node: the parent (a root its own), with kCut set for a cut
    // rectangle's node (not a block); one past the last node of its subtree.
    std::vector<uint32_t> up_, end_;
    bool built_ = false; // a map without free cells has a tree of no node
};

} // namespace rsr
