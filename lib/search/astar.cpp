// SPDX-License-Identifier: MIT
#include "search/astar.hpp"

#include "search/best_first.hpp"

namespace rsr {

rsr_status astar_resume(const Grid &grid, SearchScratch &scratch, SearchResult &result,
                        uint64_t budget) {
    return by_neighbourhood(grid, [&](auto eight) {
        constexpr bool kEight = decltype(eight)::value;
        // A* fills whole regions: the paged table.
        return best_first_resume<kEight, PagedRecords>(
            grid, scratch, result, budget,
            [&](uint32_t u, int32_t ux, int32_t uy, double g, uint32_t, auto &relax) {
                grid.for_each_legal_move<kEight>(u, [&](int m) {
                    relax(u + uint32_t(grid.offset(m)), ux + kMoveDx[m], uy + kMoveDy[m],
                          g + kMoveCost[m]);
                });
            });
    });
}

void astar_begin(const Grid &grid, uint32_t start, uint32_t goal, SearchScratch &scratch) {
    by_neighbourhood(grid, [&](auto eight) {
        best_first_begin<decltype(eight)::value, PagedRecords>(grid, start, goal, 1, scratch);
    });
}

rsr_status astar_search(const Grid &grid, uint32_t start, uint32_t goal, SearchScratch &scratch,
                        SearchResult &result) {
    astar_begin(grid, start, goal, scratch);
    return astar_resume(grid, scratch, result, kUnlimited);
}

} // namespace rsr
