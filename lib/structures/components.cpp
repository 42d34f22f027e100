// SPDX-License-Identifier: MIT
#include "structures/components.hpp"

#include <algorithm>
#include <utility>

namespace rsr {

void CellLabels::widen() {
    if (wide_) return;
    std::vector<uint32_t> wide =
        converted_cells<uint32_t>(narrow_, [](uint16_t l) { return uint32_t(l); });
    wide_cells_.swap(wide);
    std::vector<uint16_t>().swap(narrow_);
    wide_ = true;
}

void CellLabels::take(std::vector<uint32_t> &cells, size_t labels) {
    if (labels <= size_t(UINT16_MAX) + 1) {
        std::vector<uint16_t> narrow =
            converted_cells<uint16_t>(cells, [](uint32_t l) { return uint16_t(l); });
        narrow_.swap(narrow);
        std::vector<uint32_t>().swap(wide_cells_);
        wide_ = false;
    } else {
        wide_cells_.swap(cells);
        std::vector<uint16_t>().swap(narrow_);
        wide_ = true;
    }
}

Components::Components(const Components &other) {
    std::lock_guard<std::mutex> lock(other.mutex_);
    labels_ = other.labels_;
    sizes_ = other.sizes_;
    unused_ = other.unused_;
    live_ = other.live_;
    stale_.store(other.stale_.load(std::memory_order_acquire), std::memory_order_relaxed);
}

Components &Components::operator=(const Components &other) {
    if (this == &other) return *this;
    Components copy(other);
    std::lock_guard<std::mutex> lock(mutex_);
    std::swap(labels_, copy.labels_);
    sizes_.swap(copy.sizes_);
    unused_.swap(copy.unused_);
    live_ = copy.live_;
    stale_.store(copy.stale_.load(std::memory_order_relaxed), std::memory_order_release);
    return *this;
}

Components::Components(Components &&other) noexcept
    : labels_(std::move(other.labels_)), sizes_(std::move(other.sizes_)),
      unused_(std::move(other.unused_)), live_(other.live_) {
    stale_.store(other.stale_.load(std::memory_order_relaxed), std::memory_order_relaxed);
    // What is left behind must recompute before use, like a new map's.
    other.live_ = 0;
    other.stale_.store(true, std::memory_order_relaxed);
}

Components &Components::operator=(Components &&other) noexcept {
    if (this == &other) return *this;
    labels_ = std::move(other.labels_);
    sizes_ = std::move(other.sizes_);
    unused_ = std::move(other.unused_);
    live_ = other.live_;
    stale_.store(other.stale_.load(std::memory_order_relaxed), std::memory_order_relaxed);
    other.live_ = 0;
    other.stale_.store(true, std::memory_order_relaxed);
    return *this;
}

void Components::refresh(const Grid &grid) const {
    std::lock_guard<std::mutex> lock(mutex_);
    // Another reader may have recomputed while this one waited.
    if (!stale_.load(std::memory_order_relaxed)) return;
    recompute(grid);
    stale_.store(false, std::memory_order_release);
}

uint32_t Components::new_label() const {
    uint32_t id;
    if (!unused_.empty()) {
        id = unused_.back();
        unused_.pop_back();
    } else {
        id = uint32_t(sizes_.size());
        if (!labels_.fits(id)) labels_.widen(); // may throw: nothing changed yet
        sizes_.push_back(0);
    }
    ++live_;
    return id;
}

void Components::relabel(const Grid &grid, uint32_t c, uint32_t from, uint32_t to) const {
    stack_.clear();
    stack_.push_back(c);
    labels_.set(c, to);
    uint32_t n = 1;
    while (!stack_.empty()) {
        const uint32_t u = stack_.back();
        stack_.pop_back();
        grid.for_each_legal_move<false>(u, [&](int m) {
            const uint32_t v = u + uint32_t(grid.offset(m));
            if (labels_[v] != from) return;
            labels_.set(v, to);
            ++n;
            stack_.push_back(v);
        });
    }
    sizes_[to] += n;
}

void Components::recompute(const Grid &grid) const {
    // Run by run, not cell by cell: a flood fill visits the cells in the
    // order of a depth-first walk, a cache miss each on a large map (it
    // took 1.6 s of the 2.4 s creation of an 8192^2 map); this reads and
    // writes the labels in row order. With no corner cutting, two cells
    // that touch diagonally are joined exactly when a cell beside both is
    // free, so in either neighbourhood the components are those of
    // 4-connectivity: a run of free cells along a row is joined with every
    // run of the row above that it overlaps.
    //
    // Built aside, so that a failed allocation leaves the old (stale) ones.
    stack_.reserve(1024); // for later repairs
    std::vector<uint32_t> fresh;
    assign_cells(fresh, grid.cells(), uint32_t(0));
    // A provisional id per run, linked to the smallest id of its component
    // (union by smaller root: a root never has an id above its members'),
    // and stored in the cells as id + 1 until the final labels replace it.
    std::vector<uint32_t> parent;
    auto root = [&](uint32_t i) {
        uint32_t r = i;
        while (parent[r] != r) r = parent[r];
        while (parent[i] != r) {
            const uint32_t next = parent[i];
            parent[i] = r;
            i = next;
        }
        return r;
    };
    const uint32_t stride = uint32_t(grid.stride);
    const uint8_t *blocked = grid.blocked.data();
    for (int32_t y = 0; y < grid.height; ++y) {
        const uint32_t row = grid.index(0, y);
        for (uint32_t c = row, end = row + uint32_t(grid.width); c < end; ++c) {
            if (blocked[c]) continue;
            const uint32_t id = uint32_t(parent.size());
            parent.push_back(id);
            uint32_t joined = UINT32_MAX; // the last run above already joined
            for (; c < end && !blocked[c]; ++c) {
                fresh[c] = id + 1;
                const uint32_t above = fresh[c - stride];
                if (above == 0 || above - 1 == joined) continue;
                joined = above - 1;
                const uint32_t a = root(joined), b = root(id);
                if (a != b) parent[std::max(a, b)] = std::min(a, b);
            }
        }
    }
    // Final labels 1, 2, ... by root, in id order (a root comes before its
    // members), and the cells rewritten with them.
    std::vector<uint32_t> label(parent.size());
    std::vector<uint32_t> sizes(1, 0); // label 0: blocked
    for (uint32_t i = 0; i < uint32_t(parent.size()); ++i) {
        const uint32_t r = root(i);
        if (r == i) {
            label[i] = uint32_t(sizes.size());
            sizes.push_back(0);
        } else {
            label[i] = label[r];
        }
    }
    for (int32_t y = 0; y < grid.height; ++y)
        for (uint32_t c = grid.index(0, y), end = c + uint32_t(grid.width); c < end; ++c)
            if (fresh[c]) {
                fresh[c] = label[fresh[c] - 1];
                ++sizes[fresh[c]];
            }
    labels_.take(fresh, sizes.size());
    sizes_.swap(sizes);
    unused_.clear();
    live_ = sizes_.size() - 1;
}

// A freed cell joins the components of its straight neighbours: it takes
// the largest one's label and the others are relabelled into it. Straight
// only, as relabel() floods: a diagonal neighbour is legal only with both
// cells beside the move free, and those are straight neighbours of both
// ends. Joining past them would be wrong while they are freed cells of the
// same update not joined yet (labelled 0): the label's cells would no
// longer be one straight-connected piece, and a later relabel() would
// leave part of them behind while the label went back to unused_.
void Components::join_freed(const Grid &grid, uint32_t c) {
    uint32_t near[4], via[4];
    int n = 0;
    grid.for_each_legal_move<false>(c, [&](int m) {
        const uint32_t v = c + uint32_t(grid.offset(m));
        const uint32_t l = labels_[v];
        if (l == 0 || std::find(near, near + n, l) != near + n) return;
        near[n] = l;
        via[n++] = v;
    });
    if (n == 0) {
        const uint32_t id = new_label();
        labels_.set(c, id);
        sizes_[id] = 1;
        return;
    }
    int keep = 0;
    for (int i = 1; i < n; ++i)
        if (sizes_[near[i]] > sizes_[near[keep]]) keep = i;
    const uint32_t to = near[keep];
    labels_.set(c, to);
    ++sizes_[to];
    for (int i = 0; i < n; ++i) {
        if (i == keep) continue;
        const uint32_t from = near[i];
        relabel(grid, via[i], from, to);
        sizes_[from] = 0;
        unused_.push_back(from);
        --live_;
    }
}

// The pieces the free cells of the 3x3 block around c (now blocked) fall
// into, by legal moves among themselves. Every move that blocking c
// removed joins two of them (or touches c), so one piece means no split.
int Components::ring_pieces(const Grid &grid, uint32_t c, uint32_t piece[8]) const {
    const int32_t s = grid.stride;
    const int32_t offsets[8] = {-s - 1, -s, -s + 1, -1, 1, s - 1, s, s + 1};
    uint32_t ring[8];
    int n = 0;
    for (int32_t o : offsets)
        if (!grid.blocked[c + uint32_t(o)]) ring[n++] = c + uint32_t(o);
    bool seen[8] = {};
    int pieces = 0;
    for (int first = 0; first < n; ++first) {
        if (seen[first]) continue;
        piece[pieces++] = ring[first];
        seen[first] = true;
        int work[8] = {first}, top = 1;
        while (top > 0) {
            const uint32_t u = ring[work[--top]];
            auto visit = [&](int m) {
                const uint32_t v = u + uint32_t(grid.offset(m));
                for (int i = 0; i < n; ++i)
                    if (ring[i] == v && !seen[i]) {
                        seen[i] = true;
                        work[top++] = i;
                    }
            };
            if (grid.eight) grid.for_each_legal_move<true>(u, visit);
            else grid.for_each_legal_move<false>(u, visit);
        }
    }
    return pieces;
}

// Blocking c left the cells of component `from` around it in several
// pieces: flood_pieces settles them.
bool Components::split(const Grid &grid, uint32_t c, uint32_t from) {
    uint32_t ring[8], piece[8];
    const int n = ring_pieces(grid, c, ring);
    int k = 0;
    for (int i = 0; i < n; ++i) // a diagonal cell past a corner may be another component's
        if (labels_[ring[i]] == from) piece[k++] = ring[i];
    if (k <= 1) return true;
    size_t budget = split_budget(grid);
    return flood_pieces(grid, from, piece, k, budget);
}

// A flood from each of the k pieces of component `from` takes one cell in
// turn, labelling what it reaches with a label of its own; floods that
// reach each other's cells join (their pieces are still one component). A
// group of joined floods that all run dry while another group remains is
// cut off: it keeps one of its labels, and the rest of the map is none of
// its business. Once one group is left, its cells take `from` back. False
// (labels half done: the caller marks them stale) once the floods have
// labelled `budget` cells; what they labelled is taken off it.
bool Components::flood_pieces(const Grid &grid, uint32_t from, const uint32_t *piece, int k,
                              size_t &budget) {
    if (floods_.size() < size_t(k)) floods_.resize(size_t(k));
    for (int i = 0; i < k; ++i) {
        Flood &f = floods_[size_t(i)];
        f.label = new_label();
        f.group = i;
        f.head = 0;
        f.dry = f.retired = false;
        f.cells.clear();
        f.cells.push_back(piece[i]);
        labels_.set(piece[i], f.label);
    }
    // Which flood holds a label (-1: none), for the floods' own labels only.
    if (flood_at_.size() < sizes_.size()) flood_at_.resize(sizes_.size(), -1);
    for (int i = 0; i < k; ++i) flood_at_[floods_[size_t(i)].label] = i;
    auto root = [&](int i) {
        while (floods_[size_t(i)].group != i) i = floods_[size_t(i)].group;
        return i;
    };
    auto done = [&](bool ok) {
        for (int i = 0; i < k; ++i) flood_at_[floods_[size_t(i)].label] = -1;
        return ok;
    };
    int groups = k;
    size_t labelled = size_t(k);
    while (groups > 1) {
        for (int i = 0; i < k && groups > 1; ++i) {
            Flood &f = floods_[size_t(i)];
            if (f.dry) continue;
            const uint32_t u = f.cells[f.head++];
            grid.for_each_legal_move<false>(u, [&](int m) { // straight: see relabel()
                const uint32_t v = u + uint32_t(grid.offset(m));
                const uint32_t l = labels_[v];
                if (l == from) {
                    labels_.set(v, f.label);
                    f.cells.push_back(v);
                    ++labelled;
                    return;
                }
                if (l == f.label || l == 0) return;
                const int j = flood_at_[l];
                // (an entry left by a repair an exception cut short names
                // another flood's label, or none)
                if (j < 0 || j >= k || floods_[size_t(j)].label != l) return;
                const int a = root(i), b = root(j);
                if (a != b) {
                    floods_[size_t(a)].group = b;
                    --groups;
                }
            });
            if (labelled > budget) return done(false);
            if (f.head < f.cells.size()) continue;
            f.dry = true;
            // Cut off once every flood of its group is dry.
            const int g = root(i);
            bool closed = true;
            for (int j = 0; j < k && closed; ++j)
                if (root(j) == g && !floods_[size_t(j)].dry) closed = false;
            if (!closed || groups == 1) continue;
            uint32_t cells = 0;
            const uint32_t kept = floods_[size_t(g)].label;
            for (int j = 0; j < k; ++j) {
                if (root(j) != g) continue;
                const Flood &h = floods_[size_t(j)];
                cells += uint32_t(h.cells.size());
                if (j == g) continue; // labelled `kept` already
                for (uint32_t v : h.cells) labels_.set(v, kept);
                unused_.push_back(h.label);
                --live_;
            }
            sizes_[kept] = cells;
            sizes_[from] -= cells;
            floods_[size_t(g)].retired = true;
            --groups;
        }
    }
    budget -= labelled;
    // The one group left is what remains of `from`.
    for (int i = 0; i < k; ++i) {
        const Flood &f = floods_[size_t(i)];
        if (floods_[size_t(root(i))].retired) continue;
        for (uint32_t v : f.cells) labels_.set(v, from);
        unused_.push_back(f.label);
        --live_;
    }
    return done(true);
}

// Several cells blocked at once (a region): the free cells beside any of
// them, still labelled, in pieces by straight moves among themselves, and
// the pieces of each component flooded as one cell's are. Every move the
// block removed touches a blocked cell, and a legal diagonal past a
// blocked corner has both its ends beside it, so a piece of a component
// the block cut off holds one of them. False (labels half done) past
// split_budget() cells, or past kMostPieces pieces of one component.
bool Components::split_block(const Grid &grid, const std::vector<uint32_t> &changed) {
    const int32_t s = grid.stride;
    const int32_t offsets[8] = {-s - 1, -s, -s + 1, -1, 1, s - 1, s, s + 1};
    ring_.clear();
    for (uint32_t c : changed) {
        if (!grid.blocked[c]) continue;
        for (int32_t o : offsets)
            if (labels_[c + uint32_t(o)] != 0) ring_.push_back(c + uint32_t(o));
    }
    std::sort(ring_.begin(), ring_.end());
    ring_.erase(std::unique(ring_.begin(), ring_.end()), ring_.end());
    const size_t n = ring_.size();
    ring_parent_.resize(n);
    for (size_t i = 0; i < n; ++i) ring_parent_[i] = uint32_t(i);
    auto root = [&](uint32_t i) {
        while (ring_parent_[i] != i) i = ring_parent_[i] = ring_parent_[ring_parent_[i]];
        return i;
    };
    // Straight neighbours: the next cell along the row, and below.
    for (size_t i = 0; i < n; ++i)
        for (uint32_t step : {uint32_t(1), uint32_t(s)}) {
            const auto at =
                std::lower_bound(ring_.begin() + ptrdiff_t(i), ring_.end(), ring_[i] + step);
            if (at == ring_.end() || *at != ring_[i] + step) continue;
            const uint32_t a = root(uint32_t(i)), b = root(uint32_t(at - ring_.begin()));
            if (a != b) ring_parent_[std::max(a, b)] = std::min(a, b);
        }
    // One cell a piece, by component (4-adjacent labelled cells share one).
    seeds_.clear();
    for (size_t i = 0; i < n; ++i)
        if (root(uint32_t(i)) == i) seeds_.push_back({labels_[ring_[i]], ring_[i]});
    std::sort(seeds_.begin(), seeds_.end());
    size_t budget = split_budget(grid);
    for (size_t i = 0; i < seeds_.size();) {
        size_t j = i;
        while (j < seeds_.size() && seeds_[j].first == seeds_[i].first) ++j;
        const size_t k = j - i;
        if (k > kMostPieces) return false;
        if (k > 1) {
            uint32_t piece[kMostPieces];
            for (size_t p = 0; p < k; ++p) piece[p] = seeds_[i + p].second;
            if (!flood_pieces(grid, seeds_[i].first, piece, int(k), budget)) return false;
        }
        i = j;
    }
    return true;
}

void Components::after_update(const Grid &grid, const std::vector<uint32_t> &changed) noexcept {
    if (stale_.load(std::memory_order_relaxed)) return; // recomputed when next read
    try {
        size_t blocked = 0;
        uint32_t from = 0; // the component of the (last) cell blocked
        for (uint32_t c : changed) {
            if (!grid.blocked[c]) continue;
            const uint32_t l = from = labels_[c];
            labels_.set(c, 0);
            if (--sizes_[l] == 0) {
                unused_.push_back(l);
                --live_;
            }
            ++blocked;
        }
        // What blocking split, settled on the cells that were free and
        // stay free (a cell freed by the same update is labelled 0 until
        // it joins, below): one cell by its 3x3 block, several by the
        // pieces beside all of them.
        bool ok = true;
        if (blocked == 1 && changed.size() == 1) ok = split(grid, changed[0], from);
        else if (blocked > 0) ok = split_block(grid, changed);
        if (!ok) {
            stale_.store(true, std::memory_order_release);
            return;
        }
        for (uint32_t c : changed)
            if (!grid.blocked[c]) join_freed(grid, c);
    } catch (...) {
        stale_.store(true, std::memory_order_release);
    }
}

} // namespace rsr
