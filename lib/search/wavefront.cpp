// SPDX-License-Identifier: MIT
#include "search/wavefront.hpp"

#include <algorithm>
#include <cstdlib>
#include <cstring>

#include "search/best_first.hpp"
#include "search/scratch.hpp"

namespace rsr {

namespace {

constexpr uint64_t kAll = ~uint64_t(0);
constexpr int32_t kNoWord = INT32_MAX; // a row's lo when it holds no seed

// The cells of `open` reachable from `seeds` (a subset of it) by steps
// towards higher bits through `open`. Adding the seeds to the open bits
// carries from a run's lowest seed to the run's end, and the exclusive or
// with the open bits keeps what the carry changed; the run's higher seeds,
// which the sum leaves as they were (so the exclusive or drops them), go
// back in by hand.
inline uint64_t flood_up(uint64_t seeds, uint64_t open) {
    return open & (((open + seeds) ^ open) | seeds);
}

// The same towards lower bits, where no carry runs: doubling shifts, each
// step moving the flood over as many open bits as the step before proved
// open in a row.
inline uint64_t flood_down(uint64_t g, uint64_t open) {
    g |= open & (g >> 1);
    open &= open >> 1;
    g |= open & (g >> 2);
    open &= open >> 2;
    g |= open & (g >> 4);
    open &= open >> 4;
    g |= open & (g >> 8);
    open &= open >> 8;
    g |= open & (g >> 16);
    open &= open >> 16;
    return g | (open & (g >> 32));
}

// Bits set, by halves (the library is built for every x86-64, where
// __builtin_popcountll is a call).
inline uint64_t bits_set(uint64_t v) {
    v -= (v >> 1) & 0x5555555555555555u;
    v = (v & 0x3333333333333333u) + ((v >> 2) & 0x3333333333333333u);
    v = (v + (v >> 4)) & 0x0f0f0f0f0f0f0f0fu;
    return (v * 0x0101010101010101u) >> 56;
}

void clear_seeds(WaveScratch::Seeds &sd, int32_t words) {
    if (sd.ymax < 0) return;
    for (int32_t i = sd.ymin >> 6; i <= sd.ymax >> 6; ++i) {
        for (uint64_t m = sd.rows[size_t(i)]; m; m &= m - 1) {
            const size_t y = size_t(i) * 64 + size_t(__builtin_ctzll(m));
            std::memset(&sd.bits[y * size_t(words) + size_t(sd.lo[y])], 0,
                        sizeof(uint64_t) * size_t(sd.hi[y] - sd.lo[y] + 1));
            sd.lo[y] = kNoWord;
            sd.hi[y] = -1;
        }
        sd.rows[size_t(i)] = 0;
    }
    sd.ymin = INT32_MAX;
    sd.ymax = -1;
}

// The first row from y on (downward: y, y + 1, ..., at most `last`) that
// has seeds, or -1.
int32_t next_row_down(const WaveScratch::Seeds &sd, int32_t y, int32_t last) {
    if (y > last) return -1;
    int32_t i = y >> 6;
    uint64_t m = sd.rows[size_t(i)] & (kAll << (y & 63));
    while (!m) {
        if (++i > last >> 6) return -1;
        m = sd.rows[size_t(i)];
    }
    const int32_t r = i * 64 + __builtin_ctzll(m);
    return r <= last ? r : -1;
}

// The same upward: y, y - 1, ..., at least `last`.
int32_t next_row_up(const WaveScratch::Seeds &sd, int32_t y, int32_t last) {
    if (y < last) return -1;
    int32_t i = y >> 6;
    uint64_t m = sd.rows[size_t(i)] & (kAll >> (63 - (y & 63)));
    while (!m) {
        if (--i < last >> 6) return -1;
        m = sd.rows[size_t(i)];
    }
    const int32_t r = i * 64 + 63 - __builtin_clzll(m);
    return r >= last ? r : -1;
}

// Sets ymin and ymax from the rows' bits (the passes mark rows only: two
// fewer writes for every row they reach).
void settle_rows(WaveScratch::Seeds &sd) {
    sd.ymin = INT32_MAX;
    sd.ymax = -1;
    const int32_t n = int32_t(sd.rows.size());
    for (int32_t i = 0; i < n; ++i)
        if (const uint64_t m = sd.rows[size_t(i)]) {
            sd.ymin = std::min(sd.ymin, i * 64 + __builtin_ctzll(m));
            sd.ymax = i * 64 + 63 - __builtin_clzll(m);
        }
}

// One layer's passes over a scratch.
class Wave {
public:
    Wave(const BitGrid &bits, WaveScratch &s)
        : lines_(bits.rows()), s_(s), words_(s.words), gy_(s.gy), gw_(s.gx >> 6),
          west_of_goal_((s.gx & 63) == 63 ? kAll : (uint64_t(1) << ((s.gx & 63) + 1)) - 1),
          east_of_goal_(kAll << (s.gx & 63)) {}

    // Computes layer s.layer from its seeds, which it consumes, and seeds
    // the next one.
    void layer() {
        seeds_ = &s_.seeds[s_.current];
        next_ = &s_.seeds[s_.current ^ 1];
        bit0_ = (s_.layer & 1) ? kAll : 0;
        bit1_ = (s_.layer & 2) ? kAll : 0;
        // North of the goal a pass runs south, south of it north, each row
        // flooded east west of the goal and west east of it. The goal's row
        // and column belong to both quadrants beside them: the first flood
        // to reach a cell there takes it, and from it the steps towards the
        // goal are the same in both.
        pass<true>();
        pass<false>();
        settle_rows(*next_);
        s_.current ^= 1;
    }

private:
    uint64_t open(size_t row_word) const {
        return ~lines_.words[row_word * JumpLines::kWords + JumpLines::kWall];
    }
    // The cells of word i (row-major) open and not reached yet.
    uint64_t fresh(size_t i) const { return open(i) & ~s_.cells[i * 3]; }
    // The part of word w west of the goal's column (the column included),
    // and east of it.
    uint64_t west_part(int32_t w) const { return w < gw_ ? kAll : w == gw_ ? west_of_goal_ : 0; }
    uint64_t east_part(int32_t w) const { return w > gw_ ? kAll : w == gw_ ? east_of_goal_ : 0; }

    void mark(int32_t y, int32_t a, int32_t b) {
        WaveScratch::Seeds &n = *next_;
        n.lo[size_t(y)] = std::min(n.lo[size_t(y)], a);
        n.hi[size_t(y)] = std::max(n.hi[size_t(y)], b);
        n.rows[size_t(y) >> 6] |= uint64_t(1) << (y & 63);
    }

    // Word w of row y reached the cells r: they join the layer, and every
    // open, unreached cell one step away from the goal beside one of them
    // seeds the next layer. What went to this row, the row north and the
    // row south is or-ed into same, north and south.
    void reach(int32_t y, int32_t w, uint64_t r, uint64_t &same, uint64_t &north, uint64_t &south) {
        const size_t i = size_t(y) * size_t(words_) + size_t(w);
        uint64_t *c = &s_.cells[i * 3];
        c[0] |= r;
        c[1] |= r & bit0_;
        c[2] |= r & bit1_;
        uint64_t *nb = &next_->bits[i];
        // West of the goal a step west is away from it, east of it east.
        const uint64_t w_part = r & west_part(w), e_part = r & east_part(w);
        const uint64_t along = ((w_part >> 1) | (e_part << 1)) & fresh(i);
        nb[0] |= along;
        same |= along;
        // Into the words beside: never at a row's ends, whose border
        // cells are never reached.
        if (w_part & 1) {
            const uint64_t t = (uint64_t(1) << 63) & fresh(i - 1);
            nb[-1] |= t;
            same |= t;
        }
        if (e_part >> 63) {
            const uint64_t t = 1 & fresh(i + 1);
            nb[1] |= t;
            same |= t;
        }
        const size_t row = size_t(words_);
        if (y <= gy_) {
            const uint64_t t = r & fresh(i - row);
            nb[-ptrdiff_t(row)] |= t;
            north |= t;
        }
        if (y >= gy_) {
            const uint64_t t = r & fresh(i + row);
            nb[row] |= t;
            south |= t;
        }
    }

    // One part of a row: the words a..b (with the goal's word masked to
    // the part's side), flooded from the part's seeds in the row, from the
    // cells it reached in the row before (`carry`, zero outside clo..chi on
    // entry, nonzero only inside the new clo..chi on return) and on while
    // the flood runs over a word's end, towards the goal's column.
    template <bool kEast>
    void flood_part(int32_t y, int32_t a, int32_t b, uint64_t *carry, int32_t &clo, int32_t &chi,
                    uint64_t &same, uint64_t &north, uint64_t &south) {
        const size_t base = size_t(y) * size_t(words_);
        const uint64_t *seeds = &seeds_->bits[base];
        int32_t nlo = kNoWord, nhi = -1;
        uint64_t in = 0; // flooded over from the word before
        if (kEast) {
            for (int32_t w = a; w <= b || (in && w <= gw_); ++w) {
                uint64_t o = fresh(base + size_t(w));
                if (w == gw_) o &= west_of_goal_;
                const uint64_t s = (carry[w] | seeds[w] | in) & o;
                const uint64_t r = s ? flood_up(s, o) : 0;
                in = r >> 63;
                carry[w] = r;
                if (r) {
                    reach(y, w, r, same, north, south);
                    nlo = std::min(nlo, w);
                    nhi = w;
                }
            }
        } else {
            for (int32_t w = b; w >= a || (in && w >= gw_); --w) {
                uint64_t o = fresh(base + size_t(w));
                if (w == gw_) o &= east_of_goal_;
                const uint64_t s = (carry[w] | seeds[w] | (in << 63)) & o;
                const uint64_t r = s ? flood_down(s, o) : 0;
                in = r & 1;
                carry[w] = r;
                if (r) {
                    reach(y, w, r, same, north, south);
                    nhi = std::max(nhi, w);
                    nlo = w;
                }
            }
        }
        clo = nlo;
        chi = nhi;
    }

    // The closure of the seeds north of the goal's row (kSouth; the row
    // included) or south of it, under steps towards the goal: row by row
    // towards the goal's row, each row's part west of the goal's column
    // flooded east from its seeds and from the cells that part reached in
    // the row before, the part east of it west. Consumes the seeds of the
    // rows it visits, which are all those with seeds on its side.
    template <bool kSouth>
    void pass() {
        WaveScratch::Seeds &sd = *seeds_;
        int32_t y = kSouth ? next_row_down(sd, std::max(sd.ymin, 0), gy_)
                           : next_row_up(sd, std::min(sd.ymax, s_.rows - 1), gy_);
        if (y < 0) return;
        // Each part's flood from the row before, by word.
        uint64_t *east = s_.carry.data(), *west = east + words_;
        int32_t elo = kNoWord, ehi = -1, wlo = kNoWord, whi = -1;
        int32_t first = INT32_MAX, last = -1;     // rows reached
        uint64_t swept_rows = 0, swept_words = 0; // the probes' work, kept out of memory
        for (;;) {
            const int32_t lo = sd.lo[size_t(y)], hi = sd.hi[size_t(y)];
            uint64_t same = 0, north = 0, south = 0;
            // The words to flood: those with seeds or with cells reached
            // just before, each part on its side of the goal's column.
            const int32_t ea = std::min(elo, lo), eb = std::min(std::max(ehi, hi), gw_);
            if (ea <= eb) flood_part<true>(y, ea, eb, east, elo, ehi, same, north, south);
            const int32_t wa = std::max(std::min(wlo, lo), gw_), wb = std::max(whi, hi);
            if (wa <= wb) flood_part<false>(y, wa, wb, west, wlo, whi, same, north, south);
            ++swept_rows;
            swept_words += uint64_t(std::max(eb - ea + 1, 0) + std::max(wb - wa + 1, 0));
            if (hi >= 0) {
                std::fill(&sd.bits[size_t(y) * size_t(words_) + size_t(lo)],
                          &sd.bits[size_t(y) * size_t(words_) + size_t(hi) + 1], uint64_t(0));
                sd.lo[size_t(y)] = kNoWord;
                sd.hi[size_t(y)] = -1;
                sd.rows[size_t(y) >> 6] &= ~(uint64_t(1) << (y & 63));
            }
            const int32_t nlo = std::min(elo, wlo), nhi = std::max(ehi, whi);
            if (nhi >= 0) {
                first = std::min(first, y);
                last = std::max(last, y);
                if (same) mark(y, std::max(0, nlo - 1), std::min(words_ - 1, nhi + 1));
                if (north) mark(y - 1, nlo, nhi);
                if (south) mark(y + 1, nlo, nhi);
            }
            if (y == gy_) break;
            if (nhi >= 0) y += kSouth ? 1 : -1;
            else {
                y = kSouth ? next_row_down(sd, y + 1, gy_) : next_row_up(sd, y - 1, gy_);
                if (y < 0) break;
            }
        }
        for (int32_t w = elo; w <= ehi; ++w) east[w] = 0;
        for (int32_t w = wlo; w <= whi; ++w) west[w] = 0;
        s_.swept_rows += swept_rows;
        s_.swept_words += swept_words;
        s_.reached_min = std::min(s_.reached_min, first);
        s_.reached_max = std::max(s_.reached_max, last);
    }

    const JumpLines lines_;
    WaveScratch &s_;
    const int32_t words_, gy_, gw_;
    const uint64_t west_of_goal_, east_of_goal_;
    WaveScratch::Seeds *seeds_ = nullptr, *next_ = nullptr;
    uint64_t bit0_ = 0, bit1_ = 0;
};

void size_seeds(WaveScratch::Seeds &sd, size_t words, size_t rows) {
    sd.bits.assign(words * rows, 0);
    sd.lo.assign(rows, kNoWord);
    sd.hi.assign(rows, -1);
    sd.rows.assign((rows + 63) / 64, 0);
    sd.ymin = INT32_MAX;
    sd.ymax = -1;
}

// The layer (mod 4) of a reached cell.
unsigned layer_of(const WaveScratch &s, int32_t x, int32_t y) {
    const size_t i = (size_t(y) * size_t(s.words) + size_t(x >> 6)) * 3;
    const uint64_t bit = uint64_t(1) << (x & 63);
    return ((s.cells[i + 1] & bit) ? 1u : 0u) | ((s.cells[i + 2] & bit) ? 2u : 0u);
}

uint64_t count_reached(const WaveScratch &s) {
    uint64_t n = 0;
    if (s.reached_max < 0) return 0;
    const size_t from = size_t(s.reached_min) * size_t(s.words),
                 to = size_t(s.reached_max + 1) * size_t(s.words);
    for (size_t i = from; i < to; ++i) n += bits_set(s.cells[i * 3]);
    return n;
}

bool reached(const WaveScratch &s, int32_t x, int32_t y) {
    return (s.cells[(size_t(y) * size_t(s.words) + size_t(x >> 6)) * 3] >> (x & 63)) & 1;
}

// The path from the goal, reached in the last layer, back to the start:
// each step onto a reached neighbour whose g is one less. g = f - h, so a
// neighbour one step farther from the goal must be in the same layer and
// one nearer in the layer before; every reached neighbour is within one
// layer of the cell (f changes by 0 or 2 a step), so the layer mod 4
// tells. Keeping to the direction of the step before where it can, the
// path turns no more than it must along the way it takes.
void walk_back(const Grid &grid, const WaveScratch &s, uint32_t cost, SearchResult &result) {
    result.points.clear();
    result.points.resize(size_t(cost) + 1);
    rsr_point *end = result.points.data() + cost + 1;
    int32_t x = s.gx, y = s.gy;
    unsigned layer = s.layer - 1; // the goal's
    int dir = 0;
    *--end = {x - 1, y - 1};
    for (uint32_t g = cost; g > 0; --g) {
        const int32_t h = std::abs(x - s.gx) + std::abs(y - s.gy);
        int chosen = -1;
        unsigned chosen_layer = 0;
        for (int t = 0; t < 4 && chosen < 0; ++t) {
            const int d = (dir + t) & 3;
            const int32_t nx = x + kMoveDx[d], ny = y + kMoveDy[d];
            if (grid.blocked[size_t(ny) * size_t(grid.stride) + size_t(nx)] || !reached(s, nx, ny))
                continue;
            const int32_t nh = std::abs(nx - s.gx) + std::abs(ny - s.gy);
            const unsigned want = nh > h ? layer : layer - 1;
            if (layer_of(s, nx, ny) == (want & 3)) chosen = d, chosen_layer = want;
        }
        // Some neighbour always qualifies: the one before the cell on the
        // shortest path the layers found.
        x += kMoveDx[chosen];
        y += kMoveDy[chosen];
        layer = chosen_layer;
        dir = chosen;
        *--end = {x - 1, y - 1};
    }
    result.cost = double(cost);
}

} // namespace

void wavefront_begin(const Grid &grid, const BitGrid &bits, uint32_t start, uint32_t goal,
                     SearchScratch &scratch) {
    WaveScratch &s = scratch.wave;
    const int32_t words = int32_t(bits.rows().per_line), rows = grid.height + 2;
    if (s.words != words || s.rows != rows) {
        // Another map's size: everything afresh (may throw; the scratch is
        // then sized for none, and the next query sizes it again).
        s.words = s.rows = 0;
        s.cells.assign(size_t(words) * size_t(rows) * 3, 0);
        for (WaveScratch::Seeds &sd : s.seeds) size_seeds(sd, size_t(words), size_t(rows));
        s.carry.assign(2 * size_t(words), 0);
        s.words = words;
        s.rows = rows;
    } else {
        // What the last search left: its rows of reached cells, its seeds
        // (a sliced search may have stopped anywhere).
        if (s.reached_max >= 0)
            std::memset(&s.cells[size_t(s.reached_min) * size_t(words) * 3], 0,
                        sizeof(uint64_t) * 3 * size_t(words) *
                            size_t(s.reached_max - s.reached_min + 1));
        for (WaveScratch::Seeds &sd : s.seeds) clear_seeds(sd, words);
    }
    s.reached_min = INT32_MAX;
    s.reached_max = -1;
    s.start = start;
    s.goal = goal;
    s.gx = int32_t(goal % uint32_t(grid.stride));
    s.gy = int32_t(grid.row_of(goal));
    s.layer = 0;
    s.current = 0;
    s.generated = 0;
    s.swept_rows = s.swept_words = 0;
    const int32_t sx = int32_t(start % uint32_t(grid.stride)), sy = int32_t(grid.row_of(start));
    WaveScratch::Seeds &sd = s.seeds[0];
    sd.bits[size_t(sy) * size_t(words) + size_t(sx >> 6)] |= uint64_t(1) << (sx & 63);
    sd.lo[size_t(sy)] = sd.hi[size_t(sy)] = sx >> 6;
    sd.rows[size_t(sy) >> 6] |= uint64_t(1) << (sy & 63);
    sd.ymin = sd.ymax = sy;
    scratch.start = start;
    scratch.goal = goal;
    scratch.expanded = scratch.generated = 0;
}

rsr_status wavefront_resume(const Grid &grid, const BitGrid &bits, SearchScratch &scratch,
                            SearchResult &result, uint64_t budget) {
    WaveScratch &s = scratch.wave;
    Wave wave(bits, s);
    const uint64_t deadline = budget == kUnlimited ? 0 : scratch.deadline_ns;
    rsr_status status = RSR_IN_PROGRESS;
    for (uint64_t done = 0; status == RSR_IN_PROGRESS; ++done) {
        // The clock is read every kClockEvery layers, as the other searches
        // read it every kClockEvery expansions.
        if (done == budget ||
            (deadline && done > 0 && done % kClockEvery == 0 && monotonic_ns() >= deadline))
            break;
        wave.layer();
        ++s.layer;
        if (reached(s, s.gx, s.gy)) status = RSR_OK;
        else if (s.seeds[s.current].ymax < 0) status = RSR_ERR_NO_PATH;
    }
    // The cells reached, counted once the search is over (a count by
    // word in the sweeps cost 7% of a search where layers are thin).
    if (status != RSR_IN_PROGRESS) s.generated = count_reached(s);
    scratch.expanded = result.expanded = s.layer;
    scratch.generated = result.generated = s.generated;
    if (scratch.count_work) scratch.work.scans = s.swept_rows, scratch.work.words = s.swept_words;
    if (status == RSR_OK) {
        const uint32_t h0 = uint32_t(std::abs(int32_t(s.start % uint32_t(grid.stride)) - s.gx) +
                                     std::abs(int32_t(grid.row_of(s.start)) - s.gy));
        walk_back(grid, s, h0 + 2 * (s.layer - 1), result);
    }
    return status;
}

rsr_status wavefront_search(const Grid &grid, const BitGrid &bits, uint32_t start, uint32_t goal,
                            SearchScratch &scratch, SearchResult &result) {
    wavefront_begin(grid, bits, start, goal, scratch);
    return wavefront_resume(grid, bits, scratch, result, kUnlimited);
}

} // namespace rsr
