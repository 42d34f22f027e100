// SPDX-License-Identifier: MIT
// Landmarks: a differential heuristic for the jump searches. For a few
// free cells L (the landmarks), each free cell c keeps D_L(c), its
// distance from L in integer units; then |D_L(g) - D_L(c)| scaled is a
// lower bound on the distance from c to the goal g, often far closer than
// the octile distance where walls make paths wind. What the search needs
// is weaker than exact distances, and that is what lets updates stay
// local: every D_L changes by at most its step's weight along every legal
// move ("1-Lipschitz"). Blocking a cell only removes moves, so it keeps
// that; freeing one adds moves, and the repair lowers what the new moves
// make too high, outwards from the freed cell (doc/design.md,
// "Landmarks", has the proof and the numbers).
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "structures/components.hpp"
#include "base/grid.hpp"

namespace rsr {

class Landmarks {
    struct HeapEntry {
        uint32_t dist, cell;
    };
    // The repairs' heaps put the least distance on top.
    static bool later(const HeapEntry &a, const HeapEntry &b) { return a.dist > b.dist; }

public:
    // At most this many landmarks; each costs 2 bytes a cell.
    static constexpr int kMost = 4;
    // Maps above this many cells get none: each landmark is a Dijkstra over
    // the whole map at rsr_preprocess.
    static constexpr size_t kMostCells = size_t(1) << 22;
    // A cell the landmark does not reach (another component), and the
    // largest distance kept (farther cells keep this: a cap keeps the
    // 1-Lipschitz property, it only weakens the bound out there).
    static constexpr uint16_t kUnreached = 0xFFFF, kCap = 0xFFFE;
    // An update lowers at most this many cells of each landmark (some 20
    // us), and none of one already under repair. A repair that needs more
    // is left for rsr_map_maintain, and the landmark is not trusted until
    // it is done: on a rooms map, where a freed wall cell opens a door, the
    // median repair lowers 50 cells, one in ten over 2,000, one in a
    // hundred over 40,000.
    static constexpr size_t kUpdateSteps = 256;
    // Each landmark's repair heap holds at most this many cells (a 32nd of
    // the map's, from 256 to 8192): the front of a repair, not all it
    // lowers. A landmark whose front outgrows it is dropped until
    // recompute() (rsr_map_maintain) or rsr_preprocess, and the others go on.
    static constexpr size_t kRepairCells = 8192;
    static size_t repair_room(size_t cells) {
        return std::clamp(cells / 32, size_t(256), size_t(kRepairCells));
    }
    // The bytes `count` landmarks take on a map of `cells` padded cells.
    static uint64_t bytes_for(size_t cells, int count) {
        return count <= 0 ? 0
                          : uint64_t(count) * (uint64_t(cells) * sizeof(uint16_t) +
                                               repair_room(cells) * sizeof(HeapEntry));
    }

    // Up to `count` landmarks (at most kMost) on the largest of grid's
    // components, chosen far apart (each the free cell farthest from those
    // before); 0 or a map above kMostCells: none. May throw (then
    // unchanged).
    void build(const Grid &grid, const Components &components, int count);
    // Landmarks in use: trusted, neither dropped nor under repair.
    int count() const;
    bool built() const { return count() > 0; }
    // Whether a repair is under way (see kUpdateSteps).
    bool repairing() const;
    // Reserves the repairs' heaps (a copied map's have no capacity): the
    // allocating half of an update or of maintenance, which may throw.
    void prepare_update() {
        for (int l = 0; l < stride_; ++l)
            if ((live_ >> l) & 1) heaps_[l].reserve(room_);
    }
    // The cells `changed` changed, and grid holds their new state: lowers
    // what the moves into freed cells make too high, kUpdateSteps cells a
    // landmark at most (a landmark under repair only takes the new seeds).
    // Cannot fail: the heaps were reserved by prepare_update (a landmark
    // whose repair outgrows its heap is dropped).
    void update(const Grid &grid, const std::vector<uint32_t> &changed) noexcept;
    // Goes on with the repairs under way, at most `steps` cells a landmark;
    // false while any is left. Cannot fail (prepare_update first).
    bool repair(const Grid &grid, size_t steps) noexcept;
    // Whether slot l's values are less than exact: a repair under way, the
    // landmark dropped, or a cell blocked since they were (blocking leaves
    // values that are still bounds, only weaker: on a maze, where a wall
    // across a corridor is a long way round, after 1,000 random toggles
    // the search answered 1.6-2.6 times slower than on fresh values).
    bool inexact(int l) const { return !trusted(l) || ((loose_ >> l) & 1); }
    // Slot l's landmark placed again as build() would place it now (on the
    // rim of the largest component, or farthest from the exact landmarks
    // of the slots before), its distances computed exact, and the landmark
    // trusted (a dropped one too): passes over the map's cells and one
    // Dial's Dijkstra, spread over calls. Each call does about `units` of
    // work (a cell read by a pass: 1; a cell taken from the Dijkstra's
    // buckets: kSettleUnits), takes what it did off `units`, and returns
    // true once the slot is exact. The work under way is slot l's until a
    // call for another slot, an update (update()) or a copy of the
    // landmarks starts it again; from the pass that writes the slot's
    // values on, the slot is not trusted (and *was_in_use is set when it
    // was). May throw std::bad_alloc: then the landmark is dropped
    // (untrusted) and its work starts again at the next call.
    bool recompute(const Grid &grid, const Components &components, int l, size_t &units,
                   bool *was_in_use = nullptr);
    // All of it at once.
    void recompute(const Grid &grid, const Components &components, int l) {
        size_t units = SIZE_MAX;
        recompute(grid, components, l, units);
    }
    // (An enum: a constant that never becomes an object, so never a symbol.)
    enum : size_t { kSettleUnits = 8 };
    // The slot recompute() works on, -1 when none is under way.
    int recomputing() const { return redo_.state ? redo_.state->slot : -1; }
    // The first slot whose values are less than exact, -1 when none.
    int first_inexact() const {
        for (int l = 0; l < stride_; ++l)
            if (inexact(l)) return l;
        return -1;
    }
    size_t memory_bytes() const {
        return dist_.capacity() * sizeof(uint16_t) +
               room_ * sizeof(HeapEntry) * size_t(__builtin_popcount(live_)) + redo_.memory_bytes();
    }
    // The landmarks' cells (padded indices), dropped ones included.
    const std::vector<uint32_t> &cells() const { return cells_; }
    // What tests read back: the slots built, whether slot l is trusted, its
    // value at padded cell c, and a move's weight (lib/base/grid.hpp's Move).
    int slots() const { return stride_; }
    bool trusted(int l) const { return ((live_ >> l) & 1) && heaps_[l].empty(); }
    uint16_t value(int l, uint32_t c) const {
        return dist_[size_t(c) * size_t(stride_) + size_t(l)];
    }
    uint32_t weight(int move) const { return move < 4 ? straight_ : diagonal_; }

    // What a search towards one goal reads, by value (see CorridorBound::View).
    struct Goal {
        const uint16_t *dist = nullptr;
        size_t stride = 0;
        int n = 0; // landmarks that reach the goal (none: no bound)
        uint8_t slot[kMost] = {};
        int32_t at_goal[kMost] = {};
        double scale = 0; // distance a unit stands for at least
        // The bound from padded cell c, in the goal's component.
        [[gnu::always_inline]] double from(uint32_t c) const {
            const uint16_t *d = dist + size_t(c) * stride;
            int32_t best = 0;
            for (int i = 0; i < n; ++i) {
                int32_t diff = int32_t(d[slot[i]]) - at_goal[i];
                diff = diff < 0 ? -diff : diff;
                best = diff > best ? diff : best;
            }
            return double(best) * scale;
        }
    };
    Goal towards(uint32_t goal) const;

private:
    // The cell of component `largest` farthest from its centre: where the
    // first landmark goes.
    static uint32_t rim(const Grid &grid, const Components &components, uint32_t largest);
    // Where the landmark of slot l goes after the first: the free cell
    // farthest from the exact landmarks of the slots before it (the last of
    // equals in cell order), that distance in far; UINT32_MAX where they
    // reach no cell.
    uint32_t farthest(const Grid &grid, int l, uint32_t &far) const;
    // Dial's Dijkstra from source into dist[c * stride] for every padded
    // cell c, distances above cap kept as cap, T(~0) where not reached.
    template <bool kEight, class T>
    void dial(const Grid &grid, uint32_t source, T *dist, size_t stride, T cap) const;
    // Seeds landmark l's repair with the moves into the freed cells of
    // `changed`; then lower() goes on with it for at most `steps` cells.
    // Both false when its heap is full (the landmark is then dropped).
    template <bool kEight>
    bool seed(const Grid &grid, int l, const std::vector<uint32_t> &changed) noexcept;
    template <bool kEight>
    bool lower(const Grid &grid, int l, size_t steps) noexcept;
    bool push(int l, uint32_t dist, uint32_t cell) noexcept;
    uint16_t &slot(int l, uint32_t c) { return dist_[size_t(c) * size_t(stride_) + size_t(l)]; }
    void drop(int l) noexcept;

    // A recompute() spread over calls: where it is. Not copied with its
    // landmarks (a copy starts its own).
    struct Redo {
        int slot = -1;
        int phase = 0;
        uint32_t cursor = 0;  // the next cell of a pass
        uint32_t largest = 0; // the largest component's label
        uint32_t source = 0, pick = UINT32_MAX, far = 0;
        int64_t sx = 0, sy = 0, n = 0; // the rim's centre, summed
        int32_t cx = 0, cy = 0;
        double far_first = -1;
        uint32_t now = 0;             // the Dijkstra's bucket
        size_t next = 0, pending = 0; // its next entry there, entries left
        std::vector<uint32_t> buckets[32];
        size_t memory_bytes() const {
            size_t b = sizeof *this;
            for (const std::vector<uint32_t> &v : buckets) b += v.capacity() * sizeof(uint32_t);
            return b;
        }
    };
    struct RedoUnderWay {
        std::unique_ptr<Redo> state;
        RedoUnderWay() noexcept = default;
        RedoUnderWay(const RedoUnderWay &) noexcept {}
        RedoUnderWay &operator=(const RedoUnderWay &) noexcept {
            state.reset();
            return *this;
        }
        RedoUnderWay(RedoUnderWay &&) noexcept = default;
        RedoUnderWay &operator=(RedoUnderWay &&) noexcept = default;
        size_t memory_bytes() const { return state ? state->memory_bytes() : 0; }
    };
    // One step of recompute's Dijkstra: at most `units` of work.
    template <bool kEight>
    bool dial_step(const Grid &grid, Redo &r, size_t &units);

    RedoUnderWay redo_;
    int stride_ = 0;                       // slots a cell (the landmarks built)
    uint8_t live_ = 0;                     // bit l: landmark l is built and not dropped
    uint8_t loose_ = 0;                    // bit l: a cell blocked since l's values were exact
    uint32_t straight_ = 1, diagonal_ = 1; // a move's weight in units
    double scale_ = 1;           // min(1 / straight_, sqrt 2 / diagonal_) (1 on 4-connected maps)
    std::vector<uint16_t> dist_; // padded cell * stride_ + landmark
    std::vector<uint32_t> cells_;
    size_t room_ = 0; // repair_room of the map
    // Each landmark's repair under way (empty: none), room_ reserved.
    std::vector<HeapEntry> heaps_[kMost];
};

} // namespace rsr
