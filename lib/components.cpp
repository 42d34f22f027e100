// SPDX-License-Identifier: MIT
#include "components.hpp"

#include <algorithm>

namespace rsr {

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
    labels_.swap(copy.labels_);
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
        sizes_.push_back(0);
    }
    ++live_;
    return id;
}

template <bool kEight>
void Components::relabel(const Grid &grid, uint32_t c, uint32_t from, uint32_t to) const {
    stack_.clear();
    stack_.push_back(c);
    labels_[c] = to;
    uint32_t n = 1;
    while (!stack_.empty()) {
        const uint32_t u = stack_.back();
        stack_.pop_back();
        grid.for_each_legal_move<kEight>(u, [&](int m) {
            const uint32_t v = u + uint32_t(grid.offset(m));
            if (labels_[v] != from) return;
            labels_[v] = to;
            ++n;
            stack_.push_back(v);
        });
    }
    sizes_[to] += n;
}

void Components::recompute(const Grid &grid) const {
    // Built aside, so that a failed allocation leaves the old (stale) ones.
    std::vector<uint32_t> fresh;
    assign_cells(fresh, grid.cells(), uint32_t(0));
    std::vector<uint32_t> sizes(1, 0); // label 0: blocked
    stack_.reserve(1024);
    labels_.swap(fresh);
    sizes_.swap(sizes);
    unused_.clear();
    live_ = 0;
    // Unvisited free cells are marked with a label no component has.
    const uint32_t unvisited = UINT32_MAX;
    for (int32_t y = 0; y < grid.height; ++y)
        for (int32_t x = 0; x < grid.width; ++x)
            if (grid.free_at(x, y)) labels_[grid.index(x, y)] = unvisited;
    for (int32_t y = 0; y < grid.height; ++y)
        for (int32_t x = 0; x < grid.width; ++x) {
            const uint32_t c = grid.index(x, y);
            if (labels_[c] != unvisited) continue;
            const uint32_t id = new_label();
            if (grid.eight) relabel<true>(grid, c, unvisited, id);
            else relabel<false>(grid, c, unvisited, id);
        }
}

// A freed cell joins the components of its legal neighbours: it takes the
// largest one's label and the others are relabelled into it.
void Components::join_freed(const Grid &grid, uint32_t c) {
    uint32_t near[8], via[8];
    int n = 0;
    grid.for_each_legal_move<true>(c, [&](int m) {
        if (!grid.eight && m >= kNorthWest) return;
        const uint32_t v = c + uint32_t(grid.offset(m));
        const uint32_t l = labels_[v];
        if (l == 0 || std::find(near, near + n, l) != near + n) return;
        near[n] = l;
        via[n++] = v;
    });
    if (n == 0) {
        const uint32_t id = new_label();
        labels_[c] = id;
        sizes_[id] = 1;
        return;
    }
    int keep = 0;
    for (int i = 1; i < n; ++i)
        if (sizes_[near[i]] > sizes_[near[keep]]) keep = i;
    const uint32_t to = near[keep];
    labels_[c] = to;
    ++sizes_[to];
    for (int i = 0; i < n; ++i) {
        if (i == keep) continue;
        const uint32_t from = near[i];
        if (grid.eight) relabel<true>(grid, via[i], from, to);
        else relabel<false>(grid, via[i], from, to);
        sizes_[from] = 0;
        unused_.push_back(from);
        --live_;
    }
}

// Whether the free cells of the 3x3 block around c (now blocked) are
// connected by legal moves among themselves. Every move that blocking c
// removed joins two of them (or touches c), so then no component split.
bool Components::ring_stays_connected(const Grid &grid, uint32_t c) const {
    const int32_t s = grid.stride;
    const int32_t offsets[8] = {-s - 1, -s, -s + 1, -1, 1, s - 1, s, s + 1};
    uint32_t ring[8];
    int n = 0;
    for (int32_t o : offsets)
        if (!grid.blocked[c + uint32_t(o)]) ring[n++] = c + uint32_t(o);
    if (n <= 1) return true;
    bool seen[8] = {true};
    int work[8] = {0}, top = 1, reached = 1;
    while (top > 0) {
        const uint32_t u = ring[work[--top]];
        auto visit = [&](int m) {
            const uint32_t v = u + uint32_t(grid.offset(m));
            for (int i = 0; i < n; ++i)
                if (ring[i] == v && !seen[i]) {
                    seen[i] = true;
                    work[top++] = i;
                    ++reached;
                }
        };
        if (grid.eight) grid.for_each_legal_move<true>(u, visit);
        else grid.for_each_legal_move<false>(u, visit);
    }
    return reached == n;
}

void Components::after_update(const Grid &grid, const std::vector<uint32_t> &changed) noexcept {
    if (stale_.load(std::memory_order_relaxed)) return; // recomputed when next read
    try {
        size_t blocked = 0;
        for (uint32_t c : changed) {
            if (!grid.blocked[c]) continue;
            const uint32_t l = labels_[c];
            labels_[c] = 0;
            if (--sizes_[l] == 0) {
                unused_.push_back(l);
                --live_;
            }
            ++blocked;
        }
        // One blocked cell whose surroundings stay connected splits nothing;
        // any other blocking may split (a corridor closed from both ends).
        if (blocked > 1 || (blocked == 1 && (changed.size() > 1 ||
                                             !ring_stays_connected(grid, changed[0])))) {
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
