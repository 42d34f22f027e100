// SPDX-License-Identifier: MIT
// The free space cut into disjoint empty rectangles, and which perimeter
// cells the reduced graph retains.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "grid.hpp"

namespace rsr {

// Inclusive bounds in map coordinates. An unused id has x0 > x1.
struct Rect {
    int32_t x0, y0, x1, y1;
    int32_t width() const { return x1 - x0 + 1; }
    int32_t height() const { return y1 - y0 + 1; }
    bool live() const { return x0 <= x1; }
    bool on_perimeter(int32_t x, int32_t y) const {
        return x == x0 || x == x1 || y == y0 || y == y1;
    }
};

struct DecompositionOptions {
    bool eight = true;                // which moves make a cell an entrance
    bool perimeter_reduction = true;  // retain entrances only, not the whole perimeter
    bool merge = true;                // merge rectangles sharing a whole side
};

struct Decomposition {
    DecompositionOptions options;
    std::vector<int32_t> rect_of;   // by padded cell index; -1 for blocked cells and the border
    std::vector<uint8_t> retained;  // by padded cell index
    std::vector<Rect> rects;        // by id
    std::vector<int32_t> free_ids;  // unused ids, reused by later rectangles
    uint64_t live_rects = 0;
    uint64_t retained_count = 0;

    // Decomposes the whole grid from scratch.
    void build(const Grid &grid, DecompositionOptions opts);

    // Recomputes the retained flag of every cell in the given map-coordinate
    // box (clipped to the map), keeping retained_count right.
    void refresh_retained(const Grid &grid, int32_t x0, int32_t y0, int32_t x1, int32_t y1);

    // Covers every free, unassigned cell inside the box with new
    // rectangles (greedy, then merged if enabled). Returns the bounding box
    // of what it touched through the out parameters' union.
    void cover_region(const Grid &grid, int32_t x0, int32_t y0, int32_t x1, int32_t y1);

    // Unassigns every cell of rectangle id and frees the id.
    void remove_rect(const Grid &grid, int32_t id);

    // Merges rectangles that share a whole side, starting from the
    // rectangles that intersect the box; returns the box grown to cover
    // every rectangle a merge produced.
    void merge_around(const Grid &grid, int32_t &x0, int32_t &y0, int32_t &x1, int32_t &y1);

    size_t memory_bytes() const;

private:
    int32_t new_rect(const Grid &grid, Rect r);
    bool is_entrance(const Grid &grid, uint32_t c, int32_t id) const;
};

} // namespace rsr
