// SPDX-License-Identifier: MIT
// What the wavefront search (lib/search/wavefront.hpp) keeps in a path's
// scratch between queries and between the steps of a sliced one.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace rsr {

// The search's memory in a path's scratch, reused from query to query: 5
// bits a cell of the largest map served (allocated by the first wavefront
// query), of which each query clears the rows it reached. Also the state
// of a search under way, so that a time-sliced one resumes.
struct WaveScratch {
    // The cells a layer starts from, by padded row and word of 64 cells,
    // with each row's first and last word holding any (lo > hi: none) and
    // a bit for each row that has some, so that a sweep skips empty rows.
    struct Seeds {
        std::vector<uint64_t> bits;
        std::vector<int32_t> lo, hi;
        std::vector<uint64_t> rows;
        int32_t ymin = INT32_MAX, ymax = -1;
    };
    // Per padded row and word: the cells reached, then bits 0 and 1 of
    // each reached cell's layer number, side by side (one cache line).
    std::vector<uint64_t> cells;
    Seeds seeds[2];
    std::vector<uint64_t> carry; // each pass part's flood from the row before, by word
    int32_t words = 0, rows = 0; // per row (the bit grid's blocks), rows

    // The search under way.
    uint32_t start = 0, goal = 0;
    int32_t gx = 0, gy = 0;                    // the goal, padded
    uint32_t layer = 0;                        // the layer to compute next
    int current = 0;                           // seeds[current] seed it
    int32_t reached_min = 0, reached_max = -1; // rows holding reached cells
    uint64_t generated = 0;                    // cells reached
    uint64_t swept_rows = 0, swept_words = 0;  // the passes' rows and words (the probes' work)

    size_t memory_bytes() const {
        size_t n = (cells.capacity() + carry.capacity()) * sizeof(uint64_t);
        for (const Seeds &sd : seeds)
            n += (sd.bits.capacity() + sd.rows.capacity()) * sizeof(uint64_t) +
                 (sd.lo.capacity() + sd.hi.capacity()) * sizeof(int32_t);
        return n;
    }
};

} // namespace rsr
