/* SPDX-License-Identifier: MIT
 * What the stand-alone C benchmark programs (rsr-bench-large,
 * rsr-bench-compare-builds, rsr-bench-compare-updates) share, and
 * rsr-bench's cache flush: one statement of each, header-only so that every
 * program stays a single file. Valid C99 and C++. */
#ifndef RSR_BENCH_C_H
#define RSR_BENCH_C_H

#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <time.h>

/* Microseconds on clock `id`. */
static inline double clock_us(clockid_t id) {
    struct timespec t;
    clock_gettime(id, &t);
    return (double)t.tv_sec * 1e6 + (double)t.tv_nsec / 1e3;
}

/* The toggles' and queries' generator (a 64-bit LCG, seeded 2011 by the
 * programs): the same seed gives rsr-bench-large and
 * rsr-bench-compare-updates the same cells. */
typedef struct bench_rng {
    uint64_t state;
} bench_rng;
static inline uint32_t rng_below(bench_rng *r, uint32_t n) {
    r->state = r->state * 6364136223846793005ull + 1442695040888963407ull;
    return (uint32_t)((r->state >> 33) % n);
}

/* qsort's order on doubles. */
static inline int by_value(const void *a, const void *b) {
    const double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* Reads and writes every cache line of more memory than the caches hold,
 * four times over, so that what runs next starts cold instead of
 * inheriting the data something before it warmed. Not memset: for a block
 * this large glibc's stores bypass the caches (non-temporal). Not once: the
 * last-level cache keeps lines that were used again over lines used once,
 * and after one pass the variant run right after RSR, which had read the
 * same map, was still 10% faster than after A* (bg512, JPS pruned; after
 * four passes any predecessor is within 5%). */
static inline void evict_caches(void) {
    static uint8_t *junk;
    const size_t size = (size_t)64 << 20;
    if (!junk && !(junk = (uint8_t *)calloc(size, 1))) return;
    for (int pass = 0; pass < 4; ++pass)
        for (size_t i = 0; i < size; i += 64) junk[i] = (uint8_t)(junk[i] + 1);
}

#endif
