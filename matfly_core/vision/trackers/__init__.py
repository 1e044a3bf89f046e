"""Trackers as blocks, by name: the paper's CAMShift and the trackers people use beside it.

Each tracker is a block with ``init(image, box) -> TrackResult`` and ``update(image) ->
TrackResult`` (:class:`matfly_core.blocks.TrackerBlock`), its result carrying a confidence
in 0..1 and the tracker its ``confidence_floor``; the vision target selector
(:class:`matfly_core.vision.track.TargetSelector`) decides per frame between detector and
tracker with one rule, :meth:`matfly_core.vision.track.SelectorCriteria.check`.

- :mod:`.registry`: the names (``fly --tracker NAME``, ``FlightConfig.tracker``, the sweep key);
- :mod:`.colour_camshift`: CAMShift on a joint hue-saturation-value model (colourless cars);
- :mod:`.opencv_trackers`: OpenCV's CSRT, KCF, MIL, MOSSE and MedianFlow, wrapped;
- :mod:`.kalman`: a constant-velocity Kalman filter on a box (checked against ``cv2.KalmanFilter``);
- :mod:`.by_detection`: tracking by detection with that filter, IoU gating, coasting;
- :mod:`.window_detection`: tracking by detection in a search window around the filter's
  prediction (the cascade, moved with the camera's turn, the size from the refined box);
- :mod:`.compare`: the trackers side by side on one rendered sequence (chapter 05).
"""
from .registry import (DEFAULT_TRACKER, PAPER_TRACKER, TRACKERS, TrackerSpec, check_tracker_name, make_tracker,
                       tracker_names, tracker_spec)

__all__ = ["DEFAULT_TRACKER", "PAPER_TRACKER", "TRACKERS", "TrackerSpec", "check_tracker_name", "make_tracker",
           "tracker_names", "tracker_spec"]
