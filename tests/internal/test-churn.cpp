// SPDX-License-Identifier: MIT
// Dynamic maps: random sequences of rsr_update_cell and rsr_update_region on
// preprocessed maps, in both neighbourhoods and under every option
// combination, each batch followed by (a) the decomposition's invariants,
// checked white-box against a recomputation, and (b) every query between two
// free cells, by RSR and by jump point search (JPS+ too), compared with an independent
// Dijkstra on a mirrored grid, with every path walked.
#include <check.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <initializer_list>
#include <vector>

extern "C" {
#include "oracle.h"
}
#include "helpers.h"
#include "map/map.hpp"
#include "retained-rule.hpp"
#include "structures/retained.hpp"

namespace {

// The run ends read back against their definitions, every free cell walked
// cell by cell: a straight run lives when it meets a forced neighbour (a
// side cell blocked where the run is and free where it steps) before a
// wall; a diagonal step is legal when its four cells are free; a diagonal
// run hops to the first cell where it cannot step on or a straight run
// lives.
void check_run_ends(const rsr_map *map, const char *what) {
    const rsr::Grid &g = map->grid;
    const rsr::RunEnds &e = map->run_ends;
    if (!e.built()) return;
    auto stored_live = [&](int32_t x, int32_t y, int32_t dx, int32_t dy) {
        if (g.eight) return e.live(x, y, dx, dy);
        return (e.bytes()[size_t(y) * size_t(g.stride) + size_t(x)] & rsr::RunEnds::bit(dx, dy)) !=
               0;
    };
    auto blocked = [&](int32_t x, int32_t y) { // padded coordinates
        return g.blocked[size_t(y) * size_t(g.stride) + size_t(x)] != 0;
    };
    auto live = [&](int32_t x, int32_t y, int32_t dx, int32_t dy) {
        const int32_t ox = dy != 0, oy = dx != 0; // towards the side lines
        for (;; x += dx, y += dy) {
            if (blocked(x + dx, y + dy)) return false;
            for (int32_t s = -1; s <= 1; s += 2)
                if (blocked(x + s * ox, y + s * oy) && !blocked(x + dx + s * ox, y + dy + s * oy))
                    return true;
        }
    };
    auto legal = [&](int32_t x, int32_t y, int32_t dx, int32_t dy) {
        return !blocked(x, y) && !blocked(x + dx, y) && !blocked(x, y + dy) &&
               !blocked(x + dx, y + dy);
    };
    for (int32_t y = 1; y <= g.height; ++y)
        for (int32_t x = 1; x <= g.width; ++x) {
            if (blocked(x, y)) continue;
            for (int32_t d = -1; d <= 1; d += 2) {
                RSR_REQUIRE(stored_live(x, y, d, 0) == live(x, y, d, 0), "%s: (%d,%d) run %+d,0",
                            what, x - 1, y - 1, d);
                RSR_REQUIRE(stored_live(x, y, 0, d) == live(x, y, 0, d), "%s: (%d,%d) run 0,%+d",
                            what, x - 1, y - 1, d);
            }
            if (!g.eight) continue;
            for (int32_t dy = -1; dy <= 1; dy += 2)
                for (int32_t dx = -1; dx <= 1; dx += 2) {
                    RSR_REQUIRE(e.legal(x, y, dx, dy) == legal(x, y, dx, dy),
                                "%s: (%d,%d) step %+d,%+d", what, x - 1, y - 1, dx, dy);
                    if (!legal(x, y, dx, dy)) continue; // no run: next_stop is not asked
                    int32_t k = 1;
                    for (;; ++k) {
                        const int32_t cx = x + k * dx, cy = y + k * dy;
                        if (!legal(cx, cy, dx, dy) || live(cx, cy, dx, 0) || live(cx, cy, 0, dy))
                            break;
                    }
                    const rsr::RunEnds::Stop stop = e.next_stop(x, y, dx, dy);
                    RSR_REQUIRE(stop.steps == k,
                                "%s: (%d,%d) diagonal %+d,%+d stops after %d steps, not %d", what,
                                x - 1, y - 1, dx, dy, stop.steps, k);
                    // What the run finds there (a run reaches only free stops).
                    const int32_t sx = x + k * dx, sy = y + k * dy;
                    if (blocked(sx, sy)) continue;
                    const uint32_t found = (live(sx, sy, dx, 0) ? rsr::RunEnds::kAlongX : 0) |
                                           (live(sx, sy, 0, dy) ? rsr::RunEnds::kAlongY : 0) |
                                           (legal(sx, sy, dx, dy) ? 0 : rsr::RunEnds::kEnd);
                    RSR_REQUIRE(stop.what == found,
                                "%s: (%d,%d) diagonal %+d,%+d finds %u at its stop, not %u", what,
                                x - 1, y - 1, dx, dy, stop.what, found);
                }
        }
}

// The retained cells read off the bit lines (lib/structures/retained.hpp) against
// their definition, cell by cell: a perimeter cell is retained when a legal
// move leaves its rectangle (every perimeter cell without perimeter
// reduction). Each side's get, next, prev and count, and the map's count.
void check_retained(const rsr::Grid &g, const rsr::BitGrid &bits, const rsr::Decomposition &d,
                    const char *what) {
    const bool reduce = d.options.perimeter_reduction;
    auto defined = [&](const rsr::Rect &r, int32_t x, int32_t y) {
        return retained_by_definition(g, reduce, r, x, y);
    };
    uint64_t count = 0;
    for (size_t id = 0; id < d.rects.size(); ++id) {
        const rsr::Rect r = d.rects[id];
        if (!r.live()) continue;
        for (int32_t y = r.y0; y <= r.y1; ++y)
            for (int32_t x = r.x0; x <= r.x1; ++x) count += defined(r, x, y);
        for (int s = 0; s < 4; ++s) {
            const rsr::SideBits side(bits, reduce, r, s);
            const bool horizontal = s == rsr::kTop || s == rsr::kBottom;
            const int32_t fixed = s == rsr::kTop      ? r.y0
                                  : s == rsr::kBottom ? r.y1
                                  : s == rsr::kLeft   ? r.x0
                                                      : r.x1;
            const int32_t lo = horizontal ? r.x0 : r.y0, hi = horizontal ? r.x1 : r.y1;
            std::vector<int> want(size_t(hi - lo + 1));
            uint32_t on = 0;
            for (int32_t v = lo; v <= hi; ++v) {
                const int32_t x = horizontal ? v : fixed, y = horizontal ? fixed : v;
                want[size_t(v - lo)] = defined(r, x, y);
                on += uint32_t(want[size_t(v - lo)]);
                RSR_REQUIRE(side.get(v) == bool(want[size_t(v - lo)]),
                            "%s: (%d,%d) on side %d of rectangle %zu: retained %d, defined %d",
                            what, x, y, s, id, int(side.get(v)), want[size_t(v - lo)]);
            }
            RSR_REQUIRE(side.count(lo, hi) == on, "%s: side %d of rectangle %zu counts %u, not %u",
                        what, s, id, side.count(lo, hi), on);
            for (int32_t v = lo; v <= hi; ++v) {
                int32_t next = -1, prev = -1;
                for (int32_t u = v; u <= hi && next < 0; ++u)
                    if (want[size_t(u - lo)]) next = u;
                for (int32_t u = v; u >= lo && prev < 0; --u)
                    if (want[size_t(u - lo)]) prev = u;
                RSR_REQUIRE(side.next(v, hi) == next && side.prev(v, lo) == prev,
                            "%s: side %d of rectangle %zu from %d: next %d (want %d), prev %d "
                            "(want %d)",
                            what, s, id, v, side.next(v, hi), next, side.prev(v, lo), prev);
            }
        }
    }
    RSR_REQUIRE(d.count_retained(bits) == count, "%s: %llu retained cells counted, %llu defined",
                what, (unsigned long long)d.count_retained(bits), (unsigned long long)count);
}

// Every free cell in exactly one live rectangle, every live rectangle free
// and found from its cells (its perimeter labelled exactly), the bit grid and run ends equal to a
// fresh build, and the retained cells as defined.
void check_invariants(const rsr_map *map, const char *what) {
    const rsr::Grid &g = map->grid;
    const rsr::Decomposition &d = *map->dec;
    uint64_t live = 0;
    for (size_t id = 0; id < d.rects.size(); ++id) {
        const rsr::Rect &r = d.rects[id];
        if (!r.live()) continue;
        ++live;
        for (int32_t y = r.y0; y <= r.y1; ++y)
            for (int32_t x = r.x0; x <= r.x1; ++x) {
                RSR_REQUIRE(g.free_at(x, y), "%s: rectangle %zu covers blocked (%d,%d)", what, id,
                            x, y);
                RSR_REQUIRE(d.owner(g, x, y) == int32_t(id),
                            "%s: (%d,%d) in rectangle %zu is found in %d", what, x, y, id,
                            d.owner(g, x, y));
                // A perimeter cell's label is exact (an interior one may be older).
                RSR_REQUIRE(!r.on_perimeter(x, y) || d.rect_of[g.index(x, y)] == int32_t(id),
                            "%s: (%d,%d) on rectangle %zu's perimeter is labelled %d", what, x, y,
                            id, d.rect_of[g.index(x, y)]);
            }
    }
    RSR_REQUIRE(live == d.live_rects, "%s: %llu live rectangles, counted %llu", what,
                (unsigned long long)live, (unsigned long long)d.live_rects);
    for (int32_t y = 0; y < g.height; ++y)
        for (int32_t x = 0; x < g.width; ++x) {
            int32_t id = d.rect_of[g.index(x, y)];
            RSR_REQUIRE(g.free_at(x, y) == (id >= 0), "%s: (%d,%d) free=%d but rectangle %d", what,
                        x, y, int(g.free_at(x, y)), id);
        }
    rsr::BitGrid bits;
    bits.build(g);
    RSR_REQUIRE(bits.same_as(map->bits), "%s: the bit grid differs from a fresh build", what);
    rsr::RunEnds ends;
    ends.build(g, map->bits);
    RSR_REQUIRE(ends.same_as(map->run_ends), "%s: the run ends differ from a fresh build", what);
    check_run_ends(map, what);
    check_retained(g, map->bits, d, what);
}

void check_queries(const rsr_map *map, const uint8_t *b, int w, int h, int eight,
                   const char *what) {
    rsr_path *path;
    ck_assert_int_eq(rsr_path_create(&path), RSR_OK);
    std::vector<double> dist(size_t(w * h));
    // RSR itself on a preprocessed map (the default may pick JPS there),
    // and JPS, the default on a plain one, as well below.
    const rsr_algorithm first =
        rsr_map_is_preprocessed(map) ? RSR_ALGORITHM_RSR : RSR_ALGORITHM_AUTO;
    for (int s = 0; s < w * h; ++s) {
        if (b[s]) continue;
        oracle_dijkstra(b, w, h, eight, s % w, s / w, dist.data());
        for (int t = 0; t < w * h; ++t) {
            if (b[t]) continue;
            rsr_status st = rsr_find_path_with(map, s % w, s / w, t % w, t / w, first, path);
            if (dist[size_t(t)] < 0) {
                RSR_REQUIRE(st == RSR_ERR_NO_PATH,
                            "%s (%d,%d)->(%d,%d): status %d, expected no path", what, s % w, s / w,
                            t % w, t / w, st);
                st = rsr_find_path_with(map, s % w, s / w, t % w, t / w, RSR_ALGORITHM_JPS, path);
                RSR_REQUIRE(st == RSR_ERR_NO_PATH,
                            "%s (%d,%d)->(%d,%d): JPS status %d, expected no path", what, s % w,
                            s / w, t % w, t / w, st);
                if (rsr_map_is_preprocessed(map)) {
                    st = rsr_find_path_with(map, s % w, s / w, t % w, t / w, RSR_ALGORITHM_JPS_PLUS,
                                            path);
                    RSR_REQUIRE(st == RSR_ERR_NO_PATH,
                                "%s (%d,%d)->(%d,%d): JPS+ status %d, expected no path", what,
                                s % w, s / w, t % w, t / w, st);
                }
                continue;
            }
            RSR_REQUIRE(st == RSR_OK, "%s (%d,%d)->(%d,%d): status %d", what, s % w, s / w, t % w,
                        t / w, st);
            RSR_REQUIRE(std::fabs(rsr_path_cost(path) - dist[size_t(t)]) < 1e-6,
                        "%s (%d,%d)->(%d,%d): cost %.6f, optimum %.6f", what, s % w, s / w, t % w,
                        t / w, rsr_path_cost(path), dist[size_t(t)]);
            const char *fault =
                oracle_check_walk(b, w, h, eight, s % w, s / w, t % w, t / w, rsr_path_points(path),
                                  rsr_path_size(path), rsr_path_cost(path));
            RSR_REQUIRE(!fault, "%s (%d,%d)->(%d,%d): %s", what, s % w, s / w, t % w, t / w, fault);
            // Jump point search reads the bit grid the updates keep current,
            // JPS+ the run ends too, and JPS pruned the block tree (stale
            // since an update, when it answers as JPS+).
            for (rsr_algorithm jps : {RSR_ALGORITHM_JPS, RSR_ALGORITHM_JPS_PLUS,
                                      RSR_ALGORITHM_JPS_PRUNED, RSR_ALGORITHM_JPS_LANDMARKS}) {
                if (jps != RSR_ALGORITHM_JPS && !rsr_map_is_preprocessed(map)) continue;
                const char *name = jps == RSR_ALGORITHM_JPS          ? "JPS"
                                   : jps == RSR_ALGORITHM_JPS_PLUS   ? "JPS+"
                                   : jps == RSR_ALGORITHM_JPS_PRUNED ? "JPS pruned"
                                                                     : "JPS with landmarks";
                st = rsr_find_path_with(map, s % w, s / w, t % w, t / w, jps, path);
                RSR_REQUIRE(st == RSR_OK && std::fabs(rsr_path_cost(path) - dist[size_t(t)]) < 1e-6,
                            "%s (%d,%d)->(%d,%d): %s status %d cost %.6f, optimum %.6f", what,
                            s % w, s / w, t % w, t / w, name, st, rsr_path_cost(path),
                            dist[size_t(t)]);
                fault = oracle_check_walk(b, w, h, eight, s % w, s / w, t % w, t / w,
                                          rsr_path_points(path), rsr_path_size(path),
                                          rsr_path_cost(path));
                RSR_REQUIRE(!fault, "%s (%d,%d)->(%d,%d) %s: %s", what, s % w, s / w, t % w, t / w,
                            name, fault);
            }
        }
    }
    rsr_path_destroy(path);
}

// Picks a cell the churn should favour now and then: the map border or a
// corner of some rectangle.
void interesting_cell(const rsr_map *map, oracle_rng *rng, int *x, int *y) {
    const rsr::Grid &g = map->grid;
    if (oracle_below(rng, 2)) {
        *x = oracle_below(rng, 2) ? 0 : g.width - 1;
        *y = oracle_below(rng, g.height);
        if (oracle_below(rng, 2)) std::swap(*x, *y), *x = *x % g.width, *y = *y % g.height;
        return;
    }
    const auto &rects = map->dec->rects;
    if (rects.size() == 0 || !rects[size_t(oracle_below(rng, int(rects.size())))].live()) {
        *x = oracle_below(rng, g.width);
        *y = oracle_below(rng, g.height);
        return;
    }
    const rsr::Rect &r = rects[size_t(oracle_below(rng, int(rects.size())))];
    if (!r.live()) return interesting_cell(map, rng, x, y);
    *x = oracle_below(rng, 2) ? r.x0 : r.x1;
    *y = oracle_below(rng, 2) ? r.y0 : r.y1;
}

// local: every single-cell update takes the split/merge path, however small
// the rectangles around it (rsr_map::recover_cells 0).
void churn(int seed, int maps, bool local = false) {
    oracle_rng rng = {0xabcdef1234567ULL + uint64_t(seed) * 0x9e3779b97f4a7c15ULL};
    for (int m = 0; m < maps; ++m) {
        const int w = 1 + oracle_below(&rng, 12), h = 1 + oracle_below(&rng, 12);
        const int eight = oracle_below(&rng, 2);
        std::vector<uint8_t> b(size_t(w * h));
        oracle_fill(&rng, oracle_below(&rng, ORACLE_KINDS), w, h, b.data());
        rsr_map *map;
        ck_assert_int_eq(
            rsr_map_create(w, h, b.data(), eight ? RSR_NEIGHBORHOOD_8 : RSR_NEIGHBORHOOD_4, &map),
            RSR_OK);
        const int options = oracle_below(&rng, 8);
        rsr_map_set_option(map, RSR_OPTION_PERIMETER_REDUCTION, options & 1);
        rsr_map_set_option(map, RSR_OPTION_ONLINE_PRUNING, (options >> 1) & 1);
        rsr_map_set_option(map, RSR_OPTION_MERGE_RECTANGLES, (options >> 2) & 1);
        if (local) map->recover_cells = 0;
        ck_assert_int_eq(rsr_preprocess(map), RSR_OK);
        for (int batch = 0; batch < 6; ++batch) {
            const int updates = 1 + oracle_below(&rng, 4);
            for (int u = 0; u < updates; ++u) {
                int x = oracle_below(&rng, w), y = oracle_below(&rng, h);
                switch (oracle_below(&rng, 6)) {
                case 0: { // a region, sometimes the whole map
                    int rw = 1 + oracle_below(&rng, w - x), rh = 1 + oracle_below(&rng, h - y);
                    std::vector<uint8_t> patch(size_t(rw * rh));
                    int density = oracle_below(&rng, 100);
                    for (auto &p : patch) p = oracle_below(&rng, 100) < density;
                    ck_assert_int_eq(rsr_update_region(map, x, y, rw, rh, patch.data()), RSR_OK);
                    for (int j = 0; j < rh; ++j)
                        for (int i = 0; i < rw; ++i)
                            b[size_t((y + j) * w + x + i)] = patch[size_t(j * rw + i)];
                    break;
                }
                case 1: // out of range: an error, nothing changes
                    ck_assert_int_eq(rsr_update_cell(map, oracle_below(&rng, 2) ? -1 : w, y, 1),
                                     RSR_ERR_OUT_OF_BOUNDS);
                    ck_assert_int_eq(rsr_update_cell(map, x, oracle_below(&rng, 2) ? -1 : h, 0),
                                     RSR_ERR_OUT_OF_BOUNDS);
                    break;
                case 2: // already in the requested state
                    ck_assert_int_eq(rsr_update_cell(map, x, y, b[size_t(y * w + x)]), RSR_OK);
                    break;
                case 3: // the border or a rectangle corner
                    interesting_cell(map, &rng, &x, &y);
                    /* fall through */
                default: { // toggle one cell
                    uint8_t v = !b[size_t(y * w + x)];
                    ck_assert_int_eq(rsr_update_cell(map, x, y, v), RSR_OK);
                    b[size_t(y * w + x)] = v;
                    break;
                }
                }
            }
            char what[96];
            std::snprintf(what, sizeof what, "seed %d map %d (%dx%d, %d-conn, options %d) batch %d",
                          seed, m, w, h, eight ? 8 : 4, options, batch);
            for (int y = 0; y < h; ++y)
                for (int x = 0; x < w; ++x)
                    RSR_REQUIRE(rsr_map_is_blocked(map, x, y) == b[size_t(y * w + x)],
                                "%s: map and mirror disagree at (%d,%d)", what, x, y);
            check_invariants(map, what);
            check_queries(map, b.data(), w, h, eight, what);
            if (batch % 3 == 2) { // the landmarks' repairs finished, the tree built again
                ck_assert_int_eq(rsr_map_maintain(map, UINT64_MAX), RSR_OK);
                RSR_REQUIRE(!map->rectangles() || (map->blocks.built() && !map->blocks.repaired()),
                            "%s: the block tree not built again by rsr_map_maintain", what);
                check_invariants(map, what);
                check_queries(map, b.data(), w, h, eight, what);
            }
        }
        // Built again from scratch on the churned grid: the block tree is
        // current, and JPS pruned prunes.
        ck_assert_int_eq(rsr_preprocess(map), RSR_OK);
        RSR_REQUIRE(map->blocks.built(), "seed %d map %d: no block tree after rsr_preprocess", seed,
                    m);
        check_queries(map, b.data(), w, h, eight, "after the churn, preprocessed again");
        rsr_map_destroy(map);
    }
}

START_TEST(churn_random) { churn(_i, std::max(1, int(80 * test_scale()))); }
END_TEST

START_TEST(churn_random_local) { churn(1000 + _i, std::max(1, int(80 * test_scale())), true); }
END_TEST

// Queries interleaved with updates that touch the query's own start and
// goal: block the goal (an error), free it again, block a start's rectangle.
START_TEST(churn_start_goal) {
    const int w = 9, h = 7;
    std::vector<uint8_t> b(size_t(w * h), 0);
    for (int eight = 0; eight < 2; ++eight) {
        rsr_map *map;
        ck_assert_int_eq(
            rsr_map_create(w, h, b.data(), eight ? RSR_NEIGHBORHOOD_8 : RSR_NEIGHBORHOOD_4, &map),
            RSR_OK);
        ck_assert_int_eq(rsr_preprocess(map), RSR_OK);
        rsr_path *path;
        ck_assert_int_eq(rsr_path_create(&path), RSR_OK);
        ck_assert_int_eq(rsr_update_cell(map, 8, 6, 1), RSR_OK);
        ck_assert_int_eq(rsr_find_path(map, 0, 0, 8, 6, path), RSR_ERR_BLOCKED);
        ck_assert_int_eq(rsr_update_cell(map, 8, 6, 0), RSR_OK);
        ck_assert_int_eq(rsr_find_path(map, 0, 0, 8, 6, path), RSR_OK);
        // A wall with one door between start and goal; then close the door.
        uint8_t wall[7] = {1, 1, 1, 0, 1, 1, 1};
        ck_assert_int_eq(rsr_update_region(map, 4, 0, 1, 7, wall), RSR_OK);
        ck_assert_int_eq(rsr_find_path(map, 0, 0, 8, 6, path), RSR_OK);
        ck_assert_int_eq(rsr_update_cell(map, 4, 3, 1), RSR_OK);
        ck_assert_int_eq(rsr_find_path(map, 0, 0, 8, 6, path), RSR_ERR_NO_PATH);
        ck_assert_int_eq(rsr_update_cell(map, 4, 3, 0), RSR_OK);
        ck_assert_int_eq(rsr_find_path(map, 0, 0, 8, 6, path), RSR_OK);
        rsr_path_destroy(path);
        rsr_map_destroy(map);
    }
}
END_TEST

// The single-cell repairs one path at a time: cuts of long thin rectangles
// (by rows and by columns), the same cell toggled over and over, blocks in
// the middle of a room and the merges when they are freed again.
START_TEST(churn_split_merge) {
    struct Case {
        int w, h;
        int cells[8][2]; // toggled in this order, then again in reverse
    };
    const Case cases[] = {
        {30, 1, {{15, 0}, {14, 0}, {0, 0}, {29, 0}, {16, 0}, {15, 0}, {1, 0}, {28, 0}}},
        {1, 30, {{0, 15}, {0, 14}, {0, 0}, {0, 29}, {0, 16}, {0, 15}, {0, 1}, {0, 28}}},
        {24, 3, {{12, 1}, {12, 0}, {12, 2}, {5, 1}, {6, 0}, {0, 1}, {23, 2}, {11, 1}}},
        {12, 12, {{6, 6}, {5, 5}, {7, 7}, {6, 5}, {0, 6}, {11, 6}, {6, 0}, {6, 11}}},
        {12, 12, {{6, 6}, {6, 6}, {6, 6}, {6, 6}, {5, 6}, {5, 6}, {6, 6}, {7, 6}}},
    };
    for (const Case &c : cases)
        for (int eight = 0; eight < 2; ++eight)
            for (int merge = 0; merge < 2; ++merge) {
                std::vector<uint8_t> b(size_t(c.w * c.h), 0);
                rsr_map *map;
                ck_assert_int_eq(rsr_map_create(c.w, c.h, b.data(),
                                                eight ? RSR_NEIGHBORHOOD_8 : RSR_NEIGHBORHOOD_4,
                                                &map),
                                 RSR_OK);
                rsr_map_set_option(map, RSR_OPTION_MERGE_RECTANGLES, merge);
                map->recover_cells = 0; // these maps are small: force split and merge
                ck_assert_int_eq(rsr_preprocess(map), RSR_OK);
                for (int step = 0; step < 16; ++step) {
                    const int *cell = c.cells[step < 8 ? step : 15 - step];
                    const size_t i = size_t(cell[1] * c.w + cell[0]);
                    b[i] = !b[i];
                    ck_assert_int_eq(rsr_update_cell(map, cell[0], cell[1], b[i]), RSR_OK);
                    char what[96];
                    std::snprintf(what, sizeof what, "%dx%d %d-conn merge %d step %d (%d,%d)", c.w,
                                  c.h, eight ? 8 : 4, merge, step, cell[0], cell[1]);
                    check_invariants(map, what);
                    check_queries(map, b.data(), c.w, c.h, eight, what);
                }
                rsr_map_destroy(map);
            }
}
END_TEST

// A blocked cell in a room is cut around in the way with the fewest
// perimeter cells (two bands and stubs, a band and a stub to the nearer
// edge, a band and an L, a pinwheel): every cell of open rooms of several
// shapes blocked alone, then a second cell blocked in one of the pieces,
// then both freed (the merges), each step against a fresh recomputation and
// Dijkstra.
START_TEST(churn_block_every_cell) {
    const int shapes[][2] = {{9, 7}, {7, 9}, {8, 3}, {1, 6}, {5, 5}};
    for (const auto &shape : shapes)
        for (int eight = 0; eight < 2; ++eight)
            for (int merge = 0; merge < 2; ++merge) {
                const int w = shape[0], h = shape[1];
                std::vector<uint8_t> b(size_t(w * h), 0);
                rsr_map *map;
                ck_assert_int_eq(rsr_map_create(w, h, b.data(),
                                                eight ? RSR_NEIGHBORHOOD_8 : RSR_NEIGHBORHOOD_4,
                                                &map),
                                 RSR_OK);
                rsr_map_set_option(map, RSR_OPTION_MERGE_RECTANGLES, merge);
                map->recover_cells = 0; // force the split, however small the room
                ck_assert_int_eq(rsr_preprocess(map), RSR_OK);
                for (int c = 0; c < w * h; ++c) {
                    const int second = (c * 7 + 3) % (w * h);
                    const int steps[4][2] = {{c, 1}, {second, 1}, {c, 0}, {second, 0}};
                    for (const auto &step : steps) {
                        const size_t i = size_t(step[0]);
                        if (b[i] == step[1]) continue;
                        b[i] = uint8_t(step[1]);
                        ck_assert_int_eq(rsr_update_cell(map, step[0] % w, step[0] / w, step[1]),
                                         RSR_OK);
                        char what[96];
                        std::snprintf(what, sizeof what, "%dx%d %d-conn merge %d: (%d,%d) set %d",
                                      w, h, eight ? 8 : 4, merge, step[0] % w, step[0] / w,
                                      step[1]);
                        check_invariants(map, what);
                        check_queries(map, b.data(), w, h, eight, what);
                    }
                }
                rsr_map_destroy(map);
            }
}
END_TEST

// Every single-cell update re-covered (rsr_map::recover_cells forced up)
// around the doors of a wall between two rooms: the merge after each
// re-cover keeps the larger rectangle's id and refreshes only its seams.
// From `sources` random cells (the free ones), to `targets` random cells
// each: every search in algs against Dijkstra on b, every path walked.
void check_sampled_queries(const rsr_map *map, rsr_path *path, const std::vector<uint8_t> &b, int w,
                           int h, int eight, oracle_rng *rng, int sources, int targets,
                           std::initializer_list<rsr_algorithm> algs, const char *what) {
    std::vector<double> dist(size_t(w * h));
    for (int k = 0; k < sources; ++k) {
        const int s = oracle_below(rng, w * h);
        if (b[size_t(s)]) continue;
        oracle_dijkstra(b.data(), w, h, eight, s % w, s / w, dist.data());
        for (int q = 0; q < targets; ++q) {
            const int t = oracle_below(rng, w * h);
            if (b[size_t(t)]) continue;
            for (rsr_algorithm alg : algs) {
                const rsr_status st =
                    rsr_find_path_with(map, s % w, s / w, t % w, t / w, alg, path);
                if (dist[size_t(t)] < 0) {
                    RSR_REQUIRE(st == RSR_ERR_NO_PATH,
                                "%s (%d,%d)->(%d,%d) alg %d: status %d, no path", what, s % w,
                                s / w, t % w, t / w, int(alg), st);
                    continue;
                }
                RSR_REQUIRE(st == RSR_OK && std::fabs(rsr_path_cost(path) - dist[size_t(t)]) < 1e-6,
                            "%s (%d,%d)->(%d,%d) alg %d: status %d cost %.6f, optimum %.6f", what,
                            s % w, s / w, t % w, t / w, int(alg), st, rsr_path_cost(path),
                            dist[size_t(t)]);
                const char *fault = oracle_check_walk(b.data(), w, h, eight, s % w, s / w, t % w,
                                                      t / w, rsr_path_points(path),
                                                      rsr_path_size(path), rsr_path_cost(path));
                RSR_REQUIRE(!fault, "%s (%d,%d)->(%d,%d) alg %d: %s", what, s % w, s / w, t % w,
                            t / w, int(alg), fault);
            }
        }
    }
}

// Random toggles near the doors, each followed by the invariants and RSR
// against Dijkstra from a few sources.
START_TEST(churn_recover_beside_rooms) {
    const int w = 40, h = 24;
    oracle_rng rng = {0x7ec0ULL + uint64_t(_i)};
    const int eight = _i & 1;
    std::vector<uint8_t> b(size_t(w * h), 0);
    for (int y = 0; y < h; ++y) b[size_t(y * w + 20)] = y != 5 && y != 17; // a wall, two doors
    rsr_map *map;
    ck_assert_int_eq(
        rsr_map_create(w, h, b.data(), eight ? RSR_NEIGHBORHOOD_8 : RSR_NEIGHBORHOOD_4, &map),
        RSR_OK);
    rsr_map_set_option(map, RSR_OPTION_MERGE_RECTANGLES, 1);
    map->recover_cells = UINT64_MAX; // every single-cell update re-covers and merges
    ck_assert_int_eq(rsr_preprocess(map), RSR_OK);
    rsr_path *path;
    ck_assert_int_eq(rsr_path_create(&path), RSR_OK);
    for (int step = 0; step < 60; ++step) {
        const int door = oracle_below(&rng, 2) ? 5 : 17;
        const int x = 20 - 3 + oracle_below(&rng, 7), y = door - 3 + oracle_below(&rng, 7);
        const size_t i = size_t(y * w + x);
        b[i] = !b[i];
        ck_assert_int_eq(rsr_update_cell(map, x, y, b[i]), RSR_OK);
        char what[96];
        std::snprintf(what, sizeof what, "recover %d-conn step %d (%d,%d) set %d", eight ? 8 : 4,
                      step, x, y, int(b[i]));
        check_invariants(map, what);
        check_sampled_queries(map, path, b, w, h, eight, &rng, 3, 40, {RSR_ALGORITHM_RSR}, what);
    }
    rsr_path_destroy(path);
    rsr_map_destroy(map);
}
END_TEST

// Updates on maps longer than a group of the run ends' event lines (64
// positions) both ways, in rooms large enough that a split cuts across
// dozens of cells: the busy bits a diagonal hop skips groups by, and the
// cut and seam lines written a word at a time, must stay as a fresh build
// has them. The invariants after every toggle, then RSR and JPS+ against
// Dijkstra from a few sources.
START_TEST(churn_large_rooms) {
    const int w = _i & 1 ? 131 : 197, h = _i & 1 ? 197 : 131;
    oracle_rng rng = {0x1a76e00ULL + uint64_t(_i)};
    const int eight = _i < 2;
    std::vector<uint8_t> b(size_t(w * h), 0);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const bool wall = (x % 48 == 47 && y % 24 != 11) || (y % 40 == 39 && x % 30 != 7);
            b[size_t(y * w + x)] = wall || oracle_below(&rng, 200) == 0;
        }
    rsr_map *map;
    ck_assert_int_eq(
        rsr_map_create(w, h, b.data(), eight ? RSR_NEIGHBORHOOD_8 : RSR_NEIGHBORHOOD_4, &map),
        RSR_OK);
    map->recover_cells = 0; // split and merge, however small the room
    ck_assert_int_eq(rsr_preprocess(map), RSR_OK);
    rsr_path *path;
    ck_assert_int_eq(rsr_path_create(&path), RSR_OK);
    const int steps = std::max(4, int(40 * test_scale()));
    for (int step = 0; step < steps; ++step) {
        const int x = oracle_below(&rng, w), y = oracle_below(&rng, h);
        const size_t i = size_t(y * w + x);
        b[i] = !b[i];
        ck_assert_int_eq(rsr_update_cell(map, x, y, b[i]), RSR_OK);
        char what[96];
        std::snprintf(what, sizeof what, "large rooms %dx%d %d-conn step %d (%d,%d) set %d", w, h,
                      eight ? 8 : 4, step, x, y, int(b[i]));
        check_invariants(map, what);
        check_sampled_queries(map, path, b, w, h, eight, &rng, 2, 25,
                              {RSR_ALGORITHM_RSR, RSR_ALGORITHM_JPS_PLUS}, what);
    }
    rsr_path_destroy(path);
    rsr_map_destroy(map);
}
END_TEST

// Fresh builds of maps large enough for the cover's later rectangles to
// open corners whose bound exceeds the bucket being scanned (lost seeds
// left free cells uncovered, and RSR then detoured around them): the
// invariants, then RSR against Dijkstra from a few sources.
void check_fresh(const uint8_t *b, int w, int h, int eight, int merge, oracle_rng *rng,
                 const char *what) {
    rsr_map *map;
    ck_assert_int_eq(rsr_map_create(w, h, b, eight ? RSR_NEIGHBORHOOD_8 : RSR_NEIGHBORHOOD_4, &map),
                     RSR_OK);
    rsr_map_set_option(map, RSR_OPTION_MERGE_RECTANGLES, merge);
    ck_assert_int_eq(rsr_preprocess(map), RSR_OK);
    check_invariants(map, what);
    rsr_path *path;
    ck_assert_int_eq(rsr_path_create(&path), RSR_OK);
    std::vector<double> dist(size_t(w) * size_t(h));
    auto free_cell = [&]() {
        for (int tries = 0; tries < 1000; ++tries) {
            const int c = oracle_below(rng, w * h);
            if (!b[c]) return c;
        }
        return -1;
    };
    for (int k = 0; k < 4; ++k) {
        const int s = free_cell();
        if (s < 0) break;
        oracle_dijkstra(b, w, h, eight, s % w, s / w, dist.data());
        for (int q = 0; q < 50; ++q) {
            const int t = free_cell();
            if (t < 0) break;
            const rsr_status st =
                rsr_find_path_with(map, s % w, s / w, t % w, t / w, RSR_ALGORITHM_RSR, path);
            if (dist[size_t(t)] < 0) {
                RSR_REQUIRE(st == RSR_ERR_NO_PATH,
                            "%s (%d,%d)->(%d,%d): status %d, expected no path", what, s % w, s / w,
                            t % w, t / w, st);
                continue;
            }
            RSR_REQUIRE(st == RSR_OK && std::fabs(rsr_path_cost(path) - dist[size_t(t)]) < 1e-6,
                        "%s (%d,%d)->(%d,%d): status %d cost %.6f, optimum %.6f", what, s % w,
                        s / w, t % w, t / w, st, rsr_path_cost(path), dist[size_t(t)]);
            const char *fault =
                oracle_check_walk(b, w, h, eight, s % w, s / w, t % w, t / w, rsr_path_points(path),
                                  rsr_path_size(path), rsr_path_cost(path));
            RSR_REQUIRE(!fault, "%s (%d,%d)->(%d,%d): %s", what, s % w, s / w, t % w, t / w, fault);
        }
    }
    rsr_path_destroy(path);
    rsr_map_destroy(map);
}

START_TEST(fresh_noise) {
    const int w = 300, h = 300, densities[] = {5, 10, 20, 30, 40};
    oracle_rng rng = {0x5eed0000ULL + uint64_t(_i)};
    std::vector<uint8_t> b(size_t(w * h));
    for (int density : densities) {
        for (auto &c : b) c = oracle_below(&rng, 100) < density;
        char what[96];
        std::snprintf(what, sizeof what, "fresh %dx%d noise %d%%, %d-conn, merge %d", w, h, density,
                      _i & 1 ? 8 : 4, _i >> 1);
        check_fresh(b.data(), w, h, _i & 1, _i >> 1, &rng, what);
    }
}
END_TEST

START_TEST(fresh_structured) {
    const int w = 301, h = 257;
    oracle_rng rng = {0x57a7ULL + uint64_t(_i)};
    std::vector<uint8_t> b(size_t(w * h));
    for (int kind = 0; kind < ORACLE_KINDS; ++kind) {
        oracle_fill(&rng, kind, w, h, b.data());
        char what[96];
        std::snprintf(what, sizeof what, "fresh %dx%d kind %d, %d-conn, merge %d", w, h, kind,
                      _i & 1 ? 8 : 4, _i >> 1);
        check_fresh(b.data(), w, h, _i & 1, _i >> 1, &rng, what);
    }
}
END_TEST

// Maps longer than one tile of the run ends' build (64 positions across,
// 512 cells along) in both directions, wide and tall: the stop lines come
// out of several tiles, each line's word from more than one.
START_TEST(fresh_tiles) {
    const int shapes[2][2] = {{600, 131}, {131, 600}};
    const int w = shapes[_i & 1][0], h = shapes[_i & 1][1];
    oracle_rng rng = {0x711e5ULL + uint64_t(_i)};
    std::vector<uint8_t> b(size_t(w * h));
    const int kinds[] = {ORACLE_NOISE, ORACLE_ROOMS, ORACLE_MAZE};
    for (int kind : kinds) {
        oracle_fill(&rng, kind, w, h, b.data());
        char what[96];
        std::snprintf(what, sizeof what, "fresh %dx%d kind %d, 8-conn", w, h, kind);
        check_fresh(b.data(), w, h, 1, 1, &rng, what);
    }
}
END_TEST

Suite *churn_suite() {
    Suite *s = suite_create("churn");
    TCase *tc = tcase_create("updates");
    tcase_set_timeout(tc, 600);
    tcase_add_loop_test(tc, churn_random, 0, 16);
    tcase_add_test(tc, churn_start_goal);
    tcase_add_test(tc, churn_split_merge);
    tcase_add_test(tc, churn_block_every_cell);
    tcase_add_loop_test(tc, churn_recover_beside_rooms, 0, 4);
    tcase_add_loop_test(tc, churn_random_local, 0, 8);
    tcase_add_loop_test(tc, churn_large_rooms, 0, 4);
    suite_add_tcase(s, tc);
    TCase *fresh = tcase_create("fresh");
    tcase_set_timeout(fresh, 600);
    tcase_add_loop_test(fresh, fresh_noise, 0, 4);
    tcase_add_loop_test(fresh, fresh_structured, 0, 4);
    tcase_add_loop_test(fresh, fresh_tiles, 0, 2);
    suite_add_tcase(s, fresh);
    return s;
}

} // namespace

RSR_CHECK_MAIN(churn_suite)
