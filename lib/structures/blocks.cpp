// SPDX-License-Identifier: MIT
#include "structures/blocks.hpp"

#include <algorithm>

#include "structures/retained.hpp"

namespace rsr {

namespace {} // namespace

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
    BlockTreeBuild b;
    size_t units = SIZE_MAX;
    b.step(grid, dec, units);
    *this = b.take();
}

size_t BlockTreeBuild::memory_bytes() const {
    size_t b = sizeof *this + out_.memory_bytes();
    for (const std::vector<uint32_t> *v :
         {&mark_,    &first_,       &to_,      &disc_,  &low_,  &next_,   &parent_, &call_,
          &stack_,   &block_first_, &members_, &count_, &node_, &tfirst_, &tpos_,   &tto_,
          &by_size_, &roots_,       &order_,   &up_,    &walk_, &cursor_})
        b += v->capacity() * sizeof(uint32_t);
    return b;
}

BlockTree BlockTreeBuild::take() {
    BlockTree tree = std::move(out_);
    out_ = BlockTree();
    for (std::vector<uint32_t> *v :
         {&mark_,    &first_,       &to_,      &disc_,  &low_,  &next_,   &parent_, &call_,
          &stack_,   &block_first_, &members_, &count_, &node_, &tfirst_, &tpos_,   &tto_,
          &by_size_, &roots_,       &order_,   &up_,    &walk_, &cursor_})
        std::vector<uint32_t>().swap(*v);
    phase_ = 0;
    return tree;
}

bool BlockTreeBuild::step(const Grid &grid, const Decomposition &dec, size_t &units) {
    enum {
        kStart,
        kBound,
        kReserve,
        kGrow,
        kEdges,
        kTarjan,
        kCount,
        kNodes,
        kGrowTree,
        kDegree,
        kPrefix,
        kGrowEdges,
        kFill,
        kSizes,
        kStarts,
        kPlace,
        kDfs,
        kUp,
        kGrowLabels,
        kLabels,
        kDone
    };
    constexpr uint32_t kNone = BlockTree::kNone, kCut = BlockTree::kCut;
    // A perimeter cell reads its moves and up to four labels; a step of
    // Tarjan's or of the numbering's walk an edge and a few arrays.
    constexpr size_t kCellUnits = 8, kStepUnits = 4;
    // `count` indices from i_ on, f(i) each, while units last: true once
    // i_ reached `end` (then back at 0).
    auto each = [&](size_t end, auto &&f) {
        const size_t stop = end - i_ > units ? i_ + units : end;
        for (size_t i = i_; i < stop; ++i) f(i);
        units -= stop - i_;
        i_ = stop;
        if (stop < end) return false;
        i_ = 0;
        return true;
    };
    const RectTable &rects = dec.rects;
    while (units > 0) switch (phase_) {
        case kStart:
            n_ = rects.size();
            i_ = pos_ = bound_ = 0;
            timer_ = root_ = number_ = 0;
            in_root_ = children_ = false;
            --units;
            for (std::vector<uint32_t> *v :
                 {&mark_,    &first_,       &to_,      &disc_,  &low_,  &next_,   &parent_, &call_,
                  &stack_,   &block_first_, &members_, &count_, &node_, &tfirst_, &tpos_,   &tto_,
                  &by_size_, &roots_,       &order_,   &up_,    &walk_, &cursor_})
                v->clear();
            out_ = BlockTree();
            phase_ = kBound;
            break;
        case kBound:
            // A rectangle w x h has at most 2 (w + h) neighbours: room for
            // the graph's edges, reserved (not touched) at once.
            if (each(n_, [&](size_t id) {
                    const Rect r = rects[id];
                    if (r.live()) bound_ += 2 * size_t(r.x1 - r.x0 + 1 + r.y1 - r.y0 + 1);
                }))
                phase_ = kReserve;
            break;
        case kReserve:
            // Reserving touches no memory: one unit.
            --units;
            for (std::vector<uint32_t> *v :
                 {&mark_, &disc_, &low_, &next_, &parent_, &call_, &stack_, &count_, &node_})
                v->reserve(n_);
            first_.reserve(n_ + 1);
            block_first_.reserve(n_ + 2);
            members_.reserve(2 * n_ + 1);
            to_.reserve(bound_);
            first_.push_back(0);
            block_first_.push_back(0);
            phase_ = kGrow;
            break;
        case kGrow:
            if (each(n_, [&](size_t) {
                    for (std::vector<uint32_t> *v :
                         {&mark_, &disc_, &low_, &next_, &parent_, &count_})
                        v->push_back(0);
                }))
                phase_ = kEdges;
            break;
        case kEdges: {
            // Both directions of every pair of rectangles a straight move
            // joins, from the moves out of each rectangle's perimeter cells
            // (a cell beside another rectangle is on its perimeter, where
            // its label is exact); each neighbour once, as first met. The
            // diagonal moves add no edge that changes a block: a diagonal
            // from p in A to q in B passes two free cells, whose rectangles
            // C and D differ (one rectangle holding both would hold p and
            // q) and each join A and B by straight moves, so A, C, B, D is
            // a cycle and A and B share a block already.
            if (i_ == n_) {
                phase_ = kTarjan;
                i_ = 0;
                break;
            }
            const Rect r = rects[i_];
            const uint32_t id = uint32_t(i_);
            if (r.live()) {
                const size_t w = size_t(r.x1 - r.x0 + 1), h = size_t(r.y1 - r.y0 + 1);
                const size_t rows = h > 1 ? 2 : 1, cols = w > 1 ? 2 : 1;
                const size_t ends = w * rows, total = ends + (h > 2 ? (h - 2) * cols : 0);
                for (; pos_ < total && units > 0; ++pos_, units -= std::min(units, kCellUnits)) {
                    int32_t x, y;
                    if (pos_ < ends) {
                        x = r.x0 + int32_t(pos_ / rows);
                        y = pos_ % rows == 0 ? r.y0 : r.y1;
                    } else {
                        const size_t q = pos_ - ends;
                        y = r.y0 + 1 + int32_t(q / cols);
                        x = q % cols == 0 ? r.x0 : r.x1;
                    }
                    const uint8_t out = moves_out<false>(grid, grid.index(x, y), x, y, r);
                    for (int m = 0; m < 4; ++m)
                        if ((out >> m) & 1) {
                            const uint32_t other =
                                uint32_t(dec.owner(grid, x + kMoveDx[m], y + kMoveDy[m]));
                            if (mark_[other] == id + 1) continue;
                            mark_[other] = id + 1;
                            to_.push_back(other);
                        }
                }
                if (pos_ < total) break;
            } else {
                --units;
            }
            first_.push_back(uint32_t(to_.size()));
            pos_ = 0;
            ++i_;
            break;
        }
        case kTarjan: {
            // Biconnected components (Tarjan), iteratively: each block's
            // vertices in a row of members_.
            if (call_.empty()) {
                if (in_root_) {
                    stack_.pop_back(); // the root
                    if (!children_) {  // alone: a block of its own
                        members_.push_back(root_);
                        block_first_.push_back(uint32_t(members_.size()));
                    }
                    in_root_ = false;
                    ++root_;
                    break;
                }
                if (root_ == n_) {
                    root_ = 0;
                    phase_ = kCount;
                    break;
                }
                --units;
                if (disc_[root_] || !rects[root_].live()) {
                    ++root_;
                    break;
                }
                disc_[root_] = low_[root_] = ++timer_;
                next_[root_] = first_[root_];
                call_.push_back(root_);
                stack_.push_back(root_);
                children_ = false;
                in_root_ = true;
                break;
            }
            units -= std::min(units, kStepUnits);
            const uint32_t v = call_.back();
            if (next_[v] < first_[v + 1]) {
                const uint32_t w = to_[next_[v]++];
                if (!disc_[w]) {
                    disc_[w] = low_[w] = ++timer_;
                    parent_[w] = v;
                    next_[w] = first_[w];
                    call_.push_back(w);
                    stack_.push_back(w);
                } else if (w != parent_[v] || v == root_) {
                    low_[v] = std::min(low_[v], disc_[w]);
                }
                break;
            }
            call_.pop_back();
            if (call_.empty()) break;
            const uint32_t u = call_.back();
            low_[u] = std::min(low_[u], low_[v]);
            if (low_[v] >= disc_[u]) { // u separates v's subtree: a block
                if (u == root_) children_ = true;
                uint32_t x;
                do {
                    x = stack_.back();
                    stack_.pop_back();
                    members_.push_back(x);
                } while (x != v);
                members_.push_back(u);
                block_first_.push_back(uint32_t(members_.size()));
            }
            break;
        }
        case kCount:
            // A rectangle in two blocks or more is a cut: a node of its
            // own, joined to each of its blocks. Nodes: the blocks, then
            // the cuts.
            if (each(members_.size(), [&](size_t i) { ++count_[members_[i]]; })) {
                blocks_ = nodes_ = block_first_.size() - 1;
                phase_ = kNodes;
            }
            break;
        case kNodes:
            if (each(n_, [&](size_t v) {
                    node_.push_back(count_[v] > 1 ? uint32_t(nodes_++) : UINT32_MAX);
                })) {
                if (nodes_ > BlockTree::kIndex) { // beyond any map's limits: no tree
                    phase_ = kDone;
                    break;
                }
                for (std::vector<uint32_t> *v : {&tpos_, &order_, &up_, &out_.up_, &out_.end_})
                    v->reserve(nodes_);
                tfirst_.reserve(nodes_ + 1);
                tfirst_.push_back(0);
                by_size_.reserve(members_.size() + 2);
                roots_.reserve(blocks_);
                max_size_ = 0;
                phase_ = kGrowTree;
            }
            break;
        case kGrowTree:
            if (each(nodes_, [&](size_t v) {
                    tfirst_.push_back(0);
                    order_.push_back(UINT32_MAX);
                    up_.push_back(0);
                    out_.up_.push_back(0);
                    out_.end_.push_back(0);
                    if (v < blocks_)
                        max_size_ =
                            std::max<size_t>(max_size_, block_first_[v + 1] - block_first_[v]);
                })) {
                b_ = 0;
                phase_ = kDegree;
            }
            break;
        case kDegree:
            // The forest's degrees (each cut once in each of its blocks).
            if (each(members_.size(), [&](size_t i) {
                    while (i >= block_first_[b_ + 1]) ++b_;
                    const uint32_t x = members_[i];
                    if (count_[x] > 1) ++tfirst_[b_ + 1], ++tfirst_[node_[x] + 1];
                    else node_[x] = uint32_t(b_);
                }))
                phase_ = kPrefix;
            break;
        case kPrefix:
            if (each(nodes_, [&](size_t v) {
                    tfirst_[v + 1] += tfirst_[v];
                    tpos_.push_back(tfirst_[v]);
                })) {
                tto_.reserve(tfirst_[nodes_]);
                phase_ = kGrowEdges;
            }
            break;
        case kGrowEdges:
            if (each(tfirst_[nodes_], [&](size_t) { tto_.push_back(0); })) {
                b_ = 0;
                phase_ = kFill;
            }
            break;
        case kFill:
            if (each(members_.size(), [&](size_t i) {
                    while (i >= block_first_[b_ + 1]) ++b_;
                    const uint32_t x = members_[i];
                    if (count_[x] <= 1) return;
                    tto_[tpos_[b_]++] = node_[x];
                    tto_[tpos_[node_[x]]++] = uint32_t(b_);
                }))
                phase_ = kSizes;
            break;
        case kSizes:
            // Each tree numbered from its largest block (usually the map's
            // core, so that the walk from a query's rectangle up to the
            // corridor's top is short): the blocks by size, largest first,
            // in block order among equals (a counting sort).
            if (by_size_.size() < max_size_ + 2) {
                const size_t stop = std::min(max_size_ + 2, by_size_.size() + units);
                units -= stop - by_size_.size();
                by_size_.resize(stop, 0);
                break;
            }
            if (each(blocks_,
                     [&](size_t b) { ++by_size_[block_first_[b + 1] - block_first_[b]]; })) {
                at_ = 0;
                phase_ = kStarts;
            }
            break;
        case kStarts:
            // Where each size starts: after every larger block.
            if (each(max_size_ + 2, [&](size_t j) {
                    const size_t k = max_size_ + 1 - j;
                    const uint32_t here = by_size_[k];
                    by_size_[k] = at_;
                    at_ += here;
                }))
                phase_ = kPlace;
            break;
        case kPlace:
            if (roots_.size() < blocks_) {
                const size_t stop = std::min(blocks_, roots_.size() + units);
                units -= stop - roots_.size();
                roots_.resize(stop, 0);
                break;
            }
            if (each(blocks_, [&](size_t b) {
                    roots_[by_size_[block_first_[b + 1] - block_first_[b]]++] = uint32_t(b);
                })) {
                root_ = 0;
                number_ = 0;
                phase_ = kDfs;
            }
            break;
        case kDfs: {
            // Number the forest's nodes in preorder (each subtree a range).
            if (walk_.empty()) {
                if (root_ == blocks_) {
                    phase_ = kUp;
                    break;
                }
                --units;
                const uint32_t root = roots_[root_++];
                if (order_[root] != UINT32_MAX) break;
                order_[root] = number_++;
                up_[root] = root;
                walk_.push_back(root);
                cursor_.push_back(tfirst_[root]);
                break;
            }
            units -= std::min(units, kStepUnits);
            const uint32_t v = walk_.back();
            uint32_t &at = cursor_.back();
            if (at < tfirst_[v + 1]) {
                const uint32_t w = tto_[at++];
                if (order_[w] != UINT32_MAX) break;
                order_[w] = number_++;
                up_[w] = v;
                walk_.push_back(w);
                cursor_.push_back(tfirst_[w]);
                break;
            }
            out_.end_[order_[v]] = number_;
            walk_.pop_back();
            cursor_.pop_back();
            break;
        }
        case kUp:
            if (each(nodes_, [&](size_t v) {
                    out_.up_[order_[v]] = order_[up_[v]] | (v >= blocks_ ? uint32_t(kCut) : 0u);
                })) {
                out_.node_of_.reserve(n_);
                out_.cut_rect_.reserve(nodes_);
                phase_ = kGrowLabels;
            }
            break;
        case kGrowLabels:
            if (each(std::max(n_, nodes_), [&](size_t v) {
                    if (v < n_) out_.node_of_.push_back(UINT32_MAX);
                    if (v < nodes_) out_.cut_rect_.push_back(kNone);
                }))
                phase_ = kLabels;
            break;
        case kLabels:
            if (each(n_, [&](size_t v) {
                    if (node_[v] == UINT32_MAX) return;
                    out_.node_of_[v] = order_[node_[v]];
                    if (count_[v] > 1) out_.cut_rect_[out_.node_of_[v]] = uint32_t(v);
                })) {
                out_.built_ = true;
                out_.repaired_ = false;
                phase_ = kDone;
            }
            break;
        case kDone: return true;
        }
    return phase_ == kDone;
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

void BlockTree::waypoints(int32_t from_rect, int32_t to_rect, const Decomposition &dec, int32_t gx,
                          int32_t gy, CorridorBound &b, bool steer) const {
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
        else seen = i > 0 && changes[i - 1].id == id;
        if (seen) continue;
        // An id's first change tells what it held before the update: a
        // rectangle (reshaped or retired), or nothing (created).
        if (changes[i].was.live() && size_t(id) < slots) {
            before.push_back(changes[i]);
            before.back().node = node_of_[size_t(id)];
        }
        if (dec.rects[size_t(id)].live())
            now.push_back(Change{id, 0, dec.rects[size_t(id)], kNone});
    }
    // A rectangle covered again exactly as before (a re-cover rebuilds
    // every rectangle near the change, most of them unchanged) keeps its
    // node: it is no change at all. Bounds as one number (a side is at most
    // 65536 cells: 16 bits a coordinate).
    auto bounds = [](const Rect &r) {
        return uint64_t(uint16_t(r.x0)) << 48 | uint64_t(uint16_t(r.y0)) << 32 |
               uint64_t(uint16_t(r.x1)) << 16 | uint64_t(uint16_t(r.y1));
    };
    auto by_bounds = [&](const Change &a, const Change &b) {
        return bounds(a.was) < bounds(b.was);
    };
    if (!scan) std::sort(before.begin(), before.end(), by_bounds);
    constexpr uint32_t kTaken = UINT32_MAX;
    for (Change &r : now) {
        const uint64_t key = bounds(r.was);
        auto it =
            scan ? before.begin() : std::lower_bound(before.begin(), before.end(), r, by_bounds);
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
                if (touch(now[i].was, now[j].was))
                    now[group(uint32_t(i))].order = group(uint32_t(j));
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
