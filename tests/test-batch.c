/* SPDX-License-Identifier: MIT
 * rsr_find_paths: argument errors, and a batch answers exactly what the
 * same queries answer one by one, over 1, 2 and 4 threads (and 0: one per
 * hardware thread), with and without costs and paths. */
#include <stdlib.h>
#include <string.h>

#include "helpers.h"
#include "oracle.h"
#include "rsr.h"

START_TEST(argument_errors) {
    rsr_map *map = must_create_map(4, 4, NULL, RSR_NEIGHBORHOOD_8, 0);
    rsr_query q = {0, 0, 3, 3};
    rsr_status st = RSR_ERR_INTERNAL;
    double cost = -1;
    ck_assert_int_eq(rsr_find_paths(NULL, &q, 1, NULL, &cost, &st, 1), RSR_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(rsr_find_paths(map, NULL, 1, NULL, &cost, &st, 1), RSR_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(rsr_find_paths(map, &q, 1, NULL, &cost, NULL, 1), RSR_ERR_INVALID_ARGUMENT);
    ck_assert(strlen(rsr_last_error()) > 0);
    ck_assert_int_eq(st, RSR_ERR_INTERNAL); /* untouched */
    /* An empty batch needs no arrays. */
    ck_assert_int_eq(rsr_find_paths(map, NULL, 0, NULL, NULL, NULL, 4), RSR_OK);
    ck_assert_int_eq(rsr_find_paths(NULL, NULL, 0, NULL, NULL, NULL, 4), RSR_ERR_INVALID_ARGUMENT);
    rsr_map_destroy(map);
}
END_TEST

START_TEST(per_query_statuses) {
    const uint8_t b[12] = {0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0}; /* column 2 is a wall */
    rsr_map *map = must_create_map(4, 3, b, RSR_NEIGHBORHOOD_8, 0);
    const rsr_query q[] = {
        {0, 0, 1, 2}, {0, 0, 3, 0}, {2, 0, 0, 0}, {0, 0, 9, 0}, {-1, 0, 0, 0}, {1, 1, 1, 1},
    };
    const rsr_status want[] = {
        RSR_OK, RSR_ERR_NO_PATH, RSR_ERR_BLOCKED, RSR_ERR_OUT_OF_BOUNDS, RSR_ERR_OUT_OF_BOUNDS,
        RSR_OK};
    const size_t n = sizeof q / sizeof q[0];
    rsr_status st[sizeof q / sizeof q[0]];
    double costs[sizeof q / sizeof q[0]];
    for (unsigned threads = 0; threads <= 8; ++threads) {
        for (size_t i = 0; i < n; ++i) costs[i] = -1;
        ck_assert_int_eq(rsr_find_paths(map, q, n, NULL, costs, st, threads), RSR_OK);
        for (size_t i = 0; i < n; ++i) {
            ck_assert_msg(st[i] == want[i], "threads %u query %zu: status %d, want %d", threads, i,
                          st[i], want[i]);
            if (st[i] != RSR_OK) ck_assert(costs[i] == 0.0);
        }
        ck_assert_double_eq_tol(costs[0], 1 + 1.4142135623730951, 1e-9);
        ck_assert(costs[5] == 0.0);
    }
    rsr_map_destroy(map);
}
END_TEST

/* Random queries between free cells (and a few arbitrary ones) on a random
 * map, answered one by one and as batches; everything must agree. */
static void compare_with_single(int preprocess, int eight, uint64_t seed) {
    enum { W = 96, H = 80 };
    oracle_rng rng = {seed};
    uint8_t *b = malloc(W * H);
    oracle_fill(&rng, preprocess ? ORACLE_ROOMS : ORACLE_NOISE, W, H, b);
    rsr_map *map = must_create_map(W, H, b, eight ? RSR_NEIGHBORHOOD_8 : RSR_NEIGHBORHOOD_4, 0);
    if (preprocess) ck_assert_int_eq(rsr_preprocess(map), RSR_OK);

    size_t n = (size_t)(200 * test_scale());
    if (n < 8) n = 8;
    rsr_query *q = malloc(n * sizeof *q);
    for (size_t i = 0; i < n; ++i) {
        q[i].sx = oracle_below(&rng, W);
        q[i].sy = oracle_below(&rng, H);
        q[i].gx = oracle_below(&rng, W);
        q[i].gy = oracle_below(&rng, H);
    }
    rsr_status *want_st = malloc(n * sizeof *want_st), *st = malloc(n * sizeof *st);
    double *want_cost = malloc(n * sizeof *want_cost), *cost = malloc(n * sizeof *cost);
    size_t *want_size = malloc(n * sizeof *want_size);
    rsr_path *one = must_create_path();
    for (size_t i = 0; i < n; ++i) {
        want_st[i] = rsr_find_path(map, q[i].sx, q[i].sy, q[i].gx, q[i].gy, one);
        want_cost[i] = rsr_path_cost(one);
        want_size[i] = rsr_path_size(one);
    }
    rsr_path_destroy(one);

    rsr_path **paths = malloc(n * sizeof *paths);
    for (size_t i = 0; i < n; ++i) {
        /* Every third slot NULL: those queries report only status and cost. */
        paths[i] = NULL;
        if (i % 3) paths[i] = must_create_path();
    }
    const unsigned thread_counts[] = {1, 2, 4, 0};
    for (size_t t = 0; t < sizeof thread_counts / sizeof thread_counts[0]; ++t)
        for (int with_paths = 0; with_paths < 2; ++with_paths) {
            for (size_t i = 0; i < n; ++i) {
                st[i] = RSR_ERR_INTERNAL;
                cost[i] = -1;
            }
            ck_assert_int_eq(rsr_find_paths(map, q, n, with_paths ? paths : NULL,
                                            with_paths ? NULL : cost, st, thread_counts[t]),
                             RSR_OK);
            for (size_t i = 0; i < n; ++i) {
                ck_assert_msg(st[i] == want_st[i], "threads %u query %zu: %d vs %d",
                              thread_counts[t], i, st[i], want_st[i]);
                if (!with_paths) {
                    ck_assert_msg(cost[i] == want_cost[i],
                                  "threads %u query %zu: cost %.9f vs %.9f", thread_counts[t], i,
                                  cost[i], want_cost[i]);
                } else if (paths[i]) {
                    ck_assert(rsr_path_cost(paths[i]) == want_cost[i]);
                    ck_assert_uint_eq(rsr_path_size(paths[i]), want_size[i]);
                    if (st[i] == RSR_OK) {
                        const char *fault = oracle_check_walk(
                            b, W, H, eight, q[i].sx, q[i].sy, q[i].gx, q[i].gy,
                            rsr_path_points(paths[i]), rsr_path_size(paths[i]), want_cost[i]);
                        ck_assert_msg(fault == NULL, "query %zu: %s", i, fault);
                    }
                }
            }
        }
    for (size_t i = 0; i < n; ++i) rsr_path_destroy(paths[i]);
    free(paths);
    free(want_size);
    free(cost);
    free(want_cost);
    free(st);
    free(want_st);
    free(q);
    rsr_map_destroy(map);
    free(b);
}

START_TEST(batch_equals_single) { compare_with_single(_i & 1, (_i >> 1) & 1, 1000 + (uint64_t)_i); }
END_TEST

START_TEST(both_outputs_at_once) {
    rsr_map *map = must_create_map(20, 20, NULL, RSR_NEIGHBORHOOD_8, 0);
    ck_assert_int_eq(rsr_preprocess(map), RSR_OK);
    rsr_query q[3] = {{0, 0, 19, 19}, {19, 0, 0, 19}, {5, 5, 5, 5}};
    rsr_path *paths[3];
    for (int i = 0; i < 3; ++i) paths[i] = must_create_path();
    double cost[3];
    rsr_status st[3];
    ck_assert_int_eq(rsr_find_paths(map, q, 3, paths, cost, st, 2), RSR_OK);
    for (int i = 0; i < 3; ++i) {
        ck_assert_int_eq(st[i], RSR_OK);
        ck_assert(cost[i] == rsr_path_cost(paths[i]));
    }
    ck_assert_double_eq_tol(cost[0], 19 * 1.4142135623730951, 1e-9);
    ck_assert_uint_eq(rsr_path_size(paths[2]), 1);
    for (int i = 0; i < 3; ++i) rsr_path_destroy(paths[i]);
    rsr_map_destroy(map);
}
END_TEST

static Suite *batch_suite(void) {
    Suite *s = suite_create("batch");
    TCase *tc = tcase_create("batch");
    tcase_set_timeout(tc, 120);
    tcase_add_test(tc, argument_errors);
    tcase_add_test(tc, per_query_statuses);
    /* Loop index bits: preprocessed, 8-neighbourhood. */
    tcase_add_loop_test(tc, batch_equals_single, 0, 4);
    tcase_add_test(tc, both_outputs_at_once);
    suite_add_tcase(s, tc);
    return s;
}

RSR_CHECK_MAIN(batch_suite)
