// SPDX-License-Identifier: MIT
// Two independent pieces of a build at once, on the machine's second core.
#pragma once

#include <cstddef>
#include <exception>
#include <system_error>
#include <thread>
#include <utility>

namespace rsr {

// Builds of maps from this many cells up are split over two threads when
// their option allows (RSR_OPTION_PARALLEL_PREPROCESS): below it, starting
// a thread costs a noticeable part of the build.
constexpr size_t kParallelCells = size_t(1) << 20;

// Runs first() on a thread of its own and second() on this one when
// `parallel`, else both here in turn (also when no thread can be started).
// Returns when both are done, rethrowing what second() threw, else what
// first() threw. The two must not share anything they write.
template <class First, class Second>
void run_beside(bool parallel, First &&first, Second &&second) {
    std::exception_ptr failure;
    std::thread worker;
    if (parallel) {
        try {
            worker = std::thread([&] {
                try {
                    first();
                } catch (...) {
                    failure = std::current_exception();
                }
            });
        } catch (const std::system_error &) {
            // No thread: first() runs below, on this one.
        }
    }
    const bool beside = worker.joinable();
    try {
        second();
    } catch (...) {
        if (beside) worker.join();
        throw;
    }
    if (beside) worker.join();
    else first();
    if (failure) std::rethrow_exception(failure);
}

} // namespace rsr
