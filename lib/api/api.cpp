// SPDX-License-Identifier: MIT
// The C entry points: they check arguments, run their bodies through the
// exception fence and delegate to the map (lib/map/map.cpp) and the query
// (lib/query/find_path.cpp).
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

#include "map/agents.hpp"
#include "base/error.hpp"
#include "api/export.h"
#include "query/batch.hpp"
#include "query/find_path.hpp"
#include "map/map.hpp"
#include "query/nearest.hpp"
#include "query/slicing.hpp"
#include "base/parse.hpp"
#include "structures/retained.hpp"
#include "search/smooth.hpp"

using rsr::fail;
using rsr::guarded;

namespace {

// A C caller may pass any int as an enum, but in C++ a value outside the
// enumerators' range is undefined behaviour: every enum argument is copied
// into an int before anything looks at it.
// (By reference: even copying the parameter by value is a load of it.)
template <class Enum>
int as_int(const Enum &e) {
    static_assert(sizeof(Enum) == sizeof(int), "enums are int-sized");
    int v;
    std::memcpy(&v, &e, sizeof v);
    return v;
}

bool valid_neighborhood(int nb) { return nb == RSR_NEIGHBORHOOD_4 || nb == RSR_NEIGHBORHOOD_8; }

rsr_status new_map(rsr::Grid &&grid, int nb, rsr_map **out) {
    grid.eight = nb == RSR_NEIGHBORHOOD_8;
    *out = new rsr_map(std::move(grid));
    return RSR_OK;
}

rsr_status check_out(void *out, const char *fn) {
    return out ? RSR_OK : fail(RSR_ERR_INVALID_ARGUMENT, "%s: out is NULL", fn);
}

rsr_status parse_into(const char *text, size_t length, int nb, rsr_map **out) {
    rsr::Grid grid;
    rsr_status st = rsr::parse_map(text, length, &grid);
    if (st != RSR_OK) return st;
    return new_map(std::move(grid), nb, out);
}

} // namespace

extern "C" {

RSR_EXPORT const char *rsr_status_string(rsr_status status_arg) {
    switch (as_int(status_arg)) {
    case RSR_OK: return "ok";
    case RSR_ERR_INVALID_ARGUMENT: return "invalid argument";
    case RSR_ERR_OUT_OF_MEMORY: return "out of memory";
    case RSR_ERR_OUT_OF_BOUNDS: return "coordinate out of bounds";
    case RSR_ERR_BLOCKED: return "cell is blocked";
    case RSR_ERR_NO_PATH: return "no path";
    case RSR_ERR_PARSE: return "malformed map text";
    case RSR_ERR_IO: return "i/o error";
    case RSR_ERR_NOT_PREPROCESSED: return "map is not preprocessed";
    case RSR_ERR_INTERNAL: return "internal error";
    case RSR_IN_PROGRESS: return "in progress";
    case RSR_ERR_MAP_CHANGED: return "map changed since the search began";
    }
    return "unknown status";
}

RSR_EXPORT const char *rsr_last_error(void) { return rsr::last_error(); }

RSR_EXPORT const char *rsr_version(void) { return RSR_VERSION_STRING; }

RSR_EXPORT uint32_t rsr_version_number(void) { return RSR_VERSION_NUMBER; }

RSR_EXPORT rsr_status rsr_map_create(int32_t width, int32_t height, const uint8_t *blocked,
                                     rsr_neighborhood nb_arg, rsr_map **out) {
    const int nb = as_int(nb_arg);
    return guarded([&] {
        if (rsr_status st = check_out(out, "rsr_map_create")) return st;
        *out = nullptr;
        if (!valid_neighborhood(nb))
            return fail(RSR_ERR_INVALID_ARGUMENT, "rsr_map_create: neighborhood %d is not 4 or 8",
                        int(nb));
        if (const char *why = rsr::check_dimensions(width, height))
            return fail(RSR_ERR_INVALID_ARGUMENT, "rsr_map_create: size %dx%d %s", int(width),
                        int(height), why);
        rsr::Grid grid(width, height);
        for (int32_t y = 0; y < height; ++y) {
            uint8_t *row = &grid.blocked[grid.index(0, y)];
            for (int32_t x = 0; x < width; ++x)
                row[x] = blocked ? blocked[size_t(y) * size_t(width) + size_t(x)] != 0 : 0;
        }
        return new_map(std::move(grid), nb, out);
    });
}

RSR_EXPORT rsr_status rsr_map_parse(const char *text, size_t length, rsr_neighborhood nb_arg,
                                    rsr_map **out) {
    const int nb = as_int(nb_arg);
    return guarded([&] {
        if (rsr_status st = check_out(out, "rsr_map_parse")) return st;
        *out = nullptr;
        if (!text) return fail(RSR_ERR_INVALID_ARGUMENT, "rsr_map_parse: text is NULL");
        if (!valid_neighborhood(nb))
            return fail(RSR_ERR_INVALID_ARGUMENT, "rsr_map_parse: neighborhood %d is not 4 or 8",
                        int(nb));
        return parse_into(text, length, nb, out);
    });
}

RSR_EXPORT rsr_status rsr_map_load(const char *path, rsr_neighborhood nb_arg, rsr_map **out) {
    const int nb = as_int(nb_arg);
    return guarded([&] {
        if (rsr_status st = check_out(out, "rsr_map_load")) return st;
        *out = nullptr;
        if (!path) return fail(RSR_ERR_INVALID_ARGUMENT, "rsr_map_load: path is NULL");
        if (!valid_neighborhood(nb))
            return fail(RSR_ERR_INVALID_ARGUMENT, "rsr_map_load: neighborhood %d is not 4 or 8",
                        int(nb));
        std::FILE *f = std::fopen(path, "rb");
        if (!f) return fail(RSR_ERR_IO, "%s: %s", path, std::strerror(errno));
        std::string text;
        char buf[65536];
        size_t got;
        while ((got = std::fread(buf, 1, sizeof buf, f)) > 0) text.append(buf, got);
        const bool read_error = std::ferror(f);
        const int err = errno;
        std::fclose(f);
        if (read_error) return fail(RSR_ERR_IO, "%s: %s", path, std::strerror(err));
        rsr_status st = parse_into(text.data(), text.size(), nb, out);
        if (st == RSR_ERR_PARSE) {
            std::string detail = rsr::last_error();
            fail(st, "%s: %s", path, detail.c_str());
        }
        return st;
    });
}

RSR_EXPORT rsr_status rsr_map_copy(const rsr_map *map, rsr_map **out) {
    return guarded([&] {
        if (rsr_status st = check_out(out, "rsr_map_copy")) return st;
        *out = nullptr;
        if (!map) return fail(RSR_ERR_INVALID_ARGUMENT, "rsr_map_copy: map is NULL");
        *out = new rsr_map(*map);
        return RSR_OK;
    });
}

RSR_EXPORT void rsr_map_destroy(rsr_map *map) { delete map; }

RSR_EXPORT int32_t rsr_map_width(const rsr_map *map) { return map ? map->grid.width : 0; }

RSR_EXPORT int32_t rsr_map_height(const rsr_map *map) { return map ? map->grid.height : 0; }

RSR_EXPORT rsr_neighborhood rsr_map_neighborhood(const rsr_map *map) {
    return map && !map->grid.eight ? RSR_NEIGHBORHOOD_4 : RSR_NEIGHBORHOOD_8;
}

RSR_EXPORT int rsr_map_is_blocked(const rsr_map *map, int32_t x, int32_t y) {
    if (!map || !map->grid.inside(x, y)) return 1;
    return map->grid.free_at(x, y) ? 0 : 1;
}

RSR_EXPORT rsr_status rsr_preprocess(rsr_map *map) {
    return guarded([&] {
        if (!map) return fail(RSR_ERR_INVALID_ARGUMENT, "rsr_preprocess: map is NULL");
        map->preprocess();
        return RSR_OK;
    });
}

RSR_EXPORT int rsr_map_is_preprocessed(const rsr_map *map) { return map && map->dec ? 1 : 0; }

RSR_EXPORT rsr_status rsr_map_set_option(rsr_map *map, rsr_option key_arg, int value) {
    const int key = as_int(key_arg);
    return guarded([&] {
        if (!map) return fail(RSR_ERR_INVALID_ARGUMENT, "rsr_map_set_option: map is NULL");
        if (value != 0 && value != 1)
            return fail(RSR_ERR_INVALID_ARGUMENT, "rsr_map_set_option: value %d is not 0 or 1",
                        value);
        if (!map->option(key))
            return fail(RSR_ERR_INVALID_ARGUMENT, "rsr_map_set_option: unknown option %d", key);
        map->set_option(key, value != 0);
        return RSR_OK;
    });
}

RSR_EXPORT rsr_status rsr_map_get_option(const rsr_map *map, rsr_option key_arg, int *value) {
    const int key = as_int(key_arg);
    if (!map || !value)
        return fail(RSR_ERR_INVALID_ARGUMENT, "rsr_map_get_option: %s is NULL",
                    map ? "value" : "map");
    if (const bool *slot = map->option(key)) {
        *value = *slot;
        return RSR_OK;
    }
    return fail(RSR_ERR_INVALID_ARGUMENT, "rsr_map_get_option: unknown option %d", int(key));
}

RSR_EXPORT rsr_status rsr_map_get_stat(const rsr_map *map, rsr_map_stat key_arg, uint64_t *value) {
    const int key = as_int(key_arg);
    if (!map || !value)
        return fail(RSR_ERR_INVALID_ARGUMENT, "rsr_map_get_stat: %s is NULL",
                    map ? "value" : "map");
    const rsr::Decomposition *dec = map->dec ? &*map->dec : nullptr;
    switch (key) {
    case RSR_MAP_STAT_FREE_CELLS: *value = map->free_cells; return RSR_OK;
    case RSR_MAP_STAT_RECTANGLES: *value = dec ? dec->live_rects : 0; return RSR_OK;
    case RSR_MAP_STAT_RETAINED: *value = dec ? dec->count_retained(map->bits) : 0; return RSR_OK;
    case RSR_MAP_STAT_MEMORY_BYTES:
        *value = map->memory_bytes();
        return RSR_OK;
    case RSR_MAP_STAT_PREPROCESS_NS: *value = map->preprocess_ns; return RSR_OK;
    case RSR_MAP_STAT_RECTANGLE_SLOTS: *value = dec ? dec->rects.size() : 0; return RSR_OK;
    case RSR_MAP_STAT_DEFAULT_ALGORITHM:
        *value = uint64_t(map->resolve(RSR_ALGORITHM_AUTO));
        return RSR_OK;
    case RSR_MAP_STAT_BLOCK_TREE: *value = map->blocks.built(); return RSR_OK;
    case RSR_MAP_STAT_LANDMARKS: *value = uint64_t(map->landmarks.count()); return RSR_OK;
    case RSR_MAP_STAT_COMPONENTS:
        return guarded([&] {
            *value = map->components.count(map->grid);
            return RSR_OK;
        });
    }
    return fail(RSR_ERR_INVALID_ARGUMENT, "rsr_map_get_stat: unknown statistic %d", int(key));
}

RSR_EXPORT int32_t rsr_map_rectangle_at(const rsr_map *map, int32_t x, int32_t y) {
    if (!map || !map->rectangles() || !map->grid.inside(x, y)) return -1;
    return map->dec->owner(map->grid, x, y);
}

RSR_EXPORT rsr_status rsr_map_rectangle(const rsr_map *map, int32_t id, int32_t *x, int32_t *y,
                                        int32_t *width, int32_t *height) {
    if (!map || !x || !y || !width || !height)
        return fail(RSR_ERR_INVALID_ARGUMENT, "rsr_map_rectangle: NULL argument");
    if (!map->rectangles())
        return fail(RSR_ERR_NOT_PREPROCESSED, map->dec ? "rsr_map_rectangle: the map has no "
                                                         "rectangles (RSR_OPTION_RECTANGLES is off)"
                                                       : "rsr_map_rectangle: map is not preprocessed");
    if (id < 0 || size_t(id) >= map->dec->rects.size() || !map->dec->rects[size_t(id)].live())
        return fail(RSR_ERR_OUT_OF_BOUNDS, "rsr_map_rectangle: no rectangle has id %d", int(id));
    const rsr::Rect r = map->dec->rects[size_t(id)];
    *x = r.x0;
    *y = r.y0;
    *width = r.width();
    *height = r.height();
    return RSR_OK;
}

RSR_EXPORT int rsr_map_is_retained(const rsr_map *map, int32_t x, int32_t y) {
    if (!map || !map->rectangles() || !map->grid.inside(x, y)) return 0;
    const int32_t id = map->dec->owner(map->grid, x, y);
    if (id < 0) return 0;
    return rsr::is_retained(map->grid, map->dec->options.perimeter_reduction,
                            map->dec->rects[size_t(id)], x, y)
               ? 1
               : 0;
}

RSR_EXPORT rsr_status rsr_update_cell(rsr_map *map, int32_t x, int32_t y, int blocked) {
    return guarded([&] {
        if (!map) return fail(RSR_ERR_INVALID_ARGUMENT, "rsr_update_cell: map is NULL");
        if (!map->grid.inside(x, y))
            return fail(RSR_ERR_OUT_OF_BOUNDS, "rsr_update_cell: (%d, %d) is outside the %dx%d map",
                        int(x), int(y), int(map->grid.width), int(map->grid.height));
        const uint8_t b = blocked ? 1 : 0;
        map->update(x, y, 1, 1, &b);
        return RSR_OK;
    });
}

RSR_EXPORT rsr_status rsr_map_maintain(rsr_map *map, uint64_t max_ns) {
    return guarded([&] {
        if (!map) return fail(RSR_ERR_INVALID_ARGUMENT, "rsr_map_maintain: map is NULL");
        return map->maintain(max_ns) ? RSR_OK : RSR_IN_PROGRESS;
    });
}

RSR_EXPORT rsr_status rsr_update_region(rsr_map *map, int32_t x, int32_t y, int32_t width,
                                        int32_t height, const uint8_t *blocked) {
    return guarded([&] {
        if (!map) return fail(RSR_ERR_INVALID_ARGUMENT, "rsr_update_region: map is NULL");
        if (!blocked) return fail(RSR_ERR_INVALID_ARGUMENT, "rsr_update_region: blocked is NULL");
        if (width <= 0 || height <= 0)
            return fail(RSR_ERR_INVALID_ARGUMENT, "rsr_update_region: size %dx%d must be positive",
                        int(width), int(height));
        const rsr::Grid &g = map->grid;
        if (x < 0 || y < 0 || int64_t(x) + width > g.width || int64_t(y) + height > g.height)
            return fail(RSR_ERR_OUT_OF_BOUNDS,
                        "rsr_update_region: %dx%d at (%d, %d) is not inside the %dx%d map",
                        int(width), int(height), int(x), int(y), int(g.width), int(g.height));
        map->update(x, y, width, height, blocked);
        return RSR_OK;
    });
}

RSR_EXPORT rsr_status rsr_path_create(rsr_path **out) {
    return guarded([&] {
        if (rsr_status st = check_out(out, "rsr_path_create")) return st;
        *out = nullptr;
        *out = new rsr_path();
        return RSR_OK;
    });
}

RSR_EXPORT void rsr_path_destroy(rsr_path *path) { delete path; }

RSR_EXPORT rsr_status rsr_find_path_with(const rsr_map *map, int32_t sx, int32_t sy, int32_t gx,
                                         int32_t gy, rsr_algorithm algorithm_arg, rsr_path *path) {
    const int algorithm = as_int(algorithm_arg);
    if (!map || !path) {
        if (path) path->result.clear();
        return fail(RSR_ERR_INVALID_ARGUMENT, "rsr_find_path: %s is NULL", map ? "path" : "map");
    }
    path->slice.active = false; // a one-shot query ends any sliced one
    return rsr::find_path(*map, rsr::Query{sx, sy, gx, gy, algorithm}, path->scratch,
                          path->result);
}

RSR_EXPORT rsr_status rsr_find_path(const rsr_map *map, int32_t sx, int32_t sy, int32_t gx,
                                    int32_t gy, rsr_path *path) {
    return rsr_find_path_with(map, sx, sy, gx, gy, RSR_ALGORITHM_AUTO, path);
}

RSR_EXPORT rsr_status rsr_find_paths(const rsr_map *map, const rsr_query *queries, size_t n,
                                     rsr_path *const *paths, double *costs, rsr_status *statuses,
                                     unsigned threads) {
    return rsr::run_batch("rsr_find_paths", map, queries, n, 1, paths, costs, statuses, threads);
}

RSR_EXPORT rsr_status rsr_find_paths_sized(const rsr_map *map, const rsr_query *queries,
                                           size_t n, int agent_size, rsr_path *const *paths,
                                           double *costs, rsr_status *statuses, unsigned threads) {
    return rsr::run_batch("rsr_find_paths_sized", map, queries, n, agent_size, paths, costs,
                          statuses, threads);
}

RSR_EXPORT size_t rsr_path_size(const rsr_path *path) {
    return path ? path->result.points.size() : 0;
}

RSR_EXPORT const rsr_point *rsr_path_points(const rsr_path *path) {
    return path && !path->result.points.empty() ? path->result.points.data() : nullptr;
}

RSR_EXPORT double rsr_path_cost(const rsr_path *path) { return path ? path->result.cost : 0.0; }

RSR_EXPORT uint64_t rsr_path_nodes_expanded(const rsr_path *path) {
    return path ? path->result.expanded : 0;
}

RSR_EXPORT uint64_t rsr_path_nodes_generated(const rsr_path *path) {
    return path ? path->result.generated : 0;
}

RSR_EXPORT size_t rsr_path_memory_bytes(const rsr_path *path) {
    if (!path) return 0;
    return sizeof(*path) + path->scratch.memory_bytes() +
           path->result.points.capacity() * sizeof(rsr_point);
}

// ---- librsr 0.2: connected components (lib/structures/components.hpp) ----

RSR_EXPORT uint32_t rsr_map_component(const rsr_map *map, int32_t x, int32_t y) {
    if (!map || !map->grid.inside(x, y)) return 0;
    uint32_t id = 0;
    // The labels may need computing; out of memory reads as "no component".
    guarded([&] {
        id = map->components.label(map->grid, map->grid.index(x, y));
        return RSR_OK;
    });
    return id;
}

RSR_EXPORT int rsr_map_connected(const rsr_map *map, int32_t ax, int32_t ay, int32_t bx,
                                 int32_t by) {
    if (!map || !map->grid.inside(ax, ay) || !map->grid.inside(bx, by)) return 0;
    const rsr::Grid &g = map->grid;
    if (!g.free_at(ax, ay) || !g.free_at(bx, by)) return 0;
    int joined = 0;
    guarded([&] {
        joined = map->components.connected(g, g.index(ax, ay), g.index(bx, by));
        return RSR_OK;
    });
    return joined;
}

// ---- librsr 0.2: waypoints and smoothed paths (lib/search/smooth.hpp) ----

RSR_EXPORT size_t rsr_path_waypoints(const rsr_path *path, rsr_point *out, size_t capacity) {
    if (!path) return 0;
    return rsr::waypoints(path->result.points, out, out ? capacity : 0);
}

RSR_EXPORT size_t rsr_path_smoothed(const rsr_map *map, const rsr_path *path, rsr_point *out,
                                    size_t capacity, double *length) {
    if (length) *length = 0.0;
    if (!map || !path) return 0;
    // A path from another (larger) map would read outside this grid.
    for (const rsr_point &p : path->result.points)
        if (!map->grid.inside(p.x, p.y)) return 0;
    return rsr::smoothed(map->grid, path->result.points, out, out ? capacity : 0, length);
}

// ---- librsr 0.2: time-sliced queries (lib/query/slicing.hpp) ----

RSR_EXPORT rsr_status rsr_find_path_begin(const rsr_map *map, int32_t sx, int32_t sy, int32_t gx,
                                          int32_t gy, rsr_algorithm algorithm_arg, rsr_path *path) {
    const int algorithm = as_int(algorithm_arg);
    if (!map || !path) {
        if (path) rsr::cancel_search(*path);
        return fail(RSR_ERR_INVALID_ARGUMENT, "rsr_find_path_begin: %s is NULL",
                    map ? "path" : "map");
    }
    return rsr::begin_search(*map, rsr::Query{sx, sy, gx, gy, algorithm}, *path);
}

RSR_EXPORT rsr_status rsr_find_path_step(const rsr_map *map, rsr_path *path,
                                         uint64_t max_expansions) {
    if (!map || !path)
        return fail(RSR_ERR_INVALID_ARGUMENT, "rsr_find_path_step: %s is NULL", map ? "path" : "map");
    if (max_expansions == 0)
        return fail(RSR_ERR_INVALID_ARGUMENT, "rsr_find_path_step: max_expansions is 0");
    return rsr::step_search(*map, *path, max_expansions);
}

RSR_EXPORT void rsr_find_path_cancel(rsr_path *path) {
    if (path) rsr::cancel_search(*path);
}

} // extern "C"

// ---- agents of several sizes (0.2) -------------------------------------

namespace {

rsr_status check_agent_size(int size, const char *fn) {
    if (size >= 1 && size <= RSR_MAX_AGENT_SIZE) return RSR_OK;
    return fail(RSR_ERR_INVALID_ARGUMENT, "%s: agent size %d is not in 1..%d", fn, size,
                RSR_MAX_AGENT_SIZE);
}

} // namespace

extern "C" {

RSR_EXPORT rsr_status rsr_map_enable_agent_size(rsr_map *map, int size) {
    return guarded([&] {
        if (!map) return fail(RSR_ERR_INVALID_ARGUMENT, "rsr_map_enable_agent_size: map is NULL");
        if (rsr_status st = check_agent_size(size, "rsr_map_enable_agent_size")) return st;
        map->enable_agent_size(size);
        return RSR_OK;
    });
}

RSR_EXPORT rsr_status rsr_map_disable_agent_size(rsr_map *map, int size) {
    return guarded([&] {
        if (!map) return fail(RSR_ERR_INVALID_ARGUMENT, "rsr_map_disable_agent_size: map is NULL");
        if (rsr_status st = check_agent_size(size, "rsr_map_disable_agent_size")) return st;
        if (size == 1)
            return fail(RSR_ERR_INVALID_ARGUMENT,
                        "rsr_map_disable_agent_size: size 1 is the map itself");
        map->disable_agent_size(size);
        return RSR_OK;
    });
}

RSR_EXPORT int rsr_map_agent_size_enabled(const rsr_map *map, int size) {
    return map && size >= 1 && size <= RSR_MAX_AGENT_SIZE && map->agent_view(size) ? 1 : 0;
}

RSR_EXPORT int rsr_map_agent_fits(const rsr_map *map, int32_t x, int32_t y, int size) {
    if (!map || size < 1 || size > RSR_MAX_AGENT_SIZE) return 0;
    return rsr::agent_fits(*map, x, y, size) ? 1 : 0;
}

RSR_EXPORT rsr_status rsr_find_path_sized(const rsr_map *map, int32_t sx, int32_t sy, int32_t gx,
                                          int32_t gy, int agent_size, rsr_path *path) {
    if (!map || !path) {
        if (path) path->result.clear();
        return fail(RSR_ERR_INVALID_ARGUMENT, "rsr_find_path_sized: %s is NULL",
                    map ? "path" : "map");
    }
    path->slice.active = false; // a one-shot query ends any sliced one
    rsr::Query q{sx, sy, gx, gy, RSR_ALGORITHM_AUTO};
    q.agent_size = agent_size;
    return rsr::find_path(*map, q, path->scratch, path->result);
}

} // extern "C"

// ---- end agents of several sizes ---------------------------------------

// ---- librsr 0.2: nearest goal, step deadlines, sized slicing (issue 14) ----

extern "C" {

RSR_EXPORT rsr_status rsr_find_path_nearest(const rsr_map *map, int32_t sx, int32_t sy,
                                            int32_t gx, int32_t gy, rsr_algorithm algorithm_arg,
                                            rsr_path *path, int *partial) {
    const int algorithm = as_int(algorithm_arg);
    if (partial) *partial = 0;
    if (!map || !path) {
        if (path) path->result.clear();
        return fail(RSR_ERR_INVALID_ARGUMENT, "rsr_find_path_nearest: %s is NULL",
                    map ? "path" : "map");
    }
    path->slice.active = false; // a one-shot query ends any sliced one
    bool cut_short = false;
    const rsr_status st = rsr::find_path_nearest(*map, rsr::Query{sx, sy, gx, gy, algorithm},
                                                 path->scratch, path->result, cut_short);
    if (partial) *partial = cut_short ? 1 : 0;
    return st;
}

RSR_EXPORT rsr_status rsr_find_path_step_timed(const rsr_map *map, rsr_path *path,
                                               uint64_t max_expansions, uint64_t max_ns) {
    if (!map || !path)
        return fail(RSR_ERR_INVALID_ARGUMENT, "rsr_find_path_step_timed: %s is NULL",
                    map ? "path" : "map");
    if (max_expansions == 0)
        return fail(RSR_ERR_INVALID_ARGUMENT, "rsr_find_path_step_timed: max_expansions is 0");
    // UINT64_MAX ns is no deadline at all, as in rsr::step_search.
    return rsr::step_search(*map, *path, max_expansions, max_ns);
}

RSR_EXPORT rsr_status rsr_find_path_begin_sized(const rsr_map *map, int32_t sx, int32_t sy,
                                                int32_t gx, int32_t gy, int agent_size,
                                                rsr_algorithm algorithm_arg, rsr_path *path) {
    const int algorithm = as_int(algorithm_arg);
    if (!map || !path) {
        if (path) rsr::cancel_search(*path);
        return fail(RSR_ERR_INVALID_ARGUMENT, "rsr_find_path_begin_sized: %s is NULL",
                    map ? "path" : "map");
    }
    rsr::Query q{sx, sy, gx, gy, algorithm};
    q.agent_size = agent_size;
    return rsr::begin_search(*map, q, *path);
}

} // extern "C"

// ---- end librsr 0.2: nearest goal, step deadlines, sized slicing ----
