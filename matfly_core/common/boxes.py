"""Boxes in the image: the box type the blocks pass, and their overlap (IoU).

A box is ``(x, y, w, h)`` in pixels, OpenCV style: ``x, y`` the top-left corner, ``w, h``
the width and height; "no box" is None. An *empty* box has ``w <= 0`` or ``h <= 0``.
"""
from __future__ import annotations

from typing import Optional, Sequence, Tuple

import numpy as np
from numpy.typing import ArrayLike

__all__ = ["Box", "iou", "box_area", "box_center", "check_box", "clip_box", "largest_box"]

#: a box (x, y, w, h) [px]
Box = Tuple[float, float, float, float]


def iou(a: Optional[Sequence[float]], b: Optional[Sequence[float]]) -> float:
    """Intersection over union of two boxes (x, y, w, h) [px], in [0, 1].

    The one rule for what cannot overlap: 0.0 when either box is None or empty
    (``w <= 0`` or ``h <= 0``), so an IoU is always a number a threshold can be applied to."""
    if a is None or b is None:
        return 0.0
    ax, ay, aw, ah = (float(v) for v in a)
    bx, by, bw, bh = (float(v) for v in b)
    if aw <= 0 or ah <= 0 or bw <= 0 or bh <= 0:
        return 0.0
    iw = max(0.0, min(ax + aw, bx + bw) - max(ax, bx))
    ih = max(0.0, min(ay + ah, by + bh) - max(ay, by))
    inter = iw * ih
    return inter / (aw * ah + bw * bh - inter)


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
