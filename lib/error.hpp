// SPDX-License-Identifier: MIT
// The thread-local last-error message and the status it goes with.
#pragma once

#include "rsr.h"

namespace rsr {

// Records a formatted message as rsr_last_error() and returns status, so a
// failing path reads `return fail(RSR_ERR_PARSE, "line %d: ...", n);`.
rsr_status fail(rsr_status status, const char *format, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

const char *last_error();

} // namespace rsr
