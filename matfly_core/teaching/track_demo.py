"""Frame sequences and runs for the CAMShift chapter (``book/05_camshift.ipynb``).

The chapter needs a few things the loop does not: a car filmed by a camera that follows
it along the double lane change (no drone, no controller: a scripted camera), a second
car scripted to cross the line of sight, a stand-in "detector" that returns the
renderer's true box, and the per-frame records of a tracker or selector run to plot.

- :class:`FollowCamera` and :func:`follow_cameras`: the camera ``back_m`` behind the car
  along the road (+X) and ``up_m`` above the ground, looking along the road at the car's
  distance. Its lateral position follows the car's with a first-order lag (time constant
  ``lag_s``), as a drone would: in the lane change the car drifts off the image centre and
  comes back, which is what the distance vector ``e_u`` measures.
- :class:`Crossing` and :func:`crossing_pose`: a second car that keeps ``gap_m`` behind the
  followed car (so between it and the camera) while it drives across the road at
  ``lateral_speed`` m/s: it hides the lower part of the followed car for about a second.
- :func:`render_sequence` -> :class:`FrameSequence`: RGB frames with the true boxes and
  visible fractions of the followed car.
- :class:`TruthDetector`: the cascade's stand-in (the cascade itself is chapter 04): the
  true visible box of the followed car, nothing when less than ``min_visible`` of it shows.
- :func:`run_tracker` (CAMShift alone, started on the first true box, never re-detected)
  and :func:`run_selector` (the paper's selector with the stand-in detector), both
  returning a :class:`Run` of per-frame boxes, IoU with the truth, masses and reasons.
- :func:`plot_timeline`: the selector's decision per frame (detector / tracker / none).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Optional, Sequence

import numpy as np
from numpy.typing import ArrayLike

from ..rendering.camera import Camera
from ..common.frames import pose_from_xyz_euler
from ..vision.track import (CamShiftParams, CamShiftTracker, HueHistogramParams, SelectorCriteria,
                    TargetSelector, iou)

__all__ = ["FollowCamera", "follow_cameras", "Crossing", "crossing_pose", "FrameSequence",
           "render_sequence", "TruthDetector", "Run", "run_tracker", "run_selector",
           "criterion_signals", "plot_timeline", "SOURCE_LEVEL"]


def _finite(name: str, value: float, low: float | None = None, strict: bool = False) -> float:
    ok = isinstance(value, (int, float, np.integer, np.floating)) and not isinstance(value, bool) \
        and math.isfinite(value)
    if ok and low is not None:
        ok = value > low if strict else value >= low
    if not ok:
        bound = "" if low is None else (f" > {low:g}" if strict else f" >= {low:g}")
        raise ValueError(f"{name} must be a finite number{bound}, got {value!r}")
    return float(value)


# ----------------------------------------------------------------------------------------
# The following camera
# ----------------------------------------------------------------------------------------
@dataclass(frozen=True)
class FollowCamera:
    """A camera that follows the car along the road.

    back_m: distance behind the car along the road (+X), metres. Default 15 (the paper's
        stand-off).
    up_m: height of the camera above the ground, metres. Default 4 (the drone's start).
    look_height_m: the camera looks at the point ``back_m`` ahead at this height, metres
        (0.7: about the car body's middle, so the car sits at the image centre when the
        camera is straight behind it).
    lag_s: time constant of the first-order lag with which the camera's lateral position
        follows the car's, seconds (0: always straight behind; default 0.8, a drone's
        lateral loop settles in about a second).
    """

    back_m: float = 15.0
    up_m: float = 4.0
    look_height_m: float = 0.7
    lag_s: float = 0.8

    def __post_init__(self) -> None:
        _finite("back_m", self.back_m, 0.0, strict=True)
        _finite("up_m", self.up_m, 0.0, strict=True)
        _finite("look_height_m", self.look_height_m)
        _finite("lag_s", self.lag_s, 0.0)


def _lagged(t: np.ndarray, y: np.ndarray, tau: float) -> np.ndarray:
    """First-order lag ``tau y_f' = y - y_f`` of the samples ``y(t)`` (exact for a signal
    held over each step), starting at ``y[0]``."""
    out = np.empty_like(y, dtype=float)
    out[0] = y[0]
    if tau == 0:
        return y.astype(float).copy()
    a = np.exp(-np.diff(t) / tau)
    for k in range(1, len(y)):
        out[k] = a[k - 1] * out[k - 1] + (1 - a[k - 1]) * y[k - 1]
    return out


def follow_cameras(traj, times: ArrayLike, camera: Camera,
                   follow: FollowCamera = FollowCamera()) -> list[Camera]:
    """The following camera's pose at each time (s) of ``times``, as copies of ``camera``.

    ``traj`` is a :class:`matfly_core.scenario.car.CarTrajectory` (or anything with arrays ``t``,
    ``x``, ``y``). The camera stands at ``(x_car - back_m, y_f, up_m)`` and looks at
    ``(x_car, y_f, look_height_m)``, with ``y_f`` the car's lateral position through the
    first-order lag ``lag_s``."""
    if not isinstance(follow, FollowCamera):
        raise ValueError(f"follow must be a FollowCamera, got {type(follow).__name__}")
    t = np.atleast_1d(np.asarray(times, dtype=float))
    if t.size == 0 or not np.all(np.isfinite(t)):
        raise ValueError(f"times must be finite seconds, got {times!r}")
    tt, xx, yy = (np.asarray(a, dtype=float) for a in (traj.t, traj.x, traj.y))
    yf = np.interp(t, tt, _lagged(tt, yy, follow.lag_s))
    xc = np.interp(t, tt, xx)
    return [camera.look_at([x - follow.back_m, y, follow.up_m], [x, y, follow.look_height_m])
            for x, y in zip(xc, yf)]


# ----------------------------------------------------------------------------------------
# The crossing car
# ----------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Crossing:
    """A second car that drives across the road between the camera and the followed car.

    name, color: its object name and RGB body colour (default red: another hue than the
        followed blue car; pass a blue to see a same-hue occluder).
    gap_m: it keeps this distance behind the followed car (centre to centre, along X),
        metres. Default 5.2: its front is 0.5 m behind the followed car's rear, where a car
        4 m under a camera 15 m behind hides the most (at most ~60 % of the rear view).
    t_cross: time (s) at which it is straight in front of the followed car's centre line.
    lateral_speed: its speed across the road, m/s (+: from the left, +Y, to the right).
    """

    name: str = "other"
    color: tuple = (200, 30, 30)
    gap_m: float = 5.2
    t_cross: float = 14.5
    lateral_speed: float = 2.5

    def __post_init__(self) -> None:
        _finite("gap_m", self.gap_m, 0.0, strict=True)
        _finite("t_cross", self.t_cross)
        _finite("lateral_speed", self.lateral_speed)


def crossing_pose(traj, t: float, crossing: Crossing = Crossing()) -> np.ndarray:
    """World-from-car pose (4x4) of the crossing car at time ``t`` (s): ``gap_m`` behind
    the followed car, at lateral position ``y_car(t) + lateral_speed (t_cross - t)``,
    headed along its velocity (the followed car's speed along X, ``lateral_speed`` across)."""
    tt = np.asarray(traj.t, dtype=float)
    x = float(np.interp(t, tt, traj.x))
    y = float(np.interp(t, tt, traj.y))
    v = float(np.interp(t, tt, traj.speed))
    y_other = y + crossing.lateral_speed * (crossing.t_cross - t)
    yaw = math.atan2(-crossing.lateral_speed, max(v, 0.1))
    return pose_from_xyz_euler(x - crossing.gap_m, y_other, 0.0, 0.0, 0.0, yaw)


# ----------------------------------------------------------------------------------------
# Rendered sequences
# ----------------------------------------------------------------------------------------
@dataclass
class FrameSequence:
    """Rendered frames of the followed car.

    times: (N,) s. rgb: N images (H, W, 3) uint8. truth: N true boxes ``(x, y, w, h)`` of
    the followed car's visible pixels (None where it is not seen). visible: (N,) visible
    fraction of the followed car (0..1). cameras: the N cameras. car_id / other_id: object
    ids (other_id None without a crossing car). other_pixels: (N,) pixels of the crossing
    car in each frame (None without one).
    """

    times: np.ndarray
    rgb: list
    truth: list
    visible: np.ndarray
    cameras: list
    car_id: int
    other_id: Optional[int] = None
    other_pixels: Optional[np.ndarray] = None

    def __len__(self) -> int:
        return len(self.rgb)

    def head(self, n: int) -> "FrameSequence":
        """The first ``n`` frames (all of them when ``n`` >= the length)."""
        if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 1:
            raise ValueError(f"head takes a whole number of frames >= 1, got {n!r}")
        n = int(n)
        return FrameSequence(self.times[:n], self.rgb[:n], self.truth[:n], self.visible[:n], self.cameras[:n],
                             self.car_id, self.other_id, None if self.other_pixels is None else self.other_pixels[:n])

    def truth_array(self) -> np.ndarray:
        """(N, 4) float array of the true boxes, NaN where there is none."""
        return np.array([b if b is not None else (np.nan,) * 4 for b in self.truth], dtype=float)


def render_sequence(world, traj, times: ArrayLike, camera: Camera,
                    follow: FollowCamera = FollowCamera(), crossing: Optional[Crossing] = None,
                    effects=None, car_name: str = "car") -> FrameSequence:
    """Render the car ``car_name`` of ``world`` on ``traj`` at ``times`` (s) from the
    following camera, optionally with a crossing car (added to ``world`` on first use)
    and camera ``effects`` (:class:`matfly_core.rendering.effects.Effects`; its noise seed is
    advanced by the frame index, so every frame has its own noise)."""
    from ..rendering.render import render
    t = np.atleast_1d(np.asarray(times, dtype=float))
    cams = follow_cameras(traj, t, camera, follow)
    car_id = world.object(car_name).id
    other_id = None
    if crossing is not None:
        if crossing.name not in world.names:
            from ..scenario.scene import add_car
            add_car(world, crossing.name, crossing.color)
        other_id = world.object(crossing.name).id
    rgb, truth, vis, other_px = [], [], [], []
    for k, (tk, cam) in enumerate(zip(t, cams)):
        world.set_pose(car_name, traj.pose(float(tk)))
        if crossing is not None:
            world.set_pose(crossing.name, crossing_pose(traj, float(tk), crossing))
        fx = None if effects is None else effects.for_frame(k)
        frame = render(world, cam, fx)
        rgb.append(frame.rgb)
        truth.append(frame.bbox(car_id))
        vis.append(frame.visible_fraction(car_id))
        if other_id is not None:
            other_px.append(frame.pixel_count(other_id))
    return FrameSequence(t, rgb, truth, np.asarray(vis), cams, car_id, other_id,
                         np.asarray(other_px) if other_id is not None else None)


# ----------------------------------------------------------------------------------------
# The stand-in detector and the runs
# ----------------------------------------------------------------------------------------
class TruthDetector:
    """A perfect "cascade": ``detect(image)`` returns ``[box]``, the true visible box set
    with :meth:`show`, or ``[]`` when less than ``min_visible`` of the car is visible (a
    real detector does not find a car that is mostly hidden). Counts its calls."""

    def __init__(self, min_visible: float = 0.2) -> None:
        self.min_visible = _finite("min_visible", min_visible, 0.0)
        if self.min_visible > 1:
            raise ValueError(f"min_visible must be in [0, 1], got {min_visible!r}")
        self.box, self.visible, self.calls = None, 0.0, 0

    def show(self, box, visible: float) -> None:
        """What the next :meth:`detect` call will see."""
        self.box, self.visible = box, float(visible)

    def reset(self) -> None:
        """Nothing to forget between flights (a detector sees one image at a time)."""

    def detect(self, image: np.ndarray) -> list:
        self.calls += 1
        if self.box is None or self.visible < self.min_visible:
            return []
        return [tuple(self.box)]


SOURCE_LEVEL = {"none": 0, "tracker": 1, "detector": 2}
"""The timeline plot's y level of each selector source."""


@dataclass
class Run:
    """Per-frame records of a tracker or selector run over a :class:`FrameSequence`.

    boxes: (N, 4) float, NaN where no box. iou: (N,) IoU with the true box (0 where
    either is missing). mass: (N,) back-projection mass in the window (NaN if none).
    source: N of "detector" / "tracker" / "none". reason: N strings. flags: N frozensets.
    rotated: N rotated rects (or None). detector_calls: how often the detector ran.
    tracked_boxes, tracked_mass: (N, 4) and (N,): what CAMShift proposed on each frame
    *before* the selector judged it (NaN where the tracker did not run, e.g. on the first
    frame): on a re-detection frame this is the rejected window.
    """

    boxes: np.ndarray
    iou: np.ndarray
    mass: np.ndarray
    source: list
    reason: list
    flags: list
    rotated: list = field(default_factory=list)
    detector_calls: int = 0
    tracked_boxes: Optional[np.ndarray] = None
    tracked_mass: Optional[np.ndarray] = None

    def count(self, source: str) -> int:
        """Number of frames whose box came from ``source``."""
        return sum(s == source for s in self.source)


def _iou_or_zero(box, truth) -> float:
    return 0.0 if box is None or truth is None else float(iou(box, truth))


def run_tracker(seq: FrameSequence, histogram: HueHistogramParams = HueHistogramParams(),
                camshift: CamShiftParams = CamShiftParams(), backend: str = "cv2",
                init_box: ArrayLike | None = None) -> Run:
    """CAMShift alone: the histogram from ``init_box`` (default: the first true box) on the
    first frame, then one CAMShift step per frame, never re-initialised."""
    tracker = CamShiftTracker(histogram, camshift, backend=backend)
    box0 = seq.truth[0] if init_box is None else init_box
    if box0 is None:
        raise ValueError("the first frame has no true box: pass init_box")
    boxes, ious, mass, rr, flags = [], [], [], [], []
    for k, img in enumerate(seq.rgb):
        res = tracker.init(img, box0) if k == 0 else tracker.update(img)
        boxes.append(res.box)
        ious.append(_iou_or_zero(res.box, seq.truth[k]))
        mass.append(res.mass)
        rr.append(res.rotated_rect)
        flags.append(res.flags)
    n = len(seq)
    return Run(np.asarray(boxes, float), np.asarray(ious), np.asarray(mass),
               ["tracker"] * n, ["tracking"] * n, flags, rr, 0)


def run_selector(seq: FrameSequence, histogram: HueHistogramParams = HueHistogramParams(),
                 criteria: SelectorCriteria = SelectorCriteria(), min_visible: float = 0.2,
                 backend: str = "cv2") -> Run:
    """The paper's vision target selector over ``seq`` with :class:`TruthDetector` standing
    in for the cascade (``min_visible``: below this visible fraction it finds nothing)."""
    det = TruthDetector(min_visible)
    rec = _Recorder(CamShiftTracker(histogram, backend=backend))
    sel = TargetSelector(det, rec, criteria)
    boxes, ious, mass, src, why, flags, rr = [], [], [], [], [], [], []
    tb, tm = [], []
    for k, img in enumerate(seq.rgb):
        det.show(seq.truth[k], seq.visible[k])
        rec.last = None
        s = sel.step(img)
        tb.append(rec.last.box if rec.last is not None else (np.nan,) * 4)
        tm.append(rec.last.mass if rec.last is not None else np.nan)
        boxes.append(s.box if s.box is not None else (np.nan,) * 4)
        ious.append(_iou_or_zero(s.box, seq.truth[k]))
        mass.append(np.nan if s.mass is None else s.mass)
        src.append(s.source)
        why.append(s.reason)
        flags.append(s.flags)
        rr.append(None if s.track is None else s.track.rotated_rect)
    return Run(np.asarray(boxes, float), np.asarray(ious), np.asarray(mass), src, why, flags,
               rr, det.calls, np.asarray(tb, float), np.asarray(tm, float))


class _Recorder:
    """Wraps a tracker and keeps the last result of ``update`` (the selector's candidate)."""

    def __init__(self, tracker: CamShiftTracker) -> None:
        self.tracker, self.last = tracker, None

    def reset(self):
        self.tracker.reset()
        self.last = None

    def init(self, image, box):
        return self.tracker.init(image, box)

    def update(self, image):
        self.last = self.tracker.update(image)
        return self.last


def criterion_signals(run: Run, image_shape: Sequence[int]) -> dict[str, np.ndarray]:
    """What :class:`matfly_core.vision.track.SelectorCriteria` looked at on each frame of a
    selector ``run`` (from :func:`run_selector`): CAMShift's proposed window on that frame
    (``run.tracked_boxes``) against the accepted window of the frame before and the
    reference mass of the last (re)initialisation. NaN where the tracker did not run.

    ``mass_ratio``: proposed mass / reference mass (low-mass and high-mass criteria);
    ``area_ratio`` and ``aspect_ratio``: proposed window's area and aspect ``w/h`` over
    the previous frame's window's; ``border_px``: its distance to the nearest image edge,
    pixels; ``short_side_px``: its shorter side, pixels."""
    if run.tracked_boxes is None or run.tracked_mass is None:
        raise ValueError("criterion_signals needs a selector run (from run_selector)")
    H, W = int(image_shape[0]), int(image_shape[1])
    n = len(run.source)
    out = {k: np.full(n, np.nan) for k in ("mass_ratio", "area_ratio", "aspect_ratio",
                                            "border_px", "short_side_px")}
    ref = np.nan
    for k in range(n):
        x, y, w, h = run.tracked_boxes[k]
        if np.isfinite(w):
            out["border_px"][k] = min(x, y, W - (x + w), H - (y + h))
            out["short_side_px"][k] = min(w, h)
            out["mass_ratio"][k] = run.tracked_mass[k] / ref
            pw, ph = run.boxes[k - 1][2:] if k > 0 else (np.nan, np.nan)
            if np.isfinite(pw):
                out["area_ratio"][k] = (w * h) / (pw * ph)
                out["aspect_ratio"][k] = (w / h) / (pw / ph)
        # the reference for the next frame: reset on every (re)initialisation
        if run.source[k] == "detector":
            ref = run.mass[k]
        elif run.source[k] == "none":
            ref = np.nan
    return out


def plot_timeline(ax, times: ArrayLike, run: Run, annotate: bool = True, max_notes: int = 8):
    """Draw the selector's source per frame on ``ax`` (y: none / tracker / detector) and,
    with ``annotate``, the flags of the first ``max_notes`` re-detections and losses (a run
    of frames with the same source and flags is labelled once, at its start)."""
    t = np.asarray(times, dtype=float)
    lv = np.array([SOURCE_LEVEL[s] for s in run.source])
    colors = {"none": "tab:red", "tracker": "tab:blue", "detector": "tab:orange"}
    ax.step(t, lv, where="mid", color="0.7", lw=1, zorder=1)
    for s, c in colors.items():
        m = np.array([x == s for x in run.source])
        ax.scatter(t[m], lv[m], s=14, color=c, label=f"{s} ({m.sum()})", zorder=2)
    ax.set_yticks([0, 1, 2], ["none", "tracker", "detector"])
    ax.set_ylim(-0.6, 2.9)
    ax.set_xlabel("t (s)")
    notes = 0
    for k, s in enumerate(run.source):
        repeat = k > 0 and run.source[k - 1] == s and run.flags[k - 1] == run.flags[k]
        if annotate and s != "tracker" and not repeat and notes < max_notes:
            label = ", ".join(sorted(run.flags[k])) or s
            ax.annotate(label, (t[k], lv[k]), xytext=(0, 8 + 10 * (notes % 3)),
                        textcoords="offset points", fontsize=7, rotation=0, ha="left",
                        color=colors[s])
            notes += 1
    ax.legend(loc="lower right", fontsize=8, ncol=3)
    return ax
