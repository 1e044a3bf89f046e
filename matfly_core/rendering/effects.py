"""Image effects for the reality gap: what a real onboard camera does to the picture.

A rendered image is too clean: every edge is sharp, every flat face one exact colour.
A real onboard camera blurs (optics, motion), darkens towards the corners (vignetting),
exposes too much or too little, bends the tones (the image processor's gamma), adds
sensor noise, and its video link compresses the frame (JPEG). :class:`Effects` applies
them to the RGB image only, in that physical order; depth and ids stay exact. Everything
is off by default, and the noise is drawn from ``seed`` so that the same effects on the
same image give the same bytes.

Ranges a real small onboard camera shows (the randomised training set draws from them,
:mod:`matfly_core.training.randomize`): noise 0-8 grey levels (a 1/2.3" sensor in daylight is
about 2, in dusk or at high ISO 6-10), blur 0-1.5 px (defocus, 1-2 px of motion at 20 Hz),
vignetting 0-0.4 (wide lenses lose 30-50 % of the light in the corners; the processor
corrects most of it), exposure 0.7-1.4 (half a stop either way), gamma 0.8-1.25, JPEG
quality 50-95 (video links and frame grabbers).
"""
from __future__ import annotations

from dataclasses import dataclass, replace

import cv2
import numpy as np

from ..common.checks import check_number

__all__ = ["Effects", "EffectsRenderer", "gaussian_kernel"]


def _vignette(h: int, w: int, strength: float) -> np.ndarray:
    """(h, w) float32 gain ``1 - strength r^2``, r the distance from the centre over the half-diagonal."""
    y = (np.arange(h, dtype=np.float32) + 0.5 - h / 2) / (0.5 * np.hypot(w, h))
    x = (np.arange(w, dtype=np.float32) + 0.5 - w / 2) / (0.5 * np.hypot(w, h))
    return 1.0 - np.float32(strength) * (y[:, None] ** 2 + x[None, :] ** 2)


def gaussian_kernel(sigma: float) -> np.ndarray:
    """Normalised 1-D Gaussian (float32) of standard deviation ``sigma`` px, radius ceil(3 sigma)."""
    radius = max(1, int(np.ceil(3.0 * sigma)))
    x = np.arange(-radius, radius + 1, dtype=np.float64)
    k = np.exp(-0.5 * (x / sigma) ** 2)
    return (k / k.sum()).astype(np.float32)


@dataclass(frozen=True)
class Effects:
    """Camera imperfections applied to the rendered RGB image (all off by default).

    blur_sigma: standard deviation of a Gaussian blur, pixels (e.g. 0.8); edges mirrored.
    vignetting: darkening at the image corners, 0-1: the brightness is multiplied by
        ``1 - vignetting * r^2`` with r the distance from the centre divided by the
        half-diagonal (so the corners lose ``vignetting`` of their light).
    exposure: gain on the light, > 0 (1: as rendered; 1.4: half a stop over, highlights clip).
    gamma: tone curve exponent, > 0: ``out = 255 (exposure x in / 255) ** gamma``
        (1: linear; below 1 lifts the mid-tones).
    noise_sigma: standard deviation of additive Gaussian sensor noise, in 0-255
        intensity units (e.g. 3), independent per pixel and channel.
    jpeg_quality: 0 (off) or the JPEG quality 1-100 the frame is compressed with last
        (block artefacts, ringing, chroma loss).
    seed: seed of the noise; the same seed gives the same bytes (and the same noise
        pattern in every frame: for fresh noise per frame use :meth:`for_frame`).
    """

    noise_sigma: float = 0.0
    blur_sigma: float = 0.0
    vignetting: float = 0.0
    seed: int = 0
    exposure: float = 1.0
    gamma: float = 1.0
    jpeg_quality: int = 0

    def __post_init__(self) -> None:
        object.__setattr__(self, "noise_sigma", check_number("Effects noise_sigma", self.noise_sigma, 0.0, 255.0))
        object.__setattr__(self, "blur_sigma", check_number("Effects blur_sigma", self.blur_sigma, 0.0, 50.0))
        object.__setattr__(self, "vignetting", check_number("Effects vignetting", self.vignetting, 0.0, 1.0))
        object.__setattr__(self, "exposure", check_number("Effects exposure", self.exposure, 0.0, 16.0, lo_open=True))
        object.__setattr__(self, "gamma", check_number("Effects gamma", self.gamma, 0.0, 10.0, lo_open=True))
        q = self.jpeg_quality
        if isinstance(q, bool) or not isinstance(q, (int, np.integer)) or not 0 <= q <= 100:
            raise ValueError(f"Effects jpeg_quality must be 0 (off) or an integer in 1..100, got {q!r}")
        object.__setattr__(self, "jpeg_quality", int(q))
        if isinstance(self.seed, bool) or not isinstance(self.seed, (int, np.integer)) or self.seed < 0:
            raise ValueError(f"Effects seed must be a non-negative integer, got {self.seed!r}")

    def for_frame(self, k: int) -> "Effects":
        """These effects with the noise of the ``k``-th frame of a sequence (seed
        ``seed + k``): fresh noise every frame, the same bytes for the same sequence."""
        return replace(self, seed=int(self.seed) + int(k))

    @property
    def active(self) -> bool:
        """True when at least one effect changes the image."""
        return (self.noise_sigma > 0 or self.blur_sigma > 0 or self.vignetting > 0 or self.exposure != 1.0
                or self.gamma != 1.0 or self.jpeg_quality > 0)

    def apply(self, rgb: np.ndarray) -> np.ndarray:
        """The image ``rgb`` (H, W, 3) uint8 with the effects applied (a new uint8 array)."""
        rgb = np.asarray(rgb)
        if rgb.ndim != 3 or rgb.shape[2] != 3 or rgb.dtype != np.uint8:
            raise ValueError(f"Effects.apply needs an (H, W, 3) uint8 image, got {rgb.dtype} {rgb.shape}")
        if not self.active:
            return rgb.copy()
        img = rgb.astype(np.float32)
        if self.blur_sigma > 0:
            k = gaussian_kernel(self.blur_sigma)
            img = cv2.sepFilter2D(img, cv2.CV_32F, k, k, borderType=cv2.BORDER_REFLECT_101)
        if self.vignetting > 0:
            img *= _vignette(img.shape[0], img.shape[1], self.vignetting)[..., None]
        if self.exposure != 1.0 or self.gamma != 1.0:
            img *= np.float32(self.exposure / 255.0)
            np.clip(img, 0.0, 1.0, out=img)
            if self.gamma != 1.0:
                cv2.pow(img, float(self.gamma), dst=img)
            img *= np.float32(255.0)
        if self.noise_sigma > 0:
            noise = np.random.default_rng(self.seed).standard_normal(img.shape, dtype=np.float32)
            noise *= np.float32(self.noise_sigma)
            img += noise
        np.rint(img, out=img)
        np.clip(img, 0, 255, out=img)
        out = img.astype(np.uint8)
        if self.jpeg_quality > 0:
            ok, buf = cv2.imencode(".jpg", out[:, :, ::-1], [cv2.IMWRITE_JPEG_QUALITY, self.jpeg_quality])
            if not ok:
                raise RuntimeError("JPEG encoding failed")
            out = np.ascontiguousarray(cv2.imdecode(buf, cv2.IMREAD_COLOR)[:, :, ::-1])
        return out

    @classmethod
    def parse(cls, text: str) -> "Effects":
        """``"noise=6,blur=1,vignetting=0.3,exposure=1.2,gamma=0.9,jpeg=70,seed=3"`` (any
        subset, any order) -> Effects; ValueError naming an unknown key or a bad value."""
        names = {"noise": "noise_sigma", "blur": "blur_sigma", "vignetting": "vignetting", "seed": "seed",
                 "exposure": "exposure", "gamma": "gamma", "jpeg": "jpeg_quality"}
        kw: dict = {}
        for item in str(text).split(","):
            item = item.strip()
            if not item:
                continue
            key, sep, value = item.partition("=")
            key = key.strip()
            if not sep or key not in names:
                raise ValueError(f"effect {item!r} must be KEY=VALUE with KEY one of {', '.join(names)}")
            try:
                v = float(value)
            except ValueError:
                raise ValueError(f"effect {key}={value!r}: not a number") from None
            if names[key] in ("seed", "jpeg_quality"):
                if v != int(v):
                    raise ValueError(f"effect {key}={value!r} must be a whole number")
                v = int(v)
            kw[names[key]] = v
        return cls(**kw)


class EffectsRenderer:
    """A renderer block seen through a camera's :class:`Effects`: every frame of the wrapped
    renderer gets the effects, with fresh noise per frame (seed ``effects.seed + k`` for
    the k-th frame since construction or the last ``reset()``), the RGB image only (depth
    and ids stay exact)."""

    def __init__(self, renderer, effects: Effects) -> None:
        if not isinstance(effects, Effects):
            raise ValueError(f"effects must be an Effects, got {type(effects).__name__}")
        self.renderer, self.effects, self.frames = renderer, effects, 0

    def reset(self) -> None:
        """Start the frame count (the noise seeds) again at 0, and reset the wrapped renderer."""
        self.frames = 0
        self.renderer.reset()

    def warm_up(self) -> bool:
        """The wrapped renderer's ``warm_up`` (False when it has none)."""
        warm = getattr(self.renderer, "warm_up", None)
        return bool(warm()) if warm is not None else False

    def render(self, world, camera):
        frame = self.renderer.render(world, camera)
        if self.effects.active:
            frame.rgb = self.effects.for_frame(self.frames).apply(frame.rgb)
        self.frames += 1
        return frame
