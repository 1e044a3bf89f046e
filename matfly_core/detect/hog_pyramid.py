"""The HOG family's detector: a linear SVM on HOG windows, slid over an image pyramid, boxes thinned by NMS.

A window (W, H) px is described by OpenCV's HOG (``cv2.HOGDescriptor``: cells, blocks of
2 x 2 cells normalised together, 9 orientation bins); a linear SVM (:mod:`.linear_svm`)
scores it, w . x + b. Detection resizes the grey image by a pyramid of factors (the first
one so that a car ``min_width`` px wide fills the window; each next one ``1 / scale_step``
of the previous, down to the image's size), lets ``HOGDescriptor.detect`` score every
window at a stride of one cell, keeps the windows scoring above ``threshold``, maps them
back to the image and thins them by greedy non-maximum suppression (:mod:`.nms`). All the
boxes left are returned, strongest first (a frame may hold many cars).

The model is OpenCV's own HOG file (``HOGDescriptor.save``: the descriptor and its SVM
detector, the weights w then the bias b), so it also loads in C++ and in
``cv2.HOGDescriptor.load``; its bias already holds the operating point chosen on renders
(:mod:`.hog_training`), so the margin 0 is where a window becomes a box.
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..common.io import atomic_write_with
from .pyramid_detector import PyramidDetector

#: the family's model trained on the randomised renders (package data, built by ``assets/build_hog.py``)
HOG_DETECTOR_FILE = "detectors/hog_following_400x300.yml"

__all__ = ["HOG_DETECTOR_FILE", "HogGeometry", "HOG_FOLLOWING", "PyramidParams", "hog_for", "save_hog_model", "load_hog_model",
           "HogPyramidDetector", "pyramid_levels", "pyramid_windows"]


@dataclass(frozen=True)
class HogGeometry:
    """The HOG descriptor: window (W, H) px, cell px (square), 9 bins; blocks of 2 x 2 cells
    stepped by one cell. W and H must be multiples of the cell and at least two cells."""

    window: tuple[int, int] = (32, 24)
    cell: int = 4
    bins: int = 9

    def __post_init__(self) -> None:
        W, H = self.window
        c = self.cell
        if c < 2 or W % c or H % c or W < 2 * c or H < 2 * c:
            raise ValueError(f"HOG window {W}x{H} with {c} px cells: each side a multiple of the cell, "
                             "at least two cells")
        if self.bins < 2:
            raise ValueError(f"HOG bins must be >= 2, got {self.bins}")

    @property
    def n_features(self) -> int:
        W, H = self.window
        c = self.cell
        return (W // c - 1) * (H // c - 1) * 4 * self.bins


#: the family's geometry for following views: 32 x 24 px (the default cascade's 28 x 24
#: grown to the cell grid, 1.33:1, a car from behind), 4 px cells: 7 x 5 blocks, 1,260 features
HOG_FOLLOWING = HogGeometry()


def hog_for(geometry: HogGeometry):
    """The ``cv2.HOGDescriptor`` of a geometry."""
    import cv2
    c = int(geometry.cell)
    return cv2.HOGDescriptor(tuple(int(v) for v in geometry.window), (2 * c, 2 * c), (c, c), (c, c),
                             int(geometry.bins))


def save_hog_model(hog, w: np.ndarray, b: float, path: str | Path) -> Path:
    """Write ``hog`` with the SVM (w, b) set as OpenCV's HOG file (atomically)."""
    w = np.asarray(w, np.float32).ravel()
    if len(w) != hog.getDescriptorSize():
        raise ValueError(f"SVM of {len(w)} weights for a HOG of {hog.getDescriptorSize()} features")
    hog.setSVMDetector(np.concatenate([w, np.float32([b])]).astype(np.float32))
    path = Path(path)
    atomic_write_with(path, lambda tmp: hog.save(tmp, "hog_svm"), suffix=path.suffix or ".yml")
    return path


def load_hog_model(path: str | Path):
    """(cv2.HOGDescriptor with its SVM, w, b) from OpenCV's HOG file; ValueError naming the file."""
    from .hog import load_hog
    hog = load_hog(path)
    det = np.asarray(hog.svmDetector, np.float32).ravel()
    return hog, det[:-1].copy(), float(det[-1])


@dataclass(frozen=True)
class PyramidParams:
    """How the detector slides: min_width: the narrowest car searched, px (the first level
    scales it to the window); scale_step: pyramid step (> 1); threshold: the SVM margin a
    window needs; nms_iou: boxes overlapping a stronger one by more than this go; stride:
    window step in cells.

    Defaults: min_width 24 px (the traffic-camera target's smallest car); step 1.2 (as the
    default cascade); threshold 0: the model's own operating point (its bias was shifted by
    the margin chosen on held-out car-free renders, :mod:`.hog_training`); NMS at IoU 0.3
    (Dalal and Triggs' overlap rule); stride one cell, as in training.
    """

    min_width: int = 24
    scale_step: float = 1.2
    threshold: float = 0.0
    nms_iou: float = 0.3
    stride: int = 1

    def __post_init__(self) -> None:
        if not self.min_width >= 4:
            raise ValueError(f"min_width must be >= 4 px, got {self.min_width}")
        if not 1.0 < self.scale_step <= 2.0:
            raise ValueError(f"scale_step must be in (1, 2], got {self.scale_step}")
        if not 0 <= self.nms_iou <= 1:
            raise ValueError(f"nms_iou must be in [0, 1], got {self.nms_iou}")
        if self.stride < 1:
            raise ValueError(f"stride must be >= 1 cell, got {self.stride}")


def pyramid_levels(gray: np.ndarray, window: tuple[int, int], params: PyramidParams):
    """The levels of the pyramid a ``window`` (W, H) px slides over: ``(level, sx, sy)``, the
    resized image and its factors back to ``gray``'s pixels. The first level makes a car
    ``params.min_width`` px wide fill the window, each next one is ``1 / params.scale_step``
    of the previous, down to the window's size."""
    import cv2
    W, H = window
    Hi, Wi = gray.shape[:2]
    f = W / float(params.min_width)              # resize factor of the first level
    while Wi * f >= W and Hi * f >= H:
        size = (int(round(Wi * f)), int(round(Hi * f)))
        level = cv2.resize(gray, size, interpolation=cv2.INTER_LINEAR if f > 1 else cv2.INTER_AREA)
        yield level, Wi / size[0], Hi / size[1]
        f /= params.scale_step


def pyramid_windows(hog, gray: np.ndarray, params: PyramidParams, threshold: float | None = None):
    """Every window of the pyramid scoring above ``threshold`` (default ``params.threshold``):
    (boxes (n, 4) float px in ``gray``'s pixels, scores (n,), level crops' origin not needed).
    The score is ``HOGDescriptor.detect``'s weight: w . hog(window) + b."""
    W, H = hog.winSize
    c = hog.cellSize[0]
    thr = params.threshold if threshold is None else float(threshold)
    boxes, scores = [], []
    for level, sx, sy in pyramid_levels(gray, (W, H), params):
        loc, wts = hog.detect(level, hitThreshold=thr, winStride=(c * params.stride, c * params.stride),
                              padding=(0, 0))
        loc = np.asarray(loc, float).reshape(-1, 2)
        if len(loc):
            boxes.append(np.column_stack([loc[:, 0] * sx, loc[:, 1] * sy,
                                          np.full(len(loc), W * sx), np.full(len(loc), H * sy)]))
            scores.append(np.asarray(wts, float).ravel())
    if not boxes:
        return np.zeros((0, 4)), np.zeros(0)
    return np.concatenate(boxes), np.concatenate(scores)


class HogPyramidDetector(PyramidDetector):
    """HOG + linear SVM over an image pyramid, NMS: the ``DetectorBlock`` interface
    (``detect(rgb) -> boxes``, ``detect_scored``, ``reset``). ``model``: a HOG file path or
    a ``(cv2.HOGDescriptor, w, b)`` triple."""

    def __init__(self, model, params: PyramidParams = PyramidParams(), name: str = "hog") -> None:
        if isinstance(model, (str, Path)):
            model = load_hog_model(model)
        hog, w, b = model
        hog.setSVMDetector(np.concatenate([np.asarray(w, np.float32).ravel(), np.float32([b])]))
        self.hog, self.w, self.b, self.params, self.name = hog, np.asarray(w, np.float32), float(b), params, name

    def windows(self, gray: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Every window of the pyramid above the threshold: (boxes (n, 4) px, SVM margins)."""
        return pyramid_windows(self.hog, gray, self.params)
