"""Haar-like features exactly as OpenCV's ``traincascade`` enumerates and evaluates them.

A feature is up to three weighted rectangles ``(x, y, w, h, weight)`` inside the detection
window. OpenCV writes the *whole* area with weight -1 and the inner part(s) with a positive
weight so that the weights balance the areas (two-rectangle: -1 whole, +2 half; three-
rectangle: -1 whole, +3 middle third; four-rectangle: -1 whole, +2 two diagonal quarters).
Its value on a window is ``(sum_r weight_r * rect_sum_r) / nf`` with ``nf`` the window's
normalisation factor (:mod:`.integral`).

Enumeration order (``CvHaarEvaluator::generateFeatures``): for x, for y, for dx >= 1, for
dy >= 1, the types haar_x2, haar_y2, haar_x3, haar_y3, [haar_x4, haar_y4], x2_y2, [x3_y3]
(bracketed: mode CORE/ALL only), each when it fits in the window. For a 48 x 32 window the
BASIC set has 1,145,208 features (:func:`count_haar`), far too many to train on: training
draws a seeded pool (:func:`sample_pool`).

Tilted (45 degree) rectangles are read and evaluated (OpenCV's shipped cascades use them);
the trainer enumerates upright features only (BASIC or CORE).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["HaarFeatures", "enumerate_haar", "count_haar", "sample_pool", "corner_offsets",
           "values_from_columns", "values_at_windows", "HAAR_MODES"]

HAAR_MODES = ("BASIC", "CORE")

# (type name, x-extent factor, y-extent factor, rects as (ox, oy, w, h) in units of dx/dy, weights)
_TYPES = {
    "haar_x2": (2, 1, [(0, 0, 2, 1), (1, 0, 1, 1)], [-1.0, 2.0]),
    "haar_y2": (1, 2, [(0, 0, 1, 2), (0, 1, 1, 1)], [-1.0, 2.0]),
    "haar_x3": (3, 1, [(0, 0, 3, 1), (1, 0, 1, 1)], [-1.0, 3.0]),
    "haar_y3": (1, 3, [(0, 0, 1, 3), (0, 1, 1, 1)], [-1.0, 3.0]),
    "haar_x4": (4, 1, [(0, 0, 4, 1), (1, 0, 2, 1)], [-1.0, 2.0]),
    "haar_y4": (1, 4, [(0, 0, 1, 4), (0, 1, 1, 2)], [-1.0, 2.0]),
    "x2_y2": (2, 2, [(0, 0, 2, 2), (0, 0, 1, 1), (1, 1, 1, 1)], [-1.0, 2.0, 2.0]),
    "x3_y3": (3, 3, [(0, 0, 3, 3), (1, 1, 1, 1)], [-1.0, 9.0]),
}
_ORDER = {"BASIC": ["haar_x2", "haar_y2", "haar_x3", "haar_y3", "x2_y2"],
          "CORE": ["haar_x2", "haar_y2", "haar_x3", "haar_y3", "haar_x4", "haar_y4", "x2_y2", "x3_y3"]}


@dataclass(frozen=True, eq=False)
class HaarFeatures:
    """A set of Haar features (arrays, one row per feature).

    rects: (n, 3, 4) int32 ``x, y, w, h`` in window pixels (unused third rect = zeros);
    weights: (n, 3) float32 (0 for an unused rect); tilted: (n,) bool.
    """

    rects: np.ndarray
    weights: np.ndarray
    tilted: np.ndarray

    def __post_init__(self) -> None:
        n = len(self.rects)
        if self.rects.shape != (n, 3, 4) or self.weights.shape != (n, 3) or self.tilted.shape != (n,):
            raise ValueError(f"HaarFeatures arrays disagree: rects {self.rects.shape}, "
                             f"weights {self.weights.shape}, tilted {self.tilted.shape}")

    def __len__(self) -> int:
        return len(self.rects)

    def subset(self, idx) -> "HaarFeatures":
        idx = np.asarray(idx, dtype=np.int64)
        return HaarFeatures(self.rects[idx], self.weights[idx], self.tilted[idx])

    def fits(self, window: tuple[int, int]) -> np.ndarray:
        """(n,) bool: every rectangle (upright or tilted) lies inside a (W, H) window."""
        W, H = window
        x, y, w, h = (self.rects[..., i] for i in range(4))
        used = self.weights != 0
        up = (x >= 0) & (y >= 0) & (x + w <= W) & (y + h <= H)
        # tilted rect spans x - h .. x + w horizontally and y .. y + w + h vertically
        ti = (x - h >= 0) & (y >= 0) & (x + w <= W) & (y + w + h <= H)
        ok = np.where(self.tilted[:, None], ti, up) | ~used
        return ok.all(axis=1) & (w[:, 0] > 0) & (h[:, 0] > 0)


def _check_window(window) -> tuple[int, int]:
    try:
        W, H = (int(v) for v in window)
    except (TypeError, ValueError):
        raise ValueError(f"window must be (width, height) in pixels, got {window!r}") from None
    if W < 3 or H < 3:
        raise ValueError(f"window {W}x{H} too small: width and height must be >= 3 pixels")
    return W, H


def enumerate_haar(window: tuple[int, int], mode: str = "BASIC") -> HaarFeatures:
    """All Haar features of a (W, H) window in traincascade's order (vectorised)."""
    W, H = _check_window(window)
    if mode not in _ORDER:
        raise ValueError(f"Haar mode {mode!r} not supported; allowed: {', '.join(HAAR_MODES)} "
                         "(tilted features are read from XML but not trained)")
    types = _ORDER[mode]
    x, y, dx, dy = np.meshgrid(np.arange(W), np.arange(H), np.arange(1, W + 1), np.arange(1, H + 1),
                               indexing="ij")
    x, y, dx, dy = (a.ravel().astype(np.int32) for a in (x, y, dx, dy))
    valid = np.stack([(x + _TYPES[t][0] * dx <= W) & (y + _TYPES[t][1] * dy <= H) for t in types], axis=1)
    gi, ti = np.nonzero(valid)  # row-major: grid order first, then type order within a cell
    n = len(gi)
    rects = np.zeros((n, 3, 4), np.int32)
    weights = np.zeros((n, 3), np.float32)
    for k, t in enumerate(types):
        sel = ti == k
        g = gi[sel]
        for r, ((ox, oy, rw, rh), wt) in enumerate(zip(_TYPES[t][2], _TYPES[t][3])):
            rects[sel, r] = np.stack([x[g] + ox * dx[g], y[g] + oy * dy[g], rw * dx[g], rh * dy[g]], axis=1)
            weights[sel, r] = wt
    return HaarFeatures(rects, weights, np.zeros(n, bool))


def count_haar(window: tuple[int, int], mode: str = "BASIC") -> int:
    """Closed-form number of features of :func:`enumerate_haar` (no enumeration).

    A type spanning ``a*dx`` by ``b*dy`` fits ``sum_{dx} (W - a*dx + 1)`` times across and
    likewise down; the count is the product summed over types.
    """
    W, H = _check_window(window)
    if mode not in _ORDER:
        raise ValueError(f"Haar mode {mode!r} not supported; allowed: {', '.join(HAAR_MODES)}")

    def fits(L: int, a: int) -> int:
        return sum(L - a * d + 1 for d in range(1, L // a + 1))

    return int(sum(fits(W, _TYPES[t][0]) * fits(H, _TYPES[t][1]) for t in _ORDER[mode]))


def sample_pool(n_total: int, n_pool: int, seed: int) -> np.ndarray:
    """Sorted indices of a seeded random pool of ``n_pool`` of ``n_total`` features (all if fewer)."""
    if n_pool <= 0:
        raise ValueError(f"feature pool size must be positive, got {n_pool}")
    if n_pool >= n_total:
        return np.arange(n_total)
    rng = np.random.default_rng(seed)
    return np.sort(rng.choice(n_total, size=n_pool, replace=False))


def corner_offsets(f: HaarFeatures, stride: int) -> np.ndarray:
    """(n, 3, 4) int64 flat offsets of each rect's four corners in a table with row ``stride``.

    rect sum = t[o0] - t[o1] - t[o2] + t[o3] for both upright rects (in the sum table) and
    tilted ones (in the tilted table; OpenCV's ``CV_TILTED_OFS``). Unused rects get zeros.
    """
    x, y, w, h = (f.rects[..., i].astype(np.int64) for i in range(4))
    up = np.stack([x + stride * y, x + w + stride * y, x + stride * (y + h), x + w + stride * (y + h)], -1)
    ti = np.stack([x + stride * y, x - h + stride * (y + h), x + w + stride * (y + w),
                   x + w - h + stride * (y + w + h)], -1)
    off = np.where(f.tilted[:, None, None], ti, up)
    off[f.weights == 0] = 0
    return off


def _combine(sums: np.ndarray, weights: np.ndarray) -> np.ndarray:
    """OpenCV's float arithmetic: ``w0*s0 + w1*s1`` then ``+ w2*s2`` (all float32)."""
    s = sums.astype(np.float32)
    w = weights.astype(np.float32)
    ret = w[:, 0, None] * s[:, 0] + w[:, 1, None] * s[:, 1]
    ret += w[:, 2, None] * s[:, 2]
    return ret


def values_from_columns(cols: np.ndarray, cols_tilted: np.ndarray | None, inv_nf: np.ndarray,
                        f: HaarFeatures, stride: int, chunk: int = 256) -> np.ndarray:
    """Feature values of many *samples*: (n_features, n_samples) float32.

    cols: (P, n) int32 sum tables of the samples, one column per sample (row = flat table
    index, ``P = (H+1)*(W+1)``), so that one feature corner is one contiguous row gather.
    inv_nf: (n,) float32 per-sample ``1/nf``. Rect sums stay int32 (a 48 x 32 window sums to
    at most 391,680) and are combined in float32 as OpenCV does.
    """
    n = cols.shape[1]
    out = np.empty((len(f), n), np.float32)
    off = corner_offsets(f, stride)
    w = f.weights.astype(np.float32)
    for a in range(0, len(f), chunk):
        b = min(a + chunk, len(f))
        acc = np.zeros((b - a, n), np.float32)
        tl = f.tilted[a:b]
        for r in range(3):
            used = w[a:b, r] != 0
            for src, sel in ((cols, ~tl & used), (cols_tilted, tl & used)):
                if not sel.any():
                    continue
                if src is None:
                    raise ValueError("tilted features need tilted sum tables")
                oo = off[a:b][sel, r]
                s = src[oo[:, 0]] - src[oo[:, 1]]
                s -= src[oo[:, 2]]
                s += src[oo[:, 3]]
                term = w[a:b][sel, r, None] * s.astype(np.float32)
                if sel.all():
                    acc += term
                else:
                    acc[sel] += term
        acc *= inv_nf[None, :]
        out[a:b] = acc
    return out


def values_at_windows(table: np.ndarray, table_tilted: np.ndarray | None, bases: np.ndarray,
                      inv_nf: np.ndarray, f: HaarFeatures, stride: int, off: np.ndarray | None = None) -> np.ndarray:
    """Feature values on windows of *one image*: (n_features, n_windows) float32.

    table, table_tilted: flat sum tables of the image (row ``stride`` = image width + 1);
    bases: (m,) flat offset of each window's top-left corner; inv_nf: (m,) float32;
    off: :func:`corner_offsets` of ``f`` (computed when not given).
    """
    if off is None:
        off = corner_offsets(f, stride)
    if not f.tilted.any():  # one gather for every corner of every rect
        c = table[off[..., None] + bases]
        sums = c[:, :, 0] - c[:, :, 1] - c[:, :, 2] + c[:, :, 3]
        return _combine(sums, f.weights) * inv_nf[None, :]
    sums = np.empty((len(f), 3, len(bases)), np.int64)
    for r in range(3):
        for src, sel in ((table, ~f.tilted), (table_tilted, f.tilted)):
            if not sel.any():
                continue
            if src is None:
                raise ValueError("tilted features need a tilted sum table")
            oo = off[sel, r][:, :, None] + bases[None, None, :]
            sums[sel, r] = src[oo[:, 0]] - src[oo[:, 1]] - src[oo[:, 2]] + src[oo[:, 3]]
    return _combine(sums, f.weights) * inv_nf[None, :]
