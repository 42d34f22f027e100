/* SPDX-License-Identifier: MIT
 * Fuzzes sequences of API calls on one small map. The input's first bytes
 * make the map; every later byte group is one operation: preprocess, an
 * option change, a cell or region update, an agent size enabled or
 * disabled, maintenance, a query (one-shot, sliced, nearest, sized, a
 * general request with a budget), a
 * batch, a copy, or a check of the invariants and the components. A mirror grid tracks what the map
 * must hold; every status is predicted, and every answer is compared with the test oracle's
 * Dijkstra and walked cell by cell. Coordinates are drawn mostly near the
 * map, sometimes far outside it (INT32_MIN and the like). */
#include <stdint.h>
#include <string.h>

#include "fuzz-check.h"
#include "oracle.h"
#include "rsr.h"

#define MAX_SIDE 16
#define MAX_BATCH 8

typedef struct input {
    const uint8_t *p;
    size_t n;
} input;

/* Past the end, every byte reads as 0, so short inputs stay meaningful. */
static uint8_t take(input *in) {
    if (in->n == 0) return 0;
    --in->n;
    return *in->p++;
}

typedef struct mirror {
    int32_t w, h;
    int eight;
    uint8_t cells[MAX_SIDE * MAX_SIDE];
    int preprocessed;
    int options[8];                    /* by rsr_option; [0] unused */
    int sizes[RSR_MAX_AGENT_SIZE + 1]; /* sizes[k]: agent size k enabled; [1] always */
} mirror;

static int inside(const mirror *m, int64_t x, int64_t y) {
    return x >= 0 && y >= 0 && x < m->w && y < m->h;
}

/* Mostly a coordinate in [-1, side], else one of the values that break
 * careless arithmetic. */
static int32_t coordinate(input *in, int32_t side) {
    static const int32_t odd[] = {INT32_MIN, INT32_MAX,     -2,           -65536, 65535,
                                  65536,     INT32_MIN + 1, INT32_MAX - 1};
    const uint8_t b = take(in);
    if (b < 256 - 8 * 4) return (int32_t)(b % (uint8_t)(side + 2)) - 1;
    return odd[b % 8];
}

/* ------------------------------------------------------------------ queries */

typedef struct query_case {
    int32_t sx, sy, gx, gy;
    int algorithm; /* may be out of the enum */
} query_case;

/* Statuses the library may answer without searching, as a bit set by -status. */
static unsigned early_errors(const mirror *m, const query_case *q) {
    unsigned set = 0;
    if (q->algorithm < RSR_ALGORITHM_AUTO || q->algorithm > RSR_ALGORITHM_JPS_LANDMARKS)
        set |= 1u << -RSR_ERR_INVALID_ARGUMENT;
    for (int end = 0; end < 2; ++end) {
        const int32_t x = end ? q->gx : q->sx, y = end ? q->gy : q->sy;
        if (!inside(m, x, y)) set |= 1u << -RSR_ERR_OUT_OF_BOUNDS;
        else if (m->cells[y * m->w + x]) set |= 1u << -RSR_ERR_BLOCKED;
    }
    /* JPS+ needs the run ends, built while RSR_OPTION_RUN_ENDS is on; RSR
     * the rectangles, while RSR_OPTION_RECTANGLES is; JPS pruned (with
     * landmarks or not) both. */
    if ((q->algorithm == RSR_ALGORITHM_RSR &&
         !(m->preprocessed && m->options[RSR_OPTION_RECTANGLES])) ||
        (q->algorithm == RSR_ALGORITHM_JPS_PLUS &&
         !(m->preprocessed && m->options[RSR_OPTION_RUN_ENDS])) ||
        ((q->algorithm == RSR_ALGORITHM_JPS_PRUNED ||
          q->algorithm == RSR_ALGORITHM_JPS_LANDMARKS) &&
         !(m->preprocessed && m->options[RSR_OPTION_RUN_ENDS] &&
           m->options[RSR_OPTION_RECTANGLES])))
        set |= 1u << -RSR_ERR_NOT_PREPROCESSED;
    return set;
}

/* Checks one answer: status st, and when the caller has them the cost and
 * the path (NULL to skip). */
static void check_answer(const mirror *m, const query_case *q, rsr_status st, int have_cost,
                         double cost, const rsr_path *path) {
    const unsigned early = early_errors(m, q);
    if (path && st != RSR_OK) {
        FUZZ_CHECK(rsr_path_size(path) == 0 && rsr_path_points(path) == NULL &&
                       rsr_path_cost(path) == 0.0,
                   "failed query (status %d) left a non-empty path", (int)st);
    }
    if (have_cost && st != RSR_OK) FUZZ_CHECK(cost == 0.0, "failed query has cost %g", cost);
    if (early) {
        FUZZ_CHECK(st < 0 && (early >> -st & 1u),
                   "(%d,%d)->(%d,%d) alg %d: status %d, expected one of 0x%x", (int)q->sx,
                   (int)q->sy, (int)q->gx, (int)q->gy, q->algorithm, (int)st, early);
        return;
    }
    double dist[MAX_SIDE * MAX_SIDE];
    oracle_dijkstra(m->cells, m->w, m->h, m->eight, q->sx, q->sy, dist);
    const double best = dist[q->gy * m->w + q->gx];
    if (best < 0) {
        FUZZ_CHECK(st == RSR_ERR_NO_PATH, "(%d,%d)->(%d,%d) alg %d: status %d, expected no path",
                   (int)q->sx, (int)q->sy, (int)q->gx, (int)q->gy, q->algorithm, (int)st);
        return;
    }
    FUZZ_CHECK(st == RSR_OK, "(%d,%d)->(%d,%d) alg %d: status %d (%s), optimum %.6f", (int)q->sx,
               (int)q->sy, (int)q->gx, (int)q->gy, q->algorithm, (int)st, rsr_last_error(), best);
    if (path) {
        cost = rsr_path_cost(path);
        have_cost = 1;
        const char *fault =
            oracle_check_walk(m->cells, m->w, m->h, m->eight, q->sx, q->sy, q->gx, q->gy,
                              rsr_path_points(path), rsr_path_size(path), cost);
        FUZZ_CHECK(fault == NULL, "(%d,%d)->(%d,%d) alg %d: %s", (int)q->sx, (int)q->sy, (int)q->gx,
                   (int)q->gy, q->algorithm, fault);
    }
    if (have_cost)
        FUZZ_CHECK(cost > best - 1e-6 && cost < best + 1e-6,
                   "(%d,%d)->(%d,%d) alg %d: cost %.6f, optimum %.6f", (int)q->sx, (int)q->sy,
                   (int)q->gx, (int)q->gy, q->algorithm, cost, best);
}

static query_case read_query(input *in, const mirror *m) {
    query_case q;
    q.sx = coordinate(in, m->w);
    q.sy = coordinate(in, m->h);
    q.gx = coordinate(in, m->w);
    q.gy = coordinate(in, m->h);
    /* Mostly valid algorithms; otherwise any int, far outside the enum too
     * (lib/ reads enum arguments as plain integers). */
    static const int bad[] = {RSR_ALGORITHM_JPS,
                              RSR_ALGORITHM_JPS_PLUS,
                              RSR_ALGORITHM_JPS_PRUNED,
                              RSR_ALGORITHM_WAVEFRONT,
                              RSR_ALGORITHM_JPS_LANDMARKS,
                              -1,
                              99,
                              INT32_MIN,
                              INT32_MAX};
    const uint8_t a = take(in) % 15;
    q.algorithm = a < 6 ? a % 3 : bad[a - 6];
    return q;
}

static void op_query(input *in, const mirror *m, const rsr_map *map, rsr_path *path) {
    const query_case q = read_query(in, m);
    const rsr_status st =
        q.algorithm == RSR_ALGORITHM_AUTO && q.sx % 2 == 0
            ? rsr_find_path(map, q.sx, q.sy, q.gx, q.gy, path)
            : rsr_find_path_with(map, q.sx, q.sy, q.gx, q.gy, (rsr_algorithm)q.algorithm, path);
    if (st != RSR_OK)
        FUZZ_CHECK(rsr_last_error()[0] != '\0', "status %d without a message", (int)st);
    check_answer(m, &q, st, 0, 0.0, path);
}

/* A batch of AUTO queries; some with a path object, costs sometimes NULL. */
static void op_batch(input *in, const mirror *m, const rsr_map *map) {
    const uint8_t shape = take(in);
    const size_t n = 1 + shape % MAX_BATCH;
    const unsigned threads = (unsigned)(shape >> 3) % 4; /* 0: one per hardware thread */
    const int want_costs = shape >> 5 & 1;
    rsr_query queries[MAX_BATCH];
    query_case cases[MAX_BATCH];
    rsr_path *paths[MAX_BATCH] = {NULL};
    double costs[MAX_BATCH];
    rsr_status statuses[MAX_BATCH];
    for (size_t i = 0; i < n; ++i) {
        cases[i] = read_query(in, m);
        cases[i].algorithm = RSR_ALGORITHM_AUTO;
        queries[i] = (rsr_query){cases[i].sx, cases[i].sy, cases[i].gx, cases[i].gy};
        if (take(in) & 1) FUZZ_CHECK(rsr_path_create(&paths[i]) == RSR_OK, "rsr_path_create");
    }
    const int with_paths = shape >> 6 & 1;
    FUZZ_CHECK(rsr_find_paths(map, queries, n, with_paths ? paths : NULL, want_costs ? costs : NULL,
                              statuses, threads) == RSR_OK,
               "rsr_find_paths: %s", rsr_last_error());
    for (size_t i = 0; i < n; ++i) {
        check_answer(m, &cases[i], statuses[i], want_costs, want_costs ? costs[i] : 0.0,
                     with_paths ? paths[i] : NULL);
        rsr_path_destroy(paths[i]);
    }
}

/* The anchors of agents of size k as a grid of their own: free where the
 * k x k square lies inside the map and is free. */
static void inflate(const mirror *m, int k, uint8_t *out) {
    for (int32_t y = 0; y < m->h; ++y)
        for (int32_t x = 0; x < m->w; ++x) {
            int blocked = x + k > m->w || y + k > m->h;
            for (int j = 0; j < k && !blocked; ++j)
                for (int i = 0; i < k && !blocked; ++i) blocked = m->cells[(y + j) * m->w + x + i];
            out[y * m->w + x] = (uint8_t)blocked;
        }
}

/* Drives a sliced search to its end in steps of sizes the input picks. */
static rsr_status run_steps(input *in, const rsr_map *map, rsr_path *path, rsr_status st) {
    for (int guard = 0; st == RSR_IN_PROGRESS; ++guard) {
        const uint8_t b = take(in);
        const uint64_t steps = guard > 64 ? UINT64_MAX : 1 + (uint64_t)(b % 16);
        st = b & 0x80 ? rsr_find_path_step_timed(map, path, steps, b & 0x40 ? 0 : UINT64_MAX)
                      : rsr_find_path_step(map, path, steps);
    }
    return st;
}

/* A sliced query answers as the one-shot query would. */
static void op_sliced(input *in, const mirror *m, const rsr_map *map, rsr_path *path) {
    const query_case q = read_query(in, m);
    rsr_status st =
        rsr_find_path_begin(map, q.sx, q.sy, q.gx, q.gy, (rsr_algorithm)q.algorithm, path);
    FUZZ_CHECK(st != RSR_IN_PROGRESS || rsr_path_size(path) == 0, "a search under way has cells");
    check_answer(m, &q, run_steps(in, map, path, st), 0, 0.0, path);
    FUZZ_CHECK(rsr_find_path_step(map, path, 1) == RSR_ERR_INVALID_ARGUMENT,
               "a step after the end of a search");
}

/* Towards any cell inside the map: the reachable cell nearest to it by
 * straight-line distance, ties by path cost, then row, then column. */
static void op_nearest(input *in, const mirror *m, const rsr_map *map, rsr_path *path) {
    query_case q = read_query(in, m);
    int partial = -1;
    const rsr_status st = rsr_find_path_nearest(map, q.sx, q.sy, q.gx, q.gy,
                                                (rsr_algorithm)q.algorithm, path, &partial);
    unsigned early = early_errors(m, &q);
    if (inside(m, q.gx, q.gy) && m->cells[q.gy * m->w + q.gx]) {
        /* A blocked goal is asked for; a blocked start is still refused. */
        early &= ~(1u << -RSR_ERR_BLOCKED);
        if (inside(m, q.sx, q.sy) && m->cells[q.sy * m->w + q.sx]) early |= 1u << -RSR_ERR_BLOCKED;
    }
    if (early) {
        FUZZ_CHECK(st < 0 && (early >> -st & 1u) && partial == 0 && rsr_path_size(path) == 0,
                   "nearest (%d,%d)->(%d,%d) alg %d: status %d, expected one of 0x%x", (int)q.sx,
                   (int)q.sy, (int)q.gx, (int)q.gy, q.algorithm, (int)st, early);
        return;
    }
    FUZZ_CHECK(st == RSR_OK, "nearest: status %d (%s)", (int)st, rsr_last_error());
    double dist[MAX_SIDE * MAX_SIDE];
    oracle_dijkstra(m->cells, m->w, m->h, m->eight, q.sx, q.sy, dist);
    int best = -1;
    int64_t best_d2 = 0;
    for (int c = 0; c < m->w * m->h; ++c) { /* row-major: ties go to the row, then the column */
        if (dist[c] < 0) continue;
        const int64_t dx = c % m->w - q.gx, dy = c / m->w - q.gy, d2 = dx * dx + dy * dy;
        if (best < 0 || d2 < best_d2 || (d2 == best_d2 && dist[c] < dist[best] - 1e-9)) {
            best = c;
            best_d2 = d2;
        }
    }
    const int goal = q.gy * m->w + q.gx;
    FUZZ_CHECK(partial == (best != goal), "nearest: partial %d", partial);
    const size_t n = rsr_path_size(path);
    FUZZ_CHECK(n > 0 && rsr_path_points(path)[n - 1].x == best % m->w &&
                   rsr_path_points(path)[n - 1].y == best / m->w,
               "nearest to (%d,%d) ends away from (%d,%d)", (int)q.gx, (int)q.gy, best % m->w,
               best / m->w);
    q.gx = best % m->w;
    q.gy = best / m->w;
    check_answer(m, &q, st, 0, 0.0, path);
}

/* Enables or disables an agent size (sizes out of range are refused). */
static void op_agent_size(input *in, mirror *m, rsr_map *map) {
    const uint8_t b = take(in);
    const int size = (int)(b % 11) - 1; /* -1 .. 9 */
    const int enable = b >> 7;
    const rsr_status st =
        enable ? rsr_map_enable_agent_size(map, size) : rsr_map_disable_agent_size(map, size);
    const int valid = size >= 1 && size <= RSR_MAX_AGENT_SIZE && (enable || size > 1);
    FUZZ_CHECK(st == (valid ? RSR_OK : RSR_ERR_INVALID_ARGUMENT), "%s agent size %d: status %d",
               enable ? "enable" : "disable", size, (int)st);
    if (valid && size > 1) m->sizes[size] = enable;
    for (int k = 1; k <= RSR_MAX_AGENT_SIZE; ++k)
        FUZZ_CHECK(rsr_map_agent_size_enabled(map, k) == m->sizes[k], "size %d enabled %d", k,
                   rsr_map_agent_size_enabled(map, k));
}

/* A query of a larger agent, one-shot or sliced, against the oracle on
 * the grid of its anchors. */
static void op_sized(input *in, const mirror *m, const rsr_map *map, rsr_path *path) {
    query_case q = read_query(in, m);
    const uint8_t b = take(in);
    const int size = (int)(b % 10); /* 0 .. 9 */
    const int sliced = b >> 7;
    if (!sliced) q.algorithm = RSR_ALGORITHM_AUTO;
    rsr_status st = sliced ? rsr_find_path_begin_sized(map, q.sx, q.sy, q.gx, q.gy, size,
                                                       (rsr_algorithm)q.algorithm, path)
                           : rsr_find_path_sized(map, q.sx, q.sy, q.gx, q.gy, size, path);
    if (size < 1 || size > RSR_MAX_AGENT_SIZE || !m->sizes[size]) {
        FUZZ_CHECK(st == RSR_ERR_INVALID_ARGUMENT, "size %d not enabled: status %d", size, (int)st);
        return;
    }
    mirror view = *m;
    inflate(m, size, view.cells);
    for (int c = 0; c < m->w * m->h; ++c)
        FUZZ_CHECK(rsr_map_agent_fits(map, c % m->w, c / m->w, size) == !view.cells[c],
                   "size %d fits at (%d, %d)", size, c % m->w, c / m->w);
    if (sliced) st = run_steps(in, map, path, st);
    check_answer(&view, &q, st, 0, 0.0, path);
}

/* Two paths hold the same answer: cells, cost and the partial flag. */
static int same_answer(const rsr_path *a, const rsr_path *b) {
    const size_t n = rsr_path_size(a);
    return n == rsr_path_size(b) && rsr_path_cost(a) == rsr_path_cost(b) &&
           rsr_path_partial(a) == rsr_path_partial(b) &&
           (n == 0 || memcmp(rsr_path_points(a), rsr_path_points(b), n * sizeof(rsr_point)) == 0);
}

/* A general query with fields the input picks, against the same query
 * without a budget (one-shot by shorthand where there is one): a budget at
 * least what that took answers alike, a smaller one RSR_ERR_BUDGET; by
 * slices, the same answer. */
static void op_request(input *in, const mirror *m, const rsr_map *map, rsr_path *path) {
    const query_case q = read_query(in, m);
    const uint8_t b = take(in), c = take(in);
    rsr_request r = RSR_REQUEST_INIT(q.sx, q.sy, q.gx, q.gy);
    r.algorithm = q.algorithm;
    r.agent_size = b % 4; /* 0 is 1 */
    r.flags = b >> 7 ? RSR_REQUEST_NEAREST : 0;
    rsr_path *plain = NULL;
    FUZZ_CHECK(rsr_path_create(&plain) == RSR_OK, "rsr_path_create");
    const rsr_status want = rsr_find_path_request(map, &r, plain);
    if (r.agent_size <= 1 && !r.flags) { /* the one-shot shorthand's answer */
        check_answer(m, &q, want, 0, 0.0, plain);
    } else if (r.agent_size <= 1) {
        int partial = -1;
        const rsr_status st = rsr_find_path_nearest(map, q.sx, q.sy, q.gx, q.gy,
                                                    (rsr_algorithm)q.algorithm, path, &partial);
        FUZZ_CHECK(st == want && same_answer(path, plain) && partial == rsr_path_partial(plain),
                   "nearest request: status %d, rsr_find_path_nearest %d", (int)want, (int)st);
    }
    const uint64_t took = rsr_path_nodes_expanded(plain);
    r.max_expansions = c % 3 == 0 ? took : c % 3 == 1 ? took + c : (took > 1 ? took - 1 : 1);
    const rsr_status got = rsr_find_path_request(map, &r, path);
    if (want == RSR_OK && took > r.max_expansions)
        FUZZ_CHECK(got == RSR_ERR_BUDGET && rsr_path_size(path) == 0,
                   "budget %llu of %llu: status %d", (unsigned long long)r.max_expansions,
                   (unsigned long long)took, (int)got);
    else if (want == RSR_OK)
        FUZZ_CHECK(got == RSR_OK && same_answer(path, plain), "budget %llu of %llu: status %d",
                   (unsigned long long)r.max_expansions, (unsigned long long)took, (int)got);
    r.max_expansions = 0;
    rsr_status st = rsr_find_path_begin_request(map, &r, path);
    st = run_steps(in, map, path, st);
    FUZZ_CHECK(st == want && same_answer(path, plain), "sliced request: status %d, one-shot %d",
               (int)st, (int)want);
    rsr_path_destroy(plain);
}

/* The component labels name a flood fill's components one to one, and
 * rsr_map_connected agrees with them. */
static void op_components(input *in, const mirror *m, const rsr_map *map) {
    double dist[MAX_SIDE * MAX_SIDE];
    int comp[MAX_SIDE * MAX_SIDE];
    uint32_t label_of[MAX_SIDE * MAX_SIDE + 1];
    int n = 0;
    for (int c = 0; c < m->w * m->h; ++c) comp[c] = 0;
    for (int c = 0; c < m->w * m->h; ++c) {
        if (m->cells[c] || comp[c]) continue;
        oracle_dijkstra(m->cells, m->w, m->h, m->eight, c % m->w, c / m->w, dist);
        ++n;
        for (int v = 0; v < m->w * m->h; ++v)
            if (dist[v] >= 0) comp[v] = n;
        label_of[n] = rsr_map_component(map, c % m->w, c / m->w);
        FUZZ_CHECK(label_of[n] != 0, "free (%d, %d) has no component", c % m->w, c / m->w);
        for (int j = 1; j < n; ++j)
            FUZZ_CHECK(label_of[j] != label_of[n], "components %d and %d share label %u", j, n,
                       label_of[n]);
    }
    for (int c = 0; c < m->w * m->h; ++c)
        FUZZ_CHECK(rsr_map_component(map, c % m->w, c / m->w) == (comp[c] ? label_of[comp[c]] : 0),
                   "(%d, %d): label %u", c % m->w, c / m->w,
                   rsr_map_component(map, c % m->w, c / m->w));
    uint64_t count = 0;
    FUZZ_CHECK(rsr_map_get_stat(map, RSR_MAP_STAT_COMPONENTS, &count) == RSR_OK &&
                   count == (uint64_t)n,
               "%llu components, the oracle %d", (unsigned long long)count, n);
    const query_case q = read_query(in, m);
    const int want = inside(m, q.sx, q.sy) && inside(m, q.gx, q.gy) && comp[q.sy * m->w + q.sx] &&
                     comp[q.sy * m->w + q.sx] == comp[q.gy * m->w + q.gx];
    FUZZ_CHECK(rsr_map_connected(map, q.sx, q.sy, q.gx, q.gy) == want,
               "connected (%d,%d)-(%d,%d) is not %d", (int)q.sx, (int)q.sy, (int)q.gx, (int)q.gy,
               want);
}

/* ------------------------------------------------------------------ changes */

static void op_preprocess(mirror *m, rsr_map *map) {
    FUZZ_CHECK(rsr_preprocess(map) == RSR_OK, "rsr_preprocess: %s", rsr_last_error());
    m->preprocessed = 1;
}

/* Maintenance: whatever the budget, RSR_OK or RSR_IN_PROGRESS, and the
 * cells as they were (the queries after it check the answers). */
static void op_maintain(input *in, mirror *m, rsr_map *map) {
    const uint64_t budget = take(in) % 2 ? UINT64_MAX : (uint64_t)take(in) * 1000u;
    const rsr_status st = rsr_map_maintain(map, budget);
    FUZZ_CHECK(st == RSR_OK || st == RSR_IN_PROGRESS, "rsr_map_maintain: status %d", (int)st);
    FUZZ_CHECK(budget != UINT64_MAX || st == RSR_OK, "rsr_map_maintain without a limit: %d",
               (int)st);
    (void)m;
}

static void op_option(input *in, mirror *m, rsr_map *map) {
    /* Keys 1..7 and values 0..1 are valid; the rest, any int. */
    static const int bad_keys[] = {0, 8, -1, INT32_MIN, INT32_MAX};
    const uint8_t k12 = take(in) % 12;
    const int key = k12 < 7 ? k12 + 1 : bad_keys[k12 - 7], value = take(in) % 3;
    const rsr_status st = rsr_map_set_option(map, (rsr_option)key, value);
    const int valid = key >= 1 && key <= 7 && value <= 1;
    FUZZ_CHECK(st == (valid ? RSR_OK : RSR_ERR_INVALID_ARGUMENT), "set_option(%d, %d): status %d",
               key, value, (int)st);
    if (valid) m->options[key] = value;
    for (int k = 1; k <= 7; ++k) {
        int got = -1;
        FUZZ_CHECK(rsr_map_get_option(map, (rsr_option)k, &got) == RSR_OK && got == m->options[k],
                   "option %d reads %d, expected %d", k, got, m->options[k]);
    }
}

static void op_update_cell(input *in, mirror *m, rsr_map *map) {
    const int32_t x = coordinate(in, m->w), y = coordinate(in, m->h);
    const int blocked = take(in) % 3; /* 2: any nonzero blocks */
    const rsr_status st = rsr_update_cell(map, x, y, blocked);
    if (!inside(m, x, y)) {
        FUZZ_CHECK(st == RSR_ERR_OUT_OF_BOUNDS, "update_cell(%d, %d): status %d", (int)x, (int)y,
                   (int)st);
        return;
    }
    FUZZ_CHECK(st == RSR_OK, "update_cell(%d, %d): %s", (int)x, (int)y, rsr_last_error());
    m->cells[y * m->w + x] = blocked != 0;
}

static void op_update_region(input *in, mirror *m, rsr_map *map) {
    const int32_t x = coordinate(in, m->w), y = coordinate(in, m->h);
    const int32_t rw = coordinate(in, m->w), rh = coordinate(in, m->h);
    const int null_bytes = take(in) == 0xff;
    /* Bytes for the block only when it is small enough to hold. */
    uint8_t bytes[(MAX_SIDE + 1) * (MAX_SIDE + 1)];
    const int fits = rw > 0 && rh > 0 && rw <= MAX_SIDE + 1 && rh <= MAX_SIDE + 1;
    if (fits)
        for (int32_t i = 0; i < rw * rh; ++i) bytes[i] = take(in) % 3;
    if (!fits && !null_bytes && rw > 0 && rh > 0) return; /* would need a huge buffer */
    const rsr_status st = rsr_update_region(map, x, y, rw, rh, null_bytes ? NULL : bytes);
    rsr_status want = RSR_OK;
    if (null_bytes || rw <= 0 || rh <= 0) want = RSR_ERR_INVALID_ARGUMENT;
    else if (!inside(m, x, y) || !inside(m, (int64_t)x + rw - 1, (int64_t)y + rh - 1))
        want = RSR_ERR_OUT_OF_BOUNDS;
    FUZZ_CHECK(st == want, "update_region(%d, %d, %d, %d): status %d, expected %d (%s)", (int)x,
               (int)y, (int)rw, (int)rh, (int)st, (int)want, rsr_last_error());
    if (st != RSR_OK) return;
    for (int32_t j = 0; j < rh; ++j)
        for (int32_t i = 0; i < rw; ++i) m->cells[(y + j) * m->w + x + i] = bytes[j * rw + i] != 0;
}

/* ------------------------------------------------------------------ checks */

/* The decomposition as the public API shows it: every free cell in exactly
 * one live rectangle that contains it and holds only free cells; counts
 * agree with the statistics. */
static void op_invariants(const mirror *m, const rsr_map *map) {
    uint64_t free_cells = 0, stat = 0;
    for (int32_t i = 0; i < m->w * m->h; ++i) {
        FUZZ_CHECK(rsr_map_is_blocked(map, i % m->w, i / m->w) == m->cells[i],
                   "cell (%d, %d) blocked %d, mirror %d", (int)(i % m->w), (int)(i / m->w),
                   rsr_map_is_blocked(map, i % m->w, i / m->w), m->cells[i]);
        free_cells += !m->cells[i];
    }
    FUZZ_CHECK(
        rsr_map_get_stat(map, RSR_MAP_STAT_FREE_CELLS, &stat) == RSR_OK && stat == free_cells,
        "free cells %llu, mirror %llu", (unsigned long long)stat, (unsigned long long)free_cells);
    FUZZ_CHECK(rsr_map_is_preprocessed(map) == m->preprocessed, "preprocessed flag %d",
               rsr_map_is_preprocessed(map));
    if (!m->preprocessed) return;
    if (!m->options[RSR_OPTION_RECTANGLES]) { /* none, and says so */
        int32_t x, y, w, h;
        for (int32_t i = 0; i < m->w * m->h; ++i)
            FUZZ_CHECK(rsr_map_rectangle_at(map, i % m->w, i / m->w) == -1 &&
                           !rsr_map_is_retained(map, i % m->w, i / m->w),
                       "a rectangle at (%d, %d) with RSR_OPTION_RECTANGLES off", (int)(i % m->w),
                       (int)(i / m->w));
        FUZZ_CHECK(rsr_map_get_stat(map, RSR_MAP_STAT_RECTANGLES, &stat) == RSR_OK && stat == 0 &&
                       rsr_map_rectangle(map, 0, &x, &y, &w, &h) == RSR_ERR_NOT_PREPROCESSED,
                   "rectangles reported with RSR_OPTION_RECTANGLES off");
        return;
    }
    uint64_t retained = 0, rect_cells = 0, rects = 0;
    for (int32_t y = 0; y < m->h; ++y)
        for (int32_t x = 0; x < m->w; ++x) {
            const int32_t id = rsr_map_rectangle_at(map, x, y);
            retained += (uint64_t)rsr_map_is_retained(map, x, y);
            if (m->cells[y * m->w + x]) {
                FUZZ_CHECK(id == -1, "blocked (%d, %d) in rectangle %d", (int)x, (int)y, (int)id);
                continue;
            }
            int32_t rx, ry, rw, rh;
            FUZZ_CHECK(id >= 0 && rsr_map_rectangle(map, id, &rx, &ry, &rw, &rh) == RSR_OK,
                       "free (%d, %d) has no live rectangle (id %d)", (int)x, (int)y, (int)id);
            FUZZ_CHECK(x >= rx && y >= ry && x < rx + rw && y < ry + rh,
                       "(%d, %d) outside its rectangle %d", (int)x, (int)y, (int)id);
            if (x == rx && y == ry) { /* first cell: check the whole rectangle once */
                ++rects;
                rect_cells += (uint64_t)rw * (uint64_t)rh;
                for (int32_t j = ry; j < ry + rh; ++j)
                    for (int32_t i = rx; i < rx + rw; ++i)
                        FUZZ_CHECK(inside(m, i, j) && rsr_map_rectangle_at(map, i, j) == id,
                                   "rectangle %d does not own its cell (%d, %d)", (int)id, (int)i,
                                   (int)j);
            }
        }
    FUZZ_CHECK(rect_cells == free_cells, "rectangles cover %llu cells, %llu are free",
               (unsigned long long)rect_cells, (unsigned long long)free_cells);
    FUZZ_CHECK(rsr_map_get_stat(map, RSR_MAP_STAT_RECTANGLES, &stat) == RSR_OK && stat == rects,
               "rectangle statistic %llu, counted %llu", (unsigned long long)stat,
               (unsigned long long)rects);
    FUZZ_CHECK(rsr_map_get_stat(map, RSR_MAP_STAT_RETAINED, &stat) == RSR_OK && stat == retained,
               "retained statistic %llu, counted %llu", (unsigned long long)stat,
               (unsigned long long)retained);
    int32_t x, y, w, h;
    FUZZ_CHECK(rsr_map_rectangle(map, -1, &x, &y, &w, &h) == RSR_ERR_OUT_OF_BOUNDS &&
                   rsr_map_rectangle(map, INT32_MAX, &x, &y, &w, &h) == RSR_ERR_OUT_OF_BOUNDS,
               "rsr_map_rectangle accepts a bad id");
}

/* A copy answers like the original, and changing it leaves the original alone. */
static void op_copy(input *in, const mirror *m, const rsr_map *map, rsr_path *path) {
    rsr_map *copy;
    FUZZ_CHECK(rsr_map_copy(map, &copy) == RSR_OK, "rsr_map_copy: %s", rsr_last_error());
    mirror changed = *m;
    op_update_cell(in, &changed, copy);
    op_invariants(&changed, copy);
    const query_case q = read_query(in, m);
    check_answer(&changed, &q,
                 rsr_find_path_with(copy, q.sx, q.sy, q.gx, q.gy, (rsr_algorithm)q.algorithm, path),
                 0, 0.0, path);
    rsr_map_destroy(copy);
    op_invariants(m, map);
}

/* Bad sizes must be refused at once, without allocating for them. */
static void op_bad_create(input *in) {
    static const int32_t sides[] = {0, -1, INT32_MIN, RSR_MAX_SIDE + 1, INT32_MAX, RSR_MAX_SIDE};
    const uint8_t b = take(in);
    const int32_t w = sides[b % 6], h = sides[(b / 6) % 6];
    static const int bad_nb[] = {6, 0, -4, INT32_MIN};
    const int nb = b & 0x80 ? bad_nb[(b >> 5) & 3] : RSR_NEIGHBORHOOD_8;
    const int ok_side_w = w > 0 && w <= RSR_MAX_SIDE, ok_side_h = h > 0 && h <= RSR_MAX_SIDE;
    /* Only RSR_MAX_SIDE x RSR_MAX_SIDE is valid per side yet too many cells. */
    FUZZ_CHECK(!(ok_side_w && ok_side_h) || (int64_t)w * h > RSR_MAX_CELLS,
               "table holds a valid size");
    rsr_map *map = (rsr_map *)&map;
    const rsr_status st = rsr_map_create(w, h, NULL, (rsr_neighborhood)nb, &map);
    FUZZ_CHECK(st == RSR_ERR_INVALID_ARGUMENT && map == NULL, "create(%d, %d, nb %d): status %d",
               (int)w, (int)h, nb, (int)st);
}

/* ------------------------------------------------------------------ driver */

static rsr_map *make_map(input *in, mirror *m) {
    const uint8_t shape = take(in);
    memset(m, 0, sizeof *m);
    m->w = 1 + shape % MAX_SIDE;
    m->h = 1 + take(in) % MAX_SIDE;
    m->eight = !(shape & 0x80);
    for (int k = 1; k <= 7; ++k) m->options[k] = 1;
    m->sizes[1] = 1;
    const int all_free = (shape & 0x70) == 0x70;
    uint8_t bits = 0;
    for (int32_t i = 0; i < m->w * m->h; ++i) {
        if (i % 8 == 0) bits = take(in);
        m->cells[i] = all_free ? 0 : bits >> (i % 8) & 1;
    }
    rsr_map *map = NULL;
    FUZZ_CHECK(rsr_map_create(m->w, m->h, all_free ? NULL : m->cells,
                              m->eight ? RSR_NEIGHBORHOOD_8 : RSR_NEIGHBORHOOD_4, &map) == RSR_OK,
               "rsr_map_create: %s", rsr_last_error());
    return map;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    input in = {data, size};
    mirror m;
    rsr_map *map = make_map(&in, &m);
    rsr_path *path;
    FUZZ_CHECK(rsr_path_create(&path) == RSR_OK, "rsr_path_create");
    /* Bounded so that a long input cannot time out the fuzzer. */
    for (int ops = 0; in.n > 0 && ops < 256; ++ops) {
        switch (take(&in) % 20) {
        case 0: op_preprocess(&m, map); break;
        case 1: op_option(&in, &m, map); break;
        case 2: op_update_cell(&in, &m, map); break;
        case 3: op_update_region(&in, &m, map); break;
        case 4:
        case 5:
        case 6: op_query(&in, &m, map, path); break;
        case 7: op_batch(&in, &m, map); break;
        case 8: op_copy(&in, &m, map, path); break;
        case 9: op_bad_create(&in); break;
        case 10: op_maintain(&in, &m, map); break;
        case 11: op_components(&in, &m, map); break;
        case 12: op_agent_size(&in, &m, map); break;
        case 13: op_sized(&in, &m, map, path); break;
        case 14: op_nearest(&in, &m, map, path); break;
        case 15: op_sliced(&in, &m, map, path); break;
        case 16:
            op_update_cell(&in, &m, map);
            op_components(&in, &m, map);
            break;
        case 17: op_request(&in, &m, map, path); break;
        default: op_invariants(&m, map); break;
        }
    }
    op_invariants(&m, map);
    rsr_path_destroy(path);
    rsr_map_destroy(map);
    return 0;
}
