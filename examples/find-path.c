/*
 * find-path: the smallest complete librsr program. Loads a Moving AI map,
 * preprocesses it for RSR, finds one optimal path and prints it.
 *
 *   find-path [MAP [SX SY GX GY]]
 *
 * Without coordinates it goes from the first free cell (top-left) to the
 * last one (bottom-right). SPDX-License-Identifier: MIT
 */
#include <stdio.h>
#include <stdlib.h>

#include <rsr.h>

static int fail(const char *what, rsr_status st) {
    fprintf(stderr, "find-path: %s: %s (%s)\n", what, rsr_status_string(st), rsr_last_error());
    return 1;
}

/* The first free cell scanning row by row, forwards or backwards. */
static int free_cell(const rsr_map *map, int backwards, int32_t *x, int32_t *y) {
    const int32_t w = rsr_map_width(map), h = rsr_map_height(map);
    for (int64_t i = 0; i < (int64_t)w * h; ++i) {
        const int64_t cell = backwards ? (int64_t)w * h - 1 - i : i;
        *x = (int32_t)(cell % w);
        *y = (int32_t)(cell / w);
        if (!rsr_map_is_blocked(map, *x, *y)) return 1;
    }
    return 0;
}

int main(int argc, char **argv) {
    const char *file = argc > 1 ? argv[1] : "data/maps/arena2.map";
    int32_t sx, sy, gx, gy;
    rsr_map *map = NULL;
    rsr_path *path = NULL;
    rsr_status st = rsr_map_load(file, RSR_NEIGHBORHOOD_8, &map);
    if (st != RSR_OK) return fail(file, st);

    if (argc == 6) {
        sx = atoi(argv[2]), sy = atoi(argv[3]), gx = atoi(argv[4]), gy = atoi(argv[5]);
    } else if (!free_cell(map, 0, &sx, &sy) || !free_cell(map, 1, &gx, &gy)) {
        fprintf(stderr, "find-path: %s has no free cell\n", file);
        rsr_map_destroy(map);
        return 1;
    }

    /* Preprocessing is optional: without it rsr_find_path runs plain A*. */
    if ((st = rsr_preprocess(map)) != RSR_OK || (st = rsr_path_create(&path)) != RSR_OK) {
        fail("setup", st);
        rsr_map_destroy(map);
        return 1;
    }
    st = rsr_find_path(map, sx, sy, gx, gy, path);
    if (st == RSR_OK) {
        const rsr_point *p = rsr_path_points(path);
        printf("%s: (%d, %d) -> (%d, %d): cost %.4f, %zu cells, %llu nodes expanded\n", file,
               (int)sx, (int)sy, (int)gx, (int)gy, rsr_path_cost(path), rsr_path_size(path),
               (unsigned long long)rsr_path_nodes_expanded(path));
        for (size_t i = 0; i < rsr_path_size(path); ++i)
            printf("%d %d\n", (int)p[i].x, (int)p[i].y);
    } else if (st == RSR_ERR_NO_PATH) {
        printf("%s: no path from (%d, %d) to (%d, %d)\n", file, (int)sx, (int)sy, (int)gx, (int)gy);
    } else {
        fail("rsr_find_path", st); /* before the next librsr call replaces rsr_last_error() */
    }
    rsr_path_destroy(path);
    rsr_map_destroy(map);
    return st == RSR_OK || st == RSR_ERR_NO_PATH ? 0 : 1;
}
