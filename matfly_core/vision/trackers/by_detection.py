"""Tracking by detection: the detector on every frame (or every k-th), a Kalman filter on the box.

Each frame the constant-velocity filter (:class:`~matfly_core.vision.trackers.kalman.BoxKalman`)
predicts the box; on a detector frame the detection that overlaps the prediction most is
taken in if its IoU with the prediction is at least ``gate_iou`` (gating and association by
IoU); otherwise the filter coasts on its prediction. Confidence: 1 after a taken-in
detection, falling by ``1 / (max_coast + 1)`` with every detector frame that brought none,
so that after ``max_coast`` misses in a row it reaches 0 and the selector starts over.
"""
from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from ..track import Box, TrackResult, check_image, clip_box, iou
from .kalman import BoxKalman

__all__ = ["DetectionTracker", "associate"]


def associate(predicted: ArrayLike, detections: list, gate_iou: float) -> tuple[Box | None, float]:
    """The detection with the largest IoU with ``predicted`` and that IoU, or ``(None,
    best IoU)`` when none reaches ``gate_iou``."""
    best, best_iou = None, 0.0
    for d in detections:
        v = iou(predicted, d)
        if v > best_iou:
            best, best_iou = d, v
    if best is None or best_iou < gate_iou:
        return None, best_iou
    return tuple(int(round(float(v))) for v in best), best_iou


def filtered_result(filtered: ArrayLike, shape: tuple, last: Box, misses: int, max_coast: int,
                    flags: frozenset) -> TrackResult:
    """The TrackResult of a Kalman-filtered box ``filtered`` (x, y, w, h [px], floats) in an
    image of ``shape``: rounded to whole pixels and clipped to the image (``last``, flagged
    "left_image", when it has left it); the confidence falls from 1 to 0 over ``max_coast``
    frames coasted without a detection (``misses``)."""
    x, y, w, h = filtered
    x0, y0 = int(round(x)), int(round(y))
    b = (x0, y0, max(1, int(round(x + w)) - x0), max(1, int(round(y + h)) - y0))
    try:
        b = clip_box(b, shape)
    except ValueError:
        b, flags = last, flags | {"left_image"}
    conf = max(0.0, 1.0 - misses / (max_coast + 1))
    rr = ((b[0] + b[2] / 2.0, b[1] + b[3] / 2.0), (float(b[2]), float(b[3])), 0.0)
    return TrackResult(box=b, rotated_rect=rr, mass=0.0, flags=flags, confidence=conf)


class DetectionTracker:
    """A tracker block that re-finds the target with a detector.

    detector: a detector block (``detect(rgb) -> [(x, y, w, h), ...]``) or a callable;
    every: run it on every ``every``-th frame (1: every frame), coast on the others;
    gate_iou: the least IoU of a detection with the predicted box to be the target
    (default 0.2: at 20 Hz the car's box moves by a few px, IoU with its last box > 0.6;
    another car beside it overlaps by less); max_coast: detector frames without the target
    before the confidence reaches 0 (default 10, 0.5 s at 20 Hz with ``every=1``);
    confidence_floor: the selector re-detects below it (default 0.05: only when coasting
    is over). ``accel_px``, ``measure_px``: the filter's noise (:class:`BoxKalman`), defaults
    1 px / frame^2 and 6 px: through noise 6 / blur 1 the cascade's box jumps by 10-25 px in
    size from frame to frame, and a filter that trusts it (3 px) turns those jumps into
    velocities; on chapter 05's white car through that noise (170 frames, the detector's
    boxes replayed) every 3rd frame held IoU >= 0.5 on 96 % of the frames with 1 / 6 px and
    on 10 % with 4 / 3 px (every frame: 96 and 97 %).
    While coasting, the size's rates are set to 0 (the box keeps its size and moves on).
    """

    def __init__(self, detector: Any, every: int = 1, gate_iou: float = 0.2, max_coast: int = 10,
                 confidence_floor: float = 0.05, accel_px: float = 1.0, measure_px: float = 6.0) -> None:
        if not (hasattr(detector, "detect") or callable(detector)):
            raise ValueError("detector must have a detect(image) method or be callable")
        for name, v, lo in (("every", every, 1), ("max_coast", max_coast, 0)):
            if isinstance(v, bool) or not isinstance(v, int) or v < lo:
                raise ValueError(f"{name} must be a whole number >= {lo}, got {v!r}")
        for name, v in (("gate_iou", gate_iou), ("confidence_floor", confidence_floor)):
            if isinstance(v, bool) or not (isinstance(v, (int, float)) and 0.0 <= v <= 1.0):
                raise ValueError(f"{name} must be in [0, 1], got {v!r}")
        self.detector = detector
        self.every, self.gate_iou, self.max_coast = every, float(gate_iou), max_coast
        self.confidence_floor = float(confidence_floor)
        self.accel_px, self.measure_px = accel_px, measure_px
        self.filter: BoxKalman | None = None

    def _detect(self, image: np.ndarray) -> list:
        det = self.detector.detect if hasattr(self.detector, "detect") else self.detector
        return list(det(image))

    def _result(self, image: np.ndarray, flags: frozenset) -> TrackResult:
        res = filtered_result(self.filter.box, image.shape, self.box, self.misses, self.max_coast, flags)
        self.box = res.box
        return res

    def reset(self) -> None:
        """Forget the target and its filter (``init`` starts the next one); the detector is
        reset too."""
        self.filter = None
        if hasattr(self.detector, "reset"):
            self.detector.reset()

    def init(self, image: ArrayLike, box: ArrayLike) -> TrackResult:
        """Start the filter on ``box`` (x, y, w, h) px, at rest."""
        img = check_image(image)
        b = clip_box(box, img.shape)
        self.filter = BoxKalman(b, accel_px=self.accel_px, measure_px=self.measure_px)
        self.frames, self.misses, self.box = 0, 0, b
        return self._result(img, frozenset())

    def update(self, image: ArrayLike) -> TrackResult:
        """Predict; on a detector frame associate and correct (or count a miss)."""
        if self.filter is None:
            raise ValueError("tracker not initialised: call init(image, box) first")
        img = check_image(image)
        self.frames += 1
        self.filter.predict()
        flags: set = set()
        if self.frames % self.every == 0:
            pred_box = self.filter.box
            found, _ = associate(pred_box, self._detect(img), self.gate_iou)
            if found is not None:
                self.filter.correct(found)
                self.misses = 0
            else:
                self.misses += 1
                self.filter.x[6:8] = 0.0
                flags.add("coasting")
        else:
            flags.add("predicted")
        return self._result(img, frozenset(flags))
