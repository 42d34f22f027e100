/* SPDX-License-Identifier: MIT
 * Connected components (rsr_map_component, rsr_map_connected, the instant
 * RSR_ERR_NO_PATH of rsr_find_path) against the oracle's Dijkstra, in both
 * neighbourhoods, on plain and preprocessed maps, before and after updates
 * that free cells (joins) and block them (splits), and under concurrent
 * queries on a map whose labels need recomputing. */
#include <pthread.h>
#include <stdlib.h>
#include <string.h>

#include "helpers.h"
#include "oracle.h"
#include "rsr.h"

enum { W = 37, H = 23 };

/* _i of the loop tests: bit 0 = 8-connected, bit 1 = preprocessed. */
/* Checks every label of the map against Dijkstra from each free cell's
 * first-seen representative, the component count, and a no-path query
 * between two components. */
static void check_against_oracle(const rsr_map *map, const uint8_t *b, int eight, rsr_path *path) {
    static double dist[W * H];
    int comp[W * H]; /* oracle component per cell, -1 blocked */
    int reps[W * H], n = 0;
    for (int c = 0; c < W * H; ++c) comp[c] = -1;
    for (int c = 0; c < W * H; ++c) {
        if (b[c] || comp[c] >= 0) continue;
        oracle_dijkstra(b, W, H, eight, c % W, c / W, dist);
        for (int v = 0; v < W * H; ++v)
            if (dist[v] >= 0) comp[v] = n;
        reps[n++] = c;
    }
    const uint64_t count = must_get_stat(map, RSR_MAP_STAT_COMPONENTS);
    RSR_REQUIRE(count == (uint64_t)n, "%llu components, oracle %d", (unsigned long long)count, n);
    uint32_t *label_of = calloc((size_t)n, sizeof *label_of);
    for (int c = 0; c < W * H; ++c) {
        const uint32_t id = rsr_map_component(map, c % W, c / W);
        if (comp[c] < 0) {
            RSR_REQUIRE(id == 0, "blocked cell %d has component %u", c, id);
            continue;
        }
        RSR_REQUIRE(id != 0, "free cell %d has no component", c);
        if (label_of[comp[c]] == 0) label_of[comp[c]] = id;
        RSR_REQUIRE(label_of[comp[c]] == id, "cell %d: label %u, its component has %u", c, id,
                    label_of[comp[c]]);
    }
    for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n && j < i + 4; ++j) {
            RSR_REQUIRE(label_of[i] != label_of[j], "two components share label %u", label_of[i]);
            const int ax = reps[i] % W, ay = reps[i] / W, bx = reps[j] % W, by = reps[j] / W;
            RSR_REQUIRE(!rsr_map_connected(map, ax, ay, bx, by), "different components connected");
            RSR_REQUIRE(rsr_find_path(map, ax, ay, bx, by, path) == RSR_ERR_NO_PATH,
                        "no-path query");
            RSR_REQUIRE(rsr_path_nodes_expanded(path) == 0, "a no-path query searched");
            RSR_REQUIRE(rsr_path_size(path) == 0, "a no-path query has cells");
        }
    /* Same component: connected, and the path exists. */
    for (int c = 0; c < W * H; c += 17) {
        if (comp[c] < 0) continue;
        const int r = reps[comp[c]];
        RSR_REQUIRE(rsr_map_connected(map, c % W, c / W, r % W, r / W), "same component");
        RSR_REQUIRE(rsr_find_path(map, c % W, c / W, r % W, r / W, path) == RSR_OK, "a path");
    }
    free(label_of);
}

START_TEST(labels_match_oracle_under_updates) {
    const int eight = _i & 1;
    oracle_rng rng = {0x5eed + (uint64_t)_i};
    rsr_path *path = must_create_path();
    const int maps = (int)(12 * test_scale()) + 1;
    for (int k = 0; k < maps; ++k) {
        uint8_t b[W * H];
        oracle_fill(&rng, k % ORACLE_KINDS, W, H, b);
        rsr_map *map =
            must_create_map(W, H, b, (_i & 1) ? RSR_NEIGHBORHOOD_8 : RSR_NEIGHBORHOOD_4, _i & 2);
        check_against_oracle(map, b, eight, path);
        for (int round = 0; round < 30; ++round) {
            const int kind = oracle_below(&rng, 4);
            if (kind < 3) {
                /* One cell: blocking (may split) or freeing (may join). */
                const int c = oracle_below(&rng, W * H);
                const int v = kind == 0 ? 0 : (kind == 1 ? 1 : !b[c]);
                b[c] = (uint8_t)v;
                ck_assert_int_eq(rsr_update_cell(map, c % W, c / W, v), RSR_OK);
            } else {
                /* A region: a wall or a gap, mixed cells. */
                const int rw = 1 + oracle_below(&rng, 6), rh = 1 + oracle_below(&rng, 6);
                const int x = oracle_below(&rng, W - rw + 1), y = oracle_below(&rng, H - rh + 1);
                uint8_t cells[36];
                const int fill = oracle_below(&rng, 3);
                for (int j = 0; j < rh; ++j)
                    for (int i = 0; i < rw; ++i) {
                        cells[j * rw + i] = (uint8_t)(fill == 2 ? oracle_below(&rng, 2) : fill);
                        b[(y + j) * W + x + i] = cells[j * rw + i];
                    }
                ck_assert_int_eq(rsr_update_region(map, x, y, rw, rh, cells), RSR_OK);
            }
            check_against_oracle(map, b, eight, path);
        }
        /* A copy keeps the labels and then lives its own life. */
        rsr_map *copy = NULL;
        ck_assert_int_eq(rsr_map_copy(map, &copy), RSR_OK);
        rsr_map_destroy(map);
        check_against_oracle(copy, b, eight, path);
        rsr_map_destroy(copy);
    }
    rsr_path_destroy(path);
}
END_TEST

START_TEST(arguments_and_blocked_cells) {
    uint8_t b[W * H] = {0};
    b[5] = 1;
    rsr_map *map =
        must_create_map(W, H, b, (_i & 1) ? RSR_NEIGHBORHOOD_8 : RSR_NEIGHBORHOOD_4, _i & 2);
    ck_assert_uint_eq(rsr_map_component(NULL, 0, 0), 0);
    ck_assert_uint_eq(rsr_map_component(map, -1, 0), 0);
    ck_assert_uint_eq(rsr_map_component(map, W, 0), 0);
    ck_assert_uint_eq(rsr_map_component(map, 5, 0), 0);
    ck_assert_uint_ne(rsr_map_component(map, 4, 0), 0);
    ck_assert_int_eq(rsr_map_connected(NULL, 0, 0, 1, 1), 0);
    ck_assert_int_eq(rsr_map_connected(map, 0, 0, 5, 0), 0);
    ck_assert_int_eq(rsr_map_connected(map, 0, 0, 0, H), 0);
    ck_assert_int_eq(rsr_map_connected(map, 0, 0, 0, 0), 1);
    ck_assert_int_eq(rsr_map_connected(map, 0, 0, W - 1, H - 1), 1);
    rsr_map_destroy(map);
}
END_TEST

/* 8-connected: two cells touching only at a corner between two blocked
 * cells are not joined (no corner cutting); 4-connected never. */
START_TEST(diagonal_past_corner_joins_nothing) {
    /* .#
     * #.  */
    const uint8_t b[4] = {0, 1, 1, 0};
    for (int nb = 4; nb <= 8; nb += 4) {
        rsr_map *map = must_create_map(2, 2, b, (rsr_neighborhood)nb, 0);
        ck_assert_int_eq(rsr_map_connected(map, 0, 0, 1, 1), 0);
        ck_assert_int_eq(rsr_update_cell(map, 1, 0, 0), RSR_OK); /* now a way round */
        ck_assert_int_eq(rsr_map_connected(map, 0, 0, 1, 1), 1);
        ck_assert_int_eq(rsr_update_cell(map, 1, 0, 1), RSR_OK);
        ck_assert_int_eq(rsr_map_connected(map, 0, 0, 1, 1), 0);
        rsr_map_destroy(map);
    }
}
END_TEST

typedef struct reader {
    const rsr_map *map;
    const uint8_t *b;
    int ok;
} reader;

static void *read_all(void *arg) {
    reader *r = arg;
    r->ok = 1;
    rsr_path *path = NULL;
    if (rsr_path_create(&path) != RSR_OK) return r->ok = 0, NULL;
    for (int c = 0; c < W * H; ++c) {
        const int x = c % W, y = c / W;
        /* Left half and right half are split by the wall at column W / 2. */
        const int expect = !r->b[c] && x < W / 2;
        if (rsr_map_connected(r->map, 0, 0, x, y) != expect) r->ok = 0;
        const rsr_status st = rsr_find_path(r->map, 0, 0, x, y, path);
        if (expect && st != RSR_OK) r->ok = 0;
        if (!expect && !r->b[c] && st != RSR_ERR_NO_PATH) r->ok = 0;
    }
    rsr_path_destroy(path);
    return NULL;
}

/* Concurrent readers of a map whose labels are stale (a fresh map, then a
 * wall that splits it, the cells past it blocked in a checkerboard: more
 * pieces, each a free cell, than an update floods) all see the right
 * answer. */
START_TEST(concurrent_readers_recompute_once) {
    uint8_t b[W * H] = {0};
    rsr_map *map =
        must_create_map(W, H, b, (_i & 1) ? RSR_NEIGHBORHOOD_8 : RSR_NEIGHBORHOOD_4, _i & 2);
    for (int round = 0; round < 2; ++round) {
        if (round == 1) {
            enum { RW = W - W / 2 };
            uint8_t wall[RW * H];
            for (int y = 0; y < H; ++y)
                for (int x = 0; x < RW; ++x) {
                    wall[y * RW + x] = (uint8_t)(x == 0 || ((x + y) & 1));
                    b[y * W + W / 2 + x] = wall[y * RW + x];
                }
            ck_assert_int_eq(rsr_update_region(map, W / 2, 0, RW, H, wall), RSR_OK);
        }
        pthread_t t[4];
        reader r[4];
        for (int i = 0; i < 4; ++i) {
            r[i] = (reader){map, b, 0};
            ck_assert_int_eq(pthread_create(&t[i], NULL, read_all, &r[i]), 0);
        }
        for (int i = 0; i < 4; ++i) {
            pthread_join(t[i], NULL);
            if (round == 0) continue; /* before the wall everything is joined */
            ck_assert_msg(r[i].ok, "reader %d saw a wrong answer", i);
        }
    }
    rsr_map_destroy(map);
}
END_TEST

/* A wall with one gap, closed and opened again: the two sides split and
 * rejoin. Small sides are relabelled by the update's own floods, sides
 * of a million cells and more by the fallback (labels marked stale and
 * recomputed at the next read); the answers are the same. */
START_TEST(a_closed_gap_splits_and_rejoins) {
    const int eight = _i & 1, big = _i >> 1;
    const int w = big ? 2048 : 64, h = big ? 1100 : 40, wall = big ? 1024 : 50;
    uint8_t *b = calloc((size_t)w * (size_t)h, 1);
    ck_assert_ptr_nonnull(b);
    for (int y = 0; y < h; ++y) b[(size_t)y * (size_t)w + (size_t)wall] = 1;
    const int gap = h / 3;
    b[(size_t)gap * (size_t)w + (size_t)wall] = 0;
    rsr_map *map = must_create_map(w, h, b, eight ? RSR_NEIGHBORHOOD_8 : RSR_NEIGHBORHOOD_4, 0);
    uint64_t count = 0;
    for (int round = 0; round < 2; ++round) {
        ck_assert_int_eq(rsr_update_cell(map, wall, gap, 1), RSR_OK);
        ck_assert_int_eq(rsr_map_connected(map, 0, 0, w - 1, h - 1), 0);
        ck_assert_int_eq(rsr_map_connected(map, 0, 0, wall - 1, h - 1), 1);
        ck_assert_int_eq(rsr_map_connected(map, wall + 1, 0, w - 1, h - 1), 1);
        count = must_get_stat(map, RSR_MAP_STAT_COMPONENTS);
        ck_assert_uint_eq(count, 2);
        ck_assert_uint_ne(rsr_map_component(map, 0, gap), rsr_map_component(map, w - 1, gap));
        ck_assert_int_eq(rsr_update_cell(map, wall, gap, 0), RSR_OK);
        ck_assert_int_eq(rsr_map_connected(map, 0, 0, w - 1, h - 1), 1);
        count = must_get_stat(map, RSR_MAP_STAT_COMPONENTS);
        ck_assert_uint_eq(count, 1);
    }
    /* A cell blocked beside the gap splits nothing; the gap's own cell
     * then does. */
    ck_assert_int_eq(rsr_update_cell(map, wall - 1, gap + 1, 1), RSR_OK);
    count = must_get_stat(map, RSR_MAP_STAT_COMPONENTS);
    ck_assert_uint_eq(count, 1);
    ck_assert_int_eq(rsr_update_cell(map, wall, gap, 1), RSR_OK);
    count = must_get_stat(map, RSR_MAP_STAT_COMPONENTS);
    ck_assert_uint_eq(count, 2);
    rsr_map_destroy(map);
    free(b);
}
END_TEST

/* Labels are 16 bits a cell while every one fits: a map of more components
 * starts with 32-bit labels, and one that passes 65,535 in an update (a
 * split's new labels) widens them on the way. Isolated free cells, one
 * component each, and a corridor below them. */
START_TEST(labels_past_sixteen_bits) {
    const int eight = _i & 1, isolated = (_i & 2) ? 67000 : 65534;
    const int w = ORACLE_ISOLATED_WIDTH, per_row = ORACLE_ISOLATED_PER_ROW;
    int h, corridor;
    uint8_t *b = oracle_isolated_cells(isolated, &h, &corridor);
    ck_assert_ptr_nonnull(b);
    rsr_map *map = must_create_map(w, h, b, eight ? RSR_NEIGHBORHOOD_8 : RSR_NEIGHBORHOOD_4, 0);
    uint64_t count = must_get_stat(map, RSR_MAP_STAT_COMPONENTS);
    ck_assert_uint_eq(count, (uint64_t)isolated + 1);
    /* Blocking the corridor's middle splits it: two new labels. */
    ck_assert_int_eq(rsr_update_cell(map, w / 2, corridor, 1), RSR_OK);
    count = must_get_stat(map, RSR_MAP_STAT_COMPONENTS);
    ck_assert_uint_eq(count, (uint64_t)isolated + 2);
    ck_assert_int_eq(rsr_map_connected(map, 0, corridor, w - 1, corridor), 0);
    ck_assert_int_eq(rsr_map_connected(map, 0, corridor, w / 2 - 1, corridor), 1);
    ck_assert_int_eq(rsr_map_connected(map, w / 2 + 1, corridor, w - 1, corridor), 1);
    const uint32_t left = rsr_map_component(map, 0, corridor),
                   right = rsr_map_component(map, w - 1, corridor);
    ck_assert_uint_ne(left, right);
    ck_assert_uint_ne(left, 0);
    ck_assert_uint_ne(right, 0);
    /* Every isolated cell its own component, none the corridor's. */
    uint32_t last = 0;
    for (int i = 0; i < isolated; i += 97) {
        const int x = 2 * (i % per_row), y = 2 * (i / per_row);
        const uint32_t id = rsr_map_component(map, x, y);
        ck_assert_uint_ne(id, 0);
        ck_assert_uint_ne(id, last);
        ck_assert_uint_ne(id, left);
        ck_assert_uint_ne(id, right);
        last = id;
        ck_assert_int_eq(rsr_map_connected(map, x, y, 0, corridor), 0);
    }
    /* Joins: the corridor again, and two isolated cells by the cell between. */
    ck_assert_int_eq(rsr_update_cell(map, w / 2, corridor, 0), RSR_OK);
    ck_assert_int_eq(rsr_map_connected(map, 0, corridor, w - 1, corridor), 1);
    ck_assert_int_eq(rsr_update_cell(map, 1, 0, 0), RSR_OK);
    ck_assert_int_eq(rsr_map_connected(map, 0, 0, 2, 0), 1);
    ck_assert_int_eq(rsr_map_connected(map, 2, 0, 4, 0), 0);
    count = must_get_stat(map, RSR_MAP_STAT_COMPONENTS);
    ck_assert_uint_eq(count, (uint64_t)isolated);
    rsr_path *path = must_create_path();
    ck_assert_int_eq(rsr_find_path(map, 0, 0, 2, 0, path), RSR_OK);
    ck_assert_int_eq(rsr_find_path(map, 2, 0, 4, 0, path), RSR_ERR_NO_PATH);
    ck_assert_int_eq(rsr_find_path(map, 0, corridor, w - 1, corridor, path), RSR_OK);
    rsr_path_destroy(path);
    rsr_map_destroy(map);
    free(b);
}
END_TEST

/* Whether the map's labels partition the free cells of b (w x h) exactly
 * as a 4-connected flood fill does (with no corner cutting, that is the
 * components of either neighbourhood), and how many cells disagree. */
static int wrong_labels(const rsr_map *map, const uint8_t *b, int w, int h) {
    int *flood = malloc(sizeof(int) * (size_t)(w * h)),
        *stack = malloc(sizeof(int) * (size_t)(w * h));
    uint32_t *first = calloc((size_t)(w * h) + 1, sizeof *first); /* flood id -> label */
    int *owner = calloc((size_t)(w * h) + 1, sizeof *owner);      /* cells by label, via first */
    ck_assert(flood && stack && first && owner);
    int n = 0, wrong = 0;
    for (int c = 0; c < w * h; ++c) flood[c] = 0;
    for (int c = 0; c < w * h; ++c) {
        if (b[c] || flood[c]) continue;
        int top = 0;
        stack[top++] = c;
        flood[c] = ++n;
        while (top) {
            const int v = stack[--top], x = v % w, y = v / w;
            const int nx[4] = {x - 1, x + 1, x, x}, ny[4] = {y, y, y - 1, y + 1};
            for (int k = 0; k < 4; ++k) {
                const int u = ny[k] * w + nx[k];
                if (nx[k] < 0 || ny[k] < 0 || nx[k] >= w || ny[k] >= h || b[u] || flood[u])
                    continue;
                flood[u] = n;
                stack[top++] = u;
            }
        }
    }
    /* Labels are at most the cells in number; a label seen for two floods
     * (or a flood with two labels) is wrong. */
    uint32_t max_label = 0;
    for (int c = 0; c < w * h; ++c) {
        const uint32_t l = rsr_map_component(map, c % w, c / w);
        if (b[c]) {
            wrong += l != 0;
            continue;
        }
        if (l == 0 || l > (uint32_t)(w * h)) {
            ++wrong;
            continue;
        }
        if (l > max_label) max_label = l;
        if (first[flood[c]] == 0) first[flood[c]] = l;
        if (owner[l] == 0) owner[l] = flood[c];
        wrong += first[flood[c]] != l || owner[l] != flood[c];
    }
    const uint64_t count = must_get_stat(map, RSR_MAP_STAT_COMPONENTS);
    wrong += count != (uint64_t)n;
    free(flood);
    free(stack);
    free(first);
    free(owner);
    return wrong;
}

/* A region update that frees a gap in a wall joins two components; a cell
 * blocked far from it afterwards must not split the joined labels (it did
 * when the freed cells joined each other diagonally before their straight
 * neighbours were labelled). The map is the one a churn test found. */
static const char *const region_rows[] = {
    "....@.@.........................@..@...@......................",
    "....@....@.....@.@..@@.....@...@.......@......@..@.@.@.....@..",
    "@@@.@........@........@.@.@...@....@...@........@............@",
    "...@@..@.........@.....@...............@.............@@..@....",
    "..@.@.........@.@...........@@.........@........@@..@@....@...",
    "....@....@.......@..@...@..............@.@................@...",
    "...@@@...@..........@..................@.......@@@....@......@",
    "@...@.@...@...@..............@.@.......@..@....@...@..........",
    "....@.@.....................@.......@..@..@....@........@@@@..",
    "..@.@@.........@...@.....@..@...@.....@@...@.@...........@@...",
    "....@............@@......@......@......@..@@.....@.@......@...",
    "....@...@.............@@......@@.....@.@...@......@........@.@",
    "....@....@...............@.............@............@........@",
    "..@.@...@.......@............@.........@...@.@...@............",
    "@.@.@........@.@.....@.........@.....@.@........@..........@@.",
    "....@...@.......@......@@..............@..@..@@..@...@........",
    "....@...@.......................@.@.@..@.@...@.........@@....@",
    "@@@@@@@@@........................@@@@@@@@@@@@@@@@@@@@@@@@@@@@@",
    "...@@@.........................@.......@.....@..@...@......@..",
    "....@...........................@....@.@.@.....@.........@....",
    "....@@...........................@....@@...@....@..@.@..@..@.@",
    "....@.................................@@.@..............@..@..",
    "....@.@@.......................@.....@.@..........@@.@........",
    "....@..................................@....@..@..@......@....",
    "@.@..................................@.@.........@...@@....@..",
    "@@....@...............................@@..@@..................",
    "@..............................@.....@.@....@..@.....@........",
    "....@..........@...........@.....@.....@.............@........",
    "....@...........@.............@......@.@...@...@....@.........",
    "....@........@..................@.....@@......................",
    "@..@@@....@......@.............@.@.....@@.....................",
    "....@.....@............................@....@....@.....@....@.",
    "...@@.....@............................@@@@...@..........@@.@@",
    "....@..............................@...@......@@.......@......",
    "...@@...............................@..@...@.....@.@......@.@@",
    "....@...............................@..@..@....@..............",
    ".@..@..............................@..@@....@.........@...@..@",
    "....@..@...........................@...@@.....@...............",
    ".@..@......@...........................@.....@.@.........@@...",
    "....@..@..............................@@..............@.@.@...",
    "....@..................................@....@.................",
    "....@....@@...........................@@....@........@.@.@....",
    "....@......@...........................@....@........@.@..@...",
    ".@..@@@.............................@..@.........@..@@..@.....",
    "...@@.............................@....@....@......@........@.",
    "@...@.............................@....@@.....@@@.............",
    "@@@@@@@@@@@@@.....................@@@@@@@@@@@@@@@@@@@@@@@@@@@@",
    "...@@.............................@..@.@..@..@.....@.....@....",
    "....@.@..@.@...........................@......................",
    "....@.................................@@....@............@@...",
    "....@..@............................@..@...........@@.@...@...",
    "@.@.@..@...............................@@@...............@....",
    "....@.......@..........................@....@@...@.@...@......",
    "....@.@......@.........................@...........@..@@......",
    "....@....@.............................@..@.......@@..@.......",
    "....@................................@.@.@......@...@.@......@",
    "@.@.@.@......@........................@@.......@.......@....@.",
    "..@.@..................................@.......@@@......@....@",
    "....@....@.............................@.....@@..@........@.@@",
    "@...@.....@..@.........................@....@.@..@@...........",
};

START_TEST(region_join_then_block_far_away) {
    enum { RW = 62, RH = 60 };
    static uint8_t b[RW * RH];
    for (int y = 0; y < RH; ++y)
        for (int x = 0; x < RW; ++x) b[y * RW + x] = region_rows[y][x] == '@';
    rsr_map *map = must_create_map(RW, RH, b, _i ? RSR_NEIGHBORHOOD_8 : RSR_NEIGHBORHOOD_4, 0);
    const uint8_t open[3 * 5] = {0}; /* x 3..5, y 6..10: a gap in the wall at x = 4 */
    ck_assert_int_eq(rsr_update_region(map, 3, 6, 3, 5, open), RSR_OK);
    for (int y = 6; y < 11; ++y)
        for (int x = 3; x < 6; ++x) b[y * RW + x] = 0;
    ck_assert_int_eq(wrong_labels(map, b, RW, RH), 0);
    ck_assert_int_eq(rsr_update_cell(map, 20, 0, 1), RSR_OK);
    b[20] = 1;
    ck_assert_int_eq(wrong_labels(map, b, RW, RH), 0);
    rsr_path *path = must_create_path();
    ck_assert_int_eq(rsr_find_path_with(map, 5, 0, 21, 0, RSR_ALGORITHM_ASTAR, path), RSR_OK);
    ck_assert_int_eq(rsr_map_connected(map, 5, 0, 21, 0), 1);
    rsr_path_destroy(path);
    rsr_map_destroy(map);
}
END_TEST

static Suite *components_suite(void) {
    Suite *s = suite_create("components");
    TCase *tc = tcase_create("components");
    tcase_set_timeout(tc, 600);
    tcase_add_loop_test(tc, labels_match_oracle_under_updates, 0, 4);
    tcase_add_loop_test(tc, arguments_and_blocked_cells, 0, 4);
    tcase_add_test(tc, diagonal_past_corner_joins_nothing);
    tcase_add_loop_test(tc, a_closed_gap_splits_and_rejoins, 0, 4);
    tcase_add_loop_test(tc, concurrent_readers_recompute_once, 0, 4);
    tcase_add_loop_test(tc, labels_past_sixteen_bits, 0, 4);
    tcase_add_loop_test(tc, region_join_then_block_far_away, 0, 2);
    suite_add_tcase(s, tc);
    return s;
}

RSR_CHECK_MAIN(components_suite)
