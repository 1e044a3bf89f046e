"""The drone's RK4 step (:mod:`.rk4_step`) compiled by numba: the same source, run compiled.

:func:`rk4_full` is :func:`.rk4_step.rk4_full` compiled, with its call to ``stage`` bound to
the compiled :func:`stage`. Numba follows Python's order of operations (no fast-math, no fused
multiply-add) and ``math.sin`` and ``math.cos`` are the C library's, as in CPython, so it
returns the same bits (``tests/test_drone.py`` compares both on random states and inputs). It
takes and returns plain floats: a call costs about 2 microseconds, the Python step about 8.5.
"""
from __future__ import annotations

import types

from numba import njit

from . import rk4_step

__all__ = ["stage", "rk4_full", "warm_up"]


def _compiled(fn, **names):
    """``fn`` compiled (cached beside :mod:`.rk4_step`), the global ``names`` it calls bound to
    the compiled ones."""
    scope = dict(fn.__globals__, **names)
    return njit(cache=True, nogil=True)(types.FunctionType(fn.__code__, scope, fn.__name__))


stage = _compiled(rk4_step.stage)
rk4_full = _compiled(rk4_step.rk4_full, stage=stage)


def warm_up() -> None:
    """Compile (or load from the cache) the step for plain floats."""
    rk4_full(*([0.0] * 12), 9.81, 9.81, *([0.0] * 8), 1e-3)


if __name__ == "__main__":          # `python -m matfly_core.vehicle.rk4_kernels`: compile into the cache
    from matfly_core.vehicle import rk4_kernels   # the library's module, not this __main__ copy
    rk4_kernels.warm_up()
