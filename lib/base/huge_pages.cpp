// SPDX-License-Identifier: MIT
#include "base/huge_pages.hpp"

#include <cstdint>
#include <new>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace rsr {

void advise_huge_pages(void *p, size_t bytes) noexcept {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    constexpr uintptr_t kHuge = kHugePage;
    const uintptr_t begin = (uintptr_t(p) + kHuge - 1) & ~(kHuge - 1);
    const uintptr_t end = (uintptr_t(p) + bytes) & ~(kHuge - 1);
    if (end > begin) (void)madvise(reinterpret_cast<void *>(begin), end - begin, MADV_HUGEPAGE);
#else
    (void)p;
    (void)bytes;
#endif
}

void *allocate_scratch(size_t bytes) {
    if (bytes < 2 * kHugePage) return ::operator new(bytes);
    bytes = (bytes + kHugePage - 1) / kHugePage * kHugePage;
    void *p = ::operator new(bytes, std::align_val_t(kHugePage));
    advise_huge_pages(p, bytes);
    return p;
}

// The same size test as allocate_scratch picks the matching delete.
void release_scratch(void *p, size_t bytes) noexcept {
    if (!p) return;
    if (bytes < 2 * kHugePage) ::operator delete(p);
    else ::operator delete(p, std::align_val_t(kHugePage));
}

} // namespace rsr
