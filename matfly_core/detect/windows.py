"""Where feature values come from: windows of one image, or a stack of training samples.

Both expose ``values(feature_idx, sel)`` -> (len(feature_idx), len(sel)) (float32 Haar
values, or uint8 LBP codes) and ``ok`` (windows that cv2 would evaluate at all: for Haar,
the contrast test of :func:`.integral.window_norm_factor`; for LBP, every window).
"""
from __future__ import annotations

import numpy as np

from . import haar, lbp
from .integral import integral, integral_squared, integral_tilted, window_norm_factor

__all__ = ["SampleWindows", "ImageWindows"]


class SampleWindows:
    """Training samples: a stack (n, H, W) uint8 of window-sized images."""

    def __init__(self, samples: np.ndarray, features, kind: str) -> None:
        samples = np.asarray(samples)
        if samples.ndim != 3 or samples.dtype != np.uint8:
            raise ValueError(f"samples must be (n, H, W) uint8, got {samples.dtype} {samples.shape}")
        n, H, W = samples.shape
        self.n, self.window, self.kind, self.features = n, (W, H), kind, features
        self.stride = W + 1
        ii = integral(samples)
        self.cols = np.ascontiguousarray(ii.reshape(n, -1).T.astype(np.int32))  # (P, n)
        self.cols_tilted = None
        if kind == "HAAR":
            self.inv_nf, self.ok = window_norm_factor(ii, integral_squared(samples), self.window)
            if np.any(features.tilted):
                t = np.stack([integral_tilted(s) for s in samples])
                self.cols_tilted = np.ascontiguousarray(t.reshape(n, -1).T.astype(np.int32))
        else:
            self.inv_nf, self.ok = np.ones(n, np.float32), np.ones(n, bool)

    def values(self, feature_idx, sel=None) -> np.ndarray:
        cols = self.cols if sel is None else self.cols[:, sel]
        f = self.features.subset(feature_idx)
        if self.kind == "HAAR":
            ct = None if self.cols_tilted is None else (self.cols_tilted if sel is None else self.cols_tilted[:, sel])
            inv = self.inv_nf if sel is None else self.inv_nf[sel]
            return haar.values_from_columns(cols, ct, inv, f, self.stride)
        return lbp.codes_from_columns(cols, f, self.stride)


class ImageWindows:
    """All (or the given) window positions of one grey image at its own scale.

    positions: (m, 2) int (x, y) of window top-left corners; default every position with
    ``0 <= x <= W_img - W`` and ``0 <= y <= H_img - H``. :meth:`at` gives other positions
    of the same image without recomputing its sum tables.
    """

    def __init__(self, gray: np.ndarray, window: tuple[int, int], features, kind: str,
                 positions: np.ndarray | None = None, cache: dict | None = None) -> None:
        self.grid = None
        gray = np.asarray(gray)
        if gray.ndim != 2 or gray.dtype != np.uint8:
            raise ValueError(f"image must be a 2-D uint8 grey image, got {gray.dtype} {gray.shape}")
        Hi, Wi = gray.shape
        W, H = window
        if Wi < W or Hi < H:
            raise ValueError(f"image {Wi}x{Hi} smaller than the window {W}x{H}")
        self.gray, self.window, self.kind, self.features = gray, (W, H), kind, features
        self.stride = Wi + 1
        self._offsets: dict = {} if cache is None else cache  # (stride, features) -> offsets
        self.table = integral(gray).ravel()
        self.table_sq = integral_squared(gray).ravel() if kind == "HAAR" else None
        self.table_tilted = integral_tilted(gray).ravel() if kind == "HAAR" and np.any(features.tilted) else None
        if positions is None:
            ys, xs = np.mgrid[0:Hi - H + 1, 0:Wi - W + 1]
            positions = np.stack([xs.ravel(), ys.ravel()], axis=1)
        self._place(positions)

    @classmethod
    def on_grid(cls, gray: np.ndarray, window: tuple[int, int], features, kind: str,
                x0: int = 0, y0: int = 0, step: int = 1, nx: int | None = None, ny: int | None = None,
                cache: dict | None = None) -> "ImageWindows":
        """Windows at ``x0 + step*i``, ``y0 + step*j`` (row-major, y outer). Evaluating all
        of them at once uses whole-grid array slices of the sum tables instead of per-window
        look-ups (same arithmetic, much faster)."""
        Hi, Wi = np.asarray(gray).shape
        W, H = window
        nx = nx if nx is not None else max(0, (Wi - W - x0) // step + 1)
        ny = ny if ny is not None else max(0, (Hi - H - y0) // step + 1)
        xs, ys = x0 + step * np.arange(nx), y0 + step * np.arange(ny)
        gx, gy = np.meshgrid(xs, ys)
        self = cls(gray, window, features, kind, np.stack([gx.ravel(), gy.ravel()], 1), cache)
        self.grid = (x0, y0, step, nx, ny)
        return self

    def at(self, positions: np.ndarray) -> "ImageWindows":
        """The same image's windows at other positions (tables shared)."""
        other = object.__new__(ImageWindows)
        other.__dict__.update({k: v for k, v in self.__dict__.items()})
        other.grid = None
        other._place(positions)
        return other

    def _dense(self, off: np.ndarray, table: np.ndarray) -> np.ndarray:
        """Table values at flat offsets ``off`` (any shape) for every grid window:
        off.shape + (n,), by slicing the 2-D table once per distinct offset."""
        x0, y0, step, nx, ny = self.grid
        T = table.reshape(-1, self.stride)
        base = y0 * self.stride + x0
        out = np.empty(off.shape + (self.n,), table.dtype)
        flat_off = off.reshape(-1)
        flat_out = out.reshape(len(flat_off), self.n)
        for i, o in enumerate(flat_off):
            dy, dx = divmod(int(o) + base, self.stride)
            flat_out[i] = T[dy:dy + step * (ny - 1) + 1:step, dx:dx + step * (nx - 1) + 1:step].ravel()
        return out

    def _place(self, positions) -> None:
        W, H = self.window
        self.positions = np.asarray(positions, np.int64).reshape(-1, 2)
        self.n = len(self.positions)
        self.bases = self.positions[:, 0] + self.stride * self.positions[:, 1]
        if self.kind == "HAAR":
            x, y, w, h = 1, 1, W - 2, H - 2
            b, st = self.bases, self.stride

            def rs(t):
                return (t[b + x + w + st * (y + h)] - t[b + x + w + st * y]
                        - t[b + x + st * (y + h)] + t[b + x + st * y])
            area = float(w * h)
            sm, sqm = rs(self.table).astype(np.float64), rs(self.table_sq).astype(np.float64)
            nf = area * sqm - sm * sm
            pos = nf > 0
            self.inv_nf = np.ones(self.n, np.float32)
            self.inv_nf[pos] = (1.0 / np.sqrt(nf[pos])).astype(np.float32)
            self.ok = pos & (area * self.inv_nf.astype(np.float64) < 0.1)
        else:
            self.inv_nf, self.ok = np.ones(self.n, np.float32), np.ones(self.n, bool)

    def values(self, feature_idx, sel=None) -> np.ndarray:
        bases = self.bases if sel is None else self.bases[sel]
        key = (self.stride, tuple(np.asarray(feature_idx).tolist()))
        hit = self._offsets.get(key)
        if hit is None:
            f = self.features.subset(feature_idx)
            off = haar.corner_offsets(f, self.stride) if self.kind == "HAAR" else lbp.lbp_corner_offsets(f, self.stride)
            hit = self._offsets[key] = (f, off)
        f, off = hit
        dense = self.grid is not None and (sel is None or len(sel) > self.n // 4)
        if dense and self.kind == "HAAR" and not f.tilted.any():
            c = self._dense(off, self.table)
            sums = c[:, :, 0] - c[:, :, 1] - c[:, :, 2] + c[:, :, 3]
            vals = haar._combine(sums, f.weights) * self.inv_nf[None, :]
            return vals if sel is None else vals[:, sel]
        if dense and self.kind == "LBP":
            codes = lbp._codes(self._dense(off, self.table))
            return codes if sel is None else codes[:, sel]
        if self.kind == "HAAR":
            inv = self.inv_nf if sel is None else self.inv_nf[sel]
            return haar.values_at_windows(self.table, self.table_tilted, bases, inv, f, self.stride, off)
        return lbp.codes_at_windows(self.table, bases, f, self.stride, off)

    def crops(self, sel) -> np.ndarray:
        """(k, H, W) uint8 pixel crops of the selected windows (for negative mining)."""
        W, H = self.window
        p = self.positions[sel]
        g = self.gray
        return np.stack([g[y:y + H, x:x + W] for x, y in p]) if len(p) else np.zeros((0, H, W), np.uint8)
