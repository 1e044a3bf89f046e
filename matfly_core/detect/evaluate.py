"""Scoring detectors on held-out frames.

Per frame the detector's raw boxes are matched to the truth box (IoU >= 0.5, one true
positive at most per frame, greedy by score), giving precision, recall and the average
precision (area under the precision-recall curve, all-points interpolation, VOC style)
over the frames. Then the frame's boxes are fused into one (:func:`.detector.fuse_boxes`):
a positive frame is a **hit** when the fused box has IoU >= 0.5 with the truth, a **miss**
when there is no box, a **false box** otherwise; a negative frame with any box is a
false box. Time per frame is wall-clock of ``detect``.

Boxes are ranked by the detector's ``detect_scored`` scores when it has them (cascade:
how many raw windows a box groups, ``detectMultiScale2``; HOG: the SVM margin); otherwise
every box scores 1 and AP is the single operating point's precision x recall.
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np

from ..common.boxes import iou
from .detector import fuse_boxes

__all__ = ["iou", "FrameResult", "Detections", "run_detector", "evaluate", "average_precision"]


def average_precision(scores: list[float], is_tp: list[bool], n_truth: int) -> float:
    """VOC all-points AP from scored detections."""
    if n_truth == 0:
        return float("nan")
    if not scores:
        return 0.0
    order = np.argsort(-np.asarray(scores, float), kind="stable")
    tp = np.asarray(is_tp, float)[order]
    ctp, cfp = np.cumsum(tp), np.cumsum(1 - tp)
    rec = ctp / n_truth
    prec = ctp / np.maximum(ctp + cfp, 1e-12)
    mrec = np.concatenate([[0], rec, [1]])
    mpre = np.concatenate([[0], prec, [0]])
    for i in range(len(mpre) - 2, -1, -1):
        mpre[i] = max(mpre[i], mpre[i + 1])
    idx = np.flatnonzero(mrec[1:] != mrec[:-1])
    return float(np.sum((mrec[idx + 1] - mrec[idx]) * mpre[idx + 1]))


@dataclass
class FrameResult:
    path: str
    truth: tuple | None
    boxes: list
    fused: tuple | None
    outcome: str      # hit | miss | false_box (positives); clean | false_box (negatives)
    iou: float
    seconds: float


@dataclass
class Evaluation:
    name: str
    frames: list[FrameResult] = field(default_factory=list)
    metrics: dict = field(default_factory=dict)


@dataclass
class Detections:
    """One detector's raw output on a list of frames: per frame (boxes, scores, seconds)."""

    name: str
    per_frame: list[tuple[list, list, float]]


def run_detector(detector, frames) -> Detections:
    """Run ``detector`` once on ``frames`` (an iterable of (path, gray image, truth or
    None)); :func:`evaluate` then scores the same output with any fusion."""
    out = []
    for _, img, _ in frames:
        t0 = time.perf_counter()
        if hasattr(detector, "detect_scored"):
            boxes, sc = detector.detect_scored(img)
        else:
            boxes = detector.detect(img)
            sc = [1.0] * len(boxes)
        out.append((list(boxes), list(sc), time.perf_counter() - t0))
    return Detections(getattr(detector, "name", type(detector).__name__), out)


def evaluate(detector, frames, fusion: str = "max", iou_threshold: float = 0.5, name: str | None = None) -> Evaluation:
    """Score ``detector`` on ``frames``: an iterable of (path, gray image, truth box or None).
    ``detector`` may be a :class:`Detections` of these frames (no detection is run again)."""
    frames = list(frames)
    dets = detector if isinstance(detector, Detections) else run_detector(detector, frames)
    if len(dets.per_frame) != len(frames):
        raise ValueError(f"detections for {len(dets.per_frame)} frames, {len(frames)} frames given")
    ev = Evaluation(name or dets.name)
    scores, tps, n_truth = [], [], 0
    for (path, img, truth), (boxes, sc, dt) in zip(frames, dets.per_frame):
        if truth is not None:
            n_truth += 1
        matched = False
        for k in np.argsort(-np.asarray(sc, float), kind="stable") if sc else []:
            ok = truth is not None and not matched and iou(boxes[k], truth) >= iou_threshold
            matched |= ok
            scores.append(float(sc[k]))
            tps.append(bool(ok))
        fused = fuse_boxes(boxes, fusion, sc)
        v = iou(fused, truth) if (fused is not None and truth is not None) else 0.0
        if truth is None:
            outcome = "false_box" if fused is not None else "clean"
        else:
            outcome = "miss" if fused is None else ("hit" if v >= iou_threshold else "false_box")
        ev.frames.append(FrameResult(str(path), truth, boxes, fused, outcome, v, dt))
    pos = [f for f in ev.frames if f.truth is not None]
    neg = [f for f in ev.frames if f.truth is None]
    n_tp = int(sum(tps))
    ev.metrics = {
        "n_pos_frames": len(pos), "n_neg_frames": len(neg), "fusion": fusion,
        "precision": n_tp / len(tps) if tps else float("nan"),
        "recall": n_tp / n_truth if n_truth else float("nan"),
        "ap": average_precision(scores, tps, n_truth),
        "hit_rate": sum(f.outcome == "hit" for f in pos) / len(pos) if pos else float("nan"),
        "miss_rate": sum(f.outcome == "miss" for f in pos) / len(pos) if pos else float("nan"),
        "false_box_rate_pos": sum(f.outcome == "false_box" for f in pos) / len(pos) if pos else float("nan"),
        "false_box_rate_neg": sum(f.outcome == "false_box" for f in neg) / len(neg) if neg else float("nan"),
        "false_boxes_per_neg_frame": float(np.mean([len(f.boxes) for f in neg])) if neg else float("nan"),
        "ms_per_frame": 1000 * float(np.mean([f.seconds for f in ev.frames])) if ev.frames else float("nan"),
    }
    return ev
