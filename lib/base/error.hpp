// SPDX-License-Identifier: MIT
// The thread-local last-error message, the status it goes with, and the
// exception fence every entry point runs its body through.
#pragma once

#include <new>
#include <stdexcept>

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

// Runs body (returning rsr_status) and turns any exception into a status
// with a message: no C++ exception crosses the C boundary.
template <class Body>
rsr_status guarded(Body &&body) noexcept {
    try {
        return body();
    } catch (const std::bad_alloc &) {
        return fail(RSR_ERR_OUT_OF_MEMORY, "out of memory");
    } catch (const std::length_error &) {
        return fail(RSR_ERR_OUT_OF_MEMORY, "out of memory (size limit)");
    } catch (const std::exception &e) {
        return fail(RSR_ERR_INTERNAL, "internal error: %s", e.what());
    } catch (...) {
        return fail(RSR_ERR_INTERNAL, "internal error: unknown exception");
    }
}

} // namespace rsr
