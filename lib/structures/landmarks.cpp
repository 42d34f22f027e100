// SPDX-License-Identifier: MIT
#include "structures/landmarks.hpp"

#include <algorithm>

namespace rsr {

namespace {

constexpr uint32_t kFar = UINT32_MAX; // not reached (a Dijkstra's own marker)

// The weights of a straight and a diagonal move, finest first. A unit then
// stands for at least min(1 / straight, sqrt 2 / diagonal) of distance,
// which is what makes |D(c) - D(goal)| times it a lower bound; 17 / 12
// differs from sqrt 2 by 0.2%, 7 / 5 by 1%. A map takes the finest whose
// distances fit in 16 bits.
struct Weights {
    uint32_t straight, diagonal;
};
constexpr Weights kEightWeights[] = {{12, 17}, {5, 7}, {2, 3}, {1, 1}};

// Offers every legal move from padded cell u, settled at distance now, to
// relax(v, distance) with the straight and diagonal weights: the one step
// of both Dial's Dijkstras (the whole map at once, and in steps).
template <bool kEight, class Relax>
void relax_moves(const uint8_t *blocked, uint32_t u, uint32_t stride, uint32_t now, uint32_t ws,
                 uint32_t wd, Relax &&relax) {
    const uint32_t n = u - stride, so = u + stride;
    relax(n, now + ws);
    relax(so, now + ws);
    relax(u - 1, now + ws);
    relax(u + 1, now + ws);
    if (!kEight) return;
    // No corner cutting: a diagonal passes two free cells.
    const bool fn = !blocked[n], fs = !blocked[so], fw = !blocked[u - 1], fe = !blocked[u + 1];
    if (fn && fw) relax(n - 1, now + wd);
    if (fn && fe) relax(n + 1, now + wd);
    if (fs && fw) relax(so - 1, now + wd);
    if (fs && fe) relax(so + 1, now + wd);
}

} // namespace

int Landmarks::count() const {
    int n = 0;
    for (int l = 0; l < stride_; ++l) n += trusted(l);
    return n;
}

template <bool kEight, class T>
void Landmarks::dial(const Grid &grid, uint32_t source, T *dist, size_t stride, T cap) const {
    // Dial's buckets: every weight is below 32, so the open distances span
    // fewer than 32 values, a bucket each, taken in turn. Blocked cells
    // start at 0, so that no move lowers them: the test for a better
    // distance is the test for a free cell too. Distances above cap are
    // cap (which keeps every move's change within its weight).
    constexpr T far = T(~T(0));
    const uint8_t *blocked = grid.blocked.data();
    auto at = [&](uint32_t c) -> T & { return dist[size_t(c) * stride]; };
    for (uint32_t c = 0; c < grid.cells(); ++c) at(c) = blocked[c] ? 0 : far;
    std::vector<uint32_t> buckets[32];
    at(source) = 0;
    buckets[0].push_back(source);
    size_t pending = 1;
    const int32_t s = grid.stride;
    const uint32_t ws = straight_, wd = diagonal_;
    for (uint32_t now = 0; pending > 0; ++now) {
        std::vector<uint32_t> &here = buckets[now & 31];
        // A move lands at least one unit on, never in this bucket.
        for (size_t i = 0; i < here.size(); ++i) {
            const uint32_t u = here[i];
            if (at(u) != std::min<uint32_t>(now, cap)) continue; // lowered since it was put here
            auto relax = [&](uint32_t v, uint32_t d) {
                if (d > cap) d = cap;
                if (d < at(v)) {
                    at(v) = T(d);
                    buckets[d & 31].push_back(v);
                    ++pending;
                }
            };
            relax_moves<kEight>(blocked, u, uint32_t(s), now, ws, wd, relax);
        }
        pending -= here.size();
        here.clear();
    }
    // The source was the only free cell at 0; blocked ones go back to far.
    for (uint32_t c = 0; c < grid.cells(); ++c)
        if (blocked[c]) at(c) = far;
}

uint32_t Landmarks::rim(const Grid &grid, const Components &components, uint32_t largest) {
    // The cell of the component farthest from its centre (a Dijkstra from
    // anywhere would find the rim too, at the cost of one more).
    auto each_cell = [&](auto &&f) { // f(cell, x, y) for the component's cells
        for (int32_t y = 0; y < grid.height; ++y)
            for (uint32_t c = grid.index(0, y), x = 0; x < uint32_t(grid.width); ++x, ++c)
                if (!grid.blocked[c] && components.label(grid, c) == largest) f(c, int32_t(x), y);
    };
    int64_t sx = 0, sy = 0, n = 0;
    each_cell([&](uint32_t, int32_t x, int32_t y) { sx += x, sy += y, ++n; });
    const int32_t cx = int32_t(sx / n), cy = int32_t(sy / n);
    uint32_t first = 0;
    double far_first = -1;
    each_cell([&](uint32_t c, int32_t x, int32_t y) {
        const double d = grid_distance(x - cx, y - cy, grid.eight);
        if (d > far_first) far_first = d, first = c;
    });
    return first;
}

uint32_t Landmarks::farthest(const Grid &grid, int l, uint32_t &far) const {
    int exact[kMost], n = 0;
    for (int k = 0; k < l; ++k)
        if (!inexact(k)) exact[n++] = k;
    uint32_t pick = UINT32_MAX;
    far = 0;
    // Blocked cells and cells the landmarks do not reach hold kUnreached.
    const uint16_t *d = dist_.data();
    for (uint32_t c = 0; c < grid.cells(); ++c, d += stride_) {
        uint32_t near = kUnreached;
        for (int i = 0; i < n; ++i) near = std::min<uint32_t>(near, d[exact[i]]);
        if (near != kUnreached && near >= far) far = near, pick = c;
    }
    return pick;
}

void Landmarks::build(const Grid &grid, const Components &components, int count) {
    Landmarks made;
    count = std::min(count, int(kMost));
    const uint32_t largest = count > 0 && grid.cells() <= kMostCells ? components.largest(grid) : 0;
    if (largest == 0) {
        *this = std::move(made);
        return;
    }
    const bool eight = grid.eight;
    auto run = [&](uint32_t source, std::vector<uint32_t> &dist) {
        dist.resize(grid.cells());
        if (eight) made.dial<true>(grid, source, dist.data(), 1, kFar - 1);
        else made.dial<false>(grid, source, dist.data(), 1, kFar - 1);
    };
    // The first landmark on the rim of the largest component.
    const uint32_t first = rim(grid, components, largest);
    // Units fine enough for the map: its first landmark's distances decide
    // (the farthest of any landmark is at most twice as far).
    std::vector<uint32_t> dist;
    if (eight) {
        made.straight_ = kEightWeights[0].straight, made.diagonal_ = kEightWeights[0].diagonal;
        run(first, dist);
        uint32_t far = 0;
        for (uint32_t d : dist)
            if (d != kFar) far = std::max(far, d);
        for (const Weights &w : kEightWeights) {
            made.straight_ = w.straight, made.diagonal_ = w.diagonal;
            if (uint64_t(far) * 2 * w.straight / kEightWeights[0].straight <= kCap) break;
        }
        made.scale_ = std::min(1.0 / double(made.straight_), kSqrt2 / double(made.diagonal_));
    }
    // Each landmark after the first the cell farthest from those before:
    // far apart, on the map's rim, where the bound is best.
    made.stride_ = count;
    made.dist_.assign(grid.cells() * size_t(count), uint16_t(kUnreached));
    uint32_t pick = first;
    for (int l = 0; l < count; ++l) {
        if (l > 0 || made.straight_ != kEightWeights[0].straight || !eight) run(pick, dist);
        made.cells_.push_back(pick);
        made.live_ |= uint8_t(1u << l);
        uint16_t *out = made.dist_.data() + l;
        for (uint32_t c = 0; c < grid.cells(); ++c, out += count)
            if (dist[c] != kFar) *out = uint16_t(std::min<uint32_t>(dist[c], kCap));
        uint32_t far = 0;
        pick = made.farthest(grid, l + 1, far);
        if (far == 0) break; // every cell of the component is a landmark
    }
    // A component of fewer cells than landmarks: as many slots as were
    // placed (a slot never placed would wait for maintenance for ever).
    const int placed = int(made.cells_.size());
    if (placed < count) {
        std::vector<uint16_t> kept(grid.cells() * size_t(placed));
        for (size_t c = 0; c < grid.cells(); ++c)
            for (int l = 0; l < placed; ++l)
                kept[c * size_t(placed) + size_t(l)] = made.dist_[c * size_t(count) + size_t(l)];
        made.dist_.swap(kept);
        made.stride_ = placed;
    }
    made.room_ = repair_room(grid.cells());
    for (int l = 0; l < placed; ++l) made.heaps_[l].reserve(made.room_);
    *this = std::move(made);
}

Landmarks::Goal Landmarks::towards(uint32_t goal) const {
    Goal g;
    g.dist = dist_.data();
    g.stride = size_t(stride_);
    g.scale = scale_;
    for (int l = 0; l < stride_; ++l) {
        if (!trusted(l)) continue;
        const uint16_t d = dist_[size_t(goal) * size_t(stride_) + size_t(l)];
        // Not reached: the goal's component has no distances from it.
        if (d == kUnreached) continue;
        g.slot[g.n] = uint8_t(l);
        g.at_goal[g.n] = d;
        ++g.n;
    }
    return g;
}

bool Landmarks::repairing() const {
    for (int l = 0; l < stride_; ++l)
        if (((live_ >> l) & 1) && !heaps_[l].empty()) return true;
    return false;
}

bool Landmarks::push(int l, uint32_t dist, uint32_t cell) noexcept {
    std::vector<HeapEntry> &heap = heaps_[l];
    if (heap.size() == room_) return false;
    heap.push_back({dist, cell}); // within the capacity reserved
    std::push_heap(heap.begin(), heap.end(), later);
    return true;
}

void Landmarks::drop(int l) noexcept {
    live_ &= uint8_t(~(1u << l));
    heaps_[l].clear();
}

template <bool kEight>
bool Landmarks::seed(const Grid &grid, int l, const std::vector<uint32_t> &changed) noexcept {
    auto at = [&](uint32_t c) -> uint16_t & { return slot(l, c); };
    // A freed cell's old value means nothing (its neighbours may have
    // changed since it was blocked): it starts unreached, and every free
    // neighbour, with the value it has, seeds the lowering. The moves an
    // update adds all join a freed cell to a neighbour, or two of its
    // straight neighbours by a diagonal past it: both ends are seeds.
    for (uint32_t c : changed)
        if (!grid.blocked[c]) at(c) = kUnreached;
    for (uint32_t c : changed) {
        if (grid.blocked[c]) continue;
        bool ok = true;
        grid.for_each_legal_move<kEight>(c, [&](int m) {
            const uint32_t v = uint32_t(int64_t(c) + grid.offset(m));
            if (ok && at(v) != kUnreached) ok = push(l, at(v), v);
        });
        if (!ok) return false;
    }
    return true;
}

template <bool kEight>
bool Landmarks::lower(const Grid &grid, int l, size_t steps) noexcept {
    auto at = [&](uint32_t c) -> uint16_t & { return slot(l, c); };
    // Dijkstra's order from the seeds: each cell lowered to the least its
    // moves allow, outwards until nothing changes. The heap keeps what is
    // left for the next call; the landmark is trusted again once it is
    // empty, whatever updates came between (a cell blocked since lost its
    // moves, one freed since seeded its own).
    std::vector<HeapEntry> &heap = heaps_[l];
    for (size_t done = 0; !heap.empty() && done < steps;) {
        std::pop_heap(heap.begin(), heap.end(), later);
        const HeapEntry e = heap.back();
        heap.pop_back();
        if (e.dist != at(e.cell) || grid.blocked[e.cell]) continue; // lowered again, or blocked
        ++done;
        bool ok = true;
        grid.for_each_legal_move<kEight>(e.cell, [&](int m) {
            const uint32_t v = uint32_t(int64_t(e.cell) + grid.offset(m));
            const uint32_t d = std::min<uint32_t>(e.dist + (m < 4 ? straight_ : diagonal_), kCap);
            if (ok && d < at(v)) { // kUnreached is above every value
                at(v) = uint16_t(d);
                ok = push(l, d, v);
            }
        });
        if (!ok) return false;
    }
    return true;
}

void Landmarks::update(const Grid &grid, const std::vector<uint32_t> &changed) noexcept {
    // A recompute under way read the cells as they were: it starts again
    // (its slot, already dropped if its values were being written, stays
    // so until then).
    if (redo_.state) redo_.state->phase = 0, redo_.state->cursor = 0;
    bool freed = false, blocked = false;
    for (uint32_t c : changed) (grid.blocked[c] ? blocked : freed) = true;
    // Blocking only removes moves: the values stay bounds, lower than the
    // distances now are.
    if (blocked) loose_ = live_;
    if (!freed) return;
    for (int l = 0; l < stride_; ++l) {
        if (!((live_ >> l) & 1)) continue;
        // A landmark already under repair only takes the new seeds: under
        // steady churn every update would otherwise pay for the last big
        // one (the median update of 16room_000 went from 1.7 to 42 us).
        const bool idle = heaps_[l].empty();
        const bool ok =
            grid.eight
                ? seed<true>(grid, l, changed) && (!idle || lower<true>(grid, l, kUpdateSteps))
                : seed<false>(grid, l, changed) && (!idle || lower<false>(grid, l, kUpdateSteps));
        if (!ok) drop(l);
    }
}

template <bool kEight>
bool Landmarks::dial_step(const Grid &grid, Redo &r, size_t &units) {
    // dial()'s loop on slot r.slot, stopped and taken up again between
    // entries of a bucket.
    constexpr uint32_t cap = kCap;
    const uint8_t *blocked = grid.blocked.data();
    uint16_t *dist = dist_.data() + r.slot;
    const size_t stride = size_t(stride_);
    auto at = [&](uint32_t c) -> uint16_t & { return dist[size_t(c) * stride]; };
    const int32_t s = grid.stride;
    const uint32_t ws = straight_, wd = diagonal_;
    bool first = true;
    while (r.pending > 0) {
        std::vector<uint32_t> &here = r.buckets[r.now & 31];
        for (; r.next < here.size(); ++r.next) {
            // A step given less than an entry's units still takes one.
            if (units < kSettleUnits && !first) {
                units = 0;
                return false;
            }
            units -= std::min<size_t>(units, kSettleUnits);
            first = false;
            const uint32_t u = here[r.next], now = r.now;
            if (at(u) != std::min<uint32_t>(now, cap)) continue; // lowered since it was put here
            auto relax = [&](uint32_t v, uint32_t d) {
                if (d > cap) d = cap;
                if (d < at(v)) {
                    at(v) = uint16_t(d);
                    r.buckets[d & 31].push_back(v);
                    ++r.pending;
                }
            };
            relax_moves<kEight>(blocked, u, uint32_t(s), now, ws, wd, relax);
        }
        if (units == 0) return false;
        --units; // the step to the next bucket
        r.pending -= here.size();
        here.clear();
        r.next = 0;
        ++r.now;
    }
    return true;
}

bool Landmarks::recompute(const Grid &grid, const Components &components, int l, size_t &units,
                          bool *was_in_use) {
    // Placed as rsr_preprocess would place it now: where updates moved the
    // walls, a landmark left where it was steers worse (on a 1-wide maze
    // after 1,000 random toggles, 1.4 times as slow as a fresh
    // preprocess's). The first on the rim of the largest component; each
    // other the free cell farthest from the exact landmarks before it
    // (computed again first, in slot order), which read here as they would
    // have in the build. A map with no free cell: a landmark that reaches
    // no cell. The same passes as build()'s, each one cut between cells.
    enum { kStart, kFarthest, kRimSum, kRimFar, kInit, kDial, kFinish };
    if (!redo_.state) redo_.state = std::make_unique<Redo>();
    Redo &r = *redo_.state;
    if (r.slot != l) {
        r.slot = l;
        r.phase = kStart;
    }
    const uint32_t cells = uint32_t(grid.cells());
    // A pass over the cells from r.cursor, f(c) each, while units last;
    // true once it reached the end (the cursor then back at 0).
    auto pass = [&](auto &&f) {
        const uint32_t end = uint32_t(std::min<uint64_t>(cells, uint64_t(r.cursor) + units));
        for (uint32_t c = r.cursor; c < end; ++c) f(c);
        units -= end - r.cursor;
        r.cursor = end;
        if (end < cells) return false;
        r.cursor = 0;
        return true;
    };
    auto finish = [&] {
        cells_[size_t(l)] = r.source;
        heaps_[l].clear();
        live_ |= uint8_t(1u << l);
        loose_ &= uint8_t(~(1u << l));
        r.slot = -1;
        r.phase = kStart;
        return true;
    };
    try {
        while (units > 0) switch (r.phase) {
            case kStart:
                for (std::vector<uint32_t> &b : r.buckets) b.clear();
                r.cursor = 0, r.pick = UINT32_MAX, r.far = 0, r.source = 0;
                r.sx = r.sy = r.n = 0, r.far_first = -1;
                heaps_[l].reserve(room_); // a dropped landmark's heap
                r.largest = components.largest(grid);
                --units;
                r.phase = !r.largest ? kInit : l > 0 ? kFarthest : kRimSum;
                break;
            case kFarthest: {
                // farthest(): the last of the farthest free cells from the
                // exact landmarks before l (blocked and unreached cells
                // hold kUnreached).
                int exact[kMost], k = 0;
                for (int j = 0; j < l; ++j)
                    if (!inexact(j)) exact[k++] = j;
                const uint16_t *d = dist_.data();
                const bool done = pass([&](uint32_t c) {
                    uint32_t near = kUnreached;
                    for (int i = 0; i < k; ++i)
                        near = std::min<uint32_t>(
                            near, d[size_t(c) * size_t(stride_) + size_t(exact[i])]);
                    if (near != kUnreached && near >= r.far) r.far = near, r.pick = c;
                });
                if (done) {
                    r.source = r.pick;
                    r.phase = r.pick != UINT32_MAX ? kInit : kRimSum;
                }
                break;
            }
            case kRimSum:
                // rim(): the component's centre, then its cell farthest from it.
                if (pass([&](uint32_t c) {
                        if (grid.blocked[c] || components.label(grid, c) != r.largest) return;
                        r.sx += grid.x_of(c), r.sy += grid.y_of(c), ++r.n;
                    })) {
                    r.cx = int32_t(r.sx / r.n), r.cy = int32_t(r.sy / r.n);
                    r.phase = kRimFar;
                }
                break;
            case kRimFar:
                if (pass([&](uint32_t c) {
                        if (grid.blocked[c] || components.label(grid, c) != r.largest) return;
                        const double d =
                            grid_distance(grid.x_of(c) - r.cx, grid.y_of(c) - r.cy, grid.eight);
                        if (d > r.far_first) r.far_first = d, r.source = c;
                    }))
                    r.phase = kInit;
                break;
            case kInit: {
                // From here on the slot's values are being written: not
                // trusted until done.
                if (r.cursor == 0) {
                    if (was_in_use && trusted(l)) *was_in_use = true;
                    drop(l);
                }
                const uint8_t *blocked = grid.blocked.data();
                uint16_t *out = dist_.data() + l;
                const size_t stride = size_t(stride_);
                const bool done = pass([&](uint32_t c) {
                    out[size_t(c) * stride] = r.largest && blocked[c] ? 0 : kUnreached;
                });
                if (done) {
                    if (!r.largest) return finish(); // nothing blocked to set back
                    out[size_t(r.source) * stride] = 0;
                    r.buckets[0].push_back(r.source);
                    r.pending = 1, r.now = 0, r.next = 0;
                    r.phase = kDial;
                }
                break;
            }
            case kDial:
                if (grid.eight ? dial_step<true>(grid, r, units) : dial_step<false>(grid, r, units))
                    r.phase = kFinish;
                break;
            case kFinish: {
                // The blocked cells, 0 for the Dijkstra, back to unreached.
                const uint8_t *blocked = grid.blocked.data();
                uint16_t *out = dist_.data() + l;
                const size_t stride = size_t(stride_);
                if (pass([&](uint32_t c) {
                        if (blocked[c]) out[size_t(c) * stride] = kUnreached;
                    }))
                    return finish();
                break;
            }
            }
    } catch (...) { // half written: not used until computed again
        drop(l);
        r.slot = -1;
        r.phase = kStart;
        throw;
    }
    return false;
}

bool Landmarks::repair(const Grid &grid, size_t steps) noexcept {
    for (int l = 0; l < stride_; ++l) {
        if (!((live_ >> l) & 1) || heaps_[l].empty()) continue;
        if (!(grid.eight ? lower<true>(grid, l, steps) : lower<false>(grid, l, steps))) drop(l);
    }
    return !repairing();
}

} // namespace rsr
