"""``matfly_core.teaching.exercises.check``: passes what matches, and a failure says what it
expected and what it got (the message is compared with the values given, literally)."""
from __future__ import annotations

import numpy as np
import pytest

from matfly_core.teaching.exercises import ExerciseFailure, check, check_range


def failure(*args, **kw) -> str:
    with pytest.raises(ExerciseFailure) as info:
        check(*args, **kw)
    assert isinstance(info.value, AssertionError)
    return str(info.value)


def test_numbers_pass_within_round_off_or_the_tolerance(capsys):
    check("f (px)", 362.1320343559642, 362.13203435596427)
    check("v (m/s)", 20.05, 20.0, tol=0.1)
    check("t (s)", 103.0, 100.0, rtol=0.05)
    check("n", np.int64(3), 3)
    assert "ok  f (px) = 362.132" in capsys.readouterr().out


def test_a_wrong_number_names_expected_got_and_tolerance():
    msg = failure("f (px)", 300.0, 362.132, tol=0.5)
    assert msg.startswith("f (px): expected 362.132 +- 0.5, got 300")
    assert "off by -62.1" in msg
    assert "expected 2, got 2.1" in failure("x", 2.1, 2)          # exact without a tolerance
    assert "+- 5 %" in failure("t (s)", 110.0, 100.0, rtol=0.05)


def test_missing_nan_and_wrong_types_fail_clearly():
    assert "got None (nothing assigned?)" in failure("v_ch", None, 19.8)
    assert "got nan" in failure("v_ch", float("nan"), 19.8, tol=1.0)
    assert "expected a number near 19.8, got 'fast'" in failure("v_ch", "fast", 19.8)
    assert "expected the boolean True, got 1" in failure("passes", 1, True)


def test_booleans_and_strings_compare_exactly():
    check("passes", np.bool_(True), True)
    check("mode", "ratio", "ratio")
    assert "expected True, got False" in failure("passes", False, True)
    assert "expected 'ratio', got 'box'" in failure("mode", "box", "ratio")


def test_arrays_with_tolerance_shape_and_first_difference():
    check("acc (m/s^2)", np.array([1.4, 1e-12, 0.0]), [1.4, 0.0, 0.0], tol=1e-9)
    msg = failure("acc (m/s^2)", np.array([1.4, 0.2, 0.0]), np.array([1.4, 0.0, 0.0]), tol=1e-9)
    assert "1 of 3 values differ" in msg and "first at index (1,): expected 0, got 0.2" in msg
    assert "expected shape (3,), got shape (2,)" in failure("acc", np.zeros(2), np.zeros(3))


def test_tuples_element_by_element():
    check("box (x, y, w, h)", (12, 40, 88, 51), (12, 40, 88, 51))
    msg = failure("box (x, y, w, h)", (12, 41, 88, 51), (12, 40, 88, 51))
    assert msg.startswith("box (x, y, w, h)") and "got" in msg
    assert "need 4 values" in failure("box", (1, 2, 3), ("a", "b", "c", "d"))
    check("pair", ("a", 2.0), ("a", 2.0 + 1e-12))


def test_range_and_bad_tolerances():
    check_range("a_y (m/s^2)", 6.5, 3.4, 6.9)
    with pytest.raises(ExerciseFailure, match=r"expected a value in \(3.4, 6.9\), got 7.2"):
        check_range("a_y (m/s^2)", 7.2, 3.4, 6.9)
    with pytest.raises(ExerciseFailure, match="inf"):
        check_range("ratio", 0.2, 0.35, None)
    with pytest.raises(ValueError, match="tolerance must be finite and >= 0, got -1"):
        check("x", 1.0, 1.0, tol=-1)
