"""The real footage the book ships (package data, :mod:`matfly_core.common.resources`): Udacity's
dashcam photos and clip, MIT licence (``data/real/udacity_dashcam/LICENSE``), with the
book's own hand-drawn VOC boxes of the photos' cars (``labels/``)."""
from __future__ import annotations

from pathlib import Path

from ...common.resources import data_file

__all__ = ["DASHCAM", "dashcam_photos", "dashcam_labels", "dashcam_clip", "dashcam_license"]

#: the folder of the shipped dashcam material inside ``matfly_core/data``
DASHCAM = "real/udacity_dashcam"


def dashcam_photos() -> Path:
    """The folder of the six 1280 x 720 photos (test1.jpg ... test6.jpg)."""
    return data_file(f"{DASHCAM}/test1.jpg").parent


def dashcam_labels() -> Path:
    """The folder of their Pascal VOC boxes (test1.xml ...)."""
    return data_file(f"{DASHCAM}/labels/test1.xml").parent


def dashcam_clip() -> Path:
    """The 38-frame 1280 x 720 clip (25 fps; the camera moves: no background-model truth)."""
    return data_file(f"{DASHCAM}/test_video.mp4")


def dashcam_license() -> Path:
    """The MIT licence the material ships under."""
    return data_file(f"{DASHCAM}/LICENSE")
