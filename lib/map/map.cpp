// SPDX-License-Identifier: MIT
// What a map does: construction, preprocessing, options, updates.
#include "map/map.hpp"

#include "base/beside.hpp"
#include "map/probes.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <vector>

using rsr::Decomposition;
using rsr::Rect;

namespace {

uint64_t next_version() {
    static std::atomic<uint64_t> counter{0};
    return counter.fetch_add(1, std::memory_order_relaxed) + 1;
}

uint64_t elapsed_ns(std::chrono::steady_clock::time_point since) {
    return uint64_t(std::chrono::duration_cast<std::chrono::nanoseconds>(
                        std::chrono::steady_clock::now() - since)
                        .count());
}

} // namespace

rsr::ProbesUnderWay::ProbesUnderWay() noexcept = default;
rsr::ProbesUnderWay::~ProbesUnderWay() = default;
rsr::ProbesUnderWay::ProbesUnderWay(ProbesUnderWay &&) noexcept = default;
rsr::ProbesUnderWay &rsr::ProbesUnderWay::operator=(ProbesUnderWay &&) noexcept = default;
rsr::ProbesUnderWay &rsr::ProbesUnderWay::operator=(const ProbesUnderWay &) noexcept {
    run.reset();
    return *this;
}

rsr_map::rsr_map(rsr::Grid g)
    : grid(std::move(g)), free_cells(grid.count_free()), version(next_version()) {
    bits.build(grid);
    components.build(grid);
}

rsr_map::Fresh rsr_map::build_aside(rsr::BuildOptions opts) const {
    const auto t0 = std::chrono::steady_clock::now();
    Fresh fresh;
    // The run ends and the decomposition read only the grid (and the bit grid).
    rsr::run_beside(
        opts.parallel && opts.run_ends && opts.rectangles && grid.cells() >= rsr::kParallelCells,
        [&] {
            if (opts.run_ends) fresh.run_ends.build(grid, bits);
        },
        [&] {
            if (opts.rectangles) {
                fresh.dec.build(grid, opts.dec);
                const auto t = std::chrono::steady_clock::now();
                fresh.blocks.build(grid, fresh.dec);
                fresh.tree_ns = elapsed_ns(t);
            }
        });
    if (opts.landmarks && opts.run_ends && opts.rectangles) {
        // As many as the map's bytes a cell leave room for.
        const uint64_t room = rsr::kMapBytesPerCell * uint64_t(grid.width) * uint64_t(grid.height);
        const uint64_t used =
            bytes_with(fresh.run_ends, &fresh.dec, fresh.blocks, rsr::Landmarks{});
        int count = 0;
        while (count < rsr::Landmarks::kMost &&
               used + rsr::Landmarks::bytes_for(grid.cells(), count + 1) <= room)
            ++count;
        fresh.landmarks.build(grid, components, landmarks_wanted >= 0 ? landmarks_wanted : count);
    }
    const rsr::SearchView view{grid,
                               bits,
                               &fresh.dec,
                               fresh.run_ends,
                               fresh.blocks,
                               fresh.landmarks,
                               options.online_pruning};
    fresh.algorithm = rsr::fastest_algorithm(view, components, fresh.blocks, &fresh.probe_ns);
    fresh.ns = elapsed_ns(t0);
    return fresh;
}

void rsr_map::install(Fresh &&fresh) noexcept {
    dec = std::move(fresh.dec);
    blocks = std::move(fresh.blocks);
    run_ends = std::move(fresh.run_ends);
    landmarks = std::move(fresh.landmarks);
    default_algorithm = fresh.algorithm;
    tree_steers = blocks.steering();
    tree_build_ns = fresh.tree_ns;
    choice_stale = false;
    probe_ns = fresh.probe_ns;
    probes.run.reset();
    tree_build.restart();
    version = next_version();
    updates_since_build = 0;
    preprocess_ns = fresh.ns;
}

void rsr_map::preprocess() {
    // Updates keep the structures current; after any, a second call
    // rebuilds from scratch to undo the drift of local repairs. Everything
    // (the agent views too) is built aside before anything is installed.
    std::optional<Fresh> mine;
    if (needs_build()) mine = build_aside(build_options());
    std::vector<std::optional<Fresh>> views = build_agent_views(build_options(), false);
    if (mine) install(std::move(*mine));
    install_agent_views(views);
}

bool *rsr_map::option(int key) {
    switch (key) {
    case RSR_OPTION_PERIMETER_REDUCTION: return &options.perimeter_reduction;
    case RSR_OPTION_ONLINE_PRUNING: return &options.online_pruning;
    case RSR_OPTION_MERGE_RECTANGLES: return &options.merge;
    case RSR_OPTION_RUN_ENDS: return &options.run_ends;
    case RSR_OPTION_PARALLEL_PREPROCESS: return &options.parallel_preprocess;
    case RSR_OPTION_RECTANGLES: return &options.rectangles;
    case RSR_OPTION_LANDMARKS: return &options.landmarks;
    }
    return nullptr;
}

void rsr_map::set_option(int key, bool value) {
    bool *slot = option(key);
    if (*slot == value) return;
    const bool shapes_build =
        key != RSR_OPTION_ONLINE_PRUNING && key != RSR_OPTION_PARALLEL_PREPROCESS;
    if (shapes_build && dec) {
        // What preprocessing builds depends on this option.
        rsr::BuildOptions opts = build_options();
        if (key == RSR_OPTION_PERIMETER_REDUCTION) opts.dec.perimeter_reduction = value;
        else if (key == RSR_OPTION_MERGE_RECTANGLES) opts.dec.merge = value;
        else if (key == RSR_OPTION_RECTANGLES) opts.rectangles = value;
        else if (key == RSR_OPTION_LANDMARKS) opts.landmarks = value;
        else opts.run_ends = value;
        Fresh mine = build_aside(opts);
        std::vector<std::optional<Fresh>> views = build_agent_views(opts, true);
        install(std::move(mine));
        install_agent_views(views);
    }
    *slot = value;
    version = next_version();
    for (rsr_map &view : agents.views) *view.option(key) = value;
}

namespace {

// For a block of cells (or one among small rectangles), every rectangle within this many cells of a
// changed cell is rebuilt: the
// margin lets the repair re-merge what a change split, which bounds the
// drift from a fresh decomposition (doc/dynamic.md has the measurements).
constexpr int32_t kRepairMargin = 4;

} // namespace

bool rsr_map::plan_update(int32_t x, int32_t y, int32_t width, int32_t height,
                          const uint8_t *blocked, UpdatePlan &plan) {
    Decomposition *d = rectangles() ? &*dec : nullptr;
    // Which cells change.
    std::vector<uint32_t> &changed = plan.changed;
    for (int32_t j = 0; j < height; ++j)
        for (int32_t i = 0; i < width; ++i) {
            const uint8_t want = blocked[size_t(j) * size_t(width) + size_t(i)] ? 1 : 0;
            const uint32_t c = grid.index(x + i, y + j);
            if (grid.blocked[c] != want) changed.push_back(c);
        }
    if (changed.empty()) return false;
    landmarks.prepare_update();
    if (!d) return true;
    plan.box = Rect{x, y, x + width - 1, y + height - 1};
    // Every rectangle with a cell in `window`, once each (where the scan
    // first enters it: rectangles are disjoint, and the scan skips past
    // each one it finds), into plan.doomed, its hull into plan.box; false
    // (and stopped) once the box covers more than `most` cells.
    std::vector<int32_t> &doomed = plan.doomed;
    // A rectangle that only comes within the margin, outside `core`, and
    // covers more cells than the window is left alone: re-covering a room
    // beside a block cost the room's area (on a 1024x1024 map most of a
    // region update), and the merge still reaches it from the block.
    auto collect = [&](const Rect &window, size_t most, const Rect *core) {
        for (int32_t yy = window.y0; yy <= window.y1; ++yy)
            for (int32_t xx = window.x0; xx <= window.x1; ++xx) {
                const int32_t id = d->owner(grid, xx, yy); // then on past its rectangle
                if (id < 0) continue;
                const Rect r = d->rects[size_t(id)];
                const bool kept =
                    core && r.cells() > window.cells() && !intersection(r, *core).live();
                if (!kept && xx == std::max(r.x0, window.x0) && yy == std::max(r.y0, window.y0)) {
                    doomed.push_back(id);
                    plan.box = hull(plan.box, r);
                    if (plan.box.cells() > most) return false;
                }
                xx = r.x1;
            }
        return true;
    };
    // One cell among large rectangles: split or merge around it, at a cost
    // that does not grow with the rectangles it touches; the scan of its
    // window stops as soon as the box is too large to re-cover. Otherwise
    // (a block of cells, or small rectangles) re-cover the box: every
    // rectangle within kRepairMargin of the changed cells, found by one
    // scan of their bounding box grown by the margin (a scan a cell, of
    // windows that overlapped, was most of a region update's plan).
    if (changed.size() == 1) {
        const uint32_t c = changed[0];
        const Rect cell{grid.x_of(c), grid.y_of(c), grid.x_of(c), grid.y_of(c)};
        const Rect window = grid.clip(cell.grown(kRepairMargin));
        // The scan's reads depend on each other (a label, its rectangle,
        // past it the next label), and on a 512x512 maze most of them
        // missed the cache one after another: the window's labels, then
        // the rectangles they name, are asked for at once first.
        for (int32_t yy = window.y0; yy <= window.y1; ++yy) {
            d->rect_of.prefetch(grid.index(window.x0, yy));
            d->rect_of.prefetch(grid.index(window.x1, yy));
        }
        for (int32_t yy = window.y0; yy <= window.y1; ++yy)
            for (int32_t xx = window.x0; xx <= window.x1; ++xx) {
                const int32_t id = d->rect_of[grid.index(xx, yy)];
                if (id >= 0) d->rects.prefetch(size_t(id));
            }
        plan.local = !collect(window, recover_cells, nullptr);
        if (plan.local) {
            doomed.clear();
            plan.box = cell;
        }
    } else {
        int32_t x0 = INT32_MAX, y0 = INT32_MAX, x1 = INT32_MIN, y1 = INT32_MIN;
        for (uint32_t c : changed) {
            const int32_t cx = grid.x_of(c), cy = grid.y_of(c);
            x0 = std::min(x0, cx), x1 = std::max(x1, cx);
            y0 = std::min(y0, cy), y1 = std::max(y1, cy);
        }
        const Rect core{x0, y0, x1, y1};
        collect(grid.clip(core.grown(kRepairMargin)), SIZE_MAX, &core);
    }
    // In id order, as the repair has always removed them (the ids it frees
    // are the ones it reuses).
    std::sort(doomed.begin(), doomed.end());
    // Reserves room in the decomposition too: a capacity, not a change.
    if (plan.local) d->prepare_cell();
    else d->prepare_repair(plan.box, plan.scratch);
    if (blocks.built()) {
        // A split notes at most five ids, a merge two; a chain of merges
        // longer than the room left clears the tree rather than allocate.
        tree_log.start(plan.local ? 64 : 4 * plan.box.cells() + 64);
        for (uint32_t c : changed) {
            if (!grid.blocked[c]) continue; // blocked by the update
            const int32_t cx = grid.x_of(c), cy = grid.y_of(c);
            for (int m = 0; m < 4; ++m) {
                const int32_t id = d->owner(grid, cx + rsr::kMoveDx[m], cy + rsr::kMoveDy[m]);
                if (id >= 0) tree_log.beside.push_back({cx, cy, id});
            }
        }
        blocks.prepare_repair(d->rects.capacity());
    }
    return true;
}

void rsr_map::apply_update(UpdatePlan &plan) noexcept {
    for (uint32_t c : plan.changed) {
        grid.blocked[c] ^= 1;
        free_cells += grid.blocked[c] ? uint64_t(-1) : 1;
    }
    if (plan.changed.size() == 1) bits.set(grid, plan.changed[0], grid.blocked[plan.changed[0]]);
    else bits.set_cells(grid, plan.changed);
    version = next_version();
    // Preprocessed: the probes chose on the old map (and a run under way
    // probes pairs of cells an update may have blocked).
    choice_stale = dec.has_value();
    probes.run.reset();
    tree_build.restart(); // it read the rectangles as they were
    components.after_update(grid, plan.changed);
    if (run_ends.built()) {
        const uint32_t stride = uint32_t(grid.stride);
        uint32_t x0 = UINT32_MAX, y0 = UINT32_MAX, x1 = 0, y1 = 0;
        for (uint32_t c : plan.changed) {
            x0 = std::min(x0, c % stride), x1 = std::max(x1, c % stride);
            y0 = std::min(y0, c / stride), y1 = std::max(y1, c / stride);
        }
        run_ends.update(grid, bits, int32_t(x0), int32_t(y0), int32_t(x1), int32_t(y1));
    }
    landmarks.update(grid, plan.changed);
    if (!rectangles()) return;
    if (blocks.built()) dec->log = &tree_log;
    if (plan.local) {
        const uint32_t c = plan.changed[0];
        if (grid.blocked[c]) dec->block_cell(grid, grid.x_of(c), grid.y_of(c));
        else dec->free_cell(grid, grid.x_of(c), grid.y_of(c));
    } else {
        for (int32_t id : plan.doomed) dec->remove_rect(grid, id);
        dec->repair(grid, plan.box, plan.scratch);
    }
    dec->log = nullptr;
    blocks.repair(*dec, tree_log);
    ++updates_since_build;
}

void rsr_map::prefetch_cell(uint32_t c) const noexcept {
    // On a large map every structure an update reads around the cell is a
    // cache miss (an update that found them all cached took a quarter of
    // the time at 8192x8192); asked for at once, their misses overlap.
    const int32_t s = grid.stride;
    for (int32_t k = -1; k <= 1; ++k) {
        const uint8_t *row = grid.blocked.data() + (int64_t(c) + k * s);
        __builtin_prefetch(row - 1);
        __builtin_prefetch(row + 1);
        if (rectangles()) dec->rect_of.prefetch(size_t(int64_t(c) + k * s));
    }
    bits.prefetch(grid, c);
    components.prefetch(grid, c);
    run_ends.prefetch(grid.x_of(c) + 1, int32_t(c / uint32_t(s)));
}

void rsr_map::update(int32_t x, int32_t y, int32_t width, int32_t height, const uint8_t *blocked) {
    // Plan this map and every agent view, then apply them all: from the
    // first apply on nothing allocates or throws.
    if (width == 1 && height == 1 && grid.cells() >= rsr::kLargeMapCells)
        prefetch_cell(grid.index(x, y));
    if (!kept_plan.plan) kept_plan.plan = std::make_unique<UpdatePlan>();
    UpdatePlan &mine = *kept_plan.plan;
    mine.changed.clear();
    mine.doomed.clear();
    mine.local = false;
    if (!plan_update(x, y, width, height, blocked, mine)) return;
    std::vector<UpdatePlan> views = plan_agent_updates(x, y, width, height, blocked);
    apply_update(mine);
    apply_agent_updates(views);
    // Room for a block of more cells than this is not kept.
    constexpr size_t kKeptCells = 4096;
    if (mine.box.cells() > kKeptCells || mine.changed.capacity() > kKeptCells)
        kept_plan.plan.reset();
}

bool rsr_map::choose_again(const std::function<bool(uint64_t)> &more) {
    std::unique_ptr<rsr::ProbeRun> &run = probes.run;
    if (!run) run = std::make_unique<rsr::ProbeRun>();
    try {
        if (!run->started()) run->start(grid, components, probe_ns);
        if (!run->run(search_view(), more)) return false;
    } catch (...) {
        run.reset();
        throw;
    }
    // The probes drop the tree's waypoints where they do not pay; a tree
    // that has none keeps none.
    default_algorithm = run->choose(blocks);
    tree_steers = blocks.steering();
    probe_ns = run->longest_ns();
    choice_stale = false;
    run.reset(); // and its scratch
    return true;
}

bool rsr_map::maintain(uint64_t max_ns) {
    const auto t0 = std::chrono::steady_clock::now();
    // One step at least (so that any budget, 0 too, gets on), then more
    // while max_ns lasts: each step is kMaintainUnits of counted work, so
    // the call ends within max_ns and one step. The clock only says when
    // to stop, never what is built.
    bool stepped = false;
    auto more = [&] {
        if (!stepped || max_ns == UINT64_MAX) return stepped = true;
        return elapsed_ns(t0) < max_ns;
    };
    std::vector<rsr_map *> maps{this};
    for (rsr_map &view : agents.views) maps.push_back(&view);
    for (rsr_map *m : maps) m->landmarks.prepare_update();
    for (rsr_map *m : maps) {
        // The block tree first (on mazes the default, pruned by it, waits
        // most for it), built aside and swapped in once done. It
        // steers where the probes are to choose again (after any update),
        // and they decide again whether that pays, as after
        // rsr_preprocess; otherwise as they left it.
        while (m->tree_stale()) {
            if (!more()) return false;
            std::unique_ptr<rsr::BlockTreeBuild> &build = m->tree_build.build;
            if (!build) build = std::make_unique<rsr::BlockTreeBuild>();
            size_t units = m->maintain_units;
            bool built;
            try {
                built = build->step(m->grid, *m->dec, units);
            } catch (...) {
                build->restart();
                throw;
            }
            if (!built) continue;
            rsr::BlockTree fresh = build->take();
            if (!(m->tree_steers || m->choice_stale)) fresh.stop_steering();
            m->blocks = std::move(fresh);
            // A search under way holds its corridor as the old tree's nodes.
            m->pruning_version = next_version();
        }
        // Then the landmarks, in slot order: each one whose values are
        // less than exact computed again (a long repair's lowering, a heap
        // a cell at a time, took ten times as long as a Dial's Dijkstra on
        // rooms maps), placed where rsr_preprocess would place it now.
        for (int l; (l = m->landmarks.first_inexact()) >= 0;) {
            if (!more()) return false;
            size_t units = m->maintain_units;
            bool in_use = false;
            m->landmarks.recompute(m->grid, m->components, l, units, &in_use);
            // A search under way steers by the old values.
            if (in_use) m->pruning_version = next_version();
        }
        // Last, on a map whose landmarks and tree are fresh again, the
        // probes choose the default search again, a query at a time:
        // updates can change which is the fastest (random512-10-0,
        // 8-connected, after 1,000 random toggles answered 1.11 times as
        // slowly by the JPS chosen before them as by a fresh preprocess's
        // landmarks). A probe is a whole query: one is taken where the
        // call has taken no step yet, more while what is left of max_ns
        // covers the longest yet.
        if (m->choice_stale) {
            auto probe_more = [&](uint64_t ns) {
                if (!stepped || max_ns == UINT64_MAX) return stepped = true;
                const uint64_t spent = elapsed_ns(t0);
                return spent < max_ns && max_ns - spent >= ns;
            };
            if (!m->choose_again(probe_more)) return false;
        }
    }
    return true;
}

uint64_t rsr_map::bytes_with(const rsr::RunEnds &ends, const rsr::Decomposition *d,
                             const rsr::BlockTree &tree, const rsr::Landmarks &marks) const {
    return sizeof(rsr_map) + grid.blocked.capacity() + bits.memory_bytes() + ends.memory_bytes() +
           (d ? d->memory_bytes() : 0) + tree.memory_bytes() + tree_log.memory_bytes() +
           components.memory_bytes() + marks.memory_bytes();
}

uint64_t rsr_map::memory_bytes() const {
    // A probe run under way (rsr_map_maintain) holds its searches' scratch.
    return bytes_with(run_ends, dec ? &*dec : nullptr, blocks, landmarks) + agents.memory_bytes() +
           (probes.run ? probes.run->memory_bytes() : 0) + tree_build.memory_bytes();
}
