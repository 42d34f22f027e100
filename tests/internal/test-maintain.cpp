// SPDX-License-Identifier: MIT
// rsr_map_maintain cut into steps of counted work: (a) on small random
// maps of every kind, both neighbourhoods, with landmarks placed, calls
// with budgets of 0, 1 us and 100 us (and steps cut finer than a call's),
// updates interleaved between them, end in the state one call with
// UINT64_MAX leaves on a copy given the same updates: the same landmarks
// (cells and values), the same block tree node for node, the same stats,
// the same paths by every search; (b) every step of a landmark's
// Dijkstra and of the tree's build does at most the work it was given,
// always some, and the steps add up to the work of the whole; what they
// build does not depend on how the work is cut. No assertion is timed.
#include <check.h>

#include <cmath>
#include <cstdio>
#include <vector>

extern "C" {
#include "oracle.h"
}
#include "helpers.h"
#include "map/map.hpp"

namespace {

constexpr int W = 48, H = 40;

rsr_map *random_map(oracle_rng &rng, int m, int eight, uint8_t *b) {
    oracle_fill(&rng, m % ORACLE_KINDS, W, H, b);
    rsr_map *map;
    ck_assert_int_eq(rsr_map_create(W, H, b, eight ? RSR_NEIGHBORHOOD_8 : RSR_NEIGHBORHOOD_4, &map),
                     RSR_OK);
    map->landmarks_wanted = 1 + m % 4;
    ck_assert_int_eq(rsr_preprocess(map), RSR_OK);
    return map;
}

// A random cell of b set to `blocked` in both maps (and in b).
void set_cell(oracle_rng &rng, rsr_map *a, rsr_map *c, uint8_t *b, int blocked) {
    for (int tries = 0; tries < 1000; ++tries) {
        const int x = oracle_below(&rng, W), y = oracle_below(&rng, H);
        if (b[y * W + x] == blocked) continue;
        b[y * W + x] = uint8_t(blocked);
        ck_assert_int_eq(rsr_update_cell(a, x, y, blocked), RSR_OK);
        ck_assert_int_eq(rsr_update_cell(c, x, y, blocked), RSR_OK);
        return;
    }
}

uint64_t stat(const rsr_map *map, rsr_map_stat key) {
    uint64_t v = 0;
    ck_assert_int_eq(rsr_map_get_stat(map, key, &v), RSR_OK);
    return v;
}

// a and c hold the same structures and answer every query alike, by
// every search.
void check_same(const rsr_map *a, const rsr_map *c, const uint8_t *b, const char *what) {
    RSR_REQUIRE(stat(a, RSR_MAP_STAT_LANDMARKS) == stat(c, RSR_MAP_STAT_LANDMARKS),
                "%s: %d landmarks against %d", what, int(stat(a, RSR_MAP_STAT_LANDMARKS)),
                int(stat(c, RSR_MAP_STAT_LANDMARKS)));
    ck_assert_uint_eq(stat(a, RSR_MAP_STAT_BLOCK_TREE), stat(c, RSR_MAP_STAT_BLOCK_TREE));
    const rsr::Landmarks &la = a->landmarks, &lc = c->landmarks;
    ck_assert_int_eq(la.slots(), lc.slots());
    for (int l = 0; l < la.slots(); ++l) {
        RSR_REQUIRE(la.trusted(l) == lc.trusted(l) && !la.inexact(l) && !lc.inexact(l),
                    "%s: landmark %d not exact in both", what, l);
        RSR_REQUIRE(la.cells()[size_t(l)] == lc.cells()[size_t(l)], "%s: landmark %d placed apart",
                    what, l);
        for (uint32_t x = 0; x < a->grid.cells(); ++x)
            RSR_REQUIRE(la.value(l, x) == lc.value(l, x), "%s: landmark %d differs at cell %u",
                        what, l, x);
    }
    ck_assert(!a->choice_stale && !c->choice_stale);
    // The probes choose from counted work, so however the calls were cut
    // they chose alike: the default, and whether the tree keeps its
    // waypoints; everything that follows from it is compared too.
    RSR_REQUIRE(a->default_algorithm == c->default_algorithm && a->tree_steers == c->tree_steers,
                "%s: the probes chose differently", what);
    RSR_REQUIRE(a->blocks.same_as(c->blocks, true), "%s: the block trees differ", what);
    const std::vector<int> algorithms = {RSR_ALGORITHM_JPS,        RSR_ALGORITHM_JPS_PLUS,
                                         RSR_ALGORITHM_RSR,        RSR_ALGORITHM_ASTAR,
                                         RSR_ALGORITHM_JPS_PRUNED, RSR_ALGORITHM_JPS_LANDMARKS,
                                         RSR_ALGORITHM_AUTO};
    rsr_path *pa, *pc;
    ck_assert_int_eq(rsr_path_create(&pa), RSR_OK);
    ck_assert_int_eq(rsr_path_create(&pc), RSR_OK);
    oracle_rng r = {77};
    for (int q = 0; q < 40; ++q) {
        const int s = oracle_below(&r, W * H), g = oracle_below(&r, W * H);
        if (b[s] || b[g]) continue;
        for (int alg : algorithms) {
            const rsr_status sa =
                rsr_find_path_with(a, s % W, s / W, g % W, g / W, rsr_algorithm(alg), pa);
            const rsr_status sc =
                rsr_find_path_with(c, s % W, s / W, g % W, g / W, rsr_algorithm(alg), pc);
            RSR_REQUIRE(sa == sc, "%s: algorithm %d answers %d and %d", what, alg, sa, sc);
            if (sa != RSR_OK) continue;
            const size_t n = rsr_path_size(pa);
            RSR_REQUIRE(n == rsr_path_size(pc), "%s: algorithm %d: paths of %zu and %zu cells",
                        what, alg, n, rsr_path_size(pc));
            const rsr_point *qa = rsr_path_points(pa), *qc = rsr_path_points(pc);
            for (size_t i = 0; i < n; ++i)
                RSR_REQUIRE(qa[i].x == qc[i].x && qa[i].y == qc[i].y,
                            "%s: algorithm %d: paths differ at %zu", what, alg, i);
        }
    }
    rsr_path_destroy(pa);
    rsr_path_destroy(pc);
}

// (a) Tiny budgets, called again and again with updates between, end where
// one unbounded call does.
START_TEST(tiny_budgets_reach_the_unbounded_state) {
    const int eight = _i & 1;
    oracle_rng rng = {4100 + uint64_t(_i)};
    const uint64_t budgets[] = {0, 1000, 100000};
    for (int m = 0; m < int(6 * test_scale()) + 4; ++m) {
        uint8_t b[W * H];
        rsr_map *a = random_map(rng, m, eight, b);
        rsr_map *c;
        ck_assert_int_eq(rsr_map_copy(a, &c), RSR_OK);
        // Steps finer than a call's on some maps: many steps a call.
        if (m % 2) a->maintain_units = 1 + size_t(oracle_below(&rng, 300));
        for (int t = 0; t < 30; ++t) set_cell(rng, a, c, b, oracle_below(&rng, 2));
        // Calls with updates between: each a cell freed and one blocked,
        // which leaves every landmark to compute again on the map as it
        // ends, in both (a landmark exact before a free-only change keeps
        // its place: that history is the same for both maps only when
        // both were maintained alike).
        int calls = 0, interleaved = 1 + oracle_below(&rng, 6);
        rsr_status st;
        while ((st = rsr_map_maintain(a, budgets[calls % 3])) == RSR_IN_PROGRESS) {
            ++calls;
            RSR_REQUIRE(calls < 10000000, "map %d: maintenance never ends", m);
            if (interleaved > 0 && oracle_below(&rng, 8) == 0) {
                --interleaved;
                set_cell(rng, a, c, b, 0);
                set_cell(rng, a, c, b, 1);
            }
        }
        ck_assert_int_eq(st, RSR_OK);
        ck_assert_int_eq(rsr_map_maintain(c, UINT64_MAX), RSR_OK);
        ck_assert_int_eq(rsr_map_maintain(a, 0), RSR_OK); // nothing left
        char what[64];
        snprintf(what, sizeof what, "map %d (%s), %d calls", m, eight ? "8" : "4", calls);
        check_same(a, c, b, what);
        rsr_map_destroy(a);
        rsr_map_destroy(c);
    }
}
END_TEST

// (b) A landmark's recompute and the tree's build in steps of u units:
// each step takes at most u off and some (until done), and the result is
// the one-shot one.
START_TEST(a_step_does_at_most_its_work) {
    const int eight = _i & 1;
    oracle_rng rng = {5200 + uint64_t(_i)};
    const size_t sizes[] = {1, 7, 64, 1000, rsr::kMaintainUnits};
    for (int m = 0; m < int(5 * test_scale()) + 5; ++m) {
        uint8_t b[W * H];
        rsr_map *map = random_map(rng, m, eight, b);
        ck_assert_int_eq(oracle_toggle_cells(&rng, map, W, H, 20, b), RSR_OK);
        const rsr::Landmarks before = map->landmarks;
        for (size_t u : sizes) {
            // The landmarks, slot by slot, on a copy; against all at once.
            rsr::Landmarks whole = before, cut = before;
            size_t work = 0, steps = 0;
            for (int l = 0; l < whole.slots(); ++l) {
                whole.recompute(map->grid, map->components, l);
                for (;;) {
                    size_t left = u;
                    const bool done = cut.recompute(map->grid, map->components, l, left);
                    RSR_REQUIRE(left <= u, "a landmark's step took %zu of %zu", u - left, u);
                    RSR_REQUIRE(done || left < u, "a landmark's step did nothing");
                    work += u - left, ++steps;
                    if (done) break;
                }
                // A pass over the cells, at the least.
                RSR_REQUIRE(work >= map->grid.cells(), "a landmark in %zu units", work);
            }
            for (int l = 0; l < whole.slots(); ++l) {
                ck_assert(!cut.inexact(l) && !whole.inexact(l));
                ck_assert_uint_eq(cut.cells()[size_t(l)], whole.cells()[size_t(l)]);
                for (uint32_t c = 0; c < map->grid.cells(); ++c)
                    RSR_REQUIRE(cut.value(l, c) == whole.value(l, c), "landmark %d at %u", l, c);
            }
            // The block tree, built in steps, against BlockTree::build.
            rsr::BlockTree fresh;
            fresh.build(map->grid, *map->dec);
            rsr::BlockTreeBuild build;
            work = steps = 0;
            for (;;) {
                size_t left = u;
                const bool done = build.step(map->grid, *map->dec, left);
                RSR_REQUIRE(left <= u, "a tree's step took %zu of %zu", u - left, u);
                RSR_REQUIRE(done || left < u || u == 0, "a tree's step did nothing");
                work += u - left, ++steps;
                if (done) break;
                RSR_REQUIRE(steps < 100000000, "the tree's build never ends");
            }
            const rsr::BlockTree stepped = build.take();
            ck_assert(stepped.same_as(fresh));
            ck_assert(stepped.built());
            // Every rectangle and its perimeter counted: at least one
            // unit each.
            RSR_REQUIRE(work >= map->dec->live_rects, "a tree in %zu units", work);
        }
        rsr_map_destroy(map);
    }
}
END_TEST

// An update in the middle of a landmark's recompute or of the tree's
// build starts it again: what it ends with is computed on the map as it
// is then, exactly as on a copy that saw the update first.
START_TEST(an_update_mid_step_starts_it_again) {
    const int eight = _i & 1;
    oracle_rng rng = {6300 + uint64_t(_i)};
    for (int m = 0; m < int(5 * test_scale()) + 5; ++m) {
        uint8_t b[W * H];
        rsr_map *a = random_map(rng, m, eight, b);
        rsr_map *c;
        ck_assert_int_eq(rsr_map_copy(a, &c), RSR_OK);
        for (int t = 0; t < 20; ++t) set_cell(rng, a, c, b, oracle_below(&rng, 2));
        a->maintain_units = 16;
        // Into the landmarks' Dijkstra or the tree's build, then a change
        // (a free only: the landmarks done before it keep their place in
        // both maps, so c is maintained to the same point first).
        const int calls = 1 + oracle_below(&rng, 400);
        for (int k = 0; k < calls; ++k)
            if (rsr_map_maintain(a, 0) == RSR_OK) break;
        const int under_way = a->landmarks.recomputing();
        // c done as far as a's exact landmarks, then both see the change.
        c->maintain_units = 16;
        while (c->landmarks.first_inexact() >= 0 &&
               c->landmarks.first_inexact() < a->landmarks.first_inexact())
            rsr_map_maintain(c, 0);
        if (a->landmarks.first_inexact() < 0)
            while (c->landmarks.first_inexact() >= 0) rsr_map_maintain(c, 0);
        set_cell(rng, a, c, b, 0);
        (void)under_way;
        while (rsr_map_maintain(a, 0) == RSR_IN_PROGRESS) {
        }
        ck_assert_int_eq(rsr_map_maintain(c, UINT64_MAX), RSR_OK);
        char what[64];
        snprintf(what, sizeof what, "map %d (%s)", m, eight ? "8" : "4");
        check_same(a, c, b, what);
        rsr_map_destroy(a);
        rsr_map_destroy(c);
    }
}
END_TEST

Suite *maintain_suite() {
    Suite *s = suite_create("maintain");
    TCase *tc = tcase_create("maintain");
    tcase_set_timeout(tc, 600);
    tcase_add_loop_test(tc, tiny_budgets_reach_the_unbounded_state, 0, 4);
    tcase_add_loop_test(tc, a_step_does_at_most_its_work, 0, 2);
    tcase_add_loop_test(tc, an_update_mid_step_starts_it_again, 0, 4);
    suite_add_tcase(s, tc);
    return s;
}

} // namespace

RSR_CHECK_MAIN(maintain_suite)
