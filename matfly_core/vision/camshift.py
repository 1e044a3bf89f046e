"""CAMShift on a back-projection, two back-ends: ``cv2.CamShift`` (what the loop runs) and a
numpy re-implementation that follows OpenCV's ``camshift.cpp`` step by step; the tracker
block built on them (:class:`CamShiftTracker`).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Optional

import cv2
import numpy as np
from numpy.typing import ArrayLike

from ..block_data import Box, RotatedRect, TrackResult
from ..common.boxes import _intersect, check_box, clip_box
from .colour_model import HueHistogramParams, back_projection, back_projection_numpy, check_image, hue_histogram, hue_histogram_numpy


@dataclass(frozen=True)
class CamShiftParams:
    """Mean-shift stopping rule (OpenCV ``TermCriteria(EPS | COUNT, max_iter, eps)``).

    max_iter: at most this many mean-shift steps per frame. Default 10 (the OpenCV demo):
        at 20 Hz the car moves a few pixels per frame, mean shift converges in 1-3 steps.
    eps: stop when the window moved by less than ``eps`` pixels (OpenCV compares the
        integer shift ``dx^2 + dy^2`` with ``round(eps^2)``; eps = 1 means "did not move").
    """

    max_iter: int = 10
    eps: float = 1.0

    def __post_init__(self) -> None:
        if isinstance(self.max_iter, bool) or not isinstance(self.max_iter, (int, np.integer)) \
                or self.max_iter < 1:
            raise ValueError(f"max_iter must be an integer >= 1, got {self.max_iter!r}")
        if not (isinstance(self.eps, (int, float, np.number)) and math.isfinite(self.eps)
                and self.eps >= 0):
            raise ValueError(f"eps must be a finite number >= 0 (pixels), got {self.eps!r}")

    def term_criteria(self) -> tuple[int, int, float]:
        """The same rule as an OpenCV ``TermCriteria`` tuple."""
        return (cv2.TERM_CRITERIA_EPS | cv2.TERM_CRITERIA_COUNT, int(self.max_iter), float(self.eps))

# ----------------------------------------------------------------------------------------
# CAMShift
# ----------------------------------------------------------------------------------------
def _check_prob(prob: ArrayLike) -> np.ndarray:
    return check_image(prob, name="back-projection", channels=1)

def window_moments(prob: np.ndarray, window: Box) -> dict[str, float]:
    """Raw moments ``m00, m10, m01, m20, m11, m02`` of ``prob`` inside ``window`` (coordinates
    relative to the window's corner, pixel (i, j) at (x=j, y=i), as ``cv2.moments``) and the
    central moments ``mu20, mu11, mu02``.

    For uint8 images the raw sums are exact integers (as OpenCV's); the central moments
    follow OpenCV's formulas ``mu20 = m20 - m10 * cx`` etc."""
    x, y, w, h = window
    roi = prob[y:y + h, x:x + w]
    acc = np.int64 if roi.dtype == np.uint8 else np.float64
    r = roi.astype(acc)
    jj = np.arange(w, dtype=acc)
    ii = np.arange(h, dtype=acc)
    col = r.sum(axis=0)                 # sum over rows, one value per column j
    row = r.sum(axis=1)                 # one value per row i
    m = {
        "m00": float(col.sum()),
        "m10": float((col * jj).sum()),
        "m01": float((row * ii).sum()),
        "m20": float((col * jj * jj).sum()),
        "m02": float((row * ii * ii).sum()),
        "m11": float((ii @ r @ jj)),
    }
    if m["m00"] != 0:
        inv = 1.0 / m["m00"]
        cx, cy = m["m10"] * inv, m["m01"] * inv
        m["mu20"] = m["m20"] - m["m10"] * cx
        m["mu11"] = m["m11"] - m["m10"] * cy
        m["mu02"] = m["m02"] - m["m01"] * cy
    else:
        m["mu20"] = m["mu11"] = m["mu02"] = 0.0
    return m

def _cv_round(v: float) -> int:
    """``cvRound``: round half to even (SSE2 default rounding), as Python's ``round``."""
    return int(round(v))

def mean_shift(prob: ArrayLike, window: ArrayLike, params: CamShiftParams = CamShiftParams(),
               path: Optional[list] = None) -> tuple[Box, int]:
    """Mean shift of ``window`` on the back-projection ``prob`` (OpenCV ``cv::meanShift``).

    Each step moves the window so that its centre lands on the centroid of ``prob`` inside
    it, ``(M10/M00, M01/M00)``, rounded to whole pixels and kept inside the image; it stops
    when the integer shift satisfies ``dx^2 + dy^2 < round(eps^2)``, when the window holds
    no mass, or after ``max_iter`` steps. Returns ``(window, steps)``; pass a list as
    ``path`` to collect the window after every step (for plots).
    """
    P = _check_prob(prob)
    H, W = P.shape
    cur = check_box(window, "search window")
    image = (0, 0, W, H)
    half_w = _intersect(cur, image)[2] * 0.5     # OpenCV uses the clipped *input* width
    half_h = _intersect(cur, image)[3] * 0.5
    eps2 = _cv_round(params.eps * params.eps)
    steps = 0
    for steps in range(params.max_iter):
        cur = _intersect(cur, image)
        if cur == (0, 0, 0, 0):                  # window fell off the image: restart in the middle
            cur = (W // 2, H // 2, 0, 0)
        cur = (cur[0], cur[1], max(cur[2], 1), max(cur[3], 1))
        m = window_moments(P, cur)
        if abs(m["m00"]) < np.finfo(float).eps:  # nothing to follow
            break
        dx = _cv_round(m["m10"] / m["m00"] - half_w)
        dy = _cv_round(m["m01"] / m["m00"] - half_h)
        nx = min(max(cur[0] + dx, 0), W - cur[2])
        ny = min(max(cur[1] + dy, 0), H - cur[3])
        dx, dy = nx - cur[0], ny - cur[1]
        cur = (nx, ny, cur[2], cur[3])
        if path is not None:
            path.append(cur)
        if dx * dx + dy * dy < eps2:
            break
    else:
        steps = params.max_iter
    return cur, steps

def camshift(prob: ArrayLike, window: ArrayLike,
             params: CamShiftParams = CamShiftParams()) -> tuple[RotatedRect, Box]:
    """CAMShift (Continuously Adaptive Mean Shift) in numpy, as OpenCV's ``cv::CamShift``.

    1. :func:`mean_shift` moves ``window`` to the mode of ``prob``.
    2. The window grows by 10 px on each side (clipped to the image) and the moments of
       ``prob`` inside it give the centroid ``(xc, yc)`` and the covariance
       ``[[a, b], [b, c]] = [[mu20, mu11], [mu11, mu02]] / M00``.
    3. Orientation ``theta = atan2(2b, a - c + sqrt(4b^2 + (a-c)^2))`` (the major axis);
       the spreads along the two principal axes ``sigma_1 >= sigma_2`` give the rotated
       rectangle's sides ``length = 4 sigma_1`` and ``width = 4 sigma_2`` (+-2 sigma).
    4. The next search window is the axis-aligned extent of that rectangle
       (``max(|L cos|, |W sin|) + 2`` wide, ``max(|L sin|, |W cos|) + 2`` high) centred on
       the rounded centroid, kept inside the image.

    Returns ``(rotated_rect, window)`` with ``rotated_rect = ((cx, cy), (width, length),
    angle_deg)`` in OpenCV's convention (angle in [0, 180), the centre is the new window's
    centre). A window without mass gives ``((0, 0), (0, 0), 0)`` and the widened window.
    """
    P = _check_prob(prob)
    H, W = P.shape
    TOLERANCE = 10
    win, _ = mean_shift(P, window, params)
    x, y, w, h = win
    # widen the window by TOLERANCE px on each side, clipped to the image
    x = max(x - TOLERANCE, 0)
    y = max(y - TOLERANCE, 0)
    w = w + 2 * TOLERANCE
    if x + w > W:
        w = W - x
    h = h + 2 * TOLERANCE
    if y + h > H:
        h = H - y
    m = window_moments(P, (x, y, w, h))
    if abs(m["m00"]) < np.finfo(float).eps:
        return ((0.0, 0.0), (0.0, 0.0), 0.0), (x, y, w, h)
    inv_m00 = 1.0 / m["m00"]
    xc = _cv_round(m["m10"] * inv_m00 + x)
    yc = _cv_round(m["m01"] * inv_m00 + y)
    a, b, c = m["mu20"] * inv_m00, m["mu11"] * inv_m00, m["mu02"] * inv_m00
    # orientation of the major axis
    square = math.sqrt(4 * b * b + (a - c) * (a - c))
    theta = math.atan2(2 * b, a - c + square)
    cs, sn = math.cos(theta), math.sin(theta)
    # second moments along the rotated axes -> 4 sigma sides
    rotate_a = max(0.0, cs * cs * m["mu20"] + 2 * cs * sn * m["mu11"] + sn * sn * m["mu02"])
    rotate_c = max(0.0, sn * sn * m["mu20"] - 2 * cs * sn * m["mu11"] + cs * cs * m["mu02"])
    length = math.sqrt(rotate_a * inv_m00) * 4
    width = math.sqrt(rotate_c * inv_m00) * 4
    if length < width:            # theta near 0 or pi/2: axes may come out swapped
        length, width = width, length
        cs, sn = sn, cs
        theta = math.pi * 0.5 - theta
    # next search window: axis-aligned extent of the rotated rectangle, + 2 px
    t0 = max(_cv_round(abs(length * cs)), _cv_round(abs(width * sn))) + 2
    w = min(t0, (W - xc) * 2)
    t0 = max(_cv_round(abs(length * sn)), _cv_round(abs(width * cs))) + 2
    h = min(t0, (H - yc) * 2)
    x = max(0, xc - int(w / 2))   # C integer division (truncates toward zero)
    y = max(0, yc - int(h / 2))
    w = min(W - x, w)
    h = min(H - y, h)
    angle = float(np.float32((math.pi * 0.5 + theta) * 180.0 / math.pi))
    while angle < 0:
        angle += 360
    while angle >= 360:
        angle -= 360
    if angle >= 180:
        angle -= 180
    center = (float(np.float32(x + w * 0.5)), float(np.float32(y + h * 0.5)))
    size = (float(np.float32(width)), float(np.float32(length)))
    return (center, size, angle), (x, y, w, h)

def camshift_cv2(prob: ArrayLike, window: ArrayLike,
                 params: CamShiftParams = CamShiftParams()) -> tuple[RotatedRect, Box]:
    """``cv2.CamShift`` with the same arguments and result types as :func:`camshift`."""
    P = _check_prob(prob)
    win = check_box(window, "search window")
    rr, new = cv2.CamShift(P, win, params.term_criteria())
    (cx, cy), (rw, rh), ang = rr
    return ((float(cx), float(cy)), (float(rw), float(rh)), float(ang)), tuple(int(v) for v in new)

def bradski_window_side(m00: float, max_value: float = 255.0) -> float:
    """Bradski's 1998 CAMShift window side ``s = 2 sqrt(M00 / 256)`` for a 0..255 probability
    image (``M00 / 256`` ~ the number of full-probability pixels). Shown in the chapter for
    comparison; OpenCV (and this module) sizes the window from second moments instead."""
    if not (m00 >= 0 and math.isfinite(m00)):
        raise ValueError(f"m00 must be a finite number >= 0, got {m00!r}")
    return 2.0 * math.sqrt(m00 / (max_value + 1.0))

# ----------------------------------------------------------------------------------------
# The tracker object the loop uses
# ----------------------------------------------------------------------------------------
class CamShiftTracker:
    """Hue-histogram CAMShift tracker: ``init(image, box)`` then ``update(image)`` per frame.

    backend: ``"cv2"`` (``cv2.CamShift``, fast, used in the loop) or ``"numpy"``
    (:func:`camshift`, the chapter's version; same windows). smooth_px: a median filter of
    this size on every frame before the colour conversion (0: none).

    ``confidence_floor`` 0: the paper's selector judges CAMShift by its mass, area and
    aspect alone, not by :attr:`TrackResult.confidence`.
    """

    confidence_floor = 0.0

    def __init__(self, histogram: HueHistogramParams = HueHistogramParams(),
                 camshift: CamShiftParams = CamShiftParams(), backend: str = "cv2", smooth_px: int = 0) -> None:
        if backend not in ("cv2", "numpy"):
            raise ValueError(f"backend must be 'cv2' or 'numpy', got {backend!r}")
        if smooth_px not in (0, 3, 5):
            raise ValueError(f"smooth_px must be 0 (off), 3 or 5, got {smooth_px!r}")
        self.smooth_px = smooth_px
        if not isinstance(histogram, HueHistogramParams):
            raise ValueError(f"histogram must be HueHistogramParams, got {type(histogram).__name__}")
        if not isinstance(camshift, CamShiftParams):
            raise ValueError(f"camshift must be CamShiftParams, got {type(camshift).__name__}")
        self.histogram_params = histogram
        self.camshift_params = camshift
        self.backend = backend
        self.hist: Optional[np.ndarray] = None
        self.window: Optional[Box] = None
        self.shape: Optional[tuple[int, int]] = None
        self.last_prob: Optional[np.ndarray] = None

    def reset(self) -> None:
        """Forget the target and its colour model (``init`` starts the next one)."""
        self.hist, self.window, self.shape, self.last_prob = None, None, None, None

    @property
    def uses_brightness(self) -> bool:
        """True when the colour model is the brightness-and-hue one (a target without hue)."""
        return self.hist is not None and len(self.hist) > self.histogram_params.bins

    def probability(self, image: ArrayLike) -> np.ndarray:
        """Back-projection of the current histogram on ``image`` (uint8, (H, W))."""
        if self.hist is None:
            raise ValueError("tracker has no colour model yet: call init(image, box) first")
        img = check_image(image)
        if self.backend == "cv2":
            return back_projection(img, self.hist, self.histogram_params)
        return back_projection_numpy(img, self.hist, self.histogram_params)

    def init(self, image: ArrayLike, box: ArrayLike) -> TrackResult:
        """Take the hue histogram from ``box`` of ``image`` and run one CAMShift step on the
        same image from ``box``, so that the window (and its mass, the selector's reference)
        is in the tracker's own measure. Raises ValueError for a bad image or box and
        :class:`EmptyHistogramError` when the box holds no trustworthy colour."""
        img = self._prepared(image)
        b = clip_box(box, img.shape)
        hist_fn = hue_histogram if self.backend == "cv2" else hue_histogram_numpy
        hist = hist_fn(img, b, self.histogram_params)
        self.hist, self.window, self.shape = hist, b, img.shape[:2]
        return self._step(img)

    def _prepared(self, image: ArrayLike) -> np.ndarray:
        """The checked image, median-filtered over ``smooth_px`` when set (sensor noise
        scatters the hue and saturation of single pixels; the median puts them back)."""
        img = check_image(image)
        return cv2.medianBlur(img, self.smooth_px) if self.smooth_px else img

    def update(self, image: ArrayLike) -> TrackResult:
        """One CAMShift step from the last window on ``image``."""
        if self.window is None:
            raise ValueError("tracker not initialised: call init(image, box) first")
        return self._step(self._prepared(image))

    def _step(self, img: np.ndarray) -> TrackResult:
        if img.shape[:2] != self.shape:
            raise ValueError(f"image shape {img.shape[:2]} differs from the shape at init {self.shape}")
        prob = self.probability(img)
        fn = camshift_cv2 if self.backend == "cv2" else camshift
        rr, win = fn(prob, self.window, self.camshift_params)
        flags = set()
        if rr == ((0.0, 0.0), (0.0, 0.0), 0.0):      # OpenCV's empty RotatedRect(): M00 = 0
            flags.add("no_mass")
        H, W = prob.shape
        x, y, w, h = win
        if x <= 0 or y <= 0 or x + w >= W or y + h >= H:
            flags.add("touches_border")
        if w <= 0 or h <= 0:          # keep a searchable window (cv2.CamShift rejects empty ones)
            win = (min(max(x, 0), W - 1), min(max(y, 0), H - 1), max(w, 1), max(h, 1))
            flags.add("no_mass")
        self.window = win
        self.last_prob = prob
        wx, wy, ww, wh = win
        mass = float(prob[wy:wy + wh, wx:wx + ww].sum(dtype=np.int64)) / 255.0
        confidence = min(1.0, mass / max(1, ww * wh))
        return TrackResult(box=win, rotated_rect=rr, mass=mass, flags=frozenset(flags), confidence=confidence)
