"""A detector's operating curve on real material: what it finds as it is made stricter.

A detector that ranks its boxes (``detect_ranked(rgb) -> (boxes, scores)``, where keeping the
boxes scored at or above ``t`` is the same detector with its threshold raised to ``t``: the
sliding-window families by their window score,
:class:`matfly_core.detect.pyramid_detector.PyramidDetector`; the two-stage detector by its
verifier's logit, :class:`matfly_core.detect.verified.VerifiedDetector`) is run once on each
frame at its own operating point. The figures of :mod:`.scoring` are then counted again at
stricter thresholds: its scores on the material, or those of ``CURVE_POINTS`` ranks spaced
evenly in log(rank) when there are more. That gives found against boxes off any car a frame
(the miss rate against false positives per image of the pedestrian benchmarks: Dollar et al.,
"Pedestrian detection: an evaluation of the state of the art", 2012), and found against
car-free crops with a box.

From the curve come the figures a target asks for: the most a detector finds with at most
``OFF_CAR_BUDGETS`` boxes a frame off any car (the target's 0.1, and 1), and the most of a crop
source it finds with at most ``CAR_FREE_BUDGET`` of the car-free crops boxed (the target's 5 %).
On a clip with a region (``--roi``) the budgets are also counted on the boxes off any car whose
centre lies in it, where the truth holds. The threshold is then chosen on the material
measured, so these are **upper bounds** of what a threshold set beforehand, on renders, gives
there: they say how good the detector's ranking is, not what it does as shipped.
"""
from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np

from .scoring import SourceTally, rate
from .sources import Sample

__all__ = ["CURVE_POINTS", "OFF_CAR_BUDGETS", "CAR_FREE_BUDGET", "RankedFrames", "curve_thresholds",
           "operating_curve", "format_curves", "ranks_boxes"]

#: at most this many thresholds a curve is counted at, besides the detector's own point and "no box"
CURVE_POINTS = 100
#: boxes a frame off any car: the target's 0.1, and 1
OFF_CAR_BUDGETS = (0.1, 1.0)
#: the share of car-free crops with a box: the target's 5 %
CAR_FREE_BUDGET = 0.05


def ranks_boxes(block: Any) -> bool:
    """Whether ``block`` gives ranked boxes (``detect_ranked``) a curve can be counted from."""
    return callable(getattr(block, "detect_ranked", None))


@dataclass
class RankedFrames:
    """One detector's ranked boxes on one source, frame by frame, with each frame's truth
    (the pixels are not kept)."""

    frames: list = field(default_factory=list)     # (Sample without pixels, boxes, scores)

    def add(self, sample: Sample, boxes: list, scores: list) -> None:
        if len(boxes) != len(scores):
            raise ValueError(f"{sample.name}: {len(boxes)} boxes but {len(scores)} scores")
        self.frames.append((replace(sample, rgb=None), list(boxes), np.asarray(scores, float)))

    def has_region(self) -> bool:
        """Whether the truth holds only in a region of the frames (a clip's ``--roi``)."""
        return any(sample.region is not None for sample, _, _ in self.frames)

    def scores(self) -> np.ndarray:
        return np.concatenate([s for _, _, s in self.frames]) if self.frames else np.zeros(0)

    def tally_at(self, threshold: float, min_iou: float) -> SourceTally:
        """The figures of the boxes scored at or above ``threshold`` (:class:`.scoring.SourceTally`)."""
        t = SourceTally(min_iou, keep=0)
        for sample, boxes, scores in self.frames:
            t.add(sample, [b for b, s in zip(boxes, scores) if s >= threshold])
        return t


def curve_thresholds(scores: np.ndarray, n: int = CURVE_POINTS) -> list[float]:
    """``-inf`` (every box: the detector's own point), then every distinct score when there are
    at most ``n``, else the scores of ``n`` ranks spaced evenly in log(rank) from the strongest
    box to the weakest (a curve drawn against log boxes a frame is as fine at 0.1 a frame as at
    10), rising, and one above the highest (no box)."""
    scores = np.asarray(scores, float)
    if not len(scores):
        return [-np.inf]
    qs = np.unique(scores)
    if len(qs) > n:
        desc = np.sort(scores)[::-1]
        ranks = np.unique(np.round(np.geomspace(1, len(desc), int(n))).astype(int))
        qs = np.unique(desc[ranks - 1])
    return [-np.inf, *[float(q) for q in qs if q > scores.min()], float(np.nextafter(scores.max(), np.inf))]


def _point(t: SourceTally, threshold: float) -> dict:
    s = t.summary()
    return {"threshold": threshold if np.isfinite(threshold) else None, "found": s["found"],
            "boxes_off_car_per_frame": s["boxes_off_car_per_frame"],
            "boxes_off_car_per_frame_in_region": s["boxes_off_car_per_frame_in_region"],
            "car_free_with_box": s["car_free_with_box"]}


def _best(points: list[dict], ok) -> dict | None:
    """The point finding the most cars among those ``ok`` accepts (of equals, the strictest: the
    fewest false boxes), or None."""
    good = [p for p in points if p["found"]["n"] and ok(p)]
    return max(good, key=lambda p: (p["found"]["k"], -np.inf if p["threshold"] is None else p["threshold"])) \
        if good else None


def _within_budgets(points: list[dict], off_car: str) -> dict:
    """``{budget: the best point with at most that many boxes a frame off any car}`` for each of
    ``OFF_CAR_BUDGETS``, the boxes counted by the points' ``off_car`` figure."""
    return {str(b): _best(points, lambda p, b=b: p[off_car] <= b) for b in OFF_CAR_BUDGETS}


def operating_curve(ranked: dict[str, tuple[str, RankedFrames]], min_iou: float = 0.4,
                    n: int = CURVE_POINTS) -> dict:
    """The curve of one detector over its sources (``{source: (kind, RankedFrames)}``, the kinds
    of :class:`.cli.Source`): the thresholds (pooled over every source; None: the detector's own
    point, every box), each source's points, and the best found within each budget (module doc):
    ``{"thresholds", "points": {source: [...]}, "within_off_car": {source: {budget: point}},
    "within_off_car_in_region": the same counting only the boxes off any car whose centre lies in
    the source's region (a clip's ``--roi``, where the truth holds), "within_car_free": {source:
    point}}``."""
    ts = curve_thresholds(np.concatenate([r.scores() for _, r in ranked.values()]) if ranked else np.zeros(0), n)
    points = {src: [_point(r.tally_at(t, min_iou), t) for t in ts] for src, (_, r) in ranked.items()}
    out: dict = {"thresholds": [t if np.isfinite(t) else None for t in ts], "points": points, "within_off_car": {},
                 "within_off_car_in_region": {}, "within_car_free": {}}
    for src, (kind, frames) in ranked.items():
        if kind == "crops-":
            continue
        out["within_off_car"][src] = _within_budgets(points[src], "boxes_off_car_per_frame")
        if frames.has_region():
            out["within_off_car_in_region"][src] = _within_budgets(points[src], "boxes_off_car_per_frame_in_region")
    negatives = [src for src, (kind, _) in ranked.items() if kind == "crops-"]
    if negatives:
        free = []
        for i in range(len(ts)):                  # the car-free crops of every negative source, pooled
            k = sum(points[s][i]["car_free_with_box"]["k"] for s in negatives)
            free.append(rate(k, sum(points[s][i]["car_free_with_box"]["n"] for s in negatives)))
        for src, (kind, _) in ranked.items():
            if kind == "crops+":
                pts = [dict(p, car_free_with_box=f) for p, f in zip(points[src], free)]
                out["within_car_free"][src] = _best(pts, lambda p: p["car_free_with_box"]["rate"] <= CAR_FREE_BUDGET)
    return out


def _found(p: dict | None) -> str:
    if p is None:
        return "none"
    lo, hi = p["found"]["ci95"]
    return f"{100 * p['found']['rate']:.0f} % ({100 * lo:.0f}-{100 * hi:.0f})"


def format_curves(results: dict) -> str:
    """The curves' figures of :func:`.cli.score_real` as a Markdown table: per ranked detector and
    source, found at its own point and at the best threshold within each budget."""
    head = ["| detector | source | found at its own point (off-car boxes / frame) | "
            + " | ".join(f"best found, <= {b:g} off-car boxes / frame" for b in OFF_CAR_BUDGETS)
            + f" | best found, <= {100 * CAR_FREE_BUDGET:.0f} % car-free crops boxed |",
            "|---|---|---|" + "---|" * (len(OFF_CAR_BUDGETS) + 1)]
    for det, c in (results.get("curves") or {}).items():
        for src, pts in c["points"].items():
            if not pts[0]["found"]["n"]:
                continue
            own = f"{_found(pts[0])} ({pts[0]['boxes_off_car_per_frame']:.2f})"
            within, region = c["within_off_car"].get(src, {}), c["within_off_car_in_region"].get(src)
            cells = [_found(within.get(str(b))) + ("" if region is None else f"; in the region {_found(region[str(b)])}")
                     for b in OFF_CAR_BUDGETS]
            free = _found(c["within_car_free"][src]) if src in c["within_car_free"] else "-"
            head.append(f"| {det} | {src} | {own} | " + " | ".join(cells) + f" | {free} |")
    return "\n".join(head)
