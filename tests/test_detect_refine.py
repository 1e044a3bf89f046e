"""Box refinement. Reference: the rectangle drawn into the test image (its box is known
exactly); the detector's box around it is deliberately too wide, as a 1.83:1 window is
around a car seen end-on."""
import numpy as np
import pytest

from matfly_core.detect.evaluate import Detections, evaluate, iou
from matfly_core.detect.refine import RefinedDetector, RefineParams, refine_box, refine_detections

CAR = (180, 120, 30, 28)             # x, y, w, h of the drawn "car seen end-on"
WIDE = (165, 118, 60, 32)            # what a window of about 1.8:1 finds around it


def _frame(seed=0):
    rng = np.random.default_rng(seed)
    img = np.clip(rng.normal(128, 2.0, (300, 400)), 0, 255)       # road
    x, y, w, h = CAR
    img[y:y + h, x:x + w] = 60                                        # body
    img[y + 4:y + 12, x + 4:x + w - 4] = 200                          # lit rear window
    img[y + h - 6:y + h, x + 2:x + 8] = 25                            # wheels
    img[y + h - 6:y + h, x + w - 8:x + w - 2] = 25
    return img.astype(np.uint8)


def test_wide_box_is_made_tight():
    img = _frame()
    assert iou(WIDE, CAR) < 0.5
    box, refined = refine_box(img, WIDE)
    assert refined and iou(box, CAR) > 0.9, box


def test_nothing_to_find_keeps_the_box():
    flat = np.full((300, 400), 128, np.uint8)
    assert refine_box(flat, WIDE) == (WIDE, False)
    far = _frame()
    box = (20, 20, 44, 24)                                            # far from the car: no overlapping blob
    assert refine_box(far, box) == (box, False)


def test_bad_input():
    with pytest.raises(ValueError, match="positive width"):
        refine_box(_frame(), (10, 10, 0, 5))
    with pytest.raises(ValueError, match="margin"):
        RefineParams(margin=-1)


class _Wide:
    name = "wide"

    def detect_scored(self, img):
        return ([WIDE, (10, 10, 20, 20)], [5.0, 1.0]) if img.mean() != 128 else ([], [])


def test_refined_detector_and_detections():
    frames = [("car", _frame(), CAR), ("empty", np.full((300, 400), 128, np.uint8), None)]
    boxes, scores = RefinedDetector(_Wide()).detect_scored(frames[0][1])
    assert len(boxes) == 1 and iou(boxes[0], CAR) > 0.9 and scores == [5.0]
    plain = Detections("wide", [(*_Wide().detect_scored(img), 0.0) for _, img, _ in frames])
    assert evaluate(plain, frames, "strongest").metrics["hit_rate"] == 0.0     # the wide box misses
    ref = refine_detections(plain, frames, "strongest")
    assert ref.per_frame[1][0] == [] and len(ref.per_frame[0][0]) == 1
    m = evaluate(ref, frames, "strongest").metrics
    assert m["hit_rate"] == 1.0 and m["false_box_rate_neg"] == 0.0
