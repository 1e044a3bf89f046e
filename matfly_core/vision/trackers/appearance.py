"""A box's colour signature, to tell the followed car from another car in the same window.

A Haar cascade sees grey levels only: a red car and a yellow one crossing in front of it
are both "a car", and a tracker that detects in a window takes whichever its window finds
(``two_cars``: the window tracker followed the crossing yellow car for 4 s on world 7). The
signature is the joint hue-saturation-value histogram of the box's inner part (the
middle ``inner`` share of its width and height, so that road and sky at the box's edges
count little), ``bins`` = (hue, saturation, value) bins over OpenCV's ranges, normalised
to sum 1; two signatures are compared by the Bhattacharyya distance (0: the same colours,
1: no colour in common; ``cv2.compareHist`` with ``HISTCMP_BHATTACHARYYA``). A colourless
car (white, silver, black) is told from a painted one by saturation and value.
"""
from __future__ import annotations

import cv2
import numpy as np
from numpy.typing import ArrayLike

__all__ = ["colour_signature", "signature_distance", "SIGNATURE_BINS"]

#: hue, saturation and value bins of a signature
SIGNATURE_BINS = (12, 4, 4)


def colour_signature(image: np.ndarray, box: ArrayLike, inner: float = 0.6,
                     bins: tuple[int, int, int] = SIGNATURE_BINS) -> np.ndarray | None:
    """The normalised HSV histogram (float32, ``bins``) of the middle ``inner`` share of
    ``box`` (x, y, w, h px) in the RGB ``image``, or None when that part holds no pixel."""
    if not 0.0 < inner <= 1.0:
        raise ValueError(f"inner must be in (0, 1], got {inner!r}")
    x, y, w, h = (float(v) for v in box)
    H, W = image.shape[:2]
    x0, x1 = int(round(x + w * (1 - inner) / 2)), int(round(x + w * (1 + inner) / 2))
    y0, y1 = int(round(y + h * (1 - inner) / 2)), int(round(y + h * (1 + inner) / 2))
    x0, x1, y0, y1 = max(x0, 0), min(x1, W), max(y0, 0), min(y1, H)
    if x1 <= x0 or y1 <= y0:
        return None
    hsv = cv2.cvtColor(np.ascontiguousarray(image[y0:y1, x0:x1]), cv2.COLOR_RGB2HSV)
    hist = cv2.calcHist([hsv], [0, 1, 2], None, list(bins), [0, 180, 0, 256, 0, 256])
    total = float(hist.sum())
    return hist / total if total > 0 else None


def signature_distance(a: np.ndarray, b: np.ndarray) -> float:
    """Bhattacharyya distance of two signatures, 0 (the same) .. 1 (nothing in common)."""
    return float(cv2.compareHist(a, b, cv2.HISTCMP_BHATTACHARYYA))
