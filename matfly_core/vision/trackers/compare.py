"""The trackers side by side on one rendered sequence (chapter 05).

Every tracker starts on the first frame's true box and then runs alone (no selector, no
re-detection): what is compared is each tracker's own hold on the car. Per frame: its box,
the IoU with the renderer's true box (0 where either is missing), its confidence and the
wall time of its ``update`` [ms].
"""
from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Any, Sequence

import numpy as np

from ..track import iou
from .registry import make_tracker

__all__ = ["TrackerRun", "run_trackers", "summary_rows", "plot_boxes", "plot_iou"]


@dataclass
class TrackerRun:
    """One tracker over a sequence: boxes (N, 4) px (NaN after an error), iou (N,),
    confidence (N,), ms (N,) per frame (frame 0: ``init``)."""

    name: str
    boxes: np.ndarray
    iou: np.ndarray
    confidence: np.ndarray
    ms: np.ndarray

    def held(self, threshold: float = 0.5) -> float:
        """Share of the frames with IoU >= ``threshold``."""
        return float(np.mean(self.iou >= threshold))


def run_trackers(seq: Any, names: Sequence[str], detector: Any = None) -> dict[str, TrackerRun]:
    """Run each tracker of ``names`` (:func:`matfly_core.vision.trackers.tracker_names`) over
    ``seq`` (a :class:`matfly_core.teaching.track_demo.FrameSequence`: ``rgb``, ``truth``), started
    on ``seq.truth[0]``; ``detector``: for tracking by detection (e.g. the book's default)."""
    out: dict[str, TrackerRun] = {}
    n = len(seq.rgb)
    for name in names:
        tr = make_tracker(name, detector)
        boxes = np.full((n, 4), np.nan)
        ious, conf, ms = np.zeros(n), np.zeros(n), np.zeros(n)
        for k, img in enumerate(seq.rgb):
            t0 = time.perf_counter()
            r = tr.init(img, seq.truth[0]) if k == 0 else tr.update(img)
            ms[k] = (time.perf_counter() - t0) * 1e3
            boxes[k] = r.box
            conf[k] = r.confidence
            t = seq.truth[k]
            ious[k] = iou(r.box, t) if t is not None else 0.0
        out[name] = TrackerRun(name, boxes, ious, conf, ms)
    return out


def summary_rows(runs: dict[str, TrackerRun]) -> list[dict]:
    """One row per tracker: mean and least IoU, share of frames held (IoU >= 0.5), median
    time per frame [ms] (after the first)."""
    return [{"tracker": r.name, "mean IoU": float(r.iou.mean()), "min IoU": float(r.iou.min()),
             "held (IoU >= 0.5)": r.held(), "ms per frame": float(np.median(r.ms[1:]))}
            for r in runs.values()]


def plot_boxes(axs: Sequence[Any], seq: Any, runs: dict[str, TrackerRun], ks: Sequence[int],
               colors: dict[str, str] | None = None) -> None:
    """Frames ``ks`` of ``seq`` on the axes ``axs``, the true box (yellow, dashed) and every
    tracker's box drawn on it."""
    import matplotlib.pyplot as plt
    cmap = plt.get_cmap("tab10")
    colors = colors or {name: cmap(i % 10) for i, name in enumerate(runs)}
    for ax, k in zip(axs, ks):
        ax.imshow(seq.rgb[k])
        t = seq.truth[k]
        if t is not None:
            ax.add_patch(plt.Rectangle(t[:2], t[2], t[3], fill=False, ec="yellow", ls="--", lw=1.2))
        for name, r in runs.items():
            b = r.boxes[k]
            if np.all(np.isfinite(b)):
                ax.add_patch(plt.Rectangle(b[:2], b[2], b[3], fill=False, ec=colors[name], lw=1.1))
        ax.set_title(f"t = {seq.times[k]:.2f} s", fontsize=8)
        ax.axis("off")


def plot_iou(ax: Any, seq: Any, runs: dict[str, TrackerRun]) -> None:
    """IoU with the true box over time, one line per tracker."""
    for name, r in runs.items():
        ax.plot(seq.times, r.iou, label=f"{name}: held {r.held():.0%}, {np.median(r.ms[1:]):.1f} ms")
    ax.set(ylim=(0, 1), xlabel="t (s)", ylabel="IoU with the true box")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, ncol=2)
