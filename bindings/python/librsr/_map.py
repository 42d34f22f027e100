# SPDX-License-Identifier: MIT
"""Map and Path: the Python face of rsr_map and rsr_path."""
import contextlib
import ctypes
import enum
import operator
import os
import threading

from . import _errors
from . import _lib
from ._errors import ClosedError, InvalidArgumentError, OutOfBoundsError, RsrError, error_for

try:  # NumPy is optional: arrays are accepted when it is there.
    import numpy as _np
except ImportError:  # pragma: no cover - depends on the machine
    _np = None

_INT32_MIN, _INT32_MAX = -(1 << 31), (1 << 31) - 1


def _need_numpy(what):
    if _np is None:
        raise ImportError("Map.%s needs NumPy (apt-get install python3-numpy)" % what)
    return _np
_UINT_MAX = (1 << 32) - 1


class Algorithm(enum.IntEnum):
    """rsr_algorithm: which search answers a query."""
    AUTO = 0
    ASTAR = 1
    RSR = 2
    JPS = 3
    JPS_PLUS = 4
    JPS_PRUNED = 5
    WAVEFRONT = 6
    JPS_LANDMARKS = 7


class Option(enum.IntEnum):
    """rsr_option keys."""
    PERIMETER_REDUCTION = 1
    ONLINE_PRUNING = 2
    MERGE_RECTANGLES = 3
    RUN_ENDS = 4
    PARALLEL_PREPROCESS = 5
    RECTANGLES = 6
    LANDMARKS = 7


class Stat(enum.IntEnum):
    """rsr_map_stat keys."""
    FREE_CELLS = 1
    RECTANGLES = 2
    RETAINED = 3
    MEMORY_BYTES = 4
    PREPROCESS_NS = 5
    RECTANGLE_SLOTS = 6
    DEFAULT_ALGORITHM = 7
    COMPONENTS = 8
    BLOCK_TREE = 9
    LANDMARKS = 10


def _check(lib, status):
    """Raises the exception for a failed status, with rsr_last_error()'s text."""
    if status == _errors.OK:
        return
    detail = lib.rsr_last_error() or lib.rsr_status_string(status)
    raise error_for(status, detail.decode("utf-8", "replace"))


def _integer(value, what):
    """operator.index, with an error that names the argument."""
    try:
        return operator.index(value)
    except TypeError:
        raise TypeError("%s must be an integer, not %s" % (what, type(value).__name__)) from None


def _int32(value, what, error=InvalidArgumentError):
    """An integer that fits int32: ctypes would silently wrap a larger one."""
    v = _integer(value, what)
    if not _INT32_MIN <= v <= _INT32_MAX:
        raise error("%s %d does not fit in 32 bits" % (what, v))
    return v


def _coord(value, what):
    return _int32(value, what, OutOfBoundsError)


def _point(value, what):
    """(x, y) from any 2-sequence of integers."""
    try:
        x, y = value
    except (TypeError, ValueError):
        raise TypeError("%s must be an (x, y) pair, not %r" % (what, value)) from None
    return _coord(x, what + " x"), _coord(y, what + " y")


def _algorithm(value):
    if isinstance(value, str):
        try:
            return Algorithm[value.upper()]
        except KeyError:
            raise InvalidArgumentError(
                "unknown algorithm %r (use 'auto', 'astar', 'rsr', 'jps', 'jps_plus', "
                "'jps_pruned', 'wavefront' or 'jps_landmarks')"
                % value) from None
    v = _integer(value, "algorithm")
    try:
        return Algorithm(v)
    except ValueError:
        raise InvalidArgumentError("unknown algorithm %d" % v) from None


_UINT64_MAX = (1 << 64) - 1


def _expansions(value):
    v = _integer(value, "max_expansions")
    if not 0 <= v <= _UINT64_MAX:
        raise InvalidArgumentError("max_expansions must be between 0 (no limit) and 2**64 - 1")
    return v


class Request(_lib.Request):
    """One query (rsr_request, librsr 0.3), for Map.find_path, Map.begin_search
    and Map.find_paths: any combination of algorithm, agent size, nearest
    goal and expansion budget.

    Request(start, goal, algorithm="auto", agent_size=1, nearest=False,
    max_expansions=0): @start and @goal (x, y) pairs (anchors for agents
    above one cell, enable_agent_size first); @nearest: when the goal cannot
    be reached (blocked or cut off), the path to the reachable cell nearest
    to it, with Path.partial True; @max_expansions: the most nodes the
    search may expand (0: no limit), past which it raises BudgetError.
    `size` is set to the struct's size as this binding knows it; the
    library refuses a request whose size it does not know.
    """

    def __init__(self, start, goal, algorithm=Algorithm.AUTO, agent_size=1, nearest=False,
                 max_expansions=0):
        sx, sy = _point(start, "start")
        gx, gy = _point(goal, "goal")
        super().__init__(ctypes.sizeof(_lib.Request), _lib.REQUEST_NEAREST if nearest else 0,
                         sx, sy, gx, gy, _algorithm(algorithm), _int32(agent_size, "agent_size"),
                         _expansions(max_expansions))

    @property
    def start(self):
        return (self.sx, self.sy)

    @property
    def goal(self):
        return (self.gx, self.gy)

    @property
    def nearest(self):
        return bool(self.flags & _lib.REQUEST_NEAREST)

    @nearest.setter
    def nearest(self, on):
        self.flags = (self.flags | _lib.REQUEST_NEAREST) if on else (self.flags & ~_lib.REQUEST_NEAREST)

    def __repr__(self):
        extra = []
        if self.algorithm:
            try:
                extra.append("algorithm=%r" % Algorithm(self.algorithm).name.lower())
            except ValueError:
                extra.append("algorithm=%d" % self.algorithm)
        if self.agent_size not in (0, 1):
            extra.append("agent_size=%d" % self.agent_size)
        if self.nearest:
            extra.append("nearest=True")
        if self.max_expansions:
            extra.append("max_expansions=%d" % self.max_expansions)
        return "Request(%s)" % ", ".join([repr(self.start), repr(self.goal)] + extra)


def _row_values(row, what):
    out = bytearray(len(row))
    for i, cell in enumerate(row):
        out[i] = 1 if _integer(cell, what) else 0
    return out


def _grid_bytes(cells, width=None, height=None):
    """Cells as row-major bytes (nonzero = blocked), with their width and height.

    Accepts bytes-like objects (then width is needed), NumPy arrays (2-D, or
    1-D with width), and sequences: of rows (each a sequence of cells) or flat.
    """
    if isinstance(cells, str):
        raise TypeError("cells must be bytes, a sequence or an array, not str "
                        "(use Map.parse for map text)")
    if isinstance(cells, (bytes, bytearray, memoryview)):
        data = bytes(memoryview(cells).cast("B")) if isinstance(cells, memoryview) else bytes(cells)
        rows = None
    elif _np is not None and isinstance(cells, _np.ndarray):
        if cells.ndim not in (1, 2):
            raise InvalidArgumentError("cells array must be 1-D or 2-D, not %d-D" % cells.ndim)
        if cells.dtype.kind not in "biuf":
            raise TypeError("cells array must hold numbers, not %s" % cells.dtype)
        rows = cells.shape[0] if cells.ndim == 2 else None
        if rows is not None and cells.shape[1] != (width if width is not None else cells.shape[1]):
            raise InvalidArgumentError("cells array is %dx%d, expected width %d"
                                       % (cells.shape[1], cells.shape[0], width))
        if rows is not None:
            width = cells.shape[1]
        data = _np.ascontiguousarray(cells != 0, dtype=_np.uint8).tobytes()
    else:
        try:
            seq = list(cells)
        except TypeError:
            raise TypeError("cells must be bytes, a sequence or an array, not %s"
                            % type(cells).__name__) from None
        nested = bool(seq) and not isinstance(seq[0], int) and hasattr(seq[0], "__len__")
        if nested:
            rows = len(seq)
            widths = {len(r) if hasattr(r, "__len__") else -1 for r in seq}
            if len(widths) != 1 or -1 in widths:
                raise InvalidArgumentError("cells rows must all be sequences of the same length")
            (w,) = widths
            if width is not None and w != width:
                raise InvalidArgumentError("cells rows have %d cells, expected %d" % (w, width))
            width = w
            data = b"".join(bytes(_row_values(r, "cell")) for r in seq)
        else:
            rows = None
            data = bytes(_row_values(seq, "cell"))
    if width is None or width <= 0:
        raise InvalidArgumentError("a flat cells buffer needs a positive width")
    if height is None:
        height = rows if rows is not None else len(data) // width
    if rows is not None and rows != height:
        raise InvalidArgumentError("cells has %d rows, expected %d" % (rows, height))
    if len(data) != width * height:
        raise InvalidArgumentError("cells has %d values, expected %d x %d = %d"
                                   % (len(data), width, height, width * height))
    return data, width, height


def _u8_pointer(data):
    """A uint8_t * to the bytes of @data (kept alive by the caller)."""
    return ctypes.cast(ctypes.c_char_p(data), ctypes.POINTER(ctypes.c_uint8))


class Path(list):
    """An optimal path: a list of (x, y) cells, start and goal included.

    `cost` is its length (1 per straight step, sqrt(2) per diagonal),
    `nodes_expanded` and `nodes_generated` what the search did. In the
    results of Map.find_paths a failed query is an empty Path whose `error`
    is the exception it would have raised (and `cost` is None).
    """

    def __init__(self, points=(), cost=0.0, nodes_expanded=0, nodes_generated=0, error=None):
        super().__init__(points)
        self.cost = cost
        self.nodes_expanded = nodes_expanded
        self.nodes_generated = nodes_generated
        self.error = error
        # librsr 0.2: the cells where the direction changes (ends included),
        # and, from find_path(..., smooth=True), the string-pulled any-angle
        # path over them with its Euclidean length. Both are derived from
        # this optimal grid path; the smoothed one is not an optimal
        # any-angle path.
        self.waypoints = []
        self.smoothed = None
        self.smoothed_length = None
        # From find_path_nearest or a nearest request: True when the goal
        # could not be reached and the path ends at the reachable cell
        # nearest to it instead (rsr_path_partial).
        self.partial = False

    @property
    def status(self):
        """0 for a path, else the rsr_status of the failure."""
        return self.error.status if self.error is not None else _errors.OK

    def __repr__(self):
        if self.error is not None:
            return "Path(error=%r)" % (self.error,)
        return "Path(%d cells, cost=%.6g)" % (len(self), self.cost)


def _points(buf, n):
    flat = list(ctypes.cast(buf, ctypes.POINTER(ctypes.c_int32 * (2 * n))).contents)
    return list(zip(flat[0::2], flat[1::2]))


def _read_path(lib, handle, with_points=True, smooth_on=None):
    n = lib.rsr_path_size(handle)
    points = []
    if with_points and n:
        points = _points(lib.rsr_path_points(handle), n)
    path = Path(points, lib.rsr_path_cost(handle), lib.rsr_path_nodes_expanded(handle),
                lib.rsr_path_nodes_generated(handle))
    path.partial = bool(lib.rsr_path_partial(handle))
    if with_points and n:
        nw = lib.rsr_path_waypoints(handle, None, 0)
        buf = (_lib.Point * nw)()
        lib.rsr_path_waypoints(handle, buf, nw)
        path.waypoints = _points(buf, nw)
        if smooth_on is not None:
            ns = lib.rsr_path_smoothed(smooth_on, handle, None, 0, None)
            buf = (_lib.Point * ns)()
            length = ctypes.c_double()
            lib.rsr_path_smoothed(smooth_on, handle, buf, ns, ctypes.byref(length))
            path.smoothed = _points(buf, ns)
            path.smoothed_length = length.value
    return path


class _SharedExclusiveLock:
    """Many readers or one writer: the contract of rsr.h in Python form.

    Queries take a `const rsr_map *` and may run at once (ctypes releases the
    GIL around each call); preprocess, updates, options and close need the
    map alone. Not reentrant.
    """

    def __init__(self):
        self._cond = threading.Condition(threading.Lock())
        self._readers = 0
        self._writer = False

    @contextlib.contextmanager
    def shared(self):
        with self._cond:
            while self._writer:
                self._cond.wait()
            self._readers += 1
        try:
            yield
        finally:
            with self._cond:
                self._readers -= 1
                if not self._readers:
                    self._cond.notify_all()

    @contextlib.contextmanager
    def exclusive(self):
        with self._cond:
            while self._writer or self._readers:
                self._cond.wait()
            self._writer = True
        try:
            yield
        finally:
            with self._cond:
                self._writer = False
                self._cond.notify_all()


class Map:
    """A grid map (rsr_map), optionally preprocessed for RSR.

    Map(width, height, cells=None, neighborhood=8): cells nonzero = blocked,
    as bytes (row-major), a list of rows, a flat list or a NumPy array; None
    makes every cell free. Also Map.from_file(path) and Map.parse(text).

    The C map is freed by close(), at the end of a `with` block, or (as a
    fallback) when the object is collected. Any use after close() raises
    ClosedError. Queries from several threads may run at once; updates wait
    for them to finish.
    """

    def __init__(self, width, height, cells=None, neighborhood=8):
        w = _int32(width, "width")
        h = _int32(height, "height")
        nb = _integer(neighborhood, "neighborhood")
        lib = _lib.lib()
        data = None
        if cells is not None:
            data, _, _ = _grid_bytes(cells, w, h)
        out = ctypes.c_void_p()
        _check(lib, lib.rsr_map_create(w, h, _u8_pointer(data) if data else None, nb,
                                       ctypes.byref(out)))
        self._adopt(lib, out)

    @classmethod
    def from_file(cls, path, neighborhood=8):
        """Loads a Moving AI .map file."""
        raw = os.fsencode(os.fspath(path))
        if b"\0" in raw:
            raise InvalidArgumentError("path contains a NUL byte")
        nb = _integer(neighborhood, "neighborhood")
        lib = _lib.lib()
        out = ctypes.c_void_p()
        _check(lib, lib.rsr_map_load(raw, nb, ctypes.byref(out)))
        return cls._wrap(lib, out)

    @classmethod
    def parse(cls, text, neighborhood=8):
        """Parses Moving AI map text (str or bytes)."""
        if isinstance(text, str):
            text = text.encode("utf-8")
        elif isinstance(text, (bytearray, memoryview)):
            text = bytes(text)
        elif not isinstance(text, bytes):
            raise TypeError("text must be str or bytes, not %s" % type(text).__name__)
        nb = _integer(neighborhood, "neighborhood")
        lib = _lib.lib()
        out = ctypes.c_void_p()
        _check(lib, lib.rsr_map_parse(text, len(text), nb, ctypes.byref(out)))
        return cls._wrap(lib, out)

    @classmethod
    def _wrap(cls, lib, handle):
        self = cls.__new__(cls)
        self._adopt(lib, handle)
        return self

    def _adopt(self, lib, handle):
        self._lib = lib
        self._handle = handle.value
        self._lock = _SharedExclusiveLock()
        self._scratch = []  # idle rsr_path handles, reused across queries

    # -- lifetime -----------------------------------------------------------

    def close(self):
        """Frees the C map now. Idempotent; waits for running queries."""
        if getattr(self, "_handle", None) is None:
            return
        with self._lock.exclusive():
            self._free()

    def _free(self):
        handle, self._handle = self._handle, None
        while self._scratch:
            self._lib.rsr_path_destroy(self._scratch.pop())
        if handle is not None:
            self._lib.rsr_map_destroy(handle)

    def __del__(self):
        # No lock here: a collected map has no other users left.
        if getattr(self, "_handle", None) is not None:
            self._free()

    def __enter__(self):
        self._live()
        return self

    def __exit__(self, *exc):
        self.close()

    @property
    def closed(self):
        return getattr(self, "_handle", None) is None

    def _live(self):
        if self._handle is None:
            raise ClosedError("operation on a closed map")
        return self._handle

    @contextlib.contextmanager
    def _reading(self):
        with self._lock.shared():
            yield self._live()

    @contextlib.contextmanager
    def _writing(self):
        with self._lock.exclusive():
            yield self._live()

    def copy(self):
        """An independent copy, RSR structures and options included."""
        with self._reading() as h:
            out = ctypes.c_void_p()
            _check(self._lib, self._lib.rsr_map_copy(h, ctypes.byref(out)))
        return type(self)._wrap(self._lib, out)

    __copy__ = copy

    def __deepcopy__(self, memo):
        return self.copy()

    def __repr__(self):
        if self.closed:
            return "<librsr.Map closed>"
        return "<librsr.Map %dx%d, %d-neighbourhood%s>" % (
            self.width, self.height, self.neighborhood,
            ", preprocessed" if self.is_preprocessed else "")

    # -- cells --------------------------------------------------------------

    @property
    def width(self):
        with self._reading() as h:
            return self._lib.rsr_map_width(h)

    @property
    def height(self):
        with self._reading() as h:
            return self._lib.rsr_map_height(h)

    @property
    def neighborhood(self):
        with self._reading() as h:
            return self._lib.rsr_map_neighborhood(h)

    def _cell_key(self, key):
        if not isinstance(key, tuple):
            raise TypeError("index a map with map[x, y], not %r" % (key,))
        return _point(key, "cell")

    def _inside(self, h, x, y):
        if not (0 <= x < self._lib.rsr_map_width(h) and 0 <= y < self._lib.rsr_map_height(h)):
            raise OutOfBoundsError("(%d, %d) is outside the %dx%d map" % (
                x, y, self._lib.rsr_map_width(h), self._lib.rsr_map_height(h)))

    def __getitem__(self, key):
        """map[x, y]: True when the cell is blocked."""
        x, y = self._cell_key(key)
        with self._reading() as h:
            self._inside(h, x, y)
            return bool(self._lib.rsr_map_is_blocked(h, x, y))

    def __setitem__(self, key, blocked):
        """map[x, y] = True blocks the cell, False frees it (rsr_update_cell)."""
        x, y = self._cell_key(key)
        flag = 1 if blocked else 0
        with self._writing() as h:
            _check(self._lib, self._lib.rsr_update_cell(h, x, y, flag))

    def update_region(self, x, y, cells, width=None):
        """Sets a block of cells at (x, y) at once (rsr_update_region).

        @cells as in Map(): rows (list of lists, 2-D array) give the size; a
        flat buffer needs @width.
        """
        x, y = _coord(x, "x"), _coord(y, "y")
        if width is not None:
            width = _int32(width, "width")
        data, w, h_ = _grid_bytes(cells, width)
        with self._writing() as h:
            _check(self._lib, self._lib.rsr_update_region(h, x, y, w, h_, _u8_pointer(data)))

    def maintain(self, max_ns=None):
        """Brings back what updates left short of a fresh preprocess
        (rsr_map_maintain): the landmarks computed again, the block tree
        built again, the default search chosen again, each step only while
        what is left of @max_ns ns covers it (None: until done). True when
        nothing is left."""
        limit = (1 << 64) - 1 if max_ns is None else _integer(max_ns, "max_ns")
        if not 0 <= limit < (1 << 64):
            raise InvalidArgumentError("max_ns must be in [0, 2**64)")
        with self._writing() as h:
            st = self._lib.rsr_map_maintain(h, limit)
        if st == _errors.IN_PROGRESS:
            return False
        _check(self._lib, st)
        return True

    # -- RSR structures, options, statistics ----------------------------------

    def preprocess(self):
        """Builds the RSR decomposition; later queries search the reduced graph."""
        with self._writing() as h:
            _check(self._lib, self._lib.rsr_preprocess(h))
        return self

    @property
    def is_preprocessed(self):
        with self._reading() as h:
            return bool(self._lib.rsr_map_is_preprocessed(h))

    def get_option(self, key):
        key = Option(_integer(key, "option"))
        value = ctypes.c_int()
        with self._reading() as h:
            _check(self._lib, self._lib.rsr_map_get_option(h, key, ctypes.byref(value)))
        return bool(value.value)

    def set_option(self, key, value):
        key = Option(_integer(key, "option"))
        v = _integer(value, "option value")
        if not -(1 << 31) <= v < (1 << 31):
            raise InvalidArgumentError("option value %d is not 0 or 1" % v)
        with self._writing() as h:
            _check(self._lib, self._lib.rsr_map_set_option(h, key, v))

    def _option_property(key, doc):
        return property(lambda self: self.get_option(key),
                        lambda self, value: self.set_option(key, value), doc=doc)

    perimeter_reduction = _option_property(
        Option.PERIMETER_REDUCTION, "Keep only perimeter cells next to another rectangle.")
    online_pruning = _option_property(
        Option.ONLINE_PRUNING, "Skip macro edges a neighbour already offers.")
    merge_rectangles = _option_property(
        Option.MERGE_RECTANGLES, "Merge rectangles sharing a whole side.")
    run_ends = _option_property(
        Option.RUN_ENDS, "Build the run ends of JPS+ at preprocess and repair them on updates.")
    parallel_preprocess = _option_property(
        Option.PARALLEL_PREPROCESS,
        "On maps of 2^20 cells and more, build the run ends on a second thread.")
    rectangles = _option_property(
        Option.RECTANGLES,
        "Build the rectangle decomposition RSR searches (off: JPS, JPS+ and A* only).")
    landmarks = _option_property(
        Option.LANDMARKS,
        "Place the landmarks of JPS with landmarks at preprocess and repair them on updates.")
    del _option_property

    def get_stat(self, key):
        key = Stat(_integer(key, "stat"))
        value = ctypes.c_uint64()
        with self._reading() as h:
            _check(self._lib, self._lib.rsr_map_get_stat(h, key, ctypes.byref(value)))
        return value.value

    free_cells = property(lambda self: self.get_stat(Stat.FREE_CELLS), doc="Free cells.")
    rectangle_count = property(lambda self: self.get_stat(Stat.RECTANGLES),
                               doc="Rectangles of the decomposition (0 if not preprocessed).")
    retained_count = property(lambda self: self.get_stat(Stat.RETAINED),
                              doc="Retained perimeter nodes (0 if not preprocessed).")
    memory_bytes = property(lambda self: self.get_stat(Stat.MEMORY_BYTES),
                            doc="Bytes the map holds.")
    preprocess_ns = property(lambda self: self.get_stat(Stat.PREPROCESS_NS),
                             doc="Wall time of the last full preprocess, in ns.")

    @property
    def stats(self):
        """Every statistic as a dict keyed by lower-case name."""
        return {s.name.lower(): self.get_stat(s) for s in Stat}

    def rectangle_at(self, x, y):
        """Id of the rectangle holding (x, y), or None (blocked, outside, not preprocessed)."""
        x, y = _coord(x, "x"), _coord(y, "y")
        with self._reading() as h:
            rid = self._lib.rsr_map_rectangle_at(h, x, y)
        return None if rid < 0 else rid

    def rectangle(self, rid):
        """(x, y, width, height) of rectangle @rid."""
        rid = _coord(rid, "rectangle id")
        out = [ctypes.c_int32() for _ in range(4)]
        with self._reading() as h:
            _check(self._lib, self._lib.rsr_map_rectangle(h, rid, *map(ctypes.byref, out)))
        return tuple(v.value for v in out)

    def rectangles(self):
        """{id: (x, y, width, height)} for every rectangle of the decomposition."""
        with self._reading() as h:
            return self._all_rectangles(h)

    def _all_rectangles(self, h):
        # Every id is below RECTANGLE_SLOTS; after updates some are unused.
        slots = ctypes.c_uint64()
        _check(self._lib, self._lib.rsr_map_get_stat(h, Stat.RECTANGLE_SLOTS, ctypes.byref(slots)))
        out, box = {}, [ctypes.c_int32() for _ in range(4)]
        for rid in range(slots.value):
            if self._lib.rsr_map_rectangle(h, rid, *map(ctypes.byref, box)) == _errors.OK:
                out[rid] = tuple(v.value for v in box)
        return out

    def is_retained(self, x, y):
        """True when (x, y) is a retained node of the reduced graph."""
        x, y = _coord(x, "x"), _coord(y, "y")
        with self._reading() as h:
            return bool(self._lib.rsr_map_is_retained(h, x, y))

    # -- connected components (librsr 0.2) ----------------------------------

    component_count = property(lambda self: self.get_stat(Stat.COMPONENTS),
                               doc="Connected components of the free cells.")

    def component(self, x, y):
        """Component id of cell (x, y), or None for a blocked cell or one outside the map.

        Two free cells have the same id exactly when a path joins them; ids
        are arbitrary and change with updates.
        """
        x, y = _coord(x, "x"), _coord(y, "y")
        with self._reading() as h:
            cid = self._lib.rsr_map_component(h, x, y)
        return cid or None

    def connected(self, a, b):
        """True when cells @a and @b, (x, y) pairs, are free and joined by a path. O(1)."""
        ax, ay = _point(a, "a")
        bx, by = _point(b, "b")
        with self._reading() as h:
            return bool(self._lib.rsr_map_connected(h, ax, ay, bx, by))

    # -- queries ------------------------------------------------------------

    def _take_scratch(self):
        try:
            return self._scratch.pop()  # list.pop is atomic under the GIL
        except IndexError:
            out = ctypes.c_void_p()
            _check(self._lib, self._lib.rsr_path_create(ctypes.byref(out)))
            return out.value

    def _request(self, start, goal, algorithm, agent_size, nearest, max_expansions, what):
        """The rsr_request a call names: a Request given whole (and nothing
        else), or one made of the call's arguments; None when those ask for
        nothing a 0.2 call lacks."""
        if isinstance(start, Request):
            if goal is not None or algorithm != Algorithm.AUTO or agent_size != 1 or nearest \
                    or max_expansions:
                raise TypeError("%s takes a Request alone, or start and goal with options" % what)
            return start
        if goal is None:
            raise TypeError("%s needs a goal (or a Request)" % what)
        if not nearest and not _integer(max_expansions, "max_expansions"):
            return None
        return Request(start, goal, algorithm, agent_size, nearest, max_expansions)

    def _answer(self, request, smooth):
        """Path for one rsr_request, one-shot."""
        with self._reading() as h:
            scratch = self._take_scratch()
            try:
                _check(self._lib, self._lib.rsr_find_path_request(h, ctypes.byref(request), scratch))
                return _read_path(self._lib, scratch, smooth_on=h if smooth else None)
            finally:
                self._scratch.append(scratch)

    def find_path(self, start, goal=None, algorithm=Algorithm.AUTO, agent_size=1, smooth=False,
                  nearest=False, max_expansions=0):
        """The optimal Path from @start to @goal, each an (x, y) pair.

        @algorithm: "auto" (the map's fastest search), "astar", "rsr", "jps",
        "jps_plus" (JPS with precomputed run ends; needs preprocess()) or
        "jps_pruned" (JPS+ skipping rectangles off every shortest path;
        needs preprocess()), "wavefront" (4-connected maps) or
        "jps_landmarks" ("jps_pruned" steered by landmarks' distances too;
        needs preprocess(), answers as "jps_pruned" on a map without
        landmarks).
        @agent_size: the side of a square agent (enable_agent_size first for
        sizes above 1); start, goal and the path's points are then anchors,
        the agent's top-left cell, and the algorithm must be "auto".
        The Path carries its waypoints; with @smooth (agent_size 1 only) also
        the smoothed any-angle path (.smoothed, .smoothed_length).
        @nearest (librsr 0.3): when the goal cannot be reached (blocked or
        cut off; it must be on the map), the path to the reachable cell
        nearest to it, as find_path_nearest, for every agent size; the
        Path's `.partial` is then True.
        @max_expansions (0.3): the most nodes the search may expand (0: no
        limit); past it BudgetError.
        Or find_path(request) with a Request, which also takes any
        algorithm for any agent size.
        Raises OutOfBoundsError, BlockedError, NoPathError, NotPreprocessedError,
        BudgetError, InvalidArgumentError (a size out of range or not enabled).
        """
        request = self._request(start, goal, algorithm, agent_size, nearest, max_expansions,
                                "find_path")
        if isinstance(start, Request):
            if smooth and request.agent_size not in (0, 1):
                raise InvalidArgumentError("smooth takes agent_size 1, not %d" % request.agent_size)
            return self._answer(request, smooth)
        sx, sy = _point(start, "start")
        gx, gy = _point(goal, "goal")
        alg = _algorithm(algorithm)
        size = _int32(agent_size, "agent_size")
        if size != 1 and alg != Algorithm.AUTO:
            raise InvalidArgumentError("agent_size %d takes algorithm 'auto' (a Request takes any)"
                                       % size)
        if size != 1 and smooth:
            # Smoothing checks line of sight for a one-cell agent.
            raise InvalidArgumentError("smooth takes agent_size 1, not %d" % size)
        if request is not None:
            return self._answer(request, smooth)
        with self._reading() as h:
            scratch = self._take_scratch()
            try:
                if size == 1 and alg == Algorithm.AUTO:
                    st = self._lib.rsr_find_path(h, sx, sy, gx, gy, scratch)
                elif size == 1:
                    st = self._lib.rsr_find_path_with(h, sx, sy, gx, gy, alg, scratch)
                else:
                    st = self._lib.rsr_find_path_sized(h, sx, sy, gx, gy, size, scratch)
                _check(self._lib, st)
                return _read_path(self._lib, scratch, smooth_on=h if smooth else None)
            finally:
                self._scratch.append(scratch)

    def find_path_nearest(self, start, goal, algorithm=Algorithm.AUTO, smooth=False):
        """The optimal Path from @start towards @goal, also when the goal is unreachable.

        The goal need only be on the map (it may be blocked or cut off).
        When it is reachable this is find_path and `.partial` is False;
        otherwise the Path leads to the reachable cell nearest to the goal
        (straight-line distance; ties by path cost, then row, then column)
        and `.partial` is True. Never raises NoPathError. One-cell agents.
        """
        sx, sy = _point(start, "start")
        gx, gy = _point(goal, "goal")
        alg = _algorithm(algorithm)
        partial = ctypes.c_int()
        with self._reading() as h:
            scratch = self._take_scratch()
            try:
                _check(self._lib, self._lib.rsr_find_path_nearest(h, sx, sy, gx, gy, alg, scratch,
                                                                  ctypes.byref(partial)))
                path = _read_path(self._lib, scratch, smooth_on=h if smooth else None)
                path.partial = bool(partial.value)
                return path
            finally:
                self._scratch.append(scratch)

    def find_path_array(self, start, goal, algorithm=Algorithm.AUTO):
        """As find_path, for NumPy: (points, cost), points an (n, 2) int32 array of (x, y) rows.

        The cells are copied out of the C path in one step, with no Python
        object per cell. Needs NumPy.
        """
        np = _need_numpy("find_path_array")
        sx, sy = _point(start, "start")
        gx, gy = _point(goal, "goal")
        alg = _algorithm(algorithm)
        with self._reading() as h:
            scratch = self._take_scratch()
            try:
                _check(self._lib, self._lib.rsr_find_path_with(h, sx, sy, gx, gy, alg, scratch))
                n = self._lib.rsr_path_size(scratch)
                raw = ctypes.cast(self._lib.rsr_path_points(scratch), ctypes.POINTER(ctypes.c_int32))
                points = np.ctypeslib.as_array(raw, shape=(n, 2)).copy()
                return points, self._lib.rsr_path_cost(scratch)
            finally:
                self._scratch.append(scratch)

    def find_paths_array(self, queries, threads=0, agent_size=1):
        """A batch for NumPy: @queries an (n, 4) integer array of (sx, sy, gx, gy) rows.

        @agent_size as in find_paths.

        Returns (costs, statuses): an (n,) float64 array of path costs and an
        (n,) int32 array of rsr_status numbers (0 for a path; a failed
        query's cost is 0). The arrays go to rsr_find_paths as they are: no
        Python loop over the queries. Needs NumPy.
        """
        np = _need_numpy("find_paths_array")
        q = np.asarray(queries)
        if q.ndim != 2 or q.shape[1] != 4:
            raise InvalidArgumentError("queries must be an (n, 4) array, not shape %r" % (q.shape,))
        if q.dtype.kind not in "iu":
            raise TypeError("queries must hold integers, not %s" % q.dtype)
        if q.size and (q.min() < _INT32_MIN or q.max() > _INT32_MAX):
            raise OutOfBoundsError("a query coordinate does not fit in 32 bits")
        q = np.ascontiguousarray(q, dtype=np.int32)
        threads = _integer(threads, "threads")
        if not 0 <= threads <= _UINT_MAX:
            raise InvalidArgumentError("threads must be between 0 and %d" % _UINT_MAX)
        size = _int32(agent_size, "agent_size")
        n = q.shape[0]
        costs = np.zeros(n, dtype=np.float64)
        statuses = np.zeros(n, dtype=np.intc)  # rsr_status is a C int
        with self._reading() as h:
            qp = q.ctypes.data_as(ctypes.POINTER(_lib.Query))
            cp = costs.ctypes.data_as(ctypes.POINTER(ctypes.c_double))
            sp = statuses.ctypes.data_as(ctypes.POINTER(ctypes.c_int))
            if size == 1:
                st = self._lib.rsr_find_paths(h, qp, n, None, cp, sp, threads)
            else:
                st = self._lib.rsr_find_paths_sized(h, qp, n, size, None, cp, sp, threads)
            _check(self._lib, st)
        return costs, statuses.astype(np.int32, copy=False)

    # -- agents of several sizes (0.2) -------------------------------------------

    def enable_agent_size(self, size):
        """Lets find_path serve square agents of side @size (1..MAX_AGENT_SIZE).

        Builds that size's view now (preprocessed when the map is); later
        updates, preprocess, options and copies carry it along.
        """
        size = _int32(size, "agent size")
        with self._writing() as h:
            _check(self._lib, self._lib.rsr_map_enable_agent_size(h, size))
        return self

    def disable_agent_size(self, size):
        """Frees the view of @size (not 1); a size not enabled is a no-op."""
        size = _int32(size, "agent size")
        with self._writing() as h:
            _check(self._lib, self._lib.rsr_map_disable_agent_size(h, size))
        return self

    def agent_size_enabled(self, size):
        size = _int32(size, "agent size")
        with self._reading() as h:
            return bool(self._lib.rsr_map_agent_size_enabled(h, size))

    def agent_fits(self, anchor, size):
        """True when a @size x @size agent with top-left cell @anchor is on the map and free."""
        x, y = _point(anchor, "anchor")
        size = _int32(size, "agent size")
        with self._reading() as h:
            return bool(self._lib.rsr_map_agent_fits(h, x, y, size))

    def begin_search(self, start, goal=None, algorithm=Algorithm.AUTO, agent_size=1, nearest=False,
                     max_expansions=0):
        """A time-sliced query (librsr 0.2): a Search to advance with step(n).

        Its answer is find_path's (for @agent_size, find_path(...,
        agent_size=...)'s with algorithm "auto"). The map may change between
        steps; the next step then raises MapChangedError. @nearest and
        @max_expansions as in find_path (librsr 0.3; the budget counts every
        step's expansions, and a step past it raises BudgetError), or
        begin_search(request) with a Request.
        """
        request = self._request(start, goal, algorithm, agent_size, nearest, max_expansions,
                                "begin_search")
        if request is not None:
            return Search(self, request)
        sx, sy = _point(start, "start")
        gx, gy = _point(goal, "goal")
        alg = _algorithm(algorithm)
        size = _int32(agent_size, "agent_size")
        return Search(self, (sx, sy, gx, gy, alg), size)

    def find_paths(self, queries, threads=0, points=False, agent_size=1):
        """Answers many queries at once over @threads C threads (0: one per core).

        @queries: (start, goal) pairs or (sx, sy, gx, gy) tuples. Returns one
        Path per query, failures included as empty Paths with `.error` set;
        with points=False (cheaper) the Paths hold only cost and counters.
        @agent_size: as in find_path (anchors; enable_agent_size first); a
        size not enabled raises InvalidArgumentError for the whole batch.
        A query may also be a Request (librsr 0.3): the batch then answers
        each query as find_path(request) would, the others with @agent_size
        and algorithm "auto", a failed request (BudgetError too) as an empty
        Path with `.error`; `.partial` is read with points=True. Requests
        whose size fields differ raise InvalidArgumentError for the batch.
        """
        queries = list(queries)
        size = _int32(agent_size, "agent_size")
        requests = any(isinstance(q, Request) for q in queries)
        if requests:
            qs = [q if isinstance(q, Request) else self._query_request(q, size) for q in queries]
        else:
            qs = [self._query(q) for q in queries]
        threads = _integer(threads, "threads")
        if not 0 <= threads <= _UINT_MAX:
            raise InvalidArgumentError("threads must be between 0 and %d" % _UINT_MAX)
        n = len(qs)
        qarr = (Request if requests else _lib.Query) * n
        qarr = qarr(*qs)
        statuses = (ctypes.c_int * n)()
        costs = (ctypes.c_double * n)()
        with self._reading() as h:
            paths = self._batch_paths(n) if points else None
            try:
                if requests:
                    st = self._lib.rsr_find_paths_request(h, qarr, n, paths, costs, statuses, threads)
                elif size == 1:
                    st = self._lib.rsr_find_paths(h, qarr, n, paths, costs, statuses, threads)
                else:
                    st = self._lib.rsr_find_paths_sized(h, qarr, n, size, paths, costs, statuses,
                                                        threads)
                _check(self._lib, st)
                return [self._batch_result(paths, i, costs, statuses) for i in range(n)]
            finally:
                for p in paths or ():
                    self._lib.rsr_path_destroy(p)

    @staticmethod
    def _query(q):
        try:
            items = tuple(q)
        except TypeError:
            raise TypeError("a query must be (start, goal) or (sx, sy, gx, gy), not %r"
                            % (q,)) from None
        if len(items) == 2:
            items = _point(items[0], "start") + _point(items[1], "goal")
        elif len(items) != 4:
            raise TypeError("a query must be (start, goal) or (sx, sy, gx, gy), not %r" % (q,))
        return _lib.Query(*(_coord(v, "query coordinate") for v in items))

    def _query_request(self, q, agent_size):
        q = self._query(q)
        return Request((q.sx, q.sy), (q.gx, q.gy), agent_size=agent_size)

    def _batch_paths(self, n):
        paths = (ctypes.c_void_p * n)()
        try:
            out = ctypes.c_void_p()
            for i in range(n):
                _check(self._lib, self._lib.rsr_path_create(ctypes.byref(out)))
                paths[i] = out.value
        except BaseException:
            for p in paths:
                self._lib.rsr_path_destroy(p)
            raise
        return paths

    def _batch_result(self, paths, i, costs, statuses):
        st = statuses[i]
        if st != _errors.OK:
            detail = self._lib.rsr_status_string(st).decode("utf-8", "replace")
            return Path(cost=None, error=error_for(st, "query %d: %s" % (i, detail)))
        if paths is not None:
            return _read_path(self._lib, paths[i])
        return Path(cost=costs[i])


class Search:
    """A time-sliced query on a Map (Map.begin_search); owns its own rsr_path.

    step(max_expansions, max_ns=None) returns None while the search needs
    more steps and the Path when it is done (with @max_ns, a step also stops
    after about that many nanoseconds, the clock read every 32 expansions);
    it raises NoPathError, MapChangedError (the map changed since the
    search began), BudgetError (a request's max_expansions spent) and the
    errors of find_path. cancel() drops it; `done`
    says whether it ended; `nodes_expanded` counts so far; `memory_bytes`
    is what its rsr_path holds.
    """

    def __init__(self, map_, query, agent_size=1):
        self._map = map_
        self._lib = map_._lib
        out = ctypes.c_void_p()
        _check(self._lib, self._lib.rsr_path_create(ctypes.byref(out)))
        self._handle = out.value
        self.done = False
        self.path = None
        with map_._reading() as h:
            if isinstance(query, Request):  # librsr 0.3
                st = self._lib.rsr_find_path_begin_request(h, ctypes.byref(query), self._handle)
            elif agent_size == 1:
                st = self._lib.rsr_find_path_begin(h, *query, self._handle)
            else:
                sx, sy, gx, gy, alg = query
                st = self._lib.rsr_find_path_begin_sized(h, sx, sy, gx, gy, agent_size, alg,
                                                         self._handle)
            self._finish(h, st)

    def _finish(self, h, st):
        if st == _errors.IN_PROGRESS:
            return None
        self.done = True
        _check(self._lib, st)
        self.path = _read_path(self._lib, self._handle)
        return self.path

    def step(self, max_expansions=100, max_ns=None):
        if self.done:
            return self.path
        n = _integer(max_expansions, "max_expansions")
        if not 0 < n < (1 << 64):
            raise InvalidArgumentError("max_expansions must be positive")
        if max_ns is not None:
            max_ns = _integer(max_ns, "max_ns")
            if not 0 <= max_ns < (1 << 64):
                raise InvalidArgumentError("max_ns must be between 0 and 2**64 - 1")
        with self._map._reading() as h:
            try:
                if max_ns is None:
                    st = self._lib.rsr_find_path_step(h, self._handle, n)
                else:
                    st = self._lib.rsr_find_path_step_timed(h, self._handle, n, max_ns)
                return self._finish(h, st)
            except RsrError:
                self.done = True
                raise

    def run(self, max_expansions=100, max_ns=None):
        """Steps until done; returns the Path."""
        while True:
            p = self.step(max_expansions, max_ns)
            if p is not None:
                return p

    @property
    def nodes_expanded(self):
        return self._lib.rsr_path_nodes_expanded(self._handle)

    @property
    def memory_bytes(self):
        """Bytes the search's own rsr_path holds: its result and the search
        records and open lists it keeps (rsr_path_memory_bytes)."""
        return self._lib.rsr_path_memory_bytes(self._handle)

    def cancel(self):
        self._lib.rsr_find_path_cancel(self._handle)
        self.done = True

    def __del__(self):
        handle, self._handle = getattr(self, "_handle", None), None
        if handle:
            self._lib.rsr_path_destroy(handle)
