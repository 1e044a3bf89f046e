"""The closed loop: scenario, camera, vision, reference generator, flight controller, vehicle.

Multi-rate, as MAT-Fly but without its defects (one frame = 0.05 s of flight, no state
reset between frames)::

    every 0.05 s (20 Hz)  scenario.world_at(t) -> renderer.render -> vision.observe (box)
                          -> reference.step -> Reference
    every 5 ms (200 Hz)   controller.update (PD + integral backstepping) -> rotor speeds
    every 1 ms (1 kHz)    vehicle.step (quad-rotor dynamics, RK4), rotor speeds held

:func:`fly` is that loop, one named step a line; the controller and the vehicle are advanced
by the stepping core (:class:`matfly_core.vehicle.stepping.Stepper`, the same as chapter 07's
``simulate``). Each frame is one :class:`~matfly_core.loop.flight_log.FrameRecord` (image,
boxes, state, reference): the log (:class:`~matfly_core.loop.flight_log.LoopLog`) is built
from the records, and every sink given to ``fly`` gets them as they come (the onboard video
and the recordings: :class:`matfly_core.loop.recordings.RecordingSink`).

The loop talks to its blocks only through the interfaces of :mod:`matfly_core.blocks`
(scenario, renderer, vision, reference, controller, vehicle); :class:`Blocks` holds them and
:func:`default_blocks` fills in the book's: :class:`~matfly_core.scenario.scenarios.Scenario`,
:class:`~matfly_core.rendering.render.Renderer`, :mod:`matfly_core.vision`,
:class:`~matfly_core.flight_control.reference.ReferenceGenerator`, :class:`~matfly_core.flight_control.controller.FlightController`,
:class:`~matfly_core.vehicle.drone.Quadrotor` (or :class:`~matfly_core.vehicle.drone.DragQuadrotor`).

A flight ends early with ``status`` (:class:`~matfly_core.vehicle.stepping.RunStatus`) "unstable"
(tilt past ``unstable_tilt_deg``, a non-finite state, or a ground hit: the stepper) or
"lost_target" (no box for more than ``lost_timeout_s``: :func:`frame_end`); ``ended_at_s``
says when. :func:`write_flight` flies and writes the
folder (:mod:`matfly_core.loop.flight_outputs`: ``log.npz``, ``summary.json``, ``replay.html``,
``onboard.mp4``, ``trajectory.png``, and the recordings of ``FlightConfig.record``) into a
temporary folder beside it that replaces the old one at the end. Command line: :mod:`matfly_core.loop.flight_cli` (``python -m matfly_core fly``).
"""
from __future__ import annotations

import math
import os
import time
from contextlib import contextmanager, nullcontext
from dataclasses import asdict, dataclass, field, fields, replace
from pathlib import Path
from typing import Any, Callable, Iterator, Optional, Sequence

from ..blocks import (ControllerBlock, ReferenceBlock, ReferenceOutput, RendererBlock, ScenarioBlock, VehicleBlock,
                     VisionBlock, check_block)
from ..rendering.camera import Camera, CameraMount
from ..common.checks import check_number
from ..common.process_clock import seconds_since_process_start
from ..flight_control.controller import FlightController, FlightGains
from ..vehicle.drone import DragQuadrotor, Quadrotor, body_pose
from .flight_log import BLOCK_NAMES, FrameRecord, LogBuilder
from .flight_outputs import FlightResult, summarise, write_files
from ..common.io import replace_dir, staged_dir, write_marker
from ..flight_control.reference import ReferenceGains, ReferenceGenerator
from ..rendering.effects import Effects, EffectsRenderer
from ..vehicle.stepping import RunEnd, RunStatus, Stepper, whole_steps
from ..vision import VISION_MODES, GroundTruthVision, SelectorVision, load_cascade_detector

__all__ = ["FlightConfig", "Blocks", "default_blocks", "fly", "FlightRun", "write_flight", "FlightResult",
           "default_reference_gains", "loop_flight_gains", "start_state", "frame_end", "finish",
           "SPEED_CHANGE_CDA"]

#: drag area of the 0.65 kg airframe in the speed_change configuration [m^2] (a small quad
#: seen edge-on: about 0.02 m^2 of frontal area, C_d ~ 0.3)
SPEED_CHANGE_CDA = 0.0065


# ----------------------------------------------------------------------------- config
def _default_tracker() -> str:
    from ..vision.trackers import DEFAULT_TRACKER
    return DEFAULT_TRACKER


def default_reference_gains(vision: str, tracker: Optional[str] = None) -> ReferenceGains:
    """The book's reference gains for a vision mode and tracker (None: the flights' default,
    :data:`matfly_core.vision.trackers.DEFAULT_TRACKER`): the same loops, the range read from
    the box height with ground-truth boxes and with the trackers whose box is as tight as the
    detector's, from the box area with CAMShift windows, from the box's bottom edge on the
    road with ``window`` and ``window_k2`` (the tracker's ``range_cue``, :class:`matfly_core.vision.trackers.TrackerSpec`).

    The tight box's height barely changes when the car is seen obliquely (its width takes
    the car's side in); a CAMShift window's height is the vertical spread of the body's
    colour, which the masked glass and roof make view-dependent, while its area stays
    1.46 +- 0.13 x the true box's (``matfly_core.vision.track``). Measured on the 33 s
    object_tracking flight (stand-off after 3 s, min..max): ground truth 14.6..17.4 m with
    the height cue, 12.9..21.1 m with the area cue; cascade + CAMShift 8.3..17.3 m with
    the height cue, 13.5..16.9 m with the area cue."""
    if vision not in VISION_MODES:
        raise ValueError(f"unknown vision mode {vision!r}; allowed: {', '.join(VISION_MODES)}")
    if vision == "ground_truth":
        return ReferenceGains()
    from ..vision.trackers import DEFAULT_TRACKER, tracker_spec
    return ReferenceGains(range_cue=tracker_spec(tracker or DEFAULT_TRACKER).range_cue)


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
    "lost_target" [s];
    air_drag_cda: drag area C_d A of the airframe [m^2] (0: no air drag, the drone model
    as it is; > 0 wraps the vehicle in :class:`~matfly_core.vehicle.drone.DragQuadrotor`);
    car_color: the followed car's body colour, RGB 0-255 (None: the scenario's);
    car_model: a glTF/OBJ file drawn as the followed car, scaled to the sedan's length
    (None: the sedan; a bare file name may name a model shipped in ``data/models``);
    effects: the onboard camera's :class:`~matfly_core.rendering.effects.Effects` (fresh noise
    every frame), None for clean frames; record: the recordings :func:`write_flight` writes
    beside the log, a tuple of :data:`matfly_core.loop.recordings.FORMATS` ("rerun", "rosbag").
    tracker: the cascade vision's tracker by name
    (:func:`matfly_core.vision.trackers.tracker_names`; default
    :data:`matfly_core.vision.trackers.DEFAULT_TRACKER`, "camshift" is the paper's).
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
    air_drag_cda: float = 0.0
    scenario_params: dict = field(default_factory=dict)
    car_color: Optional[tuple] = None
    car_model: Optional[str] = None
    effects: Optional[Effects] = None
    record: tuple = ()
    tracker: str = field(default_factory=lambda: _default_tracker())

    def __post_init__(self) -> None:
        from ..scenario.scenarios import scenario_names
        from ..vision.trackers import check_tracker_name
        check_tracker_name(self.tracker)
        if self.scenario not in scenario_names():
            raise ValueError(f"unknown scenario {self.scenario!r}; allowed: {', '.join(scenario_names())}")
        if self.vision not in VISION_MODES:
            raise ValueError(f"unknown vision mode {self.vision!r}; allowed: {', '.join(VISION_MODES)}")
        if self.duration is not None:
            check_number("FlightConfig.duration (s)", self.duration, 0.0, lo_open=True)
        for name in ("dt", "control_dt", "vision_dt", "standoff", "start_height", "lost_timeout_s"):
            check_number(f"FlightConfig.{name}", getattr(self, name), 0.0, lo_open=True)
        check_number("FlightConfig.unstable_tilt_deg", self.unstable_tilt_deg, 0.0, 90.0, lo_open=True, hi_open=True)
        check_number("FlightConfig.width (px)", self.width, 16, integer=True)
        check_number("FlightConfig.height (px)", self.height, 16, integer=True)
        check_number("FlightConfig.seed", self.seed, 0, integer=True)
        whole_steps(self.control_dt, self.dt, "control_dt / dt")
        whole_steps(self.vision_dt, self.control_dt, "vision_dt / control_dt")
        if self.reference_gains is None:
            object.__setattr__(self, "reference_gains", default_reference_gains(self.vision, self.tracker))
        if not isinstance(self.reference_gains, ReferenceGains):
            raise ValueError("reference_gains must be a ReferenceGains")
        if not isinstance(self.flight_gains, FlightGains):
            raise ValueError("flight_gains must be a FlightGains")
        if self.area_ref is not None:
            check_number("FlightConfig.area_ref (px^2; or None)", self.area_ref, 0.0, lo_open=True)
        check_number("FlightConfig.air_drag_cda (m^2)", self.air_drag_cda, 0.0)
        if not isinstance(self.scenario_params, dict):
            raise ValueError("scenario_params must be a dict of the scenario's parameters")
        if self.car_color is not None:
            from ..scenario.car_bodies import check_car_color
            object.__setattr__(self, "car_color", check_car_color(self.car_color))
        if self.car_model is not None:
            from ..scenario.car_bodies import find_car_model
            find_car_model(self.car_model)            # ValueError now, before anything flies
            object.__setattr__(self, "car_model", str(self.car_model))
        if self.effects is not None and not isinstance(self.effects, Effects):
            raise ValueError(f"effects must be None or an Effects, got {type(self.effects).__name__}")
        from .recordings import check_formats
        object.__setattr__(self, "record", check_formats(self.record))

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
        if not self.record:
            del d["record"]         # a flight without recordings: the dict (and run ids) as before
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

    The default controller and vehicle fly the default airframe
    (:class:`~matfly_core.vehicle.drone.QuadParams`), the vehicle wrapped in
    :class:`~matfly_core.vehicle.drone.DragQuadrotor` when ``config.air_drag_cda`` > 0; give both
    for another airframe."""
    from ..rendering.render import Renderer
    from ..scenario.scenarios import get_scenario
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
            b.vision = SelectorVision(load_cascade_detector(config.detector), tracker=config.tracker)
    if b.reference is None:
        b.reference = ReferenceGenerator(b.camera, b.mount, config.reference_gains, config.standoff,
                                         config.area_ref, config.vision_dt)
    if b.controller is None:
        b.controller = FlightController(gains=config.flight_gains)
    if b.vehicle is None:
        b.vehicle = Quadrotor()
        if config.air_drag_cda > 0:
            b.vehicle = DragQuadrotor(b.vehicle, config.air_drag_cda)
    return b


# ----------------------------------------------------------------------------- the loop
def fly(config: FlightConfig = FlightConfig(), blocks: Blocks | None = None,
        sinks: Sequence[Callable[[FrameRecord], Any]] = (), progress: bool = False) -> FlightResult:
    """Fly ``config`` with ``blocks`` (defaults filled in): the paper's loop, frame by frame.

    ``sinks``: callables given each frame's :class:`~matfly_core.loop.flight_log.FrameRecord`
    (the image, the boxes, the state, the reference) as it is made, e.g. the onboard video
    (their time is not counted in the blocks' timings). Returns the :class:`FlightResult`.
    The frames are stepped by :class:`FlightRun` (the Gymnasium environment steps the same)."""
    run = FlightRun(config, blocks, sinks)
    while run.end is None:
        obs = run.observe()
        run.advance(run.reference())
        if progress and run.stepped and run.k_last % 100 == 0:
            print(f"[fly] t = {run.t_last:5.1f} s  source {obs.source:8s}  box {obs.box}")
    return run.result()


@dataclass
class _Seen:
    """What :meth:`FlightRun.observe` saw in a frame, until :meth:`FlightRun.advance` records it."""

    k: int
    t: float
    timings: dict
    frame: Any
    observation: Any
    truth_boxes: list
    visible: float
    camera: Any
    end: Optional[RunEnd]


class FlightRun:
    """One flight stepped a camera frame at a time: :func:`fly` is a loop over it, and
    the Gymnasium environment (:mod:`matfly_core.envs`) steps the same object.

    Per frame (20 Hz), in this order:

    * :meth:`observe` - the scene at ``t = k vision_dt``, the onboard camera placed on the
      drone, the render, the cars' true boxes, ``vision.observe``: the
      :class:`~matfly_core.blocks.Observation`; ``pending_end`` says whether the flight
      ends at this frame (no box for longer than ``lost_timeout_s``, or the last frame);
    * :meth:`reference` - the book's reference block on the state and the box (optional:
      another policy may choose the command);
    * :meth:`advance` - the frame recorded (the log, the sinks), then, unless it ends
      here, the controller and the vehicle for one frame (``n_control`` control steps of
      ``dt`` vehicle steps) towards the command; the end of the run if it ended.

    ``occlusion`` False: the log's ``visible_fraction`` is not measured (NaN; it counts the
    followed car's pixels as if drawn alone, from its spans of the frame), the rest is the same.
    ``state`` is the drone's 12 floats; ``end`` the :class:`~matfly_core.vehicle.stepping.RunEnd`
    once the flight ended (None before); :meth:`result` gives the :class:`FlightResult`.
    """

    def __init__(self, config: FlightConfig, blocks: Blocks | None = None,
                 sinks: Sequence[Callable[[FrameRecord], Any]] = (), occlusion: bool = True) -> None:
        if not isinstance(config, FlightConfig):
            raise ValueError(f"config must be a FlightConfig, got {type(config).__name__}")
        self.config = config
        self.blocks = b = default_blocks(config, blocks)
        self.clock = _Clock.of(config, b.scenario)
        self.cars = _Cars.of(b.scenario)
        self.stepper = Stepper(b.controller, b.vehicle, config.dt, config.control_dt, config.unstable_tilt_deg)
        for slot in _SLOTS:
            getattr(b, slot).reset()
        self.state: list = start_state(config, b.scenario)
        self.log = LogBuilder(self.cars.names, self.cars.followed)
        self.sinks = list(sinks)
        self.occlusion = bool(occlusion)
        self.no_box = 0
        self.end: Optional[RunEnd] = None
        self.command: Optional[tuple] = None      # the last rotor command [rad/s]
        self.last_advance: Optional[Any] = None   # the stepper's Advance of the last frame
        self.stepped = False                      # the last advance moved the drone
        self.k_last, self.t_last = -1, 0.0
        self._k = 0
        self._seen: Optional[_Seen] = None
        self.wall0 = time.perf_counter()
        #: seconds from the process's start to the first frame rendered (None: not yet, or unknown)
        self.first_frame_s: Optional[float] = None

    @property
    def pending_end(self) -> Optional[RunEnd]:
        """The end at the frame just observed (lost target, last frame), or None."""
        return None if self._seen is None else self._seen.end

    def observe(self) -> Any:
        """Frame ``k``: scene, render, truth, vision; returns the vision's Observation."""
        if self.end is not None:
            raise RuntimeError(f"the flight has ended ({self.end.status}); start a new FlightRun")
        if self._seen is not None:
            raise RuntimeError("observe() twice without advance()")
        b, cars, k = self.blocks, self.cars, self._k
        t = k * self.clock.dt_frame
        tm = dict.fromkeys(BLOCK_NAMES, 0.0)
        with _timed(tm, "scene"):
            world, camera = b.scenario.world_at(t), b.mount.place(b.camera, body_pose(self.state))
        with _timed(tm, "render"):
            frame = b.renderer.render(world, camera)
        if k == 0:
            self.first_frame_s = seconds_since_process_start()
        with _timed(tm, "truth"):
            truth_boxes, visible = cars.truth(frame, self.occlusion)
        obs = b.vision.observe(frame, cars.target_id)
        tm["detect"], tm["track"] = obs.t_detect, obs.t_track
        self.no_box = self.no_box + 1 if obs.box is None else 0
        self._seen = _Seen(k, t, tm, frame, obs, truth_boxes, visible, camera,
                           frame_end(self.config, self.clock, k, t, self.no_box))
        return obs

    @property
    def frame(self) -> Any:
        """The renderer's frame of the frame just observed (``frame.rgb`` (H, W, 3) uint8)."""
        return None if self._seen is None else self._seen.frame

    @property
    def t(self) -> float:
        """The time of the frame just observed (or about to be) [s]."""
        return self._seen.t if self._seen is not None else self._k * self.clock.dt_frame

    def reference(self) -> ReferenceOutput:
        """The book's reference block on the state and the frame's box (timed as "reference")."""
        seen = self._need_seen()
        with _timed(seen.timings, "reference"):
            return self.blocks.reference.step(self.state, seen.observation.box)

    def advance(self, rout: ReferenceOutput, command: Any = None) -> Optional[RunEnd]:
        """Record the frame with ``rout`` (the reference output it carries to the log and the
        sinks) and, unless the flight ends here, fly one frame towards ``command`` (what the
        controller block's ``update`` takes; None: ``rout.reference``). Returns the end, if
        the flight ended (also in ``end``)."""
        seen, b, cars = self._need_seen(), self.blocks, self.cars
        k, t, tm = seen.k, seen.t, seen.timings
        record = FrameRecord(k, t, seen.frame, seen.observation, seen.truth_boxes, seen.truth_boxes[cars.i_followed],
                             seen.visible, self.state, rout, [b.scenario.car_pose(n, t) for n in cars.names],
                             seen.camera, self.command)
        self.log.add_frame(record)
        for sink in self.sinks:
            sink(record)
        self._seen, self._k, self.k_last, self.t_last = None, k + 1, k, t
        self.stepped = False
        if seen.end is not None:
            self.log.add_control(tm, [])
            self.end = seen.end
            return self.end
        run = self.stepper.advance(self.state, rout.reference if command is None else command, t,
                                   self.clock.n_control, b.scenario.ground_height(self.state[0], self.state[1]))
        tm["control"], tm["dynamics"] = run.control_s, run.vehicle_s
        self.log.add_control(tm, run.samples)
        self.state, self.last_advance, self.stepped = run.state, run, True
        if run.samples:
            self.command = tuple(float(w) for w in run.samples[-1].command)
        if run.end is not None:
            self.log.add_end(run.end.t, self.state)
            self.end = run.end
        return self.end

    def result(self) -> FlightResult:
        """The flight's :class:`FlightResult` (the log and the summary) once it ended."""
        if self.end is None:
            raise RuntimeError("the flight has not ended yet")
        res = finish(self.config, self.blocks, self.log, self.end, time.perf_counter() - self.wall0)
        res.summary["first_frame_after_process_start_s"] = self.first_frame_s
        return res

    def _need_seen(self) -> _Seen:
        if self._seen is None:
            raise RuntimeError("observe() the frame first")
        return self._seen


@dataclass(frozen=True)
class _Clock:
    """The loop's rates: frame step [s], frames, control steps per frame, frames without a
    box that end the flight."""

    dt_frame: float
    n_frames: int
    n_control: int
    lost_frames_max: int

    @classmethod
    def of(cls, config: FlightConfig, scenario: ScenarioBlock) -> "_Clock":
        duration = float(config.duration if config.duration is not None else scenario.duration)
        hv = config.vision_dt
        return cls(hv, int(math.floor(duration / hv + 1e-9)),
                   whole_steps(hv, config.control_dt, "vision_dt / control_dt"),
                   int(math.floor(config.lost_timeout_s / hv + 1e-9)))


@dataclass(frozen=True)
class _Cars:
    """The scenario's cars: names, the followed one (its index and object id), every id."""

    names: list
    followed: str
    i_followed: int
    target_id: int
    ids: list

    @classmethod
    def of(cls, scenario: ScenarioBlock) -> "_Cars":
        names, ids = list(scenario.cars), scenario.world_at(0.0).object_ids
        followed = scenario.followed_car
        return cls(names, followed, names.index(followed), ids[followed], [ids[n] for n in names])

    def truth(self, frame: Any, occlusion: bool = True) -> tuple[list, float]:
        """Every car's true box in ``frame`` and the followed car's visible share (NaN
        without ``occlusion``: measuring it counts the car's pixels as if drawn alone)."""
        boxes = [frame.bbox(i) for i in self.ids]
        if not occlusion:
            return boxes, math.nan
        visible = frame.visible_fraction(self.target_id) if boxes[self.i_followed] is not None else 0.0
        return boxes, visible


@contextmanager
def _timed(timings: dict, name: str) -> Iterator[None]:
    """Add the time the block takes [s] to ``timings[name]``."""
    t0 = time.perf_counter()
    yield
    timings[name] += time.perf_counter() - t0


def start_state(config: FlightConfig, scenario: ScenarioBlock) -> list:
    """The drone's 12 floats at t = 0: ``start_height`` above the followed car's ground,
    ``standoff`` behind it along -X, level, at rest."""
    P0 = scenario.car_pose(scenario.followed_car, 0.0)
    return [P0[0, 3] - config.standoff, P0[1, 3], P0[2, 3] + config.start_height] + [0.0] * 9


def frame_end(config: FlightConfig, clock: _Clock, k: int, t: float, no_box: int) -> Optional[RunEnd]:
    """How the flight ends at frame ``k`` (time ``t`` [s], ``no_box`` frames in a row
    without a box), if it does here: "lost_target" after ``lost_timeout_s`` without a box,
    "ok" at the last frame. (An "unstable" end comes from the stepper, between frames.)"""
    if no_box > clock.lost_frames_max:
        return RunEnd(RunStatus.LOST_TARGET, t, f"no target box for {no_box * clock.dt_frame:.2f} s "
                      f"(> {config.lost_timeout_s:g} s) at t = {t:.2f} s")
    if k == clock.n_frames:
        return RunEnd(RunStatus.OK, t, "flight completed")
    return None


def finish(config: FlightConfig, blocks: Blocks, log: LogBuilder, end: RunEnd, wall_s: float) -> FlightResult:
    """The flight's result from its rows and its ``end``: the log, the summary."""
    flight_log = log.build()
    summary = summarise(config, flight_log, str(end.status), end.message, float(end.t), wall_s,
                        blocks.scenario.followed_car, log.car_names)
    return FlightResult(config, flight_log, summary, blocks)


def write_flight(config: FlightConfig, out: str | os.PathLike, blocks: Blocks | None = None,
                 video: bool = True, replay: bool = True, plot: bool = True,
                 progress: bool = False, force: bool = False) -> FlightResult:
    """Fly and write the flight's folder ``out`` (replaced whole at the end; new, empty or an
    earlier flight's, any other with ``force``: :func:`.io.check_output_dir`): ``log.npz``,
    ``summary.json``, and unless switched off ``onboard.mp4``, ``replay.html``,
    ``trajectory.png``; the recordings of ``config.record`` (:mod:`matfly_core.loop.recordings`:
    ``flight.rrd``, ``rosbag/``, ``foxglove_layout.json``) and the video are written while it
    flies, each by a writer beside the loop. Bad input raises ValueError before anything is
    flown or written. A flight that raises (Ctrl-C, a block's exception, a recording's writer
    failing) with recordings asked for still leaves the folder (with its marker), its
    recordings closed and readable up to the last frame (no log.npz, no summary.json);
    without recordings nothing is left."""
    from ..common.io import check_output_dir
    from ..common.limits import check_frames_fit
    from ..common.opencv_threads import opencv_threads
    from .after_flight import AfterFlightFiles
    from .recordings import RecordingSink
    out = check_output_dir(out, "fly", force=force, what="flight folder",
                           inputs=(config.detector, config.car_model))
    check_frames_fit(config.width, config.height)
    b = default_blocks(config, blocks)              # all bad input fails here
    with staged_dir(out, "fly", force=force) as tmp:
        drawn = AfterFlightFiles.start(tmp, plot=plot, replay=replay)     # warms up while the drone flies
        try:
            with RecordingSink.open(config, b, tmp, video=video) as sink:
                # the second core is the writers' and the drawing's: OpenCV keeps to the loop's
                with opencv_threads(1) if sink.writers or drawn.drawing else nullcontext():
                    res = fly(config, b, sinks=[sink], progress=progress)
                drawn.submit(res)                   # drawn while the recordings close
        except BaseException:
            drawn.cancel()
            if config.record:                       # the recordings stay, whole up to the last frame
                write_marker(tmp, "fly")
                replace_dir(tmp, out)
            raise
        cpu = {n: c for n, c in sink.cpu_s.items() if n != "video"}    # each recording's CPU [s]
        if cpu:
            res.summary["recordings_cpu_s"] = cpu
        try:
            write_files(res, tmp, video_s=sink.video_s, drawn=drawn)
        except BaseException:
            drawn.cancel()
            raise
    return res
