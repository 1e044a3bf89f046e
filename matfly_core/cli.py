"""``python -m matfly_core ...``: the command line of the book.

Each command's options are in :mod:`.commands` (light: ``--help`` imports no numpy,
OpenCV or Dask); its work lives in the module of its idea and is imported when it runs.

What a user sees when something is wrong (README, "When something is wrong"): bad input -
a bad option, value, file or output place - is one line ``error: ...`` naming it and what
is allowed, and exit code 2, with nothing written; argparse's own errors take the same
form (the usage is one ``--help`` away). A stop by the user (Ctrl-C, ``kill``) removes
the half-written output and exits 130 / 143. Anything else is a bug in the library: its
traceback, and exit code 1.
"""
from __future__ import annotations

import argparse
import signal
import sys

from .common.arguments import OneLineParser, int_at_least, int_list  # noqa: F401  (the command line's own types)


def build_parser() -> argparse.ArgumentParser:
    """The parser of every sub-command (:mod:`.commands`: no heavy module is imported)."""
    from .commands import register_all
    parser = OneLineParser(prog="python -m matfly_core",
                           description="matfly: a drone that finds, tracks and follows a car.")
    register_all(parser.add_subparsers(dest="command", metavar="COMMAND"))
    return parser


def _stop_on_sigterm(signum, frame) -> None:
    raise SystemExit(128 + signum)     # unwinds: every half-written output is removed


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:           # --help (0) or a one-line argparse error (2)
        return int(exc.code or 0) if not isinstance(exc.code, str) else 2
    if not getattr(args, "func", None):
        print(f"error: give a command (see {parser.prog} --help)", file=sys.stderr)
        return 2
    previous = None
    try:
        previous = signal.signal(signal.SIGTERM, _stop_on_sigterm)
    except ValueError:                  # not the main thread: leave signals as they are
        previous = None
    try:
        result = args.func(args)
    except ValueError as exc:  # bad input: one clear line, exit code 2
        print(f"error: {' '.join(str(exc).split())}", file=sys.stderr)
        return 2
    except OSError as exc:     # the machine said no mid-run (disk full, ...): one line too
        print(f"error: {exc}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print("interrupted: nothing half-written was left", file=sys.stderr)
        return 130
    finally:
        if previous is not None:
            signal.signal(signal.SIGTERM, previous)
    return int(result or 0)
