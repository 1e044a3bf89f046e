"""The vision block: where the followed car is in the onboard frame (the paper's Fig. 2).

Two vision blocks (the interface is :class:`matfly_core.blocks.VisionBlock`):

* :class:`SelectorVision` - the paper's system: a detector on the first frame and whenever
  the selector distrusts the tracker, CAMShift otherwise (:class:`matfly_core.vision.track.TargetSelector`).
  Its detector is any :class:`~matfly_core.blocks.DetectorBlock`; the flights use the book's
  default detector (:func:`matfly_core.detect.default.default_detector`: the shipped
  following-view cascade, fused and refined), :func:`load_cascade_detector`
  (``vision="cascade"``).
* :class:`GroundTruthVision` - the oracle: the tight box of the car's pixels from the
  renderer's id image (``vision="ground_truth"``), so that control errors and vision errors
  can be told apart.
"""
from __future__ import annotations

import os
import time
from typing import Any

import numpy as np

from ..blocks import DetectorBlock, Observation
from ..common.resources import DEFAULT_CASCADE_FILE, data_file

__all__ = ["Observation", "GroundTruthVision", "SelectorVision", "flight_tracker", "load_cascade_detector",
           "DEFAULT_CASCADE", "VISION_MODES"]

#: the default detector's cascade, shipped with the library (built by ``assets/build_cascade.py``)
DEFAULT_CASCADE = data_file(DEFAULT_CASCADE_FILE)
#: the named vision blocks of ``FlightConfig.vision``
from ..block_data import VISION_MODES  # noqa: E402  (the modes are the interfaces' data)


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

    def reset(self) -> None:
        """Nothing to forget between flights (a detector sees one image at a time)."""

    def detect(self, image: np.ndarray) -> list:
        t0 = time.perf_counter()
        det = self.detector.detect if hasattr(self.detector, "detect") else self.detector
        out = list(det(image))
        self.elapsed += time.perf_counter() - t0
        self.calls += 1
        return out


def flight_tracker() -> Any:
    """The flights' tracker: CAMShift (:class:`~matfly_core.vision.track.CamShiftTracker`) with
    32 hue bins, on frames median-filtered over 5 x 5 px.

    The median: sensor noise scatters single pixels' hue and saturation, the back-projection
    turns speckled and the window's size jumps, so the selector keeps re-detecting. Measured
    on the 33 s object_tracking flight (stand-off RMS after 3 s, detector runs): blue car
    clean 0.88 m / 1 without the median, 0.93 m / 1 with it; blue car with noise sigma 6 and
    blur 1 px 5.38 m / 77 and 0.85 m / 2.

    32 hue bins (11.25 degrees each) instead of the demo's 16: a red car (H 0 of 180) and the
    lane change's orange cones (H 11) share bin 0 of 16, so past the gates the window takes
    cones in, jumps and merges. Chosen on the default seeds (red car: stand-off RMS 8.54 m
    with 16 bins, 1.13 m with 32; two_cars seeds 0-5: 4.7-15.9 m and seed 0 lost at 32.95 s,
    against 1.1-1.7 m, all ending on the followed car) and checked on seeds it was not chosen
    on: two_cars seeds 6-9 11.2-18.7 m (seed 8 lost) against 1.1-3.0 m; a red car at seeds 7
    and 8 11.1 / 8.5 m against 1.1 / 1.1 m; two_cars with the second car beside lost at 31.9 s
    against 1.13 m. What it costs: a white and a silver car at seed 8 hold the stand-off worse
    (3.75 and 2.47 m with 16 bins, 10.4 and 12.2 m with 32; "ok" either way): in the
    brightness-and-hue model the finer hue bins of a few saturated pixels count more."""
    from .camshift import CamShiftTracker
    from .colour_model import HueHistogramParams
    return CamShiftTracker(histogram=HueHistogramParams(bins=32), smooth_px=5)


class SelectorVision:
    """The paper's vision: detector on the first frame and on re-detection, CAMShift
    otherwise (:class:`matfly_core.vision.track.TargetSelector`).

    detector: a :class:`~matfly_core.blocks.DetectorBlock` (``detect(rgb)``) or a plain
    callable; fusion: the many-boxes-to-one rule of ``detect.detector.fuse_boxes``
    ("max" | "average" | "matfly"); criteria: the selector's
    :class:`~matfly_core.vision.track.SelectorCriteria` (default: the book's, or the named
    tracker's); tracker: a :class:`~matfly_core.blocks.TrackerBlock`, or a tracker's name of
    :mod:`matfly_core.vision.trackers` (default: :func:`flight_tracker`, the paper's CAMShift)."""

    name = "cascade"

    def __init__(self, detector: DetectorBlock | Any, fusion: str = "max", criteria: Any = None,
                 tracker: Any = None) -> None:
        from ..detect.detector import fuse_boxes
        from .selector import SelectorCriteria, TargetSelector
        self.timed = _TimedDetector(detector)
        if isinstance(tracker, str):
            from .trackers import tracker_spec
            spec = tracker_spec(tracker)
            tracker, criteria = spec.build(self.timed), criteria or spec.criteria
        self.selector = TargetSelector(self.timed, tracker=tracker or flight_tracker(),
                                       criteria=criteria or SelectorCriteria(),
                                       fuse=lambda boxes: fuse_boxes(boxes, fusion))

    def reset(self) -> None:
        """A new flight: the selector searches again and the tracker forgets its target."""
        self.selector.reset()
        if hasattr(self.selector.tracker, "reset"):
            self.selector.tracker.reset()
        self._last_rotation = None

    def _tell_camera_motion(self, frame: Any) -> None:
        """A tracker with ``camera_moved(H)`` is told how the camera turned since the last
        frame: ``H = K R K^-1`` with ``R`` the rotation from the last camera frame to this one
        (the drone's attitude, which the reference generator derotates with too); the
        camera's travel is left out (the car is 15 m away, the drone moves < 1 m a frame)."""
        cam = getattr(frame, "camera", None)
        tracker = self.selector.tracker
        if cam is None or not hasattr(tracker, "camera_moved"):
            return
        R = np.asarray(cam.pose, float)[:3, :3]
        last, self._last_rotation = getattr(self, "_last_rotation", None), R
        if last is None or self.selector.state != "track":
            return
        K = np.asarray(cam.K, float)
        cached = getattr(self, "_K_inverse", None)
        if cached is None or not np.array_equal(cached[0], K):
            cached = self._K_inverse = (K.copy(), np.linalg.inv(K))   # the camera's K stays for a flight
        tracker.camera_moved(K @ (R.T @ last) @ cached[1])

    def observe(self, frame: Any, target_id: int) -> Observation:
        t_det0 = self.timed.elapsed
        t0 = time.perf_counter()
        self._tell_camera_motion(frame)
        sel = self.selector.step(frame.rgb)
        total = time.perf_counter() - t0
        t_det = self.timed.elapsed - t_det0
        return Observation(None if sel.box is None else tuple(int(v) for v in sel.box), sel.source,
                           sel.reason, frozenset(sel.flags), sel.detection, t_det, total - t_det)


def load_cascade_detector(path: str | os.PathLike | None = None) -> Any:
    """The detector of ``vision="cascade"``: the book's default detector
    (:func:`matfly_core.detect.default.default_detector`) on the cascade XML ``path``
    (None: :data:`DEFAULT_CASCADE`). ValueError when the file is missing or is not an
    OpenCV cascade."""
    from ..detect.default import default_detector
    return default_detector(path=path)
