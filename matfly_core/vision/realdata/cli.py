"""``python -m matfly_core score-real``: detector (and tracker) blocks scored on real material.

Sources (any mix, each repeatable): ``--positives DIR`` / ``--negatives DIR`` (crops, one car
or none each), ``--images DIR`` (photos with YOLO or VOC labels), ``--video FILE`` (a
fixed-camera clip; truth from a background model, drawn on a contact sheet). Detectors:
``--detector SPEC`` (repeatable, :mod:`.detectors`) and ``--cascade FILE``. ``--track NAME`` (repeatable)
scores a tracker on the clip's cars (:mod:`.tracking`). Prints a table; ``--out DIR`` writes
``score_real.json`` (and the clip's contact sheet) there.

The options are in :mod:`matfly_core.commands` (``_score_real``). Every input is checked
before the first frame is scored; the files are written at the end, each atomically, so a
run that fails leaves nothing half-written; ``--out`` follows the output rule of
:mod:`matfly_core.common.io`.
"""
from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any, Callable, Iterator

__all__ = ["score_real", "Source", "source_name"]


class Source:
    """A named source of samples: ``name``, ``kind`` (crops+, crops-, images, video) and
    ``samples()`` (a fresh iterator of :class:`.sources.Sample` each call)."""

    def __init__(self, name: str, kind: str, samples: Callable[[], Iterator]) -> None:
        self.name, self.kind, self.samples = name, kind, samples


def score_real(detectors: dict[str, Any], sources: list[Source], min_iou: float = 0.4, curve: bool = False) -> dict:
    """Every detector on every source: ``{"detectors": {label: {source: figures}}}`` (the
    figures of :meth:`.scoring.SourceTally.summary`). Each sample is read once and given
    to every detector; a detector's ``reset()`` runs before each photo or crop (each is a
    frame on its own) and once before a clip (a clip is one run). With ``curve``, a detector
    that ranks its boxes (:func:`.curve.ranks_boxes`) is run by ``detect_ranked`` instead (the
    same boxes) and its operating curve is added: ``{"curves": {label: ...}}``
    (:func:`.curve.operating_curve`), ``{"no_curve": [labels]}`` naming the others."""
    from .curve import RankedFrames, operating_curve, ranks_boxes
    from .scoring import SourceTally
    if not 0.0 < min_iou <= 1.0:
        raise ValueError(f"min_iou must be in (0, 1], got {min_iou!r}")
    out: dict = {"min_iou": min_iou, "sources": {s.name: s.kind for s in sources}, "detectors": {}}
    tallies = {d: {} for d in detectors}
    ranked = {d: {} for d, b in detectors.items() if curve and ranks_boxes(b)}
    for src in sources:
        for d in detectors:
            tallies[d][src.name] = SourceTally(min_iou)
        for d in ranked:
            ranked[d][src.name] = (src.kind, RankedFrames())
        for block in detectors.values():
            _reset(block)                           # a clip is one run
        for sample in src.samples():
            for d, block in detectors.items():
                if src.kind != "video":
                    _reset(block)                   # photos and crops: each frame on its own
                if d in ranked:
                    boxes, scores = block.detect_ranked(sample.rgb)
                    ranked[d][src.name][1].add(sample, boxes, scores)
                else:
                    boxes = block.detect(sample.rgb)
                tallies[d][src.name].add(sample, boxes)
    for d in detectors:
        out["detectors"][d] = {s: t.summary() for s, t in tallies[d].items()}
    if curve:
        out["curves"] = {d: operating_curve(r, min_iou) for d, r in ranked.items()}
        out["no_curve"] = [d for d in detectors if d not in ranked]
    return out


#: folder names too common to name a source alone: the parent's name goes in front
GENERIC_FOLDERS = {"images", "imgs", "pos", "neg", "positives", "negatives", "train", "val", "valid", "test", "data"}


def source_name(path: str | Path) -> str:
    """How a folder or clip is named in the figures: its name, or ``parent/name`` when the
    name alone says nothing (``drone_set/images``)."""
    p = Path(path).resolve()
    return f"{p.parent.name}/{p.name}" if p.name.lower() in GENERIC_FOLDERS else (p.name or str(path))


def _reset(block: Any) -> None:
    reset = getattr(block, "reset", None)
    if callable(reset):
        reset()


def _unique(name: str, taken: set) -> str:
    base, i = name, 2
    while name in taken:
        name, i = f"{base} ({i})", i + 1
    taken.add(name)
    return name


def build_sources(args: argparse.Namespace) -> tuple[list[Source], list[dict]]:
    """The sources of the command line, each checked now (folders exist, hold images; the
    clip decodes; its truth is computed); and the clips' truth for their contact sheets."""
    from . import sources as S
    from .clip_truth import BackgroundParams, clip_samples, moving_boxes, parse_roi
    taken: set = set()
    out, clips = [], []
    for kind, dirs, has_car in (("crops+", args.positives, True), ("crops-", args.negatives, False)):
        for d in dirs or []:
            S.image_files(d, "positives" if has_car else "negatives")
            name = _unique(source_name(d), taken)
            out.append(Source(name, kind, lambda d=d, h=has_car: S.read_crops(d, h, args.car_width, args.limit, args.fill)))
    images = [(d, args.labels, args.label_format, _classes(args)) for d in args.images or []]
    if args.dashcam:
        from .shipped import dashcam_labels, dashcam_photos
        images.append((dashcam_photos(), dashcam_labels(), "voc", None))
    for d, labels, fmt, classes in images:
        next(S.read_labelled_images(d, labels, fmt, classes, limit=1))     # the first image and label read
        name = _unique(source_name(d), taken)
        out.append(Source(name, "images", lambda d=d, lb=labels, f=fmt, c=classes: S.scale_samples(
            S.read_labelled_images(d, lb, f, c, args.limit), args.frame_width)))
    roi = parse_roi(args.roi)
    params = BackgroundParams(method=args.background)
    for v in args.video or []:
        truth = moving_boxes(v, params, args.limit)
        name = _unique(Path(v).name, taken)
        clips.append({"name": name, "path": v, "truth": truth, "roi": roi})
        out.append(Source(name, "video", lambda v=v, t=truth: S.scale_samples(
            clip_samples(v, t, args.min_car_px, roi, args.every), args.frame_width)))
    if not out:
        raise ValueError("no real material given: use --positives/--negatives DIR, --images DIR, --dashcam "
                         "or --video FILE")
    return out, clips


def _classes(args) -> set | None:
    return None if args.classes is None else {c.strip() for c in args.classes.split(",") if c.strip()}


def _cmd_score_real(args: argparse.Namespace) -> int:
    from ...common.io import atomic_write_text, check_output_dir, json_text, write_marker
    from .clip_truth import contact_sheet
    from .detectors import detector_by_spec, detector_label
    from .scoring import format_table
    if args.limit is not None and args.limit < 1:
        raise ValueError(f"--limit must be >= 1, got {args.limit}")
    if args.frame_width is not None and not 16 <= args.frame_width <= 4096:
        raise ValueError(f"--frame-width must be 16..4096 px, got {args.frame_width}")
    if not 0.0 < args.min_iou <= 1.0:
        raise ValueError(f"--min-iou must be in (0, 1], got {args.min_iou}")
    specs = list(args.detector or []) + [f"cascade:{c}" for c in args.cascade or []]
    specs = specs or ["default"]
    detectors = {}
    for s in specs:
        detectors[_unique(detector_label(s), set(detectors))] = detector_by_spec(s)
    tracks = list(dict.fromkeys(args.track or []))
    if tracks:
        from .tracking import tracker_by_name
        for name in tracks:
            tracker_by_name(name)              # a bad name fails before any work
        if not args.video:
            raise ValueError("--track needs a clip: give --video FILE")
    if args.out is not None:
        inputs = [*(args.positives or []), *(args.negatives or []), *(args.images or []), args.labels,
                  *(args.video or []), *(args.cascade or [])]
        check_output_dir(args.out, "score-real", force=args.force, inputs=inputs, what="scores folder",
                         adopt=lambda p: (p / "score_real.json").is_file(),
                         force_option="--force to write beside them")
    sources, clips = build_sources(args)
    results = score_real(detectors, sources, args.min_iou, curve=args.curve)
    results["settings"] = {"car_width_px": args.car_width, "fill": args.fill, "min_car_px": args.min_car_px, "roi": args.roi,
                           "background": args.background, "frame_width": args.frame_width, "every": args.every, "limit": args.limit,
                           "detectors": specs, "curve": args.curve}
    by_tracker = {}
    if tracks:
        from .tracking import score_tracking
        by_tracker = {t: {c["name"]: score_tracking(c["path"], c["truth"], t, args.min_car_px, c["roi"])
                          for c in clips} for t in tracks}
        results["tracking"] = by_tracker[tracks[0]]
        if len(tracks) > 1:
            results["tracking_by_tracker"] = by_tracker
    if not args.quiet:
        print(format_table(results))
        if args.curve:
            from .curve import format_curves
            print(format_curves(results))
            if results["no_curve"]:
                print(f"no curve (the detector does not rank its boxes): {', '.join(results['no_curve'])}")
        if tracks:
            from .tracking import format_tracking
            lines = [format_tracking(r).splitlines() for r in by_tracker.values()]
            print("\n".join(lines[0] + [row for more in lines[1:] for row in more[2:]]))
    if args.out is not None:
        out = Path(args.out)
        out.mkdir(parents=True, exist_ok=True)
        write_marker(out, "score-real")
        for c in clips:
            sheet = out / f"truth_{Path(c['path']).stem}.png"
            contact_sheet(c["path"], c["truth"], sheet, args.min_car_px, c["roi"])
            results.setdefault("contact_sheets", {})[c["name"]] = str(sheet)
        atomic_write_text(out / "score_real.json", json_text(results, indent=1) + "\n")
        if not args.quiet:
            print(f"wrote {out / 'score_real.json'}")
    return 0
