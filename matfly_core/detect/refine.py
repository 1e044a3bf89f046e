"""A tight box for the detector's box: the car segmented in a crop around it.

Two segmenters (``RefineParams.method``):

- ``"grabcut"`` (the default): OpenCV's GrabCut (Rother, Kolmogorov and Blake, "GrabCut:
  interactive foreground extraction using iterated graph cuts", SIGGRAPH 2004) with the
  detector's box, grown by ``grow``, as its rectangle: colour mixtures of the car and of
  its surroundings, then a minimum graph cut with a smoothness term. It needs no colour of
  its own and the smoothness term ignores sensor noise, so it works for any paint and
  through a noisy camera. Measured on flight-like views (seed 1, 100 a condition, the
  default detector's fused boxes; hits at IoU >= 0.5): noise sigma 6 / blur 1 px 79 % raw,
  73 % with the labeller, 99 % with GrabCut; silver car 85 / 96 / 99 %; black car
  70 / 96 / 98 %; an unseen coupe 69 % raw, 97 % with GrabCut. The crop is shrunk to ``max_side`` px first
  (GrabCut's cost grows with its pixels: at 96 px the silver car fell to 87 %) after a
  median of ``median_px``; OpenCV's random generator is seeded before each call, so the
  same frame gives the same box.
- ``"labeller"``: the auto-labeller of chapter 03 on the crop, as follows.

A cascade scans one window shape (the trainer's 40 x 24 by default, 1.67:1). A car seen end-on is
about 1:1, so the window that finds it is too wide and its IoU with the truth stays
under 0.5: the misses of the Haar cascades on the held-out flight-like frames are such
views (44 x 24 window: all 25 misses, IoU 0.36-0.49). The auto-labeller (:mod:`matfly_core.training.labelling`) finds the
car's own pixels in a frame without knowing where it is; given a crop around the fused
box it has far less to confuse it, and the box of the blob it picks is the car's own box.

:func:`refine_box` grows the box by ``margin`` of its size on each side; with the labeller it
runs :func:`~matfly_core.training.labelling.label_image` on that crop (the whole crop is its region of
interest; the blob may fill most of it and sit off-centre) and keeps the blob's box when
it overlaps the detector's box (IoU >= ``min_iou``); otherwise the detector's box stays.
A box is only ever replaced, never added, so false boxes on negative frames are the
detector's own (both methods). The labeller's settings were chosen on the training frames, not the held-out ones
(flight-like training positives of the default dataset, a 44 x 24 Haar cascade, 'strongest'
fusion: 89.0 % of boxes at IoU >= 0.5 before, 98.8 % after; crop margin 0.15-0.5 and close
0-0.15 tried).
"""
from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from ..common.boxes import iou
from .detector import Box, fuse_boxes, to_gray

__all__ = ["RefineParams", "refine_box", "refine_detections", "RefinedDetector", "grabcut_box", "REFINE_METHODS"]

#: the segmenters a box can be refined with
REFINE_METHODS = ("grabcut", "labeller")


@dataclass(frozen=True)
class RefineParams:
    """margin: the crop is the box grown by this share of its width and height on each side
    (0.4; the labeller's settings below were chosen at 0.3);
    method: "grabcut" or "labeller" (:data:`REFINE_METHODS`);
    GrabCut: grow: its rectangle is the box grown by this share (0.1); max_side: the crop
    is shrunk to at most this many px (128); iterations: GrabCut's (1); median_px: median
    filter of the crop, px (3; 0 off); min_cover: the region's box must cover at least this
    share of the detector's box (0.1), else the detector's box stays;
    labeller: close_frac: the morphological close, share of the crop's shorter side (0.15:
    5 px on a 24 px box: it joins the car's roof, glass and wheels); min_iou: the blob's box
    replaces the detector's only when they overlap at least this much; min_area_frac /
    max_area_frac / max_centre_dist: the blob criteria, shares of the crop (the car fills
    most of it)."""

    margin: float = 0.4
    close_frac: float = 0.15
    min_iou: float = 0.3
    min_area_frac: float = 0.02
    max_area_frac: float = 0.95
    max_centre_dist: float = 0.35
    min_cover: float = 0.1
    method: str = "grabcut"
    grow: float = 0.1
    max_side: int = 128
    iterations: int = 1
    median_px: int = 3

    def __post_init__(self) -> None:
        if self.method not in REFINE_METHODS:
            raise ValueError(f"refine method {self.method!r} not allowed; allowed: {', '.join(REFINE_METHODS)}")
        if not (np.isfinite(self.grow) and 0 <= self.grow <= 1):
            raise ValueError(f"grow {self.grow!r} must be in [0, 1] (a share of the box size)")
        if isinstance(self.max_side, bool) or not isinstance(self.max_side, int) or self.max_side < 16:
            raise ValueError(f"max_side {self.max_side!r} must be a whole number of pixels >= 16")
        if isinstance(self.iterations, bool) or not isinstance(self.iterations, int) or not 1 <= self.iterations <= 10:
            raise ValueError(f"iterations {self.iterations!r} must be a whole number in 1..10")
        if self.median_px not in (0, 1, 3, 5):
            raise ValueError(f"median_px {self.median_px!r} must be 0 or 1 (off), 3 or 5")
        if not (np.isfinite(self.margin) and 0 <= self.margin <= 2):
            raise ValueError(f"margin {self.margin!r} must be in [0, 2] (a share of the box size)")
        if not 0 <= self.min_iou <= 1:
            raise ValueError(f"min_iou {self.min_iou!r} must be in [0, 1]")

    def label_params(self):
        from ..training.labelling import LabelParams
        return LabelParams(roi_frac=1.0, close_frac=self.close_frac, min_area_frac=self.min_area_frac,
                           max_area_frac=self.max_area_frac, max_centre_dist=self.max_centre_dist)


def grabcut_box(image: np.ndarray, box: Box, params: RefineParams = RefineParams()) -> Box | None:
    """The box of GrabCut's largest foreground region in the crop around ``box`` (x, y, w, h
    px), or None when it keeps nothing. ``image``: RGB uint8 (a gray image is used as is)."""
    import cv2
    img = np.asarray(image)
    if img.ndim == 2:
        img = np.repeat(img[:, :, None], 3, axis=2)
    H, W = img.shape[:2]
    x, y, w, h = (int(v) for v in box)
    mx, my = int(round(params.margin * w)), int(round(params.margin * h))
    x0, y0, x1, y1 = max(0, x - mx), max(0, y - my), min(W, x + w + mx), min(H, y + h + my)
    crop = np.ascontiguousarray(img[y0:y1, x0:x1, ::-1])           # GrabCut's BGR
    s = min(1.0, params.max_side / max(crop.shape[:2]))
    if s < 1.0:
        crop = cv2.resize(crop, (max(8, int(round(crop.shape[1] * s))), max(8, int(round(crop.shape[0] * s)))),
                          interpolation=cv2.INTER_AREA)
    if params.median_px >= 3:
        crop = cv2.medianBlur(crop, params.median_px)
    sx, sy = crop.shape[1] / (x1 - x0), crop.shape[0] / (y1 - y0)
    gx, gy = params.grow * w, params.grow * h
    rx0, ry0 = max(1, int((x - gx - x0) * sx)), max(1, int((y - gy - y0) * sy))
    rx1 = min(crop.shape[1] - 1, int(np.ceil((x + w + gx - x0) * sx)))
    ry1 = min(crop.shape[0] - 1, int(np.ceil((y + h + gy - y0) * sy)))
    if rx1 - rx0 < 4 or ry1 - ry0 < 4:
        return None
    mask = np.zeros(crop.shape[:2], np.uint8)
    bgd, fgd = np.zeros((1, 65), np.float64), np.zeros((1, 65), np.float64)
    cv2.setRNGSeed(0)                       # GrabCut seeds its colour mixtures with k-means++
    cv2.grabCut(crop, mask, (rx0, ry0, rx1 - rx0, ry1 - ry0), bgd, fgd, params.iterations,
                cv2.GC_INIT_WITH_RECT)
    fg = ((mask == cv2.GC_FGD) | (mask == cv2.GC_PR_FGD)).astype(np.uint8)
    n, _, st, _ = cv2.connectedComponentsWithStats(fg, connectivity=8)
    if n <= 1:
        return None
    j = 1 + int(np.argmax(st[1:, cv2.CC_STAT_AREA]))
    bx, by, bw, bh = (int(v) for v in st[j, :4])
    X0, Y0, X1, Y1 = x0 + bx / sx, y0 + by / sy, x0 + (bx + bw) / sx, y0 + (by + bh) / sy
    return (int(round(X0)), int(round(Y0)), int(round(X1)) - int(round(X0)), int(round(Y1)) - int(round(Y0)))


def refine_box(image: np.ndarray, box: Box, params: RefineParams = RefineParams()) -> tuple[Box, bool]:
    """(box, refined?): the car's own box inside the crop around ``box`` (x, y, w, h px),
    or ``box`` itself when the segmenter finds nothing that overlaps it."""
    H, W = np.asarray(image).shape[:2]
    x, y, w, h = (int(v) for v in box)
    if w <= 0 or h <= 0:
        raise ValueError(f"box {box!r} must have a positive width and height")
    mx, my = int(round(params.margin * w)), int(round(params.margin * h))
    x0, y0, x1, y1 = max(0, x - mx), max(0, y - my), min(W, x + w + mx), min(H, y + h + my)
    if x1 - x0 < 3 or y1 - y0 < 3:
        return (x, y, w, h), False
    if params.method == "grabcut":
        b = grabcut_box(image, (x, y, w, h), params)
        if b is None or b[2] <= 0 or b[3] <= 0:
            return (x, y, w, h), False
    else:
        from ..training.labelling import label_image       # scipy.ndimage: 0.8 s to import
        r = label_image(to_gray(image)[y0:y1, x0:x1], params.label_params())
        if r.box is None:
            return (x, y, w, h), False
        b = (int(r.box[0]) + x0, int(r.box[1]) + y0, int(r.box[2]), int(r.box[3]))
    if params.method == "grabcut":
        # GrabCut keeps its region inside the (grown) box; a loose box holds a tight one of a
        # small IoU, so the test is the share of the box the region covers
        if b[2] * b[3] < params.min_cover * w * h:
            return (x, y, w, h), False
    elif iou(b, (x, y, w, h)) < params.min_iou:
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

    def reset(self) -> None:
        """Nothing to forget between flights (a detector sees one image at a time)."""

    def detect(self, image: np.ndarray) -> list[Box]:
        return self.detect_scored(image)[0]
