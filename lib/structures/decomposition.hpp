// SPDX-License-Identifier: MIT
// The free space cut into disjoint empty rectangles, and which perimeter
// cells the reduced graph retains.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "base/bitgrid.hpp"
#include "base/geometry.hpp"
#include "base/grid.hpp"

namespace rsr {

struct DecompositionOptions {
    bool perimeter_reduction = true; // retain entrances only, not the whole perimeter
    bool merge = true;               // merge rectangles sharing a whole side
};

// Working memory for covering a box with rectangles, allocated before the
// decomposition is touched so that a repair cannot fail half-way.
// Its arrays are left uninitialised: every one is written before it is read,
// and zeroing them first cost as much as the cover itself on large maps.
// Large ones are aligned to and advised as huge pages (lib/base/huge_pages.hpp):
// faulting in 4 KiB pages was a third of a large build.

template <class T>
class ScratchArray {
public:
    ScratchArray() = default;
    ScratchArray(const ScratchArray &) = delete;
    ScratchArray &operator=(const ScratchArray &) = delete;
    ~ScratchArray() { release_scratch(data_, size_ * sizeof(T)); }
    // At least n elements; old contents are not kept.
    void ensure(size_t n) {
        if (n <= size_) return;
        void *fresh = allocate_scratch(n * sizeof(T)); // may throw: nothing changed yet
        release_scratch(data_, size_ * sizeof(T));
        data_ = static_cast<T *>(fresh);
        size_ = n;
    }
    T *data() { return data_; }
    T &operator[](size_t i) { return data_[i]; }

private:
    T *data_ = nullptr;
    size_t size_ = 0;
};

// What a repair did, id by id, for the block tree's repair
// (lib/structures/blocks.hpp): each rectangle created (`was` empty), and each one
// reshaped or retired with its bounds before, in order. Room is reserved
// before the repair, so noting never allocates; a repair that needs more
// sets `overflow` instead. The tree's repair may reorder it.
struct ChangeLog {
    struct Change {
        int32_t id;
        uint32_t order;
        Rect was;
        uint32_t node; // the tree's: its node before the update
    };
    std::vector<Change> changes, before, now; // before, now: the tree's working room
    // Filled by the map before the update: each rectangle beside a cell
    // the update frees, with that cell.
    struct Beside {
        int32_t x, y, id;
    };
    std::vector<Beside> beside;
    bool overflow = false;
    // Empty, with room for n changes (kept from update to update: only a
    // larger update allocates).
    void start(size_t n) {
        changes.clear();
        beside.clear();
        overflow = false;
        changes.reserve(n);
        before.reserve(n);
        now.reserve(n);
    }
    size_t memory_bytes() const {
        return (changes.capacity() + before.capacity() + now.capacity()) * sizeof(Change) +
               beside.capacity() * sizeof(Beside);
    }
    void note(int32_t id, Rect was) noexcept {
        if (changes.size() < changes.capacity())
            changes.push_back(Change{id, uint32_t(changes.size()), was, 0});
        else overflow = true;
    }
};

struct CoverScratch {
    ScratchArray<int32_t> right, down, bound;
    ScratchArray<uint32_t> next, bucket;
    ScratchArray<int32_t> ids; // the rectangles merge starts from
};

// The rectangles by id, 8 bytes each (16 as Rects: on a maze, a rectangle
// for every three free cells, that was 2.3 bytes a cell of the map). A map
// side is at most RSR_MAX_SIDE = 65536 cells, so a coordinate fits 16 bits.
// An unused id's slot is empty (x0 > x1) and holds the next unused id: the
// free list needs no memory of its own, and reuses the latest id first.
class RectTable {
public:
    Rect operator[](size_t id) const {
        const Slot &s = slots_[id];
        return Rect{s.x0, s.y0, s.x1, s.y1};
    }
    void set(size_t id, Rect r) noexcept { slots_[id] = pack(r); }
    void prefetch(size_t id) const { __builtin_prefetch(slots_.data() + id); }
    // Slots, live or free (ids are below this).
    size_t size() const { return slots_.size(); }
    // Slots add can fill without allocating (see reserve_more).
    size_t capacity() const { return slots_.capacity(); }
    // Room for n more rectangles, so that add never allocates: grown by a
    // quarter at least, so a stream of updates does not copy the table each
    // time, nor double it at the first one.
    void reserve_more(size_t n) {
        const size_t need = slots_.size() + n;
        if (slots_.capacity() < need)
            slots_.reserve(std::max(need, slots_.capacity() + slots_.capacity() / 4));
    }
    // A new id for r, the latest freed one if any. Needs reserve_more.
    int32_t add(Rect r) noexcept {
        int32_t id = free_;
        if (id >= 0) {
            free_ = next_free(slots_[size_t(id)]);
            slots_[size_t(id)] = pack(r);
        } else {
            id = int32_t(slots_.size());
            slots_.push_back(pack(r));
        }
        return id;
    }
    void remove(int32_t id) noexcept {
        slots_[size_t(id)] = Slot{1, uint16_t(uint32_t(free_)), 0, uint16_t(uint32_t(free_) >> 16)};
        free_ = id;
    }
    void clear() {
        slots_.clear();
        free_ = -1;
    }
    void shrink_to_fit() { slots_.shrink_to_fit(); }
    size_t memory_bytes() const { return slots_.capacity() * sizeof(Slot); }

private:
    struct Slot {
        uint16_t x0, y0, x1, y1;
    };
    static Slot pack(Rect r) {
        return Slot{uint16_t(r.x0), uint16_t(r.y0), uint16_t(r.x1), uint16_t(r.y1)};
    }
    static int32_t next_free(Slot s) { return int32_t(uint32_t(s.y0) | uint32_t(s.y1) << 16); }
    std::vector<Slot> slots_;
    int32_t free_ = -1; // the latest unused id, or -1
};

// A rectangle id (or -1) per padded cell: 16 bits a cell (the id + 1, 0 for
// none) while the table has at most 65,535 slots, as on every benchmark map
// but the 512x512 mazes and the maps scaled x8 and more; 32 bits from the
// first update that needs more, until a build starts afresh. Half the
// labels' memory, 2 bytes a cell (searches read them no faster: paired, the
// default on dao and bg512 moved by under 1.5%).
class RectLabels {
public:
    int32_t operator[](size_t c) const { return wide_ ? wide_cells_[c] : int32_t(narrow_[c]) - 1; }
    void set(size_t c, int32_t id) {
        if (wide_) wide_cells_[c] = id;
        else narrow_[c] = uint16_t(id + 1);
    }
    // Cells from..to - 1 (padded, in a row), all `id`.
    void fill(size_t from, size_t to, int32_t id) {
        if (wide_)
            std::fill(wide_cells_.begin() + ptrdiff_t(from), wide_cells_.begin() + ptrdiff_t(to),
                      id);
        else
            std::fill(narrow_.begin() + ptrdiff_t(from), narrow_.begin() + ptrdiff_t(to),
                      uint16_t(id + 1));
    }
    // The first cell of the stretch of cells labelled `id` that ends at
    // padded cell c (whose label is id), going back no further than lo:
    // owner's walk back through one stale label, a compare a cell.
    size_t stretch_back(size_t c, size_t lo, int32_t id) const {
        if (wide_) {
            const int32_t *p = wide_cells_.data();
            while (c > lo && p[c - 1] == id) --c;
        } else {
            const uint16_t *p = narrow_.data(), label = uint16_t(id + 1);
            while (c > lo && p[c - 1] == label) --c;
        }
        return c;
    }
    // Whether ids below `slots` fit.
    bool fits(size_t slots) const { return wide_ || slots <= kNarrowSlots; }
    void prefetch(size_t c) const {
        __builtin_prefetch(wide_ ? static_cast<const void *>(wide_cells_.data() + c)
                                 : static_cast<const void *>(narrow_.data() + c));
    }
    // 32 bits a cell from now on. May throw std::bad_alloc (then unchanged).
    void widen();
    // 16 bits a cell, when every id is below kNarrowSlots. May throw
    // std::bad_alloc (then unchanged).
    void narrow();
    // `cells` cells of no rectangle, 32 bits each (a build's ids may run
    // to one a cell before merging).
    void assign_wide(size_t cells);
    bool empty() const { return narrow_.empty() && wide_cells_.empty(); }
    size_t memory_bytes() const {
        return narrow_.capacity() * sizeof(uint16_t) + wide_cells_.capacity() * sizeof(int32_t);
    }
    static constexpr size_t kNarrowSlots = UINT16_MAX; // ids 0..65534

private:
    bool wide_ = true;
    std::vector<uint16_t> narrow_;
    std::vector<int32_t> wide_cells_;
};

// The free space as disjoint empty rectangles: which rectangle holds each
// cell, and each rectangle's bounds. Which of their perimeter cells the
// reduced graph retains, and the moves across, are not stored: they are
// read off the grid (lib/structures/retained.hpp), so a change of the map repairs the
// labels and nothing else.
struct Decomposition {
    DecompositionOptions options;
    bool eight = true; // the neighbourhood of the grid it was built for
    // By padded cell index: -1 for blocked cells and the border, else a
    // label. A perimeter cell's label is its rectangle's id. An interior
    // cell's may be an older id: a split or a merge writes the labels of
    // the pieces' perimeters only, since writing their areas was most of an
    // update in a large room. `owner` finds the rectangle. After a build
    // every label is exact and the ids run 0, 1, ... with no gap.
    RectLabels rect_of;
    RectTable rects;
    uint64_t live_rects = 0;
    // While set (by an update), every id created, reshaped or retired is
    // noted in it.
    ChangeLog *log = nullptr;

    // The id of the rectangle holding map cell (x, y), -1 when the cell is
    // blocked. When the label is not the rectangle's (it does not contain
    // the cell), the row leads back to the rectangle's left side, whose
    // label is exact: the first label on the way whose rectangle contains
    // the cell is the one (rectangles are disjoint, and an unused id's slot
    // contains nothing). O(1) for perimeter cells, which are every node a
    // search expands but its start.
    int32_t owner(const Grid &grid, int32_t x, int32_t y) const {
        const size_t row = grid.index(0, y);
        for (size_t at = row + size_t(x);;) {
            const int32_t id = rect_of[at];
            if (id < 0) return -1; // blocked (at x); before the side, a broken label
            if (rects[size_t(id)].contains(x, y)) return id;
            // The cells before with the same label are no nearer: a split
            // piece's interior, as wide as a room on a large map.
            at = rect_of.stretch_back(at, row, id);
            if (at == row) return -1;
            --at;
        }
    }

    // Whether build ran (RSR_OPTION_RECTANGLES was on).
    bool built() const { return !rect_of.empty(); }

    // Decomposes the whole grid from scratch.
    void build(const Grid &grid, DecompositionOptions opts);

    // Repairing a box: prepare_repair allocates everything (it may throw,
    // and changes nothing visible); then remove_rect and repair never
    // allocate. repair covers every free, unassigned cell inside the box
    // with new rectangles and merges them (if enabled).
    void prepare_repair(Rect box, CoverScratch &scratch);
    void remove_rect(const Grid &grid, int32_t id) noexcept;
    void repair(const Grid &grid, Rect box, CoverScratch &scratch) noexcept;

    // Repairing one changed cell, whatever the size of the rectangles around
    // it: prepare_cell allocates (it may throw, and changes nothing
    // visible), then block_cell or free_cell, called after the grid cell
    // changed, never allocate. A newly blocked cell splits only its own
    // rectangle, into at most four pieces (the cut with the fewest
    // perimeter cells, then the least relabelling: the piece dearest to
    // relabel keeps the id, the others get their perimeters labelled); a
    // freed cell becomes a 1x1 rectangle merged with neighbours that share a
    // whole side with it (the smaller of two has its perimeter relabelled).
    void prepare_cell();
    void block_cell(const Grid &grid, int32_t x, int32_t y) noexcept;
    void free_cell(const Grid &grid, int32_t x, int32_t y) noexcept;

    // The retained cells of every rectangle, counted from the grid's bit
    // lines: O(rectangles), a few words each.
    uint64_t count_retained(const BitGrid &bits) const;

    size_t memory_bytes() const;

private:
    // A new id for r. Its cells are labelled: all of them (`whole`, when
    // they are not labelled yet), or the perimeter only (they are labelled,
    // interior labels may stay stale).
    int32_t new_rect(const Grid &grid, Rect r, bool whole) noexcept;
    // Writes `id` into r's cells: every one, or the perimeter only.
    void fill_labels(const Grid &grid, Rect r, int32_t id) noexcept;
    void label_perimeter(const Grid &grid, Rect r, int32_t id) noexcept;
    void cover(const Grid &grid, Rect box, CoverScratch &scratch) noexcept;
    void merge(const Grid &grid, Rect box, int32_t *ids) noexcept;
    // Merges rectangle id with neighbours that share a whole side with it,
    // one after another, until none does.
    void merge_around(const Grid &grid, int32_t id) noexcept;
    void retire(int32_t id) noexcept;
    // For the log: a new id, and an id about to be reshaped or retired.
    void note_new(int32_t id) noexcept {
        if (log) log->note(id, Rect::empty());
    }
    void note_change(int32_t id) noexcept {
        if (log) log->note(id, rects[size_t(id)]);
    }
};

} // namespace rsr
