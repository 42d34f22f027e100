/* SPDX-License-Identifier: MIT
 * The cost of a time-sliced query against a one-shot one: every query of a
 * Moving AI scenario, answered by rsr_find_path_with and by
 * rsr_find_path_begin + rsr_find_path_step(N) until done, alternately,
 * several rounds; prints the total time of each and the overhead. With
 * NS, the steps are rsr_find_path_step_timed(N, NS) instead.
 *   rsr-bench-sliced MAP SCEN [N=100] [ROUNDS=20] [NS] */
#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include <rsr.h>

#include "walled_map.h"

int main(int argc, char **argv) {
    if (argc < 3) return fprintf(stderr, "usage: rsr-bench-sliced MAP SCEN [N] [ROUNDS]\n"), 2;
    const uint64_t n = argc > 3 ? strtoull(argv[3], NULL, 10) : 100;
    const int rounds = argc > 4 ? atoi(argv[4]) : 20;
    const int timed = argc > 5;
    const uint64_t max_ns = timed ? strtoull(argv[5], NULL, 10) : 0;
    FILE *f = fopen(argv[2], "r");
    if (!f) return perror(argv[2]), 1;
    static rsr_query q[20000];
    size_t nq = 0;
    char line[512];
    while (fgets(line, sizeof line, f) && nq < 20000) {
        int bucket, w, h, sx, sy, gx, gy;
        char name[256];
        double opt;
        if (sscanf(line, "%d %255s %d %d %d %d %d %d %lf", &bucket, name, &w, &h, &sx, &sy, &gx,
                   &gy, &opt) == 9)
            q[nq++] = (rsr_query){sx, sy, gx, gy};
    }
    fclose(f);
    for (int nb = 4; nb <= 8; nb += 4)
        for (int alg = 1; alg <= 2; ++alg) {
            rsr_map *map = NULL;
            rsr_path *path = NULL;
            if (rsr_map_load(argv[1], (rsr_neighborhood)nb, &map) != RSR_OK) return 1;
            if (rsr_preprocess(map) != RSR_OK || rsr_path_create(&path) != RSR_OK) return 1;
            double one = 0, sliced = 0, sum1 = 0, sum2 = 0;
            uint64_t steps = 0;
            for (int r = 0; r < rounds; ++r) {
                double t0 = now_ns();
                for (size_t i = 0; i < nq; ++i) {
                    rsr_find_path_with(map, q[i].sx, q[i].sy, q[i].gx, q[i].gy, (rsr_algorithm)alg,
                                       path);
                    sum1 += rsr_path_cost(path);
                }
                double t1 = now_ns();
                for (size_t i = 0; i < nq; ++i) {
                    rsr_status st = rsr_find_path_begin(map, q[i].sx, q[i].sy, q[i].gx, q[i].gy,
                                                        (rsr_algorithm)alg, path);
                    while (st == RSR_IN_PROGRESS) {
                        st = timed ? rsr_find_path_step_timed(map, path, n, max_ns)
                                   : rsr_find_path_step(map, path, n);
                        ++steps;
                    }
                    sum2 += rsr_path_cost(path);
                }
                double t2 = now_ns();
                one += t1 - t0;
                sliced += t2 - t1;
            }
            if (timed) printf("[timed steps, %llu ns] ", (unsigned long long)max_ns);
            printf("%d-connected %s: %zu queries x %d: one-shot %.2f ms, sliced by %llu %.2f ms "
                   "(%.1f steps per query), overhead %+.1f%%%s\n",
                   nb, alg == 1 ? "A*" : "RSR", nq, rounds, one / 1e6 / rounds,
                   (unsigned long long)n, sliced / 1e6 / rounds,
                   (double)steps / (double)(nq * rounds), 100.0 * (sliced - one) / one,
                   sum1 == sum2 ? "" : " COSTS DIFFER");
            rsr_path_destroy(path);
            rsr_map_destroy(map);
        }
    return 0;
}
