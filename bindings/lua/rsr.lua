-- SPDX-License-Identifier: MIT
-- librsr from LuaJIT through the FFI: optimal grid pathfinding with
-- Rectangular Symmetry Reduction.
--
--   local rsr = require("rsr")
--   local m = rsr.load("data/maps/arena2.map")
--   m:preprocess()
--   local path = m:find_path(91, 2, 279, 207)
--   print(path.cost, #path, path[1].x, path[1].y)
--   m:close()                      -- or leave it to the garbage collector
--
-- The C library is librsr.so.1 (the loader's search), or the file named by
-- the RSR_LIBRARY environment variable, or rsr.load_library(path); it is
-- loaded on first use. Failures raise an error object (a table with
-- `status`, `name` and `message`; tostring gives "rsr: name: message").
local ffi = require("ffi")

-- The declarations and enums of rsr.h, generated from the header at build
-- time (bindings/lua/gen-cdef.py) and installed next to this file; in a
-- build tree it is <build>/bindings/rsr_cdef.lua. Nothing here copies rsr.h.
local found, api = pcall(require, "rsr_cdef")
if not found then
  error("rsr: rsr_cdef.lua, generated when librsr is built, is not on package.path (" ..
        tostring(api) .. ")", 2)
end
ffi.cdef(api.cdef)

-- Binding name -> value for one enum of rsr.h ("free_cells" -> 1).
local function names_of(enum)
  local out = {}
  for _, member in ipairs(api.enums[enum]) do out[member[2]] = member[3] end
  return out
end

local M = {}

-- rsr_status numbers and the names errors carry.
M.status = names_of("rsr_status")
local status_name = {}
for name, number in pairs(M.status) do status_name[number] = name end

local Error = {}
Error.__index = Error
Error.__tostring = function(e) return "rsr: " .. e.name .. ": " .. e.message end

local function raise(status, message)
  error(setmetatable({status = status, name = status and status_name[status] or "LIBRARY",
                      message = message}, Error), 3)
end

-- True when `e` (what pcall caught) is an error from this module.
function M.is_error(e) return getmetatable(e) == Error end

local C -- the loaded library

function M.load_library(path)
  local where = path or os.getenv("RSR_LIBRARY") or "librsr.so.1"
  local ok, lib = pcall(ffi.load, where)
  if not ok then
    local hint = ""
    if not path and not os.getenv("RSR_LIBRARY") then
      hint = " (install librsr, or set RSR_LIBRARY to the path of librsr.so.1)"
    end
    raise(nil, "cannot load " .. where .. ": " .. tostring(lib) .. hint)
  end
  -- A library without our symbols is the wrong file: say so now, not later.
  local found, missing = pcall(function() return lib.rsr_find_paths end)
  if not found then raise(nil, where .. " is not librsr: " .. tostring(missing)) end
  C = lib
  return lib
end

local function lib() return C or M.load_library() end

local function check(status)
  status = tonumber(status)
  if status ~= 0 then
    local detail = ffi.string(C.rsr_last_error())
    if detail == "" then detail = ffi.string(C.rsr_status_string(status)) end
    raise(status, detail)
  end
end

local function invalid(message) raise(M.status.INVALID_ARGUMENT, message) end

-- A Lua number that is a whole int32; FFI conversion would truncate 1.5 or wrap 2^40.
local function int32(v, what, status)
  if type(v) ~= "number" or v ~= math.floor(v) then
    invalid(what .. " must be an integer, not " .. (type(v) == "number" and tostring(v) or type(v)))
  end
  if v < -2147483648 or v > 2147483647 then
    raise(status or M.status.INVALID_ARGUMENT, what .. " " .. tostring(v) .. " does not fit in 32 bits")
  end
  return v
end

local function coord(v, what) return int32(v, what, M.status.OUT_OF_BOUNDS) end

local function neighborhood(nb)
  if nb == nil then return 8 end
  return int32(nb, "neighborhood")
end

-- string.char(unpack(t)) fails on long tables; build large buffers in chunks.
local function chars(t)
  local parts = {}
  for i = 1, #t, 4096 do parts[#parts + 1] = string.char(unpack(t, i, math.min(i + 4095, #t))) end
  return table.concat(parts)
end

-- Cells as a Lua string of width*height bytes: from a string (nonzero bytes
-- blocked), a flat table or a table of rows (truthy non-zero values blocked).
local function cell_bytes(cells, width, height)
  if type(cells) == "string" then
    if width and height and #cells ~= width * height then
      invalid(("cells has %d bytes, expected %d x %d"):format(#cells, width, height))
    end
    return cells, width, height
  end
  if type(cells) ~= "table" then invalid("cells must be a string or a table, not " .. type(cells)) end
  local out, n = {}, 0
  local function put(v)
    n = n + 1
    out[n] = (v and v ~= 0) and 1 or 0
  end
  if type(cells[1]) == "table" then
    local w = #cells[1]
    if width and w ~= width then invalid(("cells rows have %d cells, expected %d"):format(w, width)) end
    if height and #cells ~= height then invalid(("cells has %d rows, expected %d"):format(#cells, height)) end
    for _, row in ipairs(cells) do
      if type(row) ~= "table" or #row ~= w then invalid("cells rows must all have the same length") end
      for i = 1, w do put(row[i]) end
    end
    width, height = w, #cells
  else
    for i = 1, #cells do put(cells[i]) end
    if width and height and n ~= width * height then
      invalid(("cells has %d values, expected %d x %d"):format(n, width, height))
    end
  end
  return chars(out), width, height
end

local Map = {}
Map.__index = Map
M.Map = Map

local function wrap(out)
  local handle = ffi.gc(out[0], C.rsr_map_destroy)
  return setmetatable({handle = handle}, Map)
end

-- rsr.new(width, height [, cells [, neighborhood]]): cells nil for all free.
function M.new(width, height, cells, nb)
  width, height, nb = int32(width, "width"), int32(height, "height"), neighborhood(nb)
  lib()
  local data
  if cells ~= nil then data = cell_bytes(cells, width, height) end
  local out = ffi.new("rsr_map *[1]")
  check(C.rsr_map_create(width, height, data and ffi.cast("const uint8_t *", data), nb, out))
  return wrap(out)
end

-- rsr.load(path [, neighborhood]): a Moving AI .map file.
function M.load(path, nb)
  if type(path) ~= "string" then invalid("path must be a string, not " .. type(path)) end
  if path:find("\0", 1, true) then invalid("path contains a NUL byte") end
  nb = neighborhood(nb)
  lib()
  local out = ffi.new("rsr_map *[1]")
  check(C.rsr_map_load(path, nb, out))
  return wrap(out)
end

-- rsr.parse(text [, neighborhood]): Moving AI map text.
function M.parse(text, nb)
  if type(text) ~= "string" then invalid("text must be a string, not " .. type(text)) end
  nb = neighborhood(nb)
  lib()
  local out = ffi.new("rsr_map *[1]")
  check(C.rsr_map_parse(text, #text, nb, out))
  return wrap(out)
end

function M.version() return ffi.string(lib().rsr_version()) end
function M.version_number() return tonumber(lib().rsr_version_number()) end

local function live(self)
  if getmetatable(self) ~= Map then invalid("expected a map (call it as map:method(...))") end
  if self.handle == nil then invalid("operation on a closed map") end
  return self.handle
end

-- Frees the C map now; later calls raise. Closing twice is fine.
function Map:close()
  if getmetatable(self) ~= Map then invalid("expected a map (call it as map:close())") end
  if self.handle ~= nil then
    C.rsr_map_destroy(ffi.gc(self.handle, nil))
    self.handle = nil
  end
  if self.scratch ~= nil then
    C.rsr_path_destroy(ffi.gc(self.scratch, nil))
    self.scratch = nil
  end
end

function Map:closed() return self.handle == nil end

function Map:copy()
  local out = ffi.new("rsr_map *[1]")
  check(C.rsr_map_copy(live(self), out))
  return wrap(out)
end

function Map:width() return tonumber(C.rsr_map_width(live(self))) end
function Map:height() return tonumber(C.rsr_map_height(live(self))) end
function Map:neighborhood() return tonumber(C.rsr_map_neighborhood(live(self))) end

local function inside(h, x, y)
  local w, hh = C.rsr_map_width(h), C.rsr_map_height(h)
  if x < 0 or y < 0 or x >= w or y >= hh then
    raise(M.status.OUT_OF_BOUNDS, ("(%d, %d) is outside the %dx%d map"):format(x, y, w, hh))
  end
end

-- true when (x, y) is blocked; raises for a cell outside the map.
function Map:blocked(x, y)
  local h = live(self)
  x, y = coord(x, "x"), coord(y, "y")
  inside(h, x, y)
  return C.rsr_map_is_blocked(h, x, y) ~= 0
end

-- Blocks (true) or frees (false) one cell: rsr_update_cell.
function Map:set(x, y, blocked)
  local h = live(self)
  x, y = coord(x, "x"), coord(y, "y")
  if type(blocked) ~= "boolean" then invalid("blocked must be true or false, not " .. type(blocked)) end
  check(C.rsr_update_cell(h, x, y, blocked and 1 or 0))
end

-- Sets a block at (x, y) from cells (as rsr.new takes them; a string or a
-- flat table needs width and height): rsr_update_region.
function Map:update_region(x, y, cells, width, height)
  local h = live(self)
  x, y = coord(x, "x"), coord(y, "y")
  if width ~= nil then width = int32(width, "width") end
  if height ~= nil then height = int32(height, "height") end
  local data, w, hh = cell_bytes(cells, width, height)
  if not w or not hh then invalid("a flat cells buffer needs width and height") end
  check(C.rsr_update_region(h, x, y, w, hh, ffi.cast("const uint8_t *", data)))
end

function Map:preprocess()
  check(C.rsr_preprocess(live(self)))
  return self
end

function Map:is_preprocessed() return C.rsr_map_is_preprocessed(live(self)) ~= 0 end

local NO_DEADLINE = ffi.new("uint64_t", -1)

-- A count of nanoseconds for the C API: nil or math.huge (2^63 and above)
-- is no limit.
local function nanoseconds(max_ns)
  if max_ns == nil then return NO_DEADLINE end
  if type(max_ns) ~= "number" or not (max_ns >= 0) then
    invalid("max_ns must be a number not below 0")
  end
  return max_ns >= 2 ^ 63 and NO_DEADLINE or ffi.new("uint64_t", math.floor(max_ns))
end

-- Brings back what updates left short of a fresh preprocess
-- (rsr_map_maintain): the landmarks computed again, the block tree built
-- again, the default search chosen again, each step only while what is
-- left of max_ns nanoseconds covers it (nil: until done). true when
-- nothing is left, false when something is.
function Map:maintain(max_ns)
  local st = tonumber(C.rsr_map_maintain(live(self), nanoseconds(max_ns)))
  if st == M.status.IN_PROGRESS then return false end
  check(st)
  return true
end

local options, stats = names_of("rsr_option"), names_of("rsr_map_stat")

local function key_of(tab, name, what)
  local key = tab[name]
  if not key then invalid("unknown " .. what .. " " .. tostring(name)) end
  return key
end

function Map:get_option(name)
  local h = live(self)
  local v = ffi.new("int[1]")
  check(C.rsr_map_get_option(h, key_of(options, name, "option"), v))
  return v[0] ~= 0
end

function Map:set_option(name, on)
  local h = live(self)
  if type(on) ~= "boolean" then invalid("option value must be true or false, not " .. type(on)) end
  check(C.rsr_map_set_option(h, key_of(options, name, "option"), on and 1 or 0))
end

-- One statistic by name (free_cells, rectangles, retained, memory_bytes,
-- preprocess_ns), as a Lua number.
function Map:stat(name)
  local h = live(self)
  local v = ffi.new("uint64_t[1]")
  check(C.rsr_map_get_stat(h, key_of(stats, name, "statistic"), v))
  return tonumber(v[0])
end

function Map:stats()
  local out = {}
  for name in pairs(stats) do out[name] = self:stat(name) end
  return out
end

-- Id of the rectangle holding (x, y), or nil.
function Map:rectangle_at(x, y)
  local id = C.rsr_map_rectangle_at(live(self), coord(x, "x"), coord(y, "y"))
  return id >= 0 and tonumber(id) or nil
end

-- x, y, width, height of rectangle id.
function Map:rectangle(id)
  local h = live(self)
  local box = ffi.new("int32_t[4]")
  check(C.rsr_map_rectangle(h, coord(id, "rectangle id"), box, box + 1, box + 2, box + 3))
  return box[0], box[1], box[2], box[3]
end

function Map:is_retained(x, y)
  return C.rsr_map_is_retained(live(self), coord(x, "x"), coord(y, "y")) ~= 0
end

local algorithms = names_of("rsr_algorithm")

local function read_path(p)
  local n = tonumber(C.rsr_path_size(p))
  local pts = C.rsr_path_points(p)
  local out = {cost = C.rsr_path_cost(p), nodes_expanded = tonumber(C.rsr_path_nodes_expanded(p)),
               nodes_generated = tonumber(C.rsr_path_nodes_generated(p))}
  for i = 0, n - 1 do out[i + 1] = {x = pts[i].x, y = pts[i].y} end
  -- librsr 0.3: true when a nearest query ended short of an unreachable goal.
  out.partial = C.rsr_path_partial(p) ~= 0
  -- librsr 0.2: where the direction changes, ends included.
  local nw = tonumber(C.rsr_path_waypoints(p, nil, 0))
  local buf = ffi.new("rsr_point[?]", math.max(nw, 1))
  C.rsr_path_waypoints(p, buf, nw)
  out.waypoints = {}
  for i = 0, nw - 1 do out.waypoints[i + 1] = {x = buf[i].x, y = buf[i].y} end
  return out
end

-- The map's own rsr_path, made on first use and reused by every query
-- (so a query allocates nothing once the path has grown to fit).
local function scratch_path(map)
  if map.scratch == nil then
    local out = ffi.new("rsr_path *[1]")
    check(C.rsr_path_create(out))
    map.scratch = ffi.gc(out[0], C.rsr_path_destroy)
  end
  return map.scratch
end

-- librsr 0.3: the general query. Options, a table of any of
--   algorithm      a name as find_path takes it ("auto" by default)
--   agent_size     the agent's side (anchors; enable_agent_size first), 1
--   nearest        true: an unreachable goal (blocked or cut off; it must be
--                  on the map) is answered with the path to the reachable cell
--                  nearest to it, and the path's partial is true
--   max_expansions the most nodes the search may expand (0 or math.huge: no
--                  limit); past it the query raises BUDGET
-- fill an rsr_request; any other named key raises.
local request_keys = {algorithm = true, agent_size = true, nearest = true, max_expansions = true}
local REQUEST_NEAREST = names_of("rsr_request_flag").nearest

local function fill_request(r, sx, sy, gx, gy, opts)
  for k in pairs(opts) do
    if type(k) == "string" and not request_keys[k] then invalid("unknown request option " .. k) end
  end
  if opts.nearest ~= nil and type(opts.nearest) ~= "boolean" then
    invalid("nearest must be true or false, not " .. type(opts.nearest))
  end
  local budget = opts.max_expansions or 0
  if budget == math.huge then budget = 0 end
  if type(budget) ~= "number" or budget < 0 or budget ~= math.floor(budget) or budget >= 2 ^ 63 then
    invalid("max_expansions must be a whole number not below 0")
  end
  r.size = ffi.sizeof("rsr_request")
  r.flags = opts.nearest and REQUEST_NEAREST or 0
  r.sx, r.sy, r.gx, r.gy = coord(sx, "sx"), coord(sy, "sy"), coord(gx, "gx"), coord(gy, "gy")
  r.algorithm = key_of(algorithms, opts.algorithm or "auto", "algorithm")
  r.agent_size = int32(opts.agent_size or 1, "agent size")
  r.max_expansions = budget
  return r
end

-- The optimal path from (sx, sy) to (gx, gy): an array of {x =, y =} with
-- fields cost, nodes_expanded, nodes_generated, partial. The fifth argument
-- is an algorithm ("auto", the default, "astar", "rsr", ...) or a table of
-- request options (above).
function Map:find_path(sx, sy, gx, gy, algorithm)
  local h = live(self)
  if type(algorithm) == "table" then
    local r = fill_request(ffi.new("rsr_request"), sx, sy, gx, gy, algorithm)
    local scratch = scratch_path(self)
    check(C.rsr_find_path_request(h, r, scratch))
    return read_path(scratch)
  end
  sx, sy, gx, gy = coord(sx, "sx"), coord(sy, "sy"), coord(gx, "gx"), coord(gy, "gy")
  local alg = key_of(algorithms, algorithm or "auto", "algorithm")
  local scratch = scratch_path(self)
  if alg == algorithms.auto then
    check(C.rsr_find_path(h, sx, sy, gx, gy, scratch))
  else
    check(C.rsr_find_path_with(h, sx, sy, gx, gy, alg, scratch))
  end
  return read_path(scratch)
end

-- As find_path, plus `smoothed` (the string-pulled any-angle path over the
-- waypoints, {x =, y =} cell centres) and `smoothed_length` (Euclidean).
-- Derived from the optimal grid path: not an optimal any-angle path.
function Map:find_path_smoothed(sx, sy, gx, gy, algorithm)
  local out = self:find_path(sx, sy, gx, gy, algorithm)
  local h = self.handle
  local ns = tonumber(C.rsr_path_smoothed(h, self.scratch, nil, 0, nil))
  local buf = ffi.new("rsr_point[?]", math.max(ns, 1))
  local length = ffi.new("double[1]")
  C.rsr_path_smoothed(h, self.scratch, buf, ns, length)
  out.smoothed, out.smoothed_length = {}, length[0]
  for i = 0, ns - 1 do out.smoothed[i + 1] = {x = buf[i].x, y = buf[i].y} end
  return out
end

-- librsr 0.2: the path from (sx, sy) towards (gx, gy), a goal that may be
-- blocked or cut off (it must be on the map): find_path's answer when the
-- goal is reachable (partial = false), else the path to the reachable cell
-- nearest to it (straight-line distance; ties by cost, then row, then
-- column) with partial = true. Never raises NO_PATH.
function Map:find_path_nearest(sx, sy, gx, gy, algorithm)
  local h = live(self)
  sx, sy, gx, gy = coord(sx, "sx"), coord(sy, "sy"), coord(gx, "gx"), coord(gy, "gy")
  local alg = key_of(algorithms, algorithm or "auto", "algorithm")
  local scratch = scratch_path(self)
  local partial = ffi.new("int[1]")
  check(C.rsr_find_path_nearest(h, sx, sy, gx, gy, alg, scratch, partial))
  local out = read_path(scratch)
  out.partial = partial[0] ~= 0
  return out
end

-- librsr 0.2: time-sliced queries. m:begin_search(sx, sy, gx, gy [, algorithm
-- [, agent_size]]) returns a search; s:step(n [, max_ns]) advances it by at
-- most n expansions (and, given max_ns, for about max_ns nanoseconds, the
-- clock read every 32 expansions; math.huge is no limit) and returns
-- nil while it needs more steps, the path (as find_path's) when done; it
-- raises NO_PATH, MAP_CHANGED (the map changed since it began) and the
-- errors of find_path. s:cancel() drops it. librsr 0.3: with a table of
-- request options in place of the algorithm (as find_path), the steps
-- together count against its max_expansions: the step past it raises BUDGET.
local Search = {}
Search.__index = Search

local function search_result(s, st)
  st = tonumber(st)
  if st == M.status.IN_PROGRESS then return nil end
  s.done = true
  check(st)
  s.path = read_path(s.handle)
  return s.path
end

function Map:begin_search(sx, sy, gx, gy, algorithm, agent_size)
  local h = live(self)
  if type(algorithm) == "table" then
    if agent_size ~= nil then invalid("agent_size goes in the options table") end
    local r = fill_request(ffi.new("rsr_request"), sx, sy, gx, gy, algorithm)
    local out = ffi.new("rsr_path *[1]")
    check(C.rsr_path_create(out))
    local s = setmetatable({map = self, handle = ffi.gc(out[0], C.rsr_path_destroy), done = false}, Search)
    search_result(s, C.rsr_find_path_begin_request(h, r, s.handle))
    return s
  end
  sx, sy, gx, gy = coord(sx, "sx"), coord(sy, "sy"), coord(gx, "gx"), coord(gy, "gy")
  local alg = key_of(algorithms, algorithm or "auto", "algorithm")
  local size = int32(agent_size or 1, "agent size")
  local out = ffi.new("rsr_path *[1]")
  check(C.rsr_path_create(out))
  local s = setmetatable({map = self, handle = ffi.gc(out[0], C.rsr_path_destroy), done = false}, Search)
  if size == 1 then
    search_result(s, C.rsr_find_path_begin(h, sx, sy, gx, gy, alg, s.handle))
  else
    search_result(s, C.rsr_find_path_begin_sized(h, sx, sy, gx, gy, size, alg, s.handle))
  end
  return s
end

function Search:step(n, max_ns)
  if self.done then return self.path end
  n = int32(n or 100, "max_expansions")
  if n <= 0 then invalid("max_expansions must be positive") end
  local st
  if max_ns == nil then
    st = C.rsr_find_path_step(live(self.map), self.handle, n)
  else
    st = C.rsr_find_path_step_timed(live(self.map), self.handle, n, nanoseconds(max_ns))
  end
  local ok, result = pcall(search_result, self, st)
  if not ok then
    self.done = true
    error(result, 2)
  end
  return result
end

function Search:cancel()
  C.rsr_find_path_cancel(self.handle)
  self.done = true
end

-- Bytes the search's own rsr_path holds: its result and the search records
-- and open lists it keeps (rsr_path_memory_bytes).
function Search:memory_bytes() return tonumber(C.rsr_path_memory_bytes(self.handle)) end

-- Agents of several sizes: a size-k agent is a k x k square named by its
-- top-left cell (its anchor); find_path_sized's points are anchors.
M.MAX_AGENT_SIZE = api.macros.RSR_MAX_AGENT_SIZE

-- Builds the view for size k (2..MAX_AGENT_SIZE; 1 is the map itself).
function Map:enable_agent_size(k)
  check(C.rsr_map_enable_agent_size(live(self), int32(k, "agent size")))
  return self
end

function Map:disable_agent_size(k)
  check(C.rsr_map_disable_agent_size(live(self), int32(k, "agent size")))
  return self
end

function Map:agent_size_enabled(k)
  return C.rsr_map_agent_size_enabled(live(self), int32(k, "agent size")) ~= 0
end

-- True when a k x k agent anchored at (x, y) is on the map and free.
function Map:agent_fits(x, y, k)
  local h = live(self)
  return C.rsr_map_agent_fits(h, coord(x, "x"), coord(y, "y"), int32(k, "agent size")) ~= 0
end

-- As find_path (algorithm "auto") for a k x k agent, anchor to anchor.
function Map:find_path_sized(sx, sy, gx, gy, k)
  local h = live(self)
  sx, sy, gx, gy = coord(sx, "sx"), coord(sy, "sy"), coord(gx, "gx"), coord(gy, "gy")
  k = int32(k, "agent size")
  local scratch = scratch_path(self)
  check(C.rsr_find_path_sized(h, sx, sy, gx, gy, k, scratch))
  return read_path(scratch)
end

-- A batch of requests (librsr 0.3): each query {sx, sy, gx, gy, options...}
-- answered as find_path(sx, sy, gx, gy, options) would; a query without
-- options takes the batch's agent size. A nearest query's result says
-- partial.
local function find_paths_request(h, queries, n, threads, size)
  local rs = ffi.new("rsr_request[?]", math.max(n, 1))
  local paths = ffi.new("rsr_path *[?]", math.max(n, 1))
  local owned = {}
  for i, q in ipairs(queries) do
    if type(q) ~= "table" or #q ~= 4 then invalid("query " .. i .. " must be {sx, sy, gx, gy, ...}") end
    fill_request(rs[i - 1], q[1], q[2], q[3], q[4], q)
    if q.agent_size == nil then rs[i - 1].agent_size = size end
    if q.nearest then
      local out = ffi.new("rsr_path *[1]")
      check(C.rsr_path_create(out))
      owned[i] = ffi.gc(out[0], C.rsr_path_destroy)
      paths[i - 1] = owned[i]
    end
  end
  local costs = ffi.new("double[?]", math.max(n, 1))
  local statuses = ffi.new("rsr_status[?]", math.max(n, 1))
  check(C.rsr_find_paths_request(h, rs, n, paths, costs, statuses, threads))
  return costs, statuses, owned
end

local function has_options(q)
  if type(q) ~= "table" then return false end
  for k in pairs(q) do if type(k) == "string" then return true end end
  return false
end

-- Many queries ({sx, sy, gx, gy} each) over `threads` C threads (0: one per
-- core), for agents of size agent_size (default 1; anchors, as
-- find_path_sized). Returns one result per query: {cost = c}, or {error = e}
-- with e an error object like those raised (status, name, message).
-- librsr 0.3: a query may carry request options as named fields
-- ({sx, sy, gx, gy, nearest = true, algorithm = "astar", ...}); the batch is
-- then one of requests, a nearest query's result also holding partial.
function Map:find_paths(queries, threads, agent_size)
  local h = live(self)
  if type(queries) ~= "table" then invalid("queries must be a table, not " .. type(queries)) end
  threads = int32(threads or 0, "threads")
  if threads < 0 then invalid("threads must not be negative") end
  local size = int32(agent_size or 1, "agent size")
  local n = #queries
  for _, q in ipairs(queries) do
    if has_options(q) then
      local costs, statuses, owned = find_paths_request(h, queries, n, threads, size)
      local out = {}
      for i = 0, n - 1 do
        local st = tonumber(statuses[i])
        if st == 0 then
          out[i + 1] = {cost = costs[i]}
          if owned[i + 1] then out[i + 1].partial = C.rsr_path_partial(owned[i + 1]) ~= 0 end
        else
          out[i + 1] = {error = setmetatable({status = st, name = status_name[st] or "UNKNOWN",
            message = ffi.string(C.rsr_status_string(st))}, Error)}
        end
      end
      return out
    end
  end
  local qs = ffi.new("rsr_query[?]", math.max(n, 1))
  for i, q in ipairs(queries) do
    if type(q) ~= "table" or #q ~= 4 then invalid("query " .. i .. " must be {sx, sy, gx, gy}") end
    qs[i - 1].sx, qs[i - 1].sy = coord(q[1], "sx"), coord(q[2], "sy")
    qs[i - 1].gx, qs[i - 1].gy = coord(q[3], "gx"), coord(q[4], "gy")
  end
  local costs = ffi.new("double[?]", math.max(n, 1))
  local statuses = ffi.new("rsr_status[?]", math.max(n, 1))
  if size == 1 then
    check(C.rsr_find_paths(h, qs, n, nil, costs, statuses, threads))
  else
    check(C.rsr_find_paths_sized(h, qs, n, size, nil, costs, statuses, threads))
  end
  local out = {}
  for i = 0, n - 1 do
    local st = tonumber(statuses[i])
    if st == 0 then
      out[i + 1] = {cost = costs[i]}
    else
      out[i + 1] = {error = setmetatable({status = st, name = status_name[st] or "UNKNOWN",
        message = ffi.string(C.rsr_status_string(st))}, Error)}
    end
  end
  return out
end

-- librsr 0.2: connected components.

-- Component id of (x, y), or nil for a blocked cell or one outside the map.
function Map:component(x, y)
  local id = C.rsr_map_component(live(self), coord(x, "x"), coord(y, "y"))
  return id ~= 0 and tonumber(id) or nil
end

-- true when (ax, ay) and (bx, by) are free and joined by a path; O(1).
function Map:connected(ax, ay, bx, by)
  return C.rsr_map_connected(live(self), coord(ax, "ax"), coord(ay, "ay"), coord(bx, "bx"),
                             coord(by, "by")) ~= 0
end

Map.__tostring = function(self)
  if self.handle == nil then return "rsr.Map(closed)" end
  return ("rsr.Map(%dx%d)"):format(self:width(), self:height())
end

return M
