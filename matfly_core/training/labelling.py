"""Auto-labelling: find the car's box in every positive image without a person clicking.

The paper's pipeline (section "Bounding box selection", Fig. 7):

    RGB -> grayscale -> threshold (Balanced Histogram Thresholding) -> foreground mask
        -> 8-connected component labelling -> the blob that matches size and intensity
        criteria -> its bounding box (x, y, w, h) and centroid

This module writes each step as a small function so the chapter can show it, plus:

* three thresholds: ``bth`` (dos Anjos & Shahbazkia 2008, written here from their
  description), ``otsu`` (OpenCV), ``fixed`` (what MAT-Fly's code really did: gray < 100
  and hole filling);
* the foreground side is *decided* per image, not assumed (see :func:`decide_foreground`);
* component labelling by OpenCV in the pipeline and a short two-pass union-find version
  for teaching (:func:`label_components_two_pass`, checked equal to OpenCV's by the tests);
* :func:`label_dataset` writes ``labels_auto.csv`` beside ``labels_truth.csv`` and
  :func:`score_labels` measures the boxes against the renderer's truth.

Threshold convention everywhere: a threshold ``t`` splits the gray levels into the dark
class ``gray <= t`` and the bright class ``gray > t`` (the convention of
``cv2.threshold``).
"""
from __future__ import annotations

import argparse
import csv
import io
import json
import os
import time
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path

import cv2
import numpy as np
from scipy import ndimage

from ..common.boxes import iou
from ..common.io import atomic_write_text, check_writable, json_text, read_image
from ..common.workers import worker_pool

__all__ = [
    "METHODS", "LabelParams", "LabelResult", "to_gray", "gray_histogram",
    "balanced_histogram_threshold", "denoise_gray", "DENOISERS", "channel_image", "CHANNELS", "otsu_threshold", "fixed_threshold", "threshold_image",
    "multilevel_thresholds", "band_image", "clear_border", "fill_holes", "roi_window", "FOREGROUNDS",
    "decide_foreground", "foreground_mask", "connected_components",
    "label_components_two_pass", "blob_table", "select_blob", "label_image",
    "iou", "label_dataset", "score_labels", "read_boxes_csv", 
]

#: the threshold methods, in the order the chapter compares them
METHODS = ("bth", "otsu", "fixed")

#: ways of deciding the foreground
FOREGROUNDS = ("border", "centre", "dark", "bright")

#: MAT-Fly's fixed gray threshold (dark objects: gray < 100)
MATFLY_FIXED_GRAY = 100

#: the channels the pipeline may threshold (:func:`channel_image`)
CHANNELS = ("gray", "value")

#: the denoising steps that may run on the gray image before the thresholds
DENOISERS = ("none", "median", "bilateral", "open_close")


# ============================================================================ parameters
@dataclass(frozen=True)
class LabelParams:
    """Parameters of the auto-labelling pipeline (defaults justified in the chapter).

    method: "bth", "otsu" or "fixed" (the threshold). Default "otsu": on the randomised
        set (any paint, sun, camera effects) Balanced Histogram Thresholding's fulcrum
        degenerates when one side of a class's histogram is nearly empty (a few dark
        tyre pixels far below the asphalt): the class is never split and the car stays in
        the road's band (measured on every third positive of the seed-0 randomised set,
        median 3 x 3 denoising, gray then value: BTH 2.6 % missed, Otsu 0.2 %). On the
        paper's clean set the two are about the same (chapter 03).
    denoise: the step that smooths sensor noise before the thresholds (:data:`DENOISERS`,
        :func:`denoise_gray`). Default "median": noise spreads each face's gray level
        into a wide peak that the thresholds cut through, so the car's band breaks into
        specks that touch the road's band. Measured on the same frames (Otsu, gray then
        value; missed / median IoU): none 1.8 % / 0.907 (2.7 % / 0.870 at noise sigma 4-8),
        median 3 px 0.2 % / 0.942, median 5 px 0.3 % / 0.939, open-close 3 px 0.2 % /
        0.919, bilateral 5 px (gray only) 12.8 % / 0.937: the median keeps the edges that
        the box is measured on, the opening rounds the car's corners off.
    denoise_px: the median's (or opening's, or bilateral filter's) window, odd, pixels (3).
    channels: the channel images the pipeline runs on (:data:`CHANNELS`); the channel whose
        chosen blob is largest and fullest wins (:func:`label_image`). Default ("gray",
        "value"): the paper's gray image and the value channel max(R, G, B), where a red or
        blue paint of the asphalt's gray (0.299 R + 0.587 G + 0.114 B) is bright. Measured on
        the frames above: gray alone missed red 7.9 %, blue 6.4 %, beige 5.6 %, all 1.6 %;
        the value channel when the gray one finds nothing: 0.0 / 0.0 / 0.0 / 0.2 % missed but
        red boxes of median IoU 0.74 (the gray image finds the glass and roof only, in top
        views); the value channel's blob when it scores 1.5 times the gray one's (else the
        paper's gray): 0.2 % missed, median IoU red 0.90, blue 0.94, all paints >= 0.90,
        boxes with IoU < 0.5 17.5 -> 13.2 % (equal scores: 13.4 %, but the blue car through
        noise sigma 6 lost 4 of 16 hemisphere views to a larger blob of the noisier value
        channel).
    levels: how many times the threshold is applied recursively inside each class
        (1 = the paper's two classes; 3 = up to 8 gray bands). A class is split again only
        when its two halves differ by at least ``min_split`` gray levels. The "fixed" method
        is always MAT-Fly's one threshold (gray < 100). Why more than two classes: the car
        is painted, glazed and shaded, so its pixels lie on both sides of the road's gray
        (measured in the chapter); no single threshold puts the whole car on one side.
    min_split: smallest difference of the mean gray of the two halves, gray levels, for a
        class to be split again (12: the road's own patches differ by ~3, the grass's by ~10,
        the car's lit roof and the road by ~17).
    foreground: how the foreground is decided:
        "border" (default) -- every 8-connected region of one gray band that touches the
        image border is background (road, grass and sky go on beyond the frame), the rest
        is foreground: the car is whole inside the frame because the camera aims at it from
        15 m (it spans at most ~1/3 of the image);
        "centre" -- the band under the image centre is the foreground (the camera aims at
        the car), the paper's reading with ``levels=1``;
        "dark" / "bright" -- the darkest / brightest band (assumed, MAT-Fly's "dark").
    centre_patch: side of the central square used by "centre", as a fraction of the
        shorter image side (0.04: 12 px at 300 px).
    roi_frac: the pipeline looks only at the central window of this fraction of each image
        side (0.6: 240 x 180 px at 400 x 300). The camera aims at the car, which spans at
        most ~120 px of a 400 x 300 image at 15 m, so it lies whole inside; what is left
        out (far trees, the horizon, the road's far end) can only confuse. 1 = whole image.
    open_px: size of the square structuring element of a morphological open done before
        the close, pixels (3); 0 or 1 turns it off. It cuts lines one or two pixels thin
        (lane markings, the road's edge, a tree's trunk) that would tie the car to the road
        or to a tree behind it; the chosen blob's box is then measured on the mask before
        the open, within ``open_px`` of the blob, so the car keeps its own thin rims.
    close_frac: size of the elliptic structuring element of the morphological close, as a
        fraction of the shorter image side (0.04: 12 px at 300 px); 0 turns it off. The close
        joins the car's parts (roof, windows, wheels, shaded sides) across gaps where some
        of its pixels have the gray of the road and went to the background. The sizes 3 px
        and 0.04 came from a scan over open 0-7 px and close 0-0.06 on every third positive
        of the seed-0 dataset (chapter 03), and are checked on a dataset of another seed.
    fill_holes: fill the holes of the foreground (``scipy.ndimage.binary_fill_holes``):
        car pixels enclosed by car pixels belong to the car whatever their gray.
    min_area_frac, max_area_frac: blob area range as a fraction of the image (0.002-0.35:
        the car at 15 m covers about 1-6 % of a 45-degree image; specks of a few hundred
        pixels and ground- or sky-sized regions are rejected).
    max_centre_dist: largest distance of the blob's box centre from the image centre, as a
        fraction of the image diagonal (0.15): the camera aims at the car.
    min_contrast: intensity criterion: smallest mean absolute difference, gray levels,
        between the blob's pixels and the median gray of a ring around its box (8): an
        object stands out of its surroundings; a patch of grass of a slightly other shade
        does not.
    reuse_previous: when a frame fails, give it the previous frame's box (MAT-Fly's
        behaviour, off by default: a failure is recorded as a failure).
    """

    method: str = "otsu"
    denoise: str = "median"
    denoise_px: int = 3
    channels: tuple[str, ...] = ("gray", "value")
    levels: int = 7
    min_split: float = 12.0
    foreground: str = "border"
    centre_patch: float = 0.04
    roi_frac: float = 0.6
    open_px: int = 3
    close_frac: float = 0.04
    fill_holes: bool = True
    min_area_frac: float = 0.002
    max_area_frac: float = 0.35
    max_centre_dist: float = 0.15
    min_contrast: float = 8.0
    reuse_previous: bool = False

    def __post_init__(self) -> None:
        if self.method not in METHODS:
            raise ValueError(f"labelling method must be one of {', '.join(METHODS)}, got {self.method!r}")
        if self.denoise not in DENOISERS:
            raise ValueError(f"denoise must be one of {', '.join(DENOISERS)}, got {self.denoise!r}")
        if isinstance(self.denoise_px, bool) or not isinstance(self.denoise_px, (int, np.integer)) \
                or not 1 <= self.denoise_px <= 31 or self.denoise_px % 2 == 0:
            raise ValueError(f"denoise_px must be an odd whole number of pixels in 1..31, got {self.denoise_px!r}")
        if not self.channels or any(c not in CHANNELS for c in self.channels):
            raise ValueError(f"channels must name one or more of {', '.join(CHANNELS)}, got {self.channels!r}")
        object.__setattr__(self, "channels", tuple(self.channels))
        if self.foreground not in FOREGROUNDS:
            raise ValueError(f"foreground must be one of {', '.join(FOREGROUNDS)}, got {self.foreground!r}")
        if isinstance(self.levels, bool) or not isinstance(self.levels, (int, np.integer)) \
                or not 1 <= self.levels <= 7:
            raise ValueError(f"levels must be a whole number in 1..7, got {self.levels!r}")
        for name in ("centre_patch", "roi_frac", "close_frac", "min_area_frac", "max_area_frac", "max_centre_dist"):
            v = getattr(self, name)
            if not (np.isfinite(v) and 0.0 <= v <= 1.0):
                raise ValueError(f"{name} must be a fraction in [0, 1], got {v!r}")
        if not self.min_area_frac < self.max_area_frac:
            raise ValueError(f"min_area_frac ({self.min_area_frac}) must be below max_area_frac "
                             f"({self.max_area_frac})")
        for name in ("min_contrast", "min_split"):
            v = getattr(self, name)
            if not (np.isfinite(v) and v >= 0):
                raise ValueError(f"{name} must be >= 0 gray levels, got {v!r}")

    @classmethod
    def paper(cls, method: str = "bth", **kw) -> "LabelParams":
        """The paper's two-class pipeline: one threshold of the gray image, no denoising,
        the side under the image centre."""
        kw = {"denoise": "none", "channels": ("gray",), **kw}
        return cls(method=method, levels=1, foreground="centre", **kw)


def to_gray(rgb: np.ndarray) -> np.ndarray:
    """RGB (H, W, 3) uint8 -> gray (H, W) uint8 with OpenCV's weights
    Y = 0.299 R + 0.587 G + 0.114 B (ITU-R BT.601), rounded."""
    rgb = np.asarray(rgb)
    if rgb.ndim == 2:
        return rgb.astype(np.uint8, copy=False)
    if rgb.ndim != 3 or rgb.shape[2] != 3 or rgb.dtype != np.uint8:
        raise ValueError(f"to_gray needs an (H, W, 3) uint8 RGB image, got shape {rgb.shape} {rgb.dtype}")
    return cv2.cvtColor(np.ascontiguousarray(rgb), cv2.COLOR_RGB2GRAY)


def denoise_gray(gray: np.ndarray, method: str = "median", size: int = 5) -> np.ndarray:
    """The gray image with sensor noise smoothed before the thresholds.

    "median": the median of each ``size`` x ``size`` window (removes noise and keeps
    edges); "bilateral": a ``size``-px bilateral filter (weights fall off with distance and
    with gray difference, sigma 25 levels: smooths flat areas, not edges);
    "open_close": a gray-level morphological opening then closing with a ``size`` square
    (removes bright then dark specks smaller than the square); "none": unchanged.
    """
    if method not in DENOISERS:
        raise ValueError(f"denoise method must be one of {', '.join(DENOISERS)}, got {method!r}")
    g = np.ascontiguousarray(gray, dtype=np.uint8)
    if method == "none" or size <= 1:
        return g
    if method == "median":
        return cv2.medianBlur(g, int(size))
    if method == "bilateral":
        return cv2.bilateralFilter(g, int(size), 25.0, float(size))
    se = np.ones((int(size), int(size)), np.uint8)
    return cv2.morphologyEx(cv2.morphologyEx(g, cv2.MORPH_OPEN, se), cv2.MORPH_CLOSE, se)


def gray_histogram(gray: np.ndarray) -> np.ndarray:
    """Counts (256,) int64 of each gray level 0..255."""
    g = np.ascontiguousarray(gray, dtype=np.uint8)
    return cv2.calcHist([g], [0], None, [256], [0, 256]).ravel().astype(np.int64)


def balanced_histogram_threshold(hist: np.ndarray) -> int:
    """Balanced Histogram Thresholding (dos Anjos & Shahbazkia, 2008) of a histogram.

    The histogram is a beam on a fulcrum placed at the middle of its non-empty range.
    While the two ends have not met: the heavier side loses its outermost bin (the beam
    is trimmed from that end) and, when the middle of the remaining range moves past the
    fulcrum, the fulcrum follows it and its bin changes sides. When the ends meet, the
    fulcrum is the threshold: class "dark" is ``level <= t``.

    hist: counts per level (1-D, any length, non-negative). Returns the threshold level.
    """
    h = np.asarray(hist, dtype=np.int64).ravel()
    if h.size == 0 or np.any(h < 0):
        raise ValueError("histogram must be a non-empty array of non-negative counts")
    nz = np.flatnonzero(h)
    if nz.size == 0:
        raise ValueError("histogram is empty (no pixels)")
    i_s, i_e = int(nz[0]), int(nz[-1])
    if i_s == i_e:
        return i_s
    i_m = (i_s + i_e) // 2                       # the fulcrum
    w_l = int(h[i_s:i_m + 1].sum())              # weight on the left (levels <= fulcrum)
    w_r = int(h[i_m + 1:i_e + 1].sum())          # weight on the right
    hl = h.tolist()                              # plain ints: the loop is ~256 steps of Python
    while i_s < i_e:
        if w_r > w_l:                            # right is heavier: trim its end
            w_r -= hl[i_e]
            i_e -= 1
            if (i_s + i_e) // 2 < i_m:           # middle moved left: fulcrum bin goes right
                w_r += hl[i_m]
                w_l -= hl[i_m]
                i_m -= 1
        else:                                    # left is heavier (or equal): trim its start
            w_l -= hl[i_s]
            i_s += 1
            if (i_s + i_e) // 2 > i_m:           # middle moved right: next bin goes left
                w_l += hl[i_m + 1]
                w_r -= hl[i_m + 1]
                i_m += 1
    return int(i_m)


def otsu_threshold(gray: np.ndarray) -> int:
    """Otsu's threshold by OpenCV (``cv2.THRESH_OTSU``): dark class ``gray <= t``."""
    t, _ = cv2.threshold(np.ascontiguousarray(gray, dtype=np.uint8), 0, 255,
                         cv2.THRESH_BINARY + cv2.THRESH_OTSU)
    return int(t)


def fixed_threshold(gray: np.ndarray | None = None) -> int:
    """MAT-Fly's fixed threshold: dark objects have gray < 100, i.e. ``gray <= 99``."""
    return MATFLY_FIXED_GRAY - 1


def threshold_image(gray: np.ndarray, method: str = "bth") -> tuple[int, np.ndarray]:
    """``(t, hist)``: the threshold of ``method`` and the gray histogram (for plotting)."""
    hist = gray_histogram(gray)
    if method == "bth":
        t = balanced_histogram_threshold(hist)
    elif method == "otsu":
        t = otsu_threshold(gray)
    elif method == "fixed":
        t = fixed_threshold(gray)
    else:
        raise ValueError(f"threshold method must be one of {', '.join(METHODS)}, got {method!r}")
    return t, hist


def _otsu_of_hist(hist: np.ndarray, lo: int) -> int:
    """Otsu's threshold of the levels lo..lo+len(hist)-1, by OpenCV on a synthetic image
    holding exactly those counts (same result as on the pixels themselves)."""
    levels = np.repeat(np.arange(lo, lo + len(hist), dtype=np.uint8), hist.astype(np.intp))
    t, _ = cv2.threshold(levels.reshape(-1, 1), 0, 255, cv2.THRESH_BINARY + cv2.THRESH_OTSU)
    return int(t)


def multilevel_thresholds(gray: np.ndarray, method: str = "bth", levels: int = 3,
                          min_split: float = 12.0, hist: np.ndarray | None = None) -> list[int]:
    """Thresholds (sorted) from applying ``method`` recursively: first on the whole
    histogram, then inside each of the two classes, ``levels`` deep. A class is split only
    when its halves' mean gray differ by at least ``min_split`` levels. Band k of the result
    holds the levels ``t[k-1] < g <= t[k]``. "fixed" gives MAT-Fly's single threshold."""
    h = gray_histogram(gray) if hist is None else np.asarray(hist, dtype=np.int64)
    if method == "fixed":
        return [fixed_threshold()]
    if method not in ("bth", "otsu"):
        raise ValueError(f"threshold method must be one of {', '.join(METHODS)}, got {method!r}")
    lv = np.arange(256, dtype=np.float64)
    out: list[int] = []

    def split(lo: int, hi: int, depth: int, first: bool) -> None:
        sub = h[lo:hi + 1]
        if depth == 0 or np.count_nonzero(sub) < 2:
            return
        if method == "bth":
            t = lo + balanced_histogram_threshold(sub)
        else:
            t = otsu_threshold(gray) if first else _otsu_of_hist(sub, lo)
        left, right = h[lo:t + 1], h[t + 1:hi + 1]
        if left.sum() == 0 or right.sum() == 0:
            return
        ml = float(left @ lv[lo:t + 1]) / left.sum()
        mr = float(right @ lv[t + 1:hi + 1]) / right.sum()
        if not first and mr - ml < min_split:
            return
        out.append(int(t))
        split(lo, t, depth - 1, False)
        split(t + 1, hi, depth - 1, False)

    split(0, 255, int(levels), True)
    return sorted(out)


def band_image(gray: np.ndarray, thresholds: list[int]) -> np.ndarray:
    """Band index (H, W) uint8 of every pixel: 0 for ``g <= t[0]``, k for ``t[k-1] < g <= t[k]``."""
    lut = np.searchsorted(np.asarray(sorted(thresholds), dtype=np.int64), np.arange(256), side="left")
    return lut.astype(np.uint8)[np.asarray(gray, dtype=np.uint8)]


def decide_foreground(gray: np.ndarray, t: int, centre_patch: float = 0.04) -> str:
    """The paper's two classes: which side of threshold ``t`` is the car, "dark" or "bright".

    Rule: the side in which the image centre falls. Every positive image is taken with the
    camera aimed at the car's centre, so the centre of the image lies on the car. A small
    central square is used instead of one pixel, and the side holding most of its pixels
    wins (a tie goes to the side with fewer pixels in the whole image: in a 45-degree view
    from 15 m the car is the smaller class).
    """
    g = np.asarray(gray)
    H, W = g.shape
    half = max(1, int(round(centre_patch * min(H, W) / 2)))
    cy, cx = H // 2, W // 2
    patch = g[max(0, cy - half):cy + half, max(0, cx - half):cx + half]
    dark = int(np.count_nonzero(patch <= t))
    bright = patch.size - dark
    if dark != bright:
        return "dark" if dark > bright else "bright"
    n_dark = int(np.count_nonzero(g <= t))
    return "dark" if n_dark <= g.size - n_dark else "bright"


def clear_border(bands: np.ndarray) -> np.ndarray:
    """Foreground mask: the pixels whose 8-connected region of equal band does not touch the
    image border (Matlab's ``imclearborder`` applied to every band)."""
    b = np.asarray(bands, dtype=np.uint8)
    H, W = b.shape
    ring = np.concatenate([b[0], b[-1], b[1:-1, 0], b[1:-1, -1]])
    on_border = np.bincount(ring, minlength=256) > 0
    present = np.bincount(b.ravel(), minlength=256) > 0
    fg = np.zeros((H, W), dtype=bool)
    for k in np.flatnonzero(present):
        sel = b == k
        if not on_border[k]:                     # no region of this band reaches the border
            fg |= sel
            continue
        n, lab = cv2.connectedComponents(sel.view(np.uint8), connectivity=8, ltype=cv2.CV_32S)
        keep = np.ones(n, dtype=bool)
        keep[0] = False
        keep[np.concatenate([lab[0], lab[-1], lab[:, 0], lab[:, -1]])] = False
        if keep.any():
            fg |= keep[lab]
    return fg


def fill_holes(mask: np.ndarray) -> np.ndarray:
    """The mask with its holes filled: background pixels that the outside cannot reach
    through 4-connected background (the same result as ``scipy.ndimage.binary_fill_holes``,
    by one OpenCV flood fill from outside the image)."""
    m = np.asarray(mask).astype(np.uint8)
    H, W = m.shape
    pad = np.zeros((H + 2, W + 2), dtype=np.uint8)
    pad[1:-1, 1:-1] = m
    cv2.floodFill(pad, None, (0, 0), 2, flags=4)
    return (pad[1:-1, 1:-1] != 2)


def foreground_mask(gray: np.ndarray, thresholds, mode: str = "border",
                    centre_patch: float = 0.04) -> np.ndarray:
    """Boolean foreground mask from the thresholds (one int or a list) and a ``mode`` of
    :data:`FOREGROUNDS` (see :class:`LabelParams`)."""
    ts = [int(thresholds)] if np.isscalar(thresholds) else sorted(int(t) for t in thresholds)
    g = np.asarray(gray, dtype=np.uint8)
    if not ts:                                   # one single band: nothing stands out
        return np.zeros(g.shape, dtype=bool)
    b = band_image(g, ts)
    if mode == "border":
        return clear_border(b)
    if mode == "dark":
        return b == 0
    if mode == "bright":
        return b == len(ts)
    if mode == "centre":
        H, W = g.shape
        half = max(1, int(round(centre_patch * min(H, W) / 2)))
        patch = b[max(0, H // 2 - half):H // 2 + half, max(0, W // 2 - half):W // 2 + half]
        counts = np.bincount(patch.ravel(), minlength=len(ts) + 1)
        best = np.flatnonzero(counts == counts.max())
        if len(best) > 1:                        # tie: the band with fewer pixels overall
            tot = np.bincount(b.ravel(), minlength=len(ts) + 1)
            best = [min(best, key=lambda k: tot[k])]
        return b == int(best[0])
    raise ValueError(f"foreground mode must be one of {', '.join(FOREGROUNDS)}, got {mode!r}")


def connected_components(mask: np.ndarray) -> tuple[int, np.ndarray, np.ndarray, np.ndarray]:
    """8-connected components of a boolean mask by OpenCV.

    Returns ``(n, labels, stats, centroids)`` as ``cv2.connectedComponentsWithStats``:
    label 0 is the background, ``stats[k] = (x, y, w, h, area)``, ``centroids[k] = (cx, cy)``
    (pixel (i, j)'s centre counted at (j, i), OpenCV's convention).
    """
    m = np.ascontiguousarray(mask, dtype=np.uint8)
    n, labels, stats, centroids = cv2.connectedComponentsWithStats(m, connectivity=8, ltype=cv2.CV_32S)
    return int(n), labels, stats, centroids


def label_components_two_pass(mask: np.ndarray) -> tuple[int, np.ndarray]:
    """8-connected component labelling, the classic two-pass algorithm with union-find.

    Pass 1 scans the image row by row; a foreground pixel looks at its four already-visited
    neighbours (W, NW, N, NE): none labelled -> a new provisional label; otherwise it takes
    the smallest one and records that all of them are equivalent (union). Pass 2 replaces
    each provisional label by its set's representative, renumbered 1..n in scan order.
    Returns ``(n_labels_including_background, labels)`` like OpenCV (0 = background).
    Teaching code (pure Python): use :func:`connected_components` for real images.
    """
    m = np.asarray(mask, dtype=bool)
    H, W = m.shape
    labels = np.zeros((H, W), dtype=np.int32)
    parent = [0]                                   # parent[k]: union-find forest, 0 unused

    def find(a: int) -> int:
        root = a
        while parent[root] != root:
            root = parent[root]
        while parent[a] != root:                   # path compression
            parent[a], a = root, parent[a]
        return root

    def union(a: int, b: int) -> None:
        ra, rb = find(a), find(b)
        if ra != rb:
            parent[max(ra, rb)] = min(ra, rb)

    for i in range(H):
        for j in range(W):
            if not m[i, j]:
                continue
            neigh = []
            if j > 0 and labels[i, j - 1]:
                neigh.append(labels[i, j - 1])
            if i > 0:
                for dj in (-1, 0, 1):
                    jj = j + dj
                    if 0 <= jj < W and labels[i - 1, jj]:
                        neigh.append(labels[i - 1, jj])
            if not neigh:
                parent.append(len(parent))
                labels[i, j] = len(parent) - 1
            else:
                k = min(neigh)
                labels[i, j] = k
                for other in neigh:
                    union(k, int(other))
    # pass 2: representative of each set, renumbered in scan order
    remap = np.zeros(len(parent), dtype=np.int32)
    next_label = 1
    roots: dict[int, int] = {}
    for k in range(1, len(parent)):
        r = find(k)
        if r not in roots:
            roots[r] = next_label
            next_label += 1
        remap[k] = roots[r]
    return next_label, remap[labels]


# ============================================================================ blob choice
def _ring(gray: np.ndarray, box: tuple[int, int, int, int], width: int) -> np.ndarray:
    """Gray levels of the ring of ``width`` px around ``box`` (clipped to the image)."""
    H, W = gray.shape
    x, y, w, h = box
    x0, y0 = max(0, x - width), max(0, y - width)
    x1, y1 = min(W, x + w + width), min(H, y + h + width)
    outer = gray[y0:y1, x0:x1]
    keep = np.ones(outer.shape, dtype=bool)
    keep[y - y0:y - y0 + h, x - x0:x - x0 + w] = False
    return outer[keep]


def blob_table(gray: np.ndarray, n: int, labels: np.ndarray, stats: np.ndarray,
               params: LabelParams = LabelParams(), image_area: int | None = None) -> list[dict]:
    """Every blob (label >= 1) with the numbers the criteria look at and whether it passes.

    Each row: label, box (x, y, w, h), area (px), area_frac, centre_dist (box centre to
    image centre / diagonal), mean (gray), ring (median gray of the surroundings),
    contrast (mean |gray - ring| over the blob; NaN when the size or position test already
    failed), has_centre (the image-centre pixel belongs
    to it), ok (passes every criterion).
    """
    H, W = gray.shape
    image_area = H * W if image_area is None else int(image_area)
    diag = float(np.hypot(W, H)) / max(params.roi_frac, 1e-9)
    ring_w = max(2, int(round(0.02 * min(H, W))))
    centre_label = int(labels[H // 2, W // 2])
    if n <= 1:
        return []
    flat_l, flat_g = labels.ravel(), gray.ravel()
    sums = np.bincount(flat_l, weights=flat_g.astype(np.float64), minlength=n)
    rows = []
    for k in range(1, n):
        x, y, w, h, area = (int(v) for v in stats[k])
        area_frac = area / float(image_area)
        if area_frac < params.min_area_frac * 0.25:  # far too small to matter: skip the ring cost
            continue
        bx, by = x + w / 2.0, y + h / 2.0
        dist = float(np.hypot(bx - W / 2.0, by - H / 2.0)) / diag
        mean = float(sums[k] / area)
        size_ok = params.min_area_frac <= area_frac <= params.max_area_frac
        ring = contrast = float("nan")
        if size_ok and dist <= params.max_centre_dist:   # the intensity test only where it matters
            ring_px = _ring(gray, (x, y, w, h), ring_w)
            if ring_px.size:
                ring = float(np.median(ring_px))
                sub = gray[y:y + h, x:x + w][labels[y:y + h, x:x + w] == k].astype(np.float64)
                contrast = float(np.abs(sub - ring).mean())
        ok = bool(size_ok and dist <= params.max_centre_dist and contrast >= params.min_contrast)
        rows.append(dict(label=k, box=(x, y, w, h), area=area, area_frac=area_frac,
                         centre_dist=dist, mean=mean, ring=ring, contrast=contrast,
                         has_centre=(k == centre_label), ok=bool(ok)))
    return rows


def select_blob(rows: list[dict]) -> dict | None:
    """The blob among those passing the criteria: the one under the image centre if it
    passes, else the one whose box centre is nearest the image centre; None if none passes."""
    ok = [r for r in rows if r["ok"]]
    if not ok:
        return None
    for r in ok:
        if r["has_centre"]:
            return r
    return min(ok, key=lambda r: (r["centre_dist"], -r["area"]))


# ============================================================================ one image
@dataclass
class LabelResult:
    """Everything the pipeline computed for one image (for plots and for the CSV).

    box: (x, y, w, h) in pixels or None (not found); centroid: (cx, cy) of the chosen blob
    in pixels (OpenCV's pixel-centre convention, + 0.5 to match the book's) or None.
    threshold: the first (top-level) threshold, the one the paper's Fig. 8 draws;
    thresholds: every threshold of the recursive split (the gray bands).
    """

    box: tuple[int, int, int, int] | None
    centroid: tuple[float, float] | None
    threshold: int
    thresholds: list[int]
    hist: np.ndarray
    gray: np.ndarray
    mask: np.ndarray
    labels: np.ndarray
    blobs: list[dict] = field(default_factory=list)
    chosen: dict | None = None
    roi: tuple[int, int, int, int] = (0, 0, 0, 0)
    channel: str = "gray"

    @property
    def found(self) -> bool:
        return self.box is not None


def roi_window(shape: tuple[int, int], roi_frac: float) -> tuple[int, int, int, int]:
    """The central window ``(x0, y0, x1, y1)`` of ``roi_frac`` of each side of an image of
    ``shape`` (H, W), centred on the image centre."""
    H, W = shape[:2]
    w, h = max(3, int(round(W * roi_frac))), max(3, int(round(H * roi_frac)))
    w, h = min(w, W), min(h, H)
    x0, y0 = (W - w) // 2, (H - h) // 2
    return x0, y0, x0 + w, y0 + h


def _refined_box(raw: np.ndarray, labels: np.ndarray, chosen: dict, open_px: int) -> tuple[int, int, int, int]:
    """Box of the chosen blob plus the foreground pixels (before the open) within ``open_px``
    of it: the open cut the thin lines off, this gives the blob back its own thin rims
    (a wheel's edge, a bumper) without the lines."""
    x, y, w, h = (int(v) for v in chosen["box"])
    if open_px < 2:
        return x, y, w, h
    H, W = labels.shape
    r = int(open_px)
    xa, ya, xb, yb = max(0, x - r), max(0, y - r), min(W, x + w + r), min(H, y + h + r)
    blob = (labels[ya:yb, xa:xb] == chosen["label"]).view(np.uint8)
    near = cv2.dilate(blob, np.ones((2 * r + 1, 2 * r + 1), np.uint8)).astype(bool)
    keep = blob.astype(bool) | (near & raw[ya:yb, xa:xb])
    cols, rows = np.flatnonzero(keep.any(axis=0)), np.flatnonzero(keep.any(axis=1))
    return xa + int(cols[0]), ya + int(rows[0]), int(cols[-1] - cols[0] + 1), int(rows[-1] - rows[0] + 1)


def channel_image(rgb: np.ndarray, channel: str = "gray") -> np.ndarray:
    """The one-channel image the pipeline thresholds: "gray" (:func:`to_gray`, the paper's)
    or "value" (HSV value: the largest of R, G, B, where a saturated paint stands out of
    the grey asphalt it matches in gray). A gray input is its own channel."""
    if channel not in CHANNELS:
        raise ValueError(f"channel must be one of {', '.join(CHANNELS)}, got {channel!r}")
    if np.ndim(rgb) == 2 or channel == "gray":
        return to_gray(rgb)
    return np.ascontiguousarray(np.asarray(rgb, dtype=np.uint8).max(axis=2))


def _blob_score(res: "LabelResult") -> float:
    """How much a channel's chosen blob looks like a whole car: its area, discounted when it
    fills less than half of its box (a lane line glued to a roof, a diagonal road edge)."""
    c = res.chosen
    if c is None:
        return -1.0
    w, h = c["box"][2], c["box"][3]
    return float(c["area"]) * min(1.0, 2.0 * c["area"] / max(1, w * h))


#: a later channel replaces an earlier one only when its blob scores this many times higher
CHANNEL_MARGIN = 1.5


def label_image(rgb: np.ndarray, params: LabelParams = LabelParams()) -> LabelResult:
    """Run the whole pipeline on one RGB (or gray) image, on each of ``params.channels``,
    and keep the first channel's blob unless a later channel finds one where it found none
    or one scoring :data:`CHANNEL_MARGIN` times higher (:func:`_blob_score`: a larger,
    fuller blob). In the gray image a red car of the asphalt's gray shows only its glass
    and roof; in the value channel the whole car.

    The arrays of the result (gray, mask, labels) cover the region of interest
    (``result.roi`` = x0, y0, x1, y1 in the image); boxes are in image pixels.
    """
    best = None
    for ch in (params.channels if np.ndim(rgb) == 3 else params.channels[:1]):
        res = _label_channel(channel_image(rgb, ch), params)
        res.channel = ch
        if best is None or (_blob_score(best) < 0 <= _blob_score(res)) \
                or (_blob_score(best) >= 0 and _blob_score(res) > CHANNEL_MARGIN * _blob_score(best)):
            best = res
    return best


def _label_channel(full: np.ndarray, params: LabelParams) -> "LabelResult":
    """The pipeline on one channel image (H, W) uint8."""
    x0, y0, x1, y1 = roi_window(full.shape, params.roi_frac)
    gray = np.ascontiguousarray(full[y0:y1, x0:x1])
    if params.denoise != "none":
        gray = denoise_gray(gray, params.denoise, params.denoise_px)
    H, W = gray.shape
    t0, hist = threshold_image(gray, params.method)
    ts = multilevel_thresholds(gray, params.method, params.levels, params.min_split, hist=hist)
    mask = foreground_mask(gray, ts, params.foreground, params.centre_patch)
    m8 = mask.view(np.uint8)
    if params.open_px >= 2:
        m8 = cv2.morphologyEx(m8, cv2.MORPH_OPEN, np.ones((params.open_px, params.open_px), np.uint8))
    k = int(round(params.close_frac * min(full.shape)))
    if k >= 2:
        se = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (k | 1, k | 1))
        m8 = cv2.morphologyEx(m8, cv2.MORPH_CLOSE, se, borderType=cv2.BORDER_CONSTANT, borderValue=0)
    if params.fill_holes or params.method == "fixed":
        m8 = fill_holes(m8).view(np.uint8)
    n, labels, stats, centroids = connected_components(m8)
    rows = blob_table(gray, n, labels, stats, params, image_area=full.size)
    chosen = select_blob(rows)
    box = centroid = None
    if chosen is not None:
        bx, by, bw, bh = _refined_box(mask, labels, chosen, params.open_px)
        box = (bx + x0, by + y0, bw, bh)
        cxy = centroids[chosen["label"]]
        centroid = (float(cxy[0]) + 0.5 + x0, float(cxy[1]) + 0.5 + y0)
    return LabelResult(box=box, centroid=centroid, threshold=t0, thresholds=ts, hist=hist,
                       gray=gray, mask=m8.astype(bool), labels=labels, blobs=rows, chosen=chosen,
                       roi=(x0, y0, x1, y1))


# ============================================================================ datasets
AUTO_FIELDS = ["path", "x", "y", "w", "h", "cx", "cy", "found"]


def _auto_csv_name(method: str) -> str:
    return f"labels_auto_{method}.csv"


#: the columns every labels CSV has (``labels_truth.csv``, ``labels_auto*.csv``)
BOX_COLUMNS = ("path", "x", "y", "w", "h")


def read_boxes_csv(path: str | Path, expected_rows: int | None = None,
                   columns: tuple[str, ...] = BOX_COLUMNS) -> list[dict]:
    """Rows of a labels CSV (``labels_truth.csv`` or ``labels_auto*.csv``), with the box as
    a tuple of ints or None (empty x/y/w/h) under key "box".

    The whole file is checked first: ValueError naming the file (and line) when it is
    missing, empty, lacks one of ``columns``, has no rows, a line cut short, a path that
    is empty or a box that is not numbers, or (``expected_rows``) not that many rows."""
    path = Path(path)
    if not path.is_file():
        raise ValueError(f"labels file {str(path)!r} does not exist")
    allowed = f"a CSV with the columns {', '.join(columns)} (as acquire and label write it)"
    try:
        with open(path, newline="", encoding="utf-8") as f:
            reader = csv.DictReader(f)
            head = reader.fieldnames
            if not head:
                raise ValueError(f"labels file {str(path)!r} is empty; allowed: {allowed}")
            missing = [c for c in columns if c not in head]
            if missing:
                raise ValueError(f"labels file {str(path)!r} line 1: column(s) {', '.join(missing)} missing "
                                 f"(it has {', '.join(map(str, head))[:200]}); allowed: {allowed}")
            rows = []
            for r in reader:
                line = reader.line_num
                if None in r or any(r.get(c) is None for c in head):
                    raise ValueError(f"labels file {str(path)!r} line {line}: "
                                     f"{'too many' if None in r else 'too few'} fields (cut short or damaged); "
                                     f"allowed: {allowed}")
                if not r["path"].strip():
                    raise ValueError(f"labels file {str(path)!r} line {line}: the path is empty")
                vals = [r[k] for k in ("x", "y", "w", "h")]
                if any(v == "" for v in vals):
                    r["box"] = None
                else:
                    try:
                        r["box"] = tuple(int(float(v)) for v in vals)
                    except ValueError:
                        raise ValueError(f"labels file {str(path)!r} line {line}: box {vals} is not numbers "
                                         "(allowed: whole pixels, or all four empty)") from None
                rows.append(r)
    except UnicodeDecodeError:
        raise ValueError(f"labels file {str(path)!r} is not text (UTF-8); allowed: {allowed}") from None
    except csv.Error as exc:
        raise ValueError(f"labels file {str(path)!r}: not a valid CSV ({exc})") from None
    if not rows:
        raise ValueError(f"labels file {str(path)!r} has a header but no rows; allowed: {allowed}, one row a frame")
    if expected_rows is not None and len(rows) != expected_rows:
        raise ValueError(f"labels file {str(path)!r} has {len(rows)} rows, but the dataset has {expected_rows} "
                         "positives (meta.json): the file is cut short or from another dataset; acquire the "
                         "dataset again (--force)")
    return rows


def read_truth_checked(root: str | Path) -> list[dict]:
    """``labels_truth.csv`` of the dataset ``root``, checked whole (:func:`read_boxes_csv`)
    and against the number of positives its ``meta.json`` counts (when it has one)."""
    root = Path(root)
    expected = None
    meta = root / "meta.json"
    if meta.is_file():
        try:
            doc = json.loads(meta.read_text(encoding="utf-8"))
        except (ValueError, UnicodeDecodeError):
            raise ValueError(f"{str(meta)!r} is not valid JSON (damaged); acquire the dataset again (--force)") from None
        counts = doc.get("counts") if isinstance(doc, dict) else None
        if isinstance(counts, dict) and "positives" in counts:      # acquire's datasets count their frames
            try:
                expected = int(counts["positives"])
            except (TypeError, ValueError):
                raise ValueError(f"{str(meta)!r}: counts.positives {counts['positives']!r} is not a whole "
                                 "number (damaged); acquire the dataset again (--force)") from None
    return read_boxes_csv(root / "labels_truth.csv", expected_rows=expected)


def _positive_paths(root: Path) -> list[str]:
    truth = root / "labels_truth.csv"
    if truth.is_file():
        return [r["path"] for r in read_truth_checked(root)]
    pos = root / "positives"
    if not pos.is_dir():
        raise ValueError(f"{str(root)!r} is not a dataset folder: no labels_truth.csv and no positives/")
    return [f"positives/{p.name}" for p in sorted(pos.glob("*.png"))]


_JOB: dict = {}   # the labelling job, set before the pool starts


def _init_job(job: dict) -> None:
    """Pool initializer for spawned workers (:func:`.workers.worker_pool`): the job."""
    _JOB.clear()
    _JOB.update(job)


def _label_chunk(span: tuple[int, int]) -> list[tuple]:
    root, paths, params = _JOB["root"], _JOB["paths"], _JOB["params"]
    out = []
    for p in paths[span[0]:span[1]]:
        res = label_image(read_image(root / p, "rgb"), params)
        out.append((res.box, res.centroid))
    return out


def label_dataset(root: str | Path, params: LabelParams = LabelParams(), progress: bool = True,
                  write: bool = True, workers: int | None = None) -> list[dict]:
    """Auto-label every positive of the dataset in ``root``.

    Writes (atomically, only after every image was read) ``labels_auto_<method>.csv`` and,
    for the default method (:class:`LabelParams`), also ``labels_auto.csv`` (the automatic
    labels the trainer reads); columns
    path, x, y, w, h, cx, cy, found (x..cy empty when not found). Returns the rows (in
    the order of ``labels_truth.csv``). A missing or unreadable image raises ValueError and
    writes nothing. workers: processes (default all cores; 1 = this process).
    """
    root = Path(root)
    paths = _positive_paths(root)
    if not paths:
        raise ValueError(f"{str(root)!r} holds no positives to label (positives/ has no PNG)")
    if workers is not None and (isinstance(workers, bool) or not isinstance(workers, int) or workers < 1):
        raise ValueError(f"workers must be a whole number >= 1, got {workers!r}")
    for p in paths:  # fail before any work when something is missing
        if not (root / p).is_file():
            raise ValueError(f"image {str(root / p)!r} listed in the dataset is missing")
    n_workers = max(1, int(workers if workers is not None else (os.cpu_count() or 1)))
    step = 64
    spans = [(s, min(s + step, len(paths))) for s in range(0, len(paths), step)]
    bar = _progress(len(paths), f"label {params.method}", progress)
    results: list[tuple] = []
    _JOB.update(root=root, paths=paths, params=params)
    try:
        if n_workers == 1 or len(spans) <= 1:
            for sp in spans:
                results.extend(_label_chunk(sp))
                bar.update(sp[1] - sp[0])
        else:
            with worker_pool(min(n_workers, len(spans)), _init_job, _JOB) as pool:
                for sp, part in zip(spans, pool.imap(_label_chunk, spans)):
                    results.extend(part)
                    bar.update(sp[1] - sp[0])
    finally:
        _JOB.clear()
        bar.close()
    rows, prev = [], None
    for p, (box, c) in zip(paths, results):
        found = box is not None
        if not found and params.reuse_previous and prev is not None:
            box, c = prev
        if found:
            prev = (box, c)
        rows.append(dict(path=p, box=box, centroid=c, found=found, reused=bool(not found and box is not None)))
    if write:
        text = _auto_csv_text(rows)
        atomic_write_text(root / _auto_csv_name(params.method), text)
        if params.method == LabelParams().method:
            atomic_write_text(root / "labels_auto.csv", text)
    return rows


def _auto_csv_text(rows: list[dict]) -> str:
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(AUTO_FIELDS)
    for r in rows:
        if r["box"] is None:
            w.writerow([r["path"], "", "", "", "", "", "", 0])
        else:
            x, y, bw, bh = r["box"]
            cx, cy = r["centroid"]
            w.writerow([r["path"], x, y, bw, bh, f"{cx:.2f}", f"{cy:.2f}", int(r["found"])])
    return buf.getvalue()


def _progress(total: int, desc: str, enabled: bool):
    try:
        from tqdm.auto import tqdm
        return tqdm(total=total, desc=desc, disable=not enabled, leave=False)
    except ImportError:  # pragma: no cover - tqdm is in environment.txt
        class _Nop:
            def update(self, n=1): pass
            def close(self): pass
        return _Nop()


def score_rows(auto: list[dict], truth: list[dict]) -> dict:
    """Scores of auto boxes against truth boxes (same order, same paths).

    miss_rate: share of positives with no box found; first_failed_index: 0-based index of the
    first such frame (None if none; the paper's "1791th frame" is 1-based); wrong_rate: share
    of found boxes with IoU < 0.5; iou_*: over every positive, a missed frame counting 0
    (or the IoU of the previous frame's box when it was re-used, MAT-Fly's way);
    iou_found_*: over found frames only. Frames whose truth box is empty (car fully hidden)
    are left out and counted in n_no_truth.
    """
    if len(auto) != len(truth):
        raise ValueError(f"auto labels have {len(auto)} rows but the truth has {len(truth)}")
    ious, found_ious, missed, failed_idx, wrong, n_no_truth = [], [], 0, [], 0, 0
    for k, (a, t) in enumerate(zip(auto, truth)):
        if a["path"] != t["path"]:
            raise ValueError(f"row {k}: auto label is for {a['path']!r} but the truth for {t['path']!r}")
        if t["box"] is None:
            n_no_truth += 1
            continue
        found = bool(int(a["found"])) if not isinstance(a["found"], bool) else a["found"]
        v = iou(a["box"], t["box"])          # 0 without a box; a re-used box is scored as is
        ious.append(v)
        if not found:
            missed += 1
            failed_idx.append(k)
            continue
        found_ious.append(v)
        wrong += v < 0.5
    n = len(ious)
    arr, farr = np.asarray(ious), np.asarray(found_ious)
    stat = lambda a, f: float(f(a)) if a.size else float("nan")  # noqa: E731
    return dict(
        n=n, n_no_truth=n_no_truth, missed=missed, miss_rate=missed / n if n else float("nan"),
        first_failed_index=failed_idx[0] if failed_idx else None,
        failed_indices=failed_idx,
        wrong=int(wrong), wrong_rate=wrong / len(found_ious) if found_ious else float("nan"),
        iou_mean=stat(arr, np.mean), iou_median=stat(arr, np.median),
        iou_p5=stat(arr, lambda a: np.percentile(a, 5)),
        iou_found_mean=stat(farr, np.mean), iou_found_median=stat(farr, np.median),
        iou_found_p5=stat(farr, lambda a: np.percentile(a, 5)),
        ious=[round(v, 4) for v in ious],
    )


#: how :func:`score_by_condition` groups the frames: column -> (group name, test of the value)
NOISE_LEVELS = (("clean", lambda v: v == 0), ("noise 0-4", lambda v: 0 < v < 4), ("noise 4-8+", lambda v: v >= 4))


def score_by_condition(auto: list[dict], truth: list[dict]) -> dict:
    """Miss rate and median IoU of the auto labels split by the frames' conditions (the
    condition columns of a randomised dataset's ``labels_truth.csv``): by paint, by body
    and by noise level. Empty when the truth has no condition columns."""
    if not truth or "paint" not in truth[0]:
        return {}
    groups: dict[str, dict[str, list[int]]] = {"paint": {}, "body": {}, "noise": {}}
    for k, t in enumerate(truth):
        groups["paint"].setdefault(t["paint"], []).append(k)
        groups["body"].setdefault(t["body"], []).append(k)
        v = float(t.get("noise_sigma") or 0)
        for name, test in NOISE_LEVELS:
            if test(v):
                groups["noise"].setdefault(name, []).append(k)
    out: dict = {}
    for key, by in groups.items():
        out[key] = {}
        for value, idx in sorted(by.items()):
            s = score_rows([auto[i] for i in idx], [truth[i] for i in idx])
            out[key][value] = {k: s[k] for k in ("n", "missed", "miss_rate", "iou_median", "iou_p5", "wrong_rate")}
    return out


def score_labels(root: str | Path, methods=METHODS, params: LabelParams = LabelParams(),
                 progress: bool = True, relabel: bool = False) -> dict:
    """Label (when ``labels_auto_<method>.csv`` is missing, or ``relabel``) and score every
    method against ``labels_truth.csv``; writes ``scores.json`` and returns it."""
    root = Path(root)
    truth = read_truth_checked(root)
    out = {"dataset": str(root), "params": asdict(params), "methods": {}}
    for m in methods:
        p = replace(params, method=m)
        f = root / _auto_csv_name(m)
        t0 = time.perf_counter()
        if relabel or not f.is_file():
            label_dataset(root, p, progress=progress)
        auto = read_boxes_csv(f, columns=BOX_COLUMNS + ("found",))
        if len(auto) != len(truth) or any(a["path"] != t["path"] for a, t in zip(auto, truth)):
            raise ValueError(f"labels file {str(f)!r} does not match labels_truth.csv ({len(auto)} rows, the "
                             f"truth {len(truth)}, or other paths); label again with --relabel")
        s = score_rows(auto, truth)
        s["by_condition"] = score_by_condition(auto, truth)
        s["seconds"] = time.perf_counter() - t0
        out["methods"][m] = s
    atomic_write_text(root / "scores.json", json_text(out, indent=1))
    return out


def format_scores(scores: dict) -> str:
    """A small text table of :func:`score_labels`'s result."""
    head = ["method", "frames", "missed", "miss rate", "first fail", "wrong", "IoU mean",
            "IoU median", "IoU p5"]
    body = []
    for m, s in scores["methods"].items():
        ff = "-" if s["first_failed_index"] is None else str(s["first_failed_index"])
        body.append([m, str(s["n"]), str(s["missed"]), f"{100 * s['miss_rate']:.2f} %", ff,
                     str(s["wrong"]), f"{s['iou_mean']:.3f}", f"{s['iou_median']:.3f}",
                     f"{s['iou_p5']:.3f}"])
    body.append(["paper", "2626", "215", "8.18 %", "1790", "-", "-", "-", "-"])
    lines = _table(head, body)
    for m, s in scores["methods"].items():
        for key, by in (s.get("by_condition") or {}).items():
            rows = [[f"{m} {key} {v}", str(c["n"]), str(c["missed"]), f"{100 * c['miss_rate']:.2f} %",
                     f"{c['iou_median']:.3f}", f"{c['iou_p5']:.3f}"] for v, c in by.items()]
            lines += [""] + _table(["condition", "frames", "missed", "miss rate", "IoU median", "IoU p5"], rows)
    return "\n".join(lines)


def _table(head: list[str], body: list[list[str]]) -> list[str]:
    widths = [max(len(h), *(len(b[i]) for b in body)) for i, h in enumerate(head)]
    fmt = lambda cells: "  ".join(c.ljust(w) for c, w in zip(cells, widths))  # noqa: E731
    return [fmt(head), fmt(["-" * w for w in widths])] + [fmt(b) for b in body]


# ============================================================================ CLI
def _cmd_label(args: argparse.Namespace) -> int:
    check_writable(args.dir, "dataset folder")
    params = LabelParams(method=args.method, reuse_previous=args.reuse_previous)
    t0 = time.perf_counter()
    rows = label_dataset(args.dir, params, progress=not args.quiet)
    n = len(rows)
    found = sum(r["found"] for r in rows)
    print(f"labelled {n} positives with {args.method}: {found} found, {n - found} not found "
          f"({time.perf_counter() - t0:.1f} s) -> {Path(args.dir) / _auto_csv_name(args.method)}")
    return 0


def _cmd_score(args: argparse.Namespace) -> int:
    check_writable(args.dir, "dataset folder")
    methods = [m.strip() for m in args.methods.split(",") if m.strip()]
    for m in methods:
        if m not in METHODS:
            raise ValueError(f"unknown method {m!r}; allowed: {', '.join(METHODS)}")
    scores = score_labels(args.dir, methods, progress=not args.quiet, relabel=args.relabel)
    slim = {m: {k: v for k, v in s.items() if k not in ("ious", "failed_indices", "by_condition")}
            for m, s in scores["methods"].items()}
    print(json.dumps(slim, indent=1))
    print(format_scores(scores))
    print(f"written {Path(args.dir) / 'scores.json'}")
    return 0
