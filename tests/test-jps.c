/* SPDX-License-Identifier: MIT
 * Jump point search at its edges: goals on a jump line, starts hemmed in by
 * obstacles, 1-wide corridors, maps one cell wide or high, and maps whose
 * width or height straddles the 64-cell words of the bit grid, each checked
 * all pairs against the independent Dijkstra in both neighbourhoods, every
 * path walked; then the bit grid after updates and after a map copy. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "helpers.h"
#include "oracle.h"
#include "rsr.h"

/* All pairs of free cells of one map, both neighbourhoods, by JPS. */
static void check_all_pairs(const uint8_t *b, int w, int h, const char *what) {
    double *dist = malloc(sizeof(double) * (size_t)w * (size_t)h);
    rsr_path *path = must_create_path();
    for (int eight = 0; eight < 2; ++eight) {
        rsr_map *map = must_create_map(w, h, b, eight ? RSR_NEIGHBORHOOD_8 : RSR_NEIGHBORHOOD_4, 0);
        for (int s = 0; s < w * h; ++s) {
            if (b[s]) continue;
            oracle_dijkstra(b, w, h, eight, s % w, s / w, dist);
            for (int t = 0; t < w * h; ++t) {
                if (b[t]) continue;
                const rsr_status st =
                    rsr_find_path_with(map, s % w, s / w, t % w, t / w, RSR_ALGORITHM_JPS, path);
                if (dist[t] < 0) {
                    RSR_REQUIRE(st == RSR_ERR_NO_PATH,
                                "%s %dx%d %d-conn (%d,%d)->(%d,%d): status %d", what, w, h,
                                eight ? 8 : 4, s % w, s / w, t % w, t / w, st);
                    continue;
                }
                RSR_REQUIRE(st == RSR_OK && fabs(rsr_path_cost(path) - dist[t]) < 1e-6,
                            "%s %dx%d %d-conn (%d,%d)->(%d,%d): status %d cost %.6f, optimum %.6f",
                            what, w, h, eight ? 8 : 4, s % w, s / w, t % w, t / w, st,
                            rsr_path_cost(path), dist[t]);
                const char *fault = oracle_check_walk(b, w, h, eight, s % w, s / w, t % w, t / w,
                                                      rsr_path_points(path), rsr_path_size(path),
                                                      rsr_path_cost(path));
                RSR_REQUIRE(fault == NULL, "%s %dx%d %d-conn (%d,%d)->(%d,%d): %s", what, w, h,
                            eight ? 8 : 4, s % w, s / w, t % w, t / w, fault);
            }
        }
        rsr_map_destroy(map);
    }
    rsr_path_destroy(path);
    free(dist);
}

/* A map from rows of '.' and '@'. */
static uint8_t *from_rows(const char *const *rows, int h, int *w) {
    *w = (int)strlen(rows[0]);
    uint8_t *b = malloc((size_t)*w * (size_t)h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < *w; ++x) b[y * *w + x] = rows[y][x] == '@';
    return b;
}

START_TEST(jps_hand_made) {
    static const char *const goal_on_line[] = {
        "..........",
        ".@@@@@@@@.",
        "..........",
    };
    static const char *const hemmed_start[] = {
        "@@@@@", "@.@.@", "@...@", "@.@.@", ".....",
    };
    static const char *const corridors[] = {
        ".@...@...@",
        ".@.@.@.@.@",
        ".@.@.@.@.@",
        "...@...@..",
    };
    static const char *const forced_corners[] = {
        "....@.....", "..@...@...", "....@...@.", ".@.....@..", "...@.@....",
    };
    const struct {
        const char *const *rows;
        int h;
        const char *name;
    } maps[] = {{goal_on_line, 3, "goal on a jump line"},
                {hemmed_start, 5, "start next to obstacles"},
                {corridors, 4, "1-wide corridors"},
                {forced_corners, 5, "forced neighbours"}};
    for (size_t i = 0; i < sizeof maps / sizeof maps[0]; ++i) {
        int w;
        uint8_t *b = from_rows(maps[i].rows, maps[i].h, &w);
        check_all_pairs(b, w, maps[i].h, maps[i].name);
        free(b);
    }
}
END_TEST

/* Lines 1 cell wide or high, empty and with gaps. */
START_TEST(jps_thin_maps) {
    uint8_t b[70];
    for (int n = 1; n <= 70; n += 23) {
        memset(b, 0, sizeof b);
        check_all_pairs(b, 1, n, "width 1");
        check_all_pairs(b, n, 1, "height 1");
        if (n > 4) b[n / 2] = 1;
        check_all_pairs(b, 1, n, "width 1 with a wall");
        check_all_pairs(b, n, 1, "height 1 with a wall");
    }
}
END_TEST

/* Widths and heights around the 64-bit words (the padding adds one cell
 * each side, so 62, 63 and 126, 127 put the border at a word's edge too). */
START_TEST(jps_word_boundaries) {
    static const int sizes[] = {62, 63, 64, 65, 126, 127, 128, 129};
    const int size = sizes[_i];
    oracle_rng rng = {0x5eed + (uint64_t)size};
    const int thin = 3 + oracle_below(&rng, 2);
    uint8_t *b = malloc((size_t)size * (size_t)thin);
    for (int kind = 0; kind < ORACLE_KINDS; ++kind) {
        char what[48];
        snprintf(what, sizeof what, "size %d kind %d", size, kind);
        oracle_fill(&rng, kind, size, thin, b);
        check_all_pairs(b, size, thin, what);
        oracle_fill(&rng, kind, thin, size, b);
        check_all_pairs(b, thin, size, what);
    }
    memset(b, 0, (size_t)size * (size_t)thin);
    check_all_pairs(b, size, thin, "empty, wide");
    check_all_pairs(b, thin, size, "empty, tall");
    free(b);
}
END_TEST

/* The bit grid follows rsr_update_cell and rsr_update_region, and a copy
 * keeps its own. */
START_TEST(jps_updates_and_copy) {
    for (int eight = 0; eight < 2; ++eight) {
        const int w = 70, h = 5;
        uint8_t b[70 * 5] = {0};
        rsr_map *map, *copy;
        map = must_create_map(w, h, b, eight ? RSR_NEIGHBORHOOD_8 : RSR_NEIGHBORHOOD_4, 0);
        rsr_path *path = must_create_path();
        uint8_t wall[5] = {1, 1, 1, 1, 1};
        ck_assert_int_eq(rsr_update_region(map, 66, 0, 1, 5, wall), RSR_OK);
        ck_assert_int_eq(rsr_find_path_with(map, 0, 2, 69, 2, RSR_ALGORITHM_JPS, path),
                         RSR_ERR_NO_PATH);
        ck_assert_int_eq(rsr_map_copy(map, &copy), RSR_OK);
        ck_assert_int_eq(rsr_update_cell(map, 66, 4, 0), RSR_OK);
        ck_assert_int_eq(rsr_find_path_with(map, 0, 2, 69, 2, RSR_ALGORITHM_JPS, path), RSR_OK);
        ck_assert_int_eq(rsr_find_path_with(copy, 0, 2, 69, 2, RSR_ALGORITHM_JPS, path),
                         RSR_ERR_NO_PATH);
        ck_assert_int_eq(rsr_path_size(path), 0);
        /* JPS needs no preprocessing, and ignores it when there is some. */
        ck_assert_int_eq(rsr_preprocess(map), RSR_OK);
        ck_assert_int_eq(rsr_find_path_with(map, 0, 2, 69, 2, RSR_ALGORITHM_JPS, path), RSR_OK);
        ck_assert(fabs(rsr_path_cost(path) - (eight ? 69 + 4 * (sqrt(2.0) - 1) : 73)) < 1e-6);
        rsr_path_destroy(path);
        rsr_map_destroy(copy);
        rsr_map_destroy(map);
    }
}
END_TEST

static Suite *jps_suite(void) {
    Suite *s = suite_create("jps");
    TCase *tc = tcase_create("edges");
    tcase_set_timeout(tc, 600);
    tcase_add_test(tc, jps_hand_made);
    tcase_add_test(tc, jps_thin_maps);
    tcase_add_loop_test(tc, jps_word_boundaries, 0, 8);
    tcase_add_test(tc, jps_updates_and_copy);
    suite_add_tcase(s, tc);
    return s;
}

RSR_CHECK_MAIN(jps_suite)
