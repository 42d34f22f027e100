# SPDX-License-Identifier: MIT
"""Exceptions: one class per rsr_status, all deriving from RsrError.

Each also derives from the built-in exception a Python user would catch for
that kind of failure (IndexError for coordinates outside the map, OSError
for unreadable files, ...), so `except IndexError` works as expected.
"""

OK = 0
ERR_INVALID_ARGUMENT = -1
ERR_OUT_OF_MEMORY = -2
ERR_OUT_OF_BOUNDS = -3
ERR_BLOCKED = -4
ERR_NO_PATH = -5
ERR_PARSE = -6
ERR_IO = -7
ERR_NOT_PREPROCESSED = -8
ERR_INTERNAL = -9
IN_PROGRESS = 1  # not an error: a time-sliced search needs more steps
ERR_MAP_CHANGED = -10
ERR_BUDGET = -11


class RsrError(Exception):
    """A librsr call failed.

    `status` is the rsr_status number (None when the failure happened before
    reaching the library), `message` the detail rsr_last_error() gave.
    """
    status = None

    def __init__(self, message):
        super().__init__(message)
        self.message = message


class LibraryNotFoundError(RsrError, ImportError):
    """librsr.so.1 could not be loaded (or is not librsr)."""


class InvalidArgumentError(RsrError, ValueError):
    status = ERR_INVALID_ARGUMENT


class ClosedError(InvalidArgumentError):
    """An operation on a map that was closed."""


class OutOfMemoryError(RsrError, MemoryError):
    status = ERR_OUT_OF_MEMORY


class OutOfBoundsError(RsrError, IndexError):
    status = ERR_OUT_OF_BOUNDS


class BlockedError(RsrError, ValueError):
    status = ERR_BLOCKED


class NoPathError(RsrError):
    status = ERR_NO_PATH


class ParseError(RsrError, ValueError):
    status = ERR_PARSE


class RsrIOError(RsrError, OSError):
    """A file could not be read (RSR_ERR_IO)."""
    status = ERR_IO


class NotPreprocessedError(RsrError):
    status = ERR_NOT_PREPROCESSED


class InternalError(RsrError):
    status = ERR_INTERNAL


class MapChangedError(RsrError):
    """The map changed between the steps of a time-sliced search (it is cancelled)."""
    status = ERR_MAP_CHANGED


class BudgetError(RsrError):
    """The search spent its request's max_expansions without an answer (RSR_ERR_BUDGET)."""
    status = ERR_BUDGET


_BY_STATUS = {cls.status: cls for cls in (
    InvalidArgumentError, OutOfMemoryError, OutOfBoundsError, BlockedError, NoPathError,
    ParseError, RsrIOError, NotPreprocessedError, InternalError, MapChangedError, BudgetError)}


def error_for(status, message):
    """The exception instance for a failed status (RsrError for unknown ones)."""
    # The status goes in after construction: OSError's constructor would
    # read a second positional argument as a strerror.
    err = _BY_STATUS.get(status, RsrError)(message)
    err.status = status
    return err
