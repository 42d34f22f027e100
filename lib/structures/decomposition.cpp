// SPDX-License-Identifier: MIT
// Greedy rectangle decomposition (after the RSR authors' HOG code: grow the
// largest clearance square from a seed, extend it along one axis, take the
// largest first), followed by merging rectangles that share a whole side.
#include "structures/decomposition.hpp"

#include <algorithm>

#include "structures/retained.hpp"

namespace rsr {

namespace {
// A build covers bands of at least this many rows, or cells.
constexpr size_t kBandRows = 1024, kBandCells = size_t(1) << 23;
} // namespace

void RectLabels::widen() {
    if (wide_) return;
    std::vector<int32_t> wide =
        converted_cells<int32_t>(narrow_, [](uint16_t l) { return int32_t(l) - 1; });
    wide_cells_.swap(wide);
    std::vector<uint16_t>().swap(narrow_);
    wide_ = true;
}

void RectLabels::narrow() {
    if (!wide_) return;
    std::vector<uint16_t> narrow =
        converted_cells<uint16_t>(wide_cells_, [](int32_t id) { return uint16_t(id + 1); });
    narrow_.swap(narrow);
    std::vector<int32_t>().swap(wide_cells_);
    wide_ = false;
}

void RectLabels::assign_wide(size_t cells) {
    std::vector<uint16_t>().swap(narrow_);
    wide_ = true;
    assign_cells(wide_cells_, cells, int32_t(-1));
}

// Callers reserve rects beforehand (prepare_repair), so this never
// allocates.
int32_t Decomposition::new_rect(const Grid &grid, Rect r, bool whole) noexcept {
    const int32_t id = rects.add(r);
    note_new(id);
    if (whole) fill_labels(grid, r, id);
    else label_perimeter(grid, r, id);
    ++live_rects;
    return id;
}

void Decomposition::fill_labels(const Grid &grid, Rect r, int32_t id) noexcept {
    for (int32_t y = r.y0; y <= r.y1; ++y)
        rect_of.fill(grid.index(r.x0, y), size_t(grid.index(r.x1, y)) + 1, id);
}

void Decomposition::label_perimeter(const Grid &grid, Rect r, int32_t id) noexcept {
    if (r.height() <= 2 || r.width() <= 2) {
        fill_labels(grid, r, id); // no interior
        return;
    }
    fill_labels(grid, Rect{r.x0, r.y0, r.x1, r.y0}, id);
    fill_labels(grid, Rect{r.x0, r.y1, r.x1, r.y1}, id);
    const size_t stride = size_t(grid.stride), width = size_t(r.width() - 1);
    size_t left = grid.index(r.x0, r.y0 + 1);
    for (int32_t y = r.y0 + 1; y < r.y1; ++y, left += stride) {
        rect_of.set(left, id);
        rect_of.set(left + width, id);
    }
}

void Decomposition::remove_rect(const Grid &grid, int32_t id) noexcept {
    fill_labels(grid, rects[size_t(id)], -1);
    retire(id);
}

void Decomposition::prepare_repair(Rect box, CoverScratch &scratch) {
    const size_t n = box.cells();
    for (auto *v : {&scratch.right, &scratch.down, &scratch.bound, &scratch.ids}) v->ensure(n);
    scratch.next.ensure(n);
    scratch.bucket.ensure(n + 1);
    rects.reserve_more(n); // at most one new rectangle per cell
    if (!rect_of.fits(rects.size() + n)) rect_of.widen();
}

void Decomposition::repair(const Grid &grid, Rect box, CoverScratch &scratch) noexcept {
    cover(grid, box, scratch);
    if (options.merge) merge(grid, box, scratch.ids.data());
}

void Decomposition::cover(const Grid &grid, Rect box, CoverScratch &scratch) noexcept {
    const Rect b = grid.clip(box);
    if (b.x0 > b.x1 || b.y0 > b.y1) return;
    const int32_t bw = b.x1 - b.x0 + 1, bh = b.y1 - b.y0 + 1;
    const size_t n = size_t(bw) * size_t(bh);
    int32_t *right = scratch.right.data(), *down = scratch.down.data();
    int32_t *bound = scratch.bound.data();

    // Within the box, for each cell still to cover: how many cells to cover
    // start there going right, and going down (0: nothing to cover). Kept
    // exact as rectangles are taken, so a seed is evaluated in O(side).
    // bound[i]: the side of the largest square with its top-left corner at i.
    for (int32_t y = bh - 1; y >= 0; --y)
        for (int32_t x = bw - 1; x >= 0; --x) {
            const size_t i = size_t(y) * size_t(bw) + size_t(x);
            const uint32_t c = grid.index(b.x0 + x, b.y0 + y);
            if (grid.blocked[c] || rect_of[c] >= 0) {
                right[i] = down[i] = bound[i] = 0;
                continue;
            }
            const bool has_r = x + 1 < bw, has_d = y + 1 < bh;
            right[i] = 1 + (has_r ? right[i + 1] : 0);
            down[i] = 1 + (has_d ? down[i + size_t(bw)] : 0);
            bound[i] = 1 + (has_r && has_d ? std::min({bound[i + 1], bound[i + size_t(bw)],
                                                       bound[i + size_t(bw) + 1]})
                                           : 0);
        }

    // The seed's rectangle: the largest square with its top-left corner
    // there, extended right or down, whichever gives more area.
    auto grow = [&](size_t i) {
        const int32_t x = int32_t(i % size_t(bw)), y = int32_t(i / size_t(bw));
        int32_t s = 0, min_right = INT32_MAX;
        while (y + s < bh) {
            const int32_t m = std::min(min_right, right[i + size_t(s) * size_t(bw)]);
            if (m < s + 1) break;
            min_right = m;
            ++s;
        }
        int32_t min_down = INT32_MAX;
        for (int32_t k = 0; k < s; ++k) min_down = std::min(min_down, down[i + size_t(k)]);
        return min_right >= min_down ? Rect{x, y, x + min_right - 1, y + s - 1}
                                     : Rect{x, y, x + s - 1, y + min_down - 1};
    };

    // Seeds in a bucket queue by area: one singly linked list per area,
    // scanned from the largest down. Areas only shrink as cells are taken,
    // so a popped seed is re-grown: accepted if its area still fills its
    // bucket (no other seed can beat it), else moved to the smaller bucket.
    // Only corners are seeds: cells whose left or upper neighbour is not to
    // be covered. A seed inside a free region is re-grown over and over as
    // the rectangles around it are taken, at a cost of its square's side
    // each time, which made the cover grow with the size of the regions and
    // not only with their number; the rectangles a corner yields are as
    // good in practice (counts within 1% on the benchmark sets). Taking a
    // rectangle makes corners of the cells just right of it and below it.
    const uint32_t nil = UINT32_MAX, idle = UINT32_MAX - 1;
    uint32_t *next = scratch.next.data(), *bucket = scratch.bucket.data();
    std::fill(bucket, bucket + n + 1, nil);
    std::fill(next, next + n, idle);
    // Keys are cheap upper bounds (square side times the longer run; bound
    // is not kept current, but only shrinks): most seeds are covered before
    // they are popped, and the rest are re-grown exactly then.
    auto push = [&](uint64_t a, size_t i) {
        next[i] = bucket[a];
        bucket[a] = uint32_t(i);
    };
    // The bucket being scanned. A corner made by a taken rectangle is
    // pushed at most there: its bound can exceed it (an interior cell was
    // never a seed, so nothing compared it with this level), and a bucket
    // above the scan is never scanned again, which left its cells
    // uncovered. Popped here, it is re-grown and, if smaller, moved down.
    uint64_t level = n;
    auto offer = [&](size_t i) {
        if (right[i] > 0 && next[i] == idle)
            push(std::min(level, uint64_t(bound[i]) * uint64_t(std::max(right[i], down[i]))), i);
    };
    // Pushed from the bottom-right, so that equal keys pop top-left first.
    for (int32_t y = bh - 1; y >= 0; --y)
        for (int32_t x = bw - 1; x >= 0; --x) {
            const size_t i = size_t(y) * size_t(bw) + size_t(x);
            if (x == 0 || y == 0 || right[i - 1] == 0 || right[i - size_t(bw)] == 0) offer(i);
        }

    while (level > 0) {
        const uint32_t i = bucket[level];
        if (i == nil) {
            --level;
            continue;
        }
        bucket[level] = next[i];
        next[i] = idle;
        if (right[i] == 0) continue;
        const Rect r = grow(i);
        const uint64_t a = r.area();
        if (a < level) {
            push(a, i);
            continue;
        }
        new_rect(grid, Rect{b.x0 + r.x0, b.y0 + r.y0, b.x0 + r.x1, b.y0 + r.y1}, true);
        // Take its cells, and shorten the runs that reached into it.
        // Row by row: zeroing down column by column missed the cache on
        // every cell and was most of a large build.
        for (int32_t y = r.y0; y <= r.y1; ++y) {
            int32_t *row = &right[size_t(y) * size_t(bw)];
            std::fill(row + r.x0, row + r.x1 + 1, 0);
            for (int32_t x = r.x0 - 1; x >= 0 && row[x] > 0; --x) row[x] = r.x0 - x;
            int32_t *drow = &down[size_t(y) * size_t(bw)];
            std::fill(drow + r.x0, drow + r.x1 + 1, 0);
        }
        for (int32_t y = r.y0 - 1; y >= 0; --y) {
            int32_t *drow = &down[size_t(y) * size_t(bw)];
            bool any = false;
            // Only the runs that reached the rectangle's top row.
            for (int32_t x = r.x0; x <= r.x1; ++x)
                if (drow[x] > r.y0 - y) {
                    drow[x] = r.y0 - y;
                    any = true;
                }
            if (!any) break;
        }
        if (r.x1 + 1 < bw)
            for (int32_t y = r.y0; y <= r.y1; ++y) offer(size_t(y) * size_t(bw) + size_t(r.x1 + 1));
        if (r.y1 + 1 < bh)
            for (int32_t x = r.x0; x <= r.x1; ++x) offer(size_t(r.y1 + 1) * size_t(bw) + size_t(x));
    }
}

// Merges rectangles that share a whole side, starting from those that
// intersect the box. ids holds at least box.cells() entries (one per
// rectangle it can meet).
void Decomposition::merge(const Grid &grid, Rect box, int32_t *ids) noexcept {
    const Rect b = grid.clip(box);
    size_t count = 0;
    // Each rectangle once, where it first enters the box; a row's cells
    // rectangle by rectangle.
    for (int32_t y = b.y0; y <= b.y1; ++y)
        for (int32_t x = b.x0; x <= b.x1; ++x) {
            const int32_t id = owner(grid, x, y);
            if (id < 0) continue;
            const Rect r = rects[size_t(id)];
            if (x == std::max(r.x0, b.x0) && y == std::max(r.y0, b.y0)) ids[count++] = id;
            x = std::min(r.x1, b.x1);
        }
    for (size_t k = 0; k < count; ++k)
        if (rects[size_t(ids[k])].live()) merge_around(grid, ids[k]);
}

// The larger of two rectangles keeps its id and the smaller's perimeter is
// relabelled (the joined perimeter lies on the two perimeters): a cell
// freed beside a large room, or re-covered cells beside it, cost the size
// of their own side of the seam. The cells across a side are on the
// perimeter of their rectangle, so their labels are exact.
void Decomposition::merge_around(const Grid &grid, int32_t id) noexcept {
    auto at = [&](int32_t x, int32_t y) { return rect_of[grid.index(x, y)]; };
    for (;;) {
        const Rect r = rects[size_t(id)];
        // The neighbour across each side, when it spans exactly that side.
        const int32_t cand[4] = {at(r.x0, r.y1 + 1), at(r.x0, r.y0 - 1), at(r.x1 + 1, r.y0),
                                 at(r.x0 - 1, r.y0)};
        int32_t other = -1;
        for (int side = 0; side < 4 && other < 0; ++side) {
            const int32_t o = cand[side];
            if (o < 0 || o == id) continue;
            const Rect q = rects[size_t(o)];
            if (side < 2 ? (q.x0 == r.x0 && q.x1 == r.x1) : (q.y0 == r.y0 && q.y1 == r.y1))
                other = o;
        }
        if (other < 0) return;
        int32_t big = id, small = other;
        if (rects[size_t(other)].cells() > r.cells()) std::swap(big, small);
        const Rect s = rects[size_t(small)];
        const Rect joined = hull(r, rects[size_t(other)]);
        retire(small);
        note_change(big);
        rects.set(size_t(big), joined);
        label_perimeter(grid, s, big);
        id = big;
    }
}

// Frees id without touching its cells (the caller relabels them).
void Decomposition::retire(int32_t id) noexcept {
    note_change(id);
    rects.remove(id);
    --live_rects;
}

void Decomposition::prepare_cell() {
    rects.reserve_more(4); // up to three new ids for a split, one for a freed cell
    if (!rect_of.fits(rects.size() + 4)) rect_of.widen();
}

namespace {

// The cells of r on its perimeter: after a split, the pieces' perimeters
// beyond r's own are the cut, and every cell of a cut is retained (the
// piece across it is free). A one-wide piece is all perimeter.
size_t perimeter_cells(const Rect &r) {
    if (!r.live()) return 0;
    if (r.width() == 1 || r.height() == 1) return r.cells();
    return 2 * size_t(r.width()) + 2 * size_t(r.height()) - 4;
}

} // namespace

void Decomposition::block_cell(const Grid &grid, int32_t x, int32_t y) noexcept {
    const uint32_t c = grid.index(x, y);
    const int32_t id = owner(grid, x, y);
    if (id < 0) return; // not covered (cannot happen on a built decomposition)
    const Rect r = rects[size_t(id)];
    const int32_t x0 = r.x0, y0 = r.y0, x1 = r.x1, y1 = r.y1, X = x, Y = y;
    // Ways to cut r minus the cell into at most four rectangles (empty
    // pieces are skipped): two full bands with the cell's row (or column)
    // in two stubs; a full band on one side and the rest in three (one
    // stub running to the nearer edge, as a fresh cover cuts a room with
    // one blocked cell); a full band and an L; the two pinwheels. The cut
    // with the fewest perimeter cells retains the fewest nodes: always
    // taking the two stubs retained about a third more than a fresh build
    // after a thousand random blocks.
    const Rect cuts[][4] = {
        // two bands and two stubs
        {{x0, y0, x1, Y - 1}, {x0, Y + 1, x1, y1}, {x0, Y, X - 1, Y}, {X + 1, Y, x1, Y}},
        {{x0, y0, X - 1, y1}, {X + 1, y0, x1, y1}, {X, y0, X, Y - 1}, {X, Y + 1, X, y1}},
        // one band, two blocks and a stub to the far edge
        {{x0, y0, x1, Y - 1}, {x0, Y, X - 1, y1}, {X + 1, Y, x1, y1}, {X, Y + 1, X, y1}},
        {{x0, Y + 1, x1, y1}, {x0, y0, X - 1, Y}, {X + 1, y0, x1, Y}, {X, y0, X, Y - 1}},
        {{x0, y0, X - 1, y1}, {X, y0, x1, Y - 1}, {X, Y + 1, x1, y1}, {X + 1, Y, x1, Y}},
        {{X + 1, y0, x1, y1}, {x0, y0, X, Y - 1}, {x0, Y + 1, X, y1}, {x0, Y, X - 1, Y}},
        // one band, a stub and an L of two blocks
        {{x0, y0, x1, Y - 1}, {x0, Y, X - 1, Y}, {x0, Y + 1, X, y1}, {X + 1, Y, x1, y1}},
        {{x0, y0, x1, Y - 1}, {X + 1, Y, x1, Y}, {X, Y + 1, x1, y1}, {x0, Y, X - 1, y1}},
        {{x0, Y + 1, x1, y1}, {x0, Y, X - 1, Y}, {x0, y0, X, Y - 1}, {X + 1, y0, x1, Y}},
        {{x0, Y + 1, x1, y1}, {X + 1, Y, x1, Y}, {X, y0, x1, Y - 1}, {x0, y0, X - 1, Y}},
        {{x0, y0, X - 1, y1}, {X, y0, X, Y - 1}, {X + 1, y0, x1, Y}, {X, Y + 1, x1, y1}},
        {{x0, y0, X - 1, y1}, {X, Y + 1, X, y1}, {X + 1, Y, x1, y1}, {X, y0, x1, Y - 1}},
        {{X + 1, y0, x1, y1}, {X, y0, X, Y - 1}, {x0, y0, X - 1, Y}, {x0, Y + 1, X, y1}},
        {{X + 1, y0, x1, y1}, {X, Y + 1, X, y1}, {x0, Y, X - 1, y1}, {x0, y0, X, Y - 1}},
        // pinwheels
        {{x0, y0, X, Y - 1}, {X + 1, y0, x1, Y}, {X, Y + 1, x1, y1}, {x0, Y, X - 1, y1}},
        {{X, y0, x1, Y - 1}, {X + 1, Y, x1, y1}, {x0, Y + 1, X, y1}, {x0, y0, X - 1, Y}},
    };
    // The fewest perimeter cells; among those (a square room cuts as well
    // across as down), the least relabelling: the piece that keeps the id
    // is the one whose relabelling would cost most. A new piece's
    // perimeter is labelled: two rows, and a cache line for each row of its
    // two columns.
    constexpr size_t kRowCost = 16; // labels in a cache line
    auto relabel_cost = [](const Rect &p) {
        return p.live() ? 2 * size_t(p.width()) + 2 * kRowCost * size_t(p.height()) : 0;
    };
    int best = -1, keep = 0;
    size_t best_perimeter = 0, best_cost = 0;
    for (int k = 0; k < int(sizeof cuts / sizeof cuts[0]); ++k) {
        size_t perimeter = 0, cost = 0, kept = 0;
        int largest = 0;
        for (int i = 0; i < 4; ++i) {
            const Rect &p = cuts[k][i];
            perimeter += perimeter_cells(p);
            cost += relabel_cost(p);
            if (relabel_cost(p) > kept) {
                kept = relabel_cost(p);
                largest = i;
            }
        }
        cost -= kept;
        if (best < 0 || perimeter < best_perimeter ||
            (perimeter == best_perimeter && cost < best_cost)) {
            best = k;
            keep = largest;
            best_perimeter = perimeter;
            best_cost = cost;
        }
    }
    const Rect *piece = cuts[best];
    if (!piece[keep].live()) {
        remove_rect(grid, id); // r was the cell alone
    } else {
        rect_of.set(c, -1);
        const Rect &kept = piece[keep];
        note_change(id);
        rects.set(size_t(id), kept);
        // The kept piece's sides that are cuts ran through r's interior,
        // whose labels may be older than id; its other sides are r's own.
        if (kept.y0 != y0) fill_labels(grid, Rect{kept.x0, kept.y0, kept.x1, kept.y0}, id);
        if (kept.y1 != y1) fill_labels(grid, Rect{kept.x0, kept.y1, kept.x1, kept.y1}, id);
        if (kept.x0 != x0) fill_labels(grid, Rect{kept.x0, kept.y0, kept.x0, kept.y1}, id);
        if (kept.x1 != x1) fill_labels(grid, Rect{kept.x1, kept.y0, kept.x1, kept.y1}, id);
        for (int k = 0; k < 4; ++k)
            if (k != keep && piece[k].live()) new_rect(grid, piece[k], false);
    }
}

void Decomposition::free_cell(const Grid &grid, int32_t x, int32_t y) noexcept {
    const int32_t id = new_rect(grid, Rect{x, y, x, y}, true);
    if (options.merge) merge_around(grid, id);
}

void Decomposition::build(const Grid &grid, DecompositionOptions opts) {
    options = opts;
    eight = grid.eight;
    rect_of.assign_wide(grid.cells());
    rects.clear();
    live_rects = 0;
    const Rect all = grid.bounds();
    // Covered in bands of whole rows, so that the cover's working memory
    // (20 bytes a cell) is one band's, faulted in once and reused: zeroing
    // fresh pages for the whole map was a third of a large build. A band is
    // taller than any room of the benchmark maps at their scale, and merge
    // rejoins a rectangle that a band edge cut (exactly when both halves
    // have the same width, as they do in a rectangular room).
    const int32_t band = int32_t(std::min<size_t>(
        size_t(grid.height), std::max<size_t>(kBandRows, kBandCells / size_t(grid.width))));
    CoverScratch scratch;
    prepare_repair(Rect{0, 0, grid.width - 1, band - 1}, scratch);
    rects.reserve_more(all.cells());
    for (int32_t y0 = 0; y0 < grid.height; y0 += band)
        cover(grid, Rect{0, y0, grid.width - 1, std::min(grid.height - 1, y0 + band - 1)}, scratch);
    if (options.merge) {
        std::vector<int32_t> ids(rects.size()); // each rectangle at most once
        merge(grid, all, ids.data());
    }
    // The ids the merges retired leave gaps, and the merged rectangles'
    // interiors keep their old labels: ids from 0 up in id order, every
    // cell labelled afresh (one write a free cell), then 16-bit labels when
    // the ids fit. The cover reserved a slot per cell; the table keeps
    // what the map really uses.
    RectTable live;
    live.reserve_more(size_t(live_rects));
    for (size_t id = 0; id < rects.size(); ++id)
        if (rects[id].live()) live.add(rects[id]);
    rects = std::move(live);
    for (size_t id = 0; id < rects.size(); ++id) fill_labels(grid, rects[id], int32_t(id));
    rects.shrink_to_fit();
    if (rects.size() <= RectLabels::kNarrowSlots) rect_of.narrow();
}

uint64_t Decomposition::count_retained(const BitGrid &bits) const {
    const bool reduce = options.perimeter_reduction;
    uint64_t n = 0;
    for (size_t id = 0; id < rects.size(); ++id) {
        const Rect r = rects[id];
        if (!r.live()) continue;
        // Each perimeter cell once: a line is all one side; otherwise the
        // top and bottom sides whole, the left and right between corners.
        if (r.height() == 1) {
            n += SideBits(bits, reduce, r, kTop).count(r.x0, r.x1);
        } else if (r.width() == 1) {
            n += SideBits(bits, reduce, r, kLeft).count(r.y0, r.y1);
        } else {
            n += SideBits(bits, reduce, r, kTop).count(r.x0, r.x1) +
                 SideBits(bits, reduce, r, kBottom).count(r.x0, r.x1) +
                 SideBits(bits, reduce, r, kLeft).count(r.y0 + 1, r.y1 - 1) +
                 SideBits(bits, reduce, r, kRight).count(r.y0 + 1, r.y1 - 1);
        }
    }
    return n;
}

size_t Decomposition::memory_bytes() const { return rect_of.memory_bytes() + rects.memory_bytes(); }

} // namespace rsr
