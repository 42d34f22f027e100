// SPDX-License-Identifier: MIT
// Large per-cell arrays in transparent huge pages where the system offers
// them (Linux with THP in "madvise" mode, the Debian default). A map of
// 8192^2 cells touches about a gigabyte when it is created and
// preprocessed, and on a virtual machine the 4 KiB page faults of first
// touch cost more than the work done in the pages (here, filling a fresh
// gigabyte: 6.1 s with 4 KiB pages, 3.6 s with 2 MiB ones). Advice only:
// elsewhere, or when the kernel declines, the arrays are the same.
#pragma once

#include <cstddef>
#include <vector>

namespace rsr {

constexpr size_t kHugePage = size_t(2) << 20;
// Arrays smaller than this are left alone.
constexpr size_t kHugeArrayBytes = 4 * kHugePage;

// Asks for huge pages in the kHugePage-aligned part of [p, p + bytes).
void advise_huge_pages(void *p, size_t bytes) noexcept;

// Uninitialised working memory: from 2 huge pages up aligned to them and
// advised. release_scratch takes the size it was allocated with.
void *allocate_scratch(size_t bytes);
void release_scratch(void *p, size_t bytes) noexcept;

// v.assign(n, value), on fresh storage advised before its first touch when
// the array is large and v cannot hold it already.
template <class T>
void assign_cells(std::vector<T> &v, size_t n, const T &value) {
    if (n * sizeof(T) >= kHugeArrayBytes && v.capacity() < n) {
        std::vector<T>().swap(v);
        v.reserve(n);
        advise_huge_pages(v.data(), n * sizeof(T));
    }
    v.assign(n, value);
}

// f applied to every element of `from`, into fresh storage advised as
// assign_cells' (a per-cell array changing width: without the advice, a
// large map's narrowed labels sat in 4 KiB pages, and every update's rows
// were a TLB miss each).
template <class T, class U, class F>
std::vector<T> converted_cells(const std::vector<U> &from, F f) {
    std::vector<T> v;
    assign_cells(v, from.size(), T{});
    for (size_t i = 0; i < from.size(); ++i) v[i] = f(from[i]);
    return v;
}

} // namespace rsr
