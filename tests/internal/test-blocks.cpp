// SPDX-License-Identifier: MIT
// The block tree of the rectangle graph (lib/structures/blocks.hpp) against its
// promise, exhaustively on small random maps of every kind, both
// neighbourhoods: for every pair of connected free cells, every cell on
// some shortest path between them (by an independent Dijkstra: d(s, c) +
// d(c, g) = d(s, g)) lies in a rectangle the pair's corridor allows. And the
// tree must prune something on maps with dead ends, or the check above
// would pass vacuously. And the corridor's bound (lib/structures/corridor.hpp), the
// pruned search's heuristic, must be admissible (at most the distance to
// the goal, 0 there) and consistent (between two cells a legal move
// joins, it changes by at most the move's cost) on every cell of every
// allowed rectangle, and rise above the grid distance somewhere.
#include <check.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

extern "C" {
#include "oracle.h"
}
#include "helpers.h"
#include "query/find_path.hpp"
#include "map/map.hpp"

namespace {

constexpr int W = 23, H = 17;

// Checks the promise for every pair of connected cells of map (whose grid
// is b), exhaustively; counts the cells pruned and the cells checked.
void check_promise(rsr_map *map, const uint8_t *b, int eight, const char *what, long &pruned,
                   long &checked, long &raised) {
    RSR_REQUIRE(map->blocks.built(), "%s: no block tree", what);
    const rsr::Grid &g = map->grid;
    const rsr::Decomposition &dec = *map->dec;
    std::vector<std::vector<double>> dist(W * H);
    for (int c = 0; c < W * H; ++c)
        if (!b[c]) {
            dist[size_t(c)].resize(W * H);
            oracle_dijkstra(b, W, H, eight, c % W, c / W, dist[size_t(c)].data());
        }
    std::vector<int32_t> rect(W * H, -1);
    for (int c = 0; c < W * H; ++c)
        if (!b[c]) rect[size_t(c)] = dec.owner(g, c % W, c / W);
    rsr::CorridorBound bound;
    std::vector<double> h(W * H); // the bound on allowed cells, -1 elsewhere
    // The bound depends on the start's rectangle and the goal cell: each
    // such pair checked once.
    std::vector<bool> bound_checked(dec.rects.size() * W * H, false);
    for (int s = 0; s < W * H; ++s) {
        if (b[s]) continue;
        for (int t = 0; t < W * H; ++t) {
            if (b[t] || t == s || dist[size_t(s)][size_t(t)] < 0) continue;
            const rsr::Corridor corridor = map->blocks.corridor(rect[size_t(s)], rect[size_t(t)]);
            RSR_REQUIRE(!corridor.all, "%s: (%d,%d) and (%d,%d) in different trees", what, s % W,
                        s / W, t % W, t / W);
            const double d = dist[size_t(s)][size_t(t)];
            const size_t pair = size_t(rect[size_t(s)]) * W * H + size_t(t);
            const bool check_bound = !bound_checked[pair];
            bound_checked[pair] = true;
            size_t hint = 0;
            if (check_bound) {
                map->blocks.waypoints(rect[size_t(s)], rect[size_t(t)], dec, t % W, t / W, bound);
                RSR_REQUIRE(bound.ends.u == corridor.u && bound.ends.w == corridor.w &&
                                bound.ends.lca == corridor.lca &&
                                bound.ends.above == corridor.above,
                            "%s: the waypoints' corridor differs", what);
                std::fill(h.begin(), h.end(), -1.0);
            }
            const rsr::CorridorBound::View view = bound.view();
            for (int c = 0; c < W * H; ++c) {
                if (b[c] || dist[size_t(s)][size_t(c)] < 0) continue;
                const bool allowed = map->blocks.allowed(corridor, rect[size_t(c)]);
                pruned += !allowed;
                if (check_bound) {
                    const int32_t seg = map->blocks.segment(view, rect[size_t(c)], hint);
                    RSR_REQUIRE((seg >= 0) == allowed, "%s: (%d,%d) segment %d, allowed %d", what,
                                c % W, c / W, int(seg), int(allowed));
                }
                if (allowed && check_bound) {
                    const int32_t seg = map->blocks.segment(view, rect[size_t(c)], hint);
                    h[size_t(c)] = view.from(size_t(seg), c % W, c / W, eight);
                    const double to_goal = dist[size_t(t)][size_t(c)];
                    RSR_REQUIRE(h[size_t(c)] <= to_goal + 1e-9,
                                "%s, %d-connected: bound %.3f at (%d,%d) above its distance %.3f "
                                "to (%d,%d) (from (%d,%d), segment %d of %d)",
                                what, eight ? 8 : 4, h[size_t(c)], c % W, c / W, to_goal, t % W,
                                t / W, s % W, s / W, int(seg), int(bound.waypoints()));
                    const double plain = rsr::grid_distance(c % W - t % W, c / W - t / W, eight);
                    raised += h[size_t(c)] > plain + 1e-9;
                }
                const double via = dist[size_t(s)][size_t(c)] + dist[size_t(t)][size_t(c)];
                if (std::fabs(via - d) > 1e-9) continue;
                ++checked;
                RSR_REQUIRE(allowed,
                            "%s, %d-connected: (%d,%d) lies on a shortest path from "
                            "(%d,%d) to (%d,%d) but its rectangle %d is pruned",
                            what, eight ? 8 : 4, c % W, c / W, s % W, s / W, t % W, t / W,
                            rect[size_t(c)]);
            }
            if (!check_bound) continue;
            RSR_REQUIRE(h[size_t(t)] == 0, "%s: bound %.3f at the goal", what, h[size_t(t)]);
            // Consistency: each legal move between allowed cells, once
            // (east, south and the two diagonals south).
            for (int c = 0; c < W * H; ++c) {
                if (h[size_t(c)] < 0) continue;
                const int x = c % W, y = c / W;
                constexpr std::array<std::array<int, 2>, 4> kMoves{
                    {{1, 0}, {0, 1}, {1, 1}, {-1, 1}}};
                for (const std::array<int, 2> &m : kMoves) {
                    const int nx = x + m[0], ny = y + m[1];
                    if (nx < 0 || nx >= W || ny >= H || (m[0] && m[1] && !eight)) continue;
                    const int n = ny * W + nx;
                    if (h[size_t(n)] < 0) continue;
                    if (m[0] && m[1] && (b[y * W + nx] || b[ny * W + x]))
                        continue; // no corner cutting
                    const double cost = m[0] && m[1] ? std::sqrt(2.0) : 1.0;
                    RSR_REQUIRE(std::fabs(h[size_t(c)] - h[size_t(n)]) <= cost + 1e-9,
                                "%s, %d-connected: the bound to (%d,%d) drops %.3f -> %.3f from "
                                "(%d,%d) to (%d,%d)",
                                what, eight ? 8 : 4, t % W, t / W, h[size_t(c)], h[size_t(n)], x, y,
                                nx, ny);
                }
            }
        }
    }
    // And the search steered by the bound answers optimally: a sample of
    // the pairs, against the same Dijkstra, the path a legal walk.
    rsr_path *path = nullptr;
    RSR_REQUIRE(rsr_path_create(&path) == RSR_OK, "%s: no path", what);
    for (int s = 0; s < W * H; s += 3) {
        if (b[s]) continue;
        for (int t = s % 5; t < W * H; t += 5) {
            if (b[t] || dist[size_t(s)][size_t(t)] < 0) continue;
            const rsr_status st =
                rsr_find_path_with(map, s % W, s / W, t % W, t / W, RSR_ALGORITHM_JPS_PRUNED, path);
            RSR_REQUIRE(st == RSR_OK, "%s: no path (%d,%d)-(%d,%d): %d", what, s % W, s / W, t % W,
                        t / W, int(st));
            const double cost = rsr_path_cost(path), want = dist[size_t(s)][size_t(t)];
            RSR_REQUIRE(std::fabs(cost - want) < 1e-6,
                        "%s, %d-connected: JPS pruned (%d,%d)-(%d,%d) costs %.4f, optimum %.4f",
                        what, eight ? 8 : 4, s % W, s / W, t % W, t / W, cost, want);
            const char *fault = oracle_check_walk(b, W, H, eight, s % W, s / W, t % W, t / W,
                                                  rsr_path_points(path), rsr_path_size(path), cost);
            RSR_REQUIRE(!fault, "%s: JPS pruned (%d,%d)-(%d,%d): %s", what, s % W, s / W, t % W,
                        t / W, fault);
        }
    }
    rsr_path_destroy(path);
}

// The map's tree built again, steering (its probes may have stopped it),
// so that the bound is checked wherever there are waypoints.
void steer(rsr_map *map) { map->blocks.build(map->grid, *map->dec); }

// Map m of a test's run of random maps (kinds in turn); b gets its grid.
rsr_map *nth_random_map(oracle_rng &rng, int m, int eight, uint8_t *b) {
    rsr_map *map = oracle_random_map(&rng, m % ORACLE_KINDS, W, H, eight, 1, b);
    ck_assert_ptr_nonnull(map);
    return map;
}

// The promise on map m of a test's run of random maps, named by its kind
// and `note`.
void check_kind(rsr_map *map, const uint8_t *b, int eight, int m, const char *note, long &pruned,
                long &checked, long &raised) {
    char what[64];
    snprintf(what, sizeof what, "kind %d%s", m % ORACLE_KINDS, note);
    check_promise(map, b, eight, what, pruned, checked, raised);
}

START_TEST(every_shortest_path_cell_is_allowed) {
    const int eight = _i & 1;
    oracle_rng rng = {9100 + uint64_t(_i)};
    const int maps = int(10 * test_scale()) + 2;
    long pruned = 0, checked = 0, raised = 0;
    for (int m = 0; m < maps; ++m) {
        uint8_t b[W * H];
        rsr_map *map = nth_random_map(rng, m, eight, b);
        steer(map);
        check_kind(map, b, eight, m, "", pruned, checked, raised);
        rsr_map_destroy(map);
    }
    ck_assert_int_gt(checked, 0);
    ck_assert_int_gt(pruned, 0);
    ck_assert_int_gt(raised, 0);
}
END_TEST

// The same promise after updates, which repair the tree in place: cells
// and regions blocked and freed one round after another, through both of
// the decomposition's repairs (a split or merge in place, and a re-cover),
// the tree checked after every round. And it must still prune.
START_TEST(the_promise_holds_after_updates) {
    const int eight = _i & 1, in_place = (_i >> 1) & 1;
    oracle_rng rng = {9300 + uint64_t(_i)};
    // In place, a cut's split can need a detour through its child blocks,
    // which few maps show: more of them there.
    const int maps = int((in_place ? 10 : 6) * test_scale()) + 2, rounds = 8;
    long pruned = 0, checked = 0, raised = 0;
    for (int m = 0; m < maps; ++m) {
        uint8_t b[W * H];
        rsr_map *map = nth_random_map(rng, m, eight, b);
        steer(map);
        map->recover_cells = in_place ? 0 : 1 << 20;
        if (m % 2) map->blocks.scan_limit = 0; // the repair's sorted way
        for (int round = 0; round < rounds; ++round) {
            if (round % 2 == 1) { // a region: always a re-cover
                const int x = int(oracle_below(&rng, W - 2)), y = int(oracle_below(&rng, H - 2));
                const int w = 1 + int(oracle_below(&rng, 3)), h = 1 + int(oracle_below(&rng, 3));
                uint8_t cells[9];
                for (int j = 0; j < h; ++j)
                    for (int i = 0; i < w; ++i) {
                        cells[j * w + i] = uint8_t(oracle_below(&rng, 2));
                        b[(y + j) * W + x + i] = cells[j * w + i];
                    }
                ck_assert_int_eq(rsr_update_region(map, x, y, w, h, cells), RSR_OK);
            } else {
                ck_assert_int_eq(oracle_toggle_cells(&rng, map, W, H, 1 + round, b), RSR_OK);
            }
            char what[64];
            snprintf(what, sizeof what, "kind %d, map %d, round %d", m % ORACLE_KINDS, m, round);
            check_promise(map, b, eight, what, pruned, checked, raised);
        }
        rsr_map_destroy(map);
    }
    ck_assert_int_gt(checked, 0);
    ck_assert_int_gt(pruned, 0);
    ck_assert_int_gt(raised, 0);
}
END_TEST

// An update keeps the tree (the pruned search stays the default), and
// without rectangles there is none: the pruned search refuses.
START_TEST(an_update_keeps_the_tree) {
    oracle_rng rng = {9200};
    uint8_t b[W * H];
    rsr_map *map = oracle_random_map(&rng, ORACLE_ROOMS, W, H, 1, 1, b);
    ck_assert_ptr_nonnull(map);
    uint64_t v = 0, before = 0;
    ck_assert_int_eq(rsr_map_get_stat(map, RSR_MAP_STAT_BLOCK_TREE, &v), RSR_OK);
    ck_assert_uint_eq(v, 1);
    ck_assert_int_eq(rsr_map_get_stat(map, RSR_MAP_STAT_DEFAULT_ALGORITHM, &before), RSR_OK);
    ck_assert_int_eq(oracle_toggle_cells(&rng, map, W, H, 20, b), RSR_OK);
    ck_assert_int_eq(rsr_map_get_stat(map, RSR_MAP_STAT_BLOCK_TREE, &v), RSR_OK);
    ck_assert_uint_eq(v, 1);
    ck_assert_int_eq(rsr_map_get_stat(map, RSR_MAP_STAT_DEFAULT_ALGORITHM, &v), RSR_OK);
    ck_assert_uint_eq(v, before);
    ck_assert_int_eq(rsr_preprocess(map), RSR_OK);
    ck_assert_int_eq(rsr_map_get_stat(map, RSR_MAP_STAT_BLOCK_TREE, &v), RSR_OK);
    ck_assert_uint_eq(v, 1);
    ck_assert_int_eq(rsr_map_set_option(map, RSR_OPTION_RECTANGLES, 0), RSR_OK);
    ck_assert_int_eq(rsr_map_get_stat(map, RSR_MAP_STAT_BLOCK_TREE, &v), RSR_OK);
    ck_assert_uint_eq(v, 0);
    rsr_path *path = nullptr;
    ck_assert_int_eq(rsr_path_create(&path), RSR_OK);
    int s = 0, t = W * H - 1;
    while (b[s]) ++s;
    while (b[t]) --t;
    ck_assert_int_eq(
        rsr_find_path_with(map, s % W, s / W, t % W, t / W, RSR_ALGORITHM_JPS_PRUNED, path),
        RSR_ERR_NOT_PREPROCESSED);
    rsr_path_destroy(path);
    rsr_map_destroy(map);
}
END_TEST

// rsr_map_maintain builds a repaired tree again, as rsr_preprocess would
// from the same rectangles, steering as the probes left it (where they do
// not choose again: maintenance_chooses_again); only when its budget
// covers the last build; and a search under way pruned by the old tree is
// told, while others go on.
START_TEST(maintenance_builds_the_tree_again) {
    const int eight = _i & 1;
    oracle_rng rng = {9400 + uint64_t(_i)};
    long pruned = 0, checked = 0, raised = 0;
    for (int m = 0; m < int(4 * test_scale()) + 2; ++m) {
        uint8_t b[W * H];
        rsr_map *map = nth_random_map(rng, m, eight, b);
        const bool steering = map->blocks.steering();
        ck_assert(!map->blocks.repaired());
        ck_assert_int_eq(rsr_map_maintain(map, UINT64_MAX), RSR_OK); // nothing to do
        ck_assert_int_eq(oracle_toggle_cells(&rng, map, W, H, 6, b), RSR_OK);
        if (!map->blocks.built() || !map->blocks.repaired()) { // cleared, or no cell changed
            rsr_map_destroy(map);
            continue;
        }
        // A sliced search on each side of the rebuild: the pruned one is
        // told, JPS goes on.
        int s = 0, t = W * H - 1;
        while (b[s]) ++s;
        while (b[t]) --t;
        rsr_path *pruned_path, *jps_path;
        ck_assert_int_eq(rsr_path_create(&pruned_path), RSR_OK);
        ck_assert_int_eq(rsr_path_create(&jps_path), RSR_OK);
        const rsr_status a = rsr_find_path_begin(map, s % W, s / W, t % W, t / W,
                                                 RSR_ALGORITHM_JPS_PRUNED, pruned_path);
        const rsr_status j =
            rsr_find_path_begin(map, s % W, s / W, t % W, t / W, RSR_ALGORITHM_JPS, jps_path);
        const uint64_t version = map->version, pruning_version = map->pruning_version;
        map->choice_stale = false; // the tree alone
        map->maintain_units = 1;   // a step of one unit: not done in one call
        ck_assert_int_eq(rsr_map_maintain(map, 0), RSR_IN_PROGRESS);
        ck_assert(map->blocks.repaired());
        map->maintain_units = rsr::kMaintainUnits;
        ck_assert_int_eq(rsr_map_maintain(map, UINT64_MAX), RSR_OK);
        ck_assert(map->blocks.built() && !map->blocks.repaired());
        ck_assert_int_eq(map->blocks.steering(), steering);
        ck_assert_uint_eq(map->version, version);
        ck_assert_uint_ne(map->pruning_version, pruning_version);
        if (a == RSR_IN_PROGRESS)
            ck_assert_int_eq(rsr_find_path_step(map, pruned_path, 1000000), RSR_ERR_MAP_CHANGED);
        if (j == RSR_IN_PROGRESS) {
            rsr_status st;
            while ((st = rsr_find_path_step(map, jps_path, 1000000)) == RSR_IN_PROGRESS) {
            }
            ck_assert(st == RSR_OK || st == RSR_ERR_NO_PATH);
        }
        rsr_path_destroy(jps_path);
        rsr_path_destroy(pruned_path);
        check_kind(map, b, eight, m, ", maintained", pruned, checked, raised);
        rsr_map_destroy(map);
    }
    ck_assert_int_gt(checked, 0);
}
END_TEST

// After updates rsr_map_maintain lets the probes choose the default search
// again, last, a probe query at a time while its budget lasts; the tree
// they run on steers, and keeps its waypoints only if they say so; a map
// maintained has nothing left to do; a run cut short goes on over calls,
// and an update starts it again.
START_TEST(maintenance_chooses_again) {
    const int eight = _i & 1;
    oracle_rng rng = {9500 + uint64_t(_i)};
    long pruned = 0, checked = 0, raised = 0;
    for (int m = 0; m < int(4 * test_scale()) + 2; ++m) {
        uint8_t b[W * H];
        rsr_map *map = nth_random_map(rng, m, eight, b);
        ck_assert(!map->choice_stale);
        ck_assert_int_eq(oracle_toggle_cells(&rng, map, W, H, 6, b), RSR_OK);
        if (!map->choice_stale) { // no cell changed
            rsr_map_destroy(map);
            continue;
        }
        const int before = map->default_algorithm;
        ck_assert_int_eq(rsr_map_maintain(map, 0), RSR_IN_PROGRESS);
        ck_assert(map->choice_stale);
        ck_assert_int_eq(map->default_algorithm, before);
        ck_assert_int_eq(rsr_map_maintain(map, UINT64_MAX), RSR_OK);
        ck_assert(!map->choice_stale);
        ck_assert_int_eq(map->tree_steers, map->blocks.steering());
        uint64_t value = 0;
        ck_assert_int_eq(rsr_map_get_stat(map, RSR_MAP_STAT_DEFAULT_ALGORITHM, &value), RSR_OK);
        ck_assert_uint_eq(value, uint64_t(map->default_algorithm));
        ck_assert(map->default_algorithm != RSR_ALGORITHM_AUTO);
        const int chosen = map->default_algorithm;
        ck_assert_int_eq(rsr_map_maintain(map, 0), RSR_OK); // nothing left
        ck_assert_int_eq(map->default_algorithm, chosen);
        ck_assert(!map->probes.run); // its scratch freed
        check_kind(map, b, eight, m, ", chosen again", pruned, checked, raised);
        // A query at a time: a run cut short goes on where it stopped, and
        // an update starts it again.
        ck_assert_int_eq(oracle_toggle_cells(&rng, map, W, H, 6, b), RSR_OK);
        if (map->choice_stale) {
            int allowed = 3, asked = 0;
            ck_assert(!map->choose_again([&](uint64_t) { return ++asked, allowed-- > 0; }));
            ck_assert(map->probes.run && map->probes.run->started() && map->choice_stale);
            ck_assert_int_eq(asked, 4);
            // The map's memory counts the run's.
            uint64_t with = 0, without = 0;
            ck_assert_int_eq(rsr_map_get_stat(map, RSR_MAP_STAT_MEMORY_BYTES, &with), RSR_OK);
            std::unique_ptr<rsr::ProbeRun> run = std::move(map->probes.run);
            ck_assert_int_eq(rsr_map_get_stat(map, RSR_MAP_STAT_MEMORY_BYTES, &without), RSR_OK);
            ck_assert_uint_eq(with - without, run->memory_bytes());
            map->probes.run = std::move(run);
            ck_assert(!map->choose_again([](uint64_t) { return false; })); // no time: no probe
            const uint64_t version = map->version;
            ck_assert_int_eq(oracle_toggle_cells(&rng, map, W, H, 6, b), RSR_OK);
            if (map->version != version) ck_assert(!map->probes.run); // an update drops it
            // Two probes a call (not a clock: the test must not depend on
            // how fast this machine is) until the run is through.
            int calls = 0, left = 0;
            while (!map->choose_again([&](uint64_t) { return left-- > 0; })) {
                left = 2;
                ck_assert_int_lt(++calls, 1000);
            }
            ck_assert_int_gt(calls, 1);
            ck_assert(!map->choice_stale && !map->probes.run);
            check_kind(map, b, eight, m, ", chosen again in slices", pruned, checked, raised);
        }
        rsr_map_destroy(map);
    }
    ck_assert_int_gt(checked, 0);
}
END_TEST

Suite *blocks_suite() {
    Suite *s = suite_create("blocks");
    TCase *tc = tcase_create("blocks");
    tcase_set_timeout(tc, 600);
    tcase_add_loop_test(tc, every_shortest_path_cell_is_allowed, 0, 2);
    tcase_add_loop_test(tc, the_promise_holds_after_updates, 0, 4);
    tcase_add_test(tc, an_update_keeps_the_tree);
    tcase_add_loop_test(tc, maintenance_builds_the_tree_again, 0, 2);
    tcase_add_loop_test(tc, maintenance_chooses_again, 0, 2);
    suite_add_tcase(s, tc);
    return s;
}

} // namespace

RSR_CHECK_MAIN(blocks_suite)
