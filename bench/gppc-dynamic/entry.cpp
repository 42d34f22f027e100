/* SPDX-License-Identifier: MIT
 * A librsr entry for the dynamic track of the Grid-Based Path Planning
 * Competition (GPPC): the six functions of the competition's Entry.h,
 * answered through librsr's public C API. Built as the competition's
 * shared library (libGPPCentry.so) against a checkout of its start kit,
 * which provides Entry.h and the runner; README.md beside this file says
 * how.
 *
 * RSR_GPPC_MODE chooses what the same library measures:
 *   jps                    (default) never preprocessed; every query is
 *                          rsr_find_path_with(RSR_ALGORITHM_JPS), every
 *                          patch one rsr_update_region
 *   preprocessed           rsr_preprocess once when the search starts,
 *                          then the map's default search (RSR_ALGORITHM_AUTO,
 *                          what rsr_find_path runs),
 *                          every patch one rsr_update_region
 *   preprocessed-maintain  as preprocessed, and rsr_map_maintain with a
 *                          budget of RSR_GPPC_MAINTAIN_NS (default 2 ms)
 *                          once after the patches of each map change
 *                          (RSR_GPPC_MAINTAIN_PER=patch: after every patch)
 *
 * RSR_GPPC_ALGORITHM=N (an rsr_algorithm number) makes every query
 * rsr_find_path_with(N) instead, in any mode: to see what a named search
 * answers on the same map.
 *
 * RSR_GPPC_PROFILE=1 times the calls into librsr with the monotonic clock
 * and prints their totals to stderr when the search ends (the runner
 * sends stderr to run.stderr with GPPC_REDIRECT_OUTPUT); without it no
 * clock is read beyond the runner's own.
 *
 * The competition keeps preprocessing and searching in separate runs
 * joined by a file; librsr's structures are not saved to a file, so the
 * preprocessed modes build them in gppc_search_init, which the runner
 * times apart from the queries (run.info, "search_init").
 */

#include "Entry.h"

#include <rsr.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <vector>

namespace {

enum class Mode { jps, preprocessed, maintain };

Mode mode_from_env() {
    const char *s = std::getenv("RSR_GPPC_MODE");
    if (s == nullptr || std::strcmp(s, "jps") == 0) return Mode::jps;
    if (std::strcmp(s, "preprocessed") == 0) return Mode::preprocessed;
    if (std::strcmp(s, "preprocessed-maintain") == 0) return Mode::maintain;
    std::fprintf(stderr, "RSR_GPPC_MODE=%s: expected jps, preprocessed or preprocessed-maintain\n",
                 s);
    std::exit(2);
}

const char *mode_name(Mode m) {
    switch (m) {
    case Mode::jps: return "librsr-jps";
    case Mode::preprocessed: return "librsr-preprocessed";
    default: return "librsr-preprocessed-maintain";
    }
}

uint64_t now_ns() {
    timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (uint64_t)ts.tv_sec * 1000000000u + (uint64_t)ts.tv_nsec;
}

/* Totals of RSR_GPPC_PROFILE. */
struct Profile {
    bool on = false;
    uint64_t create_ns = 0, preprocess_ns = 0;
    uint64_t update_ns = 0, update_max_ns = 0, updates = 0, update_cells = 0;
    uint64_t change_max_ns = 0, changes = 0;
    uint64_t maintain_ns = 0, maintain_max_ns = 0, maintains = 0, maintain_unfinished = 0;
    uint64_t query_ns = 0, query_max_ns = 0, queries = 0, no_path = 0;
    uint64_t convert_ns = 0;
};

struct Search {
    Mode mode;
    rsr_map *map = nullptr;
    rsr_path *path = nullptr;
    int32_t width = 0, height = 0;
    int algorithm = -1; /* RSR_GPPC_ALGORITHM, -1 for the mode's own */
    uint64_t maintain_ns = 2000000;
    bool maintain_per_patch = false;
    std::vector<uint8_t> cells;       /* one patch as blocked bytes */
    std::vector<rsr_point> waypoints; /* the last answer from librsr */
    std::vector<gppc_point> answer;   /* the same in the runner's points */
    uint64_t default_at_start = 0;    /* RSR_MAP_STAT_DEFAULT_ALGORITHM after rsr_preprocess */
    Profile prof;
};

/* Bit i of a patch, 1 = traversable (Entry.h's layout: row-major, lsb first). */
inline bool traversable(const gppc_patch &p, uint32_t i) {
    return (p.bitarray[i >> 3] >> (i & 7)) & 1;
}

/* The patch's w x h cells from column x0, row y0 of the patch, as librsr's
 * blocked bytes. */
void to_blocked(const gppc_patch &p, int32_t x0, int32_t y0, int32_t w, int32_t h,
                std::vector<uint8_t> &out) {
    out.resize((size_t)w * (size_t)h);
    uint8_t *o = out.data();
    for (int32_t y = 0; y < h; ++y) {
        uint32_t i = (uint32_t)(y0 + y) * p.width + (uint32_t)x0;
        for (int32_t x = 0; x < w; ++x, ++i) *o++ = traversable(p, i) ? 0 : 1;
    }
}

void fail(const char *what, rsr_status st) {
    std::fprintf(stderr, "librsr entry: %s failed: %s (%s)\n", what, rsr_status_string(st),
                 rsr_last_error());
    std::exit(3);
}

void maintain(Search &s) {
    uint64_t t0 = s.prof.on ? now_ns() : 0;
    rsr_status st = rsr_map_maintain(s.map, s.maintain_ns);
    if (st != RSR_OK && st != RSR_IN_PROGRESS) fail("rsr_map_maintain", st);
    if (s.prof.on) {
        uint64_t d = now_ns() - t0;
        s.prof.maintain_ns += d;
        if (d > s.prof.maintain_max_ns) s.prof.maintain_max_ns = d;
        s.prof.maintains++;
        if (st == RSR_IN_PROGRESS) s.prof.maintain_unfinished++;
    }
}

void print_profile(const Search &s) {
    const Profile &p = s.prof;
    auto ms = [](uint64_t ns) { return (double)ns / 1e6; };
    auto avg_us = [](uint64_t ns, uint64_t n) { return n ? (double)ns / 1e3 / (double)n : 0.0; };
    std::fprintf(stderr, "librsr entry profile (%s)\n", mode_name(s.mode));
    std::fprintf(stderr, "  rsr_map_create    %10.3f ms\n", ms(p.create_ns));
    std::fprintf(stderr, "  rsr_preprocess    %10.3f ms\n", ms(p.preprocess_ns));
    std::fprintf(
        stderr,
        "  rsr_update_region %10.3f ms  %llu calls, %llu cells, mean %.2f us, max %.3f ms\n",
        ms(p.update_ns), (unsigned long long)p.updates, (unsigned long long)p.update_cells,
        avg_us(p.update_ns, p.updates), ms(p.update_max_ns));
    std::fprintf(stderr, "  map changes       %llu, slowest %.3f ms (updates and maintenance)\n",
                 (unsigned long long)p.changes, ms(p.change_max_ns));
    std::fprintf(stderr,
                 "  rsr_map_maintain  %10.3f ms  %llu calls (%llu unfinished), max %.3f ms\n",
                 ms(p.maintain_ns), (unsigned long long)p.maintains,
                 (unsigned long long)p.maintain_unfinished, ms(p.maintain_max_ns));
    std::fprintf(
        stderr,
        "  queries           %10.3f ms  %llu (%llu without a path), mean %.2f us, max %.3f ms\n",
        ms(p.query_ns), (unsigned long long)p.queries, (unsigned long long)p.no_path,
        avg_us(p.query_ns, p.queries), ms(p.query_max_ns));
    std::fprintf(stderr, "    of which waypoints and copy %.3f ms\n", ms(p.convert_ns));
}

} // namespace

extern "C" {

void gppc_preprocess_init_map(gppc_patch, const char *) {
    /* Nothing to write: librsr's structures are built in gppc_search_init. */
}

void *gppc_search_init(gppc_patch active_map, const char *) {
    Search *s = new Search;
    s->mode = mode_from_env();
    s->prof.on = std::getenv("RSR_GPPC_PROFILE") != nullptr &&
                 std::strcmp(std::getenv("RSR_GPPC_PROFILE"), "0") != 0;
    if (const char *b = std::getenv("RSR_GPPC_MAINTAIN_NS"))
        s->maintain_ns = std::strtoull(b, nullptr, 10);
    if (const char *a = std::getenv("RSR_GPPC_ALGORITHM")) s->algorithm = std::atoi(a);
    if (s->algorithm < 0)
        s->algorithm = s->mode == Mode::jps ? RSR_ALGORITHM_JPS : RSR_ALGORITHM_AUTO;
    if (const char *per = std::getenv("RSR_GPPC_MAINTAIN_PER"))
        s->maintain_per_patch = std::strcmp(per, "patch") == 0;
    s->width = active_map.width;
    s->height = active_map.height;

    uint64_t t0 = now_ns();
    to_blocked(active_map, 0, 0, s->width, s->height, s->cells);
    rsr_status st =
        rsr_map_create(s->width, s->height, s->cells.data(), RSR_NEIGHBORHOOD_8, &s->map);
    if (st != RSR_OK) fail("rsr_map_create", st);
    uint64_t t1 = now_ns();
    s->prof.create_ns = t1 - t0;
    if (s->mode != Mode::jps) {
        st = rsr_preprocess(s->map);
        if (st != RSR_OK) fail("rsr_preprocess", st);
        s->prof.preprocess_ns = now_ns() - t1;
    }
    rsr_map_get_stat(s->map, RSR_MAP_STAT_DEFAULT_ALGORITHM, &s->default_at_start);
    st = rsr_path_create(&s->path);
    if (st != RSR_OK) fail("rsr_path_create", st);
    return s;
}

void gppc_map_change(void *data, const gppc_patch *changes, uint32_t changes_length) {
    Search &s = *static_cast<Search *>(data);
    uint64_t tc = s.prof.on ? now_ns() : 0;
    for (uint32_t k = 0; k < changes_length; ++k) {
        const gppc_patch &p = changes[k];
        /* The start kit places every patch inside the map; clip anyway. */
        int32_t x = p.pos.x, y = p.pos.y;
        int32_t w = p.width, h = p.height;
        if (x + w > s.width) w = s.width - x;
        if (y + h > s.height) h = s.height - y;
        if (w <= 0 || h <= 0) continue;
        to_blocked(p, 0, 0, w, h, s.cells);
        uint64_t t0 = s.prof.on ? now_ns() : 0;
        rsr_status st = rsr_update_region(s.map, x, y, w, h, s.cells.data());
        if (st != RSR_OK) fail("rsr_update_region", st);
        if (s.prof.on) {
            uint64_t d = now_ns() - t0;
            s.prof.update_ns += d;
            if (d > s.prof.update_max_ns) s.prof.update_max_ns = d;
            s.prof.updates++;
            s.prof.update_cells += (uint64_t)w * (uint64_t)h;
        }
        if (s.mode == Mode::maintain && s.maintain_per_patch) maintain(s);
    }
    if (s.mode == Mode::maintain && !s.maintain_per_patch) maintain(s);
    if (s.prof.on) {
        uint64_t d = now_ns() - tc;
        if (d > s.prof.change_max_ns) s.prof.change_max_ns = d;
        s.prof.changes++;
    }
}

gppc_path gppc_get_path(void *data, gppc_point start, gppc_point goal) {
    Search &s = *static_cast<Search *>(data);
    uint64_t t0 = s.prof.on ? now_ns() : 0;
    rsr_status st = rsr_find_path_with(s.map, start.x, start.y, goal.x, goal.y,
                                       (rsr_algorithm)s.algorithm, s.path);
    uint64_t t1 = s.prof.on ? now_ns() : 0;
    gppc_path res{};
    if (st == RSR_OK) {
        size_t n = rsr_path_waypoints(s.path, nullptr, 0);
        if (s.waypoints.size() < n) s.waypoints.resize(n);
        n = rsr_path_waypoints(s.path, s.waypoints.data(), n);
        s.answer.resize(n);
        for (size_t i = 0; i < n; ++i)
            s.answer[i] = gppc_point{(uint16_t)s.waypoints[i].x, (uint16_t)s.waypoints[i].y};
        if (n == 1) { /* start == goal: the validator wants a start and a goal */
            s.answer.push_back(s.answer[0]);
            n = 2;
        }
        res.path = s.answer.data();
        res.length = (uint32_t)n;
    } else if (st != RSR_ERR_NO_PATH && st != RSR_ERR_BLOCKED) {
        fail("a query", st);
    }
    if (s.prof.on) {
        uint64_t t2 = now_ns();
        uint64_t d = t2 - t0;
        s.prof.query_ns += d;
        s.prof.convert_ns += t2 - t1;
        if (d > s.prof.query_max_ns) s.prof.query_max_ns = d;
        s.prof.queries++;
        if (st != RSR_OK) s.prof.no_path++;
    }
    return res;
}

void gppc_free_data(void *data) {
    Search *s = static_cast<Search *>(data);
    if (s->prof.on) print_profile(*s);
    /* Which search rsr_find_path ran (RSR_ALGORITHM_AUTO resolves to it):
     * after rsr_preprocess, and now. Untimed: the runner's clock is off. */
    uint64_t end = 0;
    rsr_map_get_stat(s->map, RSR_MAP_STAT_DEFAULT_ALGORITHM, &end);
    std::fprintf(stderr, "default algorithm: %llu after search init, %llu at the end\n",
                 (unsigned long long)s->default_at_start, (unsigned long long)end);
    rsr_path_destroy(s->path);
    rsr_map_destroy(s->map);
    delete s;
}

const char *gppc_get_name() { return mode_name(mode_from_env()); }

} // extern "C"
