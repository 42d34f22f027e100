// SPDX-License-Identifier: MIT
// The block tree of the rectangle graph (lib/blocks.hpp) against its
// promise, exhaustively on small random maps of every kind, both
// neighbourhoods: for every pair of connected free cells, every cell on
// some shortest path between them (by an independent Dijkstra: d(s, c) +
// d(c, g) = d(s, g)) lies in a rectangle the pair's corridor allows. And the
// tree must prune something on maps with dead ends, or the check above
// would pass vacuously.
#include <check.h>

#include <cmath>
#include <vector>

extern "C" {
#include "oracle.h"
}
#include "check-main.h"
#include "map.hpp"

namespace {

constexpr int W = 23, H = 17;

START_TEST(every_shortest_path_cell_is_allowed) {
    const int eight = _i & 1;
    oracle_rng rng = {9100 + uint64_t(_i)};
    const int maps = int(10 * test_scale()) + 2;
    long pruned = 0, checked = 0;
    for (int m = 0; m < maps; ++m) {
        const int kind = m % ORACLE_KINDS;
        uint8_t b[W * H];
        rsr_map *map = oracle_random_map(&rng, kind, W, H, eight, 1, b);
        ck_assert_ptr_nonnull(map);
        RSR_REQUIRE(map->blocks.built(), "no block tree after rsr_preprocess");
        const rsr::Grid &g = map->grid;
        const rsr::Decomposition &dec = *map->dec;
        std::vector<std::vector<double>> dist(W * H);
        for (int c = 0; c < W * H; ++c)
            if (!b[c]) {
                dist[size_t(c)].resize(W * H);
                oracle_dijkstra(b, W, H, eight, c % W, c / W, dist[size_t(c)].data());
            }
        for (int s = 0; s < W * H; ++s) {
            if (b[s]) continue;
            for (int t = 0; t < W * H; ++t) {
                if (b[t] || t == s || dist[size_t(s)][size_t(t)] < 0) continue;
                const rsr::BlockTree::Corridor corridor = map->blocks.corridor(
                    dec.owner(g, s % W, s / W), dec.owner(g, t % W, t / W));
                RSR_REQUIRE(!corridor.all, "kind %d: (%d,%d) and (%d,%d) in different trees",
                            kind, s % W, s / W, t % W, t / W);
                const double d = dist[size_t(s)][size_t(t)];
                for (int c = 0; c < W * H; ++c) {
                    if (b[c] || dist[size_t(s)][size_t(c)] < 0) continue;
                    const bool allowed =
                        map->blocks.allowed(corridor, dec.owner(g, c % W, c / W));
                    pruned += !allowed;
                    const double via = dist[size_t(s)][size_t(c)] + dist[size_t(t)][size_t(c)];
                    if (std::fabs(via - d) > 1e-9) continue;
                    ++checked;
                    RSR_REQUIRE(allowed,
                                "kind %d, %d-connected: (%d,%d) lies on a shortest path from "
                                "(%d,%d) to (%d,%d) but its rectangle %d is pruned",
                                kind, eight ? 8 : 4, c % W, c / W, s % W, s / W, t % W, t / W,
                                dec.owner(g, c % W, c / W));
                }
            }
        }
        rsr_map_destroy(map);
    }
    ck_assert_int_gt(checked, 0);
    ck_assert_int_gt(pruned, 0);
}
END_TEST

// An update leaves the tree stale: the pruned search answers as JPS+
// (still optimal), the statistic says so, and rsr_preprocess builds it again.
START_TEST(an_update_leaves_the_tree_stale) {
    oracle_rng rng = {9200};
    uint8_t b[W * H];
    rsr_map *map = oracle_random_map(&rng, ORACLE_ROOMS, W, H, 1, 1, b);
    ck_assert_ptr_nonnull(map);
    uint64_t v = 0;
    ck_assert_int_eq(rsr_map_get_stat(map, RSR_MAP_STAT_BLOCK_TREE, &v), RSR_OK);
    ck_assert_uint_eq(v, 1);
    ck_assert_int_eq(oracle_toggle_cells(&rng, map, W, H, 1, b), RSR_OK);
    ck_assert_int_eq(rsr_map_get_stat(map, RSR_MAP_STAT_BLOCK_TREE, &v), RSR_OK);
    ck_assert_uint_eq(v, 0);
    ck_assert(!map->blocks.built());
    ck_assert_int_eq(rsr_map_get_stat(map, RSR_MAP_STAT_DEFAULT_ALGORITHM, &v), RSR_OK);
    ck_assert_uint_ne(v, RSR_ALGORITHM_JPS_PRUNED);
    ck_assert_int_eq(rsr_preprocess(map), RSR_OK);
    ck_assert_int_eq(rsr_map_get_stat(map, RSR_MAP_STAT_BLOCK_TREE, &v), RSR_OK);
    ck_assert_uint_eq(v, 1);
    // Without rectangles there is no tree, and the pruned search refuses.
    ck_assert_int_eq(rsr_map_set_option(map, RSR_OPTION_RECTANGLES, 0), RSR_OK);
    ck_assert_int_eq(rsr_map_get_stat(map, RSR_MAP_STAT_BLOCK_TREE, &v), RSR_OK);
    ck_assert_uint_eq(v, 0);
    rsr_path *path = nullptr;
    ck_assert_int_eq(rsr_path_create(&path), RSR_OK);
    int s = 0, t = W * H - 1;
    while (b[s]) ++s;
    while (b[t]) --t;
    ck_assert_int_eq(rsr_find_path_with(map, s % W, s / W, t % W, t / W, RSR_ALGORITHM_JPS_PRUNED,
                                        path),
                     RSR_ERR_NOT_PREPROCESSED);
    rsr_path_destroy(path);
    rsr_map_destroy(map);
}
END_TEST

Suite *blocks_suite() {
    Suite *s = suite_create("blocks");
    TCase *tc = tcase_create("blocks");
    tcase_set_timeout(tc, 600);
    tcase_add_loop_test(tc, every_shortest_path_cell_is_allowed, 0, 2);
    tcase_add_test(tc, an_update_leaves_the_tree_stale);
    suite_add_tcase(s, tc);
    return s;
}

} // namespace

RSR_CHECK_MAIN(blocks_suite)
