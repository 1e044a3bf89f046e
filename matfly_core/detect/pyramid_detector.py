"""What the sliding-window families share once their windows are scored: the boxes thinned by
non-maximum suppression, clipped to the image, strongest first, and the ``DetectorBlock``
methods on top (:class:`PyramidDetector`; the HOG family, :mod:`.hog_pyramid`, and the CNN
family, :mod:`.cnn_pyramid`, each give it their ``windows``)."""
from __future__ import annotations

import numpy as np

from .detector import Box, to_gray
from .nms import non_max_suppression

__all__ = ["PyramidDetector"]


class PyramidDetector:
    """A detector block (``detect(rgb) -> boxes``, ``detect_scored``, ``locate``, ``reset``)
    over ``windows(gray) -> (boxes (n, 4) float px, scores (n,))``, a subclass's; ``params``
    (a :class:`.hog_pyramid.PyramidParams`) gives the NMS overlap."""

    params = None

    def windows(self, gray: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        raise NotImplementedError

    def detect_scored(self, image: np.ndarray) -> tuple[list[Box], list[float]]:
        """Boxes (x, y, w, h) px after NMS, clipped to the image, strongest first, with their scores."""
        gray = to_gray(image)
        boxes, scores = self.windows(gray)
        return self.thinned(boxes, scores, gray.shape[:2])

    def thinned(self, boxes: np.ndarray, scores: np.ndarray, shape: tuple[int, int]) -> tuple[list[Box], list[float]]:
        """Windows (n, 4) float px with their scores, thinned by NMS at ``params.nms_iou``,
        rounded to whole pixels and clipped to an image of ``shape`` (H, W) px, strongest first."""
        keep = non_max_suppression(boxes, scores, self.params.nms_iou)
        Hi, Wi = shape[:2]
        out, sc = [], []
        for i in keep:
            x, y, w, h = boxes[i]
            x0, y0 = int(round(x)), int(round(y))
            x1, y1 = min(Wi, int(round(x + w))), min(Hi, int(round(y + h)))
            out.append((x0, y0, x1 - x0, y1 - y0))
            sc.append(float(scores[i]))
        return out, sc

    def detect_ranked(self, image: np.ndarray) -> tuple[list[Box], list[float]]:
        """:meth:`detect_scored`: keeping the boxes scored at or above t is this detector with
        its threshold raised to t (NMS keeps a box only against stronger ones), so
        :mod:`matfly_core.vision.realdata.curve` counts its operating curve from them."""
        return self.detect_scored(image)

    def detect(self, image: np.ndarray) -> list[Box]:
        return self.detect_scored(image)[0]

    def locate(self, image: np.ndarray) -> Box | None:
        """The strongest box (the one a target selector takes on a first frame), or None."""
        boxes = self.detect(image)
        return boxes[0] if boxes else None

    def reset(self) -> None:
        """Nothing to forget (one image at a time)."""
