"""Training one detector on a dataset folder: the cascades (Haar, LBP) and HOG behind one call.

:func:`train_detector` reads a dataset folder (positives with their boxes, negative images)
and trains a :class:`~.model.Cascade` (:mod:`.cascade`) or a ``cv2.HOGDescriptor``
(:mod:`.hog`); :func:`save_detector` writes it (OpenCV cascade XML or OpenCV's HOG file) with
its ``.report.json`` beside it. The command line (``train``, ``compare-detectors``) and the
default detector's recipe (:func:`.default.train_default_cascade`) both train through here.
"""
from __future__ import annotations

import json
from pathlib import Path

__all__ = ["train_detector", "save_detector"]


def train_detector(root: Path, feature: str, stages: int, labels: str, window, min_hit_rate: float,
                   max_false_alarm: float, seed: int, pool: int, max_pos: int, max_neg: int, fit: str,
                   min_beta: float | None, pos_paths=None, neg_paths=None, boost: str = "GAB", log=print,
                   first_stage_false_alarm: float | None = None, mirror: bool = False,
                   max_weak_count: int = 100):
    """Train one detector; returns (object, report dict). Cascades: a Cascade; HOG: cv2.HOGDescriptor."""
    from .data import NegativeImages, load_positives
    pos = load_positives(root, labels, window, fit, min_beta, pos_paths, mirror=mirror)
    negs = NegativeImages(root, sorted(neg_paths) if neg_paths is not None else None)
    log(f"[train] {feature}: {len(pos.samples)} positives ({pos.skipped}), {len(negs)} negative images, "
        f"window {window[0]}x{window[1]}")
    if feature == "hog":
        from .hog import HogParams, hog_window, train_hog
        if hog_window(window) != tuple(window):   # HOG's 8-px cell grid: the window grown to fit it
            window = hog_window(window)
            pos = load_positives(root, labels, window, fit, min_beta, pos_paths, mirror=mirror)
            log(f"[train] hog: window grown to {window[0]}x{window[1]} (16 + a multiple of 8)")
        hog, rep = train_hog(pos.samples, negs, HogParams(window=window, max_neg=max_neg, seed=seed), log=log)
        return hog, rep
    from .cascade import TrainParams, train_cascade
    p = TrainParams(feature=feature, window=window, stages=stages, min_hit_rate=min_hit_rate,
                    max_false_alarm=max_false_alarm, first_stage_false_alarm=first_stage_false_alarm,
                    boost_type=boost, pool_size=pool, max_pos=max_pos,
                    max_neg=max_neg, seed=seed, max_weak_count=max_weak_count)
    c, rep = train_cascade(pos.samples, negs, p, log=log)
    return c, {"summary": rep.summary(), "stop_reason": rep.stop_reason, "pool_size": rep.pool_size,
               "n_features_total": rep.n_features_total, "stages": rep.stages, "params": rep.params}


def save_detector(obj, feature: str, out: Path, report: dict) -> None:
    """A trained detector (cascade XML or OpenCV HOG file) and its ``.report.json`` beside it."""
    from ..common.io import atomic_write_text
    if feature == "hog":
        from .hog import save_hog
        save_hog(obj, out)
    else:
        from .opencv_xml import save_cascade
        save_cascade(obj, out)
    atomic_write_text(Path(out).with_suffix(".report.json"), json.dumps(report, indent=1, default=str))
