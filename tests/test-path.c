/* SPDX-License-Identifier: MIT
 * Paths and single queries: rsr_path_create/destroy and the accessors,
 * rsr_find_path and rsr_find_path_with with every error path, the trivial
 * query, search statistics and scratch reuse across maps of other sizes. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "helpers.h"
#include "oracle.h"
#include "rsr.h"

static const rsr_algorithm algorithms[] = {RSR_ALGORITHM_AUTO,      RSR_ALGORITHM_ASTAR,
                                           RSR_ALGORITHM_RSR,       RSR_ALGORITHM_JPS,
                                           RSR_ALGORITHM_JPS_PLUS,  RSR_ALGORITHM_JPS_PRUNED,
                                           RSR_ALGORITHM_WAVEFRONT, RSR_ALGORITHM_JPS_LANDMARKS};
#define NALGORITHMS (sizeof algorithms / sizeof algorithms[0])

static int needs_preprocessing(rsr_algorithm a) {
    return a == RSR_ALGORITHM_RSR || a == RSR_ALGORITHM_JPS_PLUS || a == RSR_ALGORITHM_JPS_PRUNED ||
           a == RSR_ALGORITHM_JPS_LANDMARKS;
}

static void assert_empty(const rsr_path *path) {
    ck_assert_uint_eq(rsr_path_size(path), 0);
    ck_assert_ptr_null(rsr_path_points(path));
    ck_assert(rsr_path_cost(path) == 0.0);
}

/* Leaves a non-empty result in path, so that a failing call must clear it. */
static void fill(rsr_path *path) {
    rsr_map *map = must_create_map(3, 1, NULL, RSR_NEIGHBORHOOD_4, 0);
    ck_assert_int_eq(rsr_find_path(map, 0, 0, 2, 0, path), RSR_OK);
    ck_assert_uint_eq(rsr_path_size(path), 3);
    rsr_map_destroy(map);
}

START_TEST(create_and_destroy) {
    ck_assert_int_eq(rsr_path_create(NULL), RSR_ERR_INVALID_ARGUMENT);
    rsr_path *path = must_create_path();
    assert_empty(path);
    ck_assert_uint_eq(rsr_path_nodes_expanded(path), 0);
    ck_assert_uint_eq(rsr_path_nodes_generated(path), 0);
    rsr_path_destroy(path);
    rsr_path_destroy(NULL);
    assert_empty(NULL);
    ck_assert_uint_eq(rsr_path_nodes_expanded(NULL), 0);
    ck_assert_uint_eq(rsr_path_nodes_generated(NULL), 0);
    ck_assert_uint_eq(rsr_path_memory_bytes(NULL), 0);
}
END_TEST

START_TEST(null_arguments) {
    rsr_map *map = must_create_map(4, 4, NULL, RSR_NEIGHBORHOOD_8, 0);
    rsr_path *path = must_create_path();
    fill(path);
    ck_assert_int_eq(rsr_find_path(NULL, 0, 0, 1, 1, path), RSR_ERR_INVALID_ARGUMENT);
    assert_empty(path);
    ck_assert_int_eq(rsr_find_path(map, 0, 0, 1, 1, NULL), RSR_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(rsr_find_path_with(NULL, 0, 0, 1, 1, RSR_ALGORITHM_ASTAR, NULL),
                     RSR_ERR_INVALID_ARGUMENT);
    ck_assert(strlen(rsr_last_error()) > 0);
    rsr_path_destroy(path);
    rsr_map_destroy(map);
}
END_TEST

START_TEST(out_of_bounds) {
    const int32_t bad[][4] = {
        {-1, 0, 1, 1},        {0, -1, 1, 1},
        {5, 0, 1, 1},         {0, 3, 1, 1},
        {1, 1, -1, 0},        {1, 1, 0, -1},
        {1, 1, 5, 0},         {1, 1, 0, 3},
        {INT32_MIN, 0, 0, 0}, {0, 0, INT32_MAX, INT32_MAX},
        {-1, -1, 5, 3},
    };
    for (int pre = 0; pre < 2; ++pre) {
        rsr_map *map = must_create_map(5, 3, NULL, RSR_NEIGHBORHOOD_8, pre);
        rsr_path *path = must_create_path();
        for (size_t i = 0; i < sizeof bad / sizeof bad[0]; ++i)
            for (size_t a = 0; a < NALGORITHMS; ++a) {
                fill(path);
                rsr_status st = rsr_find_path_with(map, bad[i][0], bad[i][1], bad[i][2], bad[i][3],
                                                   algorithms[a], path);
                ck_assert_msg(st == RSR_ERR_OUT_OF_BOUNDS, "(%d,%d)->(%d,%d) alg %d: status %d",
                              bad[i][0], bad[i][1], bad[i][2], bad[i][3], algorithms[a], st);
                assert_empty(path);
            }
        rsr_path_destroy(path);
        rsr_map_destroy(map);
    }
}
END_TEST

START_TEST(blocked_ends) {
    const uint8_t b[9] = {0, 0, 0, 0, 1, 0, 0, 0, 0};
    for (int pre = 0; pre < 2; ++pre) {
        rsr_map *map = must_create_map(3, 3, b, RSR_NEIGHBORHOOD_8, pre);
        rsr_path *path = must_create_path();
        for (size_t a = 0; a < NALGORITHMS; ++a) {
            fill(path);
            ck_assert_int_eq(rsr_find_path_with(map, 1, 1, 0, 0, algorithms[a], path),
                             RSR_ERR_BLOCKED);
            assert_empty(path);
            ck_assert_ptr_nonnull(strstr(rsr_last_error(), "start"));
            fill(path);
            ck_assert_int_eq(rsr_find_path_with(map, 0, 0, 1, 1, algorithms[a], path),
                             RSR_ERR_BLOCKED);
            assert_empty(path);
            ck_assert_ptr_nonnull(strstr(rsr_last_error(), "goal"));
            ck_assert_int_eq(rsr_find_path_with(map, 1, 1, 1, 1, algorithms[a], path),
                             RSR_ERR_BLOCKED);
        }
        rsr_path_destroy(path);
        rsr_map_destroy(map);
    }
}
END_TEST

START_TEST(unknown_algorithm) {
    const int bad[] = {-1, 8, 9, 100,
                       INT32_MIN}; /* 3 to 7: the JPS searches and the wavefront of 0.2 */
    rsr_map *map = must_create_map(3, 3, NULL, RSR_NEIGHBORHOOD_8, 1);
    rsr_path *path = must_create_path();
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; ++i) {
        fill(path);
        ck_assert_int_eq(rsr_find_path_with(map, 0, 0, 2, 2, (rsr_algorithm)bad[i], path),
                         RSR_ERR_INVALID_ARGUMENT);
        assert_empty(path);
    }
    rsr_path_destroy(path);
    rsr_map_destroy(map);
}
END_TEST

START_TEST(rsr_needs_preprocessing) {
    rsr_map *map = must_create_map(6, 6, NULL, RSR_NEIGHBORHOOD_8, 0);
    rsr_path *path = must_create_path();
    fill(path);
    ck_assert_int_eq(rsr_find_path_with(map, 0, 0, 5, 5, RSR_ALGORITHM_RSR, path),
                     RSR_ERR_NOT_PREPROCESSED);
    assert_empty(path);
    fill(path);
    ck_assert_int_eq(rsr_find_path_with(map, 0, 0, 5, 5, RSR_ALGORITHM_JPS_PLUS, path),
                     RSR_ERR_NOT_PREPROCESSED);
    assert_empty(path);
    ck_assert_int_eq(rsr_find_path_with(map, 0, 0, 5, 5, RSR_ALGORITHM_AUTO, path), RSR_OK);
    ck_assert_int_eq(rsr_find_path_with(map, 0, 0, 5, 5, RSR_ALGORITHM_ASTAR, path), RSR_OK);
    ck_assert_int_eq(rsr_preprocess(map), RSR_OK);
    for (size_t a = 0; a < NALGORITHMS; ++a) {
        ck_assert_int_eq(rsr_find_path_with(map, 0, 0, 5, 5, algorithms[a], path), RSR_OK);
        ck_assert_double_eq_tol(rsr_path_cost(path), 5 * sqrt(2.0), 1e-9);
    }
    rsr_path_destroy(path);
    rsr_map_destroy(map);
}
END_TEST

START_TEST(no_path) {
    /* A wall across the middle column; and a diagonal gap that may not be cut. */
    const uint8_t wall[15] = {0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0};
    const uint8_t corner[4] = {0, 1, 1, 0};
    for (int pre = 0; pre < 2; ++pre)
        for (int nb = 4; nb <= 8; nb += 4) {
            rsr_map *maps[2] = {must_create_map(3, 5, wall, (rsr_neighborhood)nb, pre),
                                must_create_map(2, 2, corner, (rsr_neighborhood)nb, pre)};
            const int32_t goal[2][2] = {{2, 4}, {1, 1}};
            rsr_path *path = must_create_path();
            for (int m = 0; m < 2; ++m)
                for (size_t a = 0; a < NALGORITHMS; ++a) {
                    if (!pre && needs_preprocessing(algorithms[a])) continue;
                    fill(path);
                    rsr_status st = rsr_find_path_with(maps[m], 0, 0, goal[m][0], goal[m][1],
                                                       algorithms[a], path);
                    ck_assert_msg(st == RSR_ERR_NO_PATH, "map %d nb %d pre %d alg %d: status %d", m,
                                  nb, pre, algorithms[a], st);
                    assert_empty(path);
                }
            rsr_path_destroy(path);
            rsr_map_destroy(maps[0]);
            rsr_map_destroy(maps[1]);
        }
}
END_TEST

START_TEST(start_is_goal) {
    const uint8_t b[6] = {0, 1, 0, 0, 0, 0};
    for (int pre = 0; pre < 2; ++pre)
        for (int nb = 4; nb <= 8; nb += 4) {
            rsr_map *map = must_create_map(3, 2, b, (rsr_neighborhood)nb, pre);
            rsr_path *path = must_create_path();
            for (size_t a = 0; a < NALGORITHMS; ++a) {
                if (!pre && needs_preprocessing(algorithms[a])) continue;
                ck_assert_int_eq(rsr_find_path_with(map, 2, 0, 2, 0, algorithms[a], path), RSR_OK);
                ck_assert_uint_eq(rsr_path_size(path), 1);
                ck_assert_ptr_nonnull(rsr_path_points(path));
                ck_assert_int_eq(rsr_path_points(path)[0].x, 2);
                ck_assert_int_eq(rsr_path_points(path)[0].y, 0);
                ck_assert(rsr_path_cost(path) == 0.0);
            }
            rsr_path_destroy(path);
            rsr_map_destroy(map);
        }
}
END_TEST

START_TEST(known_costs) {
    for (int pre = 0; pre < 2; ++pre) {
        rsr_map *m8 = must_create_map(10, 10, NULL, RSR_NEIGHBORHOOD_8, pre);
        rsr_map *m4 = must_create_map(10, 10, NULL, RSR_NEIGHBORHOOD_4, pre);
        rsr_path *path = must_create_path();
        ck_assert_int_eq(rsr_find_path(m8, 0, 0, 9, 9, path), RSR_OK);
        ck_assert_double_eq_tol(rsr_path_cost(path), 9 * sqrt(2.0), 1e-9);
        ck_assert_uint_eq(rsr_path_size(path), 10);
        ck_assert_int_eq(rsr_find_path(m8, 9, 0, 0, 3, path), RSR_OK);
        ck_assert_double_eq_tol(rsr_path_cost(path), 6 + 3 * sqrt(2.0), 1e-9);
        ck_assert_int_eq(rsr_find_path(m4, 0, 0, 9, 9, path), RSR_OK);
        ck_assert_double_eq_tol(rsr_path_cost(path), 18, 1e-9);
        ck_assert_uint_eq(rsr_path_size(path), 19);
        const rsr_point *p = rsr_path_points(path);
        ck_assert_int_eq(p[0].x, 0);
        ck_assert_int_eq(p[0].y, 0);
        ck_assert_int_eq(p[18].x, 9);
        ck_assert_int_eq(p[18].y, 9);
        rsr_path_destroy(path);
        rsr_map_destroy(m8);
        rsr_map_destroy(m4);
    }
}
END_TEST

START_TEST(statistics_after_search) {
    oracle_rng rng = {42};
    uint8_t b[40 * 30];
    oracle_fill(&rng, ORACLE_ROOMS, 40, 30, b);
    b[0] = b[40 * 30 - 1] = 0;
    for (int pre = 0; pre < 2; ++pre) {
        rsr_map *map = must_create_map(40, 30, b, RSR_NEIGHBORHOOD_8, pre);
        rsr_path *path = must_create_path();
        rsr_status st = rsr_find_path(map, 0, 0, 39, 29, path);
        if (st == RSR_ERR_NO_PATH) {
            /* Different components: answered without a search (0.2). */
            ck_assert_uint_eq(rsr_path_nodes_expanded(path), 0);
        } else {
            ck_assert_int_eq(st, RSR_OK);
            ck_assert_uint_gt(rsr_path_nodes_expanded(path), 0);
            ck_assert_uint_gt(rsr_path_nodes_generated(path), 0);
        }
        /* An open map: a walk as short as the grid distance is free, so
         * the default answers it without a search; A* searches. */
        rsr_map *open = must_create_map(50, 50, NULL, RSR_NEIGHBORHOOD_4, pre);
        ck_assert_int_eq(rsr_find_path(open, 0, 0, 49, 49, path), RSR_OK);
        ck_assert_uint_eq(rsr_path_nodes_expanded(path), 0);
        ck_assert_uint_eq(rsr_path_nodes_generated(path), 0);
        ck_assert_int_eq(rsr_find_path_with(open, 0, 0, 49, 49, RSR_ALGORITHM_ASTAR, path), RSR_OK);
        ck_assert_uint_gt(rsr_path_nodes_expanded(path), 0);
        ck_assert_uint_gt(rsr_path_nodes_generated(path), 0);
        /* A failure resets the statistics to the failed query's. */
        ck_assert_int_eq(rsr_find_path(open, -1, 0, 49, 49, path), RSR_ERR_OUT_OF_BOUNDS);
        ck_assert_uint_eq(rsr_path_nodes_expanded(path), 0);
        ck_assert_uint_eq(rsr_path_nodes_generated(path), 0);
        rsr_path_destroy(path);
        rsr_map_destroy(open);
        rsr_map_destroy(map);
    }
}
END_TEST

/* One query checked against the oracle; returns 1 when a path was found. */
static int check_query(const rsr_map *map, const uint8_t *b, int w, int h, int eight,
                       rsr_path *path, int sx, int sy, int gx, int gy, const double *dist) {
    rsr_status st = rsr_find_path(map, sx, sy, gx, gy, path);
    double want = dist[gy * w + gx];
    if (want < 0) {
        ck_assert_int_eq(st, RSR_ERR_NO_PATH);
        assert_empty(path);
        return 0;
    }
    ck_assert_msg(st == RSR_OK, "%dx%d (%d,%d)->(%d,%d): %s", w, h, sx, sy, gx, gy,
                  rsr_last_error());
    ck_assert_double_eq_tol(rsr_path_cost(path), want, 1e-6);
    const char *fault = oracle_check_walk(b, w, h, eight, sx, sy, gx, gy, rsr_path_points(path),
                                          rsr_path_size(path), rsr_path_cost(path));
    ck_assert_msg(fault == NULL, "%dx%d (%d,%d)->(%d,%d): %s", w, h, sx, sy, gx, gy, fault);
    return 1;
}

START_TEST(scratch_reuse_across_sizes) {
    /* One path object serves big, small, odd-shaped and big again: scratch
     * sized for one map must not leak into answers on another. */
    const int sizes[][2] = {{120, 90}, {7, 5},   {1, 64},   {64, 1},
                            {200, 3},  {33, 77}, {120, 90}, {2, 2}};
    oracle_rng rng = {7};
    rsr_path *path = must_create_path();
    int found = 0;
    for (int round = 0; round < 2; ++round)
        for (size_t s = 0; s < sizeof sizes / sizeof sizes[0]; ++s) {
            const int w = sizes[s][0], h = sizes[s][1];
            const int eight = (int)(s + (size_t)round) % 2;
            uint8_t *b = malloc((size_t)(w * h));
            double *dist = malloc(sizeof(double) * (size_t)(w * h));
            oracle_fill(&rng, (int)s % ORACLE_KINDS, w, h, b);
            rsr_map *map =
                must_create_map(w, h, b, eight ? RSR_NEIGHBORHOOD_8 : RSR_NEIGHBORHOOD_4, round);
            for (int q = 0; q < 10; ++q) {
                int sc = oracle_below(&rng, w * h), gc = oracle_below(&rng, w * h);
                if (b[sc] || b[gc]) continue;
                oracle_dijkstra(b, w, h, eight, sc % w, sc / w, dist);
                found +=
                    check_query(map, b, w, h, eight, path, sc % w, sc / w, gc % w, gc / w, dist);
            }
            rsr_map_destroy(map);
            free(dist);
            free(b);
        }
    ck_assert_int_gt(found, 10);
    rsr_path_destroy(path);
}
END_TEST

/* Search memory follows what the searches touch, not the map: on a large,
 * mostly empty map (a wall with one gap, so RSR has rectangles to cross and
 * A* a region to fill), a path after queries across it holds far less than
 * one record (24 bytes) per cell, with either search. */
START_TEST(memory_follows_the_search) {
    const int w = 2048, h = 2048;
    uint8_t *b = calloc((size_t)w * h, 1);
    ck_assert_ptr_nonnull(b);
    for (int y = 0; y < h; ++y)
        if (y < h / 2 - 2 || y > h / 2 + 2) b[(size_t)y * w + w / 2] = 1;
    for (int e = 0; e < 2; ++e) {
        rsr_map *map = must_create_map(w, h, b, e ? RSR_NEIGHBORHOOD_8 : RSR_NEIGHBORHOOD_4, 1);
        rsr_path *path = must_create_path();
        const size_t empty = rsr_path_memory_bytes(path);
        ck_assert_uint_gt(empty, 0);
        for (int q = 0; q < 10; ++q)
            ck_assert_int_eq(rsr_find_path_with(map, q * 7, q * 13, w - 1 - q * 11, h - 1 - q * 5,
                                                RSR_ALGORITHM_RSR, path),
                             RSR_OK);
        const size_t rsr = rsr_path_memory_bytes(path);
        ck_assert_uint_ge(rsr, rsr_path_size(path) * sizeof(rsr_point));
        ck_assert_uint_lt(rsr, (size_t)w * h / 4); /* a quarter byte a cell, not 24 */
        /* A* expands a region around the straight line, not the map. */
        ck_assert_int_eq(rsr_find_path_with(map, w / 2 - 40, h / 2 - 40, w / 2 + 40, h / 2 + 40,
                                            RSR_ALGORITHM_ASTAR, path),
                         RSR_OK);
        ck_assert_uint_lt(rsr_path_memory_bytes(path), (size_t)w * h * 24 / 16);
        rsr_path_destroy(path);
        rsr_map_destroy(map);
    }
    free(b);
}
END_TEST

START_TEST(query_leaves_map_alone) {
    /* Queries take a const map: they must not change what it reports. */
    rsr_map *map = must_create_map(8, 8, NULL, RSR_NEIGHBORHOOD_8, 1);
    uint64_t before = 0, after = 0;
    before = must_get_stat(map, RSR_MAP_STAT_RETAINED);
    rsr_path *path = must_create_path();
    ck_assert_int_eq(rsr_find_path(map, 0, 3, 7, 5, path), RSR_OK);
    after = must_get_stat(map, RSR_MAP_STAT_RETAINED);
    ck_assert_uint_eq(before, after);
    rsr_path_destroy(path);
    rsr_map_destroy(map);
}
END_TEST

static Suite *path_suite(void) {
    Suite *s = suite_create("path");
    TCase *tc = tcase_create("errors");
    tcase_add_test(tc, create_and_destroy);
    tcase_add_test(tc, null_arguments);
    tcase_add_test(tc, out_of_bounds);
    tcase_add_test(tc, blocked_ends);
    tcase_add_test(tc, unknown_algorithm);
    tcase_add_test(tc, rsr_needs_preprocessing);
    tcase_add_test(tc, no_path);
    suite_add_tcase(s, tc);
    tc = tcase_create("answers");
    tcase_set_timeout(tc, 120);
    tcase_add_test(tc, start_is_goal);
    tcase_add_test(tc, known_costs);
    tcase_add_test(tc, statistics_after_search);
    tcase_add_test(tc, scratch_reuse_across_sizes);
    tcase_add_test(tc, query_leaves_map_alone);
    tcase_add_test(tc, memory_follows_the_search);
    suite_add_tcase(s, tc);
    return s;
}

RSR_CHECK_MAIN(path_suite)
