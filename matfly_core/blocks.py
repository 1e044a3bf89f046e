"""The blocks of the closed loop (the paper's Fig. 2) and the interface each one offers.

Every contract the loop (:mod:`matfly_core.loop.sim`) relies on is written here, once. A block is
any object with these methods and attributes: nothing to inherit from (the classes below
are :class:`typing.Protocol` s, so ``isinstance(obj, VisionBlock)`` checks the methods are
there), and the loop calls nothing else. :func:`check_block` says what an object lacks.

=============  =================================================  =======================================
block          interface                                          the book's block
=============  =================================================  =======================================
scenario       ``reset()``, ``world_at(t)``,                      :class:`matfly_core.scenario.scenarios.Scenario`
               ``car_pose(name, t)``, ``ground_height(x, y)``,
               ``cars``, ``followed_car``, ``duration``
renderer       ``reset()``, ``render(world, camera) -> frame``    :class:`matfly_core.rendering.render.Renderer`
vision         ``reset()``, ``observe(frame, target_id)``         :class:`matfly_core.vision.SelectorVision`,
               ``-> Observation``                                 :class:`matfly_core.vision.GroundTruthVision`
  detector     ``reset()``, ``detect(rgb)``                       ``detect.default.DefaultDetector``
               ``-> [(x, y, w, h), ...]``
  tracker      ``reset()``, ``init(image, box)``,                 :class:`matfly_core.vision.track.CamShiftTracker`
               ``update(image) -> TrackResult``
reference      ``reset()``, ``step(state, box)``                  :class:`matfly_core.flight_control.reference.ReferenceGenerator`
               ``-> ReferenceOutput``
controller     ``reset()``, ``update(state, reference, dt)``      :class:`matfly_core.flight_control.controller.FlightController`
               ``-> rotor speeds``, ``last``
vehicle        ``reset()``, ``step(state, rotor_speeds, dt)``     :class:`matfly_core.vehicle.drone.Quadrotor`,
               ``-> state``                                       :class:`matfly_core.vehicle.drone.DragQuadrotor`
=============  =================================================  =======================================

Every block has ``reset()`` (a block without memory has an empty one): the loop resets its
six blocks before a flight; the detector and the tracker are the vision's parts (after a
reset its selector runs the detector first, and the tracker's ``init`` starts afresh). The
loop's stepping (controller and vehicle at their rates, how a run ends) is
:mod:`matfly_core.vehicle.stepping`.

Units and conventions: SI (metres, seconds, radians, rad/s); images in pixels, a box is
``(x, y, w, h)`` px (OpenCV style, ``x, y`` the top-left corner); the drone's state is the 12
floats of :mod:`matfly_core.vehicle.drone`, ``(x, y, z, vx, vy, vz, phi, theta, psi, p, q, r)``. The
loop passes it as a plain ``list`` of floats and reads results by index, so a block may return
a list, a tuple or an array. Rates: scenario, renderer, vision and reference generator once per
frame (20 Hz), the controller at 200 Hz, the vehicle at 1 kHz (``FlightConfig``).

The data the blocks pass (:class:`Observation`, :class:`Reference`, :class:`ReferenceOutput`,
:class:`TrackResult`, :class:`ControlOutput`, the :data:`Box`) live in
:mod:`matfly_core.block_data` and are importable from this module; neither needs OpenCV.
"""
from __future__ import annotations

import inspect
from typing import TYPE_CHECKING, Any, Collection, Optional, Protocol, Sequence, Union, runtime_checkable

import numpy as np

from .block_data import Box, ControlOutput, Observation, Reference, ReferenceOutput, RotatedRect, TrackResult

if TYPE_CHECKING:                       # annotations only
    from .rendering.camera import Camera
    from .rendering.render import Frame
    from .scenario.world import World

__all__ = [
    "ScenarioBlock", "RendererBlock", "DetectorBlock", "TrackerBlock", "VisionBlock",
    "ReferenceBlock", "ControllerBlock", "VehicleBlock", "BLOCK_KINDS", "check_block",
    "Observation", "Reference", "ReferenceOutput", "TrackResult", "ControlOutput", "Box", "RotatedRect",
]


# ----------------------------------------------------------------------------- data
# ----------------------------------------------------------------------------- blocks
@runtime_checkable
class ScenarioBlock(Protocol):
    """The world and the cars' motion.

    cars: the car names (each one an object of the world, e.g. a dict keyed by name);
    followed_car: the name of the car the drone follows; duration: the run's length [s].
    """

    cars: Collection[str]
    followed_car: str
    duration: float

    def reset(self) -> None:
        """Before a new flight (e.g. start a search along the road again)."""
        ...

    def ground_height(self, x: float, y: float) -> float:
        """The ground's height [m] under the plan position (x, y) [m] (a flight that goes
        below it ends "unstable": a ground hit). A flat world returns 0."""
        ...

    def world_at(self, t: float) -> "World":
        """The world with every car at its pose at time ``t`` [s] (it may be the same
        object each time, moved in place); ``world.object_ids`` maps names to ids."""
        ...

    def car_pose(self, name: str, t: float) -> np.ndarray:
        """World-from-car pose (4, 4) of car ``name`` at time ``t`` [s], metres."""
        ...


@runtime_checkable
class RendererBlock(Protocol):
    """The onboard camera's image of the world."""

    def reset(self) -> None:
        """Before a new flight (e.g. a camera's noise starts again at its first frame)."""
        ...

    def render(self, world: "World", camera: "Camera") -> "Frame":
        """The frame ``camera`` (intrinsics in px, pose in the world, m) sees of ``world``:
        ``frame.rgb`` (H, W, 3) uint8, and the ground truth the loop logs,
        ``frame.bbox(object_id)`` (the tight box (x, y, w, h) px or None) and
        ``frame.visible_fraction(object_id)`` (share of the object's pixels in view, 0..1)."""
        ...


@runtime_checkable
class DetectorBlock(Protocol):
    """Finds cars in one image (a cascade, HOG, a network...)."""

    def reset(self) -> None:
        """Before a new flight (most detectors keep nothing between images)."""
        ...

    def detect(self, rgb: np.ndarray) -> list:
        """Every detection in ``rgb`` ((H, W, 3) uint8) as boxes (x, y, w, h) px; [] if none."""
        ...


@runtime_checkable
class TrackerBlock(Protocol):
    """Follows one target from frame to frame (CAMShift)."""

    def reset(self) -> None:
        """Forget the target (the next ``init`` gives the new one)."""
        ...

    def init(self, image: np.ndarray, box: Sequence[float]) -> TrackResult:
        """Take the target's model from ``box`` (x, y, w, h) px of ``image`` ((H, W, 3) uint8)
        and return the first result (``box`` px, ``mass``, ``flags``)."""
        ...

    def update(self, image: np.ndarray) -> TrackResult:
        """The target's new box in the next ``image`` (a :class:`TrackResult`)."""
        ...


@runtime_checkable
class VisionBlock(Protocol):
    """Where the followed car is in the onboard frame (detector, tracker and the
    selector between them, or any other way)."""

    def reset(self) -> None:
        """Forget everything before a new flight."""
        ...

    def observe(self, frame: "Frame", target_id: int) -> Observation:
        """The car's box in ``frame`` (the renderer's frame: ``frame.rgb`` is the image; the
        ids are ground truth, for oracles only); ``target_id``: the followed car's object id."""
        ...


@runtime_checkable
class ReferenceBlock(Protocol):
    """The image-based reference generator: a box in the image -> where the drone should be."""

    def reset(self) -> None:
        """Clear the integrators and the target estimate before a new flight."""
        ...

    def step(self, state: Sequence[float], box: Optional[Sequence[float]]) -> ReferenceOutput:
        """One frame: ``state`` the drone's 12 floats, ``box`` (x, y, w, h) px or None (not
        seen). Returns :class:`ReferenceOutput`: ``reference`` (a
        :class:`~matfly_core.flight_control.controller.Reference` for the controller) and the logged
        ``e_u, e_v`` [px], ``range_m`` [m], ``target`` (x, y, z) [m], ``lost``."""
        ...


@runtime_checkable
class ControllerBlock(Protocol):
    """The flight controller: reference -> rotor speeds.

    last: the :class:`ControlOutput` of the latest update (its ``phi_ref``, ``theta_ref``
    [rad] and ``saturated`` are logged), or None for a controller that has none (the log
    then holds 0 and False)."""

    last: Optional[ControlOutput]

    def reset(self) -> None:
        """Clear the integrators before a new flight."""
        ...

    def update(self, state: Sequence[float], reference: Reference, dt: float) -> Sequence[float]:
        """The 4 rotor speeds [rad/s] (rotors 1 front, 2 right, 3 back, 4 left) for the
        drone's 12-float ``state`` and the ``reference``; ``dt`` [s] since the last update."""
        ...


@runtime_checkable
class VehicleBlock(Protocol):
    """The flying machine: rotor speeds -> motion."""

    def reset(self) -> None:
        """Before a new flight (e.g. the motors back at their starting speed)."""
        ...

    def step(self, state: Sequence[float], rotor_speeds: Sequence[float], dt: float) -> Sequence[float]:
        """The 12-float state after ``dt`` [s] with the 4 ``rotor_speeds`` [rad/s] held."""
        ...


#: the block kinds :func:`check_block` knows, name -> interface
BLOCK_KINDS: dict[str, type] = {
    "scenario": ScenarioBlock, "renderer": RendererBlock, "detector": DetectorBlock,
    "tracker": TrackerBlock, "vision": VisionBlock, "reference": ReferenceBlock,
    "controller": ControllerBlock, "vehicle": VehicleBlock,
}


def _members(proto: type) -> tuple[list[str], list[str]]:
    """(methods, attributes) an interface asks for, in the order written."""
    methods = [n for n, v in vars(proto).items() if not n.startswith("_") and inspect.isfunction(v)]
    attributes = [n for n in getattr(proto, "__annotations__", {}) if not n.startswith("_")]
    return methods, attributes


def _signature(proto: type, name: str) -> str:
    params = list(inspect.signature(getattr(proto, name)).parameters)[1:]   # without self
    return f"{name}({', '.join(params)})"


def check_block(obj: Any, kind: Union[str, type]) -> None:
    """Raise ValueError naming what ``obj`` lacks to be a ``kind`` block (a name of
    :data:`BLOCK_KINDS`, e.g. ``"vision"``, or one of the interfaces); None when it has
    every method (callable) and attribute the interface asks for."""
    if isinstance(kind, str):
        if kind not in BLOCK_KINDS:
            raise ValueError(f"unknown block kind {kind!r}; allowed: {', '.join(BLOCK_KINDS)}")
        name, proto = kind, BLOCK_KINDS[kind]
    elif kind in BLOCK_KINDS.values():
        name, proto = next(k for k, v in BLOCK_KINDS.items() if v is kind), kind
    else:
        raise ValueError(f"kind must be a block name ({', '.join(BLOCK_KINDS)}) or one of their "
                         f"interfaces, got {kind!r}")
    methods, attributes = _members(proto)
    missing = [_signature(proto, m) for m in methods if not callable(getattr(obj, m, None))]
    missing += [a for a in attributes if not hasattr(obj, a)]
    if missing:
        wanted = [_signature(proto, m) for m in methods] + attributes
        raise ValueError(f"{name} block {type(obj).__name__} lacks {', '.join(missing)}; "
                         f"a {name} block has {', '.join(wanted)} ({proto.__name__} in matfly_core.blocks)")
