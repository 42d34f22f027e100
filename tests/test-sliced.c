/* SPDX-License-Identifier: MIT
 * Time-sliced queries (rsr_find_path_begin / _step / _cancel): the sliced
 * answer is the one-shot one (same path, same counters) and optimal by the
 * oracle, for step sizes 1, 7 and 100, A*, JPS, RSR and AUTO (which slices
 * the search the map resolves it to), both neighbourhoods,
 * before and after updates; a change of the map between steps is reported
 * as RSR_ERR_MAP_CHANGED. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check-main.h"
#include "oracle.h"
#include "rsr.h"

enum { W = 45, H = 31 };

/* Runs the sliced query to its end; returns its status, counts the steps. */
static rsr_status sliced(const rsr_map *map, int sx, int sy, int gx, int gy, rsr_algorithm alg,
                         uint64_t step, rsr_path *path, int *steps) {
    rsr_status st = rsr_find_path_begin(map, sx, sy, gx, gy, alg, path);
    *steps = 0;
    while (st == RSR_IN_PROGRESS) {
        RSR_REQUIRE(rsr_path_size(path) == 0, "a path in progress has cells");
        const uint64_t before = rsr_path_nodes_expanded(path);
        st = rsr_find_path_step(map, path, step);
        RSR_REQUIRE(rsr_path_nodes_expanded(path) - before <= step, "a step overran its budget");
        if (st == RSR_IN_PROGRESS)
            RSR_REQUIRE(rsr_path_nodes_expanded(path) - before == step, "a short step in progress");
        ++*steps;
    }
    return st;
}

START_TEST(sliced_equals_one_shot) {
    const int eight = _i & 1, pre = (_i >> 1) & 1;
    oracle_rng rng = {900 + (uint64_t)_i};
    rsr_path *one = NULL, *sl = NULL;
    ck_assert_int_eq(rsr_path_create(&one), RSR_OK);
    ck_assert_int_eq(rsr_path_create(&sl), RSR_OK);
    static double dist[W * H];
    const uint64_t steps[3] = {1, 7, 100};
    const int maps = (int)(8 * test_scale()) + 1;
    for (int m = 0; m < maps; ++m) {
        uint8_t b[W * H];
        rsr_map *map = oracle_random_map(&rng, m % ORACLE_KINDS, W, H, eight, pre, b);
        ck_assert_ptr_nonnull(map);
        for (int phase = 0; phase < 2; ++phase) {
            for (int q = 0; q < 12; ++q) {
                int s, g;
                do s = oracle_below(&rng, W * H); while (b[s]);
                do g = oracle_below(&rng, W * H); while (b[g]);
                oracle_dijkstra(b, W, H, eight, s % W, s / W, dist);
                /* RSR needs the decomposition; AUTO runs what the map
                 * resolves it to (RSR_MAP_STAT_DEFAULT_ALGORITHM). */
                const rsr_algorithm algs[8] = {RSR_ALGORITHM_AUTO, RSR_ALGORITHM_ASTAR,
                                               RSR_ALGORITHM_JPS, RSR_ALGORITHM_WAVEFRONT,
                                               RSR_ALGORITHM_RSR, RSR_ALGORITHM_JPS_PLUS,
                                               RSR_ALGORITHM_JPS_PRUNED, RSR_ALGORITHM_JPS_LANDMARKS};
                for (int a = 0; a < (pre ? 8 : 4); ++a) {
                    const rsr_algorithm alg = algs[a];
                    const rsr_status st1 = rsr_find_path_with(map, s % W, s / W, g % W, g / W, alg, one);
                    RSR_REQUIRE(st1 == (dist[g] < 0 ? RSR_ERR_NO_PATH : RSR_OK), "one-shot status");
                    if (st1 == RSR_OK)
                        RSR_REQUIRE(fabs(rsr_path_cost(one) - dist[g]) < 1e-6, "one-shot cost");
                    if (alg == RSR_ALGORITHM_AUTO && st1 == RSR_OK) {
                        /* The sliced AUTO below must match this one-shot run
                         * of the resolved search, counters and all. */
                        uint64_t def = 0;
                        ck_assert_int_eq(rsr_map_get_stat(map, RSR_MAP_STAT_DEFAULT_ALGORITHM, &def),
                                         RSR_OK);
                        ck_assert_int_eq(rsr_find_path_with(map, s % W, s / W, g % W, g / W,
                                                            (rsr_algorithm)def, one),
                                         RSR_OK);
                    }
                    for (int k = 0; k < 3; ++k) {
                        int n_steps;
                        const rsr_status st2 =
                            sliced(map, s % W, s / W, g % W, g / W, alg, steps[k], sl, &n_steps);
                        RSR_REQUIRE(st2 == st1, "sliced status %d, one-shot %d", st2, st1);
                        RSR_REQUIRE(rsr_path_nodes_expanded(sl) == rsr_path_nodes_expanded(one),
                                    "expansions differ");
                        RSR_REQUIRE(rsr_path_nodes_generated(sl) == rsr_path_nodes_generated(one),
                                    "generations differ");
                        RSR_REQUIRE(rsr_path_cost(sl) == rsr_path_cost(one), "costs differ");
                        RSR_REQUIRE(rsr_path_size(sl) == rsr_path_size(one), "sizes differ");
                        if (rsr_path_size(one))
                            RSR_REQUIRE(memcmp(rsr_path_points(sl), rsr_path_points(one),
                                               rsr_path_size(one) * sizeof(rsr_point)) == 0,
                                        "paths differ");
                        const uint64_t e = rsr_path_nodes_expanded(one);
                        if (st1 == RSR_OK && e > 0)
                            RSR_REQUIRE((uint64_t)n_steps == (e + steps[k] - 1) / steps[k] ||
                                            (uint64_t)n_steps == (e + steps[k] - 1) / steps[k] + 1,
                                        "%d steps for %llu expansions by %llu", n_steps,
                                        (unsigned long long)e, (unsigned long long)steps[k]);
                    }
                }
            }
            ck_assert_int_eq(oracle_toggle_cells(&rng, map, W, H, 30, b), RSR_OK);
        }
        rsr_map_destroy(map);
    }
    rsr_path_destroy(one);
    rsr_path_destroy(sl);
}
END_TEST

/* A far query on an open-ish map: many steps needed. */
static void begin_far(const rsr_map *map, rsr_path *path) {
    ck_assert_int_eq(rsr_find_path_begin(map, 0, 0, W - 1, H - 1, RSR_ALGORITHM_ASTAR, path),
                     RSR_IN_PROGRESS);
    ck_assert_int_eq(rsr_find_path_step(map, path, 3), RSR_IN_PROGRESS);
}

START_TEST(changes_between_steps_are_reported) {
    uint8_t b[W * H];
    oracle_rng rng = {5};
    oracle_fill(&rng, ORACLE_OPEN, W, H, b);
    b[0] = b[W * H - 1] = 0;
    rsr_map *map = NULL, *copy = NULL;
    rsr_path *path = NULL;
    ck_assert_int_eq(rsr_map_create(W, H, b, (rsr_neighborhood)(_i ? 8 : 4), &map), RSR_OK);
    ck_assert_int_eq(rsr_path_create(&path), RSR_OK);
    ck_assert(rsr_map_connected(map, 0, 0, W - 1, H - 1));

    /* An update (a real change), then a no-op update is not a change. */
    const int c = W * (H / 2) + W / 2;
    begin_far(map, path);
    ck_assert_int_eq(rsr_update_cell(map, c % W, c / W, !b[c]), RSR_OK);
    ck_assert_int_eq(rsr_find_path_step(map, path, 3), RSR_ERR_MAP_CHANGED);
    ck_assert(strlen(rsr_last_error()) > 0);
    ck_assert_uint_eq(rsr_path_size(path), 0);
    ck_assert_int_eq(rsr_find_path_step(map, path, 3), RSR_ERR_INVALID_ARGUMENT); /* cancelled */
    ck_assert_int_eq(rsr_update_cell(map, c % W, c / W, b[c]), RSR_OK);
    begin_far(map, path);
    ck_assert_int_eq(rsr_update_cell(map, 0, 0, 0), RSR_OK); /* already free */
    ck_assert_int_eq(rsr_find_path_step(map, path, 3), RSR_IN_PROGRESS);

    /* An option change, and preprocessing. */
    ck_assert_int_eq(rsr_map_set_option(map, RSR_OPTION_ONLINE_PRUNING, 0), RSR_OK);
    ck_assert_int_eq(rsr_find_path_step(map, path, 3), RSR_ERR_MAP_CHANGED);
    begin_far(map, path);
    ck_assert_int_eq(rsr_preprocess(map), RSR_OK);
    ck_assert_int_eq(rsr_find_path_step(map, path, 3), RSR_ERR_MAP_CHANGED);

    /* Another map (a copy taken later is the same map, unchanged). */
    begin_far(map, path);
    ck_assert_int_eq(rsr_map_copy(map, &copy), RSR_OK);
    ck_assert_int_eq(rsr_find_path_step(copy, path, 3), RSR_IN_PROGRESS);
    ck_assert_int_eq(rsr_update_cell(copy, c % W, c / W, !b[c]), RSR_OK);
    ck_assert_int_eq(rsr_find_path_step(copy, path, 3), RSR_ERR_MAP_CHANGED);

    /* Cancel, and a one-shot query on the path, end the search. */
    begin_far(map, path);
    rsr_find_path_cancel(path);
    ck_assert_uint_eq(rsr_path_size(path), 0);
    ck_assert_int_eq(rsr_find_path_step(map, path, 3), RSR_ERR_INVALID_ARGUMENT);
    begin_far(map, path);
    ck_assert_int_eq(rsr_find_path(map, 0, 0, 1, 0, path), RSR_OK);
    ck_assert_int_eq(rsr_find_path_step(map, path, 3), RSR_ERR_INVALID_ARGUMENT);
    ck_assert_uint_eq(rsr_path_size(path), 2);

    /* Arguments; answers that need no step. */
    rsr_find_path_cancel(NULL);
    ck_assert_int_eq(rsr_find_path_step(NULL, path, 1), RSR_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(rsr_find_path_step(map, NULL, 1), RSR_ERR_INVALID_ARGUMENT);
    begin_far(map, path);
    ck_assert_int_eq(rsr_find_path_step(map, path, 0), RSR_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(rsr_find_path_begin(NULL, 0, 0, 1, 1, RSR_ALGORITHM_AUTO, path),
                     RSR_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(rsr_find_path_begin(map, -1, 0, 1, 1, RSR_ALGORITHM_AUTO, path),
                     RSR_ERR_OUT_OF_BOUNDS);
    ck_assert_int_eq(rsr_find_path_begin(map, 0, 0, 0, 0, RSR_ALGORITHM_AUTO, path), RSR_OK);
    ck_assert_uint_eq(rsr_path_size(path), 1);
    ck_assert_int_eq(rsr_update_cell(map, 1, 0, 1), RSR_OK);
    ck_assert_int_eq(rsr_update_cell(map, 0, 1, 1), RSR_OK);
    ck_assert_int_eq(rsr_find_path_begin(map, 0, 0, W - 1, H - 1, RSR_ALGORITHM_AUTO, path),
                     RSR_ERR_NO_PATH); /* walled in: answered at once */
    ck_assert_str_eq(rsr_status_string(RSR_IN_PROGRESS), "in progress");
    ck_assert_str_ne(rsr_status_string(RSR_ERR_MAP_CHANGED), "unknown status");
    rsr_map_destroy(copy);
    rsr_map_destroy(map);
    rsr_path_destroy(path);
}
END_TEST

static Suite *sliced_suite(void) {
    Suite *s = suite_create("sliced");
    TCase *tc = tcase_create("sliced");
    tcase_set_timeout(tc, 600);
    tcase_add_loop_test(tc, sliced_equals_one_shot, 0, 4);
    tcase_add_loop_test(tc, changes_between_steps_are_reported, 0, 2);
    suite_add_tcase(s, tc);
    return s;
}

RSR_CHECK_MAIN(sliced_suite)
