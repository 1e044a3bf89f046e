"""Tests of matfly_core.common.boxes: the one IoU of the library.

Independent reference: the overlap counted pixel by pixel on a grid (integer boxes drawn
as filled masks), and the rule for what cannot overlap (None, empty boxes) written out.
"""
from __future__ import annotations

import numpy as np
import pytest

from matfly_core.common import boxes
from matfly_core.training import labelling
from matfly_core.vision import track
from matfly_core.common.boxes import iou


def _mask(b, size=64):
    m = np.zeros((size, size), bool)
    x, y, w, h = b
    m[y:y + h, x:x + w] = True
    return m


def test_iou_equals_the_pixel_count():
    rng = np.random.default_rng(5)
    for _ in range(300):
        a = (*rng.integers(0, 30, 2), *rng.integers(1, 30, 2))
        b = (*rng.integers(0, 30, 2), *rng.integers(1, 30, 2))
        ma, mb = _mask(a), _mask(b)
        assert iou(a, b) == pytest.approx((ma & mb).sum() / (ma | mb).sum(), abs=1e-12), (a, b)


def test_what_cannot_overlap_scores_zero():
    assert iou(None, (0, 0, 5, 5)) == iou((0, 0, 5, 5), None) == iou(None, None) == 0.0
    for empty in ((0, 0, 0, 10), (0, 0, 10, 0), (0, 0, -3, 10), (2, 2, 0, 0)):
        assert iou(empty, (0, 0, 10, 10)) == 0.0 and iou((0, 0, 10, 10), empty) == 0.0
        assert iou(empty, empty) == 0.0
    assert iou((0, 0, 10, 10), (10, 0, 10, 10)) == 0.0          # touching edges share no pixel
    assert iou(np.array([0.0, 0.0, 4.0, 4.0]), [0, 0, 4, 4]) == 1.0


def test_one_iou_in_the_library():
    from matfly_core.detect import evaluate
    assert track.iou is labelling.iou is evaluate.iou is boxes.iou
