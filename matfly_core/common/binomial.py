"""Confidence intervals of a success rate: k successes in n independent flights.

Each flight of a configuration is a Bernoulli trial with an unknown success probability p;
the estimate is k / n. An interval [lo, hi] at confidence c (e.g. 0.95) is built so that, over
repeated studies, it covers the true p in about a share c of them.

- Wilson score interval (the default): the p for which the normal test of k / n does not
  reject at level 1 - c, i.e. the solutions of ``|k/n - p| = z sqrt(p (1 - p) / n)``::

      centre = (k/n + z^2 / 2n) / (1 + z^2 / n)
      half   = z / (1 + z^2 / n) * sqrt(k/n (1 - k/n) / n + z^2 / 4n^2)

  with z the normal quantile of 1 - (1 - c) / 2 (1.96 at 95 %). Unlike k/n +- z sqrt(...),
  it never leaves [0, 1] and is not empty at k = 0 or k = n.
- Clopper-Pearson ("exact"): the binomial tails inverted through the beta distribution,
  ``lo = B^-1(a/2; k, n - k + 1)``, ``hi = B^-1(1 - a/2; k + 1, n - k)`` with a = 1 - c:
  covers p in at least a share c of the studies (wider than Wilson).

One flight (n = 1) gives [0, 0.79] or [0.21, 1] at 95 % (Wilson): it says next to nothing
about p. n = 0 gives [0, 1].
"""
from __future__ import annotations

import math
from statistics import NormalDist

__all__ = ["wilson_interval", "clopper_pearson_interval", "binomial_interval", "METHODS"]

METHODS = ("wilson", "clopper-pearson")


def _check(k: int, n: int, confidence: float) -> None:
    for name, v in (("k", k), ("n", n)):
        if isinstance(v, bool) or not isinstance(v, int) and not (hasattr(v, "__index__")):
            raise ValueError(f"{name} must be an integer, got {v!r}")
    if n < 0 or k < 0 or k > n:
        raise ValueError(f"need 0 <= k <= n, got k = {k!r}, n = {n!r}")
    if not (isinstance(confidence, (int, float)) and 0.0 < confidence < 1.0):
        raise ValueError(f"confidence must be in (0, 1), got {confidence!r}")


def wilson_interval(k: int, n: int, confidence: float = 0.95) -> tuple[float, float]:
    """Wilson score interval (lo, hi) of the success rate k / n."""
    _check(k, n, confidence)
    if n == 0:
        return 0.0, 1.0
    z = NormalDist().inv_cdf(1.0 - (1.0 - confidence) / 2.0)
    p = k / n
    z2n = z * z / n
    centre = (p + z2n / 2.0) / (1.0 + z2n)
    half = z / (1.0 + z2n) * math.sqrt(p * (1.0 - p) / n + z2n / (4.0 * n))
    lo = 0.0 if k == 0 else max(0.0, centre - half)
    hi = 1.0 if k == n else min(1.0, centre + half)
    return lo, hi


def clopper_pearson_interval(k: int, n: int, confidence: float = 0.95) -> tuple[float, float]:
    """Clopper-Pearson (exact) interval (lo, hi) of the success rate k / n."""
    _check(k, n, confidence)
    if n == 0:
        return 0.0, 1.0
    from scipy.special import betaincinv
    a = 1.0 - confidence
    lo = 0.0 if k == 0 else float(betaincinv(k, n - k + 1, a / 2.0))
    hi = 1.0 if k == n else float(betaincinv(k + 1, n - k, 1.0 - a / 2.0))
    return lo, hi


def binomial_interval(k: int, n: int, confidence: float = 0.95, method: str = "wilson") -> tuple[float, float]:
    """The interval of ``method`` ("wilson" or "clopper-pearson")."""
    if method == "wilson":
        return wilson_interval(k, n, confidence)
    if method == "clopper-pearson":
        return clopper_pearson_interval(k, n, confidence)
    raise ValueError(f"unknown interval method {method!r}; allowed: {', '.join(METHODS)}")
