/* SPDX-License-Identifier: MIT
 * Waypoints and smoothed paths (rsr_path_waypoints, rsr_path_smoothed) in
 * both neighbourhoods, on plain and preprocessed maps, before and after
 * updates. Each smoothed segment is checked by an exact supercover test
 * written here (rational arithmetic on the doubled grid, sharing nothing
 * with the library's walk), and its length against the grid path's cost. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "helpers.h"
#include "oracle.h"
#include "rsr.h"

enum { W = 41, H = 29 };

/* The grid the segment checks read: set before each check. */
static int64_t grid_w = W, grid_h = H;

static int blocked_at(const uint8_t *b, int64_t x, int64_t y) {
    return x < 0 || y < 0 || x >= grid_w || y >= grid_h || b[y * grid_w + x];
}

/* p/q < r/s for positive q and s. */
static int less(int64_t p, int64_t q, int64_t r, int64_t s) { return p * s < r * q; }

/* Whether the segment between the centres of a and b crosses the open
 * interior of cell (cx, cy). In doubled coordinates the segment runs from
 * (x0, y0) to (x0 + DX, y0 + DY) and the cell is (2cx, 2cx + 2) x (2cy, 2cy + 2). */
static int crosses_cell(rsr_point a, rsr_point b, int64_t cx, int64_t cy) {
    const int64_t x0 = 2 * a.x + 1, y0 = 2 * a.y + 1, d[2] = {2 * (b.x - a.x), 2 * (b.y - a.y)};
    const int64_t o[2] = {x0, y0}, lo_side[2] = {2 * cx, 2 * cy};
    /* t in the open interval (lo_n/lo_d, hi_n/hi_d), starting with [0, 1]. */
    int64_t lo_n = 0, lo_d = 1, hi_n = 1, hi_d = 1;
    for (int k = 0; k < 2; ++k) {
        if (d[k] == 0) {
            if (!(lo_side[k] < o[k] && o[k] < lo_side[k] + 2)) return 0;
            continue;
        }
        int64_t t1n = lo_side[k] - o[k], t2n = lo_side[k] + 2 - o[k], den = d[k];
        if (den < 0) {
            den = -den;
            t1n = -t1n;
            t2n = -t2n;
        }
        if (t1n > t2n) {
            const int64_t t = t1n;
            t1n = t2n;
            t2n = t;
        }
        if (less(lo_n, lo_d, t1n, den)) lo_n = t1n, lo_d = den;
        if (less(t2n, den, hi_n, hi_d)) hi_n = t2n, hi_d = den;
    }
    return less(lo_n, lo_d, hi_n, hi_d);
}

/* The test's statement of line of sight: every cell the segment's interior
 * crosses is free; at every lattice corner it passes through, the two
 * cells beside it (not entered) are not both blocked. */
static const char *segment_fault(const uint8_t *b, rsr_point a, rsr_point c) {
    const int64_t x0 = a.x < c.x ? a.x : c.x, x1 = a.x < c.x ? c.x : a.x;
    const int64_t y0 = a.y < c.y ? a.y : c.y, y1 = a.y < c.y ? c.y : a.y;
    for (int64_t y = y0; y <= y1; ++y)
        for (int64_t x = x0; x <= x1; ++x)
            if (crosses_cell(a, c, x, y) && blocked_at(b, x, y)) return "crosses a blocked cell";
    const int64_t px = 2 * a.x + 1, py = 2 * a.y + 1, dx = 2 * (c.x - a.x), dy = 2 * (c.y - a.y);
    /* Corners strictly between the two centres. */
    for (int64_t j = y0 + 1; j <= y1; ++j)
        for (int64_t i = x0 + 1; i <= x1; ++i) {
            /* Corner (i, j) is (2i, 2j) doubled: on the segment? */
            if ((2 * i - px) * dy != (2 * j - py) * dx) continue;
            if (dx == 0 || dy == 0) continue; /* parallel to an axis: never through a corner */
            const int sx = dx > 0 ? 1 : -1, sy = dy > 0 ? 1 : -1;
            /* Entered: (i - 1, j - 1) and (i, j) for (+, +); the sides are the other two. */
            const int64_t side1x = sx > 0 ? i : i - 1, side1y = sy > 0 ? j - 1 : j;
            const int64_t side2x = sx > 0 ? i - 1 : i, side2y = sy > 0 ? j : j - 1;
            if (blocked_at(b, side1x, side1y) && blocked_at(b, side2x, side2y))
                return "squeezes between two blocked cells";
        }
    return NULL;
}

static int same(rsr_point a, rsr_point b) { return a.x == b.x && a.y == b.y; }

static void check_query(const rsr_map *map, const uint8_t *b, rsr_path *path, int sx, int sy,
                        int gx, int gy) {
    if (rsr_find_path(map, sx, sy, gx, gy, path) != RSR_OK) return;
    const size_t n = rsr_path_size(path);
    const rsr_point *p = rsr_path_points(path);
    static rsr_point wp[W * H * 2], sm[W * H * 2];

    /* Waypoints: a subsequence of the path, ends included, exactly where the direction changes. */
    const size_t nw = rsr_path_waypoints(path, NULL, 0);
    RSR_REQUIRE(rsr_path_waypoints(path, wp, 1) == nw, "count independent of capacity");
    RSR_REQUIRE(rsr_path_waypoints(path, wp, sizeof wp / sizeof wp[0]) == nw, "count");
    RSR_REQUIRE(same(wp[0], p[0]) && same(wp[nw - 1], p[n - 1]), "waypoint ends");
    size_t k = 1;
    for (size_t i = 1; i + 1 < n; ++i) {
        const int turn = p[i].x - p[i - 1].x != p[i + 1].x - p[i].x ||
                         p[i].y - p[i - 1].y != p[i + 1].y - p[i].y;
        if (!turn) continue;
        RSR_REQUIRE(k < nw - 1 && same(wp[k], p[i]), "waypoint %zu is not the turn at %zu", k, i);
        ++k;
    }
    RSR_REQUIRE(k == nw - 1 || (n == 1 && nw == 1), "%zu waypoints, %zu turns + 2", nw, k + 1);

    /* Smoothed: from start to goal over waypoints, every segment clear, length <= cost. */
    double length = -1.0;
    const size_t ns = rsr_path_smoothed(map, path, NULL, 0, &length);
    RSR_REQUIRE(rsr_path_smoothed(map, path, sm, sizeof sm / sizeof sm[0], &length) == ns, "count");
    RSR_REQUIRE(ns >= 1 && ns <= nw, "%zu smoothed points, %zu waypoints", ns, nw);
    RSR_REQUIRE(same(sm[0], p[0]) && same(sm[ns - 1], p[n - 1]), "smoothed ends");
    double sum = 0.0;
    size_t w = 0;
    for (size_t i = 1; i < ns; ++i) {
        const char *why = segment_fault(b, sm[i - 1], sm[i]);
        RSR_REQUIRE(!why, "segment (%d, %d) -> (%d, %d): %s", sm[i - 1].x, sm[i - 1].y, sm[i].x,
                    sm[i].y, why);
        while (w < nw && !same(wp[w], sm[i])) ++w;
        RSR_REQUIRE(w < nw, "smoothed point %zu is not a later waypoint", i);
        sum += hypot(sm[i].x - sm[i - 1].x, sm[i].y - sm[i - 1].y);
    }
    RSR_REQUIRE(fabs(sum - length) < 1e-9, "length %g, segments sum to %g", length, sum);
    RSR_REQUIRE(length <= rsr_path_cost(path) + 1e-9, "smoothed %g longer than grid %g", length,
                rsr_path_cost(path));
}

START_TEST(waypoints_and_smoothing_on_random_maps) {
    const int eight = _i & 1;
    oracle_rng rng = {77 + (uint64_t)_i};
    rsr_path *path = must_create_path();
    const int maps = (int)(10 * test_scale()) + 1;
    for (int m = 0; m < maps; ++m) {
        uint8_t b[W * H];
        oracle_fill(&rng, m % ORACLE_KINDS, W, H, b);
        rsr_map *map = must_create_map(W, H, b, eight ? RSR_NEIGHBORHOOD_8 : RSR_NEIGHBORHOOD_4, 0);
        if (_i & 2) ck_assert_int_eq(rsr_preprocess(map), RSR_OK);
        for (int phase = 0; phase < 2; ++phase) {
            for (int q = 0; q < 60; ++q) {
                const int s = oracle_below(&rng, W * H), g = oracle_below(&rng, W * H);
                check_query(map, b, path, s % W, s / W, g % W, g / W);
            }
            for (int u = 0; u < 25; ++u) { /* then churn and do it again */
                const int c = oracle_below(&rng, W * H);
                b[c] = !b[c];
                ck_assert_int_eq(rsr_update_cell(map, c % W, c / W, b[c]), RSR_OK);
            }
        }
        rsr_map_destroy(map);
    }
    rsr_path_destroy(path);
}
END_TEST

START_TEST(open_map_is_one_segment_and_edge_cases) {
    rsr_map *map = NULL;
    rsr_path *path = NULL;
    map = must_create_map(20, 10, NULL, RSR_NEIGHBORHOOD_8, 0);
    path = must_create_path();
    double length = -1;
    ck_assert_uint_eq(rsr_path_waypoints(path, NULL, 0), 0);
    ck_assert_uint_eq(rsr_path_smoothed(map, path, NULL, 0, &length), 0);
    ck_assert(length == 0.0);
    ck_assert_uint_eq(rsr_path_waypoints(NULL, NULL, 0), 0);
    ck_assert_uint_eq(rsr_path_smoothed(NULL, path, NULL, 0, NULL), 0);
    ck_assert_int_eq(rsr_find_path(map, 0, 0, 19, 3, path), RSR_OK);
    rsr_point pts[64];
    ck_assert_uint_ge(rsr_path_waypoints(path, pts, 64), 3); /* diagonal and straight runs */
    ck_assert_uint_eq(rsr_path_smoothed(map, path, pts, 64, &length), 2);
    ck_assert(fabs(length - hypot(19, 3)) < 1e-12);
    ck_assert(length < rsr_path_cost(path));
    ck_assert_int_eq(rsr_find_path(map, 4, 4, 4, 4, path), RSR_OK);
    ck_assert_uint_eq(rsr_path_waypoints(path, pts, 64), 1);
    ck_assert_uint_eq(rsr_path_smoothed(map, path, pts, 64, &length), 1);
    ck_assert(length == 0.0);
    rsr_map_destroy(map);
    rsr_path_destroy(path);
}
END_TEST

/* The squeeze rule: a segment through a corner between two blocked cells
 * is refused, one beside a single blocked corner is allowed. */
START_TEST(corner_rules) {
    /* 4x4, start (0, 3), goal (3, 0); the anti-diagonal passes corners (1,3)-(3,1)... */
    uint8_t b[16] = {0};
    rsr_map *map = NULL;
    rsr_path *path = must_create_path();
    grid_w = grid_h = 4;
    for (int both = 0; both < 2; ++both) {
        memset(b, 0, sizeof b);
        b[1 * 4 + 1] = 1;           /* (1, 1) */
        if (both) b[2 * 4 + 2] = 1; /* (2, 2): with (1, 1) they pinch the corner (2, 2) */
        map = must_create_map(4, 4, b, RSR_NEIGHBORHOOD_4, 0);
        ck_assert_int_eq(rsr_find_path(map, 0, 3, 3, 0, path), RSR_OK);
        rsr_point pts[16];
        const size_t n = rsr_path_smoothed(map, path, pts, 16, NULL);
        ck_assert_uint_eq(n == 2, !both);
        for (size_t i = 1; i < n; ++i) ck_assert_ptr_null(segment_fault(b, pts[i - 1], pts[i]));
        rsr_map_destroy(map);
    }
    grid_w = W, grid_h = H;
    rsr_path_destroy(path);
}
END_TEST

static Suite *smooth_suite(void) {
    Suite *s = suite_create("smooth");
    TCase *tc = tcase_create("smooth");
    tcase_set_timeout(tc, 600);
    tcase_add_loop_test(tc, waypoints_and_smoothing_on_random_maps, 0, 4);
    tcase_add_test(tc, open_map_is_one_segment_and_edge_cases);
    tcase_add_test(tc, corner_rules);
    suite_add_tcase(s, tc);
    return s;
}

RSR_CHECK_MAIN(smooth_suite)
