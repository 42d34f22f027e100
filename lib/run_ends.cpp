// SPDX-License-Identifier: MIT
#include "run_ends.hpp"

#include <algorithm>

namespace rsr {

namespace {

// A line of the bit grid (blocked bits) with its two neighbour lines, and
// the range of words that hold positions: word 0 leads, word n - 1 is slack.
struct Line {
    const uint64_t *side_a, *line, *side_b;
    size_t n;

    static Line of(const JumpLines &lines, int32_t l) {
        const uint64_t *m = lines.line(l);
        return {m - lines.per_line, m, m + lines.per_line, lines.per_line};
    }
    bool holds(size_t j) const { return j >= 1 && j + 2 <= n; }
};

// Where a straight run along the line stops, word j: `stop` at a wall or a
// jump point, `jump` at a jump point (a free cell where a side line changes
// from blocked one cell back to free): the rule of scan_line in
// lib/jps_search.cpp. kDir is the direction of travel along the line. A
// word outside the line is all wall.
template <int kDir>
void stops_in(const Line &l, size_t j, uint64_t &stop, uint64_t &jump) {
    if (!l.holds(j)) {
        stop = ~uint64_t(0);
        jump = 0;
        return;
    }
    const uint64_t wall = l.line[j], a = l.side_a[j], b = l.side_b[j];
    // Each side cell's predecessor along the run.
    const uint64_t pa = kDir > 0 ? (a << 1) | (l.side_a[j - 1] >> 63)
                                 : (a >> 1) | (l.side_a[j + 1] << 63);
    const uint64_t pb = kDir > 0 ? (b << 1) | (l.side_b[j - 1] >> 63)
                                 : (b >> 1) | (l.side_b[j + 1] << 63);
    jump = ~wall & ((pa & ~a) | (pb & ~b));
    stop = wall | jump;
}

// The live bits of word j: the run from x lives when the first stop after
// x is a jump point. Given the stops of word j and of the word before it
// along the run (next: j + kDir), and whether the run from the first cell
// of that word (its position nearest to word j) lives. Positions are
// shifted by one cell so that each one sees the stop it steps onto, then
// every jump bit is spread against the run through the cells that are no
// stop (a prefix scan, six steps), and what is left over comes from the
// word before. Blocked cells get 0.
template <int kDir>
uint64_t live_word(const Line &l, size_t j, uint64_t stop, uint64_t jump, uint64_t next_stop,
                   uint64_t next_jump, bool next_live) {
    uint64_t s, g;
    if (kDir > 0) {
        s = (stop >> 1) | (next_stop << 63);
        g = (jump >> 1) | (next_jump << 63);
    } else {
        s = (stop << 1) | (next_stop >> 63);
        g = (jump << 1) | (next_jump >> 63);
    }
    uint64_t pass = ~s; // a cell that is no stop takes the value of the one after it
    for (int k = 1; k < 64; k <<= 1) {
        if (kDir > 0) {
            g |= pass & (g >> k);
            pass &= (pass >> k) | (~uint64_t(0) << (64 - k));
        } else {
            g |= pass & (g << k);
            pass &= (pass << k) | ((uint64_t(1) << k) - 1);
        }
    }
    return (g | (next_live ? pass : 0)) & ~l.line[j];
}

// The legal diagonal steps of word j of row line l (bit plane per
// direction family, as RunEnds::family numbers them).
void legal_words(const Line &l, size_t j, uint64_t out[4]) {
    auto east = [](const uint64_t *w, size_t i) { return (w[i] >> 1) | (w[i + 1] << 63); };
    auto west = [](const uint64_t *w, size_t i) { return (w[i] << 1) | (w[i - 1] >> 63); };
    const uint64_t here = l.line[j];
    for (int f = 0; f < 4; ++f) {
        const uint64_t *other = f & 2 ? l.side_b : l.side_a; // south: the row below
        const bool to_east = f & 1;
        const uint64_t side = to_east ? east(l.line, j) : west(l.line, j);
        const uint64_t corner = to_east ? east(other, j) : west(other, j);
        out[f] = ~(here | side | other[j] | corner);
    }
}

// Calls fn(position) for each set bit of word j.
template <class Fn> void for_each_bit(uint64_t w, size_t j, Fn &&fn) {
    for (; w; w &= w - 1)
        fn(int32_t(j * 64 + size_t(__builtin_ctzll(w))) - int32_t(JumpLines::kLead));
}

// Recomputes the live bits of one plane of one line, direction kDir,
// after its cells (or its neighbour lines' cells) in positions lo..hi
// changed: from the word of hi downwards (kDir > 0; upwards from lo for
// kDir < 0) through the words the change can reach, then on while a word
// comes out different. `word(j)` is the stored word; `changed(j, bits)`
// is told which bits flipped.
template <int kDir, class Word, class Changed>
void repair_line(const Line &l, int32_t lo, int32_t hi, Word &&word, Changed &&changed) {
    // A run from x reads the cells x + 1 on, and a stop at q reads q and
    // the cell before it: the live bits that can change lie in lo - 1..hi
    // (east), lo..hi + 1 (west).
    const size_t first = (uint32_t(kDir > 0 ? hi : lo) + JumpLines::kLead) >> 6;
    const size_t last = (uint32_t(kDir > 0 ? lo - 1 : hi + 1) + JumpLines::kLead) >> 6;
    size_t j = first;
    uint64_t next_stop, next_jump;
    stops_in<kDir>(l, j + kDir, next_stop, next_jump);
    bool next_live = l.holds(j + kDir) && ((word(j + kDir) >> (kDir > 0 ? 0 : 63)) & 1);
    for (; l.holds(j); j += size_t(kDir)) {
        uint64_t stop, jump;
        stops_in<kDir>(l, j, stop, jump);
        const uint64_t now = live_word<kDir>(l, j, stop, jump, next_stop, next_jump, next_live);
        uint64_t &w = word(j);
        const uint64_t flipped = w ^ now;
        w = now;
        if (flipped) changed(j, flipped);
        else if (kDir > 0 ? j <= last : j >= last) return;
        next_stop = stop;
        next_jump = jump;
        next_live = (now >> (kDir > 0 ? 0 : 63)) & 1;
    }
}

// The same for a whole line, from its far end against the direction.
template <int kDir, class Word>
void build_line(const Line &l, Word &&word) {
    size_t j = kDir > 0 ? l.n - 2 : 1;
    uint64_t next_stop = ~uint64_t(0), next_jump = 0;
    bool next_live = false;
    for (; l.holds(j); j -= size_t(kDir)) {
        uint64_t stop, jump;
        stops_in<kDir>(l, j, stop, jump);
        const uint64_t now = live_word<kDir>(l, j, stop, jump, next_stop, next_jump, next_live);
        word(j) = now;
        next_stop = stop;
        next_jump = jump;
        next_live = (now >> (kDir > 0 ? 0 : 63)) & 1;
    }
}

} // namespace

void RunEnds::build(const Grid &grid, const BitGrid &bits) {
    const JumpLines rows = bits.rows(), cols = bits.cols();
    row_words_ = rows.per_line;
    col_words_ = cols.per_line;
    // The border lines keep 0: no run starts on a blocked cell.
    assign_cells(rows_, size_t(grid.height + 2) * row_words_ * kRowPlanes, uint64_t(0));
    assign_cells(cols_, size_t(grid.stride) * col_words_ * kColPlanes, uint64_t(0));
    for (int32_t y = 1; y <= grid.height; ++y) {
        const Line l = Line::of(rows, y);
        build_line<1>(l, [&](size_t j) -> uint64_t & { return row_word(y, j, kEast); });
        build_line<-1>(l, [&](size_t j) -> uint64_t & { return row_word(y, j, kWest); });
        for (size_t j = 1; l.holds(j); ++j) {
            uint64_t legal[4];
            legal_words(l, j, legal);
            for (int f = 0; f < 4; ++f) row_word(y, j, kLegal + f) = legal[f];
        }
    }
    for (int32_t x = 1; x <= grid.width; ++x) {
        const Line l = Line::of(cols, x);
        build_line<1>(l, [&](size_t j) -> uint64_t & { return col_word(x, j, kSouth); });
        build_line<-1>(l, [&](size_t j) -> uint64_t & { return col_word(x, j, kNorth); });
    }
    stops_.clear();
    if (grid.eight) build_stops(grid);
}

// The stop tiles, for the diagonal runs of 8-connected maps only: the
// kAcross bits a row word at a time, the kDown bits a column word at a
// time, each set bit sent to its tile's word (a row of tiles spans 64 rows
// and stays in the caches while its rows or columns are read).
void RunEnds::build_stops(const Grid &grid) {
    const int32_t rows = grid.height + 2;
    tiles_x_ = (size_t(grid.stride) + 63) / 64;
    assign_cells(stops_, tiles_x_ * ((size_t(rows) + 63) / 64) * 4 * 128, uint64_t(0));
    auto send = [&](uint64_t bits, int32_t x_base, int32_t y, int32_t dx, int32_t dy,
                    StopPart part) {
        for (; bits; bits &= bits - 1) put_stop(x_base + __builtin_ctzll(bits), y, dx, dy, part, true);
    };
    // Every row: the border rows stop everywhere (no step is legal there).
    for (int32_t y = 0; y < rows; ++y)
        for (size_t j = 1; j + 1 < row_words_; ++j) {
            const int32_t x_base = int32_t(j - 1) * 64; // the word's first position
            for (int f = 0; f < 4; ++f) {
                const int32_t dx = f & 1 ? 1 : -1, dy = f & 2 ? 1 : -1;
                const uint64_t across = ~row_word(y, j, kLegal + f) | row_word(y, j, dx > 0 ? kEast : kWest);
                send(across, x_base, y, dx, dy, kAcross);
            }
        }
    for (int32_t x = 1; x <= grid.width; ++x)
        for (size_t j = 1; j + 1 < col_words_; ++j) {
            const int32_t y_base = int32_t(j - 1) * 64;
            for (int dir = 0; dir < 2; ++dir) {
                const int32_t dy = dir ? -1 : 1;
                for (uint64_t bits = col_word(x, j, dir ? kNorth : kSouth); bits; bits &= bits - 1)
                    for (int32_t dx = -1; dx <= 1; dx += 2)
                        put_stop(x, y_base + __builtin_ctzll(bits), dx, dy, kDown, true);
            }
        }
}

void RunEnds::update(const Grid &grid, const BitGrid &bits, int32_t x0, int32_t y0, int32_t x1,
                     int32_t y1) noexcept {
    const JumpLines rows = bits.rows(), cols = bits.cols();
    const int32_t ylo = std::max(y0 - 1, 1), yhi = std::min(y1 + 1, grid.height);
    const int32_t xlo = std::max(x0 - 1, 1), xhi = std::min(x1 + 1, grid.width);
    // First the legal steps (a step reads its cell and three beside it),
    // then the runs. A flipped legal or row bit sets the kAcross stops it
    // enters, read from the row bits (the legal ones already final); a
    // flipped column bit is its kDown stop.
    for (int32_t y = ylo; y <= yhi; ++y) {
        const Line l = Line::of(rows, y);
        const size_t jlo = (uint32_t(xlo) + kLead) >> 6, jhi = (uint32_t(xhi) + kLead) >> 6;
        for (size_t j = jlo; j <= jhi; ++j) {
            uint64_t legal[4];
            legal_words(l, j, legal);
            for (int f = 0; f < 4; ++f) {
                uint64_t &w = row_word(y, j, kLegal + f);
                const uint64_t flipped = w ^ legal[f];
                w = legal[f];
                if (stops_.empty()) continue; // a 4-connected map
                const int32_t dx = f & 1 ? 1 : -1, dy = f & 2 ? 1 : -1;
                for_each_bit(flipped, j, [&](int32_t x) {
                    put_stop(x, y, dx, dy, kAcross, stops_across(x, y, dx, dy));
                });
            }
        }
    }
    // A changed cell is read by the runs of its own line and of the lines
    // either side (as a side cell).
    for (int32_t y = ylo; y <= yhi; ++y) {
        const Line l = Line::of(rows, y);
        for (int dir = 0; dir < 2; ++dir) {
            const int plane = dir ? kWest : kEast;
            const int32_t dx = dir ? -1 : 1;
            auto word = [&](size_t j) -> uint64_t & { return row_word(y, j, plane); };
            auto changed = [&](size_t j, uint64_t flipped) {
                if (stops_.empty()) return;
                for_each_bit(flipped, j, [&](int32_t x) {
                    for (int32_t dy = -1; dy <= 1; dy += 2)
                        put_stop(x, y, dx, dy, kAcross, stops_across(x, y, dx, dy));
                });
            };
            if (dir) repair_line<-1>(l, x0, x1, word, changed);
            else repair_line<1>(l, x0, x1, word, changed);
        }
    }
    for (int32_t x = xlo; x <= xhi; ++x) {
        const Line l = Line::of(cols, x);
        for (int dir = 0; dir < 2; ++dir) {
            const int plane = dir ? kNorth : kSouth;
            const int32_t dy = dir ? -1 : 1;
            auto word = [&](size_t j) -> uint64_t & { return col_word(x, j, plane); };
            auto changed = [&](size_t j, uint64_t flipped) {
                if (stops_.empty()) return;
                for_each_bit(flipped, j, [&](int32_t y) {
                    const bool on = (word(j) >> ((uint32_t(y) + kLead) & 63)) & 1;
                    for (int32_t dx = -1; dx <= 1; dx += 2) put_stop(x, y, dx, dy, kDown, on);
                });
            };
            if (dir) repair_line<-1>(l, y0, y1, word, changed);
            else repair_line<1>(l, y0, y1, word, changed);
        }
    }
}

} // namespace rsr
