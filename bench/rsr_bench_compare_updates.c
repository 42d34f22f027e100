/* SPDX-License-Identifier: MIT
 * Two builds of librsr on the same updates in one process, paired, as
 * rsr-bench-compare-builds pairs queries: what a change did to rsr_update_cell,
 * without the noise between two programs (on this project's machine two
 * runs of one program differ by up to 15% at 8192^2).
 *
 *   rsr-bench-compare-updates LIB_A LIB_B MAP K TOGGLES
 *
 * MAP (a Moving AI map, 8-connected) scaled so that each cell becomes K x
 * K; each build creates and preprocesses it, then both get the same
 * TOGGLES random toggles (a random cell set to its opposite state, not
 * undone, as rsr-bench-large does), each toggle applied to both maps in turn,
 * the build that goes first alternating, and the cell's component read
 * after each (untimed). Each update is timed by the
 * steady clock (no system call: bench/measure.hpp says why). Prints each
 * build's median, 99th percentile and maximum, and B / A of the medians;
 * exits 1 when the two maps then answer a query differently. */
#define _GNU_SOURCE
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "bench_c.h"
#include "dl_build.h"

int main(int argc, char **argv) {
    if (argc != 6) {
        fprintf(stderr, "usage: rsr-bench-compare-updates LIB_A LIB_B MAP K TOGGLES\n");
        return 2;
    }
    build b[2];
    bench_rng rng = {2011};
    open_build(&b[0], argv[1], "rsr-bench-compare-updates");
    open_build(&b[1], argv[2], "rsr-bench-compare-updates");
    const int k = atoi(argv[4]), toggles = atoi(argv[5]);
    if (k < 1 || toggles < 1) {
        fprintf(stderr, "rsr-bench-compare-updates: K and TOGGLES must be positive\n");
        return 2;
    }
    void *small = NULL;
    if (b[0].load(argv[3], 8 /* RSR_NEIGHBORHOOD_8 */, &small) != 0) {
        fprintf(stderr, "rsr-bench-compare-updates: cannot load %s\n", argv[3]);
        return 2;
    }
    const int32_t w = b[0].width(small) * k, h = b[0].height(small) * k;
    uint8_t *cells = malloc((size_t)w * (size_t)h);
    double *us[2] = {malloc(sizeof(double) * (size_t)toggles),
                     malloc(sizeof(double) * (size_t)toggles)};
    if (!cells || !us[0] || !us[1]) return 2;
    for (int32_t y = 0; y < h; ++y)
        for (int32_t x = 0; x < w; ++x)
            cells[(size_t)y * (size_t)w + (size_t)x] =
                (uint8_t)b[0].is_blocked(small, x / k, y / k);
    b[0].destroy(small);
    void *map[2];
    for (int i = 0; i < 2; ++i)
        if (b[i].create(w, h, cells, 8, &map[i]) != 0 || b[i].preprocess(map[i]) != 0) {
            fprintf(stderr, "rsr-bench-compare-updates: cannot create and preprocess the map\n");
            return 2;
        }
    for (int t = 0; t < toggles; ++t) {
        const uint32_t x = rng_below(&rng, (uint32_t)w), y = rng_below(&rng, (uint32_t)h);
        uint8_t *cell = &cells[(size_t)y * (size_t)w + x];
        *cell = !*cell;
        for (int turn = 0; turn < 2; ++turn) {
            const int i = (t & 1) ? 1 - turn : turn;
            const double t0 = clock_us(CLOCK_MONOTONIC);
            if (b[i].update(map[i], (int32_t)x, (int32_t)y, *cell) != 0) {
                fprintf(stderr, "rsr-bench-compare-updates: an update failed\n");
                return 2;
            }
            us[i][t] = clock_us(CLOCK_MONOTONIC) - t0;
            /* Untimed, as a game's next query would: labels an update left
             * stale are computed again here, not skipped by the updates
             * after it. */
            if (b[i].component) (void)b[i].component(map[i], (int32_t)x, (int32_t)y);
        }
    }
    /* The two maps must answer alike after the same updates. */
    void *path[2];
    if (b[0].path_create(&path[0]) != 0 || b[1].path_create(&path[1]) != 0) return 2;
    int wrong = 0;
    for (int q = 0; q < 20; ++q) {
        const int32_t sx = (int32_t)rng_below(&rng, (uint32_t)w),
                      sy = (int32_t)rng_below(&rng, (uint32_t)h);
        const int32_t gx = (int32_t)rng_below(&rng, (uint32_t)w),
                      gy = (int32_t)rng_below(&rng, (uint32_t)h);
        double c[2];
        for (int i = 0; i < 2; ++i)
            c[i] = b[i].find_path(map[i], sx, sy, gx, gy, path[i]) == 0 ? b[i].cost(path[i]) : -1;
        if (fabs(c[0] - c[1]) > 1e-6) {
            fprintf(stderr, "(%d,%d)-(%d,%d): A %.6f, B %.6f\n", sx, sy, gx, gy, c[0], c[1]);
            ++wrong;
        }
    }
    double median[2], p99[2], most[2];
    for (int i = 0; i < 2; ++i) {
        qsort(us[i], (size_t)toggles, sizeof(double), by_value);
        median[i] = us[i][toggles / 2];
        p99[i] = us[i][(size_t)((double)toggles * 0.99)];
        most[i] = us[i][toggles - 1];
        b[i].path_destroy(path[i]);
        b[i].destroy(map[i]);
        free(us[i]);
    }
    free(cells);
    printf("%s x%d, %d toggles: A median %.2f us, p99 %.2f, max %.1f; B median %.2f us, "
           "p99 %.2f, max %.1f; B/A %.3f (%d of 20 queries differ)\n",
           argv[3], k, toggles, median[0], p99[0], most[0], median[1], p99[1], most[1],
           median[1] / median[0], wrong);
    return wrong ? 1 : 0;
}
