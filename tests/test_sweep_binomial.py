"""Binomial confidence intervals of a success rate (Wilson, Clopper-Pearson).

Reference: ``scipy.stats.binomtest(k, n).proportion_ci`` (its "wilson" and "exact"
methods; the exact one inverts the binomial tails by root finding, ours through the beta
quantile), and the closed-form values of the textbook cases.
"""
from __future__ import annotations

import math

import pytest
from scipy.stats import binomtest

from matfly_core.common.binomial import binomial_interval, clopper_pearson_interval, wilson_interval

CASES = [(k, n) for n in (1, 2, 3, 5, 10, 12, 30, 100, 997) for k in sorted({0, 1, n // 3, n // 2, n - 1, n})]


@pytest.mark.parametrize("confidence", [0.8, 0.9, 0.95, 0.99])
def test_intervals_agree_with_scipy_binomtest(confidence):
    for k, n in CASES:
        ref_w = binomtest(k, n).proportion_ci(confidence, method="wilson")
        ref_e = binomtest(k, n).proportion_ci(confidence, method="exact")
        lo, hi = wilson_interval(k, n, confidence)
        assert lo == pytest.approx(ref_w.low, abs=1e-12) and hi == pytest.approx(ref_w.high, abs=1e-12), (k, n)
        lo, hi = clopper_pearson_interval(k, n, confidence)
        assert lo == pytest.approx(ref_e.low, abs=1e-9) and hi == pytest.approx(ref_e.high, abs=1e-9), (k, n)


def test_textbook_cases():
    # one success in one flight at 95 %: Wilson [1 / (1 + z^2), 1] = [0.2065, 1]; exact [0.025, 1]
    z = 1.959963984540054
    assert wilson_interval(1, 1) == pytest.approx((1 / (1 + z * z), 1.0))
    assert clopper_pearson_interval(1, 1) == pytest.approx((0.025, 1.0))
    # 0 of n, exact: hi = 1 - (a/2)^(1/n) ("rule of three" near 3/n)
    assert clopper_pearson_interval(0, 100)[1] == pytest.approx(1 - 0.025 ** (1 / 100))
    assert binomial_interval(0, 0) == (0.0, 1.0)


def test_intervals_hold_the_estimate_and_widen_with_confidence():
    for k, n in CASES:
        for method in ("wilson", "clopper-pearson"):
            lo90, hi90 = binomial_interval(k, n, 0.90, method)
            lo99, hi99 = binomial_interval(k, n, 0.99, method)
            assert 0.0 <= lo99 <= lo90 <= k / n <= hi90 <= hi99 <= 1.0
    # more flights, a narrower interval at the same rate
    widths = [math.fsum((-a, b)) for a, b in (wilson_interval(n // 2, n) for n in (10, 40, 160))]
    assert widths[0] > widths[1] > widths[2]


@pytest.mark.parametrize("args, word", [((3, 2), "0 <= k <= n"), ((-1, 4), "0 <= k <= n"),
                                        ((1, 2, 1.5), "confidence"), ((1, 2, 0.95, "bayes"), "unknown interval")])
def test_bad_input(args, word):
    with pytest.raises(ValueError, match=word):
        binomial_interval(*args)
