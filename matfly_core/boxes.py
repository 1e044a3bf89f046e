"""Boxes in the image: the box type the blocks pass, and their overlap (IoU).

A box is ``(x, y, w, h)`` in pixels, OpenCV style: ``x, y`` the top-left corner, ``w, h``
the width and height; "no box" is None. An *empty* box has ``w <= 0`` or ``h <= 0``.
"""
from __future__ import annotations

from typing import Optional, Sequence, Tuple

__all__ = ["Box", "iou"]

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
