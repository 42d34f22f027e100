// SPDX-License-Identifier: MIT
// The cells of a path, as the C API hands them out.
#pragma once

#include <memory>
#include <new>
#include <utility>
#include <vector>

#include "rsr.h"

namespace rsr {

// std::allocator, except that resize() leaves the new elements
// uninitialised: a path is sized once and then written cell by cell, and
// zeroing it first cost a tenth of a JPS+ query with a long path.
template <class T>
struct UninitialisedAllocator : std::allocator<T> {
    template <class U>
    struct rebind {
        using other = UninitialisedAllocator<U>;
    };
    UninitialisedAllocator() = default;
    template <class U>
    UninitialisedAllocator(const UninitialisedAllocator<U> &) noexcept {}
    template <class U>
    void construct(U *p) noexcept {
        ::new (static_cast<void *>(p)) U;
    }
    template <class U, class... Args>
    void construct(U *p, Args &&...args) {
        ::new (static_cast<void *>(p)) U(std::forward<Args>(args)...);
    }
};

using PointList = std::vector<rsr_point, UninitialisedAllocator<rsr_point>>;

} // namespace rsr
