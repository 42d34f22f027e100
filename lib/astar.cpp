// SPDX-License-Identifier: MIT
#include "astar.hpp"

#include "best_first.hpp"

namespace rsr {

rsr_status astar_search(const Grid &grid, uint32_t start, uint32_t goal, SearchScratch &scratch,
                        SearchResult &result) {
    int32_t offset[8];
    for (int m = 0; m < 8; ++m) offset[m] = grid.offset(m);
    const bool eight = grid.eight;
    return best_first_search(
        grid, start, goal, 1, scratch, result,
        [&](uint32_t u, int32_t ux, int32_t uy, double g, auto &relax) {
            for (uint32_t m = eight ? grid.legal_moves<true>(u) : grid.legal_moves<false>(u);
                 m != 0; m &= m - 1) {
                const int bit = __builtin_ctz(m);
                relax(u + uint32_t(offset[bit]), ux + kMoveDx[bit], uy + kMoveDy[bit],
                      g + kMoveCost[bit]);
            }
        });
}

} // namespace rsr
