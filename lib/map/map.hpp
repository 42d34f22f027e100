// SPDX-License-Identifier: MIT
// The map behind an rsr_map handle: the grid and what librsr builds on it,
// with everything that changes them (lib/map/map.cpp). Copying an rsr_map
// copies all of it.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "base/bitgrid.hpp"
#include "structures/blocks.hpp"
#include "structures/components.hpp"
#include "structures/decomposition.hpp"
#include "base/grid.hpp"
#include "structures/landmarks.hpp"
#include "rsr.h"
#include "structures/run_ends.hpp"
#include "map/probes.hpp"
#include "search/searches.hpp"
#include "search/view.hpp"

struct rsr_map; // below

namespace rsr {

// The per-map switches of rsr_option.
struct MapOptions {
    bool perimeter_reduction = true;
    bool online_pruning = true;
    bool merge = true;
    bool run_ends = true;            // RSR_OPTION_RUN_ENDS: rsr_preprocess builds them (JPS+)
    bool parallel_preprocess = true; // RSR_OPTION_PARALLEL_PREPROCESS
    bool rectangles = true;          // RSR_OPTION_RECTANGLES: rsr_preprocess decomposes (RSR)
    bool landmarks = true;           // RSR_OPTION_LANDMARKS: rsr_preprocess places landmarks
};

// What rsr_preprocess builds: the decomposition or not, the run ends or not.
struct BuildOptions {
    DecompositionOptions dec;
    bool run_ends;
    bool parallel; // may use a second thread (large maps only)
    bool rectangles;
    bool landmarks;
};

// What the whole map may hold, with everything its default search needs,
// in bytes a cell: the landmarks take what is left (the memory bound of
// doc/design.md).
constexpr uint64_t kMapBytesPerCell = 16;

// The enabled agent sizes above 1 and their views (lib/map/agents.hpp);
// size 1 is the map itself. Value members only, so that copying the map
// copies them.
struct AgentViews {
    std::vector<int> sizes;     // enabled sizes, in 2..RSR_MAX_AGENT_SIZE
    std::vector<rsr_map> views; // views[i] serves sizes[i]

    // The index of size k in sizes, or -1.
    int slot(int k) const;
    uint64_t memory_bytes() const;
};

// rsr_map_maintain's probe run under way, if any: not copied with its map
// (a copy maintained starts its own), dropped by an update.
struct ProbesUnderWay {
    std::unique_ptr<ProbeRun> run;
    ProbesUnderWay() noexcept;
    ~ProbesUnderWay();
    ProbesUnderWay(const ProbesUnderWay &) noexcept : ProbesUnderWay() {}
    ProbesUnderWay &operator=(const ProbesUnderWay &) noexcept;
    ProbesUnderWay(ProbesUnderWay &&) noexcept;
    ProbesUnderWay &operator=(ProbesUnderWay &&) noexcept;
};

// rsr_map_maintain's block tree built aside, if one is under way: not
// copied with its map, started again by an update.
struct TreeBuildUnderWay {
    std::unique_ptr<BlockTreeBuild> build;
    TreeBuildUnderWay() noexcept = default;
    TreeBuildUnderWay(const TreeBuildUnderWay &) noexcept {}
    TreeBuildUnderWay &operator=(const TreeBuildUnderWay &) noexcept {
        build.reset();
        return *this;
    }
    TreeBuildUnderWay(TreeBuildUnderWay &&) noexcept = default;
    TreeBuildUnderWay &operator=(TreeBuildUnderWay &&) noexcept = default;
    void restart() noexcept {
        if (build) build->restart();
    }
    size_t memory_bytes() const { return build ? build->memory_bytes() : 0; }
};

// The work rsr_map_maintain does between two looks at the clock, in the
// units of Landmarks::recompute and BlockTreeBuild::step (0.02-0.15 ms
// on the benchmark machine: doc/dynamic.md).
constexpr size_t kMaintainUnits = 4096;

} // namespace rsr

struct rsr_map {
    rsr::Grid grid;    // with its neighbourhood
    rsr::BitGrid bits; // the grid as bit lines, for jump point search; kept by update()
    // How each straight run ends (lib/structures/run_ends.hpp), for RSR_ALGORITHM_JPS_PLUS:
    // empty until rsr_preprocess, then kept by update().
    rsr::RunEnds run_ends;
    rsr::MapOptions options;
    uint64_t free_cells = 0;
    uint64_t preprocess_ns = 0;
    // Local repairs since the last full build: rsr_preprocess rebuilds from
    // scratch when there were any (compaction).
    uint64_t updates_since_build = 0;
    // A single changed cell whose neighbourhood (the rectangles within the
    // repair margin) covers at most this many cells is repaired by
    // re-covering it, as a block is: cheap there, and it keeps the
    // decomposition close to a fresh one. Beyond it, split or merge.
    // (A field so that tests can force either path.)
    uint64_t recover_cells = 256;
    // How many landmarks rsr_preprocess places: below 0, as many as
    // kMapBytesPerCell leaves room for (a field so that tests can place
    // them on maps too small for any).
    int landmarks_wanted = -1;
    // Empty until rsr_preprocess (which engages it: the map is then
    // preprocessed); built unless RSR_OPTION_RECTANGLES is off, and RSR
    // then searches the reduced graph.
    std::optional<rsr::Decomposition> dec;
    // The decomposition's block tree (lib/structures/blocks.hpp), built with it and
    // repaired with it by every update; rsr_map_maintain builds it again
    // once repairs have coarsened it (or cleared it).
    rsr::BlockTree blocks;
    // Whether the probes kept the tree's waypoints (BlockTree::steering),
    // for a tree built again; how long the last build took; and the tree
    // rsr_map_maintain builds aside, a step at a time.
    bool tree_steers = true;
    uint64_t tree_build_ns = 0;
    rsr::TreeBuildUnderWay tree_build;
    // rsr_map_maintain's step, in counted units (a field so that tests can
    // cut a small map's work into many steps).
    size_t maintain_units = rsr::kMaintainUnits;
    // Whether updates changed the map since the probes chose
    // default_algorithm: rsr_map_maintain lets them choose again on the map
    // as it is now, a probe query at a time (the longest probe_ns), in a
    // run that an update starts again.
    bool choice_stale = false;
    uint64_t probe_ns = 0;
    rsr::ProbesUnderWay probes;
    // Changes when rsr_map_maintain builds the tree again or computes a
    // landmark in use again, which does not change `version`: only the
    // searches pruned by the tree read them.
    uint64_t pruning_version = 0;
    // The landmarks of RSR_ALGORITHM_JPS_LANDMARKS (lib/structures/landmarks.hpp),
    // placed by rsr_preprocess and repaired by every update.
    rsr::Landmarks landmarks;
    // The decomposition RSR searches and updates repair, or nullptr.
    const rsr::Decomposition *rectangles() const { return dec && dec->built() ? &*dec : nullptr; }
    // What the searches read of this map (lib/search/view.hpp).
    rsr::SearchView search_view() const {
        return {grid,   bits,      dec ? &*dec : nullptr, run_ends,
                blocks, landmarks, options.online_pruning};
    }
    // What RSR_ALGORITHM_AUTO runs: jump point search until rsr_preprocess,
    // then whichever of JPS, JPS+, JPS pruned (with landmarks or without),
    // RSR, A* and the wavefront answered probe
    // queries fastest (rsr::fastest_algorithm in lib/map/probes.cpp).
    int default_algorithm = RSR_ALGORITHM_JPS;
    // What a query asking for `algorithm` runs now: AUTO the default, and
    // a search without what it wants the search it falls back to (the
    // table's rules, lib/search/searches.cpp: JPS with landmarks is JPS
    // pruned while there are none, JPS pruned is JPS+ while an update has
    // cleared the block tree, the wavefront is JPS on 8-connected maps).
    int resolve(int algorithm) const {
        if (algorithm == RSR_ALGORITHM_AUTO) algorithm = default_algorithm;
        return rsr::resolve_search(algorithm, search_view());
    }
    // The views for agents larger than one cell (lib/map/agents.cpp): each one
    // an rsr_map of its own, kept in step with this one by preprocess(),
    // set_option() and update().
    rsr::AgentViews agents;
    // Connected components of the free cells (lib/structures/components.hpp).
    rsr::Components components;
    // Changes whenever anything a search reads changes (cells, structures,
    // options); unique across maps, so a copy shares it until either
    // changes. A time-sliced search checks it between steps.
    uint64_t version;

    explicit rsr_map(rsr::Grid g);

    // Builds the decomposition, or rebuilds it after updates; a no-op on a
    // map already built and unchanged. On failure (it may throw) the map is
    // as it was.
    void preprocess();

    // The option's slot, nullptr for a key rsr_option does not have.
    bool *option(int key);
    const bool *option(int key) const { return const_cast<rsr_map *>(this)->option(key); }
    // Sets a known option. One the decomposition depends on rebuilds it
    // first, so a failure (it may throw) leaves option and map as they were.
    void set_option(int key, bool value);

    // Sets a width x height block of cells at (x, y), inside the map, from
    // row-major bytes (nonzero = blocked), and repairs what depends on them.
    // Everything is allocated before anything changes, so a failure (it
    // may throw) leaves the map exactly as it was.
    void update(int32_t x, int32_t y, int32_t width, int32_t height, const uint8_t *blocked);

    // Brings back what updates left less than fresh, this map's and its
    // agent views': landmarks computed again, then block trees built
    // again, then the probes' choice, in steps of kMaintainUnits of counted
    // work (a probe: one query), one step at least and then more while
    // max_ns lasts; true when nothing is left. What it builds does not
    // depend on max_ns. May throw std::bad_alloc (reserving the landmarks'
    // heaps on a copied map, or a tree's arrays: that build starts again),
    // or in a landmark's Dijkstra, which then drops that landmark.
    bool maintain(uint64_t max_ns);
    // Its last step: goes on with the probes that choose default_algorithm
    // again (started first if none are under way), while more(ns) says
    // there is time for one of about ns; true once they have chosen. May
    // throw: then the run starts again at the next call.
    bool choose_again(const std::function<bool(uint64_t)> &more);

    // Bytes held: the grid and everything built on it, agent views included.
    uint64_t memory_bytes() const;

    // Agent sizes (lib/map/agents.cpp). Enabling size k (2..RSR_MAX_AGENT_SIZE)
    // builds its view, preprocessed when this map is; 1 is this map. On
    // failure (it may throw) the map is as it was.
    void enable_agent_size(int k);
    // Frees size k's view; false when it was not enabled.
    bool disable_agent_size(int k);
    // The map a size-k agent searches: this one for k = 1, nullptr for a
    // size not enabled.
    const rsr_map *agent_view(int k) const;

    // An update in two halves, so that this map and its views change all
    // together or not at all: plan_update allocates (it may throw) and
    // changes nothing but capacities; apply_update cannot fail.
    struct UpdatePlan {
        std::vector<uint32_t> changed;
        std::vector<int32_t> doomed;
        rsr::Rect box;
        bool local = false; // one cell split or merged in place, no re-cover
        rsr::CoverScratch scratch;
    };
    // The plan of this map's last update, kept so that the next one reuses
    // its room (the cells, the rectangles, the cover's scratch: seven
    // allocations an update) unless it was large; a copy of the map starts
    // with none.
    struct KeptPlan {
        std::unique_ptr<UpdatePlan> plan;
        KeptPlan() = default;
        KeptPlan(const KeptPlan &) noexcept {}
        KeptPlan &operator=(const KeptPlan &) noexcept {
            plan.reset();
            return *this;
        }
        KeptPlan(KeptPlan &&) noexcept = default;
        KeptPlan &operator=(KeptPlan &&) noexcept = default;
    };
    KeptPlan kept_plan;
    // For the block tree's repair: what an update's repair of the
    // decomposition changed, and the rectangles beside each cell it frees.
    // Filled by plan_update, used by apply_update, kept between updates.
    rsr::ChangeLog tree_log;
    // False when no cell changes (the plan is then empty).
    bool plan_update(int32_t x, int32_t y, int32_t width, int32_t height, const uint8_t *blocked,
                     UpdatePlan &plan);
    void apply_update(UpdatePlan &plan) noexcept;
    // Asks for the cache lines an update of padded cell c reads first.
    void prefetch_cell(uint32_t c) const noexcept;

    // A decomposition built aside, with its build time.
    struct Fresh {
        rsr::Decomposition dec;
        rsr::BlockTree blocks;
        rsr::RunEnds run_ends;
        rsr::Landmarks landmarks;
        int algorithm = RSR_ALGORITHM_JPS; // what AUTO will run with it
        uint64_t ns = 0;                   // build and probes
        uint64_t tree_ns = 0;              // the block tree's build
        uint64_t probe_ns = 0;             // the longest probe query
    };

private:
    rsr::BuildOptions build_options() const {
        return {{options.perimeter_reduction, options.merge},
                options.run_ends,
                options.parallel_preprocess,
                options.rectangles,
                options.landmarks};
    }
    // Bytes held with these structures in place of the map's own, agent
    // views left out.
    uint64_t bytes_with(const rsr::RunEnds &ends, const rsr::Decomposition *d,
                        const rsr::BlockTree &tree, const rsr::Landmarks &marks) const;
    bool needs_build() const { return !dec || updates_since_build != 0; }
    // Whether updates repaired (or cleared) the block tree since its build.
    bool tree_stale() const { return rectangles() && (!blocks.built() || blocks.repaired()); }
    Fresh build_aside(rsr::BuildOptions opts) const;
    void install(Fresh &&fresh) noexcept;
    // The views' halves of preprocess/set_option and update (lib/map/agents.cpp).
    std::vector<std::optional<Fresh>> build_agent_views(rsr::BuildOptions opts, bool all) const;
    void install_agent_views(std::vector<std::optional<Fresh>> &fresh) noexcept;
    std::vector<UpdatePlan> plan_agent_updates(int32_t x, int32_t y, int32_t width, int32_t height,
                                               const uint8_t *blocked);
    void apply_agent_updates(std::vector<UpdatePlan> &plans) noexcept;
};
