"""The chapters' exercise checks: a failing check says what it expected and what it got.

An exercise in a chapter is two cells in nbgrader's format: an *answer cell* whose answer
sits between ``### BEGIN SOLUTION`` and ``### END SOLUTION`` (the student edition replaces
it), and a locked *check cell* worth some points that calls :func:`check` (and, where a
visible check would give the answer away, more checks between ``### BEGIN HIDDEN TESTS``
and ``### END HIDDEN TESTS``, which the student edition removes).

:func:`check` raises :class:`ExerciseFailure` (an ``AssertionError``) whose one-line
message names the quantity, the expected value, the tolerance and the value got, so a
grader's table can show it as is.
"""
from __future__ import annotations

import math
from numbers import Integral, Real
from typing import Any

import numpy as np

__all__ = ["ExerciseFailure", "check", "check_range", "describe"]

#: relative tolerance used for floats when no ``tol`` is given (round-off only)
DEFAULT_RTOL = 1e-9
#: absolute tolerance used beside it (round-off of values near zero)
DEFAULT_ATOL = 1e-12


class ExerciseFailure(AssertionError):
    """An exercise check that did not pass; ``str(exc)`` is the one-line verdict."""


def describe(value: Any, digits: int = 6) -> str:
    """A short readable form of ``value`` for a verdict (numbers to ``digits`` significant
    digits, arrays with their shape, long arrays abridged)."""
    if value is None:
        return "None (nothing assigned?)"
    if isinstance(value, (bool, np.bool_)):
        return str(bool(value))
    if isinstance(value, (Integral, np.integer)):
        return str(int(value))
    if isinstance(value, (Real, np.floating)):
        return f"{float(value):.{digits}g}"
    if isinstance(value, str):
        return repr(value)
    if isinstance(value, tuple):
        inner = ", ".join(describe(v, digits) for v in value)
        return f"({inner}{',' if len(value) == 1 else ''})"
    if isinstance(value, np.ndarray):
        if value.dtype.kind in "fc":
            text = np.array2string(value, precision=digits, threshold=12, separator=", ")
        else:
            text = np.array2string(value, threshold=12, separator=", ")
        return f"array{list(value.shape)} {' '.join(text.split())}"
    if isinstance(value, list):
        return "[" + ", ".join(describe(v, digits) for v in value[:12]) + (", ..." if len(value) > 12 else "") + "]"
    return repr(value)


def _fail(name: str, message: str, hint: str | None) -> None:
    text = f"{name}: {message}"
    if hint:
        text += f" ({hint})"
    raise ExerciseFailure(text)


def _is_number(x: Any) -> bool:
    return isinstance(x, (Real, np.integer, np.floating)) and not isinstance(x, (bool, np.bool_))


def _tol_text(tol: float | None, rtol: float | None) -> str:
    if tol is None and rtol is None:
        return ""
    parts = []
    if tol is not None:
        parts.append(f"+- {describe(tol, 3)}")
    if rtol is not None:
        parts.append(f"+- {describe(100 * rtol, 3)} %")
    return " " + " and ".join(parts)


def _numbers_close(got: float, expected: float, tol: float | None, rtol: float | None) -> bool:
    if tol is None and rtol is None:
        return math.isclose(got, expected, rel_tol=DEFAULT_RTOL, abs_tol=DEFAULT_ATOL)
    return abs(got - expected) <= (tol or 0.0) + (rtol or 0.0) * abs(expected)


def check(name: str, got: Any, expected: Any, tol: float | None = None, *,
          rtol: float | None = None, hint: str | None = None) -> None:
    """Pass silently-ish (one "ok" line) if ``got`` matches ``expected``, else raise
    :class:`ExerciseFailure` saying what was expected and what was got.

    name: what is checked, with its unit ("f (px)", "rotor speeds (rad/s)").
    got, expected: numbers (within ``tol`` absolute and/or ``rtol`` relative; without
        either, equal to round-off: relative 1e-9), arrays and array-likes (same shape,
        every element within the tolerance), tuples and lists (same length, element by
        element), strings and booleans (equal).
    hint: a short pointer added to the failure message.
    """
    if tol is not None and not (np.isfinite(tol) and tol >= 0):
        raise ValueError(f"check tolerance must be finite and >= 0, got {tol!r}")
    if rtol is not None and not (np.isfinite(rtol) and rtol >= 0):
        raise ValueError(f"check relative tolerance must be finite and >= 0, got {rtol!r}")
    _compare(name, got, expected, tol, rtol, hint)
    print(f"ok  {name} = {describe(got)}")


def _compare(name: str, got: Any, expected: Any, tol: float | None, rtol: float | None,
             hint: str | None) -> None:
    want = f"expected {describe(expected)}{_tol_text(tol, rtol)}, got {describe(got)}"
    if got is None and expected is not None:
        _fail(name, want, hint)
    if isinstance(expected, (bool, np.bool_)):
        if not isinstance(got, (bool, np.bool_)):
            _fail(name, f"expected the boolean {bool(expected)}, got {describe(got)} of type {type(got).__name__}", hint)
        if bool(got) != bool(expected):
            _fail(name, want, hint)
        return
    if isinstance(expected, str):
        if got != expected:
            _fail(name, want, hint)
        return
    if _is_number(expected):
        if isinstance(got, np.ndarray) and got.size == 1:
            got = got.reshape(-1)[0]
        if not _is_number(got):
            _fail(name, f"expected a number near {describe(expected)}, got {describe(got)} of type {type(got).__name__}", hint)
        g, e = float(got), float(expected)
        if not math.isfinite(g) or not _numbers_close(g, e, tol, rtol):
            _fail(name, want + (f" (off by {describe(g - e, 3)})" if math.isfinite(g) else ""), hint)
        return
    if isinstance(expected, (tuple, list)) and not _numeric_sequence(expected):
        if not isinstance(got, (tuple, list, np.ndarray)) or len(got) != len(expected):
            _fail(name, want + f" (need {len(expected)} values)", hint)
        for k, (g, e) in enumerate(zip(got, expected)):
            _compare(f"{name}[{k}]", g, e, tol, rtol, hint)
        return
    _compare_arrays(name, got, expected, tol, rtol, hint, want)


def _numeric_sequence(seq: Any) -> bool:
    try:
        arr = np.asarray(seq)
    except (ValueError, TypeError):
        return False
    return arr.dtype.kind in "biuf" and arr.dtype.kind != "O"


def _compare_arrays(name: str, got: Any, expected: Any, tol: float | None, rtol: float | None,
                    hint: str | None, want: str) -> None:
    e = np.asarray(expected)
    try:
        g = np.asarray(got)
    except (ValueError, TypeError):
        _fail(name, want, hint)
    if g.shape != e.shape:
        _fail(name, f"expected shape {e.shape}, got shape {g.shape}: {describe(got)}", hint)
    if e.dtype.kind == "b" or g.dtype.kind == "b":
        bad = g != e
    elif e.dtype.kind in "iuf":
        if g.dtype.kind not in "biuf":
            _fail(name, f"expected numbers, got {describe(got)}", hint)
        gf, ef = g.astype(float), e.astype(float)
        if tol is None and rtol is None:
            bad = ~np.isclose(gf, ef, rtol=DEFAULT_RTOL, atol=DEFAULT_ATOL)
        else:
            bad = ~(np.abs(gf - ef) <= (tol or 0.0) + (rtol or 0.0) * np.abs(ef))
        bad |= ~np.isfinite(gf)
    else:
        bad = g != e
    bad = np.asarray(bad)
    if bad.any():
        where = tuple(int(i) for i in np.argwhere(bad)[0])
        first = f"first at index {where}: expected {describe(e[where])}, got {describe(g[where])}" if where else ""
        _fail(name, f"{want}; {int(bad.sum())} of {bad.size} values differ" + (f", {first}" if first else ""), hint)


def check_range(name: str, got: Any, low: float | None, high: float | None, *,
                hint: str | None = None) -> None:
    """Pass (one "ok" line) if ``low < got < high`` (a bound of None is open), else raise
    :class:`ExerciseFailure` naming the interval and the value got."""
    interval = f"({'-inf' if low is None else describe(low)}, {'inf' if high is None else describe(high)})"
    if not _is_number(got) or not math.isfinite(float(got)):
        _fail(name, f"expected a finite number in {interval}, got {describe(got)}", hint)
    g = float(got)
    if (low is not None and not g > low) or (high is not None and not g < high):
        _fail(name, f"expected a value in {interval}, got {describe(got)}", hint)
    print(f"ok  {name} = {describe(got)} in {interval}")
