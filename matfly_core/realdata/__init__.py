"""Real footage: readers of real material and the scoring of detector and tracker blocks on it.

- :mod:`.sources`: crops (one car or none), photos with YOLO / VOC boxes
- :mod:`.clip_truth`: a fixed-camera clip's moving cars from a background model, a contact sheet
- :mod:`.scoring`: found, boxes off any car, car-free frames with a box, per car size
- :mod:`.detectors`: detector blocks by name (``default``, ``paper``, ``cascade:FILE``, ``module:Class``)
- :mod:`.tracking`: a tracker started on each car entering a clip, scored until it leaves
- :mod:`.cli`: ``python -m matfly_core score-real``
"""
from __future__ import annotations

from .scoring import SIZE_BINS, SourceTally, format_table, score_samples
from .sources import CROP_CAR_WIDTH_PX, FRAME_SIZE, Sample, place_crop, read_crops, read_labelled_images

__all__ = ["Sample", "CROP_CAR_WIDTH_PX", "FRAME_SIZE", "place_crop", "read_crops", "read_labelled_images",
           "SIZE_BINS", "SourceTally", "score_samples", "format_table"]
