"""A tracker block scored on a fixed-camera clip: one tracker per car, from the frame it
enters the view until it leaves.

The clip's moving blobs (:func:`.clip_truth.moving_boxes`) are linked into cars frame to
frame (a blob continues the car whose last box it overlaps most, IoU >= 0.3). A tracker
(:func:`tracker_by_name`) is started on a car's first box that counts (wide enough, inside
the region, not cut by the frame edge: :func:`.clip_truth.split_truth`) and updated on every
later frame until the car's last one. Figures:

- **frames on the car**: the share of the frames after the start on which the tracker's
  box overlaps its own car's truth box with IoU >= 0.5 (frames where the car has no blob -
  merged with another car, standing still - are not scored);
- **track length**: frames from the start to the first frame off the car (IoU < 0.5), per car;
- **identity switches**: times the tracker's box moves onto another car (IoU >= 0.5 with
  another car's box and not with its own);
- **time per frame**: the wall time of one tracker ``update``, ms (mean over every update).

:func:`tracker_by_name` is where tracker names live: add a name and a factory to
:func:`tracker_by_name` (the flights' trackers, :mod:`matfly_core.vision.trackers`) and
``score-real --track NAME`` scores it.
"""
from __future__ import annotations

import time
from pathlib import Path
from typing import Any, Callable, Optional

from ..track import iou
from .clip_truth import Region, clip_frames, split_truth
from .scoring import rate

__all__ = ["tracker_by_name", "link_cars", "score_tracking", "format_tracking"]

Box = tuple[int, int, int, int]


def tracker_by_name(name: str) -> Any:
    """A fresh tracker block of ``name``, one of the flights' trackers
    (:func:`matfly_core.vision.trackers.tracker_names`; tracking by detection runs the default
    detector); ValueError naming ``name`` and the allowed names for an unknown one."""
    from ..trackers import make_tracker, tracker_spec
    tracker_spec(name)                                  # a bad name fails before any detector loads
    detector = None
    if name.startswith(("detection", "window")):
        from ...detect.default import default_detector
        detector = default_detector()
    return make_tracker(name, detector)


def link_cars(truth: list[list[Box]], min_iou: float = 0.3) -> list[dict[int, Box]]:
    """The clip's blobs linked into cars: per car, frame index -> box."""
    cars: list[dict[int, Box]] = []
    active: list[int] = []                      # cars seen on the previous frame
    for i, boxes in enumerate(truth):
        pairs = sorted(((iou(cars[c][i - 1], b), c, j) for c in active for j, b in enumerate(boxes)), reverse=True)
        taken_c, taken_b, now = set(), set(), []
        for v, c, j in pairs:
            if v < min_iou:
                break
            if c not in taken_c and j not in taken_b:
                cars[c][i] = boxes[j]
                taken_c.add(c)
                taken_b.add(j)
                now.append(c)
        for j, b in enumerate(boxes):
            if j not in taken_b:
                cars.append({i: b})
                now.append(len(cars) - 1)
        active = now
    return cars


def score_tracking(path: str | Path, truth: list[list[Box]], name: str, min_car_px: int = 24,
                   roi: Optional[Region] = None, min_iou: float = 0.5) -> dict:
    """The tracker ``name`` on every car of the clip (see the module doc)."""
    cars = link_cars(truth)
    starts: dict[int, int] = {}                # car -> frame its tracker started (-1: could not)
    ends = {c: max(f) for c, f in enumerate(cars)}
    active: dict[int, Any] = {}
    state = {c: {"frames": 0, "on": 0, "length": 0, "lost": False, "switches": 0, "on_other": False}
             for c in range(len(cars))}
    not_started, update_s, updates = 0, 0.0, 0
    for i, rgb in enumerate(clip_frames(path, len(truth))):
        H, W = rgb.shape[:2]
        counted, _ = split_truth(truth[i], (W, H), min_car_px, roi, 2)
        for c, frames in enumerate(cars):
            if c in starts or i not in frames or frames[i] not in counted or ends[c] == i:
                continue
            tr = tracker_by_name(name)
            try:
                tr.init(rgb, frames[i])
            except ValueError:          # no colour to take a model from (EmptyHistogramError)
                starts[c] = -1
                not_started += 1
                continue
            starts[c], active[c] = i, tr
        for c, tr in list(active.items()):
            if i == starts[c]:
                continue
            t0 = time.perf_counter()
            box = tuple(tr.update(rgb).box)
            update_s, updates = update_s + time.perf_counter() - t0, updates + 1
            st = state[c]
            own = cars[c].get(i)
            if own is not None:
                hit = iou(box, own) >= min_iou
                st["frames"] += 1
                st["on"] += hit
                if not hit:
                    st["lost"] = True
                if not st["lost"]:
                    st["length"] += 1
                other = not hit and any(iou(box, cars[o][i]) >= min_iou for o in range(len(cars))
                                        if o != c and i in cars[o])
                if other and not st["on_other"]:
                    st["switches"] += 1
                st["on_other"] = other
            if i >= ends[c]:
                del active[c]
    started = [c for c, s in starts.items() if s >= 0]
    frames = sum(state[c]["frames"] for c in started)
    on = sum(state[c]["on"] for c in started)
    lengths = [state[c]["length"] for c in started]
    return {"tracker": name, "cars": len(started), "cars_not_started": not_started,
            "frames_on_car": rate(on, frames),
            "track_length_frames": {"mean": (sum(lengths) / len(lengths)) if lengths else None,
                                    "min": min(lengths) if lengths else None,
                                    "max": max(lengths) if lengths else None},
            "identity_switches": sum(state[c]["switches"] for c in started),
            "ms_per_frame": 1e3 * update_s / updates if updates else None}


def format_tracking(results: dict) -> str:
    """The tracking figures of ``score-real --track`` as a Markdown table (one row per clip)."""
    lines = ["| clip | tracker | cars | frames on the car, IoU >= 0.5 (95 % CI) | track length, frames "
             "(mean; min-max) | identity switches | ms per frame |", "|---|---|---|---|---|---|---|"]
    for clip, r in results.items():
        f, L = r["frames_on_car"], r["track_length_frames"]
        on = "-" if not f["n"] else f"{100 * f['rate']:.0f} % ({f['k']}/{f['n']}; " \
                                   f"{100 * f['ci95'][0]:.0f}-{100 * f['ci95'][1]:.0f})"
        ln = "-" if L["mean"] is None else f"{L['mean']:.1f}; {L['min']}-{L['max']}"
        ms = "-" if r.get("ms_per_frame") is None else f"{r['ms_per_frame']:.2f}"
        lines.append(f"| {clip} | {r['tracker']} | {r['cars']} | {on} | {ln} | {r['identity_switches']} | {ms} |")
    return "\n".join(lines)
