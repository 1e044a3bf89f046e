"""The closed loop: scenario, camera, vision, reference generator, flight controller, vehicle.

Multi-rate, as MAT-Fly but without its defects (one frame = 0.05 s of flight, no state
reset between frames)::

    every 0.05 s (20 Hz)  scenario.world_at(t) -> renderer.render -> vision.observe (box)
                          -> reference.step -> Reference
    every 5 ms (200 Hz)   controller.update (PD + integral backstepping) -> rotor speeds
    every 1 ms (1 kHz)    vehicle.step (quad-rotor dynamics, RK4), rotor speeds held

The loop talks to its blocks only through the interfaces of :mod:`matfly_core.blocks`
(scenario, renderer, vision, reference, controller, vehicle); :class:`Blocks` holds them and
:func:`default_blocks` fills in the book's: :class:`~matfly_core.scenarios.Scenario`,
:class:`~matfly_core.render.Renderer`, :mod:`matfly_core.vision`,
:class:`~matfly_core.reference.ReferenceGenerator`, :class:`~matfly_core.control.FlightController`,
:class:`~matfly_core.drone.Quadrotor` (or :class:`~matfly_core.drone.DragQuadrotor`).

A flight ends early with ``status`` "unstable" (tilt past ``unstable_tilt_deg``, a
non-finite state, or a ground hit) or "lost_target" (no box for more than
``lost_timeout_s``); ``ended_at_s`` says when. :func:`write_flight` flies and writes the
folder (:mod:`matfly_core.flight_outputs`: ``log.npz``, ``summary.json``, ``replay.html``,
``onboard.mp4``, ``trajectory.png``) into a temporary folder beside it that replaces the old
one at the end. Command line: :mod:`matfly_core.flight_cli` (``python -m matfly_core fly``).
"""
from __future__ import annotations

import math
import os
import time
from dataclasses import asdict, dataclass, field, fields, replace
from pathlib import Path
from typing import Any, Optional

import numpy as np

from .blocks import (ControllerBlock, ReferenceBlock, RendererBlock, ScenarioBlock, VehicleBlock,
                     VisionBlock, check_block)
from .camera import Camera, CameraMount
from .control import FlightController, FlightGains, Reference
from .drone import DragQuadrotor, Quadrotor, body_pose
from .flight_outputs import BLOCK_NAMES, FlightResult, VideoSink, log_arrays, summarise, write_files
from .io import staged_dir
from .reference import ReferenceGains, ReferenceGenerator, ReferenceOutput
from .render_effects import Effects, EffectsRenderer
from .track import iou as box_iou
from .vision import VISION_MODES, GroundTruthVision, SelectorVision, load_cascade_detector
# names that lived here before the blocks had their own modules stay importable from sim
from .vision import DEFAULT_CASCADE, Observation  # noqa: F401

__all__ = ["FlightConfig", "Blocks", "default_blocks", "fly", "write_flight", "FlightResult",
           "default_reference_gains", "loop_flight_gains", "SPEED_CHANGE_CDA"]

#: drag area of the 0.65 kg airframe in the speed_change configuration [m^2] (a small quad
#: seen edge-on: about 0.02 m^2 of frontal area, C_d ~ 0.3)
SPEED_CHANGE_CDA = 0.0065


# ----------------------------------------------------------------------------- config
def _default_tracker() -> str:
    from .trackers import DEFAULT_TRACKER
    return DEFAULT_TRACKER


def default_reference_gains(vision: str, tracker: Optional[str] = None) -> ReferenceGains:
    """The book's reference gains for a vision mode and tracker (None: the paper's CAMShift):
    the same loops, the range read from the box height with ground-truth boxes and with the
    trackers whose box is as tight as the detector's, from the box area with CAMShift windows
    (the tracker's ``range_cue``, :class:`matfly_core.trackers.TrackerSpec`).

    The tight box's height barely changes when the car is seen obliquely (its width takes
    the car's side in); a CAMShift window's height is the vertical spread of the body's
    colour, which the masked glass and roof make view-dependent, while its area stays
    1.46 +- 0.13 x the true box's (``matfly_core.track``). Measured on the 33 s
    object_tracking flight (stand-off after 3 s, min..max): ground truth 14.6..17.4 m with
    the height cue, 12.9..21.1 m with the area cue; cascade + CAMShift 8.3..17.3 m with
    the height cue, 13.5..16.9 m with the area cue."""
    if vision not in VISION_MODES:
        raise ValueError(f"unknown vision mode {vision!r}; allowed: {', '.join(VISION_MODES)}")
    if vision == "ground_truth":
        return ReferenceGains()
    from .trackers import PAPER_TRACKER, tracker_spec
    return ReferenceGains(range_cue=tracker_spec(tracker or PAPER_TRACKER).range_cue)


def loop_flight_gains() -> FlightGains:
    """The flight controller's default gains with the tilt limit lowered to 15 degrees.

    The camera is fixed to the drone: its vertical half field of view is 22.5 degrees and
    it looks 15 degrees down, so the car (about 12 degrees below the horizon from 15 m
    behind and 4 m up) leaves the image when the drone pitches back by more than ~10
    degrees or forward by more than ~25. 15 degrees (2.6 m/s^2 of horizontal
    acceleration) is more than the car asks for (1 m/s^2 along the road, ~2 m/s^2
    across in the lane change) and keeps a braking drone's camera on the car."""
    return FlightGains.default().with_(max_tilt_deg=15.0)


@dataclass(frozen=True)
class FlightConfig:
    """Everything that defines a flight (units in brackets).

    scenario: "object_tracking" | "two_cars" | "speed_change"; scenario_params: extra
    fields of the scenario's params dataclass (e.g. ``{"offset": "side"}``);
    vision: "ground_truth" (boxes from the renderer's ids) or "cascade" (cv2 cascade
    detector + CAMShift through the target selector, :mod:`matfly_core.vision`); detector:
    cascade XML [path] (default :data:`matfly_core.vision.DEFAULT_CASCADE`); duration [s] (None: the scenario's, 33 s);
    seed: the world's clutter seed; width, height: onboard image [px];
    dt: dynamics step [s] (1 kHz); control_dt: flight controller step [s] (200 Hz);
    vision_dt: camera + vision + reference generator step [s] (20 Hz);
    standoff: horizontal distance to keep [m]; start_height: above the car's ground [m];
    area_ref: reference box area [px^2 at 800 x 600] or None (calibrated on the first box);
    reference_gains (None: :func:`default_reference_gains` of the vision mode),
    flight_gains (default :func:`loop_flight_gains`): the gain sets; unstable_tilt_deg: tilt that ends
    the flight as "unstable" [deg]; lost_timeout_s: no box for longer ends it as
    "lost_target" [s]; fusion: the detector's many-to-one box rule ("max" | "average");
    air_drag_cda: drag area C_d A of the airframe [m^2] (0: no air drag, the drone model
    as it is; > 0 wraps the vehicle in :class:`~matfly_core.drone.DragQuadrotor`);
    car_color: the followed car's body colour, RGB 0-255 (None: the scenario's);
    car_model: a glTF/OBJ file drawn as the followed car, scaled to the sedan's length
    (None: the sedan; a bare file name may name a model shipped in ``data/models``);
    effects: the onboard camera's :class:`~matfly_core.render_effects.Effects` (fresh noise
    every frame), None for clean frames; tracker: the cascade vision's tracker by name
    (:func:`matfly_core.trackers.tracker_names`; default
    :data:`matfly_core.trackers.DEFAULT_TRACKER`, "camshift" is the paper's).
    """

    scenario: str = "object_tracking"
    vision: str = "ground_truth"
    detector: Optional[str] = None
    duration: Optional[float] = None
    seed: int = 0
    width: int = 400
    height: int = 300
    dt: float = 1e-3
    control_dt: float = 5e-3
    vision_dt: float = 0.05
    standoff: float = 15.0
    start_height: float = 4.0
    area_ref: Optional[float] = None
    reference_gains: Optional[ReferenceGains] = None
    flight_gains: FlightGains = field(default_factory=lambda: loop_flight_gains())
    unstable_tilt_deg: float = 60.0
    lost_timeout_s: float = 2.0
    fusion: str = "max"
    air_drag_cda: float = 0.0
    scenario_params: dict = field(default_factory=dict)
    car_color: Optional[tuple] = None
    car_model: Optional[str] = None
    effects: Optional[Effects] = None
    tracker: str = field(default_factory=lambda: _default_tracker())

    def __post_init__(self) -> None:
        from .scenarios import scenario_names
        from .trackers import check_tracker_name
        check_tracker_name(self.tracker)
        if self.scenario not in scenario_names():
            raise ValueError(f"unknown scenario {self.scenario!r}; allowed: {', '.join(scenario_names())}")
        if self.vision not in VISION_MODES:
            raise ValueError(f"unknown vision mode {self.vision!r}; allowed: {', '.join(VISION_MODES)}")
        if self.duration is not None:
            d = self.duration
            if isinstance(d, bool) or not isinstance(d, (int, float)) or not math.isfinite(d) or d <= 0:
                raise ValueError(f"duration must be a finite number of seconds > 0, got {d!r}")
        for name in ("dt", "control_dt", "vision_dt", "standoff", "start_height",
                     "unstable_tilt_deg", "lost_timeout_s"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) or v <= 0:
                raise ValueError(f"FlightConfig.{name} must be a finite number > 0, got {v!r}")
        for name in ("width", "height", "seed"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or v < (0 if name == "seed" else 16):
                raise ValueError(f"FlightConfig.{name} must be an integer "
                                 f"{'>= 0' if name == 'seed' else '>= 16 px'}, got {v!r}")
        n_sub = self.control_dt / self.dt
        n_ctrl = self.vision_dt / self.control_dt
        for what, n in (("control_dt / dt", n_sub), ("vision_dt / control_dt", n_ctrl)):
            if abs(n - round(n)) > 1e-9 or round(n) < 1:
                raise ValueError(f"{what} must be a whole number >= 1, got {n!r}")
        if self.reference_gains is None:
            object.__setattr__(self, "reference_gains", default_reference_gains(self.vision, self.tracker))
        if not isinstance(self.reference_gains, ReferenceGains):
            raise ValueError("reference_gains must be a ReferenceGains")
        if not isinstance(self.flight_gains, FlightGains):
            raise ValueError("flight_gains must be a FlightGains")
        if self.unstable_tilt_deg >= 90:
            raise ValueError(f"unstable_tilt_deg must be < 90, got {self.unstable_tilt_deg!r}")
        if self.area_ref is not None and not (math.isfinite(self.area_ref) and self.area_ref > 0):
            raise ValueError(f"area_ref must be None or a finite area > 0 px^2, got {self.area_ref!r}")
        v = self.air_drag_cda
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) or v < 0:
            raise ValueError(f"air_drag_cda must be a finite number >= 0 (m^2), got {v!r}")
        if self.fusion not in ("max", "average", "matfly"):
            raise ValueError(f"fusion must be 'max', 'average' or 'matfly', got {self.fusion!r}")
        if not isinstance(self.scenario_params, dict):
            raise ValueError("scenario_params must be a dict of the scenario's parameters")
        if self.car_color is not None:
            from .car_bodies import check_car_color
            object.__setattr__(self, "car_color", check_car_color(self.car_color))
        if self.car_model is not None:
            from .car_bodies import find_car_model
            find_car_model(self.car_model)            # ValueError now, before anything flies
            object.__setattr__(self, "car_model", str(self.car_model))
        if self.effects is not None and not isinstance(self.effects, Effects):
            raise ValueError(f"effects must be None or an Effects, got {type(self.effects).__name__}")

    def with_(self, **changes) -> "FlightConfig":
        return replace(self, **changes)

    @classmethod
    def for_scenario(cls, scenario: str, **changes) -> "FlightConfig":
        """The book's configuration of a scenario (``changes`` override it).

        speed_change: the flight controller without a tilt limit (MAT-Fly's has none:
        ``max_tilt_deg`` 85) and the flight declared "unstable" once the tilt passes 25
        degrees. 25 degrees is the eye-in-hand envelope: the camera looks 15 degrees down,
        a 25 degree nose-down pitch turns its axis 40 degrees down, and the car (about 12
        degrees below the horizon) then lies 28 degrees above the axis, outside the 22.5
        degree half field of view: the vision loop has lost its target, the drone keeps
        tilting after it. And the airframe's drag (C_d A = :data:`SPEED_CHANGE_CDA`): at
        the lap's 37 m/s the drag alone asks for atan(0.5 rho C_d A v^2 / m g) = 40 degrees
        of tilt (14 at the 20 m/s cruise); without drag this drone (thrust-to-weight 4.9)
        follows the speed-up at 19 degrees and the flight ends "ok". Measured (ground
        truth vision): C_d A 0.005 m^2 -> "ok" (the drone falls behind, 74 m), 0.0065 ->
        "unstable" at 30.4 s (the speed-up runs 26-31 s), 0.008 -> "unstable" at 18.7 s.
        The other scenarios use the defaults (15 degree tilt limit, 60 degree "unstable"
        limit, no drag)."""
        base: dict = {}
        if scenario == "speed_change":
            base = dict(flight_gains=FlightGains.default().with_(max_tilt_deg=85.0), unstable_tilt_deg=25.0,
                        air_drag_cda=SPEED_CHANGE_CDA)
        base.update(changes)
        return cls(scenario=scenario, **base)

    def as_dict(self) -> dict:
        d = {f.name: getattr(self, f.name) for f in fields(self)}
        d["reference_gains"] = asdict(self.reference_gains)
        d["flight_gains"] = asdict(self.flight_gains)
        d["effects"] = None if self.effects is None else asdict(self.effects)
        return d


# ----------------------------------------------------------------------------- blocks
#: the block slots of :class:`Blocks`, each named after its interface's kind in matfly_core.blocks
_SLOTS = ("scenario", "renderer", "vision", "reference", "controller", "vehicle")


@dataclass
class Blocks:
    """The replaceable parts of the loop; None = the default for the configuration
    (:func:`default_blocks`). Each one is any object with its interface of
    :mod:`matfly_core.blocks`; camera and mount are the onboard camera (intrinsics) and its
    eye-in-hand mount, shared by the renderer's view and the reference generator."""

    scenario: Optional[ScenarioBlock] = None
    renderer: Optional[RendererBlock] = None
    vision: Optional[VisionBlock] = None
    reference: Optional[ReferenceBlock] = None
    controller: Optional[ControllerBlock] = None
    vehicle: Optional[VehicleBlock] = None
    camera: Optional[Camera] = None
    mount: Optional[CameraMount] = None


def default_blocks(config: FlightConfig, blocks: Blocks | None = None) -> Blocks:
    """Fill every None block of ``blocks`` with the default for ``config``; a given block
    that lacks a method of its interface raises ValueError (:func:`~matfly_core.blocks.check_block`).

    The default vehicle is the quad-rotor the controller believes in (its ``params``, if it
    has them), wrapped in :class:`~matfly_core.drone.DragQuadrotor` when
    ``config.air_drag_cda`` > 0."""
    from .render import Renderer
    from .scenarios import get_scenario
    b = replace(blocks) if blocks is not None else Blocks()
    for slot in _SLOTS:
        if getattr(b, slot) is not None:
            check_block(getattr(b, slot), slot)
    if b.scenario is None:
        params = dict(config.scenario_params)
        params.setdefault("seed", config.seed)
        if config.duration is not None:
            params.setdefault("duration", float(config.duration))
        for name in ("car_color", "car_model"):
            if getattr(config, name) is not None:
                params.setdefault(name, getattr(config, name))
        b.scenario = get_scenario(config.scenario, **params)
    if b.camera is None:
        b.camera = Camera(width=config.width, height=config.height)
    if b.mount is None:
        b.mount = CameraMount()
    if b.renderer is None:
        b.renderer = Renderer()
        if config.effects is not None and config.effects.active:
            b.renderer = EffectsRenderer(b.renderer, config.effects)
    if b.vision is None:
        if config.vision == "ground_truth":
            b.vision = GroundTruthVision()
        else:
            b.vision = SelectorVision(load_cascade_detector(config.detector, config.width, config.height),
                                      fusion=config.fusion, tracker=config.tracker)
    if b.reference is None:
        b.reference = ReferenceGenerator(b.camera, b.mount, config.reference_gains, config.standoff,
                                         config.area_ref, config.vision_dt)
    if b.controller is None:
        b.controller = FlightController(gains=config.flight_gains)
    if b.vehicle is None:
        b.vehicle = Quadrotor(getattr(b.controller, "params", None))
        if config.air_drag_cda > 0:
            b.vehicle = DragQuadrotor(b.vehicle, config.air_drag_cda)
    return b


# ----------------------------------------------------------------------------- the loop
def _ground_z(scenario: Any, x: float, y: float, hint: list) -> float:
    road = getattr(scenario, "road", None)
    if road is None or not hasattr(road, "project"):
        return 0.0
    s_c, _, hint[0] = road.project(x, y, hint[0])
    return float(np.interp(s_c, road.s, road.z))


def fly(config: FlightConfig = FlightConfig(), blocks: Blocks | None = None,
        on_frame: Any = None, progress: bool = False) -> FlightResult:
    """Fly ``config`` with ``blocks`` (defaults filled in); ``on_frame(k, frame, obs,
    truth_box, ref_out)`` is called after every vision frame (e.g. to record video; its time
    is not counted in the blocks' timings). Returns the :class:`FlightResult`."""
    if not isinstance(config, FlightConfig):
        raise ValueError(f"config must be a FlightConfig, got {type(config).__name__}")
    b = default_blocks(config, blocks)
    sc, renderer, vision, refgen = b.scenario, b.renderer, b.vision, b.reference
    ctrl, vehicle, camera, mount = b.controller, b.vehicle, b.camera, b.mount
    duration = float(config.duration if config.duration is not None else sc.duration)
    followed = sc.followed_car
    car_names = list(sc.cars)
    world = sc.world_at(0.0)
    ids = world.object_ids
    target_id = ids[followed]
    car_ids = [ids[n] for n in car_names]
    h, hc, hv = config.dt, config.control_dt, config.vision_dt
    n_sub = int(round(hc / h))
    n_ctrl = int(round(hv / hc))
    n_frames = int(math.floor(duration / hv + 1e-9))
    cos_lim = math.cos(math.radians(config.unstable_tilt_deg))
    lost_frames_max = int(math.floor(config.lost_timeout_s / hv + 1e-9))

    # start: start_height above the car's ground, standoff behind it along -X, level
    P0 = sc.car_pose(followed, 0.0)
    s = [P0[0, 3] - config.standoff, P0[1, 3], P0[2, 3] + config.start_height] + [0.0] * 9
    vision.reset()
    refgen.reset()
    ctrl.reset()
    update, step = ctrl.update, vehicle.step
    hint = [0]

    L: dict[str, list] = {k: [] for k in (
        "t", "drone_state", "car_position", "car_yaw", "cars_position", "reference", "box_estimate",
        "box_truth", "boxes_truth", "detection", "iou", "source", "reason", "flags", "e_u", "e_v",
        "range_m", "target_estimate", "lost", "timings", "visible_fraction", "attitude_ref",
        "saturated")}
    t_fine, s_fine = [], []
    status, message, ended_at = "ok", "flight completed", None
    no_box = 0
    nan4 = (math.nan,) * 4
    wall0 = time.perf_counter()
    for k in range(n_frames + 1):
        t = k * hv
        tm = [0.0] * len(BLOCK_NAMES)
        t0 = time.perf_counter()
        world = sc.world_at(t)
        T_wb = body_pose(s)
        cam = mount.place(camera, T_wb)
        t1 = time.perf_counter()
        frame = renderer.render(world, cam)
        t2 = time.perf_counter()
        tm[0], tm[1] = t1 - t0, t2 - t1
        t_truth = time.perf_counter()
        truth_all = [frame.bbox(i) for i in car_ids]
        truth = truth_all[car_names.index(followed)]
        visible = frame.visible_fraction(target_id) if truth is not None else 0.0
        tm[7] = time.perf_counter() - t_truth
        obs = vision.observe(frame, target_id)
        tm[2], tm[3] = obs.t_detect, obs.t_track
        t3 = time.perf_counter()
        rout: ReferenceOutput = refgen.step(s, obs.box)
        ref: Reference = rout.reference
        tm[4] = time.perf_counter() - t3
        # ---- log this frame (the state the frame was taken in)
        carP = [sc.car_pose(n, t) for n in car_names]
        Pf = carP[car_names.index(followed)]
        L["t"].append(t)
        L["drone_state"].append(list(s))
        L["car_position"].append(Pf[:3, 3].copy())
        L["car_yaw"].append(math.atan2(Pf[1, 0], Pf[0, 0]))
        L["cars_position"].append([P[:3, 3].copy() for P in carP])
        L["reference"].append((ref.x, ref.y, ref.z, ref.yaw, ref.vx, ref.vy))
        L["box_estimate"].append(nan4 if obs.box is None else tuple(float(v) for v in obs.box))
        L["box_truth"].append(nan4 if truth is None else tuple(float(v) for v in truth))
        L["boxes_truth"].append([nan4 if bt is None else tuple(float(v) for v in bt) for bt in truth_all])
        L["detection"].append(nan4 if obs.detection is None else tuple(float(v) for v in obs.detection))
        L["iou"].append(box_iou(obs.box, truth) if (obs.box is not None and truth is not None) else
                        (math.nan if truth is None else 0.0))
        L["source"].append(obs.source)
        L["reason"].append(obs.reason)
        L["flags"].append(",".join(sorted(obs.flags)))
        L["e_u"].append(rout.e_u)
        L["e_v"].append(rout.e_v)
        L["range_m"].append(rout.range_m)
        L["target_estimate"].append(rout.target)
        L["lost"].append(rout.lost)
        L["visible_fraction"].append(visible)
        if on_frame is not None:
            on_frame(k, frame, obs, truth, rout)
        no_box = no_box + 1 if obs.box is None else 0
        if no_box > lost_frames_max:
            status, ended_at = "lost_target", t
            message = f"no target box for {no_box * hv:.2f} s (> {config.lost_timeout_s:g} s) at t = {t:.2f} s"
        if k == n_frames or status != "ok":
            L["timings"].append(tm)
            L["attitude_ref"].append(L["attitude_ref"][-1] if L["attitude_ref"] else (0.0, 0.0))
            L["saturated"].append(False)
            break
        # ---- flight controller and dynamics until the next frame
        t_ctrl = t_dyn = 0.0
        sat = False
        gz = _ground_z(sc, s[0], s[1], hint)
        for c in range(n_ctrl):
            ta = time.perf_counter()
            cmd = update(s, ref, hc)
            tb = time.perf_counter()
            sat = sat or bool(getattr(getattr(ctrl, "last", None), "saturated", False))
            t_fine.append(t + c * hc)
            s_fine.append(s)
            for j in range(n_sub):
                try:
                    s_new = step(s, cmd, h)
                except (ZeroDivisionError, OverflowError, ValueError):
                    s_new = [math.nan] * 12
                if (not math.cos(s_new[6]) * math.cos(s_new[7]) > cos_lim or s_new[2] < gz
                        or (j == n_sub - 1 and not math.isfinite(sum(s_new)))):
                    te = t + c * hc + (j + 1) * h
                    if not math.isfinite(sum(s_new)):
                        why = "the state stopped being finite (diverged)"
                    elif s_new[2] < gz:
                        why = f"hit the ground at {-s_new[5]:.1f} m/s"
                    else:
                        tilt = math.degrees(math.acos(max(-1.0, min(1.0, math.cos(s_new[6]) * math.cos(s_new[7])))))
                        why = f"tilt {tilt:.0f} deg passed the {config.unstable_tilt_deg:g} deg limit"
                    status, ended_at = "unstable", te
                    message = f"{why} at t = {te:.3f} s"
                    if math.isfinite(sum(s_new)):
                        s = s_new
                    break
                s = s_new
            t_dyn += time.perf_counter() - tb
            t_ctrl += tb - ta
            if status != "ok":
                break
        tm[5], tm[6] = t_ctrl, t_dyn
        L["timings"].append(tm)
        last = getattr(ctrl, "last", None)
        L["attitude_ref"].append((last.phi_ref, last.theta_ref) if last is not None else (0.0, 0.0))
        L["saturated"].append(sat)
        if progress and k % 100 == 0:
            print(f"[fly] t = {t:5.1f} s  source {obs.source:8s}  box {obs.box}")
        if status != "ok":
            # one last row with the final state so the log ends where the flight did
            L["t"].append(ended_at)
            L["drone_state"].append(list(s))
            for key in L:
                if key not in ("t", "drone_state") and len(L[key]) < len(L["t"]):
                    L[key].append(L[key][-1])
            break
    wall = time.perf_counter() - wall0
    if ended_at is None:
        ended_at = L["t"][-1]
    log = log_arrays(L, car_names)
    log["t_fine"] = np.asarray(t_fine, float)
    log["drone_state_fine"] = np.asarray(s_fine, float).reshape(-1, 12)
    summary = summarise(config, log, status, message, float(ended_at), wall, followed, car_names)
    return FlightResult(config, log, summary, b)


def write_flight(config: FlightConfig, out: str | os.PathLike, blocks: Blocks | None = None,
                 video: bool = True, replay: bool = True, plot: bool = True,
                 progress: bool = False) -> FlightResult:
    """Fly and write the flight's folder ``out`` (replaced whole at the end): ``log.npz``,
    ``summary.json``, and unless switched off ``onboard.mp4``, ``replay.html``,
    ``trajectory.png``. Bad input raises ValueError before anything is flown or written."""
    out = Path(out)
    if out.exists() and not out.is_dir():
        raise ValueError(f"flight output {str(out)!r} exists and is not a folder")
    b = default_blocks(config, blocks)              # all bad input fails here
    with staged_dir(out) as tmp:
        sink = VideoSink(tmp / "onboard.mp4", 1.0 / config.vision_dt) if video else None
        try:
            res = fly(config, b, on_frame=sink, progress=progress)
        finally:
            if sink is not None:
                sink.close()
        write_files(res, tmp, video_s=sink.elapsed if sink else 0.0, plot=plot, replay=replay)
    return res
