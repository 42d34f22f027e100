/* SPDX-License-Identifier: MIT
 * The cost of a nearest-goal query (rsr_find_path_nearest) against a plain
 * one, on 512x512 maps of ~20% and ~2% random obstacles with a wall down
 * the middle (one gap-free column), preprocessed and plain, both
 * neighbourhoods. Three kinds of goal, the same queries for both calls:
 *   reachable: nearest = plain (the overhead of the check);
 *   blocked:   a blocked goal; plain is the query to the cell nearest ends at;
 *   cut off:   a goal beyond the wall; plain as for blocked.
 * Prints microseconds per query, the best of three alternating rounds.
 *   rsr-bench-nearest [QUERIES]   (default 2000) */
#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include <rsr.h>

#include "walled_map.h"

enum { N = 512 };

typedef struct query {
    int sx, sy, gx, gy, ex, ey; /* (ex, ey): where the nearest-goal path ends */
} query;

int main(int argc, char **argv) {
    const long queries = argc > 1 ? atol(argv[1]) : 2000;
    static uint8_t b[N * N];
    unsigned s = 7;
    query *qs = malloc(sizeof *qs * (size_t)queries);
    if (!qs) return 1;
    const char *kinds[3] = {"reachable", "blocked", "cut off"};
    for (int density = 50; density > 0; density -= 45) { /* out of 256 */
        walled_map(b, N, (unsigned)density, &s);
        for (int nb = 4; nb <= 8; nb += 4)
            for (int pre = 0; pre < 2; ++pre) {
                rsr_map *map = NULL;
                rsr_path *path = NULL;
                if (rsr_map_create(N, N, b, (rsr_neighborhood)nb, &map) != RSR_OK) return 1;
                if (pre && rsr_preprocess(map) != RSR_OK) return 1;
                if (rsr_path_create(&path) != RSR_OK) return 1;
                for (int kind = 0; kind < 3; ++kind) {
                    long n = 0;
                    while (n < queries) {
                        s = next_seed(s);
                        query q = {(int)((s >> 8) % (N / 2)), (int)((s >> 4) % N), 0, 0, 0, 0};
                        s = next_seed(s);
                        q.gx = kind == 2 ? N / 2 + 1 + (int)((s >> 8) % (N / 2 - 1))
                                         : (int)((s >> 8) % (N / 2));
                        q.gy = (int)((s >> 4) % N);
                        if (b[q.sy * N + q.sx]) continue;
                        const int goal_free = !b[q.gy * N + q.gx];
                        if (kind == 1 ? goal_free : !goal_free) continue;
                        const int joined = rsr_map_connected(map, q.sx, q.sy, q.gx, q.gy);
                        if (kind == 0 ? !joined : joined) continue;
                        int partial;
                        if (rsr_find_path_nearest(map, q.sx, q.sy, q.gx, q.gy, RSR_ALGORITHM_AUTO,
                                                  path, &partial) != RSR_OK)
                            return 1;
                        const rsr_point *p = rsr_path_points(path);
                        q.ex = p[rsr_path_size(path) - 1].x, q.ey = p[rsr_path_size(path) - 1].y;
                        qs[n++] = q;
                    }
                    double t_nearest = 1e300, t_plain = 1e300;
                    for (int round = 0; round < 3; ++round) {
                        double t0 = now_ns();
                        for (long i = 0; i < n; ++i)
                            rsr_find_path(map, qs[i].sx, qs[i].sy, qs[i].ex, qs[i].ey, path);
                        double t = now_ns() - t0;
                        if (t < t_plain) t_plain = t;
                        t0 = now_ns();
                        for (long i = 0; i < n; ++i)
                            rsr_find_path_nearest(map, qs[i].sx, qs[i].sy, qs[i].gx, qs[i].gy,
                                                  RSR_ALGORITHM_AUTO, path, NULL);
                        t = now_ns() - t0;
                        if (t < t_nearest) t_nearest = t;
                    }
                    printf(
                        "%2d%% obstacles, %d-connected, %-12s goal %-9s: nearest %8.1f us, plain "
                        "%8.1f us, ratio %.3f\n",
                        density * 100 / 256, nb, pre ? "preprocessed" : "plain", kinds[kind],
                        t_nearest / 1e3 / (double)n, t_plain / 1e3 / (double)n,
                        t_nearest / t_plain);
                }
                rsr_path_destroy(path);
                rsr_map_destroy(map);
            }
    }
    free(qs);
    return 0;
}
