/* SPDX-License-Identifier: MIT
 * The nearest reachable goal (rsr_find_path_nearest) against the oracle:
 * Dijkstra from the start gives every reachable cell's cost; the expected
 * end is the reachable cell of smallest squared distance to the goal, ties
 * by cost, then row-major. Many small random maps, both neighbourhoods,
 * plain and preprocessed, every algorithm, before and after updates; goals
 * blocked, cut off and reachable. Also the errors and a tie by hand. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "helpers.h"
#include "oracle.h"
#include "rsr.h"

enum { W = 29, H = 19 };

/* The oracle's answer: the cell the path must end at and its cost. */
static int expected_end(const uint8_t *b, const double *dist, int gx, int gy, double *cost) {
    long best_d2 = -1;
    int best = -1;
    for (int c = 0; c < W * H; ++c) {
        if (b[c] || dist[c] < 0) continue;
        const long dx = c % W - gx, dy = c / W - gy, d2 = dx * dx + dy * dy;
        /* Cells come in row-major order: a later cell wins only when
         * strictly nearer, or as near and strictly cheaper. */
        if (best < 0 || d2 < best_d2 || (d2 == best_d2 && dist[c] < dist[best] - 1e-9)) {
            best_d2 = d2;
            best = c;
        }
    }
    *cost = best >= 0 ? dist[best] : -1;
    return best;
}

START_TEST(nearest_matches_oracle) {
    const int eight = _i & 1, pre = (_i >> 1) & 1;
    oracle_rng rng = {4200 + (uint64_t)_i};
    rsr_path *path = must_create_path(), *plain = must_create_path();
    static double dist[W * H];
    int blocked_goals = 0, cut_off_goals = 0, reachable_goals = 0;
    const int maps = (int)(60 * test_scale()) + 1;
    for (int m = 0; m < maps; ++m) {
        uint8_t b[W * H];
        rsr_map *map = oracle_random_map(&rng, m % ORACLE_KINDS, W, H, eight, pre, b);
        ck_assert_ptr_nonnull(map);
        for (int phase = 0; phase < 2; ++phase) {
            for (int q = 0; q < 10; ++q) {
                int s, tries = 0;
                do s = oracle_below(&rng, W * H);
                while (b[s] && ++tries < 1000);
                if (b[s]) break;
                const int g = oracle_below(&rng, W * H); /* any cell, blocked too */
                const int sx = s % W, sy = s / W, gx = g % W, gy = g / W;
                oracle_dijkstra(b, W, H, eight, sx, sy, dist);
                double want_cost;
                const int want = expected_end(b, dist, gx, gy, &want_cost);
                const int reachable = !b[g] && dist[g] >= 0;
                blocked_goals += b[g] != 0;
                cut_off_goals += !b[g] && dist[g] < 0;
                reachable_goals += reachable;
                RSR_REQUIRE(want >= 0, "the oracle finds no cell (the start is one)");
                const rsr_algorithm algs[8] = {
                    RSR_ALGORITHM_AUTO,       RSR_ALGORITHM_ASTAR,        RSR_ALGORITHM_JPS,
                    RSR_ALGORITHM_WAVEFRONT,  RSR_ALGORITHM_RSR,          RSR_ALGORITHM_JPS_PLUS,
                    RSR_ALGORITHM_JPS_PRUNED, RSR_ALGORITHM_JPS_LANDMARKS};
                for (int a = 0; a < (pre ? 8 : 4); ++a) {
                    int partial = -1;
                    const rsr_status st =
                        rsr_find_path_nearest(map, sx, sy, gx, gy, algs[a], path, &partial);
                    RSR_REQUIRE(st == RSR_OK, "status %d (%s)", st, rsr_last_error());
                    RSR_REQUIRE(partial == !reachable, "partial %d, goal reachable %d", partial,
                                reachable);
                    const size_t n = rsr_path_size(path);
                    const rsr_point *p = rsr_path_points(path);
                    RSR_REQUIRE(n > 0, "an empty path");
                    RSR_REQUIRE(p[n - 1].x == want % W && p[n - 1].y == want / W,
                                "ends at (%d, %d), the oracle says (%d, %d), goal (%d, %d)",
                                p[n - 1].x, p[n - 1].y, want % W, want / W, gx, gy);
                    RSR_REQUIRE(fabs(rsr_path_cost(path) - want_cost) < 1e-6, "cost %f, oracle %f",
                                rsr_path_cost(path), want_cost);
                    const char *why = oracle_check_walk(b, W, H, eight, sx, sy, want % W, want / W,
                                                        p, n, rsr_path_cost(path));
                    RSR_REQUIRE(why == NULL, "not a legal walk: %s", why);
                    if (reachable) {
                        /* Exactly rsr_find_path_with's answer. */
                        ck_assert_int_eq(rsr_find_path_with(map, sx, sy, gx, gy, algs[a], plain),
                                         RSR_OK);
                        RSR_REQUIRE(rsr_path_size(plain) == n &&
                                        memcmp(rsr_path_points(plain), p, n * sizeof *p) == 0,
                                    "differs from rsr_find_path_with");
                        RSR_REQUIRE(rsr_path_nodes_expanded(plain) == rsr_path_nodes_expanded(path),
                                    "other expansions than rsr_find_path_with");
                    }
                }
            }
            ck_assert_int_eq(oracle_toggle_cells(&rng, map, W, H, 40, b), RSR_OK);
        }
        rsr_map_destroy(map);
    }
    /* Every kind of goal was asked for. */
    ck_assert_int_gt(blocked_goals, 0);
    ck_assert_int_gt(cut_off_goals, 0);
    ck_assert_int_gt(reachable_goals, 0);
    rsr_path_destroy(path);
    rsr_path_destroy(plain);
}
END_TEST

/* Ties by hand. A 5x5 open map with its centre blocked: from (0, 0), 8-
 * connected, (2, 1) and (1, 2) are both at distance 1 and cost 1 + sqrt2:
 * the smaller row wins. From (0, 2), (1, 2) is nearest and cheapest. */
START_TEST(ties_by_cost_then_row) {
    uint8_t b[25] = {0};
    b[12] = 1;
    rsr_map *map = NULL;
    rsr_path *path = NULL;
    map = must_create_map(5, 5, b, RSR_NEIGHBORHOOD_8, 0);
    path = must_create_path();
    int partial = 0;
    ck_assert_int_eq(rsr_find_path_nearest(map, 0, 0, 2, 2, RSR_ALGORITHM_AUTO, path, &partial),
                     RSR_OK);
    ck_assert_int_eq(partial, 1);
    const rsr_point *p = rsr_path_points(path);
    size_t n = rsr_path_size(path);
    ck_assert_int_eq(p[n - 1].x, 2);
    ck_assert_int_eq(p[n - 1].y, 1);
    ck_assert_double_eq_tol(rsr_path_cost(path), 1 + sqrt(2.0), 1e-9);
    ck_assert_int_eq(rsr_find_path_nearest(map, 0, 2, 2, 2, RSR_ALGORITHM_ASTAR, path, NULL),
                     RSR_OK);
    p = rsr_path_points(path);
    n = rsr_path_size(path);
    ck_assert_uint_eq(n, 2);
    ck_assert_int_eq(p[1].x, 1);
    ck_assert_int_eq(p[1].y, 2);
    /* Reachable: not partial. */
    ck_assert_int_eq(rsr_find_path_nearest(map, 0, 0, 4, 4, RSR_ALGORITHM_AUTO, path, &partial),
                     RSR_OK);
    ck_assert_int_eq(partial, 0);
    ck_assert_int_eq(rsr_path_points(path)[rsr_path_size(path) - 1].x, 4);
    rsr_path_destroy(path);
    rsr_map_destroy(map);

    /* A tie across rings: every cell nearer than 5 to (5, 5) blocked, so
     * (5, 0) on ring 5 is as near as (8, 1) on ring 4, and cheaper from
     * (5, 0) itself: the rings go on up to radius 5 inclusive. */
    uint8_t d[11 * 11];
    for (int c = 0; c < 11 * 11; ++c) {
        const int dx = c % 11 - 5, dy = c / 11 - 5;
        d[c] = dx * dx + dy * dy < 25;
    }
    map = must_create_map(11, 11, d, RSR_NEIGHBORHOOD_8, 0);
    path = must_create_path();
    ck_assert_int_eq(rsr_find_path_nearest(map, 5, 0, 5, 5, RSR_ALGORITHM_AUTO, path, &partial),
                     RSR_OK);
    ck_assert_int_eq(partial, 1);
    ck_assert_uint_eq(rsr_path_size(path), 1);
    ck_assert_int_eq(rsr_path_points(path)[0].x, 5);
    ck_assert_int_eq(rsr_path_points(path)[0].y, 0);
    rsr_path_destroy(path);
    rsr_map_destroy(map);
}
END_TEST

START_TEST(errors_leave_the_path_empty) {
    uint8_t b[25] = {0};
    b[0] = 1;
    rsr_map *map = NULL;
    rsr_path *path = NULL;
    map = must_create_map(5, 5, b, RSR_NEIGHBORHOOD_4, 0);
    path = must_create_path();
    int partial;
    struct {
        int sx, sy, gx, gy, alg;
        rsr_status want;
    } cases[] = {
        {0, 0, 3, 3, RSR_ALGORITHM_AUTO, RSR_ERR_BLOCKED},
        {-1, 0, 3, 3, RSR_ALGORITHM_AUTO, RSR_ERR_OUT_OF_BOUNDS},
        {1, 1, 5, 3, RSR_ALGORITHM_AUTO, RSR_ERR_OUT_OF_BOUNDS},
        {1, 1, 3, -2, RSR_ALGORITHM_JPS, RSR_ERR_OUT_OF_BOUNDS},
        {1, 1, 3, 3, 77, RSR_ERR_INVALID_ARGUMENT},
        {1, 1, 0, 0, RSR_ALGORITHM_RSR, RSR_ERR_NOT_PREPROCESSED},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
        ck_assert_int_eq(rsr_find_path_nearest(map, 1, 1, 4, 4, RSR_ALGORITHM_AUTO, path, &partial),
                         RSR_OK);
        partial = -1;
        ck_assert_int_eq(rsr_find_path_nearest(map, cases[i].sx, cases[i].sy, cases[i].gx,
                                               cases[i].gy, (rsr_algorithm)cases[i].alg, path,
                                               &partial),
                         cases[i].want);
        ck_assert_int_eq(partial, 0);
        ck_assert_uint_eq(rsr_path_size(path), 0);
        ck_assert(strlen(rsr_last_error()) > 0);
    }
    ck_assert_int_eq(rsr_find_path_nearest(NULL, 1, 1, 4, 4, RSR_ALGORITHM_AUTO, path, &partial),
                     RSR_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(rsr_find_path_nearest(map, 1, 1, 4, 4, RSR_ALGORITHM_AUTO, NULL, &partial),
                     RSR_ERR_INVALID_ARGUMENT);
    /* The goal blocked (0, 0) is fine: the nearest is (1, 0) or (0, 1), the
     * same distance and cost from (1, 1): row 0 wins. */
    ck_assert_int_eq(rsr_find_path_nearest(map, 1, 1, 0, 0, RSR_ALGORITHM_AUTO, path, &partial),
                     RSR_OK);
    ck_assert_int_eq(partial, 1);
    const rsr_point *p = rsr_path_points(path);
    ck_assert_int_eq(p[rsr_path_size(path) - 1].x, 1);
    ck_assert_int_eq(p[rsr_path_size(path) - 1].y, 0);
    rsr_path_destroy(path);
    rsr_map_destroy(map);
}
END_TEST

static Suite *nearest_suite(void) {
    Suite *s = suite_create("nearest");
    TCase *tc = tcase_create("nearest");
    tcase_set_timeout(tc, 600);
    tcase_add_loop_test(tc, nearest_matches_oracle, 0, 4);
    tcase_add_test(tc, ties_by_cost_then_row);
    tcase_add_test(tc, errors_leave_the_path_empty);
    suite_add_tcase(s, tc);
    return s;
}

RSR_CHECK_MAIN(nearest_suite)
