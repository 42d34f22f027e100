/* SPDX-License-Identifier: MIT
 * What the test programs share: the program's main (RSR_CHECK_MAIN), how
 * much randomised work to do (RSR_TEST_SCALE), a cheap assertion for hot
 * loops, and set-up calls that fail the test unless the library agrees.
 * Each test program covers one API area: it defines its Suite and ends with
 * RSR_CHECK_MAIN(its_suite). CK_FORK, CK_RUN_CASE and friends work as usual.
 * The independent reference (Dijkstra, walk checker, map generators) is
 * oracle.h; the functions below are in helpers.c. */
#ifndef RSR_TEST_HELPERS_H
#define RSR_TEST_HELPERS_H

#include <check.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>

#include "rsr.h"

/* How much of the randomised work to do: RSR_TEST_SCALE=0.1 under valgrind. */
static inline double test_scale(void) {
    const char *s = getenv("RSR_TEST_SCALE");
    double v = s ? atof(s) : 1.0;
    return v > 0 ? v : 1.0;
}

/* base scaled by test_scale(), never below min. */
static inline size_t scaled_count(double base, size_t min) {
    const double v = base * test_scale();
    return v < (double)min ? min : (size_t)v;
}

/* An assertion for hot loops: ck_assert_msg records every passing check
 * through a system call, which dominates tests that make millions of them;
 * this one only calls into Check when the condition fails. */
#define RSR_REQUIRE(cond, ...)                                                                     \
    do {                                                                                           \
        if (!(cond)) ck_abort_msg(__VA_ARGS__);                                                    \
    } while (0)

#define RSR_CHECK_MAIN(suite_fn)                                                                   \
    int main(void) {                                                                               \
        SRunner *sr = srunner_create(suite_fn());                                                  \
        srunner_run_all(sr, CK_ENV);                                                               \
        int failed = srunner_ntests_failed(sr);                                                    \
        srunner_free(sr);                                                                          \
        return failed == 0 ? EXIT_SUCCESS : EXIT_FAILURE;                                          \
    }

#ifdef __cplusplus
extern "C" {
#endif

/* rsr_map_create (blocked: row-major, nonzero = blocked, NULL = all free),
 * then rsr_preprocess when preprocess is nonzero; fails the test unless
 * both return RSR_OK. */
rsr_map *must_create_map(int width, int height, const uint8_t *blocked, rsr_neighborhood nb,
                         int preprocess);

/* rsr_path_create; fails the test unless it returns RSR_OK and a path. */
rsr_path *must_create_path(void);

/* rsr_map_get_stat's value; fails the test unless it returns RSR_OK. */
uint64_t must_get_stat(const rsr_map *map, rsr_map_stat key);

/* Fails the test unless a and b hold the same answer: cost, points and
 * both search counters (RSR_REQUIRE, so cheap in loops). */
void require_same_path(const rsr_path *a, const rsr_path *b);

#ifdef __cplusplus
}
#endif

#endif
