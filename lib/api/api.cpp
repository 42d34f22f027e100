// SPDX-License-Identifier: MIT
// The C entry points: they check arguments, run their bodies through the
// exception fence and delegate to the map (lib/map/map.cpp) and the query
// (lib/query/find_path.cpp).
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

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
    case RSR_ERR_BUDGET: return "search budget spent";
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
    case RSR_MAP_STAT_MEMORY_BYTES: *value = map->memory_bytes(); return RSR_OK;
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
        return fail(RSR_ERR_NOT_PREPROCESSED, map->dec
                                                  ? "rsr_map_rectangle: the map has no "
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

RSR_EXPORT int rsr_path_partial(const rsr_path *path) {
    return path && path->result.partial ? 1 : 0;
}

RSR_EXPORT size_t rsr_path_memory_bytes(const rsr_path *path) {
    if (!path) return 0;
    return sizeof(*path) + path->scratch.memory_bytes() +
           path->result.points.capacity() * sizeof(rsr_point);
}

// ---- connected components (lib/structures/components.hpp) ----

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

// ---- waypoints and smoothed paths (lib/search/smooth.hpp) ----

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

} // extern "C"

// ---- agents of several sizes (lib/map/agents.hpp) ----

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

} // extern "C"

// ---- queries, batches and time-sliced queries (lib/query/) ----

namespace {

// The size of librsr 0.3's rsr_request, the first: a request must have at
// least its fields. Larger ones come from later releases' headers.
constexpr size_t kFirstRequestSize = sizeof(rsr_request);
// More than any release will add: a size past it is not a size.
constexpr size_t kLargestRequestSize = 4096;

// Reads a caller's rsr_request into the internal query. Fields past the
// ones this version knows must be zero, their defaults: a request that
// asks for something this version lacks fails rather than being answered
// as something else.
rsr_status read_request(const rsr_request *r, const char *fn, rsr::Query &q) {
    if (!r) return fail(RSR_ERR_INVALID_ARGUMENT, "%s: request is NULL", fn);
    if (r->size < kFirstRequestSize || r->size > kLargestRequestSize)
        return fail(RSR_ERR_INVALID_ARGUMENT,
                    "%s: request size %u is not sizeof(rsr_request) (set it with RSR_REQUEST_INIT)",
                    fn, unsigned(r->size));
    const unsigned char *bytes = reinterpret_cast<const unsigned char *>(r);
    for (size_t i = kFirstRequestSize; i < r->size; ++i)
        if (bytes[i])
            return fail(RSR_ERR_INVALID_ARGUMENT,
                        "%s: the request sets byte %zu, a field librsr %s does not know", fn, i,
                        RSR_VERSION_STRING);
    if (r->flags & ~uint32_t(RSR_REQUEST_NEAREST))
        return fail(RSR_ERR_INVALID_ARGUMENT, "%s: unknown request flags 0x%x", fn,
                    unsigned(r->flags & ~uint32_t(RSR_REQUEST_NEAREST)));
    q = rsr::Query{r->sx, r->sy, r->gx, r->gy, r->algorithm, r->agent_size ? r->agent_size : 1};
    q.nearest = (r->flags & RSR_REQUEST_NEAREST) != 0;
    q.max_expansions = r->max_expansions;
    return RSR_OK;
}

rsr::Query plain_query(int32_t sx, int32_t sy, int32_t gx, int32_t gy, int algorithm,
                       int agent_size = 1) {
    return rsr::Query{sx, sy, gx, gy, algorithm, agent_size};
}

rsr_status null_map_or_path(const char *fn, const rsr_map *map) {
    return fail(RSR_ERR_INVALID_ARGUMENT, "%s: %s is NULL", fn, map ? "path" : "map");
}

// A one-shot query: its answer replaces the path's, and ends any search
// under way on it.
rsr_status one_shot(const char *fn, const rsr_map *map, const rsr::Query &q, rsr_path *path) {
    if (!map || !path) {
        if (path) path->result.clear();
        return null_map_or_path(fn, map);
    }
    return rsr::answer_query(*map, q, *path);
}

rsr_status begin(const char *fn, const rsr_map *map, const rsr::Query &q, rsr_path *path) {
    if (!map || !path) {
        if (path) rsr::cancel_search(*path);
        return null_map_or_path(fn, map);
    }
    return rsr::begin_query(*map, q, *path);
}

rsr_status step(const char *fn, const rsr_map *map, rsr_path *path, uint64_t max_expansions,
                uint64_t max_ns) {
    if (!map || !path) return null_map_or_path(fn, map);
    if (max_expansions == 0) return fail(RSR_ERR_INVALID_ARGUMENT, "%s: max_expansions is 0", fn);
    // UINT64_MAX ns is no deadline at all, as in rsr::step_search.
    return rsr::step_query(*map, *path, max_expansions, max_ns);
}

// The plain batch calls: one agent size, checked once for the whole batch.
rsr_status query_batch(const char *fn, const rsr_map *map, const rsr_query *queries, size_t n,
                       int agent_size, rsr_path *const *paths, double *costs, rsr_status *statuses,
                       unsigned threads) {
    if (!map) return fail(RSR_ERR_INVALID_ARGUMENT, "%s: map is NULL", fn);
    if (agent_size < 1 || agent_size > RSR_MAX_AGENT_SIZE || !map->agent_view(agent_size))
        return fail(RSR_ERR_INVALID_ARGUMENT, "%s: agent size %d is not enabled on the map", fn,
                    agent_size);
    if (n == 0) return RSR_OK;
    if (!queries || !statuses)
        return fail(RSR_ERR_INVALID_ARGUMENT, "%s: %s is NULL", fn,
                    queries ? "statuses" : "queries");
    return guarded([&] {
        std::vector<rsr::Query> qs;
        qs.reserve(n);
        for (size_t i = 0; i < n; ++i)
            qs.push_back(plain_query(queries[i].sx, queries[i].sy, queries[i].gx, queries[i].gy,
                                     RSR_ALGORITHM_AUTO, agent_size));
        return rsr::run_batch(*map, qs.data(), n, paths, costs, statuses, threads);
    });
}

} // namespace

extern "C" {

RSR_EXPORT rsr_status rsr_find_path_request(const rsr_map *map, const rsr_request *request,
                                            rsr_path *path) {
    rsr::Query q;
    if (rsr_status st = read_request(request, "rsr_find_path_request", q)) {
        if (path) path->result.clear();
        return st;
    }
    return one_shot("rsr_find_path_request", map, q, path);
}

RSR_EXPORT rsr_status rsr_find_path(const rsr_map *map, int32_t sx, int32_t sy, int32_t gx,
                                    int32_t gy, rsr_path *path) {
    return one_shot("rsr_find_path", map, plain_query(sx, sy, gx, gy, RSR_ALGORITHM_AUTO), path);
}

RSR_EXPORT rsr_status rsr_find_path_with(const rsr_map *map, int32_t sx, int32_t sy, int32_t gx,
                                         int32_t gy, rsr_algorithm algorithm, rsr_path *path) {
    return one_shot("rsr_find_path", map, plain_query(sx, sy, gx, gy, as_int(algorithm)), path);
}

RSR_EXPORT rsr_status rsr_find_path_nearest(const rsr_map *map, int32_t sx, int32_t sy, int32_t gx,
                                            int32_t gy, rsr_algorithm algorithm, rsr_path *path,
                                            int *partial) {
    rsr::Query q = plain_query(sx, sy, gx, gy, as_int(algorithm));
    q.nearest = true;
    const rsr_status st = one_shot("rsr_find_path_nearest", map, q, path);
    if (partial) *partial = rsr_path_partial(path);
    return st;
}

RSR_EXPORT rsr_status rsr_find_path_sized(const rsr_map *map, int32_t sx, int32_t sy, int32_t gx,
                                          int32_t gy, int agent_size, rsr_path *path) {
    return one_shot("rsr_find_path_sized", map,
                    plain_query(sx, sy, gx, gy, RSR_ALGORITHM_AUTO, agent_size), path);
}

RSR_EXPORT rsr_status rsr_find_paths_request(const rsr_map *map, const rsr_request *requests,
                                             size_t n, rsr_path *const *paths, double *costs,
                                             rsr_status *statuses, unsigned threads) {
    const char *fn = "rsr_find_paths_request";
    if (!map) return fail(RSR_ERR_INVALID_ARGUMENT, "%s: map is NULL", fn);
    if (n == 0) return RSR_OK;
    if (!requests || !statuses)
        return fail(RSR_ERR_INVALID_ARGUMENT, "%s: %s is NULL", fn,
                    requests ? "statuses" : "requests");
    // The array's stride is the size of its requests, all the same.
    const size_t stride = requests->size;
    if (stride % alignof(rsr_request) != 0)
        return fail(RSR_ERR_INVALID_ARGUMENT, "%s: request size %zu is not a struct's size", fn,
                    stride);
    return guarded([&] {
        std::vector<rsr::Query> qs(n);
        const char *at = reinterpret_cast<const char *>(requests);
        for (size_t i = 0; i < n; ++i) {
            const rsr_request *r = reinterpret_cast<const rsr_request *>(at + i * stride);
            if (r->size != stride)
                return fail(RSR_ERR_INVALID_ARGUMENT, "%s: request %zu has size %u, the first %zu",
                            fn, i, unsigned(r->size), stride);
            if (rsr_status st = read_request(r, fn, qs[i])) return st;
        }
        return rsr::run_batch(*map, qs.data(), n, paths, costs, statuses, threads);
    });
}

RSR_EXPORT rsr_status rsr_find_paths(const rsr_map *map, const rsr_query *queries, size_t n,
                                     rsr_path *const *paths, double *costs, rsr_status *statuses,
                                     unsigned threads) {
    return query_batch("rsr_find_paths", map, queries, n, 1, paths, costs, statuses, threads);
}

RSR_EXPORT rsr_status rsr_find_paths_sized(const rsr_map *map, const rsr_query *queries, size_t n,
                                           int agent_size, rsr_path *const *paths, double *costs,
                                           rsr_status *statuses, unsigned threads) {
    return query_batch("rsr_find_paths_sized", map, queries, n, agent_size, paths, costs, statuses,
                       threads);
}

RSR_EXPORT rsr_status rsr_find_path_begin_request(const rsr_map *map, const rsr_request *request,
                                                  rsr_path *path) {
    rsr::Query q;
    if (rsr_status st = read_request(request, "rsr_find_path_begin_request", q)) {
        if (path) rsr::cancel_search(*path);
        return st;
    }
    return begin("rsr_find_path_begin_request", map, q, path);
}

RSR_EXPORT rsr_status rsr_find_path_begin(const rsr_map *map, int32_t sx, int32_t sy, int32_t gx,
                                          int32_t gy, rsr_algorithm algorithm, rsr_path *path) {
    return begin("rsr_find_path_begin", map, plain_query(sx, sy, gx, gy, as_int(algorithm)), path);
}

RSR_EXPORT rsr_status rsr_find_path_begin_sized(const rsr_map *map, int32_t sx, int32_t sy,
                                                int32_t gx, int32_t gy, int agent_size,
                                                rsr_algorithm algorithm, rsr_path *path) {
    return begin("rsr_find_path_begin_sized", map,
                 plain_query(sx, sy, gx, gy, as_int(algorithm), agent_size), path);
}

RSR_EXPORT rsr_status rsr_find_path_step(const rsr_map *map, rsr_path *path,
                                         uint64_t max_expansions) {
    return step("rsr_find_path_step", map, path, max_expansions, rsr::kNoDeadline);
}

RSR_EXPORT rsr_status rsr_find_path_step_timed(const rsr_map *map, rsr_path *path,
                                               uint64_t max_expansions, uint64_t max_ns) {
    return step("rsr_find_path_step_timed", map, path, max_expansions, max_ns);
}

RSR_EXPORT void rsr_find_path_cancel(rsr_path *path) {
    if (path) rsr::cancel_search(*path);
}

} // extern "C"
