"""The book's default car detector: what ``fly --vision cascade`` and the target selector use.

Design (chapter 04 explains each part):

1. **One Haar cascade for following views**, trained on the randomised set
   (:mod:`matfly_core.training.randomize`: any paint at market shares, five bodies, any sun, noisy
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

from ..common.resources import DEFAULT_CASCADE_FILE
from .detector import Box, Cv2CascadeDetector, fuse_boxes, to_gray
from .refine import RefineParams, refine_box

#: the refinement of the default detector: GrabCut on a crop 40 % larger than the box on
#: each side, shrunk to 128 px, one iteration (:class:`.refine.RefineParams`' defaults)
DEFAULT_REFINE = RefineParams()

__all__ = ["DEFAULT_DETECTOR_FILE", "DefaultDetectorParams", "DefaultDetector", "default_detector",
           "TRAINING", "following_positives", "train_default_cascade", "REALISTIC_ACQUIRE", "REALISTIC_TRAINING"]

#: the shipped cascade of the default detector (inside the package's data folder)
DEFAULT_DETECTOR_FILE = DEFAULT_CASCADE_FILE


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
    min_neighbors: int = 16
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

    def reset(self) -> None:
        """Nothing to forget between flights (a detector sees one image at a time)."""

    def detect(self, rgb: np.ndarray) -> list[Box]:
        """``[locate(rgb)]``, or ``[]`` when there is no car."""
        b = self.locate(rgb)
        return [] if b is None else [b]


def default_detector(params: DefaultDetectorParams = DefaultDetectorParams(),
                     path: str | Path | None = None) -> DefaultDetector:
    """The book's default detector on the shipped cascade (or on the cascade XML ``path``).
    ValueError when the file is missing or is not an OpenCV cascade."""
    from ..common.resources import data_file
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


#: how the default detector's cascade is trained (:func:`train_default_cascade`): Haar on
#: the truth labels, a 28 x 24 window (boxes padded to its aspect), views within 60 deg of
#: end-on and at least 45 deg from the top of the hemisphere, mirrored samples, 6 stages of
#: hit rate 0.995 and false-alarm rate 0.1 (1e-6 in all), up to 200 stumps a stage,
#: 20,000 features drawn, 2,000 positives and 4,000 re-mined negatives a stage, seed 0
TRAINING = dict(feature="haar", labels="truth", window=(28, 24), max_offset_deg=60.0, min_beta=45.0, mirror=True,
                stages=6, min_hit_rate=0.995, max_false_alarm=0.1, max_weak_count=200, pool=20000, max_pos=2000,
                max_neg=4000, fit="pad", seed=0)


#: the realistic recipe's training set: ``acquire --variation realistic`` (the randomised
#: draws plus the car's shadows, the under-car details and the ground's texture:
#: :data:`matfly_core.training.randomize.REALISTIC`) on a smaller hemisphere (61 x 20 poses, of which
#: the 410 following views are trained on, mirrored) with one negative per pose
REALISTIC_ACQUIRE = dict(variation="realistic", alpha_steps=61, beta_steps=20, negatives_ratio=1)
#: the realistic recipe's training: the default's (:data:`TRAINING`) with 4 stages of 2,000
#: mined negatives and 10,000 features drawn (the smaller set that the ablation of the
#: renders' realism measured; README, "What makes a render look real to the detector")
REALISTIC_TRAINING = dict(TRAINING, stages=4, max_neg=2000, pool=10000)


def following_positives(root: str | Path, max_offset_deg: float) -> set[str]:
    """The positives of a dataset seen within ``max_offset_deg`` of end-on (behind or in
    front of the car, the views a following drone has): hemisphere azimuth alpha with
    ``arccos(|cos alpha|) <= max_offset_deg``."""
    import csv
    if not 0 <= max_offset_deg <= 90:
        raise ValueError(f"max_offset_deg must be in [0, 90] degrees, got {max_offset_deg!r}")
    path = Path(root) / "labels_truth.csv"
    if not path.is_file():
        raise ValueError(f"{str(root)!r} holds no dataset (no labels_truth.csv)")
    keep = set()
    with open(path, newline="") as f:
        for r in csv.DictReader(f):
            if np.degrees(np.arccos(abs(np.cos(float(r["alpha"]))))) <= max_offset_deg + 1e-9:
                keep.add(r["path"])
    return keep


def train_default_cascade(root: str | Path, settings: dict | None = None, pos_paths: set[str] | None = None,
                          neg_paths=None, log=print):
    """Train the default detector's cascade on the dataset folder ``root`` with
    :data:`TRAINING` (``settings`` overrides some of it); ``pos_paths`` / ``neg_paths``
    restrict it to a split. Returns (Cascade, report dict)."""
    from .training import train_detector
    t = dict(TRAINING, **(settings or {}))
    keep = following_positives(root, t["max_offset_deg"])
    if pos_paths is not None:
        keep &= set(pos_paths)
    cascade, rep = train_detector(Path(root), t["feature"], t["stages"], t["labels"], tuple(t["window"]),
                                  t["min_hit_rate"], t["max_false_alarm"], t["seed"], t["pool"], t["max_pos"],
                                  t["max_neg"], t["fit"], t["min_beta"], pos_paths=keep, neg_paths=neg_paths,
                                  log=log, mirror=t["mirror"], max_weak_count=t["max_weak_count"])
    rep["settings"] = t
    return cascade, rep
