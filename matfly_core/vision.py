"""The vision block: where the followed car is in the onboard frame (the paper's Fig. 2).

Two vision blocks (the interface is :class:`matfly_core.blocks.VisionBlock`):

* :class:`SelectorVision` - the paper's system: a detector on the first frame and whenever
  the selector distrusts the tracker, CAMShift otherwise (:class:`matfly_core.track.TargetSelector`).
  Its detector is any :class:`~matfly_core.blocks.DetectorBlock`; the flights use the shipped
  cascade, :func:`load_cascade_detector` (``vision="cascade"``).
* :class:`GroundTruthVision` - the oracle: the tight box of the car's pixels from the
  renderer's id image (``vision="ground_truth"``), so that control errors and vision errors
  can be told apart.
"""
from __future__ import annotations

import os
import time
from pathlib import Path
from typing import Any

import numpy as np

from .blocks import DetectorBlock, Observation
from .resources import data_file

__all__ = ["Observation", "GroundTruthVision", "SelectorVision", "load_cascade_detector",
           "DEFAULT_CASCADE", "VISION_MODES"]

#: the small cascade shipped with the library (built by ``assets/build_cascade.py``)
DEFAULT_CASCADE = data_file("cascades/car_400x300.xml")
#: the named vision blocks of ``FlightConfig.vision``
VISION_MODES = ("ground_truth", "cascade")


class GroundTruthVision:
    """Boxes from the renderer's id image: the tight box of the followed car's pixels
    (None when no pixel of it is visible). Control errors without vision errors."""

    name = "ground_truth"

    def reset(self) -> None:
        pass

    def observe(self, frame: Any, target_id: int) -> Observation:
        t0 = time.perf_counter()
        b = frame.bbox(target_id)
        dt = time.perf_counter() - t0
        if b is None:
            return Observation(None, "none", "target not in view", t_track=dt)
        return Observation(tuple(b), "truth", "renderer ids", t_track=dt)


class _TimedDetector:
    """A detector that adds up the time its ``detect`` calls take [s]."""

    def __init__(self, detector: Any) -> None:
        self.detector = detector
        self.elapsed = 0.0
        self.calls = 0

    def detect(self, image: np.ndarray) -> list:
        t0 = time.perf_counter()
        det = self.detector.detect if hasattr(self.detector, "detect") else self.detector
        out = list(det(image))
        self.elapsed += time.perf_counter() - t0
        self.calls += 1
        return out


class SelectorVision:
    """The paper's vision: detector on the first frame and on re-detection, CAMShift
    otherwise (:class:`matfly_core.track.TargetSelector`).

    detector: a :class:`~matfly_core.blocks.DetectorBlock` (``detect(rgb)``) or a plain
    callable; fusion: the many-boxes-to-one rule of ``detect.detector.fuse_boxes``
    ("max" | "average" | "matfly"); criteria: the selector's
    :class:`~matfly_core.track.SelectorCriteria` (default: the book's)."""

    name = "cascade"

    def __init__(self, detector: DetectorBlock | Any, fusion: str = "max", criteria: Any = None) -> None:
        from .detect.detector import fuse_boxes
        from .track import SelectorCriteria, TargetSelector
        self.timed = _TimedDetector(detector)
        self.selector = TargetSelector(self.timed, criteria=criteria or SelectorCriteria(),
                                       fuse=lambda boxes: fuse_boxes(boxes, fusion))

    def reset(self) -> None:
        self.selector.reset()

    def observe(self, frame: Any, target_id: int) -> Observation:
        t_det0 = self.timed.elapsed
        t0 = time.perf_counter()
        sel = self.selector.step(frame.rgb)
        total = time.perf_counter() - t0
        t_det = self.timed.elapsed - t_det0
        return Observation(None if sel.box is None else tuple(int(v) for v in sel.box), sel.source,
                           sel.reason, frozenset(sel.flags), sel.detection, t_det, total - t_det)


def load_cascade_detector(path: str | os.PathLike | None, width: int = 400, height: int = 300) -> Any:
    """A ``Cv2CascadeDetector`` on the cascade XML ``path`` (None: :data:`DEFAULT_CASCADE`)
    for ``width`` x ``height`` px frames. ValueError when the file is missing or is not an
    OpenCV cascade."""
    from .detect.detector import Cv2CascadeDetector
    from .detect.opencv_xml import load_cascade
    p = Path(path) if path is not None else DEFAULT_CASCADE
    if not p.is_file():
        hint = " (build it: python assets/build_cascade.py)" if path is None else ""
        raise ValueError(f"detector file {str(p)!r} does not exist{hint}")
    try:
        load_cascade(p)                       # our parser: a clear error for non-cascades
    except Exception as exc:                  # noqa: BLE001 - any parse failure is bad input
        raise ValueError(f"detector file {str(p)!r} is not an OpenCV cascade XML: {exc}") from None
    min_side = max(8, int(round(min(width, height) * 0.04)))
    # min_neighbors 16: the shipped 5-stage cascade fires on the car at many neighbouring
    # windows, on clutter at a few. Measured on 88 flight-like views of the lane change
    # (10-18 m behind, 4-5 m up, 400 x 300): misses / false boxes / max-fused IoU >= 0.3
    # = 0 / 37 / 72 % with 3 neighbours, 0 / 5 / 94 % with 12, 0 / 4 / 95 % with 16,
    # 2 / 3 / 97 % with 24.
    return Cv2CascadeDetector(p, scale_factor=1.1, min_neighbors=16, min_size=(min_side, min_side))
