// SPDX-License-Identifier: MIT
// Allocation failure and size limits. This program replaces the global
// operator new and links the static internals, so every allocation librsr
// makes goes through an allocator the test can make fail: on exactly the
// Nth call, or on every call from the Nth on. For N = 1, 2, 3, ... each
// entry point must either succeed with a right answer or return
// RSR_ERR_OUT_OF_MEMORY with its out parameter NULL, the map exactly as it
// was (cells, options, decomposition) and still answering like the oracle,
// and nothing leaked once every handle is destroyed. Also: sizes beyond
// RSR_MAX_SIDE / RSR_MAX_CELLS are refused before anything is allocated.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <new>
#include <string>
#include <unistd.h>
#include <vector>

#include "helpers.h"
#include "rsr.h"
extern "C" {
#include "oracle.h"
}

// ------------------------------------------------------------ allocator

// The replacement operator new and delete below are malloc and free by
// design; GCC's mismatch warning sees them inlined into each other.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif

namespace {

enum class FailMode { once, from };

// Counters are atomic: rsr_find_paths allocates on worker threads.
std::atomic<long> calls{0};        // operator new calls while armed
std::atomic<long> fail_at{0};      // 0: disarmed
std::atomic<long> injected{0};     // failures injected while armed
std::atomic<long> live{0};         // blocks allocated and not yet freed
std::atomic<size_t> largest{0};    // largest request since reset_largest()
std::atomic<size_t> cap{SIZE_MAX}; // larger requests fail (a small machine)
FailMode mode = FailMode::once;

bool should_fail(size_t size) {
    size_t seen = largest.load(std::memory_order_relaxed);
    while (size > seen && !largest.compare_exchange_weak(seen, size)) {
    }
    if (size > cap.load(std::memory_order_relaxed)) return true;
    const long at = fail_at.load(std::memory_order_relaxed);
    if (at == 0) return false;
    const long n = calls.fetch_add(1) + 1;
    if (mode == FailMode::once ? n != at : n < at) return false;
    injected.fetch_add(1);
    return true;
}

void *allocate(size_t size) {
    if (should_fail(size)) return nullptr;
    void *p = std::malloc(size ? size : 1);
    if (p) live.fetch_add(1);
    return p;
}

void release(void *p) {
    if (!p) return;
    live.fetch_sub(1);
    std::free(p);
}

void *allocate_aligned(size_t size, std::align_val_t align) {
    if (should_fail(size)) return nullptr;
    const size_t a = size_t(align);
    void *p = std::aligned_alloc(a, (size + a - 1) / a * a);
    if (p) live.fetch_add(1);
    return p;
}

} // namespace

void *operator new(size_t size) {
    if (void *p = allocate(size)) return p;
    throw std::bad_alloc();
}
void *operator new[](size_t size) {
    if (void *p = allocate(size)) return p;
    throw std::bad_alloc();
}
void *operator new(size_t size, const std::nothrow_t &) noexcept { return allocate(size); }
void *operator new[](size_t size, const std::nothrow_t &) noexcept { return allocate(size); }
void *operator new(size_t size, std::align_val_t align) {
    if (void *p = allocate_aligned(size, align)) return p;
    throw std::bad_alloc();
}
void *operator new[](size_t size, std::align_val_t align) {
    if (void *p = allocate_aligned(size, align)) return p;
    throw std::bad_alloc();
}
void operator delete(void *p) noexcept { release(p); }
void operator delete[](void *p) noexcept { release(p); }
void operator delete(void *p, size_t) noexcept { release(p); }
void operator delete[](void *p, size_t) noexcept { release(p); }
void operator delete(void *p, const std::nothrow_t &) noexcept { release(p); }
void operator delete[](void *p, const std::nothrow_t &) noexcept { release(p); }
void operator delete(void *p, std::align_val_t) noexcept { release(p); }
void operator delete[](void *p, std::align_val_t) noexcept { release(p); }
void operator delete(void *p, size_t, std::align_val_t) noexcept { release(p); }
void operator delete[](void *p, size_t, std::align_val_t) noexcept { release(p); }

namespace {

void arm(long n, FailMode m) {
    mode = m;
    calls = 0;
    injected = 0;
    fail_at = n;
}

void disarm() { fail_at = 0; }

// ------------------------------------------------------------ map state

// Everything the public API shows about a map, to compare before and after.
struct Snapshot {
    int32_t w = 0, h = 0;
    int eight = 0;
    std::vector<uint8_t> cells;
    int options[4] = {0, 0, 0, 0};
    int preprocessed = 0;
    uint64_t free_cells = 0, rects = 0, retained = 0;
    std::vector<int32_t> rect_bounds; // x, y, w, h of each cell's rectangle, or -1s
    std::vector<uint8_t> retained_cells;

    // The first difference from other, or "" when equal.
    std::string diff(const Snapshot &o) const {
        if (w != o.w || h != o.h || eight != o.eight) return "size or neighbourhood";
        for (size_t i = 0; i < cells.size(); ++i)
            if (cells[i] != o.cells[i]) return "cell " + where(i) + " blocked flag";
        for (int k = 1; k <= 3; ++k)
            if (options[k] != o.options[k]) return "option " + std::to_string(k);
        if (preprocessed != o.preprocessed) return "preprocessed flag";
        if (free_cells != o.free_cells) return "free-cell statistic";
        if (rects != o.rects) return "rectangle statistic";
        if (retained != o.retained) return "retained statistic";
        for (size_t i = 0; i < rect_bounds.size(); ++i)
            if (rect_bounds[i] != o.rect_bounds[i]) return "rectangle of cell " + where(i / 4);
        for (size_t i = 0; i < retained_cells.size(); ++i)
            if (retained_cells[i] != o.retained_cells[i]) return "retained flag of " + where(i);
        return "";
    }

private:
    std::string where(size_t i) const {
        return "(" + std::to_string(i % size_t(w)) + ", " + std::to_string(i / size_t(w)) + ")";
    }
};

Snapshot snapshot(const rsr_map *map) {
    Snapshot s;
    s.w = rsr_map_width(map);
    s.h = rsr_map_height(map);
    s.eight = rsr_map_neighborhood(map) == RSR_NEIGHBORHOOD_8;
    for (int k = 1; k <= 3; ++k)
        ck_assert_int_eq(rsr_map_get_option(map, rsr_option(k), &s.options[k]), RSR_OK);
    s.preprocessed = rsr_map_is_preprocessed(map);
    ck_assert_int_eq(rsr_map_get_stat(map, RSR_MAP_STAT_FREE_CELLS, &s.free_cells), RSR_OK);
    ck_assert_int_eq(rsr_map_get_stat(map, RSR_MAP_STAT_RECTANGLES, &s.rects), RSR_OK);
    ck_assert_int_eq(rsr_map_get_stat(map, RSR_MAP_STAT_RETAINED, &s.retained), RSR_OK);
    for (int32_t y = 0; y < s.h; ++y)
        for (int32_t x = 0; x < s.w; ++x) {
            s.cells.push_back(uint8_t(rsr_map_is_blocked(map, x, y)));
            s.retained_cells.push_back(uint8_t(rsr_map_is_retained(map, x, y)));
            int32_t b[4] = {-1, -1, -1, -1};
            const int32_t id = rsr_map_rectangle_at(map, x, y);
            if (id >= 0)
                ck_assert_int_eq(rsr_map_rectangle(map, id, &b[0], &b[1], &b[2], &b[3]), RSR_OK);
            s.rect_bounds.insert(s.rect_bounds.end(), b, b + 4);
        }
    return s;
}

// Queries from a sample of starts to every free cell,
// all algorithms the map supports, against the oracle. Returns "" or the
// first fault.
std::string check_answers(const rsr_map *map) {
    const Snapshot s = snapshot(map);
    const int n = s.w * s.h;
    std::vector<double> dist(size_t(n), 0.0);
    rsr_path *path = nullptr;
    if (rsr_path_create(&path) != RSR_OK) return "rsr_path_create failed";
    // Every third start (fewer at smaller RSR_TEST_SCALE), every goal: this
    // runs after each of hundreds of injected failures.
    const int step = std::max(1, int(3.0 / test_scale()));
    std::string fault;
    for (int st = 0; st < n && fault.empty(); st += step) {
        if (s.cells[size_t(st)]) continue;
        oracle_dijkstra(s.cells.data(), s.w, s.h, s.eight, st % s.w, st / s.w, dist.data());
        for (int g = 0; g < n && fault.empty(); ++g) {
            if (s.cells[size_t(g)]) continue;
            for (int a = 0; a <= (s.preprocessed ? 2 : 1) && fault.empty(); ++a) {
                rsr_status got = rsr_find_path_with(map, st % s.w, st / s.w, g % s.w, g / s.w,
                                                    rsr_algorithm(a), path);
                const double best = dist[size_t(g)];
                char buf[160];
                std::snprintf(buf, sizeof buf, "(%d,%d)->(%d,%d) algorithm %d: ", st % s.w,
                              st / s.w, g % s.w, g / s.w, a);
                if (got != (best < 0 ? RSR_ERR_NO_PATH : RSR_OK))
                    fault = buf + std::string("status ") + std::to_string(got);
                else if (best >= 0 && std::fabs(rsr_path_cost(path) - best) > 1e-6)
                    fault = buf + std::string("cost ") + std::to_string(rsr_path_cost(path)) +
                            ", optimum " + std::to_string(best);
                else if (best >= 0) {
                    const char *why = oracle_check_walk(
                        s.cells.data(), s.w, s.h, s.eight, st % s.w, st / s.w, g % s.w, g / s.w,
                        rsr_path_points(path), rsr_path_size(path), rsr_path_cost(path));
                    if (why) fault = buf + std::string(why);
                }
            }
        }
    }
    rsr_path_destroy(path);
    return fault;
}

// ------------------------------------------------------------ the driver

constexpr int32_t kW = 14, kH = 11;

std::vector<uint8_t> test_cells(uint64_t seed) {
    oracle_rng rng{seed};
    std::vector<uint8_t> b(size_t(kW * kH));
    oracle_fill(&rng, ORACLE_ROOMS, kW, kH, b.data());
    return b;
}

rsr_map *make_map(bool preprocess, rsr_neighborhood nb = RSR_NEIGHBORHOOD_8) {
    const std::vector<uint8_t> b = test_cells(42);
    rsr_map *map = nullptr;
    ck_assert_int_eq(rsr_map_create(kW, kH, b.data(), nb, &map), RSR_OK);
    if (preprocess) ck_assert_int_eq(rsr_preprocess(map), RSR_OK);
    return map;
}

// One scenario: set up handles (unarmed), run the call under test (armed),
// then let the scenario check the outcome; it returns a fault or "".
struct Scenario {
    const char *name;
    std::function<void()> setup;
    std::function<rsr_status()> call;
    std::function<std::string(rsr_status)> verify; // runs disarmed
    std::function<void()> teardown;                // destroys every handle
};

// Runs the call with the Nth allocation failing, N = 1, 2, ... until it
// runs through without reaching N; in both failure modes.
void run_with_failures(const Scenario &sc) {
    for (FailMode m : {FailMode::once, FailMode::from}) {
        const char *mname = m == FailMode::once ? "once" : "from";
        for (long n = 1;; ++n) {
            const long live_before = live;
            sc.setup();
            arm(n, m);
            const rsr_status st = sc.call();
            const long hit = injected;
            disarm();
            ck_assert_msg(st == RSR_OK || st == RSR_ERR_OUT_OF_MEMORY,
                          "%s, allocation %ld fails (%s): status %d (%s)", sc.name, n, mname, st,
                          rsr_last_error());
            if (st == RSR_ERR_OUT_OF_MEMORY)
                ck_assert_msg(std::strstr(rsr_last_error(), "out of memory") != nullptr,
                              "%s: OOM message \"%s\" does not say so", sc.name, rsr_last_error());
            if (st != RSR_OK)
                ck_assert_msg(hit > 0, "%s: status %d without an injected failure", sc.name, st);
            const std::string fault = sc.verify(st);
            ck_assert_msg(fault.empty(), "%s, allocation %ld fails (%s), status %d: %s", sc.name, n,
                          mname, st, fault.c_str());
            sc.teardown();
            ck_assert_msg(live == live_before, "%s, allocation %ld fails (%s): %ld blocks leaked",
                          sc.name, n, mname, long(live - live_before));
            if (hit == 0) break; // ran to the end: every allocation point is covered
        }
    }
}

// A scenario on one existing map: a failed call must leave it as it was,
// and the map must answer like the oracle either way.
struct MapFixture {
    rsr_map *map = nullptr;
    Snapshot before;
};

Scenario on_map(const char *name, MapFixture &f, std::function<rsr_map *()> make,
                std::function<rsr_status(rsr_map *)> call,
                std::function<std::string(rsr_map *)> check_success) {
    return Scenario{name,
                    [&f, make] {
                        f.map = make();
                        f.before = snapshot(f.map);
                    },
                    [&f, call] { return call(f.map); },
                    [&f, check_success](rsr_status st) -> std::string {
                        std::string fault;
                        if (st != RSR_OK) {
                            const std::string d = snapshot(f.map).diff(f.before);
                            if (!d.empty()) fault = "failed call changed the map (" + d + "); ";
                        } else if (std::string why = check_success(f.map); !why.empty()) {
                            return why;
                        }
                        // Queries after a fault too: the report says whether the map
                        // is merely different or also broken.
                        const std::string wrong = check_answers(f.map);
                        if (!wrong.empty()) fault += "map answers wrongly afterwards: " + wrong;
                        else if (!fault.empty()) fault += "its answers are still right";
                        return fault;
                    },
                    [&f] {
                        rsr_map_destroy(f.map);
                        f.map = nullptr;
                        f.before = Snapshot(); // its memory counts as live too
                    }};
}

std::string expect_cells(rsr_map *map, int32_t x, int32_t y, int32_t w, int32_t h,
                         const uint8_t *blocked) {
    for (int32_t j = 0; j < h; ++j)
        for (int32_t i = 0; i < w; ++i)
            if (rsr_map_is_blocked(map, x + i, y + j) != (blocked[j * w + i] != 0))
                return "update did not take effect at (" + std::to_string(x + i) + ", " +
                       std::to_string(y + j) + ")";
    return "";
}

// False when operator new is not ours, as under valgrind, which substitutes
// its own allocator for the program's (recognised by its preload library,
// before anything is allocated: a probe's delete, inlined here, would then
// free valgrind's block with our free()).
bool allocator_is_ours() {
    const char *preload = std::getenv("LD_PRELOAD");
    if (preload && std::strstr(preload, "vgpreload")) return false;
    const long before = live;
    int *probe = new int(1);
    const bool ours = live == before + 1;
    delete probe;
    return ours;
}

} // namespace

// ------------------------------------------------------------ tests

START_TEST(create_and_parse) {
    const std::vector<uint8_t> b = test_cells(42);
    rsr_map *out = nullptr;
    const std::string text = [&] {
        std::string t = "type octile\nheight " + std::to_string(kH) + "\nwidth " +
                        std::to_string(kW) + "\nmap\n";
        for (int32_t y = 0; y < kH; ++y) {
            for (int32_t x = 0; x < kW; ++x) t += b[size_t(y * kW + x)] ? '@' : '.';
            t += '\n';
        }
        return t;
    }();
    char file[] = "/tmp/rsr-test-alloc-XXXXXX";
    const int fd = mkstemp(file);
    ck_assert_int_ge(fd, 0);
    ck_assert_int_eq(write(fd, text.data(), text.size()), ssize_t(text.size()));
    close(fd);
    auto verify = [&](rsr_status st) -> std::string {
        if (st != RSR_OK) return out ? "failed call left *out set" : "";
        const Snapshot s = snapshot(out);
        if (s.cells != b) return "cells differ from the input";
        return check_answers(out);
    };
    auto teardown = [&] {
        rsr_map_destroy(out);
        out = nullptr;
    };
    auto poison = [&] { out = reinterpret_cast<rsr_map *>(&out); };
    run_with_failures({"rsr_map_create", poison,
                       [&] { return rsr_map_create(kW, kH, b.data(), RSR_NEIGHBORHOOD_8, &out); },
                       verify, teardown});
    run_with_failures(
        {"rsr_map_parse", poison,
         [&] { return rsr_map_parse(text.data(), text.size(), RSR_NEIGHBORHOOD_8, &out); }, verify,
         teardown});
    run_with_failures({"rsr_map_load", poison,
                       [&] { return rsr_map_load(file, RSR_NEIGHBORHOOD_8, &out); }, verify,
                       teardown});
    unlink(file);
}
END_TEST

START_TEST(copy) {
    for (int pre = 0; pre < 2; ++pre) {
        rsr_map *src = make_map(pre), *out = nullptr;
        const Snapshot want = snapshot(src);
        run_with_failures({"rsr_map_copy", [&] { out = reinterpret_cast<rsr_map *>(&out); },
                           [&] { return rsr_map_copy(src, &out); },
                           [&](rsr_status st) -> std::string {
                               if (!snapshot(src).diff(want).empty()) return "source changed";
                               if (st != RSR_OK) return out ? "failed copy left *out set" : "";
                               const std::string d = snapshot(out).diff(want);
                               return d.empty() ? check_answers(out) : "copy differs: " + d;
                           },
                           [&] {
                               rsr_map_destroy(out);
                               out = nullptr;
                           }});
        rsr_map_destroy(src);
    }
}
END_TEST

START_TEST(preprocess) {
    MapFixture f;
    run_with_failures(on_map(
        "rsr_preprocess", f, [] { return make_map(false); }, rsr_preprocess,
        [](rsr_map *m) -> std::string {
            return rsr_map_is_preprocessed(m) ? "" : "preprocess succeeded without structures";
        }));
}
END_TEST

START_TEST(set_option) {
    MapFixture f;
    for (int key = RSR_OPTION_PERIMETER_REDUCTION; key <= RSR_OPTION_MERGE_RECTANGLES; ++key) {
        const std::string name = "rsr_map_set_option(" + std::to_string(key) + ", 0)";
        run_with_failures(on_map(
            name.c_str(), f, [] { return make_map(true); },
            [key](rsr_map *m) { return rsr_map_set_option(m, rsr_option(key), 0); },
            [key](rsr_map *m) -> std::string {
                int v = -1;
                rsr_map_get_option(m, rsr_option(key), &v);
                return v == 0 ? "" : "option did not take effect";
            }));
    }
}
END_TEST

// Cells chosen on the test map: a free cell inside a room, a wall cell, and
// a region across a wall.
struct CellChange {
    int32_t x, y;
    int blocked;
};

START_TEST(update_cell) {
    const std::vector<uint8_t> b = test_cells(42);
    std::vector<CellChange> changes;
    // The first free and the first blocked cell of the middle row, and its
    // last cell flipped: a rectangle split, a wall opened, a border cell.
    const int32_t y = kH / 2;
    for (int want = 0; want < 2; ++want)
        for (int32_t x = 1; x < kW; ++x)
            if (b[size_t(y * kW + x)] == want) {
                changes.push_back({x, y, !want});
                break;
            }
    changes.push_back({kW - 1, kH - 1, !b[size_t(kW * kH - 1)]});
    MapFixture f;
    for (int nb = 8; nb >= 4; nb -= 4)
        for (const CellChange &c : changes) {
            char name[96];
            std::snprintf(name, sizeof name, "rsr_update_cell(%d, %d, %d) %d-connected", c.x, c.y,
                          c.blocked, nb);
            run_with_failures(on_map(
                name, f, [nb] { return make_map(true, rsr_neighborhood(nb)); },
                [c](rsr_map *m) { return rsr_update_cell(m, c.x, c.y, c.blocked); },
                [c](rsr_map *m) {
                    const uint8_t v = uint8_t(c.blocked);
                    return expect_cells(m, c.x, c.y, 1, 1, &v);
                }));
        }
}
END_TEST

START_TEST(update_region) {
    // Invert a 4x3 block in the middle of the map.
    const std::vector<uint8_t> b = test_cells(42);
    const int32_t x0 = kW / 2 - 2, y0 = kH / 2 - 1, rw = 4, rh = 3;
    std::vector<uint8_t> block;
    for (int32_t j = 0; j < rh; ++j)
        for (int32_t i = 0; i < rw; ++i) block.push_back(!b[size_t((y0 + j) * kW + x0 + i)]);
    MapFixture f;
    for (int pre = 0; pre < 2; ++pre)
        run_with_failures(on_map(
            pre ? "rsr_update_region (preprocessed)" : "rsr_update_region", f,
            [pre] { return make_map(pre); },
            [&](rsr_map *m) { return rsr_update_region(m, x0, y0, rw, rh, block.data()); },
            [&](rsr_map *m) { return expect_cells(m, x0, y0, rw, rh, block.data()); }));
}
END_TEST

// Size-2 answers against the oracle on the inflated grid (built here from
// the definition in rsr.h), or "" when right. Also checks that size 2 is
// enabled exactly when want_enabled says.
std::string check_size2(const rsr_map *map, bool want_enabled) {
    if (rsr_map_agent_size_enabled(map, 2) != int(want_enabled)) return "size 2 enabled flag";
    if (!want_enabled) return "";
    const Snapshot s = snapshot(map);
    std::vector<uint8_t> inflated(s.cells.size());
    for (int32_t y = 0; y < s.h; ++y)
        for (int32_t x = 0; x < s.w; ++x) {
            bool fits = x + 2 <= s.w && y + 2 <= s.h;
            for (int j = 0; fits && j < 2; ++j)
                for (int i = 0; fits && i < 2; ++i)
                    if (s.cells[size_t((y + j) * s.w + x + i)]) fits = false;
            inflated[size_t(y * s.w + x)] = !fits;
        }
    std::vector<double> dist(s.cells.size());
    rsr_path *path = nullptr;
    if (rsr_path_create(&path) != RSR_OK) return "rsr_path_create failed";
    std::string fault;
    const int n = s.w * s.h;
    for (int st = 0; st < n && fault.empty(); st += 5) {
        if (inflated[size_t(st)]) continue;
        oracle_dijkstra(inflated.data(), s.w, s.h, s.eight, st % s.w, st / s.w, dist.data());
        for (int g = 0; g < n && fault.empty(); ++g) {
            if (inflated[size_t(g)]) continue;
            const rsr_status got =
                rsr_find_path_sized(map, st % s.w, st / s.w, g % s.w, g / s.w, 2, path);
            const double best = dist[size_t(g)];
            if (got != (best < 0 ? RSR_ERR_NO_PATH : RSR_OK) ||
                (best >= 0 && std::fabs(rsr_path_cost(path) - best) > 1e-6))
                fault = "size 2 (" + std::to_string(st % s.w) + "," + std::to_string(st / s.w) +
                        ")->(" + std::to_string(g % s.w) + "," + std::to_string(g / s.w) +
                        "): status " + std::to_string(got);
        }
    }
    rsr_path_destroy(path);
    return fault;
}

rsr_map *make_sized_map(bool preprocess) {
    rsr_map *map = make_map(false);
    ck_assert_int_eq(rsr_map_enable_agent_size(map, 2), RSR_OK);
    if (preprocess) ck_assert_int_eq(rsr_preprocess(map), RSR_OK);
    return map;
}

// on_map, with size 2 checked too (disarmed), after failures as after
// successes: enabled before the call (had2) or made so by its success.
Scenario on_sized_map(const char *name, MapFixture &f, bool had2, std::function<rsr_map *()> make,
                      std::function<rsr_status(rsr_map *)> call) {
    Scenario sc = on_map(name, f, make, call, [](rsr_map *) { return std::string(); });
    sc.verify = [&f, had2, plain = sc.verify](rsr_status st) {
        std::string fault = plain(st);
        if (fault.empty()) fault = check_size2(f.map, had2 || st == RSR_OK);
        return fault;
    };
    return sc;
}

// The calls that build or change agent views: a failure leaves the map and
// its views as they were, and size 2 answers right either way.
START_TEST(agent_sizes) {
    MapFixture f;
    static const uint8_t block[6] = {1, 0, 1, 0, 1, 1};
    for (int pre = 0; pre < 2; ++pre) {
        run_with_failures(on_sized_map(
            pre ? "rsr_map_enable_agent_size (preprocessed)" : "rsr_map_enable_agent_size", f,
            false, [pre] { return make_map(pre); },
            [](rsr_map *m) { return rsr_map_enable_agent_size(m, 2); }));
        run_with_failures(on_sized_map(
            pre ? "rsr_update_region, size 2 (preprocessed)" : "rsr_update_region, size 2", f, true,
            [pre] { return make_sized_map(pre); },
            [](rsr_map *m) { return rsr_update_region(m, 5, 4, 3, 2, block); }));
    }
    run_with_failures(on_sized_map(
        "rsr_preprocess, size 2", f, true, [] { return make_sized_map(false); }, rsr_preprocess));
    run_with_failures(on_sized_map(
        "rsr_map_set_option(merge, 0), size 2", f, true, [] { return make_sized_map(true); },
        [](rsr_map *m) { return rsr_map_set_option(m, RSR_OPTION_MERGE_RECTANGLES, 0); }));
}
END_TEST

START_TEST(find_path) {
    // A fresh path (its scratch must grow) and a used one, both algorithms.
    const std::vector<uint8_t> b = test_cells(42);
    int s = 0, g = 0;
    while (b[size_t(s)]) ++s;
    double dist[kW * kH];
    oracle_dijkstra(b.data(), kW, kH, 1, s % kW, s / kW, dist);
    for (int i = 0; i < kW * kH; ++i) // the farthest cell reachable from s
        if (dist[i] > dist[g]) g = i;
    ck_assert(dist[g] > 0);
    rsr_map *map = make_map(true);
    rsr_path *path = nullptr;
    for (int a = 1; a <= 2; ++a)
        for (int warm = 0; warm < 2; ++warm) {
            run_with_failures(
                {"rsr_find_path_with",
                 [&] {
                     ck_assert_int_eq(rsr_path_create(&path), RSR_OK);
                     if (warm)
                         ck_assert_int_eq(rsr_find_path(map, g % kW, g / kW, s % kW, s / kW, path),
                                          RSR_OK);
                 },
                 [&] {
                     return rsr_find_path_with(map, s % kW, s / kW, g % kW, g / kW,
                                               rsr_algorithm(a), path);
                 },
                 [&](rsr_status st) -> std::string {
                     if (st != RSR_OK) {
                         if (rsr_path_size(path) || rsr_path_points(path) || rsr_path_cost(path))
                             return "failed query left a non-empty path";
                         // The same path object must still work.
                         st = rsr_find_path_with(map, s % kW, s / kW, g % kW, g / kW,
                                                 rsr_algorithm(a), path);
                         if (st != RSR_OK) return "path unusable after the failure";
                     }
                     if (std::fabs(rsr_path_cost(path) - dist[g]) > 1e-6) return "wrong cost";
                     const char *why = oracle_check_walk(b.data(), kW, kH, 1, s % kW, s / kW,
                                                         g % kW, g / kW, rsr_path_points(path),
                                                         rsr_path_size(path), rsr_path_cost(path));
                     return why ? why : "";
                 },
                 [&] {
                     rsr_path_destroy(path);
                     path = nullptr;
                 }});
        }
    rsr_map_destroy(map);
}
END_TEST

START_TEST(find_paths) {
    // A small batch over 1 and 3 threads: the batch either runs (each query
    // answered or RSR_ERR_OUT_OF_MEMORY) or reports the failure.
    const std::vector<uint8_t> b = test_cells(42);
    std::vector<rsr_query> q;
    for (int i = 0; i < kW * kH && q.size() < 6; i += 17)
        if (!b[size_t(i)]) q.push_back({i % kW, i / kW, kW - 1 - i % kW, kH - 1 - i / kW});
    rsr_map *map = make_map(true);
    for (unsigned threads : {1u, 3u}) {
        std::vector<rsr_path *> paths(q.size(), nullptr);
        std::vector<double> costs(q.size());
        std::vector<rsr_status> statuses(q.size());
        run_with_failures({threads == 1 ? "rsr_find_paths, 1 thread" : "rsr_find_paths, 3 threads",
                           [&] {
                               for (size_t i = 0; i < q.size(); i += 2)
                                   ck_assert_int_eq(rsr_path_create(&paths[i]), RSR_OK);
                           },
                           [&] {
                               return rsr_find_paths(map, q.data(), q.size(), paths.data(),
                                                     costs.data(), statuses.data(), threads);
                           },
                           [&](rsr_status st) -> std::string {
                               if (st != RSR_OK) return "";
                               std::vector<double> dist(size_t(kW * kH));
                               for (size_t i = 0; i < q.size(); ++i) {
                                   if (statuses[i] == RSR_ERR_OUT_OF_MEMORY) {
                                       if (costs[i] != 0.0) return "failed query has a cost";
                                       continue;
                                   }
                                   oracle_dijkstra(b.data(), kW, kH, 1, q[i].sx, q[i].sy,
                                                   dist.data());
                                   const double best = dist[size_t(q[i].gy * kW + q[i].gx)];
                                   if (statuses[i] != (best < 0 ? RSR_ERR_NO_PATH : RSR_OK))
                                       return "query " + std::to_string(i) + ": status " +
                                              std::to_string(statuses[i]);
                                   if (best >= 0 && std::fabs(costs[i] - best) > 1e-6)
                                       return "query " + std::to_string(i) + ": wrong cost";
                               }
                               return "";
                           },
                           [&] {
                               for (rsr_path *&p : paths) {
                                   rsr_path_destroy(p);
                                   p = nullptr;
                               }
                           }});
    }
    rsr_map_destroy(map);
}
END_TEST

START_TEST(path_create) {
    rsr_path *out = nullptr;
    run_with_failures({"rsr_path_create", [&] { out = reinterpret_cast<rsr_path *>(&out); },
                       [&] { return rsr_path_create(&out); },
                       [&](rsr_status st) -> std::string {
                           if (st != RSR_OK && out) return "failed call left *out set";
                           return "";
                       },
                       [&] {
                           rsr_path_destroy(out);
                           out = nullptr;
                       }});
}
END_TEST

// ------------------------------------------------------------ limits

// A call that must be refused with `want` before allocating anything.
static void refused_without_allocating(const char *what, rsr_status want,
                                       const std::function<rsr_status(rsr_map **)> &call) {
    rsr_map *out = reinterpret_cast<rsr_map *>(&out);
    largest = 0;
    arm(1, FailMode::from); // any allocation would fail and show as OOM
    const rsr_status st = call(&out);
    const long attempts = calls;
    disarm();
    ck_assert_msg(st == want, "%s: status %d (%s), expected %d", what, st, rsr_last_error(), want);
    ck_assert_msg(out == nullptr, "%s: *out not cleared", what);
    ck_assert_msg(attempts == 0, "%s: %ld allocations before refusing (largest %zu bytes)", what,
                  attempts, size_t(largest));
    ck_assert_msg(rsr_last_error()[0] != '\0', "%s: no message", what);
}

START_TEST(size_limits) {
    struct Size {
        int32_t w, h;
    };
    const Size bad[] = {{0, 1},
                        {1, 0},
                        {-1, 5},
                        {INT32_MIN, INT32_MIN},
                        {INT32_MAX, INT32_MAX},
                        {RSR_MAX_SIDE + 1, 1},
                        {1, RSR_MAX_SIDE + 1},
                        {RSR_MAX_SIDE, RSR_MAX_SIDE},
                        {RSR_MAX_SIDE, RSR_MAX_CELLS / RSR_MAX_SIDE + 1},
                        {46341, 46341}, // the product overflows int32
                        {65535, 65535}};
    for (const Size &s : bad) {
        char what[80];
        std::snprintf(what, sizeof what, "rsr_map_create(%d, %d)", s.w, s.h);
        refused_without_allocating(what, RSR_ERR_INVALID_ARGUMENT, [&](rsr_map **out) {
            return rsr_map_create(s.w, s.h, nullptr, RSR_NEIGHBORHOOD_8, out);
        });
        const std::string text = "type octile\nheight " + std::to_string(s.h) + "\nwidth " +
                                 std::to_string(s.w) + "\nmap\n.\n";
        std::snprintf(what, sizeof what, "rsr_map_parse(height %d, width %d)", s.h, s.w);
        refused_without_allocating(what, RSR_ERR_PARSE, [&](rsr_map **out) {
            return rsr_map_parse(text.data(), text.size(), RSR_NEIGHBORHOOD_8, out);
        });
    }
    // A valid header on a short text: refused before the grid is allocated.
    const std::string short_text = "type octile\nheight 4096\nwidth 65536\nmap\n....\n";
    refused_without_allocating(
        "rsr_map_parse(65536x4096, 4 cells given)", RSR_ERR_PARSE, [&](rsr_map **out) {
            return rsr_map_parse(short_text.data(), short_text.size(), RSR_NEIGHBORHOOD_8, out);
        });
    // The largest legal maps are accepted: with memory capped at 64 MiB the
    // 2^28-cell one fails cleanly as out of memory, the long thin ones work.
    cap = size_t(64) << 20;
    rsr_map *map = reinterpret_cast<rsr_map *>(&map);
    ck_assert_int_eq(rsr_map_create(RSR_MAX_SIDE, RSR_MAX_CELLS / RSR_MAX_SIDE, nullptr,
                                    RSR_NEIGHBORHOOD_8, &map),
                     RSR_ERR_OUT_OF_MEMORY);
    ck_assert_ptr_null(map);
    cap = SIZE_MAX;
    const Size thin[] = {{RSR_MAX_SIDE, 1}, {1, RSR_MAX_SIDE}};
    rsr_path *path;
    ck_assert_int_eq(rsr_path_create(&path), RSR_OK);
    for (const Size &s : thin) {
        ck_assert_int_eq(rsr_map_create(s.w, s.h, nullptr, RSR_NEIGHBORHOOD_8, &map), RSR_OK);
        ck_assert_int_eq(rsr_preprocess(map), RSR_OK);
        ck_assert_int_eq(rsr_find_path(map, 0, 0, s.w - 1, s.h - 1, path), RSR_OK);
        ck_assert_double_eq_tol(rsr_path_cost(path), RSR_MAX_SIDE - 1, 1e-9);
        ck_assert_int_eq(rsr_update_cell(map, s.w / 2, s.h / 2, 1), RSR_OK);
        ck_assert_int_eq(rsr_find_path(map, 0, 0, s.w - 1, s.h - 1, path), RSR_ERR_NO_PATH);
        rsr_map_destroy(map);
    }
    rsr_path_destroy(path);
}
END_TEST

START_TEST(coordinates_far_outside) {
    // Coordinates whose sums overflow int32 are out of bounds, not wrapped.
    rsr_map *map = make_map(true);
    rsr_path *path;
    ck_assert_int_eq(rsr_path_create(&path), RSR_OK);
    const int32_t far[] = {INT32_MIN, -1, kW, INT32_MAX};
    for (int32_t v : far) {
        ck_assert_int_eq(rsr_find_path(map, v, 0, 0, 0, path), RSR_ERR_OUT_OF_BOUNDS);
        ck_assert_int_eq(rsr_find_path(map, 0, 0, 0, v, path), RSR_ERR_OUT_OF_BOUNDS);
        ck_assert_int_eq(rsr_update_cell(map, v, v, 1), RSR_ERR_OUT_OF_BOUNDS);
        ck_assert_int_eq(rsr_map_is_blocked(map, v, 0), 1);
        ck_assert_int_eq(rsr_map_rectangle_at(map, 0, v), -1);
    }
    const uint8_t block[4] = {1, 1, 1, 1};
    ck_assert_int_eq(rsr_update_region(map, INT32_MAX - 1, 0, 2, 2, block), RSR_ERR_OUT_OF_BOUNDS);
    ck_assert_int_eq(rsr_update_region(map, 0, INT32_MAX, 2, 2, block), RSR_ERR_OUT_OF_BOUNDS);
    ck_assert_int_eq(rsr_update_region(map, kW - 1, 0, INT32_MAX, 1, block), RSR_ERR_OUT_OF_BOUNDS);
    ck_assert_int_eq(rsr_update_region(map, -1, -1, 2, 2, block), RSR_ERR_OUT_OF_BOUNDS);
    ck_assert_int_eq(rsr_update_region(map, 0, 0, 0, 2, block), RSR_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(rsr_update_region(map, 0, 0, INT32_MIN, 2, block), RSR_ERR_INVALID_ARGUMENT);
    const std::string wrong = check_answers(map); // outlives the assertion
    ck_assert_msg(wrong.empty(), "%s", wrong.c_str());
    rsr_path_destroy(path);
    rsr_map_destroy(map);
}
END_TEST

static Suite *alloc_suite(void) {
    Suite *s = suite_create("alloc");
    TCase *tc = tcase_create("allocation failure");
    tcase_set_timeout(tc, 600);
    tcase_add_test(tc, create_and_parse);
    tcase_add_test(tc, copy);
    tcase_add_test(tc, preprocess);
    tcase_add_test(tc, set_option);
    tcase_add_test(tc, update_cell);
    tcase_add_test(tc, update_region);
    tcase_add_test(tc, find_path);
    tcase_add_test(tc, find_paths);
    tcase_add_test(tc, path_create);
    tcase_add_test(tc, agent_sizes);
    suite_add_tcase(s, tc);
    TCase *lim = tcase_create("limits");
    tcase_add_test(lim, size_limits);
    tcase_add_test(lim, coordinates_far_outside);
    suite_add_tcase(s, lim);
    return s;
}

int main(void) {
    if (!allocator_is_ours()) {
        std::puts("operator new is not this program's (valgrind replaces it): skipping");
        return 77;
    }
    SRunner *sr = srunner_create(alloc_suite());
    srunner_run_all(sr, CK_ENV);
    const int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
