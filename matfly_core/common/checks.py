"""One check for a number that must lie in a range (the settings, the parameters).

:func:`check_number` says in one line which value is bad and what is allowed, the way every
bad input of the library is reported (a ValueError; the command line turns it into exit 2).
"""
from __future__ import annotations

import math
from numbers import Integral, Real

__all__ = ["check_number"]


def check_number(name: str, value: object, lo: float = -math.inf, hi: float = math.inf,
                 lo_open: bool = False, hi_open: bool = False, integer: bool = False) -> float:
    """``value`` as a float (an int for ``integer=True``) if it is a finite real number
    (not a bool) in the range from ``lo`` to ``hi`` (ends included unless ``lo_open`` /
    ``hi_open``); otherwise ValueError naming ``name``, the value and the range."""
    kind = Integral if integer else Real
    bad = isinstance(value, bool) or not isinstance(value, kind) or not math.isfinite(value)
    if not bad:
        bad = value < lo or value > hi or (lo_open and value == lo) or (hi_open and value == hi)
    if bad:
        raise ValueError(f"{name} must be {'an integer' if integer else 'a finite number'} in "
                         f"{_interval(lo, hi, lo_open, hi_open)}, got {value!r}")
    return int(value) if integer else float(value)


def _interval(lo: float, hi: float, lo_open: bool, hi_open: bool) -> str:
    left = "(-inf" if lo == -math.inf else f"{'(' if lo_open else '['}{lo:g}"
    right = "inf)" if hi == math.inf else f"{hi:g}{')' if hi_open else ']'}"
    return f"{left}, {right}"
