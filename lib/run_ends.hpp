// SPDX-License-Identifier: MIT
// How every straight run of jump point search ends, precomputed: for each
// cell and each of the four straight directions, one bit saying whether the
// run from that cell stops at a jump point (a forced neighbour) rather than
// at a wall; and four bits for the diagonal steps it may take. The JPS+
// idea reduced to a byte a cell: a search that knows a run dies skips its
// scan, and most runs of a diagonal (8-connected) or horizontal
// (4-connected) sweep die. doc/design.md, "Jump point search
// with run ends", has the rule and why repairs stay local.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "grid.hpp"

namespace rsr {

class RunEnds {
public:
    // The bit of the run in direction (dx, dy), one of them 0.
    static constexpr uint8_t bit(int32_t dx, int32_t dy) {
        return dy == 0 ? (dx > 0 ? 1 : 2) : (dy > 0 ? 4 : 8);
    }
    // The bit saying that the diagonal step (dx, dy) from a free cell is
    // legal: the cell it reaches and both it passes beside are free (no
    // corner cutting). With the four above, a diagonal run of 8-connected
    // jump point search reads one byte a step.
    static constexpr uint8_t diagonal_bit(int32_t dx, int32_t dy) {
        return uint8_t(16u << ((dx > 0 ? 1 : 0) + (dy > 0 ? 2 : 0)));
    }

    // Every cell of the padded grid: four sweeps, O(cells).
    void build(const Grid &grid);
    // Cells of the box x0..x1, y0..y1 (padded coordinates) changed, and
    // grid already holds their new state: recomputes the runs that can
    // end differently, the lines through the box and its two neighbour
    // lines, outwards from the box until a bit comes out as it was. Cannot
    // fail (no allocation).
    void update(const Grid &grid, int32_t x0, int32_t y0, int32_t x1, int32_t y1) noexcept;

    // Bits of padded cell c, as bit() names them.
    const uint8_t *data() const { return bits_.data(); }
    bool built() const { return !bits_.empty(); }
    bool same_as(const RunEnds &o) const { return bits_ == o.bits_; }
    size_t memory_bytes() const { return bits_.capacity(); }

private:
    std::vector<uint8_t> bits_;
};

} // namespace rsr
