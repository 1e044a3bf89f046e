"""The library's child processes (the recordings' writers, the files drawn after a flight):
forked where the platform forks, spawned elsewhere, and never running the caller's script
again.

A forked child starts with every module the flight has already loaded (numpy, OpenCV, the
library: about a second of CPU per child saved on this 2-core machine, where the
children share the second core), and it is forked before the flight's queue threads start.
Where there is no ``fork`` (macOS' default is spawn, Windows has none), a child is spawned: a
fresh interpreter, which normally imports the parent's ``__main__`` first, running a script's
top-level code once more (a student's script that calls ``write_flight`` without the ``if
__name__ == "__main__":`` guard would start the flight again in every child, and
multiprocessing stops it with a RuntimeError); the children run functions of the library
only, so the main module is hidden from multiprocessing for the moment of the start.
"""
from __future__ import annotations

import multiprocessing
import sys
import threading
import types
from typing import Any, Callable

__all__ = ["start_child", "CONTEXT"]

#: the multiprocessing context of the library's children: fork on Linux, spawn elsewhere
CONTEXT = multiprocessing.get_context("fork" if sys.platform.startswith("linux") else "spawn")

_START = threading.Lock()


def start_child(target: Callable, args: tuple, name: str) -> Any:
    """Start ``target(*args)`` (a module-level function of the library; its arguments
    picklable) in a daemonic child process named ``name`` (:data:`CONTEXT`), without running
    the caller's ``__main__`` there. Returns the started process."""
    proc = CONTEXT.Process(target=target, args=args, name=name, daemon=True)
    with _START:
        main = sys.modules.get("__main__")
        if CONTEXT.get_start_method() != "fork":
            sys.modules["__main__"] = types.ModuleType("__main__")   # no __file__, no __spec__: nothing to re-run
        try:
            proc.start()
        finally:
            if main is not None:
                sys.modules["__main__"] = main
    return proc
