/*
 * librsr for Lua 5.4 as a C module: the same `rsr` module as the LuaJIT FFI
 * binding (bindings/lua/rsr.lua), for interpreters without an FFI. The one
 * test script, bindings/lua/test_rsr.lua, runs against both.
 *
 * Maps are full userdata holding the rsr_map and a reusable rsr_path; __gc
 * and __close (local m <close> = ...) free them, m:close() frees them now.
 * Failures raise an error table {status, name, message} whose __tostring
 * gives "rsr: NAME: message". Scratch buffers are Lua userdata, so an error
 * raised halfway (a longjmp) leaks nothing. SPDX-License-Identifier: MIT
 */
#include <lauxlib.h>
#include <lua.h>
#include <math.h>
#include <rsr.h>
#include <stdarg.h>
#include <string.h>

/* The enum names (status, option, statistic, algorithm), generated from
 * rsr.h at build time by bindings/lua/gen-cdef.py: a value added to the
 * header reaches this module with no edit here. */
#include "rsr-enums.h"

#define MAP_META "rsr.Map"
#define ERROR_META "rsr.Error"

typedef struct lmap {
    rsr_map *map;
    rsr_path *scratch; /* created by the first find_path */
} lmap;

static const char *status_name(int status) {
    for (const rsr_lua_name *n = rsr_status_names; n->name; ++n)
        if (n->value == status) return n->name;
    return "UNKNOWN";
}

/* Pushes an error object for @status with @message. */
static void push_error(lua_State *L, int status, const char *message) {
    lua_createtable(L, 0, 3);
    lua_pushinteger(L, status);
    lua_setfield(L, -2, "status");
    lua_pushstring(L, status_name(status));
    lua_setfield(L, -2, "name");
    lua_pushstring(L, message);
    lua_setfield(L, -2, "message");
    luaL_setmetatable(L, ERROR_META);
}

static int raise(lua_State *L, int status, const char *message) {
    push_error(L, status, message);
    return lua_error(L);
}

static int raisef(lua_State *L, int status, const char *fmt, ...) {
    va_list ap;
    va_start(ap, fmt);
    const char *message = lua_pushvfstring(L, fmt, ap);
    va_end(ap);
    return raise(L, status, message);
}

/* Raises for a failed librsr call, with rsr_last_error()'s detail. */
static void check(lua_State *L, rsr_status st) {
    if (st == RSR_OK) return;
    const char *detail = rsr_last_error();
    raise(L, st, detail[0] ? detail : rsr_status_string(st));
}

/* A whole number that fits int32, as the Lua value at @idx; a larger one
 * raises @range_status (out of bounds for coordinates). */
static int32_t int32_arg(lua_State *L, int idx, const char *what, int range_status) {
    int exact = 0;
    if (lua_type(L, idx) != LUA_TNUMBER)
        raisef(L, RSR_ERR_INVALID_ARGUMENT, "%s must be an integer, not %s", what,
               luaL_typename(L, idx));
    const lua_Number v = lua_tonumber(L, idx);
    lua_Integer i = lua_tointegerx(L, idx, &exact);
    if (!exact) {
        if (v != floor(v))
            raisef(L, RSR_ERR_INVALID_ARGUMENT, "%s must be an integer, not %f", what, v);
        raisef(L, range_status, "%s %f does not fit in 32 bits", what, v);
    }
    if (i < INT32_MIN || i > INT32_MAX)
        raisef(L, range_status, "%s %I does not fit in 32 bits", what, i);
    return (int32_t)i;
}

static int32_t coord_arg(lua_State *L, int idx, const char *what) {
    return int32_arg(L, idx, what, RSR_ERR_OUT_OF_BOUNDS);
}

static int32_t size_arg(lua_State *L, int idx, const char *what) {
    return int32_arg(L, idx, what, RSR_ERR_INVALID_ARGUMENT);
}

static rsr_neighborhood nb_arg(lua_State *L, int idx) {
    return lua_isnoneornil(L, idx) ? RSR_NEIGHBORHOOD_8
                                   : (rsr_neighborhood)size_arg(L, idx, "neighborhood");
}

/* The map userdata at @idx, open. */
static lmap *check_map(lua_State *L, int idx) {
    lmap *m = luaL_testudata(L, idx, MAP_META);
    if (!m) raise(L, RSR_ERR_INVALID_ARGUMENT, "expected a map (call it as map:method(...))");
    if (!m->map) raise(L, RSR_ERR_INVALID_ARGUMENT, "operation on a closed map");
    return m;
}

static lmap *new_map(lua_State *L) {
    lmap *m = lua_newuserdatauv(L, sizeof *m, 0);
    m->map = NULL;
    m->scratch = NULL;
    luaL_setmetatable(L, MAP_META);
    return m;
}

/* ---- cells ------------------------------------------------------------- */

static uint8_t cell_value(lua_State *L, int idx) {
    if (lua_type(L, idx) == LUA_TNUMBER) return lua_tonumber(L, idx) != 0;
    return (uint8_t)lua_toboolean(L, idx);
}

/* Cells at @idx (byte string, flat table, table of rows) as a userdata
 * buffer left on the stack; *w and *h are checked against, or set from,
 * the shape (0 means "not known"). */
static const uint8_t *cells_arg(lua_State *L, int idx, int32_t *w, int32_t *h) {
    if (lua_type(L, idx) == LUA_TSTRING) {
        size_t n;
        const char *s = lua_tolstring(L, idx, &n);
        if (*w && *h && n != (size_t)*w * (size_t)*h)
            raisef(L, RSR_ERR_INVALID_ARGUMENT, "cells has %d bytes, expected %d x %d", (int)n,
                   (int)*w, (int)*h);
        lua_pushvalue(L, idx);
        return (const uint8_t *)s;
    }
    if (lua_type(L, idx) != LUA_TTABLE)
        raisef(L, RSR_ERR_INVALID_ARGUMENT, "cells must be a string or a table, not %s",
               luaL_typename(L, idx));
    const lua_Integer rows = (lua_Integer)lua_rawlen(L, idx);
    const int nested = lua_rawgeti(L, idx, 1) == LUA_TTABLE;
    const lua_Integer cols = nested ? (lua_Integer)lua_rawlen(L, -1) : rows;
    lua_pop(L, 1);
    if (nested) {
        if (*w && cols != *w)
            raisef(L, RSR_ERR_INVALID_ARGUMENT, "cells rows have %d cells, expected %d", (int)cols,
                   (int)*w);
        if (*h && rows != *h)
            raisef(L, RSR_ERR_INVALID_ARGUMENT, "cells has %d rows, expected %d", (int)rows,
                   (int)*h);
        *w = (int32_t)cols, *h = (int32_t)rows;
    } else if (*w && *h && rows != (lua_Integer)*w * *h) {
        raisef(L, RSR_ERR_INVALID_ARGUMENT, "cells has %d values, expected %d x %d", (int)rows,
               (int)*w, (int)*h);
    }
    const size_t n = nested ? (size_t)rows * (size_t)cols : (size_t)rows;
    uint8_t *buf = lua_newuserdatauv(L, n ? n : 1, 0);
    for (lua_Integer r = 0; r < (nested ? rows : 1); ++r) {
        if (nested &&
            (lua_rawgeti(L, idx, r + 1) != LUA_TTABLE || (lua_Integer)lua_rawlen(L, -1) != cols))
            raise(L, RSR_ERR_INVALID_ARGUMENT, "cells rows must all have the same length");
        const int t = nested ? lua_gettop(L) : idx;
        for (lua_Integer c = 0; c < cols; ++c) {
            lua_rawgeti(L, t, c + 1);
            buf[r * cols + c] = cell_value(L, -1);
            lua_pop(L, 1);
        }
        if (nested) lua_pop(L, 1);
    }
    return buf;
}

/* ---- module functions ----------------------------------------------------- */

static int l_new(lua_State *L) {
    int32_t w = size_arg(L, 1, "width"), h = size_arg(L, 2, "height");
    const rsr_neighborhood nb = nb_arg(L, 4);
    const uint8_t *cells = NULL;
    if (!lua_isnoneornil(L, 3)) {
        int32_t cw = w > 0 ? w : 0, ch = h > 0 ? h : 0;
        cells = cells_arg(L, 3, &cw, &ch);
    }
    lmap *m = new_map(L);
    check(L, rsr_map_create(w, h, cells, nb, &m->map));
    return 1;
}

static int l_load(lua_State *L) {
    size_t n;
    if (lua_type(L, 1) != LUA_TSTRING)
        raisef(L, RSR_ERR_INVALID_ARGUMENT, "path must be a string, not %s", luaL_typename(L, 1));
    const char *path = lua_tolstring(L, 1, &n);
    if (strlen(path) != n) raise(L, RSR_ERR_INVALID_ARGUMENT, "path contains a NUL byte");
    const rsr_neighborhood nb = nb_arg(L, 2);
    lmap *m = new_map(L);
    check(L, rsr_map_load(path, nb, &m->map));
    return 1;
}

static int l_parse(lua_State *L) {
    size_t n;
    if (lua_type(L, 1) != LUA_TSTRING)
        raisef(L, RSR_ERR_INVALID_ARGUMENT, "text must be a string, not %s", luaL_typename(L, 1));
    const char *text = lua_tolstring(L, 1, &n);
    const rsr_neighborhood nb = nb_arg(L, 2);
    lmap *m = new_map(L);
    check(L, rsr_map_parse(text, n, nb, &m->map));
    return 1;
}

static int l_version(lua_State *L) {
    lua_pushstring(L, rsr_version());
    return 1;
}

static int l_version_number(lua_State *L) {
    lua_pushinteger(L, (lua_Integer)rsr_version_number());
    return 1;
}

static int l_is_error(lua_State *L) {
    int is = 0;
    if (lua_getmetatable(L, 1)) {
        luaL_getmetatable(L, ERROR_META);
        is = lua_rawequal(L, -1, -2);
    }
    lua_pushboolean(L, is);
    return 1;
}

static int error_tostring(lua_State *L) {
    lua_getfield(L, 1, "name");
    lua_getfield(L, 1, "message");
    lua_pushfstring(L, "rsr: %s: %s", lua_tostring(L, -2), lua_tostring(L, -1));
    return 1;
}

/* ---- map methods ------------------------------------------------------- */

static int m_close(lua_State *L) {
    lmap *m = luaL_testudata(L, 1, MAP_META);
    if (!m) return raise(L, RSR_ERR_INVALID_ARGUMENT, "expected a map (call it as map:close())");
    rsr_path_destroy(m->scratch);
    rsr_map_destroy(m->map);
    m->scratch = NULL;
    m->map = NULL;
    return 0;
}

static int m_closed(lua_State *L) {
    lmap *m = luaL_testudata(L, 1, MAP_META);
    lua_pushboolean(L, !m || !m->map);
    return 1;
}

static int m_tostring(lua_State *L) {
    lmap *m = luaL_checkudata(L, 1, MAP_META);
    if (!m->map) lua_pushliteral(L, "rsr.Map(closed)");
    else
        lua_pushfstring(L, "rsr.Map(%dx%d)", (int)rsr_map_width(m->map),
                        (int)rsr_map_height(m->map));
    return 1;
}

static int m_copy(lua_State *L) {
    lmap *m = check_map(L, 1);
    lmap *c = new_map(L);
    check(L, rsr_map_copy(m->map, &c->map));
    return 1;
}

static int m_width(lua_State *L) {
    lua_pushinteger(L, rsr_map_width(check_map(L, 1)->map));
    return 1;
}

static int m_height(lua_State *L) {
    lua_pushinteger(L, rsr_map_height(check_map(L, 1)->map));
    return 1;
}

static int m_neighborhood(lua_State *L) {
    lua_pushinteger(L, rsr_map_neighborhood(check_map(L, 1)->map));
    return 1;
}

static int m_blocked(lua_State *L) {
    const rsr_map *map = check_map(L, 1)->map;
    const int32_t x = coord_arg(L, 2, "x"), y = coord_arg(L, 3, "y");
    const int32_t w = rsr_map_width(map), h = rsr_map_height(map);
    if (x < 0 || y < 0 || x >= w || y >= h)
        raisef(L, RSR_ERR_OUT_OF_BOUNDS, "(%d, %d) is outside the %dx%d map", (int)x, (int)y,
               (int)w, (int)h);
    lua_pushboolean(L, rsr_map_is_blocked(map, x, y));
    return 1;
}

static int m_set(lua_State *L) {
    rsr_map *map = check_map(L, 1)->map;
    const int32_t x = coord_arg(L, 2, "x"), y = coord_arg(L, 3, "y");
    if (lua_type(L, 4) != LUA_TBOOLEAN)
        raisef(L, RSR_ERR_INVALID_ARGUMENT, "blocked must be true or false, not %s",
               luaL_typename(L, 4));
    check(L, rsr_update_cell(map, x, y, lua_toboolean(L, 4)));
    return 0;
}

static int m_update_region(lua_State *L) {
    rsr_map *map = check_map(L, 1)->map;
    const int32_t x = coord_arg(L, 2, "x"), y = coord_arg(L, 3, "y");
    int32_t w = lua_isnoneornil(L, 5) ? 0 : size_arg(L, 5, "width");
    int32_t h = lua_isnoneornil(L, 6) ? 0 : size_arg(L, 6, "height");
    const uint8_t *cells = cells_arg(L, 4, &w, &h);
    if (!w || !h) raise(L, RSR_ERR_INVALID_ARGUMENT, "a flat cells buffer needs width and height");
    check(L, rsr_update_region(map, x, y, w, h, cells));
    return 0;
}

static int m_preprocess(lua_State *L) {
    check(L, rsr_preprocess(check_map(L, 1)->map));
    lua_settop(L, 1);
    return 1;
}

static int m_is_preprocessed(lua_State *L) {
    lua_pushboolean(L, rsr_map_is_preprocessed(check_map(L, 1)->map));
    return 1;
}

/* A count of nanoseconds at @idx: nil, none or math.huge is no limit. */
static uint64_t ns_arg(lua_State *L, int idx) {
    if (lua_isnoneornil(L, idx)) return UINT64_MAX;
    const lua_Number ns = luaL_checknumber(L, idx);
    if (!(ns >= 0)) raise(L, RSR_ERR_INVALID_ARGUMENT, "max_ns must not be negative");
    return ns < 18446744073709549568.0 ? (uint64_t)ns : UINT64_MAX;
}

/* rsr_map_maintain: true when nothing is left, false when something is. */
static int m_maintain(lua_State *L) {
    lmap *m = check_map(L, 1);
    const rsr_status st = rsr_map_maintain(m->map, ns_arg(L, 2));
    if (st != RSR_IN_PROGRESS) check(L, st);
    lua_pushboolean(L, st == RSR_OK);
    return 1;
}

/* The enum value named at @idx in @names, @dflt when absent (not
 * luaL_checkoption: its errors are plain strings, not error objects). */
static int name_arg(lua_State *L, int idx, const rsr_lua_name *names, const char *what,
                    const char *dflt) {
    const char *name = lua_isnoneornil(L, idx)           ? dflt
                       : lua_type(L, idx) == LUA_TSTRING ? lua_tostring(L, idx)
                                                         : NULL;
    for (int i = 0; name && names[i].name; ++i)
        if (!strcmp(names[i].name, name)) return names[i].value;
    return raisef(L, RSR_ERR_INVALID_ARGUMENT, "unknown %s %s", what,
                  name ? name : luaL_typename(L, idx));
}

static int m_get_option(lua_State *L) {
    const rsr_map *map = check_map(L, 1)->map;
    int value = 0;
    check(L, rsr_map_get_option(map, (rsr_option)name_arg(L, 2, rsr_option_names, "option", NULL),
                                &value));
    lua_pushboolean(L, value);
    return 1;
}

static int m_set_option(lua_State *L) {
    rsr_map *map = check_map(L, 1)->map;
    const rsr_option key = (rsr_option)name_arg(L, 2, rsr_option_names, "option", NULL);
    if (lua_type(L, 3) != LUA_TBOOLEAN)
        raisef(L, RSR_ERR_INVALID_ARGUMENT, "option value must be true or false, not %s",
               luaL_typename(L, 3));
    check(L, rsr_map_set_option(map, key, lua_toboolean(L, 3)));
    return 0;
}

static void push_stat(lua_State *L, const rsr_map *map, int key) {
    uint64_t value = 0;
    check(L, rsr_map_get_stat(map, (rsr_map_stat)key, &value));
    lua_pushinteger(L, (lua_Integer)value);
}

static int m_stat(lua_State *L) {
    const rsr_map *map = check_map(L, 1)->map;
    push_stat(L, map, name_arg(L, 2, rsr_map_stat_names, "statistic", NULL));
    return 1;
}

static int m_stats(lua_State *L) {
    const rsr_map *map = check_map(L, 1)->map;
    lua_newtable(L);
    for (int i = 0; rsr_map_stat_names[i].name; ++i) {
        push_stat(L, map, rsr_map_stat_names[i].value);
        lua_setfield(L, -2, rsr_map_stat_names[i].name);
    }
    return 1;
}

static int m_rectangle_at(lua_State *L) {
    const rsr_map *map = check_map(L, 1)->map;
    const int32_t id = rsr_map_rectangle_at(map, coord_arg(L, 2, "x"), coord_arg(L, 3, "y"));
    if (id < 0) lua_pushnil(L);
    else lua_pushinteger(L, id);
    return 1;
}

static int m_rectangle(lua_State *L) {
    const rsr_map *map = check_map(L, 1)->map;
    int32_t box[4];
    check(L, rsr_map_rectangle(map, coord_arg(L, 2, "rectangle id"), &box[0], &box[1], &box[2],
                               &box[3]));
    for (int i = 0; i < 4; ++i) lua_pushinteger(L, box[i]);
    return 4;
}

static int m_is_retained(lua_State *L) {
    const rsr_map *map = check_map(L, 1)->map;
    lua_pushboolean(L, rsr_map_is_retained(map, coord_arg(L, 2, "x"), coord_arg(L, 3, "y")));
    return 1;
}

/* ---- librsr 0.2: connected components ---- */

static int m_component(lua_State *L) {
    const rsr_map *map = check_map(L, 1)->map;
    const uint32_t id = rsr_map_component(map, coord_arg(L, 2, "x"), coord_arg(L, 3, "y"));
    if (id == 0) lua_pushnil(L);
    else lua_pushinteger(L, (lua_Integer)id);
    return 1;
}

static int m_connected(lua_State *L) {
    const rsr_map *map = check_map(L, 1)->map;
    const int32_t ax = coord_arg(L, 2, "ax"), ay = coord_arg(L, 3, "ay");
    const int32_t bx = coord_arg(L, 4, "bx"), by = coord_arg(L, 5, "by");
    lua_pushboolean(L, rsr_map_connected(map, ax, ay, bx, by));
    return 1;
}

/* Pushes a table of n {x =, y =} points. */
static void push_points(lua_State *L, const rsr_point *pts, size_t n) {
    lua_createtable(L, (int)n, 0);
    for (size_t i = 0; i < n; ++i) {
        lua_createtable(L, 0, 2);
        lua_pushinteger(L, pts[i].x);
        lua_setfield(L, -2, "x");
        lua_pushinteger(L, pts[i].y);
        lua_setfield(L, -2, "y");
        lua_rawseti(L, -2, (lua_Integer)i + 1);
    }
}

static void push_path(lua_State *L, const rsr_path *p) {
    push_points(L, rsr_path_points(p), rsr_path_size(p));
    lua_pushnumber(L, rsr_path_cost(p));
    lua_setfield(L, -2, "cost");
    lua_pushinteger(L, (lua_Integer)rsr_path_nodes_expanded(p));
    lua_setfield(L, -2, "nodes_expanded");
    lua_pushinteger(L, (lua_Integer)rsr_path_nodes_generated(p));
    lua_setfield(L, -2, "nodes_generated");
    /* librsr 0.3: true when a nearest query ended short of an unreachable goal. */
    lua_pushboolean(L, rsr_path_partial(p));
    lua_setfield(L, -2, "partial");
    /* librsr 0.2: the waypoints, in a userdata buffer the GC frees. */
    const size_t nw = rsr_path_waypoints(p, NULL, 0);
    rsr_point *wp = lua_newuserdatauv(L, (nw ? nw : 1) * sizeof *wp, 0);
    rsr_path_waypoints(p, wp, nw);
    push_points(L, wp, nw);
    lua_setfield(L, -3, "waypoints");
    lua_pop(L, 1);
}

/* As find_path, plus the smoothed path (librsr 0.2). */
static int m_find_path_smoothed(lua_State *L);

/* ---- librsr 0.3: the general query ---- */

/* The options of a request, as in rsr.lua: algorithm, agent_size, nearest,
 * max_expansions (0 or math.huge: no limit). */
static const char *const request_keys[] = {"algorithm", "agent_size", "nearest", "max_expansions",
                                           NULL};

/* True when the table at @idx has a named (string) key. */
static int has_options(lua_State *L, int idx) {
    if (lua_type(L, idx) != LUA_TTABLE) return 0;
    idx = lua_absindex(L, idx);
    lua_pushnil(L);
    while (lua_next(L, idx)) {
        lua_pop(L, 1);
        if (lua_type(L, -1) == LUA_TSTRING) {
            lua_pop(L, 1);
            return 1;
        }
    }
    return 0;
}

static uint64_t budget_arg(lua_State *L, int idx) {
    if (lua_isnil(L, idx)) return 0;
    if (lua_isinteger(L, idx)) {
        const lua_Integer v = lua_tointeger(L, idx);
        if (v < 0)
            raise(L, RSR_ERR_INVALID_ARGUMENT, "max_expansions must be a whole number not below 0");
        return (uint64_t)v;
    }
    const lua_Number v = lua_type(L, idx) == LUA_TNUMBER ? lua_tonumber(L, idx) : -1;
    if (v == HUGE_VAL) return 0;
    if (!(v >= 0) || v != floor(v) || v >= 9223372036854775808.0)
        raise(L, RSR_ERR_INVALID_ARGUMENT, "max_expansions must be a whole number not below 0");
    return (uint64_t)v;
}

/* Fills *r for (sx, sy) -> (gx, gy) from the options table at @opts; an
 * absent agent_size is @size. Any other named key raises. */
static void request_arg(lua_State *L, int opts, int32_t sx, int32_t sy, int32_t gx, int32_t gy,
                        int size, rsr_request *r) {
    opts = lua_absindex(L, opts);
    lua_pushnil(L);
    while (lua_next(L, opts)) {
        lua_pop(L, 1);
        if (lua_type(L, -1) != LUA_TSTRING) continue;
        const char *key = lua_tostring(L, -1);
        int known = 0;
        for (int i = 0; request_keys[i] && !known; ++i) known = !strcmp(request_keys[i], key);
        if (!known) raisef(L, RSR_ERR_INVALID_ARGUMENT, "unknown request option %s", key);
    }
    memset(r, 0, sizeof *r);
    r->size = (uint32_t)sizeof *r;
    r->sx = sx, r->sy = sy, r->gx = gx, r->gy = gy;
    lua_getfield(L, opts, "nearest");
    if (!lua_isnil(L, -1) && lua_type(L, -1) != LUA_TBOOLEAN)
        raisef(L, RSR_ERR_INVALID_ARGUMENT, "nearest must be true or false, not %s",
               luaL_typename(L, -1));
    r->flags = lua_toboolean(L, -1) ? RSR_REQUEST_NEAREST : 0u;
    lua_getfield(L, opts, "max_expansions");
    r->max_expansions = budget_arg(L, -1);
    lua_getfield(L, opts, "algorithm");
    r->algorithm = name_arg(L, -1, rsr_algorithm_names, "algorithm", "auto");
    lua_getfield(L, opts, "agent_size");
    r->agent_size = lua_isnil(L, -1) ? size : (int32_t)size_arg(L, -1, "agent size");
    lua_pop(L, 4);
}

static int m_find_path(lua_State *L) {
    lmap *m = check_map(L, 1);
    const int32_t sx = coord_arg(L, 2, "sx"), sy = coord_arg(L, 3, "sy");
    const int32_t gx = coord_arg(L, 4, "gx"), gy = coord_arg(L, 5, "gy");
    if (lua_type(L, 6) == LUA_TTABLE) { /* librsr 0.3: request options */
        rsr_request r;
        request_arg(L, 6, sx, sy, gx, gy, 1, &r);
        if (!m->scratch) check(L, rsr_path_create(&m->scratch));
        check(L, rsr_find_path_request(m->map, &r, m->scratch));
        push_path(L, m->scratch);
        return 1;
    }
    const rsr_algorithm alg =
        (rsr_algorithm)name_arg(L, 6, rsr_algorithm_names, "algorithm", "auto");
    if (!m->scratch) check(L, rsr_path_create(&m->scratch));
    if (alg == RSR_ALGORITHM_AUTO) check(L, rsr_find_path(m->map, sx, sy, gx, gy, m->scratch));
    else check(L, rsr_find_path_with(m->map, sx, sy, gx, gy, alg, m->scratch));
    push_path(L, m->scratch);
    return 1;
}

/* librsr 0.2: the path towards a goal that may be unreachable, with
 * `partial` true when it ends at the reachable cell nearest to the goal. */
static int m_find_path_nearest(lua_State *L) {
    lmap *m = check_map(L, 1);
    const int32_t sx = coord_arg(L, 2, "sx"), sy = coord_arg(L, 3, "sy");
    const int32_t gx = coord_arg(L, 4, "gx"), gy = coord_arg(L, 5, "gy");
    const rsr_algorithm alg =
        (rsr_algorithm)name_arg(L, 6, rsr_algorithm_names, "algorithm", "auto");
    if (!m->scratch) check(L, rsr_path_create(&m->scratch));
    int partial = 0;
    check(L, rsr_find_path_nearest(m->map, sx, sy, gx, gy, alg, m->scratch, &partial));
    push_path(L, m->scratch);
    lua_pushboolean(L, partial);
    lua_setfield(L, -2, "partial");
    return 1;
}

static int m_find_path_smoothed(lua_State *L) {
    lmap *m = check_map(L, 1);
    m_find_path(L);
    const size_t ns = rsr_path_smoothed(m->map, m->scratch, NULL, 0, NULL);
    rsr_point *pts = lua_newuserdatauv(L, (ns ? ns : 1) * sizeof *pts, 0);
    double length = 0.0;
    rsr_path_smoothed(m->map, m->scratch, pts, ns, &length);
    push_points(L, pts, ns);
    lua_setfield(L, -3, "smoothed");
    lua_pop(L, 1);
    lua_pushnumber(L, length);
    lua_setfield(L, -2, "smoothed_length");
    return 1;
}

/* ---- librsr 0.2: time-sliced queries ---- */

#define SEARCH_META "rsr.Search"

/* A search userdata: its own rsr_path; its user value keeps the map alive. */
typedef struct lsearch {
    rsr_path *path;
    int done;
} lsearch;

/* Pushes nothing and returns 0 while in progress; else pushes the path
 * (or raises) and marks the search done. */
static int search_result(lua_State *L, lsearch *s, rsr_status st) {
    if (st == RSR_IN_PROGRESS) return 0;
    s->done = 1;
    check(L, st);
    push_path(L, s->path);
    return 1;
}

static int m_begin_search(lua_State *L) {
    lmap *m = check_map(L, 1);
    const int32_t sx = coord_arg(L, 2, "sx"), sy = coord_arg(L, 3, "sy");
    const int32_t gx = coord_arg(L, 4, "gx"), gy = coord_arg(L, 5, "gy");
    rsr_request r;
    const int requested = lua_type(L, 6) == LUA_TTABLE; /* librsr 0.3: request options */
    if (requested) {
        if (!lua_isnoneornil(L, 7))
            raise(L, RSR_ERR_INVALID_ARGUMENT, "agent_size goes in the options table");
        request_arg(L, 6, sx, sy, gx, gy, 1, &r);
    }
    const rsr_algorithm alg =
        requested ? RSR_ALGORITHM_AUTO
                  : (rsr_algorithm)name_arg(L, 6, rsr_algorithm_names, "algorithm", "auto");
    const int size = requested || lua_isnoneornil(L, 7) ? 1 : (int)size_arg(L, 7, "agent size");
    lsearch *s = lua_newuserdatauv(L, sizeof *s, 1);
    s->path = NULL;
    s->done = 0;
    luaL_setmetatable(L, SEARCH_META);
    lua_pushvalue(L, 1);
    lua_setiuservalue(L, -2, 1);
    check(L, rsr_path_create(&s->path));
    const int top = lua_gettop(L);
    const rsr_status begun =
        requested   ? rsr_find_path_begin_request(m->map, &r, s->path)
        : size == 1 ? rsr_find_path_begin(m->map, sx, sy, gx, gy, alg, s->path)
                    : rsr_find_path_begin_sized(m->map, sx, sy, gx, gy, size, alg, s->path);
    if (search_result(L, s, begun)) lua_pop(L, 1); /* answered at once: step() will return it */
    lua_settop(L, top);
    return 1;
}

static int s_step(lua_State *L) {
    lsearch *s = luaL_checkudata(L, 1, SEARCH_META);
    const int32_t n = lua_isnoneornil(L, 2) ? 100 : size_arg(L, 2, "max_expansions");
    if (n <= 0) raise(L, RSR_ERR_INVALID_ARGUMENT, "max_expansions must be positive");
    /* librsr 0.2: an optional time budget in ns; math.huge is none. */
    const int timed = !lua_isnoneornil(L, 3);
    const uint64_t max_ns = ns_arg(L, 3);
    if (s->done) {
        push_path(L, s->path);
        return 1;
    }
    lua_getiuservalue(L, 1, 1);
    lmap *m = check_map(L, -1);
    rsr_status st = timed ? rsr_find_path_step_timed(m->map, s->path, (uint64_t)n, max_ns)
                          : rsr_find_path_step(m->map, s->path, (uint64_t)n);
    if (st != RSR_IN_PROGRESS && st != RSR_OK) s->done = 1;
    if (search_result(L, s, st)) return 1;
    lua_pushnil(L);
    return 1;
}

static int s_cancel(lua_State *L) {
    lsearch *s = luaL_checkudata(L, 1, SEARCH_META);
    rsr_find_path_cancel(s->path);
    s->done = 1;
    return 0;
}

/* Bytes the search's own rsr_path holds (rsr_path_memory_bytes). */
static int s_memory_bytes(lua_State *L) {
    lsearch *s = luaL_checkudata(L, 1, SEARCH_META);
    lua_pushinteger(L, (lua_Integer)rsr_path_memory_bytes(s->path));
    return 1;
}

static int s_gc(lua_State *L) {
    lsearch *s = luaL_checkudata(L, 1, SEARCH_META);
    rsr_path_destroy(s->path);
    s->path = NULL;
    return 0;
}

static const luaL_Reg search_methods[] = {
    {"step", s_step},
    {"cancel", s_cancel},
    {"memory_bytes", s_memory_bytes},
    {NULL, NULL},
};

/* Agents of several sizes: as in rsr.lua. */
static int m_enable_agent_size(lua_State *L) {
    lmap *m = check_map(L, 1);
    check(L, rsr_map_enable_agent_size(m->map, (int)size_arg(L, 2, "agent size")));
    lua_settop(L, 1);
    return 1;
}

static int m_disable_agent_size(lua_State *L) {
    lmap *m = check_map(L, 1);
    check(L, rsr_map_disable_agent_size(m->map, (int)size_arg(L, 2, "agent size")));
    lua_settop(L, 1);
    return 1;
}

static int m_agent_size_enabled(lua_State *L) {
    lmap *m = check_map(L, 1);
    lua_pushboolean(L, rsr_map_agent_size_enabled(m->map, (int)size_arg(L, 2, "agent size")));
    return 1;
}

static int m_agent_fits(lua_State *L) {
    lmap *m = check_map(L, 1);
    const int32_t x = coord_arg(L, 2, "x"), y = coord_arg(L, 3, "y");
    lua_pushboolean(L, rsr_map_agent_fits(m->map, x, y, (int)size_arg(L, 4, "agent size")));
    return 1;
}

static int m_find_path_sized(lua_State *L) {
    lmap *m = check_map(L, 1);
    const int32_t sx = coord_arg(L, 2, "sx"), sy = coord_arg(L, 3, "sy");
    const int32_t gx = coord_arg(L, 4, "gx"), gy = coord_arg(L, 5, "gy");
    const int k = (int)size_arg(L, 6, "agent size");
    if (!m->scratch) check(L, rsr_path_create(&m->scratch));
    check(L, rsr_find_path_sized(m->map, sx, sy, gx, gy, k, m->scratch));
    push_path(L, m->scratch);
    return 1;
}

/* Reads query @i (1-based) of the table at stack index 2 into *q. */
static void query_arg(lua_State *L, lua_Integer i, rsr_query *q) {
    if (lua_rawgeti(L, 2, i) != LUA_TTABLE || lua_rawlen(L, -1) != 4)
        raisef(L, RSR_ERR_INVALID_ARGUMENT, "query %d must be {sx, sy, gx, gy}", (int)i);
    int32_t v[4];
    for (int k = 0; k < 4; ++k) {
        lua_rawgeti(L, -1, k + 1);
        v[k] = coord_arg(L, -1, "query coordinate");
        lua_pop(L, 1);
    }
    lua_pop(L, 1);
    q->sx = v[0], q->sy = v[1], q->gx = v[2], q->gy = v[3];
}

/* Pushes the result table of a batch: {cost =} or {error =}, and partial
 * where @partial (may be NULL) is 0 or 1 (-1: not known). */
static void push_batch(lua_State *L, size_t n, const double *costs, const rsr_status *statuses,
                       const signed char *partial) {
    lua_createtable(L, (int)n, 0);
    for (size_t i = 0; i < n; ++i) {
        lua_createtable(L, 0, 2);
        if (statuses[i] == RSR_OK) {
            lua_pushnumber(L, costs[i]);
            lua_setfield(L, -2, "cost");
            if (partial && partial[i] >= 0) {
                lua_pushboolean(L, partial[i]);
                lua_setfield(L, -2, "partial");
            }
        } else {
            push_error(L, statuses[i], rsr_status_string(statuses[i]));
            lua_setfield(L, -2, "error");
        }
        lua_rawseti(L, -2, (lua_Integer)i + 1);
    }
}

/* librsr 0.3: a batch of requests, each query {sx, sy, gx, gy, options...};
 * a nearest query's result also says partial. */
static int find_paths_request(lua_State *L, const rsr_map *map, size_t n, unsigned threads,
                              int size) {
    const size_t bytes =
        n * (sizeof(rsr_request) + sizeof(rsr_path *) + sizeof(double) + sizeof(rsr_status) + 1);
    unsigned char *buf = lua_newuserdatauv(L, bytes ? bytes : 1, 0);
    rsr_request *rs = (rsr_request *)buf;
    rsr_path **paths = (rsr_path **)(buf + n * sizeof(rsr_request));
    double *costs = (double *)(buf + n * (sizeof(rsr_request) + sizeof(rsr_path *)));
    rsr_status *statuses =
        (rsr_status *)(buf + n * (sizeof(rsr_request) + sizeof(rsr_path *) + sizeof(double)));
    signed char *partial = (signed char *)(buf + n * (sizeof(rsr_request) + sizeof(rsr_path *) +
                                                      sizeof(double) + sizeof(rsr_status)));
    for (size_t i = 0; i < n; ++i) {
        const lua_Integer q = (lua_Integer)i + 1;
        if (lua_rawgeti(L, 2, q) != LUA_TTABLE || lua_rawlen(L, -1) != 4)
            raisef(L, RSR_ERR_INVALID_ARGUMENT, "query %d must be {sx, sy, gx, gy, ...}", (int)q);
        int32_t v[4];
        for (int k = 0; k < 4; ++k) {
            lua_rawgeti(L, -1, k + 1);
            v[k] = coord_arg(L, -1, "query coordinate");
            lua_pop(L, 1);
        }
        request_arg(L, -1, v[0], v[1], v[2], v[3], size, &rs[i]);
        lua_pop(L, 1);
        paths[i] = NULL;
        partial[i] = -1;
    }
    /* Paths for the nearest queries only, freed before anything can raise. */
    rsr_status st = RSR_OK;
    for (size_t i = 0; i < n && st == RSR_OK; ++i)
        if (rs[i].flags & RSR_REQUEST_NEAREST) st = rsr_path_create(&paths[i]);
    if (st == RSR_OK) st = rsr_find_paths_request(map, rs, n, paths, costs, statuses, threads);
    for (size_t i = 0; i < n; ++i) {
        if (!paths[i]) continue;
        partial[i] = (signed char)rsr_path_partial(paths[i]);
        rsr_path_destroy(paths[i]);
    }
    check(L, st);
    push_batch(L, n, costs, statuses, partial);
    return 1;
}

static int m_find_paths(lua_State *L) {
    const rsr_map *map = check_map(L, 1)->map;
    if (lua_type(L, 2) != LUA_TTABLE)
        raisef(L, RSR_ERR_INVALID_ARGUMENT, "queries must be a table, not %s", luaL_typename(L, 2));
    const int32_t threads = lua_isnoneornil(L, 3) ? 0 : size_arg(L, 3, "threads");
    if (threads < 0) raise(L, RSR_ERR_INVALID_ARGUMENT, "threads must not be negative");
    const int size = lua_isnoneornil(L, 4) ? 1 : (int)size_arg(L, 4, "agent size");
    const size_t n = lua_rawlen(L, 2);
    for (size_t i = 0; i < n; ++i) {
        lua_rawgeti(L, 2, (lua_Integer)i + 1);
        const int options = has_options(L, -1);
        lua_pop(L, 1);
        if (options) return find_paths_request(L, map, n, (unsigned)threads, size);
    }
    /* One userdata holds the queries, costs and statuses: freed by the GC,
     * also when an error is raised below. */
    const size_t bytes = n * (sizeof(rsr_query) + sizeof(double) + sizeof(rsr_status));
    unsigned char *buf = lua_newuserdatauv(L, bytes ? bytes : 1, 0);
    rsr_query *qs = (rsr_query *)buf;
    double *costs = (double *)(buf + n * sizeof(rsr_query));
    rsr_status *statuses = (rsr_status *)(buf + n * (sizeof(rsr_query) + sizeof(double)));
    for (size_t i = 0; i < n; ++i) query_arg(L, (lua_Integer)i + 1, &qs[i]);
    check(L, size == 1 ? rsr_find_paths(map, qs, n, NULL, costs, statuses, (unsigned)threads)
                       : rsr_find_paths_sized(map, qs, n, size, NULL, costs, statuses,
                                              (unsigned)threads));
    push_batch(L, n, costs, statuses, NULL);
    return 1;
}

static const luaL_Reg map_methods[] = {
    {"close", m_close},
    {"closed", m_closed},
    {"copy", m_copy},
    {"width", m_width},
    {"height", m_height},
    {"neighborhood", m_neighborhood},
    {"blocked", m_blocked},
    {"set", m_set},
    {"update_region", m_update_region},
    {"preprocess", m_preprocess},
    {"is_preprocessed", m_is_preprocessed},
    {"maintain", m_maintain},
    {"get_option", m_get_option},
    {"set_option", m_set_option},
    {"stat", m_stat},
    {"stats", m_stats},
    {"rectangle_at", m_rectangle_at},
    {"rectangle", m_rectangle},
    {"is_retained", m_is_retained},
    {"find_path", m_find_path},
    {"find_paths", m_find_paths},
    {"component", m_component},
    {"connected", m_connected},
    {"find_path_smoothed", m_find_path_smoothed},
    {"begin_search", m_begin_search},
    {"enable_agent_size", m_enable_agent_size},
    {"disable_agent_size", m_disable_agent_size},
    {"agent_size_enabled", m_agent_size_enabled},
    {"agent_fits", m_agent_fits},
    {"find_path_sized", m_find_path_sized},
    {"find_path_nearest", m_find_path_nearest},
    {NULL, NULL},
};

static const luaL_Reg module_functions[] = {
    {"new", l_new},
    {"load", l_load},
    {"parse", l_parse},
    {"version", l_version},
    {"version_number", l_version_number},
    {"is_error", l_is_error},
    {NULL, NULL},
};

int luaopen_rsr(lua_State *L) {
    luaL_newmetatable(L, ERROR_META);
    lua_pushcfunction(L, error_tostring);
    lua_setfield(L, -2, "__tostring");
    lua_pop(L, 1);

    luaL_newmetatable(L, SEARCH_META);
    luaL_newlib(L, search_methods);
    lua_setfield(L, -2, "__index");
    lua_pushcfunction(L, s_gc);
    lua_setfield(L, -2, "__gc");
    lua_pop(L, 1);

    luaL_newmetatable(L, MAP_META);
    luaL_newlib(L, map_methods);
    lua_pushvalue(L, -1);
    lua_setfield(L, -3, "__index");
    lua_pushcfunction(L, m_close);
    lua_setfield(L, -3, "__gc");
    lua_pushcfunction(L, m_close);
    lua_setfield(L, -3, "__close");
    lua_pushcfunction(L, m_tostring);
    lua_setfield(L, -3, "__tostring");

    luaL_newlib(L, module_functions);
    lua_rotate(L, -2, 1); /* module below the methods table */
    lua_setfield(L, -2, "Map");
    lua_newtable(L);
    for (const rsr_lua_name *n = rsr_status_names; n->name; ++n) {
        lua_pushinteger(L, n->value);
        lua_setfield(L, -2, n->name);
    }
    lua_setfield(L, -2, "status");
    lua_pushinteger(L, RSR_MAX_AGENT_SIZE);
    lua_setfield(L, -2, "MAX_AGENT_SIZE");
    return 1;
}
