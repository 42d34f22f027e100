// SPDX-License-Identifier: MIT
#include "base/error.hpp"

#include <cstdarg>
#include <cstdio>

namespace rsr {

namespace {
// Fixed-size so that recording an error never allocates (it is also used to
// report allocation failures).
thread_local char last_message[512] = "";
} // namespace

rsr_status fail(rsr_status status, const char *format, ...) {
    va_list args;
    va_start(args, format);
    std::vsnprintf(last_message, sizeof last_message, format, args);
    va_end(args);
    return status;
}

const char *last_error() { return last_message; }

} // namespace rsr
