// SPDX-License-Identifier: MIT
// The fast macro-edge generator (lib/structures/macro_edges.hpp) against E(m) computed
// straight from its definition (doc/design.md, "The macro edges E(m)"),
// on random rectangles with random retained cells (made by freeing random
// cells of the ring around the rectangle, since the retained cells are read
// off the grid): the generator must
// yield a superset of E(m), only retained cells of the rectangle other than
// m, and the right primary flag for each; clipped to a box around m, it
// must yield exactly its unclipped candidates inside the box.
#include <check.h>

#include <cmath>
#include <cstdio>
#include <set>
#include <utility>
#include <vector>

#include "helpers.h"
#include "structures/decomposition.hpp"
#include "structures/macro_edges.hpp"
#include "retained-rule.hpp"

namespace {

using rsr::Rect;

struct Cell {
    int x, y;
    bool operator<(const Cell &o) const { return x < o.x || (x == o.x && y < o.y); }
    bool operator==(const Cell &o) const { return x == o.x && y == o.y; }
};

double dist(Cell a, Cell b, bool eight) {
    int dx = std::abs(a.x - b.x), dy = std::abs(a.y - b.y);
    if (!eight) return dx + dy;
    return std::max(dx, dy) + (std::sqrt(2.0) - 1.0) * std::min(dx, dy);
}

// Sides as a bit set: 1 top, 2 bottom, 4 left, 8 right.
unsigned sides(const Rect &r, Cell c) {
    return (c.y == r.y0 ? 1u : 0u) | (c.y == r.y1 ? 2u : 0u) | (c.x == r.x0 ? 4u : 0u) |
           (c.x == r.x1 ? 8u : 0u);
}

unsigned opposite(unsigned s) {
    return ((s & 1u) << 1) | ((s & 2u) >> 1) | ((s & 4u) << 1) | ((s & 8u) >> 1);
}

bool one_side(unsigned s) { return s != 0 && (s & (s - 1)) == 0; }

// Secondary: n lies on exactly one side, shares no side with u, and that
// side is opposite to a side of u.
bool secondary(const Rect &r, Cell u, Cell n) {
    unsigned su = sides(r, u), sn = sides(r, n);
    return one_side(sn) && (sn & su) == 0 && (sn & opposite(su)) != 0;
}

struct Fixture {
    rsr::Grid grid;
    rsr::BitGrid bits;
    rsr::Decomposition dec;
    Rect r;
};

// A grid holding one free rectangle r inside a ring of cells each free with
// probability density/100 (every one when density is 100); the grid's
// neighbourhood is set before the bit lines are built.
void make(Fixture &f, int w, int h, int density, bool eight, unsigned &seed) {
    f.grid = rsr::Grid(w + 2, h + 2);
    f.grid.eight = f.dec.eight = eight;
    f.r = Rect{1, 1, w, h};
    f.dec.rect_of.assign_wide(f.grid.cells());
    f.dec.rects.clear();
    f.dec.rects.reserve_more(1);
    f.dec.rects.add(f.r);
    for (int y = 0; y <= h + 1; ++y)
        for (int x = 0; x <= w + 1; ++x) {
            uint32_t c = f.grid.index(x, y);
            if (f.r.contains(x, y)) {
                f.grid.blocked[c] = 0;
                f.dec.rect_of.set(c, 0);
                continue;
            }
            seed = seed * 1103515245u + 12345u;
            f.grid.blocked[c] = int((seed >> 16) % 100u) < density ? 0 : 1;
        }
    f.bits.build(f.grid);
}

bool retained(const Fixture &f, int x, int y) {
    return retained_by_definition(f.grid, true, f.r, x, y);
}

std::set<Cell> definition(const Fixture &f, Cell m, bool eight) {
    std::vector<Cell> kept;
    for (int y = f.r.y0; y <= f.r.y1; ++y)
        for (int x = f.r.x0; x <= f.r.x1; ++x)
            if (retained(f, x, y)) kept.push_back({x, y});
    std::set<Cell> e;
    for (Cell n : kept) {
        if (n == m) continue;
        bool dominated = false;
        for (Cell c : kept) {
            if (c == m || c == n) continue;
            if (std::fabs(dist(m, c, eight) + dist(c, n, eight) - dist(m, n, eight)) < 1e-9 &&
                !secondary(f.r, c, n)) {
                dominated = true;
                break;
            }
        }
        if (!dominated) e.insert(n);
    }
    return e;
}

void check_rectangles(bool eight, int rounds) {
    unsigned seed = eight ? 7u : 11u;
    long edges = 0, needed = 0;
    for (int round = 0; round < rounds; ++round) {
        seed = seed * 1103515245u + 12345u;
        int w = 1 + int((seed >> 16) % 11u);
        seed = seed * 1103515245u + 12345u;
        int h = 1 + int((seed >> 16) % 11u);
        seed = seed * 1103515245u + 12345u;
        int density = (seed >> 16) % 4u == 0 ? 100 : int((seed >> 16) % 70u);
        Fixture f;
        make(f, w, h, density, eight, seed);
        for (int my = f.r.y0; my <= f.r.y1; ++my)
            for (int mx = f.r.x0; mx <= f.r.x1; ++mx) {
                Cell m{mx, my};
                std::set<Cell> want = definition(f, m, eight);
                std::set<Cell> got;
                rsr::for_each_macro_edge(
                    f.dec, f.bits, f.r, mx, my, false, [&](int32_t x, int32_t y, bool primary) {
                        Cell n{x, y};
                        RSR_REQUIRE(retained(f, x, y),
                                    "%dx%d m=(%d,%d): emitted (%d,%d) is not retained", w, h, mx,
                                    my, x, y);
                        RSR_REQUIRE(!(n == m), "%dx%d m=(%d,%d): emitted m itself", w, h, mx, my);
                        RSR_REQUIRE(primary == !secondary(f.r, m, n),
                                    "%dx%d m=(%d,%d) n=(%d,%d): primary flag %d is wrong", w, h, mx,
                                    my, x, y, int(primary));
                        got.insert(n);
                        ++edges;
                    });
                // primary_only: every primary member of E(m) still comes.
                std::set<Cell> got_primary;
                rsr::for_each_macro_edge(
                    f.dec, f.bits, f.r, mx, my, true, [&](int32_t x, int32_t y, bool primary) {
                        RSR_REQUIRE(primary, "primary_only emitted a secondary edge");
                        got_primary.insert(Cell{x, y});
                    });
                for (Cell n : want)
                    if (!secondary(f.r, m, n))
                        RSR_REQUIRE(
                            got_primary.count(n), "%s %dx%d m=(%d,%d): primary_only misses (%d,%d)",
                            eight ? "8-conn" : "4-conn", w, h, mx - 1, my - 1, n.x - 1, n.y - 1);
                // A clip box around m (as directional pruning makes them):
                // exactly the unclipped candidates inside it, both modes.
                for (int k = 0; k < 4; ++k) {
                    seed = seed * 1103515245u + 12345u;
                    const unsigned cut = seed >> 16;
                    rsr::Rect keep = f.r;
                    if (cut & 1u) keep.x0 = mx;
                    if (cut & 2u) keep.x1 = mx;
                    if (cut & 4u) keep.y0 = my;
                    if (cut & 8u) keep.y1 = my;
                    auto inside = [&](Cell n) {
                        return n.x >= keep.x0 && n.x <= keep.x1 && n.y >= keep.y0 && n.y <= keep.y1;
                    };
                    for (bool primary_only : {false, true}) {
                        std::multiset<Cell> full, clipped;
                        rsr::for_each_macro_edge(f.dec, f.bits, f.r, mx, my, primary_only,
                                                 [&](int32_t x, int32_t y, bool) {
                                                     if (inside(Cell{x, y}))
                                                         full.insert(Cell{x, y});
                                                 });
                        rsr::for_each_macro_edge(f.dec, f.bits, f.r, keep, mx, my, primary_only,
                                                 [&](int32_t x, int32_t y, bool) {
                                                     clipped.insert(Cell{x, y});
                                                 });
                        RSR_REQUIRE(full == clipped,
                                    "%s %dx%d m=(%d,%d) clip (%d,%d)-(%d,%d)%s: %zu clipped, %zu "
                                    "unclipped inside",
                                    eight ? "8-conn" : "4-conn", w, h, mx, my, keep.x0, keep.y0,
                                    keep.x1, keep.y1, primary_only ? " primary only" : "",
                                    clipped.size(), full.size());
                    }
                }
                needed += long(want.size());
                for (Cell n : want)
                    RSR_REQUIRE(got.count(n),
                                "%s %dx%d density %d m=(%d,%d): misses edge to (%d,%d)",
                                eight ? "8-conn" : "4-conn", w, h, density, mx - 1, my - 1, n.x - 1,
                                n.y - 1);
            }
    }
    std::printf("%d-connected: %ld edges generated for %ld in E(m) (%.1f%% excess)\n",
                eight ? 8 : 4, edges, needed,
                needed ? 100.0 * double(edges - needed) / double(needed) : 0.0);
}

START_TEST(macro_edges_eight) { check_rectangles(true, int(10000 * test_scale())); }
END_TEST

START_TEST(macro_edges_four) { check_rectangles(false, int(10000 * test_scale())); }
END_TEST

Suite *macro_edges_suite() {
    Suite *s = suite_create("macro edges");
    TCase *tc = tcase_create("against the definition");
    tcase_set_timeout(tc, 300);
    tcase_add_test(tc, macro_edges_eight);
    tcase_add_test(tc, macro_edges_four);
    suite_add_tcase(s, tc);
    return s;
}

} // namespace

RSR_CHECK_MAIN(macro_edges_suite)
