"""The closed loop: camera, vision, reference generator, flight controller, drone, cars.

Multi-rate, as MAT-Fly but without its defects (one frame = 0.05 s of flight, no state
reset between frames)::

    every 0.05 s (20 Hz)  scenario.world_at(t) -> render onboard frame -> vision (box)
                          -> reference generator -> Reference
    every 5 ms (200 Hz)   flight controller (PD + integral backstepping) -> rotor speeds
    every 1 ms (1 kHz)    quad-rotor dynamics, RK4, rotor speeds held

Blocks (:class:`Blocks`), each replaceable by anything with the same small interface:

    scenario    ``world_at(t) -> World``, ``car_pose(name, t)``, ``cars``, ``followed_car``
    renderer    ``render(world, camera) -> Frame`` (``frame.rgb``, ``frame.bbox(id)``)
    vision      ``reset()``, ``observe(frame, target_id) -> Observation``
                (:class:`GroundTruthVision`: the renderer's id image; :class:`SelectorVision`:
                detector + CAMShift via ``track.TargetSelector``)
    reference   ``step(state, box) -> reference.ReferenceOutput``
    controller  ``_update(state_list, Reference, dt) -> rotor speeds`` (control.FlightController)
    vehicle     ``_rk4_full(state_list, inputs, h)``, ``_inputs(*w)`` (drone.Quadrotor)

A flight ends early with ``status`` "unstable" (tilt past ``unstable_tilt_deg``, a
non-finite state, or a ground hit) or "lost_target" (no box for more than
``lost_timeout_s``); ``ended_at_s`` says when. :func:`write_flight` writes the folder
(``log.npz``, ``summary.json``, ``replay.html``, ``onboard.mp4``, ``trajectory.png``),
into a temporary folder beside it that replaces the old one at the end.

Command line: ``python -m matfly_core fly --scenario object_tracking --out runs/fly``.
"""
from __future__ import annotations

import argparse
import json
import math
import os
import time
from dataclasses import asdict, dataclass, field, fields, replace
from pathlib import Path
from typing import Any, Optional, Protocol

import numpy as np

from .camera import Camera, CameraMount
from .control import FlightController, FlightGains, Reference
from .drone import Quadrotor
from .frames import euler_zyx_to_matrix
from .reference import ReferenceGains, ReferenceGenerator, ReferenceOutput
from .io import staged_dir
from .resources import data_file
from .track import iou as box_iou

__all__ = ["FlightConfig", "Blocks", "Observation", "GroundTruthVision", "SelectorVision",
           "FlightResult", "fly", "write_flight", "fly_cli", "register_cli", "default_blocks",
           "DEFAULT_CASCADE", "VISION_MODES", "BLOCK_NAMES", "load_cascade_detector",
           "default_reference_gains", "loop_flight_gains", "DragQuadrotor", "SPEED_CHANGE_CDA"]

#: the small cascade shipped with the library (built by ``assets/build_cascade.py``)
DEFAULT_CASCADE = data_file("cascades/car_400x300.xml")
VISION_MODES = ("ground_truth", "cascade")
#: per-frame timing columns of the log, seconds ("truth": the ground-truth bookkeeping of the
#: log - every car's true box and the followed car's visible share - not part of the loop)
BLOCK_NAMES = ("scene", "render", "detect", "track", "reference", "control", "dynamics", "truth")


# ----------------------------------------------------------------------------- config
def default_reference_gains(vision: str) -> ReferenceGains:
    """The book's reference gains for a vision mode: the same loops, the range read from
    the box height with ground-truth boxes and from the box area with CAMShift windows.

    The tight box's height barely changes when the car is seen obliquely (its width takes
    the car's side in); a CAMShift window's height is the vertical spread of the body's
    colour, which the masked glass and roof make view-dependent, while its area stays
    1.46 +- 0.13 x the true box's (``matfly_core.track``). Measured on the 33 s
    object_tracking flight (stand-off after 3 s, min..max): ground truth 14.6..17.4 m with
    the height cue, 12.9..21.1 m with the area cue; cascade + CAMShift 8.3..17.3 m with
    the height cue, 13.5..16.9 m with the area cue."""
    if vision not in VISION_MODES:
        raise ValueError(f"unknown vision mode {vision!r}; allowed: {', '.join(VISION_MODES)}")
    return ReferenceGains() if vision == "ground_truth" else ReferenceGains(range_cue="area")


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
    detector + CAMShift through the target selector); detector: cascade XML [path]
    (default :data:`DEFAULT_CASCADE`); duration [s] (None: the scenario's, 33 s);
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
    as it is; > 0 wraps the vehicle in :class:`DragQuadrotor`).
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

    def __post_init__(self) -> None:
        from .scenarios import scenario_names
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
            object.__setattr__(self, "reference_gains", default_reference_gains(self.vision))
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
        "unstable" at 30.4 s (the speed-up runs 26-31 s), 0.008 -> "unstable" at 18.7 s. The other scenarios use the defaults (15 degree tilt limit,
        60 degree "unstable" limit, no drag)."""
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
        return d


# ----------------------------------------------------------------------------- vision
@dataclass
class Observation:
    """What the vision block saw in one frame: box (x, y, w, h) px or None; source
    "truth" | "detector" | "tracker" | "none"; reason (people-readable); flags;
    detection: the fused detector box on detector frames; t_detect, t_track [s]."""

    box: Optional[tuple]
    source: str
    reason: str = ""
    flags: frozenset = frozenset()
    detection: Optional[tuple] = None
    t_detect: float = 0.0
    t_track: float = 0.0


class Vision(Protocol):
    def reset(self) -> None: ...

    def observe(self, frame: Any, target_id: int) -> Observation: ...


class GroundTruthVision:
    """Boxes from the renderer's id image: the tight box of the followed car's pixels
    (None when no pixel of it is visible). Control errors without vision errors."""

    name = "ground_truth"

    def reset(self) -> None:
        pass

    def observe(self, frame: Any, target_id: int) -> Observation:
        t0 = time.perf_counter()
        b = frame.bbox(target_id)
        dt = time.perf_counter() - t0
        if b is None:
            return Observation(None, "none", "target not in view", t_track=dt)
        return Observation(tuple(b), "truth", "renderer ids", t_track=dt)


class _TimedDetector:
    def __init__(self, detector: Any) -> None:
        self.detector = detector
        self.elapsed = 0.0
        self.calls = 0

    def detect(self, image: np.ndarray) -> list:
        t0 = time.perf_counter()
        det = self.detector.detect if hasattr(self.detector, "detect") else self.detector
        out = list(det(image))
        self.elapsed += time.perf_counter() - t0
        self.calls += 1
        return out


class SelectorVision:
    """The paper's vision: detector on the first frame and on re-detection, CAMShift
    otherwise (``track.TargetSelector``). ``detector``: anything with ``detect(rgb)``."""

    name = "cascade"

    def __init__(self, detector: Any, fusion: str = "max", criteria: Any = None) -> None:
        from .detect.detector import fuse_boxes
        from .track import SelectorCriteria, TargetSelector
        self.timed = _TimedDetector(detector)
        self.selector = TargetSelector(self.timed, criteria=criteria or SelectorCriteria(),
                                       fuse=lambda boxes: fuse_boxes(boxes, fusion))

    def reset(self) -> None:
        self.selector.reset()

    def observe(self, frame: Any, target_id: int) -> Observation:
        t_det0 = self.timed.elapsed
        t0 = time.perf_counter()
        sel = self.selector.step(frame.rgb)
        total = time.perf_counter() - t0
        t_det = self.timed.elapsed - t_det0
        return Observation(None if sel.box is None else tuple(int(v) for v in sel.box), sel.source,
                           sel.reason, frozenset(sel.flags), sel.detection, t_det, total - t_det)


def load_cascade_detector(path: str | os.PathLike | None, width: int = 400, height: int = 300) -> Any:
    """A ``Cv2CascadeDetector`` on the cascade XML ``path`` (default: the shipped one).
    ValueError when the file is missing or is not an OpenCV cascade."""
    from .detect.detector import Cv2CascadeDetector
    from .detect.opencv_xml import load_cascade
    p = Path(path) if path is not None else DEFAULT_CASCADE
    if not p.is_file():
        hint = " (build it: python assets/build_cascade.py)" if path is None else ""
        raise ValueError(f"detector file {str(p)!r} does not exist{hint}")
    try:
        load_cascade(p)                       # our parser: a clear error for non-cascades
    except Exception as exc:                  # noqa: BLE001 - any parse failure is bad input
        raise ValueError(f"detector file {str(p)!r} is not an OpenCV cascade XML: {exc}") from None
    min_side = max(8, int(round(min(width, height) * 0.04)))
    # min_neighbors 16: the shipped 5-stage cascade fires on the car at many neighbouring
    # windows, on clutter at a few. Measured on 88 flight-like views of the lane change
    # (10-18 m behind, 4-5 m up, 400 x 300): misses / false boxes / max-fused IoU >= 0.3
    # = 0 / 37 / 72 % with 3 neighbours, 0 / 5 / 94 % with 12, 0 / 4 / 95 % with 16,
    # 2 / 3 / 97 % with 24.
    return Cv2CascadeDetector(p, scale_factor=1.1, min_neighbors=16, min_size=(min_side, min_side))


# ----------------------------------------------------------------------------- blocks
#: drag area of the 0.65 kg airframe in the speed_change configuration [m^2] (a small quad
#: seen edge-on: about 0.02 m^2 of frontal area, C_d ~ 0.3)
SPEED_CHANGE_CDA = 0.0065


class DragQuadrotor:
    """A vehicle block: the quad-rotor with quadratic air drag ``F = -1/2 rho C_d A |v| v``.

    The drag is applied after each RK4 step of the wrapped model as an implicit (always
    stable) velocity update ``v <- v / (1 + k |v| h)``, k = rho C_d A / (2 m): first-order
    operator splitting, exact enough at the 1 kHz step. cda [m^2]; rho [kg/m^3]."""

    def __init__(self, quad: Quadrotor, cda: float, rho: float = 1.2) -> None:
        if not (math.isfinite(cda) and cda >= 0 and math.isfinite(rho) and rho > 0):
            raise ValueError(f"cda must be >= 0 m^2 and rho > 0 kg/m^3, got {cda!r}, {rho!r}")
        self.quad, self.params = quad, quad.params
        self.k = 0.5 * rho * cda / quad.params.m

    def _inputs(self, *w):
        return self.quad._inputs(*w)

    def _rk4_full(self, s, inputs, h):
        n = self.quad._rk4_full(s, inputs, h)
        vx, vy, vz = n[3], n[4], n[5]
        f = 1.0 / (1.0 + self.k * math.sqrt(vx * vx + vy * vy + vz * vz) * h)
        n = list(n)
        n[3], n[4], n[5] = vx * f, vy * f, vz * f
        return n


@dataclass
class Blocks:
    """The replaceable parts of the loop (see the module doc). None = the default."""

    scenario: Any = None
    renderer: Any = None
    vision: Any = None
    reference: Any = None
    controller: Any = None
    vehicle: Any = None
    camera: Optional[Camera] = None
    mount: Optional[CameraMount] = None


def default_blocks(config: FlightConfig, blocks: Blocks | None = None) -> Blocks:
    """Fill every None block of ``blocks`` with the default for ``config``."""
    from .render import Renderer
    from .scenarios import get_scenario
    b = replace(blocks) if blocks is not None else Blocks()
    if b.scenario is None:
        params = dict(config.scenario_params)
        params.setdefault("seed", config.seed)
        if config.duration is not None:
            params.setdefault("duration", float(config.duration))
        b.scenario = get_scenario(config.scenario, **params)
    if b.camera is None:
        b.camera = Camera(width=config.width, height=config.height)
    if b.mount is None:
        b.mount = CameraMount()
    if b.renderer is None:
        b.renderer = Renderer()
    if b.vision is None:
        if config.vision == "ground_truth":
            b.vision = GroundTruthVision()
        else:
            b.vision = SelectorVision(load_cascade_detector(config.detector, config.width, config.height),
                                      fusion=config.fusion)
    if b.reference is None:
        b.reference = ReferenceGenerator(b.camera, b.mount, config.reference_gains, config.standoff,
                                         config.area_ref, config.vision_dt)
    if b.controller is None:
        b.controller = FlightController(gains=config.flight_gains)
    if b.vehicle is None:
        b.vehicle = Quadrotor(b.controller.params)
        if config.air_drag_cda > 0:
            b.vehicle = DragQuadrotor(b.vehicle, config.air_drag_cda)
    return b


# ----------------------------------------------------------------------------- result
@dataclass
class FlightResult:
    """A flight: ``log`` (name -> array, one row per vision frame unless named *_fine),
    ``summary`` (the figures of summary.json), the config and the blocks used."""

    config: FlightConfig
    log: dict
    summary: dict
    blocks: Blocks
    frames: list = field(default_factory=list)

    @property
    def status(self) -> str:
        return self.summary["status"]


def _pose(s) -> np.ndarray:
    T = np.eye(4)
    T[:3, :3] = euler_zyx_to_matrix(s[6], s[7], s[8])
    T[:3, 3] = s[0:3]
    return T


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
    ctrl, quad, camera, mount = b.controller, b.vehicle, b.camera, b.mount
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
    if hasattr(refgen, "reset"):
        refgen.reset()
    if hasattr(ctrl, "reset"):
        ctrl.reset()
    rk4 = quad._rk4_full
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
        T_wb = _pose(s)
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
            cmd = ctrl._update(s, ref, hc)
            inputs = quad._inputs(*cmd)
            tb = time.perf_counter()
            sat = sat or bool(getattr(ctrl.last, "saturated", False))
            t_fine.append(t + c * hc)
            s_fine.append(s)
            for j in range(n_sub):
                try:
                    s_new = rk4(s, inputs, h)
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
        last = ctrl.last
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
    log = _arrays(L, car_names)
    log["t_fine"] = np.asarray(t_fine, float)
    log["drone_state_fine"] = np.asarray(s_fine, float).reshape(-1, 12)
    summary = _summary(config, log, status, message, float(ended_at), wall, followed, car_names)
    return FlightResult(config, log, summary, b)


def _arrays(L: dict, car_names: list) -> dict:
    out = {}
    for key, v in L.items():
        if key in ("source", "reason", "flags"):
            out[key] = np.asarray(v, dtype=str)
        elif key == "lost" or key == "saturated":
            out[key] = np.asarray(v, dtype=bool)
        else:
            out[key] = np.asarray(v, dtype=float)
    out["car_names"] = np.asarray(car_names, dtype=str)
    out["timing_names"] = np.asarray(BLOCK_NAMES, dtype=str)
    return out


def _stat(a: np.ndarray) -> dict:
    a = a[np.isfinite(a)]
    if a.size == 0:
        return {"mean": None, "median": None, "min": None}
    return {"mean": float(a.mean()), "median": float(np.median(a)), "min": float(a.min())}


def _summary(config: FlightConfig, log: dict, status: str, message: str, ended_at: float,
             wall: float, followed: str, car_names: list) -> dict:
    t = log["t"]
    S = log["drone_state"]
    car = log["car_position"]
    est, truth = log["box_estimate"], log["box_truth"]
    has_est = np.isfinite(est[:, 0])
    has_truth = np.isfinite(truth[:, 0])
    iou = log["iou"]
    dist = np.hypot(car[:, 0] - S[:, 0], car[:, 1] - S[:, 1])
    after = t >= 3.0
    err = dist[after] - config.standoff
    src = log["source"]
    n = len(t)
    tm = log["timings"]
    # which car the estimated box sits on (best IoU with each car's true box)
    on_car = []
    for k in range(n):
        if not has_est[k]:
            on_car.append("none")
            continue
        scores = [box_iou(est[k], bt) if np.isfinite(bt[0]) else 0.0 for bt in log["boxes_truth"][k]]
        j = int(np.argmax(scores))
        on_car.append(car_names[j] if scores[j] > 0 else "none")
    tail = on_car[-max(1, n // 10):]
    ended_on = max(set(tail), key=tail.count)
    redetect = [(float(t[k]), str(log["reason"][k])) for k in range(1, n) if src[k] == "detector"]
    sim_s = float(ended_at)
    return {
        "status": status,
        "message": message,
        "ended_at_s": sim_s,
        "scenario": config.scenario,
        "vision": config.vision,
        "followed_car": followed,
        "sim_s": sim_s,
        "wall_s": wall,
        "realtime_factor": sim_s / wall if wall > 0 else None,
        "frames": int(n),
        "image_size": [config.width, config.height],
        "tracked_fraction": float(has_est.mean()) if n else 0.0,
        "iou_ok_fraction": float(np.mean(iou[has_truth] >= 0.3)) if has_truth.any() else None,
        "iou": _stat(iou[has_truth]),
        "truth_visible_fraction": float(has_truth.mean()) if n else 0.0,
        "standoff_m": config.standoff,
        "standoff_rms_m": float(np.sqrt(np.mean(err ** 2))) if err.size else None,
        "standoff_max_abs_err_m": float(np.max(np.abs(err))) if err.size else None,
        "standoff_within_3m_fraction": float(np.mean(np.abs(err) <= 3.0)) if err.size else None,
        "standoff_range_m": [float(dist[after].min()), float(dist[after].max())] if err.size else None,
        "max_tilt_deg": float(np.degrees(np.max(np.arccos(np.clip(np.cos(S[:, 6]) * np.cos(S[:, 7]), -1, 1))))),
        "altitude_range_m": [float(S[:, 2].min()), float(S[:, 2].max())],
        "selector": {"detector": int(np.sum(src == "detector")), "tracker": int(np.sum(src == "tracker")),
                     "truth": int(np.sum(src == "truth")), "none": int(np.sum(src == "none"))},
        "redetections": redetect[:50],
        "on_car_fraction": {c: float(np.mean(np.asarray(on_car) == c)) for c in car_names + ["none"]},
        "ended_on_car": ended_on,
        "timings_s": {name: float(tm[:, i].sum()) for i, name in enumerate(BLOCK_NAMES)},
        "timings_ms_per_frame": {name: float(1000 * tm[:, i].mean()) for i, name in enumerate(BLOCK_NAMES)},
        "config": config.as_dict(),
    }


# ----------------------------------------------------------------------------- outputs
def _json_default(o):
    if isinstance(o, (np.floating, np.integer)):
        return o.item()
    if isinstance(o, np.ndarray):
        return o.tolist()
    if isinstance(o, (Path, frozenset, set, tuple)):
        return list(o) if not isinstance(o, Path) else str(o)
    return str(o)


def draw_overlay(rgb: np.ndarray, obs: Observation, truth: Optional[tuple], t: float) -> np.ndarray:
    """The onboard frame with the true box (green), the estimate (orange: tracker,
    magenta: detector), the distance vector from the image centre to the box centre
    (cyan) and the time and source as text."""
    import cv2
    img = np.ascontiguousarray(rgb.copy())
    H, W = img.shape[:2]
    if truth is not None:
        x, y, w, hh = (int(v) for v in truth)
        cv2.rectangle(img, (x, y), (x + w - 1, y + hh - 1), (40, 220, 40), 1)
    c = (W // 2, H // 2)
    cv2.drawMarker(img, c, (255, 255, 255), cv2.MARKER_CROSS, 10, 1)
    if obs.box is not None:
        x, y, w, hh = (int(v) for v in obs.box)
        col = (255, 60, 255) if obs.source == "detector" else (255, 150, 0)
        cv2.rectangle(img, (x, y), (x + w - 1, y + hh - 1), col, 2)
        bc = (int(round(x + w / 2)), int(round(y + hh / 2)))
        cv2.arrowedLine(img, c, bc, (0, 230, 255), 1, tipLength=0.15)
    cv2.putText(img, f"t={t:5.2f}s {obs.source}", (4, 14), cv2.FONT_HERSHEY_SIMPLEX, 0.4,
                (255, 255, 255), 1, cv2.LINE_AA)
    return img


class _VideoSink:
    """Writes overlay frames to an H.264 (yuv420p) MP4 as they come."""

    def __init__(self, path: Path, fps: float) -> None:
        import imageio.v2 as imageio
        self.path, self.dt = path, 1.0 / fps
        self.writer = imageio.get_writer(path, fps=fps, codec="libx264", pixelformat="yuv420p",
                                         macro_block_size=2, quality=7, ffmpeg_log_level="error")
        self.elapsed = 0.0

    def __call__(self, k, frame, obs, truth, rout) -> None:
        t0 = time.perf_counter()
        self.writer.append_data(draw_overlay(frame.rgb, obs, truth, k * self.dt))
        self.elapsed += time.perf_counter() - t0

    def close(self) -> None:
        self.writer.close()


def plot_trajectory(result: FlightResult, path: Path) -> Path:
    """The paper's Fig. 12: car and drone paths seen from above, plus the stand-off
    distance and the altitude over time (matplotlib, Agg)."""
    import matplotlib
    matplotlib.use("Agg", force=False)
    from matplotlib.figure import Figure
    log, cfg = result.log, result.config
    t, S, car = log["t"], log["drone_state"], log["car_position"]
    R = log["reference"]
    fig = Figure(figsize=(9, 7.5), dpi=100)
    ax1, ax2, ax3 = fig.add_subplot(3, 1, 1), fig.add_subplot(3, 1, 2), fig.add_subplot(3, 1, 3)
    names = [str(n) for n in log["car_names"]]
    for j, n in enumerate(names):
        P = log["cars_position"][:, j]
        ax1.plot(P[:, 0], P[:, 1], color="tab:blue" if n == result.summary["followed_car"] else "tab:olive",
                 lw=2, label=f"car {n!r}")
    ax1.plot(R[:, 0], R[:, 1], "--", color="tab:orange", lw=1, label="reference (x_r, y_r)")
    ax1.plot(S[:, 0], S[:, 1], color="tab:red", lw=1.5, label="drone")
    ax1.set_xlabel("X (m)")
    ax1.set_ylabel("Y (m)")
    ax1.set_title(f"{cfg.scenario}, {cfg.vision} vision: {result.summary['status']}")
    ax1.legend(fontsize=7, loc="best")
    dist = np.hypot(car[:, 0] - S[:, 0], car[:, 1] - S[:, 1])
    ax2.axhspan(cfg.standoff - 3, cfg.standoff + 3, color="0.9")
    ax2.plot(t, dist, color="tab:red")
    ax2.axhline(cfg.standoff, color="k", lw=0.8)
    ax2.set_ylabel("stand-off (m)")
    ax3.plot(t, S[:, 2], color="tab:red", label="drone z")
    ax3.plot(t, R[:, 2], "--", color="tab:orange", label="z_r")
    ax3.plot(t, car[:, 2], color="tab:blue", label="car z")
    ax3.set_ylabel("height (m)")
    ax3.set_xlabel("t (s)")
    ax3.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path)
    return path


def save_replay(result: FlightResult, path: Path, rate: float = 10.0) -> Path:
    """MeshCat static replay: the world, the drone with its camera frustum, the cars,
    the car and drone paths, all animated at ``rate`` Hz."""
    from .viewer import Viewer
    log, b = result.log, result.blocks
    sc = b.scenario
    t = log["t"]
    t_end = float(t[-1])
    times = np.arange(0.0, t_end + 1e-9, 1.0 / rate)
    if len(times) < 2:
        times = np.array([0.0, max(t_end, 0.05)])
    world = sc.world_at(0.0)
    v = Viewer(live=False)
    v.show_world(world)
    S = log["drone_state"]
    Sd = np.column_stack([np.interp(times, t, S[:, i]) for i in range(12)])
    poses = np.stack([_pose(row) for row in Sd])
    v.add_drone(pose=poses[0])
    v.add_frustum(b.mount.place(b.camera, poses[0]), attach_to="drone", length=6.0)
    for j, n in enumerate(log["car_names"]):
        P = log["cars_position"][:, j] + np.array([0, 0, 0.15])
        v.add_path(f"path_{n}", P, color=(40, 90, 230) if n == result.summary["followed_car"] else (200, 180, 20))
    v.add_path("path_drone", S[:, 0:3], color=(230, 40, 40))
    anim = {"drone": poses}
    for n in log["car_names"]:
        anim[str(n)] = np.stack([sc.car_pose(str(n), float(tt)) for tt in times])
    v.animate(times, anim, fps=rate, repetitions=100)
    p0 = S[0, 0:3]
    v.set_view(p0 + np.array([-12.0, -14.0, 9.0]), p0 + np.array([12.0, 0.0, 0.0]))
    v.save_html(path, title=f"matfly flight: {result.config.scenario} ({result.config.vision})")
    return path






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
        sink = _VideoSink(tmp / "onboard.mp4", 1.0 / config.vision_dt) if video else None
        try:
            res = fly(config, b, on_frame=sink, progress=progress)
        finally:
            if sink is not None:
                sink.close()
        t0 = time.perf_counter()
        np.savez_compressed(tmp / "log.npz", **res.log)
        if plot:
            plot_trajectory(res, tmp / "trajectory.png")
        if replay:
            save_replay(res, tmp / "replay.html")
        res.summary["output_s"] = {"video": sink.elapsed if sink else 0.0,
                                   "files": time.perf_counter() - t0}
        res.summary["files"] = sorted(p.name for p in tmp.iterdir()) + ["summary.json"]
        (tmp / "summary.json").write_text(json.dumps(res.summary, indent=2, default=_json_default) + "\n",
                                          encoding="utf-8")
    return res


# ----------------------------------------------------------------------------- CLI
def _add_args(p: argparse.ArgumentParser) -> None:
    from .scenarios import scenario_names
    p.add_argument("--scenario", default="object_tracking", help=f"one of {', '.join(scenario_names())}")
    p.add_argument("--vision", default="ground_truth", help="cascade | ground_truth (default)")
    p.add_argument("--detector", default=None,
                   help=f"cascade XML for --vision cascade (default: the shipped {DEFAULT_CASCADE.name})")
    p.add_argument("--duration", type=float, default=None, help="seconds (default: the scenario's, 33)")
    p.add_argument("--seed", type=int, default=0, help="world clutter seed (0)")
    p.add_argument("--width", type=int, default=400, help="onboard image width, px (400)")
    p.add_argument("--height", type=int, default=300, help="onboard image height, px (300)")
    p.add_argument("--gains", default="default", help="reference generator gains: default | paper")
    p.add_argument("--offset", default=None, help="two_cars: second car offset name (ahead, side, same, ahead_left)")
    p.add_argument("--out", default=None, help="output folder (default runs/fly/<scenario>)")
    p.add_argument("--no-video", action="store_true", help="skip onboard.mp4")
    p.add_argument("--no-replay", action="store_true", help="skip replay.html")
    p.add_argument("--quiet", action="store_true")


def config_from_args(args: argparse.Namespace) -> FlightConfig:
    if args.gains not in ("default", "paper"):
        raise ValueError(f"--gains must be 'default' or 'paper', got {args.gains!r}")
    gains = None if args.gains == "default" else ReferenceGains.paper()
    if args.detector is not None and args.vision != "cascade":
        raise ValueError(f"--detector is used by --vision cascade only, got --vision {args.vision}")
    sp = {}
    if args.offset is not None:
        if args.scenario != "two_cars":
            raise ValueError("--offset is a two_cars option")
        sp["offset"] = args.offset
    return FlightConfig.for_scenario(args.scenario, vision=args.vision, detector=args.detector,
                                     duration=args.duration, seed=args.seed, width=args.width,
                                     height=args.height, reference_gains=gains, scenario_params=sp)


def _cmd(args: argparse.Namespace) -> int:
    cfg = config_from_args(args)
    out = args.out or f"runs/fly/{cfg.scenario}"
    res = write_flight(cfg, out, video=not args.no_video, replay=not args.no_replay,
                       progress=not args.quiet)
    s = res.summary
    keys = ("status", "message", "ended_at_s", "sim_s", "wall_s", "tracked_fraction", "iou_ok_fraction",
            "standoff_rms_m", "standoff_range_m", "ended_on_car")
    print(json.dumps({k: s.get(k) for k in keys}, default=_json_default))
    print(f"wrote {out}/")
    return 0


def fly_cli(argv: list[str]) -> dict:
    """Run the ``fly`` command with ``argv`` (e.g. ``["--vision", "cascade", "--out",
    "runs/demo"]``) and return its summary (what ``make demo`` calls)."""
    p = argparse.ArgumentParser(prog="matfly fly")
    _add_args(p)
    args = p.parse_args(argv)
    cfg = config_from_args(args)
    out = args.out or f"runs/fly/{cfg.scenario}"
    res = write_flight(cfg, out, video=not args.no_video, replay=not args.no_replay,
                       progress=not args.quiet)
    return res.summary


def register_cli(sub) -> None:
    """Add the ``fly`` sub-command."""
    p = sub.add_parser("fly", help="the closed loop: fly a scenario, write log, summary, video, replay",
                       description=__doc__.split("\n\n")[0])
    _add_args(p)
    p.set_defaults(func=_cmd)
