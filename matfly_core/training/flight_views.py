"""Flight-like test views: the car as the following drone sees it, in conditions of one's choice.

The detector is trained on the hemisphere of frame acquisition (a parked car, the camera
15 m away and aimed at it). What it must do is find the car in the drone's own frames:
this module renders those, from poses and in worlds the training never saw, so that a
detector's figures are measured on what it did not train or tune on.

A view (:func:`flight_views`): the car somewhere on the road (x in ``car_x``, either lane,
+-8 degrees of yaw), the drone ``distance`` m behind it horizontally (10-25 m), within
``max_offset_deg`` (46) of straight behind, ``height`` m above the ground (2-8 m), yawed
towards the car with some error and slightly pitched and rolled, the camera on the
book's eye-in-hand mount (:class:`~matfly_core.rendering.camera.CameraMount`, 15 degrees down). A
view is kept when at least ``min_visible`` of the car is visible and its box stays
``border_px`` off the image edge. The world is the default world of a test clutter seed
(from :data:`TEST_SEED_BASE` on, far from the training layouts' seeds), with the car in
the :class:`ViewCondition`'s paint and body (or a model file) and the camera's effects.
Car-free views (``negatives=True``) are the same poses with the car hidden.

:data:`CONDITIONS` names the conditions the book reports: six paints that span the market
and the road's own gray (blue, red, yellow, white, black, silver), the blue car through a noisy camera
(noise sigma 6, blur 1 px), and cars of bodies the training never had (two model files).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from functools import lru_cache
from pathlib import Path
from typing import Optional

import numpy as np

from ..rendering.camera import Camera, CameraMount
from ..scenario.car_bodies import CAR_COLORS
from ..common.frames import pose_from_xyz_euler
from ..rendering.render import Renderer
from ..rendering.effects import Effects
from ..scenario.world import World

__all__ = ["ViewParams", "ViewCondition", "View", "CONDITIONS", "SECTORS", "TEST_SEED_BASE", "sector_of",
           "flight_views", "dress_car"]

#: first clutter seed of the test worlds (training layouts use seeds below 10 000)
TEST_SEED_BASE = 10_000
#: the view sectors, degrees off straight behind the car
SECTORS = ((0.0, 15.0), (15.0, 30.0), (30.0, 46.0))


def sector_of(offset_deg: float) -> str:
    """The sector name ("0-15", "15-30", "30-46") of an angle off straight behind, degrees."""
    a = abs(float(offset_deg))
    for lo, hi in SECTORS:
        if lo <= a < hi or (hi == SECTORS[-1][1] and a <= hi):
            return f"{lo:g}-{hi:g}"
    raise ValueError(f"offset {offset_deg!r} deg lies outside the sectors (up to {SECTORS[-1][1]:g})")


@dataclass(frozen=True)
class ViewParams:
    """Where the drone and the car are in a flight-like view (units in the names).

    distance_m: horizontal drone-car distance; height_m: drone above the ground;
    max_offset_deg: largest angle off straight behind the car; yaw_error_deg,
    tilt_error_deg: the drone's yaw off the car's bearing and its pitch/roll (uniform
    +-); car_x_m: the car's place along the road; car_yaw_deg: the car's heading (+-);
    min_visible: least visible share of the car; border_px: least gap between its box
    and the image edge; width, height: image size, px.
    """

    distance_m: tuple[float, float] = (10.0, 25.0)
    height_m: tuple[float, float] = (2.0, 8.0)
    max_offset_deg: float = 46.0
    yaw_error_deg: float = 8.0
    tilt_error_deg: float = 4.0
    car_x_m: tuple[float, float] = (-30.0, 600.0)
    car_yaw_deg: float = 8.0
    min_visible: float = 0.8
    border_px: int = 2
    width: int = 400
    height: int = 300

    def __post_init__(self) -> None:
        for name in ("distance_m", "height_m", "car_x_m"):
            lo, hi = getattr(self, name)
            if not (math.isfinite(lo) and math.isfinite(hi) and lo <= hi):
                raise ValueError(f"{name} must be a range low <= high, got {(lo, hi)!r}")
        if not 0 <= self.max_offset_deg <= SECTORS[-1][1]:
            raise ValueError(f"max_offset_deg must be in [0, {SECTORS[-1][1]:g}], got {self.max_offset_deg!r}")
        if not 0 < self.min_visible <= 1:
            raise ValueError(f"min_visible must be in (0, 1], got {self.min_visible!r}")


@dataclass(frozen=True)
class ViewCondition:
    """What the car looks like and how the camera sees it.

    color: body paint RGB 0-255 (None: the body's or the model's own); body: a body style
    of :mod:`matfly_core.scenario.car_bodies`; model: a glTF/OBJ file used instead of ``body``
    (its length ``model_length_m``); effects: the camera's (fresh noise per view);
    randomized: each view draws its own paint, body, light and camera effects from
    :class:`~matfly_core.training.randomize.RandomizeParams` (the training set's ranges, in test
    worlds and poses) and ignores the fields above.
    """

    name: str
    color: Optional[tuple[int, int, int]] = CAR_COLORS["blue"]
    body: str = "sedan"
    model: Optional[str] = None
    model_length_m: Optional[float] = None
    effects: Effects = field(default_factory=Effects)
    randomized: bool = False


#: the conditions the book reports (colours of the road's cars; the paper's blue car
#: through a noisy camera; bodies the training never had, loaded from model files)
CONDITIONS: dict[str, ViewCondition] = {c.name: c for c in (
    *(ViewCondition(name, rgb) for name, rgb in CAR_COLORS.items()),
    ViewCondition("blue_noisy", CAR_COLORS["blue"], effects=Effects(noise_sigma=6.0, blur_sigma=1.0)),
    ViewCondition("coupe_model", None, model="coupe.glb", model_length_m=4.38),
    ViewCondition("microcar_model", None, model="microcar.glb", model_length_m=2.70),
    ViewCondition("randomized", randomized=True),
)}


@dataclass
class View:
    """One rendered view: ``rgb`` (H, W, 3) uint8 after the effects, ``truth`` the car's
    tight box (x, y, w, h) px (None in car-free views), where the drone was (``offset_deg``
    off straight behind, ``distance_m``, ``height_m``), the ``sector`` name, the world's
    clutter seed, the camera, and the world-from-body poses of the drone and the car."""

    rgb: np.ndarray
    truth: Optional[tuple[int, int, int, int]]
    offset_deg: float
    distance_m: float
    height_m: float
    sector: str
    condition: str
    world_seed: int
    camera: Camera
    drone_pose: np.ndarray
    car_pose: np.ndarray


def dress_car(world: World, condition: ViewCondition, car_name: str = "car") -> int:
    """Give the world's car the condition's body or model and paint (in place); returns the
    car's object id (a model file gets a new id)."""
    from ..scenario.car_bodies import load_car_model, make_car
    if condition.model is not None:
        return load_car_model(world, car_name, condition.model, condition.model_length_m, condition.color)
    mesh = make_car(condition.body, condition.color if condition.color is not None else (30, 80, 200))
    world.replace(car_name, mesh, closed=True)
    return int(world.object_ids[car_name])


def _drone_pose(rng: np.random.Generator, car_T: np.ndarray, p: ViewParams) -> tuple[np.ndarray, float, float, float]:
    """(world-from-body pose, offset deg, distance m, height m) of one drawn drone."""
    yaw_car = math.atan2(car_T[1, 0], car_T[0, 0])
    off = float(rng.uniform(-p.max_offset_deg, p.max_offset_deg))
    d = float(rng.uniform(*p.distance_m))
    h = float(rng.uniform(*p.height_m))
    bearing = yaw_car + math.pi + math.radians(off)           # from the car to the drone
    x = car_T[0, 3] + d * math.cos(bearing)
    y = car_T[1, 3] + d * math.sin(bearing)
    yaw = math.atan2(car_T[1, 3] - y, car_T[0, 3] - x) + math.radians(rng.uniform(-p.yaw_error_deg, p.yaw_error_deg))
    t = math.radians(p.tilt_error_deg)
    T = pose_from_xyz_euler(x, y, h, roll=float(rng.uniform(-t, t)), pitch=float(rng.uniform(-t, t)), yaw=yaw)
    return T, off, d, h


@lru_cache(maxsize=32)
def _layout(seed: int) -> World:
    from ..scenario.scene import default_world
    return default_world(seed)


def flight_views(condition: ViewCondition | str, n: int, seed: int = 0, params: ViewParams = ViewParams(),
                 negatives: bool = False, worlds: int = 8) -> list[View]:
    """``n`` flight-like views of ``condition`` (a :class:`ViewCondition` or a name of
    :data:`CONDITIONS`), seeded: the same arguments give the same images. The views cycle
    over ``worlds`` clutter layouts (seeds ``TEST_SEED_BASE + 100 seed + j``).
    ``negatives``: the same kind of poses with the car hidden (``truth`` None)."""
    if isinstance(condition, str):
        if condition not in CONDITIONS:
            raise ValueError(f"unknown view condition {condition!r}; allowed: {', '.join(CONDITIONS)}")
        condition = CONDITIONS[condition]
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 0:
        raise ValueError(f"n must be a whole number of views >= 0, got {n!r}")
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise ValueError(f"seed must be a non-negative integer, got {seed!r}")
    cam0 = Camera(params.width, params.height)
    mount = CameraMount()
    renderer = Renderer()
    built: dict = {}
    out: list[View] = []
    for i in range(int(n)):
        wseed = TEST_SEED_BASE + 100 * int(seed) + i % max(1, int(worlds))
        if wseed not in built:
            w = _layout(wseed).copy()            # a copy: the cached layout keeps its own car
            built[wseed] = (w, dress_car(w, condition))
        world, car_id = built[wseed]
        rng = np.random.default_rng([int(seed), 31337, i, int(negatives)])
        effects = condition.effects
        if condition.randomized:
            from .randomize import ConditionedWorlds, draw_conditions
            cond = draw_conditions(np.random.default_rng([int(seed), 27449, i]))
            dresser = built.setdefault("dresser", ConditionedWorlds())
            world.replace("car", dresser.car_mesh(cond.body, cond.color), closed=True)
            world.sky, effects = cond.sky(), cond.effects
        for _attempt in range(200):
            lane = float(rng.choice((0.0, 3.5)) + rng.uniform(-0.4, 0.4))
            car_T = pose_from_xyz_euler(float(rng.uniform(*params.car_x_m)), lane, 0.0,
                                        yaw=math.radians(rng.uniform(-params.car_yaw_deg, params.car_yaw_deg)))
            world.set_pose("car", car_T)
            world.set_visible("car", True)
            T, off, d, h = _drone_pose(rng, car_T, params)
            cam = mount.place(cam0, T)
            fr = renderer.render(world, cam)
            box = fr.bbox(car_id)
            if box is None or fr.visible_fraction(car_id) < params.min_visible:
                continue
            x, y, bw, bh = box
            b = params.border_px
            if x < b or y < b or x + bw > params.width - b or y + bh > params.height - b:
                continue
            break
        else:
            raise RuntimeError(f"no view with the car in sight after 200 draws (view {i}, seed {seed})")
        if negatives:
            world.set_visible("car", False)
            fr = renderer.render(world, cam)
            box = None
        fx = replace(effects, seed=int(rng.integers(2 ** 31)))
        rgb = fx.apply(fr.rgb) if fx.active else fr.rgb
        out.append(View(rgb=rgb, truth=None if box is None else tuple(int(v) for v in box), offset_deg=off,
                        distance_m=d, height_m=h, sector=sector_of(off), condition=condition.name,
                        world_seed=wseed, camera=cam, drone_pose=T, car_pose=car_T))
    return out
