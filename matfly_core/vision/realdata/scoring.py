"""A detector block scored on real material: found cars, boxes off any car, car-free frames
with a box - overall and per car size, each with a binomial interval.

- **found** (recall): a truth car is found when a box of the detector overlaps it with
  IoU >= ``min_iou`` (0.4 by default); boxes and cars are paired one to one, best IoU first.
- **boxes off any car**: a box whose IoU with every car (and every ignored car, see
  :class:`.sources.Sample`) is below ``min_iou``; given per frame, and as the share of
  frames with at least one. They are split in two: a box that **covers a car** (at least
  half of some car's or ignored car's area lies inside it: a loose box round a car, or one
  round two cars) and a box **on no car** (road, barrier, verge, sky). Where the truth holds
  only in a region (a clip's ``--roi``: the lanes whose cars the background model is asked
  for), the boxes off any car whose centre lies in it are also given apart: a box outside
  may well sit on a car nobody marked (an oncoming one, a far one).
- **car-free with a box**: the share of frames without any car (crops of empty road) on
  which the detector puts a box.

Intervals: Wilson at 95 % (:func:`matfly_core.common.binomial.binomial_interval`); each car or
frame is one trial (the cars of one frame are not independent, so on clips and photos with
many cars per frame the interval is narrower than the truth). No time is recorded: the same
files give the same figures, byte for byte (speed is the benchmark's business).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Callable, Iterable, Optional

from ...common.binomial import binomial_interval
from ..track import iou
from .clip_truth import inside
from .sources import Sample

__all__ = ["SIZE_BINS", "size_bin", "match_boxes", "covers", "SourceTally", "score_samples", "rate", "format_table"]

#: car widths (px) the figures are split by: [lo, hi)
SIZE_BINS = ((0, 24), (24, 48), (48, 96), (96, 10 ** 6))


def size_bin(width_px: float) -> str:
    """The name of the size bin of a car ``width_px`` wide ("24-48 px", ">= 96 px", ...)."""
    for lo, hi in SIZE_BINS:
        if lo <= width_px < hi:
            return f"< {hi} px" if lo == 0 else (f">= {lo} px" if hi == SIZE_BINS[-1][1] else f"{lo}-{hi} px")
    raise ValueError(f"car width must be >= 0 px, got {width_px!r}")


def match_boxes(boxes: list, cars: list, min_iou: float) -> list[int]:
    """For each car, the index of the box paired with it (-1: none): pairs of IoU >=
    ``min_iou`` taken best first, each box and car at most once."""
    pairs = sorted(((iou(b, c), i, j) for i, b in enumerate(boxes) for j, c in enumerate(cars)), reverse=True)
    used_b, out = set(), [-1] * len(cars)
    for v, i, j in pairs:
        if v < min_iou:
            break
        if i not in used_b and out[j] < 0:
            used_b.add(i)
            out[j] = i
    return out


def covers(box: Any, car: Any, share: float = 0.5) -> bool:
    """Whether at least ``share`` of ``car``'s area (x, y, w, h px) lies inside ``box``."""
    bx, by, bw, bh = (float(v) for v in box)
    cx, cy, cw, ch = (float(v) for v in car)
    ix = max(0.0, min(bx + bw, cx + cw) - max(bx, cx))
    iy = max(0.0, min(by + bh, cy + ch) - max(by, cy))
    return cw > 0 and ch > 0 and ix * iy >= share * cw * ch


def rate(k: int, n: int) -> dict:
    """``{"k", "n", "rate", "ci95"}`` of k successes in n trials (rate None when n = 0)."""
    lo, hi = binomial_interval(int(k), int(n))
    return {"k": int(k), "n": int(n), "rate": (k / n) if n else None, "ci95": [lo, hi]}


@dataclass
class SourceTally:
    """The counts of one detector on one source, filled frame by frame (:meth:`add`)."""

    min_iou: float = 0.4
    cars: list = field(default_factory=list)          # (width px, found)
    frames: int = 0
    frames_with_cars: int = 0
    off_boxes: int = 0
    off_boxes_covering_car: int = 0                   # of off_boxes: half a car or more inside
    off_boxes_in_region: int = 0                      # of off_boxes: the centre in the sample's region
    frames_with_off_box: int = 0
    car_free: int = 0
    car_free_with_box: int = 0
    misses: list = field(default_factory=list)        # (sample name, car box)
    false_frames: list = field(default_factory=list)  # (sample name, boxes off any car)
    keep: int = 40                                    # misses / false frames kept for pictures

    def add(self, sample: Sample, boxes: list) -> None:
        boxes = [tuple(int(round(float(v))) for v in b) for b in boxes]
        paired = match_boxes(boxes, sample.cars, self.min_iou)
        for car, j in zip(sample.cars, paired):
            self.cars.append((car[2], j >= 0))
            if j < 0 and len(self.misses) < self.keep:
                self.misses.append((sample.name, car))
        known = list(sample.cars) + list(sample.ignore)
        off = [b for b in boxes if all(iou(b, c) < self.min_iou for c in known)]
        self.frames += 1
        self.frames_with_cars += bool(sample.cars)
        self.off_boxes += len(off)
        self.off_boxes_covering_car += sum(any(covers(b, c) for c in known) for b in off)
        self.off_boxes_in_region += len(off) if sample.region is None else \
            sum(inside(sample.region, b[0] + b[2] / 2, b[1] + b[3] / 2) for b in off)
        self.frames_with_off_box += bool(off)
        if not known:
            self.car_free += 1
            self.car_free_with_box += bool(boxes)
        if off and len(self.false_frames) < self.keep:
            self.false_frames.append((sample.name, off))

    def summary(self) -> dict:
        """The figures as a JSON-ready dict (see the module doc)."""
        found = [f for _, f in self.cars]
        out: dict[str, Any] = {
            "frames": self.frames,
            "found": rate(sum(found), len(found)),
            "by_size": {},
            "boxes_off_car_per_frame": (self.off_boxes / self.frames) if self.frames else None,
            "boxes_off_car_per_frame_covering_a_car":
                (self.off_boxes_covering_car / self.frames) if self.frames else None,
            "boxes_off_car_per_frame_on_no_car":
                ((self.off_boxes - self.off_boxes_covering_car) / self.frames) if self.frames else None,
            "boxes_off_car_per_frame_in_region": (self.off_boxes_in_region / self.frames) if self.frames else None,
            "frames_with_box_off_car": rate(self.frames_with_off_box, self.frames),
            "car_free_with_box": rate(self.car_free_with_box, self.car_free),
            "misses": [[n, list(b)] for n, b in self.misses],
            "false_frames": [[n, [list(b) for b in bs]] for n, bs in self.false_frames],
        }
        for lo, hi in SIZE_BINS:
            sel = [f for w, f in self.cars if lo <= w < hi]
            if sel:
                out["by_size"][size_bin(lo)] = rate(sum(sel), len(sel))
        return out


def score_samples(detect: Callable, samples: Iterable[Sample], min_iou: float = 0.4,
                  tally: Optional[SourceTally] = None) -> SourceTally:
    """Run ``detect(rgb) -> boxes`` on every sample and count (:class:`SourceTally`)."""
    if not 0.0 < min_iou <= 1.0:
        raise ValueError(f"min_iou must be in (0, 1], got {min_iou!r}")
    t = tally if tally is not None else SourceTally(min_iou)
    for s in samples:
        t.add(s, detect(s.rgb))
    return t


def _pct(r: dict) -> str:
    if not r["n"]:
        return "-"
    lo, hi = r["ci95"]
    return f"{100 * r['rate']:.0f} % ({r['k']}/{r['n']}; {100 * lo:.0f}-{100 * hi:.0f})"


def format_table(results: dict) -> str:
    """The figures of :func:`matfly_core.vision.realdata.cli.score_real` as a Markdown table: one
    row per detector, source and car size."""
    head = ("| detector | source | car width | found (95 % CI) | boxes off any car / frame (covering a car "
            "/ on no car; in the region) | car-free with a box (95 % CI) |")
    lines = [head, "|---|---|---|---|---|---|"]
    for det, sources in results["detectors"].items():
        for src, s in sources.items():
            off = "-" if s["boxes_off_car_per_frame"] is None or not s["found"]["n"] else \
                (f"{s['boxes_off_car_per_frame']:.2f} ({s['boxes_off_car_per_frame_covering_a_car']:.2f} / "
                 f"{s['boxes_off_car_per_frame_on_no_car']:.2f}; {s['boxes_off_car_per_frame_in_region']:.2f})")
            lines.append(f"| {det} | {src} | all | {_pct(s['found'])} | {off} | {_pct(s['car_free_with_box'])} |")
            if len(s["by_size"]) > 1:
                for size, r in s["by_size"].items():
                    lines.append(f"| {det} | {src} | {size} | {_pct(r)} | | |")
    return "\n".join(lines)
