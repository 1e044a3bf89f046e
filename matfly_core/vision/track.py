"""Tracking: hue histograms, back-projection, CAMShift, the vision target selector, the distance vector.

The paper's vision block (Sec. "Vision-Based Target Detection") has four parts: the
*vision target selector*, the *detector*, the *tracker* and the *distance vector*. This
module is their face: it re-exports the colour model (:mod:`.colour_model`), CAMShift
and its tracker (:mod:`.camshift`) and the selector with the distance vector
(:mod:`.selector`); the box helpers live in :mod:`matfly_core.common.boxes`, the detector
in :mod:`matfly_core.detect`.

Pipeline, one frame (RGB uint8 image, boxes ``(x, y, w, h)`` in pixels, OpenCV style;
pixel column j covers [j, j+1), so a box's centre is ``(x + w/2, y + h/2)``):

1. **Hue histogram** of the target, taken once from the detected box: convert to HSV
   (OpenCV 8-bit: H in 0..179 = degrees / 2, S and V in 0..255), keep the pixels whose
   colour is trustworthy (``S >= s_min`` and ``v_min <= V <= v_max``; grey road, black
   tyres, dark glass have an unstable hue), histogram their hue into ``bins`` bins and
   scale to 0..255: either min-max, like OpenCV's classic ``camshift.py`` demo, or (the
   default) as the ratio histogram ``P(target | hue)`` = box counts / image counts.
2. **Back-projection**: every pixel gets the histogram value of its hue bin (0 where the
   mask rejects it): a 0..255 "how target-coloured is this pixel" image ``P``.
3. **CAMShift** on ``P``: mean shift moves the search window to the centroid of ``P``
   inside it (image moments ``M00, M10, M01``) until the shift is below ``eps`` or
   ``max_iter`` steps; then, in the window widened by 10 px, the second central moments
   give the orientation and the size of the blob (a rotated rectangle of side 4 sigma
   along each principal axis) and the next search window.
4. **Selector** (:class:`TargetSelector`): detector on the first frame and whenever the
   tracker's result fails one of :class:`SelectorCriteria` (lost, partly hidden, merged,
   at the border, collapsed; for the other trackers of :mod:`matfly_core.vision.trackers` also
   their own confidence, a shrunk box, or a box that drifted off the detector's on a
   verification frame), the tracker otherwise; a detector miss reports "none" and retries
   on the next frame. The rule is one function, :meth:`SelectorCriteria.check`.
5. **Distance vector** ``e_u = u_img - u_bb``, ``e_v = v_img - v_bb`` (image centre minus
   box centre, pixels) and the box area, for the reference generator.

Two CAMShift back-ends: ``"cv2"`` (``cv2.CamShift``, what the loop uses) and ``"numpy"``
(:func:`camshift`, a readable numpy re-implementation that follows OpenCV's
``modules/video/src/camshift.cpp`` step by step, for the chapter; the tests check that
both give the same windows and rotated rectangles).

Paper vs. this book: Bradski's original CAMShift (1998) sizes the window as
``s = 2 sqrt(M00 / 256)``; OpenCV sizes it from the second moments instead (4 sigma
along the principal axes + 2 px). The loop runs ``cv2.CamShift``, so this module follows
OpenCV; :func:`bradski_window_side` gives the 1998 rule for comparison in the chapter.
"""
from __future__ import annotations

from ..block_data import Box, RotatedRect, TrackResult
from ..common.boxes import iou

from ..common.boxes import _intersect, _round_box, box_area, box_center, check_box, clip_box, largest_box  # noqa: F401
from .colour_model import EmptyHistogramError, HueHistogramParams, _check_hist, _check_stands_out, _finish, _gray_levels, _hue_bins, _mask_cv2, _normalize_minmax, _wants_gray, back_projection, back_projection_numpy, check_image, color_mask, colour_index, hue_histogram, hue_histogram_numpy, to_hsv  # noqa: F401
from .camshift import CamShiftParams, CamShiftTracker, _check_prob, _cv_round, bradski_window_side, camshift, camshift_cv2, mean_shift, window_moments  # noqa: F401
from .selector import Selection, SelectorCriteria, TargetSelector, _image_size, distance_vector  # noqa: F401


__all__ = [
    "Box", "RotatedRect",
    "HueHistogramParams", "CamShiftParams", "SelectorCriteria",
    "EmptyHistogramError",
    "check_image", "check_box", "clip_box", "box_area", "box_center", "iou", "distance_vector",
    "to_hsv", "color_mask", "colour_index", "hue_histogram", "hue_histogram_numpy",
    "back_projection", "back_projection_numpy",
    "window_moments", "mean_shift", "camshift", "camshift_cv2", "bradski_window_side",
    "TrackResult", "CamShiftTracker",
    "largest_box", "Selection", "TargetSelector",
]
