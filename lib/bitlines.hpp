// SPDX-License-Identifier: MIT
// A bit per cell, stored line by line (one bitset per row, or per column),
// so that the next set bit along a line is found a word at a time.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "huge_pages.hpp"

namespace rsr {

class BitLines {
public:
    void reset(int32_t lines, int32_t length) {
        words_per_line_ = (size_t(length) + 63) / 64;
        assign_cells(words_, size_t(lines) * words_per_line_, uint64_t(0));
    }
    bool get(int32_t line, int32_t pos) const {
        return (word(line, pos) >> (pos & 63)) & 1u;
    }
    void set(int32_t line, int32_t pos, bool on) {
        uint64_t &w = words_[size_t(line) * words_per_line_ + size_t(pos >> 6)];
        const uint64_t bit = uint64_t(1) << (pos & 63);
        w = on ? (w | bit) : (w & ~bit);
    }
    // First set position in [from, to], or -1.
    int32_t next(int32_t line, int32_t from, int32_t to) const {
        if (from > to) return -1;
        const uint64_t *base = &words_[size_t(line) * words_per_line_];
        int32_t wi = from >> 6;
        uint64_t w = base[wi] & (~uint64_t(0) << (from & 63));
        for (;;) {
            if (w) {
                const int32_t pos = (wi << 6) + __builtin_ctzll(w);
                return pos <= to ? pos : -1;
            }
            if (++wi > (to >> 6)) return -1;
            w = base[wi];
        }
    }
    // Last set position in [to, from] (scanning downwards from `from`), or -1.
    int32_t prev(int32_t line, int32_t from, int32_t to) const {
        if (from < to) return -1;
        const uint64_t *base = &words_[size_t(line) * words_per_line_];
        int32_t wi = from >> 6;
        uint64_t w = base[wi] & (~uint64_t(0) >> (63 - (from & 63)));
        for (;;) {
            if (w) {
                const int32_t pos = (wi << 6) + 63 - __builtin_clzll(w);
                return pos >= to ? pos : -1;
            }
            if (--wi < (to >> 6)) return -1;
            w = base[wi];
        }
    }
    // Sets positions [from, to] of a line to `on`; returns how many of them
    // were set before.
    uint64_t assign(int32_t line, int32_t from, int32_t to, bool on) {
        uint64_t *base = &words_[size_t(line) * words_per_line_];
        uint64_t before = 0;
        for (int32_t wi = from >> 6; wi <= (to >> 6); ++wi) {
            const int32_t lo = std::max(from, wi << 6) & 63, hi = std::min(to, (wi << 6) + 63) & 63;
            const uint64_t mask = (~uint64_t(0) << lo) & (~uint64_t(0) >> (63 - hi));
            before += uint64_t(__builtin_popcountll(base[wi] & mask));
            base[wi] = on ? (base[wi] | mask) : (base[wi] & ~mask);
        }
        return before;
    }
    size_t memory_bytes() const { return words_.capacity() * sizeof(uint64_t); }

private:
    uint64_t word(int32_t line, int32_t pos) const {
        return words_[size_t(line) * words_per_line_ + size_t(pos >> 6)];
    }
    size_t words_per_line_ = 0;
    std::vector<uint64_t> words_;
};

} // namespace rsr
