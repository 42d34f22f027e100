// SPDX-License-Identifier: MIT
#include "astar.hpp"

#include "best_first.hpp"

namespace rsr {

rsr_status astar_search(const Grid &grid, uint32_t start, uint32_t goal, SearchScratch &scratch,
                        SearchResult &result) {
    return by_neighbourhood(grid, [&](auto eight) {
        constexpr bool kEight = decltype(eight)::value;
        // A* fills whole regions: the paged table.
        return best_first_search<kEight, PagedRecords>(
            grid, start, goal, 1, scratch, result,
            [&](uint32_t u, int32_t ux, int32_t uy, double g, uint32_t, auto &relax) {
                grid.for_each_legal_move<kEight>(u, [&](int m) {
                    relax(u + uint32_t(grid.offset(m)), ux + kMoveDx[m], uy + kMoveDy[m],
                          g + kMoveCost[m]);
                });
            });
    });
}

} // namespace rsr
