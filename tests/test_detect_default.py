"""Tests of the book's default detector (matfly_core.detect.default).

Independent references: OpenCV's own cv2.CascadeClassifier loading the shipped XML, the
renderer's true boxes of flight-like views from test worlds (never a training layout), and
GrabCut's box on a drawn car whose box is known exactly."""
from __future__ import annotations

import cv2
import numpy as np
import pytest

from matfly_core.detect.default import DEFAULT_DETECTOR_FILE, DefaultDetector, DefaultDetectorParams, default_detector
from matfly_core.detect.evaluate import iou
from matfly_core.detect.refine import RefineParams, grabcut_box
from matfly_core.training.flight_views import flight_views
from matfly_core.common.resources import data_file


def test_the_shipped_cascade_is_an_opencv_cascade():
    cc = cv2.CascadeClassifier(str(data_file(DEFAULT_DETECTOR_FILE)))
    assert not cc.empty()
    det = default_detector()
    assert isinstance(det, DefaultDetector) and det.cascades[0].cc.getOriginalWindowSize() == (28, 24)


@pytest.mark.parametrize("condition", ["white", "black", "blue_noisy"])
def test_it_finds_cars_of_any_colour_in_flight_like_views(condition):
    """A smoke test on 12 views of a seed the book's figures do not use (seed 9): the full
    figures (200 views a condition, several seeds) come from compare-detectors."""
    det = default_detector()
    views = flight_views(condition, 12, seed=9)
    hits = [b is not None and iou(b, v.truth) >= 0.5 for v, b in ((v, det.locate(v.rgb)) for v in views)]
    assert sum(hits) >= 10, hits


def test_locate_is_deterministic_and_detect_is_its_list():
    det = default_detector()
    v = flight_views("silver", 1, seed=9)[0]
    a, b = det.locate(v.rgb), det.locate(v.rgb)
    assert a == b and det.detect(v.rgb) == [a]
    empty = np.full((300, 400, 3), 90, np.uint8)
    assert det.locate(empty) is None and det.detect(empty) == []


def test_boxes_come_in_one_order_each_with_its_own_count():
    """cv2's threads return the grouped boxes in an order that changes from run to run, and the
    fusion breaks ties by order: the detector sorts them. Compared against cv2 itself run on one
    thread: the same boxes, each with the same count of raw windows."""
    from matfly_core.detect.detector import in_fixed_order
    det = default_detector()
    cc = det.cascades[0]
    img = cv2.cvtColor(cv2.imread(str(data_file("real/udacity_dashcam/test1.jpg"))), cv2.COLOR_BGR2RGB)
    img = cv2.resize(img, (960, 540), interpolation=cv2.INTER_AREA)      # 17 boxes, cv2 order unsorted
    boxes, counts = cc.detect_scored(img)
    assert len(boxes) >= 3 and boxes == sorted(boxes)
    threads = cv2.getNumThreads()
    try:
        cv2.setNumThreads(1)
        r, n = cc.cc.detectMultiScale2(cv2.cvtColor(img, cv2.COLOR_RGB2GRAY), scaleFactor=cc.scale_factor,
                                       minNeighbors=cc.min_neighbors, minSize=cc.min_size)
    finally:
        cv2.setNumThreads(threads)
    assert dict(zip(boxes, counts)) == {tuple(int(v) for v in b): float(k) for b, k in zip(r, np.ravel(n))}
    # a box cut away by the image edge takes its own score with it, not its neighbour's
    kept, scores = in_fixed_order([(50, 5, 10, 10), (-30, 0, 20, 20), (5, 5, 10, 10)], [1.0, 2.0, 3.0], (40, 40))
    assert kept == [(5, 5, 10, 10)] and scores == [3.0]


def test_grabcut_makes_a_loose_box_tight_through_noise():
    rng = np.random.default_rng(3)
    img = np.clip(rng.normal(70, 6, (300, 400, 3)), 0, 255).astype(np.uint8)      # noisy asphalt
    car = (170, 130, 50, 36)
    x, y, w, h = car
    img[y:y + h, x:x + w] = np.clip(rng.normal(210, 6, (h, w, 3)), 0, 255)          # a pale car
    img[y + 5:y + 14, x + 6:x + w - 6] = 35                                            # its rear window
    loose = (150, 112, 92, 70)
    assert iou(loose, car) < 0.35
    box = grabcut_box(img, loose, RefineParams())
    assert box is not None and iou(box, car) > 0.85, box


def test_bad_input(tmp_path):
    with pytest.raises(ValueError, match="does not exist"):
        default_detector(path=tmp_path / "none.xml")
    bad = tmp_path / "bad.xml"
    bad.write_text("<opencv_storage></opencv_storage>")
    with pytest.raises(ValueError, match="not an OpenCV cascade"):
        default_detector(path=bad)
    with pytest.raises(ValueError, match="blur_px"):
        DefaultDetectorParams(blur_px=4)
    with pytest.raises(ValueError, match="scale_factor"):
        DefaultDetectorParams(scale_factor=1.0)
    with pytest.raises(ValueError, match="refine method"):
        RefineParams(method="snake")
