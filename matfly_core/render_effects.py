"""Image effects for the reality gap: sensor noise, lens blur, vignetting.

A rendered image is too clean: every edge is sharp, every flat face one exact colour.
A real onboard camera blurs (optics, motion), darkens towards the corners (vignetting)
and adds sensor noise. :class:`Effects` adds the three, in that physical order
(blur, then vignetting, then noise), to the RGB image only; depth and ids stay exact.
Everything is off by default, and the noise is drawn from ``seed`` so that the same
effects on the same image give the same bytes.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["Effects"]


def _check_non_negative(name: str, value: float, upper: float | None = None) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)) \
            or not np.isfinite(value) or value < 0 or (upper is not None and value > upper):
        allowed = f"[0, {upper:g}]" if upper is not None else ">= 0"
        raise ValueError(f"Effects {name} must be a finite number {allowed}, got {value!r}")
    return float(value)


def _gaussian_kernel(sigma: float) -> np.ndarray:
    """Normalised 1-D Gaussian of standard deviation ``sigma`` px, radius ceil(3 sigma)."""
    radius = max(1, int(np.ceil(3.0 * sigma)))
    x = np.arange(-radius, radius + 1, dtype=np.float32)
    k = np.exp(-0.5 * (x / sigma) ** 2)
    return k / k.sum()


def _blur_axis(img: np.ndarray, kernel: np.ndarray, axis: int) -> np.ndarray:
    """Convolve ``img`` (float32) with ``kernel`` along ``axis``, edges mirrored."""
    r = len(kernel) // 2
    pad = [(0, 0)] * img.ndim
    pad[axis] = (r, r)
    p = np.pad(img, pad, mode="reflect" if img.shape[axis] > r else "edge")
    out = np.zeros_like(img)
    n = img.shape[axis]
    for k, weight in enumerate(kernel):  # a weighted sum of shifted copies
        out += weight * np.take(p, np.arange(k, k + n), axis=axis)
    return out


@dataclass(frozen=True)
class Effects:
    """Camera imperfections applied to the rendered RGB image (all off by default).

    noise_sigma: standard deviation of additive Gaussian sensor noise, in 0-255
        intensity units (e.g. 3).
    blur_sigma: standard deviation of a Gaussian blur, pixels (e.g. 0.8).
    vignetting: darkening at the image corners, 0-1: the brightness is multiplied by
        ``1 - vignetting * r^2`` with r the distance from the centre divided by the
        half-diagonal (so the corners lose ``vignetting`` of their light).
    seed: seed of the noise; the same seed gives the same bytes (and the same noise
        pattern in every frame: for fresh noise per frame use e.g.
        ``dataclasses.replace(effects, seed=effects.seed + frame_index)``).
    """

    noise_sigma: float = 0.0
    blur_sigma: float = 0.0
    vignetting: float = 0.0
    seed: int = 0

    def __post_init__(self) -> None:
        object.__setattr__(self, "noise_sigma", _check_non_negative("noise_sigma", self.noise_sigma))
        object.__setattr__(self, "blur_sigma", _check_non_negative("blur_sigma", self.blur_sigma))
        object.__setattr__(self, "vignetting", _check_non_negative("vignetting", self.vignetting, 1.0))
        if isinstance(self.seed, bool) or not isinstance(self.seed, (int, np.integer)) or self.seed < 0:
            raise ValueError(f"Effects seed must be a non-negative integer, got {self.seed!r}")

    @property
    def active(self) -> bool:
        """True when at least one effect changes the image."""
        return self.noise_sigma > 0 or self.blur_sigma > 0 or self.vignetting > 0

    def apply(self, rgb: np.ndarray) -> np.ndarray:
        """The image ``rgb`` (H, W, 3) uint8 with the effects applied (a new uint8 array)."""
        rgb = np.asarray(rgb)
        if rgb.ndim != 3 or rgb.shape[2] != 3 or rgb.dtype != np.uint8:
            raise ValueError(f"Effects.apply needs an (H, W, 3) uint8 image, got {rgb.dtype} {rgb.shape}")
        if not self.active:
            return rgb.copy()
        img = rgb.astype(np.float32)
        if self.blur_sigma > 0:
            k = _gaussian_kernel(self.blur_sigma)
            img = _blur_axis(_blur_axis(img, k, 0), k, 1)
        if self.vignetting > 0:
            h, w = img.shape[:2]
            y = (np.arange(h, dtype=np.float32) + 0.5 - h / 2) / (0.5 * np.hypot(w, h))
            x = (np.arange(w, dtype=np.float32) + 0.5 - w / 2) / (0.5 * np.hypot(w, h))
            img *= (1.0 - self.vignetting * (y[:, None] ** 2 + x[None, :] ** 2))[..., None]
        if self.noise_sigma > 0:
            rng = np.random.default_rng(self.seed)
            img += rng.normal(0.0, self.noise_sigma, size=img.shape).astype(np.float32)
        return np.clip(np.rint(img), 0, 255).astype(np.uint8)
