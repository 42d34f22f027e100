/* SPDX-License-Identifier: MIT
 * Agents of several sizes: every answer of rsr_find_path_sized for sizes
 * 1..4 (and 8 on some maps), both neighbourhoods, plain and preprocessed,
 * before and after random updates and in copies, against a Dijkstra on the
 * inflated grid that this file builds itself, cell by cell, from the
 * definition in rsr.h: anchor (x, y) is usable by size k when the k x k
 * square with top-left cell (x, y) lies inside the map and is free. Every
 * returned path is walked on that inflated grid. Also the errors. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "helpers.h"
#include "oracle.h"
#include "rsr.h"

/* The definition, written out: one loop per anchor, no cleverness. */
static void inflate(const uint8_t *raw, int w, int h, int k, uint8_t *out) {
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            int usable = x + k <= w && y + k <= h;
            for (int j = 0; usable && j < k; ++j)
                for (int i = 0; usable && i < k; ++i)
                    if (raw[(y + j) * w + (x + i)]) usable = 0;
            out[y * w + x] = (uint8_t)!usable;
        }
}

/* Open ground with a few random blocks: room for large agents. */
static void fill_blocks(oracle_rng *rng, int w, int h, uint8_t *b) {
    memset(b, 0, (size_t)(w * h));
    int blocks = 2 + oracle_below(rng, (w * h) / 40 + 1);
    for (int n = 0; n < blocks; ++n) {
        int bw = 1 + oracle_below(rng, 4), bh = 1 + oracle_below(rng, 4);
        int x0 = oracle_below(rng, w), y0 = oracle_below(rng, h);
        for (int y = y0; y < y0 + bh && y < h; ++y)
            for (int x = x0; x < x0 + bw && x < w; ++x) b[y * w + x] = 1;
    }
}

/* Map kinds for this file: the oracle's, plus blocks (index ORACLE_KINDS). */
#define KINDS (ORACLE_KINDS + 1)

static void fill(oracle_rng *rng, int kind, int w, int h, uint8_t *b) {
    if (kind == ORACLE_KINDS) fill_blocks(rng, w, h, b);
    else oracle_fill(rng, kind, w, h, b);
}

typedef struct world {
    int w, h, eight;
    uint8_t *raw, *inflated;
    double *dist;
    rsr_path *path;
} world;

/* Every (start, goal) pair from a few sampled starts, for size k, checked
 * against the Dijkstra on the inflated grid. */
static void check_size(const world *wd, const rsr_map *map, int k, oracle_rng *rng,
                       const char *what) {
    const int w = wd->w, h = wd->h;
    inflate(wd->raw, w, h, k, wd->inflated);
    const int starts = 4;
    for (int n = 0; n < starts; ++n) {
        int s = oracle_below(rng, w * h);
        /* Prefer a usable start: most of the work is on paths. */
        for (int tries = 0; tries < 20 && wd->inflated[s]; ++tries) s = oracle_below(rng, w * h);
        const int sx = s % w, sy = s / w;
        oracle_dijkstra(wd->inflated, w, h, wd->eight, sx, sy, wd->dist);
        for (int g = 0; g < w * h; ++g) {
            const int gx = g % w, gy = g / w;
            rsr_status st = rsr_find_path_sized(map, sx, sy, gx, gy, k, wd->path);
            if (wd->inflated[s] || wd->inflated[g]) {
                /* Size 1 answers as rsr_find_path ("is blocked"); larger ones
                 * name the square. */
                RSR_REQUIRE(st == RSR_ERR_BLOCKED &&
                                strstr(rsr_last_error(), k == 1 ? "blocked" : "square"),
                            "%s k=%d (%d,%d)->(%d,%d): unusable end gave %d (%s)", what, k, sx, sy,
                            gx, gy, st, rsr_last_error());
                RSR_REQUIRE(rsr_path_size(wd->path) == 0, "%s: path after failure", what);
                continue;
            }
            if (wd->dist[g] < 0) {
                RSR_REQUIRE(st == RSR_ERR_NO_PATH, "%s k=%d (%d,%d)->(%d,%d): want no path, got %d",
                            what, k, sx, sy, gx, gy, st);
                continue;
            }
            RSR_REQUIRE(st == RSR_OK, "%s k=%d (%d,%d)->(%d,%d): status %d (%s)", what, k, sx, sy,
                        gx, gy, st, rsr_last_error());
            const double cost = rsr_path_cost(wd->path);
            RSR_REQUIRE(cost < wd->dist[g] + 1e-6 && cost > wd->dist[g] - 1e-6,
                        "%s k=%d (%d,%d)->(%d,%d): cost %.6f, Dijkstra %.6f", what, k, sx, sy, gx,
                        gy, cost, wd->dist[g]);
            const char *fault =
                oracle_check_walk(wd->inflated, w, h, wd->eight, sx, sy, gx, gy,
                                  rsr_path_points(wd->path), rsr_path_size(wd->path), cost);
            RSR_REQUIRE(!fault, "%s k=%d (%d,%d)->(%d,%d): %s", what, k, sx, sy, gx, gy, fault);
        }
    }
}

/* Sizes 1..4, and 8 when with8. */
static void check_sizes(const world *wd, const rsr_map *map, int with8, oracle_rng *rng,
                        const char *what) {
    for (int k = 1; k <= 4; ++k) check_size(wd, map, k, rng, what);
    if (with8) check_size(wd, map, 8, rng, what);
}

/* A random block update, applied to the map and to the test's copy. */
static void random_update(world *wd, rsr_map *map, oracle_rng *rng) {
    if (oracle_below(rng, 3)) {
        const int x = oracle_below(rng, wd->w), y = oracle_below(rng, wd->h);
        const int v = oracle_below(rng, 2);
        ck_assert_int_eq(rsr_update_cell(map, x, y, v), RSR_OK);
        wd->raw[y * wd->w + x] = (uint8_t)v;
        return;
    }
    const int rw = 1 + oracle_below(rng, 5), rh = 1 + oracle_below(rng, 5);
    const int x = oracle_below(rng, wd->w - rw + 1), y = oracle_below(rng, wd->h - rh + 1);
    uint8_t bytes[25];
    const int density = oracle_below(rng, 100);
    for (int i = 0; i < rw * rh; ++i) bytes[i] = oracle_below(rng, 100) < density;
    ck_assert_int_eq(rsr_update_region(map, x, y, rw, rh, bytes), RSR_OK);
    for (int j = 0; j < rh; ++j)
        for (int i = 0; i < rw; ++i) wd->raw[(y + j) * wd->w + (x + i)] = bytes[j * rw + i];
}

/* _i = kind * 4 + neighbourhood * 2 + preprocessed. */
START_TEST(sizes_match_inflated_dijkstra) {
    const int kind = _i / 4, eight = (_i / 2) % 2, preprocessed = _i % 2;
    const int rounds = (int)(6 * test_scale()) + 1;
    oracle_rng rng = {0x5eedULL + (uint64_t)_i * 7919};
    for (int round = 0; round < rounds; ++round) {
        world wd;
        wd.w = 12 + oracle_below(&rng, 20);
        wd.h = 10 + oracle_below(&rng, 16);
        wd.eight = eight;
        const size_t n = (size_t)(wd.w * wd.h);
        wd.raw = malloc(n);
        wd.inflated = malloc(n);
        wd.dist = malloc(n * sizeof(double));
        wd.path = must_create_path();
        fill(&rng, kind, wd.w, wd.h, wd.raw);
        /* Size 8 on the block maps, where large agents have room. */
        const int with8 = kind == ORACLE_KINDS || kind == ORACLE_OPEN;
        char what[96];
        snprintf(what, sizeof what, "kind %d, %dx%d, %s, %s, round %d", kind, wd.w, wd.h,
                 eight ? "8" : "4", preprocessed ? "RSR" : "A*", round);

        rsr_map *map =
            must_create_map(wd.w, wd.h, wd.raw, eight ? RSR_NEIGHBORHOOD_8 : RSR_NEIGHBORHOOD_4, 0);
        /* Both orders: sizes enabled before preprocessing, and after. */
        const int early = round % 2;
        if (preprocessed && !early) ck_assert_int_eq(rsr_preprocess(map), RSR_OK);
        for (int k = 2; k <= 4; ++k) ck_assert_int_eq(rsr_map_enable_agent_size(map, k), RSR_OK);
        if (with8) ck_assert_int_eq(rsr_map_enable_agent_size(map, 8), RSR_OK);
        if (preprocessed && early) ck_assert_int_eq(rsr_preprocess(map), RSR_OK);
        ck_assert_int_eq(rsr_map_is_preprocessed(map), preprocessed);
        check_sizes(&wd, map, with8, &rng, what);

        for (int u = 0; u < 30; ++u) random_update(&wd, map, &rng);
        check_sizes(&wd, map, with8, &rng, what);

        /* A copy carries the sizes and stays apart from the original. */
        rsr_map *copy;
        ck_assert_int_eq(rsr_map_copy(map, &copy), RSR_OK);
        uint8_t *saved = malloc(n);
        memcpy(saved, wd.raw, n);
        for (int u = 0; u < 10; ++u) random_update(&wd, map, &rng);
        check_sizes(&wd, map, 0, &rng, what);
        memcpy(wd.raw, saved, n);
        check_sizes(&wd, copy, with8, &rng, what);

        /* After updates rsr_preprocess rebuilds every size from scratch. */
        if (preprocessed) {
            for (int u = 0; u < 10; ++u) random_update(&wd, copy, &rng);
            ck_assert_int_eq(rsr_preprocess(copy), RSR_OK);
            check_sizes(&wd, copy, 0, &rng, what);
        }
        free(saved);
        rsr_map_destroy(copy);
        rsr_map_destroy(map);
        rsr_path_destroy(wd.path);
        free(wd.dist);
        free(wd.inflated);
        free(wd.raw);
    }
}
END_TEST

/* The decomposition options rebuild every size's structures. */
START_TEST(options_carry_to_every_size) {
    oracle_rng rng = {77};
    world wd = {28, 22, _i, NULL, NULL, NULL, NULL};
    const size_t n = (size_t)(wd.w * wd.h);
    wd.raw = malloc(n);
    wd.inflated = malloc(n);
    wd.dist = malloc(n * sizeof(double));
    wd.path = must_create_path();
    fill_blocks(&rng, wd.w, wd.h, wd.raw);
    rsr_map *map =
        must_create_map(wd.w, wd.h, wd.raw, _i ? RSR_NEIGHBORHOOD_8 : RSR_NEIGHBORHOOD_4, 0);
    ck_assert_int_eq(rsr_preprocess(map), RSR_OK);
    for (int k = 2; k <= 4; ++k) ck_assert_int_eq(rsr_map_enable_agent_size(map, k), RSR_OK);
    const rsr_option keys[] = {RSR_OPTION_PERIMETER_REDUCTION, RSR_OPTION_MERGE_RECTANGLES,
                               RSR_OPTION_ONLINE_PRUNING};
    for (size_t i = 0; i < 3; ++i) {
        ck_assert_int_eq(rsr_map_set_option(map, keys[i], 0), RSR_OK);
        check_sizes(&wd, map, 0, &rng, "option off");
        for (int u = 0; u < 10; ++u) random_update(&wd, map, &rng);
        check_sizes(&wd, map, 0, &rng, "option off, updated");
    }
    rsr_map_destroy(map);
    rsr_path_destroy(wd.path);
    free(wd.dist);
    free(wd.inflated);
    free(wd.raw);
}
END_TEST

static rsr_map *small_map(void) {
    /* 6 x 5, one blocked cell at (3, 1). */
    uint8_t b[30] = {0};
    b[1 * 6 + 3] = 1;
    rsr_map *map = must_create_map(6, 5, b, RSR_NEIGHBORHOOD_8, 0);
    return map;
}

START_TEST(errors_say_why) {
    rsr_map *map = small_map();
    rsr_path *path = must_create_path();
    /* Sizes out of range, wherever a size is taken. */
    const int bad[] = {0, -1, RSR_MAX_AGENT_SIZE + 1, 1000};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; ++i) {
        ck_assert_int_eq(rsr_find_path_sized(map, 0, 0, 1, 1, bad[i], path),
                         RSR_ERR_INVALID_ARGUMENT);
        ck_assert_ptr_nonnull(strstr(rsr_last_error(), "agent size"));
        ck_assert_int_eq(rsr_map_enable_agent_size(map, bad[i]), RSR_ERR_INVALID_ARGUMENT);
        ck_assert_int_eq(rsr_map_disable_agent_size(map, bad[i]), RSR_ERR_INVALID_ARGUMENT);
        ck_assert_int_eq(rsr_map_agent_size_enabled(map, bad[i]), 0);
        ck_assert_int_eq(rsr_map_agent_fits(map, 0, 0, bad[i]), 0);
    }
    ck_assert_int_eq(rsr_map_disable_agent_size(map, 1), RSR_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(rsr_map_enable_agent_size(NULL, 2), RSR_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(rsr_map_disable_agent_size(NULL, 2), RSR_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(rsr_find_path_sized(NULL, 0, 0, 1, 1, 1, path), RSR_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(rsr_find_path_sized(map, 0, 0, 1, 1, 1, NULL), RSR_ERR_INVALID_ARGUMENT);

    /* Size 1 is always there and is rsr_find_path. */
    ck_assert_int_eq(rsr_map_agent_size_enabled(map, 1), 1);
    ck_assert_int_eq(rsr_find_path_sized(map, 0, 0, 5, 4, 1, path), RSR_OK);
    const double one = rsr_path_cost(path);
    ck_assert_int_eq(rsr_find_path(map, 0, 0, 5, 4, path), RSR_OK);
    ck_assert_double_eq_tol(rsr_path_cost(path), one, 1e-9);

    /* A size not enabled. */
    ck_assert_int_eq(rsr_map_agent_size_enabled(map, 2), 0);
    ck_assert_int_eq(rsr_find_path_sized(map, 0, 0, 1, 1, 2, path), RSR_ERR_INVALID_ARGUMENT);
    ck_assert_ptr_nonnull(strstr(rsr_last_error(), "not enabled"));
    ck_assert_uint_eq(rsr_path_size(path), 0);

    ck_assert_int_eq(rsr_map_enable_agent_size(map, 2), RSR_OK);
    ck_assert_int_eq(rsr_map_enable_agent_size(map, 2), RSR_OK); /* again: nothing */
    ck_assert_int_eq(rsr_map_enable_agent_size(map, 1), RSR_OK);
    ck_assert_int_eq(rsr_map_agent_size_enabled(map, 2), 1);
    /* Anchor outside the map. */
    ck_assert_int_eq(rsr_find_path_sized(map, -1, 0, 1, 1, 2, path), RSR_ERR_OUT_OF_BOUNDS);
    ck_assert_int_eq(rsr_find_path_sized(map, 0, 0, 6, 0, 2, path), RSR_ERR_OUT_OF_BOUNDS);
    /* The square leaves the map: anchor (5, 0) covers column 6. */
    ck_assert_int_eq(rsr_find_path_sized(map, 5, 0, 0, 0, 2, path), RSR_ERR_BLOCKED);
    ck_assert_ptr_nonnull(strstr(rsr_last_error(), "start (5, 0)"));
    ck_assert_ptr_nonnull(strstr(rsr_last_error(), "leaves the 6x5 map"));
    ck_assert_int_eq(rsr_find_path_sized(map, 0, 0, 0, 4, 2, path), RSR_ERR_BLOCKED);
    ck_assert_ptr_nonnull(strstr(rsr_last_error(), "goal (0, 4)"));
    /* The square covers the blocked cell (3, 1). */
    ck_assert_int_eq(rsr_find_path_sized(map, 0, 0, 2, 0, 2, path), RSR_ERR_BLOCKED);
    ck_assert_ptr_nonnull(strstr(rsr_last_error(), "covers blocked cell (3, 1)"));
    ck_assert_int_eq(rsr_map_agent_fits(map, 2, 0, 2), 0);
    ck_assert_int_eq(rsr_map_agent_fits(map, 4, 0, 2), 1);
    ck_assert_int_eq(rsr_map_agent_fits(map, 5, 0, 2), 0);
    ck_assert_int_eq(rsr_map_agent_fits(map, -1, 0, 1), 0);
    ck_assert_int_eq(rsr_map_agent_fits(NULL, 0, 0, 1), 0);
    /* Around the block: (0, 0) to (4, 0) for a 2x2 agent goes below it. */
    ck_assert_int_eq(rsr_find_path_sized(map, 0, 0, 4, 0, 2, path), RSR_OK);
    ck_assert_int_eq(rsr_map_disable_agent_size(map, 2), RSR_OK);
    ck_assert_int_eq(rsr_map_disable_agent_size(map, 2), RSR_OK); /* not enabled: nothing */
    ck_assert_int_eq(rsr_find_path_sized(map, 0, 0, 4, 0, 2, path), RSR_ERR_INVALID_ARGUMENT);
    rsr_path_destroy(path);
    rsr_map_destroy(map);
}
END_TEST

static uint64_t memory(const rsr_map *map) {
    const uint64_t v = must_get_stat(map, RSR_MAP_STAT_MEMORY_BYTES);
    return v;
}

START_TEST(memory_counts_views) {
    rsr_map *map = must_create_map(64, 64, NULL, RSR_NEIGHBORHOOD_8, 0);
    ck_assert_int_eq(rsr_preprocess(map), RSR_OK);
    const uint64_t alone = memory(map);
    ck_assert_int_eq(rsr_map_enable_agent_size(map, 3), RSR_OK);
    const uint64_t with3 = memory(map);
    /* At least the view's grid: one byte per padded cell. */
    ck_assert_uint_ge(with3, alone + 64 * 64);
    ck_assert_int_eq(rsr_map_disable_agent_size(map, 3), RSR_OK);
    ck_assert_uint_lt(memory(map), with3);
    rsr_map_destroy(map);
}
END_TEST

static Suite *agents_suite(void) {
    Suite *s = suite_create("agents");
    TCase *tc = tcase_create("agents");
    tcase_set_timeout(tc, 600);
    tcase_add_loop_test(tc, sizes_match_inflated_dijkstra, 0, KINDS * 4);
    tcase_add_loop_test(tc, options_carry_to_every_size, 0, 2);
    tcase_add_test(tc, errors_say_why);
    tcase_add_test(tc, memory_counts_views);
    suite_add_tcase(s, tc);
    return s;
}

RSR_CHECK_MAIN(agents_suite)
