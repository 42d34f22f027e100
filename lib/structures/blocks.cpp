// SPDX-License-Identifier: MIT
#include "structures/blocks.hpp"

#include <algorithm>

#include "structures/retained.hpp"

namespace rsr {

namespace {

// Adjacency lists by vertex (compressed rows): neighbours of v are
// to[first[v]] .. to[first[v + 1] - 1].
struct Adjacency {
    std::vector<uint32_t> first, to;
    void from_pairs(size_t vertices, std::vector<uint64_t> &pairs) {
        std::sort(pairs.begin(), pairs.end());
        pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
        first.assign(vertices + 1, 0);
        for (uint64_t p : pairs) ++first[size_t(p >> 32) + 1];
        for (size_t v = 0; v < vertices; ++v) first[v + 1] += first[v];
        to.resize(pairs.size());
        for (size_t i = 0; i < pairs.size(); ++i) to[i] = uint32_t(pairs[i]);
    }
};

// Both directions of every pair of rectangles a straight move joins, found
// from the moves out of each rectangle's perimeter cells (a cell beside
// another rectangle is on its perimeter, where its label is exact). The
// diagonal moves add no edge that changes a block: a diagonal from p in A
// to q in B passes two free cells, whose rectangles C and D differ (one
// rectangle holding both would hold p and q) and each join A and B by
// straight moves, so A, C, B, D is a cycle and A and B share a block
// already.
void rectangle_edges(const Grid &grid, const Decomposition &dec, std::vector<uint64_t> &pairs) {
    for (size_t id = 0; id < dec.rects.size(); ++id) {
        const Rect r = dec.rects[id];
        if (!r.live()) continue;
        auto cell = [&](int32_t x, int32_t y) {
            const uint8_t out = moves_out<false>(grid, grid.index(x, y), x, y, r);
            for (int m = 0; m < 4; ++m)
                if ((out >> m) & 1) {
                    const int32_t other = dec.owner(grid, x + kMoveDx[m], y + kMoveDy[m]);
                    pairs.push_back(uint64_t(id) << 32 | uint32_t(other));
                }
        };
        for (int32_t x = r.x0; x <= r.x1; ++x) {
            cell(x, r.y0);
            if (r.y1 != r.y0) cell(x, r.y1);
        }
        for (int32_t y = r.y0 + 1; y < r.y1; ++y) {
            cell(r.x0, y);
            if (r.x1 != r.x0) cell(r.x1, y);
        }
    }
}

} // namespace

void BlockTree::clear() noexcept {
    // The memory too: a stale tree is of no use until the next build.
    std::vector<uint32_t>().swap(node_of_);
    std::vector<uint32_t>().swap(up_);
    std::vector<uint32_t>().swap(end_);
    std::vector<uint32_t>().swap(cut_rect_);
    built_ = false;
}

void BlockTree::build(const Grid &grid, const Decomposition &dec) {
    clear();
    const size_t n = dec.rects.size();
    Adjacency graph;
    {
        std::vector<uint64_t> pairs;
        rectangle_edges(grid, dec, pairs);
        graph.from_pairs(n, pairs);
    }
    // Biconnected components (Tarjan), iteratively: each block's vertices
    // in a row of `members`.
    std::vector<uint32_t> disc(n, 0), low(n, 0), next(n, 0), parent(n, 0);
    std::vector<uint32_t> call, stack, block_first{0}, members;
    uint32_t timer = 0;
    for (uint32_t root = 0; root < n; ++root) {
        if (disc[root] || !dec.rects[root].live()) continue;
        disc[root] = low[root] = ++timer;
        next[root] = graph.first[root];
        call.push_back(root);
        stack.push_back(root);
        bool children = false;
        while (!call.empty()) {
            const uint32_t v = call.back();
            if (next[v] < graph.first[v + 1]) {
                const uint32_t w = graph.to[next[v]++];
                if (!disc[w]) {
                    disc[w] = low[w] = ++timer;
                    parent[w] = v;
                    next[w] = graph.first[w];
                    call.push_back(w);
                    stack.push_back(w);
                } else if (w != parent[v] || v == root) {
                    low[v] = std::min(low[v], disc[w]);
                }
                continue;
            }
            call.pop_back();
            if (call.empty()) break;
            const uint32_t u = call.back();
            low[u] = std::min(low[u], low[v]);
            if (low[v] >= disc[u]) { // u separates v's subtree: a block
                if (u == root) children = true;
                uint32_t x;
                do {
                    x = stack.back();
                    stack.pop_back();
                    members.push_back(x);
                } while (x != v);
                members.push_back(u);
                block_first.push_back(uint32_t(members.size()));
            }
        }
        stack.pop_back(); // the root
        if (!children) { // alone: a block of its own
            members.push_back(root);
            block_first.push_back(uint32_t(members.size()));
        }
    }
    const size_t blocks = block_first.size() - 1;
    // A rectangle in two blocks or more is a cut: a node of its own,
    // joined to each of its blocks. Nodes: the blocks, then the cuts.
    std::vector<uint32_t> count(n, 0), node(n, UINT32_MAX);
    for (uint32_t x : members) ++count[x];
    size_t nodes = blocks;
    for (size_t v = 0; v < n; ++v)
        if (count[v] > 1) node[v] = uint32_t(nodes++);
    if (nodes > kIndex) return; // beyond any map's limits: no tree, nothing pruned
    std::vector<uint64_t> tree_pairs;
    for (size_t b = 0; b < blocks; ++b)
        for (uint32_t i = block_first[b]; i < block_first[b + 1]; ++i) {
            const uint32_t x = members[i];
            if (count[x] > 1) {
                tree_pairs.push_back(uint64_t(b) << 32 | node[x]);
                tree_pairs.push_back(uint64_t(node[x]) << 32 | b);
            } else {
                node[x] = uint32_t(b);
            }
        }
    Adjacency tree;
    tree.from_pairs(nodes, tree_pairs);
    // Number the forest's nodes in preorder (each subtree a range), each
    // tree from its largest block: usually the map's core, so that the
    // walk from a query's rectangle up to the corridor's top is short.
    std::vector<uint32_t> roots(blocks);
    for (uint32_t b = 0; b < blocks; ++b) roots[b] = b;
    std::stable_sort(roots.begin(), roots.end(), [&](uint32_t a, uint32_t b) {
        return block_first[a + 1] - block_first[a] > block_first[b + 1] - block_first[b];
    });
    std::vector<uint32_t> order(nodes, UINT32_MAX), up(nodes, 0);
    up_.assign(nodes, 0);
    end_.assign(nodes, 0);
    uint32_t number = 0;
    std::vector<uint32_t> walk, cursor; // the walk down, each node's next edge
    for (uint32_t root : roots) {
        if (order[root] != UINT32_MAX) continue;
        order[root] = number++;
        up[root] = root;
        walk.push_back(root);
        cursor.push_back(tree.first[root]);
        while (!walk.empty()) {
            const uint32_t v = walk.back();
            uint32_t &at = cursor.back();
            if (at < tree.first[v + 1]) {
                const uint32_t w = tree.to[at++];
                if (order[w] != UINT32_MAX) continue;
                order[w] = number++;
                up[w] = v;
                walk.push_back(w);
                cursor.push_back(tree.first[w]);
                continue;
            }
            end_[order[v]] = number;
            walk.pop_back();
            cursor.pop_back();
        }
    }
    for (uint32_t v = 0; v < nodes; ++v) up_[order[v]] = order[up[v]] | (v >= blocks ? uint32_t(kCut) : 0u);
    node_of_.assign(n, UINT32_MAX);
    cut_rect_.assign(nodes, kNone);
    for (size_t v = 0; v < n; ++v)
        if (node[v] != UINT32_MAX) {
            node_of_[v] = order[node[v]];
            if (count[v] > 1) cut_rect_[node_of_[v]] = uint32_t(v);
        }
    built_ = true;
    repaired_ = false;
}

template <class Visit>
Corridor BlockTree::walk_up(int32_t from_rect, int32_t to_rect, Visit &&visit) const {
    Corridor c;
    if (!built() || from_rect < 0 || to_rect < 0) return c;
    c.u = find(node_of_[size_t(from_rect)]);
    c.w = find(node_of_[size_t(to_rect)]);
    uint32_t x = c.u;
    while (!ancestor(x, c.w)) {
        if (x != c.u) visit(x);
        const uint32_t up = find(parent(x));
        if (up == x) return c; // different trees
        x = up;
    }
    c.lca = x;
    if (parent(x) != x && (up_[parent(x)] & kCut)) c.above = find(parent(x));
    c.all = false;
    return c;
}

Corridor BlockTree::corridor(int32_t from_rect, int32_t to_rect) const {
    return walk_up(from_rect, to_rect, [](uint32_t) {});
}

void BlockTree::waypoints(int32_t from_rect, int32_t to_rect, const Decomposition &dec,
                          int32_t gx, int32_t gy, CorridorBound &b, bool steer) const {
    b.nodes.clear();
    b.rects.clear();
    b.near = 0;
    if (!steer || !steering()) {
        b.ends = corridor(from_rect, to_rect);
    } else {
        // Every node strictly between the ends: a cut still one rectangle
        // is a waypoint.
        bool many = false;
        auto visit = [&](uint32_t x) {
            if (many || cut_rect_[x] == kNone) return;
            many = b.nodes.size() == CorridorBound::kMost;
            if (many) return;
            b.nodes.push_back(x);
            b.rects.push_back(int32_t(cut_rect_[x]));
        };
        b.ends = walk_up(from_rect, to_rect, visit);
        const uint32_t u = b.ends.u, w = b.ends.w, lca = b.ends.lca;
        if (!b.ends.all) {
            if (lca != u && lca != w) visit(lca);
            b.near = b.nodes.size();
            // Down to w in order: its side walked up, then reversed.
            if (w != lca)
                for (uint32_t y = find(parent(w)); y != lca && !many; y = find(parent(y))) visit(y);
            std::reverse(b.nodes.begin() + ptrdiff_t(b.near), b.nodes.end());
            std::reverse(b.rects.begin() + ptrdiff_t(b.near), b.rects.end());
        }
        if (many || b.ends.all) {
            b.nodes.clear();
            b.rects.clear();
            b.near = 0;
        }
    }
    fold(dec.rects, gx, gy, b);
}

void BlockTree::fold(const RectTable &rects, int32_t gx, int32_t gy, CorridorBound &b) {
    using Axis = CorridorBound::Axis;
    const size_t k = b.rects.size();
    std::vector<Axis> &x = b.x, &y = b.y;
    x.resize(k + 1);
    y.resize(k + 1);
    x[k] = {0, gx, gx};
    y[k] = {0, gy, gy};
    // From interval [first, last] onto a walk whose bound is cost + the
    // distance from [lo, hi]: where they overlap, the overlap; else the walk
    // goes to the interval's end nearer [lo, hi] and on from there.
    auto through = [](int32_t first, int32_t last, const Axis &next) {
        const int32_t lo = std::max(first, next.lo), hi = std::min(last, next.hi);
        if (lo <= hi) return Axis{next.cost, lo, hi};
        if (last < next.lo) return Axis{next.cost + (next.lo - last), last, last};
        return Axis{next.cost + (first - next.hi), first, first};
    };
    for (size_t s = k; s-- > 0;) {
        const Rect r = rects[size_t(b.rects[s])];
        x[s] = through(r.x0, r.x1, x[s + 1]);
        y[s] = through(r.y0, r.y1, y[s + 1]);
    }
}

void BlockTree::prepare_repair(size_t rect_slots) {
    if (!built_) return;
    node_of_.reserve(rect_slots);
    // Room for one more node (a rectangle with no neighbour is a tree of
    // its own), grown by a quarter so that a stream of updates does not
    // copy the arrays each time.
    if (up_.size() == up_.capacity()) up_.reserve(up_.size() + up_.size() / 4 + 8);
    if (end_.size() == end_.capacity()) end_.reserve(end_.size() + end_.size() / 4 + 8);
    if (steering() && cut_rect_.size() == cut_rect_.capacity())
        cut_rect_.reserve(cut_rect_.size() + cut_rect_.size() / 4 + 8);
}

uint32_t BlockTree::find_and_shorten(uint32_t x) noexcept {
    uint32_t top = x;
    while (up_[top] & kAlias) top = up_[top] & kIndex;
    while (up_[x] & kAlias) { // every member on the way points at the top
        const uint32_t next = up_[x] & kIndex;
        up_[x] = (up_[x] & kCut) | kAlias | top;
        x = next;
    }
    return top;
}

uint32_t BlockTree::join(uint32_t a, uint32_t b) noexcept {
    if (a == b) return a;
    auto absorb = [&](uint32_t x, uint32_t into) { up_[x] = (up_[x] & kCut) | kAlias | into; };
    uint32_t top = a;
    while (!ancestor(top, b)) {
        const uint32_t up = find_and_shorten(parent(top));
        if (up == top) {
            // Two trees: the smaller joins the other's set whole (its
            // nodes are a range), which is coarser than a path and as sound.
            uint32_t other = b;
            for (uint32_t p; (p = find_and_shorten(parent(other))) != other;) other = p;
            const bool keep_a = end_[top] - top >= end_[other] - other;
            const uint32_t root = keep_a ? other : top, into = keep_a ? a : b;
            for (uint32_t v = root; v < end_[root]; ++v) absorb(v, into);
            return into;
        }
        top = up;
    }
    for (uint32_t x : {a, b})
        while (x != top) {
            const uint32_t next = find_and_shorten(parent(x));
            absorb(x, top);
            x = next;
        }
    return top;
}

void BlockTree::repair(const Decomposition &dec, ChangeLog &log) noexcept {
    if (!built_) return;
    repaired_ = true;
    if (log.overflow || dec.rects.size() > node_of_.capacity()) {
        clear();
        return;
    }
    // Reads first, while node_of_ still holds the nodes from before the
    // update; writes last.
    using Change = ChangeLog::Change;
    const size_t slots = node_of_.size();
    std::vector<Change> &changes = log.changes, &before = log.before, &now = log.now;
    // A repair changes a handful of rectangles, so small logs are scanned
    // pair by pair (cheaper than sorting them); large ones are sorted.
    const bool scan = changes.size() <= scan_limit;
    if (!scan)
        std::sort(changes.begin(), changes.end(), [](const Change &a, const Change &b) {
            return (uint64_t(uint32_t(a.id)) << 32 | a.order) <
                   (uint64_t(uint32_t(b.id)) << 32 | b.order);
        });
    before.clear();
    now.clear();
    for (size_t i = 0; i < changes.size(); ++i) {
        const int32_t id = changes[i].id;
        bool seen = false; // the id's first change only
        if (scan)
            for (size_t j = 0; j < i && !seen; ++j) seen = changes[j].id == id;
        else
            seen = i > 0 && changes[i - 1].id == id;
        if (seen) continue;
        // An id's first change tells what it held before the update: a
        // rectangle (reshaped or retired), or nothing (created).
        if (changes[i].was.live() && size_t(id) < slots) {
            before.push_back(changes[i]);
            before.back().node = node_of_[size_t(id)];
        }
        if (dec.rects[size_t(id)].live()) now.push_back(Change{id, 0, dec.rects[size_t(id)], kNone});
    }
    // A rectangle covered again exactly as before (a re-cover rebuilds
    // every rectangle near the change, most of them unchanged) keeps its
    // node: it is no change at all. Bounds as one number (a side is at most
    // 65536 cells: 16 bits a coordinate).
    auto bounds = [](const Rect &r) {
        return uint64_t(uint16_t(r.x0)) << 48 | uint64_t(uint16_t(r.y0)) << 32 |
               uint64_t(uint16_t(r.x1)) << 16 | uint64_t(uint16_t(r.y1));
    };
    auto by_bounds = [&](const Change &a, const Change &b) { return bounds(a.was) < bounds(b.was); };
    if (!scan) std::sort(before.begin(), before.end(), by_bounds);
    constexpr uint32_t kTaken = UINT32_MAX;
    for (Change &r : now) {
        const uint64_t key = bounds(r.was);
        auto it = scan ? before.begin() : std::lower_bound(before.begin(), before.end(), r, by_bounds);
        for (; it != before.end(); ++it) {
            if (bounds(it->was) == key && it->order != kTaken) break;
            if (!scan && bounds(it->was) != key) {
                it = before.end();
                break;
            }
        }
        if (it != before.end()) {
            it->order = kTaken;
            r.node = it->node;
            // The same rectangle under a new id: still the cut's waypoint.
            if (steering() && cut_rect_[r.node] == uint32_t(it->id))
                cut_rect_[r.node] = uint32_t(r.id);
        }
    }
    // The rest, new or reshaped, first; in groups of rectangles that touch
    // (a union-find in `order`), each group to get one label.
    const size_t fresh = size_t(
        std::partition(now.begin(), now.end(), [](const Change &r) { return r.node == kNone; }) -
        now.begin());
    auto group = [&](uint32_t i) {
        while (now[i].order != i) i = now[i].order = now[now[i].order].order;
        return i;
    };
    for (size_t i = 0; i < fresh; ++i) now[i].order = uint32_t(i);
    // Pairs of rectangles: few, as a repair is local; a larger one is one group.
    constexpr size_t kPairwise = 64;
    auto touch = [](const Rect &a, const Rect &b) {
        const bool rows = a.y0 <= b.y1 && b.y0 <= a.y1, columns = a.x0 <= b.x1 && b.x0 <= a.x1;
        return (rows && (a.x1 + 1 == b.x0 || b.x1 + 1 == a.x0)) ||
               (columns && (a.y1 + 1 == b.y0 || b.y1 + 1 == a.y0));
    };
    for (size_t i = 1; i < fresh; ++i)
        if (fresh > kPairwise) {
            now[i].order = 0;
        } else {
            for (size_t j = 0; j < i; ++j)
                if (touch(now[i].was, now[j].was)) now[group(uint32_t(i))].order = group(uint32_t(j));
        }
    // Each group's label: the tree's path between the blocks of every
    // rectangle the update left as it was and that now touches the group,
    // merged. Such a rectangle touches it across a cell the update changed
    // (and shares a block with the changed rectangle that held the cell:
    // its block, or a cut's parent or child block) or across a freed cell
    // (its own node, from `beside`). doc/design.md, "Pruning by the block
    // tree", has why one node for the group is then sound.
    auto add = [&](uint32_t g, uint32_t x) {
        if (x == kNone) return;
        x = find_and_shorten(x);
        uint32_t &label = now[g].node;
        label = label == kNone ? x : join(find_and_shorten(label), x);
    };
    for (const Change &r : before) {
        if (r.order == kTaken || r.node == kNone) continue;
        const uint32_t x = r.node;
        bool first = true;
        for (size_t i = 0; i < fresh; ++i) {
            if (fresh <= kPairwise && !intersection(r.was, now[i].was).live()) continue;
            const uint32_t g = group(uint32_t(i));
            add(g, x);
            if (first && (up_[x] & kCut)) { // a cut is in its parent block and its children's
                if (!(up_[x] & kAlias)) add(g, parent(x)); // else its parent is in its set
                for (uint32_t child = x + 1; child < end_[x]; child = end_[child]) add(g, child);
            }
            first = false;
            if (fresh > kPairwise) break;
        }
    }
    for (const ChangeLog::Beside &b : log.beside) {
        if (b.id < 0 || size_t(b.id) >= slots) continue;
        for (size_t i = 0; i < fresh; ++i)
            if (fresh > kPairwise || now[i].was.contains(b.x, b.y)) {
                add(group(uint32_t(i)), node_of_[size_t(b.id)]);
                break;
            }
    }
    // Groups with nothing beside (cells freed among walls) share a new
    // node, a tree of its own: they touch nothing, so not each other.
    uint32_t alone = kNone;
    for (size_t i = 0; i < fresh; ++i) {
        if (group(uint32_t(i)) != i) continue;
        uint32_t &label = now[i].node;
        if (label != kNone) {
            label = find_and_shorten(label);
            continue;
        }
        if (alone == kNone) {
            if (up_.size() == up_.capacity() || end_.size() == end_.capacity() ||
                (steering() && cut_rect_.size() == cut_rect_.capacity()) || up_.size() >= kIndex) {
                clear();
                return;
            }
            alone = uint32_t(up_.size());
            up_.push_back(alone);
            end_.push_back(alone + 1);
            if (steering()) cut_rect_.push_back(kNone);
        }
        label = alone;
    }
    // A set that gains a rectangle is no waypoint (lib/structures/corridor.hpp): no
    // more one rectangle. Every set a join made ends as a group's label, so
    // this covers the merged ones too (an absorbed node is never a top).
    for (size_t i = 0; i < fresh; ++i) {
        now[i].node = now[group(uint32_t(i))].node;
        if (steering()) cut_rect_[now[i].node] = kNone;
    }
    // Nor is a cut whose rectangle went.
    for (const Change &r : before)
        if (steering() && r.order != kTaken && r.node != kNone &&
            cut_rect_[r.node] == uint32_t(r.id))
            cut_rect_[r.node] = kNone;
    node_of_.resize(dec.rects.size(), kNone); // within the capacity reserved
    for (const Change &c : changes) node_of_[size_t(c.id)] = kNone;
    for (const Change &r : now) node_of_[size_t(r.id)] = r.node;
}

} // namespace rsr
