/* SPDX-License-Identifier: MIT
 * Status strings, the thread-local last error and the version functions. */
#include <pthread.h>
#include <stdio.h>
#include <string.h>

#include "helpers.h"
#include "rsr.h"

static const rsr_status known[] = {
    RSR_OK,
    RSR_ERR_INVALID_ARGUMENT,
    RSR_ERR_OUT_OF_MEMORY,
    RSR_ERR_OUT_OF_BOUNDS,
    RSR_ERR_BLOCKED,
    RSR_ERR_NO_PATH,
    RSR_ERR_PARSE,
    RSR_ERR_IO,
    RSR_ERR_NOT_PREPROCESSED,
    RSR_ERR_INTERNAL,
};
#define NKNOWN (sizeof known / sizeof known[0])

START_TEST(status_numbers_are_frozen) {
    /* The numbers are ABI: a binding or a log may hold them. */
    ck_assert_int_eq(RSR_OK, 0);
    ck_assert_int_eq(RSR_ERR_INVALID_ARGUMENT, -1);
    ck_assert_int_eq(RSR_ERR_OUT_OF_MEMORY, -2);
    ck_assert_int_eq(RSR_ERR_OUT_OF_BOUNDS, -3);
    ck_assert_int_eq(RSR_ERR_BLOCKED, -4);
    ck_assert_int_eq(RSR_ERR_NO_PATH, -5);
    ck_assert_int_eq(RSR_ERR_PARSE, -6);
    ck_assert_int_eq(RSR_ERR_IO, -7);
    ck_assert_int_eq(RSR_ERR_NOT_PREPROCESSED, -8);
    ck_assert_int_eq(RSR_ERR_INTERNAL, -9);
}
END_TEST

START_TEST(status_strings_are_distinct) {
    for (size_t i = 0; i < NKNOWN; ++i) {
        const char *s = rsr_status_string(known[i]);
        ck_assert_ptr_nonnull(s);
        ck_assert_msg(strlen(s) > 0, "status %d has an empty string", known[i]);
        ck_assert_msg(strcmp(s, "unknown status") != 0, "status %d is called unknown", known[i]);
        for (size_t j = 0; j < i; ++j)
            ck_assert_msg(strcmp(s, rsr_status_string(known[j])) != 0,
                          "statuses %d and %d share the string \"%s\"", known[i], known[j], s);
    }
    ck_assert_str_eq(rsr_status_string(RSR_OK), "ok");
    ck_assert_str_eq(rsr_status_string(RSR_ERR_OUT_OF_MEMORY), "out of memory");
}
END_TEST

START_TEST(unknown_status_strings) {
    /* Values a newer library might return, and nonsense: never NULL. */
    const int unknown[] = {1, 2, 100, -10, -11, -100, 2147483647, -2147483647 - 1};
    for (size_t i = 0; i < sizeof unknown / sizeof unknown[0]; ++i) {
        const char *s = rsr_status_string((rsr_status)unknown[i]);
        ck_assert_ptr_nonnull(s);
        ck_assert_msg(strlen(s) > 0, "value %d: empty string", unknown[i]);
    }
}
END_TEST

START_TEST(last_error_starts_empty) {
    /* CK_FORK=no runs every test in one process, so this only holds forked. */
    if (getenv("CK_FORK") && strcmp(getenv("CK_FORK"), "no") == 0) return;
    const char *e = rsr_last_error();
    ck_assert_ptr_nonnull(e);
    ck_assert_str_eq(e, "");
}
END_TEST

START_TEST(last_error_has_detail) {
    rsr_map *map = (rsr_map *)1;
    ck_assert_int_eq(rsr_map_create(0, 5, NULL, RSR_NEIGHBORHOOD_8, &map),
                     RSR_ERR_INVALID_ARGUMENT);
    ck_assert_ptr_null(map);
    const char *e = rsr_last_error();
    ck_assert_ptr_nonnull(e);
    ck_assert_msg(strstr(e, "0x5") != NULL, "detail does not name the size: \"%s\"", e);

    ck_assert_int_eq(rsr_map_load("/nonexistent/dir/x.map", RSR_NEIGHBORHOOD_8, &map), RSR_ERR_IO);
    e = rsr_last_error();
    ck_assert_msg(strstr(e, "/nonexistent/dir/x.map") != NULL,
                  "detail does not name the file: \"%s\"", e);
}
END_TEST

START_TEST(last_error_survives_success) {
    rsr_map *map = NULL;
    ck_assert_int_eq(rsr_map_create(-1, 1, NULL, RSR_NEIGHBORHOOD_4, &map),
                     RSR_ERR_INVALID_ARGUMENT);
    char saved[512];
    snprintf(saved, sizeof saved, "%s", rsr_last_error());
    ck_assert(strlen(saved) > 0);
    ck_assert_int_eq(rsr_map_create(3, 3, NULL, RSR_NEIGHBORHOOD_4, &map), RSR_OK);
    rsr_path *path = NULL;
    ck_assert_int_eq(rsr_path_create(&path), RSR_OK);
    ck_assert_int_eq(rsr_find_path(map, 0, 0, 2, 2, path), RSR_OK);
    ck_assert_str_eq(rsr_last_error(), saved);
    rsr_path_destroy(path);
    rsr_map_destroy(map);
}
END_TEST

typedef struct thread_failure {
    rsr_status status;
    char message[512];
} thread_failure;

static void *fail_on_other_thread(void *arg) {
    thread_failure *f = arg;
    rsr_map *map = NULL;
    f->status = rsr_map_create(7, -3, NULL, RSR_NEIGHBORHOOD_8, &map);
    snprintf(f->message, sizeof f->message, "%s", rsr_last_error());
    return NULL;
}

START_TEST(last_error_is_per_thread) {
    rsr_map *map = NULL;
    ck_assert_int_eq(rsr_map_create(1, 1, NULL, (rsr_neighborhood)5, &map),
                     RSR_ERR_INVALID_ARGUMENT);
    char mine[512];
    snprintf(mine, sizeof mine, "%s", rsr_last_error());
    ck_assert_msg(strstr(mine, "5") != NULL, "detail does not name the neighbourhood: \"%s\"",
                  mine);
    pthread_t t;
    thread_failure theirs = {RSR_OK, ""};
    ck_assert_int_eq(pthread_create(&t, NULL, fail_on_other_thread, &theirs), 0);
    ck_assert_int_eq(pthread_join(t, NULL), 0);
    ck_assert_int_eq(theirs.status, RSR_ERR_INVALID_ARGUMENT);
    ck_assert_msg(strstr(theirs.message, "7x-3") != NULL, "other thread's detail: \"%s\"",
                  theirs.message);
    ck_assert_str_eq(rsr_last_error(), mine);
}
END_TEST

START_TEST(versions_agree) {
    const char *v = rsr_version();
    ck_assert_ptr_nonnull(v);
    ck_assert_str_eq(v, RSR_VERSION_STRING);
    ck_assert_uint_eq(rsr_version_number(), RSR_VERSION_NUMBER);
    ck_assert_uint_eq(RSR_VERSION_NUMBER,
                      RSR_VERSION_MAJOR * 10000 + RSR_VERSION_MINOR * 100 + RSR_VERSION_PATCH);
    char expect[32];
    snprintf(expect, sizeof expect, "%d.%d.%d", RSR_VERSION_MAJOR, RSR_VERSION_MINOR,
             RSR_VERSION_PATCH);
    ck_assert_str_eq(v, expect);
}
END_TEST

static Suite *core_suite(void) {
    Suite *s = suite_create("core");
    TCase *tc = tcase_create("core");
    tcase_add_test(tc, status_numbers_are_frozen);
    tcase_add_test(tc, status_strings_are_distinct);
    tcase_add_test(tc, unknown_status_strings);
    tcase_add_test(tc, last_error_starts_empty);
    tcase_add_test(tc, last_error_has_detail);
    tcase_add_test(tc, last_error_survives_success);
    tcase_add_test(tc, last_error_is_per_thread);
    tcase_add_test(tc, versions_agree);
    suite_add_tcase(s, tc);
    return s;
}

RSR_CHECK_MAIN(core_suite)
