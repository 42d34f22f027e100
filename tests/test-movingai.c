/* SPDX-License-Identifier: MIT
 * Real maps, external answers: the published optimal lengths of Moving AI
 * scenario rows, answered by A* on the plain map and by RSR on a
 * preprocessed one (8-neighbourhood, the rule the optima use), every path
 * walked. The scenarios shipped in data/scen/ always run; the full sets in
 * $RSR_SHARED_DATA/movingai/ run sampled (every set, every map, rows spread
 * over the buckets) when that folder exists. A property test compares A*
 * and RSR on random queries over real maps in both neighbourhoods, where no
 * published answer exists. Exits 77 only when no data at all is found. */
#define _POSIX_C_SOURCE 200809L /* opendir, strdup */
#include <dirent.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "helpers.h"
#include "oracle.h"
#include "rsr.h"

/* Published lengths carry 2 to 8 decimals. */
#define OPTIMUM_TOLERANCE 5e-3

typedef struct scen_row {
    int bucket, sx, sy, gx, gy;
    double optimum;
} scen_row;

/* One scenario file and the map it names, resolved in maps_dir. */
typedef struct scen_file {
    char *path;
    char *map_path;
    scen_row *rows;
    size_t n;
} scen_file;

static char *join(const char *a, const char *b) {
    size_t n = strlen(a) + strlen(b) + 2;
    char *s = malloc(n);
    snprintf(s, n, "%s/%s", a, b);
    return s;
}

static int cmp_str(const void *a, const void *b) {
    return strcmp(*(char *const *)a, *(char *const *)b);
}

/* Sorted names in dir ending in suffix; NULL when dir cannot be opened. */
static char **list_dir(const char *dir, const char *suffix, size_t *n) {
    DIR *d = opendir(dir);
    *n = 0;
    if (!d) return NULL;
    size_t cap = 16;
    char **names = malloc(cap * sizeof *names);
    const size_t sl = strlen(suffix);
    for (struct dirent *e; (e = readdir(d));) {
        const size_t len = strlen(e->d_name);
        if (e->d_name[0] == '.' || len < sl || strcmp(e->d_name + len - sl, suffix) != 0) continue;
        if (*n == cap) names = realloc(names, (cap *= 2) * sizeof *names);
        names[(*n)++] = strdup(e->d_name);
    }
    closedir(d);
    qsort(names, *n, sizeof *names, cmp_str);
    return names;
}

static void free_list(char **names, size_t n) {
    for (size_t i = 0; i < n; ++i) free(names[i]);
    free(names);
}

/* Reads a .scen file; the map column is resolved by its file name in maps_dir. */
static void read_scen(const char *path, const char *maps_dir, scen_file *out) {
    FILE *f = fopen(path, "r");
    ck_assert_msg(f != NULL, "cannot open %s", path);
    memset(out, 0, sizeof *out);
    out->path = strdup(path);
    size_t cap = 256;
    out->rows = malloc(cap * sizeof *out->rows);
    char line[1024], map_name[512];
    int lineno = 0;
    while (fgets(line, sizeof line, f)) {
        ++lineno;
        if (strncmp(line, "version", 7) == 0 || line[strspn(line, " \t\r\n")] == '\0') continue;
        scen_row r;
        int w, h;
        const int got = sscanf(line, "%d %511s %d %d %d %d %d %d %lf", &r.bucket, map_name, &w, &h,
                               &r.sx, &r.sy, &r.gx, &r.gy, &r.optimum);
        ck_assert_msg(got == 9, "%s:%d: malformed scenario row", path, lineno);
        if (!out->map_path) {
            const char *base = strrchr(map_name, '/');
            out->map_path = join(maps_dir, base ? base + 1 : map_name);
        }
        if (out->n == cap) out->rows = realloc(out->rows, (cap *= 2) * sizeof *out->rows);
        out->rows[out->n++] = r;
    }
    fclose(f);
    ck_assert_msg(out->n > 0 && out->map_path, "%s has no rows", path);
}

static void free_scen(scen_file *s) {
    free(s->path);
    free(s->map_path);
    free(s->rows);
}

/* The map's cells as the oracle wants them. */
static uint8_t *cells_of(const rsr_map *map) {
    const int w = rsr_map_width(map), h = rsr_map_height(map);
    uint8_t *b = malloc((size_t)w * (size_t)h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            b[(size_t)y * (size_t)w + (size_t)x] = (uint8_t)rsr_map_is_blocked(map, x, y);
    return b;
}

typedef struct loaded {
    rsr_map *plain, *reduced;
    uint8_t *cells;
    int w, h;
} loaded;

static void load_both(const char *path, rsr_neighborhood nb, loaded *m) {
    ck_assert_msg(rsr_map_load(path, nb, &m->plain) == RSR_OK, "%s: %s", path, rsr_last_error());
    ck_assert_int_eq(rsr_map_copy(m->plain, &m->reduced), RSR_OK);
    ck_assert_msg(rsr_preprocess(m->reduced) == RSR_OK, "%s: %s", path, rsr_last_error());
    m->cells = cells_of(m->plain);
    m->w = rsr_map_width(m->plain);
    m->h = rsr_map_height(m->plain);
}

static void unload(loaded *m) {
    rsr_map_destroy(m->plain);
    rsr_map_destroy(m->reduced);
    free(m->cells);
}

/* One row, by A* and JPS on the plain map and RSR, JPS+ and JPS pruned on the preprocessed one. */
static void check_row(const loaded *m, rsr_path *path, const scen_file *s, size_t i) {
    const scen_row *r = &s->rows[i];
    const struct {
        const rsr_map *map;
        rsr_algorithm algorithm;
        const char *name;
    } runs[6] = {{m->plain, RSR_ALGORITHM_ASTAR, "A*"},
                 {m->reduced, RSR_ALGORITHM_RSR, "RSR"},
                 {m->plain, RSR_ALGORITHM_JPS, "JPS"},
                 {m->reduced, RSR_ALGORITHM_JPS_PLUS, "JPS+"},
                 {m->reduced, RSR_ALGORITHM_JPS_PRUNED, "JPS pruned"},
                 {m->reduced, RSR_ALGORITHM_JPS_LANDMARKS, "JPS with landmarks"}};
    /* Some dao files list start/goal pairs in different components with
     * length 0 (173 rows, all bucket 0): the answer there is "no path". */
    const int unreachable = r->optimum == 0 && (r->sx != r->gx || r->sy != r->gy);
    for (int k = 0; k < 5; ++k) {
        rsr_status st =
            rsr_find_path_with(runs[k].map, r->sx, r->sy, r->gx, r->gy, runs[k].algorithm, path);
        if (unreachable) {
            ck_assert_msg(st == RSR_ERR_NO_PATH,
                          "%s row %zu (%d,%d)->(%d,%d) %s: status %d for a "
                          "row published as unreachable",
                          s->path, i + 1, r->sx, r->sy, r->gx, r->gy, runs[k].name, st);
            continue;
        }
        ck_assert_msg(st == RSR_OK, "%s row %zu (%d,%d)->(%d,%d) %s: %s", s->path, i + 1, r->sx,
                      r->sy, r->gx, r->gy, runs[k].name, rsr_last_error());
        const double cost = rsr_path_cost(path);
        ck_assert_msg(fabs(cost - r->optimum) <= OPTIMUM_TOLERANCE,
                      "%s row %zu (%d,%d)->(%d,%d) %s: cost %.6f, published optimum %.6f", s->path,
                      i + 1, r->sx, r->sy, r->gx, r->gy, runs[k].name, cost, r->optimum);
        const char *fault = oracle_check_walk(m->cells, m->w, m->h, 1, r->sx, r->sy, r->gx, r->gy,
                                              rsr_path_points(path), rsr_path_size(path), cost);
        ck_assert_msg(fault == NULL, "%s row %zu %s: %s", s->path, i + 1, runs[k].name, fault);
    }
}

/* Checks `per_map` rows spread evenly over the file (rows are sorted by
 * bucket, so this covers short and long queries alike); `shift` varies
 * which rows between maps. Returns the rows checked. */
static size_t check_scen_file(const char *scen_path, const char *maps_dir, size_t per_map,
                              size_t shift) {
    scen_file s;
    read_scen(scen_path, maps_dir, &s);
    loaded m;
    load_both(s.map_path, RSR_NEIGHBORHOOD_8, &m);
    rsr_path *path = must_create_path();
    if (per_map > s.n) per_map = s.n;
    const size_t stride = s.n / per_map;
    for (size_t k = 0; k < per_map; ++k) check_row(&m, path, &s, k * stride + shift % stride);
    rsr_path_destroy(path);
    unload(&m);
    free_scen(&s);
    return per_map;
}

/* Random queries between free cells: A* and JPS on the plain map and RSR on
 * the preprocessed one agree on reachability and cost. */
static void check_random_queries(const char *map_path, rsr_neighborhood nb, int queries,
                                 uint64_t seed) {
    loaded m;
    load_both(map_path, nb, &m);
    oracle_rng rng = {seed};
    rsr_path *a = must_create_path(), *b = must_create_path();
    for (int q = 0, tries = 0; q < queries && tries < 100 * queries; ++tries) {
        const int s = oracle_below(&rng, m.w * m.h), g = oracle_below(&rng, m.w * m.h);
        if (m.cells[s] || m.cells[g]) continue;
        ++q;
        const int sx = s % m.w, sy = s / m.w, gx = g % m.w, gy = g / m.w;
        rsr_status sa = rsr_find_path_with(m.plain, sx, sy, gx, gy, RSR_ALGORITHM_ASTAR, a);
        rsr_status sb = rsr_find_path_with(m.reduced, sx, sy, gx, gy, RSR_ALGORITHM_RSR, b);
        ck_assert_msg(sa == sb, "%s %d-conn (%d,%d)->(%d,%d): A* status %d, RSR status %d",
                      map_path, (int)nb, sx, sy, gx, gy, sa, sb);
        if (sa != RSR_OK) continue;
        ck_assert_msg(fabs(rsr_path_cost(a) - rsr_path_cost(b)) < 1e-6,
                      "%s %d-conn (%d,%d)->(%d,%d): A* %.6f, RSR %.6f", map_path, (int)nb, sx, sy,
                      gx, gy, rsr_path_cost(a), rsr_path_cost(b));
        const char *fault =
            oracle_check_walk(m.cells, m.w, m.h, nb == RSR_NEIGHBORHOOD_8, sx, sy, gx, gy,
                              rsr_path_points(b), rsr_path_size(b), rsr_path_cost(b));
        ck_assert_msg(fault == NULL, "%s %d-conn (%d,%d)->(%d,%d) RSR: %s", map_path, (int)nb, sx,
                      sy, gx, gy, fault);
        /* JPS on the plain map, in the same neighbourhood. */
        ck_assert_int_eq(rsr_find_path_with(m.plain, sx, sy, gx, gy, RSR_ALGORITHM_JPS, b), RSR_OK);
        ck_assert_msg(fabs(rsr_path_cost(a) - rsr_path_cost(b)) < 1e-6,
                      "%s %d-conn (%d,%d)->(%d,%d): A* %.6f, JPS %.6f", map_path, (int)nb, sx, sy,
                      gx, gy, rsr_path_cost(a), rsr_path_cost(b));
        fault = oracle_check_walk(m.cells, m.w, m.h, nb == RSR_NEIGHBORHOOD_8, sx, sy, gx, gy,
                                  rsr_path_points(b), rsr_path_size(b), rsr_path_cost(b));
        ck_assert_msg(fault == NULL, "%s %d-conn (%d,%d)->(%d,%d) JPS: %s", map_path, (int)nb, sx,
                      sy, gx, gy, fault);
    }
    rsr_path_destroy(a);
    rsr_path_destroy(b);
    unload(&m);
}

/* What the suite found, set up before the tests run (forked tests inherit it). */
static char *shipped_dir;  /* <source>/data, or NULL */
static char *movingai_dir; /* $RSR_SHARED_DATA/movingai, or NULL */
static char **sets;        /* set names under movingai_dir */
static size_t nsets;

/* Shipped scenarios: every row at full scale (they are small). */
START_TEST(shipped_scenarios) {
    char *scen_dir = join(shipped_dir, "scen"), *maps_dir = join(shipped_dir, "maps");
    size_t n;
    char **files = list_dir(scen_dir, ".scen", &n);
    ck_assert_msg(files && n > 0, "no scenarios in %s", scen_dir);
    size_t rows = 0;
    for (size_t i = 0; i < n; ++i) {
        char *p = join(scen_dir, files[i]);
        rows += check_scen_file(p, maps_dir, scaled_count(1000, 1), 0);
        free(p);
    }
    printf("shipped: %zu rows of %zu scenario files matched their optima\n", rows, n);
    free_list(files, n);
    free(scen_dir);
    free(maps_dir);
}
END_TEST

START_TEST(shipped_random_queries) {
    char *maps_dir = join(shipped_dir, "maps");
    size_t n;
    char **files = list_dir(maps_dir, ".map", &n);
    ck_assert_msg(files && n > 0, "no maps in %s", maps_dir);
    for (size_t i = 0; i < n; ++i) {
        char *p = join(maps_dir, files[i]);
        check_random_queries(p, RSR_NEIGHBORHOOD_8, (int)scaled_count(60, 1), 1 + i);
        check_random_queries(p, RSR_NEIGHBORHOOD_4, (int)scaled_count(60, 1), 101 + i);
        free(p);
    }
    free_list(files, n);
    free(maps_dir);
}
END_TEST

/* Loop index: one Moving AI set. Every map at full scale (one in 1/scale
 * otherwise), a few rows of each. */
START_TEST(published_optima) {
    char *set_dir = join(movingai_dir, sets[_i]);
    char *scen_dir = join(set_dir, "scen"), *maps_dir = join(set_dir, "maps");
    size_t n;
    char **files = list_dir(scen_dir, ".scen", &n);
    ck_assert_msg(files && n > 0, "no scenarios in %s", scen_dir);
    const size_t map_stride = (size_t)(1.0 / (test_scale() < 1 ? test_scale() : 1.0));
    size_t rows = 0, maps = 0;
    for (size_t i = 0; i < n; i += map_stride) {
        char *p = join(scen_dir, files[i]);
        rows += check_scen_file(p, maps_dir, scaled_count(6, 1), i);
        ++maps;
        free(p);
    }
    printf("%s: %zu rows on %zu of %zu maps matched their published optima\n", sets[_i], rows, maps,
           n);
    free_list(files, n);
    free(scen_dir);
    free(maps_dir);
    free(set_dir);
}
END_TEST

/* The sets checked row by row in full ("full sets", its own meson test):
 * rooms and bg512. Every row at full scale (every 1/scale-th below), RSR
 * on the preprocessed map against the published optimum, every path
 * walked. A* is left out here: it would take ten times as long, and the
 * sampled case above already checks it on the same files. */
static const char *const full_sets[] = {"rooms", "bg512"};

START_TEST(full_set_optima) {
    char *set_dir = join(movingai_dir, full_sets[_i]);
    char *scen_dir = join(set_dir, "scen"), *maps_dir = join(set_dir, "maps");
    size_t n;
    char **files = list_dir(scen_dir, ".scen", &n);
    if (!files || n == 0) {
        printf("%s: no scenarios in %s, skipped\n", full_sets[_i], scen_dir);
        free(scen_dir);
        free(maps_dir);
        free(set_dir);
        return;
    }
    const size_t row_stride = test_scale() < 1 ? (size_t)(1.0 / test_scale()) : 1;
    rsr_path *path = must_create_path();
    size_t rows = 0;
    for (size_t f = 0; f < n; ++f) {
        char *p = join(scen_dir, files[f]);
        scen_file sc;
        read_scen(p, maps_dir, &sc);
        rsr_map *map;
        RSR_REQUIRE(rsr_map_load(sc.map_path, RSR_NEIGHBORHOOD_8, &map) == RSR_OK, "%s: %s",
                    sc.map_path, rsr_last_error());
        RSR_REQUIRE(rsr_preprocess(map) == RSR_OK, "%s: %s", sc.map_path, rsr_last_error());
        uint8_t *cells = cells_of(map);
        const int w = rsr_map_width(map), h = rsr_map_height(map);
        for (size_t i = f % row_stride; i < sc.n; i += row_stride, ++rows) {
            const scen_row *r = &sc.rows[i];
            const rsr_status st =
                rsr_find_path_with(map, r->sx, r->sy, r->gx, r->gy, RSR_ALGORITHM_RSR, path);
            RSR_REQUIRE(st == RSR_OK, "%s row %zu: %s", p, i + 1, rsr_last_error());
            const double cost = rsr_path_cost(path);
            RSR_REQUIRE(fabs(cost - r->optimum) <= OPTIMUM_TOLERANCE,
                        "%s row %zu (%d,%d)->(%d,%d): RSR cost %.6f, published optimum %.6f", p,
                        i + 1, r->sx, r->sy, r->gx, r->gy, cost, r->optimum);
            const char *fault = oracle_check_walk(cells, w, h, 1, r->sx, r->sy, r->gx, r->gy,
                                                  rsr_path_points(path), rsr_path_size(path), cost);
            RSR_REQUIRE(fault == NULL, "%s row %zu: %s", p, i + 1, fault);
        }
        free(cells);
        rsr_map_destroy(map);
        free_scen(&sc);
        free(p);
    }
    printf("%s: %zu rows (one in %zu) matched their published optima with RSR\n", full_sets[_i],
           rows, row_stride);
    rsr_path_destroy(path);
    free_list(files, n);
    free(scen_dir);
    free(maps_dir);
    free(set_dir);
}
END_TEST

/* Loop index: one Moving AI set; random queries on a few of its maps. */
START_TEST(set_random_queries) {
    char *maps_dir = join(movingai_dir, sets[_i]);
    char *dir = join(maps_dir, "maps");
    size_t n;
    char **files = list_dir(dir, ".map", &n);
    ck_assert_msg(files && n > 0, "no maps in %s", dir);
    for (size_t i = 0; i < n; i += n / 3 + 1) {
        char *p = join(dir, files[i]);
        check_random_queries(p, RSR_NEIGHBORHOOD_8, (int)scaled_count(15, 1), 7 * i + 1);
        check_random_queries(p, RSR_NEIGHBORHOOD_4, (int)scaled_count(15, 1), 7 * i + 2);
        free(p);
    }
    free_list(files, n);
    free(dir);
    free(maps_dir);
}
END_TEST

static int is_dir(const char *path) {
    DIR *d = opendir(path);
    if (d) closedir(d);
    return d != NULL;
}

static void find_data(void) {
    const char *root = getenv("RSR_SOURCE_ROOT");
    char *data = join(root ? root : ".", "data");
    if (is_dir(data)) shipped_dir = data;
    else free(data);
    const char *shared = getenv("RSR_SHARED_DATA");
    if (shared && *shared) {
        char *dir = join(shared, "movingai");
        size_t n;
        DIR *d = opendir(dir);
        if (d) {
            closedir(d);
            sets = list_dir(dir, "", &n);
            nsets = n;
            movingai_dir = dir;
        } else {
            free(dir);
        }
    }
}

static Suite *movingai_suite(void) {
    find_data();
    if (!shipped_dir && !movingai_dir) {
        printf("no map data: neither RSR_SOURCE_ROOT/data nor RSR_SHARED_DATA/movingai exists; "
               "skipping\n");
        exit(77);
    }
    Suite *s = suite_create("movingai");
    /* RSR_MOVINGAI_FULL=1: only the full sets (a meson test of their own,
     * so that it runs beside the sampled cases). */
    const int full_only = getenv("RSR_MOVINGAI_FULL") && atoi(getenv("RSR_MOVINGAI_FULL"));
    if (full_only) {
        if (!movingai_dir) {
            printf("no Moving AI data: skipping the full rooms and bg512 sets\n");
            exit(77);
        }
        TCase *full = tcase_create("full sets");
        tcase_set_timeout(full, 900);
        tcase_add_loop_test(full, full_set_optima, 0,
                            (int)(sizeof full_sets / sizeof full_sets[0]));
        suite_add_tcase(s, full);
        return s;
    }
    if (shipped_dir) {
        TCase *tc = tcase_create("shipped");
        tcase_set_timeout(tc, 300);
        tcase_add_test(tc, shipped_scenarios);
        tcase_add_test(tc, shipped_random_queries);
        suite_add_tcase(s, tc);
    } else {
        printf("no data/ folder under RSR_SOURCE_ROOT: skipping the shipped scenarios\n");
    }
    if (movingai_dir) {
        TCase *tc = tcase_create("shared");
        tcase_set_timeout(tc, 300);
        tcase_add_loop_test(tc, published_optima, 0, (int)nsets);
        tcase_add_loop_test(tc, set_random_queries, 0, (int)nsets);
        suite_add_tcase(s, tc);
    } else {
        printf("RSR_SHARED_DATA=%s has no movingai/ folder: skipping the published optima of the "
               "Moving AI sets\n",
               getenv("RSR_SHARED_DATA") ? getenv("RSR_SHARED_DATA") : "(unset)");
    }
    fflush(stdout);
    return s;
}

RSR_CHECK_MAIN(movingai_suite)
