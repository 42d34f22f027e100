// SPDX-License-Identifier: MIT
#include "base/open_list.hpp"

namespace rsr {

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
