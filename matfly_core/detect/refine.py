"""A tight box for the detector's box: the auto-labeller's segmentation run on a crop.

A cascade scans one window shape (40 x 24 by default, 1.67:1). A car seen end-on is
about 1:1, so the window that finds it is too wide and its IoU with the truth stays
under 0.5: the misses of the Haar cascades on the held-out flight-like frames are such
views (44 x 24 window: all 25 misses, IoU 0.36-0.49). The auto-labeller (:mod:`matfly_core.labelling`) finds the
car's own pixels in a frame without knowing where it is; given a crop around the fused
box it has far less to confuse it, and the box of the blob it picks is the car's own box.

:func:`refine_box` grows the box by ``margin`` of its size on each side, runs
:func:`~matfly_core.labelling.label_image` on that crop (the whole crop is its region of
interest; the blob may fill most of it and sit off-centre) and keeps the blob's box when
it overlaps the detector's box (IoU >= ``min_iou``); otherwise the detector's box stays.
A box is only ever replaced, never added, so false boxes on negative frames are the
detector's own. The settings were chosen on the training frames, not the held-out ones
(flight-like training positives of the default dataset, a 44 x 24 Haar cascade, 'strongest'
fusion: 89.0 % of boxes at IoU >= 0.5 before, 98.8 % after; crop margin 0.15-0.5 and close
0-0.15 tried).
"""
from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from .detector import Box, fuse_boxes, to_gray

__all__ = ["RefineParams", "refine_box", "refine_detections", "RefinedDetector"]


@dataclass(frozen=True)
class RefineParams:
    """margin: the crop is the box grown by this share of its width and height on each side;
    close_frac: the labeller's morphological close, share of the crop's shorter side (0.15:
    5 px on a 24 px box: it joins the car's roof, glass and wheels); min_iou: the blob's box
    replaces the detector's only when they overlap at least this much; min_area_frac /
    max_area_frac / max_centre_dist: the labeller's blob criteria, shares of the crop (the
    car fills most of it)."""

    margin: float = 0.3
    close_frac: float = 0.15
    min_iou: float = 0.3
    min_area_frac: float = 0.02
    max_area_frac: float = 0.95
    max_centre_dist: float = 0.35

    def __post_init__(self) -> None:
        if not (np.isfinite(self.margin) and 0 <= self.margin <= 2):
            raise ValueError(f"margin {self.margin!r} must be in [0, 2] (a share of the box size)")
        if not 0 <= self.min_iou <= 1:
            raise ValueError(f"min_iou {self.min_iou!r} must be in [0, 1]")

    def label_params(self):
        from ..labelling import LabelParams
        return LabelParams(roi_frac=1.0, close_frac=self.close_frac, min_area_frac=self.min_area_frac,
                           max_area_frac=self.max_area_frac, max_centre_dist=self.max_centre_dist)


def refine_box(image: np.ndarray, box: Box, params: RefineParams = RefineParams()) -> tuple[Box, bool]:
    """(box, refined?): the car's own box inside the crop around ``box`` (x, y, w, h px),
    or ``box`` itself when the labeller finds no blob that overlaps it."""
    from ..labelling import label_image
    from .evaluate import iou
    gray = to_gray(image)
    H, W = gray.shape
    x, y, w, h = (int(v) for v in box)
    if w <= 0 or h <= 0:
        raise ValueError(f"box {box!r} must have a positive width and height")
    mx, my = int(round(params.margin * w)), int(round(params.margin * h))
    x0, y0, x1, y1 = max(0, x - mx), max(0, y - my), min(W, x + w + mx), min(H, y + h + my)
    if x1 - x0 < 3 or y1 - y0 < 3:
        return (x, y, w, h), False
    r = label_image(gray[y0:y1, x0:x1], params.label_params())
    if r.box is None:
        return (x, y, w, h), False
    b = (int(r.box[0]) + x0, int(r.box[1]) + y0, int(r.box[2]), int(r.box[3]))
    if iou(b, (x, y, w, h)) < params.min_iou:
        return (x, y, w, h), False
    return b, True


def _fuse_and_refine(image: np.ndarray, boxes: list, scores: list, fusion: str,
                     params: RefineParams) -> tuple[list[Box], list[float]]:
    """A frame's boxes fused into one and refined: ([box], [its score]) or ([], [])."""
    fused = fuse_boxes(boxes, fusion, scores)
    if fused is None:
        return [], []
    b, _ = refine_box(image, fused, params)
    boxes = [tuple(int(v) for v in x) for x in boxes]
    score = scores[boxes.index(fused)] if fused in boxes else max(scores)   # "average": a new box
    return [b], [score]


def refine_detections(dets, frames, fusion: str, params: RefineParams = RefineParams()):
    """A :class:`.evaluate.Detections` of one box per frame: each frame's boxes fused with
    ``fusion`` and refined (its score kept; the refinement's time added to the frame's)."""
    from .evaluate import Detections
    out = []
    for (_, img, _), (boxes, scores, dt) in zip(frames, dets.per_frame):
        t0 = time.perf_counter()
        b, sc = _fuse_and_refine(img, boxes, scores, fusion, params)
        out.append((b, sc, dt + time.perf_counter() - t0))
    return Detections(dets.name + "+refine", out)


class RefinedDetector:
    """Any detector, its boxes fused into one and refined: the ``detect`` interface."""

    def __init__(self, detector, fusion: str = "strongest", params: RefineParams = RefineParams()) -> None:
        self.detector, self.fusion, self.params = detector, fusion, params
        self.name = getattr(detector, "name", type(detector).__name__) + "+refine"

    def detect_scored(self, image: np.ndarray) -> tuple[list[Box], list[float]]:
        if hasattr(self.detector, "detect_scored"):
            boxes, scores = self.detector.detect_scored(image)
        else:
            boxes = self.detector.detect(image)
            scores = [1.0] * len(boxes)
        return _fuse_and_refine(image, boxes, scores, self.fusion, self.params)

    def detect(self, image: np.ndarray) -> list[Box]:
        return self.detect_scored(image)[0]
