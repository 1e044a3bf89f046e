"""Tests of matfly_core.training.flight_views and detect.views_eval: flight-like test views and the
way a detector is scored on them.

Independent references: the geometry of each view recomputed from its camera pose and the
car's pose (distance, height, angle off straight behind), the renderer's id image, and
locators whose right answers are known (an oracle, a blind one, one that always answers)."""
from __future__ import annotations

import math

import numpy as np
import pytest

from matfly_core.detect.views_eval import evaluate_views, format_view_scores, score_views
from matfly_core.training.flight_views import CONDITIONS, SECTORS, ViewParams, flight_views, sector_of


def test_views_are_flight_like_and_seeded():
    p = ViewParams()
    views = flight_views("red", 12, seed=4)
    again = flight_views("red", 12, seed=4)
    assert all(np.array_equal(a.rgb, b.rgb) and a.truth == b.truth for a, b in zip(views, again))
    for v in views:
        assert p.distance_m[0] <= v.distance_m <= p.distance_m[1]
        assert p.height_m[0] <= v.height_m <= p.height_m[1]
        assert abs(v.offset_deg) <= p.max_offset_deg and v.sector == sector_of(v.offset_deg)
        x, y, w, h = v.truth
        assert x >= p.border_px and y >= p.border_px and x + w <= 400 - p.border_px and y + h <= 300 - p.border_px
        assert v.world_seed >= 10_000                     # never a training layout
        d = v.drone_pose[:2, 3] - v.car_pose[:2, 3]        # the geometry, recomputed from the poses
        assert math.hypot(*d) == pytest.approx(v.distance_m, abs=1e-9)
        assert v.drone_pose[2, 3] == pytest.approx(v.height_m)
        behind = -v.car_pose[:2, 0]
        ang = math.degrees(math.atan2(behind[0] * d[1] - behind[1] * d[0], behind @ d))
        assert ang == pytest.approx(v.offset_deg, abs=1e-6)
    other = flight_views("red", 12, seed=5)
    assert not any(np.array_equal(a.rgb, b.rgb) for a, b in zip(views, other))


def test_sectors():
    assert [sector_of(a) for a in (0, 14.9, -15, 29.9, 30, -46)] == ["0-15", "0-15", "15-30", "15-30", "30-46",
                                                                      "30-46"]
    assert SECTORS[-1][1] == 46.0
    with pytest.raises(ValueError, match="sectors"):
        sector_of(50)


def test_conditions_and_car_free_views():
    assert {"blue", "red", "yellow", "white", "black", "silver", "blue_noisy", "coupe_model"} <= set(CONDITIONS)
    noisy, clean = flight_views("blue_noisy", 2, seed=1), flight_views("blue", 2, seed=1)
    assert noisy[0].truth == clean[0].truth and not np.array_equal(noisy[0].rgb, clean[0].rgb)
    assert all(v.truth is None for v in flight_views("blue", 3, seed=1, negatives=True))
    model = flight_views("microcar_model", 2, seed=1)
    assert all(v.truth is not None for v in model)
    with pytest.raises(ValueError, match="unknown view condition"):
        flight_views("purple", 1)
    with pytest.raises(ValueError, match="n must"):
        flight_views("blue", -1)


def test_scoring_against_locators_with_known_answers():
    views = flight_views("blue", 10, seed=2)
    truth = {id(v.rgb): v.truth for v in views}
    oracle = score_views(lambda rgb: truth[id(rgb)], views)
    assert oracle["hit_rate"] == 1.0 and oracle["iou_median"] == 1.0
    assert sum(s["n"] for s in oracle["sectors"].values()) == 10
    blind = score_views(lambda rgb: None, views)
    assert blind["hit_rate"] == 0.0
    shifted = score_views(lambda rgb: (truth[id(rgb)][0] + truth[id(rgb)][2], truth[id(rgb)][1], *truth[id(rgb)][2:]),
                          views)
    assert shifted["hit_rate"] == 0.0                  # beside the car: IoU 0
    eager = score_views(lambda rgb: (0, 0, 10, 10), flight_views("blue", 5, seed=2, negatives=True))
    assert eager["false_box_rate"] == 1.0 and eager["false_boxes"] == 5


def test_evaluate_views_table():
    class Oracle:
        def locate(self, rgb):
            return None
    s = evaluate_views(Oracle(), conditions=("black",), n=3, seed=2, n_negatives=2, negative_conditions=("blue",))
    text = format_view_scores(s, "blind")
    assert "black" in text and "false boxes 0.0 %" in text and s["conditions"]["black"]["hit_rate"] == 0.0
