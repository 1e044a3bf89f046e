"""A detector scored on flight-like views (:mod:`matfly_core.flight_views`): per condition
and per view sector, with the false boxes on car-free views.

The score of a view is the one box the target selector would take on a first frame: the
detector's ``locate(rgb)`` when it has one (:func:`matfly_core.detect.default.default_detector`),
else its boxes fused with ``fusion``. A hit is that box overlapping the renderer's tight
box with IoU >= ``min_iou`` (0.5, PASCAL VOC's rule); a car-free view with a box is a
false box. The views are rendered from test worlds and poses (seeded), never from the
training hemisphere.
"""
from __future__ import annotations

import time
from typing import Any, Callable, Iterable

import numpy as np

from ..flight_views import CONDITIONS, SECTORS, ViewCondition, ViewParams, flight_views
from .detector import fuse_boxes
from .evaluate import iou

__all__ = ["locator", "score_views", "evaluate_views", "format_view_scores", "DEFAULT_NEGATIVE_CONDITIONS"]

#: car-free views are scored clean and through the noisy camera
DEFAULT_NEGATIVE_CONDITIONS = ("blue", "blue_noisy")


def locator(detector: Any, fusion: str = "max") -> Callable[[np.ndarray], Any]:
    """``rgb -> box | None``: the detector's own ``locate`` or its boxes fused with ``fusion``."""
    if hasattr(detector, "locate"):
        return detector.locate
    det = detector.detect if hasattr(detector, "detect") else detector
    return lambda rgb: fuse_boxes(det(rgb), fusion) if fusion != "strongest" else _strongest(detector, rgb)


def _strongest(detector: Any, rgb: np.ndarray):
    boxes, scores = detector.detect_scored(rgb)
    return fuse_boxes(boxes, "strongest", scores)


def score_views(locate: Callable, views: Iterable, min_iou: float = 0.5) -> dict:
    """Hits (or false boxes, for car-free views) of ``locate`` on ``views``, overall and by sector."""
    rows = []
    for v in views:
        t0 = time.perf_counter()
        box = locate(v.rgb)
        dt = time.perf_counter() - t0
        rows.append((v.sector, None if v.truth is None else (iou(box, v.truth) if box is not None else 0.0),
                     box is not None, dt))
    out: dict = {"n": len(rows), "ms_per_frame": 1000 * float(np.mean([r[3] for r in rows])) if rows else None}
    ious = [r[1] for r in rows if r[1] is not None]
    if ious:
        hits = [v >= min_iou for v in ious]
        out.update(hits=int(sum(hits)), hit_rate=float(np.mean(hits)), iou_median=float(np.median(ious)))
        out["sectors"] = {}
        for lo, hi in SECTORS:
            name = f"{lo:g}-{hi:g}"
            s = [r[1] >= min_iou for r in rows if r[0] == name and r[1] is not None]
            out["sectors"][name] = {"n": len(s), "hits": int(sum(s)), "hit_rate": float(np.mean(s)) if s else None}
    if len(ious) < len(rows):                 # car-free views
        boxed = [r[2] for r in rows if r[1] is None]
        out.update(false_boxes=int(sum(boxed)), false_box_rate=float(np.mean(boxed)))
    return out


def evaluate_views(detector: Any, conditions: Iterable[str | ViewCondition] = tuple(CONDITIONS), n: int = 200,
                   seed: int = 1, n_negatives: int = 300,
                   negative_conditions: Iterable[str] = DEFAULT_NEGATIVE_CONDITIONS,
                   params: ViewParams = ViewParams(), fusion: str = "max", progress: bool = False) -> dict:
    """The detector on ``n`` flight-like views of each condition and ``n_negatives`` car-free
    views of each negative condition (seeded): ``{"conditions": {name: scores},
    "negatives": {name: scores}}`` (see :func:`score_views`)."""
    locate = locator(detector, fusion)
    out: dict = {"n": n, "seed": seed, "conditions": {}, "negatives": {}}
    for c in conditions:
        name = c if isinstance(c, str) else c.name
        out["conditions"][name] = score_views(locate, flight_views(c, n, seed, params))
        if progress:
            print(f"[views] {name}: hits {out['conditions'][name]['hit_rate']:.3f}")
    for c in negative_conditions:
        out["negatives"][c] = score_views(locate, flight_views(c, n_negatives, seed, params, negatives=True))
        if progress:
            print(f"[views] car-free {c}: false boxes {out['negatives'][c]['false_box_rate']:.3f}")
    return out


def format_view_scores(scores: dict, title: str = "") -> str:
    """A text table: hits per condition and sector, false boxes on car-free views."""
    head = ["condition", "views", "hits", "0-15", "15-30", "30-46", "IoU median", "ms/frame"]
    body = []
    for name, s in scores["conditions"].items():
        sec = s.get("sectors", {})
        cell = lambda k: "-" if not sec.get(k) or sec[k]["hit_rate"] is None else f"{100 * sec[k]['hit_rate']:.1f} %"  # noqa: E731
        body.append([name, str(s["n"]), f"{100 * s['hit_rate']:.1f} %", cell("0-15"), cell("15-30"), cell("30-46"),
                     f"{s['iou_median']:.3f}", f"{s['ms_per_frame']:.1f}"])
    for name, s in scores["negatives"].items():
        body.append([f"car-free ({name})", str(s["n"]), f"false boxes {100 * s['false_box_rate']:.1f} %", "", "", "",
                     "", f"{s['ms_per_frame']:.1f}"])
    widths = [max(len(h), *(len(b[i]) for b in body)) for i, h in enumerate(head)]
    fmt = lambda cells: "  ".join(c.ljust(w) for c, w in zip(cells, widths))  # noqa: E731
    lines = ([title] if title else []) + [fmt(head), fmt(["-" * w for w in widths])] + [fmt(b) for b in body]
    return "\n".join(lines)
