// SPDX-License-Identifier: MIT
// Component labels (lib/structures/components.hpp) repaired by region
// updates that block several cells at once: walls that cut a room in two
// or three, blocks beside freed cells, random regions on random walled
// maps, in both neighbourhoods, plain and preprocessed. After every update
// the labels are read back against a 4-connected flood fill of a mirrored
// grid written here (with no corner cutting those are the components of
// either neighbourhood), and the repair must have stayed local (the labels
// fresh, not left for the next reader to compute again), except past the
// pieces one update floods, where the fallback must give the same answer.
#include <check.h>

#include <cstdint>
#include <vector>

extern "C" {
#include "oracle.h"
}
#include "helpers.h"
#include "map/map.hpp"

namespace {

struct World {
    int w, h;
    bool eight;
    std::vector<uint8_t> b; // mirrored cells, 1 = blocked
    rsr_map *map = nullptr;

    World(int w_, int h_, bool eight_, bool preprocess, std::vector<uint8_t> cells)
        : w(w_), h(h_), eight(eight_), b(std::move(cells)) {
        ck_assert_int_eq(
            rsr_map_create(w, h, b.data(), eight ? RSR_NEIGHBORHOOD_8 : RSR_NEIGHBORHOOD_4, &map),
            RSR_OK);
        if (preprocess) ck_assert_int_eq(rsr_preprocess(map), RSR_OK);
    }
    ~World() { rsr_map_destroy(map); }
    World(const World &) = delete;
    World &operator=(const World &) = delete;

    // Sets a region in the map and in the mirror; whether the labels then
    // stayed fresh (read before anything recomputes them).
    bool region(int x, int y, int rw, int rh, const std::vector<uint8_t> &cells) {
        ck_assert_int_eq(rsr_update_region(map, x, y, rw, rh, cells.data()), RSR_OK);
        for (int j = 0; j < rh; ++j)
            for (int i = 0; i < rw; ++i) b[size_t((y + j) * w + x + i)] = cells[size_t(j * rw + i)];
        return map->components.fresh();
    }
    bool all_blocked(int x, int y, int rw, int rh) {
        return region(x, y, rw, rh, std::vector<uint8_t>(size_t(rw * rh), 1));
    }
};

// The flood's components, and the map's labels checked against them one to
// one (and the count); returns the number of components.
int check_labels(const World &s, const char *what) {
    const int n = s.w * s.h;
    std::vector<int> comp(size_t(n), -1), stack;
    int count = 0;
    for (int c = 0; c < n; ++c) {
        if (s.b[size_t(c)] || comp[size_t(c)] >= 0) continue;
        comp[size_t(c)] = count;
        stack.assign(1, c);
        while (!stack.empty()) {
            const int v = stack.back();
            stack.pop_back();
            const int x = v % s.w, y = v / s.w;
            const int nx[4] = {x - 1, x + 1, x, x}, ny[4] = {y, y, y - 1, y + 1};
            for (int k = 0; k < 4; ++k) {
                if (nx[k] < 0 || ny[k] < 0 || nx[k] >= s.w || ny[k] >= s.h) continue;
                const int u = ny[k] * s.w + nx[k];
                if (s.b[size_t(u)] || comp[size_t(u)] >= 0) continue;
                comp[size_t(u)] = count;
                stack.push_back(u);
            }
        }
        ++count;
    }
    std::vector<uint32_t> label_of(size_t(count), 0);
    std::vector<int> comp_of_label;
    for (int c = 0; c < n; ++c) {
        const uint32_t l = rsr_map_component(s.map, c % s.w, c / s.w);
        if (comp[size_t(c)] < 0) {
            RSR_REQUIRE(l == 0, "%s: blocked (%d,%d) has label %u", what, c % s.w, c / s.w, l);
            continue;
        }
        RSR_REQUIRE(l != 0, "%s: free (%d,%d) has no label", what, c % s.w, c / s.w);
        uint32_t &mine = label_of[size_t(comp[size_t(c)])];
        if (mine == 0) mine = l;
        RSR_REQUIRE(mine == l, "%s: (%d,%d) label %u, its component's %u", what, c % s.w, c / s.w,
                    l, mine);
        if (comp_of_label.size() <= l) comp_of_label.resize(l + 1, -1);
        if (comp_of_label[l] < 0) comp_of_label[l] = comp[size_t(c)];
        RSR_REQUIRE(comp_of_label[l] == comp[size_t(c)], "%s: label %u names two components", what,
                    l);
    }
    uint64_t stat = 0;
    ck_assert_int_eq(rsr_map_get_stat(s.map, RSR_MAP_STAT_COMPONENTS, &stat), RSR_OK);
    RSR_REQUIRE(stat == uint64_t(count), "%s: %llu components, the flood %d", what,
                (unsigned long long)stat, count);
    return count;
}

// _i: bit 0 = 8-connected, bit 1 = preprocessed.
START_TEST(walls_cut_a_room_in_two_and_three) {
    const bool eight = _i & 1, prep = _i & 2;
    enum { w = 40, h = 30 };
    World s(w, h, eight, prep, std::vector<uint8_t>(w * h, 0));
    ck_assert_int_eq(check_labels(s, "open"), 1);
    // A wall down column 12 with one gap, then the gap closed by a region
    // of two cells: two pieces.
    ck_assert(s.all_blocked(12, 0, 1, 14));
    ck_assert(s.all_blocked(12, 16, 1, 14));
    ck_assert_int_eq(check_labels(s, "a wall with a gap"), 1);
    ck_assert_msg(s.all_blocked(12, 14, 1, 2), "closing the gap was not repaired locally");
    ck_assert_int_eq(check_labels(s, "the gap closed"), 2);
    // A wall of two columns at once across the right side, top to bottom:
    // three pieces.
    ck_assert_msg(s.all_blocked(26, 0, 2, h), "a second wall was not repaired locally");
    ck_assert_int_eq(check_labels(s, "two walls"), 3);
    // Both walls opened and closed again in one region each, with cells
    // freed beside blocked ones in the same update.
    std::vector<uint8_t> open_gap(2 * 3, 0);
    ck_assert(s.region(26, 10, 2, 3, open_gap));
    ck_assert_int_eq(check_labels(s, "the second wall opened"), 2);
    // x 11..13, y 13..16, in one update: a cell of the first wall freed
    // (it joins the middle only), the cell left of it blocked, and one
    // more beside the wall.
    std::vector<uint8_t> mixed = {0, 1, 0, //
                                  1, 0, 0, //
                                  0, 1, 1, //
                                  0, 1, 0};
    ck_assert_msg(s.region(11, 13, 3, 4, mixed), "a mixed region was not repaired locally");
    ck_assert_int_eq(check_labels(s, "a mixed region"), 2);
    // A cross of walls in x 0..10, in one region: the left part falls into
    // three pieces (its two right quadrants still meet along x = 11).
    std::vector<uint8_t> cross(11 * h, 0);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < 11; ++x) cross[size_t(y * 11 + x)] = x == 5 || y == 9;
    ck_assert_msg(s.region(0, 0, 11, h, cross), "a cross was not repaired locally");
    ck_assert_int_eq(check_labels(s, "a cross"), 4);
    // A block inside a room splits nothing.
    ck_assert(s.all_blocked(30, 5, 4, 4));
    ck_assert_int_eq(check_labels(s, "a block inside a room"), 4);
}
END_TEST

// Random walled maps, random regions (walls, gaps, blocks of mixed cells)
// and single cells: every region update small enough is repaired locally,
// and the labels always match the flood.
START_TEST(random_regions_against_the_flood) {
    const bool eight = _i & 1, prep = _i & 2;
    oracle_rng rng = {0xc0a1 + uint64_t(_i)};
    const int maps = int(10 * test_scale()) + 2;
    int local = 0, regions = 0;
    for (int k = 0; k < maps; ++k) {
        const int w = 24 + int(oracle_below(&rng, 40)), h = 16 + int(oracle_below(&rng, 30));
        std::vector<uint8_t> b(size_t(w * h));
        oracle_fill(&rng, k % ORACLE_KINDS, w, h, b.data());
        World s(w, h, eight, prep, b);
        check_labels(s, "rsr_map_create");
        for (int round = 0; round < 60; ++round) {
            const int rw = 1 + int(oracle_below(&rng, 8)), rh = 1 + int(oracle_below(&rng, 8));
            const int x = int(oracle_below(&rng, uint32_t(w - rw + 1)));
            const int y = int(oracle_below(&rng, uint32_t(h - rh + 1)));
            std::vector<uint8_t> cells(size_t(rw * rh));
            const int fill = int(oracle_below(&rng, 4));
            for (auto &c : cells)
                c = uint8_t(fill < 2    ? fill
                            : fill == 2 ? oracle_below(&rng, 2)
                                        : oracle_below(&rng, 5) != 0);
            ++regions;
            const bool fresh = s.region(x, y, rw, rh, cells);
            local += fresh;
            // The ring of a region of at most 8x8 cells holds fewer cells
            // than the pieces the floods would give up at.
            RSR_REQUIRE(fresh, "map %d round %d: a %dx%d region at (%d,%d) left the labels stale",
                        k, round, rw, rh, x, y);
            check_labels(s, "rsr_update_region");
            if (round % 3 == 0) {
                const int c = int(oracle_below(&rng, uint32_t(w * h)));
                s.b[size_t(c)] = !s.b[size_t(c)];
                ck_assert_int_eq(rsr_update_cell(s.map, c % w, c / w, s.b[size_t(c)]), RSR_OK);
                check_labels(s, "rsr_update_cell");
            }
        }
    }
    ck_assert_int_eq(local, regions);
}
END_TEST

// Past the pieces one update floods (a checkerboard, every free cell a
// piece of its own) the labels are left stale, and read back right.
START_TEST(too_many_pieces_fall_back) {
    const bool eight = _i & 1, prep = _i & 2;
    enum { w = 37, h = 23, rw = w - w / 2 };
    World s(w, h, eight, prep, std::vector<uint8_t>(w * h, 0));
    std::vector<uint8_t> cells(size_t(rw * h));
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < rw; ++x) cells[size_t(y * rw + x)] = x == 0 || ((x + y) & 1);
    ck_assert_msg(!s.region(w / 2, 0, rw, h, cells), "the checkerboard was repaired in the update");
    check_labels(s, "a checkerboard");
    ck_assert(s.map->components.fresh());
}
END_TEST

Suite *components_suite() {
    Suite *s = suite_create("internal-components");
    TCase *tc = tcase_create("components");
    tcase_set_timeout(tc, 600);
    tcase_add_loop_test(tc, walls_cut_a_room_in_two_and_three, 0, 4);
    tcase_add_loop_test(tc, random_regions_against_the_flood, 0, 4);
    tcase_add_loop_test(tc, too_many_pieces_fall_back, 0, 4);
    suite_add_tcase(s, tc);
    return s;
}

} // namespace

RSR_CHECK_MAIN(components_suite)
