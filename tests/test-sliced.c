/* SPDX-License-Identifier: MIT
 * Time-sliced queries (rsr_find_path_begin / _step / _cancel): the sliced
 * answer is the one-shot one (same path, same counters) and optimal by the
 * oracle, for step sizes 1, 7 and 100, A*, JPS, RSR and AUTO (which slices
 * the search the map resolves it to), both neighbourhoods,
 * before and after updates; a change of the map between steps is reported
 * as RSR_ERR_MAP_CHANGED. Also steps with a deadline
 * (rsr_find_path_step_timed), sliced queries of larger agents
 * (rsr_find_path_begin_sized) and sized batches (rsr_find_paths_sized):
 * each answer equals the one-shot one (rsr_find_path_with,
 * rsr_find_path_sized), counters and all, on both neighbourhoods, plain and
 * preprocessed maps, before and after updates. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "helpers.h"
#include "oracle.h"
#include "rsr.h"

enum { W = 45, H = 31 };
/* The map of the timed and sized tests. */
enum { SW = 37, SH = 23 };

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
    rsr_path *one = must_create_path(), *sl = must_create_path();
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
                do s = oracle_below(&rng, W * H);
                while (b[s]);
                do g = oracle_below(&rng, W * H);
                while (b[g]);
                oracle_dijkstra(b, W, H, eight, s % W, s / W, dist);
                /* RSR needs the decomposition; AUTO runs what the map
                 * resolves it to (RSR_MAP_STAT_DEFAULT_ALGORITHM). */
                const rsr_algorithm algs[8] = {
                    RSR_ALGORITHM_AUTO,       RSR_ALGORITHM_ASTAR,        RSR_ALGORITHM_JPS,
                    RSR_ALGORITHM_WAVEFRONT,  RSR_ALGORITHM_RSR,          RSR_ALGORITHM_JPS_PLUS,
                    RSR_ALGORITHM_JPS_PRUNED, RSR_ALGORITHM_JPS_LANDMARKS};
                for (int a = 0; a < (pre ? 8 : 4); ++a) {
                    const rsr_algorithm alg = algs[a];
                    const rsr_status st1 =
                        rsr_find_path_with(map, s % W, s / W, g % W, g / W, alg, one);
                    RSR_REQUIRE(st1 == (dist[g] < 0 ? RSR_ERR_NO_PATH : RSR_OK), "one-shot status");
                    if (st1 == RSR_OK)
                        RSR_REQUIRE(fabs(rsr_path_cost(one) - dist[g]) < 1e-6, "one-shot cost");
                    if (alg == RSR_ALGORITHM_AUTO && st1 == RSR_OK) {
                        /* The sliced AUTO below must match this one-shot run
                         * of the resolved search, counters and all. */
                        const uint64_t def = must_get_stat(map, RSR_MAP_STAT_DEFAULT_ALGORITHM);
                        ck_assert_int_eq(rsr_find_path_with(map, s % W, s / W, g % W, g / W,
                                                            (rsr_algorithm)def, one),
                                         RSR_OK);
                    }
                    for (int k = 0; k < 3; ++k) {
                        int n_steps;
                        const rsr_status st2 =
                            sliced(map, s % W, s / W, g % W, g / W, alg, steps[k], sl, &n_steps);
                        RSR_REQUIRE(st2 == st1, "sliced status %d, one-shot %d", st2, st1);
                        require_same_path(sl, one);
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
    map = must_create_map(W, H, b, (rsr_neighborhood)(_i ? 8 : 4), 0);
    path = must_create_path();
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

/* A random SW x SH map of the kind, and 30 random cells of it toggled. */
static rsr_map *random_small_map(oracle_rng *rng, int kind, int eight, int pre, uint8_t *b) {
    rsr_map *map = oracle_random_map(rng, kind, SW, SH, eight, pre, b);
    ck_assert_ptr_nonnull(map);
    return map;
}

static void toggle_small_map(oracle_rng *rng, rsr_map *map, uint8_t *b) {
    ck_assert_int_eq(oracle_toggle_cells(rng, map, SW, SH, 30, b), RSR_OK);
}

/* Steps cut by expansions, by the clock, or both. */
START_TEST(timed_steps_equal_one_shot) {
    const int eight = _i & 1, pre = (_i >> 1) & 1;
    oracle_rng rng = {7100 + (uint64_t)_i};
    rsr_path *one = must_create_path(), *sl = must_create_path();
    const struct {
        uint64_t expansions, ns;
    } budgets[] = {{1000, 0},
                   {5, 0},
                   {UINT64_MAX, 0},
                   {40, 20000},
                   {UINT64_MAX, 1000000000u},
                   {UINT64_MAX, UINT64_MAX},
                   {3, UINT64_MAX}};
    const int nb = sizeof budgets / sizeof budgets[0];
    const int maps = (int)(6 * test_scale()) + 1;
    int multi_step = 0;
    for (int m = 0; m < maps; ++m) {
        uint8_t b[SW * SH];
        rsr_map *map = random_small_map(&rng, m % ORACLE_KINDS, eight, pre, b);
        for (int phase = 0; phase < 2; ++phase) {
            for (int q = 0; q < 8; ++q) {
                int s, g, tries = 0;
                do s = oracle_below(&rng, SW * SH);
                while (b[s]);
                /* Mostly a goal that needs a search (joined to the start). */
                do g = oracle_below(&rng, SW * SH);
                while (b[g] ||
                       (++tries < 200 && !rsr_map_connected(map, s % SW, s / SW, g % SW, g / SW)));
                const rsr_algorithm algs[8] = {
                    RSR_ALGORITHM_AUTO,       RSR_ALGORITHM_ASTAR,        RSR_ALGORITHM_JPS,
                    RSR_ALGORITHM_WAVEFRONT,  RSR_ALGORITHM_RSR,          RSR_ALGORITHM_JPS_PLUS,
                    RSR_ALGORITHM_JPS_PRUNED, RSR_ALGORITHM_JPS_LANDMARKS};
                for (int a = 0; a < (pre ? 8 : 4); ++a) {
                    rsr_algorithm alg = algs[a];
                    if (alg == RSR_ALGORITHM_AUTO) {
                        /* Compare with the search AUTO resolves to. */
                        const uint64_t def = must_get_stat(map, RSR_MAP_STAT_DEFAULT_ALGORITHM);
                        alg = (rsr_algorithm)def;
                    }
                    const rsr_status st1 =
                        rsr_find_path_with(map, s % SW, s / SW, g % SW, g / SW, alg, one);
                    for (int k = 0; k < nb; ++k) {
                        rsr_status st =
                            rsr_find_path_begin(map, s % SW, s / SW, g % SW, g / SW, algs[a], sl);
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
                        require_same_path(sl, one);
                        if (budgets[k].expansions == UINT64_MAX && budgets[k].ns == UINT64_MAX)
                            RSR_REQUIRE(steps <= 1, "%d steps without limits", steps);
                        multi_step += steps > 1;
                    }
                }
            }
            toggle_small_map(&rng, map, b);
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
    map = must_create_map(SW, SH, NULL, RSR_NEIGHBORHOOD_8, 0);
    path = must_create_path();
    ck_assert_int_eq(rsr_find_path_step_timed(map, path, 10, 10), RSR_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(rsr_find_path_begin(map, 0, 0, SW - 1, SH - 1, RSR_ALGORITHM_ASTAR, path),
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
    rsr_path *one = must_create_path(), *sl = must_create_path();
    enum { Q = 24 };
    rsr_path *bp[Q];
    for (int i = 0; i < Q; ++i) bp[i] = must_create_path();
    const int maps = (int)(6 * test_scale()) + 1;
    int found = 0;
    for (int m = 0; m < maps; ++m) {
        uint8_t b[SW * SH];
        rsr_map *map = random_small_map(&rng, m % ORACLE_KINDS, eight, pre, b);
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
                        s = oracle_below(&rng, SW * SH);
                        if (rsr_map_agent_fits(map, s % SW, s / SW, k)) break;
                    }
                    for (int t = 0; t < 30; ++t) {
                        g = oracle_below(&rng, SW * SH);
                        if (rsr_map_agent_fits(map, g % SW, g / SW, k)) break;
                    }
                    qs[i] = (rsr_query){s % SW, s / SW, g % SW, g / SW};
                    want[i] =
                        rsr_find_path_sized(map, qs[i].sx, qs[i].sy, qs[i].gx, qs[i].gy, k, one);
                    want_cost[i] = rsr_path_cost(one);
                    found += want[i] == RSR_OK;
                    /* AUTO: the search rsr_find_path_sized runs on the view. */
                    rsr_status st = rsr_find_path_begin_sized(map, qs[i].sx, qs[i].sy, qs[i].gx,
                                                              qs[i].gy, k, RSR_ALGORITHM_AUTO, sl);
                    while (st == RSR_IN_PROGRESS) st = rsr_find_path_step(map, sl, 7);
                    RSR_REQUIRE(st == want[i], "sliced size %d: %d, one-shot %d", k, st, want[i]);
                    if (st == RSR_OK || st == RSR_ERR_NO_PATH) require_same_path(sl, one);
                    else RSR_REQUIRE(rsr_path_size(sl) == 0, "a failed query has cells");
                }
                ck_assert_int_eq(rsr_find_paths_sized(map, qs, Q, k, bp, costs, got, 2), RSR_OK);
                for (int i = 0; i < Q; ++i) {
                    RSR_REQUIRE(got[i] == want[i], "batch size %d: %d, single %d", k, got[i],
                                want[i]);
                    RSR_REQUIRE(costs[i] == (want[i] == RSR_OK ? want_cost[i] : 0.0), "batch cost");
                    rsr_find_path_sized(map, qs[i].sx, qs[i].sy, qs[i].gx, qs[i].gy, k, one);
                    if (want[i] == RSR_OK) require_same_path(bp[i], one);
                }
                if (k == 1) {
                    /* Size 1 is rsr_find_paths. */
                    rsr_status plain[Q];
                    ck_assert_int_eq(rsr_find_paths(map, qs, Q, NULL, costs, plain, 1), RSR_OK);
                    for (int i = 0; i < Q; ++i) RSR_REQUIRE(plain[i] == got[i], "size 1 differs");
                }
            }
            toggle_small_map(&rng, map, b);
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
    map = must_create_map(SW, SH, NULL, RSR_NEIGHBORHOOD_8, 0);
    path = must_create_path();
    rsr_query q = {0, 0, SW - 3, SH - 3};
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
    ck_assert_int_eq(rsr_find_path_begin_sized(map, 0, 0, SW - 1, 0, 3, RSR_ALGORITHM_AUTO, path),
                     RSR_ERR_BLOCKED);
    ck_assert_int_eq(rsr_find_paths_sized(map, &q, 1, 3, NULL, NULL, &st, 1), RSR_OK);
    ck_assert_int_eq(st, RSR_OK);
    /* Disabling the size between steps, or rebuilding its view, is a change. */
    for (int again = 0; again < 2; ++again) {
        ck_assert_int_eq(
            rsr_find_path_begin_sized(map, 0, 0, SW - 3, SH - 3, 3, RSR_ALGORITHM_ASTAR, path),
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
    ck_assert_int_eq(
        rsr_find_path_begin_sized(map, 0, 0, SW - 3, SH - 3, 3, RSR_ALGORITHM_ASTAR, path),
        RSR_IN_PROGRESS);
    ck_assert_int_eq(rsr_update_cell(map, 10, 10, 1), RSR_OK);
    ck_assert_int_eq(rsr_find_path_step(map, path, 2), RSR_ERR_MAP_CHANGED);
    rsr_path_destroy(path);
    rsr_map_destroy(map);
}
END_TEST

static Suite *sliced_suite(void) {
    Suite *s = suite_create("sliced");
    TCase *tc = tcase_create("sliced");
    tcase_set_timeout(tc, 600);
    tcase_add_loop_test(tc, sliced_equals_one_shot, 0, 4);
    tcase_add_loop_test(tc, changes_between_steps_are_reported, 0, 2);
    suite_add_tcase(s, tc);
    tc = tcase_create("timed-and-sized");
    tcase_set_timeout(tc, 600);
    tcase_add_loop_test(tc, timed_steps_equal_one_shot, 0, 4);
    tcase_add_test(tc, timed_step_errors);
    tcase_add_loop_test(tc, sized_sliced_and_batch_equal_sized, 0, 4);
    tcase_add_test(tc, sized_errors_and_changes);
    suite_add_tcase(s, tc);
    return s;
}

RSR_CHECK_MAIN(sliced_suite)
