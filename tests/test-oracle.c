/* SPDX-License-Identifier: MIT
 * Optimality, exhaustively: on thousands of small random maps of every kind,
 * both neighbourhoods, every query between two free cells is answered by
 * A*, by RSR under all four variants (perimeter reduction and online
 * pruning on and off, with and without rectangle merging), by jump point
 * search and by the wavefront search (4-connected; JPS on 8), and compared
 * with an independent Dijkstra. Every returned path is walked. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "helpers.h"
#include "oracle.h"
#include "rsr.h"

typedef struct variant {
    const char *name;
    int preprocess, perimeter_reduction, online_pruning, merge;
    rsr_algorithm algorithm;
} variant;

static const variant variants[] = {
    {"A*", 0, 0, 0, 0, RSR_ALGORITHM_ASTAR},
    {"4ERR", 1, 0, 0, 1, RSR_ALGORITHM_RSR},
    {"4ERR+PR", 1, 1, 0, 1, RSR_ALGORITHM_RSR},
    {"4ERR+OP", 1, 0, 1, 1, RSR_ALGORITHM_RSR},
    {"RSR", 1, 1, 1, 1, RSR_ALGORITHM_RSR},
    {"RSR-nomerge", 1, 1, 1, 0, RSR_ALGORITHM_RSR},
    {"JPS", 0, 0, 0, 0, RSR_ALGORITHM_JPS},
    {"JPS+", 1, 1, 1, 1, RSR_ALGORITHM_JPS_PLUS},
    {"JPS pruned", 1, 1, 1, 1, RSR_ALGORITHM_JPS_PRUNED},
    {"JPS with landmarks", 1, 1, 1, 1, RSR_ALGORITHM_JPS_LANDMARKS},
    {"wavefront", 0, 0, 0, 0, RSR_ALGORITHM_WAVEFRONT},
    {"default (preprocessed)", 1, 1, 1, 1, RSR_ALGORITHM_AUTO},
    {"default (plain)", 0, 0, 0, 0, RSR_ALGORITHM_AUTO},
};
#define NVARIANTS (sizeof variants / sizeof variants[0])

static void check_all_pairs(const uint8_t *b, int w, int h, int eight, const char *what) {
    rsr_map *maps[NVARIANTS];
    for (size_t v = 0; v < NVARIANTS; ++v) {
        maps[v] = must_create_map(w, h, b, eight ? RSR_NEIGHBORHOOD_8 : RSR_NEIGHBORHOOD_4, 0);
        ck_assert_int_eq(rsr_map_set_option(maps[v], RSR_OPTION_PERIMETER_REDUCTION,
                                            variants[v].perimeter_reduction),
                         RSR_OK);
        ck_assert_int_eq(
            rsr_map_set_option(maps[v], RSR_OPTION_ONLINE_PRUNING, variants[v].online_pruning),
            RSR_OK);
        ck_assert_int_eq(
            rsr_map_set_option(maps[v], RSR_OPTION_MERGE_RECTANGLES, variants[v].merge), RSR_OK);
        if (variants[v].preprocess) ck_assert_int_eq(rsr_preprocess(maps[v]), RSR_OK);
    }
    rsr_path *path = must_create_path();
    double *dist = malloc(sizeof(double) * (size_t)(w * h));
    for (int s = 0; s < w * h; ++s) {
        if (b[s]) continue;
        int sx = s % w, sy = s / w;
        oracle_dijkstra(b, w, h, eight, sx, sy, dist);
        for (int g = 0; g < w * h; ++g) {
            if (b[g]) continue;
            int gx = g % w, gy = g / w;
            for (size_t v = 0; v < NVARIANTS; ++v) {
                rsr_status st =
                    rsr_find_path_with(maps[v], sx, sy, gx, gy, variants[v].algorithm, path);
                if (dist[g] < 0) {
                    RSR_REQUIRE(st == RSR_ERR_NO_PATH,
                                "%s %s %dx%d %d-conn (%d,%d)->(%d,%d): status %d, expected NO_PATH",
                                what, variants[v].name, w, h, eight ? 8 : 4, sx, sy, gx, gy, st);
                    RSR_REQUIRE(rsr_path_size(path) == 0, "%s: failed query left a path", what);
                    continue;
                }
                RSR_REQUIRE(st == RSR_OK, "%s %s %dx%d %d-conn (%d,%d)->(%d,%d): status %d (%s)",
                            what, variants[v].name, w, h, eight ? 8 : 4, sx, sy, gx, gy, st,
                            rsr_last_error());
                double cost = rsr_path_cost(path);
                RSR_REQUIRE(fabs(cost - dist[g]) < 1e-6,
                            "%s %s %dx%d %d-conn (%d,%d)->(%d,%d): cost %.6f, optimum %.6f", what,
                            variants[v].name, w, h, eight ? 8 : 4, sx, sy, gx, gy, cost, dist[g]);
                const char *fault =
                    oracle_check_walk(b, w, h, eight, sx, sy, gx, gy, rsr_path_points(path),
                                      rsr_path_size(path), cost);
                RSR_REQUIRE(fault == NULL, "%s %s %dx%d %d-conn (%d,%d)->(%d,%d): %s", what,
                            variants[v].name, w, h, eight ? 8 : 4, sx, sy, gx, gy, fault);
            }
        }
    }
    free(dist);
    rsr_path_destroy(path);
    for (size_t v = 0; v < NVARIANTS; ++v) rsr_map_destroy(maps[v]);
}

static void print_map(const uint8_t *b, int w, int h) {
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) fputc(b[y * w + x] ? '@' : '.', stderr);
        fputc('\n', stderr);
    }
}

/* Each loop index is one batch of random maps with its own seed. */
static void run_batch(int batch, int kind, int maps) {
    oracle_rng rng = {0x9e3779b97f4a7c15ULL ^ ((uint64_t)(batch + 1) * 0x100000001b3ULL) ^
                      (uint64_t)kind};
    uint8_t b[16 * 16];
    for (int m = 0; m < maps; ++m) {
        int w, h;
        switch (oracle_below(&rng, 10)) {
        case 0:
            w = 1;
            h = 1 + oracle_below(&rng, 16);
            break;
        case 1:
            h = 1;
            w = 1 + oracle_below(&rng, 16);
            break;
        case 2:
            w = 2 + oracle_below(&rng, 2);
            h = 2 + oracle_below(&rng, 14);
            break;
        default:
            w = 2 + oracle_below(&rng, 13);
            h = 2 + oracle_below(&rng, 13);
            break;
        }
        oracle_fill(&rng, kind, w, h, b);
        char what[64];
        snprintf(what, sizeof what, "kind %d batch %d map %d", kind, batch, m);
        if (getenv("RSR_TEST_VERBOSE")) {
            fprintf(stderr, "%s:\n", what);
            print_map(b, w, h);
        }
        check_all_pairs(b, w, h, 1, what);
        check_all_pairs(b, w, h, 0, what);
    }
}

static int maps_per_batch(void) {
    int n = (int)(40 * test_scale());
    return n < 1 ? 1 : n;
}

/* Below one map per batch (valgrind runs), drop whole batches instead:
 * batch b runs while the scaled total of 10 x 40 maps exceeds b. */
static int batch_runs(int batch) { return batch == 0 || batch < (int)(400 * test_scale()); }

START_TEST(oracle_noise) {
    if (batch_runs(_i)) run_batch(_i, ORACLE_NOISE, maps_per_batch());
}
END_TEST
START_TEST(oracle_rooms) {
    if (batch_runs(_i)) run_batch(_i, ORACLE_ROOMS, maps_per_batch());
}
END_TEST
START_TEST(oracle_diagonal) {
    if (batch_runs(_i)) run_batch(_i, ORACLE_DIAGONAL, maps_per_batch());
}
END_TEST
START_TEST(oracle_open) {
    if (batch_runs(_i)) run_batch(_i, ORACLE_OPEN, maps_per_batch());
}
END_TEST
START_TEST(oracle_maze) {
    if (batch_runs(_i)) run_batch(_i, ORACLE_MAZE, maps_per_batch());
}
END_TEST

START_TEST(oracle_single_cell) {
    uint8_t free_cell = 0;
    check_all_pairs(&free_cell, 1, 1, 1, "1x1");
    check_all_pairs(&free_cell, 1, 1, 0, "1x1");
}
END_TEST

static Suite *oracle_suite(void) {
    Suite *s = suite_create("oracle");
    TCase *tc = tcase_create("random maps");
    tcase_set_timeout(tc, 600);
    /* 5 kinds x 10 batches x 40 maps = 2000 maps, each in both neighbourhoods. */
    tcase_add_loop_test(tc, oracle_noise, 0, 10);
    tcase_add_loop_test(tc, oracle_rooms, 0, 10);
    tcase_add_loop_test(tc, oracle_diagonal, 0, 10);
    tcase_add_loop_test(tc, oracle_open, 0, 10);
    tcase_add_loop_test(tc, oracle_maze, 0, 10);
    tcase_add_test(tc, oracle_single_cell);
    suite_add_tcase(s, tc);
    return s;
}

RSR_CHECK_MAIN(oracle_suite)
