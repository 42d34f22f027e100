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
    // Forgets the tree, memory and all.
    void clear() noexcept;
    size_t memory_bytes() const {
        return (node_of_.capacity() + up_.capacity() + end_.capacity()) * sizeof(uint32_t);
    }

    // Repairing the tree after the decomposition's repair, in two halves
    // like the map's update: prepare_repair reserves (it may throw), then
    // repair never allocates. The log lists what the decomposition's repair
    // created, reshaped or retired, and the rectangles beside each cell the
    // update frees; repair uses its working room. The repaired tree is coarser
    // than a fresh build (some blocks merged), never wrong: doc/design.md,
    // "Pruning by the block tree", has the argument. Without room (the
    // change log overflowed) the tree is cleared instead, and a query pruned
    // by it answers as JPS+ until rsr_preprocess.
    void prepare_repair(size_t rect_slots);
    void repair(const Decomposition &dec, ChangeLog &log) noexcept;
    // Logs of at most this many changes are matched pair by pair, longer
    // ones sorted. (A field so that tests can force either way.)
    size_t scan_limit = 48;

    // The part of the tree between the nodes of two rectangles: the tree
    // path from u to w, and lca their lowest common ancestor. `all` when
    // the two are not in one tree (nothing is pruned). `above`: the set
    // above the lca when the lca hangs from a cut there, whose rectangle is
    // then in the lca's block (else kNone).
    struct Corridor {
        uint32_t u = 0, w = 0, lca = 0, above = kNone;
        bool all = true;
    };
    Corridor corridor(int32_t from_rect, int32_t to_rect) const;
    // Whether rectangle `rect` can hold a cell of a shortest path between
    // the corridor's two ends.
    bool allowed(const Corridor &c, int32_t rect) const {
        if (c.all) return true;
        const uint32_t x = find(node_of_[size_t(rect)]);
        if (x == c.u || x == c.w || on_path(c, x)) return true; // the ends' own first: most nodes
        // A cut rectangle is also in its parent block and in its child
        // blocks: allowed when the path crosses one of them. A child block
        // on the path with x off it is the path's top, the lca. A merged
        // set counts as its top for the first (the rest of it lies in its
        // own blocks and its children's) and whole for the second (the
        // cut above the lca may be any of its members).
        return ((up_[x] & kCut) && on_path(c, find(parent(x)))) || x == c.above;
    }

private:
    // Nodes are numbered in preorder, so a subtree is a range. A repair
    // merges nodes: each merged set is a connected part of the tree, named
    // by its top node, and every other member points (kAlias) towards it.
    // The sets form the tree with each set contracted, and since a set's
    // top is its highest node, one set lies above another exactly when its
    // top is an ancestor of the other's: the preorder test still holds on
    // tops.
    // (An enum: constants that never become objects, so never symbols.)
    enum : uint32_t {
        kCut = uint32_t(1) << 31,   // a cut rectangle's node (not a block)
        kAlias = uint32_t(1) << 30, // merged: the rest points upwards
        kIndex = kAlias - 1,
        kNone = UINT32_MAX, // an unused rectangle id's node; no node
    };
    bool ancestor(uint32_t a, uint32_t b) const { return a <= b && b < end_[a]; }
    uint32_t parent(uint32_t x) const { return up_[x] & kIndex; }
    // The top of x's set.
    uint32_t find(uint32_t x) const {
        while (up_[x] & kAlias) x = up_[x] & kIndex;
        return x;
    }
    bool on_path(const Corridor &c, uint32_t x) const {
        return (ancestor(x, c.u) || ancestor(x, c.w)) && ancestor(c.lca, x);
    }
    // Repair's steps: the set of x's top, shortening the way there; the
    // tops of a and b's sets joined with every set between them (or a
    // whole smaller tree joined to the other), its top returned.
    uint32_t find_and_shorten(uint32_t x) noexcept;
    uint32_t join(uint32_t a, uint32_t b) noexcept;
    std::vector<uint32_t> node_of_; // by rectangle id: its block, or its own node if it is a cut
    // By node: the parent (a root its own) or, with kAlias, a node of its
    // set nearer the top, with kCut as above; one past the last
    // node of its subtree.
    std::vector<uint32_t> up_, end_;
    bool built_ = false; // a map without free cells has a tree of no node
};

} // namespace rsr
