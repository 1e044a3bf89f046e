"""CAMShift on a joint hue-saturation-value model: a tracker that holds colourless cars.

The paper's model (:mod:`matfly_core.vision.track`) histograms the hue of the saturated pixels
only; a white, silver or black car has next to none, and the brightness bins that stand in
for it are shared with lane lines, the road and the hazy sky. This model histograms every
pixel of the box in the joint (H, S, V) space (``h_bins x s_bins x v_bins`` bins, no mask)
and divides by the counts of the same bins in the box's *surroundings* (the box widened
``context`` times, box included): ``P(target | colour) = n_box / n_around``. Lane paint
beside the car and the road under it lie in the surroundings too, so their bins score low
even when a white car shares them; the car's own mix of body, glass, tyres and shade
scores high. CAMShift (``cv2.CamShift``) then runs on that back-projection as in the paper.

Confidence: the mean back-projection in the window, 0..1 (``mass / area``).
"""
from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np
from numpy.typing import ArrayLike

from ..track import Box, CamShiftParams, EmptyHistogramError, TrackResult, camshift_cv2, check_image, clip_box

__all__ = ["JointHistogramParams", "joint_index", "joint_histogram", "joint_back_projection", "JointCamShiftTracker"]



@dataclass(frozen=True)
class JointHistogramParams:
    """The joint colour model.

    h_bins, s_bins, v_bins: bins of hue (over OpenCV's 0..180), saturation and value (0..256),
        at most 256 in all (one 8-bit bin image). Defaults 8 x 4 x 8: 4 saturation bins tell
        grey from pastel from paint, 8 value bins (32 grey levels each) white paint from a
        light grey road and glass from tyres, and 8 hue bins (45 degrees each) keep the
        hue of painted cars. On the white car of chapter 05 through noise 6 / blur 1 the
        share of the back-projection's mass off the car was 0.64-0.67 with these bins,
        0.80-0.88 with 16 x 2 x 8, and 0.72-0.76 with the paper's model.
    context: the surroundings the box is compared with, as a multiple of the box's width and
        height (centred on it, clipped to the image). Default 3: the lane lines either side of
        a car seen from behind lie within one car width of it.
    """

    h_bins: int = 8
    s_bins: int = 4
    v_bins: int = 8
    context: float = 3.0

    def __post_init__(self) -> None:
        for name in ("h_bins", "s_bins", "v_bins"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, int) or not 1 <= v <= 64:
                raise ValueError(f"{name} must be an integer in 1..64, got {v!r}")
        if self.h_bins * self.s_bins * self.v_bins > 256:
            raise ValueError(f"h_bins x s_bins x v_bins must be at most 256 (one 8-bit bin image), got "
                             f"{self.h_bins} x {self.s_bins} x {self.v_bins}")
        c = self.context
        if isinstance(c, bool) or not isinstance(c, (int, float)) or not 1.0 < c <= 20.0:
            raise ValueError(f"context must be a number in (1, 20], got {c!r}")

    @property
    def sizes(self) -> list[int]:
        return [self.h_bins, self.s_bins, self.v_bins]


def _around(box: Box, shape, context: float) -> Box:
    x, y, w, h = box
    cx, cy = x + w / 2.0, y + h / 2.0
    W2, H2 = w * context / 2.0, h * context / 2.0
    x0, y0 = max(0, int(cx - W2)), max(0, int(cy - H2))
    x1, y1 = min(int(shape[1]), int(np.ceil(cx + W2))), min(int(shape[0]), int(np.ceil(cy + H2)))
    return (x0, y0, x1 - x0, y1 - y0)


def _lut(bins: int, top: int, times: int) -> np.ndarray:
    """``times`` x the bin of each 8-bit value, for ``bins`` uniform bins over ``0..top``."""
    return (np.clip(np.arange(256) * bins // top, 0, bins - 1) * times).astype(np.uint8)


def joint_index(hsv: np.ndarray, params: JointHistogramParams = JointHistogramParams()) -> np.ndarray:
    """The joint bin of every pixel of an OpenCV HSV image, (H, W) uint8:
    ``(h_bin * s_bins + s_bin) * v_bins + v_bin`` (hue over 0..180, S and V over 0..256),
    with three ``cv2.LUT`` and two ``cv2.add`` (no sum exceeds 255)."""
    sv = params.s_bins * params.v_bins
    h = cv2.LUT(hsv[..., 0], _lut(params.h_bins, 180, sv))
    s = cv2.LUT(hsv[..., 1], _lut(params.s_bins, 256, params.v_bins))
    v = cv2.LUT(hsv[..., 2], _lut(params.v_bins, 256, 1))
    return cv2.add(cv2.add(h, s), v)


def joint_histogram(hsv: np.ndarray, box: ArrayLike, params: JointHistogramParams = JointHistogramParams(),
                    index: np.ndarray | None = None) -> np.ndarray:
    """The ratio model (float32, ``h_bins * s_bins * v_bins`` values, best bin 255) of ``box``
    on an OpenCV HSV image (``index``: its :func:`joint_index`, if already computed).
    EmptyHistogramError when the box does not stand out of its surroundings (every bin's
    ratio below 0.2: a box of plain road)."""
    x, y, w, h = clip_box(box, hsv.shape)
    ax, ay, aw, ah = _around((x, y, w, h), hsv.shape, params.context)
    idx = joint_index(hsv, params) if index is None else index
    n = params.h_bins * params.s_bins * params.v_bins
    in_box = np.bincount(idx[y:y + h, x:x + w].ravel(), minlength=n)
    around = np.bincount(idx[ay:ay + ah, ax:ax + aw].ravel(), minlength=n)
    ratio = in_box / np.maximum(around, 1.0)
    best = float(ratio.max())
    if best < 0.2:
        raise EmptyHistogramError(f"box {(x, y, w, h)} holds no colour that stands out of its surroundings "
                                  f"(best bin ratio {best:.2f} < 0.2): nothing to track")
    return (ratio * (255.0 / best)).astype(np.float32)


def joint_back_projection(hsv: np.ndarray, hist: np.ndarray,
                          params: JointHistogramParams = JointHistogramParams()) -> np.ndarray:
    """The (H, W) uint8 back-projection of the joint model on an HSV image: every pixel
    gets its bin's value, rounded."""
    table = np.zeros(256, np.uint8)
    h = np.asarray(hist, np.float32).reshape(-1)
    table[:len(h)] = np.clip(np.rint(h), 0, 255)
    return cv2.LUT(joint_index(hsv, params), table)


class JointCamShiftTracker:
    """CAMShift on :func:`joint_back_projection` (``cv2.CamShift``), on frames median-filtered
    over ``smooth_px`` (5: sensor noise scatters single pixels over the bins).

    confidence_floor: the selector re-detects when the window's mean back-projection falls
    below it (default 0.15: on the car the window averages 0.3-0.6 of the best bin).
    """

    def __init__(self, histogram: JointHistogramParams = JointHistogramParams(),
                 camshift: CamShiftParams = CamShiftParams(), smooth_px: int = 5,
                 confidence_floor: float = 0.15) -> None:
        if not isinstance(histogram, JointHistogramParams):
            raise ValueError(f"histogram must be JointHistogramParams, got {type(histogram).__name__}")
        if smooth_px not in (0, 3, 5):
            raise ValueError(f"smooth_px must be 0 (off), 3 or 5, got {smooth_px!r}")
        if not (isinstance(confidence_floor, (int, float)) and 0.0 <= confidence_floor <= 1.0):
            raise ValueError(f"confidence_floor must be in [0, 1], got {confidence_floor!r}")
        self.histogram_params, self.camshift_params = histogram, camshift
        self.smooth_px, self.confidence_floor = smooth_px, float(confidence_floor)
        self.hist = None
        self.window: Box | None = None

    def _hsv(self, image: ArrayLike) -> np.ndarray:
        img = check_image(image)
        if self.smooth_px:
            img = cv2.medianBlur(img, self.smooth_px)
        return cv2.cvtColor(img, cv2.COLOR_RGB2HSV)

    def probability(self, image: ArrayLike) -> np.ndarray:
        """The back-projection of the target's model on ``image`` (for plots)."""
        return joint_back_projection(self._hsv(image), self.hist, self.histogram_params)

    def reset(self) -> None:
        """Forget the target and its model (``init`` starts the next one)."""
        self.hist, self.window = None, None

    def init(self, image: ArrayLike, box: ArrayLike) -> TrackResult:
        """Take the joint model from ``box`` and run the first CAMShift step."""
        hsv = self._hsv(image)
        b = clip_box(box, hsv.shape)
        self.hist, self.window, self.shape = joint_histogram(hsv, b, self.histogram_params), b, hsv.shape[:2]
        return self._step(hsv)

    def update(self, image: ArrayLike) -> TrackResult:
        """One CAMShift step from the last window."""
        if self.window is None:
            raise ValueError("tracker not initialised: call init(image, box) first")
        hsv = self._hsv(image)
        if hsv.shape[:2] != self.shape:
            raise ValueError(f"image shape {hsv.shape[:2]} differs from the shape at init {self.shape}")
        return self._step(hsv)

    def _step(self, hsv: np.ndarray) -> TrackResult:
        prob = joint_back_projection(hsv, self.hist, self.histogram_params)
        rr, win = camshift_cv2(prob, self.window, self.camshift_params)
        flags = set()
        H, W = prob.shape
        x, y, w, h = win
        if rr == ((0.0, 0.0), (0.0, 0.0), 0.0):
            flags.add("no_mass")
        if w <= 0 or h <= 0:
            win = (min(max(x, 0), W - 1), min(max(y, 0), H - 1), max(w, 1), max(h, 1))
            flags.add("no_mass")
        if x <= 0 or y <= 0 or x + w >= W or y + h >= H:
            flags.add("touches_border")
        self.window = win
        self.last_prob = prob
        wx, wy, ww, wh = win
        mass = float(prob[wy:wy + wh, wx:wx + ww].sum(dtype=np.int64)) / 255.0
        return TrackResult(box=win, rotated_rect=rr, mass=mass, flags=frozenset(flags),
                           confidence=min(1.0, mass / max(1, ww * wh)))
