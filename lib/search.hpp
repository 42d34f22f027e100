// SPDX-License-Identifier: MIT
// Per-query search state, owned by an rsr_path and reused across queries.
#pragma once

#include <cstdint>
#include <vector>

#include "rsr.h"

namespace rsr {

struct Grid;
struct Decomposition;

// Per-cell search record. A cell's record is meaningful only when its stamp
// equals the current search's open or closed stamp, so a new search starts
// by bumping the stamp instead of clearing the array.
struct NodeRecord {
    double g;
    uint32_t parent;
    uint32_t stamp;
};

// Binary min-heap on f with lazy deletion: an improved node is pushed again
// and its stale entry is skipped when popped (the node is closed by then).
// Ties on f go to the larger g, the deeper node, which on grids avoids
// expanding whole plateaus of equal f.
class OpenList {
public:
    struct Entry {
        double f;
        double g;
        uint32_t cell;
    };
    void clear() { heap_.clear(); }
    bool empty() const { return heap_.empty(); }
    void push(double f, double g, uint32_t cell);
    Entry pop();

private:
    static bool before(const Entry &a, const Entry &b) {
        return a.f < b.f || (a.f == b.f && a.g > b.g);
    }
    std::vector<Entry> heap_;
};

struct SearchScratch {
    std::vector<NodeRecord> nodes;
    OpenList open;
    uint32_t open_stamp = 0;
    uint32_t closed_stamp = 0;

    // Prepares for a search over `cells` cells: grows the array only when a
    // larger map comes along, otherwise just advances the stamps.
    void begin(size_t cells);
};

struct SearchResult {
    std::vector<rsr_point> points;
    double cost = 0.0;
    uint64_t expanded = 0;
    uint64_t generated = 0;
    void clear() {
        points.clear();
        cost = 0.0;
        expanded = 0;
        generated = 0;
    }
};

// Fills result.points and result.cost from the parent links of a finished
// search, unpacking each link (a grid move or a macro edge inside one
// rectangle) into grid steps.
void build_path(const Grid &grid, bool eight, uint32_t start, uint32_t goal,
                const SearchScratch &scratch, SearchResult &result);

// Both searches assume validated, free, distinct start and goal cells
// (padded indices) and return RSR_OK or RSR_ERR_NO_PATH.
rsr_status astar_search(const Grid &grid, bool eight, uint32_t start, uint32_t goal,
                        SearchScratch &scratch, SearchResult &result);

struct RsrSearchOptions {
    bool online_pruning;
};
rsr_status rsr_search(const Grid &grid, const Decomposition &dec, bool eight,
                      RsrSearchOptions options, uint32_t start, uint32_t goal,
                      SearchScratch &scratch, SearchResult &result);

// Appends the cells of a straight-line-optimal walk from a to b that stays
// inside their bounding box (diagonal steps first on 8-connected maps),
// excluding a, including b.
void append_walk(const Grid &grid, bool eight, uint32_t a, uint32_t b,
                 std::vector<rsr_point> &points);

} // namespace rsr
