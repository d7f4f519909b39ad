"""The ``deck`` command (installed by ``pip install .``): the Python-side tools of deck.

Each subcommand lives in its own module of this package and is found at start-up: a module
``deck/cli/NAME.py`` that defines ``register(subparsers)`` adds the subcommand ``deck NAME``
(modules whose name starts with ``_`` are helpers). ``register`` adds an ``argparse`` parser
and sets ``func`` on it to a callable taking the parsed arguments and returning an exit code.

Optional dependencies (matplotlib, rosbags, ray, ...) are imported inside the command's
function, never at module level, so that ``deck --help`` and every other command work
without them; a missing one is reported with the ``pip install`` line that adds it
(:func:`deck.cli._common.require`).

Exit codes are those of ``deckbench`` (:class:`deck.cli._common.Exit`).
"""

from __future__ import annotations

import argparse
import importlib
import pkgutil
import sys
from typing import Optional, Sequence

from ._common import Exit, CliError


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="deck",
        description="deck: find, track and land on the deck of a moving vehicle "
        "(Python tools; see also the C++ deckbench).",
        epilog="Exit codes: 0 ok, 1 bad usage or parameter, 2 no usable input, "
        "3 an output could not be written, 4 a requested threshold was not met.",
    )
    from .. import __version__

    parser.add_argument("--version", action="version", version=f"deck {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for info in sorted(pkgutil.iter_modules(__path__), key=lambda m: m.name):
        if info.name.startswith("_"):
            continue
        module = importlib.import_module(f"{__name__}.{info.name}")
        module.register(sub)
    return parser


def main(argv: Optional[Sequence[str]] = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "func", None):
        parser.print_help(sys.stderr)
        return Exit.USAGE
    try:
        return int(args.func(args) or 0)
    except CliError as e:
        print(f"deck {args.command}: {e}", file=sys.stderr)
        return int(e.code)
    except KeyboardInterrupt:
        print(f"deck {args.command}: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":  # python -m deck.cli
    sys.exit(main())
