/* SPDX-License-Identifier: MIT
 * A large map with and without the rectangle decomposition
 * (RSR_OPTION_RECTANGLES), in one process: a Moving AI map scaled so that
 * each cell becomes K x K, then for each setting, twice and alternated:
 * rsr_map_create and rsr_preprocess (wall time; the preprocess also by the
 * process's CPU time, which counts the second thread of a large build),
 * bytes per cell, the default search, random toggles (each a random cell
 * set to its opposite state, as rsr-bench --updates does; median and 99th
 * percentile) and random queries between cells of one component after them
 * (mean; both settings must agree on every cost). Each update and query is
 * timed by the steady clock, which needs no system call (a read of the
 * thread's CPU clock is one, and on this project's benchmark machine every
 * system call empties the TLB, which slowed the update after it by as much
 * as the update itself took); the toggles and the queries as blocks by the
 * thread's CPU time, whose excess of wall time (preemption) comes off the
 * longest samples, as rsr-bench does (bench/measure.hpp).
 *   rsr-bench-large MAP K [TOGGLES [QUERIES]]   (default 1000 toggles, 100 queries) */
#define _POSIX_C_SOURCE 199309L
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <rsr.h>

#include "bench_c.h"

/* The samples of a block timed from `cpu0` (thread CPU us) on: what they
 * add up to beyond the CPU time the thread ran (it was preempted) comes off
 * the longest, none below the median. Sorts `us`. */
static void end_block(double cpu0, double *us, int n) {
    const double ran = clock_us(CLOCK_THREAD_CPUTIME_ID) - cpu0;
    double sum = 0;
    for (int i = 0; i < n; ++i) sum += us[i];
    qsort(us, (size_t)n, sizeof(double), by_value);
    double excess = sum - ran;
    if (excess <= (0.01 * ran > 2.0 ? 0.01 * ran : 2.0)) return; /* noise, not preemption */
    const double floor = us[n / 2];
    for (int i = n - 1; i > n / 2 && excess > 0; --i) {
        const double take = us[i] - floor < excess ? us[i] - floor : excess;
        us[i] -= take;
        excess -= take;
    }
}

static int fail(const char *what) {
    fprintf(stderr, "rsr-bench-large: %s: %s\n", what, rsr_last_error());
    return 1;
}

int main(int argc, char **argv) {
    if (argc < 3) {
        fprintf(stderr, "usage: rsr-bench-large MAP K [TOGGLES [QUERIES]]\n");
        return 2;
    }
    const int k = atoi(argv[2]);
    const int toggles = argc > 3 ? atoi(argv[3]) : 1000, queries = argc > 4 ? atoi(argv[4]) : 100;
    if (k < 1 || toggles < 1 || queries < 1) {
        fprintf(stderr, "rsr-bench-large: K, TOGGLES and QUERIES must be positive\n");
        return 2;
    }
    rsr_map *small = NULL;
    if (rsr_map_load(argv[1], RSR_NEIGHBORHOOD_8, &small) != RSR_OK) return fail(argv[1]);
    const int32_t w = rsr_map_width(small) * k, h = rsr_map_height(small) * k;
    const size_t cells = (size_t)w * (size_t)h;
    uint8_t *base = malloc(cells), *now = malloc(cells);
    double *update_us = malloc(sizeof(double) * (size_t)toggles);
    double *costs = malloc(sizeof(double) * (size_t)queries);
    double *query_us = malloc(sizeof(double) * (size_t)queries);
    uint32_t(*pairs)[4] = malloc(sizeof(*pairs) * (size_t)queries);
    if (!base || !now || !update_us || !costs || !query_us || !pairs) return 2;
    for (int32_t y = 0; y < h; ++y)
        for (int32_t x = 0; x < w; ++x)
            base[(size_t)y * (size_t)w + (size_t)x] =
                (uint8_t)rsr_map_is_blocked(small, x / k, y / k);
    rsr_map_destroy(small);
    printf("%s x%d (%dx%d), %d toggles, %d queries after them\n", argv[1], k, w, h, toggles,
           queries);
    printf("%-10s %9s %9s %9s %8s %5s %9s %9s %10s\n", "rectangles", "create_s", "prep_s",
           "prep_cpu", "B/cell", "dflt", "upd_med", "upd_p99", "query_us");
    int have_costs = 0;
    for (int round = 0; round < 4; ++round) {
        const int rectangles = round % 2 == 0; /* on, off, on, off */
        memcpy(now, base, cells);
        rsr_map *map = NULL;
        rsr_path *path = NULL;
        const double c0 = clock_us(CLOCK_MONOTONIC);
        if (rsr_map_create(w, h, now, RSR_NEIGHBORHOOD_8, &map) != RSR_OK) return fail("create");
        const double c1 = clock_us(CLOCK_MONOTONIC);
        if (rsr_map_set_option(map, RSR_OPTION_RECTANGLES, rectangles) != RSR_OK)
            return fail("option");
        const double p0 = clock_us(CLOCK_MONOTONIC), q0 = clock_us(CLOCK_PROCESS_CPUTIME_ID);
        if (rsr_preprocess(map) != RSR_OK) return fail("preprocess");
        const double p1 = clock_us(CLOCK_MONOTONIC), q1 = clock_us(CLOCK_PROCESS_CPUTIME_ID);
        uint64_t bytes = 0, algorithm = 0;
        rsr_map_get_stat(map, RSR_MAP_STAT_MEMORY_BYTES, &bytes);
        rsr_map_get_stat(map, RSR_MAP_STAT_DEFAULT_ALGORITHM, &algorithm);
        bench_rng rng = {2011};
        double cpu0 = clock_us(CLOCK_THREAD_CPUTIME_ID);
        for (int i = 0; i < toggles; ++i) {
            const uint32_t x = rng_below(&rng, (uint32_t)w), y = rng_below(&rng, (uint32_t)h);
            uint8_t *cell = &now[(size_t)y * (size_t)w + x];
            const double t0 = clock_us(CLOCK_MONOTONIC);
            if (rsr_update_cell(map, (int32_t)x, (int32_t)y, !*cell) != RSR_OK)
                return fail("update");
            update_us[i] = clock_us(CLOCK_MONOTONIC) - t0;
            *cell = !*cell;
        }
        end_block(cpu0, update_us, toggles);
        if (rsr_path_create(&path) != RSR_OK) return fail("path");
        for (int i = 0; i < queries; ++i) {
            do {
                pairs[i][0] = rng_below(&rng, (uint32_t)w),
                pairs[i][1] = rng_below(&rng, (uint32_t)h);
                pairs[i][2] = rng_below(&rng, (uint32_t)w),
                pairs[i][3] = rng_below(&rng, (uint32_t)h);
            } while (now[(size_t)pairs[i][1] * (size_t)w + pairs[i][0]] ||
                     now[(size_t)pairs[i][3] * (size_t)w + pairs[i][2]] ||
                     rsr_map_component(map, (int32_t)pairs[i][0], (int32_t)pairs[i][1]) !=
                         rsr_map_component(map, (int32_t)pairs[i][2], (int32_t)pairs[i][3]));
        }
        cpu0 = clock_us(CLOCK_THREAD_CPUTIME_ID);
        for (int i = 0; i < queries; ++i) {
            const double t0 = clock_us(CLOCK_MONOTONIC);
            const rsr_status st = rsr_find_path(map, (int32_t)pairs[i][0], (int32_t)pairs[i][1],
                                                (int32_t)pairs[i][2], (int32_t)pairs[i][3], path);
            query_us[i] = clock_us(CLOCK_MONOTONIC) - t0;
            if (st != RSR_OK) return fail("query");
            if (have_costs && fabs(rsr_path_cost(path) - costs[i]) > 1e-6) {
                fprintf(stderr, "rsr-bench-large: query %d costs %.6f, %.6f before\n", i,
                        rsr_path_cost(path), costs[i]);
                return 1;
            }
            costs[i] = rsr_path_cost(path);
        }
        end_block(cpu0, query_us, queries);
        double query_mean = 0;
        for (int i = 0; i < queries; ++i) query_mean += query_us[i] / queries;
        have_costs = 1;
        printf("%-10s %9.2f %9.2f %9.2f %8.2f %5llu %9.2f %9.2f %10.1f\n",
               rectangles ? "on" : "off", (c1 - c0) / 1e6, (p1 - p0) / 1e6, (q1 - q0) / 1e6,
               (double)bytes / (double)cells, (unsigned long long)algorithm, update_us[toggles / 2],
               update_us[(size_t)((double)toggles * 0.99)], query_mean);
        fflush(stdout);
        rsr_path_destroy(path);
        rsr_map_destroy(map);
    }
    free(base);
    free(now);
    free(update_us);
    free(costs);
    free(query_us);
    free(pairs);
    return 0;
}
