"""Tests of the test views drawn apart from flight_views (matfly_core.detect.apart_views).

Independent references: the renderer's id image for the truth box (it must hold the car's
pixels and nothing else of the car lies outside it), the pick-up's own primitive sizes."""
from __future__ import annotations

import numpy as np

from matfly_core.detect.apart_views import apart_views, user_pickup


def test_views_are_seeded_and_within_their_limits():
    a = apart_views("blue", 3, seed=5)
    b = apart_views("blue", 3, seed=5)
    for u, v in zip(a, b):
        assert np.array_equal(u.rgb, v.rgb) and u.truth == v.truth
    for v in a:
        x, y, w, h = v.truth
        assert 18 <= w <= 170 and x >= 3 and y >= 3 and x + w <= 397 and y + h <= 297
        assert abs(v.offset_deg) <= 46 and v.sector in ("0-15", "15-30", "30-46")
    assert not np.array_equal(apart_views("blue", 1, seed=6)[0].rgb, a[0].rgb)


def test_car_free_views_are_the_same_poses_without_the_car():
    pos, neg = apart_views("black", 2, seed=1), apart_views("black", 2, seed=1, negatives=True)
    for p, n in zip(pos, neg):
        assert n.truth is None
        x, y, w, h = p.truth
        inside = np.zeros((300, 400), bool)
        inside[y:y + h, x:x + w] = True
        changed = np.any(p.rgb != n.rgb, axis=2)
        assert changed[inside].mean() > 0.3 and not changed[~inside].any()


def test_user_pickup_has_a_cab_and_an_open_bed():
    m = user_pickup()
    lo, hi = m.bounds
    assert np.allclose(hi[:2] - lo[:2], [5.25, 1.84], atol=0.01)       # bumper to nose; wheel to wheel
    # the bed (behind x = -0.3) is lower than the cab roof (1.85 m): its walls end at 1.45 m
    v = np.asarray(m.vertices)
    assert v[v[:, 0] < -0.35, 2].max() <= 1.45 + 1e-9 and v[:, 2].max() == np.float64(1.85)
