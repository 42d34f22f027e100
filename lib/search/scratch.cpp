// SPDX-License-Identifier: MIT
#include "search/scratch.hpp"

namespace rsr {

void PagedRecords::begin(size_t cells) {
    const size_t pages = (cells + kPageCells - 1) >> kPageBits;
    if (dir_.size() < pages) dir_.resize(pages, nullptr);
}

void PagedRecords::forget() {
    for (const auto &page : pages_)
        for (uint32_t i = 0; i < kPageCells; ++i) page[i].stamp = 0;
}

NodeRecord *PagedRecords::new_page() {
    // Value-initialised: stamp 0 belongs to no search.
    std::unique_ptr<NodeRecord[]> page(new NodeRecord[kPageCells]());
    pages_.push_back(std::move(page));
    return pages_.back().get();
}

// The smallest table, and the load beyond which it doubles (3/4: probe
// chains stay short, and the table stays within 1.33x-2.67x the records).
namespace {
constexpr unsigned kFirstSlotBits = 10;
size_t limit_for(size_t slots) { return slots / 4 * 3; }
} // namespace

void HashedRecords::begin(uint32_t seen, OpenList &open) {
    seen_ = seen;
    open_ = &open;
    live_ = 0;
    if (!slots_) {
        slots_.reset(new NodeRecord[size_t(1) << kFirstSlotBits]());
        mask_ = (size_t(1) << kFirstSlotBits) - 1;
        shift_ = 32 - kFirstSlotBits;
        limit_ = limit_for(mask_ + 1);
    }
}

void HashedRecords::forget() {
    if (slots_)
        for (size_t i = 0; i <= mask_; ++i) slots_[i].stamp = 0;
}

NodeRecord &HashedRecords::grow_and_insert(uint32_t cell) {
    const size_t slots = (mask_ + 1) * 2;
    std::unique_ptr<NodeRecord[]> grown(new NodeRecord[slots]()); // may throw: nothing changed yet
    std::swap(slots_, grown);
    mask_ = slots - 1;
    --shift_;
    limit_ = limit_for(slots);
    live_ = 0;
    for (size_t i = 0; i < slots / 2; ++i)
        if (grown[i].stamp >= seen_) {
            NodeRecord &r = record(grown[i].cell);
            r = grown[i];
        }
    // The open list names records by their old slots.
    open_->renumber([&](uint32_t h) { return handle(at(grown[h].cell), 0); });
    return record(cell);
}

} // namespace rsr
