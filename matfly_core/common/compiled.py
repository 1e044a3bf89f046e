"""A module of numba-compiled loops, loaded once per process in a background thread.

Importing numba and loading compiled functions from its cache takes about a second; a flight's
first frame should not wait for it (the command line's first-frame budget is 1.5 s). So the
first request starts the loading and returns None, and the caller runs its plain Python or
numpy path meanwhile. The compiled and the plain paths must compute the same bits (each
module's tests check that), so a result never depends on when the switch came.

Loading imports the module and calls its ``warm_up()``, so the first real call does not pay
numba's first-call cost either.

Where the loops were built ahead of time (:mod:`matfly_core.common.ahead_of_time`: an extension
module of the same functions, which imports in milliseconds without numba), ``get()`` gives that
module at once and no thread is started.
"""
from __future__ import annotations

import importlib
import os
import sys
import threading
from types import ModuleType
from typing import Callable, Optional

__all__ = ["BackgroundModule"]


class BackgroundModule:
    """``get()``: the module ``name`` once loaded, None before (or when it cannot be loaded).
    ``ahead_of_time``: gives the same functions built ahead of time, or None (tried once, in
    the caller's thread, before any loading starts)."""

    def __init__(self, name: str, ahead_of_time: Optional[Callable[[], Optional[ModuleType]]] = None) -> None:
        self.name = name
        self.ahead_of_time = ahead_of_time
        self._restart()
        if hasattr(os, "register_at_fork"):   # a forked child has no loading thread: it starts its own
            os.register_at_fork(after_in_child=self._after_fork)

    def _restart(self) -> None:
        self._lock = threading.Lock()
        self._done = threading.Event()
        self._thread: threading.Thread | None = None
        self._module: ModuleType | None = None
        self._error: Exception | None = None

    def _after_fork(self) -> None:
        """In a child forked while the parent was loading: start again (without the parent's
        half-imported module; a half-imported numba makes the child keep its plain path)."""
        if not self._done.is_set():
            mod = sys.modules.get(self.name)
            if mod is not None and not hasattr(mod, "warm_up"):
                del sys.modules[self.name]
            self._restart()

    def _load(self) -> None:
        try:
            module = importlib.import_module(self.name)
            module.warm_up()
            self._module = module
        except Exception as e:          # no numba, or numba could not compile: the plain path goes on
            self._error = e
        finally:
            self._done.set()

    def get(self, wait: bool = False, required: bool = False) -> ModuleType | None:
        """The module when loaded; None while loading (``wait`` false) or when it could not be
        loaded. ``wait``: block until loaded; ``required``: raise ImportError when it could not be."""
        if not self._done.is_set():
            with self._lock:
                if self._thread is None and self.ahead_of_time is not None and not self._done.is_set():
                    built = self.ahead_of_time()
                    if built is not None:
                        self._module = built
                        self._done.set()
                        return built
                if self._thread is None and not self._done.is_set():
                    self._thread = threading.Thread(target=self._load, name=f"load {self.name}", daemon=True)
                    self._thread.start()
            if not wait:
                return None
            self._done.wait()
        if self._error is not None and required:
            raise ImportError(f"{self.name} needs numba ({self._error}); pip install -r environment.txt") from self._error
        return self._module
