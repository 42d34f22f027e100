/* SPDX-License-Identifier: MIT
 * The cost of a query with no path: a 512x512 map cut in two by a wall,
 * queries from one half to the other, preprocessed and plain, both
 * neighbourhoods. Prints nanoseconds per query.
 *   rsr-bench-nopath [QUERIES]   (default 200000) */
#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include <rsr.h>

#include "walled_map.h"

enum { N = 512 };

int main(int argc, char **argv) {
    const long queries = argc > 1 ? atol(argv[1]) : 200000;
    static uint8_t b[N * N];
    unsigned s = 7;
    walled_map(b, N, 50, &s); /* ~20% random obstacles */
    for (int nb = 4; nb <= 8; nb += 4)
        for (int pre = 0; pre < 2; ++pre) {
            rsr_map *map = NULL;
            rsr_path *path = NULL;
            if (rsr_map_create(N, N, b, (rsr_neighborhood)nb, &map) != RSR_OK) return 1;
            if (pre && rsr_preprocess(map) != RSR_OK) return 1;
            if (rsr_path_create(&path) != RSR_OK) return 1;
            long n = 0, nopath = 0;
            const double t0 = now_ns();
            for (long q = 0; q < queries; ++q) {
                s = next_seed(s);
                const int sx = (int)((s >> 8) % (N / 2)), sy = (int)((s >> 4) % N);
                const int gx = N / 2 + 1 + (int)((s >> 12) % (N / 2 - 1)),
                          gy = (int)((s >> 16) % N);
                if (b[sy * N + sx] || b[gy * N + gx]) continue;
                nopath += rsr_find_path(map, sx, sy, gx, gy, path) == RSR_ERR_NO_PATH;
                ++n;
                if ((n & 255) == 0 && now_ns() - t0 > 5e9)
                    break; /* the old flood fill: a few seconds is enough */
            }
            const double dt = now_ns() - t0;
            printf("%d-connected, %s: %ld no-path queries (%ld answered so), %.1f ns per query\n",
                   nb, pre ? "preprocessed" : "plain", n, nopath, dt / (double)n);
            rsr_path_destroy(path);
            rsr_map_destroy(map);
        }
    return 0;
}
