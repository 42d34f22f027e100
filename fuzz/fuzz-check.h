/* SPDX-License-Identifier: MIT
 * Shared by the fuzz targets: a failed expectation prints what was expected
 * and aborts, which libFuzzer (and the replay main under a sanitizer or
 * plain) reports as a crash with the input that caused it. */
#ifndef RSR_FUZZ_CHECK_H
#define RSR_FUZZ_CHECK_H

#include <stdio.h>
#include <stdlib.h>

#define FUZZ_CHECK(cond, ...)                                                                      \
    do {                                                                                           \
        if (!(cond)) {                                                                             \
            fprintf(stderr, "%s:%d: check failed: %s: ", __FILE__, __LINE__, #cond);               \
            fprintf(stderr, __VA_ARGS__);                                                          \
            fputc('\n', stderr);                                                                   \
            abort();                                                                               \
        }                                                                                          \
    } while (0)

#endif
