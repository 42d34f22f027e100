// SPDX-License-Identifier: MIT
// Landmarks (lib/structures/landmarks.hpp) and RSR_ALGORITHM_JPS_LANDMARKS: on many
// small random maps in both neighbourhoods, with one to four landmarks
// placed (the memory budget would place none on maps this small), and
// through random updates: (a) every landmark's values read back against
// their invariant, every legal move changing them by at most its weight,
// and after a fresh build against an independent Dijkstra; (b) the bound
// they give against the true distance from every cell to every goal; (c)
// every query between two free cells answered at the cost of an
// independent Dijkstra on a mirrored grid, the path walked. Then what the
// C API says about them: the budget, the option, a copy, and a repair too
// large for its room.
#include <check.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <queue>
#include <vector>

extern "C" {
#include "oracle.h"
}
#include "helpers.h"
#include "map/map.hpp"

namespace {

// Every legal move (u, v) of the map's grid, with its Move.
void each_move(const rsr::Grid &g, const std::function<void(uint32_t, uint32_t, int)> &f) {
    for (int32_t y = 0; y < g.height; ++y)
        for (int32_t x = 0; x < g.width; ++x) {
            const uint32_t u = g.index(x, y);
            if (g.blocked[u]) continue;
            auto step = [&](int m) { f(u, uint32_t(int64_t(u) + g.offset(m)), m); };
            if (g.eight) g.for_each_legal_move<true>(u, step);
            else g.for_each_legal_move<false>(u, step);
        }
}

// (a) Every trusted landmark: a move changes its value by at most the
// move's weight, and never joins a cell it reaches to one it does not.
// fresh: the values are also exactly the distances in weights (capped).
void check_values(const rsr_map *map, bool fresh, const char *what) {
    const rsr::Grid &g = map->grid;
    const rsr::Landmarks &lm = map->landmarks;
    for (int l = 0; l < lm.slots(); ++l) {
        if (!lm.trusted(l)) continue;
        each_move(g, [&](uint32_t u, uint32_t v, int m) {
            const int32_t a = lm.value(l, u), b = lm.value(l, v);
            const bool ua = a == rsr::Landmarks::kUnreached, ub = b == rsr::Landmarks::kUnreached;
            RSR_REQUIRE(ua == ub,
                        "%s: landmark %d reaches one of (%d,%d) (%d) and (%d,%d) (%d) only", what,
                        l, g.x_of(u), g.y_of(u), a, g.x_of(v), g.y_of(v), b);
            RSR_REQUIRE(ua || std::abs(a - b) <= int32_t(lm.weight(m)),
                        "%s: landmark %d: (%d,%d) %d and (%d,%d) %d, a move of weight %u", what, l,
                        g.x_of(u), g.y_of(u), a, g.x_of(v), g.y_of(v), b, lm.weight(m));
        });
        if (!fresh) continue;
        // Dijkstra in the landmark's weights, from its cell.
        std::vector<uint32_t> d(g.cells(), UINT32_MAX);
        using Entry = std::pair<uint32_t, uint32_t>;
        std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
        const uint32_t src = lm.cells()[size_t(l)];
        d[src] = 0;
        open.push({0, src});
        while (!open.empty()) {
            // Two names, not a structured binding: C++17 lambdas (clang) cannot capture those.
            const uint32_t du = open.top().first, u = open.top().second;
            open.pop();
            if (du != d[u]) continue;
            auto step = [&](int m) {
                const uint32_t v = uint32_t(int64_t(u) + g.offset(m));
                if (du + lm.weight(m) < d[v]) open.push({d[v] = du + lm.weight(m), v});
            };
            if (g.eight) g.for_each_legal_move<true>(u, step);
            else g.for_each_legal_move<false>(u, step);
        }
        for (uint32_t c = 0; c < g.cells(); ++c) {
            if (g.blocked[c]) continue;
            const uint32_t want = d[c] == UINT32_MAX
                                      ? rsr::Landmarks::kUnreached
                                      : std::min<uint32_t>(d[c], rsr::Landmarks::kCap);
            RSR_REQUIRE(lm.value(l, c) == want, "%s: landmark %d at (%d,%d): %u, Dijkstra %u", what,
                        l, g.x_of(c), g.y_of(c), lm.value(l, c), want);
        }
    }
}

// (b) and (c): the bound towards every goal never above the distance, and
// JPS with landmarks (and the default) at the optimum with a legal walk.
void check_queries(const rsr_map *map, const uint8_t *b, int w, int h, int eight,
                   const char *what) {
    rsr_path *path;
    ck_assert_int_eq(rsr_path_create(&path), RSR_OK);
    const rsr::Grid &g = map->grid;
    std::vector<double> dist(size_t(w * h));
    for (int t = 0; t < w * h; ++t) {
        if (b[t]) continue;
        // Distances are symmetric: from the goal to every cell.
        oracle_dijkstra(b, w, h, eight, t % w, t / w, dist.data());
        const rsr::Landmarks::Goal goal = map->landmarks.towards(g.index(t % w, t / w));
        for (int s = 0; s < w * h; ++s) {
            if (b[s] || dist[size_t(s)] < 0) continue;
            const double bound = goal.from(g.index(s % w, s / w));
            RSR_REQUIRE(bound <= dist[size_t(s)] + 1e-9,
                        "%s: bound %.6f from (%d,%d) to (%d,%d) exceeds the distance %.6f", what,
                        bound, s % w, s / w, t % w, t / w, dist[size_t(s)]);
        }
        for (int s = 0; s < w * h; ++s) {
            if (b[s]) continue;
            for (rsr_algorithm a : {RSR_ALGORITHM_JPS_LANDMARKS, RSR_ALGORITHM_AUTO}) {
                const rsr_status st = rsr_find_path_with(map, s % w, s / w, t % w, t / w, a, path);
                if (dist[size_t(s)] < 0) {
                    RSR_REQUIRE(st == RSR_ERR_NO_PATH,
                                "%s (%d,%d)->(%d,%d): algorithm %d status %d, expected no path",
                                what, s % w, s / w, t % w, t / w, int(a), st);
                    continue;
                }
                RSR_REQUIRE(st == RSR_OK && std::fabs(rsr_path_cost(path) - dist[size_t(s)]) < 1e-6,
                            "%s (%d,%d)->(%d,%d): algorithm %d status %d cost %.6f, optimum %.6f",
                            what, s % w, s / w, t % w, t / w, int(a), st, rsr_path_cost(path),
                            dist[size_t(s)]);
                const char *fault = oracle_check_walk(b, w, h, eight, s % w, s / w, t % w, t / w,
                                                      rsr_path_points(path), rsr_path_size(path),
                                                      rsr_path_cost(path));
                RSR_REQUIRE(!fault, "%s (%d,%d)->(%d,%d) algorithm %d: %s", what, s % w, s / w,
                            t % w, t / w, int(a), fault);
            }
        }
    }
    rsr_path_destroy(path);
}

// A random map of one of the oracle's kinds, w and h in [min_side,
// min_side + spread), either neighbourhood, preprocessed with one to four
// landmarks.
struct Case {
    int w, h, eight, count;
    std::vector<uint8_t> b;
    rsr_map *map;
};

Case landmarked_map(oracle_rng *rng, int min_side, int spread) {
    Case c;
    c.w = min_side + oracle_below(rng, spread), c.h = min_side + oracle_below(rng, spread);
    c.eight = oracle_below(rng, 2), c.count = 1 + oracle_below(rng, 4);
    c.b.assign(size_t(c.w * c.h), 0);
    oracle_fill(rng, oracle_below(rng, ORACLE_KINDS), c.w, c.h, c.b.data());
    ck_assert_int_eq(rsr_map_create(c.w, c.h, c.b.data(),
                                    c.eight ? RSR_NEIGHBORHOOD_8 : RSR_NEIGHBORHOOD_4, &c.map),
                     RSR_OK);
    c.map->landmarks_wanted = c.count;
    ck_assert_int_eq(rsr_preprocess(c.map), RSR_OK);
    return c;
}

START_TEST(fresh_landmarks_all_pairs) {
    oracle_rng rng = {0x1a2b3c4d5e6f7ULL + uint64_t(_i) * 0x9e3779b97f4a7c15ULL};
    for (int m = 0; m < 40; ++m) {
        Case c = landmarked_map(&rng, 1, 16);
        const int w = c.w, h = c.h, eight = c.eight, count = c.count;
        const std::vector<uint8_t> &b = c.b;
        rsr_map *map = c.map;
        char what[96];
        std::snprintf(what, sizeof what, "seed %d map %d (%dx%d, %d-conn, %d landmarks)", int(_i),
                      m, w, h, eight ? 8 : 4, count);
        // Placed wherever two free cells are joined.
        int joined = 0;
        for (int c = 0; c + 1 < w * h && !joined; ++c)
            joined = !b[size_t(c)] &&
                     ((c % w + 1 < w && !b[size_t(c + 1)]) || (c + w < w * h && !b[size_t(c + w)]));
        RSR_REQUIRE(!joined || map->landmarks.count() >= 1, "%s: no landmark placed", what);
        check_values(map, true, what);
        check_queries(map, b.data(), w, h, eight, what);
        rsr_map_destroy(map);
    }
}
END_TEST

START_TEST(landmarks_through_updates) {
    oracle_rng rng = {0x7f6e5d4c3b2a1ULL + uint64_t(_i) * 0x9e3779b97f4a7c15ULL};
    for (int m = 0; m < 12; ++m) {
        Case c = landmarked_map(&rng, 2, 13);
        const int w = c.w, h = c.h, eight = c.eight, count = c.count;
        std::vector<uint8_t> &b = c.b;
        rsr_map *map = c.map;
        for (int batch = 0; batch < 8; ++batch) {
            const int updates = 1 + oracle_below(&rng, 4);
            for (int u = 0; u < updates; ++u) {
                const int x = oracle_below(&rng, w), y = oracle_below(&rng, h);
                if (oracle_below(&rng, 5) == 0) { // a region
                    const int rw = 1 + oracle_below(&rng, w - x),
                              rh = 1 + oracle_below(&rng, h - y);
                    std::vector<uint8_t> patch(size_t(rw * rh));
                    const int density = oracle_below(&rng, 100);
                    for (auto &p : patch) p = oracle_below(&rng, 100) < density;
                    ck_assert_int_eq(rsr_update_region(map, x, y, rw, rh, patch.data()), RSR_OK);
                    for (int j = 0; j < rh; ++j)
                        for (int i = 0; i < rw; ++i)
                            b[size_t((y + j) * w + x + i)] = patch[size_t(j * rw + i)];
                } else {
                    const uint8_t v = !b[size_t(y * w + x)];
                    ck_assert_int_eq(rsr_update_cell(map, x, y, v), RSR_OK);
                    b[size_t(y * w + x)] = v;
                }
            }
            // Half the batches bring the landmarks back to exact values
            // (the repairs left, and what blocking loosened).
            const bool maintained = oracle_below(&rng, 2);
            char what[112];
            std::snprintf(what, sizeof what,
                          "seed %d map %d (%dx%d, %d-conn, %d landmarks) batch %d", int(_i), m, w,
                          h, eight ? 8 : 4, count, batch);
            if (maintained) {
                bool all_inexact = true;
                for (int l = 0; l < map->landmarks.slots(); ++l)
                    all_inexact = all_inexact && map->landmarks.inexact(l);
                ck_assert_int_eq(rsr_map_maintain(map, UINT64_MAX), RSR_OK);
                ck_assert(!map->landmarks.repairing());
                // Computed again in slot order, each placed where a fresh
                // build places it on the map as it is now.
                rsr::Landmarks fresh;
                fresh.build(map->grid, map->components, map->landmarks.slots());
                for (size_t l = 0; all_inexact && l < fresh.cells().size(); ++l) {
                    const uint32_t got = map->landmarks.cells()[l], want = fresh.cells()[l];
                    RSR_REQUIRE(got == want,
                                "%s: landmark %d maintained at (%d,%d), a fresh build's at (%d,%d)",
                                what, int(l), map->grid.x_of(got), map->grid.y_of(got),
                                map->grid.x_of(want), map->grid.y_of(want));
                }
            }
            check_values(map, maintained, what);
            check_queries(map, b.data(), w, h, eight, what);
        }
        rsr_map_destroy(map);
    }
}
END_TEST

// Open ground with rooms: what the budget places, and the option.
START_TEST(budget_and_option) {
    const int w = 256, h = 256;
    std::vector<uint8_t> b(size_t(w * h), 0);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            if ((x % 32 == 0 && y % 16 != 8) || (y % 32 == 0 && x % 16 != 8))
                b[size_t(y * w + x)] = 1;
    rsr_map *map;
    ck_assert_int_eq(rsr_map_create(w, h, b.data(), RSR_NEIGHBORHOOD_8, &map), RSR_OK);
    uint64_t n = 9, bytes = 0;
    ck_assert_int_eq(rsr_map_get_stat(map, RSR_MAP_STAT_LANDMARKS, &n), RSR_OK);
    ck_assert_uint_eq(n, 0); // not preprocessed
    ck_assert_int_eq(rsr_preprocess(map), RSR_OK);
    ck_assert_int_eq(rsr_map_get_stat(map, RSR_MAP_STAT_LANDMARKS, &n), RSR_OK);
    ck_assert_int_eq(rsr_map_get_stat(map, RSR_MAP_STAT_MEMORY_BYTES, &bytes), RSR_OK);
    ck_assert_uint_ge(n, 1);
    ck_assert_uint_le(n, 4);
    ck_assert_uint_le(bytes, 16u * uint64_t(w * h));
    int on = 0;
    ck_assert_int_eq(rsr_map_get_option(map, RSR_OPTION_LANDMARKS, &on), RSR_OK);
    ck_assert_int_eq(on, 1);
    // Off: rebuilt without them, and JPS with landmarks answers as JPS pruned.
    ck_assert_int_eq(rsr_map_set_option(map, RSR_OPTION_LANDMARKS, 0), RSR_OK);
    ck_assert_int_eq(rsr_map_get_stat(map, RSR_MAP_STAT_LANDMARKS, &n), RSR_OK);
    ck_assert_uint_eq(n, 0);
    uint64_t fewer = 0;
    ck_assert_int_eq(rsr_map_get_stat(map, RSR_MAP_STAT_MEMORY_BYTES, &fewer), RSR_OK);
    ck_assert_uint_lt(fewer, bytes);
    rsr_path *path;
    ck_assert_int_eq(rsr_path_create(&path), RSR_OK);
    ck_assert_int_eq(rsr_find_path_with(map, 1, 1, 250, 250, RSR_ALGORITHM_JPS_LANDMARKS, path),
                     RSR_OK);
    const double cost = rsr_path_cost(path);
    ck_assert_int_eq(rsr_map_set_option(map, RSR_OPTION_LANDMARKS, 1), RSR_OK);
    ck_assert_int_eq(rsr_map_get_stat(map, RSR_MAP_STAT_LANDMARKS, &n), RSR_OK);
    ck_assert_uint_ge(n, 1);
    ck_assert_int_eq(rsr_find_path_with(map, 1, 1, 250, 250, RSR_ALGORITHM_JPS_LANDMARKS, path),
                     RSR_OK);
    ck_assert(std::fabs(rsr_path_cost(path) - cost) < 1e-9);
    // Not preprocessed, it needs what JPS pruned needs.
    rsr_map *plain;
    ck_assert_int_eq(rsr_map_create(w, h, b.data(), RSR_NEIGHBORHOOD_8, &plain), RSR_OK);
    ck_assert_int_eq(rsr_find_path_with(plain, 1, 1, 250, 250, RSR_ALGORITHM_JPS_LANDMARKS, path),
                     RSR_ERR_NOT_PREPROCESSED);
    // A map too small for any within the budget.
    rsr_map *tiny;
    ck_assert_int_eq(rsr_map_create(8, 8, b.data() + 1, RSR_NEIGHBORHOOD_8, &tiny), RSR_OK);
    ck_assert_int_eq(rsr_preprocess(tiny), RSR_OK);
    ck_assert_int_eq(rsr_map_get_stat(tiny, RSR_MAP_STAT_LANDMARKS, &n), RSR_OK);
    ck_assert_uint_eq(n, 0);
    rsr_map_destroy(tiny);
    rsr_map_destroy(plain);
    rsr_path_destroy(path);
    rsr_map_destroy(map);
}
END_TEST

// An 8-connected map of w x h cells b, preprocessed with two landmarks.
rsr_map *two_landmarks(const std::vector<uint8_t> &b, int w, int h) {
    rsr_map *map;
    ck_assert_int_eq(rsr_map_create(w, h, b.data(), RSR_NEIGHBORHOOD_8, &map), RSR_OK);
    map->landmarks_wanted = 2;
    ck_assert_int_eq(rsr_preprocess(map), RSR_OK);
    uint64_t n = 0;
    ck_assert_int_eq(rsr_map_get_stat(map, RSR_MAP_STAT_LANDMARKS, &n), RSR_OK);
    ck_assert_uint_eq(n, 2);
    return map;
}

// Two halves joined far from the landmarks; opening a door in the wall
// between them shortens the way to most of the far half, more than an
// update lowers: that landmark waits for rsr_map_maintain, the answers stay
// optimal meanwhile. A copy repairs as the original does.
START_TEST(a_long_repair_waits_for_maintain) {
    const int w = 200, h = 100;
    std::vector<uint8_t> b(size_t(w * h), 0);
    for (int y = 0; y < h - 1; ++y) b[size_t(y * w + w / 2)] = 1; // a wall, open at the bottom
    rsr_map *map = two_landmarks(b, w, h);
    uint64_t n = 0;
    ck_assert_int_eq(rsr_map_maintain(map, 0), RSR_OK); // nothing to do
    ck_assert_int_eq(rsr_map_maintain(NULL, 0), RSR_ERR_INVALID_ARGUMENT);
    rsr_map *copy;
    ck_assert_int_eq(rsr_map_copy(map, &copy), RSR_OK);
    // A small repair: a cell freed in an open field keeps both.
    ck_assert_int_eq(rsr_update_cell(copy, 20, 20, 1), RSR_OK);
    ck_assert_int_eq(rsr_update_cell(copy, 20, 20, 0), RSR_OK);
    ck_assert_int_eq(rsr_map_get_stat(copy, RSR_MAP_STAT_LANDMARKS, &n), RSR_OK);
    ck_assert_uint_eq(n, 2);
    check_values(copy, false, "the copy after a small repair");
    b[size_t(w / 2)] = 0;
    rsr_path *path;
    ck_assert_int_eq(rsr_path_create(&path), RSR_OK);
    std::vector<double> dist(size_t(w * h));
    oracle_dijkstra(b.data(), w, h, 1, 0, 0, dist.data());
    auto answers = [&](rsr_map *m) {
        for (int t = 0; t < w * h; t += 97) {
            if (b[size_t(t)]) continue;
            ck_assert_int_eq(
                rsr_find_path_with(m, 0, 0, t % w, t / w, RSR_ALGORITHM_JPS_LANDMARKS, path),
                RSR_OK);
            ck_assert(std::fabs(rsr_path_cost(path) - dist[size_t(t)]) < 1e-6);
        }
    };
    for (rsr_map *m : {map, copy}) {
        // The door at the top: the far half's values fall, more than one
        // update lowers.
        ck_assert_int_eq(rsr_update_cell(m, w / 2, 0, 0), RSR_OK);
        ck_assert_int_eq(rsr_map_get_stat(m, RSR_MAP_STAT_LANDMARKS, &n), RSR_OK);
        ck_assert_uint_lt(n, 2);
        ck_assert(m->landmarks.repairing());
        answers(m); // steered by the landmark not under repair, if any
        const uint64_t version = m->version;
        ck_assert_int_eq(rsr_map_maintain(m, UINT64_MAX), RSR_OK);
        ck_assert_uint_eq(m->version, version); // nothing a search under way reads
        ck_assert(!m->landmarks.repairing());
        ck_assert_int_eq(rsr_map_get_stat(m, RSR_MAP_STAT_LANDMARKS, &n), RSR_OK);
        ck_assert_uint_eq(n, 2);
        check_values(m, false, "after the door and maintenance");
        answers(m);
    }
    rsr_path_destroy(path);
    rsr_map_destroy(copy);
    rsr_map_destroy(map);
}
END_TEST

// A block of cells freed at once seeds more cells than a repair's heap
// holds on a small map: the landmarks are dropped, the answers stay
// optimal, and rsr_map_maintain (with time for a Dijkstra) or
// rsr_preprocess brings them back, exact.
START_TEST(a_repair_too_large_drops_a_landmark) {
    const int w = 100, h = 100, s = 40, x0 = 30, y0 = 30;
    std::vector<uint8_t> b(size_t(w * h), 0);
    for (int y = y0; y < y0 + s; ++y)
        for (int x = x0; x < x0 + s; ++x) b[size_t(y * w + x)] = 1;
    rsr_map *map = two_landmarks(b, w, h);
    uint64_t n = 0;
    const std::vector<uint8_t> open(size_t(s * s), 0);
    rsr_map *copy;
    ck_assert_int_eq(rsr_map_copy(map, &copy), RSR_OK);
    for (rsr_map *m : {map, copy})
        ck_assert_int_eq(rsr_update_region(m, x0, y0, s, s, open.data()), RSR_OK);
    ck_assert_int_eq(rsr_map_maintain(map, 0), RSR_IN_PROGRESS); // no time for a Dijkstra
    ck_assert_int_eq(rsr_map_get_stat(map, RSR_MAP_STAT_LANDMARKS, &n), RSR_OK);
    ck_assert_uint_eq(n, 0);
    rsr_path *path;
    ck_assert_int_eq(rsr_path_create(&path), RSR_OK);
    ck_assert_int_eq(rsr_find_path_with(map, 0, 0, 99, 99, RSR_ALGORITHM_JPS_LANDMARKS, path),
                     RSR_OK);
    ck_assert(std::fabs(rsr_path_cost(path) - 99 * std::sqrt(2.0)) < 1e-6);
    ck_assert_int_eq(rsr_map_maintain(map, UINT64_MAX), RSR_OK);
    ck_assert_int_eq(rsr_map_get_stat(map, RSR_MAP_STAT_LANDMARKS, &n), RSR_OK);
    ck_assert_uint_eq(n, 2);
    check_values(map, true, "maintained");
    ck_assert_int_eq(rsr_find_path_with(map, 0, 0, 99, 99, RSR_ALGORITHM_JPS_LANDMARKS, path),
                     RSR_OK);
    ck_assert(std::fabs(rsr_path_cost(path) - 99 * std::sqrt(2.0)) < 1e-6);
    // rsr_preprocess after updates rebuilds: both again, as fresh.
    rsr_map *maintained = map;
    map = copy;
    ck_assert_int_eq(rsr_preprocess(map), RSR_OK);
    ck_assert_int_eq(rsr_map_get_stat(map, RSR_MAP_STAT_LANDMARKS, &n), RSR_OK);
    ck_assert_uint_eq(n, 2);
    check_values(map, true, "rebuilt");
    rsr_path_destroy(path);
    rsr_map_destroy(map);
    rsr_map_destroy(maintained);
}
END_TEST

// A largest component of fewer cells than the landmarks wanted: as many
// slots as were placed, and maintenance after an update finishes.
START_TEST(a_component_smaller_than_the_landmarks) {
    const int w = 12, h = 12;
    for (int eight = 0; eight < 2; ++eight) {
        std::vector<uint8_t> b(size_t(w * h), 1);
        b[0] = b[1] = 0;          // the largest component: two cells
        b[size_t(5 * w + 5)] = 0; // and one alone
        rsr_map *map;
        ck_assert_int_eq(
            rsr_map_create(w, h, b.data(), eight ? RSR_NEIGHBORHOOD_8 : RSR_NEIGHBORHOOD_4, &map),
            RSR_OK);
        map->landmarks_wanted = 4;
        ck_assert_int_eq(rsr_preprocess(map), RSR_OK);
        ck_assert_int_eq(map->landmarks.slots(), 2);
        ck_assert_uint_eq(map->landmarks.cells().size(), 2);
        ck_assert_int_eq(rsr_update_cell(map, 5, 5, 1), RSR_OK); // loosens both
        b[size_t(5 * w + 5)] = 1;
        ck_assert_int_eq(rsr_map_maintain(map, UINT64_MAX), RSR_OK);
        ck_assert_int_eq(rsr_map_maintain(map, 0), RSR_OK); // nothing left
        ck_assert_int_eq(map->landmarks.count(), 2);
        check_values(map, true, "a component of two cells, maintained");
        check_queries(map, b.data(), w, h, eight, "a component of two cells, maintained");
        rsr_map_destroy(map);
    }
}
END_TEST

Suite *landmarks_suite() {
    Suite *s = suite_create("landmarks");
    TCase *tc = tcase_create("landmarks");
    tcase_set_timeout(tc, 600);
    tcase_add_loop_test(tc, fresh_landmarks_all_pairs, 0, 6);
    tcase_add_loop_test(tc, landmarks_through_updates, 0, 6);
    tcase_add_test(tc, budget_and_option);
    tcase_add_test(tc, a_long_repair_waits_for_maintain);
    tcase_add_test(tc, a_repair_too_large_drops_a_landmark);
    tcase_add_test(tc, a_component_smaller_than_the_landmarks);
    suite_add_tcase(s, tc);
    return s;
}

} // namespace

RSR_CHECK_MAIN(landmarks_suite)
