"""Integral images and OpenCV's window variance normalisation.

An integral image ``ii`` of an ``H x W`` image ``I`` has shape ``(H+1, W+1)`` with a zero
first row and column: ``ii[y, x] = sum(I[:y, :x])``. Any upright rectangle sum then costs
four look-ups::

    sum(I[y:y+h, x:x+w]) = ii[y+h, x+w] - ii[y, x+w] - ii[y+h, x] + ii[y, x]

The tilted (45 degree) integral follows OpenCV's ``cv::integral`` third output:
``tilted[Y, X] = sum of I[y, x] over y < Y and |x - X + 1| <= Y - y - 1`` (a triangle with
its apex just above the pixel (X-1, Y-1)).

OpenCV normalises every Haar feature value by the window's grey-level spread computed on
the window shrunk by one pixel on each side (``normrect = (1, 1, W-2, H-2)``)::

    nf = sqrt(area * sum(I^2) - sum(I)^2)  ( = area * standard deviation )

and ``cv2.CascadeClassifier`` *rejects* a window outright when ``nf <= 0`` or
``area / nf >= 0.1``, i.e. when the standard deviation inside the normalisation rectangle is
10 grey levels or less (``HaarEvaluator::setWindow`` in ``cascadedetect.cpp``).
"""
from __future__ import annotations

import numpy as np

__all__ = ["integral", "integral_squared", "integral_tilted", "rect_sum", "norm_rect",
           "window_norm_factor", "MIN_STD_GREY"]

#: cv2 rejects a Haar window whose grey-level standard deviation (normalisation rect) is <= this
MIN_STD_GREY = 10.0


def _check_image(img: np.ndarray) -> np.ndarray:
    img = np.asarray(img)
    if img.ndim < 2:
        raise ValueError(f"image must have at least 2 dimensions (..., H, W), got shape {img.shape}")
    return img


def integral(img: np.ndarray) -> np.ndarray:
    """Sum table of ``img`` (..., H, W) -> (..., H+1, W+1) int64 (exact for uint8 input)."""
    img = _check_image(img)
    out = np.zeros(img.shape[:-2] + (img.shape[-2] + 1, img.shape[-1] + 1), np.int64)
    np.cumsum(np.cumsum(img, axis=-2, dtype=np.int64), axis=-1, out=out[..., 1:, 1:])
    return out


def integral_squared(img: np.ndarray) -> np.ndarray:
    """Sum table of ``img**2`` -> (..., H+1, W+1) int64."""
    img = _check_image(img).astype(np.int64)
    return integral(img * img)


def integral_tilted(img: np.ndarray) -> np.ndarray:
    """OpenCV's tilted sum table of a 2-D image -> (H+1, W+1) int64 (one numpy pass per row).

    Recurrence (rows from the top): ``T[Y, X] = T[Y-1, X-1] + T[Y-1, X+1] - T[Y-2, X]
    + I[Y-1, X-1] + I[Y-2, X-1]`` (the two triangles above overlap in ``T[Y-2, X]``; the
    two pixels of the new apex column complete it). Checked against ``cv2.integral3``.
    """
    img = _check_image(img)
    if img.ndim != 2:
        raise ValueError(f"integral_tilted takes one 2-D image, got shape {img.shape}")
    H, W = img.shape
    # Triangles widen downwards, so the table is computed on a band ``ext`` columns wider
    # on each side (pixels there are zero) and cropped: no border special cases.
    ext = H + 2
    Ie = np.zeros((H + 2, W + 3 + 2 * ext), np.int64)
    Ie[1:H + 1, 1 + ext:W + 1 + ext] = img
    Te = np.zeros((H + 1, W + 3 + 2 * ext), np.int64)
    for Y in range(1, H + 1):
        row = np.zeros(Te.shape[1], np.int64)
        # X-1 and X+1 neighbours of the previous row (zeros beyond the band edge)
        row[1:-1] = Te[Y - 1, :-2] + Te[Y - 1, 2:]
        if Y >= 2:
            row -= Te[Y - 2]
        # I[Y-1, X-1] + I[Y-2, X-1]: column j of Te is X = j - 1 - ext, pixel x = X - 1
        # Ie column for pixel x is x + 1 + ext = X + ext = j - 1
        row[1:] += Ie[Y, :-1]
        if Y >= 2:
            row[1:] += Ie[Y - 1, :-1]
        Te[Y] = row
    return Te[:, 1 + ext:W + 2 + ext].copy()


def rect_sum(ii: np.ndarray, x: int, y: int, w: int, h: int):
    """Sum of the upright rectangle (x, y, w, h) from a sum table (works batched over ...)."""
    return ii[..., y + h, x + w] - ii[..., y, x + w] - ii[..., y + h, x] + ii[..., y, x]


def norm_rect(window: tuple[int, int]) -> tuple[int, int, int, int]:
    """OpenCV's normalisation rectangle of a (W, H) window: (1, 1, W-2, H-2)."""
    W, H = window
    return 1, 1, W - 2, H - 2


def window_norm_factor(ii: np.ndarray, ii2: np.ndarray, window: tuple[int, int]) -> tuple[np.ndarray, np.ndarray]:
    """Normalisation of windows whose sum tables are ``ii``, ``ii2`` (..., H+1, W+1).

    Returns ``(inv_nf, ok)``: ``inv_nf`` float32 = ``(float)(1/nf)`` exactly as
    ``cv2.CascadeClassifier`` computes it (1.0 where ``nf <= 0``) and ``ok`` = the window
    passes cv2's contrast test (``nf > 0`` and ``area * inv_nf < 0.1``).
    """
    x, y, w, h = norm_rect(window)
    area = float(w * h)
    s = rect_sum(ii, x, y, w, h).astype(np.float64)
    sq = rect_sum(ii2, x, y, w, h).astype(np.float64)
    nf = area * sq - s * s
    pos = nf > 0
    inv = np.ones(np.shape(nf), np.float32)
    inv[pos] = (1.0 / np.sqrt(nf[pos])).astype(np.float32)
    ok = pos & (area * inv.astype(np.float64) < 0.1)
    return inv, ok
