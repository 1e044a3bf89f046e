"""``python -m matfly_core ...``: the command line of the book.

Each command lives in the module of its idea; that module defines
``register_cli(subparsers)`` which adds its sub-command(s) and sets ``func``.
"""
from __future__ import annotations

import argparse
import importlib
import sys

#: modules that contribute sub-commands, in the order ``--help`` lists them
COMMAND_MODULES = [
    "matfly_core.demo",
    "matfly_core.dataset",
    "matfly_core.labelling",
    "matfly_core.detect.cli",
    "matfly_core.detect.views_eval",
    "matfly_core.flight_cli",
    "matfly_core.sweep.cli",
    "matfly_core.realdata.cli",
    "matfly_core.benchmarks",
    "matfly_core.teaching.cli",
]


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="python -m matfly_core",
                                     description="matfly: a drone that finds, tracks and follows a car.")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name in COMMAND_MODULES:
        try:
            module = importlib.import_module(name)
        except ModuleNotFoundError as exc:
            if exc.name is not None and name.startswith(exc.name):
                continue  # that chapter's module is not written yet
            raise
        module.register_cli(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "func", None):
        parser.print_help()
        return 2
    try:
        result = args.func(args)
    except ValueError as exc:  # bad input: one clear line, exit code 2
        print(f"error: {exc}", file=sys.stderr)
        return 2
    except OSError as exc:     # the machine said no mid-run (disk full, ...): one line too
        print(f"error: {exc}", file=sys.stderr)
        return 1
    return int(result or 0)
