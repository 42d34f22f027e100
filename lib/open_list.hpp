// SPDX-License-Identifier: MIT
// The open lists of the best-first search, and the per-cell record they
// and the search share.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace rsr {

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
    void start(int64_t f, int64_t span);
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

// Inline: every relaxation pushes, and a call per push costs what the
// push itself does (measured: 15% more instructions for A*).
inline void OpenList::sift_up(NodeRecord *nodes, size_t i, Entry e) {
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

inline void OpenList::push(NodeRecord *nodes, bool was_open, double f, double g, uint32_t cell) {
    const Entry e{f, float(g), cell};
    if (was_open) {
        // A lower g means a lower f (h is fixed): the entry can only rise.
        sift_up(nodes, nodes[cell].heap_pos, e);
        return;
    }
    heap_.push_back(e);
    sift_up(nodes, heap_.size() - 1, e);
}

} // namespace rsr
