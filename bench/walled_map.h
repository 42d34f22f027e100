/* SPDX-License-Identifier: MIT
 * What the small C benchmark programs share: a monotonic clock, and the
 * square map of random obstacles with a gap-free wall down the middle
 * that rsr-bench-nopath and rsr-bench-nearest query across. */
#ifndef RSR_BENCH_WALLED_MAP_H
#define RSR_BENCH_WALLED_MAP_H

#include <stdint.h>
#include <time.h>

static inline double now_ns(void) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec * 1e9 + (double)t.tv_nsec;
}

/* The same linear congruential step as every program here. */
static inline unsigned next_seed(unsigned s) { return s * 1664525u + 1013904223u; }

/* n x n cells, each blocked with probability density / 256, then column
 * n / 2 blocked top to bottom. *seed advances. */
static inline void walled_map(uint8_t *blocked, int n, unsigned density, unsigned *seed) {
    for (int i = 0; i < n * n; ++i) {
        *seed = next_seed(*seed);
        blocked[i] = (*seed >> 24) < density;
    }
    for (int y = 0; y < n; ++y) blocked[y * n + n / 2] = 1;
}

#endif
