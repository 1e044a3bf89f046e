"""Detectors behind one interface, ``detect(image) -> list of (x, y, w, h)`` boxes, and
the fusion of a frame's boxes into one.

- :class:`CascadeDetector`: our numpy sliding-window detector. It repeats
  ``cv::CascadeClassifier::detectMultiScale`` step by step so that the two agree: scales
  ``1, s, s^2, ...`` while the window fits (and within min/max size); at scale ``f`` the
  image is resized to ``round(W_img/f) x round(H_img/f)`` (bit-exact bilinear,
  ``INTER_LINEAR_EXACT``: with plain ``INTER_LINEAR`` a few windows per scale differ from
  OpenCV 5.1's own) and the fixed
  window slides with a step of 2 pixels below scale 2 and 1 pixel above; after a window
  rejected by stage 0 the next position is skipped (``scan="opencv"``; ``scan="dense"``
  evaluates every position instead); cv2 scans the rows in ``ceil(w_0/32)`` stripes
  (``w_0`` = positions across at the first scale) of ``ceil``-less height
  ``max((h_s/step + n - 1)/n, 1)*step`` (integer division), which can leave the last
  row(s) unscanned; we do the same; raw boxes are grouped by ``cv2.groupRectangles``
  (eps 0.2) when ``min_neighbors > 0``, then clipped to the image (cv2's ``clipObjects``:
  a window scaled back may stick out by a pixel).
- :class:`Cv2CascadeDetector`: ``cv2.CascadeClassifier`` on the same XML (fast).
- :class:`matfly_core.detect.hog.HogDetector`: HOG + linear SVM.

Fusion (:func:`fuse_boxes`): the paper keeps one box per frame, the "maximum" (largest)
or the "average" box; MAT-Fly's code keeps a box only if both its width and height are
larger than those of the box kept so far (``"matfly"``); ``"strongest"`` keeps the box
that groups the most raw windows (ours, not the paper's).
"""
from __future__ import annotations

import os
import tempfile
from pathlib import Path
import numpy as np

from .model import Cascade, run_cascade
from .windows import ImageWindows

__all__ = ["Box", "CascadeDetector", "Cv2CascadeDetector", "fuse_boxes", "to_gray",
           "opencv_scales", "clip_boxes", "FUSIONS"]

Box = tuple[int, int, int, int]
FUSIONS = ("max", "average", "matfly", "strongest")


def to_gray(image: np.ndarray) -> np.ndarray:
    """uint8 grey image from grey or RGB (``cv2``'s BGR2GRAY weights applied to RGB order)."""
    import cv2
    image = np.asarray(image)
    if image.dtype != np.uint8:
        raise ValueError(f"image must be uint8, got {image.dtype}")
    if image.ndim == 2:
        return image
    if image.ndim == 3 and image.shape[2] == 3:
        return cv2.cvtColor(image, cv2.COLOR_RGB2GRAY)
    raise ValueError(f"image must be (H, W) or (H, W, 3), got shape {image.shape}")


def _cv_round(v) -> np.ndarray:
    return np.rint(v).astype(np.int64)


def opencv_scales(image_size: tuple[int, int], window: tuple[int, int], scale_factor: float,
                  min_size: tuple[int, int] | None, max_size: tuple[int, int] | None) -> list[float]:
    """The scale factors ``detectMultiScale`` tries (float32, as cv2 stores them)."""
    if not scale_factor > 1:
        raise ValueError(f"scale_factor must be > 1, got {scale_factor!r}")
    Wi, Hi = image_size
    mn = min_size or (0, 0)
    mx = max_size if max_size and max_size[0] and max_size[1] else (Wi, Hi)
    out, factor = [], 1.0
    while True:
        ws = (int(_cv_round(window[0] * factor)), int(_cv_round(window[1] * factor)))
        if ws[0] > mx[0] or ws[1] > mx[1] or ws[0] > Wi or ws[1] > Hi:
            break
        if not (ws[0] < mn[0] or ws[1] < mn[1]):
            out.append(float(np.float32(factor)))
        factor *= scale_factor
    return out


def _visited(reached: np.ndarray, n_x: int, step: int) -> np.ndarray:
    """cv2's scan of one row of grid positions: after a window rejected by stage 0 (not one
    rejected for low contrast) the next grid position is skipped."""
    vis = np.zeros(len(reached), bool)
    i = 0
    while i < len(reached):
        vis[i] = True
        i += 2 if reached[i] == 0 else 1
    return vis


class CascadeDetector:
    """Our numpy detector for a :class:`~.model.Cascade` (see the module docstring)."""

    def __init__(self, cascade: Cascade, scale_factor: float = 1.1, min_neighbors: int = 3,
                 min_size: tuple[int, int] | None = None, max_size: tuple[int, int] | None = None,
                 scan: str = "opencv", name: str = "cascade-numpy") -> None:
        if scan not in ("opencv", "dense"):
            raise ValueError(f"scan {scan!r} not allowed; allowed: opencv, dense")
        self.cascade, self.scale_factor, self.min_neighbors = cascade, scale_factor, int(min_neighbors)
        self.min_size, self.max_size, self.scan, self.name = min_size, max_size, scan, name
        import cv2
        self.interpolation = cv2.INTER_LINEAR_EXACT  # what cv2 5.x's cascade uses (measured)

    def raw(self, image: np.ndarray) -> list[Box]:
        """All accepted windows (before grouping), in cv2's order per scale."""
        import cv2
        gray = to_gray(image)
        Hi, Wi = gray.shape
        W, H = self.cascade.window
        boxes: list[Box] = []
        nstripes = None
        for sc in opencv_scales((Wi, Hi), (W, H), self.scale_factor, self.min_size, self.max_size):
            sz = (int(_cv_round(np.float32(Wi) / np.float32(sc))), int(_cv_round(np.float32(Hi) / np.float32(sc))))
            if sz[0] < W or sz[1] < H:
                continue
            img = gray if sz == (Wi, Hi) else cv2.resize(gray, sz, interpolation=self.interpolation)
            step = 1 if sc >= 2 else (2 if self.scan == "opencv" else 1)
            work = (sz[0] + 1 - W, sz[1] + 1 - H)  # positions across / down
            y_end = work[1]
            if self.scan == "opencv":
                if nstripes is None:
                    nstripes = -(-work[0] // 32)
                stripe = max((work[1] // step + nstripes - 1) // nstripes, 1) * step
                y_end = min(nstripes * stripe, work[1])
            xs = np.arange(0, work[0], step)
            ys = np.arange(0, y_end, step)
            if not len(xs) or not len(ys):
                continue
            win = ImageWindows.on_grid(img, (W, H), self.cascade.features, self.cascade.feature_type,
                                       0, 0, step, len(xs), len(ys))
            reached = run_cascade(self.cascade, win).reshape(len(ys), len(xs))
            n = len(self.cascade.stages)
            acc = reached == n
            if self.scan == "opencv":
                for r in range(len(ys)):
                    acc[r] &= _visited(reached[r], len(xs), step)
            ww, hh = int(_cv_round(W * sc)), int(_cv_round(H * sc))
            yy, xx = np.nonzero(acc)
            f = np.float32(sc)
            for x, y in zip(xs[xx], ys[yy]):
                boxes.append((int(_cv_round(np.float32(x) * f)), int(_cv_round(np.float32(y) * f)), ww, hh))
        return boxes

    def reset(self) -> None:
        """Nothing to forget between flights (a detector sees one image at a time)."""

    def detect(self, image: np.ndarray) -> list[Box]:
        """Boxes grouped (min_neighbors > 0) and clipped to the image, as cv2 returns them."""
        boxes = self.raw(image)
        if self.min_neighbors > 0 and boxes:
            import cv2
            grouped, _ = cv2.groupRectangles([list(b) for b in boxes], self.min_neighbors, 0.2)
            boxes = [tuple(int(v) for v in b) for b in grouped]
        H, W = np.asarray(image).shape[:2]
        return clip_boxes(boxes, (W, H))


class Cv2CascadeDetector:
    """``cv2.CascadeClassifier.detectMultiScale`` on a cascade XML file (or a Cascade).

    Its boxes come sorted by (x, y, w, h): OpenCV's threads hand the grouped boxes back in
    an order that changes from run to run, and a fusion that breaks ties by order
    (``strongest`` of equal counts, ``matfly``) would then change with it."""

    def __init__(self, cascade: Cascade | str | Path, scale_factor: float = 1.1, min_neighbors: int = 3,
                 min_size: tuple[int, int] | None = None, max_size: tuple[int, int] | None = None,
                 name: str = "cascade-cv2") -> None:
        import cv2
        from .opencv_xml import cascade_to_xml
        if isinstance(cascade, Cascade):
            fd, tmp = tempfile.mkstemp(suffix=".xml")
            os.close(fd)
            try:
                Path(tmp).write_text(cascade_to_xml(cascade))
                self.cc = cv2.CascadeClassifier(tmp)
            finally:
                os.unlink(tmp)
        else:
            if not Path(cascade).is_file():
                raise ValueError(f"cascade file {cascade} does not exist")
            self.cc = cv2.CascadeClassifier(str(cascade))
        if self.cc.empty():
            raise ValueError(f"cv2.CascadeClassifier could not load {cascade!r}")
        self.scale_factor, self.min_neighbors = scale_factor, int(min_neighbors)
        self.min_size, self.max_size, self.name = min_size, max_size, name

    def detect_scored(self, image: np.ndarray) -> tuple[list[Box], list[float]]:
        """The boxes of :meth:`detect` with a score each: the number of raw windows grouped
        into the box (``detectMultiScale2``; raising ``min_neighbors`` trades recall for
        precision, so ranking by it traces the precision-recall curve)."""
        r, n = self.cc.detectMultiScale2(to_gray(image), scaleFactor=self.scale_factor,
                                         minNeighbors=self.min_neighbors, **self._kw())
        return in_fixed_order(r, n)

    def _kw(self) -> dict:
        kw = {}
        if self.min_size:
            kw["minSize"] = tuple(int(v) for v in self.min_size)
        if self.max_size:
            kw["maxSize"] = tuple(int(v) for v in self.max_size)
        return kw

    def reset(self) -> None:
        """Nothing to forget between flights (a detector sees one image at a time)."""

    def detect(self, image: np.ndarray) -> list[Box]:
        r = self.cc.detectMultiScale(to_gray(image), scaleFactor=self.scale_factor,
                                     minNeighbors=self.min_neighbors, **self._kw())
        return sorted(tuple(int(v) for v in b) for b in np.asarray(r).reshape(-1, 4))


def in_fixed_order(boxes, scores, size: tuple[int, int] | None = None) -> tuple[list[Box], list[float]]:
    """cv2's boxes (N x 4, px) and their scores as lists sorted by (x, y, w, h), each box kept
    with its own score; with ``size`` (W, H) each box is first cut to the image and dropped
    when nothing is left (:func:`clip_boxes`). cv2's threads return boxes in any order."""
    pairs = []
    for b, v in zip(np.asarray(boxes).reshape(-1, 4), np.asarray(scores, dtype=float).ravel()):
        box = tuple(int(c) for c in b)
        if size is not None:
            cut = clip_boxes([box], size)
            if not cut:
                continue
            box = cut[0]
        pairs.append((box, float(v)))
    pairs.sort()
    return [b for b, _ in pairs], [v for _, v in pairs]


def clip_boxes(boxes: list[Box], size: tuple[int, int]) -> list[Box]:
    """Boxes intersected with the image (W, H); empty ones dropped (cv2's ``clipObjects``)."""
    W, H = size
    out = []
    for x, y, w, h in boxes:
        x0, y0, x1, y1 = max(x, 0), max(y, 0), min(x + w, W), min(y + h, H)
        if x1 > x0 and y1 > y0:
            out.append((x0, y0, x1 - x0, y1 - y0))
    return out


def fuse_boxes(boxes: list[Box], how: str = "max", scores: list[float] | None = None) -> Box | None:
    """One box from a frame's boxes: "max" (largest area), "average" (mean x, y, w, h),
    "matfly" (scan in order, keep a box only if both its width and height are larger) or
    "strongest" (the highest score, e.g. the most raw windows grouped; needs ``scores``)."""
    if how not in FUSIONS:
        raise ValueError(f"fusion {how!r} not allowed; allowed: {', '.join(FUSIONS)}")
    boxes = [tuple(int(v) for v in b) for b in boxes]
    if not boxes:
        return None
    if how == "max":
        return max(boxes, key=lambda b: (b[2] * b[3], b[2], b[3]))
    if how == "average":
        a = np.mean(np.array(boxes, float), axis=0)
        return tuple(int(v) for v in np.rint(a))
    if how == "strongest":
        if scores is None or len(scores) != len(boxes):
            raise ValueError("fusion 'strongest' needs one score per box")
        return boxes[int(np.argmax(scores))]
    best = boxes[0]
    for b in boxes[1:]:
        if b[2] > best[2] and b[3] > best[3]:
            best = b
    return best
