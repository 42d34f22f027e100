/* SPDX-License-Identifier: MIT */
#include "oracle.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define SQRT2 1.4142135623730951

typedef struct item {
    double d;
    int cell;
} item;

static void heap_push(item *h, int *n, item it) {
    int i = (*n)++;
    while (i > 0 && h[(i - 1) / 2].d > it.d) {
        h[i] = h[(i - 1) / 2];
        i = (i - 1) / 2;
    }
    h[i] = it;
}

static item heap_pop(item *h, int *n) {
    item top = h[0], last = h[--*n];
    int i = 0;
    for (;;) {
        int c = 2 * i + 1;
        if (c >= *n) break;
        if (c + 1 < *n && h[c + 1].d < h[c].d) ++c;
        if (h[c].d >= last.d) break;
        h[i] = h[c];
        i = c;
    }
    if (*n > 0) h[i] = last;
    return top;
}

static int free_at(const uint8_t *b, int w, int h, int x, int y) {
    return x >= 0 && y >= 0 && x < w && y < h && !b[y * w + x];
}

/* The legality of one step, written out from the rules in
 * doc/design.md, "The model". Returns its cost or -1. */
static double step_cost(const uint8_t *b, int w, int h, int eight, int x, int y, int dx, int dy) {
    if (dx < -1 || dx > 1 || dy < -1 || dy > 1 || (dx == 0 && dy == 0)) return -1;
    if (!free_at(b, w, h, x + dx, y + dy)) return -1;
    if (dx != 0 && dy != 0) {
        if (!eight) return -1;
        if (!free_at(b, w, h, x + dx, y) || !free_at(b, w, h, x, y + dy)) return -1;
        return SQRT2;
    }
    return 1.0;
}

void oracle_dijkstra(const uint8_t *blocked, int width, int height, int eight, int sx, int sy,
                     double *dist) {
    int n = width * height, size = 0;
    item *heap = malloc(sizeof(item) * (size_t)(n * 8 + 1));
    for (int i = 0; i < n; ++i) dist[i] = ORACLE_UNREACHABLE;
    if (!free_at(blocked, width, height, sx, sy)) {
        free(heap);
        return;
    }
    char *done = calloc((size_t)n, 1);
    dist[sy * width + sx] = 0.0;
    heap_push(heap, &size, (item){0.0, sy * width + sx});
    while (size > 0) {
        item it = heap_pop(heap, &size);
        if (done[it.cell]) continue;
        done[it.cell] = 1;
        int x = it.cell % width, y = it.cell / width;
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                double c = step_cost(blocked, width, height, eight, x, y, dx, dy);
                if (c < 0) continue;
                int v = (y + dy) * width + (x + dx);
                double nd = it.d + c;
                if (!done[v] && (dist[v] < 0 || nd < dist[v] - 1e-12)) {
                    dist[v] = nd;
                    heap_push(heap, &size, (item){nd, v});
                }
            }
    }
    free(done);
    free(heap);
}

const char *oracle_check_walk(const uint8_t *blocked, int width, int height, int eight, int sx,
                              int sy, int gx, int gy, const rsr_point *points, size_t n,
                              double cost) {
    if (n == 0 || !points) return "empty path";
    if (points[0].x != sx || points[0].y != sy) return "path does not begin at the start";
    if (points[n - 1].x != gx || points[n - 1].y != gy) return "path does not end at the goal";
    if (!free_at(blocked, width, height, sx, sy)) return "start cell is not free";
    double sum = 0.0;
    for (size_t i = 1; i < n; ++i) {
        double c = step_cost(blocked, width, height, eight, points[i - 1].x, points[i - 1].y,
                             points[i].x - points[i - 1].x, points[i].y - points[i - 1].y);
        if (c < 0) return "illegal step (not a neighbour, blocked, or corner cut)";
        sum += c;
    }
    if (fabs(sum - cost) > 1e-6) return "step costs do not sum to the reported cost";
    return NULL;
}

uint32_t oracle_next(oracle_rng *rng) {
    uint64_t x = rng->state;
    x ^= x >> 12;
    x ^= x << 25;
    x ^= x >> 27;
    rng->state = x;
    return (uint32_t)((x * 2685821657736338717ULL) >> 32);
}

int oracle_below(oracle_rng *rng, int n) {
    return n <= 1 ? 0 : (int)(oracle_next(rng) % (uint32_t)n);
}

static void set(uint8_t *b, int w, int h, int x, int y, uint8_t v) {
    if (x >= 0 && y >= 0 && x < w && y < h) b[y * w + x] = v;
}

void oracle_fill(oracle_rng *rng, int kind, int w, int h, uint8_t *b) {
    memset(b, 0, (size_t)(w * h));
    switch (kind) {
    case ORACLE_NOISE: {
        int density = oracle_below(rng, 60);
        for (int i = 0; i < w * h; ++i) b[i] = oracle_below(rng, 100) < density;
        break;
    }
    case ORACLE_ROOMS: {
        int room = 2 + oracle_below(rng, 4);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                if (x % (room + 1) == room || y % (room + 1) == room) b[y * w + x] = 1;
        /* doors: open random wall cells */
        for (int i = 0; i < (w * h) / 6 + 1; ++i)
            set(b, w, h, oracle_below(rng, w), oracle_below(rng, h), 0);
        break;
    }
    case ORACLE_DIAGONAL: {
        int lines = 1 + oracle_below(rng, 4);
        for (int l = 0; l < lines; ++l) {
            int x = oracle_below(rng, w), y = oracle_below(rng, h);
            int dx = oracle_below(rng, 2) ? 1 : -1, dy = oracle_below(rng, 2) ? 1 : -1;
            int len = 2 + oracle_below(rng, w + h);
            for (int k = 0; k < len; ++k, x += dx, y += dy)
                if (oracle_below(rng, 8) != 0) set(b, w, h, x, y, 1);
        }
        break;
    }
    case ORACLE_OPEN: {
        int blocks = oracle_below(rng, 3);
        for (int i = 0; i < blocks; ++i)
            set(b, w, h, oracle_below(rng, w), oracle_below(rng, h), 1);
        break;
    }
    case ORACLE_MAZE: {
        /* Odd lattice of walls, carved by a random walk: corridors 1 wide. */
        for (int i = 0; i < w * h; ++i) b[i] = 1;
        for (int y = 0; y < h; y += 2)
            for (int x = 0; x < w; x += 2) set(b, w, h, x, y, 0);
        for (int y = 0; y < h; y += 2)
            for (int x = 0; x < w; x += 2) {
                if (oracle_below(rng, 2)) set(b, w, h, x + 1, y, 0);
                else set(b, w, h, x, y + 1, 0);
                if (oracle_below(rng, 5) == 0) set(b, w, h, x + 1, y + 1, 0);
            }
        break;
    }
    }
}

rsr_map *oracle_random_map(oracle_rng *rng, int kind, int width, int height, int eight,
                           int preprocess, uint8_t *blocked) {
    oracle_fill(rng, kind, width, height, blocked);
    rsr_map *map = NULL;
    if (rsr_map_create(width, height, blocked, eight ? RSR_NEIGHBORHOOD_8 : RSR_NEIGHBORHOOD_4,
                       &map) != RSR_OK)
        return NULL;
    if (preprocess && rsr_preprocess(map) != RSR_OK) {
        rsr_map_destroy(map);
        return NULL;
    }
    return map;
}

rsr_status oracle_toggle_cells(oracle_rng *rng, rsr_map *map, int width, int height, int n,
                               uint8_t *blocked) {
    for (int u = 0; u < n; ++u) {
        const int c = oracle_below(rng, width * height);
        blocked[c] = !blocked[c];
        const rsr_status st = rsr_update_cell(map, c % width, c / width, blocked[c]);
        if (st != RSR_OK) return st;
    }
    return RSR_OK;
}

uint8_t *oracle_isolated_cells(int isolated, int *height, int *corridor) {
    const int w = ORACLE_ISOLATED_WIDTH, per_row = ORACLE_ISOLATED_PER_ROW;
    const int rows = (isolated + per_row - 1) / per_row;
    *height = 2 * rows + 2;
    *corridor = *height - 1;
    uint8_t *b = malloc((size_t)w * (size_t)*height);
    if (!b) return NULL;
    memset(b, 1, (size_t)w * (size_t)*height);
    for (int i = 0; i < isolated; ++i)
        b[(size_t)(2 * (i / per_row)) * (size_t)w + (size_t)(2 * (i % per_row))] = 0;
    for (int x = 0; x < w; ++x) b[(size_t)*corridor * (size_t)w + (size_t)x] = 0;
    return b;
}
