// SPDX-License-Identifier: MIT
#include "search/smooth.hpp"

#include <cmath>
#include <cstdlib>

namespace rsr {

bool line_of_sight(const Grid &grid, int32_t ax, int32_t ay, int32_t bx, int32_t by) {
    const int64_t dx = std::llabs(int64_t(bx) - ax), dy = std::llabs(int64_t(by) - ay);
    const int32_t sx = bx > ax ? 1 : -1, sy = by > ay ? 1 : -1;
    auto blocked = [&](int32_t x, int32_t y) { return grid.blocked[grid.index(x, y)] != 0; };
    if (blocked(ax, ay)) return false;
    // From the centre of a, the segment crosses its (i+1)-th vertical cell
    // side at t = (2i + 1) / 2dx and its (j+1)-th horizontal one at
    // t = (2j + 1) / 2dy: compared without division. Equal times are a
    // corner, passed diagonally.
    int64_t i = 0, j = 0;
    int32_t x = ax, y = ay;
    while (x != bx || y != by) {
        const int64_t tx = (2 * i + 1) * dy, ty = (2 * j + 1) * dx;
        if (tx < ty) {
            x += sx;
            ++i;
        } else if (ty < tx) {
            y += sy;
            ++j;
        } else {
            if (blocked(x + sx, y) && blocked(x, y + sy)) return false; // a squeeze
            x += sx;
            y += sy;
            ++i;
            ++j;
        }
        if (blocked(x, y)) return false;
    }
    return true;
}

namespace {

// Whether points[i] (0 < i < n - 1) is where the direction changes.
bool turns_at(const PointList &p, size_t i) {
    return p[i].x - p[i - 1].x != p[i + 1].x - p[i].x || p[i].y - p[i - 1].y != p[i + 1].y - p[i].y;
}

// The index of the waypoint after the one at index i (< n - 1).
size_t next_waypoint(const PointList &p, size_t i) {
    size_t k = i + 1;
    while (k + 1 < p.size() && !turns_at(p, k)) ++k;
    return k;
}

void put(rsr_point *out, size_t capacity, size_t n, rsr_point p) {
    if (n < capacity) out[n] = p;
}

} // namespace

size_t waypoints(const PointList &points, rsr_point *out, size_t capacity) {
    if (points.empty()) return 0;
    size_t n = 0;
    put(out, capacity, n++, points[0]);
    for (size_t i = 0; i + 1 < points.size();) {
        i = next_waypoint(points, i);
        put(out, capacity, n++, points[i]);
    }
    return n;
}

size_t smoothed(const Grid &grid, const PointList &points, rsr_point *out, size_t capacity,
                double *length) {
    double total = 0.0;
    size_t n = 0;
    if (!points.empty()) {
        put(out, capacity, n++, points[0]);
        const size_t last = points.size() - 1;
        for (size_t anchor = 0; anchor < last;) {
            const rsr_point a = points[anchor];
            size_t reach = next_waypoint(points, anchor);
            while (reach < last) {
                const size_t further = next_waypoint(points, reach);
                if (!line_of_sight(grid, a.x, a.y, points[further].x, points[further].y)) break;
                reach = further;
            }
            const rsr_point b = points[reach];
            total += std::hypot(double(b.x - a.x), double(b.y - a.y));
            put(out, capacity, n++, b);
            anchor = reach;
        }
    }
    if (length) *length = total;
    return n;
}

} // namespace rsr
