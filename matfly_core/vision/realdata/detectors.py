"""Detector blocks by name, for scoring on real material (``score-real --detector``).

=====================  ===============================================================
``default``            the book's default detector (:func:`matfly_core.detect.default_detector`):
                       one box per frame, the target selector's first-frame box
``default-boxes``      its cascade's grouped boxes, every one (no fusion, no refinement):
                       for frames with many cars
``paper``              the same detector on the cascade trained on the paper's clean set
                       (``data/cascades/car_following_paper_400x300.xml``)
``paper-boxes``        that cascade's grouped boxes, every one
``textured``           the same detector on the cascade trained on the textured renders
                       (``data/cascades/car_following_textured_400x300.xml``, built by
                       ``assets/build_cascade.py --variation textured``; renders only)
``textured-boxes``     that cascade's grouped boxes, every one
``default:FILE``       the default detector's pipeline (blur, cascade, strongest box,
                       GrabCut) on another cascade XML: a retrained cascade compared
                       as the default is (``default-boxes:FILE``: its grouped boxes)
``cascade:FILE``       any OpenCV cascade XML run by ``cv2.CascadeClassifier`` with
                       OpenCV's own defaults (scale 1.1, 3 neighbours, 16 px smallest),
                       every box (``--cascade FILE`` is the same)
``hog``                the HOG family (:mod:`matfly_core.detect.hog_pyramid`): HOG + a
                       linear SVM trained on renders only, slid over an image pyramid,
                       NMS, every box (``data/detectors/hog_following_400x300.yml``,
                       built by ``assets/build_hog.py``)
``hog:FILE``           the same on a HOG model you trained (``train --recipe hog``)
``cnn``                the convolutional family (:mod:`matfly_core.detect.cnn_pyramid`): a
                       small fully convolutional network trained on renders only, run by
                       OpenCV's DNN module over an image pyramid, NMS, every box
                       (``data/detectors/cnn_following_400x300.onnx``, built by
                       ``assets/build_cnn.py``)
``cnn:FILE``           the same on an ONNX model you trained (``train --recipe cnn``)
``hog+cnn``            two stages (:mod:`matfly_core.detect.verified`): the HOG family
                       proposes boxes (down to the SVM margin -1), the CNN family
                       scores each box's crop and keeps those at or above its
                       operating point; every box kept
``hog+cnn:FILE``       the same with an ONNX model you trained (``train --recipe cnn``)
                       as the verifier, the shipped HOG model proposing
``module:Class(k=v)``  a detector block of your own (``detect(rgb) -> boxes``), as the
                       sweep's plug-ins (:mod:`matfly_core.plugins`)
=====================  ===============================================================
"""
from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from ...detect.cnn_pyramid import CNN_DETECTOR_FILE  # the families' shipped files, named by their own modules
from ...detect.hog_pyramid import HOG_DETECTOR_FILE

__all__ = ["BUILT_IN_DETECTORS", "PAPER_DETECTOR_FILE", "TEXTURED_DETECTOR_FILE", "NAMED_CASCADES", "HOG_DETECTOR_FILE",
           "CNN_DETECTOR_FILE", "GroupedBoxes", "detector_by_spec", "detector_label"]

#: the cascade trained on the paper's clean set (package data)
PAPER_DETECTOR_FILE = "cascades/car_following_paper_400x300.xml"
#: the cascade trained on the textured renders (package data)
TEXTURED_DETECTOR_FILE = "cascades/car_following_textured_400x300.xml"
#: the default detector's pipeline on another shipped cascade: name -> package data file
NAMED_CASCADES = {"paper": PAPER_DETECTOR_FILE, "textured": TEXTURED_DETECTOR_FILE}
#: the names :func:`detector_by_spec` knows besides ``cascade:FILE`` and ``module:Class``
BUILT_IN_DETECTORS = ("default", "default-boxes", "paper", "paper-boxes", "textured", "textured-boxes", "hog", "cnn",
                      "hog+cnn")


class GroupedBoxes:
    """Every grouped box of a :class:`~matfly_core.detect.default.DefaultDetector`'s
    cascade (``detect_scored``), before the fusion to one box and its refinement."""

    def __init__(self, detector: Any, name: str) -> None:
        self.detector, self.name = detector, name

    def reset(self) -> None:
        self.detector.reset()

    def detect(self, rgb: np.ndarray) -> list:
        return self.detector.detect_scored(rgb)[0]


def detector_label(spec: str) -> str:
    """The name a detector is reported under: the spec, with a cascade file by its name."""
    spec = spec.strip()
    for head in ("cascade:", "default:", "default-boxes:", "hog:", "cnn:", "hog+cnn:"):
        if spec.startswith(head):
            return head + Path(spec[len(head):]).name
    return spec


#: each sliding-window family: (its name in errors, its shipped file, the script that builds it)
_FAMILIES = {"hog": ("HOG", HOG_DETECTOR_FILE, "build_hog"), "cnn": ("CNN", CNN_DETECTOR_FILE, "build_cnn")}


def _family_file(spec: str, family: str) -> Path:
    """The model file of ``spec`` ("hog" / "cnn": the shipped one, "hog:FILE" / "cnn:FILE":
    FILE); ValueError naming it when it does not exist (with how to build the shipped one)."""
    from ...common.resources import data_file
    what, shipped, build = _FAMILIES[family]
    path = Path(data_file(shipped)) if spec == family else Path(spec[len(family) + 1:])
    if not path.is_file():
        hint = f" (build it: python assets/{build}.py)" if spec == family else ""
        raise ValueError(f"{what} model file {str(path)!r} does not exist{hint}")
    return path


def detector_by_spec(spec: str) -> Any:
    """The detector block of ``spec`` (see the module doc); ValueError naming what is wrong."""
    from ...detect.default import default_detector
    from ...common.resources import data_file
    spec = spec.strip()
    if spec in ("default", "default-boxes"):
        d = default_detector()
        return d if spec == "default" else GroupedBoxes(d, spec)
    if spec.removesuffix("-boxes") in NAMED_CASCADES:
        name = spec.removesuffix("-boxes")
        d = default_detector(path=data_file(NAMED_CASCADES[name]))
        d.name = name
        return d if spec == name else GroupedBoxes(d, spec)
    if spec == "hog" or spec.startswith("hog:"):
        from ...detect.hog_pyramid import HogPyramidDetector
        return HogPyramidDetector(_family_file(spec, "hog"), name=detector_label(spec))
    if spec == "cnn" or spec.startswith("cnn:"):
        from ...detect.cnn_pyramid import CnnPyramidDetector
        return CnnPyramidDetector(_family_file(spec, "cnn"), name=detector_label(spec))
    if spec == "hog+cnn" or spec.startswith("hog+cnn:"):
        from ...detect.verified import VerifiedDetector
        cnn = "cnn" if spec == "hog+cnn" else "cnn:" + spec[len("hog+cnn:"):]
        return VerifiedDetector(_family_file("hog", "hog"), _family_file(cnn, "cnn"), name=detector_label(spec))
    for head in ("default:", "default-boxes:"):
        if spec.startswith(head):
            d = default_detector(path=Path(spec[len(head):]))
            return d if head == "default:" else GroupedBoxes(d, detector_label(spec))
    if spec.startswith("cascade:"):
        from ...detect.detector import Cv2CascadeDetector
        path = Path(spec[len("cascade:"):])
        if not path.is_file():
            raise ValueError(f"cascade file {str(path)!r} does not exist")
        try:
            return Cv2CascadeDetector(path, scale_factor=1.1, min_neighbors=3, min_size=(16, 16),
                                      name=detector_label(spec))
        except Exception as exc:  # noqa: BLE001 - cv2 refuses a file that is not a cascade
            raise ValueError(f"cascade file {str(path)!r} is not an OpenCV cascade XML: {exc}") from None
    if ":" in spec:
        from ...plugins import BlockSpec
        parsed = BlockSpec.parse("vision", spec)       # the plug-in syntax; built as a detector below
        return BlockSpec("detector", parsed.module, parsed.factory, parsed.kwargs).build()
    raise ValueError(f"unknown detector {spec!r}; allowed: {', '.join(BUILT_IN_DETECTORS)}, default:FILE, "
                     "default-boxes:FILE, cascade:FILE, hog:FILE, cnn:FILE, hog+cnn:FILE, "
                     "or a detector block of your own as module:Class[(key=value,...)]")
