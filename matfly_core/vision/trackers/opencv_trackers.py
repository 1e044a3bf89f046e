"""OpenCV's own trackers as tracker blocks: wrapped, not rewritten.

``cv2.TrackerCSRT`` (discriminative correlation filter with channel and spatial
reliability, HOG + colour-names features, scales the box), ``cv2.TrackerKCF`` (kernelised
correlation filter, fixed box size), ``cv2.TrackerMIL`` (multiple-instance learning of a
boosted classifier, fixed size), and from ``cv2.legacy`` ``TrackerMOSSE`` (minimum output
sum of squared error filter, the fastest, fixed size) and ``TrackerMedianFlow``
(forward-backward Lucas-Kanade on a grid of points, scales the box). All come with
``opencv-contrib-python-headless``.

OpenCV's trackers say only "found" or "not found"; the :attr:`TrackResult.confidence` of a
wrapper is that flag times the similarity of the box's content to the target at
initialisation: the normalised cross-correlation of the two grey patches resampled to
``template_px`` square (:func:`patch_similarity`, clipped to 0..1). A tracker that slid
onto road or sky scores near 0, one on the car 0.6-1.
"""
from __future__ import annotations

from typing import Any, Callable

import cv2
import numpy as np
from numpy.typing import ArrayLike

from ..track import Box, TrackResult, check_image, clip_box

__all__ = ["OPENCV_TRACKERS", "OpenCVTracker", "patch_similarity", "grey_patch"]


def _factories() -> dict[str, tuple[str, Callable[[], Any]]]:
    legacy = getattr(cv2, "legacy", None)
    out: dict[str, tuple[str, Callable[[], Any]]] = {}
    for name, attr in (("csrt", "TrackerCSRT"), ("kcf", "TrackerKCF"), ("mil", "TrackerMIL")):
        if hasattr(cv2, attr):
            out[name] = (f"cv2.{attr}", getattr(cv2, attr).create)
    if legacy is not None:
        for name, attr in (("mosse", "TrackerMOSSE_create"), ("medianflow", "TrackerMedianFlow_create")):
            if hasattr(legacy, attr):
                out[name] = (f"cv2.legacy.{attr}", getattr(legacy, attr))
    return out


#: the wrapped trackers of this OpenCV build: name -> (OpenCV's name, factory)
OPENCV_TRACKERS: dict[str, tuple[str, Callable[[], Any]]] = _factories()


def grey_patch(grey: np.ndarray, box: Box, size: int) -> np.ndarray:
    """The ``box`` of a grey image resampled to ``size`` x ``size`` px (float32, area
    averaging: sensor noise averages out)."""
    x, y, w, h = box
    return cv2.resize(grey[y:y + h, x:x + w], (size, size), interpolation=cv2.INTER_AREA).astype(np.float32)


def patch_similarity(a: np.ndarray, b: np.ndarray) -> float:
    """Normalised cross-correlation of two same-size patches, clipped to 0..1 (0 when
    either is flat)."""
    a = a - a.mean()
    b = b - b.mean()
    den = float(np.sqrt((a * a).sum() * (b * b).sum()))
    if den <= 1e-9:
        return 0.0
    return max(0.0, min(1.0, float((a * b).sum()) / den))


class OpenCVTracker:
    """One of OpenCV's trackers (``kind`` in :data:`OPENCV_TRACKERS`) behind the tracker
    block interface: ``init(image, box)``, ``update(image) -> TrackResult``.

    Frames are RGB uint8 (converted to OpenCV's BGR order before the tracker sees them).
    confidence_floor: the selector re-detects below this confidence (0..1). Default 0.3:
    on the rendered sequences a box on the car scored 0.6-1, one slid onto the road < 0.3.
    template_px: side of the patches compared for the confidence, px.
    ``mass`` is 0 (no colour model), which switches the selector's mass criteria off.
    """

    def __init__(self, kind: str, confidence_floor: float = 0.3, template_px: int = 16) -> None:
        if kind not in OPENCV_TRACKERS:
            raise ValueError(f"unknown OpenCV tracker {kind!r}; this build has: {', '.join(OPENCV_TRACKERS)}")
        if not (isinstance(confidence_floor, (int, float)) and 0.0 <= confidence_floor <= 1.0):
            raise ValueError(f"confidence_floor must be in [0, 1], got {confidence_floor!r}")
        if isinstance(template_px, bool) or not isinstance(template_px, int) or template_px < 4:
            raise ValueError(f"template_px must be an integer >= 4, got {template_px!r}")
        self.kind = kind
        self.opencv_name, self._factory = OPENCV_TRACKERS[kind]
        self.confidence_floor = float(confidence_floor)
        self.template_px = template_px
        self._tracker: Any = None
        self.box: Box | None = None

    def _result(self, box: Box, confidence: float, flags: frozenset = frozenset()) -> TrackResult:
        x, y, w, h = box
        rr = ((x + w / 2.0, y + h / 2.0), (float(w), float(h)), 0.0)
        return TrackResult(box=box, rotated_rect=rr, mass=0.0, flags=flags, confidence=confidence)

    def reset(self) -> None:
        """Forget the target (``init`` starts OpenCV's tracker afresh)."""
        self._tracker, self.box = None, None

    def init(self, image: ArrayLike, box: ArrayLike) -> TrackResult:
        """Start OpenCV's tracker on ``box`` (x, y, w, h) px of ``image`` (RGB uint8)."""
        img = check_image(image)
        b = clip_box(box, img.shape)
        bgr = cv2.cvtColor(img, cv2.COLOR_RGB2BGR)
        self._tracker = self._factory()
        ok = self._tracker.init(bgr, tuple(float(v) for v in b) if self.kind in ("mosse", "medianflow") else b)
        if ok is False:
            raise ValueError(f"{self.opencv_name} refused the box {b}")
        self.shape = img.shape[:2]
        self.template = grey_patch(cv2.cvtColor(img, cv2.COLOR_RGB2GRAY), b, self.template_px)
        self.box = b
        return self._result(b, 1.0)

    def update(self, image: ArrayLike) -> TrackResult:
        """OpenCV's tracker on the next frame; a "not found" keeps the last box with
        confidence 0 and the flag ``tracker_failed``."""
        if self._tracker is None or self.box is None:
            raise ValueError("tracker not initialised: call init(image, box) first")
        img = check_image(image)
        if img.shape[:2] != self.shape:
            raise ValueError(f"image shape {img.shape[:2]} differs from the shape at init {self.shape}")
        ok, bb = self._tracker.update(cv2.cvtColor(img, cv2.COLOR_RGB2BGR))
        box = None
        if ok:
            x0, y0 = int(round(bb[0])), int(round(bb[1]))
            x1, y1 = int(round(bb[0] + bb[2])), int(round(bb[1] + bb[3]))
            try:
                box = clip_box((x0, y0, x1 - x0, y1 - y0), img.shape)
            except ValueError:
                box = None
        if box is None:
            return self._result(self.box, 0.0, frozenset({"tracker_failed"}))
        self.box = box
        grey = cv2.cvtColor(img, cv2.COLOR_RGB2GRAY)
        conf = patch_similarity(self.template, grey_patch(grey, box, self.template_px))
        return self._result(box, conf)
