// SPDX-License-Identifier: MIT
// Per-query state, owned by an rsr_path (or a batch worker) and reused
// across queries: the search records and open lists, and the answer.
//
// Search records are held sparsely, in memory that follows what searches
// touch rather than the map's size: A* (which fills whole regions) uses a
// paged table, RSR (which touches scattered perimeter nodes) a hash table.
// A search sees either through SearchSpace, the one interface the loop in
// best_first.hpp, the open lists and build_path use.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <type_traits>
#include <vector>

#include "structures/corridor.hpp"
#include "structures/landmarks.hpp"
#include "base/open_list.hpp"
#include "base/points.hpp"
#include "rsr.h"
#include "search/wave_scratch.hpp"

namespace rsr {

// Search generations. A record belongs to the current search when its stamp
// is at least `seen`; `open` and `closed` say where it is. A new search
// advances the stamps instead of clearing any record.
struct Stamps {
    uint32_t seen = 0, open = 0, closed = 0;
    // Advances to a new search; returns true when the stamps wrapped and
    // every record must be forgotten (stamp 0) first.
    bool advance() {
        const bool wrap = closed >= UINT32_MAX - 3;
        const uint32_t base = wrap ? 0 : closed;
        seen = base + 1;
        open = base + 2;
        closed = base + 3;
        return wrap;
    }
};

// Records by cell in pages of kPageCells, allocated on first touch and kept
// for later searches (a page's stale records carry old stamps). The page
// directory has one pointer per kPageCells cells of the largest map served.
class PagedRecords {
public:
    // 256 cells (6 KiB of records) a page: the directory costs 8 bytes per
    // 256 cells (2 MiB at 2^28 cells), and A*, which expands every cell of
    // a region, fills most of each page it touches, while a record lookup
    // stays one shift and one load more than a flat array.
    static constexpr unsigned kPageBits = 8;
    static constexpr uint32_t kPageCells = 1u << kPageBits;

    // Covers cells cells (the directory grows, pages come on first touch).
    void begin(size_t cells);
    // Sets every stamp to 0 (when the stamps wrap).
    void forget();
    NodeRecord &record(uint32_t cell) {
        NodeRecord *&page = dir_[cell >> kPageBits];
        if (!page) page = new_page();
        return page[cell & (kPageCells - 1)];
    }
    // A cell record() has returned in this search.
    NodeRecord &at(uint32_t cell) const { return dir_[cell >> kPageBits][cell & (kPageCells - 1)]; }
    // Handles (see SearchSpace) are cells.
    uint32_t handle(const NodeRecord &, uint32_t cell) const { return cell; }
    NodeRecord &by_handle(uint32_t h) const { return at(h); }
    uint32_t cell_of(uint32_t h, const NodeRecord &) const { return h; }
    size_t memory_bytes() const {
        return dir_.capacity() * sizeof(NodeRecord *) + pages_.capacity() * sizeof(pages_[0]) +
               pages_.size() * kPageCells * sizeof(NodeRecord);
    }

private:
    NodeRecord *new_page();
    std::vector<NodeRecord *> dir_;
    std::vector<std::unique_ptr<NodeRecord[]>> pages_; // owns what dir_ points to
};

// Records by cell in an open-addressing hash table (linear probing) sized
// to the largest search served: a slot is free unless its stamp is the
// current search's, so a search starts empty without clearing, and within
// one search nothing is ever removed, which keeps probe chains intact.
class HashedRecords {
public:
    // Starts a search whose records carry stamps from seen on; open holds
    // the search's handles, renumbered when the table grows.
    void begin(uint32_t seen, OpenList &open);
    void forget();
    NodeRecord &record(uint32_t cell) {
        for (size_t i = slot_of(cell);; i = (i + 1) & mask_) {
            NodeRecord &r = slots_[i];
            if (r.stamp < seen_) {
                if (live_ >= limit_) return grow_and_insert(cell);
                ++live_;
                r.cell = cell;
                r.stamp = seen_;
                return r;
            }
            if (r.cell == cell) return r;
        }
    }
    NodeRecord &at(uint32_t cell) const {
        size_t i = slot_of(cell);
        while (slots_[i].cell != cell || slots_[i].stamp < seen_) i = (i + 1) & mask_;
        return slots_[i];
    }
    // Handles (see SearchSpace) are slots.
    uint32_t handle(const NodeRecord &r, uint32_t) const { return uint32_t(&r - slots_.get()); }
    NodeRecord &by_handle(uint32_t h) const { return slots_[h]; }
    uint32_t cell_of(uint32_t, const NodeRecord &r) const { return r.cell; }
    size_t memory_bytes() const { return (mask_ + 1) * sizeof(NodeRecord) * (slots_ != nullptr); }

private:
    size_t slot_of(uint32_t cell) const { return size_t((cell * 0x9e3779b1u) >> shift_); }
    NodeRecord &grow_and_insert(uint32_t cell);
    std::unique_ptr<NodeRecord[]> slots_;
    size_t mask_ = 0;
    unsigned shift_ = 32;
    size_t live_ = 0, limit_ = 0; // records of this search; grow beyond limit_
    uint32_t seen_ = 0;
    OpenList *open_ = nullptr;
};

// The work a search counts when its scratch asks (count_work): what the
// probes that choose a map's default weigh (lib/map/probes.cpp), besides
// the expansions and generations every search counts. A query's normal
// path counts none of it: the jump searches' counting loops are other
// instances of the same templates, chosen once a call; the wavefront adds
// two counts a row swept.
struct WorkCounts {
    uint64_t scans = 0;  // straight jumps scanned (the wavefront: rows swept)
    uint64_t words = 0;  // bit-grid words a scan read past its first (the wavefront: words swept)
    uint64_t steps = 0;  // diagonal or 4-connected horizontal run steps, run-end hops
    uint64_t points = 0; // jump points a scan found, tested against the corridor
};

struct SearchScratch {
    PagedRecords paged;   // A*
    HashedRecords hashed; // RSR and other searches over sparse nodes
    OpenList open;        // 8-connected maps
    BucketQueue buckets;  // 4-connected maps
    Stamps stamps;
    // The best-first loop's own state, so that a search can stop after a
    // number of expansions and resume later (lib/search/best_first.hpp).
    uint32_t start = 0, goal = 0;
    uint64_t expanded = 0, generated = 0;
    // A time-sliced step's deadline on CLOCK_MONOTONIC in ns, 0 for none;
    // set for the one step that has it (lib/query/slicing.cpp).
    uint64_t deadline_ns = 0;
    // Whether the searches add their work to `work` (the probes set it).
    bool count_work = false;
    WorkCounts work;
    // A search pruned by the block tree: its corridor and the bound its
    // waypoints give (lib/structures/corridor.hpp), set when the search begins.
    CorridorBound corridor;
    // A search steered by landmarks too: their distances at its goal.
    Landmarks::Goal landmarks;
    // The wavefront search's bits (lib/search/wave_scratch.hpp), sized at its first
    // query.
    WaveScratch wave;

    template <class Records>
    Records &records() {
        if constexpr (std::is_same_v<Records, PagedRecords>) return paged;
        else return hashed;
    }
    size_t memory_bytes() const {
        return paged.memory_bytes() + hashed.memory_bytes() + open.memory_bytes() +
               buckets.memory_bytes() + corridor.memory_bytes() + wave.memory_bytes();
    }
};

// Tag for the SearchSpace that attaches to the search under way in a
// scratch (a time-sliced step) instead of starting one: the stamps, the
// table and the open list stay as the last step left them.
struct ResumeSearch {};

// One search's view of a scratch through one record table (PagedRecords or
// HashedRecords). Constructing it with a cell count starts a search; with
// ResumeSearch{} it continues the one under way. A reference from
// record() or at() is valid only until the next record() call, which may
// move the table. The heap names a cell by a handle, the table's cheapest
// way back to the record: the cell in a paged table, the slot in a hashed
// one (so sifting does not hash).

template <class Records>
class SearchSpace {
public:
    SearchSpace(SearchScratch &scratch, ResumeSearch)
        : s_(scratch), records_(scratch.records<Records>()) {}
    SearchSpace(SearchScratch &scratch, size_t cells)
        : s_(scratch), records_(scratch.records<Records>()) {
        if (s_.stamps.advance()) {
            s_.paged.forget();
            s_.hashed.forget();
        }
        if constexpr (std::is_same_v<Records, PagedRecords>) records_.begin(cells);
        else records_.begin(s_.stamps.seen, s_.open);
        s_.open.clear();
    }

    // The cell's record in this search, created on first touch (may throw
    // std::bad_alloc).
    NodeRecord &record(uint32_t cell) { return records_.record(cell); }
    // A cell record() has returned in this search.
    const NodeRecord &at(uint32_t cell) const { return records_.at(cell); }
    // Whether reaching the cell of r at cost g would improve on what the
    // search has: it is neither closed nor open with g at most this.
    bool improves(const NodeRecord &r, double g) const {
        return r.stamp != s_.stamps.closed && (r.stamp != s_.stamps.open || g < r.g);
    }
    // Records g and parent in r, cell's record (improves(r, g) holds), and
    // puts the cell on the open list with priority g + h: the heap, or the
    // buckets when f is an integer (4-connected maps).
    template <bool kIntegerF>
    [[gnu::always_inline]] void update(NodeRecord &r, uint32_t cell, double g, double h,
                                       uint32_t parent) {
        const bool was_open = r.stamp == s_.stamps.open;
        r.g = g;
        r.parent = parent;
        r.stamp = s_.stamps.open;
        if (kIntegerF) s_.buckets.push(int64_t(g + h), cell);
        else s_.open.push(*this, was_open, g + h, g, records_.handle(r, cell));
    }
    // Takes the best cell off the open list into cell and returns its
    // record, or nullptr for a stale bucket entry (a cell already closed).
    template <bool kIntegerF>
    NodeRecord *pop(uint32_t &cell) {
        NodeRecord *r;
        if (kIntegerF) {
            cell = s_.buckets.pop();
            r = &records_.at(cell);
            if (r->stamp == s_.stamps.closed) return nullptr;
        } else {
            const uint32_t h = s_.open.pop(*this);
            r = &records_.by_handle(h);
            cell = records_.cell_of(h, *r);
        }
        return r;
    }
    // Closes the cell of r, just popped.
    void close(NodeRecord &r) { r.stamp = s_.stamps.closed; }
    double g(uint32_t cell) const { return at(cell).g; }
    uint32_t parent(uint32_t cell) const { return at(cell).parent; }
    // The open list's position of an open cell (OpenList keeps it).
    uint32_t &heap_pos(uint32_t handle) { return records_.by_handle(handle).heap_pos; }

private:
    SearchScratch &s_;
    Records &records_;
};

// A query's answer. On failure the points are empty; the counters say what
// the search did.
struct SearchResult {
    PointList points;
    double cost = 0.0;
    uint64_t expanded = 0;
    uint64_t generated = 0;
    // The path ends at the reachable cell nearest to a goal that could not
    // be reached (a nearest query, lib/query/nearest.hpp), not at the goal.
    bool partial = false;
    void clear() {
        points.clear();
        cost = 0.0;
        expanded = 0;
        generated = 0;
        partial = false;
    }
};

} // namespace rsr
