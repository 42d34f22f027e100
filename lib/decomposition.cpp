// SPDX-License-Identifier: MIT
// Greedy rectangle decomposition (after the RSR authors' HOG code: grow the
// largest clearance square from a seed, extend it along one axis, take the
// largest first), followed by merging rectangles that share a whole side.
#include "decomposition.hpp"

#include <algorithm>

namespace rsr {

namespace {

struct Box {
    int32_t x0, y0, x1, y1;
};

Box clip(const Grid &grid, int32_t x0, int32_t y0, int32_t x1, int32_t y1) {
    return {std::max(x0, 0), std::max(y0, 0), std::min(x1, grid.width - 1),
            std::min(y1, grid.height - 1)};
}

} // namespace

int32_t Decomposition::new_rect(const Grid &grid, Rect r) {
    int32_t id;
    if (!free_ids.empty()) {
        id = free_ids.back();
        free_ids.pop_back();
        rects[size_t(id)] = r;
    } else {
        id = int32_t(rects.size());
        rects.push_back(r);
    }
    for (int32_t y = r.y0; y <= r.y1; ++y) {
        int32_t *row = &rect_of[grid.index(0, y)];
        std::fill(row + r.x0, row + r.x1 + 1, id);
    }
    ++live_rects;
    return id;
}

void Decomposition::remove_rect(const Grid &grid, int32_t id) {
    Rect &r = rects[size_t(id)];
    for (int32_t y = r.y0; y <= r.y1; ++y) {
        int32_t *row = &rect_of[grid.index(0, y)];
        std::fill(row + r.x0, row + r.x1 + 1, -1);
    }
    r = Rect{0, 0, -1, -1};
    free_ids.push_back(id);
    --live_rects;
}

void Decomposition::cover_region(const Grid &grid, int32_t ax0, int32_t ay0, int32_t ax1,
                                 int32_t ay1) {
    const Box b = clip(grid, ax0, ay0, ax1, ay1);
    if (b.x0 > b.x1 || b.y0 > b.y1) return;
    const int32_t bw = b.x1 - b.x0 + 1, bh = b.y1 - b.y0 + 1;
    auto avail = [&](int32_t x, int32_t y) {
        uint32_t c = grid.index(x, y);
        return !grid.blocked[c] && rect_of[c] < 0;
    };

    // Run lengths to the right and down, and the largest free square with
    // its top-left corner at each cell, all within the box.
    const size_t n = size_t(bw) * size_t(bh);
    std::vector<int32_t> right(n), down(n), square(n);
    for (int32_t y = b.y1; y >= b.y0; --y) {
        for (int32_t x = b.x1; x >= b.x0; --x) {
            size_t i = size_t(y - b.y0) * size_t(bw) + size_t(x - b.x0);
            if (!avail(x, y)) {
                right[i] = down[i] = square[i] = 0;
                continue;
            }
            bool has_r = x < b.x1, has_d = y < b.y1;
            right[i] = 1 + (has_r ? right[i + 1] : 0);
            down[i] = 1 + (has_d ? down[i + size_t(bw)] : 0);
            int32_t s = 0;
            if (has_r && has_d)
                s = std::min({square[i + 1], square[i + size_t(bw)], square[i + size_t(bw) + 1]});
            square[i] = 1 + s;
        }
    }

    // Max-heap of seeds keyed by an upper bound of the area their rectangle
    // can reach (it only shrinks as cells are taken); ties go to the first
    // cell in row-major order, which keeps the result deterministic.
    auto key = [](uint64_t area, size_t i) { return (area << 32) | (0xffffffffu - uint32_t(i)); };
    std::vector<uint64_t> heap;
    for (size_t i = 0; i < n; ++i)
        if (square[i] > 0)
            heap.push_back(key(uint64_t(square[i]) * uint64_t(std::max(right[i], down[i])), i));
    std::make_heap(heap.begin(), heap.end());

    while (!heap.empty()) {
        std::pop_heap(heap.begin(), heap.end());
        const uint64_t top = heap.back();
        heap.pop_back();
        const size_t i = 0xffffffffu - uint32_t(top & 0xffffffffu);
        const int32_t x = b.x0 + int32_t(i % size_t(bw)), y = b.y0 + int32_t(i / size_t(bw));
        if (!avail(x, y)) continue;

        // Re-grow against the cells taken since the seed was keyed.
        auto row_free = [&](int32_t x0, int32_t yy, int32_t len) {
            for (int32_t k = 0; k < len; ++k)
                if (!avail(x0 + k, yy)) return false;
            return true;
        };
        auto column_free = [&](int32_t xx, int32_t y0, int32_t len) {
            for (int32_t k = 0; k < len; ++k)
                if (!avail(xx, y0 + k)) return false;
            return true;
        };
        int32_t s = 1;
        while (s < square[i] && row_free(x, y + s, s + 1) && column_free(x + s, y, s)) ++s;
        int32_t w = s;
        while (x + w <= b.x1 && column_free(x + w, y, s)) ++w;
        int32_t h = s;
        while (y + h <= b.y1 && row_free(x, y + h, s)) ++h;
        Rect r = w >= h ? Rect{x, y, x + w - 1, y + s - 1} : Rect{x, y, x + s - 1, y + h - 1};
        const uint64_t area = uint64_t(r.width()) * uint64_t(r.height());
        if (!heap.empty() && area < (heap.front() >> 32)) {
            heap.push_back(key(area, i));
            std::push_heap(heap.begin(), heap.end());
            continue;
        }
        new_rect(grid, r);
    }
}

void Decomposition::merge_around(const Grid &grid, int32_t &ax0, int32_t &ay0, int32_t &ax1,
                                 int32_t &ay1) {
    const Box b = clip(grid, ax0, ay0, ax1, ay1);
    std::vector<int32_t> ids;
    for (int32_t y = b.y0; y <= b.y1; ++y)
        for (int32_t x = b.x0; x <= b.x1; ++x) {
            const int32_t id = rect_of[grid.index(x, y)];
            if (id < 0) continue;
            // Collect each rectangle once: where it first enters the box.
            const Rect &r = rects[size_t(id)];
            if (x == std::max(r.x0, b.x0) && y == std::max(r.y0, b.y0)) ids.push_back(id);
        }

    // Absorbs rectangle `other` into `id` and relabels its cells.
    auto absorb = [&](int32_t id, int32_t other) {
        Rect o = rects[size_t(other)];
        remove_rect(grid, other);
        Rect &r = rects[size_t(id)];
        r = Rect{std::min(r.x0, o.x0), std::min(r.y0, o.y0), std::max(r.x1, o.x1),
                 std::max(r.y1, o.y1)};
        for (int32_t y = o.y0; y <= o.y1; ++y) {
            int32_t *row = &rect_of[grid.index(0, y)];
            std::fill(row + o.x0, row + o.x1 + 1, id);
        }
    };
    auto at = [&](int32_t x, int32_t y) { return rect_of[grid.index(x, y)]; };

    for (int32_t id : ids) {
        if (!rects[size_t(id)].live()) continue;
        for (bool merged = true; merged;) {
            merged = false;
            const Rect r = rects[size_t(id)];
            // The neighbour across each side, when it spans exactly that side.
            const int32_t cand[4] = {at(r.x0, r.y1 + 1), at(r.x0, r.y0 - 1), at(r.x1 + 1, r.y0),
                                     at(r.x0 - 1, r.y0)};
            for (int side = 0; side < 4 && !merged; ++side) {
                const int32_t o = cand[side];
                if (o < 0 || o == id) continue;
                const Rect &q = rects[size_t(o)];
                bool fits = side < 2 ? (q.x0 == r.x0 && q.x1 == r.x1)
                                     : (q.y0 == r.y0 && q.y1 == r.y1);
                if (!fits) continue;
                absorb(id, o);
                merged = true;
            }
        }
        const Rect &r = rects[size_t(id)];
        ax0 = std::min(ax0, r.x0);
        ay0 = std::min(ay0, r.y0);
        ax1 = std::max(ax1, r.x1);
        ay1 = std::max(ay1, r.y1);
    }
}

bool Decomposition::is_entrance(const Grid &grid, uint32_t c, int32_t id) const {
    const int32_t stride = grid.stride;
    auto other = [&](uint32_t v) { return rect_of[v] >= 0 && rect_of[v] != id; };
    if (other(c - 1) || other(c + 1) || other(c - uint32_t(stride)) || other(c + uint32_t(stride)))
        return true;
    if (!options.eight) return false;
    const uint8_t *bl = grid.blocked.data();
    const bool n = !bl[c - uint32_t(stride)], s = !bl[c + uint32_t(stride)];
    const bool w = !bl[c - 1], e = !bl[c + 1];
    return (n && w && other(c - uint32_t(stride) - 1)) || (n && e && other(c - uint32_t(stride) + 1)) ||
           (s && w && other(c + uint32_t(stride) - 1)) || (s && e && other(c + uint32_t(stride) + 1));
}

void Decomposition::refresh_retained(const Grid &grid, int32_t ax0, int32_t ay0, int32_t ax1,
                                     int32_t ay1) {
    const Box b = clip(grid, ax0, ay0, ax1, ay1);
    for (int32_t y = b.y0; y <= b.y1; ++y)
        for (int32_t x = b.x0; x <= b.x1; ++x) {
            const uint32_t c = grid.index(x, y);
            const int32_t id = rect_of[c];
            uint8_t keep = 0;
            if (id >= 0 && rects[size_t(id)].on_perimeter(x, y))
                keep = options.perimeter_reduction ? is_entrance(grid, c, id) : 1;
            retained_count += uint64_t(keep) - uint64_t(retained[c]);
            retained[c] = keep;
        }
}

void Decomposition::build(const Grid &grid, DecompositionOptions opts) {
    options = opts;
    rect_of.assign(grid.cells(), -1);
    retained.assign(grid.cells(), 0);
    rects.clear();
    free_ids.clear();
    live_rects = 0;
    retained_count = 0;
    int32_t x0 = 0, y0 = 0, x1 = grid.width - 1, y1 = grid.height - 1;
    cover_region(grid, x0, y0, x1, y1);
    if (options.merge) merge_around(grid, x0, y0, x1, y1);
    refresh_retained(grid, 0, 0, grid.width - 1, grid.height - 1);
}

size_t Decomposition::memory_bytes() const {
    return rect_of.capacity() * sizeof(int32_t) + retained.capacity() +
           rects.capacity() * sizeof(Rect) + free_ids.capacity() * sizeof(int32_t);
}

} // namespace rsr
