// SPDX-License-Identifier: MIT
// How every straight run of jump point search ends, precomputed: for each
// cell and each of the four straight directions, one bit saying whether the
// run from that cell stops at a jump point (a forced neighbour) rather than
// at a wall; four bits for the diagonal steps it may take; and, for the
// diagonal runs of 8-connected maps, where each one must stop. The JPS+
// idea reduced to a few bits a cell: a search that knows a run dies skips
// its scan, and most runs of a diagonal (8-connected) or horizontal
// (4-connected) sweep die. doc/design.md, "Run ends", has the rule and why
// repairs stay local.
//
// The bits are stored as the bit grid stores cells (lib/bitgrid.hpp), so
// that the build and every repair work 64 cells a word along a line: the
// east and west bits and the diagonal steps in row lines, the south and
// north bits in column lines (a vertical run's repair then walks one
// column's words, not a row a cell).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "bitgrid.hpp"
#include "grid.hpp"

namespace rsr {

class RunEnds {
public:
    // Every cell of the padded grid, from the bit grid of the same grid
    // (current): O(cells / 64) for the run bits, O(cells) for the stop lines.
    void build(const Grid &grid, const BitGrid &bits);
    // Cells of the box x0..x1, y0..y1 (padded coordinates) changed, and
    // grid and bits already hold their new state: recomputes the runs that
    // can end differently, on the box's lines and their two neighbour
    // lines, a word at a time outwards from the box until a word comes out
    // as it was, and the stop bits of every cell whose bits changed.
    // Cannot fail (no allocation).
    void update(const Grid &grid, const BitGrid &bits, int32_t x0, int32_t y0, int32_t x1,
                int32_t y1) noexcept;

    bool built() const { return !rows_.empty(); }
    bool same_as(const RunEnds &o) const {
        return rows_ == o.rows_ && cols_ == o.cols_ && stops_ == o.stops_;
    }
    size_t memory_bytes() const {
        return (rows_.capacity() + cols_.capacity() + stops_.capacity()) * sizeof(uint64_t);
    }

    // Whether the straight run from free padded cell (x, y) in direction
    // (dx, dy), one of them 0, stops at a jump point (ignoring the goal);
    // false for a run that dies at a wall.
    bool live(int32_t x, int32_t y, int32_t dx, int32_t dy) const {
        return dy == 0 ? row_bit(x, y, dx > 0 ? kEast : kWest)
                       : col_bit(x, y, dy > 0 ? kSouth : kNorth);
    }
    // Whether the diagonal step (dx, dy) from padded cell (x, y) is legal:
    // the cell, the one it reaches and both it passes beside are free (no
    // corner cutting).
    bool legal(int32_t x, int32_t y, int32_t dx, int32_t dy) const {
        return row_bit(x, y, kLegal + family(dx, dy));
    }

    // The diagonal steps from padded cell (x, y) in direction (dx, dy) to
    // the first cell of the run where anything happens: a straight scan
    // from it can find a jump point, or the run cannot step on from it.
    // Every cell before it is quiet, so a diagonal run hops there a tile's
    // piece of its diagonal at a time, up to 64 cells a word (the stop
    // tiles below, built on 8-connected maps only). The blocked border is
    // a stop, so there always is one. `why` gets the stop's two parts
    // (StopPart bits), which the search reads instead of the cell's bits.
    int32_t steps_to_stop(int32_t x, int32_t y, int32_t dx, int32_t dy, unsigned &why) const {
        const bool anti = dx == -dy;
        const size_t f = size_t(family(dx, dy));
        int32_t k = 0;
        for (bool first = true;; first = false) {
            const int32_t u = x & 63, v = y & 63, d = anti ? u + v : u - v;
            // The bits of this diagonal's piece of the tile: u from lo to hi.
            const int32_t lo = anti ? (d < 64 ? 0 : d - 63) : (d >= 0 ? d : 0);
            const int32_t hi = anti ? (d < 64 ? d : 63) : (d >= 0 ? 63 : 63 + d);
            const uint64_t *w = tile(x >> 6, y >> 6, f) + 2 * size_t(d & 63);
            const uint64_t stops = w[kAcross] | w[kDown];
            if (dx > 0) {
                const int32_t from = first ? u + 1 : u; // the cell itself is no step
                const uint64_t ahead = from > hi ? 0 : stops & (~uint64_t(0) << from) &
                                                           (~uint64_t(0) >> (63 - hi));
                if (ahead) {
                    const int b = __builtin_ctzll(ahead);
                    why = unsigned((w[kAcross] >> b) & 1) * kStopsAcross |
                          unsigned((w[kDown] >> b) & 1) * kStopsDown;
                    return k + b - u;
                }
                const int32_t n = hi - u + 1; // to the first cell of the next tile
                k += n, x += n, y += dy * n;
            } else {
                const int32_t from = first ? u - 1 : u;
                const uint64_t ahead = from < lo ? 0 : stops & (~uint64_t(0) >> (63 - from)) &
                                                           (~uint64_t(0) << lo);
                if (ahead) {
                    const int b = 63 - __builtin_clzll(ahead);
                    why = unsigned((w[kAcross] >> b) & 1) * kStopsAcross |
                          unsigned((w[kDown] >> b) & 1) * kStopsDown;
                    return k + u - b;
                }
                const int32_t n = u - lo + 1;
                k += n, x -= n, y += dy * n;
            }
        }
    }

    // Why a diagonal run stops (steps_to_stop): kStopsAcross, it cannot
    // step on or the horizontal scan from the stop lives; kStopsDown, the
    // vertical scan lives.
    static constexpr unsigned kStopsAcross = 1, kStopsDown = 2;

private:
    static constexpr uint32_t kLead = JumpLines::kLead;
    // The planes of a row word (interleaved, so that the bits a search
    // reads at one cell share a cache line) and of a column word.
    enum RowPlane { kEast, kWest, kLegal, kRowPlanes = kLegal + 4 };
    enum ColPlane { kSouth, kNorth, kColPlanes };
    static int family(int32_t dx, int32_t dy) { return (dx > 0 ? 1 : 0) + (dy > 0 ? 2 : 0); }

    uint64_t &row_word(int32_t y, size_t j, int plane) {
        return rows_[(size_t(y) * row_words_ + j) * kRowPlanes + size_t(plane)];
    }
    uint64_t &col_word(int32_t x, size_t j, int plane) {
        return cols_[(size_t(x) * col_words_ + j) * kColPlanes + size_t(plane)];
    }
    bool row_bit(int32_t x, int32_t y, int plane) const {
        const uint32_t q = uint32_t(x) + kLead;
        return (rows_[(size_t(y) * row_words_ + (q >> 6)) * kRowPlanes + size_t(plane)] >>
                (q & 63)) & 1;
    }
    bool col_bit(int32_t x, int32_t y, int plane) const {
        const uint32_t q = uint32_t(y) + kLead;
        return (cols_[(size_t(x) * col_words_ + (q >> 6)) * kColPlanes + size_t(plane)] >>
                (q & 63)) & 1;
    }

    // Why a diagonal run in direction (dx, dy) stops at (x, y), in two
    // parts kept in two sets of stop lines: kAcross, it cannot step on or
    // the horizontal scan from it lives (what the row bits say); kDown, the
    // vertical scan lives (the column bits). A repair along a column then
    // sets kDown bits without reading a row per cell.
    enum StopPart { kAcross, kDown };
    bool stops_across(int32_t x, int32_t y, int32_t dx, int32_t dy) const {
        return !legal(x, y, dx, dy) || live(x, y, dx, 0);
    }

    // Stop tiles: the padded grid in tiles of 64 x 64 cells, per tile and
    // diagonal direction 64 words (each with its kAcross and kDown word
    // side by side) holding a bit per cell set where a run in that
    // direction stops. Cell (u, v) of a tile is bit u of word u + v
    // (north-east and south-west runs) or u - v (the other two), modulo 64:
    // a run's piece of a tile is one word (two diagonals share a word, in
    // bit ranges that do not overlap), and the cells of a row or a column
    // of a tile lie in its 64 words, so a repair along either stays in a
    // kilobyte. 1 bit per cell, direction and part.
    const uint64_t *tile(int32_t tx, int32_t ty, size_t f) const {
        return stops_.data() + ((size_t(ty) * tiles_x_ + size_t(tx)) * 4 + f) * 128;
    }
    void put_stop(int32_t x, int32_t y, int32_t dx, int32_t dy, StopPart part, bool stop) {
        const int32_t u = x & 63, v = y & 63, d = dx == -dy ? u + v : u - v;
        uint64_t &w = stops_[((size_t(y >> 6) * tiles_x_ + size_t(x >> 6)) * 4 +
                              size_t(family(dx, dy))) * 128 + 2 * size_t(d & 63) + part];
        const uint64_t b = uint64_t(1) << u;
        w = stop ? (w | b) : (w & ~b);
    }
    void build_stops(const Grid &grid);

    std::vector<uint64_t> rows_, cols_, stops_;
    size_t row_words_ = 0, col_words_ = 0; // words a line, as in the bit grid
    size_t tiles_x_ = 0; // tiles a row of tiles
};

} // namespace rsr
