"""Tracking: hue histograms, back-projection, CAMShift, the vision target selector, the distance vector.

The paper's vision block (Sec. "Vision-Based Target Detection") has four parts: the
*vision target selector*, the *detector*, the *tracker* and the *distance vector*. This
module holds all but the detector (see :mod:`matfly_core.detect`).

Pipeline, one frame (RGB uint8 image, boxes ``(x, y, w, h)`` in pixels, OpenCV style;
pixel column j covers [j, j+1), so a box's centre is ``(x + w/2, y + h/2)``):

1. **Hue histogram** of the target, taken once from the detected box: convert to HSV
   (OpenCV 8-bit: H in 0..179 = degrees / 2, S and V in 0..255), keep the pixels whose
   colour is trustworthy (``S >= s_min`` and ``v_min <= V <= v_max``; grey road, black
   tyres, dark glass have an unstable hue), histogram their hue into ``bins`` bins and
   scale to 0..255: either min-max, like OpenCV's classic ``camshift.py`` demo, or (the
   default) as the ratio histogram ``P(target | hue)`` = box counts / image counts.
2. **Back-projection**: every pixel gets the histogram value of its hue bin (0 where the
   mask rejects it): a 0..255 "how target-coloured is this pixel" image ``P``.
3. **CAMShift** on ``P``: mean shift moves the search window to the centroid of ``P``
   inside it (image moments ``M00, M10, M01``) until the shift is below ``eps`` or
   ``max_iter`` steps; then, in the window widened by 10 px, the second central moments
   give the orientation and the size of the blob (a rotated rectangle of side 4 sigma
   along each principal axis) and the next search window.
4. **Selector** (:class:`TargetSelector`): detector on the first frame and whenever the
   tracker's result fails one of :class:`SelectorCriteria` (lost, partly hidden, merged,
   at the border, collapsed; for the other trackers of :mod:`matfly_core.trackers` also
   their own confidence, a shrunk box, or a box that drifted off the detector's on a
   verification frame), the tracker otherwise; a detector miss reports "none" and retries
   on the next frame. The rule is one function, :meth:`SelectorCriteria.check`.
5. **Distance vector** ``e_u = u_img - u_bb``, ``e_v = v_img - v_bb`` (image centre minus
   box centre, pixels) and the box area, for the reference generator.

Two CAMShift back-ends: ``"cv2"`` (``cv2.CamShift``, what the loop uses) and ``"numpy"``
(:func:`camshift`, a readable numpy re-implementation that follows OpenCV's
``modules/video/src/camshift.cpp`` step by step, for the chapter; the tests check that
both give the same windows and rotated rectangles).

Paper vs. this book: Bradski's original CAMShift (1998) sizes the window as
``s = 2 sqrt(M00 / 256)``; OpenCV sizes it from the second moments instead (4 sigma
along the principal axes + 2 px). The loop runs ``cv2.CamShift``, so this module follows
OpenCV; :func:`bradski_window_side` gives the 1998 rule for comparison in the chapter.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Callable, Optional, Sequence

import cv2
import numpy as np
from numpy.typing import ArrayLike

from .block_data import Box, RotatedRect, TrackResult
from .boxes import iou

__all__ = [
    "Box", "RotatedRect",
    "HueHistogramParams", "CamShiftParams", "SelectorCriteria",
    "EmptyHistogramError",
    "check_image", "check_box", "clip_box", "box_area", "box_center", "iou", "distance_vector",
    "to_hsv", "color_mask", "colour_index", "hue_histogram", "hue_histogram_numpy",
    "back_projection", "back_projection_numpy",
    "window_moments", "mean_shift", "camshift", "camshift_cv2", "bradski_window_side",
    "TrackResult", "CamShiftTracker",
    "largest_box", "Selection", "TargetSelector",
]



# ----------------------------------------------------------------------------------------
# Parameters
# ----------------------------------------------------------------------------------------
@dataclass(frozen=True)
class HueHistogramParams:
    """How the target's colour model is built.

    bins: number of hue bins over OpenCV's 0..180 hue range (180 = 360 degrees).
        Default 16 (22.5 degrees of hue per bin), as in OpenCV's CAMShift demo: a car
        seen from 15 m covers ~2000 px of a 400 x 300 image (~1200 of painted body), and
        coarse bins keep a shaded, noisy or blurred body in one or two bins, while blue,
        red, green, grass and the orange cones still fall in different bins. 32 bins
        separate close hues better but split the counts; on the rendered test sequences
        16 and 32 bins gave the same IoU (flat-shaded paint has one hue).
    s_min: minimum saturation, 0..255, inclusive (as ``cv2.inRange``). Default 60 (the demo):
        below it the hue of road grey, lane paint and the hazy sky near the horizon
        (S <= 53 in the default world) is noise.
    v_min, v_max: accepted value (brightness) range, 0..255, inclusive. Default 64..255
        (the demo uses 32): the default world's car glass is dark blue-grey (H ~ 108,
        S ~ 100, V <= 63), in the *same* hue bin as the blue body (H 111, S 208,
        V >= 80 even in shade); with 32 the glass of any other car attracts the window
        (measured: min IoU 0.31 instead of 0.52 when a red car passes in front), with
        64 only car paint is tracked (the window sits on the painted body).
    gray_bins: brightness bins for a target without a hue (0: the paper's hue-only model).
        Default 8 (32 levels of V each). A white, grey, silver or black car has no hue:
        its pixels fail the saturation test, the hue histogram is empty and CAMShift has
        nothing to follow. For such a target the model adds ``gray_bins`` bins of V for
        the pixels below ``s_min`` (the hue bins stay for the saturated ones), and the
        ratio model below keeps the road's and the sky's greys, which fill the image,
        low.
    min_hue_share: the hue model is used when at least this share of the box's pixels
        has a trustworthy hue (a painted car fills half its box or more), the
        brightness-and-hue model otherwise. Default 0.25.
    min_gray_ratio: the brightness-and-hue model needs a bin of which at least this share
        of the image's pixels lies in the box (the target stands out of the image);
        a box of plain road or sky has none and is refused like a box without hue.
        Default 0.2 (a car's bins: 0.5-1; the road's grey in a car-sized box: < 0.05).
    model: ``"ratio"`` (default) or ``"box"``.
        ``"box"``: the demo's histogram of the box's masked pixels, min-max scaled to
        0..255. ``"ratio"``: Swain and Ballard's ratio histogram, i.e. the share of the
        image's pixels of each hue bin that lie in the box, ``P(target | hue) =
        n_box(bin) / n_image(bin)``, scaled so that the best bin is 255. The grass in a
        box's corners is a few % of all grass, so it scores ~0 instead of ~15 % of the
        car's bin; on rendered weaving/receding sequences the mean IoU of the CAMShift
        window with the true box went from 0.53 (box) to 0.68 (ratio), min 0.00 -> 0.52.
    """

    bins: int = 16
    s_min: int = 60
    v_min: int = 64
    v_max: int = 255
    model: str = "ratio"
    gray_bins: int = 8
    min_hue_share: float = 0.25
    min_gray_ratio: float = 0.2

    def __post_init__(self) -> None:
        g = self.gray_bins
        if isinstance(g, bool) or not isinstance(g, (int, np.integer)) or not 0 <= g <= 64:
            raise ValueError(f"gray_bins must be an integer in 0..64, got {g!r}")
        for name in ("min_hue_share", "min_gray_ratio"):
            v = getattr(self, name)
            if not (isinstance(v, (int, float)) and 0.0 <= v <= 1.0):
                raise ValueError(f"{name} must be a share in [0, 1], got {v!r}")
        if isinstance(self.bins, bool) or not isinstance(self.bins, (int, np.integer)) \
                or not 1 <= self.bins <= 180:
            raise ValueError(f"histogram bins must be an integer in 1..180, got {self.bins!r}")
        for name in ("s_min", "v_min", "v_max"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or not 0 <= v <= 255:
                raise ValueError(f"{name} must be an integer in 0..255, got {v!r}")
        if self.v_min > self.v_max:
            raise ValueError(f"v_min ({self.v_min}) must not exceed v_max ({self.v_max})")
        if self.model not in ("ratio", "box"):
            raise ValueError(f"histogram model must be 'ratio' or 'box', got {self.model!r}")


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
# Boxes, images, distance vector
# ----------------------------------------------------------------------------------------
def check_image(image: ArrayLike, name: str = "image", channels: int = 3) -> np.ndarray:
    """Return ``image`` as an (H, W, 3) uint8 array (``channels=3``) or (H, W) array
    (``channels=1``); raise ValueError naming the bad shape or dtype."""
    a = np.asarray(image)
    if channels == 3:
        if a.ndim != 3 or a.shape[2] != 3 or a.shape[0] < 1 or a.shape[1] < 1:
            raise ValueError(f"{name} must be an RGB image of shape (H, W, 3), got shape {a.shape}")
        if a.dtype != np.uint8:
            raise ValueError(f"{name} must be uint8 (0..255), got dtype {a.dtype}")
    else:
        if a.ndim != 2 or a.shape[0] < 1 or a.shape[1] < 1:
            raise ValueError(f"{name} must be a single-channel image of shape (H, W), got shape {a.shape}")
        if a.dtype not in (np.uint8, np.float32):
            raise ValueError(f"{name} must be uint8 or float32, got dtype {a.dtype}")
    return a


def check_box(box: ArrayLike, name: str = "box") -> Box:
    """Return ``box`` as a tuple of 4 ints ``(x, y, w, h)`` with ``w, h > 0``.

    Raises ValueError naming the box when it is not 4 finite integer-valued numbers or
    when it is empty (``w <= 0`` or ``h <= 0``)."""
    try:
        vals = np.asarray(box, dtype=float).reshape(-1)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be 4 numbers (x, y, w, h) in pixels, got {box!r}") from None
    if vals.shape != (4,) or not np.all(np.isfinite(vals)):
        raise ValueError(f"{name} must be 4 finite numbers (x, y, w, h) in pixels, got {box!r}")
    if np.any(vals != np.round(vals)):
        raise ValueError(f"{name} must have integer pixel coordinates, got {box!r}")
    x, y, w, h = (int(v) for v in vals)
    if w <= 0 or h <= 0:
        raise ValueError(f"{name} is empty (width and height must be > 0 px), got {box!r}")
    return (x, y, w, h)


def _intersect(a: Box, b: Box) -> Box:
    """OpenCV ``Rect & Rect``: the overlap, or (0, 0, 0, 0) when there is none."""
    x0, y0 = max(a[0], b[0]), max(a[1], b[1])
    x1, y1 = min(a[0] + a[2], b[0] + b[2]), min(a[1] + a[3], b[1] + b[3])
    if x1 <= x0 or y1 <= y0:
        return (0, 0, 0, 0)
    return (x0, y0, x1 - x0, y1 - y0)


def clip_box(box: ArrayLike, image_shape: Sequence[int], name: str = "box") -> Box:
    """``box`` clipped to an image of shape ``(H, W, ...)``; ValueError if it lies outside."""
    b = check_box(box, name)
    H, W = int(image_shape[0]), int(image_shape[1])
    c = _intersect(b, (0, 0, W, H))
    if c[2] == 0:
        raise ValueError(f"{name} {b} lies outside the {W} x {H} image")
    return c


def box_area(box: ArrayLike) -> float:
    """Area ``w * h`` of a box ``(x, y, w, h)``, pixels^2 (0 for an empty box)."""
    x, y, w, h = (float(v) for v in np.asarray(box, dtype=float).reshape(4))
    return max(w, 0.0) * max(h, 0.0)


def box_center(box: ArrayLike) -> tuple[float, float]:
    """Centre ``(u, v) = (x + w/2, y + h/2)`` of a box, pixels."""
    x, y, w, h = (float(v) for v in np.asarray(box, dtype=float).reshape(4))
    return (x + w / 2.0, y + h / 2.0)


def _image_size(image_size) -> tuple[int, int]:
    if isinstance(image_size, np.ndarray) and image_size.ndim >= 2:
        return int(image_size.shape[1]), int(image_size.shape[0])
    try:
        w, h = image_size
        w, h = float(w), float(h)
    except (TypeError, ValueError):
        raise ValueError(f"image_size must be (width, height) in pixels or an image array, "
                         f"got {image_size!r}") from None
    if not (w > 0 and h > 0 and math.isfinite(w) and math.isfinite(h)):
        raise ValueError(f"image_size must be positive (width, height), got {image_size!r}")
    return w, h


def distance_vector(box: ArrayLike, image_size) -> tuple[float, float]:
    """The paper's distance vector ``(e_u, e_v)`` in pixels.

    ``e_u = u_img - u_bb`` and ``e_v = v_img - v_bb``: image centre ``(W/2, H/2)`` minus
    box centre ``(x + w/2, y + h/2)``. ``e_u > 0``: the target is left of the image
    centre; ``e_v > 0``: the target is above it (v grows downwards).

    image_size: ``(width, height)`` in pixels (OpenCV ``Size`` order) or the image itself.
    """
    vals = np.asarray(box, dtype=float).reshape(-1) if np.size(box) == 4 else None
    if vals is None or not np.all(np.isfinite(vals)) or vals[2] <= 0 or vals[3] <= 0:
        raise ValueError(f"box must be 4 finite numbers (x, y, w, h) with w, h > 0 px, got {box!r}")
    b = tuple(vals)
    W, H = _image_size(image_size)
    u_bb, v_bb = box_center(b)
    return (W / 2.0 - u_bb, H / 2.0 - v_bb)


# ----------------------------------------------------------------------------------------
# Colour model: HSV, mask, histogram, back-projection
# ----------------------------------------------------------------------------------------
def to_hsv(image: ArrayLike) -> np.ndarray:
    """RGB uint8 image -> OpenCV 8-bit HSV (H 0..179 = degrees/2, S 0..255, V 0..255)."""
    return cv2.cvtColor(check_image(image), cv2.COLOR_RGB2HSV)


def color_mask(hsv: np.ndarray, params: HueHistogramParams = HueHistogramParams()) -> np.ndarray:
    """Boolean (H, W) mask of the pixels with a trustworthy hue:
    ``S >= s_min`` and ``v_min <= V <= v_max`` (both inclusive, as ``cv2.inRange``)."""
    s, v = hsv[..., 1], hsv[..., 2]
    return (s >= params.s_min) & (v >= params.v_min) & (v <= params.v_max)


class EmptyHistogramError(ValueError):
    """No pixel of the box passes the saturation/value mask: there is no colour to track."""


def _normalize_minmax(hist: np.ndarray, box) -> np.ndarray:
    lo, hi = float(hist.min()), float(hist.max())
    if hi <= 0:
        raise EmptyHistogramError(f"no pixel in box {tuple(box)} passes the colour mask "
                                  f"(saturation/value too low): nothing to track")
    if hi == lo:  # every bin equally full: all 255 (cv2.normalize would give all 0)
        return np.full_like(hist, 255.0)
    return ((hist - lo) * (255.0 / (hi - lo))).astype(np.float32)


def _finish(in_box: np.ndarray, in_image: np.ndarray, box, params: "HueHistogramParams") -> np.ndarray:
    """Turn hue counts into the 0..255 model histogram (see :class:`HueHistogramParams`)."""
    if float(in_box.max()) <= 0:
        raise EmptyHistogramError(f"no pixel in box {tuple(box)} passes the colour mask "
                                  f"(saturation/value too low): nothing to track")
    if params.model == "box":
        return _normalize_minmax(in_box.astype(np.float32), box)
    # "ratio": P(target | hue bin) = (pixels of that bin inside the box) / (in the image)
    ratio = in_box.astype(np.float64) / np.maximum(in_image.astype(np.float64), 1.0)
    return (ratio * (255.0 / ratio.max())).astype(np.float32)


def _mask_cv2(hsv: np.ndarray, params: HueHistogramParams) -> np.ndarray:
    """:func:`color_mask` as a 0/255 uint8 image with ``cv2.inRange`` (3x faster)."""
    return cv2.inRange(hsv, (0, params.s_min, params.v_min), (255, 255, params.v_max))


def _gray_levels(gray_bins: int) -> np.ndarray:
    """Lookup table: brightness bin of each V value (uniform over 0..255)."""
    return np.minimum(np.arange(256) * gray_bins // 256, gray_bins - 1).astype(np.intp)


def _wants_gray(hsv: np.ndarray, box: Box, params: HueHistogramParams, mask: np.ndarray) -> bool:
    """True when the target in ``box`` has too little hue for the hue model."""
    if params.gray_bins == 0:
        return False
    x, y, w, h = box
    share = float(np.count_nonzero(mask[y:y + h, x:x + w])) / max(1, w * h)
    return share < params.min_hue_share


def _check_stands_out(in_box: np.ndarray, in_image: np.ndarray, box, params: HueHistogramParams) -> None:
    """EmptyHistogramError unless some bin lies mostly in the box (``min_gray_ratio``)."""
    ratio = np.asarray(in_box, float) / np.maximum(np.asarray(in_image, float), 1.0)
    if float(ratio.max(initial=0.0)) < params.min_gray_ratio:
        raise EmptyHistogramError(f"box {tuple(box)} holds no hue and no brightness that stands out of the "
                                  f"image (best bin ratio {float(ratio.max(initial=0.0)):.2f} < "
                                  f"{params.min_gray_ratio:g}): nothing to track")


def colour_index(hsv: np.ndarray, params: HueHistogramParams) -> tuple[np.ndarray, np.ndarray]:
    """The brightness-and-hue model's bin of every pixel: ``(index, mask)`` uint8 images,
    index = hue bin (0..bins-1) where the hue is trustworthy, ``bins`` + brightness bin of V
    where the saturation is below ``s_min``; mask 255 where the pixel counts (0 for
    saturated pixels outside ``v_min..v_max``)."""
    if params.gray_bins < 1:
        raise ValueError("the brightness-and-hue model needs gray_bins >= 1")
    hue_lut = _hue_bins(params.bins).astype(np.uint8)
    gray_lut = (params.bins + _gray_levels(params.gray_bins)).astype(np.uint8)
    chroma = _mask_cv2(hsv, params)
    achro = cv2.inRange(hsv, (0, 0, 0), (255, max(params.s_min - 1, 0), 255)) if params.s_min > 0 \
        else np.zeros(hsv.shape[:2], np.uint8)
    idx = np.where(achro > 0, cv2.LUT(hsv[..., 2], gray_lut), cv2.LUT(hsv[..., 0], hue_lut)).astype(np.uint8)
    return idx, cv2.bitwise_or(chroma, achro)


def hue_histogram(image: ArrayLike, box: ArrayLike,
                  params: HueHistogramParams = HueHistogramParams()) -> np.ndarray:
    """The target's colour model (float32 values in 0..255, the best bin at 255) from the
    masked pixels of ``image`` inside ``box``, with ``cv2.calcHist``: ``bins`` hue values,
    or, for a target with too little hue (:class:`HueHistogramParams` ``min_hue_share``),
    ``bins + gray_bins`` values of the brightness-and-hue model (:func:`colour_index`).
    ``params.model`` chooses the demo's min-max scaled box histogram or the ratio histogram.

    Raises ValueError for a bad image or box, :class:`EmptyHistogramError` when no pixel
    of the box passes the colour mask."""
    hsv = to_hsv(image)
    x, y, w, h = clip_box(box, hsv.shape)
    mask = _mask_cv2(hsv, params)
    if _wants_gray(hsv, (x, y, w, h), params, mask):
        n = params.bins + params.gray_bins
        idx, m = colour_index(hsv, params)
        in_box = cv2.calcHist([idx[y:y + h, x:x + w]], [0], m[y:y + h, x:x + w], [n], [0, n]).reshape(-1)
        in_image = cv2.calcHist([idx], [0], m, [n], [0, n]).reshape(-1)
        _check_stands_out(in_box, in_image, box, params)
        return _finish(in_box, in_image if params.model == "ratio" else None, box, params)
    in_box = cv2.calcHist([hsv[y:y + h, x:x + w]], [0], mask[y:y + h, x:x + w],
                          [params.bins], [0, 180]).reshape(-1)
    in_image = None
    if params.model == "ratio":
        in_image = cv2.calcHist([hsv], [0], mask, [params.bins], [0, 180]).reshape(-1)
    return _finish(in_box, in_image, box, params)


def hue_histogram_numpy(image: ArrayLike, box: ArrayLike,
                        params: HueHistogramParams = HueHistogramParams()) -> np.ndarray:
    """The same model as :func:`hue_histogram`, with numpy only (for the chapter): the bin
    of hue h is ``floor(h * bins / 180)``; counts by ``np.bincount``."""
    hsv = to_hsv(image)
    x, y, w, h = clip_box(box, hsv.shape)
    mask = color_mask(hsv, params)
    bins = _hue_bins(params.bins)[hsv[..., 0]]
    if params.gray_bins and np.count_nonzero(mask[y:y + h, x:x + w]) < params.min_hue_share * max(1, w * h):
        achro = hsv[..., 1] < params.s_min
        bins = np.where(achro, params.bins + _gray_levels(params.gray_bins)[hsv[..., 2]], bins)
        mask = mask | achro
        n = params.bins + params.gray_bins
        in_box = np.bincount(bins[y:y + h, x:x + w][mask[y:y + h, x:x + w]], minlength=n)
        in_image = np.bincount(bins[mask], minlength=n)
        _check_stands_out(in_box, in_image, box, params)
        return _finish(in_box, in_image, box, params)
    in_box = np.bincount(bins[y:y + h, x:x + w][mask[y:y + h, x:x + w]], minlength=params.bins)
    in_image = np.bincount(bins[mask], minlength=params.bins)
    return _finish(in_box, in_image, box, params)


def _hue_bins(bins: int) -> np.ndarray:
    """Lookup table: bin index of each 8-bit hue value (as OpenCV's uniform histogram)."""
    a = bins / 180.0
    return np.clip(np.floor(np.arange(256) * a), 0, bins - 1).astype(np.intp)


def _check_hist(hist: ArrayLike, params: HueHistogramParams) -> np.ndarray:
    h = np.asarray(hist, dtype=np.float32).reshape(-1)
    sizes = (params.bins,) + ((params.bins + params.gray_bins,) if params.gray_bins else ())
    if h.shape not in [(n,) for n in sizes] or not np.all(np.isfinite(h)):
        raise ValueError(f"hist must hold {' or '.join(map(str, sizes))} finite values (one per hue bin, "
                         f"then the brightness bins), got shape {np.shape(hist)}")
    return h


def back_projection(image: ArrayLike, hist: ArrayLike,
                    params: HueHistogramParams = HueHistogramParams(),
                    hsv: Optional[np.ndarray] = None) -> np.ndarray:
    """Back-projection (H, W) uint8 of ``hist`` on ``image`` with ``cv2.calcBackProject``,
    zero where the colour mask rejects the pixel (as the OpenCV demo's ``prob &= mask``).
    Pass ``hsv`` (from :func:`to_hsv`) to skip the colour conversion."""
    h = _check_hist(hist, params)
    if hsv is None:
        hsv = to_hsv(image)
    if len(h) > params.bins:           # the brightness-and-hue model
        idx, m = colour_index(hsv, params)
        prob = cv2.calcBackProject([idx], [0], h.reshape(-1, 1), [0, len(h)], 1)
        return cv2.bitwise_and(prob, m)
    prob = cv2.calcBackProject([hsv], [0], h.reshape(-1, 1), [0, 180], 1)
    return cv2.bitwise_and(prob, _mask_cv2(hsv, params))


def back_projection_numpy(image: ArrayLike, hist: ArrayLike,
                          params: HueHistogramParams = HueHistogramParams()) -> np.ndarray:
    """:func:`back_projection` in numpy: ``P[i, j] = round(hist[bin(hue[i, j])])``, 0 where
    the pixel fails the colour mask."""
    h = _check_hist(hist, params)
    hsv = to_hsv(image)
    values = np.clip(np.rint(h), 0, 255).astype(np.uint8)   # float histogram -> 8-bit
    bins, mask = _hue_bins(params.bins)[hsv[..., 0]], color_mask(hsv, params)
    if len(h) > params.bins:           # the brightness-and-hue model
        achro = hsv[..., 1] < params.s_min
        bins = np.where(achro, params.bins + _gray_levels(params.gray_bins)[hsv[..., 2]], bins)
        mask = mask | achro
    prob = values[bins]
    prob[~mask] = 0
    return prob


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


# ----------------------------------------------------------------------------------------
# The vision target selector
# ----------------------------------------------------------------------------------------
def _round_box(box: ArrayLike) -> Box:
    """A float box (e.g. an averaged detection) to whole pixels: its edges rounded."""
    v = np.asarray(box, dtype=float).reshape(-1)
    if v.shape != (4,) or not np.all(np.isfinite(v)):
        raise ValueError(f"box must be 4 finite numbers (x, y, w, h), got {box!r}")
    x0, y0 = round(v[0]), round(v[1])
    return (int(x0), int(y0), int(round(v[0] + v[2]) - x0), int(round(v[1] + v[3]) - y0))


def largest_box(boxes: Sequence) -> Optional[Box]:
    """Default fusion: the detection with the largest area (the first one on a tie), or
    None when there is none. (The paper's maximum/average fusions live in
    :mod:`matfly_core.detect`.)"""
    best, best_area = None, -1.0
    for b in boxes:
        a = box_area(b)
        if a > best_area:
            best, best_area = b, a
    if best is None:
        return None
    return _round_box(best)


@dataclass(frozen=True)
class SelectorCriteria:
    """When the selector stops trusting CAMShift and runs the detector again.

    Each criterion compares the tracker's result on the current frame with its window on
    the previous frame and with the reference taken at the last (re)initialisation.

    min_mass_fraction: lost when the back-projection mass in the window falls below this
        fraction of the mass at (re)initialisation (``0`` disables). Default 0.5: half of
        the target hidden (occlusion by an object of another hue removes its mass), while
        the range changes of a held 15 m +- 3 m stand-off change the mass by at most
        (15/18)^2 = 0.69 and do not trigger.
    max_mass_ratio: lost when the mass rises above this multiple of the reference
        (``inf`` disables). Default 2.0: the window has merged with another object of the
        target's hue (a second car of the same colour, a background patch); holding the
        stand-off within 12..18 m changes the mass by at most (15/12)^2 = 1.56.
    max_area_ratio: lost when the window area changes between two frames by a ratio
        outside ``[1/k, k]`` (``inf`` disables). Default 1.5: at 20 Hz a real change of
        50 % in 50 ms would need the range to change by 18 % (2.7 m at 15 m) in one frame;
        such jumps mean the window grabbed background of a similar hue or lost half the
        target.
    max_aspect_ratio: lost when the window's aspect ``w/h`` changes between two frames by
        a ratio outside ``[1/k, k]`` (``inf`` disables). Default 1.5: the car turns by a
        few degrees per frame in the lane change, its rear-view aspect changes slowly.
    border_margin_px: lost when the window comes within this many pixels of the image
        edge (``None`` disables). Default 0 (touching): the target is cut by the image
        border, its colour blob is truncated and CAMShift's window is clipped.
    min_window_px: lost when the window's shorter side is below this, pixels (``0``
        disables). Default 6: CAMShift's window never gets smaller than 2-3 px even on a
        single stray pixel, while the car seen from 15 m is ~48 x 45 px at 400 x 300
        and the cascade's smallest window is ~20 px.
    min_area_fraction: lost when the box has shrunk below this fraction of its area at
        (re)initialisation (``0`` disables, the paper's selector). A tracker that drifts
        off the car onto a patch of road or a lane line shrinks slowly, frame by frame,
        past what ``max_area_ratio`` sees in one frame.
    verify_every: every this many tracked frames the detector runs as well, and the
        tracker's box must overlap its detection (``0``: never, the paper's selector).
    min_verify_iou: drift when that detection's IoU with the tracker's box is below this.
        Default 0.3: a box on the car and the cascade's box of it overlap by 0.5-0.9, a
        box that slid off the car by half its width by 0.33 or less.
    max_verify_area_ratio: drift, too, when that detection's area and the box's differ by a
        ratio outside ``[1/k, k]`` (``inf`` disables). Default 1.3: a fixed-size tracker
        (KCF, MOSSE) keeps the box it started with while the car's image grows or shrinks
        with the range, and the reference generator reads the range from the box's area.

    The tracker's own confidence (:attr:`TrackResult.confidence`, 0..1) is the last
    criterion: below the tracker's ``confidence_floor`` the selector re-detects.
    """

    min_mass_fraction: float = 0.5
    max_mass_ratio: float = 2.0
    max_area_ratio: float = 1.5
    max_aspect_ratio: float = 1.5
    border_margin_px: Optional[int] = 0
    min_window_px: int = 6
    min_area_fraction: float = 0.0
    verify_every: int = 0
    min_verify_iou: float = 0.3
    max_verify_area_ratio: float = 1.3

    def __post_init__(self) -> None:
        for name in ("min_area_fraction", "min_verify_iou"):
            v = getattr(self, name)
            if isinstance(v, bool) or not (isinstance(v, (int, float)) and 0.0 <= v <= 1.0):
                raise ValueError(f"{name} must be a share in [0, 1], got {v!r}")
        v = self.verify_every
        if isinstance(v, bool) or not isinstance(v, int) or v < 0:
            raise ValueError(f"verify_every must be a whole number of frames >= 0 (0: never), got {v!r}")
        f = self.min_mass_fraction
        if not (isinstance(f, (int, float)) and 0.0 <= f <= 1.0):
            raise ValueError(f"min_mass_fraction must be in [0, 1], got {f!r}")
        for name in ("max_mass_ratio", "max_area_ratio", "max_aspect_ratio", "max_verify_area_ratio"):
            k = getattr(self, name)
            if not (isinstance(k, (int, float)) and k > 1.0) or math.isnan(k):
                raise ValueError(f"{name} must be a number > 1 (inf disables), got {k!r}")
        m = self.border_margin_px
        if m is not None and (isinstance(m, bool) or not isinstance(m, int) or m < 0):
            raise ValueError(f"border_margin_px must be an integer >= 0 or None, got {m!r}")
        n = self.min_window_px
        if isinstance(n, bool) or not isinstance(n, int) or n < 0:
            raise ValueError(f"min_window_px must be an integer >= 0, got {n!r}")

    def check(self, result: TrackResult, previous: Box, reference_mass: float,
              image_shape: Sequence[int], reference_area: float = 0.0,
              confidence_floor: float = 0.0, detection: Optional[Box] = None) -> dict[str, str]:
        """The selector's rule, one frame: the criteria ``result`` fails, as
        ``{flag: explanation}``; empty: keep the tracker's box, otherwise the detector runs.

        previous: the tracker's box on the previous frame; reference_mass, reference_area:
        its mass and box area (px^2) at the last (re)initialisation (0 disables the
        criteria that use them); confidence_floor: the tracker's own floor for its
        :attr:`TrackResult.confidence`; detection: the detector's fused box on a
        verification frame (``verify_every``), None otherwise.

        Flags: ``no_mass``, ``low_mass``, ``high_mass``, ``area_jump``, ``aspect_jump``, ``border``,
        ``collapsed``, ``shrunk``, ``low_confidence``, ``drift``."""
        out: dict[str, str] = {}
        if result.confidence < confidence_floor:
            out["low_confidence"] = (f"tracker confidence {result.confidence:.2f} < its floor "
                                     f"{confidence_floor:g}")
        if self.min_area_fraction > 0 and reference_area > 0 \
                and box_area(result.box) < self.min_area_fraction * reference_area:
            out["shrunk"] = (f"box area {box_area(result.box):.0f} px^2 < {self.min_area_fraction:g} x "
                             f"{reference_area:.0f} at initialisation")
        if detection is not None and iou(detection, result.box) < self.min_verify_iou:
            out["drift"] = (f"detection {tuple(detection)} overlaps the box by IoU "
                            f"{iou(detection, result.box):.2f} < {self.min_verify_iou:g}")
        elif detection is not None and box_area(result.box) > 0:
            r, k = box_area(detection) / box_area(result.box), self.max_verify_area_ratio
            if not (1.0 / k <= r <= k):
                out["drift"] = f"detection's area x{r:.2f} the box's (allowed 1/{k:g}..{k:g})"
        x, y, w, h = result.box
        H, W = int(image_shape[0]), int(image_shape[1])
        if "no_mass" in result.flags:
            out["no_mass"] = "no target colour left near the window"
        if self.min_mass_fraction > 0 and reference_mass > 0 \
                and result.mass < self.min_mass_fraction * reference_mass:
            out["low_mass"] = (f"mass {result.mass:.0f} < {self.min_mass_fraction:g} x "
                               f"reference {reference_mass:.0f}")
        if reference_mass > 0 and result.mass > self.max_mass_ratio * reference_mass:
            out["high_mass"] = (f"mass {result.mass:.0f} > {self.max_mass_ratio:g} x "
                                f"reference {reference_mass:.0f} (merged with a same-hue object?)")
        pa, na = box_area(previous), box_area(result.box)
        k = self.max_area_ratio
        if pa > 0 and na > 0 and not (1.0 / k <= na / pa <= k):
            out["area_jump"] = f"window area x{na / pa:.2f} in one frame (allowed 1/{k:g}..{k:g})"
        if previous[2] > 0 and previous[3] > 0 and w > 0 and h > 0:
            r = (w / h) / (previous[2] / previous[3])
            k = self.max_aspect_ratio
            if not (1.0 / k <= r <= k):
                out["aspect_jump"] = f"window aspect x{r:.2f} in one frame (allowed 1/{k:g}..{k:g})"
        m = self.border_margin_px
        if m is not None and (x <= m or y <= m or x + w >= W - m or y + h >= H - m):
            out["border"] = f"window {result.box} within {m} px of the {W} x {H} image edge"
        if min(w, h) < self.min_window_px:
            out["collapsed"] = f"window {w} x {h} px smaller than {self.min_window_px} px"
        return out


@dataclass(frozen=True)
class Selection:
    """The selector's answer for one frame.

    box: the target box ``(x, y, w, h)`` in pixels, or None when the target is lost.
    source: ``"detector"`` (fused detection; the tracker was (re)initialised on it),
        ``"tracker"`` (CAMShift window) or ``"none"`` (lost).
    reason: a human-readable why.
    flags: the criteria that fired on this frame (see :meth:`SelectorCriteria.check`), plus
        ``"first_frame"``, ``"retry"`` (detector re-run while lost), ``"detector_miss"``,
        ``"no_colour"`` (the detected box held no trustworthy colour).
    mass: back-projection mass in the tracker's window (None when not tracking).
    track: the tracker's result on this frame, if it ran.
    detection: the fused detector box on frames where the detector found the target.
    """

    box: Optional[Box]
    source: str
    reason: str
    flags: frozenset = field(default_factory=frozenset)
    mass: Optional[float] = None
    track: Optional[TrackResult] = None
    detection: Optional[Box] = None


class TargetSelector:
    """The paper's vision target selector: the detector at the first frame and whenever
    the tracker's result fails a :class:`SelectorCriteria` check (lost, or the target
    partly hidden); CAMShift otherwise.

    detector: a detector block, ``detect(image) -> list[(x, y, w, h)]`` (or a plain callable;
        :class:`matfly_core.blocks.DetectorBlock`).
    tracker: a tracker block, ``init(image, box) -> TrackResult`` and ``update(image) ->
        TrackResult`` (:class:`matfly_core.blocks.TrackerBlock`; default: a
        :class:`CamShiftTracker` with the cv2 back-end).
    criteria: :class:`SelectorCriteria`.
    fuse: ``fuse(boxes) -> box | None``, the many-detections-to-one rule (default
        :func:`largest_box`; the paper's max/average fusions are
        ``matfly_core.detect.detector.fuse_boxes``).
    report: which box a detector frame reports. ``"window"`` (default): the tracker's
        window after it was (re)initialised on the detection, so the box stream stays in
        one measure: a CAMShift window is +-2 sigma of the colour blob + 2 px, 1.46 +- 0.13
        times the area of the tight box on the rendered car over the double lane change,
        and the area loop of the reference generator would see that jump at every
        re-detection. ``"detection"``: the fused detection itself (``Selection.detection``
        holds it in both modes).

    Every frame in ``"track"`` the tracker runs and :meth:`SelectorCriteria.check` decides
    (the detector runs as well on every ``criteria.verify_every``-th tracked frame, and a
    failed check then starts the tracker again on that detection).

    States: ``"search"`` (no target: the next frame runs the detector) and ``"track"``.
    On a detector miss the frame is reported as ``source="none"`` and the next frame
    runs the detector again.
    """

    def __init__(self, detector, tracker=None, criteria: SelectorCriteria = SelectorCriteria(),
                 fuse: Callable[[Sequence], Optional[Box]] = largest_box,
                 report: str = "window") -> None:
        if not (hasattr(detector, "detect") or callable(detector)):
            raise ValueError("detector must have a detect(image) method or be callable")
        if not isinstance(criteria, SelectorCriteria):
            raise ValueError(f"criteria must be SelectorCriteria, got {type(criteria).__name__}")
        if report not in ("window", "detection"):
            raise ValueError(f"report must be 'window' or 'detection', got {report!r}")
        self.report = report
        if not callable(fuse):
            raise ValueError(f"fuse must be a callable fuse(boxes) -> box | None, got {fuse!r}")
        self.detector = detector
        self.tracker = tracker if tracker is not None else CamShiftTracker()
        self.criteria = criteria
        self.fuse = fuse
        self.reset()

    def reset(self) -> None:
        """Forget the target: the next frame runs the detector."""
        self.state = "search"
        self.window: Optional[Box] = None
        self.reference_mass = 0.0
        self.reference_area = 0.0
        self.frames = 0
        self.tracked = 0

    def _detect(self, image: np.ndarray) -> list:
        det = self.detector.detect if hasattr(self.detector, "detect") else self.detector
        return list(det(image))

    def _fused(self, image: np.ndarray) -> tuple[Optional[Box], str]:
        """The detector's fused box on ``image`` (clipped to it) or None, and why not."""
        boxes = self._detect(image)
        box = self.fuse(boxes) if boxes else None
        miss = "detector found nothing"
        if box is not None:
            try:
                box = clip_box(_round_box(box), image.shape, name="fused detection")
            except ValueError as err:
                box, miss = None, f"unusable detection: {err}"
        return box, miss

    def _acquire(self, image: np.ndarray, why: str, flags: set,
                 found: Optional[tuple[Optional[Box], str]] = None) -> Selection:
        box, miss = found if found is not None else self._fused(image)
        if box is None:
            self.state, self.window = "search", None
            flags.add("detector_miss")
            return Selection(None, "none", f"lost ({why}): {miss}", frozenset(flags))
        try:
            res = self.tracker.init(image, box)
        except EmptyHistogramError:
            self.state, self.window = "search", None
            flags.add("no_colour")
            return Selection(None, "none", f"lost ({why}): detected box {box} has no trackable colour",
                             frozenset(flags))
        self.state, self.window, self.reference_mass = "track", res.box, res.mass
        self.reference_area, self.tracked = box_area(res.box), 0
        out = res.box if self.report == "window" else box
        return Selection(out, "detector", f"{why}: detector, tracker initialised",
                         frozenset(flags), mass=res.mass, track=res, detection=box)

    def step(self, image: ArrayLike) -> Selection:
        """Process one frame (RGB uint8 (H, W, 3)) and say where the target is."""
        img = check_image(image)
        first = self.frames == 0
        self.frames += 1
        if self.state == "search":
            if first:
                return self._acquire(img, "first frame", {"first_frame"})
            return self._acquire(img, "retry after loss", {"retry"})
        res = self.tracker.update(img)
        self.tracked += 1
        found = None
        every = self.criteria.verify_every
        if every and self.tracked % every == 0:
            found = self._fused(img)
        failed = self.criteria.check(res, self.window, self.reference_mass, img.shape,
                                     self.reference_area, float(getattr(self.tracker, "confidence_floor", 0.0)),
                                     None if found is None else found[0])
        if not failed:
            self.window = res.box
            return Selection(res.box, "tracker", "tracking", frozenset(), mass=res.mass, track=res,
                             detection=None if found is None else found[0])
        why = "re-detect: " + "; ".join(failed.values())
        sel = self._acquire(img, why, set(failed), found)
        return Selection(sel.box, sel.source, sel.reason, sel.flags, sel.mass,
                         res if sel.track is None else sel.track, sel.detection)
