"""Car detectors: the book's default detector, the cascade, HOG and CNN families, their training,
and the two-stage detector of the last two.

    from matfly_core.detect import default_detector
    det = default_detector()                 # the shipped Haar cascade, fused and refined
    box = det.locate(rgb)                    # (x, y, w, h) px, or None: no car

What the package offers here (each imported on first use, so that ``import
matfly_core.detect.integral`` - or any light submodule - does not pull in the rest):

=========================  ==================  ============================================
name                       from                what
=========================  ==================  ============================================
``default_detector``       :mod:`.default`     the book's default detector (chapter 04)
``DefaultDetector``        :mod:`.default`     its class: cascade(s), fusion, refinement
``DefaultDetectorParams``  :mod:`.default`     how it runs, fuses and refines
``train_default_cascade``  :mod:`.default`     its cascade's training recipe on a dataset
``CascadeDetector``        :mod:`.detector`    the numpy sliding-window cascade detector
``Cv2CascadeDetector``     :mod:`.detector`    ``cv2.CascadeClassifier`` on a cascade XML
``fuse_boxes``             :mod:`.detector`    a frame's boxes to one (max, average, ...)
``HogDetector``            :mod:`.hog`         HOG + linear SVM (``cv2.ml``), OpenCV's grouping
``train_hog``              :mod:`.hog`         its training
``HogPyramidDetector``     :mod:`.hog_pyramid`  the HOG family: pyramid, NMS (``hog``)
``train_hog_family``       :mod:`.hog_training` its recipe: hard negatives, real negatives
``CnnPyramidDetector``     :mod:`.cnn_pyramid`  the CNN family: ONNX run by ``cv2.dnn`` (``cnn``)
``train_cnn_family``       :mod:`.cnn_training` its recipe (real negatives too), with PyTorch
``VerifiedDetector``       :mod:`.verified`    two stages: HOG proposes, the CNN verifies (``hog+cnn``)
``Cascade``                :mod:`.model`       a trained cascade (stages of weak trees)
``train_detector``         :mod:`.training`    the trainer: Haar, LBP or HOG on a dataset
``load_cascade``           :mod:`.opencv_xml`  an OpenCV cascade XML as a :class:`Cascade`
``save_cascade``           :mod:`.opencv_xml`  a :class:`Cascade` as OpenCV XML
=========================  ==================  ============================================

(The interface every detector has is :class:`matfly_core.blocks.DetectorBlock`. The scoring of a detector on labelled frames is :func:`matfly_core.detect.evaluate.evaluate`:
its name is its module's, so the package does not hand it out.)
"""
from __future__ import annotations

from ..common.lazy import lazy_face


#: public name -> the submodule that defines it
_WHERE = {
    "default_detector": "default", "DefaultDetector": "default", "DefaultDetectorParams": "default",
    "train_default_cascade": "default",
    "CascadeDetector": "detector", "Cv2CascadeDetector": "detector",
    "fuse_boxes": "detector",
    "HogDetector": "hog", "train_hog": "hog",
    "HogPyramidDetector": "hog_pyramid", "train_hog_family": "hog_training",
    "CnnPyramidDetector": "cnn_pyramid", "train_cnn_family": "cnn_training",
    "VerifiedDetector": "verified",
    "Cascade": "model",
    "train_detector": "training",
    "load_cascade": "opencv_xml", "save_cascade": "opencv_xml",
}

__all__ = sorted(_WHERE)


__getattr__, __dir__ = lazy_face(__name__, _WHERE, globals())
