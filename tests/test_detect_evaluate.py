"""Scoring detectors. References: IoU of boxes worked out by hand; VOC average precision
against a second, differently written implementation (interpolated precision summed at
each true positive); frame outcomes against hand-made detections."""
import numpy as np
import pytest
from hypothesis import given, strategies as st

from matfly_core.detect.cascade import TrainParams, stage_false_alarms
from matfly_core.detect.evaluate import Detections, average_precision, evaluate, iou, run_detector


def test_iou_by_hand():
    assert iou((0, 0, 10, 10), (0, 0, 10, 10)) == 1.0
    assert iou((0, 0, 10, 10), (20, 0, 5, 5)) == 0.0
    assert iou((0, 0, 10, 10), (5, 0, 10, 10)) == pytest.approx(50 / 150)   # half overlap: 1/3
    assert iou((0, 0, 10, 10), (2, 2, 5, 5)) == pytest.approx(25 / 100)      # inside


def test_average_precision_worked_example():
    # ranks: tp, fp, tp, fp with 3 truths: P = 1 at R = 1/3, 2/3 at R = 2/3, the third never found
    assert average_precision([0.9, 0.8, 0.7, 0.6], [True, False, True, False], 3) == pytest.approx((1 + 2 / 3) / 3)
    assert average_precision([], [], 4) == 0.0
    assert np.isnan(average_precision([1.0], [False], 0))


def _ap_second_way(scores, is_tp, n_truth):
    """AP = mean over the truths of the best precision at or after each true positive's rank."""
    order = sorted(range(len(scores)), key=lambda i: -scores[i])   # stable, as argsort(kind="stable")
    tp = [is_tp[i] for i in order]
    prec = [sum(tp[:k + 1]) / (k + 1) for k in range(len(tp))]
    return sum(max(prec[k:]) for k in range(len(tp)) if tp[k]) / n_truth


@given(st.lists(st.tuples(st.integers(0, 20), st.booleans()), min_size=1, max_size=30), st.integers(0, 10))
def test_average_precision_agrees_with_a_second_implementation(dets, extra_truths):
    scores = [float(s) for s, _ in dets]
    is_tp = [t for _, t in dets]
    n_truth = sum(is_tp) + extra_truths
    if n_truth == 0:
        return
    assert average_precision(scores, is_tp, n_truth) == pytest.approx(_ap_second_way(scores, is_tp, n_truth))


class _Fixed:
    """A detector answering from a table and counting its calls."""

    name = "fixed"

    def __init__(self, table):
        self.table, self.calls = table, 0

    def detect_scored(self, img):
        self.calls += 1
        return self.table[int(img[0, 0])]


def _frames():
    img = lambda k: np.full((4, 4), k, np.uint8)
    truth = (10, 10, 20, 10)
    return [("hit", img(0), truth), ("miss", img(1), truth), ("wrong", img(2), truth),
            ("neg_clean", img(3), None), ("neg_box", img(4), None)]


TABLE = {0: ([(11, 10, 20, 10), (50, 50, 5, 5)], [3.0, 1.0]),   # the strongest box is the car
         1: ([], []),
         2: ([(60, 60, 20, 10)], [2.0]),
         3: ([], []),
         4: ([(0, 0, 8, 8), (30, 30, 8, 8)], [1.0, 1.0])}


def test_frame_outcomes_and_rates():
    ev = evaluate(_Fixed(TABLE), _frames(), "strongest")
    assert [f.outcome for f in ev.frames] == ["hit", "miss", "false_box", "clean", "false_box"]
    m = ev.metrics
    assert (m["hit_rate"], m["miss_rate"], m["false_box_rate_pos"]) == pytest.approx((1 / 3, 1 / 3, 1 / 3))
    assert m["false_box_rate_neg"] == 0.5 and m["false_boxes_per_neg_frame"] == 1.0
    assert m["precision"] == pytest.approx(1 / 5) and m["recall"] == pytest.approx(1 / 3)


def test_detections_run_once_and_rescored_by_every_fusion():
    det, frames = _Fixed(TABLE), _frames()
    dets = run_detector(det, frames)
    assert det.calls == len(frames)
    by_fusion = {f: evaluate(dets, frames, f).metrics for f in ("max", "average", "matfly", "strongest")}
    assert det.calls == len(frames)                      # no detection ran again
    assert by_fusion["strongest"] == evaluate(_Fixed(TABLE), frames, "strongest").metrics | {
        "ms_per_frame": by_fusion["strongest"]["ms_per_frame"]}
    assert by_fusion["max"]["hit_rate"] == pytest.approx(1 / 3)   # the largest box of frame "hit" is the car too
    with pytest.raises(ValueError, match="detections for 5 frames, 2 frames given"):
        evaluate(dets, frames[:2])
    assert isinstance(dets, Detections)


def test_stage_false_alarm_schedule():
    even = TrainParams(stages=4, max_false_alarm=0.05)
    assert stage_false_alarms(even) == [0.05] * 4                 # traincascade's schedule
    cheap = TrainParams(stages=4, max_false_alarm=0.05, first_stage_false_alarm=0.25)
    fa = stage_false_alarms(cheap)
    assert fa[0] == 0.25 and fa[1] == fa[2] == fa[3] == pytest.approx(0.0292, abs=1e-4)
    assert np.prod(fa) == pytest.approx(0.05 ** 4)                # the cascade's budget is kept
    assert stage_false_alarms(TrainParams(stages=1, max_false_alarm=0.05, first_stage_false_alarm=0.25)) == [0.05]
    with pytest.raises(ValueError, match="first_stage_false_alarm"):
        TrainParams(first_stage_false_alarm=1.5)
