// SPDX-License-Identifier: MIT
// Greedy rectangle decomposition (after the RSR authors' HOG code: grow the
// largest clearance square from a seed, extend it along one axis, take the
// largest first), followed by merging rectangles that share a whole side.
#include "decomposition.hpp"
#include "beside.hpp"

#include <algorithm>

namespace rsr {

namespace {
// A build covers bands of at least this many rows, or cells.
constexpr size_t kBandRows = 1024, kBandCells = size_t(1) << 23;
} // namespace

// Callers reserve rects beforehand (prepare_repair), so this never
// allocates.
int32_t Decomposition::new_rect(const Grid &grid, Rect r) noexcept {
    const int32_t id = rects.add(r);
    for (int32_t y = r.y0; y <= r.y1; ++y) {
        int32_t *row = &rect_of[grid.index(0, y)];
        std::fill(row + r.x0, row + r.x1 + 1, id);
    }
    ++live_rects;
    return id;
}

void Decomposition::remove_rect(const Grid &grid, int32_t id) noexcept {
    const Rect r = rects[size_t(id)];
    for (int32_t y = r.y0; y <= r.y1; ++y) {
        int32_t *row = &rect_of[grid.index(0, y)];
        std::fill(row + r.x0, row + r.x1 + 1, -1);
    }
    retire(id);
}

void Decomposition::prepare_repair(Rect box, CoverScratch &scratch) {
    const size_t n = box.cells();
    for (auto *v : {&scratch.right, &scratch.down, &scratch.bound, &scratch.ids}) v->ensure(n);
    scratch.next.ensure(n);
    scratch.bucket.ensure(n + 1);
    rects.reserve_more(n); // at most one new rectangle per cell
}

void Decomposition::repair(const Grid &grid, Rect box, CoverScratch &scratch) noexcept {
    cover(grid, box, scratch);
    if (options.merge) merge(grid, box, scratch.ids.data(), true);
    // The cover changed cells in the box only (every removed rectangle was
    // inside it); merge refreshed its own seams.
    refresh_retained(grid, box.grown(1));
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
        new_rect(grid, Rect{b.x0 + r.x0, b.y0 + r.y0, b.x0 + r.x1, b.y0 + r.y1});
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
// rectangle it can meet). A repair (in_place) keeps the larger of two
// rectangles' id and relabels the smaller, and refreshes the retained flags
// around each seam as it goes: merging the re-covered cells into the room
// beside them relabelled and refreshed the whole room, which was the
// slowest one in a hundred updates on large maps. A build refreshes
// everything afterwards.
void Decomposition::merge(const Grid &grid, Rect box, int32_t *ids, bool in_place) noexcept {
    const Rect b = grid.clip(box);
    size_t count = 0;
    for (int32_t y = b.y0; y <= b.y1; ++y)
        for (int32_t x = b.x0; x <= b.x1; ++x) {
            const int32_t id = rect_of[grid.index(x, y)];
            if (id < 0) continue;
            // Collect each rectangle once: where it first enters the box.
            const Rect r = rects[size_t(id)];
            if (x == std::max(r.x0, b.x0) && y == std::max(r.y0, b.y0)) ids[count++] = id;
        }

    // Absorbs rectangle `other` into `id` and relabels its cells.
    auto absorb = [&](int32_t id, int32_t other) {
        const Rect o = rects[size_t(other)];
        retire(other);
        rects.set(size_t(id), hull(rects[size_t(id)], o));
        relabel(grid, o, id);
        if (in_place) refresh_seam(grid, rects[size_t(id)], o);
    };
    auto at = [&](int32_t x, int32_t y) { return rect_of[grid.index(x, y)]; };

    for (size_t k = 0; k < count; ++k) {
        int32_t id = ids[k];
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
                const Rect q = rects[size_t(o)];
                bool fits = side < 2 ? (q.x0 == r.x0 && q.x1 == r.x1)
                                     : (q.y0 == r.y0 && q.y1 == r.y1);
                if (!fits) continue;
                if (in_place && q.cells() > r.cells()) {
                    absorb(o, id);
                    id = o;
                } else {
                    absorb(id, o);
                }
                merged = true;
            }
        }
    }
}

// Frees id without touching its cells (the caller relabels them).
void Decomposition::retire(int32_t id) noexcept {
    rects.remove(id);
    --live_rects;
}

void Decomposition::relabel(const Grid &grid, Rect r, int32_t id) noexcept {
    for (int32_t y = r.y0; y <= r.y1; ++y) {
        int32_t *row = &rect_of[grid.index(0, y)];
        std::fill(row + r.x0, row + r.x1 + 1, id);
    }
}

namespace {
// A hole argument for refresh_line when every cell of `known` is free: more
// than a cell away from any line.
constexpr int32_t kNoHole = -8;
} // namespace

void Decomposition::refresh_seam(const Grid &grid, Rect joined, Rect part) noexcept {
    Rect a, b; // the lines either side of the seam
    if (part.y0 > joined.y0) {
        a = Rect{joined.x0, part.y0 - 1, joined.x1, part.y0 - 1};
        b = Rect{joined.x0, part.y0, joined.x1, part.y0};
    } else if (part.y1 < joined.y1) {
        a = Rect{joined.x0, part.y1, joined.x1, part.y1};
        b = Rect{joined.x0, part.y1 + 1, joined.x1, part.y1 + 1};
    } else if (part.x0 > joined.x0) {
        a = Rect{part.x0 - 1, joined.y0, part.x0 - 1, joined.y1};
        b = Rect{part.x0, joined.y0, part.x0, joined.y1};
    } else {
        a = Rect{part.x1, joined.y0, part.x1, joined.y1};
        b = Rect{part.x1 + 1, joined.y0, part.x1 + 1, joined.y1};
    }
    refresh_line(grid, a, joined, kNoHole, kNoHole);
    refresh_line(grid, b, joined, kNoHole, kNoHole);
}

void Decomposition::refresh_line(const Grid &grid, Rect line, Rect known, int32_t hx,
                                 int32_t hy) noexcept {
    retained_count += uint64_t(grid.eight ? refresh_side<true>(grid, line, known, hx, hy)
                                          : refresh_side<false>(grid, line, known, hx, hy));
}

template <bool kEight>
int64_t Decomposition::refresh_side(const Grid &grid, Rect line, Rect known, int32_t hx,
                                    int32_t hy) noexcept {
    // Positions t = a..b along the line; k is the line's own coordinate.
    const bool row = line.y0 == line.y1;
    const int32_t a = row ? line.x0 : line.y0, b = row ? line.x1 : line.y1;
    const int32_t k = row ? line.y0 : line.x0;
    auto box = [&](int32_t t0, int32_t t1) { return row ? Rect{t0, k, t1, k} : Rect{k, t0, k, t1}; };
    auto general = [&](int32_t t0, int32_t t1) {
        return t0 <= t1 ? refresh_box<kEight>(grid, box(t0, t1)) : int64_t(0);
    };
    const uint32_t first = grid.index(line.x0, line.y0);
    const int32_t id = rect_of[first];
    const Rect r = id >= 0 ? rects[size_t(id)] : Rect{};
    const bool spans = id >= 0 && (row ? r.x0 == a && r.x1 == b : r.y0 == a && r.y1 == b);
    const bool inside = row ? known.x0 <= a && b <= known.x1 && known.y0 <= k - 1 && k + 1 <= known.y1
                            : known.y0 <= a && b <= known.y1 && known.x0 <= k - 1 && k + 1 <= known.x1;
    if (!spans || !inside || b - a < 2) return general(a, b);

    const int32_t step = row ? 1 : grid.stride;
    BitLines &along = row ? retained_rows : retained_cols; // the line's own bits, a word at a time
    BitLines &across = row ? retained_cols : retained_rows; // a bit in each crossing line
    // Cells a+1 .. b-1 away from the hole: all eight neighbours free, those
    // in r exactly the ones on lines inside r.
    auto uniform = [&](int32_t t0, int32_t t1) -> int64_t {
        if (t0 > t1) return 0;
        const uint32_t c0 = first + uint32_t((t0 - a) * step);
        const bool perimeter = row ? r.on_perimeter(t0, k) : r.on_perimeter(k, t0);
        const uint8_t moves = perimeter ? crossings_of<kEight>(grid, c0, id) : 0;
        const bool keep = perimeter && (moves != 0 || !options.perimeter_reduction);
        for (int32_t t = t0; t <= t1; ++t) crossings[c0 + uint32_t((t - t0) * step)] = moves;
        const int64_t n = t1 - t0 + 1;
        const int64_t before = int64_t(along.assign(k, t0, t1, keep));
        if (before == (keep ? n : 0)) return 0;
        for (int32_t t = t0; t <= t1; ++t) across.set(t, k, keep);
        return keep ? n - before : -before;
    };
    int64_t change = general(a, a) + general(b, b);
    const int32_t h = row ? hx : hy, hk = row ? hy : hx;
    if (hk >= k - 1 && hk <= k + 1 && h + 1 >= a + 1 && h - 1 <= b - 1) {
        change += uniform(a + 1, h - 2) + uniform(h + 2, b - 1); // the caller refreshes the block
    } else {
        change += uniform(a + 1, b - 1);
    }
    return change;
}

void Decomposition::prepare_cell() {
    rects.reserve_more(4); // up to three new ids for a split, one for a freed cell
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
    const int32_t id = rect_of[c];
    const Rect cell{x, y, x, y};
    if (id < 0) { // not covered (cannot happen on a built decomposition)
        refresh_retained(grid, cell.grown(1));
        return;
    }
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
    // across as down), the fewest cells on cuts that run down a column,
    // each a row's cache line for its flags and crossings where a cut
    // along a row writes them a word at a time, and whose pieces relabel
    // short rows; then the largest piece kept (it keeps the id, and the
    // others are relabelled).
    int best = -1, keep = 0;
    size_t best_perimeter = 0, best_down = 0, best_kept = 0;
    for (int k = 0; k < int(sizeof cuts / sizeof cuts[0]); ++k) {
        size_t perimeter = 0, down = 0, kept = 0;
        int largest = 0;
        for (int i = 0; i < 4; ++i) {
            const Rect &p = cuts[k][i];
            perimeter += perimeter_cells(p);
            if (p.live()) down += size_t(p.height()) * ((p.x0 != x0) + (p.x1 != x1));
            if (p.cells() > kept) {
                kept = p.cells();
                largest = i;
            }
        }
        const bool better = best < 0 || perimeter < best_perimeter ||
                            (perimeter == best_perimeter &&
                             (down < best_down || (down == best_down && kept > best_kept)));
        if (better) {
            best = k;
            keep = largest;
            best_perimeter = perimeter;
            best_down = down;
            best_kept = kept;
        }
    }
    const Rect *piece = cuts[best];
    if (!piece[keep].live()) {
        remove_rect(grid, id); // r was the cell alone
    } else {
        rect_of[c] = -1;
        rects.set(size_t(id), piece[keep]);
        for (int k = 0; k < 4; ++k)
            if (k != keep && piece[k].live()) new_rect(grid, piece[k]);
    }
    // The moves around c changed; elsewhere only cells on a cut can change
    // (a cell outside r sees other rectangles across r's sides as before, and
    // a piece's cells off the cut keep their neighbours). A side of a piece
    // that is not on r's own side lies on a cut.
    refresh_retained(grid, cell.grown(1));
    for (int k = 0; k < 4; ++k) {
        const Rect &p = piece[k];
        if (!p.live()) continue;
        // A one-wide piece's two sides are one line: refreshed once.
        const bool top = p.y0 != y0, bottom = p.y1 != y1 && (p.y1 != p.y0 || !top);
        const bool left = p.x0 != x0, right = p.x1 != x1 && (p.x1 != p.x0 || !left);
        if (top) refresh_line(grid, Rect{p.x0, p.y0, p.x1, p.y0}, r, X, Y);
        if (bottom) refresh_line(grid, Rect{p.x0, p.y1, p.x1, p.y1}, r, X, Y);
        if (left) refresh_line(grid, Rect{p.x0, p.y0, p.x0, p.y1}, r, X, Y);
        if (right) refresh_line(grid, Rect{p.x1, p.y0, p.x1, p.y1}, r, X, Y);
    }
}

void Decomposition::free_cell(const Grid &grid, int32_t x, int32_t y) noexcept {
    const Rect cell{x, y, x, y};
    int32_t id = new_rect(grid, cell);
    // The moves around the cell changed, and its own rectangle is new.
    refresh_retained(grid, cell.grown(1));
    if (!options.merge) return;
    auto at = [&](int32_t xx, int32_t yy) { return rect_of[grid.index(xx, yy)]; };
    for (;;) {
        const Rect r = rects[size_t(id)];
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
        // Relabel the smaller of the two, so that a cell freed beside a
        // large room costs the size of its own side of the seam.
        int32_t big = id, small = other;
        if (rects[size_t(other)].cells() > r.cells()) std::swap(big, small);
        const Rect s = rects[size_t(small)];
        const Rect joined = hull(r, rects[size_t(other)]);
        retire(small);
        rects.set(size_t(big), joined);
        relabel(grid, s, big);
        refresh_seam(grid, joined, s);
        id = big;
    }
}

// The legal moves from perimeter cell c of rectangle id into another
// rectangle. Templated on the neighbourhood like the searches: this is the
// inner loop of every refresh, so of a build and of an update.
template <bool kEight>
uint8_t Decomposition::crossings_of(const Grid &grid, uint32_t c, int32_t id) const noexcept {
    uint32_t moves = 0;
    grid.for_each_legal_move<kEight>(c, [&](int m) {
        const int32_t other = rect_of[c + uint32_t(grid.offset(m))];
        if (other >= 0 && other != id) moves |= 1u << m;
    });
    return uint8_t(moves);
}

template <bool kEight>
int64_t Decomposition::refresh_box(const Grid &grid, Rect b) noexcept {
    int64_t change = 0;
    for (int32_t y = b.y0; y <= b.y1; ++y) {
        const uint32_t row = grid.index(0, y);
        for (int32_t x = b.x0; x <= b.x1; ++x) {
            const uint32_t c = row + uint32_t(x);
            const int32_t id = rect_of[c];
            const bool perimeter = id >= 0 && rects[size_t(id)].on_perimeter(x, y);
            const uint8_t moves = perimeter ? crossings_of<kEight>(grid, c, id) : 0;
            crossings[c] = moves;
            const bool keep = perimeter && (moves != 0 || !options.perimeter_reduction);
            const bool was = is_retained(x, y);
            if (keep == was) continue;
            change += keep ? 1 : -1;
            set_retained(x, y, keep);
        }
    }
    return change;
}

int64_t Decomposition::refresh_counted(const Grid &grid, Rect box) noexcept {
    const Rect b = grid.clip(box);
    if (!b.live()) return 0;
    return grid.eight ? refresh_box<true>(grid, b) : refresh_box<false>(grid, b);
}

void Decomposition::refresh_retained(const Grid &grid, Rect box) noexcept {
    retained_count += uint64_t(refresh_counted(grid, box));
}

void Decomposition::build(const Grid &grid, DecompositionOptions opts, bool parallel) {
    options = opts;
    eight = grid.eight;
    assign_cells(rect_of, grid.cells(), int32_t(-1));
    assign_cells(crossings, grid.cells(), uint8_t(0));
    retained_rows.reset(grid.height, grid.width);
    retained_cols.reset(grid.width, grid.height);
    rects.clear();
    live_rects = 0;
    retained_count = 0;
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
        merge(grid, all, ids.data(), false);
    }
    if (parallel && grid.cells() >= kParallelCells && grid.height >= 128) {
        // The two halves write disjoint words of both retained bitsets (a
        // column's words hold 64 rows: the halves meet on a multiple of 64)
        // and read only what the cover wrote.
        const int32_t mid = (grid.height / 2) & ~int32_t(63);
        int64_t above = 0, below = 0;
        run_beside(
            true, [&] { below = refresh_counted(grid, Rect{0, mid, all.x1, all.y1}); },
            [&] { above = refresh_counted(grid, Rect{0, 0, all.x1, mid - 1}); });
        retained_count += uint64_t(above + below);
    } else {
        refresh_retained(grid, all);
    }
    // The cover reserved a slot per cell; keep what the map really uses.
    rects.shrink_to_fit();
}

size_t Decomposition::memory_bytes() const {
    return rect_of.capacity() * sizeof(int32_t) + retained_rows.memory_bytes() +
           retained_cols.memory_bytes() + crossings.capacity() +
           rects.memory_bytes();
}

} // namespace rsr
