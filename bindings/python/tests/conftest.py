# SPDX-License-Identifier: MIT
"""Shared fixtures: the package under test, map files, a reference Dijkstra."""
import heapq
import math
import os
import sys

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))  # bindings/python, for `import librsr`

MAPS = os.environ.get("RSR_MAPS_DIR") or os.path.join(HERE, "..", "..", "..", "data", "maps")
SQRT2 = math.sqrt(2.0)


@pytest.fixture
def map_path():
    def find(name):
        path = os.path.join(MAPS, name)
        if not os.path.exists(path):
            pytest.skip("sample map %s not found (set RSR_MAPS_DIR)" % path)
        return path
    return find


def read_grid(path):
    """(width, height, blocked rows) from a Moving AI file, parsed independently."""
    with open(path) as f:
        lines = f.read().split("\n")
    h = int(lines[1].split()[1])
    w = int(lines[2].split()[1])
    rows = [[0 if c in ".GS" else 1 for c in line[:w]] for line in lines[4:4 + h]]
    return w, h, rows


def step_cost(rows, eight, x, y, dx, dy):
    """Cost of one legal move, or None: diagonals need both orthogonal cells free."""
    h, w = len(rows), len(rows[0])

    def free(cx, cy):
        return 0 <= cx < w and 0 <= cy < h and not rows[cy][cx]

    if not free(x + dx, y + dy):
        return None
    if dx and dy:
        if not eight or not free(x + dx, y) or not free(x, y + dy):
            return None
        return SQRT2
    return 1.0


MOVES = [(1, 0), (-1, 0), (0, 1), (0, -1), (1, 1), (1, -1), (-1, 1), (-1, -1)]


def dijkstra(rows, start, eight=True):
    """Distances from start to every reachable cell: {(x, y): cost}."""
    dist = {start: 0.0}
    heap = [(0.0, start)]
    while heap:
        d, (x, y) = heapq.heappop(heap)
        if d > dist[(x, y)]:
            continue
        for dx, dy in MOVES:
            c = step_cost(rows, eight, x, y, dx, dy)
            if c is None:
                continue
            nxt = (x + dx, y + dy)
            nd = d + c
            if nd < dist.get(nxt, math.inf) - 1e-12:
                dist[nxt] = nd
                heapq.heappush(heap, (nd, nxt))
    return dist


def path_cost(rows, path, eight=True):
    """The cost of walking @path, asserting every step is legal."""
    total = 0.0
    for (x0, y0), (x1, y1) in zip(path, path[1:]):
        c = step_cost(rows, eight, x0, y0, x1 - x0, y1 - y0)
        assert c is not None and max(abs(x1 - x0), abs(y1 - y0)) == 1, \
            "illegal step %r -> %r" % ((x0, y0), (x1, y1))
        total += c
    return total
