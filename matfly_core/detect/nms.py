"""Greedy non-maximum suppression: the strongest box wins, boxes overlapping it go.

Boxes are (x, y, w, h) px. Sorted by score (ties: the earlier box first), a box is kept
when its IoU with every box kept before it is at most ``iou``. Checked against
``cv2.dnn.NMSBoxes`` (``tests/test_hog_pyramid.py``).
"""
from __future__ import annotations

import numpy as np

__all__ = ["non_max_suppression", "iou_matrix"]


def iou_matrix(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """IoU of every box of ``a`` (n, 4) with every box of ``b`` (m, 4), (x, y, w, h) px."""
    a, b = np.asarray(a, float).reshape(-1, 4), np.asarray(b, float).reshape(-1, 4)
    x0 = np.maximum(a[:, None, 0], b[None, :, 0])
    y0 = np.maximum(a[:, None, 1], b[None, :, 1])
    x1 = np.minimum(a[:, None, 0] + a[:, None, 2], b[None, :, 0] + b[None, :, 2])
    y1 = np.minimum(a[:, None, 1] + a[:, None, 3], b[None, :, 1] + b[None, :, 3])
    inter = np.clip(x1 - x0, 0, None) * np.clip(y1 - y0, 0, None)
    union = (a[:, 2] * a[:, 3])[:, None] + (b[:, 2] * b[:, 3])[None, :] - inter
    return np.where(union > 0, inter / np.where(union > 0, union, 1), 0.0)


def non_max_suppression(boxes, scores, iou: float = 0.3, max_keep: int | None = None) -> list[int]:
    """Indices of the boxes kept, strongest first (at most ``max_keep``)."""
    boxes = np.asarray(boxes, float).reshape(-1, 4)
    scores = np.asarray(scores, float).ravel()
    if len(boxes) != len(scores):
        raise ValueError(f"{len(boxes)} boxes but {len(scores)} scores")
    if not 0 <= iou <= 1:
        raise ValueError(f"iou must be in [0, 1], got {iou}")
    order = np.argsort(-scores, kind="stable")
    left = boxes[order]
    keep: list[int] = []
    while len(order) and (max_keep is None or len(keep) < max_keep):
        keep.append(int(order[0]))
        stay = iou_matrix(left[:1], left[1:])[0] <= iou
        order, left = order[1:][stay], left[1:][stay]
    return keep
