# SPDX-License-Identifier: MIT
"""Finding librsr and declaring its C signatures for ctypes.

Every function of include/rsr.h is declared here with its argtypes and
restype: without them ctypes would pass Python ints as C int and truncate
pointers and 64-bit results.
"""
import ctypes
import os
import threading

from ._errors import LibraryNotFoundError

SONAME = "librsr.so.1"
ENV_VAR = "RSR_LIBRARY"


class Point(ctypes.Structure):
    """rsr_point: frozen layout, two int32."""
    _fields_ = [("x", ctypes.c_int32), ("y", ctypes.c_int32)]


class Query(ctypes.Structure):
    """rsr_query: frozen layout, four int32."""
    _fields_ = [("sx", ctypes.c_int32), ("sy", ctypes.c_int32),
                ("gx", ctypes.c_int32), ("gy", ctypes.c_int32)]


class Request(ctypes.Structure):
    """rsr_request (librsr 0.3): one query for one-shot, sliced and batch
    calls. It grows at its end in later releases; `size` says how much of
    it the caller knows (ctypes.sizeof(Request), set by librsr.Request)."""
    _fields_ = [("size", ctypes.c_uint32), ("flags", ctypes.c_uint32),
                ("sx", ctypes.c_int32), ("sy", ctypes.c_int32),
                ("gx", ctypes.c_int32), ("gy", ctypes.c_int32),
                ("algorithm", ctypes.c_int32), ("agent_size", ctypes.c_int32),
                ("max_expansions", ctypes.c_uint64)]


REQUEST_NEAREST = 1  # rsr_request_flag RSR_REQUEST_NEAREST

_status = ctypes.c_int  # C enums are int-sized on every ABI librsr targets.
_i32 = ctypes.c_int32
_p = ctypes.c_void_p  # opaque rsr_map * and rsr_path *
_pp = ctypes.POINTER(ctypes.c_void_p)
_i32p = ctypes.POINTER(ctypes.c_int32)
_u8p = ctypes.POINTER(ctypes.c_uint8)

# name: (restype, argtypes), in the order of include/rsr.h.
SIGNATURES = {
    "rsr_status_string": (ctypes.c_char_p, [_status]),
    "rsr_last_error": (ctypes.c_char_p, []),
    "rsr_version": (ctypes.c_char_p, []),
    "rsr_version_number": (ctypes.c_uint32, []),
    "rsr_map_create": (_status, [_i32, _i32, _u8p, ctypes.c_int, _pp]),
    "rsr_map_load": (_status, [ctypes.c_char_p, ctypes.c_int, _pp]),
    "rsr_map_parse": (_status, [ctypes.c_char_p, ctypes.c_size_t, ctypes.c_int, _pp]),
    "rsr_map_copy": (_status, [_p, _pp]),
    "rsr_map_destroy": (None, [_p]),
    "rsr_map_width": (_i32, [_p]),
    "rsr_map_height": (_i32, [_p]),
    "rsr_map_neighborhood": (ctypes.c_int, [_p]),
    "rsr_map_is_blocked": (ctypes.c_int, [_p, _i32, _i32]),
    "rsr_preprocess": (_status, [_p]),
    "rsr_map_is_preprocessed": (ctypes.c_int, [_p]),
    "rsr_map_set_option": (_status, [_p, ctypes.c_int, ctypes.c_int]),
    "rsr_map_get_option": (_status, [_p, ctypes.c_int, ctypes.POINTER(ctypes.c_int)]),
    "rsr_map_get_stat": (_status, [_p, ctypes.c_int, ctypes.POINTER(ctypes.c_uint64)]),
    "rsr_map_rectangle_at": (_i32, [_p, _i32, _i32]),
    "rsr_map_rectangle": (_status, [_p, _i32, _i32p, _i32p, _i32p, _i32p]),
    "rsr_map_is_retained": (ctypes.c_int, [_p, _i32, _i32]),
    "rsr_update_cell": (_status, [_p, _i32, _i32, ctypes.c_int]),
    "rsr_map_maintain": (_status, [_p, ctypes.c_uint64]),
    "rsr_update_region": (_status, [_p, _i32, _i32, _i32, _i32, _u8p]),
    "rsr_path_create": (_status, [_pp]),
    "rsr_path_destroy": (None, [_p]),
    "rsr_find_path": (_status, [_p, _i32, _i32, _i32, _i32, _p]),
    "rsr_find_path_with": (_status, [_p, _i32, _i32, _i32, _i32, ctypes.c_int, _p]),
    "rsr_path_size": (ctypes.c_size_t, [_p]),
    "rsr_path_points": (ctypes.POINTER(Point), [_p]),
    "rsr_path_cost": (ctypes.c_double, [_p]),
    "rsr_path_nodes_expanded": (ctypes.c_uint64, [_p]),
    "rsr_path_nodes_generated": (ctypes.c_uint64, [_p]),
    "rsr_path_memory_bytes": (ctypes.c_size_t, [_p]),
    "rsr_find_paths": (_status, [_p, ctypes.POINTER(Query), ctypes.c_size_t, _pp,
                                 ctypes.POINTER(ctypes.c_double),
                                 ctypes.POINTER(ctypes.c_int), ctypes.c_uint]),
    # agents of several sizes (0.2)
    "rsr_map_enable_agent_size": (_status, [_p, ctypes.c_int]),
    "rsr_map_disable_agent_size": (_status, [_p, ctypes.c_int]),
    "rsr_map_agent_size_enabled": (ctypes.c_int, [_p, ctypes.c_int]),
    "rsr_map_agent_fits": (ctypes.c_int, [_p, _i32, _i32, ctypes.c_int]),
    "rsr_find_path_sized": (_status, [_p, _i32, _i32, _i32, _i32, ctypes.c_int, _p]),
    # connected components, waypoints and smoothing, time-sliced queries (0.2)
    "rsr_map_component": (ctypes.c_uint32, [_p, _i32, _i32]),
    "rsr_map_connected": (ctypes.c_int, [_p, _i32, _i32, _i32, _i32]),
    "rsr_find_path_begin": (_status, [_p, _i32, _i32, _i32, _i32, ctypes.c_int, _p]),
    "rsr_find_path_step": (_status, [_p, _p, ctypes.c_uint64]),
    "rsr_find_path_cancel": (None, [_p]),
    "rsr_path_waypoints": (ctypes.c_size_t, [_p, ctypes.POINTER(Point), ctypes.c_size_t]),
    "rsr_path_smoothed": (ctypes.c_size_t, [_p, _p, ctypes.POINTER(Point), ctypes.c_size_t,
                                            ctypes.POINTER(ctypes.c_double)]),
    # nearest reachable goal, step deadlines, sized slicing and batches (0.2)
    "rsr_find_path_nearest": (_status, [_p, _i32, _i32, _i32, _i32, ctypes.c_int, _p,
                                        ctypes.POINTER(ctypes.c_int)]),
    "rsr_find_path_step_timed": (_status, [_p, _p, ctypes.c_uint64, ctypes.c_uint64]),
    "rsr_find_path_begin_sized": (_status, [_p, _i32, _i32, _i32, _i32, ctypes.c_int,
                                            ctypes.c_int, _p]),
    "rsr_find_paths_sized": (_status, [_p, ctypes.POINTER(Query), ctypes.c_size_t, ctypes.c_int,
                                       _pp, ctypes.POINTER(ctypes.c_double),
                                       ctypes.POINTER(ctypes.c_int), ctypes.c_uint]),
    # the general query (0.3)
    "rsr_find_path_request": (_status, [_p, ctypes.POINTER(Request), _p]),
    "rsr_path_partial": (ctypes.c_int, [_p]),
    "rsr_find_paths_request": (_status, [_p, ctypes.POINTER(Request), ctypes.c_size_t, _pp,
                                         ctypes.POINTER(ctypes.c_double),
                                         ctypes.POINTER(ctypes.c_int), ctypes.c_uint]),
    "rsr_find_path_begin_request": (_status, [_p, ctypes.POINTER(Request), _p]),
}

_lock = threading.Lock()
_lib = None


def _declare(cdll):
    for name, (restype, argtypes) in SIGNATURES.items():
        try:
            fn = getattr(cdll, name)
        except AttributeError as e:
            raise LibraryNotFoundError(
                "%s has no symbol %s: not a compatible librsr" % (cdll._name, name)) from e
        fn.restype = restype
        fn.argtypes = argtypes
    return cdll


def _bundled():
    """The shared library inside the package (a wheel built from pyproject.toml), or None."""
    here = os.path.dirname(os.path.abspath(__file__))
    for name in (SONAME, SONAME + ".0.0"):
        candidate = os.path.join(here, name)
        if os.path.isfile(candidate):
            return candidate
    return None


def load_library(path=None):
    """Loads librsr and makes it the library every later call uses.

    Looks at @path, else the RSR_LIBRARY environment variable, else the
    library a wheel (pip install) put beside this file, else the soname
    librsr.so.1 through the dynamic loader's usual search. Raises
    LibraryNotFoundError when that file cannot be loaded or is not librsr.
    Maps created with an earlier library keep using it.
    """
    global _lib
    where = path if path is not None else os.environ.get(ENV_VAR) or _bundled() or SONAME
    where = os.fspath(where)
    try:
        cdll = ctypes.CDLL(where)
    except OSError as e:
        hint = "" if path is not None or os.environ.get(ENV_VAR) else (
            " (install librsr, or set %s to the path of librsr.so.1)" % ENV_VAR)
        raise LibraryNotFoundError("cannot load %s: %s%s" % (where, e, hint)) from e
    with _lock:
        _lib = _declare(cdll)
        return _lib


def lib():
    """The loaded library, loading it on first use."""
    if _lib is not None:
        return _lib
    return load_library()
