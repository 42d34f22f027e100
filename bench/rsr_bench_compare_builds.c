/* SPDX-License-Identifier: MIT
 * Two builds of librsr on the same queries in one process, to measure what
 * a change did: between two programs this shared machine's speed moves by
 * more than most changes do, within one process it moves far less.
 *
 *   rsr-bench-compare-builds LIB_A LIB_B MAPS SCEN_LIST EVERY ALGORITHM ROUNDS [cold] [4]
 *
 * LIB_A and LIB_B are two librsr.so files (two paths: the dynamic loader
 * loads a file once per path); MAPS the folder of the maps; SCEN_LIST a
 * file naming Moving AI .scen files, one a line; every EVERYth row is
 * answered (8-connected) with ALGORITHM (the rsr_algorithm number: 0 the
 * default, 3 JPS, 4 JPS+, ...). Map by map, both builds load and
 * preprocess the map, then answer all its rows in turn, ROUNDS times,
 * the build that goes first alternating. Prints each build's mean
 * thread-CPU microseconds per query and B / A; exits 1 when the two
 * disagree on any cost or either misses a published optimum. Which build
 * is loaded first still matters by a few per cent here: run it twice, the
 * libraries swapped, and take both. With `cold`, each block of rows starts
 * from caches flushed as rsr-bench flushes them (bench_c.h,
 * evict_caches), which is what a change to what a query reads first needs;
 * without, the blocks run warm, as a game's queries in a row do. With `4`,
 * the maps are 4-connected and the two builds' costs are checked against
 * each other only (the published optima are 8-connected). */
#define _GNU_SOURCE
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "bench_c.h"
#include "dl_build.h"

typedef struct row {
    int32_t sx, sy, gx, gy;
    double optimum;
} row;

/* The rows of one .scen file (every `every`th), and its map's file name. */
static row *read_rows(const char *scen, int every, size_t *n, char *map, size_t map_size) {
    FILE *f = fopen(scen, "r");
    if (!f) {
        perror(scen);
        exit(2);
    }
    char line[8192];
    size_t cap = 1024, i = 0;
    long index = 0;
    row *rows = malloc(cap * sizeof *rows);
    if (!rows || !fgets(line, sizeof line, f)) exit(2); /* "version 1" */
    while (fgets(line, sizeof line, f)) {
        int bucket, w, h;
        char name[1024];
        row r;
        if (sscanf(line, "%d %1023s %d %d %d %d %d %d %lf", &bucket, name, &w, &h, &r.sx, &r.sy,
                   &r.gx, &r.gy, &r.optimum) != 9)
            continue;
        if (index++ % every) continue;
        const char *base = strrchr(name, '/');
        snprintf(map, map_size, "%s", base ? base + 1 : name);
        if (i == cap && !(rows = realloc(rows, (cap *= 2) * sizeof *rows))) exit(2);
        rows[i++] = r;
    }
    fclose(f);
    *n = i;
    return rows;
}

int main(int argc, char **argv) {
    int cold = 0, four = 0, bad = argc < 8;
    for (int i = 8; i < argc; ++i) {
        if (strcmp(argv[i], "cold") == 0) cold = 1;
        else if (strcmp(argv[i], "4") == 0) four = 1;
        else bad = 1;
    }
    if (bad) {
        fprintf(stderr, "usage: rsr-bench-compare-builds LIB_A LIB_B MAPS SCEN_LIST EVERY "
                        "ALGORITHM ROUNDS [cold] [4]\n");
        return 2;
    }
    build b[2];
    open_build(&b[0], argv[1], "rsr-bench-compare-builds");
    open_build(&b[1], argv[2], "rsr-bench-compare-builds");
    const int every = atoi(argv[5]), algorithm = atoi(argv[6]), rounds = atoi(argv[7]);
    FILE *list = fopen(argv[4], "r");
    if (!list || every < 1 || rounds < 1) {
        fprintf(stderr, "rsr-bench-compare-builds: bad SCEN_LIST, EVERY or ROUNDS\n");
        return 2;
    }
    void *path[2];
    if (b[0].path_create(&path[0]) || b[1].path_create(&path[1])) return 2;
    double total[2] = {0, 0};
    long queries = 0, wrong = 0;
    char scen[4096];
    while (fscanf(list, "%4095s", scen) == 1) {
        char name[1024] = "", file[8192];
        size_t n;
        row *rows = read_rows(scen, every, &n, name, sizeof name);
        snprintf(file, sizeof file, "%s/%s", argv[3], name);
        void *map[2];
        for (int k = 0; k < 2; ++k) {
            if (b[k].load(file, four ? 4 : 8 /* RSR_NEIGHBORHOOD_* */, &map[k]) != 0) {
                fprintf(stderr, "rsr-bench-compare-builds: cannot load %s\n", file);
                return 2;
            }
            if (b[k].preprocess(map[k]) != 0) return 2;
        }
        for (int r = 0; r < rounds; ++r)
            for (int turn = 0; turn < 2; ++turn) {
                const int k = (r & 1) ? 1 - turn : turn;
                if (cold) evict_caches();
                const double t0 = clock_us(CLOCK_THREAD_CPUTIME_ID);
                for (size_t i = 0; i < n; ++i)
                    b[k].find_path_with(map[k], rows[i].sx, rows[i].sy, rows[i].gx, rows[i].gy,
                                        algorithm, path[k]);
                total[k] += clock_us(CLOCK_THREAD_CPUTIME_ID) - t0;
            }
        /* Costs, outside the timing: equal, and the published optimum
         * (given to two decimals; 0 for start = goal or no path). */
        for (size_t i = 0; i < n; ++i) {
            double c[2];
            for (int k = 0; k < 2; ++k) {
                const int st = b[k].find_path_with(map[k], rows[i].sx, rows[i].sy, rows[i].gx,
                                                   rows[i].gy, algorithm, path[k]);
                c[k] = st == 0 ? b[k].cost(path[k]) : 0.0;
            }
            if (fabs(c[0] - c[1]) > 1e-9 || (!four && fabs(c[0] - rows[i].optimum) > 0.006)) {
                if (wrong++ < 5)
                    fprintf(stderr, "%s row (%d,%d)-(%d,%d): optimum %.2f, A %.6f, B %.6f\n", name,
                            rows[i].sx, rows[i].sy, rows[i].gx, rows[i].gy, rows[i].optimum, c[0],
                            c[1]);
            }
        }
        queries += (long)n * rounds;
        for (int k = 0; k < 2; ++k) b[k].destroy(map[k]);
        free(rows);
    }
    fclose(list);
    b[0].path_destroy(path[0]);
    b[1].path_destroy(path[1]);
    printf("algorithm %d: A %.2f us, B %.2f us, B/A %.3f (%ld queries each, %ld wrong)\n",
           algorithm, total[0] / (double)queries, total[1] / (double)queries, total[1] / total[0],
           queries, wrong);
    return wrong ? 1 : 0;
}
