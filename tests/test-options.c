/* SPDX-License-Identifier: MIT
 * Preprocessing, options and map statistics: the setters and getters with
 * their error paths, the rectangle and retained-node accessors, and the
 * invariants of a decomposition read through the public API: every free
 * cell in exactly one live rectangle, rectangles free and disjoint, retained
 * cells on their rectangle's perimeter. */
#include <stdlib.h>
#include <string.h>

#include "helpers.h"
#include "oracle.h"
#include "rsr.h"

static const rsr_option options[] = {RSR_OPTION_PERIMETER_REDUCTION,
                                     RSR_OPTION_ONLINE_PRUNING,
                                     RSR_OPTION_MERGE_RECTANGLES,
                                     RSR_OPTION_RUN_ENDS,
                                     RSR_OPTION_PARALLEL_PREPROCESS,
                                     RSR_OPTION_RECTANGLES,
                                     RSR_OPTION_LANDMARKS};
#define NOPTIONS (sizeof options / sizeof options[0])

START_TEST(option_defaults_and_round_trip) {
    rsr_map *map = must_create_map(5, 5, NULL, RSR_NEIGHBORHOOD_8, 0);
    for (size_t i = 0; i < NOPTIONS; ++i) {
        int v = -1;
        ck_assert_int_eq(rsr_map_get_option(map, options[i], &v), RSR_OK);
        ck_assert_int_eq(v, 1);
    }
    for (int pre = 0; pre < 2; ++pre) {
        if (pre) ck_assert_int_eq(rsr_preprocess(map), RSR_OK);
        for (size_t i = 0; i < NOPTIONS; ++i)
            for (int value = 0; value < 2; ++value) {
                ck_assert_int_eq(rsr_map_set_option(map, options[i], value), RSR_OK);
                ck_assert_int_eq(rsr_map_set_option(map, options[i], value), RSR_OK); /* again */
                int v = -1;
                ck_assert_int_eq(rsr_map_get_option(map, options[i], &v), RSR_OK);
                ck_assert_int_eq(v, value);
                ck_assert_int_eq(rsr_map_is_preprocessed(map), pre);
            }
    }
    rsr_map_destroy(map);
}
END_TEST

START_TEST(option_errors) {
    rsr_map *map = must_create_map(5, 5, NULL, RSR_NEIGHBORHOOD_8, 0);
    int v = 7;
    ck_assert_int_eq(rsr_map_set_option(NULL, RSR_OPTION_ONLINE_PRUNING, 1),
                     RSR_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(rsr_map_get_option(NULL, RSR_OPTION_ONLINE_PRUNING, &v),
                     RSR_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(rsr_map_get_option(map, RSR_OPTION_ONLINE_PRUNING, NULL),
                     RSR_ERR_INVALID_ARGUMENT);
    const int bad_keys[] = {0, RSR_OPTION_LANDMARKS + 1, -1, 1000};
    for (size_t i = 0; i < sizeof bad_keys / sizeof bad_keys[0]; ++i) {
        ck_assert_int_eq(rsr_map_set_option(map, (rsr_option)bad_keys[i], 1),
                         RSR_ERR_INVALID_ARGUMENT);
        ck_assert_int_eq(rsr_map_get_option(map, (rsr_option)bad_keys[i], &v),
                         RSR_ERR_INVALID_ARGUMENT);
        ck_assert_int_eq(v, 7);
    }
    const int bad_values[] = {2, -1, 100};
    for (size_t i = 0; i < NOPTIONS; ++i)
        for (size_t j = 0; j < sizeof bad_values / sizeof bad_values[0]; ++j) {
            ck_assert_int_eq(rsr_map_set_option(map, options[i], bad_values[j]),
                             RSR_ERR_INVALID_ARGUMENT);
            ck_assert(strlen(rsr_last_error()) > 0);
            ck_assert_int_eq(rsr_map_get_option(map, options[i], &v), RSR_OK);
            ck_assert_int_eq(v, 1); /* unchanged */
        }
    rsr_map_destroy(map);
}
END_TEST

START_TEST(stat_errors) {
    rsr_map *map = must_create_map(5, 5, NULL, RSR_NEIGHBORHOOD_8, 0);
    uint64_t v = 99;
    ck_assert_int_eq(rsr_map_get_stat(NULL, RSR_MAP_STAT_FREE_CELLS, &v), RSR_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(rsr_map_get_stat(map, RSR_MAP_STAT_FREE_CELLS, NULL),
                     RSR_ERR_INVALID_ARGUMENT);
    const int bad_keys[] = {0, RSR_MAP_STAT_LANDMARKS + 1, -1, 1000};
    for (size_t i = 0; i < sizeof bad_keys / sizeof bad_keys[0]; ++i) {
        ck_assert_int_eq(rsr_map_get_stat(map, (rsr_map_stat)bad_keys[i], &v),
                         RSR_ERR_INVALID_ARGUMENT);
        ck_assert_uint_eq(v, 99);
    }
    rsr_map_destroy(map);
}
END_TEST

START_TEST(stats_before_preprocessing) {
    const uint8_t b[6] = {1, 0, 0, 0, 1, 1};
    rsr_map *map = must_create_map(3, 2, b, RSR_NEIGHBORHOOD_4, 0);
    ck_assert_uint_eq(must_get_stat(map, RSR_MAP_STAT_FREE_CELLS), 3);
    ck_assert_uint_eq(must_get_stat(map, RSR_MAP_STAT_RECTANGLES), 0);
    ck_assert_uint_eq(must_get_stat(map, RSR_MAP_STAT_RETAINED), 0);
    ck_assert_uint_eq(must_get_stat(map, RSR_MAP_STAT_PREPROCESS_NS), 0);
    ck_assert_uint_eq(must_get_stat(map, RSR_MAP_STAT_RECTANGLE_SLOTS), 0);
    ck_assert_uint_ge(must_get_stat(map, RSR_MAP_STAT_MEMORY_BYTES), 6);
    /* A plain map answers with jump point search. */
    ck_assert_uint_eq(must_get_stat(map, RSR_MAP_STAT_DEFAULT_ALGORITHM), RSR_ALGORITHM_JPS);
    ck_assert_int_eq(rsr_map_rectangle_at(map, 1, 0), -1);
    ck_assert_int_eq(rsr_map_is_retained(map, 1, 0), 0);
    int32_t x, y, w, h;
    ck_assert_int_eq(rsr_map_rectangle(map, 0, &x, &y, &w, &h), RSR_ERR_NOT_PREPROCESSED);
    rsr_map_destroy(map);
}
END_TEST

/* RSR_OPTION_RUN_ENDS off: no run ends, JPS+ refused, the default one of
 * the others, every search still optimal, before and after updates; back on:
 * JPS+ answers again. */
START_TEST(run_ends_option) {
    uint8_t b[12 * 9] = {0};
    for (int y = 1; y < 9; ++y) b[y * 12 + 5] = 1; /* a wall with a gap at the top */
    rsr_map *map = must_create_map(12, 9, b, RSR_NEIGHBORHOOD_8, 0);
    rsr_path *path, *check;
    path = must_create_path();
    check = must_create_path();
    ck_assert_int_eq(rsr_map_set_option(map, RSR_OPTION_RUN_ENDS, 0), RSR_OK);
    ck_assert_int_eq(rsr_preprocess(map), RSR_OK);
    const uint64_t small = must_get_stat(map, RSR_MAP_STAT_MEMORY_BYTES);
    for (int round = 0; round < 2; ++round) {
        ck_assert_int_eq(rsr_find_path_with(map, 0, 8, 11, 8, RSR_ALGORITHM_JPS_PLUS, path),
                         RSR_ERR_NOT_PREPROCESSED);
        ck_assert_ptr_nonnull(strstr(rsr_last_error(), "RSR_OPTION_RUN_ENDS"));
        ck_assert_uint_ne(must_get_stat(map, RSR_MAP_STAT_DEFAULT_ALGORITHM),
                          RSR_ALGORITHM_JPS_PLUS);
        ck_assert_int_eq(rsr_find_path(map, 0, 8, 11, 8, path), RSR_OK);
        ck_assert_int_eq(rsr_find_path_with(map, 0, 8, 11, 8, RSR_ALGORITHM_ASTAR, check), RSR_OK);
        ck_assert_double_eq_tol(rsr_path_cost(path), rsr_path_cost(check), 1e-9);
        ck_assert_int_eq(rsr_update_cell(map, 5, 0, 1), RSR_OK); /* shut the gap */
        ck_assert_int_eq(rsr_find_path(map, 0, 8, 11, 8, path), RSR_ERR_NO_PATH);
        ck_assert_int_eq(rsr_update_cell(map, 5, 0, 0), RSR_OK); /* and open it again */
    }
    ck_assert_int_eq(rsr_map_set_option(map, RSR_OPTION_RUN_ENDS, 1), RSR_OK);
    ck_assert_int_eq(rsr_map_is_preprocessed(map), 1);
    ck_assert_uint_gt(must_get_stat(map, RSR_MAP_STAT_MEMORY_BYTES), small);
    ck_assert_int_eq(rsr_find_path_with(map, 0, 8, 11, 8, RSR_ALGORITHM_JPS_PLUS, path), RSR_OK);
    ck_assert_double_eq_tol(rsr_path_cost(path), rsr_path_cost(check), 1e-9);
    ck_assert_int_eq(rsr_update_cell(map, 5, 0, 1), RSR_OK);
    ck_assert_int_eq(rsr_find_path_with(map, 0, 8, 11, 8, RSR_ALGORITHM_JPS_PLUS, path),
                     RSR_ERR_NO_PATH);
    rsr_path_destroy(path);
    rsr_path_destroy(check);
    rsr_map_destroy(map);
}
END_TEST

/* RSR_OPTION_RECTANGLES off: preprocessing builds no rectangles, RSR says
 * so, the accessors report none, the map is smaller, and every other search
 * stays optimal through updates (against Dijkstra, every pair, both
 * neighbourhoods); turned on again, RSR answers. */
START_TEST(rectangles_option) {
    enum { W = 12, H = 9 };
    oracle_rng rng = {77 + (uint64_t)_i};
    const int eight = _i & 1;
    uint8_t blocked[W * H];
    rsr_map *map = oracle_random_map(&rng, (_i >> 1) % ORACLE_KINDS, W, H, eight, 0, blocked);
    ck_assert_ptr_nonnull(map);
    rsr_map *full = NULL;
    ck_assert_int_eq(rsr_map_copy(map, &full), RSR_OK);
    ck_assert_int_eq(rsr_map_set_option(map, RSR_OPTION_RECTANGLES, 0), RSR_OK);
    ck_assert_int_eq(rsr_preprocess(map), RSR_OK);
    ck_assert_int_eq(rsr_preprocess(full), RSR_OK);
    ck_assert_int_eq(rsr_map_is_preprocessed(map), 1);
    ck_assert_uint_eq(must_get_stat(map, RSR_MAP_STAT_RECTANGLES), 0);
    ck_assert_uint_eq(must_get_stat(map, RSR_MAP_STAT_RETAINED), 0);
    ck_assert_uint_eq(must_get_stat(map, RSR_MAP_STAT_RECTANGLE_SLOTS), 0);
    ck_assert_uint_lt(must_get_stat(map, RSR_MAP_STAT_MEMORY_BYTES),
                      must_get_stat(full, RSR_MAP_STAT_MEMORY_BYTES));
    ck_assert_uint_ne(must_get_stat(map, RSR_MAP_STAT_DEFAULT_ALGORITHM), RSR_ALGORITHM_RSR);
    int32_t x, y, w, h;
    ck_assert_int_eq(rsr_map_rectangle(map, 0, &x, &y, &w, &h), RSR_ERR_NOT_PREPROCESSED);
    ck_assert_ptr_nonnull(strstr(rsr_last_error(), "RSR_OPTION_RECTANGLES"));
    rsr_path *path = must_create_path();
    double dist[W * H];
    const rsr_algorithm algorithms[] = {RSR_ALGORITHM_AUTO, RSR_ALGORITHM_JPS,
                                        RSR_ALGORITHM_JPS_PLUS, RSR_ALGORITHM_ASTAR,
                                        RSR_ALGORITHM_WAVEFRONT};
    for (int round = 0; round < 4; ++round) {
        if (round) ck_assert_int_eq(oracle_toggle_cells(&rng, map, W, H, 6, blocked), RSR_OK);
        for (int s = 0; s < W * H; ++s) {
            if (blocked[s]) continue;
            ck_assert_int_eq(rsr_map_rectangle_at(map, s % W, s / W), -1);
            ck_assert_int_eq(rsr_map_is_retained(map, s % W, s / W), 0);
            oracle_dijkstra(blocked, W, H, eight, s % W, s / W, dist);
            for (int t = 0; t < W * H; ++t) {
                if (blocked[t]) continue;
                ck_assert_int_eq(
                    rsr_find_path_with(map, s % W, s / W, t % W, t / W, RSR_ALGORITHM_RSR, path),
                    RSR_ERR_NOT_PREPROCESSED);
                for (size_t a = 0; a < sizeof algorithms / sizeof algorithms[0]; ++a) {
                    const rsr_status st =
                        rsr_find_path_with(map, s % W, s / W, t % W, t / W, algorithms[a], path);
                    if (dist[t] < 0) {
                        ck_assert_int_eq(st, RSR_ERR_NO_PATH);
                        continue;
                    }
                    ck_assert_int_eq(st, RSR_OK);
                    ck_assert_double_eq_tol(rsr_path_cost(path), dist[t], 1e-6);
                    ck_assert_ptr_null(oracle_check_walk(blocked, W, H, eight, s % W, s / W, t % W,
                                                         t / W, rsr_path_points(path),
                                                         rsr_path_size(path), rsr_path_cost(path)));
                }
            }
        }
    }
    /* On again: the rectangles are built, and RSR answers. */
    ck_assert_int_eq(rsr_map_set_option(map, RSR_OPTION_RECTANGLES, 1), RSR_OK);
    ck_assert_uint_gt(must_get_stat(map, RSR_MAP_STAT_RECTANGLES), 0);
    for (int s = 0; s < W * H; ++s)
        if (!blocked[s]) {
            ck_assert_int_ge(rsr_map_rectangle_at(map, s % W, s / W), 0);
            const rsr_status st =
                rsr_find_path_with(map, s % W, s / W, s % W, s / W, RSR_ALGORITHM_RSR, path);
            ck_assert_int_eq(st, RSR_OK);
        }
    rsr_path_destroy(path);
    rsr_map_destroy(full);
    rsr_map_destroy(map);
}
END_TEST

START_TEST(rectangle_accessor_errors) {
    const uint8_t b[6] = {1, 0, 0, 0, 1, 1};
    rsr_map *map = must_create_map(3, 2, b, RSR_NEIGHBORHOOD_8, 0);
    ck_assert_int_eq(rsr_preprocess(map), RSR_OK);
    int32_t x, y, w, h;
    ck_assert_int_eq(rsr_map_rectangle(NULL, 0, &x, &y, &w, &h), RSR_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(rsr_map_rectangle(map, 0, NULL, &y, &w, &h), RSR_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(rsr_map_rectangle(map, 0, &x, NULL, &w, &h), RSR_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(rsr_map_rectangle(map, 0, &x, &y, NULL, &h), RSR_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(rsr_map_rectangle(map, 0, &x, &y, &w, NULL), RSR_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(rsr_map_rectangle(map, -1, &x, &y, &w, &h), RSR_ERR_OUT_OF_BOUNDS);
    ck_assert_int_eq(rsr_map_rectangle(map, 1000, &x, &y, &w, &h), RSR_ERR_OUT_OF_BOUNDS);
    ck_assert_int_eq(rsr_map_rectangle(map, INT32_MAX, &x, &y, &w, &h), RSR_ERR_OUT_OF_BOUNDS);
    /* Blocked, outside, NULL: no rectangle, not retained. */
    ck_assert_int_eq(rsr_map_rectangle_at(map, 0, 0), -1);
    ck_assert_int_eq(rsr_map_rectangle_at(map, -1, 0), -1);
    ck_assert_int_eq(rsr_map_rectangle_at(map, 3, 0), -1);
    ck_assert_int_eq(rsr_map_rectangle_at(map, 0, 2), -1);
    ck_assert_int_eq(rsr_map_rectangle_at(NULL, 1, 0), -1);
    ck_assert_int_eq(rsr_map_is_retained(map, 0, 0), 0);
    ck_assert_int_eq(rsr_map_is_retained(map, -1, -1), 0);
    ck_assert_int_eq(rsr_map_is_retained(map, 3, 2), 0);
    ck_assert_int_eq(rsr_map_is_retained(NULL, 1, 0), 0);
    ck_assert_int_ge(rsr_map_rectangle_at(map, 1, 0), 0);
    /* Preprocessed: whichever of JPS, JPS+, JPS pruned (with landmarks or
     * not), RSR, A* and (4-connected) the wavefront the probes found fastest. */
    const uint64_t chosen = must_get_stat(map, RSR_MAP_STAT_DEFAULT_ALGORITHM);
    ck_assert(chosen == RSR_ALGORITHM_JPS || chosen == RSR_ALGORITHM_JPS_PLUS ||
              chosen == RSR_ALGORITHM_JPS_PRUNED || chosen == RSR_ALGORITHM_RSR ||
              chosen == RSR_ALGORITHM_ASTAR || chosen == RSR_ALGORITHM_WAVEFRONT ||
              chosen == RSR_ALGORITHM_JPS_LANDMARKS);
    rsr_map_destroy(map);
    ck_assert_int_eq(rsr_preprocess(NULL), RSR_ERR_INVALID_ARGUMENT);
}
END_TEST

/* The decomposition invariants, through the public accessors only. */
static void check_decomposition(const rsr_map *map, const uint8_t *b, int w, int h) {
    ck_assert_int_eq(rsr_map_is_preprocessed(map), 1);
    const uint64_t slots = must_get_stat(map, RSR_MAP_STAT_RECTANGLE_SLOTS);
    uint64_t free_cells = 0, retained = 0;
    for (int c = 0; c < w * h; ++c) {
        int32_t id = rsr_map_rectangle_at(map, c % w, c / w);
        if (b[c]) {
            ck_assert_int_eq(id, -1);
            ck_assert_int_eq(rsr_map_is_retained(map, c % w, c / w), 0);
            continue;
        }
        ++free_cells;
        ck_assert_int_ge(id, 0);
        ck_assert_msg((uint64_t)id < slots, "cell (%d,%d): id %d, only %llu slots", c % w, c / w,
                      id, (unsigned long long)slots);
        int32_t x, y, rw, rh;
        ck_assert_int_eq(rsr_map_rectangle(map, id, &x, &y, &rw, &rh), RSR_OK);
        const int cx = c % w, cy = c / w;
        ck_assert_msg(cx >= x && cx < x + rw && cy >= y && cy < y + rh,
                      "cell (%d,%d) labelled %d outside it (%d,%d %dx%d)", cx, cy, id, x, y, rw,
                      rh);
        if (rsr_map_is_retained(map, cx, cy)) {
            ++retained;
            ck_assert_msg(cx == x || cx == x + rw - 1 || cy == y || cy == y + rh - 1,
                          "retained (%d,%d) inside rectangle %d (%d,%d %dx%d)", cx, cy, id, x, y,
                          rw, rh);
        }
    }
    ck_assert_uint_eq(must_get_stat(map, RSR_MAP_STAT_FREE_CELLS), free_cells);
    ck_assert_uint_eq(must_get_stat(map, RSR_MAP_STAT_RETAINED), retained);
    /* Every live rectangle: inside the map, all free, every cell labelled
     * with its id (so no two overlap and no live one is empty of labels). */
    uint64_t live = 0, area = 0;
    for (int32_t id = 0; (uint64_t)id <= slots; ++id) { /* one past: no rectangle there */
        int32_t x, y, rw, rh;
        rsr_status st = rsr_map_rectangle(map, id, &x, &y, &rw, &rh);
        if ((uint64_t)id == slots) ck_assert_int_eq(st, RSR_ERR_OUT_OF_BOUNDS);
        if (st == RSR_ERR_OUT_OF_BOUNDS) continue;
        ck_assert_int_eq(st, RSR_OK);
        ++live;
        ck_assert(rw > 0 && rh > 0 && x >= 0 && y >= 0 && x + rw <= w && y + rh <= h);
        for (int j = y; j < y + rh; ++j)
            for (int i = x; i < x + rw; ++i) {
                ck_assert_msg(!b[j * w + i], "rectangle %d covers blocked (%d,%d)", id, i, j);
                ck_assert_int_eq(rsr_map_rectangle_at(map, i, j), id);
            }
        area += (uint64_t)rw * (uint64_t)rh;
    }
    ck_assert_uint_eq(live, must_get_stat(map, RSR_MAP_STAT_RECTANGLES));
    ck_assert_uint_eq(area, free_cells);
}

START_TEST(decomposition_invariants) {
    oracle_rng rng = {0xdecade + (uint64_t)_i};
    const int n = (int)(30 * test_scale()) + 1;
    for (int m = 0; m < n; ++m) {
        const int w = 1 + oracle_below(&rng, 40), h = 1 + oracle_below(&rng, 40);
        uint8_t *b = malloc((size_t)(w * h));
        oracle_fill(&rng, m % ORACLE_KINDS, w, h, b);
        const rsr_neighborhood nb = m % 2 ? RSR_NEIGHBORHOOD_8 : RSR_NEIGHBORHOOD_4;
        rsr_map *map = must_create_map(w, h, b, nb, 0);
        ck_assert_int_eq(rsr_map_set_option(map, RSR_OPTION_PERIMETER_REDUCTION, _i & 1), RSR_OK);
        ck_assert_int_eq(rsr_map_set_option(map, RSR_OPTION_MERGE_RECTANGLES, (_i >> 1) & 1),
                         RSR_OK);
        ck_assert_int_eq(rsr_preprocess(map), RSR_OK);
        check_decomposition(map, b, w, h);
        /* Switching options on the preprocessed map rebuilds consistently. */
        ck_assert_int_eq(rsr_map_set_option(map, RSR_OPTION_MERGE_RECTANGLES, !((_i >> 1) & 1)),
                         RSR_OK);
        check_decomposition(map, b, w, h);
        ck_assert_int_eq(rsr_map_set_option(map, RSR_OPTION_PERIMETER_REDUCTION, !(_i & 1)),
                         RSR_OK);
        check_decomposition(map, b, w, h);
        rsr_map_destroy(map);
        free(b);
    }
}
END_TEST

START_TEST(perimeter_reduction_retains_fewer) {
    /* Without reduction every perimeter cell is retained, so reduction can
     * only keep fewer. */
    oracle_rng rng = {99};
    uint8_t b[60 * 60];
    oracle_fill(&rng, ORACLE_ROOMS, 60, 60, b);
    rsr_map *all = must_create_map(60, 60, b, RSR_NEIGHBORHOOD_8, 0),
            *reduced = must_create_map(60, 60, b, RSR_NEIGHBORHOOD_8, 0);
    ck_assert_int_eq(rsr_map_set_option(all, RSR_OPTION_PERIMETER_REDUCTION, 0), RSR_OK);
    ck_assert_int_eq(rsr_preprocess(all), RSR_OK);
    ck_assert_int_eq(rsr_preprocess(reduced), RSR_OK);
    ck_assert_uint_le(must_get_stat(reduced, RSR_MAP_STAT_RETAINED),
                      must_get_stat(all, RSR_MAP_STAT_RETAINED));
    ck_assert_uint_gt(must_get_stat(reduced, RSR_MAP_STAT_RECTANGLES), 0);
    rsr_map_destroy(all);
    rsr_map_destroy(reduced);
}
END_TEST

START_TEST(preprocess_is_idempotent) {
    oracle_rng rng = {5};
    uint8_t b[50 * 30];
    oracle_fill(&rng, ORACLE_NOISE, 50, 30, b);
    rsr_map *map = must_create_map(50, 30, b, RSR_NEIGHBORHOOD_8, 0);
    ck_assert_int_eq(rsr_preprocess(map), RSR_OK);
    ck_assert_int_eq(rsr_map_is_preprocessed(map), 1);
    const uint64_t rects = must_get_stat(map, RSR_MAP_STAT_RECTANGLES),
                   kept = must_get_stat(map, RSR_MAP_STAT_RETAINED);
    const uint64_t mem = must_get_stat(map, RSR_MAP_STAT_MEMORY_BYTES);
    int32_t *ids = malloc(sizeof(int32_t) * 50 * 30);
    for (int c = 0; c < 50 * 30; ++c) ids[c] = rsr_map_rectangle_at(map, c % 50, c / 50);
    for (int k = 0; k < 3; ++k) ck_assert_int_eq(rsr_preprocess(map), RSR_OK);
    ck_assert_uint_eq(must_get_stat(map, RSR_MAP_STAT_RECTANGLES), rects);
    ck_assert_uint_eq(must_get_stat(map, RSR_MAP_STAT_RETAINED), kept);
    ck_assert_uint_eq(must_get_stat(map, RSR_MAP_STAT_MEMORY_BYTES), mem);
    for (int c = 0; c < 50 * 30; ++c)
        ck_assert_int_eq(rsr_map_rectangle_at(map, c % 50, c / 50), ids[c]);
    free(ids);
    check_decomposition(map, b, 50, 30);
    rsr_map_destroy(map);
}
END_TEST

START_TEST(stats_of_a_preprocessed_map) {
    rsr_map *map = must_create_map(64, 48, NULL, RSR_NEIGHBORHOOD_8, 0);
    const uint64_t mem_before = must_get_stat(map, RSR_MAP_STAT_MEMORY_BYTES);
    ck_assert_int_eq(rsr_preprocess(map), RSR_OK);
    /* An empty map is one rectangle with nothing to enter it from. */
    ck_assert_uint_eq(must_get_stat(map, RSR_MAP_STAT_FREE_CELLS), 64 * 48);
    ck_assert_uint_eq(must_get_stat(map, RSR_MAP_STAT_RECTANGLES), 1);
    ck_assert_uint_gt(must_get_stat(map, RSR_MAP_STAT_MEMORY_BYTES), mem_before);
    ck_assert_uint_gt(must_get_stat(map, RSR_MAP_STAT_PREPROCESS_NS), 0);
    int32_t id = rsr_map_rectangle_at(map, 10, 10), x, y, w, h;
    ck_assert_int_eq(rsr_map_rectangle(map, id, &x, &y, &w, &h), RSR_OK);
    ck_assert_int_eq(x, 0);
    ck_assert_int_eq(y, 0);
    ck_assert_int_eq(w, 64);
    ck_assert_int_eq(h, 48);
    rsr_map_destroy(map);

    /* A fully blocked map has no rectangles at all. */
    uint8_t b[12];
    memset(b, 1, sizeof b);
    map = must_create_map(4, 3, b, RSR_NEIGHBORHOOD_4, 0);
    ck_assert_int_eq(rsr_preprocess(map), RSR_OK);
    ck_assert_uint_eq(must_get_stat(map, RSR_MAP_STAT_FREE_CELLS), 0);
    ck_assert_uint_eq(must_get_stat(map, RSR_MAP_STAT_RECTANGLES), 0);
    ck_assert_uint_eq(must_get_stat(map, RSR_MAP_STAT_RETAINED), 0);
    rsr_map_destroy(map);
}
END_TEST

/* RSR_OPTION_PARALLEL_PREPROCESS: a map large enough to build on two
 * threads (2^20 cells and more) gets the same decomposition, the same
 * retained cells and the same answers with the option on (the default) and
 * off, and the option changes nothing that is already built; in both
 * neighbourhoods (_i), since the retained flags are computed in two halves. */
START_TEST(parallel_preprocess_option) {
    enum { W = 1030, H = 1030 };
    uint8_t *blocked = malloc((size_t)W * H);
    ck_assert_ptr_nonnull(blocked);
    oracle_rng rng = {2026};
    oracle_fill(&rng, ORACLE_ROOMS, W, H, blocked);
    const rsr_neighborhood nb = _i ? RSR_NEIGHBORHOOD_4 : RSR_NEIGHBORHOOD_8;
    rsr_map *two = must_create_map(W, H, blocked, nb, 0);
    rsr_map *one = must_create_map(W, H, blocked, nb, 0);
    int v = -1;
    ck_assert_int_eq(rsr_map_get_option(two, RSR_OPTION_PARALLEL_PREPROCESS, &v), RSR_OK);
    ck_assert_int_eq(v, 1);
    ck_assert_int_eq(rsr_map_set_option(one, RSR_OPTION_PARALLEL_PREPROCESS, 0), RSR_OK);
    ck_assert_int_eq(rsr_preprocess(two), RSR_OK);
    ck_assert_int_eq(rsr_preprocess(one), RSR_OK);
    ck_assert_uint_eq(must_get_stat(two, RSR_MAP_STAT_RECTANGLES),
                      must_get_stat(one, RSR_MAP_STAT_RECTANGLES));
    ck_assert_uint_eq(must_get_stat(two, RSR_MAP_STAT_RETAINED),
                      must_get_stat(one, RSR_MAP_STAT_RETAINED));
    ck_assert_uint_eq(must_get_stat(two, RSR_MAP_STAT_MEMORY_BYTES),
                      must_get_stat(one, RSR_MAP_STAT_MEMORY_BYTES));
    ck_assert_uint_eq(must_get_stat(two, RSR_MAP_STAT_COMPONENTS),
                      must_get_stat(one, RSR_MAP_STAT_COMPONENTS));
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            ck_assert_int_eq(rsr_map_rectangle_at(two, x, y), rsr_map_rectangle_at(one, x, y));
            ck_assert_int_eq(rsr_map_is_retained(two, x, y), rsr_map_is_retained(one, x, y));
        }
    /* The option changes no structure: nothing rebuilt, nothing different. */
    ck_assert_int_eq(rsr_map_set_option(two, RSR_OPTION_PARALLEL_PREPROCESS, 0), RSR_OK);
    ck_assert_uint_eq(must_get_stat(two, RSR_MAP_STAT_RECTANGLES),
                      must_get_stat(one, RSR_MAP_STAT_RECTANGLES));
    ck_assert_int_eq(rsr_map_set_option(two, RSR_OPTION_PARALLEL_PREPROCESS, 1), RSR_OK);
    rsr_path *a, *b;
    a = must_create_path();
    b = must_create_path();
    const rsr_algorithm algorithms[] = {RSR_ALGORITHM_JPS, RSR_ALGORITHM_JPS_PLUS,
                                        RSR_ALGORITHM_RSR};
    for (int q = 0; q < 40; ++q) {
        int sx, sy, gx, gy;
        do {
            sx = (int)(oracle_next(&rng) % W), sy = (int)(oracle_next(&rng) % H);
            gx = (int)(oracle_next(&rng) % W), gy = (int)(oracle_next(&rng) % H);
        } while (blocked[sy * W + sx] || blocked[gy * W + gx]);
        ck_assert_int_eq(rsr_map_component(two, sx, sy) == rsr_map_component(two, gx, gy),
                         rsr_map_component(one, sx, sy) == rsr_map_component(one, gx, gy));
        for (size_t i = 0; i < sizeof algorithms / sizeof algorithms[0]; ++i) {
            const rsr_status st = rsr_find_path_with(two, sx, sy, gx, gy, algorithms[i], a);
            ck_assert_int_eq(st, rsr_find_path_with(one, sx, sy, gx, gy, algorithms[i], b));
            if (st == RSR_OK) ck_assert_double_eq_tol(rsr_path_cost(a), rsr_path_cost(b), 1e-9);
        }
    }
    rsr_path_destroy(a);
    rsr_path_destroy(b);
    rsr_map_destroy(two);
    rsr_map_destroy(one);
    free(blocked);
}
END_TEST

static Suite *options_suite(void) {
    Suite *s = suite_create("options");
    TCase *tc = tcase_create("api");
    tcase_add_test(tc, option_defaults_and_round_trip);
    tcase_add_test(tc, option_errors);
    tcase_add_test(tc, run_ends_option);
    tcase_add_test(tc, stat_errors);
    tcase_add_test(tc, stats_before_preprocessing);
    tcase_add_test(tc, rectangle_accessor_errors);
    suite_add_tcase(s, tc);
    tc = tcase_create("decomposition");
    tcase_set_timeout(tc, 120);
    tcase_add_loop_test(tc, decomposition_invariants, 0, 4);
    tcase_add_test(tc, perimeter_reduction_retains_fewer);
    tcase_add_test(tc, preprocess_is_idempotent);
    tcase_add_test(tc, stats_of_a_preprocessed_map);
    tcase_add_loop_test(tc, parallel_preprocess_option, 0, 2);
    tcase_add_loop_test(tc, rectangles_option, 0,
                        2 * ORACLE_KINDS); /* every pair: slow under ASan */
    suite_add_tcase(s, tc);
    return s;
}

RSR_CHECK_MAIN(options_suite)
