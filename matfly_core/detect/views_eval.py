"""A detector scored on flight-like views (:mod:`matfly_core.training.flight_views`): per condition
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

from ..training.flight_views import CONDITIONS, SECTORS, ViewCondition, ViewParams, flight_views
from .detector import fuse_boxes
from .evaluate import iou

__all__ = ["locator", "score_views", "evaluate_views", "format_view_scores", "evaluate_seeds", "format_seed_scores",
           "DEFAULT_NEGATIVE_CONDITIONS"]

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


def evaluate_seeds(detector: Any, seeds: Iterable[int], **kw) -> dict:
    """:func:`evaluate_views` on each seed: ``{"seeds": [...], "runs": [scores, ...],
    "summary": {...}}``, the summary with each rate's mean, min and max over the seeds."""
    seeds = [int(s) for s in seeds]
    if not seeds:
        raise ValueError("at least one view seed is needed")
    runs = [evaluate_views(detector, seed=s, **kw) for s in seeds]
    summary: dict = {"conditions": {}, "negatives": {}}

    def spread(values):
        v = [x for x in values if x is not None]
        return {"mean": float(np.mean(v)), "min": float(np.min(v)), "max": float(np.max(v))} if v else None
    for name in runs[0]["conditions"]:
        per = [r["conditions"][name] for r in runs]
        summary["conditions"][name] = {
            "n": sum(p["n"] for p in per), "hit_rate": spread([p["hit_rate"] for p in per]),
            "iou_median": spread([p["iou_median"] for p in per]),
            "ms_per_frame": spread([p["ms_per_frame"] for p in per]),
            "sectors": {sec: spread([p["sectors"][sec]["hit_rate"] for p in per]) for sec in per[0]["sectors"]}}
    for name in runs[0]["negatives"]:
        per = [r["negatives"][name] for r in runs]
        summary["negatives"][name] = {"n": sum(p["n"] for p in per),
                                      "false_box_rate": spread([p["false_box_rate"] for p in per]),
                                      "ms_per_frame": spread([p["ms_per_frame"] for p in per])}
    return {"seeds": seeds, "runs": runs, "summary": summary}


def format_seed_scores(result: dict, title: str = "") -> str:
    """The table of :func:`evaluate_seeds`: each rate as mean (min-max) over the seeds."""
    def pct(s):
        if s is None:
            return "-"
        if s["min"] == s["max"]:
            return f"{100 * s['mean']:.1f} %"
        return f"{100 * s['mean']:.1f} % ({100 * s['min']:.0f}-{100 * s['max']:.0f})"
    head = ["condition", "views", "hits", "0-15 deg", "15-30 deg", "30-46 deg", "IoU median", "ms/frame"]
    body = []
    S = result["summary"]
    for name, s in S["conditions"].items():
        body.append([name, str(s["n"]), pct(s["hit_rate"]), pct(s["sectors"].get("0-15")),
                     pct(s["sectors"].get("15-30")), pct(s["sectors"].get("30-46")),
                     f"{s['iou_median']['mean']:.3f}", f"{s['ms_per_frame']['mean']:.1f}"])
    for name, s in S["negatives"].items():
        body.append([f"car-free ({name})", str(s["n"]), "false boxes " + pct(s["false_box_rate"]), "", "", "", "",
                     f"{s['ms_per_frame']['mean']:.1f}"])
    widths = [max(len(h), *(len(b[i]) for b in body)) for i, h in enumerate(head)]
    fmt = lambda cells: "  ".join(c.ljust(w) for c, w in zip(cells, widths))  # noqa: E731
    seeds = ", ".join(map(str, result["seeds"]))
    lines = ([title] if title else []) + [f"view seeds {seeds}; rates: mean (min-max) over the seeds",
                                          fmt(head), fmt(["-" * w for w in widths])] + [fmt(b) for b in body]
    return "\n".join(lines)


def _cmd_score(args) -> int:
    from pathlib import Path
    from ..common.arguments import int_list
    from ..common.io import atomic_write_text, check_output_dir, json_text, write_marker
    from .default import default_detector
    out = (check_output_dir(args.out, "score-detector", force=args.force, inputs=(args.detector,),
                            what="scores folder", adopt=lambda p: (p / "view_scores.json").is_file(),
                            force_option="--force to write beside them")
           if args.out else None)
    seeds = int_list(args.seeds, "--seeds")
    conditions = [c.strip() for c in args.conditions.split(",") if c.strip()]
    for c in conditions:
        if c not in CONDITIONS:
            raise ValueError(f"unknown view condition {c!r}; allowed: {', '.join(CONDITIONS)}")
    for name in ("n", "negatives"):
        if getattr(args, name) < 1:
            raise ValueError(f"--{name} must be >= 1, got {getattr(args, name)}")
    det = default_detector(path=args.detector)
    res = evaluate_seeds(det, seeds, conditions=conditions, n=args.n, n_negatives=args.negatives,
                         progress=not args.quiet)
    print(format_seed_scores(res, f"default detector ({args.detector or 'shipped'}) on flight-like views"))
    if out is not None:
        Path(out).mkdir(parents=True, exist_ok=True)
        write_marker(out, "score-detector")
        atomic_write_text(Path(out) / "view_scores.json", json_text(res, indent=1, default=str))
        print(f"written {Path(out) / 'view_scores.json'}")
    return 0
