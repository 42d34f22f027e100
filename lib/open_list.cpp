// SPDX-License-Identifier: MIT
#include "open_list.hpp"

namespace rsr {

uint32_t OpenList::pop(NodeRecord *nodes) {
    const uint32_t top = heap_[0].cell;
    const Entry last = heap_.back();
    heap_.pop_back();
    const size_t n = heap_.size();
    if (n == 0) return top;
    size_t i = 0;
    for (;;) {
        const size_t first = 4 * i + 1;
        if (first >= n) break;
        size_t best = first;
        const size_t end = first + 4 < n ? first + 4 : n;
        for (size_t c = first + 1; c < end; ++c)
            if (before(heap_[c], heap_[best])) best = c;
        if (!before(heap_[best], last)) break;
        heap_[i] = heap_[best];
        nodes[heap_[i].cell].heap_pos = uint32_t(i);
        i = best;
    }
    heap_[i] = last;
    nodes[last.cell].heap_pos = uint32_t(i);
    return top;
}

void BucketQueue::start(int64_t f, int64_t span) {
    // What the last search left lies in buckets f_ .. top_.
    if (count_ > 0)
        for (int64_t k = f_; k <= top_ && k - f_ <= int64_t(mask_); ++k)
            buckets_[size_t(k) & mask_].clear();
    size_t n = 4;
    while (n < size_t(span) + 1) n *= 2;
    if (buckets_.size() < n) buckets_.resize(n);
    mask_ = buckets_.size() - 1;
    f_ = top_ = f;
    count_ = 0;
}

} // namespace rsr
