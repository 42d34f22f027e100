# SPDX-License-Identifier: MIT
"""librsr from Python: optimal grid pathfinding with Rectangular Symmetry Reduction.

    import librsr
    with librsr.Map.from_file("data/maps/arena2.map") as m:
        m.preprocess()
        path = m.find_path((4, 4), (200, 150))
        print(path.cost, path[:3])

The C library is the one at the path in the RSR_LIBRARY environment
variable, else the one a wheel (pip install) put inside this package, else
librsr.so.1 by soname, or where load_library(path) says. It is loaded on
first use, so importing this package never fails for lack of it.
"""
from ._errors import (
    BlockedError, BudgetError, ClosedError, InternalError, InvalidArgumentError, LibraryNotFoundError,
    MapChangedError, NoPathError, NotPreprocessedError, OutOfBoundsError, OutOfMemoryError, ParseError,
    RsrError, RsrIOError,
)
from ._lib import load_library
from ._map import Algorithm, Map, Option, Path, Request, Search, Stat

# The largest agent side Map.enable_agent_size takes (RSR_MAX_AGENT_SIZE).
MAX_AGENT_SIZE = 8

__all__ = [
    "Algorithm", "BlockedError", "BudgetError", "ClosedError", "InternalError", "InvalidArgumentError",
    "LibraryNotFoundError", "MAX_AGENT_SIZE", "Map", "MapChangedError", "NoPathError",
    "NotPreprocessedError", "Option",
    "OutOfBoundsError", "OutOfMemoryError", "ParseError", "Path", "Request", "RsrError",
    "RsrIOError",
    "Search", "Stat", "load_library", "status_string", "version", "version_number",
]


def version():
    """The loaded library's version, "MAJOR.MINOR.PATCH"."""
    from ._lib import lib
    return lib().rsr_version().decode("ascii")


def version_number():
    """The loaded library's RSR_VERSION_NUMBER (major * 10000 + minor * 100 + patch)."""
    from ._lib import lib
    return lib().rsr_version_number()


def status_string(status):
    """rsr_status_string(status): a short English description of a status number."""
    from ._lib import lib
    from ._map import _int32
    return lib().rsr_status_string(_int32(status, "status")).decode("utf-8", "replace")
