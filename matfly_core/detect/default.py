"""The book's default car detector: what ``fly --vision cascade`` and the target selector use.

Design (chapter 04 explains each part):

1. **One Haar cascade for following views**, trained on the randomised set
   (:mod:`matfly_core.randomize`: any paint at market shares, five bodies, any sun, noisy
   cameras) and only on the views a following drone has of a car: within 60 degrees of
   end-on (behind or in front), at least 45 degrees from the top of the hemisphere, each
   sample also mirrored. Its window is 28 x 24 px (1.17:1), the shape of a car seen from
   behind; a car seen from 46 degrees off behind (aspect ~1.9) is still covered at
   IoU >= 0.6 by one window, which the refinement then tightens. The cascade is a plain
   OpenCV cascade XML shipped in ``data/cascades/`` (``cv2.CascadeClassifier`` loads it;
   ``assets/build_cascade.py`` rebuilds it) and runs with ``cv2.detectMultiScale2``.
2. **Fusion**: the grouped box supported by the most raw windows ("strongest").
3. **Refinement** (:mod:`.refine`): GrabCut in a crop around the fused box gives the car's
   own tight box, whatever its paint and through sensor noise.

``locate(rgb)`` is the one box the target selector takes on a first frame (None: no car);
``detect(rgb)`` returns it as a list (the ``DetectorBlock`` interface); ``detect_scored``
the cascade's grouped boxes with their raw-window counts, before fusion.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Optional

import numpy as np

from .detector import Box, Cv2CascadeDetector, fuse_boxes, to_gray
from .refine import RefineParams, refine_box

#: the refinement of the default detector: GrabCut on a crop 40 % larger than the box on
#: each side, shrunk to 96 px, one iteration (:class:`.refine.RefineParams`' defaults)
DEFAULT_REFINE = RefineParams()

__all__ = ["DEFAULT_DETECTOR_FILE", "DefaultDetectorParams", "DefaultDetector", "default_detector"]

#: the shipped cascade of the default detector (inside the package's data folder)
DEFAULT_DETECTOR_FILE = "cascades/car_following_400x300.xml"


@dataclass(frozen=True)
class DefaultDetectorParams:
    """How the default detector runs its cascade (``detectMultiScale`` arguments), fuses and
    refines. blur_px: a Gaussian blur of this kernel size (odd px; 0: none) on the gray image
    before the cascade; scale_factor: pyramid step; min_neighbors: raw windows a box needs;
    min_size: smallest box searched, px; fusion: the many-to-one rule
    (:data:`.detector.FUSIONS`); refine: :class:`.refine.RefineParams`, or None for the
    fused box as it is."""

    blur_px: int = 3
    scale_factor: float = 1.2
    min_neighbors: int = 8
    min_size: tuple[int, int] = (16, 16)
    fusion: str = "strongest"
    refine: Optional[RefineParams] = DEFAULT_REFINE

    def __post_init__(self) -> None:
        from .detector import FUSIONS
        if not (isinstance(self.scale_factor, (int, float)) and 1.0 < self.scale_factor <= 2.0):
            raise ValueError(f"scale_factor must be in (1, 2], got {self.scale_factor!r}")
        if isinstance(self.min_neighbors, bool) or not isinstance(self.min_neighbors, int) or self.min_neighbors < 0:
            raise ValueError(f"min_neighbors must be a whole number >= 0, got {self.min_neighbors!r}")
        if self.blur_px not in (0, 3, 5, 7):
            raise ValueError(f"blur_px must be 0 (off), 3, 5 or 7, got {self.blur_px!r}")
        if self.fusion not in FUSIONS:
            raise ValueError(f"fusion {self.fusion!r} not allowed; allowed: {', '.join(FUSIONS)}")


class DefaultDetector:
    """The cascade(s) of ``paths`` (OpenCV XML), fused and refined (see the module doc)."""

    name = "default"

    def __init__(self, paths: list[str | Path], params: DefaultDetectorParams = DefaultDetectorParams()) -> None:
        if not paths:
            raise ValueError("the default detector needs at least one cascade file")
        self.params = params
        self.cascades = [Cv2CascadeDetector(p, scale_factor=params.scale_factor, min_neighbors=params.min_neighbors,
                                            min_size=params.min_size, name=Path(p).stem) for p in paths]

    def detect_scored(self, rgb: np.ndarray) -> tuple[list[Box], list[float]]:
        """Every cascade's grouped boxes (x, y, w, h px) with their raw-window counts."""
        import cv2
        gray = to_gray(rgb)
        if self.params.blur_px:
            gray = cv2.GaussianBlur(gray, (self.params.blur_px, self.params.blur_px), 0)
        boxes, scores = [], []
        for c in self.cascades:
            b, s = c.detect_scored(gray)
            boxes += b
            scores += s
        return boxes, scores

    def locate(self, rgb: np.ndarray) -> Optional[Box]:
        """The car's box (x, y, w, h px) or None."""
        boxes, scores = self.detect_scored(rgb)
        fused = fuse_boxes(boxes, self.params.fusion, scores if self.params.fusion == "strongest" else None)
        if fused is None or self.params.refine is None:
            return fused
        return refine_box(rgb, fused, self.params.refine)[0]

    def detect(self, rgb: np.ndarray) -> list[Box]:
        """``[locate(rgb)]``, or ``[]`` when there is no car."""
        b = self.locate(rgb)
        return [] if b is None else [b]


def default_detector(params: DefaultDetectorParams = DefaultDetectorParams(),
                     path: str | Path | None = None) -> DefaultDetector:
    """The book's default detector on the shipped cascade (or on the cascade XML ``path``).
    ValueError when the file is missing or is not an OpenCV cascade."""
    from ..resources import data_file
    from .opencv_xml import load_cascade
    p = Path(path) if path is not None else data_file(DEFAULT_DETECTOR_FILE)
    if not p.is_file():
        hint = " (build it: python assets/build_cascade.py)" if path is None else ""
        raise ValueError(f"detector file {str(p)!r} does not exist{hint}")
    try:
        load_cascade(p)
    except Exception as exc:  # noqa: BLE001 - any parse failure is bad input
        raise ValueError(f"detector file {str(p)!r} is not an OpenCV cascade XML: {exc}") from None
    return DefaultDetector([p], params)
