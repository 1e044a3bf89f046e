"""The paper's vision target selector (Fig. 2): detector or tracker, frame by frame, and the
distance vector it hands to the reference generator.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Callable, Optional, Sequence

import numpy as np
from numpy.typing import ArrayLike

from ..block_data import Box, TrackResult
from ..common.boxes import iou
from ..common.boxes import _round_box, box_area, box_center, clip_box, largest_box
from .camshift import CamShiftTracker
from .colour_model import EmptyHistogramError, check_image


def _image_size(image_size) -> tuple[int, int]:
    if isinstance(image_size, np.ndarray) and image_size.ndim >= 2:
        return int(image_size.shape[1]), int(image_size.shape[0])
    try:
        w, h = image_size
        w, h = float(w), float(h)
    except (TypeError, ValueError):
        raise ValueError(f"image_size must be (width, height) in pixels or an image array, "
                         f"got {image_size!r}") from None
    if not (w > 0 and h > 0 and math.isfinite(w) and math.isfinite(h)):
        raise ValueError(f"image_size must be positive (width, height), got {image_size!r}")
    return w, h

def distance_vector(box: ArrayLike, image_size) -> tuple[float, float]:
    """The paper's distance vector ``(e_u, e_v)`` in pixels.

    ``e_u = u_img - u_bb`` and ``e_v = v_img - v_bb``: image centre ``(W/2, H/2)`` minus
    box centre ``(x + w/2, y + h/2)``. ``e_u > 0``: the target is left of the image
    centre; ``e_v > 0``: the target is above it (v grows downwards).

    image_size: ``(width, height)`` in pixels (OpenCV ``Size`` order) or the image itself.
    """
    vals = np.asarray(box, dtype=float).reshape(-1) if np.size(box) == 4 else None
    if vals is None or not np.all(np.isfinite(vals)) or vals[2] <= 0 or vals[3] <= 0:
        raise ValueError(f"box must be 4 finite numbers (x, y, w, h) with w, h > 0 px, got {box!r}")
    b = tuple(vals)
    W, H = _image_size(image_size)
    u_bb, v_bb = box_center(b)
    return (W / 2.0 - u_bb, H / 2.0 - v_bb)

@dataclass(frozen=True)
class SelectorCriteria:
    """When the selector stops trusting CAMShift and runs the detector again.

    Each criterion compares the tracker's result on the current frame with its window on
    the previous frame and with the reference taken at the last (re)initialisation.

    min_mass_fraction: lost when the back-projection mass in the window falls below this
        fraction of the mass at (re)initialisation (``0`` disables). Default 0.5: half of
        the target hidden (occlusion by an object of another hue removes its mass), while
        the range changes of a held 15 m +- 3 m stand-off change the mass by at most
        (15/18)^2 = 0.69 and do not trigger.
    max_mass_ratio: lost when the mass rises above this multiple of the reference
        (``inf`` disables). Default 2.0: the window has merged with another object of the
        target's hue (a second car of the same colour, a background patch); holding the
        stand-off within 12..18 m changes the mass by at most (15/12)^2 = 1.56.
    max_area_ratio: lost when the window area changes between two frames by a ratio
        outside ``[1/k, k]`` (``inf`` disables). Default 1.5: at 20 Hz a real change of
        50 % in 50 ms would need the range to change by 18 % (2.7 m at 15 m) in one frame;
        such jumps mean the window grabbed background of a similar hue or lost half the
        target.
    max_aspect_ratio: lost when the window's aspect ``w/h`` changes between two frames by
        a ratio outside ``[1/k, k]`` (``inf`` disables). Default 1.5: the car turns by a
        few degrees per frame in the lane change, its rear-view aspect changes slowly.
    border_margin_px: lost when the window comes within this many pixels of the image
        edge (``None`` disables). Default 0 (touching): the target is cut by the image
        border, its colour blob is truncated and CAMShift's window is clipped.
    min_window_px: lost when the window's shorter side is below this, pixels (``0``
        disables). Default 6: CAMShift's window never gets smaller than 2-3 px even on a
        single stray pixel, while the car seen from 15 m is ~48 x 45 px at 400 x 300
        and the cascade's smallest window is ~20 px.
    min_area_fraction: lost when the box has shrunk below this fraction of its area at
        (re)initialisation (``0`` disables, the paper's selector). A tracker that drifts
        off the car onto a patch of road or a lane line shrinks slowly, frame by frame,
        past what ``max_area_ratio`` sees in one frame.
    verify_every: every this many tracked frames the detector runs as well, and the
        tracker's box must overlap its detection (``0``: never, the paper's selector).
    min_verify_iou: drift when that detection's IoU with the tracker's box is below this.
        Default 0.3: a box on the car and the cascade's box of it overlap by 0.5-0.9, a
        box that slid off the car by half its width by 0.33 or less.
    max_verify_area_ratio: drift, too, when that detection's area and the box's differ by a
        ratio outside ``[1/k, k]`` (``inf`` disables). Default 1.3: a fixed-size tracker
        (KCF, MOSSE) keeps the box it started with while the car's image grows or shrinks
        with the range, and the reference generator reads the range from the box's area.

    The tracker's own confidence (:attr:`TrackResult.confidence`, 0..1) is the last
    criterion: below the tracker's ``confidence_floor`` the selector re-detects.
    """

    min_mass_fraction: float = 0.5
    max_mass_ratio: float = 2.0
    max_area_ratio: float = 1.5
    max_aspect_ratio: float = 1.5
    border_margin_px: Optional[int] = 0
    min_window_px: int = 6
    min_area_fraction: float = 0.0
    verify_every: int = 0
    min_verify_iou: float = 0.3
    max_verify_area_ratio: float = 1.3

    def __post_init__(self) -> None:
        for name in ("min_area_fraction", "min_verify_iou"):
            v = getattr(self, name)
            if isinstance(v, bool) or not (isinstance(v, (int, float)) and 0.0 <= v <= 1.0):
                raise ValueError(f"{name} must be a share in [0, 1], got {v!r}")
        v = self.verify_every
        if isinstance(v, bool) or not isinstance(v, int) or v < 0:
            raise ValueError(f"verify_every must be a whole number of frames >= 0 (0: never), got {v!r}")
        f = self.min_mass_fraction
        if not (isinstance(f, (int, float)) and 0.0 <= f <= 1.0):
            raise ValueError(f"min_mass_fraction must be in [0, 1], got {f!r}")
        for name in ("max_mass_ratio", "max_area_ratio", "max_aspect_ratio", "max_verify_area_ratio"):
            k = getattr(self, name)
            if not (isinstance(k, (int, float)) and k > 1.0) or math.isnan(k):
                raise ValueError(f"{name} must be a number > 1 (inf disables), got {k!r}")
        m = self.border_margin_px
        if m is not None and (isinstance(m, bool) or not isinstance(m, int) or m < 0):
            raise ValueError(f"border_margin_px must be an integer >= 0 or None, got {m!r}")
        n = self.min_window_px
        if isinstance(n, bool) or not isinstance(n, int) or n < 0:
            raise ValueError(f"min_window_px must be an integer >= 0, got {n!r}")

    def check(self, result: TrackResult, previous: Box, reference_mass: float,
              image_shape: Sequence[int], reference_area: float = 0.0,
              confidence_floor: float = 0.0, detection: Optional[Box] = None) -> dict[str, str]:
        """The selector's rule, one frame: the criteria ``result`` fails, as
        ``{flag: explanation}``; empty: keep the tracker's box, otherwise the detector runs.

        previous: the tracker's box on the previous frame; reference_mass, reference_area:
        its mass and box area (px^2) at the last (re)initialisation (0 disables the
        criteria that use them); confidence_floor: the tracker's own floor for its
        :attr:`TrackResult.confidence`; detection: the detector's fused box on a
        verification frame (``verify_every``), None otherwise.

        Flags: ``no_mass``, ``low_mass``, ``high_mass``, ``area_jump``, ``aspect_jump``, ``border``,
        ``collapsed``, ``shrunk``, ``low_confidence``, ``drift``."""
        out: dict[str, str] = {}
        if result.confidence < confidence_floor:
            out["low_confidence"] = (f"tracker confidence {result.confidence:.2f} < its floor "
                                     f"{confidence_floor:g}")
        if self.min_area_fraction > 0 and reference_area > 0 \
                and box_area(result.box) < self.min_area_fraction * reference_area:
            out["shrunk"] = (f"box area {box_area(result.box):.0f} px^2 < {self.min_area_fraction:g} x "
                             f"{reference_area:.0f} at initialisation")
        if detection is not None and iou(detection, result.box) < self.min_verify_iou:
            out["drift"] = (f"detection {tuple(detection)} overlaps the box by IoU "
                            f"{iou(detection, result.box):.2f} < {self.min_verify_iou:g}")
        elif detection is not None and box_area(result.box) > 0:
            r, k = box_area(detection) / box_area(result.box), self.max_verify_area_ratio
            if not (1.0 / k <= r <= k):
                out["drift"] = f"detection's area x{r:.2f} the box's (allowed 1/{k:g}..{k:g})"
        x, y, w, h = result.box
        H, W = int(image_shape[0]), int(image_shape[1])
        if "no_mass" in result.flags:
            out["no_mass"] = "no target colour left near the window"
        if self.min_mass_fraction > 0 and reference_mass > 0 \
                and result.mass < self.min_mass_fraction * reference_mass:
            out["low_mass"] = (f"mass {result.mass:.0f} < {self.min_mass_fraction:g} x "
                               f"reference {reference_mass:.0f}")
        if reference_mass > 0 and result.mass > self.max_mass_ratio * reference_mass:
            out["high_mass"] = (f"mass {result.mass:.0f} > {self.max_mass_ratio:g} x "
                                f"reference {reference_mass:.0f} (merged with a same-hue object?)")
        pa, na = box_area(previous), box_area(result.box)
        k = self.max_area_ratio
        if pa > 0 and na > 0 and not (1.0 / k <= na / pa <= k):
            out["area_jump"] = f"window area x{na / pa:.2f} in one frame (allowed 1/{k:g}..{k:g})"
        if previous[2] > 0 and previous[3] > 0 and w > 0 and h > 0:
            r = (w / h) / (previous[2] / previous[3])
            k = self.max_aspect_ratio
            if not (1.0 / k <= r <= k):
                out["aspect_jump"] = f"window aspect x{r:.2f} in one frame (allowed 1/{k:g}..{k:g})"
        m = self.border_margin_px
        if m is not None and (x <= m or y <= m or x + w >= W - m or y + h >= H - m):
            out["border"] = f"window {result.box} within {m} px of the {W} x {H} image edge"
        if min(w, h) < self.min_window_px:
            out["collapsed"] = f"window {w} x {h} px smaller than {self.min_window_px} px"
        return out

@dataclass(frozen=True)
class Selection:
    """The selector's answer for one frame.

    box: the target box ``(x, y, w, h)`` in pixels, or None when the target is lost.
    source: ``"detector"`` (fused detection; the tracker was (re)initialised on it),
        ``"tracker"`` (CAMShift window) or ``"none"`` (lost).
    reason: a human-readable why.
    flags: the criteria that fired on this frame (see :meth:`SelectorCriteria.check`), plus
        ``"first_frame"``, ``"retry"`` (detector re-run while lost), ``"detector_miss"``,
        ``"no_colour"`` (the detected box held no trustworthy colour).
    mass: back-projection mass in the tracker's window (None when not tracking).
    track: the tracker's result on this frame, if it ran.
    detection: the fused detector box on frames where the detector found the target.
    """

    box: Optional[Box]
    source: str
    reason: str
    flags: frozenset = field(default_factory=frozenset)
    mass: Optional[float] = None
    track: Optional[TrackResult] = None
    detection: Optional[Box] = None

class TargetSelector:
    """The paper's vision target selector: the detector at the first frame and whenever
    the tracker's result fails a :class:`SelectorCriteria` check (lost, or the target
    partly hidden); CAMShift otherwise.

    detector: a detector block, ``detect(image) -> list[(x, y, w, h)]`` (or a plain callable;
        :class:`matfly_core.blocks.DetectorBlock`).
    tracker: a tracker block, ``init(image, box) -> TrackResult`` and ``update(image) ->
        TrackResult`` (:class:`matfly_core.blocks.TrackerBlock`; default: a
        :class:`CamShiftTracker` with the cv2 back-end).
    criteria: :class:`SelectorCriteria`.
    fuse: ``fuse(boxes) -> box | None``, the many-detections-to-one rule (default
        :func:`largest_box`; the paper's max/average fusions are
        ``matfly_core.detect.detector.fuse_boxes``).
    report: which box a detector frame reports. ``"window"`` (default): the tracker's
        window after it was (re)initialised on the detection, so the box stream stays in
        one measure: a CAMShift window is +-2 sigma of the colour blob + 2 px, 1.46 +- 0.13
        times the area of the tight box on the rendered car over the double lane change,
        and the area loop of the reference generator would see that jump at every
        re-detection. ``"detection"``: the fused detection itself (``Selection.detection``
        holds it in both modes).

    Every frame in ``"track"`` the tracker runs and :meth:`SelectorCriteria.check` decides
    (the detector runs as well on every ``criteria.verify_every``-th tracked frame, and a
    failed check then starts the tracker again on that detection).

    States: ``"search"`` (no target: the next frame runs the detector) and ``"track"``.
    On a detector miss the frame is reported as ``source="none"`` and the next frame
    runs the detector again.
    """

    def __init__(self, detector, tracker=None, criteria: SelectorCriteria = SelectorCriteria(),
                 fuse: Callable[[Sequence], Optional[Box]] = largest_box,
                 report: str = "window") -> None:
        if not (hasattr(detector, "detect") or callable(detector)):
            raise ValueError("detector must have a detect(image) method or be callable")
        if not isinstance(criteria, SelectorCriteria):
            raise ValueError(f"criteria must be SelectorCriteria, got {type(criteria).__name__}")
        if report not in ("window", "detection"):
            raise ValueError(f"report must be 'window' or 'detection', got {report!r}")
        self.report = report
        if not callable(fuse):
            raise ValueError(f"fuse must be a callable fuse(boxes) -> box | None, got {fuse!r}")
        self.detector = detector
        self.tracker = tracker if tracker is not None else CamShiftTracker()
        self.criteria = criteria
        self.fuse = fuse
        self.reset()

    def reset(self) -> None:
        """Forget the target: the next frame runs the detector."""
        self.state = "search"
        self.window: Optional[Box] = None
        self.reference_mass = 0.0
        self.reference_area = 0.0
        self.frames = 0
        self.tracked = 0

    def _detect(self, image: np.ndarray) -> list:
        det = self.detector.detect if hasattr(self.detector, "detect") else self.detector
        return list(det(image))

    def _fused(self, image: np.ndarray) -> tuple[Optional[Box], str]:
        """The detector's fused box on ``image`` (clipped to it) or None, and why not."""
        boxes = self._detect(image)
        box = self.fuse(boxes) if boxes else None
        miss = "detector found nothing"
        if box is not None:
            try:
                box = clip_box(_round_box(box), image.shape, name="fused detection")
            except ValueError as err:
                box, miss = None, f"unusable detection: {err}"
        return box, miss

    def _acquire(self, image: np.ndarray, why: str, flags: set,
                 found: Optional[tuple[Optional[Box], str]] = None) -> Selection:
        box, miss = found if found is not None else self._fused(image)
        if box is None:
            self.state, self.window = "search", None
            flags.add("detector_miss")
            return Selection(None, "none", f"lost ({why}): {miss}", frozenset(flags))
        try:
            res = self.tracker.init(image, box)
        except EmptyHistogramError:
            self.state, self.window = "search", None
            flags.add("no_colour")
            return Selection(None, "none", f"lost ({why}): detected box {box} has no trackable colour",
                             frozenset(flags))
        self.state, self.window, self.reference_mass = "track", res.box, res.mass
        self.reference_area, self.tracked = box_area(res.box), 0
        out = res.box if self.report == "window" else box
        return Selection(out, "detector", f"{why}: detector, tracker initialised",
                         frozenset(flags), mass=res.mass, track=res, detection=box)

    def step(self, image: ArrayLike) -> Selection:
        """Process one frame (RGB uint8 (H, W, 3)) and say where the target is."""
        img = check_image(image)
        first = self.frames == 0
        self.frames += 1
        if self.state == "search":
            if first:
                return self._acquire(img, "first frame", {"first_frame"})
            return self._acquire(img, "retry after loss", {"retry"})
        res = self.tracker.update(img)
        self.tracked += 1
        found = None
        every = self.criteria.verify_every
        if every and self.tracked % every == 0:
            found = self._fused(img)
        failed = self.criteria.check(res, self.window, self.reference_mass, img.shape,
                                     self.reference_area, float(getattr(self.tracker, "confidence_floor", 0.0)),
                                     None if found is None else found[0])
        if not failed:
            self.window = res.box
            return Selection(res.box, "tracker", "tracking", frozenset(), mass=res.mass, track=res,
                             detection=None if found is None else found[0])
        why = "re-detect: " + "; ".join(failed.values())
        sel = self._acquire(img, why, set(failed), found)
        return Selection(sel.box, sel.source, sel.reason, sel.flags, sel.mass,
                         res if sel.track is None else sel.track, sel.detection)
