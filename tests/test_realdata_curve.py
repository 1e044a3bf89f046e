"""The operating curve of a ranking detector on real material (matfly_core.vision.realdata.curve).

Checked against a second path: each point of a curve counted from one run at the detector's own
point is the figure of the same detector built with its threshold raised to that point and
scored afresh by ``score_real``; the budgets' best points against hand-counted toy frames."""
from __future__ import annotations

import numpy as np
import pytest

from matfly_core.vision.realdata.cli import Source, score_real
from matfly_core.vision.realdata.curve import (CAR_FREE_BUDGET, RankedFrames, curve_thresholds, format_curves,
                                               operating_curve)
from matfly_core.vision.realdata.sources import Sample


@pytest.fixture(scope="module")
def dashcam():
    from matfly_core.vision.realdata import sources as S
    from matfly_core.vision.realdata.shipped import dashcam_labels, dashcam_photos
    samples = list(S.scale_samples(S.read_labelled_images(dashcam_photos(), dashcam_labels(), "voc", None, None), 400))
    return Source("dashcam", "images", lambda: iter(samples))


def _figures(r: dict, det: str, src: str) -> tuple:
    s = r["detectors"][det][src]
    return s["found"]["k"], s["found"]["n"], s["boxes_off_car_per_frame"]


def test_each_point_is_the_detector_made_stricter(dashcam):
    """HOG: a point at threshold t is HogPyramidDetector(threshold=t) scored on its own; the pair:
    VerifiedDetector(cnn_threshold=t); the first point (threshold None) is the detector as given."""
    from matfly_core.common.resources import data_file
    from matfly_core.detect.hog_pyramid import HOG_DETECTOR_FILE, HogPyramidDetector, PyramidParams
    from matfly_core.detect.verified import VerifiedDetector, VerifiedParams
    hog_file = data_file(HOG_DETECTOR_FILE)
    r = score_real({"hog": HogPyramidDetector(hog_file), "pair": VerifiedDetector()}, [dashcam], curve=True)
    assert r["no_curve"] == []
    for det, make in (("hog", lambda t: HogPyramidDetector(hog_file, PyramidParams(threshold=t))),
                      ("pair", lambda t: VerifiedDetector(params=VerifiedParams(cnn_threshold=t)))):
        c = r["curves"][det]
        pts = c["points"]["dashcam"]
        assert len(pts) == len(c["thresholds"]) >= 3 and c["thresholds"][0] is None
        first = pts[0]
        assert (first["found"]["k"], first["found"]["n"], first["boxes_off_car_per_frame"]) == _figures(r, det, "dashcam")
        inner = [i for i, t in enumerate(c["thresholds"]) if t is not None]
        picks = sorted({inner[0], inner[len(inner) // 2], inner[-1]})
        again = score_real({f"t{i}": make(c["thresholds"][i]) for i in picks}, [dashcam])
        for i in picks:
            p = pts[i]
            assert (p["found"]["k"], p["found"]["n"], p["boxes_off_car_per_frame"]) == _figures(again, f"t{i}", "dashcam"), i
        found = [p["found"]["k"] for p in pts]
        off = [p["boxes_off_car_per_frame"] for p in pts]
        assert found == sorted(found, reverse=True) and off == sorted(off, reverse=True)
        assert found[-1] == 0 and off[-1] == 0            # above the highest score: no box
    assert "| hog | dashcam |" in format_curves(r)


def test_a_detector_that_does_not_rank_is_named_and_scored_as_ever(dashcam):
    from matfly_core.vision.realdata.detectors import detector_by_spec
    r = score_real({"default": detector_by_spec("default")}, [dashcam], curve=True)
    plain = score_real({"default": detector_by_spec("default")}, [dashcam])
    assert r["no_curve"] == ["default"] and r["curves"] == {}
    assert r["detectors"] == plain["detectors"]


def _frame(name, cars, ignore=()):
    return Sample(rgb=None, cars=list(cars), name=name, ignore=list(ignore))


def test_the_budgets_best_points_hand_counted():
    """Four frames, two cars: the car boxes score 0.9 and 0.3, the false boxes 0.8, 0.5, 0.2 and
    0.1. Within 0.1 off-car boxes a frame none may stay (0 of 4 frames' worth 0.4 boxes): the best
    keeps scores above 0.8: one car; within 1 a frame both cars, at 0.3 (every box would do too, with
    twice the false boxes). Crops: positives found
    against the pooled car-free crops with a box."""
    car_a, car_b = (10, 10, 40, 30), (100, 50, 40, 30)
    pos = RankedFrames()
    pos.add(_frame("a", [car_a]), [car_a, (200, 10, 40, 30)], [0.9, 0.8])
    pos.add(_frame("b", [car_b]), [car_b, (300, 10, 40, 30)], [0.3, 0.5])
    pos.add(_frame("c", []), [(5, 5, 30, 20)], [0.2])
    pos.add(_frame("d", []), [(7, 5, 30, 20)], [0.1])
    c = operating_curve({"clip": ("video", pos)}, 0.4, n=8)
    best = c["within_off_car"]["clip"]
    assert best["0.1"]["found"]["k"] == 1 and best["0.1"]["boxes_off_car_per_frame"] == 0.0
    assert best["0.1"]["threshold"] > 0.8
    assert best["1.0"]["found"]["k"] == 2 and best["1.0"]["threshold"] == 0.3     # of equals, the strictest
    assert best["1.0"]["boxes_off_car_per_frame"] == 0.5 and c["points"]["clip"][0]["boxes_off_car_per_frame"] == 1.0
    crops, free = RankedFrames(), RankedFrames()
    for i in range(10):
        crops.add(_frame(f"p{i}", [car_a]), [car_a], [float(i)])      # car crop i scores i
        free.add(_frame(f"n{i}", []), [car_b], [float(i) - 0.5])     # car-free crop i boxed at i - 0.5
    c = operating_curve({"pos": ("crops+", crops), "neg": ("crops-", free)}, 0.4, n=40)
    w = c["within_car_free"]["pos"]
    assert w["car_free_with_box"]["rate"] <= CAR_FREE_BUDGET and w["car_free_with_box"]["k"] == 0
    assert w["found"]["k"] == 1                          # only the crop scoring 9 is above 8.5, the strongest car-free box
    assert "neg" not in c["within_off_car"] and "pos" in c["within_off_car"] and list(c["within_car_free"]) == ["pos"]


def test_thresholds_and_bad_input():
    assert curve_thresholds(np.zeros(0)) == [-np.inf]
    ts = curve_thresholds(np.array([1.0, 2.0, 2.0, 3.0]), n=4)
    assert ts == [-np.inf, 2.0, 3.0, np.nextafter(3.0, np.inf)]            # every distinct score
    many = np.arange(10000.0)                                               # more scores than points: log ranks
    ts = curve_thresholds(many, n=20)
    kept = [int((many >= t).sum()) for t in ts[1:-1]]                       # boxes kept at each threshold
    assert kept[-1] == 1 and kept[0] >= 5000 and all(a > b for a, b in zip(kept, kept[1:]))
    assert max(a / b for a, b in zip(kept, kept[1:])) <= 2.0                # as fine among the strongest as the weakest
    with pytest.raises(ValueError, match="2 boxes but 1 scores"):
        RankedFrames().add(_frame("x", []), [(0, 0, 5, 5), (1, 1, 5, 5)], [0.5])
    with pytest.raises(ValueError, match="min_iou"):
        score_real({}, [], min_iou=0.0)


def test_the_command_prints_and_writes_the_curves(tmp_path, capsys):
    import json
    from matfly_core.cli import main
    out = tmp_path / "scores"
    assert main(["score-real", "--dashcam", "--frame-width", "400", "--detector", "hog", "--detector", "default",
                 "--curve", "--out", str(out)]) == 0
    printed = capsys.readouterr().out
    assert "best found, <= 0.1 off-car boxes / frame" in printed and "no curve (the detector does not rank its boxes): default" in printed
    text = (out / "score_real.json").read_text()
    assert "Infinity" not in text and "NaN" not in text           # plain JSON
    r = json.loads(text)
    assert r["settings"]["curve"] is True and r["no_curve"] == ["default"]
    assert set(r["curves"]["hog"]["within_off_car"]["udacity_dashcam"]) == {"0.1", "1.0"}
    assert main(["score-real", "--dashcam", "--frame-width", "400", "--detector", "hog", "--quiet",
                 "--out", str(tmp_path / "plain")]) == 0
    assert "curves" not in json.loads((tmp_path / "plain" / "score_real.json").read_text())


def test_the_region_budget_counts_only_the_false_boxes_inside_it():
    """Two frames whose truth holds in the left half (x < 200): a car box scored 0.5 in each, a
    false box outside the region scored 0.9 and one inside scored 0.2. Within 0.1 a frame of
    all false boxes no car can stay (the 0.9 boxes outrank them); counting only those inside, both
    cars stay at 0.5."""
    region = ((0, 0), (200, 0), (200, 300), (0, 300))
    car = (20, 20, 40, 30)
    r = RankedFrames()
    for name in ("a", "b"):
        r.add(replace_region(_frame(name, [car]), region), [(300, 20, 40, 30), car, (100, 200, 40, 30)], [0.9, 0.5, 0.2])
    c = operating_curve({"clip": ("video", r)}, 0.4)
    assert c["within_off_car"]["clip"]["0.1"]["found"]["k"] == 0
    inside = c["within_off_car_in_region"]["clip"]["0.1"]
    assert inside["found"]["k"] == 2 and inside["threshold"] == 0.5 and inside["boxes_off_car_per_frame_in_region"] == 0
    plain = RankedFrames()
    plain.add(_frame("a", [car]), [car], [0.5])
    assert operating_curve({"photos": ("images", plain)}, 0.4)["within_off_car_in_region"] == {}


def replace_region(sample, region):
    from dataclasses import replace
    return replace(sample, region=region)
