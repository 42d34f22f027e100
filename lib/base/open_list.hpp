// SPDX-License-Identifier: MIT
// The open lists of the best-first search, and the per-cell record they
// and the search share.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace rsr {

// A cell's search record. It is meaningful only when its stamp is the
// current search's (see Stamps in scratch.hpp), so a new search starts by
// advancing the stamps instead of clearing records. 24 bytes.
struct NodeRecord {
    double g;
    uint32_t parent;
    uint32_t stamp;
    uint32_t heap_pos; // index in the open list while open
    uint32_t cell;     // the key, in a hashed table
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
        uint32_t node; // a handle
    };
    void clear() { heap_.clear(); }
    bool empty() const { return heap_.empty(); }
    // Inserts cell, or lowers its key if it is already in the heap.
    template <class Positions>
    void push(Positions &pos, bool was_open, double f, double g, uint32_t node);
    template <class Positions>
    uint32_t pop(Positions &pos);
    size_t memory_bytes() const { return heap_.capacity() * sizeof(Entry); }
    // Replaces every handle h by f(h) (when the record table moves).
    template <class F>
    void renumber(F &&f) {
        for (Entry &e : heap_) e.node = f(e.node);
    }

private:
    static bool before(const Entry &a, const Entry &b) {
        return a.f < b.f || (a.f == b.f && a.g > b.g);
    }
    template <class Positions>
    void sift_up(Positions &pos, size_t i, Entry e);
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
    size_t memory_bytes() const {
        size_t n = buckets_.capacity() * sizeof(buckets_[0]);
        for (const auto &b : buckets_) n += b.capacity() * sizeof(uint32_t);
        return n;
    }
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
template <class Positions>
[[gnu::always_inline]] inline void OpenList::sift_up(Positions &pos, size_t i, Entry e) {
    while (i > 0) {
        const size_t parent = (i - 1) / 4;
        if (!before(e, heap_[parent])) break;
        heap_[i] = heap_[parent];
        pos.heap_pos(heap_[i].node) = uint32_t(i);
        i = parent;
    }
    heap_[i] = e;
    pos.heap_pos(e.node) = uint32_t(i);
}

template <class Positions>
[[gnu::always_inline]] inline void OpenList::push(Positions &pos, bool was_open, double f, double g,
                                                  uint32_t node) {
    const Entry e{f, float(g), node};
    if (was_open) {
        // A lower g means a lower f (h is fixed): the entry can only rise.
        sift_up(pos, pos.heap_pos(node), e);
        return;
    }
    heap_.push_back(e);
    sift_up(pos, heap_.size() - 1, e);
}

template <class Positions>
uint32_t OpenList::pop(Positions &pos) {
    const uint32_t top = heap_[0].node;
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
        pos.heap_pos(heap_[i].node) = uint32_t(i);
        i = best;
    }
    heap_[i] = last;
    pos.heap_pos(last.node) = uint32_t(i);
    return top;
}

} // namespace rsr
