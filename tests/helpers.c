/* SPDX-License-Identifier: MIT */
#include "helpers.h"

#include <string.h>

rsr_map *must_create_map(int width, int height, const uint8_t *blocked, rsr_neighborhood nb,
                         int preprocess) {
    rsr_map *map = NULL;
    ck_assert_int_eq(rsr_map_create(width, height, blocked, nb, &map), RSR_OK);
    if (preprocess) ck_assert_int_eq(rsr_preprocess(map), RSR_OK);
    return map;
}

rsr_path *must_create_path(void) {
    rsr_path *path = NULL;
    ck_assert_int_eq(rsr_path_create(&path), RSR_OK);
    ck_assert_ptr_nonnull(path);
    return path;
}

uint64_t must_get_stat(const rsr_map *map, rsr_map_stat key) {
    uint64_t v = 0;
    ck_assert_int_eq(rsr_map_get_stat(map, key, &v), RSR_OK);
    return v;
}

void require_same_path(const rsr_path *a, const rsr_path *b) {
    RSR_REQUIRE(rsr_path_cost(a) == rsr_path_cost(b), "costs differ");
    RSR_REQUIRE(rsr_path_size(a) == rsr_path_size(b), "sizes differ");
    RSR_REQUIRE(rsr_path_nodes_expanded(a) == rsr_path_nodes_expanded(b), "expansions differ");
    RSR_REQUIRE(rsr_path_nodes_generated(a) == rsr_path_nodes_generated(b), "generations differ");
    if (rsr_path_size(a))
        RSR_REQUIRE(memcmp(rsr_path_points(a), rsr_path_points(b),
                           rsr_path_size(a) * sizeof(rsr_point)) == 0,
                    "paths differ");
}
