/* SPDX-License-Identifier: MIT
 * Concurrency: many threads query one preprocessed map at once, each with
 * its own rsr_path, and every answer (status, cost, every cell of the path,
 * the thread-local error message) must equal the single-threaded one. Also
 * rsr_find_paths with several thread counts, several batches at once, and
 * copies made while others query, and a map large enough to be built on
 * two threads. Run under ThreadSanitizer in CI
 * (.ci/steps/40-sanitizers.sh).
 *
 * Usage: test-threads MAP_FILE (meson passes data/maps/arena2.map). */
#define _POSIX_C_SOURCE 200809L

#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "helpers.h"
#include "oracle.h"
#include "rsr.h"

#define THREADS 8
#define NALG 3 /* AUTO, ASTAR, RSR */

static const char *map_file;

/* One reference answer, copied out of the path that produced it. */
typedef struct answer {
    rsr_status status;
    double cost;
    size_t size;
    rsr_point *points;
    char message[160];
} answer;

typedef struct workload {
    const rsr_map *map;
    const rsr_query *queries;
    size_t n;
    const answer *ref[NALG]; /* by algorithm */
} workload;

static void record(const rsr_map *map, const rsr_query *q, rsr_algorithm alg, rsr_path *path,
                   answer *out) {
    out->status = rsr_find_path_with(map, q->sx, q->sy, q->gx, q->gy, alg, path);
    out->cost = rsr_path_cost(path);
    out->size = rsr_path_size(path);
    out->points = NULL;
    if (out->size) {
        out->points = malloc(out->size * sizeof *out->points);
        ck_assert_ptr_nonnull(out->points);
        memcpy(out->points, rsr_path_points(path), out->size * sizeof *out->points);
    }
    snprintf(out->message, sizeof out->message, "%s",
             out->status == RSR_OK ? "" : rsr_last_error());
}

/* Describes how `path` (status st) differs from ref, or returns NULL. No
 * Check assertions here: these run off the main thread. */
static const char *differs(const answer *ref, rsr_status st, const rsr_path *path) {
    if (st != ref->status) return "status differs";
    if (rsr_path_cost(path) != ref->cost) return "cost differs";
    if (rsr_path_size(path) != ref->size) return "path length differs";
    if (ref->size && memcmp(rsr_path_points(path), ref->points, ref->size * sizeof *ref->points))
        return "path cells differ";
    if (st != RSR_OK && strncmp(rsr_last_error(), ref->message, sizeof ref->message - 1))
        return "error message differs";
    return NULL;
}

/* ----------------------------------------------------------- test inputs */

/* Queries between random free cells, plus a few blocked, outside and
 * identical ends so error paths run concurrently too. */
static rsr_query *make_queries(const rsr_map *map, oracle_rng *rng, size_t n) {
    const int w = rsr_map_width(map), h = rsr_map_height(map);
    rsr_query *q = malloc(n * sizeof *q);
    ck_assert_ptr_nonnull(q);
    for (size_t i = 0; i < n; ++i) {
        int32_t c[4];
        for (int k = 0; k < 4; k += 2) {
            int tries = 0;
            do {
                c[k] = oracle_below(rng, w);
                c[k + 1] = oracle_below(rng, h);
            } while (rsr_map_is_blocked(map, c[k], c[k + 1]) && ++tries < 1000);
        }
        q[i] = (rsr_query){c[0], c[1], c[2], c[3]};
        switch (i % 16) {
        case 3: q[i].gx = -1; break;
        case 7: q[i].sx = q[i].gx, q[i].sy = q[i].gy; break;
        case 11: q[i].sy = h + 5; break;
        default: break;
        }
    }
    return q;
}

static void build_reference(workload *wl, answer *storage) {
    rsr_path *path;
    ck_assert_int_eq(rsr_path_create(&path), RSR_OK);
    for (int a = 0; a < NALG; ++a) {
        answer *ref = storage + (size_t)a * wl->n;
        for (size_t i = 0; i < wl->n; ++i)
            record(wl->map, &wl->queries[i], (rsr_algorithm)a, path, &ref[i]);
        wl->ref[a] = ref;
    }
    rsr_path_destroy(path);
}

static void free_reference(workload *wl, answer *storage) {
    for (size_t i = 0; i < NALG * wl->n; ++i) free(storage[i].points);
    free(storage);
}

/* The single-threaded answers themselves are checked against the oracle on
 * a sample, so "identical" also means "right". */
static void check_reference_sample(const workload *wl, size_t samples) {
    const int w = rsr_map_width(wl->map), h = rsr_map_height(wl->map);
    const int eight = rsr_map_neighborhood(wl->map) == RSR_NEIGHBORHOOD_8;
    uint8_t *b = malloc((size_t)w * (size_t)h);
    double *dist = malloc(sizeof(double) * (size_t)w * (size_t)h);
    ck_assert(b && dist);
    for (int i = 0; i < w * h; ++i) b[i] = (uint8_t)rsr_map_is_blocked(wl->map, i % w, i / w);
    for (size_t k = 0; k < samples && k < wl->n; ++k) {
        const size_t i = k * wl->n / samples;
        const rsr_query *q = &wl->queries[i];
        const answer *r = &wl->ref[RSR_ALGORITHM_AUTO][i];
        if (r->status != RSR_OK && r->status != RSR_ERR_NO_PATH) continue;
        oracle_dijkstra(b, w, h, eight, q->sx, q->sy, dist);
        const double best = dist[q->gy * w + q->gx];
        ck_assert_int_eq(r->status, best < 0 ? RSR_ERR_NO_PATH : RSR_OK);
        if (best < 0) continue;
        ck_assert_double_eq_tol(r->cost, best, 1e-6);
        const char *fault = oracle_check_walk(b, w, h, eight, q->sx, q->sy, q->gx, q->gy, r->points,
                                              r->size, r->cost);
        ck_assert_msg(fault == NULL, "query %zu: %s", i, fault);
    }
    free(dist);
    free(b);
}

/* ------------------------------------------------------- query threads */

typedef struct worker {
    pthread_t thread;
    const workload *wl;
    unsigned id;
    int copy_map; /* query a private copy instead of the shared map */
    size_t mismatches;
    char first[200];
} worker;

/* Each thread runs every query, starting at its own offset and cycling the
 * algorithm, so different threads hit the same query with different
 * searches at the same time. */
static void *query_thread(void *arg) {
    worker *wk = arg;
    const workload *wl = wk->wl;
    rsr_path *path = NULL;
    rsr_map *copy = NULL;
    if (rsr_path_create(&path) != RSR_OK ||
        (wk->copy_map && rsr_map_copy(wl->map, &copy) != RSR_OK)) {
        wk->mismatches = 1;
        snprintf(wk->first, sizeof wk->first, "thread %u: setup failed", wk->id);
        rsr_path_destroy(path);
        return NULL;
    }
    const rsr_map *map = copy ? copy : wl->map;
    for (size_t k = 0; k < wl->n; ++k) {
        const size_t i = (k + wk->id * wl->n / THREADS) % wl->n;
        const int a = (int)((i + wk->id) % NALG);
        const rsr_query *q = &wl->queries[i];
        rsr_status st = rsr_find_path_with(map, q->sx, q->sy, q->gx, q->gy, (rsr_algorithm)a, path);
        const char *why = differs(&wl->ref[a][i], st, path);
        if (why && wk->mismatches++ == 0)
            snprintf(wk->first, sizeof wk->first, "thread %u, query %zu, algorithm %d: %s", wk->id,
                     i, a, why);
    }
    rsr_path_destroy(path);
    rsr_map_destroy(copy);
    return NULL;
}

static void run_query_threads(const workload *wl, int with_copies) {
    worker wk[THREADS];
    for (unsigned t = 0; t < THREADS; ++t) {
        wk[t] = (worker){.wl = wl, .id = t, .copy_map = with_copies && t % 3 == 2};
        ck_assert_int_eq(pthread_create(&wk[t].thread, NULL, query_thread, &wk[t]), 0);
    }
    for (unsigned t = 0; t < THREADS; ++t) ck_assert_int_eq(pthread_join(wk[t].thread, NULL), 0);
    for (unsigned t = 0; t < THREADS; ++t)
        ck_assert_msg(wk[t].mismatches == 0, "%zu mismatches, first: %s", wk[t].mismatches,
                      wk[t].first);
}

/* ------------------------------------------------------------- batches */

/* Checks one batch's outputs against the AUTO reference. */
static void check_batch(const workload *wl, rsr_path *const *paths, const double *costs,
                        const rsr_status *statuses, unsigned threads) {
    const answer *ref = wl->ref[RSR_ALGORITHM_AUTO];
    for (size_t i = 0; i < wl->n; ++i) {
        ck_assert_msg(statuses[i] == ref[i].status, "threads %u, query %zu: status %d, expected %d",
                      threads, i, statuses[i], ref[i].status);
        if (costs)
            ck_assert_msg(costs[i] == (ref[i].status == RSR_OK ? ref[i].cost : 0.0),
                          "threads %u, query %zu: cost %.9f, expected %.9f", threads, i, costs[i],
                          ref[i].cost);
        if (paths && paths[i]) {
            ck_assert_msg(rsr_path_size(paths[i]) == ref[i].size, "threads %u, query %zu: size",
                          threads, i);
            if (ref[i].size)
                ck_assert_msg(!memcmp(rsr_path_points(paths[i]), ref[i].points,
                                      ref[i].size * sizeof *ref[i].points),
                              "threads %u, query %zu: cells differ", threads, i);
        }
    }
}

static void run_batches(const workload *wl) {
    static const unsigned counts[] = {1, 2, 3, 8, 0, 64};
    rsr_path **paths = calloc(wl->n, sizeof *paths);
    double *costs = malloc(wl->n * sizeof *costs);
    rsr_status *statuses = malloc(wl->n * sizeof *statuses);
    ck_assert(paths && costs && statuses);
    /* Paths for two queries in three; the rest use the workers' scratch. */
    for (size_t i = 0; i < wl->n; ++i)
        if (i % 3) ck_assert_int_eq(rsr_path_create(&paths[i]), RSR_OK);
    for (size_t c = 0; c < sizeof counts / sizeof counts[0]; ++c) {
        const int full = c % 2 == 0; /* alternate: everything, or statuses only */
        ck_assert_int_eq(rsr_find_paths(wl->map, wl->queries, wl->n, full ? paths : NULL,
                                        full ? costs : NULL, statuses, counts[c]),
                         RSR_OK);
        check_batch(wl, full ? paths : NULL, full ? costs : NULL, statuses, counts[c]);
    }
    /* More threads than queries, and an empty batch. */
    ck_assert_int_eq(rsr_find_paths(wl->map, wl->queries, 1, paths, costs, statuses, 8), RSR_OK);
    ck_assert_int_eq(statuses[0], wl->ref[RSR_ALGORITHM_AUTO][0].status);
    ck_assert_int_eq(rsr_find_paths(wl->map, wl->queries, 0, NULL, NULL, NULL, 4), RSR_OK);
    for (size_t i = 0; i < wl->n; ++i) rsr_path_destroy(paths[i]);
    free(statuses);
    free(costs);
    free(paths);
}

typedef struct batcher {
    pthread_t thread;
    const workload *wl;
    rsr_status result;
    rsr_status *statuses;
    double *costs;
} batcher;

static void *batch_thread(void *arg) {
    batcher *b = arg;
    b->result =
        rsr_find_paths(b->wl->map, b->wl->queries, b->wl->n, NULL, b->costs, b->statuses, 3);
    return NULL;
}

/* Several batches on the same map at once, beside plain query threads. */
static void run_concurrent_batches(const workload *wl) {
    batcher b[3];
    for (int k = 0; k < 3; ++k) {
        b[k] = (batcher){.wl = wl,
                         .statuses = malloc(wl->n * sizeof(rsr_status)),
                         .costs = malloc(wl->n * sizeof(double))};
        ck_assert(b[k].statuses && b[k].costs);
        ck_assert_int_eq(pthread_create(&b[k].thread, NULL, batch_thread, &b[k]), 0);
    }
    run_query_threads(wl, 0);
    for (int k = 0; k < 3; ++k) {
        ck_assert_int_eq(pthread_join(b[k].thread, NULL), 0);
        ck_assert_int_eq(b[k].result, RSR_OK);
        check_batch(wl, NULL, b[k].costs, b[k].statuses, 3);
        free(b[k].statuses);
        free(b[k].costs);
    }
}

/* --------------------------------------------------------------- tests */

static void exercise(const rsr_map *map, uint64_t seed, size_t n, size_t oracle_samples) {
    oracle_rng rng = {seed};
    workload wl = {.map = map, .n = n};
    wl.queries = make_queries(map, &rng, n);
    answer *storage = malloc(NALG * n * sizeof *storage);
    ck_assert_ptr_nonnull(storage);
    build_reference(&wl, storage);
    check_reference_sample(&wl, oracle_samples);
    run_query_threads(&wl, 1);
    run_batches(&wl);
    run_concurrent_batches(&wl);
    free_reference(&wl, storage);
    free((void *)wl.queries);
}

START_TEST(real_map) {
    rsr_map *map;
    for (int nb = 8; nb >= 4; nb -= 4) {
        ck_assert_msg(rsr_map_load(map_file, (rsr_neighborhood)nb, &map) == RSR_OK, "%s: %s",
                      map_file, rsr_last_error());
        ck_assert_int_eq(rsr_preprocess(map), RSR_OK);
        exercise(map, 0x5eed0000u + (uint64_t)nb, scaled_count(400, 16), 8);
        rsr_map_destroy(map);
    }
}
END_TEST

START_TEST(random_maps) {
    oracle_rng rng = {0xc0ffee};
    const int w = 48, h = 40;
    uint8_t *b = malloc((size_t)w * h);
    ck_assert_ptr_nonnull(b);
    for (int kind = 0; kind < ORACLE_KINDS; ++kind) {
        oracle_fill(&rng, kind, w, h, b);
        rsr_map *map;
        const rsr_neighborhood nb = kind % 2 ? RSR_NEIGHBORHOOD_4 : RSR_NEIGHBORHOOD_8;
        ck_assert_int_eq(rsr_map_create(w, h, b, nb, &map), RSR_OK);
        /* Odd kinds run with the optional reductions off. */
        if (kind % 2) {
            ck_assert_int_eq(rsr_map_set_option(map, RSR_OPTION_PERIMETER_REDUCTION, 0), RSR_OK);
            ck_assert_int_eq(rsr_map_set_option(map, RSR_OPTION_MERGE_RECTANGLES, 0), RSR_OK);
        }
        ck_assert_int_eq(rsr_preprocess(map), RSR_OK);
        exercise(map, 100u + (uint64_t)kind, scaled_count(120, 16), 16);
        rsr_map_destroy(map);
    }
    free(b);
}
END_TEST

/* A map large enough for rsr_preprocess to build on two threads
 * (RSR_OPTION_PARALLEL_PREPROCESS, from 2^20 cells): under ThreadSanitizer
 * this is the check that the run ends and the decomposition share nothing
 * they write; then the same queries as above. */
START_TEST(two_thread_build) {
    enum { W = 1030, H = 1030 };
    oracle_rng rng = {0xb1d};
    uint8_t *b = malloc((size_t)W * H);
    ck_assert_ptr_nonnull(b);
    oracle_fill(&rng, ORACLE_ROOMS, W, H, b);
    rsr_map *map;
    ck_assert_int_eq(rsr_map_create(W, H, b, RSR_NEIGHBORHOOD_8, &map), RSR_OK);
    ck_assert_int_eq(rsr_preprocess(map), RSR_OK);
    exercise(map, 0xb1du, scaled_count(8, 16), 1);
    rsr_map_destroy(map);
    free(b);
}
END_TEST

static Suite *threads_suite(void) {
    Suite *s = suite_create("threads");
    TCase *tc = tcase_create("concurrent queries");
    tcase_set_timeout(tc, 600);
    tcase_add_test(tc, real_map);
    tcase_add_test(tc, random_maps);
    tcase_add_test(tc, two_thread_build);
    suite_add_tcase(s, tc);
    return s;
}

int main(int argc, char **argv) {
    if (argc != 2) {
        fprintf(stderr, "usage: %s MAP_FILE\n", argv[0]);
        return EXIT_FAILURE;
    }
    map_file = argv[1];
    SRunner *sr = srunner_create(threads_suite());
    srunner_run_all(sr, CK_ENV);
    const int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
