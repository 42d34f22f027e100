/* SPDX-License-Identifier: MIT
 * Maps: create, parse, load, copy, destroy and the accessors, with every
 * error path. A failed call leaves *out NULL; a parse error names its line. */
#define _POSIX_C_SOURCE 200809L /* mkstemp, strdup */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "helpers.h"
#include "rsr.h"

/* A non-NULL value no function may leave behind on failure. */
#define POISON ((rsr_map *)(uintptr_t)0x1)

static rsr_map *parse_ok(const char *text, rsr_neighborhood nb) {
    rsr_map *map = POISON;
    rsr_status st = rsr_map_parse(text, strlen(text), nb, &map);
    ck_assert_msg(st == RSR_OK, "parse failed: %s (%s)\n%s", rsr_status_string(st),
                  rsr_last_error(), text);
    ck_assert_ptr_nonnull(map);
    ck_assert_ptr_ne(map, POISON);
    return map;
}

/* Parses text that must fail with RSR_ERR_PARSE and a detail containing
 * every one of the NULL-terminated fragments. */
static void expect_parse_error_len(const char *text, size_t length, const char *const *fragments) {
    rsr_map *map = POISON;
    rsr_status st = rsr_map_parse(text, length, RSR_NEIGHBORHOOD_8, &map);
    ck_assert_msg(st == RSR_ERR_PARSE, "status %d (%s), expected RSR_ERR_PARSE for:\n%.200s", st,
                  rsr_status_string(st), text);
    ck_assert_ptr_null(map);
    const char *e = rsr_last_error();
    for (const char *const *f = fragments; *f; ++f)
        ck_assert_msg(strstr(e, *f) != NULL, "detail \"%s\" lacks \"%s\" for:\n%.200s", e, *f,
                      text);
}

#define expect_parse_error(text, ...)                                                              \
    do {                                                                                           \
        const char *const frags_[] = {__VA_ARGS__, NULL};                                          \
        expect_parse_error_len((text), strlen(text), frags_);                                      \
    } while (0)

/* A header for a map of the given size, rows to be appended. */
static char *header(int width, int height) {
    char *s = malloc(128);
    snprintf(s, 128, "type octile\nheight %d\nwidth %d\nmap\n", height, width);
    return s;
}

/* Header plus `rows` rows of `width` dots, row `odd` (0-based, or -1) having
 * `odd_len` cells instead. */
static char *map_text(int width, int height, int rows, int odd, int odd_len) {
    size_t cap = 128 + (size_t)rows * ((size_t)(width > odd_len ? width : odd_len) + 2);
    char *s = malloc(cap);
    char *h = header(width, height);
    strcpy(s, h);
    free(h);
    size_t n = strlen(s);
    for (int r = 0; r < rows; ++r) {
        int len = r == odd ? odd_len : width;
        memset(s + n, '.', (size_t)len);
        n += (size_t)len;
        s[n++] = '\n';
    }
    s[n] = '\0';
    return s;
}

START_TEST(create_basic) {
    const uint8_t b[6] = {0, 1, 0, 0, 7, 0}; /* any nonzero byte is blocked */
    rsr_map *map = POISON;
    ck_assert_int_eq(rsr_map_create(3, 2, b, RSR_NEIGHBORHOOD_4, &map), RSR_OK);
    ck_assert_int_eq(rsr_map_width(map), 3);
    ck_assert_int_eq(rsr_map_height(map), 2);
    ck_assert_int_eq(rsr_map_neighborhood(map), RSR_NEIGHBORHOOD_4);
    for (int i = 0; i < 6; ++i) ck_assert_int_eq(rsr_map_is_blocked(map, i % 3, i / 3), b[i] != 0);
    ck_assert_int_eq(rsr_map_is_preprocessed(map), 0);
    const uint64_t free_cells = must_get_stat(map, RSR_MAP_STAT_FREE_CELLS);
    ck_assert_uint_eq(free_cells, 4);
    rsr_map_destroy(map);

    ck_assert_int_eq(rsr_map_create(4, 5, NULL, RSR_NEIGHBORHOOD_8, &map), RSR_OK);
    ck_assert_int_eq(rsr_map_neighborhood(map), RSR_NEIGHBORHOOD_8);
    for (int y = 0; y < 5; ++y)
        for (int x = 0; x < 4; ++x) ck_assert_int_eq(rsr_map_is_blocked(map, x, y), 0);
    rsr_map_destroy(map);
}
END_TEST

START_TEST(create_copies_the_bytes) {
    uint8_t b[4] = {0, 0, 0, 0};
    rsr_map *map = NULL;
    ck_assert_int_eq(rsr_map_create(2, 2, b, RSR_NEIGHBORHOOD_8, &map), RSR_OK);
    b[0] = 1;
    ck_assert_int_eq(rsr_map_is_blocked(map, 0, 0), 0);
    rsr_map_destroy(map);
}
END_TEST

START_TEST(create_errors) {
    ck_assert_int_eq(rsr_map_create(2, 2, NULL, RSR_NEIGHBORHOOD_8, NULL),
                     RSR_ERR_INVALID_ARGUMENT);
    const int nbs[] = {0, 1, 3, 5, 9, -4, 100};
    for (size_t i = 0; i < sizeof nbs / sizeof nbs[0]; ++i) {
        rsr_map *map = POISON;
        ck_assert_int_eq(rsr_map_create(2, 2, NULL, (rsr_neighborhood)nbs[i], &map),
                         RSR_ERR_INVALID_ARGUMENT);
        ck_assert_ptr_null(map);
    }
    /* Absurd sizes fail before any allocation: with blocked NULL nothing
     * would stop a 16 GiB grid but the check itself. */
    const int32_t sizes[][2] = {
        {0, 1},         {1, 0},         {0, 0},        {-1, 5},    {5, -1},
        {INT32_MIN, 1}, {1, INT32_MIN}, {65537, 1},    {1, 65537}, {INT32_MAX, INT32_MAX},
        {65536, 65536}, {16385, 16384}, {65536, 4097},
    };
    for (size_t i = 0; i < sizeof sizes / sizeof sizes[0]; ++i) {
        rsr_map *map = POISON;
        rsr_status st = rsr_map_create(sizes[i][0], sizes[i][1], NULL, RSR_NEIGHBORHOOD_8, &map);
        ck_assert_msg(st == RSR_ERR_INVALID_ARGUMENT, "%dx%d: status %d", sizes[i][0], sizes[i][1],
                      st);
        ck_assert_ptr_null(map);
        ck_assert_msg(strlen(rsr_last_error()) > 0, "%dx%d: no detail", sizes[i][0], sizes[i][1]);
    }
}
END_TEST

START_TEST(create_largest_sides) {
    rsr_map *map = NULL;
    ck_assert_int_eq(rsr_map_create(RSR_MAX_SIDE, 1, NULL, RSR_NEIGHBORHOOD_8, &map), RSR_OK);
    ck_assert_int_eq(rsr_map_width(map), RSR_MAX_SIDE);
    ck_assert_int_eq(rsr_map_is_blocked(map, RSR_MAX_SIDE - 1, 0), 0);
    ck_assert_int_eq(rsr_map_is_blocked(map, RSR_MAX_SIDE, 0), 1);
    rsr_map_destroy(map);
    ck_assert_int_eq(rsr_map_create(1, RSR_MAX_SIDE, NULL, RSR_NEIGHBORHOOD_4, &map), RSR_OK);
    ck_assert_int_eq(rsr_map_height(map), RSR_MAX_SIDE);
    rsr_map_destroy(map);
}
END_TEST

START_TEST(accessors_on_null_and_outside) {
    ck_assert_int_eq(rsr_map_width(NULL), 0);
    ck_assert_int_eq(rsr_map_height(NULL), 0);
    ck_assert_int_eq(rsr_map_neighborhood(NULL), RSR_NEIGHBORHOOD_8);
    ck_assert_int_eq(rsr_map_is_blocked(NULL, 0, 0), 1);
    ck_assert_int_eq(rsr_map_is_preprocessed(NULL), 0);
    rsr_map_destroy(NULL);

    rsr_map *map = NULL;
    ck_assert_int_eq(rsr_map_create(3, 2, NULL, RSR_NEIGHBORHOOD_8, &map), RSR_OK);
    const int32_t outside[][2] = {{-1, 0}, {0, -1},        {3, 0},         {0, 2},
                                  {3, 2},  {INT32_MIN, 0}, {0, INT32_MAX}, {INT32_MAX, INT32_MIN}};
    for (size_t i = 0; i < sizeof outside / sizeof outside[0]; ++i)
        ck_assert_int_eq(rsr_map_is_blocked(map, outside[i][0], outside[i][1]), 1);
    rsr_map_destroy(map);
}
END_TEST

START_TEST(parse_every_terrain) {
    const char *text = "type octile\nheight 2\nwidth 4\nmap\n.GS@\nOTW.\n";
    const int want[8] = {0, 0, 0, 1, 1, 1, 1, 0};
    rsr_map *map = parse_ok(text, RSR_NEIGHBORHOOD_8);
    ck_assert_int_eq(rsr_map_width(map), 4);
    ck_assert_int_eq(rsr_map_height(map), 2);
    for (int i = 0; i < 8; ++i) ck_assert_int_eq(rsr_map_is_blocked(map, i % 4, i / 4), want[i]);
    rsr_map_destroy(map);
}
END_TEST

START_TEST(parse_line_ends_and_layout) {
    const char *accepted[] = {
        "type octile\r\nheight 2\r\nwidth 3\r\nmap\r\n.@.\r\n...\r\n", /* CRLF */
        "type octile\nheight 2\nwidth 3\nmap\n.@.\n...",               /* no final newline */
        "type octile\nheight 2\nwidth 3\nmap\n.@.\n...\n\n\n",         /* trailing blank lines */
        "type octile\r\nheight 2\nwidth 3\r\nmap\n.@.\r\n...",         /* mixed */
        "width 3\nheight 2\ntype octile\nmap\n.@.\n...\n",             /* header in any order */
        "\ntype octile\n\nheight 2\nwidth   3  \nmap\n.@.\n...\n",     /* blank lines, spaces */
        "type\toctile\nheight\t2\nwidth\t3\nmap\n.@.\n...\n",          /* tabs */
    };
    for (size_t i = 0; i < sizeof accepted / sizeof accepted[0]; ++i) {
        rsr_map *map = parse_ok(accepted[i], RSR_NEIGHBORHOOD_4);
        ck_assert_int_eq(rsr_map_width(map), 3);
        ck_assert_int_eq(rsr_map_height(map), 2);
        ck_assert_int_eq(rsr_map_is_blocked(map, 1, 0), 1);
        ck_assert_int_eq(rsr_map_is_blocked(map, 0, 0), 0);
        ck_assert_int_eq(rsr_map_is_blocked(map, 1, 1), 0);
        ck_assert_int_eq(rsr_map_neighborhood(map), RSR_NEIGHBORHOOD_4);
        rsr_map_destroy(map);
    }
}
END_TEST

START_TEST(parse_honours_length) {
    /* The text need not be NUL-terminated: bytes past length are not read. */
    const char full[] = "type octile\nheight 1\nwidth 2\nmap\n..GARBAGE";
    size_t len = strlen("type octile\nheight 1\nwidth 2\nmap\n..");
    char *copy = malloc(len);
    memcpy(copy, full, len);
    rsr_map *map = NULL;
    ck_assert_int_eq(rsr_map_parse(copy, len, RSR_NEIGHBORHOOD_8, &map), RSR_OK);
    ck_assert_int_eq(rsr_map_width(map), 2);
    rsr_map_destroy(map);
    /* One byte short of the last row. */
    const char *const frags[] = {"line 5", NULL};
    expect_parse_error_len(copy, len - 1, frags);
    free(copy);
}
END_TEST

START_TEST(parse_argument_errors) {
    const char *text = "type octile\nheight 1\nwidth 1\nmap\n.\n";
    rsr_map *map = POISON;
    ck_assert_int_eq(rsr_map_parse(text, strlen(text), RSR_NEIGHBORHOOD_8, NULL),
                     RSR_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(rsr_map_parse(NULL, 10, RSR_NEIGHBORHOOD_8, &map), RSR_ERR_INVALID_ARGUMENT);
    ck_assert_ptr_null(map);
    map = POISON;
    ck_assert_int_eq(rsr_map_parse(text, strlen(text), (rsr_neighborhood)6, &map),
                     RSR_ERR_INVALID_ARGUMENT);
    ck_assert_ptr_null(map);
    map = POISON;
    ck_assert_int_eq(rsr_map_parse(text, 0, RSR_NEIGHBORHOOD_8, &map), RSR_ERR_PARSE);
    ck_assert_ptr_null(map);
    map = POISON;
    ck_assert_int_eq(rsr_map_parse("", 0, RSR_NEIGHBORHOOD_8, &map), RSR_ERR_PARSE);
    ck_assert_ptr_null(map);
}
END_TEST

START_TEST(parse_header_errors) {
    expect_parse_error("height 2\nwidth 2\nmap\n..\n..\n", "line 3", "type");
    expect_parse_error("type octile\nwidth 2\nmap\n..\n..\n", "line 3", "height");
    expect_parse_error("type octile\nheight 2\nmap\n..\n..\n", "line 3", "width");
    expect_parse_error("type octile\nheight 2\nwidth 2\n", "line 4", "map");
    expect_parse_error("type octile\nheight 2\nwidth 2\n..\n..\n", "line 4");
    expect_parse_error("type octile\nheight 2\nwidth 2\nmap extra\n..\n..\n", "line 4");
    expect_parse_error("type\nheight 2\nwidth 2\nmap\n..\n..\n", "line 1", "type");
    expect_parse_error("type octile\nheight two\nwidth 2\nmap\n..\n..\n", "line 2", "height");
    expect_parse_error("type octile\nheight 2\nwidth\nmap\n..\n..\n", "line 3", "width");
    expect_parse_error("type octile\nheight 2\nwidth 2x\nmap\n..\n..\n", "line 3", "width");
    expect_parse_error("type octile\nheight 0\nwidth 2\nmap\n", "line 2", "positive");
    expect_parse_error("type octile\nheight 2\nwidth -3\nmap\n", "line 3", "positive");
    expect_parse_error("type octile\nheight 65537\nwidth 2\nmap\n", "line 2", "65537");
    expect_parse_error("type octile\nheight 2\nwidth 99999999999999999999\nmap\n", "line 3");
    expect_parse_error("type octile\nheight 65536\nwidth 65536\nmap\n", "line 4", "65536x65536");
    /* A plausible header on a text far too short is refused before allocating. */
    expect_parse_error("type octile\nheight 16000\nwidth 16000\nmap\n....\n", "line 5");
    expect_parse_error("type octile\nheight 2\nwidth 2\ncolour red\nmap\n..\n..\n", "line 4",
                       "colour");
}
END_TEST

START_TEST(parse_row_errors) {
    /* Rows start on line 5 and the third is short: the error names line 7. */
    char *t = map_text(512, 4, 4, 2, 511);
    expect_parse_error(t, "line 7: row has 511 cells, expected 512");
    free(t);
    t = map_text(512, 4, 4, 0, 513);
    expect_parse_error(t, "line 5: row has 513 cells, expected 512");
    free(t);
    t = map_text(3, 3, 3, 2, 0);
    expect_parse_error(t, "line 7: row has 0 cells, expected 3");
    free(t);
    /* Too few rows, on a tall narrow map (enough bytes for the size check). */
    t = map_text(2, 6, 5, -1, 0);
    expect_parse_error(t, "line 10", "5 rows", "expected 6");
    free(t);
    /* Too few rows on a square map: too short a text. */
    t = map_text(4, 4, 3, -1, 0);
    expect_parse_error(t, "line 5");
    free(t);
    /* Too many rows. */
    t = map_text(3, 2, 3, -1, 0);
    expect_parse_error(t, "line 7");
    free(t);
    expect_parse_error("type octile\nheight 1\nwidth 2\nmap\n..\n\n..\n", "line 7");
}
END_TEST

START_TEST(parse_bad_characters) {
    expect_parse_error("type octile\nheight 2\nwidth 3\nmap\n...\n..x\n", "line 6", "column 3",
                       "'x'");
    expect_parse_error("type octile\nheight 2\nwidth 3\nmap\n. .\n...\n", "line 5", "column 2");
    expect_parse_error("type octile\nheight 2\nwidth 3\nmap\n...\n\t..\n", "line 6", "column 1");
    expect_parse_error("type octile\nheight 1\nwidth 3\nmap\n.g.\n", "line 5", "'g'");
    expect_parse_error("type octile\nheight 1\nwidth 3\nmap\n..\r.\n", "line 5: row has 4 cells");
    expect_parse_error("type octile\nheight 1\nwidth 3\nmap\n..\xff\n", "line 5", "0xff");
    /* A NUL byte inside the declared length is a bad character, not an end. */
    const char nul[] = "type octile\nheight 1\nwidth 3\nmap\n.\0.\n";
    const char *const frags[] = {"line 5", "column 2", "0x00", NULL};
    expect_parse_error_len(nul, sizeof nul - 1, frags);
}
END_TEST

static char *write_temp(const char *text) {
    char *path = strdup("/tmp/rsr-test-map-XXXXXX");
    int fd = mkstemp(path);
    ck_assert_int_ge(fd, 0);
    size_t len = strlen(text);
    ck_assert_int_eq(write(fd, text, len), (ssize_t)len);
    close(fd);
    return path;
}

START_TEST(load_file) {
    char *path = write_temp("type octile\r\nheight 2\r\nwidth 2\r\nmap\r\n.@\r\nT.\r\n");
    rsr_map *map = POISON;
    ck_assert_int_eq(rsr_map_load(path, RSR_NEIGHBORHOOD_4, &map), RSR_OK);
    ck_assert_int_eq(rsr_map_width(map), 2);
    ck_assert_int_eq(rsr_map_is_blocked(map, 1, 0), 1);
    ck_assert_int_eq(rsr_map_is_blocked(map, 0, 1), 1);
    ck_assert_int_eq(rsr_map_is_blocked(map, 1, 1), 0);
    ck_assert_int_eq(rsr_map_neighborhood(map), RSR_NEIGHBORHOOD_4);
    rsr_map_destroy(map);
    unlink(path);
    free(path);
}
END_TEST

START_TEST(load_errors) {
    rsr_map *map = POISON;
    ck_assert_int_eq(rsr_map_load("/nonexistent/x.map", RSR_NEIGHBORHOOD_8, &map), RSR_ERR_IO);
    ck_assert_ptr_null(map);
    ck_assert_ptr_nonnull(strstr(rsr_last_error(), "/nonexistent/x.map"));
    map = POISON;
    ck_assert_int_eq(rsr_map_load("/tmp", RSR_NEIGHBORHOOD_8, &map), RSR_ERR_IO); /* a directory */
    ck_assert_ptr_null(map);
    map = POISON;
    ck_assert_int_eq(rsr_map_load(NULL, RSR_NEIGHBORHOOD_8, &map), RSR_ERR_INVALID_ARGUMENT);
    ck_assert_ptr_null(map);
    ck_assert_int_eq(rsr_map_load("/nonexistent/x.map", RSR_NEIGHBORHOOD_8, NULL),
                     RSR_ERR_INVALID_ARGUMENT);

    char *path = write_temp("type octile\nheight 2\nwidth 2\nmap\n..\n.?\n");
    map = POISON;
    ck_assert_int_eq(rsr_map_load(path, (rsr_neighborhood)0, &map), RSR_ERR_INVALID_ARGUMENT);
    ck_assert_ptr_null(map);
    map = POISON;
    ck_assert_int_eq(rsr_map_load(path, RSR_NEIGHBORHOOD_8, &map), RSR_ERR_PARSE);
    ck_assert_ptr_null(map);
    const char *e = rsr_last_error();
    ck_assert_msg(strstr(e, path) && strstr(e, "line 6"), "detail \"%s\" lacks file or line", e);
    unlink(path);
    free(path);
}
END_TEST

START_TEST(copy_is_independent) {
    const uint8_t b[12] = {0, 0, 0, 0, 0, 1, 1, 0, 0, 0, 0, 0};
    rsr_map *map = NULL, *copy = POISON;
    ck_assert_int_eq(rsr_map_create(4, 3, b, RSR_NEIGHBORHOOD_4, &map), RSR_OK);
    ck_assert_int_eq(rsr_map_set_option(map, RSR_OPTION_ONLINE_PRUNING, 0), RSR_OK);
    ck_assert_int_eq(rsr_preprocess(map), RSR_OK);
    ck_assert_int_eq(rsr_map_copy(map, &copy), RSR_OK);
    ck_assert_ptr_ne(copy, map);
    ck_assert_int_eq(rsr_map_width(copy), 4);
    ck_assert_int_eq(rsr_map_height(copy), 3);
    ck_assert_int_eq(rsr_map_neighborhood(copy), RSR_NEIGHBORHOOD_4);
    ck_assert_int_eq(rsr_map_is_preprocessed(copy), 1);
    int v = -1;
    ck_assert_int_eq(rsr_map_get_option(copy, RSR_OPTION_ONLINE_PRUNING, &v), RSR_OK);
    ck_assert_int_eq(v, 0);
    for (int i = 0; i < 12; ++i) ck_assert_int_eq(rsr_map_is_blocked(copy, i % 4, i / 4), b[i]);
    uint64_t a = 0, c = 0;
    for (int k = RSR_MAP_STAT_FREE_CELLS; k <= RSR_MAP_STAT_RETAINED; ++k) {
        ck_assert_int_eq(rsr_map_get_stat(map, (rsr_map_stat)k, &a), RSR_OK);
        ck_assert_int_eq(rsr_map_get_stat(copy, (rsr_map_stat)k, &c), RSR_OK);
        ck_assert_uint_eq(a, c);
    }
    ck_assert_int_eq(rsr_update_cell(copy, 0, 0, 1), RSR_OK);
    ck_assert_int_eq(rsr_map_is_blocked(copy, 0, 0), 1);
    ck_assert_int_eq(rsr_map_is_blocked(map, 0, 0), 0);
    rsr_map_destroy(map);
    /* The copy outlives its original. */
    rsr_path *path = NULL;
    ck_assert_int_eq(rsr_path_create(&path), RSR_OK);
    ck_assert_int_eq(rsr_find_path(copy, 3, 0, 0, 2, path), RSR_OK);
    rsr_path_destroy(path);
    rsr_map_destroy(copy);
}
END_TEST

START_TEST(copy_errors) {
    rsr_map *map = NULL, *copy = POISON;
    ck_assert_int_eq(rsr_map_copy(NULL, &copy), RSR_ERR_INVALID_ARGUMENT);
    ck_assert_ptr_null(copy);
    ck_assert_int_eq(rsr_map_create(2, 2, NULL, RSR_NEIGHBORHOOD_8, &map), RSR_OK);
    ck_assert_int_eq(rsr_map_copy(map, NULL), RSR_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(rsr_map_copy(map, &copy), RSR_OK);
    ck_assert_int_eq(rsr_map_is_preprocessed(copy), 0);
    rsr_map_destroy(copy);
    rsr_map_destroy(map);
}
END_TEST

static Suite *map_suite(void) {
    Suite *s = suite_create("map");
    TCase *tc = tcase_create("create");
    tcase_add_test(tc, create_basic);
    tcase_add_test(tc, create_copies_the_bytes);
    tcase_add_test(tc, create_errors);
    tcase_add_test(tc, create_largest_sides);
    tcase_add_test(tc, accessors_on_null_and_outside);
    suite_add_tcase(s, tc);
    tc = tcase_create("parse");
    tcase_add_test(tc, parse_every_terrain);
    tcase_add_test(tc, parse_line_ends_and_layout);
    tcase_add_test(tc, parse_honours_length);
    tcase_add_test(tc, parse_argument_errors);
    tcase_add_test(tc, parse_header_errors);
    tcase_add_test(tc, parse_row_errors);
    tcase_add_test(tc, parse_bad_characters);
    suite_add_tcase(s, tc);
    tc = tcase_create("load and copy");
    tcase_add_test(tc, load_file);
    tcase_add_test(tc, load_errors);
    tcase_add_test(tc, copy_is_independent);
    tcase_add_test(tc, copy_errors);
    suite_add_tcase(s, tc);
    return s;
}

RSR_CHECK_MAIN(map_suite)
