// SPDX-License-Identifier: MIT
// The C entry points: argument checks, exception fences, status codes.
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <new>
#include <stdexcept>
#include <string>

#include "error.hpp"
#include "export.h"
#include "jps.hpp"
#include "map.hpp"
#include "parse.hpp"

using rsr::fail;

namespace {

// Every entry point runs its body through this: no C++ exception crosses
// the C boundary.
template <class Body>
rsr_status guarded(Body &&body) noexcept {
    try {
        return body();
    } catch (const std::bad_alloc &) {
        return fail(RSR_ERR_OUT_OF_MEMORY, "out of memory");
    } catch (const std::length_error &) {
        return fail(RSR_ERR_OUT_OF_MEMORY, "out of memory (size limit)");
    } catch (const std::exception &e) {
        return fail(RSR_ERR_INTERNAL, "internal error: %s", e.what());
    } catch (...) {
        return fail(RSR_ERR_INTERNAL, "internal error: unknown exception");
    }
}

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
    auto map = std::make_unique<rsr_map>();
    map->grid = std::move(grid);
    map->eight = nb == RSR_NEIGHBORHOOD_8;
    map->bits.build(map->grid);
    for (int32_t y = 0; y < map->grid.height; ++y)
        for (int32_t x = 0; x < map->grid.width; ++x) map->free_cells += map->grid.free_at(x, y);
    *out = map.release();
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
        auto copy = std::make_unique<rsr_map>();
        copy->grid = map->grid;
        copy->bits = map->bits;
        copy->eight = map->eight;
        copy->perimeter_reduction = map->perimeter_reduction;
        copy->online_pruning = map->online_pruning;
        copy->merge = map->merge;
        copy->free_cells = map->free_cells;
        copy->preprocess_ns = map->preprocess_ns;
        copy->updates_since_build = map->updates_since_build;
        if (map->dec) copy->dec = std::make_unique<rsr::Decomposition>(*map->dec);
        *out = copy.release();
        return RSR_OK;
    });
}

RSR_EXPORT void rsr_map_destroy(rsr_map *map) { delete map; }

RSR_EXPORT int32_t rsr_map_width(const rsr_map *map) { return map ? map->grid.width : 0; }

RSR_EXPORT int32_t rsr_map_height(const rsr_map *map) { return map ? map->grid.height : 0; }

RSR_EXPORT rsr_neighborhood rsr_map_neighborhood(const rsr_map *map) {
    return map && !map->eight ? RSR_NEIGHBORHOOD_4 : RSR_NEIGHBORHOOD_8;
}

RSR_EXPORT int rsr_map_is_blocked(const rsr_map *map, int32_t x, int32_t y) {
    if (!map || !map->grid.inside(x, y)) return 1;
    return map->grid.free_at(x, y) ? 0 : 1;
}

RSR_EXPORT rsr_status rsr_preprocess(rsr_map *map) {
    return guarded([&] {
        if (!map) return fail(RSR_ERR_INVALID_ARGUMENT, "rsr_preprocess: map is NULL");
        // Updates keep the structures current; after any, a second call
        // rebuilds from scratch to undo the drift of local repairs.
        if (map->dec && map->updates_since_build == 0) return RSR_OK;
        auto t0 = std::chrono::steady_clock::now();
        auto dec = std::make_unique<rsr::Decomposition>();
        dec->build(map->grid, map->decomposition_options());
        map->dec = std::move(dec);
        map->updates_since_build = 0;
        map->preprocess_ns = uint64_t(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                          std::chrono::steady_clock::now() - t0)
                                          .count());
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
        bool *slot;
        switch (key) {
        case RSR_OPTION_PERIMETER_REDUCTION: slot = &map->perimeter_reduction; break;
        case RSR_OPTION_ONLINE_PRUNING: slot = &map->online_pruning; break;
        case RSR_OPTION_MERGE_RECTANGLES: slot = &map->merge; break;
        default:
            return fail(RSR_ERR_INVALID_ARGUMENT, "rsr_map_set_option: unknown option %d",
                        int(key));
        }
        if (*slot == bool(value)) return RSR_OK;
        if (key == RSR_OPTION_ONLINE_PRUNING || !map->dec) {
            *slot = bool(value);
            return RSR_OK;
        }
        // The decomposition depends on this option: rebuild it first, so a
        // failure leaves both the option and the structures as they were.
        rsr::DecompositionOptions opts = map->decomposition_options();
        (key == RSR_OPTION_PERIMETER_REDUCTION ? opts.perimeter_reduction : opts.merge) = value;
        auto dec = std::make_unique<rsr::Decomposition>();
        dec->build(map->grid, opts);
        map->dec = std::move(dec);
        map->updates_since_build = 0;
        *slot = bool(value);
        return RSR_OK;
    });
}

RSR_EXPORT rsr_status rsr_map_get_option(const rsr_map *map, rsr_option key_arg, int *value) {
    const int key = as_int(key_arg);
    if (!map || !value)
        return fail(RSR_ERR_INVALID_ARGUMENT, "rsr_map_get_option: %s is NULL",
                    map ? "value" : "map");
    switch (key) {
    case RSR_OPTION_PERIMETER_REDUCTION: *value = map->perimeter_reduction; return RSR_OK;
    case RSR_OPTION_ONLINE_PRUNING: *value = map->online_pruning; return RSR_OK;
    case RSR_OPTION_MERGE_RECTANGLES: *value = map->merge; return RSR_OK;
    }
    return fail(RSR_ERR_INVALID_ARGUMENT, "rsr_map_get_option: unknown option %d", int(key));
}

RSR_EXPORT rsr_status rsr_map_get_stat(const rsr_map *map, rsr_map_stat key_arg, uint64_t *value) {
    const int key = as_int(key_arg);
    if (!map || !value)
        return fail(RSR_ERR_INVALID_ARGUMENT, "rsr_map_get_stat: %s is NULL",
                    map ? "value" : "map");
    const rsr::Decomposition *dec = map->dec.get();
    switch (key) {
    case RSR_MAP_STAT_FREE_CELLS: *value = map->free_cells; return RSR_OK;
    case RSR_MAP_STAT_RECTANGLES: *value = dec ? dec->live_rects : 0; return RSR_OK;
    case RSR_MAP_STAT_RETAINED: *value = dec ? dec->retained_count : 0; return RSR_OK;
    case RSR_MAP_STAT_MEMORY_BYTES:
        *value = sizeof(rsr_map) + map->grid.blocked.capacity() + map->bits.memory_bytes() +
                 (dec ? sizeof(*dec) + dec->memory_bytes() : 0);
        return RSR_OK;
    case RSR_MAP_STAT_PREPROCESS_NS: *value = map->preprocess_ns; return RSR_OK;
    case RSR_MAP_STAT_RECTANGLE_SLOTS: *value = dec ? dec->rects.size() : 0; return RSR_OK;
    }
    return fail(RSR_ERR_INVALID_ARGUMENT, "rsr_map_get_stat: unknown statistic %d", int(key));
}

RSR_EXPORT int32_t rsr_map_rectangle_at(const rsr_map *map, int32_t x, int32_t y) {
    if (!map || !map->dec || !map->grid.inside(x, y)) return -1;
    return map->dec->rect_of[map->grid.index(x, y)];
}

RSR_EXPORT rsr_status rsr_map_rectangle(const rsr_map *map, int32_t id, int32_t *x, int32_t *y,
                                        int32_t *width, int32_t *height) {
    if (!map || !x || !y || !width || !height)
        return fail(RSR_ERR_INVALID_ARGUMENT, "rsr_map_rectangle: NULL argument");
    if (!map->dec) return fail(RSR_ERR_NOT_PREPROCESSED, "rsr_map_rectangle: map is not preprocessed");
    if (id < 0 || size_t(id) >= map->dec->rects.size() || !map->dec->rects[size_t(id)].live())
        return fail(RSR_ERR_OUT_OF_BOUNDS, "rsr_map_rectangle: no rectangle has id %d", int(id));
    const rsr::Rect &r = map->dec->rects[size_t(id)];
    *x = r.x0;
    *y = r.y0;
    *width = r.width();
    *height = r.height();
    return RSR_OK;
}

RSR_EXPORT int rsr_map_is_retained(const rsr_map *map, int32_t x, int32_t y) {
    if (!map || !map->dec || !map->grid.inside(x, y)) return 0;
    return map->dec->is_retained(x, y) ? 1 : 0;
}

RSR_EXPORT rsr_status rsr_update_cell(rsr_map *map, int32_t x, int32_t y, int blocked) {
    return guarded([&] {
        if (!map) return fail(RSR_ERR_INVALID_ARGUMENT, "rsr_update_cell: map is NULL");
        if (!map->grid.inside(x, y))
            return fail(RSR_ERR_OUT_OF_BOUNDS, "rsr_update_cell: (%d, %d) is outside the %dx%d map",
                        int(x), int(y), int(map->grid.width), int(map->grid.height));
        const uint8_t b = blocked ? 1 : 0;
        rsr::update_cells(*map, x, y, 1, 1, &b);
        return RSR_OK;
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
        rsr::update_cells(*map, x, y, width, height, blocked);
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
    if (path) path->result.clear();
    const rsr_status status = guarded([&] {
        if (!map || !path)
            return fail(RSR_ERR_INVALID_ARGUMENT, "rsr_find_path: %s is NULL", map ? "path" : "map");
        if (algorithm != RSR_ALGORITHM_AUTO && algorithm != RSR_ALGORITHM_ASTAR &&
            algorithm != RSR_ALGORITHM_RSR && algorithm != RSR_ALGORITHM_JPS)
            return fail(RSR_ERR_INVALID_ARGUMENT, "rsr_find_path: unknown algorithm %d",
                        int(algorithm));
        const rsr::Grid &g = map->grid;
        for (int end = 0; end < 2; ++end) {
            const int32_t x = end ? gx : sx, y = end ? gy : sy;
            const char *what = end ? "goal" : "start";
            if (!g.inside(x, y))
                return fail(RSR_ERR_OUT_OF_BOUNDS, "rsr_find_path: %s (%d, %d) is outside the %dx%d map",
                            what, int(x), int(y), int(g.width), int(g.height));
            if (!g.free_at(x, y))
                return fail(RSR_ERR_BLOCKED, "rsr_find_path: %s (%d, %d) is blocked", what, int(x),
                            int(y));
        }
        if (algorithm == RSR_ALGORITHM_RSR && !map->dec)
            return fail(RSR_ERR_NOT_PREPROCESSED,
                        "rsr_find_path: RSR requested but the map is not preprocessed");
        rsr::SearchResult &res = path->result;
        if (sx == gx && sy == gy) {
            res.points.push_back({sx, sy});
            return RSR_OK;
        }
        const uint32_t start = g.index(sx, sy), goal = g.index(gx, gy);
        const bool use_rsr = algorithm == RSR_ALGORITHM_RSR ||
                             (algorithm == RSR_ALGORITHM_AUTO && map->dec);
        rsr_status st =
            algorithm == RSR_ALGORITHM_JPS
                ? rsr::jps_search(g, map->bits, map->eight, start, goal, path->scratch, res)
            : use_rsr ? rsr::rsr_search(g, *map->dec, map->eight, {map->online_pruning}, start, goal,
                                      path->scratch, res)
                    : rsr::astar_search(g, map->eight, start, goal, path->scratch, res);
        if (st != RSR_OK) {
            const uint64_t expanded = res.expanded, generated = res.generated;
            res.clear();
            res.expanded = expanded;
            res.generated = generated;
            return fail(st, "rsr_find_path: no path from (%d, %d) to (%d, %d)", int(sx), int(sy),
                        int(gx), int(gy));
        }
        return RSR_OK;
    });
    // An exception part-way through (out of memory) may leave a partial
    // result behind: a failed query always leaves an empty path.
    if (status != RSR_OK && status != RSR_ERR_NO_PATH && path) path->result.clear();
    return status;
}

RSR_EXPORT rsr_status rsr_find_path(const rsr_map *map, int32_t sx, int32_t sy, int32_t gx,
                                    int32_t gy, rsr_path *path) {
    return rsr_find_path_with(map, sx, sy, gx, gy, RSR_ALGORITHM_AUTO, path);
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

} // extern "C"
