"""Tests of matfly_core.common.checks: the one range check for numbers.

Independent reference: the interval written out by hand for each case, and the message
shape every bad input of the library uses (the name, what is allowed, the value).
"""
from __future__ import annotations

import math

import numpy as np
import pytest

from matfly_core.common.checks import check_number


def test_values_inside_come_back_as_numbers():
    assert check_number("x", 3, 0, 10) == 3.0 and isinstance(check_number("x", 3, 0, 10), float)
    assert check_number("x", np.float32(0.5), 0, 1) == 0.5
    assert check_number("n", np.int64(7), 0, integer=True) == 7 and isinstance(check_number("n", 7, integer=True), int)
    assert check_number("x", 0.0, 0.0) == 0.0                     # closed end
    assert check_number("x", 1e300) == 1e300                      # no range: any finite number


@pytest.mark.parametrize("value, lo, hi, lo_open, hi_open, integer, allowed", [
    (0.0, 0.0, math.inf, True, False, False, "(0, inf)"),
    (90.0, 0.0, 90.0, True, True, False, "(0, 90)"),
    (-0.1, 0.0, 1.0, False, False, False, "[0, 1]"),
    (1.5, 0.0, 1.0, False, False, False, "[0, 1]"),
    (math.nan, -math.inf, math.inf, False, False, False, "(-inf, inf)"),
    (math.inf, 0.0, math.inf, False, False, False, "[0, inf)"),
    (True, 0.0, 1.0, False, False, False, "[0, 1]"),
    ("3", 0.0, 10.0, False, False, False, "[0, 10]"),
    (2.5, 0, math.inf, False, False, True, "[0, inf)"),
    (15, 16, math.inf, False, False, True, "[16, inf)"),
])
def test_bad_values_name_the_value_and_the_range(value, lo, hi, lo_open, hi_open, integer, allowed):
    with pytest.raises(ValueError) as e:
        check_number("Thing.size", value, lo, hi, lo_open, hi_open, integer)
    msg = str(e.value)
    kind = "an integer" if integer else "a finite number"
    assert msg == f"Thing.size must be {kind} in {allowed}, got {value!r}"
