/* SPDX-License-Identifier: MIT
 * Each test program covers one API area: it defines its Suite and ends with
 * RSR_CHECK_MAIN(its_suite). CK_FORK, CK_RUN_CASE and friends work as usual. */
#ifndef RSR_CHECK_MAIN_H
#define RSR_CHECK_MAIN_H

#include <check.h>
#include <stdlib.h>

/* How much of the randomised work to do: RSR_TEST_SCALE=0.1 under valgrind. */
static inline double test_scale(void) {
    const char *s = getenv("RSR_TEST_SCALE");
    double v = s ? atof(s) : 1.0;
    return v > 0 ? v : 1.0;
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

#endif
