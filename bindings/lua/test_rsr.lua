-- SPDX-License-Identifier: MIT
-- The Lua bindings against the real librsr: optimal costs (checked by a
-- Dijkstra written here), every kind of bad input, closed handles.
-- Under LuaJIT it tests the FFI module rsr.lua beside this file:
--   RSR_LIBRARY=.../librsr.so.1 luajit test_rsr.lua
-- under Lua 5.4 the C module rsr.so (rsr54.c) found through LUA_CPATH:
--   LUA_CPATH='BUILD/bindings/?.so' lua5.4 test_rsr.lua
local here = arg[0]:match("^(.*)/[^/]*$") or "."
if jit then package.path = here .. "/?.lua;" .. package.path end
local rsr = require("rsr")
local unpack = table.unpack or unpack
print("testing rsr under " .. (jit and jit.version or _VERSION))

local MAPS = os.getenv("RSR_MAPS_DIR") or (here .. "/../../data/maps")
local SQRT2 = math.sqrt(2)

local tests, failures = {}, 0
local function test(name, fn) tests[#tests + 1] = {name, fn} end

local function check(cond, message) if not cond then error(message or "check failed", 2) end end
local function near(a, b) return math.abs(a - b) < 1e-6 end

-- Calls fn and returns the rsr error it raised, failing if it raised none
-- or something else (a plain Lua error would mean a bug in the binding).
local function raises(name, fn, ...)
  local ok, e = pcall(fn, ...)
  check(not ok, "expected an error " .. name)
  check(rsr.is_error(e), "expected an rsr error, got " .. tostring(e))
  check(e.name == name, "expected " .. name .. ", got " .. tostring(e))
  check(#e.message > 0, "empty message")
  return e
end

-- rows[y][x] (1-based tables, 1 = blocked) from a Moving AI file.
local function read_grid(path)
  local f = assert(io.open(path))
  local lines = {}
  for line in f:lines() do lines[#lines + 1] = line end
  f:close()
  local h, w = tonumber(lines[2]:match("%d+")), tonumber(lines[3]:match("%d+"))
  local rows = {}
  for y = 1, h do
    local row, line = {}, lines[4 + y]
    for x = 1, w do row[x] = line:sub(x, x):match("[.GS]") and 0 or 1 end
    rows[y] = row
  end
  return rows, w, h
end

local function free(rows, x, y) -- 0-based coordinates
  local row = rows[y + 1]
  return row ~= nil and row[x + 1] == 0
end

local moves = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {1, -1}, {-1, 1}, {-1, -1}}

local function step_cost(rows, eight, x, y, dx, dy)
  if not free(rows, x + dx, y + dy) then return nil end
  if dx ~= 0 and dy ~= 0 then
    if not eight or not free(rows, x + dx, y) or not free(rows, x, y + dy) then return nil end
    return SQRT2
  end
  return 1
end

-- Distances from (sx, sy) to every reachable cell, keyed y * w + x.
local function dijkstra(rows, w, eight, sx, sy)
  local dist, heap, n = {[sy * w + sx] = 0}, {{0, sx, sy}}, 1
  local function push(item)
    n = n + 1
    local i = n
    while i > 1 and heap[math.floor(i / 2)][1] > item[1] do
      heap[i] = heap[math.floor(i / 2)]
      i = math.floor(i / 2)
    end
    heap[i] = item
  end
  local function pop()
    local top, last = heap[1], heap[n]
    heap[n] = nil
    n = n - 1
    local i = 1
    while true do
      local c = 2 * i
      if c > n then break end
      if c + 1 <= n and heap[c + 1][1] < heap[c][1] then c = c + 1 end
      if heap[c][1] >= last[1] then break end
      heap[i] = heap[c]
      i = c
    end
    if n > 0 then heap[i] = last end
    return top
  end
  while n > 0 do
    local d, x, y = unpack(pop())
    if d <= dist[y * w + x] then
      for _, m in ipairs(moves) do
        local c = step_cost(rows, eight, x, y, m[1], m[2])
        if c then
          local k = (y + m[2]) * w + x + m[1]
          if dist[k] == nil or d + c < dist[k] - 1e-12 then
            dist[k] = d + c
            push({d + c, x + m[1], y + m[2]})
          end
        end
      end
    end
  end
  return dist
end

local function walk_cost(rows, eight, path)
  local total = 0
  for i = 2, #path do
    local a, b = path[i - 1], path[i]
    local c = step_cost(rows, eight, a.x, a.y, b.x - a.x, b.y - a.y)
    check(c and math.abs(b.x - a.x) <= 1 and math.abs(b.y - a.y) <= 1,
          ("illegal step (%d, %d) -> (%d, %d)"):format(a.x, a.y, b.x, b.y))
    total = total + c
  end
  return total
end

local seed = 12345
local function random(n) -- a small LCG: the same cases on every machine
  seed = (seed * 1103515245 + 12345) % 2147483648
  return seed % n
end

local function free_cells(rows, w, h)
  local cells = {}
  for y = 0, h - 1 do for x = 0, w - 1 do
    if free(rows, x, y) then cells[#cells + 1] = {x, y} end
  end end
  return cells
end

local function check_optimal(m, rows, w, h, eight, algorithms)
  local cells = free_cells(rows, w, h)
  for _ = 1, 3 do
    local s = cells[random(#cells) + 1]
    local dist = dijkstra(rows, w, eight, s[1], s[2])
    for _ = 1, 20 do
      local g = cells[random(#cells) + 1]
      for _, alg in ipairs(algorithms) do
        local want = dist[g[2] * w + g[1]]
        if want == nil then
          raises("NO_PATH", m.find_path, m, s[1], s[2], g[1], g[2], alg)
        else
          local p = m:find_path(s[1], s[2], g[1], g[2], alg)
          check(p[1].x == s[1] and p[1].y == s[2] and p[#p].x == g[1] and p[#p].y == g[2])
          check(near(p.cost, want), ("%s cost %.6f, Dijkstra %.6f"):format(alg, p.cost, want))
          check(near(walk_cost(rows, eight, p), p.cost))
        end
      end
    end
  end
end

local function random_rows(w, h, percent)
  local rows = {}
  for y = 1, h do
    rows[y] = {}
    for x = 1, w do rows[y][x] = random(100) < percent and 1 or 0 end
  end
  return rows
end

test("version", function()
  check(rsr.version():match("^%d+%.%d+%.%d+$"))
  local a, b, c = rsr.version():match("(%d+)%.(%d+)%.(%d+)")
  check(rsr.version_number() == a * 10000 + b * 100 + c)
end)

test("sample maps are optimal", function()
  for _, name in ipairs({"den101d.map", "arena2.map"}) do
    local path = MAPS .. "/" .. name
    local rows, w, h = read_grid(path)
    local m = rsr.load(path)
    check(m:width() == w and m:height() == h and m:neighborhood() == 8)
    m:preprocess()
    check(m:is_preprocessed())
    check_optimal(m, rows, w, h, true, {"auto", "rsr", "astar"})
    m:close()
  end
end)

test("random maps are optimal, 4 and 8 neighbourhoods", function()
  for _, nb in ipairs({4, 8}) do
    for percent = 20, 35, 5 do
      local rows = random_rows(40, 30, percent)
      local m = rsr.new(40, 30, rows, nb)
      check_optimal(m, rows, 40, 30, nb == 8, {"astar"})
      m:preprocess()
      check_optimal(m, rows, 40, 30, nb == 8, {"auto", "rsr"})
    end
  end
end)

test("cells from strings, flat tables and rows", function()
  local rows = {{0, 1, 0}, {0, 1, 0}}
  for _, cells in ipairs({rows, {0, 1, 0, 0, 1, 0}, "\0\1\0\0\1\0", {0, true, false, 0, 1, 0}}) do
    local m = rsr.new(3, 2, cells)
    check(m:blocked(1, 0) and m:blocked(1, 1) and not m:blocked(0, 0))
    check(m:stat("free_cells") == 4)
  end
  local m = rsr.parse("type octile\nheight 2\nwidth 3\nmap\n.@.\n...\n", 4)
  check(m:neighborhood() == 4 and m:blocked(1, 0))
  check(m:find_path(0, 0, 2, 0).cost == 4)
end)

test("updates keep answers optimal", function()
  local rows = random_rows(30, 24, 20)
  local m = rsr.new(30, 24, rows):preprocess()
  for _ = 1, 20 do
    local x, y = random(30), random(24)
    rows[y + 1][x + 1] = 1 - rows[y + 1][x + 1]
    m:set(x, y, rows[y + 1][x + 1] == 1)
  end
  m:update_region(4, 5, {{1, 1, 1}})
  for x = 5, 7 do rows[6][x] = 1 end
  m:update_region(10, 2, "\0\1\0\1", 2, 2)
  rows[3][11], rows[3][12], rows[4][11], rows[4][12] = 0, 1, 0, 1
  for y = 0, 23 do for x = 0, 29 do check(m:blocked(x, y) == (rows[y + 1][x + 1] == 1)) end end
  check_optimal(m, rows, 30, 24, true, {"rsr"})
end)

test("options, statistics, rectangles", function()
  local path = MAPS .. "/den101d.map"
  local rows, w, h = read_grid(path)
  local m = rsr.load(path)
  check(m:rectangle_at(20, 5) == nil and m:stat("rectangles") == 0)
  m:preprocess()
  local count, covered = m:stat("rectangles"), 0
  local seen = {}
  for y = 0, h - 1 do for x = 0, w - 1 do
    local id = m:rectangle_at(x, y)
    check((id ~= nil) == free(rows, x, y))
    if id and not seen[id] then
      seen[id] = true
      local rx, ry, rw, rh = m:rectangle(id)
      check(x >= rx and x < rx + rw and y >= ry and y < ry + rh)
      covered = covered + rw * rh
    end
  end end
  local n = 0
  for _ in pairs(seen) do n = n + 1 end
  check(n == count and covered == m:stat("free_cells"))
  local retained = 0
  for y = 0, h - 1 do for x = 0, w - 1 do if m:is_retained(x, y) then retained = retained + 1 end end end
  check(retained == m:stat("retained") and retained > 0)
  check(m:stats().memory_bytes > 0)
  for _, name in ipairs({"perimeter_reduction", "online_pruning", "merge_rectangles"}) do
    check(m:get_option(name) == true)
    m:set_option(name, false)
    check(m:get_option(name) == false)
    check_optimal(m, rows, w, h, true, {"rsr"})
    m:set_option(name, true)
  end
  raises("INVALID_ARGUMENT", m.set_option, m, "speed", true)
  raises("INVALID_ARGUMENT", m.set_option, m, "online_pruning", 1)
  raises("INVALID_ARGUMENT", m.stat, m, "nothing")
  raises("OUT_OF_BOUNDS", m.rectangle, m, 1000000)
end)

test("batch queries match single ones", function()
  local m = rsr.load(MAPS .. "/den101d.map"):preprocess()
  local qs = {{10, 26, 60, 20}, {60, 20, 10, 26}, {0, 0, 10, 26}, {10, 26, 500, 0}}
  for _, threads in ipairs({0, 1, 2}) do
    local r = m:find_paths(qs, threads)
    check(near(r[1].cost, m:find_path(10, 26, 60, 20).cost) and near(r[1].cost, r[2].cost))
    check(r[3].error.name == "BLOCKED" and r[4].error.name == "OUT_OF_BOUNDS")
  end
  check(#m:find_paths({}) == 0)
  raises("INVALID_ARGUMENT", m.find_paths, m, {{1, 2, 3}})
  raises("INVALID_ARGUMENT", m.find_paths, m, "queries")
  raises("INVALID_ARGUMENT", m.find_paths, m, qs, -1)
end)

-- The size-k grid as rows: anchor (x, y) free when its k x k square is on the map and free.
local function inflate(rows, w, h, k)
  local out = {}
  for y = 0, h - 1 do
    out[y + 1] = {}
    for x = 0, w - 1 do
      local fits = x + k <= w and y + k <= h
      for j = 0, k - 1 do for i = 0, k - 1 do
        if fits and rows[y + j + 1][x + i + 1] ~= 0 then fits = false end
      end end
      out[y + 1][x + 1] = fits and 0 or 1
    end
  end
  return out
end

local function check_sized(m, rows, w, h, eight, k)
  local inflated = inflate(rows, w, h, k)
  local cells = free_cells(inflated, w, h)
  if #cells == 0 then return end
  for _ = 1, 3 do
    local s = cells[random(#cells) + 1]
    local dist = dijkstra(inflated, w, eight, s[1], s[2])
    for _ = 1, 20 do
      local g = cells[random(#cells) + 1]
      local want = dist[g[2] * w + g[1]]
      if want == nil then
        raises("NO_PATH", m.find_path_sized, m, s[1], s[2], g[1], g[2], k)
      else
        local p = m:find_path_sized(s[1], s[2], g[1], g[2], k)
        check(p[1].x == s[1] and p[1].y == s[2] and p[#p].x == g[1] and p[#p].y == g[2])
        check(near(p.cost, want), ("size %d cost %.6f, Dijkstra %.6f"):format(k, p.cost, want))
        check(near(walk_cost(inflated, eight, p), p.cost))
      end
    end
  end
end

test("agents of several sizes match a Dijkstra on the inflated grid", function()
  for _, eight in ipairs({false, true}) do
    for _, pre in ipairs({false, true}) do
      local rows = random_rows(30, 24, 5)
      local m = rsr.new(30, 24, rows, eight and 8 or 4)
      for k = 2, 4 do m:enable_agent_size(k) end
      if pre then m:preprocess() end
      for k = 1, 4 do check(m:agent_size_enabled(k)); check_sized(m, rows, 30, 24, eight, k) end
      for _ = 1, 30 do
        local x, y = random(30), random(24)
        rows[y + 1][x + 1] = 1 - rows[y + 1][x + 1]
        m:set(x, y, rows[y + 1][x + 1] == 1)
      end
      for k = 1, 4 do check_sized(m, rows, 30, 24, eight, k) end
      local c = m:copy()
      check_sized(c, rows, 30, 24, eight, 3)
      c:close()
      m:close()
    end
  end
end)

test("agent size errors say why", function()
  check(rsr.MAX_AGENT_SIZE == 8)
  local m = rsr.parse("type octile\nheight 5\nwidth 6\nmap\n......\n...@..\n......\n......\n......\n")
  local e = raises("INVALID_ARGUMENT", m.find_path_sized, m, 0, 0, 4, 0, 2)
  check(e.message:find("not enabled"), e.message)
  raises("INVALID_ARGUMENT", m.enable_agent_size, m, 0)
  raises("INVALID_ARGUMENT", m.enable_agent_size, m, rsr.MAX_AGENT_SIZE + 1)
  raises("INVALID_ARGUMENT", m.find_path_sized, m, 0, 0, 1, 1, 9)
  raises("INVALID_ARGUMENT", m.disable_agent_size, m, 1)
  raises("INVALID_ARGUMENT", m.enable_agent_size, m, 1.5)
  check(m:enable_agent_size(2) == m)
  check(m:find_path_sized(0, 0, 4, 0, 2)[1].x == 0)
  e = raises("BLOCKED", m.find_path_sized, m, 5, 0, 0, 0, 2)
  check(e.message:find("leaves the 6x5 map"), e.message)
  e = raises("BLOCKED", m.find_path_sized, m, 0, 0, 2, 0, 2)
  check(e.message:find("covers blocked cell (3, 1)", 1, true), e.message)
  raises("OUT_OF_BOUNDS", m.find_path_sized, m, 0, 0, 6, 0, 2)
  check(m:agent_fits(4, 0, 2) and not m:agent_fits(2, 0, 2) and not m:agent_fits(5, 0, 2))
  m:disable_agent_size(2)
  check(not m:agent_size_enabled(2))
end)

test("bad input raises, never crashes", function()
  local m = rsr.parse("type octile\nheight 3\nwidth 4\nmap\n....\n.@@.\n....\n")
  raises("OUT_OF_BOUNDS", m.find_path, m, 0, 0, 4, 0)
  raises("OUT_OF_BOUNDS", m.find_path, m, -1, 0, 1, 0)
  raises("OUT_OF_BOUNDS", m.find_path, m, 2 ^ 40, 0, 1, 0)
  raises("INVALID_ARGUMENT", m.find_path, m, 0.5, 0, 1, 0)
  raises("INVALID_ARGUMENT", m.find_path, m, "0", 0, 1, 0)
  raises("INVALID_ARGUMENT", m.find_path, m, nil, 0, 1, 0)
  raises("INVALID_ARGUMENT", m.find_path, m, 0, 0, 1, 0, "dijkstra")
  raises("BLOCKED", m.find_path, m, 1, 1, 0, 0)
  raises("NOT_PREPROCESSED", m.find_path, m, 0, 0, 3, 2, "rsr")
  raises("OUT_OF_BOUNDS", m.blocked, m, 4, 0)
  raises("OUT_OF_BOUNDS", m.set, m, 0, 3, true)
  raises("INVALID_ARGUMENT", m.set, m, 0, 0, 1)
  raises("OUT_OF_BOUNDS", m.update_region, m, 2, 0, {{1, 1, 1}})
  raises("INVALID_ARGUMENT", m.update_region, m, 0, 0, "\1\1")
  raises("INVALID_ARGUMENT", m.update_region, m, 0, 0, {{1, 1}, {1}})
  m:set(0, 1, true)
  m:set(3, 1, true)
  raises("NO_PATH", m.find_path, m, 0, 0, 0, 2)
  raises("INVALID_ARGUMENT", m.find_path, {}, 0, 0, 1, 1)
  raises("INVALID_ARGUMENT", rsr.new, 0, 3)
  raises("INVALID_ARGUMENT", rsr.new, 70000, 3)
  raises("INVALID_ARGUMENT", rsr.new, 2 ^ 40, 3)
  raises("INVALID_ARGUMENT", rsr.new, 3, 3, nil, 6)
  raises("INVALID_ARGUMENT", rsr.new, "3", 3)
  raises("INVALID_ARGUMENT", rsr.new, 3, 3, "\0\0")
  raises("INVALID_ARGUMENT", rsr.new, 3, 3, 17)
  local e = raises("PARSE", rsr.parse, "type octile\nheight 2\nwidth 3\nmap\n...\n..\n")
  check(e.status == -6 and e.message:find("line"), e.message)
  raises("PARSE", rsr.parse, "")
  raises("INVALID_ARGUMENT", rsr.parse, 42)
  e = raises("IO", rsr.load, MAPS .. "/missing.map")
  check(e.message:find("missing.map"), e.message)
  raises("INVALID_ARGUMENT", rsr.load, "bad\0name")
  raises("INVALID_ARGUMENT", rsr.load, nil)
  check(tostring(e):find("^rsr: IO: "))
end)

test("closed maps raise", function()
  local m = rsr.new(4, 4):preprocess()
  local c = m:copy()
  m:close()
  m:close()
  check(m:closed() and tostring(m) == "rsr.Map(closed)")
  for _, call in ipairs({
    function() return m:width() end, function() return m:blocked(0, 0) end,
    function() m:set(0, 0, true) end, function() m:preprocess() end,
    function() return m:find_path(0, 0, 1, 1) end, function() return m:find_paths({}) end,
    function() m:update_region(0, 0, {{1}}) end, function() return m:copy() end,
    function() return m:stat("free_cells") end, function() return m:rectangle_at(0, 0) end,
    function() return m:is_retained(0, 0) end, function() return m:get_option("online_pruning") end,
  }) do
    local err = raises("INVALID_ARGUMENT", call)
    check(err.message:find("closed"), err.message)
  end
  check(c:find_path(0, 0, 3, 3).cost > 0) -- the copy lives on
end)

test("collected maps are freed", function()
  for _ = 1, 300 do
    local m = rsr.new(64, 64):preprocess()
    m:find_path(0, 0, 63, 63)
  end
  collectgarbage()
  collectgarbage()
end)

-- rsr.h read here independently of bindings/lua/gen-cdef.py: its function
-- names and its enums, member by member, with their values.
local function read_header()
  local path = os.getenv("RSR_HEADER") or (here .. "/../../include/rsr.h")
  local f = io.open(path)
  if not f then return nil end
  local text = f:read("a"):gsub("/%*.-%*/", ""):gsub("//[^\n]*", "")
  f:close()
  local functions, enums = {}, {}
  for name in text:gmatch("(rsr_[%w_]+)%s*%(") do functions[name] = true end
  for body, name in text:gmatch("typedef%s+enum%s+[%w_]+%s*(%b{})%s*([%w_]+)%s*;") do
    local members, value = {}, -1
    for item in body:sub(2, -2):gmatch("[^,]+") do
      local member, expr = item:match("^%s*([%w_]+)%s*=?%s*(%-?%d*)%s*$")
      if member then
        value = expr ~= "" and tonumber(expr) or value + 1
        members[#members + 1] = {member, value}
      end
    end
    enums[name] = members
  end
  return functions, enums
end

-- librsr 0.2 ------------------------------------------------------------

test("components match Dijkstra, before and after updates (0.2)", function()
  for _, nb in ipairs({4, 8}) do
    for pre = 0, 1 do
      local rows = random_rows(24, 16, 35)
      local m = rsr.new(24, 16, rows, nb)
      if pre == 1 then m:preprocess() end
      for round = 1, 4 do
        local seen, ids, count = {}, {}, 0
        for y = 0, 15 do
          for x = 0, 23 do
            if free(rows, x, y) and not seen[y * 24 + x] then
              count = count + 1
              local dist = dijkstra(rows, 24, nb == 8, x, y)
              local id = m:component(x, y)
              check(id and not ids[id], "a component id shared or missing")
              ids[id] = true
              for k in pairs(dist) do
                seen[k] = true
                check(m:component(k % 24, math.floor(k / 24)) == id, "label differs from Dijkstra")
              end
              if count > 1 then
                check(not m:connected(0, 0, x, y) or dist[0] ~= nil)
              end
            elseif not free(rows, x, y) then
              check(m:component(x, y) == nil, "blocked cell with a component")
            end
          end
        end
        check(m:stat("components") == count, "component count")
        for _ = 1, 10 do
          local x, y = random(24), random(16)
          rows[y + 1][x + 1] = 1 - rows[y + 1][x + 1]
          m:set(x, y, rows[y + 1][x + 1] == 1)
        end
      end
    end
  end
  local m = rsr.new(3, 1, {{0, 1, 0}})
  check(not m:connected(0, 0, 2, 0) and m:connected(0, 0, 0, 0))
  raises("NO_PATH", m.find_path, m, 0, 0, 2, 0)
end)

test("waypoints and smoothed paths (0.2)", function()
  for _, nb in ipairs({4, 8}) do
    local rows = random_rows(30, 20, 25)
    local m = rsr.new(30, 20, rows, nb)
    for pre = 0, 1 do
      if pre == 1 then m:preprocess() end
      local done = 0
      for _ = 1, 60 do
        local sx, sy, gx, gy = random(30), random(20), random(30), random(20)
        if free(rows, sx, sy) and free(rows, gx, gy) and m:connected(sx, sy, gx, gy) then
          local p = m:find_path_smoothed(sx, sy, gx, gy)
          local wp, sm = p.waypoints, p.smoothed
          check(wp[1].x == sx and wp[1].y == sy and wp[#wp].x == gx and wp[#wp].y == gy)
          check(sm[1].x == sx and sm[#sm].y == gy and #sm <= #wp)
          local total = 0
          for i = 2, #sm do
            total = total + math.sqrt((sm[i].x - sm[i - 1].x) ^ 2 + (sm[i].y - sm[i - 1].y) ^ 2)
          end
          check(near(total, p.smoothed_length), "length is the segments' sum")
          check(p.smoothed_length <= p.cost + 1e-9, "smoothed longer than the grid path")
          check(#m:find_path(sx, sy, gx, gy).waypoints == #wp)
          done = done + 1
        end
      end
      check(done > 5)
    end
  end
end)

test("time-sliced queries equal one-shot ones (0.2)", function()
  for _, nb in ipairs({4, 8}) do
    local rows = random_rows(30, 20, 25)
    local m = rsr.new(30, 20, rows, nb)
    for pre = 0, 1 do
      if pre == 1 then m:preprocess() end
      for _ = 1, 20 do
        local sx, sy, gx, gy = random(30), random(20), random(30), random(20)
        if free(rows, sx, sy) and free(rows, gx, gy) and m:connected(sx, sy, gx, gy) then
          local one = m:find_path(sx, sy, gx, gy)
          for _, n in ipairs({1, 7, 100}) do
            local s = m:begin_search(sx, sy, gx, gy)
            local p = s:step(n)
            while p == nil do p = s:step(n) end
            check(p.cost == one.cost and #p == #one, "sliced differs from one-shot")
            for i = 1, #p do check(p[i].x == one[i].x and p[i].y == one[i].y) end
          end
        end
      end
    end
  end
  local m = rsr.new(40, 1)
  local s = m:begin_search(0, 0, 39, 0, "astar")
  check(s:step(1) == nil)
  m:set(20, 0, false) -- a no-op: not a change
  check(s:step(1) == nil)
  m:set(20, 0, true)
  raises("MAP_CHANGED", s.step, s, 1)
  s = m:begin_search(0, 0, 5, 0, "astar")
  s:cancel()
  raises("NO_PATH", m.begin_search, m, 0, 0, 39, 0)
end)

test("maintenance after updates and a search's memory (0.2)", function()
  local rows = random_rows(40, 30, 20)
  local m = rsr.new(40, 30, rows):preprocess()
  check(m:maintain() == true, "nothing to maintain after preprocess")
  for _ = 1, 30 do
    local x, y = random(40), random(30)
    rows[y + 1][x + 1] = 1 - rows[y + 1][x + 1]
    m:set(x, y, rows[y + 1][x + 1] == 1)
  end
  local done = m:maintain(0)
  check(type(done) == "boolean", "maintain returns a boolean")
  check(m:maintain(math.huge) == true, "maintain until done")
  check(m:maintain(0) == true, "nothing left")
  raises("INVALID_ARGUMENT", m.maintain, m, -1)
  check_optimal(m, rows, 40, 30, true, {"auto", "jps_landmarks"})
  local s = rsr.new(40, 1):begin_search(0, 0, 39, 0, "astar")
  check(s:step(1) == nil and s:memory_bytes() > 0, "a search's path holds its records")
end)

test("every enum value of rsr.h reaches the binding by name", function()
  local _, enums = read_header()
  if not enums then return print("  (rsr.h not found: set RSR_HEADER)") end
  local m = rsr.new(4, 4):preprocess()
  local function key(member, prefix) return member:sub(#prefix + 1):lower() end
  local count = 0
  for _, e in ipairs(enums.rsr_status) do
    local name = e[1]:gsub("^RSR_ERR_", ""):gsub("^RSR_", "")
    check(rsr.status[name] == e[2], "rsr.status." .. name .. " is not " .. e[2])
    count = count + 1
  end
  local n = 0
  for _ in pairs(rsr.status) do n = n + 1 end
  check(n == count, "rsr.status has names rsr.h does not")
  local stats = m:stats()
  for _, e in ipairs(enums.rsr_map_stat) do
    local name = key(e[1], "RSR_MAP_STAT_")
    check(stats[name] ~= nil, "m:stats() lacks " .. name)
    check(m:stat(name) == stats[name] or name == "preprocess_ns", "m:stat(" .. name .. ")")
  end
  for _, e in ipairs(enums.rsr_option) do
    local name = key(e[1], "RSR_OPTION_")
    check(type(m:get_option(name)) == "boolean", "m:get_option(" .. name .. ")")
  end
  for _, e in ipairs(enums.rsr_algorithm) do
    local name = key(e[1], "RSR_ALGORITHM_")
    check(m:find_path(0, 0, 3, 3, name).cost > 0, "find_path with " .. name)
  end
  m:close()
end)

test("the FFI declarations are rsr.h's, function by function (LuaJIT)", function()
  if not jit then return print("  (the C module compiles against rsr.h itself)") end
  local functions = read_header()
  if not functions then return print("  (rsr.h not found: set RSR_HEADER)") end
  local declared = {}
  for name in require("rsr_cdef").cdef:gmatch("(rsr_[%w_]+)%s*%(") do declared[name] = true end
  local C = rsr.load_library()
  for name in pairs(functions) do
    check(declared[name], name .. " is missing from the generated cdef")
    check(pcall(function() return C[name] end), name .. " is not exported by the library")
  end
  for name in pairs(declared) do check(functions[name], name .. " is declared but not in rsr.h") end
end)

test("to-be-closed maps free at the end of their scope (Lua 5.4)", function()
  if jit then return print("  (LuaJIT has no <close>)") end
  -- load(), since `<close>` would not even parse under LuaJIT.
  local m = load("local rsr = ...; local keep; do local m <close> = rsr.new(2, 2); keep = m end; return keep")(rsr)
  check(m:closed())
  raises("INVALID_ARGUMENT", m.width, m)
end)

test("missing or wrong library is a clear error", function()
  if not rsr.load_library then return print("  (the C module links librsr: nothing to load)") end
  local e = raises("LIBRARY", rsr.load_library, "/nonexistent/librsr.so.1")
  check(e.message:find("/nonexistent/librsr.so.1", 1, true) and e.status == nil)
  e = raises("LIBRARY", rsr.load_library, "libm.so.6")
  check(e.message:find("not librsr"), e.message)
  check(rsr.new(2, 2):find_path(0, 0, 1, 1).cost > 0) -- the loaded library stays
end)

test("nearest reachable goal matches Dijkstra (0.2)", function()
  local w, h = 24, 16
  local kinds = {}
  for _, nb in ipairs({4, 8}) do
    for pre = 0, 1 do
      local rows = random_rows(w, h, 30)
      local m = rsr.new(w, h, rows, nb)
      if pre == 1 then m:preprocess() end
      for round = 1, 2 do
        local cells = free_cells(rows, w, h)
        for _ = 1, 15 do
          local s = cells[random(#cells) + 1]
          local gx, gy = random(w), random(h)
          local dist = dijkstra(rows, w, nb == 8, s[1], s[2])
          -- The oracle: smallest squared distance, then cost, then row-major.
          local best, bd2, bcost
          for y = 0, h - 1 do for x = 0, w - 1 do
            local d = dist[y * w + x]
            if d then
              local d2 = (x - gx) ^ 2 + (y - gy) ^ 2
              if not best or d2 < bd2 or (d2 == bd2 and d < bcost - 1e-9) then
                best, bd2, bcost = {x, y}, d2, d
              end
            end
          end end
          local reachable = dist[gy * w + gx] ~= nil
          kinds[reachable and "reachable" or free(rows, gx, gy) and "cut off" or "blocked"] = true
          local p = m:find_path_nearest(s[1], s[2], gx, gy)
          check(p.partial == not reachable, "partial flag")
          check(p[1].x == s[1] and p[1].y == s[2])
          check(p[#p].x == best[1] and p[#p].y == best[2],
                ("ends at (%d, %d), Dijkstra says (%d, %d)"):format(p[#p].x, p[#p].y, best[1], best[2]))
          check(near(p.cost, bcost) and near(walk_cost(rows, nb == 8, p), p.cost))
        end
        for _ = 1, 20 do
          local x, y = random(w), random(h)
          rows[y + 1][x + 1] = 1 - rows[y + 1][x + 1]
          m:set(x, y, rows[y + 1][x + 1] == 1)
        end
      end
      local c = free_cells(rows, w, h)[1]
      raises("OUT_OF_BOUNDS", m.find_path_nearest, m, c[1], c[2], w, 0)
    end
  end
  check(kinds.reachable and kinds.blocked and kinds["cut off"], "every kind of goal")
end)

test("timed steps, sized searches and sized batches (0.2)", function()
  for _, nb in ipairs({4, 8}) do
    local w, h = 30, 20
    local rows = random_rows(w, h, 12)
    local m = rsr.new(w, h, rows, nb)
    m:enable_agent_size(2)
    m:preprocess()
    local queries = {}
    for _ = 1, 30 do
      local sx, sy, gx, gy = random(w), random(h), random(w), random(h)
      if m:connected(sx, sy, gx, gy) then
        local one = m:find_path(sx, sy, gx, gy)
        for _, ns in ipairs({0, 1e6, math.huge}) do
          local s = m:begin_search(sx, sy, gx, gy)
          local p = s:step(1000, ns)
          while not p do p = s:step(1000, ns) end
          check(#p == #one and p.cost == one.cost, "timed steps differ from one-shot")
        end
      end
      if m:agent_fits(sx, sy, 2) and m:agent_fits(gx, gy, 2) then
        queries[#queries + 1] = {sx, sy, gx, gy}
        local ok, one = pcall(m.find_path_sized, m, sx, sy, gx, gy, 2)
        if ok then
          local s = m:begin_search(sx, sy, gx, gy, "auto", 2)
          local p = s:step(7)
          while not p do p = s:step(7) end
          check(#p == #one and p.cost == one.cost, "sized sliced differs from sized")
          for i = 1, #p do check(p[i].x == one[i].x and p[i].y == one[i].y) end
        else
          raises("NO_PATH", function()
            local s = m:begin_search(sx, sy, gx, gy, "auto", 2)
            while not s:step(7) do end
          end)
        end
      end
    end
    check(#queries > 0)
    local got = m:find_paths(queries, 2, 2)
    for i, q in ipairs(queries) do
      local ok, one = pcall(m.find_path_sized, m, q[1], q[2], q[3], q[4], 2)
      if ok then check(got[i].cost == one.cost, "sized batch cost")
      else check(got[i].error and got[i].error.name == "NO_PATH") end
    end
    raises("INVALID_ARGUMENT", m.find_paths, m, queries, 1, 3)
    raises("INVALID_ARGUMENT", m.begin_search, m, 0, 0, 1, 1, "auto", 3)
  end
end)

-- librsr 0.3: the general query ------------------------------------------

-- A 2x2 agent on a 7x4 map: the wall's two cells in the lower rows make it
-- pass through the top rows. Anchor (3, 2) covers the wall, and of the
-- anchors at distance 1 from it only (4, 2) fits, reached at 6 + sqrt 2.
local AGENT_MAP = "type octile\nheight 4\nwidth 7\nmap\n.......\n.......\n...@...\n...@...\n"
local ALGORITHMS = {"auto", "astar", "rsr", "jps", "jps_plus", "jps_pruned", "wavefront", "jps_landmarks"}

-- What a call answered: {ok = true, path = p} or {ok = false, name = error name}.
local function answer(fn, ...)
  local ok, r = pcall(fn, ...)
  if ok then return {ok = true, path = r} end
  check(rsr.is_error(r), "not an rsr error: " .. tostring(r))
  return {ok = false, name = r.name}
end

local function same_answer(a, b, what)
  check(a.ok == b.ok and a.name == b.name,
        what .. ": " .. tostring(a.name or "a path") .. " vs " .. tostring(b.name or "a path"))
  if not a.ok then return end
  local p, q = a.path, b.path
  check(#p == #q and p.cost == q.cost and p.partial == q.partial and
        p.nodes_expanded == q.nodes_expanded, what .. ": different paths")
  for i = 1, #p do check(p[i].x == q[i].x and p[i].y == q[i].y, what .. ": different cells") end
end

local function run_search(s, n)
  local p = s:step(n)
  while p == nil do p = s:step(n) end
  return p
end

test("a nearest request for a 2x2 agent (0.3)", function()
  local m = rsr.parse(AGENT_MAP)
  m:enable_agent_size(2)
  raises("BLOCKED", m.find_path_sized, m, 0, 2, 3, 2, 2)
  local p = m:find_path(0, 2, 3, 2, {agent_size = 2, nearest = true})
  check(p.partial == true and p[1].x == 0 and p[1].y == 2 and p[#p].x == 4 and p[#p].y == 2,
        ("ends at (%d, %d)"):format(p[#p].x, p[#p].y))
  check(near(p.cost, 6 + SQRT2), "cost " .. p.cost)
  for i = 1, #p do check(m:agent_fits(p[i].x, p[i].y, 2), "an anchor that does not fit") end
  for _, alg in ipairs({"astar", "jps", "wavefront"}) do
    local q = m:find_path(0, 2, 3, 2, {agent_size = 2, nearest = true, algorithm = alg})
    check(q.partial and q[#q].x == 4 and near(q.cost, p.cost), alg .. " for size 2")
  end
  local q = m:find_path(0, 2, 5, 2, {agent_size = 2, nearest = true})
  check(q.partial == false and q.cost == m:find_path_sized(0, 2, 5, 2, 2).cost, "a reachable goal")
  check(m:find_path(0, 0, 6, 0).partial == false and m:find_path_nearest(0, 0, 3, 3).partial == true)
  check(m:find_path(0, 0, 6, 0, {}).cost == 6, "no options: find_path's answer")
  raises("INVALID_ARGUMENT", m.find_path, m, 0, 2, 3, 2, {agent_size = 2, nearest = 1})
  raises("INVALID_ARGUMENT", m.find_path, m, 0, 2, 3, 2, {agent_sise = 2})
  raises("INVALID_ARGUMENT", m.find_path, m, 0, 2, 3, 2, {algorithm = "dijkstra"})
  raises("INVALID_ARGUMENT", m.find_path, m, 0, 2, 3, 2, {agent_size = 3})
  raises("INVALID_ARGUMENT", m.find_path, m, 0, 0, 6, 0, {max_expansions = -1})
  raises("INVALID_ARGUMENT", m.find_path, m, 0, 0, 6, 0, {max_expansions = 1.5})
  raises("INVALID_ARGUMENT", m.begin_search, m, 0, 2, 3, 2, {nearest = true}, 2)
  raises("BLOCKED", m.find_path, m, 0, 2, 3, 2, {agent_size = 2})
  m:close()
end)

test("an expansion budget (0.3)", function()
  check(rsr.status.BUDGET == -11)
  local w, h = 40, 30
  local rows = random_rows(w, h, 25)
  local m = rsr.new(w, h, rows):preprocess()
  local cells, tried = free_cells(rows, w, h), 0
  while tried < 10 do
    local a, b = cells[random(#cells) + 1], cells[random(#cells) + 1]
    for _, alg in ipairs({"astar", "jps", "auto"}) do
      local opts = {algorithm = alg, nearest = true}
      local free_run = answer(m.find_path, m, a[1], a[2], b[1], b[2], opts)
      local took = free_run.path.nodes_expanded
      if took >= 2 then
        tried = tried + 1
        opts.max_expansions = took - 1
        local e = raises("BUDGET", m.find_path, m, a[1], a[2], b[1], b[2], opts)
        check(e.status == -11)
        raises("BUDGET", function() run_search(m:begin_search(a[1], a[2], b[1], b[2], opts), 3) end)
        opts.max_expansions = took
        same_answer(answer(m.find_path, m, a[1], a[2], b[1], b[2], opts), free_run, "budget enough")
        same_answer(answer(function() return run_search(m:begin_search(a[1], a[2], b[1], b[2], opts), 3) end),
                    free_run, "sliced, budget enough")
        opts.max_expansions = math.huge
        same_answer(answer(m.find_path, m, a[1], a[2], b[1], b[2], opts), free_run, "no limit")
      end
    end
  end
  m:close()
end)

-- Requests with every kind of option, at random: {sx, sy, gx, gy, options}.
local function random_requests(w, h, count, sizes)
  local out = {}
  for i = 1, count do
    local opts = {algorithm = ALGORITHMS[random(#ALGORITHMS) + 1], nearest = random(10) < 7}
    if random(2) == 0 then opts.agent_size = sizes[random(#sizes) + 1] end
    if random(2) == 0 then opts.max_expansions = random(40) end
    out[i] = {random(w), random(h), random(w), random(h), opts}
  end
  return out
end

test("sliced requests equal one-shot ones (0.3)", function()
  local kinds = {}
  for _, nb in ipairs({4, 8}) do
    local w, h = 30, 20
    local m = rsr.new(w, h, random_rows(w, h, 20), nb)
    m:enable_agent_size(2)
    m:enable_agent_size(3)
    m:preprocess()
    for _, r in ipairs(random_requests(w, h, 60, {1, 2, 3})) do
      local one = answer(m.find_path, m, r[1], r[2], r[3], r[4], r[5])
      for _, n in ipairs({1, 7, 1000}) do
        same_answer(answer(function() return run_search(m:begin_search(r[1], r[2], r[3], r[4], r[5]), n) end),
                    one, "sliced in steps of " .. n)
      end
      kinds[one.ok and (one.path.partial and "partial" or "path") or one.name] = true
    end
    m:close()
  end
  check(kinds.path and kinds.partial and kinds.BUDGET, "every kind of answer")
end)

test("batches of requests equal one-shot ones (0.3)", function()
  local w, h = 30, 20
  local rows = random_rows(w, h, 20)
  local m = rsr.new(w, h, rows):preprocess()
  m:enable_agent_size(2)
  local requests, queries = random_requests(w, h, 60, {1, 2}), {}
  for i, r in ipairs(requests) do
    local q = {r[1], r[2], r[3], r[4]}
    for k, v in pairs(r[5]) do q[k] = v end
    queries[i] = q
  end
  local c = free_cells(rows, w, h)
  queries[#queries + 1] = {c[1][1], c[1][2], c[#c][1], c[#c][2]} -- a plain query beside them
  requests[#requests + 1] = {c[1][1], c[1][2], c[#c][1], c[#c][2], {}}
  local seen = {}
  for _, threads in ipairs({0, 1, 2}) do
    local got = m:find_paths(queries, threads)
    check(#got == #queries)
    for i, r in ipairs(requests) do
      local one = answer(m.find_path, m, r[1], r[2], r[3], r[4], r[5])
      if one.ok then
        check(got[i].cost == one.path.cost, "batch cost of request " .. i)
        local partial = nil -- known for the nearest queries only
        if r[5].nearest then partial = one.path.partial end
        check(got[i].partial == partial, "batch partial of request " .. i)
        seen[one.path.partial and "partial" or "path"] = true
      else
        check(got[i].error and got[i].error.name == one.name, "batch error of request " .. i)
        seen[one.name] = true
      end
    end
  end
  check(seen.path and seen.partial and seen.BUDGET, "every kind of answer")
  -- The batch's agent size for a query without its own.
  m:enable_agent_size(3)
  local sized = m:find_paths({{0, 0, 5, 5, nearest = false}, {0, 0, 5, 5, agent_size = 1}}, 1, 3)
  local one = answer(m.find_path, m, 0, 0, 5, 5, {agent_size = 3})
  check((sized[1].cost == (one.ok and one.path.cost or nil)) and
        (sized[1].error and sized[1].error.name) == one.name, "batch agent size")
  raises("INVALID_ARGUMENT", m.find_paths, m, {{0, 0, 1, 1, nearest = true}, {0, 0, 1, 1, speed = 2}})
  m:close()
end)

test("a request with a wrong size is refused (LuaJIT FFI)", function()
  if not jit then return print("  (the C module fills rsr_request itself: no size to get wrong)") end
  local ffi = require("ffi")
  local C = rsr.load_library()
  local m = rsr.new(8, 8)
  local path = ffi.new("rsr_path *[1]")
  check(C.rsr_path_create(path) == 0)
  path = ffi.gc(path[0], C.rsr_path_destroy)
  local r = ffi.new("rsr_request", {ffi.sizeof("rsr_request"), 0, 0, 0, 7, 7, 0, 1, 0})
  check(C.rsr_find_path_request(m.handle, r, path) == 0 and near(C.rsr_path_cost(path), 7 * SQRT2))
  for _, size in ipairs({0, 8, ffi.sizeof("rsr_request") - 8}) do
    r.size = size
    check(C.rsr_find_path_request(m.handle, r, path) == rsr.status.INVALID_ARGUMENT, "size " .. size)
    check(C.rsr_find_path_begin_request(m.handle, r, path) == rsr.status.INVALID_ARGUMENT)
  end
  local rs = ffi.new("rsr_request[2]", {{ffi.sizeof("rsr_request"), 0, 0, 0, 1, 1, 0, 1, 0},
                                        {ffi.sizeof("rsr_request") + 8, 0, 0, 0, 1, 1, 0, 1, 0}})
  local statuses = ffi.new("rsr_status[2]")
  check(C.rsr_find_paths_request(m.handle, rs, 2, nil, nil, statuses, 1) == rsr.status.INVALID_ARGUMENT,
        "a batch of mixed sizes")
  m:close()
end)

for _, t in ipairs(tests) do
  local ok, err = pcall(t[2])
  if ok then
    print("ok     " .. t[1])
  else
    failures = failures + 1
    print("FAILED " .. t[1] .. ": " .. tostring(err))
  end
end
print(("%d tests, %d failed"):format(#tests, failures))
os.exit(failures == 0 and 0 or 1)
