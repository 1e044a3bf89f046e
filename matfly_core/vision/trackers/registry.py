"""The trackers by name: what ``fly --tracker NAME``, ``FlightConfig.tracker`` and the sweep key
``tracker`` choose from.

Each name gives a :class:`TrackerSpec`: a line about it, how to build the tracker block
(some need the flight's detector) and the selector's criteria it is judged by
(:class:`~matfly_core.vision.track.SelectorCriteria`; the rule itself is
:meth:`SelectorCriteria.check`). The colour trackers keep the paper's criteria (mass, area,
aspect, border, size); OpenCV's trackers have no colour mass, so they are judged by their
confidence, by shrinking, and every ``verify_every`` frames by the detector's box.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable

from ..track import SelectorCriteria

__all__ = ["TrackerSpec", "TRACKERS", "tracker_names", "tracker_spec", "make_tracker", "check_tracker_name",
           "DEFAULT_TRACKER", "PAPER_TRACKER"]

#: the paper's tracker (chapter 05)
PAPER_TRACKER = "camshift"
#: the flights' default tracker, chosen by the sweeps in the README ("Choosing the flight's tracker",
#: "The targets, measured on worlds 0-9"): the window's tracking by detection on every 2nd frame. On
#: worlds 10 and 11 it held the same 34 of 36 flights as ``window`` (which scans every frame); on
#: worlds 0-9 156 of 160 (six paints and two car models, clean and through noise 6 / blur 1;
#: ``window`` 157, the paper's CAMShift 105), and its flight is 1.1-1.3 times as fast as ``window``'s
DEFAULT_TRACKER = "window_k2"


@dataclass(frozen=True)
class TrackerSpec:
    """A tracker by name: ``build(detector)`` makes a fresh tracker block; ``criteria``: the
    selector's criteria for it; ``about``: one line for people; ``range_cue``: what the
    reference generator reads the range from with this tracker's boxes
    (:attr:`matfly_core.flight_control.reference.ReferenceGains.range_cue`): "area" for a CAMShift window
    (its height is the colour blob's, view-dependent; its area 1.46 x the car's), "height"
    for a box as tight as the detector's (its width takes the car's side in when the car is
    seen obliquely in the lane change, its height does not), "ground" for a box whose
    size is unsure but whose bottom edge sits on the wheels (the ray through it meets the
    flat road: no size at all).

    Measured with MedianFlow (33 s object_tracking, stand-off RMS): white car, clean camera,
    world 0: 4.85 m with the area cue, 4.53 m with the height cue; white car through noise
    6 / blur 1, world 10: 3.88 m and 3.63 m, and 0.71 m with the ground cue, which OpenCV's
    trackers now use (``_specs``)."""

    name: str
    about: str
    build: Callable[[Any], Any]
    criteria: SelectorCriteria
    range_cue: str = "height"


#: OpenCV trackers: re-detect when the box shrank to 40 % of its first area, and check the
#: box against the detector every 20 frames (1 s at 20 Hz): a drift when the two overlap by
#: IoU < 0.3 or differ in area by more than 1.3. A fixed-size box (KCF, MIL, MOSSE) takes
#: the car's new size from such a detection; a box that scales (CSRT, MedianFlow) and kept
#: points of the road grows past the car without it. Measured with MedianFlow on world 10,
#: noise 6 / blur 1 (white, silver, black, yellow; stand-off RMS): area check 1.3: all four
#: "ok", 3.9 / 5.0 / 6.1 / 1.8 m; 1.6: 3.2 / 5.3 m, black lost at 31.9 s, 1.4 m; no area
#: check: white 2.3 m, black lost at 22.7 s (its box grew to 3x the car's). The cascade's
#: own box through that noise is 0.7-1.35 x the true area, which a re-start hands on to
#: the range the reference generator reads.
_OPENCV_CRITERIA = SelectorCriteria(min_mass_fraction=0.0, min_area_fraction=0.4, verify_every=20)


def _camshift(_detector: Any) -> Any:
    from .. import flight_tracker
    return flight_tracker()


def _joint(_detector: Any) -> Any:
    from .colour_camshift import JointCamShiftTracker
    return JointCamShiftTracker()


def _opencv(kind: str) -> Callable[[Any], Any]:
    def build(_detector: Any) -> Any:
        from .opencv_trackers import OpenCVTracker
        return OpenCVTracker(kind)
    return build


def _by_detection(every: int, max_coast: int) -> Callable[[Any], Any]:
    def build(detector: Any) -> Any:
        from .by_detection import DetectionTracker
        if detector is None:
            raise ValueError("tracking by detection needs the flight's detector")
        return DetectionTracker(detector, every=every, max_coast=max_coast)
    return build


def _in_window(every: int, max_coast: int) -> Callable[[Any], Any]:
    def build(detector: Any) -> Any:
        from .window_detection import WindowDetectionTracker
        if detector is None:
            raise ValueError("tracking by detection needs the flight's detector")
        return WindowDetectionTracker(detector, every=every, max_coast=max_coast)
    return build


def _specs() -> dict[str, TrackerSpec]:
    from .opencv_trackers import OPENCV_TRACKERS
    out = {
        "camshift": TrackerSpec("camshift", "the paper's CAMShift on the hue back-projection (32 hue bins, "
                                "brightness bins for a colourless car, 5 px median)", _camshift, SelectorCriteria(), "area"),
        "camshift_hsv": TrackerSpec("camshift_hsv", "CAMShift on a joint hue-saturation-value model against the "
                                    "box's surroundings (holds white, silver and black cars)", _joint,
                                    SelectorCriteria(), "area"),
    }
    about = {"csrt": "OpenCV's CSRT (correlation filter, channel and spatial reliability)",
             "kcf": "OpenCV's KCF (kernelised correlation filter, fixed size)",
             "mil": "OpenCV's MIL (multiple-instance learning, fixed size)",
             "mosse": "OpenCV's legacy MOSSE (correlation filter, fixed size, fastest)",
             "medianflow": "OpenCV's legacy MedianFlow (forward-backward optical flow)"}
    # OpenCV's trackers read the range from the box's bottom edge on the road (``range_cue``
    # "ground"): measured on worlds 10 and 11, white, silver and black through noise 6 / blur 1,
    # 33 s object_tracking (held: ok, >= 98 % of frames with a box, stand-off RMS <= 2 m), the
    # height cue held 0 of 6 flights with KCF, MOSSE and MedianFlow each (lost at 15-31 s, or
    # 3.6-9.1 m behind), the ground cue 6, 6 and 5 (0.60-1.18 m; MedianFlow's black car at
    # world 11 2.39 m); CSRT and MIL (20-30 times slower) were not flown. Tracking by detection
    # keeps the height of the detector's refined box: `detection_k3` lost all 6 with either cue
    # (at 9.8-28.4 s: the whole-frame detector misses the noisy colourless cars)
    for kind in OPENCV_TRACKERS:
        out[kind] = TrackerSpec(kind, about[kind], _opencv(kind), _OPENCV_CRITERIA, range_cue="ground")
    out["detection"] = TrackerSpec("detection", "tracking by detection: the detector every frame, a "
                                   "constant-velocity Kalman filter, IoU gating, coasting", _by_detection(1, 10),
                                   SelectorCriteria(min_mass_fraction=0.0))
    out["detection_k3"] = TrackerSpec("detection_k3", "tracking by detection on every 3rd frame, the Kalman "
                                      "filter's prediction between", _by_detection(3, 4),
                                      SelectorCriteria(min_mass_fraction=0.0))
    # the range from the box's bottom edge on the flat road: its size through noise is off by up to a
    # fifth, which the height cue reads as range (world 10 / 11, noise 6 / blur 1, stand-off RMS:
    # white 0.79 / 2.54 m with the height cue, 0.58 / 0.64 m with the ground cue; silver 2.70 / 2.06
    # and 0.48 / 0.52 m)
    out["window"] = TrackerSpec("window", "tracking by detection in a search window: the detector's cascade "
                                "around the Kalman filter's prediction (moved with the camera's turn) every "
                                "frame, a colour gate against the other cars, the size from its refined box every 3rd, "
                                "the range from the box's bottom edge on the ground", _in_window(1, 10),
                                SelectorCriteria(min_mass_fraction=0.0), range_cue="ground")
    out["window_k2"] = TrackerSpec("window_k2", "the window's tracking by detection on every 2nd frame (the "
                                   "filter's prediction, moved with the camera's turn, between; the size from "
                                   "every 3rd detection's refined box)", _in_window(2, 5),
                                   SelectorCriteria(min_mass_fraction=0.0), range_cue="ground")
    return out


#: every tracker by name
TRACKERS: dict[str, TrackerSpec] = _specs()


def tracker_names() -> tuple[str, ...]:
    """The names a flight's ``tracker`` may take."""
    return tuple(TRACKERS)


def check_tracker_name(name: Any) -> str:
    """``name`` if it names a tracker; ValueError naming it and the allowed names otherwise."""
    if not isinstance(name, str) or name not in TRACKERS:
        raise ValueError(f"unknown tracker {name!r}; allowed: {', '.join(TRACKERS)}")
    return name


def tracker_spec(name: str) -> TrackerSpec:
    """The :class:`TrackerSpec` of ``name`` (ValueError for an unknown one)."""
    return TRACKERS[check_tracker_name(name)]


def make_tracker(name: str, detector: Any = None) -> Any:
    """A fresh tracker block by name (``detector``: the flight's, for tracking by detection)."""
    return tracker_spec(name).build(detector)
