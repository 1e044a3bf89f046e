"""Real footage: readers of real material and the scoring of detector and tracker blocks on it.

- :mod:`.sources`: crops (one car or none), photos with YOLO / VOC boxes
- :mod:`.clip_truth`: a fixed-camera clip's moving cars from a background model, a contact sheet
- :mod:`.scoring`: found, boxes off any car, car-free frames with a box, per car size
- :mod:`.curve`: a ranking detector's operating curve: found as it is made stricter, the best within a budget
- :mod:`.detectors`: detector blocks by name (``default``, ``paper``, ``cascade:FILE``, ``module:Class``)
- :mod:`.tracking`: a tracker started on each car entering a clip, scored until it leaves
- :mod:`.cli`: ``python -m matfly_core score-real``
"""
from __future__ import annotations

from ...common.lazy import lazy_face


#: public name -> the submodule that defines it (imported on first use, so that the command
#: line's ``import matfly_core.vision.realdata.cli`` stays light)
_WHERE = {
    "Sample": "sources", "CROP_CAR_WIDTH_PX": "sources", "FRAME_SIZE": "sources", "place_crop": "sources",
    "read_crops": "sources", "read_labelled_images": "sources", "scale_samples": "sources",
    "SIZE_BINS": "scoring", "SourceTally": "scoring", "score_samples": "scoring", "format_table": "scoring",
    "operating_curve": "curve", "format_curves": "curve",
    "moving_boxes": "clip_truth", "contact_sheet": "clip_truth",
    "detector_by_spec": "detectors", "tracker_by_name": "tracking", "score_tracking": "tracking",
    "score_real": "cli",
}

__all__ = sorted(_WHERE)


__getattr__, __dir__ = lazy_face(__name__, _WHERE, globals())
