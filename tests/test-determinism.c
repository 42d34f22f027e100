/* SPDX-License-Identifier: MIT
 * The same cells and the same calls give the same default search and the
 * same paths, whatever the machine's load and however rsr_map_maintain's
 * work is spread over its calls: each map is preprocessed twice, the second
 * time with threads spinning on every core beside it, and the two compared
 * (RSR_MAP_STAT_DEFAULT_ALGORITHM, RSR_MAP_STAT_LANDMARKS and the cells of
 * every path RSR_ALGORITHM_AUTO answers); and after the same changes, one
 * copy maintained in one unbounded call and another in many small ones
 * (no time, then 20 us growing to 50 ms) must end the same. Generated maps always; some
 * Moving AI maps when $RSR_SHARED_DATA/movingai exists (skipped with a
 * message otherwise). */
#define _POSIX_C_SOURCE 200809L
#include <pthread.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "helpers.h"
#include "oracle.h"
#include "rsr.h"

enum { kQueries = 200, kBusyThreads = 3 };

/* What a map answers: its default, its landmarks, and a hash of each
 * query's path (status and cells). */
typedef struct answers {
    uint64_t algorithm, landmarks;
    uint64_t path[kQueries];
} answers;

static uint64_t mix(uint64_t h, uint64_t v) { return (h ^ v) * 1099511628211u; }

static void answer(const rsr_map *map, answers *out) {
    ck_assert_int_eq(rsr_map_get_stat(map, RSR_MAP_STAT_DEFAULT_ALGORITHM, &out->algorithm),
                     RSR_OK);
    ck_assert_int_eq(rsr_map_get_stat(map, RSR_MAP_STAT_LANDMARKS, &out->landmarks), RSR_OK);
    const int32_t w = rsr_map_width(map), h = rsr_map_height(map);
    rsr_path *path = NULL;
    ck_assert_int_eq(rsr_path_create(&path), RSR_OK);
    oracle_rng rng = {77};
    for (int q = 0; q < kQueries; ++q) {
        /* Free, connected pairs mostly: a few tries a query. */
        rsr_status st = RSR_ERR_BLOCKED;
        for (int t = 0; t < 32 && st != RSR_OK; ++t) {
            const int32_t sx = oracle_below(&rng, w), sy = oracle_below(&rng, h);
            const int32_t gx = oracle_below(&rng, w), gy = oracle_below(&rng, h);
            st = rsr_find_path(map, sx, sy, gx, gy, path);
        }
        uint64_t hash = mix(1469598103934665603u, (uint64_t)(int64_t)st);
        const rsr_point *p = rsr_path_points(path);
        for (size_t i = 0; i < rsr_path_size(path); ++i)
            hash = mix(mix(hash, (uint64_t)(uint32_t)p[i].x), (uint64_t)(uint32_t)p[i].y);
        out->path[q] = hash;
    }
    rsr_path_destroy(path);
}

static void same_answers(const answers *a, const answers *b, const char *what) {
    ck_assert_msg(a->algorithm == b->algorithm, "%s: default %llu, then %llu", what,
                  (unsigned long long)a->algorithm, (unsigned long long)b->algorithm);
    ck_assert_msg(a->landmarks == b->landmarks, "%s: %llu landmarks, then %llu", what,
                  (unsigned long long)a->landmarks, (unsigned long long)b->landmarks);
    for (int q = 0; q < kQueries; ++q)
        ck_assert_msg(a->path[q] == b->path[q], "%s: query %d answered another path", what, q);
}

/* Threads spinning on the CPU while they run. */
static int busy_stop;
static void *spin(void *arg) {
    volatile uint64_t x = (uint64_t)(uintptr_t)arg;
    while (!__atomic_load_n(&busy_stop, __ATOMIC_RELAXED)) x = x * 3 + 1;
    return NULL;
}
typedef struct busy {
    pthread_t threads[kBusyThreads];
} busy;
static void busy_start(busy *b) {
    __atomic_store_n(&busy_stop, 0, __ATOMIC_RELAXED);
    for (int i = 0; i < kBusyThreads; ++i)
        ck_assert_int_eq(pthread_create(&b->threads[i], NULL, spin, (void *)(uintptr_t)i), 0);
}
static void busy_end(busy *b) {
    __atomic_store_n(&busy_stop, 1, __ATOMIC_RELAXED);
    for (int i = 0; i < kBusyThreads; ++i) pthread_join(b->threads[i], NULL);
}

/* Preprocesses a quietly and b beside busy threads; both must answer alike. */
static void preprocess_twice(rsr_map *a, rsr_map *b, const char *what) {
    answers *x = malloc(sizeof *x), *y = malloc(sizeof *y);
    ck_assert_ptr_nonnull(x);
    ck_assert_ptr_nonnull(y);
    ck_assert_int_eq(rsr_preprocess(a), RSR_OK);
    busy threads;
    busy_start(&threads);
    const rsr_status st = rsr_preprocess(b);
    busy_end(&threads);
    ck_assert_int_eq(st, RSR_OK);
    answer(a, x);
    answer(b, y);
    same_answers(x, y, what);
    free(x);
    free(y);
}

static rsr_map *generated(int kind, int w, int h, int eight, uint64_t seed, uint8_t *cells) {
    oracle_rng rng = {seed};
    oracle_fill(&rng, kind, w, h, cells);
    rsr_map *map = NULL;
    ck_assert_int_eq(
        rsr_map_create(w, h, cells, eight ? RSR_NEIGHBORHOOD_8 : RSR_NEIGHBORHOOD_4, &map), RSR_OK);
    return map;
}

START_TEST(generated_maps_under_load) {
    const int w = 160, h = 120;
    uint8_t *cells = malloc((size_t)w * h);
    ck_assert_ptr_nonnull(cells);
    for (int kind = 0; kind < ORACLE_KINDS; ++kind)
        for (int eight = 0; eight <= 1; ++eight) {
            char what[64];
            snprintf(what, sizeof what, "kind %d, %d-connected", kind, eight ? 8 : 4);
            rsr_map *a = generated(kind, w, h, eight, 1000u + (uint64_t)kind, cells);
            rsr_map *b = generated(kind, w, h, eight, 1000u + (uint64_t)kind, cells);
            preprocess_twice(a, b, what);
            rsr_map_destroy(a);
            rsr_map_destroy(b);
        }
    free(cells);
}
END_TEST

/* $RSR_SHARED_DATA/movingai, or NULL with a message. */
static const char *movingai(char *buf, size_t size) {
    const char *shared = getenv("RSR_SHARED_DATA");
    struct stat st;
    if (shared) snprintf(buf, size, "%s/movingai", shared);
    if (!shared || stat(buf, &st) != 0) {
        printf("no $RSR_SHARED_DATA/movingai: skipping the Moving AI maps\n");
        return NULL;
    }
    return buf;
}

static const char *const kMovingAiMaps[] = {
    "dao/maps/arena2.map",        "dao/maps/lak505d.map",           "dao/maps/ost100d.map",
    "dao/maps/brc202d.map",       "bg512/maps/AR0011SR.map",        "rooms/maps/16room_000.map",
    "mazes/maps/maze512-4-0.map", "random/maps/random512-20-0.map",
};

START_TEST(movingai_maps_under_load) {
    char dir[4096], path[8192];
    if (!movingai(dir, sizeof dir)) return;
    for (size_t i = 0; i < sizeof kMovingAiMaps / sizeof kMovingAiMaps[0]; ++i)
        for (int eight = 0; eight <= 1; ++eight) {
            snprintf(path, sizeof path, "%s/%s", dir, kMovingAiMaps[i]);
            const rsr_neighborhood nb = eight ? RSR_NEIGHBORHOOD_8 : RSR_NEIGHBORHOOD_4;
            rsr_map *a = NULL, *b = NULL;
            ck_assert_msg(rsr_map_load(path, nb, &a) == RSR_OK, "%s: %s", path, rsr_last_error());
            ck_assert_int_eq(rsr_map_load(path, nb, &b), RSR_OK);
            char what[256];
            snprintf(what, sizeof what, "%s, %d-connected", kMovingAiMaps[i], eight ? 8 : 4);
            preprocess_twice(a, b, what);
            rsr_map_destroy(a);
            rsr_map_destroy(b);
        }
}
END_TEST

/* The same toggles on a and b (seeded alike), then a maintained in one
 * call and b in many small ones beside busy threads: the same end. Every
 * other call of b's has no time at all, the others 20 us, growing by 2% a
 * call up to 50 ms: a step that cannot be cut short (a landmark's
 * Dijkstra, the block tree) is taken once a call covers it, and the probes
 * after it are spread over the calls then (a probe run under way holds
 * its scratch, which RSR_MAP_STAT_MEMORY_BYTES shows: *spread counts the
 * calls that ended with one under way). */
static void maintain_both_ways(rsr_map *a, rsr_map *b, uint64_t seed, const char *what,
                               long *spread) {
    const int32_t w = rsr_map_width(a), h = rsr_map_height(a);
    uint8_t *ca = malloc((size_t)w * (size_t)h), *cb = malloc((size_t)w * (size_t)h);
    ck_assert_ptr_nonnull(ca);
    ck_assert_ptr_nonnull(cb);
    /* The toggles' own view of the cells: read them off the maps. */
    for (int32_t y = 0; y < h; ++y)
        for (int32_t x = 0; x < w; ++x) {
            const uint8_t blocked = (uint8_t)(rsr_map_is_blocked(a, x, y) != 0);
            ca[(size_t)y * (size_t)w + (size_t)x] = cb[(size_t)y * (size_t)w + (size_t)x] = blocked;
        }
    ck_assert_int_eq(rsr_preprocess(a), RSR_OK);
    ck_assert_int_eq(rsr_preprocess(b), RSR_OK);
    oracle_rng ra = {seed}, rb = {seed};
    ck_assert_int_eq(oracle_toggle_cells(&ra, a, w, h, 300, ca), RSR_OK);
    ck_assert_int_eq(oracle_toggle_cells(&rb, b, w, h, 300, cb), RSR_OK);
    ck_assert_int_eq(rsr_map_maintain(a, UINT64_MAX), RSR_OK);
    uint64_t done_bytes = 0, *bytes = malloc(20000 * sizeof *bytes);
    ck_assert_ptr_nonnull(bytes);
    busy threads;
    busy_start(&threads);
    rsr_status st = RSR_IN_PROGRESS;
    long calls = 0;
    double budget = 20000;
    for (; st == RSR_IN_PROGRESS && calls < 20000; ++calls) {
        st = rsr_map_maintain(b, calls % 2 ? (uint64_t)budget : 0);
        if (calls % 2) budget = budget * 1.02 < 5e7 ? budget * 1.02 : 5e7;
        ck_assert_int_eq(rsr_map_get_stat(b, RSR_MAP_STAT_MEMORY_BYTES, &bytes[calls]), RSR_OK);
    }
    busy_end(&threads);
    ck_assert_msg(st == RSR_OK, "%s: maintenance not done after %ld calls (%d)", what, calls, st);
    ck_assert_int_eq(rsr_map_get_stat(b, RSR_MAP_STAT_MEMORY_BYTES, &done_bytes), RSR_OK);
    for (long c = 0; c + 1 < calls; ++c) *spread += bytes[c] > done_bytes;
    free(bytes);
    answers *x = malloc(sizeof *x), *y = malloc(sizeof *y);
    ck_assert_ptr_nonnull(x);
    ck_assert_ptr_nonnull(y);
    answer(a, x);
    answer(b, y);
    same_answers(x, y, what);
    free(x);
    free(y);
    free(ca);
    free(cb);
}

START_TEST(maintain_in_small_steps) {
    const int w = 128, h = 96;
    long spread = 0;
    uint8_t *cells = malloc((size_t)w * h);
    ck_assert_ptr_nonnull(cells);
    for (int kind = 0; kind < ORACLE_KINDS; ++kind)
        for (int eight = 0; eight <= 1; ++eight) {
            char what[96];
            snprintf(what, sizeof what, "maintained: kind %d, %d-connected", kind, eight ? 8 : 4);
            rsr_map *a = generated(kind, w, h, eight, 2000u + (uint64_t)kind, cells);
            rsr_map *b = generated(kind, w, h, eight, 2000u + (uint64_t)kind, cells);
            maintain_both_ways(a, b, 31u + (uint64_t)kind, what, &spread);
            rsr_map_destroy(a);
            rsr_map_destroy(b);
        }
    free(cells);
    printf("maintenance: a probe run under way at the end of %ld calls\n", spread);
    ck_assert_msg(spread > 0, "the probes were never spread over calls");
}
END_TEST

START_TEST(maintain_movingai_in_small_steps) {
    char dir[4096], path[8192];
    if (!movingai(dir, sizeof dir)) return;
    static const char *const maps[] = {"dao/maps/arena2.map", "dao/maps/lak505d.map"};
    long spread = 0;
    for (size_t i = 0; i < sizeof maps / sizeof maps[0]; ++i) {
        snprintf(path, sizeof path, "%s/%s", dir, maps[i]);
        rsr_map *a = NULL, *b = NULL;
        ck_assert_msg(rsr_map_load(path, RSR_NEIGHBORHOOD_8, &a) == RSR_OK, "%s: %s", path,
                      rsr_last_error());
        ck_assert_int_eq(rsr_map_load(path, RSR_NEIGHBORHOOD_8, &b), RSR_OK);
        char what[256];
        snprintf(what, sizeof what, "maintained: %s", maps[i]);
        maintain_both_ways(a, b, 57u + i, what, &spread);
        rsr_map_destroy(a);
        rsr_map_destroy(b);
    }
    printf("maintenance (Moving AI): a probe run under way at the end of %ld calls\n", spread);
}
END_TEST

static Suite *determinism_suite(void) {
    Suite *s = suite_create("determinism");
    TCase *tc = tcase_create("determinism");
    tcase_set_timeout(tc, 600);
    tcase_add_test(tc, generated_maps_under_load);
    tcase_add_test(tc, movingai_maps_under_load);
    tcase_add_test(tc, maintain_in_small_steps);
    tcase_add_test(tc, maintain_movingai_in_small_steps);
    suite_add_tcase(s, tc);
    return s;
}

RSR_CHECK_MAIN(determinism_suite)
