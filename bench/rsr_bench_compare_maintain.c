/* SPDX-License-Identifier: MIT
 * rsr_map_maintain under a frame budget, as a game drives it, for two
 * builds of librsr in one process (as rsr-compare-updates pairs updates):
 *
 *   rsr-bench-compare-maintain LIB_A LIB_B MAP K [TOGGLES]
 *
 * MAP (a Moving AI map, 8-connected) scaled so that each cell becomes K x
 * K. Each build creates and preprocesses it, then toggles TOGGLES (1,000)
 * random cells, one rsr_update_cell each (the same cells for both). Then,
 * for a frame budget of 1, 2 and 16 ms, on a copy of the churned map: one
 * rsr_map_maintain(copy, budget) a frame until it returns RSR_OK or 1,000
 * frames have passed, and after each call 8 AUTO queries timed (in the
 * first 250 frames of the backlog, each on its second run). Prints for each build and budget: the
 * longest call, the frames to done, the calls' time in all, the backlog's
 * work (one rsr_map_maintain(copy, UINT64_MAX) on another copy), and the
 * mean query time during the backlog against the same queries on a fresh
 * rsr_preprocess of the same cells (by the same build). The builds take
 * turns, budget by budget. Exits 1 when the two builds' maintained maps
 * answer a query at different costs. */
#define _GNU_SOURCE
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "bench_c.h"
#include "dl_build.h"

enum { kFrames = 1000, kQueryFrames = 250, kQueriesPerFrame = 8, kPairs = 512 };

typedef struct lib {
    build b;
    int (*maintain)(void *, uint64_t);
    int (*copy)(const void *, void **);
} lib;

/* A query's time on its second run (the first brings its cells into the
 * caches: what is compared is the structures, not what the maintenance
 * before it evicted). */
static double query_us(lib *l, void *map, void *path, const int32_t *q) {
    double t = 0;
    for (int run = 0; run < 2; ++run) {
        const double t0 = clock_us(CLOCK_MONOTONIC);
        l->b.find_path_with(map, q[0], q[1], q[2], q[3], 0 /* RSR_ALGORITHM_AUTO */, path);
        t = clock_us(CLOCK_MONOTONIC) - t0;
    }
    return t;
}

int main(int argc, char **argv) {
    if (argc != 5 && argc != 6) {
        fprintf(stderr, "usage: rsr-bench-compare-maintain LIB_A LIB_B MAP K [TOGGLES]\n");
        return 2;
    }
    lib libs[2];
    for (int i = 0; i < 2; ++i) {
        open_build(&libs[i].b, argv[1 + i], "rsr-bench-compare-maintain");
        *(void **)&libs[i].maintain = dlsym(libs[i].b.so, "rsr_map_maintain");
        *(void **)&libs[i].copy = dlsym(libs[i].b.so, "rsr_map_copy");
        if (!libs[i].maintain || !libs[i].copy) {
            fprintf(stderr, "rsr-bench-compare-maintain: %s has no rsr_map_maintain\n",
                    argv[1 + i]);
            return 2;
        }
    }
    const int k = atoi(argv[4]), toggles = argc == 6 ? atoi(argv[5]) : 1000;
    if (k < 1 || toggles < 0) {
        fprintf(stderr, "rsr-bench-compare-maintain: K must be positive\n");
        return 2;
    }
    void *small = NULL;
    if (libs[0].b.load(argv[3], 8 /* RSR_NEIGHBORHOOD_8 */, &small) != 0) {
        fprintf(stderr, "rsr-bench-compare-maintain: cannot load %s\n", argv[3]);
        return 2;
    }
    const int32_t w = libs[0].b.width(small) * k, h = libs[0].b.height(small) * k;
    uint8_t *cells = malloc((size_t)w * (size_t)h);
    if (!cells) return 2;
    for (int32_t y = 0; y < h; ++y)
        for (int32_t x = 0; x < w; ++x)
            cells[(size_t)y * (size_t)w + (size_t)x] =
                (uint8_t)libs[0].b.is_blocked(small, x / k, y / k);
    libs[0].b.destroy(small);
    void *map[2], *path[2];
    for (int i = 0; i < 2; ++i)
        if (libs[i].b.create(w, h, cells, 8, &map[i]) != 0 || libs[i].b.preprocess(map[i]) != 0 ||
            libs[i].b.path_create(&path[i]) != 0) {
            fprintf(stderr, "rsr-bench-compare-maintain: cannot create and preprocess the map\n");
            return 2;
        }
    /* The churn: the same random cells flipped on both, one update each. */
    bench_rng rng = {2011};
    for (int t = 0; t < toggles; ++t) {
        const uint32_t x = rng_below(&rng, (uint32_t)w), y = rng_below(&rng, (uint32_t)h);
        uint8_t *cell = &cells[(size_t)y * (size_t)w + x];
        *cell = !*cell;
        for (int i = 0; i < 2; ++i)
            if (libs[i].b.update(map[i], (int32_t)x, (int32_t)y, *cell) != 0) return 2;
    }
    /* Query pairs of free cells joined by a path (a pair in two components
     * is answered by the labels alone, in either state). */
    int32_t pairs[kPairs][4];
    for (int p = 0; p < kPairs; ++p) {
        int32_t *q = pairs[p];
        do {
            do {
                q[0] = (int32_t)rng_below(&rng, (uint32_t)w),
                q[1] = (int32_t)rng_below(&rng, (uint32_t)h);
            } while (cells[(size_t)q[1] * (size_t)w + (size_t)q[0]]);
            do {
                q[2] = (int32_t)rng_below(&rng, (uint32_t)w),
                q[3] = (int32_t)rng_below(&rng, (uint32_t)h);
            } while (cells[(size_t)q[3] * (size_t)w + (size_t)q[2]]);
        } while (libs[0].b.find_path_with(map[0], q[0], q[1], q[2], q[3], 0, path[0]) != 0);
    }
    /* Each build's fresh preprocess of the churned cells: every pair's time. */
    static double fresh_us[2][kPairs];
    for (int i = 0; i < 2; ++i) {
        void *fresh;
        if (libs[i].b.create(w, h, cells, 8, &fresh) != 0 || libs[i].b.preprocess(fresh) != 0)
            return 2;
        for (int p = 0; p < kPairs; ++p)
            fresh_us[i][p] = query_us(&libs[i], fresh, path[i], pairs[p]);
        libs[i].b.destroy(fresh);
    }
    printf("map %s x%d (%dx%d), %d toggles\n", argv[3], k, (int)w, (int)h, toggles);
    printf("%-6s %-5s %10s %8s %10s %10s %9s %12s\n", "budget", "build", "longest_ms", "frames",
           "calls_ms", "backlog_ms", "work/bud", "query_ratio");
    const double budgets_ms[] = {1, 2, 16};
    int wrong = 0;
    for (int bi = 0; bi < 3; ++bi) {
        for (int turn = 0; turn < 2; ++turn) {
            const int i = (bi & 1) ? 1 - turn : turn;
            lib *l = &libs[i];
            const uint64_t budget = (uint64_t)(budgets_ms[bi] * 1e6);
            /* The backlog's work: one unbounded call on a copy. */
            void *once;
            if (l->copy(map[i], &once) != 0) return 2;
            const double t0 = clock_us(CLOCK_MONOTONIC);
            l->maintain(once, UINT64_MAX);
            const double backlog_ms = (clock_us(CLOCK_MONOTONIC) - t0) / 1e3;
            l->b.destroy(once);
            void *m;
            if (l->copy(map[i], &m) != 0) return 2;
            double longest = 0, calls = 0, during = 0, fresh = 0;
            int frames = 0, done = 0, asked = 0;
            while (frames < kFrames) {
                const double c0 = clock_us(CLOCK_MONOTONIC);
                const int st = l->maintain(m, budget);
                const double dt = clock_us(CLOCK_MONOTONIC) - c0;
                ++frames;
                calls += dt;
                if (dt > longest) longest = dt;
                if (st == 0) {
                    done = 1;
                    break;
                }
                if (frames <= kQueryFrames)
                    for (int q = 0; q < kQueriesPerFrame; ++q, ++asked) {
                        const int p = asked % kPairs;
                        during += query_us(l, m, path[i], pairs[p]);
                        fresh += fresh_us[i][p];
                    }
            }
            char frames_s[16], ratio_s[16];
            snprintf(frames_s, sizeof frames_s, done ? "%d" : ">%d", frames);
            if (asked) snprintf(ratio_s, sizeof ratio_s, "%.2f", during / fresh);
            else snprintf(ratio_s, sizeof ratio_s, "-");
            printf("%-6g %-5s %10.3f %8s %10.2f %10.2f %9.1f %12s\n", budgets_ms[bi], i ? "B" : "A",
                   longest / 1e3, frames_s, calls / 1e3, backlog_ms, backlog_ms / budgets_ms[bi],
                   ratio_s);
            fflush(stdout);
            l->b.destroy(m);
        }
    }
    /* The two churned maps answer alike. */
    for (int p = 0; p < 64; ++p) {
        const int32_t *q = pairs[p];
        const int a = libs[0].b.find_path_with(map[0], q[0], q[1], q[2], q[3], 0, path[0]);
        const int b = libs[1].b.find_path_with(map[1], q[0], q[1], q[2], q[3], 0, path[1]);
        if (a != b || (a == 0 && fabs(libs[0].b.cost(path[0]) - libs[1].b.cost(path[1])) > 1e-6))
            ++wrong;
    }
    if (wrong)
        fprintf(stderr, "rsr-bench-compare-maintain: the builds answer %d queries differently\n",
                wrong);
    for (int i = 0; i < 2; ++i) {
        libs[i].b.path_destroy(path[i]);
        libs[i].b.destroy(map[i]);
    }
    free(cells);
    return wrong ? 1 : 0;
}
