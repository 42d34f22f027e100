/* SPDX-License-Identifier: MIT
 * An independent reference for the tests: plain Dijkstra on a raw grid and a
 * checker that a returned path is a legal walk of its reported cost. Shares
 * no code with the library on purpose. */
#ifndef RSR_TEST_ORACLE_H
#define RSR_TEST_ORACLE_H

#include <stddef.h>
#include <stdint.h>

#include "rsr.h"

#define ORACLE_UNREACHABLE (-1.0)

/* Distances from (sx, sy) to every cell of a width x height grid (blocked:
 * row-major, nonzero = blocked), under the Moving AI rules. dist receives
 * width*height values, ORACLE_UNREACHABLE where there is no path. */
void oracle_dijkstra(const uint8_t *blocked, int width, int height, int eight, int sx, int sy,
                     double *dist);

/* Checks points[0..n) is a legal walk from (sx, sy) to (gx, gy) whose
 * step costs sum to cost (within 1e-6). Returns NULL when it is, else a
 * static description of the first fault. */
const char *oracle_check_walk(const uint8_t *blocked, int width, int height, int eight, int sx,
                              int sy, int gx, int gy, const rsr_point *points, size_t n,
                              double cost);

/* A deterministic generator for the tests (xorshift64*). */
typedef struct oracle_rng {
    uint64_t state;
} oracle_rng;
uint32_t oracle_next(oracle_rng *rng);
int oracle_below(oracle_rng *rng, int n); /* uniform in [0, n) */

/* Fills a width x height grid with one of the map kinds below. */
enum oracle_map_kind {
    ORACLE_NOISE,    /* random obstacles, random density */
    ORACLE_ROOMS,    /* walls on a lattice with doors */
    ORACLE_DIAGONAL, /* diagonal walls with gaps */
    ORACLE_OPEN,     /* almost empty */
    ORACLE_MAZE,     /* 1-wide corridors */
    ORACLE_KINDS
};
void oracle_fill(oracle_rng *rng, int kind, int width, int height, uint8_t *blocked);

/* Set-up the tests share, through the library's public API: a map of one
 * kind (filled into blocked, which goes on describing it), in 8- or
 * 4-connected form, preprocessed when asked (NULL if the library refuses
 * either step); and n random cells toggled in the map and in blocked alike
 * (the first status other than RSR_OK, else RSR_OK). */
rsr_map *oracle_random_map(oracle_rng *rng, int kind, int width, int height, int eight,
                           int preprocess, uint8_t *blocked);
rsr_status oracle_toggle_cells(oracle_rng *rng, rsr_map *map, int width, int height, int n,
                               uint8_t *blocked);

/* A map of many components and rectangles, for the 16-bit label limits:
 * `isolated` free cells, each alone (every other cell of every other row,
 * ORACLE_ISOLATED_PER_ROW a row, row-major), a blocked row, then a free
 * corridor along the bottom row, *corridor. ORACLE_ISOLATED_WIDTH wide;
 * returns the malloc'ed cells (NULL without memory) and the height. */
enum { ORACLE_ISOLATED_WIDTH = 600, ORACLE_ISOLATED_PER_ROW = ORACLE_ISOLATED_WIDTH / 2 };
uint8_t *oracle_isolated_cells(int isolated, int *height, int *corridor);

#endif
