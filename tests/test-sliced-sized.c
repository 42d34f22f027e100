/* SPDX-License-Identifier: MIT
 * Time-sliced steps with a deadline (rsr_find_path_step_timed), sliced
 * queries of larger agents (rsr_find_path_begin_sized) and sized batches
 * (rsr_find_paths_sized): each answer equals the one-shot one
 * (rsr_find_path_with, rsr_find_path_sized), counters and all, on both
 * neighbourhoods, plain and preprocessed maps, before and after updates. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check-main.h"
#include "oracle.h"
#include "rsr.h"

enum { W = 37, H = 23 };

static void require_same(const rsr_path *a, const rsr_path *b) {
    RSR_REQUIRE(rsr_path_cost(a) == rsr_path_cost(b), "costs differ");
    RSR_REQUIRE(rsr_path_size(a) == rsr_path_size(b), "sizes differ");
    RSR_REQUIRE(rsr_path_nodes_expanded(a) == rsr_path_nodes_expanded(b), "expansions differ");
    RSR_REQUIRE(rsr_path_nodes_generated(a) == rsr_path_nodes_generated(b), "generations differ");
    if (rsr_path_size(a))
        RSR_REQUIRE(memcmp(rsr_path_points(a), rsr_path_points(b),
                           rsr_path_size(a) * sizeof(rsr_point)) == 0,
                    "paths differ");
}

static rsr_map *random_map(oracle_rng *rng, int kind, int eight, int pre, uint8_t *b) {
    rsr_map *map = oracle_random_map(rng, kind, W, H, eight, pre, b);
    ck_assert_ptr_nonnull(map);
    return map;
}

static void random_updates(oracle_rng *rng, rsr_map *map, uint8_t *b) {
    ck_assert_int_eq(oracle_toggle_cells(rng, map, W, H, 30, b), RSR_OK);
}

/* Steps cut by expansions, by the clock, or both. */
START_TEST(timed_steps_equal_one_shot) {
    const int eight = _i & 1, pre = (_i >> 1) & 1;
    oracle_rng rng = {7100 + (uint64_t)_i};
    rsr_path *one = NULL, *sl = NULL;
    ck_assert_int_eq(rsr_path_create(&one), RSR_OK);
    ck_assert_int_eq(rsr_path_create(&sl), RSR_OK);
    const struct {
        uint64_t expansions, ns;
    } budgets[] = {{1000, 0}, {5, 0}, {UINT64_MAX, 0}, {40, 20000}, {UINT64_MAX, 1000000000u},
                   {UINT64_MAX, UINT64_MAX}, {3, UINT64_MAX}};
    const int nb = sizeof budgets / sizeof budgets[0];
    const int maps = (int)(6 * test_scale()) + 1;
    int multi_step = 0;
    for (int m = 0; m < maps; ++m) {
        uint8_t b[W * H];
        rsr_map *map = random_map(&rng, m % ORACLE_KINDS, eight, pre, b);
        for (int phase = 0; phase < 2; ++phase) {
            for (int q = 0; q < 8; ++q) {
                int s, g, tries = 0;
                do s = oracle_below(&rng, W * H); while (b[s]);
                /* Mostly a goal that needs a search (joined to the start). */
                do g = oracle_below(&rng, W * H);
                while (b[g] || (++tries < 200 && !rsr_map_connected(map, s % W, s / W, g % W, g / W)));
                const rsr_algorithm algs[8] = {RSR_ALGORITHM_AUTO, RSR_ALGORITHM_ASTAR,
                                               RSR_ALGORITHM_JPS, RSR_ALGORITHM_WAVEFRONT,
                                               RSR_ALGORITHM_RSR, RSR_ALGORITHM_JPS_PLUS,
                                               RSR_ALGORITHM_JPS_PRUNED, RSR_ALGORITHM_JPS_LANDMARKS};
                for (int a = 0; a < (pre ? 8 : 4); ++a) {
                    rsr_algorithm alg = algs[a];
                    if (alg == RSR_ALGORITHM_AUTO) {
                        /* Compare with the search AUTO resolves to. */
                        uint64_t def = 0;
                        ck_assert_int_eq(rsr_map_get_stat(map, RSR_MAP_STAT_DEFAULT_ALGORITHM, &def),
                                         RSR_OK);
                        alg = (rsr_algorithm)def;
                    }
                    const rsr_status st1 =
                        rsr_find_path_with(map, s % W, s / W, g % W, g / W, alg, one);
                    for (int k = 0; k < nb; ++k) {
                        rsr_status st =
                            rsr_find_path_begin(map, s % W, s / W, g % W, g / W, algs[a], sl);
                        int steps = 0;
                        while (st == RSR_IN_PROGRESS) {
                            const uint64_t before = rsr_path_nodes_expanded(sl);
                            st = rsr_find_path_step_timed(map, sl, budgets[k].expansions,
                                                          budgets[k].ns);
                            const uint64_t done = rsr_path_nodes_expanded(sl) - before;
                            RSR_REQUIRE(done <= budgets[k].expansions, "a step overran its count");
                            if (st == RSR_IN_PROGRESS) {
                                const uint64_t least =
                                    budgets[k].expansions < 32 ? budgets[k].expansions : 32;
                                RSR_REQUIRE(done >= least, "a step of %llu expansions",
                                            (unsigned long long)done);
                                /* A deadline already passed: the first
                                 * clock reading, after 32, ends the step. */
                                if (budgets[k].ns == 0)
                                    RSR_REQUIRE(done == least, "%llu expansions past the deadline",
                                                (unsigned long long)done);
                                if (budgets[k].ns == UINT64_MAX)
                                    RSR_REQUIRE(done == budgets[k].expansions, "a short step");
                            }
                            ++steps;
                        }
                        RSR_REQUIRE(st == st1, "timed status %d, one-shot %d", st, st1);
                        require_same(sl, one);
                        if (budgets[k].expansions == UINT64_MAX && budgets[k].ns == UINT64_MAX)
                            RSR_REQUIRE(steps <= 1, "%d steps without limits", steps);
                        multi_step += steps > 1;
                    }
                }
            }
            random_updates(&rng, map, b);
        }
        rsr_map_destroy(map);
    }
    ck_assert_int_gt(multi_step, 0);
    rsr_path_destroy(one);
    rsr_path_destroy(sl);
}
END_TEST

START_TEST(timed_step_errors) {
    rsr_map *map = NULL;
    rsr_path *path = NULL;
    ck_assert_int_eq(rsr_map_create(W, H, NULL, RSR_NEIGHBORHOOD_8, &map), RSR_OK);
    ck_assert_int_eq(rsr_path_create(&path), RSR_OK);
    ck_assert_int_eq(rsr_find_path_step_timed(map, path, 10, 10), RSR_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(rsr_find_path_begin(map, 0, 0, W - 1, H - 1, RSR_ALGORITHM_ASTAR, path),
                     RSR_IN_PROGRESS);
    ck_assert_int_eq(rsr_find_path_step_timed(NULL, path, 10, 10), RSR_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(rsr_find_path_step_timed(map, NULL, 10, 10), RSR_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(rsr_find_path_step_timed(map, path, 0, 10), RSR_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(rsr_find_path_step_timed(map, path, 2, 0), RSR_IN_PROGRESS);
    ck_assert_int_eq(rsr_update_cell(map, 5, 5, 1), RSR_OK);
    ck_assert_int_eq(rsr_find_path_step_timed(map, path, 2, 0), RSR_ERR_MAP_CHANGED);
    rsr_path_destroy(path);
    rsr_map_destroy(map);
}
END_TEST

/* Random anchors, usable or not: the sliced sized query against
 * rsr_find_path_sized, and the batch against both. */
START_TEST(sized_sliced_and_batch_equal_sized) {
    const int eight = _i & 1, pre = (_i >> 1) & 1;
    oracle_rng rng = {7300 + (uint64_t)_i};
    rsr_path *one = NULL, *sl = NULL;
    ck_assert_int_eq(rsr_path_create(&one), RSR_OK);
    ck_assert_int_eq(rsr_path_create(&sl), RSR_OK);
    enum { Q = 24 };
    rsr_path *bp[Q];
    for (int i = 0; i < Q; ++i) ck_assert_int_eq(rsr_path_create(&bp[i]), RSR_OK);
    const int maps = (int)(6 * test_scale()) + 1;
    int found = 0;
    for (int m = 0; m < maps; ++m) {
        uint8_t b[W * H];
        rsr_map *map = random_map(&rng, m % ORACLE_KINDS, eight, pre, b);
        ck_assert_int_eq(rsr_map_enable_agent_size(map, 2), RSR_OK);
        ck_assert_int_eq(rsr_map_enable_agent_size(map, 3), RSR_OK);
        for (int phase = 0; phase < 2; ++phase) {
            for (int k = 1; k <= 3; ++k) {
                rsr_query qs[Q];
                rsr_status want[Q], got[Q];
                double want_cost[Q], costs[Q];
                for (int i = 0; i < Q; ++i) {
                    /* Mostly usable anchors, so most queries search. */
                    int s = 0, g = 0;
                    for (int t = 0; t < 30; ++t) {
                        s = oracle_below(&rng, W * H);
                        if (rsr_map_agent_fits(map, s % W, s / W, k)) break;
                    }
                    for (int t = 0; t < 30; ++t) {
                        g = oracle_below(&rng, W * H);
                        if (rsr_map_agent_fits(map, g % W, g / W, k)) break;
                    }
                    qs[i] = (rsr_query){s % W, s / W, g % W, g / W};
                    want[i] = rsr_find_path_sized(map, qs[i].sx, qs[i].sy, qs[i].gx, qs[i].gy, k, one);
                    want_cost[i] = rsr_path_cost(one);
                    found += want[i] == RSR_OK;
                    /* AUTO: the search rsr_find_path_sized runs on the view. */
                    rsr_status st = rsr_find_path_begin_sized(map, qs[i].sx, qs[i].sy, qs[i].gx,
                                                              qs[i].gy, k, RSR_ALGORITHM_AUTO, sl);
                    while (st == RSR_IN_PROGRESS) st = rsr_find_path_step(map, sl, 7);
                    RSR_REQUIRE(st == want[i], "sliced size %d: %d, one-shot %d", k, st, want[i]);
                    if (st == RSR_OK || st == RSR_ERR_NO_PATH) require_same(sl, one);
                    else RSR_REQUIRE(rsr_path_size(sl) == 0, "a failed query has cells");
                }
                ck_assert_int_eq(rsr_find_paths_sized(map, qs, Q, k, bp, costs, got, 2), RSR_OK);
                for (int i = 0; i < Q; ++i) {
                    RSR_REQUIRE(got[i] == want[i], "batch size %d: %d, single %d", k, got[i], want[i]);
                    RSR_REQUIRE(costs[i] == (want[i] == RSR_OK ? want_cost[i] : 0.0), "batch cost");
                    rsr_find_path_sized(map, qs[i].sx, qs[i].sy, qs[i].gx, qs[i].gy, k, one);
                    if (want[i] == RSR_OK) require_same(bp[i], one);
                }
                if (k == 1) {
                    /* Size 1 is rsr_find_paths. */
                    rsr_status plain[Q];
                    ck_assert_int_eq(rsr_find_paths(map, qs, Q, NULL, costs, plain, 1), RSR_OK);
                    for (int i = 0; i < Q; ++i) RSR_REQUIRE(plain[i] == got[i], "size 1 differs");
                }
            }
            random_updates(&rng, map, b);
        }
        rsr_map_destroy(map);
    }
    ck_assert_int_gt(found, 0);
    for (int i = 0; i < Q; ++i) rsr_path_destroy(bp[i]);
    rsr_path_destroy(one);
    rsr_path_destroy(sl);
}
END_TEST

START_TEST(sized_errors_and_changes) {
    rsr_map *map = NULL;
    rsr_path *path = NULL;
    ck_assert_int_eq(rsr_map_create(W, H, NULL, RSR_NEIGHBORHOOD_8, &map), RSR_OK);
    ck_assert_int_eq(rsr_path_create(&path), RSR_OK);
    rsr_query q = {0, 0, W - 3, H - 3};
    rsr_status st;
    /* Sizes not enabled, or out of range. */
    ck_assert_int_eq(rsr_find_path_begin_sized(map, 0, 0, 9, 9, 2, RSR_ALGORITHM_AUTO, path),
                     RSR_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(rsr_find_path_begin_sized(map, 0, 0, 9, 9, 0, RSR_ALGORITHM_AUTO, path),
                     RSR_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(rsr_find_paths_sized(map, &q, 1, 2, NULL, NULL, &st, 1),
                     RSR_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(rsr_find_paths_sized(map, &q, 1, RSR_MAX_AGENT_SIZE + 1, NULL, NULL, &st, 1),
                     RSR_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(rsr_find_paths_sized(NULL, &q, 1, 1, NULL, NULL, &st, 1),
                     RSR_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(rsr_find_path_begin_sized(NULL, 0, 0, 9, 9, 1, RSR_ALGORITHM_AUTO, path),
                     RSR_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(rsr_map_enable_agent_size(map, 3), RSR_OK);
    /* An anchor whose square leaves the map. */
    ck_assert_int_eq(rsr_find_path_begin_sized(map, 0, 0, W - 1, 0, 3, RSR_ALGORITHM_AUTO, path),
                     RSR_ERR_BLOCKED);
    ck_assert_int_eq(rsr_find_paths_sized(map, &q, 1, 3, NULL, NULL, &st, 1), RSR_OK);
    ck_assert_int_eq(st, RSR_OK);
    /* Disabling the size between steps, or rebuilding its view, is a change. */
    for (int again = 0; again < 2; ++again) {
        ck_assert_int_eq(rsr_find_path_begin_sized(map, 0, 0, W - 3, H - 3, 3, RSR_ALGORITHM_ASTAR,
                                                   path),
                         RSR_IN_PROGRESS);
        ck_assert_int_eq(rsr_find_path_step(map, path, 2), RSR_IN_PROGRESS);
        ck_assert_int_eq(rsr_map_disable_agent_size(map, 3), RSR_OK);
        if (again) ck_assert_int_eq(rsr_map_enable_agent_size(map, 3), RSR_OK);
        ck_assert_int_eq(rsr_find_path_step(map, path, 2), RSR_ERR_MAP_CHANGED);
        ck_assert_uint_eq(rsr_path_size(path), 0);
        if (!again) ck_assert_int_eq(rsr_map_enable_agent_size(map, 3), RSR_OK);
    }
    /* An update of the map is a change for a sized search too. (A*: on
     * this open map the default walks straight there, with no search.) */
    ck_assert_int_eq(rsr_find_path_begin_sized(map, 0, 0, W - 3, H - 3, 3, RSR_ALGORITHM_ASTAR, path),
                     RSR_IN_PROGRESS);
    ck_assert_int_eq(rsr_update_cell(map, 10, 10, 1), RSR_OK);
    ck_assert_int_eq(rsr_find_path_step(map, path, 2), RSR_ERR_MAP_CHANGED);
    rsr_path_destroy(path);
    rsr_map_destroy(map);
}
END_TEST

static Suite *sliced_sized_suite(void) {
    Suite *s = suite_create("sliced-sized");
    TCase *tc = tcase_create("sliced-sized");
    tcase_set_timeout(tc, 600);
    tcase_add_loop_test(tc, timed_steps_equal_one_shot, 0, 4);
    tcase_add_test(tc, timed_step_errors);
    tcase_add_loop_test(tc, sized_sliced_and_batch_equal_sized, 0, 4);
    tcase_add_test(tc, sized_errors_and_changes);
    suite_add_tcase(s, tc);
    return s;
}

RSR_CHECK_MAIN(sliced_sized_suite)
