/* SPDX-License-Identifier: MIT
 * The contract of rsr_update_cell and rsr_update_region: argument errors,
 * a failed call leaves the map as it was, setting a cell to the state it
 * has is a no-op, and on a map that was never preprocessed an update only
 * sets cells. (Optimality under heavy churn is tested with the internals.) */
#include <stdlib.h>
#include <string.h>

#include "helpers.h"
#include "oracle.h"
#include "rsr.h"

enum { W = 12, H = 9 };

/* Everything the API shows about a map, to prove a call changed nothing. */
typedef struct snapshot {
    uint8_t blocked[W * H];
    int32_t rect[W * H];
    uint8_t retained[W * H];
    uint64_t free_cells, rects, kept;
    int preprocessed;
} snapshot;

static void take(const rsr_map *map, snapshot *s) {
    memset(s, 0, sizeof *s); /* padding too: snapshots are compared with memcmp */
    for (int c = 0; c < W * H; ++c) {
        s->blocked[c] = (uint8_t)rsr_map_is_blocked(map, c % W, c / W);
        s->rect[c] = rsr_map_rectangle_at(map, c % W, c / W);
        s->retained[c] = (uint8_t)rsr_map_is_retained(map, c % W, c / W);
    }
    s->free_cells = must_get_stat(map, RSR_MAP_STAT_FREE_CELLS);
    s->rects = must_get_stat(map, RSR_MAP_STAT_RECTANGLES);
    s->kept = must_get_stat(map, RSR_MAP_STAT_RETAINED);
    s->preprocessed = rsr_map_is_preprocessed(map);
}

static void assert_unchanged(const rsr_map *map, const snapshot *before, const char *what) {
    snapshot now;
    take(map, &now);
    ck_assert_msg(memcmp(before, &now, sizeof now) == 0, "%s changed the map", what);
}

static void random_map(uint64_t seed, uint8_t *b) {
    oracle_rng rng = {seed};
    oracle_fill(&rng, ORACLE_ROOMS, W, H, b);
}

START_TEST(cell_errors_leave_map_unchanged) {
    uint8_t b[W * H];
    random_map(1, b);
    rsr_map *map = must_create_map(W, H, b, RSR_NEIGHBORHOOD_8, _i);
    snapshot s;
    take(map, &s);
    ck_assert_int_eq(rsr_update_cell(NULL, 0, 0, 1), RSR_ERR_INVALID_ARGUMENT);
    const int32_t bad[][2] = {{-1, 0}, {0, -1},        {W, 0},        {0, H},
                              {W, H},  {INT32_MIN, 0}, {0, INT32_MAX}};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; ++i)
        for (int v = 0; v < 2; ++v) {
            ck_assert_int_eq(rsr_update_cell(map, bad[i][0], bad[i][1], v), RSR_ERR_OUT_OF_BOUNDS);
            ck_assert(strlen(rsr_last_error()) > 0);
        }
    assert_unchanged(map, &s, "a failed rsr_update_cell");
    rsr_map_destroy(map);
}
END_TEST

START_TEST(region_errors_leave_map_unchanged) {
    uint8_t b[W * H], ones[W * H * 4];
    random_map(2, b);
    memset(ones, 1, sizeof ones);
    rsr_map *map = must_create_map(W, H, b, RSR_NEIGHBORHOOD_8, _i);
    snapshot s;
    take(map, &s);
    ck_assert_int_eq(rsr_update_region(NULL, 0, 0, 1, 1, ones), RSR_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(rsr_update_region(map, 0, 0, 1, 1, NULL), RSR_ERR_INVALID_ARGUMENT);
    const int32_t bad_size[][2] = {{0, 1}, {1, 0}, {-1, 2}, {2, -1}, {INT32_MIN, INT32_MIN}};
    for (size_t i = 0; i < sizeof bad_size / sizeof bad_size[0]; ++i)
        ck_assert_int_eq(rsr_update_region(map, 0, 0, bad_size[i][0], bad_size[i][1], ones),
                         RSR_ERR_INVALID_ARGUMENT);
    /* Partly or wholly outside: the part inside must not be applied either. */
    const int32_t outside[][4] = {
        {-1, 0, 2, 2},        {0, -1, 2, 2},        {W - 1, 0, 2, 1},       {0, H - 1, 1, 2},
        {0, 0, W + 1, 1},     {0, 0, 1, H + 1},     {W, H, 1, 1},           {1, 1, INT32_MAX, 1},
        {INT32_MAX, 0, 1, 1}, {0, 1, 1, INT32_MAX}, {-5, -5, W * 2, H * 2},
    };
    for (size_t i = 0; i < sizeof outside / sizeof outside[0]; ++i)
        ck_assert_int_eq(rsr_update_region(map, outside[i][0], outside[i][1], outside[i][2],
                                           outside[i][3], ones),
                         RSR_ERR_OUT_OF_BOUNDS);
    assert_unchanged(map, &s, "a failed rsr_update_region");
    rsr_map_destroy(map);
}
END_TEST

START_TEST(same_state_is_a_no_op) {
    uint8_t b[W * H];
    random_map(3, b);
    rsr_map *map = must_create_map(W, H, b, RSR_NEIGHBORHOOD_8, _i);
    snapshot s;
    take(map, &s);
    for (int c = 0; c < W * H; ++c)
        ck_assert_int_eq(rsr_update_cell(map, c % W, c / W, b[c] ? 7 : 0), RSR_OK);
    assert_unchanged(map, &s, "setting every cell to its own state");
    ck_assert_int_eq(rsr_update_region(map, 0, 0, W, H, b), RSR_OK);
    assert_unchanged(map, &s, "setting the whole map to itself");
    uint8_t part[4 * 5]; /* a 4x5 block at (3, 2), as it is */
    for (int j = 0; j < 5; ++j)
        for (int i = 0; i < 4; ++i) part[j * 4 + i] = b[(2 + j) * W + 3 + i];
    ck_assert_int_eq(rsr_update_region(map, 3, 2, 4, 5, part), RSR_OK);
    assert_unchanged(map, &s, "setting a block to itself");
    rsr_map_destroy(map);
}
END_TEST

START_TEST(unpreprocessed_update_sets_cells) {
    rsr_map *map = must_create_map(W, H, NULL, RSR_NEIGHBORHOOD_8, 0);
    ck_assert_int_eq(rsr_update_cell(map, 3, 4, 1), RSR_OK);
    ck_assert_int_eq(rsr_map_is_blocked(map, 3, 4), 1);
    ck_assert_uint_eq(must_get_stat(map, RSR_MAP_STAT_FREE_CELLS), W * H - 1);
    ck_assert_int_eq(rsr_update_cell(map, 3, 4, 42), RSR_OK); /* any nonzero blocks */
    ck_assert_uint_eq(must_get_stat(map, RSR_MAP_STAT_FREE_CELLS), W * H - 1);
    ck_assert_int_eq(rsr_update_cell(map, 3, 4, 0), RSR_OK);
    ck_assert_int_eq(rsr_map_is_blocked(map, 3, 4), 0);
    ck_assert_uint_eq(must_get_stat(map, RSR_MAP_STAT_FREE_CELLS), W * H);

    /* A wall down column 5 except the last row, written as a region. */
    uint8_t wall[H];
    memset(wall, 1, sizeof wall);
    wall[H - 1] = 0;
    ck_assert_int_eq(rsr_update_region(map, 5, 0, 1, H, wall), RSR_OK);
    for (int y = 0; y < H; ++y) ck_assert_int_eq(rsr_map_is_blocked(map, 5, y), y < H - 1);
    ck_assert_uint_eq(must_get_stat(map, RSR_MAP_STAT_FREE_CELLS), W * H - (H - 1));
    ck_assert_int_eq(rsr_map_is_preprocessed(map), 0);
    ck_assert_uint_eq(must_get_stat(map, RSR_MAP_STAT_RECTANGLES), 0);
    ck_assert_int_eq(rsr_map_rectangle_at(map, 0, 0), -1);

    /* Queries see the new cells. */
    rsr_path *path = must_create_path();
    ck_assert_int_eq(rsr_find_path(map, 4, 0, 6, 0, path), RSR_OK);
    /* Down to the gap, through it (no corner cutting around the wall), back up. */
    ck_assert_double_eq_tol(rsr_path_cost(path), 2 * (H - 1) + 2, 1e-9);
    ck_assert_int_eq(rsr_update_cell(map, 5, H - 1, 1), RSR_OK);
    ck_assert_int_eq(rsr_find_path(map, 4, 0, 6, 0, path), RSR_ERR_NO_PATH);
    ck_assert_int_eq(rsr_find_path(map, 5, 0, 6, 0, path), RSR_ERR_BLOCKED);
    rsr_path_destroy(path);
    rsr_map_destroy(map);
}
END_TEST

START_TEST(region_row_major_layout) {
    /* A 3x2 region: bytes go left to right, then down. */
    const uint8_t pattern[6] = {1, 0, 1, 0, 1, 0};
    for (int pre = 0; pre < 2; ++pre) {
        rsr_map *map = must_create_map(W, H, NULL, RSR_NEIGHBORHOOD_8, pre);
        ck_assert_int_eq(rsr_update_region(map, 7, 5, 3, 2, pattern), RSR_OK);
        for (int c = 0; c < W * H; ++c) {
            const int x = c % W, y = c / W;
            const int inside = x >= 7 && x < 10 && y >= 5 && y < 7;
            const int want = inside ? pattern[(y - 5) * 3 + (x - 7)] : 0;
            ck_assert_msg(rsr_map_is_blocked(map, x, y) == want, "(%d,%d)", x, y);
        }
        ck_assert_uint_eq(must_get_stat(map, RSR_MAP_STAT_FREE_CELLS), W * H - 3);
        ck_assert_int_eq(rsr_map_is_preprocessed(map), pre);
        rsr_map_destroy(map);
    }
}
END_TEST

START_TEST(preprocessed_update_keeps_answers) {
    /* A light check that the repaired structures are used and right; the
     * core's churn tests go much further. */
    uint8_t b[W * H];
    double dist[W * H];
    random_map(4, b);
    rsr_map *map = must_create_map(W, H, b, RSR_NEIGHBORHOOD_8, 1);
    rsr_path *path = must_create_path();
    oracle_rng rng = {11};
    for (int step = 0; step < 40; ++step) {
        const int c = oracle_below(&rng, W * H);
        b[c] = !b[c];
        ck_assert_int_eq(rsr_update_cell(map, c % W, c / W, b[c]), RSR_OK);
        ck_assert_int_eq(rsr_map_is_preprocessed(map), 1);
        const int s = oracle_below(&rng, W * H), g = oracle_below(&rng, W * H);
        if (b[s] || b[g]) continue;
        oracle_dijkstra(b, W, H, 1, s % W, s / W, dist);
        rsr_status st =
            rsr_find_path_with(map, s % W, s / W, g % W, g / W, RSR_ALGORITHM_RSR, path);
        if (dist[g] < 0) {
            ck_assert_int_eq(st, RSR_ERR_NO_PATH);
            continue;
        }
        ck_assert_int_eq(st, RSR_OK);
        ck_assert_double_eq_tol(rsr_path_cost(path), dist[g], 1e-6);
    }
    rsr_path_destroy(path);
    rsr_map_destroy(map);
}
END_TEST

/* Rectangle labels take 16 bits a cell while the ids fit and widen in the
 * update that needs more: a map of 65,534 isolated cells and a corridor
 * below them (65,535 rectangles), whose corridor a blocked cell splits. */
START_TEST(rectangle_ids_past_sixteen_bits) {
    const int isolated = 65534, w = ORACLE_ISOLATED_WIDTH, per_row = ORACLE_ISOLATED_PER_ROW;
    int h, corridor;
    uint8_t *b = oracle_isolated_cells(isolated, &h, &corridor);
    ck_assert_ptr_nonnull(b);
    rsr_map *map = must_create_map(w, h, b, _i ? RSR_NEIGHBORHOOD_8 : RSR_NEIGHBORHOOD_4, 0);
    ck_assert_int_eq(rsr_preprocess(map), RSR_OK);
    ck_assert_uint_eq(must_get_stat(map, RSR_MAP_STAT_RECTANGLES), (uint64_t)isolated + 1);
    rsr_path *path = must_create_path();
    for (int round = 0; round < 2; ++round) {
        /* The split: one rectangle more than 16-bit labels hold. */
        ck_assert_int_eq(rsr_update_cell(map, w / 2, corridor, 1), RSR_OK);
        ck_assert_uint_eq(must_get_stat(map, RSR_MAP_STAT_RECTANGLES), (uint64_t)isolated + 2);
        int32_t x, y, rw, rh;
        const int32_t left = rsr_map_rectangle_at(map, 0, corridor),
                      right = rsr_map_rectangle_at(map, w - 1, corridor);
        ck_assert_int_ge(left, 0);
        ck_assert_int_ge(right, 0);
        ck_assert_int_ne(left, right);
        ck_assert_int_eq(rsr_map_rectangle(map, left, &x, &y, &rw, &rh), RSR_OK);
        ck_assert(x == 0 && y == corridor && rw == w / 2 && rh == 1);
        ck_assert_int_eq(rsr_map_rectangle(map, right, &x, &y, &rw, &rh), RSR_OK);
        ck_assert(x == w / 2 + 1 && y == corridor && rw == w - w / 2 - 1 && rh == 1);
        for (int i = 0; i < isolated; i += 101) {
            const int cx = 2 * (i % per_row), cy = 2 * (i / per_row);
            const int32_t id = rsr_map_rectangle_at(map, cx, cy);
            ck_assert_int_ge(id, 0);
            ck_assert_int_eq(rsr_map_rectangle(map, id, &x, &y, &rw, &rh), RSR_OK);
            ck_assert(x == cx && y == cy && rw == 1 && rh == 1);
        }
        ck_assert_int_eq(
            rsr_find_path_with(map, 0, corridor, w / 2 - 1, corridor, RSR_ALGORITHM_RSR, path),
            RSR_OK);
        ck_assert_double_eq_tol(rsr_path_cost(path), w / 2 - 1, 1e-9);
        ck_assert_int_eq(
            rsr_find_path_with(map, 0, corridor, w - 1, corridor, RSR_ALGORITHM_RSR, path),
            RSR_ERR_NO_PATH);
        /* And joined again. */
        ck_assert_int_eq(rsr_update_cell(map, w / 2, corridor, 0), RSR_OK);
        ck_assert_int_eq(
            rsr_find_path_with(map, 0, corridor, w - 1, corridor, RSR_ALGORITHM_RSR, path), RSR_OK);
        ck_assert_double_eq_tol(rsr_path_cost(path), w - 1, 1e-9);
        const int32_t whole = rsr_map_rectangle_at(map, 0, corridor);
        ck_assert_int_eq(rsr_map_rectangle_at(map, w - 1, corridor), whole);
    }
    rsr_path_destroy(path);
    rsr_map_destroy(map);
    free(b);
}
END_TEST

static Suite *update_suite(void) {
    Suite *s = suite_create("update");
    TCase *tc = tcase_create("contract");
    /* Loop index 0: a plain map; 1: a preprocessed one. */
    tcase_add_loop_test(tc, cell_errors_leave_map_unchanged, 0, 2);
    tcase_add_loop_test(tc, region_errors_leave_map_unchanged, 0, 2);
    tcase_add_loop_test(tc, same_state_is_a_no_op, 0, 2);
    tcase_add_test(tc, unpreprocessed_update_sets_cells);
    tcase_add_test(tc, region_row_major_layout);
    tcase_add_test(tc, preprocessed_update_keeps_answers);
    tcase_add_loop_test(tc, rectangle_ids_past_sixteen_bits, 0, 2);
    suite_add_tcase(s, tc);
    return s;
}

RSR_CHECK_MAIN(update_suite)
