/* SPDX-License-Identifier: MIT
 * Maps that change: every call that changes a map (cells, regions, agent
 * sizes enabled and disabled, options, rsr_map_maintain with small and
 * unbounded budgets, rsr_preprocess again, copies) in random order on
 * random walled maps of both neighbourhoods. After every change the
 * component labels are compared with a flood fill written here; after
 * every few, queries between random cells are compared with the oracle's
 * Dijkstra: every algorithm by name, sized, nearest, sliced and batch
 * queries, no-path answers included, and every path is walked.
 *
 * A second test drives only the component labels (region and cell updates
 * on many small walled maps), where a wrong label is rare: one map in
 * thousands. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "helpers.h"
#include "oracle.h"
#include "rsr.h"

enum { MAX_SIDE = 48, MAX_CELLS = MAX_SIDE * MAX_SIDE, SIZES = 3 };

typedef struct world {
    rsr_map *map;
    uint8_t b[MAX_CELLS]; /* the mirrored grid: what the map's cells must be */
    int w, h, eight;
    int sizes[SIZES + 1]; /* sizes[k]: agent size k enabled */
    oracle_rng rng;
} world;

/* Walls across the map with a few gaps, over light noise: rooms whose
 * doors updates open and close, as in a game. */
static void fill_walled(oracle_rng *rng, int w, int h, uint8_t *b) {
    const int density = oracle_below(rng, 25);
    for (int c = 0; c < w * h; ++c) b[c] = (uint8_t)(oracle_below(rng, 100) < density);
    const int walls = 1 + oracle_below(rng, 4);
    for (int k = 0; k < walls; ++k) {
        const int across = oracle_below(rng, 2), at = oracle_below(rng, across ? h : w);
        const int len = across ? w : h;
        for (int i = 0; i < len; ++i) b[across ? at * w + i : i * w + at] = 1;
        const int gaps = oracle_below(rng, 3);
        for (int g = 0; g < gaps; ++g) {
            const int i = oracle_below(rng, len);
            b[across ? at * w + i : i * w + at] = 0;
        }
    }
}

/* One legal step of the map's rules (the oracle's, restated for floods). */
static int step_ok(const uint8_t *b, int w, int h, int eight, int x, int y, int dx, int dy) {
    const int nx = x + dx, ny = y + dy;
    if (nx < 0 || ny < 0 || nx >= w || ny >= h || b[ny * w + nx]) return 0;
    if (dx && dy) return eight && !b[y * w + nx] && !b[ny * w + x];
    return 1;
}

/* Component of every free cell (1, 2, ...; 0 blocked) by a flood under the
 * move rule; returns how many. */
static int flood_components(const uint8_t *b, int w, int h, int eight, int *comp) {
    static int stack[MAX_CELLS];
    int n = 0;
    for (int c = 0; c < w * h; ++c) comp[c] = 0;
    for (int c = 0; c < w * h; ++c) {
        if (b[c] || comp[c]) continue;
        int top = 0;
        stack[top++] = c;
        comp[c] = ++n;
        while (top) {
            const int v = stack[--top], x = v % w, y = v / w;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    if ((!dx && !dy) || !step_ok(b, w, h, eight, x, y, dx, dy)) continue;
                    const int u = (y + dy) * w + x + dx;
                    if (comp[u]) continue;
                    comp[u] = n;
                    stack[top++] = u;
                }
        }
    }
    return n;
}

/* The map's labels name the flood's components one to one, and the count
 * statistic agrees. */
static void check_components(const world *s, const char *after) {
    static int comp[MAX_CELLS];
    static uint32_t label_of[MAX_CELLS + 1];
    static int flood_of_label[MAX_CELLS + 1];
    const int n = flood_components(s->b, s->w, s->h, s->eight, comp);
    uint64_t count = 0;
    ck_assert_int_eq(rsr_map_get_stat(s->map, RSR_MAP_STAT_COMPONENTS, &count), RSR_OK);
    RSR_REQUIRE(count == (uint64_t)n, "after %s: %llu components, the flood %d", after,
                (unsigned long long)count, n);
    memset(label_of, 0, sizeof label_of);
    /* Labels are arbitrary; those above the cell count are kept apart in
     * a second pass (none expected, but they must still be one to one). */
    for (int c = 0; c < s->w * s->h; ++c) {
        const int x = c % s->w, y = c / s->w;
        const uint32_t l = rsr_map_component(s->map, x, y);
        if (!comp[c]) {
            RSR_REQUIRE(l == 0, "after %s: blocked (%d,%d) has label %u", after, x, y, l);
            continue;
        }
        RSR_REQUIRE(l != 0, "after %s: free (%d,%d) has no label", after, x, y);
        if (!label_of[comp[c]]) label_of[comp[c]] = l;
        RSR_REQUIRE(label_of[comp[c]] == l, "after %s: (%d,%d) label %u, its component's %u", after,
                    x, y, l, label_of[comp[c]]);
    }
    memset(flood_of_label, 0, sizeof flood_of_label);
    for (int k = 1; k <= n; ++k) {
        const uint32_t l = label_of[k];
        for (int j = 1; j < k && l > (uint32_t)MAX_CELLS; ++j)
            RSR_REQUIRE(label_of[j] != l, "after %s: two components share label %u", after, l);
        if (l > (uint32_t)MAX_CELLS) continue;
        RSR_REQUIRE(!flood_of_label[l], "after %s: components %d and %d share label %u", after,
                    flood_of_label[l], k, l);
        flood_of_label[l] = k;
    }
}

/* Whether the map can answer `algo` now: the searches that read
 * preprocessed structures answer RSR_ERR_NOT_PREPROCESSED without them. */
static int answers(const rsr_map *map, rsr_algorithm algo) {
    int rects = 0, runs = 0;
    ck_assert_int_eq(rsr_map_get_option(map, RSR_OPTION_RECTANGLES, &rects), RSR_OK);
    ck_assert_int_eq(rsr_map_get_option(map, RSR_OPTION_RUN_ENDS, &runs), RSR_OK);
    const int pre = rsr_map_is_preprocessed(map);
    switch (algo) {
    case RSR_ALGORITHM_RSR: return pre && rects;
    case RSR_ALGORITHM_JPS_PLUS: return pre && runs;
    case RSR_ALGORITHM_JPS_PRUNED:
    case RSR_ALGORITHM_JPS_LANDMARKS: return pre && runs && rects;
    default: return 1;
    }
}

/* The anchors usable by agents of size k, as a grid of its own: an anchor
 * is free when its k x k square lies inside the map and is free. */
static void inflate(const world *s, int k, uint8_t *out) {
    for (int y = 0; y < s->h; ++y)
        for (int x = 0; x < s->w; ++x) {
            int blocked = x + k > s->w || y + k > s->h;
            for (int j = 0; j < k && !blocked; ++j)
                for (int i = 0; i < k && !blocked; ++i) blocked = s->b[(y + j) * s->w + x + i];
            out[y * s->w + x] = (uint8_t)blocked;
        }
}

/* A finished query's answer against the oracle's distances from its start:
 * its status, its cost and its walk on grid g. */
static void check_answer(const world *s, const uint8_t *g, const double *dist, int sx, int sy,
                         int gx, int gy, rsr_status st, const rsr_path *path, const char *what) {
    const double want = dist[gy * s->w + gx];
    if (want < 0) {
        RSR_REQUIRE(st == RSR_ERR_NO_PATH, "%s (%d,%d)->(%d,%d): status %d, no path exists", what,
                    sx, sy, gx, gy, st);
        RSR_REQUIRE(rsr_path_size(path) == 0, "%s: a no-path answer has cells", what);
        return;
    }
    RSR_REQUIRE(st == RSR_OK, "%s (%d,%d)->(%d,%d): status %d, the optimum is %.4f", what, sx, sy,
                gx, gy, st, want);
    RSR_REQUIRE(fabs(rsr_path_cost(path) - want) < 1e-6, "%s (%d,%d)->(%d,%d): cost %.6f, not %.6f",
                what, sx, sy, gx, gy, rsr_path_cost(path), want);
    const char *fault =
        oracle_check_walk(g, s->w, s->h, s->eight, sx, sy, gx, gy, rsr_path_points(path),
                          rsr_path_size(path), rsr_path_cost(path));
    RSR_REQUIRE(!fault, "%s (%d,%d)->(%d,%d): %s", what, sx, sy, gx, gy, fault);
}

/* A random cell, free in g more often than not. */
static int pick_cell(world *s, const uint8_t *g) {
    int c = oracle_below(&s->rng, s->w * s->h);
    for (int tries = 0; tries < 8 && g[c]; ++tries) c = oracle_below(&s->rng, s->w * s->h);
    return c;
}

/* Drives a sliced query to its end in steps of random sizes. */
static rsr_status run_sliced(world *s, rsr_status st, rsr_path *path) {
    while (st == RSR_IN_PROGRESS) {
        const uint64_t steps = 1 + (uint64_t)oracle_below(&s->rng, 40);
        st = oracle_below(&s->rng, 4) == 0 ? rsr_find_path_step_timed(s->map, path, steps, 0)
                                           : rsr_find_path_step(s->map, path, steps);
    }
    return st;
}

/* Queries of one-cell agents from a few starts, by every algorithm, by
 * slices, nearest and batch. */
static void check_queries(world *s, rsr_path *path, const char *after) {
    static double dist[MAX_CELLS];
    for (int q = 0; q < 3; ++q) {
        const int a = pick_cell(s, s->b), sx = a % s->w, sy = a / s->w;
        if (s->b[a]) {
            RSR_REQUIRE(rsr_find_path(s->map, sx, sy, 0, 0, path) == RSR_ERR_BLOCKED,
                        "after %s: a blocked start", after);
            continue;
        }
        oracle_dijkstra(s->b, s->w, s->h, s->eight, sx, sy, dist);
        rsr_query batch[4];
        for (int k = 0; k < 4; ++k) {
            const int g = pick_cell(s, s->b), gx = g % s->w, gy = g / s->w;
            batch[k] = (rsr_query){sx, sy, gx, gy};
            if (s->b[g]) {
                RSR_REQUIRE(rsr_find_path(s->map, sx, sy, gx, gy, path) == RSR_ERR_BLOCKED,
                            "after %s: a blocked goal", after);
                continue;
            }
            RSR_REQUIRE(rsr_map_connected(s->map, sx, sy, gx, gy) == (dist[g] >= 0),
                        "after %s: rsr_map_connected (%d,%d)-(%d,%d)", after, sx, sy, gx, gy);
            for (int algo = RSR_ALGORITHM_AUTO; algo <= RSR_ALGORITHM_JPS_LANDMARKS; ++algo) {
                const rsr_status st =
                    rsr_find_path_with(s->map, sx, sy, gx, gy, (rsr_algorithm)algo, path);
                if (!answers(s->map, (rsr_algorithm)algo)) {
                    RSR_REQUIRE(st == RSR_ERR_NOT_PREPROCESSED, "after %s: algorithm %d status %d",
                                after, algo, st);
                    continue;
                }
                check_answer(s, s->b, dist, sx, sy, gx, gy, st, path, "one-shot");
            }
            /* Sliced, by a random algorithm the map answers. */
            rsr_algorithm algo =
                (rsr_algorithm)oracle_below(&s->rng, RSR_ALGORITHM_JPS_LANDMARKS + 1);
            if (!answers(s->map, algo)) algo = RSR_ALGORITHM_AUTO;
            rsr_status st = rsr_find_path_begin(s->map, sx, sy, gx, gy, algo, path);
            check_answer(s, s->b, dist, sx, sy, gx, gy, run_sliced(s, st, path), path, "sliced");
        }
        /* Nearest: towards any cell, blocked or cut off included. */
        const int g = oracle_below(&s->rng, s->w * s->h), gx = g % s->w, gy = g / s->w;
        int partial = -1;
        const rsr_status st =
            rsr_find_path_nearest(s->map, sx, sy, gx, gy, RSR_ALGORITHM_AUTO, path, &partial);
        RSR_REQUIRE(st == RSR_OK, "after %s: nearest status %d", after, st);
        int best = -1;
        double best_d2 = 0;
        for (int c = 0; c < s->w * s->h; ++c) { /* row-major: ties go to the row, then column */
            if (dist[c] < 0) continue;
            const double dx = c % s->w - gx, dy = c / s->w - gy, d2 = dx * dx + dy * dy;
            if (best < 0 || d2 < best_d2 || (d2 == best_d2 && dist[c] < dist[best] - 1e-9)) {
                best = c;
                best_d2 = d2;
            }
        }
        RSR_REQUIRE(partial == (best != g), "after %s: nearest partial %d", after, partial);
        const rsr_point *pts = rsr_path_points(path);
        const size_t n = rsr_path_size(path);
        RSR_REQUIRE(n > 0 && pts[n - 1].x == best % s->w && pts[n - 1].y == best / s->w,
                    "after %s: nearest to (%d,%d) ends away from (%d,%d)", after, gx, gy,
                    best % s->w, best / s->w);
        check_answer(s, s->b, dist, sx, sy, best % s->w, best / s->w, st, path, "nearest");
        /* A batch on two threads answers as the one-shot queries. */
        double costs[4];
        rsr_status statuses[4];
        ck_assert_int_eq(rsr_find_paths(s->map, batch, 4, NULL, costs, statuses, 2), RSR_OK);
        for (int k = 0; k < 4; ++k) {
            const int gk = batch[k].gy * s->w + batch[k].gx;
            if (s->b[gk]) {
                RSR_REQUIRE(statuses[k] == RSR_ERR_BLOCKED, "after %s: batch blocked goal", after);
                continue;
            }
            RSR_REQUIRE(statuses[k] == (dist[gk] >= 0 ? RSR_OK : RSR_ERR_NO_PATH),
                        "after %s: batch status %d", after, statuses[k]);
            if (dist[gk] >= 0)
                RSR_REQUIRE(fabs(costs[k] - dist[gk]) < 1e-6, "after %s: batch cost %.6f, not %.6f",
                            after, costs[k], dist[gk]);
        }
    }
}

/* Queries of every enabled agent size above 1, one-shot and sliced. */
static void check_sized_queries(world *s, rsr_path *path, const char *after) {
    static uint8_t g[MAX_CELLS];
    static double dist[MAX_CELLS];
    for (int k = 2; k <= SIZES; ++k) {
        RSR_REQUIRE(rsr_map_agent_size_enabled(s->map, k) == s->sizes[k],
                    "after %s: size %d enabled %d", after, k, !s->sizes[k]);
        if (!s->sizes[k]) {
            RSR_REQUIRE(rsr_find_path_sized(s->map, 0, 0, 0, 0, k, path) ==
                            RSR_ERR_INVALID_ARGUMENT,
                        "after %s: size %d not enabled", after, k);
            continue;
        }
        inflate(s, k, g);
        for (int q = 0; q < 2; ++q) {
            const int a = pick_cell(s, g), b = pick_cell(s, g);
            const int sx = a % s->w, sy = a / s->w, gx = b % s->w, gy = b / s->w;
            for (int c = 0; c < s->w * s->h; ++c)
                RSR_REQUIRE(rsr_map_agent_fits(s->map, c % s->w, c / s->w, k) == !g[c],
                            "after %s: size %d fits at (%d,%d)", after, k, c % s->w, c / s->w);
            rsr_status st = rsr_find_path_sized(s->map, sx, sy, gx, gy, k, path);
            if (g[a] || g[b]) {
                RSR_REQUIRE(st == RSR_ERR_BLOCKED, "after %s: size %d unusable anchor: %d", after,
                            k, st);
                continue;
            }
            oracle_dijkstra(g, s->w, s->h, s->eight, sx, sy, dist);
            check_answer(s, g, dist, sx, sy, gx, gy, st, path, "sized");
            rsr_algorithm algo =
                (rsr_algorithm)oracle_below(&s->rng, RSR_ALGORITHM_JPS_LANDMARKS + 1);
            if (!answers(s->map, algo)) algo = RSR_ALGORITHM_AUTO;
            st = rsr_find_path_begin_sized(s->map, sx, sy, gx, gy, k, algo, path);
            check_answer(s, g, dist, sx, sy, gx, gy, run_sliced(s, st, path), path, "sliced sized");
        }
    }
}

/* A random cell or region update, mirrored in s; returns its name. */
static const char *update(world *s, int region) {
    oracle_rng *r = &s->rng;
    if (!region) {
        const int c = oracle_below(r, s->w * s->h);
        const int v = oracle_below(r, 3) == 0 ? s->b[c] : !s->b[c]; /* no-ops too */
        ck_assert_int_eq(rsr_update_cell(s->map, c % s->w, c / s->w, v), RSR_OK);
        s->b[c] = (uint8_t)v;
        return "rsr_update_cell";
    }
    {
        /* A region: a wall, a gap, or mixed cells. */
        const int rw = 1 + oracle_below(r, 6), rh = 1 + oracle_below(r, 6);
        const int x = oracle_below(r, s->w - rw + 1), y = oracle_below(r, s->h - rh + 1);
        uint8_t cells[36];
        const int fill = oracle_below(r, 3);
        for (int j = 0; j < rh; ++j)
            for (int i = 0; i < rw; ++i) {
                cells[j * rw + i] = (uint8_t)(fill == 2 ? oracle_below(r, 2) : fill);
                s->b[(y + j) * s->w + x + i] = cells[j * rw + i];
            }
        ck_assert_int_eq(rsr_update_region(s->map, x, y, rw, rh, cells), RSR_OK);
        return "rsr_update_region";
    }
}

/* One random change of the map, mirrored in s; returns its name. */
static const char *change(world *s) {
    oracle_rng *r = &s->rng;
    const int what = oracle_below(r, 100);
    if (what < 65) return update(s, what >= 40);
    if (what < 72) {
        const int k = 2 + oracle_below(r, SIZES - 1);
        if (s->sizes[k]) {
            ck_assert_int_eq(rsr_map_disable_agent_size(s->map, k), RSR_OK);
            s->sizes[k] = 0;
            return "rsr_map_disable_agent_size";
        }
        ck_assert_int_eq(rsr_map_enable_agent_size(s->map, k), RSR_OK);
        s->sizes[k] = 1;
        return "rsr_map_enable_agent_size";
    }
    if (what < 80) {
        static const rsr_option options[] = {RSR_OPTION_PERIMETER_REDUCTION,
                                             RSR_OPTION_ONLINE_PRUNING,
                                             RSR_OPTION_MERGE_RECTANGLES,
                                             RSR_OPTION_RUN_ENDS,
                                             RSR_OPTION_PARALLEL_PREPROCESS,
                                             RSR_OPTION_RECTANGLES,
                                             RSR_OPTION_LANDMARKS};
        const rsr_option o = options[oracle_below(r, 7)];
        ck_assert_int_eq(rsr_map_set_option(s->map, o, oracle_below(r, 2)), RSR_OK);
        return "rsr_map_set_option";
    }
    if (what < 90) {
        const uint64_t budgets[] = {0, 1000, 100000, UINT64_MAX};
        const rsr_status st = rsr_map_maintain(s->map, budgets[oracle_below(r, 4)]);
        RSR_REQUIRE(st == RSR_OK || st == RSR_IN_PROGRESS, "rsr_map_maintain: %d", st);
        return "rsr_map_maintain";
    }
    if (what < 96) {
        ck_assert_int_eq(rsr_preprocess(s->map), RSR_OK);
        return "rsr_preprocess";
    }
    rsr_map *copy = NULL;
    ck_assert_int_eq(rsr_map_copy(s->map, &copy), RSR_OK);
    rsr_map_destroy(s->map);
    s->map = copy;
    return "rsr_map_copy";
}

/* A sliced search under way when the map changes stops with
 * RSR_ERR_MAP_CHANGED instead of answering on the new map. */
static void check_interrupted(world *s, rsr_path *path) {
    const int a = pick_cell(s, s->b), b = pick_cell(s, s->b);
    if (s->b[a] || s->b[b] || a == b) return;
    rsr_status st = rsr_find_path_begin(s->map, a % s->w, a / s->w, b % s->w, b / s->w,
                                        RSR_ALGORITHM_AUTO, path);
    if (st != RSR_IN_PROGRESS) return;
    const int c = pick_cell(s, s->b); /* a real change: the cell flips */
    s->b[c] = !s->b[c];
    ck_assert_int_eq(rsr_update_cell(s->map, c % s->w, c / s->w, s->b[c]), RSR_OK);
    st = rsr_find_path_step(s->map, path, UINT64_MAX);
    RSR_REQUIRE(st == RSR_ERR_MAP_CHANGED, "a sliced search across an update: status %d", st);
}

static void churn_one(uint64_t seed, int changes) {
    world *s = calloc(1, sizeof *s);
    ck_assert_ptr_nonnull(s);
    s->rng.state = seed * 0x9e3779b97f4a7c15ull + 1;
    s->eight = (int)(seed & 1);
    s->w = 8 + oracle_below(&s->rng, MAX_SIDE - 7);
    s->h = 8 + oracle_below(&s->rng, MAX_SIDE - 7);
    fill_walled(&s->rng, s->w, s->h, s->b);
    ck_assert_int_eq(rsr_map_create(s->w, s->h, s->b,
                                    s->eight ? RSR_NEIGHBORHOOD_8 : RSR_NEIGHBORHOOD_4, &s->map),
                     RSR_OK);
    if (oracle_below(&s->rng, 2)) ck_assert_int_eq(rsr_preprocess(s->map), RSR_OK);
    rsr_path *path = NULL;
    ck_assert_int_eq(rsr_path_create(&path), RSR_OK);
    check_components(s, "rsr_map_create");
    for (int i = 0; i < changes; ++i) {
        const char *after = change(s);
        check_components(s, after);
        if (oracle_below(&s->rng, 3) == 0) {
            check_queries(s, path, after);
            check_sized_queries(s, path, after);
        }
        if (oracle_below(&s->rng, 10) == 0) check_interrupted(s, path);
    }
    rsr_path_destroy(path);
    rsr_map_destroy(s->map);
    free(s);
}

START_TEST(every_change_then_every_query) {
    const int maps = (int)(60 * test_scale()) + 1;
    for (int m = 0; m < maps; ++m) churn_one((uint64_t)_i * 100000 + (uint64_t)m, 40);
}
END_TEST

/* Components only, on many maps: region and cell updates in turn, the
 * labels checked after each. */
START_TEST(components_under_region_and_cell_updates) {
    const int maps = (int)(2500 * test_scale()) + 1;
    world *s = calloc(1, sizeof *s);
    ck_assert_ptr_nonnull(s);
    for (int m = 0; m < maps; ++m) {
        s->rng.state = ((uint64_t)_i << 32 | (uint64_t)m) * 0xd1b54a32d192ed03ull + 7;
        s->eight = (int)(m & 1);
        s->w = 12 + oracle_below(&s->rng, MAX_SIDE - 11);
        s->h = 12 + oracle_below(&s->rng, MAX_SIDE - 11);
        fill_walled(&s->rng, s->w, s->h, s->b);
        const rsr_status made = rsr_map_create(
            s->w, s->h, s->b, s->eight ? RSR_NEIGHBORHOOD_8 : RSR_NEIGHBORHOOD_4, &s->map);
        ck_assert_msg(made == RSR_OK, "map %d: %s", m, rsr_last_error());
        for (int i = 0; i < 12; ++i) {
            /* Regions of every kind and cells, in turn at random. */
            check_components(s, update(s, oracle_below(&s->rng, 2)));
        }
        rsr_map_destroy(s->map);
    }
    free(s);
}
END_TEST

static Suite *dynamic_suite(void) {
    Suite *s = suite_create("dynamic");
    TCase *tc = tcase_create("dynamic");
    tcase_set_timeout(tc, 900);
    tcase_add_loop_test(tc, every_change_then_every_query, 0, 4);
    tcase_add_loop_test(tc, components_under_region_and_cell_updates, 0, 4);
    suite_add_tcase(s, tc);
    return s;
}

RSR_CHECK_MAIN(dynamic_suite)
