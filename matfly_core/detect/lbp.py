"""OpenCV's multi-block local binary patterns (MB-LBP).

A feature is one cell size ``(w, h)`` at ``(x, y)``: a 3 x 3 grid of cells, each summed
with the integral image. The code compares the eight outer cell sums with the centre one,
clockwise from the top-left, top-left cell = bit 7 (``LBPEvaluator::OptFeature`` in
``cascadedetect.hpp``)::

    128  64  32
      1   c  16        bit set when that cell's sum >= the centre cell's sum
      2   4   8

A weak classifier is a 256-category stump: a 256-bit subset of codes (eight int32 words,
``subset[c >> 5] & (1 << (c & 31))``) goes to the *left* leaf, the rest to the right one.
No variance normalisation. Enumeration (``CvLBPEvaluator::generateFeatures``): for x, for y,
for w in 1..W/3, for h in 1..H/3, when ``x + 3w <= W`` and ``y + 3h <= H``.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["LBPFeatures", "enumerate_lbp", "count_lbp", "lbp_corner_offsets", "codes_from_columns",
           "codes_at_windows", "subset_to_words", "words_to_subset"]

# (row, col) of the cell for each bit, bit 7 first
_BIT_CELLS = [(0, 0, 128), (0, 1, 64), (0, 2, 32), (1, 2, 16), (2, 2, 8), (2, 1, 4), (2, 0, 2), (1, 0, 1)]


@dataclass(frozen=True, eq=False)
class LBPFeatures:
    """MB-LBP features: rects (n, 4) int32 = ``x, y, w, h`` of the top-left cell."""

    rects: np.ndarray

    def __len__(self) -> int:
        return len(self.rects)

    def subset(self, idx) -> "LBPFeatures":
        return LBPFeatures(self.rects[np.asarray(idx, dtype=np.int64)])

    def fits(self, window: tuple[int, int]) -> np.ndarray:
        W, H = window
        x, y, w, h = self.rects.T
        return (x >= 0) & (y >= 0) & (w > 0) & (h > 0) & (x + 3 * w <= W) & (y + 3 * h <= H)


def enumerate_lbp(window: tuple[int, int]) -> LBPFeatures:
    """All MB-LBP features of a (W, H) window in traincascade's order."""
    W, H = (int(v) for v in window)
    if W < 3 or H < 3:
        raise ValueError(f"window {W}x{H} too small for LBP: width and height must be >= 3")
    x, y, w, h = np.meshgrid(np.arange(W), np.arange(H), np.arange(1, W // 3 + 1), np.arange(1, H // 3 + 1),
                             indexing="ij")
    ok = (x + 3 * w <= W) & (y + 3 * h <= H)
    return LBPFeatures(np.stack([x[ok], y[ok], w[ok], h[ok]], axis=1).astype(np.int32))


def count_lbp(window: tuple[int, int]) -> int:
    """Closed form: ``sum_w (W - 3w + 1) * sum_h (H - 3h + 1)``."""
    W, H = (int(v) for v in window)
    return int(sum(W - 3 * w + 1 for w in range(1, W // 3 + 1)) * sum(H - 3 * h + 1 for h in range(1, H // 3 + 1)))


def lbp_corner_offsets(f: LBPFeatures, stride: int) -> np.ndarray:
    """(n, 4, 4) int64: flat offsets of the 4 x 4 grid of cell corners (row i, column j)."""
    x, y, w, h = (f.rects[:, i].astype(np.int64) for i in range(4))
    i = np.arange(4)
    return (x[:, None, None] + i[None, None, :] * w[:, None, None]
            + stride * (y[:, None, None] + i[None, :, None] * h[:, None, None]))


def _codes(corner_vals: np.ndarray) -> np.ndarray:
    """(n, 4, 4, m) corner values -> (n, m) uint8 codes."""
    c = corner_vals
    cell = c[:, :-1, :-1] - c[:, :-1, 1:] - c[:, 1:, :-1] + c[:, 1:, 1:]  # (n, 3, 3, m)
    centre = cell[:, 1, 1]
    code = np.zeros(centre.shape, np.uint8)
    for r, col, bit in _BIT_CELLS:
        code |= (cell[:, r, col] >= centre).view(np.uint8) * np.uint8(bit)
    return code


def codes_from_columns(cols: np.ndarray, f: LBPFeatures, stride: int, chunk: int = 128) -> np.ndarray:
    """Codes of many samples: cols (P, n) sum tables one column per sample -> (n_features, n) uint8."""
    off = lbp_corner_offsets(f, stride)
    out = np.empty((len(f), cols.shape[1]), np.uint8)
    for a in range(0, len(f), chunk):
        b = min(a + chunk, len(f))
        out[a:b] = _codes(cols[off[a:b]])  # int32 sums: a window sums to < 2^31
    return out


def codes_at_windows(table: np.ndarray, bases: np.ndarray, f: LBPFeatures, stride: int,
                     off: np.ndarray | None = None) -> np.ndarray:
    """Codes on windows of one image (flat sum table, window top-left offsets) -> (n_f, m) uint8."""
    if off is None:
        off = lbp_corner_offsets(f, stride)
    return _codes(table[off[..., None] + bases[None, None, None, :]])


def subset_to_words(left: np.ndarray) -> list[int]:
    """256 bools (code -> goes left) -> eight signed int32 words as OpenCV stores them."""
    left = np.asarray(left, bool)
    if left.shape != (256,):
        raise ValueError(f"an LBP subset has 256 entries, got shape {left.shape}")
    words = []
    for k in range(8):
        v = 0
        for b in range(32):
            if left[32 * k + b]:
                v |= 1 << b
        words.append(v - (1 << 32) if v >= 1 << 31 else v)
    return words


def words_to_subset(words) -> np.ndarray:
    """Eight int32 words -> 256 bools (code goes to the left leaf)."""
    words = [int(w) & 0xFFFFFFFF for w in words]
    if len(words) != 8:
        raise ValueError(f"an LBP subset has 8 words, got {len(words)}")
    return np.array([(words[c >> 5] >> (c & 31)) & 1 == 1 for c in range(256)])
