/* SPDX-License-Identifier: MIT
 * The smallest outside user of an installed librsr: built by run.sh with
 * nothing but `pkg-config --cflags --libs rsr`. Checks the headers and the
 * library it found agree, then answers one query on a map given as text. */
#include <rsr.h>
#include <stdio.h>
#include <string.h>

static const char map_text[] = "type octile\n"
                               "height 3\n"
                               "width 5\n"
                               "map\n"
                               ".....\n"
                               ".@@@.\n"
                               ".....\n";

int main(void) {
    if (rsr_version_number() != RSR_VERSION_NUMBER) {
        fprintf(stderr, "consumer: headers %s, library %s\n", RSR_VERSION_STRING, rsr_version());
        return 1;
    }
    rsr_map *map = NULL;
    rsr_path *path = NULL;
    rsr_status st = rsr_map_parse(map_text, strlen(map_text), RSR_NEIGHBORHOOD_8, &map);
    if (st == RSR_OK) st = rsr_preprocess(map);
    if (st == RSR_OK) st = rsr_path_create(&path);
    if (st == RSR_OK) st = rsr_find_path(map, 0, 1, 4, 1, path);
    if (st != RSR_OK) {
        fprintf(stderr, "consumer: %s (%s)\n", rsr_status_string(st), rsr_last_error());
        return 1;
    }
    printf("librsr %s: (0,1) -> (4,1) costs %.4f over %zu cells\n", rsr_version(),
           rsr_path_cost(path), rsr_path_size(path));
    /* Around the wall, no corner cutting: 6 straight steps. */
    const int ok = rsr_path_size(path) == 7 && rsr_path_cost(path) == 6.0;
    rsr_path_destroy(path);
    rsr_map_destroy(map);
    return ok ? 0 : 1;
}
