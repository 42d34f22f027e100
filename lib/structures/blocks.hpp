// SPDX-License-Identifier: MIT
// The block tree of the rectangle graph: which rectangles a shortest path
// between two cells can cross. Rectangles are the graph's vertices, and two
// are joined when a legal move leads from one into the other (straight
// moves are enough: lib/structures/blocks.cpp says why). A shortest
// path crosses each rectangle in one stretch (doc/design.md, "Pruning by
// the block tree"), so the rectangles it crosses are a simple path of the
// graph, and a simple path between two vertices stays inside the blocks
// (biconnected components) on the block tree's path between them. A jump
// search prunes every node outside: dead-end rooms and side branches.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "base/bitgrid.hpp"
#include "structures/corridor.hpp"
#include "structures/decomposition.hpp"
#include "base/grid.hpp"

namespace rsr {

class BlockTreeBuild;

class BlockTree {
    friend class BlockTreeBuild;

public:
    // From a decomposition current with grid: O(cells on the rectangles'
    // perimeters + rectangles). A BlockTreeBuild run to its end.
    void build(const Grid &grid, const Decomposition &dec);
    bool built() const { return built_; }
    // The same tree, node for node, its waypoints too when `waypoints`
    // (what tests compare).
    bool same_as(const BlockTree &o, bool waypoints = true) const {
        return built_ == o.built_ && repaired_ == o.repaired_ && node_of_ == o.node_of_ &&
               up_ == o.up_ && end_ == o.end_ && (!waypoints || cut_rect_ == o.cut_rect_);
    }
    // Forgets the tree, memory and all.
    void clear() noexcept;
    size_t memory_bytes() const {
        return (node_of_.capacity() + up_.capacity() + end_.capacity() + cut_rect_.capacity()) *
               sizeof(uint32_t);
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
    // Whether a repair changed the tree since it was built (or cleared it):
    // then it prunes less than a fresh build would, and rsr_map_maintain
    // builds it again.
    bool repaired() const { return repaired_; }
    // Logs of at most this many changes are matched pair by pair, longer
    // ones sorted. (A field so that tests can force either way.)
    size_t scan_limit = 48;
    // Whether waypoints() finds waypoints, for the pruned search to steer
    // by their bound: the probes of rsr_preprocess keep it where it saves
    // expansions and time (rsr::fastest_algorithm); on a maze the pruning
    // leaves only the path, and the bound only costs. Off, the tree lets go of
    // the cuts' rectangles (4 bytes a node: a maze's tree has about twice
    // as many nodes as the maze rectangles), and only a build brings them
    // back.
    bool steering() const { return !cut_rect_.empty(); }
    void stop_steering() noexcept { std::vector<uint32_t>().swap(cut_rect_); }

    // The corridor (lib/structures/corridor.hpp) between the nodes of two rectangles.
    Corridor corridor(int32_t from_rect, int32_t to_rect) const;
    // Whether rectangle `rect` can hold a cell of a shortest path between
    // the corridor's two ends.
    bool allowed(const Corridor &c, int32_t rect) const {
        if (c.all) return true;
        const uint32_t x = find(node_of_[size_t(rect)]);
        return placed(c, x) != kNone;
    }
    // The corridor between two rectangles, its waypoints and their bound
    // into b, for a walk to the goal at map cell (gx, gy) (b.ends, nodes,
    // rects, near, x, y): the waypoints are the cuts on the corridor's path
    // strictly between its ends whose node is still one rectangle of dec.
    // Every walk between the ends crosses each, in order. More than
    // CorridorBound::kMost of them, not steering, or steer false (the
    // probes' unsteered run): none.
    void waypoints(int32_t from_rect, int32_t to_rect, const Decomposition &dec, int32_t gx,
                   int32_t gy, CorridorBound &b, bool steer = true) const;
    // The segment of b (a view of a bound waypoints filled) that rectangle
    // `rect` lies in: how many waypoints a walk from the corridor's first
    // end to it must cross; -1 when allowed() is false. Searched from hint,
    // the last answer's place, and left there: a search asks about nodes
    // near each other along its corridor, so a long corridor costs a step
    // or two, not a binary search.
    [[gnu::always_inline]] int32_t segment(const CorridorBound::View &b, int32_t rect,
                                           size_t &hint) const {
        const Corridor &c = b.ends;
        if (c.all) return 0;
        const uint32_t x = find(node_of_[size_t(rect)]);
        if (x == c.u) return 0; // the ends' own first: most nodes
        if (x == c.w) return int32_t(b.count);
        const uint32_t at = placed(c, x);
        if (at == kNone) return -1;
        // Up from u the numbers fall, down to w they rise: count the
        // waypoints at or below at's place on its side.
        if (ancestor(at, c.u))
            hint = partition_from(b.nodes, 0, b.near, hint, [at](uint32_t v) { return v >= at; });
        else
            hint = partition_from(b.nodes, b.near, b.count, hint,
                                  [at](uint32_t v) { return v <= at; });
        return int32_t(hint);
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
    // For the top x of a set: the set on the corridor's path whose blocks
    // hold x's rectangles (x itself when on the path), or kNone when no
    // shortest path between the ends crosses x. A cut rectangle is also in
    // its parent block and in its child blocks: allowed when the path
    // crosses one of them. A child block on the path with x off it is the
    // path's top, the lca. A merged set counts as its top for the first
    // (the rest of it lies in its own blocks and its children's) and whole
    // for the second (the cut above the lca may be any of its members).
    uint32_t placed(const Corridor &c, uint32_t x) const {
        if (x == c.u || x == c.w || on_path(c, x)) return x;
        if (up_[x] & kCut) {
            const uint32_t p = find(parent(x));
            if (on_path(c, p)) return p;
        }
        return x == c.above ? c.lca : uint32_t(kNone);
    }
    // Repair's steps: the set of x's top, shortening the way there; the
    // tops of a and b's sets joined with every set between them (or a
    // whole smaller tree joined to the other), its top returned.
    uint32_t find_and_shorten(uint32_t x) noexcept;
    // The first i in [lo, hi) where keep(n[i]) is false (keep holds on a
    // prefix), searched outwards from hint in doubling steps, then halving.
    template <class Keep>
    static size_t partition_from(const uint32_t *n, size_t lo, size_t hi, size_t hint, Keep keep) {
        hint = hint < lo ? lo : hint > hi ? hi : hint;
        size_t a, b, step = 1; // the answer lies in [a, b]
        if (hint < hi && keep(n[hint])) {
            a = hint + 1;
            while (a + step - 1 < hi && keep(n[a + step - 1])) a += step, step *= 2;
            b = a + step - 1 < hi ? a + step - 1 : hi;
        } else {
            b = hint;
            while (b >= lo + step && !keep(n[b - step])) b -= step, step *= 2;
            a = b >= lo + step ? b - step + 1 : lo;
        }
        while (a < b) {
            const size_t mid = a + (b - a) / 2;
            if (keep(n[mid])) a = mid + 1;
            else b = mid;
        }
        return a;
    }
    // corridor()'s walk from the first rectangle's node up to the lca,
    // visit(x) called on each node strictly between the two on the way.
    template <class Visit>
    Corridor walk_up(int32_t from_rect, int32_t to_rect, Visit &&visit) const;
    // The waypoints' intervals folded from the goal backwards.
    static void fold(const RectTable &rects, int32_t gx, int32_t gy, CorridorBound &b);
    uint32_t join(uint32_t a, uint32_t b) noexcept;
    std::vector<uint32_t> node_of_; // by rectangle id: its block, or its own node if it is a cut
    // By node: the parent (a root its own) or, with kAlias, a node of its
    // set nearer the top, with kCut as above; one past the last
    // node of its subtree.
    std::vector<uint32_t> up_, end_;
    // By node: a cut's rectangle while the node's set is that one
    // rectangle (a waypoint), else kNone.
    std::vector<uint32_t> cut_rect_;
    bool built_ = false; // a map without free cells has a tree of no node
    bool repaired_ = false;
};

// A block tree built a step at a time (rsr_map_maintain), from a
// decomposition that stays as it is until the build is done (an update
// calls restart()). Each step does a bounded amount of counted work: a
// rectangle's perimeter cell 8 units, a step of Tarjan's walk or of the
// numbering's 4, a rectangle, a node or an element of an array filled 1;
// what it builds does not depend on how the work is cut.
class BlockTreeBuild {
public:
    // Goes on for about `units` of work (at most `units` plus a constant),
    // taking what it did off `units`; true once the tree is built, then
    // take() it. May throw std::bad_alloc (then restart()).
    bool step(const Grid &grid, const Decomposition &dec, size_t &units);
    // The tree built (after step returned true); the build's arrays freed.
    BlockTree take();
    // Back to the start, keeping the arrays' memory.
    void restart() noexcept { phase_ = 0; }
    bool started() const { return phase_ != 0; }
    size_t memory_bytes() const;

private:
    int phase_ = 0;
    size_t n_ = 0, i_ = 0, pos_ = 0, bound_ = 0, nodes_ = 0, blocks_ = 0, b_ = 0, max_size_ = 0;
    uint32_t timer_ = 0, root_ = 0, number_ = 0, at_ = 0;
    bool in_root_ = false, children_ = false;
    // The rectangle graph (compressed rows, neighbours in the order the
    // perimeters meet them) and Tarjan's state.
    std::vector<uint32_t> mark_, first_, to_;
    std::vector<uint32_t> disc_, low_, next_, parent_, call_, stack_, block_first_, members_;
    // Blocks and cuts; the forest's adjacency; its roots by block size.
    std::vector<uint32_t> count_, node_, tfirst_, tpos_, tto_, by_size_, roots_;
    std::vector<uint32_t> order_, up_, walk_, cursor_;
    BlockTree out_;
};

} // namespace rsr
