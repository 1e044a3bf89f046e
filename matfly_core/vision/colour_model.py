"""The target's colour model: hue histograms (min-max or ratio), the colour mask, back-projection.

Two back-ends of each step: OpenCV's (``cv2.calcHist``, ``cv2.calcBackProject``) and a numpy
re-implementation for the chapter; the tests check that both agree.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Optional

import cv2
import numpy as np
from numpy.typing import ArrayLike

from ..block_data import Box
from ..common.boxes import clip_box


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
