"""Helpers shared by the ``deck`` subcommands: exit codes, errors, optional imports."""

from __future__ import annotations

import enum
import importlib
from types import ModuleType


class Exit(enum.IntEnum):
    """Exit codes, the same as ``deckbench``'s."""

    OK = 0
    USAGE = 1  #: bad command line or parameter value
    INPUT = 2  #: no usable input (missing or unreadable file, nothing scored, ...)
    OUTPUT = 3  #: an output file or folder could not be written
    THRESHOLD = 4  #: a requested quality threshold was not met


class CliError(Exception):
    """An error a command reports as ``deck CMD: message`` with its exit code."""

    def __init__(self, message: str, code: Exit = Exit.USAGE):
        super().__init__(message)
        self.code = code


def require(module: str, extra: str) -> ModuleType:
    """Imports an optional dependency, or raises a CliError saying how to install it.

    ``extra`` is the name of the package's optional-dependency group that provides it
    (``pip install 'deck[extra]'``).
    """
    try:
        return importlib.import_module(module)
    except ImportError as e:
        raise CliError(
            f"this command needs the Python package '{module.split('.')[0]}', which is not "
            f"installed ({e}); install it with: pip install 'deck[{extra}]' "
            f"(or pip install {module.split('.')[0]})",
            Exit.USAGE,
        ) from None
