# SPDX-License-Identifier: MIT
"""The Python binding against the real librsr: results, errors, lifetimes."""
import copy
import gc
import math
import os
import random
import subprocess
import sys
import threading

import pytest

import librsr
from conftest import HERE, dijkstra, path_cost, read_grid

try:
    import numpy
except ImportError:
    numpy = None

SMALL = """type octile
height 4
width 6
map
......
.@@@@.
.@....
...@..
"""


def small_rows():
    return [[0 if c == "." else 1 for c in line] for line in SMALL.split("\n")[4:8]]


def random_rows(rng, w, h, density):
    return [[1 if rng.random() < density else 0 for _ in range(w)] for _ in range(h)]


def free_cells(rows):
    return [(x, y) for y, row in enumerate(rows) for x, c in enumerate(row) if not c]


def check_optimal(m, rows, eight, rng, sources=3, goals=25, algorithms=("auto", "astar")):
    """Every path is legal and exactly as long as Dijkstra says (or absent)."""
    cells = free_cells(rows)
    for start in rng.sample(cells, min(sources, len(cells))):
        dist = dijkstra(rows, start, eight)
        for goal in rng.sample(cells, min(goals, len(cells))):
            for alg in algorithms:
                if goal not in dist:
                    with pytest.raises(librsr.NoPathError):
                        m.find_path(start, goal, algorithm=alg)
                    continue
                p = m.find_path(start, goal, algorithm=alg)
                assert p[0] == start and p[-1] == goal
                assert p.cost == pytest.approx(dist[goal], abs=1e-6)
                assert path_cost(rows, p, eight) == pytest.approx(p.cost, abs=1e-6)


# -- construction ------------------------------------------------------------

def test_version():
    assert librsr.version().count(".") == 2
    major, minor, patch = map(int, librsr.version().split("."))
    assert librsr.version_number() == major * 10000 + minor * 100 + patch
    assert librsr.status_string(-5)
    assert librsr.status_string(12345)  # unknown values still get a string


def test_parse_and_load(map_path):
    m = librsr.Map.parse(SMALL)
    assert (m.width, m.height, m.neighborhood) == (6, 4, 8)
    assert m[1, 1] and not m[0, 0]
    assert librsr.Map.parse(SMALL.encode(), neighborhood=4).neighborhood == 4
    with librsr.Map.from_file(map_path("den101d.map")) as d:
        assert (d.width, d.height) == (73, 41)
    w, h, rows = read_grid(map_path("den101d.map"))
    with librsr.Map.from_file(os.fsencode(map_path("den101d.map"))) as d:
        assert all(d[x, y] == bool(rows[y][x]) for y in range(h) for x in range(w))


@pytest.mark.parametrize("kind", ["bytes", "bytearray", "memoryview", "rows", "flat",
                                  "tuples", "numpy", "numpy-bool", "numpy-flat"])
def test_create_from_cells(kind):
    rows = small_rows()
    flat = [c for r in rows for c in r]
    if kind.startswith("numpy") and numpy is None:
        pytest.skip("NumPy is not installed")
    cells = {
        "bytes": lambda: bytes(flat),
        "bytearray": lambda: bytearray(flat),
        "memoryview": lambda: memoryview(bytes(flat)),
        "rows": lambda: rows,
        "flat": lambda: flat,
        "tuples": lambda: tuple(tuple(r) for r in rows),
        "numpy": lambda: numpy.array(rows, dtype=numpy.int64) * 7,
        "numpy-bool": lambda: numpy.array(rows, dtype=bool),
        "numpy-flat": lambda: numpy.array(flat, dtype=numpy.uint8),
    }[kind]()
    with librsr.Map(6, 4, cells) as m:
        assert [[int(m[x, y]) for x in range(6)] for y in range(4)] == rows
        assert m.free_cells == len(free_cells(rows))


def test_create_empty_and_4_neighborhood():
    with librsr.Map(5, 3, neighborhood=4) as m:
        assert m.free_cells == 15 and m.neighborhood == 4
        assert m.find_path((0, 0), (4, 2)).cost == 6


@pytest.mark.parametrize("cells, error", [
    (b"\0" * 5, librsr.InvalidArgumentError),            # too short
    ([[0] * 6] * 3, librsr.InvalidArgumentError),         # too few rows
    ([[0] * 5] * 4, librsr.InvalidArgumentError),         # rows too short
    ([[0] * 6, [0] * 5, [0] * 6, [0] * 6], librsr.InvalidArgumentError),  # ragged
    ("......" * 4, TypeError),                            # text is not cells
    ([["a"] * 6] * 4, TypeError),                         # not numbers
    (42, TypeError),
    (object(), TypeError),
])
def test_create_bad_cells(cells, error):
    with pytest.raises(error):
        librsr.Map(6, 4, cells)


def test_create_bad_numpy():
    if numpy is None:
        pytest.skip("NumPy is not installed")
    with pytest.raises(librsr.InvalidArgumentError):
        librsr.Map(6, 4, numpy.zeros((4, 6, 1)))
    with pytest.raises(librsr.InvalidArgumentError):
        librsr.Map(6, 4, numpy.zeros((4, 5)))
    with pytest.raises(TypeError):
        librsr.Map(2, 1, numpy.array(["a", "b"]))


@pytest.mark.parametrize("args, error", [
    ((0, 4), librsr.InvalidArgumentError),
    ((-3, 4), librsr.InvalidArgumentError),
    ((70000, 4), librsr.InvalidArgumentError),        # over RSR_MAX_SIDE
    ((1 << 40, 4), librsr.InvalidArgumentError),      # would wrap in ctypes
    ((40000, 40000), librsr.InvalidArgumentError),    # over RSR_MAX_CELLS
    ((4.0, 4), TypeError),
    (("4", 4), TypeError),
    ((None, 4), TypeError),
])
def test_create_bad_size(args, error):
    with pytest.raises(error) as info:
        librsr.Map(*args)
    if error is librsr.InvalidArgumentError:
        assert info.value.status == -1 and str(info.value)


def test_bad_neighborhood():
    with pytest.raises(librsr.InvalidArgumentError) as info:
        librsr.Map(3, 3, neighborhood=6)
    assert "6" in str(info.value)
    with pytest.raises(TypeError):
        librsr.Map(3, 3, neighborhood="eight")


def test_parse_errors(tmp_path):
    with pytest.raises(librsr.ParseError) as info:
        librsr.Map.parse(SMALL.replace(".@....", ".@..."))
    assert info.value.status == -6 and "line" in str(info.value)
    assert isinstance(info.value, ValueError) and isinstance(info.value, librsr.RsrError)
    with pytest.raises(librsr.ParseError):
        librsr.Map.parse("")
    with pytest.raises(TypeError):
        librsr.Map.parse(12)
    with pytest.raises(librsr.RsrIOError) as info:
        librsr.Map.from_file(tmp_path / "missing.map")
    assert info.value.status == -7 and isinstance(info.value, OSError)
    assert "missing.map" in str(info.value)
    with pytest.raises(librsr.InvalidArgumentError):
        librsr.Map.from_file("bad\0name.map")
    with pytest.raises(TypeError):
        librsr.Map.from_file(3.5)


# -- optimality -----------------------------------------------------------------

def test_small_map_exact():
    with librsr.Map.parse(SMALL) as m:
        m.preprocess()
        p = m.find_path((0, 3), (5, 0))
        assert p[0] == (0, 3) and p[-1] == (5, 0)
        assert p.cost == pytest.approx(dijkstra(small_rows(), (0, 3))[(5, 0)])
        assert isinstance(p, list) and all(isinstance(c, tuple) for c in p)
        assert p.nodes_expanded > 0 and p.nodes_generated >= p.nodes_expanded
        assert m.find_path((2, 2), (2, 2)).cost == 0
        # "auto" is rsr_find_path, a named search rsr_find_path_with: both optimal.
        assert m.find_path((0, 3), (5, 0), algorithm="astar").cost == pytest.approx(p.cost)


@pytest.mark.parametrize("name", ["den101d.map", "arena2.map"])
def test_sample_maps_optimal(map_path, name):
    path = map_path(name)
    _, _, rows = read_grid(path)
    with librsr.Map.from_file(path) as m:
        m.preprocess()
        assert m.is_preprocessed
        check_optimal(m, rows, True, random.Random(name), sources=2, goals=30,
                      algorithms=("auto", "rsr", "astar", "jps", "jps_plus", "jps_pruned"))


@pytest.mark.parametrize("seed", range(4))
@pytest.mark.parametrize("eight", [True, False])
def test_random_maps_optimal(seed, eight):
    rng = random.Random(seed)
    rows = random_rows(rng, 40, 30, 0.25 + 0.05 * seed)
    with librsr.Map(40, 30, rows, neighborhood=8 if eight else 4) as m:
        check_optimal(m, rows, eight, rng, algorithms=("astar", "jps"))
        with pytest.raises(librsr.NotPreprocessedError):
            m.find_path(*free_cells(rows)[:2], algorithm="jps_plus")
        m.preprocess()
        check_optimal(m, rows, eight, rng, algorithms=("auto", "rsr", "jps_plus", "jps_pruned"))


def test_options_keep_optimality():
    rng = random.Random(7)
    rows = random_rows(rng, 30, 30, 0.2)
    with librsr.Map(30, 30, rows) as m:
        m.preprocess()
        assert m.perimeter_reduction and m.online_pruning and m.merge_rectangles
        for name in ("perimeter_reduction", "online_pruning", "merge_rectangles"):
            setattr(m, name, False)
            assert getattr(m, name) is False
            assert m.get_option(librsr.Option[name.upper()]) is False
            check_optimal(m, rows, True, rng, sources=1, goals=15, algorithms=("rsr",))
            setattr(m, name, True)
        with pytest.raises(librsr.InvalidArgumentError):
            m.online_pruning = 2
        with pytest.raises(librsr.InvalidArgumentError):
            m.online_pruning = 1 << 40
        with pytest.raises(TypeError):
            m.online_pruning = "yes"
        with pytest.raises(ValueError):
            m.get_option(99)


def test_dynamic_updates_optimal():
    rng = random.Random(11)
    rows = random_rows(rng, 32, 24, 0.2)
    with librsr.Map(32, 24, rows) as m:
        m.preprocess()
        for _ in range(20):
            x, y = rng.randrange(32), rng.randrange(24)
            rows[y][x] ^= 1
            m[x, y] = rows[y][x]
        block = [[1, 1, 1]]
        m.update_region(5, 7, block)
        rows[7][5:8] = [1, 1, 1]
        m.update_region(10, 2, bytes([0, 1, 0, 1]), width=2)
        rows[2][10:12] = [0, 1]
        rows[3][10:12] = [0, 1]
        if numpy is not None:
            m.update_region(0, 20, numpy.zeros((2, 4)))
            for yy in (20, 21):
                rows[yy][0:4] = [0] * 4
        assert all(m[x, y] == bool(rows[y][x]) for y in range(24) for x in range(32))
        assert m.is_preprocessed
        check_optimal(m, rows, True, rng, algorithms=("rsr",))


def test_landmarks_and_maintain():
    """Landmarks: placed by preprocess on a map large enough, repaired by
    updates and maintain(), JPS with landmarks optimal throughout."""
    w, h = 128, 96
    rows = [[1 if (x == 64 and y < h - 1) else 0 for x in range(w)] for y in range(h)]
    with librsr.Map(w, h, rows) as m:
        assert m.landmarks
        assert m.maintain() is True  # nothing to do
        m.preprocess()
        assert 1 <= m.get_stat(librsr.Stat.LANDMARKS) <= 4
        before = m.find_path((0, 0), (127, 0), algorithm="jps_landmarks").cost
        m[64, 0] = False  # a door at the top: a long repair
        assert m.maintain(0) in (True, False)
        assert m.maintain() is True
        after = m.find_path((0, 0), (127, 0), algorithm="jps_landmarks").cost
        assert after == pytest.approx(127.0) and before > after
        with pytest.raises(TypeError):
            m.maintain("soon")
        with pytest.raises(librsr.InvalidArgumentError):
            m.maintain(-1)
        m.landmarks = False
        assert m.get_stat(librsr.Stat.LANDMARKS) == 0


def test_update_errors():
    with librsr.Map(6, 4) as m:
        with pytest.raises(librsr.OutOfBoundsError) as info:
            m[6, 0] = True
        assert info.value.status == -3 and "outside" in str(info.value)
        with pytest.raises(IndexError):
            m[-1, 0]
        with pytest.raises(IndexError):
            m[0, 1 << 33]
        with pytest.raises(TypeError):
            m[0]
        with pytest.raises(TypeError):
            m[0, 1, 2]
        with pytest.raises(TypeError):
            m["a", 1]
        with pytest.raises(librsr.OutOfBoundsError):
            m.update_region(4, 0, [[1, 1, 1]])
        with pytest.raises(librsr.InvalidArgumentError):
            m.update_region(0, 0, b"\1\1\1")  # flat buffer without width
        with pytest.raises(librsr.InvalidArgumentError):
            m.update_region(0, 0, b"\1\1\1", width=2)
        with pytest.raises(TypeError):
            m.update_region(0.5, 0, [[1]])
        assert m.free_cells == 24  # nothing changed on failure


# -- query errors -----------------------------------------------------------------

def test_query_errors():
    with librsr.Map.parse(SMALL) as m:
        with pytest.raises(librsr.OutOfBoundsError) as info:
            m.find_path((0, 0), (6, 0))
        assert "goal" in str(info.value)
        with pytest.raises(librsr.OutOfBoundsError):
            m.find_path((-(1 << 40), 0), (1, 0))
        with pytest.raises(librsr.BlockedError) as info:
            m.find_path((1, 1), (0, 0))
        assert info.value.status == -4 and "start" in str(info.value)
        with pytest.raises(librsr.NotPreprocessedError):
            m.find_path((0, 0), (5, 0), algorithm="rsr")
        with pytest.raises(librsr.InvalidArgumentError):
            m.find_path((0, 0), (5, 0), algorithm="dijkstra")
        with pytest.raises(librsr.InvalidArgumentError):
            m.find_path((0, 0), (5, 0), algorithm=8)
        for bad in [(0,), (0, 0, 0), 5, None, ("a", 0), (0.5, 1)]:
            with pytest.raises(TypeError):
                m.find_path(bad, (0, 0))
        m[0, 2] = True
        m[1, 0] = True
        with pytest.raises(librsr.NoPathError) as info:
            m.find_path((0, 0), (5, 0))
        assert info.value.status == -5 and isinstance(info.value, librsr.RsrError)


# -- structures -------------------------------------------------------------------

def test_rectangles_cover_free_cells(map_path):
    _, _, rows = read_grid(map_path("den101d.map"))
    with librsr.Map.from_file(map_path("den101d.map")) as m:
        assert m.rectangle_at(20, 5) is None and m.rectangles() == {}
        assert m.rectangle_count == 0 and m.retained_count == 0
        m.preprocess()
        rects = m.rectangles()
        assert len(rects) == m.rectangle_count > 0
        covered = {}
        for rid, (x, y, w, h) in rects.items():
            assert (x, y, w, h) == m.rectangle(rid)
            for yy in range(y, y + h):
                for xx in range(x, x + w):
                    assert not rows[yy][xx] and (xx, yy) not in covered
                    covered[(xx, yy)] = rid
        assert set(covered) == set(free_cells(rows))
        assert all(m.rectangle_at(x, y) == rid for (x, y), rid in covered.items())
        retained = [c for c in covered if m.is_retained(*c)]
        assert len(retained) == m.retained_count > 0
        assert not m.is_retained(-1, 0) and m.rectangle_at(1 << 20, 0) is None
        with pytest.raises(librsr.OutOfBoundsError):
            m.rectangle(10 ** 6)
        with pytest.raises(librsr.OutOfBoundsError):
            m.rectangle(-1)
        stats = m.stats
        assert stats["free_cells"] == len(covered) and stats["memory_bytes"] > 0
        assert m.preprocess_ns == stats["preprocess_ns"] > 0


def test_copy_is_independent():
    with librsr.Map.parse(SMALL) as m:
        m.preprocess()
        c = copy.copy(m)
        d = copy.deepcopy(m)
        with c, d:
            c[0, 0] = True
            assert not m[0, 0] and not d[0, 0] and c.is_preprocessed
            m.close()
            assert c.find_path((5, 0), (0, 3)).cost > 0


# -- batches ----------------------------------------------------------------------

def test_find_paths_matches_find_path(map_path):
    rng = random.Random(3)
    with librsr.Map.from_file(map_path("arena2.map")) as m:
        m.preprocess()
        cells = [(x, y) for y in range(m.height) for x in range(m.width) if not m[x, y]]
        queries = [(rng.choice(cells), rng.choice(cells)) for _ in range(60)]
        queries.append(((0, 0), cells[0]))        # blocked start
        queries.append((cells[0], (999, 0)))      # outside
        for threads in (0, 1, 3):
            costs = m.find_paths(queries, threads=threads)
            full = m.find_paths([(s[0], s[1], g[0], g[1]) for s, g in queries],
                                threads=threads, points=True)
            for (s, g), c, f in zip(queries[:-2], costs, full):
                one = m.find_path(s, g)
                assert c.status == 0 and c.cost == pytest.approx(one.cost) and c == []
                assert f == one and f.cost == pytest.approx(one.cost)
            assert isinstance(costs[-2].error, librsr.BlockedError) and costs[-2].cost is None
            assert costs[-1].status == -3 and full[-1] == []
        assert m.find_paths([]) == []
        with pytest.raises(TypeError):
            m.find_paths([(1, 2, 3)])
        with pytest.raises(TypeError):
            m.find_paths([5])
        with pytest.raises(librsr.InvalidArgumentError):
            m.find_paths(queries, threads=-1)
        with pytest.raises(TypeError):
            m.find_paths(queries, threads=1.5)


def test_threads_share_a_map(map_path):
    """Queries from Python threads run at once while updates wait: no crash, right answers."""
    with librsr.Map.from_file(map_path("den101d.map")) as m:
        m.preprocess()
        expected = m.find_path((10, 26), (60, 20)).cost
        errors = []

        def query():
            try:
                for _ in range(100):
                    assert m.find_path((10, 26), (60, 20)).cost == pytest.approx(expected)
            except Exception as e:  # collected for the main thread
                errors.append(e)

        def toggle():
            for _ in range(50):
                m[30, 30] = not m[30, 30]

        workers = [threading.Thread(target=query) for _ in range(4)]
        workers.append(threading.Thread(target=toggle))
        for t in workers:
            t.start()
        for t in workers:
            t.join()
        assert not errors


# -- lifetimes ------------------------------------------------------------------

def test_closed_map_raises():
    m = librsr.Map.parse(SMALL)
    m.preprocess()
    m.close()
    m.close()  # idempotent
    assert m.closed and "closed" in repr(m)
    calls = [
        lambda: m.width, lambda: m.height, lambda: m.neighborhood, lambda: m[0, 0],
        lambda: m.__setitem__((0, 0), 1), lambda: m.preprocess(), lambda: m.find_path((0, 0), (1, 0)),
        lambda: m.find_paths([((0, 0), (1, 0))]), lambda: m.update_region(0, 0, [[1]]),
        lambda: m.copy(), lambda: m.stats, lambda: m.rectangles(), lambda: m.rectangle(0),
        lambda: m.rectangle_at(0, 0), lambda: m.is_retained(0, 0), lambda: m.online_pruning,
        lambda: setattr(m, "online_pruning", 0), lambda: m.is_preprocessed, lambda: m.__enter__(),
    ]
    for call in calls:
        with pytest.raises(librsr.ClosedError):
            call()
    with pytest.raises(ValueError):
        m.width


def test_context_manager_closes():
    with librsr.Map(4, 4) as m:
        assert not m.closed
    assert m.closed
    with pytest.raises(librsr.ClosedError):
        m.find_path((0, 0), (1, 1))
    try:
        with librsr.Map(4, 4) as m:
            raise KeyError("boom")
    except KeyError:
        pass
    assert m.closed


def test_collected_maps_are_freed():
    for _ in range(200):
        m = librsr.Map(64, 64)
        m.preprocess()
        m.find_path((0, 0), (63, 63))
        del m
    gc.collect()


def test_failed_construction_leaves_no_half_object():
    with pytest.raises(librsr.ParseError):
        librsr.Map.parse("type octile\nheight x\n")
    gc.collect()


# -- the library itself --------------------------------------------------------------

def run_python(code, **env):
    environment = dict(os.environ, PYTHONPATH=os.path.dirname(HERE))
    environment.update(env)
    return subprocess.run([sys.executable, "-c", code], env=environment,
                          capture_output=True, text=True, timeout=60)


def test_missing_library_is_a_clear_exception(tmp_path):
    code = ("import librsr\n"
            "try:\n"
            "    librsr.Map(2, 2)\n"
            "except librsr.LibraryNotFoundError as e:\n"
            "    print('caught', isinstance(e, ImportError), e)\n")
    r = run_python(code, RSR_LIBRARY=str(tmp_path / "librsr.so.1"))
    assert r.returncode == 0, r.stderr
    assert r.stdout.startswith("caught True") and "librsr.so.1" in r.stdout


def test_load_library_explicit_path_and_wrong_library():
    lib = os.environ.get("RSR_LIBRARY")
    if not lib:
        pytest.skip("RSR_LIBRARY is not set")
    code = ("import librsr, ctypes.util\n"
            "librsr.load_library(%r)\n"
            "print(librsr.Map(3, 3).find_path((0, 0), (2, 2)).cost)\n"
            "try:\n"
            "    librsr.load_library(ctypes.util.find_library('m') or 'libm.so.6')\n"
            "except librsr.LibraryNotFoundError as e:\n"
            "    print('caught', e)\n") % lib
    r = run_python(code, RSR_LIBRARY="/nonexistent/librsr.so.1")
    assert r.returncode == 0, r.stderr
    first, second = r.stdout.splitlines()
    assert float(first) == pytest.approx(2 * math.sqrt(2))
    assert second.startswith("caught") and "rsr_" in second


def test_every_header_function_is_declared():
    """The SIGNATURES table lists exactly the functions of include/rsr.h."""
    import re
    from librsr import _lib
    header = os.environ.get("RSR_HEADER") or os.path.join(HERE, "..", "..", "..", "include", "rsr.h")
    if not os.path.exists(header):
        pytest.skip("include/rsr.h not found")
    with open(header) as f:
        text = re.sub(r"/\*.*?\*/|//[^\n]*", " ", f.read(), flags=re.S)
    declared = set(re.findall(r"\b(rsr_\w+)\s*\(", text))
    assert declared == set(_lib.SIGNATURES)


def test_numpy_path_and_batch(map_path):
    """find_path_array and find_paths_array agree with the list API, failures included."""
    if numpy is None:
        pytest.skip("NumPy not installed")
    with librsr.Map.from_file(map_path("arena2.map")) as m:
        m.preprocess()
        points, cost = m.find_path_array((91, 2), (279, 207))
        path = m.find_path((91, 2), (279, 207))
        assert points.dtype == numpy.int32 and points.shape == (len(path), 2)
        assert [tuple(p) for p in points.tolist()] == list(path)
        assert cost == path.cost

        rng = random.Random(15)
        cells = [(x, y) for y in range(m.height) for x in range(m.width) if not m[x, y]]
        pairs = [rng.sample(cells, 2) for _ in range(200)]
        queries = numpy.array([s + g for s, g in pairs], dtype=numpy.int64)
        queries[7] = (0, 0, 1, 1)                 # blocked corner
        queries[9] = (-1, 0, 5, 5)                # outside
        costs, statuses = m.find_paths_array(queries, threads=2)
        assert costs.dtype == numpy.float64 and statuses.dtype == numpy.int32
        expected = m.find_paths([tuple(q) for q in queries.tolist()])
        for i, p in enumerate(expected):
            assert statuses[i] == p.status
            assert costs[i] == (p.cost if p.error is None else 0.0)
        assert statuses[9] == librsr.OutOfBoundsError.status

        assert m.find_paths_array(numpy.zeros((0, 4), dtype=numpy.int32))[0].shape == (0,)
        with pytest.raises(librsr.InvalidArgumentError):
            m.find_paths_array(numpy.zeros((3, 2), dtype=numpy.int32))
        with pytest.raises(TypeError):
            m.find_paths_array(numpy.zeros((3, 4)))
        with pytest.raises(librsr.OutOfBoundsError):
            m.find_paths_array(numpy.array([[0, 0, 1 << 40, 0]]))

# -- agents of several sizes -------------------------------------------------

def inflate(rows, k):
    """Rows of the size-k grid: anchor (x, y) is free when its k x k square is on the map and free."""
    h, w = len(rows), len(rows[0])
    return [[0 if x + k <= w and y + k <= h and
             not any(rows[y + j][x + i] for j in range(k) for i in range(k)) else 1
             for x in range(w)] for y in range(h)]


def check_sized(m, rows, eight, rng, sizes):
    for k in sizes:
        inflated = inflate(rows, k)
        cells = free_cells(inflated)
        for start in rng.sample(cells, min(3, len(cells))):
            dist = dijkstra(inflated, start, eight)
            for goal in rng.sample(cells, min(20, len(cells))):
                if goal not in dist:
                    with pytest.raises(librsr.NoPathError):
                        m.find_path(start, goal, agent_size=k)
                    continue
                p = m.find_path(start, goal, agent_size=k)
                assert p[0] == start and p[-1] == goal
                assert p.cost == pytest.approx(dist[goal], abs=1e-6)
                assert path_cost(inflated, p, eight) == pytest.approx(p.cost, abs=1e-6)


@pytest.mark.parametrize("eight", [False, True])
@pytest.mark.parametrize("preprocess", [False, True])
def test_agent_sizes_optimal(eight, preprocess):
    rng = random.Random(14 + 2 * eight + preprocess)
    w, h = 30, 24
    rows = random_rows(rng, w, h, 0.06)
    with librsr.Map(w, h, rows, neighborhood=8 if eight else 4) as m:
        for k in (2, 3, 4):
            m.enable_agent_size(k)
        if preprocess:
            m.preprocess()
        assert all(m.agent_size_enabled(k) for k in (1, 2, 3, 4))
        assert not m.agent_size_enabled(5)
        check_sized(m, rows, eight, rng, (1, 2, 3, 4))
        for _ in range(40):
            x, y, v = rng.randrange(w), rng.randrange(h), int(rng.random() < 0.5)
            m[x, y] = v
            rows[y][x] = v
        m.update_region(3, 4, [[1, 1], [0, 1]])
        rows[4][3:5] = [1, 1]
        rows[5][3:5] = [0, 1]
        check_sized(m, rows, eight, rng, (1, 2, 3, 4))
        with m.copy() as c:
            check_sized(c, rows, eight, rng, (2, 3))


def test_agent_size_errors():
    rows = [[0] * 6 for _ in range(5)]
    rows[1][3] = 1
    with librsr.Map(6, 5, rows) as m:
        assert librsr.MAX_AGENT_SIZE == 8
        with pytest.raises(librsr.InvalidArgumentError, match="not enabled"):
            m.find_path((0, 0), (4, 0), agent_size=2)
        for bad in (0, -1, librsr.MAX_AGENT_SIZE + 1):
            with pytest.raises(librsr.InvalidArgumentError, match="agent size"):
                m.enable_agent_size(bad)
            with pytest.raises(librsr.InvalidArgumentError, match="agent size"):
                m.find_path((0, 0), (1, 1), agent_size=bad)
        m.enable_agent_size(2)
        assert m.find_path((0, 0), (4, 0), agent_size=2)[-1] == (4, 0)
        with pytest.raises(librsr.BlockedError, match="leaves the 6x5 map"):
            m.find_path((5, 0), (0, 0), agent_size=2)
        with pytest.raises(librsr.BlockedError, match=r"covers blocked cell \(3, 1\)"):
            m.find_path((0, 0), (2, 0), agent_size=2)
        with pytest.raises(librsr.InvalidArgumentError, match="auto"):
            m.find_path((0, 0), (4, 0), algorithm="astar", agent_size=2)
        assert m.agent_fits((4, 0), 2) and not m.agent_fits((2, 0), 2)
        assert not m.agent_fits((5, 0), 2)
        with pytest.raises(librsr.InvalidArgumentError):
            m.disable_agent_size(1)
        m.disable_agent_size(2)
        assert not m.agent_size_enabled(2)


def test_max_agent_size_matches_header():
    header = os.environ.get("RSR_HEADER") or os.path.join(HERE, "..", "..", "..", "include", "rsr.h")
    if not os.path.exists(header):
        pytest.skip("include/rsr.h not found")
    import re
    with open(header) as f:
        value = re.search(r"#define RSR_MAX_AGENT_SIZE (\d+)", f.read()).group(1)
    assert librsr.MAX_AGENT_SIZE == int(value)


# -- librsr 0.2 ---------------------------------------------------------------

def oracle_components(rows, eight):
    """{cell: representative} from repeated Dijkstra runs."""
    comp = {}
    for cell in free_cells(rows):
        if cell in comp:
            continue
        for reached in dijkstra(rows, cell, eight):
            comp[reached] = cell
    return comp


@pytest.mark.parametrize("eight", [False, True])
@pytest.mark.parametrize("pre", [False, True])
def test_components_match_oracle_before_and_after_updates(eight, pre):
    rng = random.Random(14 + eight + 2 * pre)
    rows = random_rows(rng, 24, 16, 0.35)
    with librsr.Map(24, 16, rows, neighborhood=8 if eight else 4) as m:
        if pre:
            m.preprocess()
        for round_ in range(6):
            comp = oracle_components(rows, eight)
            assert m.component_count == len(set(comp.values()))
            ids = {}
            for y, row in enumerate(rows):
                for x, c in enumerate(row):
                    cid = m.component(x, y)
                    if c:
                        assert cid is None
                        continue
                    assert ids.setdefault(comp[(x, y)], cid) == cid
            assert len(set(ids.values())) == len(ids)
            reps = sorted(set(comp.values()))
            for a, b in zip(reps, reps[1:]):
                assert not m.connected(a, b)
                with pytest.raises(librsr.NoPathError):
                    m.find_path(a, b)
            for cell in free_cells(rows)[::7]:
                assert m.connected(cell, comp[cell])
            # Block some cells and free others.
            for _ in range(12):
                x, y = rng.randrange(24), rng.randrange(16)
                rows[y][x] = 1 - rows[y][x]
                m[x, y] = bool(rows[y][x])
            if round_ % 2:
                m.update_region(3, 3, [[1, 0, 1], [1, 1, 1]])
                rows[3][3:6], rows[4][3:6] = [1, 0, 1], [1, 1, 1]
    assert not librsr.Map(3, 1, [[0, 1, 0]]).connected((0, 0), (2, 0))


def clear_segment(rows, a, b):
    """Line of sight between cell centres, by dense exact-rational sampling of
    the crossed cells: every cell entered is free, no squeeze at a corner."""
    from fractions import Fraction as F
    (ax, ay), (bx, by) = a, b
    h, w = len(rows), len(rows[0])

    def blocked(x, y):
        return not (0 <= x < w and 0 <= y < h) or rows[y][x]

    dx, dy = bx - ax, by - ay
    steps = 4 * (abs(dx) + abs(dy)) + 4
    for k in range(steps + 1):
        t = F(k, steps)
        x, y = F(2 * ax + 1, 2) + t * dx, F(2 * ay + 1, 2) + t * dy
        if x.denominator == 1 and y.denominator == 1:  # a lattice corner
            sx, sy = (1 if dx > 0 else -1), (1 if dy > 0 else -1)
            i, j = int(x), int(y)
            side1 = (i if sx > 0 else i - 1, j - 1 if sy > 0 else j)
            side2 = (i - 1 if sx > 0 else i, j if sy > 0 else j - 1)
            if blocked(*side1) and blocked(*side2):
                return False
        elif x.denominator != 1 and y.denominator != 1:
            if blocked(int(x), int(y)):  # inside a cell (floor of positive)
                return False
    return True


@pytest.mark.parametrize("eight", [False, True])
@pytest.mark.parametrize("pre", [False, True])
def test_waypoints_and_smoothed_paths(eight, pre):
    rng = random.Random(40 + eight + 2 * pre)
    rows = random_rows(rng, 30, 20, 0.25)
    with librsr.Map(30, 20, rows, neighborhood=8 if eight else 4) as m:
        if pre:
            m.preprocess()
        cells = free_cells(rows)
        checked = 0
        for _ in range(80):
            a, b = rng.sample(cells, 2)
            try:
                p = m.find_path(a, b, smooth=True)
            except librsr.NoPathError:
                continue
            checked += 1
            assert p.waypoints[0] == a and p.waypoints[-1] == b
            assert set(p.waypoints) <= set(p)
            assert p.smoothed[0] == a and p.smoothed[-1] == b
            assert set(p.smoothed) <= set(p.waypoints)
            total = 0.0
            for s, t in zip(p.smoothed, p.smoothed[1:]):
                assert clear_segment(rows, s, t), (s, t)
                total += math.hypot(t[0] - s[0], t[1] - s[1])
            assert total == pytest.approx(p.smoothed_length, abs=1e-9)
            assert p.smoothed_length <= p.cost + 1e-9
            assert m.find_path(a, b).smoothed is None
        assert checked > 10


@pytest.mark.parametrize("eight", [False, True])
@pytest.mark.parametrize("pre", [False, True])
def test_time_sliced_equals_one_shot(eight, pre):
    rng = random.Random(70 + eight + 2 * pre)
    rows = random_rows(rng, 30, 20, 0.25)
    with librsr.Map(30, 20, rows, neighborhood=8 if eight else 4) as m:
        if pre:
            m.preprocess()
        cells = free_cells(rows)
        for _ in range(30):
            a, b = rng.sample(cells, 2)
            dist = dijkstra(rows, a, eight)
            for n in (1, 7, 100):
                if b not in dist:  # answered at once, by the components
                    with pytest.raises(librsr.NoPathError):
                        m.begin_search(a, b).run(n)
                    continue
                s = m.begin_search(a, b)
                p = s.run(n)
                one = m.find_path(a, b)
                assert list(p) == list(one) and p.cost == one.cost
                assert s.memory_bytes > 0
                assert p.cost == pytest.approx(dist[b], abs=1e-6)
        # A change between steps is reported.
        a, b = max(((a, b) for a in cells[:3] for b in cells[-3:]),
                   key=lambda q: dijkstra(rows, q[0], eight).get(q[1], -1))
        s = m.begin_search(a, b, algorithm="astar") if m.connected(a, b) else None
        if s is not None and s.step(1) is None:
            x, y = next(c for c in cells if c not in (a, b))
            m[x, y] = True
            with pytest.raises(librsr.MapChangedError):
                s.step(1)


# -- librsr 0.2: nearest reachable goal, step deadlines, sized slicing --------

def oracle_nearest(rows, dist, goal):
    """The reachable cell nearest to @goal: squared distance, then cost, then row-major."""
    gx, gy = goal
    best = None
    for y, row in enumerate(rows):
        for x, _ in enumerate(row):
            if (x, y) not in dist:
                continue
            key = ((x - gx) ** 2 + (y - gy) ** 2, dist[(x, y)])
            if best is None or key[0] < best[0][0] or (
                    key[0] == best[0][0] and key[1] < best[0][1] - 1e-9):
                best = (key, (x, y))
    return best[1], best[0][1]


@pytest.mark.parametrize("eight", [False, True])
@pytest.mark.parametrize("pre", [False, True])
def test_nearest_goal_matches_oracle(eight, pre):
    rng = random.Random(90 + eight + 2 * pre)
    w, h = 26, 18
    rows = random_rows(rng, w, h, 0.3)
    kinds = set()
    with librsr.Map(w, h, rows, neighborhood=8 if eight else 4) as m:
        if pre:
            m.preprocess()
        for round_ in range(2):
            cells = free_cells(rows)
            for _ in range(25):
                a = rng.choice(cells)
                b = (rng.randrange(w), rng.randrange(h))
                dist = dijkstra(rows, a, eight)
                end, cost = oracle_nearest(rows, dist, b)
                reachable = b in dist
                kinds.add("reachable" if reachable else "blocked" if rows[b[1]][b[0]] else "cut off")
                p = m.find_path_nearest(a, b)
                assert p.partial == (not reachable)
                assert p[0] == a and p[-1] == end
                assert p.cost == pytest.approx(cost, abs=1e-6)
                assert path_cost(rows, p, eight) == pytest.approx(p.cost, abs=1e-6)
                if reachable:
                    assert list(p) == list(m.find_path(a, b))
            for _ in range(30):
                x, y = rng.randrange(w), rng.randrange(h)
                rows[y][x] = 1 - rows[y][x]
                m[x, y] = bool(rows[y][x])
        with pytest.raises(librsr.OutOfBoundsError):
            m.find_path_nearest(free_cells(rows)[0], (w, 0))
        blocked = next((x, y) for y, row in enumerate(rows) for x, c in enumerate(row) if c)
        with pytest.raises(librsr.BlockedError):
            m.find_path_nearest(blocked, free_cells(rows)[0])
    assert kinds == {"reachable", "blocked", "cut off"}


@pytest.mark.parametrize("eight", [False, True])
def test_timed_steps_and_sized_slicing(eight):
    rng = random.Random(120 + eight)
    w, h = 30, 20
    rows = random_rows(rng, w, h, 0.15)
    with librsr.Map(w, h, rows, neighborhood=8 if eight else 4) as m:
        m.enable_agent_size(2)
        m.preprocess()
        cells = free_cells(rows)
        for _ in range(20):
            a, b = rng.sample(cells, 2)
            if not m.connected(a, b):
                continue
            one = m.find_path(a, b)
            # A deadline already passed still makes progress (32 expansions a step).
            for budget in ((1000, 0), (5, 10 ** 6), ((1 << 64) - 1, (1 << 64) - 1)):
                p = m.begin_search(a, b).run(*budget)
                assert list(p) == list(one) and p.cost == one.cost
        anchors = [(x, y) for y in range(h) for x in range(w) if m.agent_fits((x, y), 2)]
        queries = []
        for _ in range(20):
            a, b = rng.sample(anchors, 2)
            queries.append((a, b))
            try:
                one = m.find_path(a, b, agent_size=2)
            except librsr.NoPathError:
                with pytest.raises(librsr.NoPathError):
                    m.begin_search(a, b, agent_size=2).run(7)
                continue
            p = m.begin_search(a, b, agent_size=2).run(7, 10 ** 6)
            assert list(p) == list(one) and p.cost == one.cost
        batch = m.find_paths(queries, threads=2, points=True, agent_size=2)
        for (a, b), p in zip(queries, batch):
            if p.error is None:
                assert list(p) == list(m.find_path(a, b, agent_size=2))
            else:
                assert isinstance(p.error, librsr.NoPathError)
        with pytest.raises(librsr.InvalidArgumentError):
            m.find_paths(queries, agent_size=3)
        with pytest.raises(librsr.InvalidArgumentError):
            m.begin_search(anchors[0], anchors[1], agent_size=3)
        a, b = next((a, b) for a in cells for b in cells[::-1] if a != b and m.connected(a, b))
        with pytest.raises(librsr.InvalidArgumentError):
            m.begin_search(a, b, algorithm="astar").step(10, -1)


def test_run_ends_option():
    rows = [[0] * 8 for _ in range(6)]
    with librsr.Map(8, 6, rows) as m:
        assert m.run_ends
        m.run_ends = False
        m.preprocess()
        with pytest.raises(librsr.NotPreprocessedError):
            m.find_path((0, 0), (7, 5), algorithm="jps_plus")
        assert m.find_path((0, 0), (7, 5)).cost == pytest.approx(5 * 2 ** 0.5 + 2)
        m.run_ends = True
        assert m.find_path((0, 0), (7, 5), algorithm="jps_plus").cost == pytest.approx(
            5 * 2 ** 0.5 + 2)


# -- librsr 0.3: the general query (Request) ----------------------------------

# A 2x2 agent on a 7x4 map: the wall's two cells in the lower rows make it
# pass through the top rows. Anchor (3, 2) covers the wall, and of the
# anchors at distance 1 from it only (4, 2) fits, reached at 6 + sqrt 2.
AGENT_MAP = "type octile\nheight 4\nwidth 7\nmap\n.......\n.......\n...@...\n...@...\n"


def same_answer(a, b):
    """Two Paths (or the exceptions two calls raised) are the same answer."""
    if isinstance(a, Exception) or isinstance(b, Exception):
        return type(a) is type(b) and a.status == b.status
    return (list(a) == list(b) and a.cost == b.cost and a.partial == b.partial
            and a.nodes_expanded == b.nodes_expanded)


def answer(call, *args, **kw):
    try:
        return call(*args, **kw)
    except librsr.RsrError as e:
        return e


def test_request_nearest_for_an_agent():
    with librsr.Map.parse(AGENT_MAP) as m:
        m.enable_agent_size(2)
        with pytest.raises(librsr.BlockedError):
            m.find_path((0, 2), (3, 2), agent_size=2)
        p = m.find_path((0, 2), (3, 2), agent_size=2, nearest=True)
        assert p.partial and p[0] == (0, 2) and p[-1] == (4, 2)
        assert p.cost == pytest.approx(6 + math.sqrt(2), abs=1e-9)
        assert all(m.agent_fits(a, 2) for a in p)
        r = librsr.Request((0, 2), (3, 2), agent_size=2, nearest=True)
        assert r.size == 40 and r.nearest and r.start == (0, 2) and r.goal == (3, 2)
        assert same_answer(m.find_path(r), p)
        # Any algorithm for the agent through a Request, the same cost.
        for alg in ("astar", "jps", "wavefront"):
            q = librsr.Request((0, 2), (3, 2), algorithm=alg, agent_size=2, nearest=True)
            got = m.find_path(q)
            assert got.partial and got[-1] == (4, 2) and got.cost == pytest.approx(p.cost)
        # A reachable goal: not partial, find_path's path.
        q = m.find_path((0, 2), (5, 2), agent_size=2, nearest=True)
        assert not q.partial and list(q) == list(m.find_path((0, 2), (5, 2), agent_size=2))
        assert not m.find_path((0, 0), (6, 0)).partial
        with pytest.raises(TypeError):
            m.find_path(r, (1, 1))
        with pytest.raises(TypeError):
            m.find_path(r, nearest=True)


def test_request_budget():
    assert librsr.BudgetError.status == -11
    assert librsr.status_string(-11) == "search budget spent"
    rng = random.Random(303)
    rows = random_rows(rng, 40, 30, 0.25)
    with librsr.Map(40, 30, rows) as m:
        m.preprocess()
        cells = free_cells(rows)
        tried = 0
        while tried < 10:
            a, b = rng.sample(cells, 2)
            for alg in ("astar", "jps", "auto"):
                free_run = m.find_path(a, b, algorithm=alg, nearest=True)
                took = free_run.nodes_expanded
                if took < 2:
                    continue
                tried += 1
                with pytest.raises(librsr.BudgetError) as info:
                    m.find_path(a, b, algorithm=alg, nearest=True, max_expansions=took - 1)
                assert info.value.status == -11 and isinstance(info.value, librsr.RsrError)
                assert same_answer(m.find_path(a, b, algorithm=alg, nearest=True,
                                               max_expansions=took), free_run)
                assert same_answer(m.find_path(a, b, algorithm=alg, nearest=True,
                                               max_expansions=10 ** 9), free_run)
                # Sliced: every step counts against the budget.
                with pytest.raises(librsr.BudgetError):
                    m.begin_search(a, b, algorithm=alg, nearest=True,
                                   max_expansions=took - 1).run(3)
                assert same_answer(m.begin_search(a, b, algorithm=alg, nearest=True,
                                                  max_expansions=took).run(3), free_run)
        with pytest.raises(librsr.InvalidArgumentError):
            librsr.Request((0, 0), (1, 1), max_expansions=-1)


@pytest.mark.parametrize("eight", [False, True])
def test_request_sliced_equals_one_shot(eight):
    rng = random.Random(404 + eight)
    w, h = 30, 20
    rows = random_rows(rng, w, h, 0.2)
    with librsr.Map(w, h, rows, neighborhood=8 if eight else 4) as m:
        for k in (2, 3):
            m.enable_agent_size(k)
        m.preprocess()
        kinds = set()
        for _ in range(60):
            r = librsr.Request((rng.randrange(w), rng.randrange(h)),
                               (rng.randrange(w), rng.randrange(h)),
                               algorithm=rng.choice(list(librsr.Algorithm)),
                               agent_size=rng.choice((0, 1, 2, 3)), nearest=rng.random() < 0.7,
                               max_expansions=rng.choice((0, 0, 5, 50)))
            one = answer(m.find_path, r)
            for n in (1, 7, 1000):
                sliced = answer(lambda: m.begin_search(r).run(n))
                assert same_answer(sliced, one), (r, n, sliced, one)
            kinds.add(type(one).__name__ if isinstance(one, Exception)
                      else "partial" if one.partial else "path")
        assert {"path", "partial", "BudgetError"} <= kinds, kinds


def test_request_batch_equals_one_shot():
    rng = random.Random(505)
    w, h = 30, 20
    rows = random_rows(rng, w, h, 0.2)
    with librsr.Map(w, h, rows) as m:
        m.enable_agent_size(2)
        m.preprocess()
        requests = []
        for i in range(60):
            requests.append(librsr.Request(
                (rng.randrange(w), rng.randrange(h)), (rng.randrange(w), rng.randrange(h)),
                algorithm=rng.choice(list(librsr.Algorithm)), agent_size=rng.choice((1, 2)),
                nearest=i % 2 == 0, max_expansions=rng.choice((0, 0, 8))))
        requests.append(((1, 1), (w - 2, h - 2)))  # a plain query beside them
        for threads in (0, 1, 2):
            batch = m.find_paths(requests, threads=threads, points=True)
            costs = m.find_paths(requests, threads=threads)
            for q, got, cost in zip(requests, batch, costs):
                one = answer(m.find_path, q) if isinstance(q, librsr.Request) else \
                    answer(m.find_path, *q)
                if isinstance(one, Exception):
                    assert got.error is not None and type(got.error) is type(one)
                    assert got == [] and cost.error is not None
                else:
                    assert got.error is None and list(got) == list(one)
                    assert got.cost == one.cost and got.partial == one.partial
                    assert cost.cost == one.cost
        statuses = {p.status for p in m.find_paths(requests)}
        assert {0, librsr.BudgetError.status} <= statuses
        c = free_cells(rows)[0]
        assert m.find_paths([librsr.Request(c, c)])[0].cost == 0


def test_request_with_a_wrong_size_is_refused():
    with librsr.Map(8, 8) as m:
        r = librsr.Request((0, 0), (7, 7))
        assert m.find_path(r).cost == pytest.approx(7 * math.sqrt(2))
        for bad in (0, 8, r.size - 8):
            r.size = bad
            with pytest.raises(librsr.InvalidArgumentError, match="size"):
                m.find_path(r)
            with pytest.raises(librsr.InvalidArgumentError, match="size"):
                m.begin_search(r)
            with pytest.raises(librsr.InvalidArgumentError):
                m.find_paths([librsr.Request((0, 0), (1, 1)), r])
        # A batch whose requests differ in size is refused as a whole.
        r.size = 48
        with pytest.raises(librsr.InvalidArgumentError):
            m.find_paths([librsr.Request((0, 0), (1, 1)), r])
        r = librsr.Request((0, 0), (7, 7))
        r.flags = 2  # a flag this version does not know
        with pytest.raises(librsr.InvalidArgumentError):
            m.find_path(r)
