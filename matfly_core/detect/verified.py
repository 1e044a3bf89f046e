"""Two stages: the HOG family proposes boxes, the convolutional family verifies each one.

The HOG family (:mod:`.hog_pyramid`) and the CNN family (:mod:`.cnn_pyramid`) were trained
on the same renders and make different mistakes: a window both score above their operating
points is more likely a car than one either does alone. :class:`VerifiedDetector` is that
classical two-stage detector:

1. **Proposals**: the HOG family's detector (the same pyramid, stride and NMS) with its
   windows kept down to the SVM margin ``hog_threshold`` (:class:`VerifiedParams`), below the
   family's own operating point 0, so that its recall does not cap the pair's.
2. **Verification**: each proposed box is cut out of the grey image, padded to the window's
   1.33:1 shape and resized to the CNN's 32 x 24 window (:func:`.data.crop_to_window`, the
   cut the training took its positives with), and scored alone by the network through the
   CNN family's own path (:func:`.cnn_pyramid.window_logits`: :func:`.cnn_pyramid.network_input`,
   :func:`.cnn_pyramid.contrast_normalised`, one batched ``cv2.dnn`` pass). The box is kept
   when its logit is at least ``cnn_threshold``.

The boxes kept are a subset of the proposals, in the proposals' order (the HOG margin,
strongest first); ``detect_scored`` gives the HOG margins, :meth:`VerifiedDetector.scored`
also the logits.

How each setting was chosen (renders only; the real material never set one):

- ``cnn_threshold`` 0: the logit 0 of the shipped network is its operating point, set
  when it was trained (its last bias lowered so that 5 % of 300 held-out car-free renders
  keep a box, :mod:`.cnn_training`); nothing was tuned here.
- ``hog_threshold`` -1: :func:`choose_hog_threshold` on the book's flight-like views
  (:mod:`matfly_core.training.flight_views`, test worlds and poses the training never saw,
  view seed 1): of the margins 0, -0.25, -0.5, -0.75 and -1 (-1 is the edge of the SVM's
  margin, where the hard negatives were mined), the loosest at which the pair keeps a box on
  at most 5 % of the car-free views (300 clean, 300 through the noisy camera; the target's
  5 % of car-free frames). The car-free views with a box went 0.5, 0.7, 1.2, 1.8 and 3.3 %
  down that list; the hits on views with a car (100 each of the blue, white, black and noisy
  blue car, the first box kept) 59, 63, 64, 65 and 65 % on average: they were reported, they
  did not choose.
- The crop (``fit`` "pad", no margin round the box): the training's positives were cut so.
- The HOG stage's pyramid and NMS: the family's own (:class:`.hog_pyramid.PyramidParams`).
"""
from __future__ import annotations

from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any, Iterable, Sequence

import numpy as np

from .detector import Box, to_gray

__all__ = ["VerifiedParams", "VerifiedDetector", "choose_hog_threshold", "HOG_THRESHOLDS"]

#: the HOG margins :func:`choose_hog_threshold` tries, tightest first
HOG_THRESHOLDS = (0.0, -0.25, -0.5, -0.75, -1.0)


@dataclass(frozen=True)
class VerifiedParams:
    """The two stages' settings (how each was chosen: the module doc).

    hog_threshold: the SVM margin a HOG window needs to be proposed (0 is the HOG family's
    own operating point); cnn_threshold: the logit a proposal needs to be kept (0 is the CNN
    family's own operating point); fit: how a box is cut to the CNN's window
    (:func:`.data.crop_to_window`: "pad" to the window's shape, or "stretch")."""

    hog_threshold: float = -1.0
    cnn_threshold: float = 0.0
    fit: str = "pad"

    def __post_init__(self) -> None:
        from .data import FITS
        for name in ("hog_threshold", "cnn_threshold"):
            v = getattr(self, name)
            if not np.isfinite(v):
                raise ValueError(f"{name} must be a finite number, got {v!r}")
        if self.fit not in FITS:
            raise ValueError(f"fit {self.fit!r} not allowed; allowed: {', '.join(FITS)}")


def _check_image(image: Any) -> np.ndarray:
    if not isinstance(image, np.ndarray):
        raise ValueError(f"image must be a numpy array (H, W) or (H, W, 3) uint8, got {type(image).__name__}")
    return to_gray(image)


class VerifiedDetector:
    """HOG proposes, the CNN verifies: a detector block (``detect(rgb) -> boxes``,
    ``detect_scored``, ``locate``, ``reset``). ``hog``: a HOG file path, a
    ``(cv2.HOGDescriptor, w, b)`` triple or a :class:`.hog_pyramid.HogPyramidDetector`
    (its pyramid kept, its threshold replaced by ``params.hog_threshold``), default the
    shipped model; ``cnn``: an ONNX file path or a ``cv2.dnn.Net``, default the shipped one."""

    def __init__(self, hog: Any = None, cnn: Any = None, params: VerifiedParams = VerifiedParams(),
                 name: str = "hog+cnn") -> None:
        from ..common.resources import data_file
        from .cnn_pyramid import load_cnn
        from .hog_pyramid import HogPyramidDetector, PyramidParams
        if hog is None:
            from .hog_pyramid import HOG_DETECTOR_FILE
            hog = data_file(HOG_DETECTOR_FILE)
        if cnn is None:
            from .cnn_pyramid import CNN_DETECTOR_FILE
            cnn = data_file(CNN_DETECTOR_FILE)
        if isinstance(hog, HogPyramidDetector):
            pyramid, hog = hog.params, (hog.hog, hog.w, hog.b)
        else:
            pyramid = PyramidParams()
        self.hog = HogPyramidDetector(hog, replace(pyramid, threshold=float(params.hog_threshold)), name="hog")
        self.net = load_cnn(cnn) if isinstance(cnn, (str, Path)) else cnn
        self.params, self.name = params, name

    def proposals(self, image: np.ndarray) -> tuple[list[Box], list[float]]:
        """The HOG stage: boxes (x, y, w, h) px after NMS, clipped, strongest first, with
        their SVM margins (all >= ``params.hog_threshold``)."""
        return self.hog.detect_scored(_check_image(image))

    def logits(self, image: np.ndarray, boxes: Iterable[Sequence[float]]) -> np.ndarray:
        """The CNN's logit (n,) of each box (x, y, w, h) px of ``image``: the box cut out
        (``params.fit``), resized to the 32 x 24 window and scored alone
        (:func:`.cnn_pyramid.window_logits`); ValueError naming a box that is not 4 numbers
        with a positive width and height."""
        from .cnn_pyramid import CNN_WINDOW, window_logits
        from .data import crop_to_window
        gray = _check_image(image)
        boxes = list(boxes)
        try:
            arr = np.asarray(boxes, float) if boxes else np.zeros((0, 4))
        except (TypeError, ValueError):
            arr = None
        if arr is None or arr.ndim != 2 or arr.shape[1] != 4:
            raise ValueError(f"boxes must be (x, y, w, h) px each, got {boxes!r}")
        for b in arr:
            if not (np.all(np.isfinite(b)) and b[2] > 0 and b[3] > 0):
                raise ValueError(f"a box needs a finite place and a positive width and height, "
                                 f"got {tuple(float(v) for v in b)}")
        if not len(arr):
            return np.zeros(0)
        crops = np.stack([crop_to_window(gray, b, CNN_WINDOW, self.params.fit) for b in arr])
        return window_logits(self.net, crops)

    def verified(self, image: np.ndarray, boxes: Sequence[Box], margins: Sequence[float]
                 ) -> tuple[list[Box], list[float], list[float]]:
        """The proposals ``boxes`` (with their HOG ``margins``) the CNN keeps: (boxes, margins,
        logits), in the proposals' order."""
        lg = self.logits(image, boxes)
        keep = [i for i in range(len(boxes)) if lg[i] >= self.params.cnn_threshold]
        return [tuple(boxes[i]) for i in keep], [float(margins[i]) for i in keep], [float(lg[i]) for i in keep]

    def scored(self, image: np.ndarray) -> tuple[list[Box], list[float], list[float]]:
        """Both stages: (boxes kept, their HOG margins, their CNN logits), strongest HOG margin first."""
        gray = _check_image(image)
        boxes, margins = self.hog.detect_scored(gray)
        return self.verified(gray, boxes, margins)

    def detect_scored(self, image: np.ndarray) -> tuple[list[Box], list[float]]:
        """The boxes kept with their HOG margins, strongest first."""
        boxes, margins, _ = self.scored(image)
        return boxes, margins

    def detect_ranked(self, image: np.ndarray) -> tuple[list[Box], list[float]]:
        """The boxes kept with their CNN logits (keeping those at or above t is this detector
        with ``params.cnn_threshold`` raised to t), for :mod:`matfly_core.vision.realdata.curve`."""
        boxes, _, logits = self.scored(image)
        return boxes, logits

    def detect(self, image: np.ndarray) -> list[Box]:
        """Every box kept (x, y, w, h) px, strongest HOG margin first."""
        return self.scored(image)[0]

    def locate(self, image: np.ndarray) -> Box | None:
        """The first box kept (the one a target selector takes on a first frame), or None."""
        boxes = self.detect(image)
        return boxes[0] if boxes else None

    def reset(self) -> None:
        """Nothing to forget (one image at a time)."""


def choose_hog_threshold(thresholds: Sequence[float] = HOG_THRESHOLDS, max_false_frames: float = 0.05,
                         conditions: Sequence[str] = ("blue", "white", "black", "blue_noisy"), n: int = 100,
                         negative_conditions: Sequence[str] = ("blue", "blue_noisy"), n_negatives: int = 300,
                         seed: int = 1, log=print) -> dict:
    """How ``hog_threshold`` was chosen, on renders only: for each HOG margin of
    ``thresholds``, the pair's share of car-free flight-like views with a box and its hits
    (the first box with IoU >= 0.5 with the renderer's box, the rule of ``score-detector``) on
    views with a car; ``chosen``: the loosest margin whose share of car-free views with a box
    is at most ``max_false_frames``. The HOG windows of a view are found once at the loosest
    margin; each margin then keeps its own, thinned and verified as :class:`VerifiedDetector`
    does. Returns ``{"rows": [{threshold, false_frames, hits, ...}], "chosen": margin}``."""
    from ..training.flight_views import flight_views
    from .evaluate import iou
    from .hog_pyramid import pyramid_windows
    thresholds = sorted((float(t) for t in thresholds), reverse=True)
    if not thresholds:
        raise ValueError("at least one HOG threshold is needed")
    log = log or (lambda *a: None)
    det = VerifiedDetector(params=VerifiedParams(hog_threshold=thresholds[-1]))

    def firsts(rgb) -> list:
        """The first kept box at each threshold (None: no box)."""
        gray = to_gray(rgb)
        boxes, scores = pyramid_windows(det.hog.hog, gray, det.hog.params, threshold=thresholds[-1])
        out = []
        for t in thresholds:
            m = scores >= t
            kept, margins = det.hog.thinned(boxes[m], scores[m], gray.shape)
            kept = det.verified(gray, kept, margins)[0]
            out.append(kept[0] if kept else None)
        return out

    neg = {t: [] for t in thresholds}
    for c in negative_conditions:
        for v in flight_views(c, n_negatives, seed, negatives=True):
            for t, b in zip(thresholds, firsts(v.rgb)):
                neg[t].append(b is not None)
        log(f"[verified] car-free {c}: done")
    hits = {t: {} for t in thresholds}
    for c in conditions:
        rows = [(firsts(v.rgb), v.truth) for v in flight_views(c, n, seed)]
        for k, t in enumerate(thresholds):
            hits[t][c] = float(np.mean([f[k] is not None and iou(f[k], truth) >= 0.5 for f, truth in rows]))
        log(f"[verified] {c}: done")
    table = [{"threshold": t, "false_frames": float(np.mean(neg[t])), "car_free_views": len(neg[t]),
              "hits": hits[t], "hits_mean": float(np.mean(list(hits[t].values()))) if hits[t] else None}
             for t in thresholds]
    ok = [r["threshold"] for r in table if r["false_frames"] <= max_false_frames]
    chosen = min(ok) if ok else None
    for r in table:
        log(f"[verified] HOG margin {r['threshold']:+.2f}: car-free views with a box {100 * r['false_frames']:.1f} %, "
            f"hits " + ", ".join(f"{c} {100 * h:.0f} %" for c, h in r["hits"].items()))
    log(f"[verified] chosen HOG margin: {chosen}")
    return {"rows": table, "chosen": chosen, "seed": seed, "n": n, "n_negatives": n_negatives,
            "max_false_frames": max_false_frames}
