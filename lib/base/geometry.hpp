// SPDX-License-Identifier: MIT
// Boxes of cells: the rectangles of the decomposition, the areas an update
// repairs, the part of a rectangle a pruned search still looks at.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>

namespace rsr {

// Inclusive bounds in map coordinates. An empty box (an unused rectangle
// id) has x0 > x1.
struct Rect {
    int32_t x0, y0, x1, y1;

    static constexpr Rect empty() { return Rect{0, 0, -1, -1}; }
    int32_t width() const { return x1 - x0 + 1; }
    int32_t height() const { return y1 - y0 + 1; }
    bool live() const { return x0 <= x1 && y0 <= y1; }
    size_t cells() const { return live() ? size_t(width()) * size_t(height()) : 0; }
    uint64_t area() const { return uint64_t(cells()); }
    bool contains(int32_t x, int32_t y) const { return x >= x0 && x <= x1 && y >= y0 && y <= y1; }
    bool on_perimeter(int32_t x, int32_t y) const {
        return x == x0 || x == x1 || y == y0 || y == y1;
    }
    // This box grown by k cells on every side.
    Rect grown(int32_t k) const { return Rect{x0 - k, y0 - k, x1 + k, y1 + k}; }
};

// The smallest box holding both.
inline Rect hull(const Rect &a, const Rect &b) {
    return Rect{std::min(a.x0, b.x0), std::min(a.y0, b.y0), std::max(a.x1, b.x1),
                std::max(a.y1, b.y1)};
}

// The part of a that lies inside b (empty when they do not meet).
inline Rect intersection(const Rect &a, const Rect &b) {
    return Rect{std::max(a.x0, b.x0), std::max(a.y0, b.y0), std::min(a.x1, b.x1),
                std::min(a.y1, b.y1)};
}

} // namespace rsr
