// SPDX-License-Identifier: MIT
// Connected-component labels of the free cells, so that a query between
// two cells in different components answers RSR_ERR_NO_PATH in O(1).
//
// Labels follow the map's neighbourhood and its move rule
// (Grid::for_each_legal_move): on 8-connected maps two cells touching only
// diagonally past a blocked corner are not joined.
//
// Consistency model. Queries take a `const rsr_map *` and may run at once
// on one map; updates run alone (rsr.h). So:
// - freeing cells is repaired eagerly in update(): the freed cell takes the
//   label of its largest neighbouring component and every smaller one is
//   relabelled into it (cost: the cells of the smaller components);
// - blocking a cell can split a component. When the free cells around it
//   stay connected among themselves (the common case) nothing can split
//   and nothing is done. Otherwise floods from each piece of its
//   surroundings, a cell each in turn, find out whether the pieces still
//   meet, and relabel a piece whose floods run dry first (cost: about the
//   cells of the smaller side, times the pieces). Several cells blocked at
//   once (a region) are settled the same way, from the pieces the free
//   cells beside all of them fall into. Past split_budget() cells (or
//   kMostPieces pieces of one component) the labels are marked stale
//   instead, and the next reader recomputes all of them (one pass over the
//   map's rows, joining runs of free cells) under a mutex, with an atomic
//   flag so that readers of fresh labels never lock.
// A new map is labelled when it is created (the same pass), so that no
// query of an unchanged map ever allocates or recomputes.
#pragma once

#include <atomic>
#include <cstdint>
#include <mutex>
#include <utility>
#include <vector>

#include "base/grid.hpp"

namespace rsr {

// A label per padded cell: 16 bits while every label fits (almost every
// map: a 512x512 map of 40% random obstacles has about 9,000 components),
// 32 from the first label that does not, until the labels are computed
// afresh. Two bytes a cell less than 32 bits throughout.
class CellLabels {
public:
    uint32_t operator[](size_t c) const { return wide_ ? wide_cells_[c] : narrow_[c]; }
    // Label l fits (check first with fits, or widen).
    void set(size_t c, uint32_t l) {
        if (wide_) wide_cells_[c] = l;
        else narrow_[c] = uint16_t(l);
    }
    bool fits(uint32_t l) const { return wide_ || l <= UINT16_MAX; }
    void prefetch(size_t c) const {
        __builtin_prefetch(wide_ ? static_cast<const void *>(wide_cells_.data() + c)
                                 : static_cast<const void *>(narrow_.data() + c),
                           1);
    }
    // 32 bits a cell from now on. May throw std::bad_alloc (then unchanged).
    void widen();
    // The labels of `cells`, each below `labels`, narrow when they fit.
    // May throw std::bad_alloc (then unchanged).
    void take(std::vector<uint32_t> &cells, size_t labels);
    size_t memory_bytes() const {
        return narrow_.capacity() * sizeof(uint16_t) + wide_cells_.capacity() * sizeof(uint32_t);
    }

private:
    bool wide_ = false;
    std::vector<uint16_t> narrow_;
    std::vector<uint32_t> wide_cells_;
};

class Components {
public:
    Components() = default;
    // Copies take the labels under the source's lock (a copy may run while
    // queries recompute them); the copy gets its own mutex.
    Components(const Components &other);
    Components &operator=(const Components &other);
    // Moves never allocate (a map moved into its agent views after room was
    // reserved must not fail); they need exclusive access to both.
    Components(Components &&other) noexcept;
    Components &operator=(Components &&other) noexcept;

    // The component id of cell c (padded index), 0 for a blocked cell.
    // Brings the labels up to date first; may throw std::bad_alloc then.
    uint32_t label(const Grid &grid, uint32_t c) const {
        if (stale_.load(std::memory_order_acquire)) refresh(grid);
        return labels_[c];
    }
    // Whether free cells a and b are in one component.
    bool connected(const Grid &grid, uint32_t a, uint32_t b) const {
        if (stale_.load(std::memory_order_acquire)) refresh(grid);
        return labels_[a] == labels_[b] && labels_[a] != 0;
    }
    // The label of the component with the most cells (0 when every cell is
    // blocked).
    uint32_t largest(const Grid &grid) const {
        if (stale_.load(std::memory_order_acquire)) refresh(grid);
        uint32_t best = 0;
        for (uint32_t l = 1; l < sizes_.size(); ++l)
            if (sizes_[l] > sizes_[best]) best = l;
        return sizes_.empty() || sizes_[best] == 0 ? 0 : best;
    }
    // How many components the free cells form.
    uint64_t count(const Grid &grid) const {
        if (stale_.load(std::memory_order_acquire)) refresh(grid);
        return live_;
    }

    // Whether the labels are up to date, or left for the next reader to
    // compute again (the tests check which repairs stay local).
    bool fresh() const { return !stale_.load(std::memory_order_acquire); }

    // Labels every free cell now (a new map). May throw std::bad_alloc.
    void build(const Grid &grid) {
        recompute(grid);
        stale_.store(false, std::memory_order_release);
    }

    // After the cells in `changed` (padded indices) flipped on grid (which
    // already holds their new state). Never throws: if the repair cannot
    // allocate, the labels are marked stale instead. Exclusive access.
    void after_update(const Grid &grid, const std::vector<uint32_t> &changed) noexcept;

    uint64_t memory_bytes() const {
        return labels_.memory_bytes() + sizes_.capacity() * sizeof(uint32_t);
    }
    // Asks for the labels after_update reads around padded cell c (see
    // RunEnds::prefetch).
    void prefetch(const Grid &grid, uint32_t c) const noexcept {
        if (stale_.load(std::memory_order_relaxed)) return;
        for (int32_t k = -1; k <= 1; ++k) labels_.prefetch(size_t(int64_t(c) + k * grid.stride));
    }

private:
    void refresh(const Grid &grid) const;
    void recompute(const Grid &grid) const;
    // Sets every cell of the component holding c (labelled `from`) to `to`.
    // The floods here step straight only: with no corner cutting a legal
    // diagonal move has a free cell beside both ends, so in either
    // neighbourhood the components are those of 4-connectivity (the
    // comment of recompute()), and half the steps find the same cells.
    void relabel(const Grid &grid, uint32_t c, uint32_t from, uint32_t to) const;
    uint32_t new_label() const;
    void join_freed(const Grid &grid, uint32_t c);
    // The pieces the free cells of the 3x3 block around c fall into (by
    // legal moves among themselves), one cell of each in `piece`.
    int ring_pieces(const Grid &grid, uint32_t c, uint32_t piece[8]) const;
    bool split(const Grid &grid, uint32_t c, uint32_t from);
    bool split_block(const Grid &grid, const std::vector<uint32_t> &changed);
    bool flood_pieces(const Grid &grid, uint32_t from, const uint32_t *piece, int k,
                      size_t &budget);
    // The most cells the floods of one update may label before giving up:
    // a 16th of the map's cells (at least 4,096, at most 2^20). A flood
    // reads and writes a cell at a time in no order, about ten times as
    // slowly a cell as the recompute's pass over the rows, which the next
    // reader runs instead (on a 1024x1024 map a region's floods took 44 ms
    // with 2^20).
    static constexpr size_t kSplitBudget = size_t(1) << 20;
    static size_t split_budget(const Grid &grid) {
        const size_t share = size_t(grid.cells()) / 16, most = kSplitBudget;
        return share < 4096 ? 4096 : share > most ? most : share;
    }
    // The most pieces of one component a block's floods start from.
    static constexpr size_t kMostPieces = 128;

    // Written by a const reader only under mutex_ while stale_ is set.
    mutable CellLabels labels_;            // per padded cell; 0 = blocked
    mutable std::vector<uint32_t> sizes_;  // cells per label; 0 = unused label
    mutable std::vector<uint32_t> unused_; // labels free for reuse
    mutable std::vector<uint32_t> stack_;  // flood-fill work list
    struct Flood {
        uint32_t label = 0;
        int group = 0; // joined floods, linked to one of them
        size_t head = 0;
        bool dry = false, retired = false;
        std::vector<uint32_t> cells; // every cell it labelled
    };
    std::vector<Flood> floods_;                        // a split's floods (their cells' room kept)
    std::vector<int> flood_at_;                        // by label: the flood holding it, or -1
    std::vector<uint32_t> ring_, ring_parent_;         // a block's surroundings
    std::vector<std::pair<uint32_t, uint32_t>> seeds_; // (label, cell) a piece
    mutable uint64_t live_ = 0;                        // labels in use
    mutable std::atomic<bool> stale_{true};
    mutable std::mutex mutex_;
};

} // namespace rsr
