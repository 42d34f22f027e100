/* SPDX-License-Identifier: MIT
 * Fuzzes rsr_map_parse with arbitrary text (not NUL-terminated). A rejected
 * text must come back as RSR_ERR_PARSE with a message naming the line; an
 * accepted one must hold exactly the terrain of its last `height` lines
 * (found here independently of the parser), and small accepted maps are
 * preprocessed and queried against the test oracle. */
#include <stdint.h>
#include <string.h>

#include "fuzz-check.h"
#include "oracle.h"
#include "rsr.h"

/* Larger maps are only parsed: the oracle check is quadratic-ish. */
#define QUERY_CELLS 4096

static int is_blank_char(uint8_t c) { return c == ' ' || c == '\t'; }

/* Steps *end back over one line ending at data[*end) and returns its start;
 * *len gets its length without the '\n' and a trailing '\r'. */
static size_t line_before(const uint8_t *data, size_t end, size_t *len) {
    size_t start = end;
    while (start > 0 && data[start - 1] != '\n') --start;
    size_t n = end - start;
    if (n > 0 && data[start + n - 1] == '\r') --n;
    *len = n;
    return start;
}

static int blank_line(const uint8_t *line, size_t len) {
    for (size_t i = 0; i < len; ++i)
        if (!is_blank_char(line[i])) return 0;
    return 1;
}

/* The map rows are the last height lines of the text that are not
 * trailing blank lines; compares them with what the parser stored. */
static void check_rows(const uint8_t *data, size_t size, const rsr_map *map) {
    const int32_t w = rsr_map_width(map), h = rsr_map_height(map);
    /* One '\n' at the very end closes the last line instead of opening a new one. */
    size_t end = size > 0 && data[size - 1] == '\n' ? size - 1 : size;
    size_t len, start = line_before(data, end, &len);
    while (blank_line(data + start, len)) {
        FUZZ_CHECK(start > 0, "accepted text has no rows");
        end = start - 1;
        start = line_before(data, end, &len);
    }
    for (int32_t y = h - 1; y >= 0; --y) {
        FUZZ_CHECK(len == (size_t)w, "row %d has %zu bytes, map width is %d", (int)y, len, (int)w);
        for (int32_t x = 0; x < w; ++x) {
            const uint8_t c = data[start + (size_t)x];
            const int want = !(c == '.' || c == 'G' || c == 'S');
            FUZZ_CHECK(rsr_map_is_blocked(map, x, y) == want, "cell (%d, %d) '%c': blocked %d",
                       (int)x, (int)y, c, rsr_map_is_blocked(map, x, y));
        }
        if (y > 0) {
            FUZZ_CHECK(start > 0, "text ends above row %d", (int)y);
            end = start - 1;
            start = line_before(data, end, &len);
        }
    }
}

/* Preprocesses and answers one query between the first and the last free
 * cell, A* and RSR, against the oracle. */
static void check_queries(rsr_map *map) {
    const int32_t w = rsr_map_width(map), h = rsr_map_height(map);
    const int eight = rsr_map_neighborhood(map) == RSR_NEIGHBORHOOD_8;
    uint8_t *blocked = malloc((size_t)w * (size_t)h);
    double *dist = malloc(sizeof(double) * (size_t)w * (size_t)h);
    FUZZ_CHECK(blocked && dist, "out of memory in the fuzzer");
    int first = -1, last = -1;
    for (int i = 0; i < w * h; ++i) {
        blocked[i] = (uint8_t)rsr_map_is_blocked(map, i % w, i / w);
        if (!blocked[i]) {
            if (first < 0) first = i;
            last = i;
        }
    }
    FUZZ_CHECK(rsr_preprocess(map) == RSR_OK, "preprocess: %s", rsr_last_error());
    if (first >= 0) {
        oracle_dijkstra(blocked, w, h, eight, first % w, first / w, dist);
        rsr_path *path;
        FUZZ_CHECK(rsr_path_create(&path) == RSR_OK, "rsr_path_create");
        for (int alg = RSR_ALGORITHM_ASTAR; alg <= RSR_ALGORITHM_JPS_LANDMARKS; ++alg) {
            rsr_status st = rsr_find_path_with(map, first % w, first / w, last % w, last / w,
                                               (rsr_algorithm)alg, path);
            if (dist[last] < 0) {
                FUZZ_CHECK(st == RSR_ERR_NO_PATH, "algorithm %d: status %d, expected no path", alg,
                           (int)st);
                continue;
            }
            FUZZ_CHECK(st == RSR_OK, "algorithm %d: status %d (%s)", alg, (int)st,
                       rsr_last_error());
            const double cost = rsr_path_cost(path);
            FUZZ_CHECK(cost > dist[last] - 1e-6 && cost < dist[last] + 1e-6,
                       "algorithm %d: cost %.6f, optimum %.6f", alg, cost, dist[last]);
            const char *fault =
                oracle_check_walk(blocked, w, h, eight, first % w, first / w, last % w, last / w,
                                  rsr_path_points(path), rsr_path_size(path), cost);
            FUZZ_CHECK(fault == NULL, "algorithm %d: %s", alg, fault);
        }
        rsr_path_destroy(path);
    }
    free(dist);
    free(blocked);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    /* The parser is neighbourhood-blind; vary it anyway for the queries. */
    const rsr_neighborhood nb = size % 2 ? RSR_NEIGHBORHOOD_4 : RSR_NEIGHBORHOOD_8;
    rsr_map *map = (rsr_map *)&map; /* must be overwritten, also on failure */
    /* An empty input still needs a valid pointer: "" is never dereferenced. */
    const char *text = size ? (const char *)data : "";
    rsr_status st = rsr_map_parse(text, size, nb, &map);
    if (st != RSR_OK) {
        FUZZ_CHECK(map == NULL, "failed parse left *out set");
        FUZZ_CHECK(st == RSR_ERR_PARSE, "status %d (%s)", (int)st, rsr_last_error());
        FUZZ_CHECK(strncmp(rsr_last_error(), "line ", 5) == 0,
                   "parse error does not name the line: \"%s\"", rsr_last_error());
        return 0;
    }
    FUZZ_CHECK(map != NULL, "parse succeeded without a map");
    const int32_t w = rsr_map_width(map), h = rsr_map_height(map);
    FUZZ_CHECK(w > 0 && h > 0 && (size_t)w * (size_t)h <= size, "map %dx%d from %zu bytes", (int)w,
               (int)h, size);
    check_rows(data, size, map);
    if ((size_t)w * (size_t)h <= QUERY_CELLS) check_queries(map);
    rsr_map_destroy(map);
    return 0;
}
