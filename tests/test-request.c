/* SPDX-License-Identifier: MIT
 * The general query (rsr_request): one description for one-shot, sliced
 * and batch calls, where algorithm, agent size, the nearest reachable goal
 * and an expansion budget combine freely. Each combination is compared
 * with the shorthand entry points where one exists (the same status, the
 * same cells, the same counters) and with the oracle's Dijkstra where none
 * does; the struct's size field is checked as it grows. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "helpers.h"
#include "oracle.h"
#include "rsr.h"

enum { W = 29, H = 21, MAX_SIZE = 3 };

/* The same answer: status, cells, cost, counters and partial flag. */
static void require_same(const rsr_path *a, rsr_status sa, const rsr_path *b, rsr_status sb,
                         const char *what) {
    RSR_REQUIRE(sa == sb, "%s: status %d, not %d", what, sa, sb);
    RSR_REQUIRE(rsr_path_partial(a) == rsr_path_partial(b), "%s: partial %d, not %d", what,
                rsr_path_partial(a), rsr_path_partial(b));
    require_same_path(a, b);
}

/* Runs a begun sliced request to its end in steps of `step` expansions. */
static rsr_status finish_steps(const rsr_map *map, rsr_path *path, rsr_status st, uint64_t step) {
    while (st == RSR_IN_PROGRESS) st = rsr_find_path_step(map, path, step);
    return st;
}

static rsr_map *random_map(oracle_rng *rng, int variant, uint8_t *b) {
    rsr_map *map =
        oracle_random_map(rng, oracle_below(rng, ORACLE_KINDS), W, H, variant & 1, variant & 2, b);
    ck_assert_ptr_nonnull(map);
    for (int k = 2; k <= MAX_SIZE; ++k) ck_assert_int_eq(rsr_map_enable_agent_size(map, k), RSR_OK);
    return map;
}

/* Every shorthand is one request: the same answer, to the last counter. */
START_TEST(shorthands_are_requests) {
    oracle_rng rng = {0xa11 + (uint64_t)_i};
    rsr_path *a = NULL, *b = NULL;
    ck_assert_int_eq(rsr_path_create(&a), RSR_OK);
    ck_assert_int_eq(rsr_path_create(&b), RSR_OK);
    const int maps = (int)(10 * test_scale()) + 1;
    for (int m = 0; m < maps; ++m) {
        uint8_t cells[W * H];
        rsr_map *map = random_map(&rng, _i, cells);
        for (int q = 0; q < 60; ++q) {
            const int sx = oracle_below(&rng, W), sy = oracle_below(&rng, H);
            const int gx = oracle_below(&rng, W), gy = oracle_below(&rng, H);
            rsr_request r = RSR_REQUEST_INIT(sx, sy, gx, gy);
            const int algo = oracle_below(&rng, RSR_ALGORITHM_JPS_LANDMARKS + 1);
            /* rsr_find_path and rsr_find_path_with */
            require_same(a, rsr_find_path_request(map, &r, a), b,
                         rsr_find_path(map, sx, sy, gx, gy, b), "rsr_find_path");
            r.algorithm = algo;
            require_same(a, rsr_find_path_request(map, &r, a), b,
                         rsr_find_path_with(map, sx, sy, gx, gy, (rsr_algorithm)algo, b),
                         "rsr_find_path_with");
            /* rsr_find_path_nearest */
            r.flags = RSR_REQUEST_NEAREST;
            int partial = -1;
            const rsr_status sn =
                rsr_find_path_nearest(map, sx, sy, gx, gy, (rsr_algorithm)algo, b, &partial);
            require_same(a, rsr_find_path_request(map, &r, a), b, sn, "rsr_find_path_nearest");
            RSR_REQUIRE(rsr_path_partial(b) == partial, "rsr_path_partial %d, nearest said %d",
                        rsr_path_partial(b), partial);
            /* rsr_find_path_sized, and its slices */
            const int size = 1 + oracle_below(&rng, MAX_SIZE);
            rsr_request s = RSR_REQUEST_INIT(sx, sy, gx, gy);
            s.agent_size = size;
            require_same(a, rsr_find_path_request(map, &s, a), b,
                         rsr_find_path_sized(map, sx, sy, gx, gy, size, b), "rsr_find_path_sized");
            s.algorithm = algo;
            require_same(a, finish_steps(map, a, rsr_find_path_begin_request(map, &s, a), 7), b,
                         finish_steps(map, b,
                                      rsr_find_path_begin_sized(map, sx, sy, gx, gy, size,
                                                                (rsr_algorithm)algo, b),
                                      7),
                         "rsr_find_path_begin_sized");
        }
        rsr_map_destroy(map);
    }
    rsr_path_destroy(a);
    rsr_path_destroy(b);
}
END_TEST

/* What no shorthand offers: nearest for larger agents, nearest by slices,
 * and a budget on all of them. Against the oracle on the grid of anchors,
 * and one-shot against sliced. */
START_TEST(combinations_without_shorthand) {
    oracle_rng rng = {0xc0b + (uint64_t)_i};
    rsr_path *a = NULL, *b = NULL;
    ck_assert_int_eq(rsr_path_create(&a), RSR_OK);
    ck_assert_int_eq(rsr_path_create(&b), RSR_OK);
    static double dist[W * H];
    const int maps = (int)(10 * test_scale()) + 1;
    for (int m = 0; m < maps; ++m) {
        uint8_t cells[W * H], anchors[W * H];
        rsr_map *map = random_map(&rng, _i, cells);
        for (int q = 0; q < 40; ++q) {
            const int size = 1 + oracle_below(&rng, MAX_SIZE);
            for (int y = 0; y < H; ++y) /* the grid of the size's anchors */
                for (int x = 0; x < W; ++x) {
                    int blocked = x + size > W || y + size > H;
                    for (int j = 0; j < size && !blocked; ++j)
                        for (int i = 0; i < size && !blocked; ++i)
                            blocked = cells[(y + j) * W + x + i];
                    anchors[y * W + x] = (uint8_t)blocked;
                }
            int s = oracle_below(&rng, W * H);
            for (int t = 0; t < 20 && anchors[s]; ++t) s = oracle_below(&rng, W * H);
            const int g = oracle_below(&rng, W * H);
            const int sx = s % W, sy = s / W, gx = g % W, gy = g / W;
            rsr_request r = RSR_REQUEST_INIT(sx, sy, gx, gy);
            r.agent_size = size;
            r.flags = RSR_REQUEST_NEAREST;
            r.algorithm = oracle_below(&rng, RSR_ALGORITHM_JPS_LANDMARKS + 1);
            const rsr_status st = rsr_find_path_request(map, &r, a);
            if (anchors[s]) {
                RSR_REQUIRE(st == RSR_ERR_BLOCKED, "size %d nearest from an unusable anchor: %d",
                            size, st);
                continue;
            }
            if (st == RSR_ERR_NOT_PREPROCESSED) continue; /* as rsr_find_path_with says */
            RSR_REQUIRE(st == RSR_OK, "size %d nearest: status %d (%s)", size, st,
                        rsr_last_error());
            /* The nearest usable anchor the start reaches, as the rule says. */
            oracle_dijkstra(anchors, W, H, _i & 1, sx, sy, dist);
            int best = -1;
            double best_d2 = 0;
            for (int c = 0; c < W * H; ++c) {
                if (dist[c] < 0) continue;
                const double dx = c % W - gx, dy = c / W - gy, d2 = dx * dx + dy * dy;
                if (best < 0 || d2 < best_d2 || (d2 == best_d2 && dist[c] < dist[best] - 1e-9)) {
                    best = c;
                    best_d2 = d2;
                }
            }
            const size_t n = rsr_path_size(a);
            RSR_REQUIRE(n > 0 && rsr_path_points(a)[n - 1].x == best % W &&
                            rsr_path_points(a)[n - 1].y == best / W,
                        "size %d nearest to (%d,%d) ends away from (%d,%d)", size, gx, gy, best % W,
                        best / W);
            RSR_REQUIRE(rsr_path_partial(a) == (best != g), "size %d partial %d", size,
                        rsr_path_partial(a));
            RSR_REQUIRE(fabs(rsr_path_cost(a) - dist[best]) < 1e-6,
                        "size %d nearest cost %.6f, not %.6f", size, rsr_path_cost(a), dist[best]);
            const char *fault = oracle_check_walk(anchors, W, H, _i & 1, sx, sy, best % W, best / W,
                                                  rsr_path_points(a), n, rsr_path_cost(a));
            RSR_REQUIRE(!fault, "size %d nearest: %s", size, fault);
            /* By slices: the same answer. */
            require_same(b, finish_steps(map, b, rsr_find_path_begin_request(map, &r, b), 5), a, st,
                         "sliced nearest");
            /* A budget below what it took fails, one at it answers alike,
             * one-shot and sliced. */
            const uint64_t took = rsr_path_nodes_expanded(a);
            r.max_expansions = took;
            if (took > 0) {
                require_same(b, rsr_find_path_request(map, &r, b), a, st, "budget = expansions");
                require_same(b, finish_steps(map, b, rsr_find_path_begin_request(map, &r, b), 3), a,
                             st, "sliced, budget = expansions");
                r.max_expansions = took - 1;
                if (took > 1) {
                    const rsr_status cut = rsr_find_path_request(map, &r, b);
                    RSR_REQUIRE(cut == RSR_ERR_BUDGET, "budget %llu of %llu: status %d",
                                (unsigned long long)(took - 1), (unsigned long long)took, cut);
                    RSR_REQUIRE(rsr_path_size(b) == 0 && !rsr_path_partial(b),
                                "a query over budget left a path");
                    RSR_REQUIRE(finish_steps(map, b, rsr_find_path_begin_request(map, &r, b), 3) ==
                                    RSR_ERR_BUDGET,
                                "a sliced query over budget");
                }
            }
        }
        rsr_map_destroy(map);
    }
    rsr_path_destroy(a);
    rsr_path_destroy(b);
}
END_TEST

/* A batch of requests answers each as rsr_find_path_request would. */
START_TEST(batches_of_requests) {
    oracle_rng rng = {0xba7 + (uint64_t)_i};
    uint8_t cells[W * H];
    rsr_map *map = random_map(&rng, _i, cells);
    enum { N = 64 };
    rsr_request r[N];
    rsr_path *paths[N], *one = NULL;
    double costs[N];
    rsr_status statuses[N];
    ck_assert_int_eq(rsr_path_create(&one), RSR_OK);
    for (int i = 0; i < N; ++i) {
        const rsr_request init = RSR_REQUEST_INIT(oracle_below(&rng, W), oracle_below(&rng, H),
                                                  oracle_below(&rng, W), oracle_below(&rng, H));
        r[i] = init;
        r[i].algorithm = oracle_below(&rng, RSR_ALGORITHM_JPS_LANDMARKS + 1);
        r[i].agent_size = oracle_below(&rng, MAX_SIZE + 1); /* 0 is 1 */
        r[i].flags = oracle_below(&rng, 2) ? RSR_REQUEST_NEAREST : 0;
        r[i].max_expansions = oracle_below(&rng, 3) ? 0 : (uint64_t)oracle_below(&rng, 40);
        ck_assert_int_eq(rsr_path_create(&paths[i]), RSR_OK);
    }
    ck_assert_int_eq(rsr_find_paths_request(map, r, N, paths, costs, statuses, 2), RSR_OK);
    for (int i = 0; i < N; ++i) {
        const rsr_status st = rsr_find_path_request(map, &r[i], one);
        require_same(paths[i], statuses[i], one, st, "batch");
        RSR_REQUIRE(costs[i] == (st == RSR_OK ? rsr_path_cost(one) : 0.0), "batch cost");
    }
    /* Without paths and costs too; every request must have one size. */
    ck_assert_int_eq(rsr_find_paths_request(map, r, N, NULL, NULL, statuses, 0), RSR_OK);
    r[7].size += 8;
    ck_assert_int_eq(rsr_find_paths_request(map, r, N, NULL, costs, statuses, 1),
                     RSR_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(rsr_find_paths_request(map, NULL, 0, NULL, NULL, NULL, 1), RSR_OK);
    ck_assert_int_eq(rsr_find_paths_request(NULL, r, 1, NULL, NULL, statuses, 1),
                     RSR_ERR_INVALID_ARGUMENT);
    for (int i = 0; i < N; ++i) rsr_path_destroy(paths[i]);
    rsr_path_destroy(one);
    rsr_map_destroy(map);
}
END_TEST

/* The size field: the 0.3 struct at least; a larger struct from a later
 * release is read when what this version does not know is zero. */
START_TEST(the_struct_grows) {
    rsr_map *map = NULL;
    rsr_path *path = NULL;
    ck_assert_int_eq(rsr_map_create(8, 8, NULL, RSR_NEIGHBORHOOD_8, &map), RSR_OK);
    ck_assert_int_eq(rsr_path_create(&path), RSR_OK);
    const rsr_request init = RSR_REQUEST_INIT(0, 0, 7, 7);
    ck_assert_uint_eq(init.size, sizeof(rsr_request));
    ck_assert_uint_eq(init.flags, 0);
    ck_assert_int_eq(init.algorithm, RSR_ALGORITHM_AUTO);
    ck_assert_int_eq(init.agent_size, 1);
    ck_assert_uint_eq(init.max_expansions, 0);
    ck_assert_int_eq(rsr_find_path_request(map, &init, path), RSR_OK);
    ck_assert_double_eq_tol(rsr_path_cost(path), 7 * sqrt(2.0), 1e-9);
    struct later {
        rsr_request r;
        uint64_t unknown[2];
    } later = {init, {0, 0}};
    later.r.size = sizeof later;
    ck_assert_int_eq(rsr_find_path_request(map, &later.r, path), RSR_OK);
    later.unknown[1] = 1; /* asks for something this version lacks */
    ck_assert_int_eq(rsr_find_path_request(map, &later.r, path), RSR_ERR_INVALID_ARGUMENT);
    ck_assert_uint_eq(rsr_path_size(path), 0);
    ck_assert_int_eq(rsr_find_path_begin_request(map, &later.r, path), RSR_ERR_INVALID_ARGUMENT);
    rsr_request r = init;
    r.size = sizeof(rsr_request) - 8;
    ck_assert_int_eq(rsr_find_path_request(map, &r, path), RSR_ERR_INVALID_ARGUMENT);
    r.size = 0;
    ck_assert_int_eq(rsr_find_path_begin_request(map, &r, path), RSR_ERR_INVALID_ARGUMENT);
    r = init;
    r.flags = 2; /* unknown flag */
    ck_assert_int_eq(rsr_find_path_request(map, &r, path), RSR_ERR_INVALID_ARGUMENT);
    r = init;
    r.agent_size = 0; /* means 1 */
    ck_assert_int_eq(rsr_find_path_request(map, &r, path), RSR_OK);
    r.agent_size = 2; /* not enabled */
    ck_assert_int_eq(rsr_find_path_request(map, &r, path), RSR_ERR_INVALID_ARGUMENT);
    r.agent_size = RSR_MAX_AGENT_SIZE + 1;
    ck_assert_int_eq(rsr_find_path_request(map, &r, path), RSR_ERR_INVALID_ARGUMENT);
    r = init;
    r.algorithm = 99;
    ck_assert_int_eq(rsr_find_path_request(map, &r, path), RSR_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(rsr_find_path_request(map, NULL, path), RSR_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(rsr_find_path_request(NULL, &init, path), RSR_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(rsr_find_path_request(map, &init, NULL), RSR_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(rsr_find_path_begin_request(map, NULL, path), RSR_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(rsr_path_partial(NULL), 0);
    /* A blocked goal: RSR_ERR_BLOCKED, unless the nearest cell will do. */
    ck_assert_int_eq(rsr_update_cell(map, 7, 7, 1), RSR_OK);
    ck_assert_int_eq(rsr_find_path_request(map, &init, path), RSR_ERR_BLOCKED);
    ck_assert_int_eq(rsr_path_partial(path), 0);
    r = init;
    r.flags = RSR_REQUEST_NEAREST;
    ck_assert_int_eq(rsr_find_path_request(map, &r, path), RSR_OK);
    ck_assert_int_eq(rsr_path_partial(path), 1);
    /* ... and a later query on the path says 0 again. */
    ck_assert_int_eq(rsr_find_path(map, 0, 0, 1, 1, path), RSR_OK);
    ck_assert_int_eq(rsr_path_partial(path), 0);
    ck_assert_str_eq(rsr_status_string(RSR_ERR_BUDGET), "search budget spent");
    rsr_path_destroy(path);
    rsr_map_destroy(map);
}
END_TEST

static Suite *request_suite(void) {
    Suite *s = suite_create("request");
    TCase *tc = tcase_create("request");
    tcase_set_timeout(tc, 600);
    tcase_add_loop_test(tc, shorthands_are_requests, 0, 4);
    tcase_add_loop_test(tc, combinations_without_shorthand, 0, 4);
    tcase_add_loop_test(tc, batches_of_requests, 0, 4);
    tcase_add_test(tc, the_struct_grows);
    suite_add_tcase(s, tc);
    return s;
}

RSR_CHECK_MAIN(request_suite)
