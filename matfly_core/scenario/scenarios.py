"""The named scenarios of MAT-Fly: a world plus the cars' motion as a function of time.

* ``object_tracking``: one blue car, ESP on, doing the ISO double lane change (33 s).
* ``two_cars``: a red ESP-on car (the one followed) and a yellow ESP-off car that loses
  the path after the last gate; the second car is offset from the first by one of
  MAT-Fly's offsets, so that one car hides the other in the onboard view.
* ``speed_change``: a hilly test road (curves, height changes up to ~8.7 m, a 3D road
  mesh following a cubic spline); the car speeds up sharply half-way (at ~26 s) towards
  37 m/s - the run in which the drone later tilts too far.

``get_scenario(name, **params)`` builds one; its parameters are a frozen dataclass. A
:class:`Scenario` holds the world, one :class:`~matfly_core.scenario.car.CarTrajectory` per car,
the duration and the name of the followed car; ``scenario.world_at(t)`` moves every car
to its pose at time t (in place) and returns the world. Car runs and the worlds'
geometry are cached (same parameters -> no new run).

MAT-Fly's two-car offsets are written in Matlab VR axes ``[x, y_up, z]``: VRML is
right-handed with y up, and the road runs along x, so VR ``z`` points to the RIGHT of the
driving direction. In our world (X along the road, Y left, Z up) a VR offset
``[dx, dy, dz]`` is ``(dx, -dz, dy)``: ``[0 0 2]`` is 2 m to the right, ``[0.5 0 -2.5]``
0.5 m ahead and 2.5 m to the left.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field, fields
from functools import lru_cache
from typing import Any, Callable

import numpy as np
from numpy.typing import ArrayLike

from . import car as _car
from .car import CarParams, CarTrajectory, DriverParams, EspParams, Path, SpeedProfile
from .mesh import ColouredMesh, concatenate
from .world import Sky, World


def _kd_tree(points: np.ndarray):
    """scipy's cKDTree of ``points`` (imported here: only the hilly road needs it, and
    scipy.spatial costs 0.6 s to import)."""
    from scipy.spatial import cKDTree
    return cKDTree(points)

__all__ = ["Scenario", "ObjectTrackingParams", "TwoCarsParams", "SpeedChangeParams",
           "SCENARIOS", "get_scenario", "scenario_names", "VR_OFFSETS", "vr_to_world",
           "hilly_road", "HillyRoad"]

BLUE = (30, 80, 200)
RED = (200, 30, 30)
YELLOW = (235, 200, 20)

#: MAT-Fly's second-car offsets (VR axes [x, y_up, z], metres), by name.
VR_OFFSETS: dict[str, tuple[float, float, float]] = {
    "same": (0.0, 0.0, 0.0),          # both cars start in the same place
    "ahead": (5.0, 0.0, 0.0),         # 5 m ahead
    "side": (0.0, 0.0, 2.0),          # side by side (2 m to the right)
    "ahead_left": (0.5, 0.0, -2.5),   # 0.5 m ahead, 2.5 m to the left
}


def vr_to_world(offset: ArrayLike) -> np.ndarray:
    """A Matlab-VR offset [x, y_up, z] (z to the right of the road) in world axes (x, y, z)."""
    o = np.asarray(offset, dtype=float).reshape(-1)
    if o.shape != (3,) or not np.all(np.isfinite(o)):
        raise ValueError(f"a VR offset is 3 finite numbers [x, y_up, z] in metres, got {offset!r}")
    return np.array([o[0], -o[2], o[1]])


# ----------------------------------------------------------------------------- parameters
def _check_common(p: Any) -> None:
    if isinstance(p.seed, bool) or not isinstance(p.seed, (int, np.integer)) or p.seed < 0:
        raise ValueError(f"seed must be a non-negative integer, got {p.seed!r}")
    if not (math.isfinite(p.duration) and 0 < p.duration <= 120):
        raise ValueError(f"duration must be in (0, 120] s, got {p.duration!r}")
    if p.car_color is not None:
        from .car_bodies import check_car_color
        object.__setattr__(p, "car_color", check_car_color(p.car_color))
    if p.car_model is not None:
        from pathlib import Path
        if not isinstance(p.car_model, (str, Path)) or not str(p.car_model):
            raise ValueError(f"car_model must be a model file's path, got {p.car_model!r}")
        object.__setattr__(p, "car_model", str(p.car_model))


#: the followed car's length when a model file stands in for it (m: the sedan's, Skoda Octavia)
CAR_MODEL_LENGTH = 4.70


def _dress_followed(world: World, params: Any) -> World:
    """The followed car "car" as the params ask: a model file (scaled to the sedan's length,
    repainted when ``car_color`` is given) or the sedan in ``car_color``."""
    if params.car_model is not None:
        from .car_bodies import load_car_model
        load_car_model(world, "car", params.car_model, CAR_MODEL_LENGTH, params.car_color)
    return world


@dataclass(frozen=True)
class ObjectTrackingParams:
    """One blue car doing the double lane change.

    seed: clutter seed of the world; duration (s); esp: ESP on/off; mu: road friction (-);
    top_speed: final speed of the profile (m/s, MAT-Fly 22.2); car_color: the car's body
    colour, RGB 0-255 (None: blue); car_model: a glTF/OBJ file drawn in the car's place,
    scaled to its length (None: the sedan).
    """

    seed: int = 0
    duration: float = 33.0
    esp: bool = True
    mu: float = _car.LANE_CHANGE_MU
    top_speed: float = 22.2
    car_color: tuple[int, int, int] | None = None
    car_model: str | None = None

    def __post_init__(self) -> None:
        _check_common(self)
        CarParams(mu=self.mu)
        _car._check_positive("top_speed", self.top_speed, " (m/s)")


@dataclass(frozen=True)
class TwoCarsParams:
    """A red ESP-on car (followed) and a yellow ESP-off car offset from it.

    offset: a name of :data:`VR_OFFSETS` ("same", "ahead", "side", "ahead_left") or a
    VR-axes triple [x, y_up, z] (m). Default "ahead_left" (0.5 m ahead, 2.5 m to the left):
    the offset with which the yellow car hides about half of the followed red car in the
    onboard view during the lane change, so the selector has an occlusion to recover from.
    car_color, car_model: the followed car's colour (None: red) and model file (None: the
    sedan), as for ``object_tracking``.
    """

    seed: int = 0
    duration: float = 33.0
    offset: str | tuple[float, float, float] = "ahead_left"
    mu: float = _car.LANE_CHANGE_MU
    top_speed: float = 22.2
    car_color: tuple[int, int, int] | None = None
    car_model: str | None = None

    def __post_init__(self) -> None:
        _check_common(self)
        CarParams(mu=self.mu)
        _car._check_positive("top_speed", self.top_speed, " (m/s)")
        if isinstance(self.offset, str):
            if self.offset not in VR_OFFSETS:
                raise ValueError(f"unknown offset {self.offset!r}; allowed: {', '.join(VR_OFFSETS)} "
                                 "or a VR triple [x, y_up, z] in m")
        else:
            object.__setattr__(self, "offset", tuple(float(v) for v in np.asarray(self.offset, float).reshape(-1)))
            vr_to_world(self.offset)

    @property
    def world_offset(self) -> np.ndarray:
        """The offset in world axes (m)."""
        vr = VR_OFFSETS[self.offset] if isinstance(self.offset, str) else self.offset
        return vr_to_world(vr)


@dataclass(frozen=True)
class SpeedChangeParams:
    """The hilly test road.

    hill_height: largest height difference of the road (m, MAT-Fly 8.7);
    cruise_speed (m/s) until ``speed_up_time`` (s), then a sharp speed-up to
    ``top_speed`` (m/s) within ``speed_up_duration`` (s); mu: dry road; car_color,
    car_model: the car's colour (None: blue) and model file, as for ``object_tracking``.
    """

    seed: int = 0
    duration: float = 33.0
    hill_height: float = 8.7
    cruise_speed: float = 20.0
    speed_up_time: float = 26.0
    speed_up_duration: float = 5.0
    top_speed: float = 37.0
    mu: float = 1.0
    car_color: tuple[int, int, int] | None = None
    car_model: str | None = None

    def __post_init__(self) -> None:
        _check_common(self)
        CarParams(mu=self.mu)
        for name in ("cruise_speed", "top_speed", "speed_up_time", "speed_up_duration"):
            _car._check_positive(name, getattr(self, name))
        if not 0.0 <= self.hill_height <= 30.0:
            raise ValueError(f"hill_height must be in [0, 30] m, got {self.hill_height!r}")
        if self.speed_up_time <= 12.0:
            raise ValueError(f"speed_up_time must be > 12 s (after the cruise start), got {self.speed_up_time!r}")
        if self.top_speed > 45.0 or self.cruise_speed > 30.0:
            raise ValueError(f"top_speed must be <= 45 m/s and cruise_speed <= 30 m/s, got "
                             f"{self.top_speed!r} / {self.cruise_speed!r}")

    def profile(self) -> SpeedProfile:
        """Rest, cruise from 14 s, the speed-up at ``speed_up_time``."""
        v = self.cruise_speed
        t1 = self.speed_up_time
        return SpeedProfile([0.0, 6.0, 14.0, t1, t1 + self.speed_up_duration],
                            [0.0, 0.6 * v, v, v, self.top_speed])


# ----------------------------------------------------------------------------- scenario
@dataclass
class Scenario:
    """A world and the cars' motion.

    world: the :class:`~matfly_core.scenario.world.World` (cars included, as objects named like
    ``cars``' keys); cars: name -> trajectory; duration (s); followed_car: the car the
    drone follows; params: the frozen parameters; road: the road's centre line
    (:class:`~matfly_core.scenario.car.Path`, with z) or None for the flat lane-change road.
    """

    name: str
    params: Any
    world: World
    cars: dict[str, CarTrajectory]
    duration: float
    followed_car: str
    road: Path | None = None
    extra: dict = field(default_factory=dict)
    _road_hint: int = field(default=0, init=False, repr=False, compare=False)

    def reset(self) -> None:
        """Before a new flight: the ground-height search starts again at the road's start."""
        self._road_hint = 0

    def ground_height(self, x: float, y: float) -> float:
        """The ground's height [m] under the plan position (x, y) [m]: the road's height at
        the nearest point of its centre line (0 on the flat lane-change road)."""
        if self.road is None:
            return 0.0
        s_c, _, self._road_hint = self.road.project(x, y, self._road_hint)
        return float(np.interp(s_c, self.road.s, self.road.z))

    def car_pose(self, name: str, t: float) -> np.ndarray:
        """World-from-car pose (4x4) of car ``name`` at time t (s)."""
        if name not in self.cars:
            raise ValueError(f"unknown car {name!r}; this scenario has: {', '.join(self.cars)}")
        T = self.cars[name].pose(t)
        off = self.extra.get("offsets", {}).get(name)
        if off is not None:
            T[:3, 3] += off
        return T

    def car_poses(self, name: str, times: ArrayLike) -> np.ndarray:
        """Poses (N, 4, 4) of car ``name`` at the given times."""
        if name not in self.cars:
            raise ValueError(f"unknown car {name!r}; this scenario has: {', '.join(self.cars)}")
        P = self.cars[name].poses(times)
        off = self.extra.get("offsets", {}).get(name)
        if off is not None:
            P[:, :3, 3] += off
        return P

    def world_at(self, t: float) -> World:
        """Move every car to its pose at time t (clamped to the run) and return the world
        (the same object, changed in place; ``.copy()`` it to keep a snapshot)."""
        if not math.isfinite(t):
            raise ValueError(f"time must be finite (s), got {t!r}")
        for name in self.cars:
            self.world.set_pose(name, self.car_pose(name, t))
        return self.world

    def times(self, rate: float = 20.0) -> np.ndarray:
        """Sample times 0, 1/rate, ... up to the duration (20 Hz: MAT-Fly's vision rate)."""
        n = int(round(self.duration * rate))
        return np.arange(n + 1) / rate

    def animation(self, rate: float = 10.0) -> tuple[np.ndarray, dict[str, np.ndarray]]:
        """(times, {car name: poses (N, 4, 4)}) ready for ``Viewer.animate``."""
        t = self.times(rate)
        return t, {name: self.car_poses(name, t) for name in self.cars}


# ----------------------------------------------------------------------------- builders
@lru_cache(maxsize=4)
def _default_world(seed: int, color: tuple[int, int, int]) -> World:
    from .scene import default_world
    return default_world(seed=seed, car_color=color)


def _lane_change_run(esp: bool, mu: float, top_speed: float, duration: float) -> CarTrajectory:
    return _car.double_lane_change(bool(esp), top_speed=float(top_speed), mu=float(mu),
                                   duration=float(duration))


def object_tracking(params: ObjectTrackingParams = ObjectTrackingParams()) -> Scenario:
    """One blue ESP-on car doing the double lane change (MAT-Fly's object-tracking run)."""
    color = params.car_color if params.car_color is not None and params.car_model is None else BLUE
    world = _dress_followed(_default_world(params.seed, tuple(color)).copy(), params)
    traj = _lane_change_run(params.esp, params.mu, params.top_speed, params.duration)
    sc = Scenario("object_tracking", params, world, {"car": traj}, params.duration, "car")
    sc.world_at(0.0)
    return sc


def two_cars(params: TwoCarsParams = TwoCarsParams()) -> Scenario:
    """Red ESP-on car "car" (followed) and yellow ESP-off car "car2", offset by
    ``params.offset`` (VR axes, see the module doc)."""
    from .scene import add_car
    color = params.car_color if params.car_color is not None and params.car_model is None else RED
    world = _dress_followed(_default_world(params.seed, tuple(color)).copy(), params)
    add_car(world, "car2", YELLOW)
    on = _lane_change_run(True, params.mu, params.top_speed, params.duration)
    off = _lane_change_run(False, params.mu, params.top_speed, params.duration)
    sc = Scenario("two_cars", params, world, {"car": on, "car2": off}, params.duration, "car",
                  extra={"offsets": {"car2": params.world_offset}})
    sc.world_at(0.0)
    return sc


# ----------------------------------------------------------------------------- the hilly road
#: plan-view control points (m) of the test road: gentle curves early, straighter where fast
_ROAD_XY = np.array([[-60.0, 0.0], [0.0, 0.0], [80.0, 0.0], [170.0, 14.0], [260.0, 42.0],
                     [350.0, 50.0], [440.0, 36.0], [560.0, 14.0], [700.0, 6.0], [850.0, 8.0],
                     [1000.0, 0.0], [1150.0, -6.0], [1300.0, -4.0]])
ROAD_WIDTH = 7.0  # m, two lanes
_MAX_BANK = 0.04  # rad, largest cross slope in the curves


@dataclass
class HillyRoad:
    """The hilly road: centre-line path (planar arc length s, with z and bank), its mesh."""

    path: Path
    mesh: ColouredMesh
    ground: ColouredMesh
    markings: ColouredMesh

    def surface_frame(self, s: ArrayLike) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """(point on the centre line (N, 3), tangent t, left l, normal n) at arc length s."""
        p = self.path
        s = np.atleast_1d(np.asarray(s, dtype=float))
        x = np.interp(s, p.s, p.xy[:, 0])
        y = np.interp(s, p.s, p.xy[:, 1])
        z = np.interp(s, p.s, p.z)
        h = np.interp(s, p.s, p.heading)
        g = np.interp(s, p.s, p.grade)
        bank = np.interp(s, p.s, p.bank)
        t = np.stack([np.cos(h), np.sin(h), g], axis=-1)
        t /= np.linalg.norm(t, axis=-1, keepdims=True)
        # left direction: horizontal normal of the heading, tilted by the bank; bank > 0
        # (left curves) lowers the left edge: the road tilts towards the curve's centre
        l = np.stack([-np.sin(h) * np.cos(bank), np.cos(h) * np.cos(bank), -np.sin(bank)], axis=-1)
        l -= np.sum(l * t, axis=-1, keepdims=True) * t
        l /= np.linalg.norm(l, axis=-1, keepdims=True)
        n = np.cross(t, l)
        return np.stack([x, y, z], axis=-1), t, l, n

    def height_at(self, x: ArrayLike, y: ArrayLike) -> np.ndarray:
        """Road surface height (m) at plan positions on or near the road."""
        pts = np.c_[np.ravel(x), np.ravel(y)]
        _, idx = _kd_tree(self.path.xy).query(pts)
        c, t, l, n = self.surface_frame(self.path.s[idx])
        lat = np.sum((np.c_[pts, np.zeros(len(pts))] - c) * np.c_[l[:, :2], np.zeros(len(pts))], axis=1)
        return (c[:, 2] + lat * l[:, 2] / np.maximum(np.hypot(l[:, 0], l[:, 1]), 1e-9)).reshape(np.shape(x))


def _strip_mesh(left: np.ndarray, right: np.ndarray, rgb: np.ndarray) -> ColouredMesh:
    """Triangles between two polylines (N, 3) (left and right edge), facing up."""
    n = len(left)
    V = np.vstack([left, right])
    i = np.arange(n - 1)
    F = np.vstack([np.c_[i, n + i, n + i + 1], np.c_[i, n + i + 1, i + 1]])
    C = np.asarray(rgb, dtype=float)
    if C.ndim == 1:
        C = np.tile(C, (len(F), 1))
    return ColouredMesh(V, F, np.clip(C, 0, 255).astype(np.uint8))


@lru_cache(maxsize=4)
def hilly_road(hill_height: float = 8.7, seed: int = 0) -> HillyRoad:
    """Build the hilly road: a CubicSpline centre line through :data:`_ROAD_XY`, height
    ``z(s) = H/2 (1 - cos(2 pi s / 420 m))`` (crests ``H`` apart from the dips, grades
    <= 7 %), bank up to 0.04 rad towards the inside of the curves, a 7 m wide asphalt
    strip every 2 m, edge lines, and a ground that follows the road's height and falls
    away from it (m)."""
    from scipy.interpolate import CubicSpline     # here: the other scenarios do without its import (0.1 s)
    rng = np.random.default_rng([int(seed), 11])
    cs = CubicSpline(_ROAD_XY[:, 0], _ROAD_XY[:, 1], bc_type="natural")
    xf = np.arange(_ROAD_XY[0, 0], _ROAD_XY[-1, 0] + 1e-9, 1.0)
    xy = np.c_[xf, cs(xf)]
    seg = np.hypot(*np.diff(xy, axis=0).T)
    s_raw = np.concatenate([[0.0], np.cumsum(seg)])
    s0 = float(np.interp(0.0, xf, s_raw))  # arc length at x = 0 (the start)
    z = hill_height / 2 * (1 - np.cos(2 * np.pi * np.clip(s_raw - s0, 0, None) / 420.0))
    curv = cs(xf, 2) / (1 + cs(xf, 1) ** 2) ** 1.5
    bank = np.clip(curv * 20.0 ** 2 / 9.81, -_MAX_BANK, _MAX_BANK)  # designed for 20 m/s
    path = Path(xy, ds=1.0, z=z, bank=bank)
    road = HillyRoad(path, None, None, None)  # meshes below use its surface frame
    s = np.arange(0.0, path.length, 2.0)
    c, t, l, n = road.surface_frame(s)
    lift = 0.02
    half = ROAD_WIDTH / 2
    shade = rng.uniform(0.92, 1.08, size=len(s) - 1)
    asphalt = np.array([62.0, 62.0, 66.0]) * np.repeat(shade, 1)[:, None]
    road.mesh = _strip_mesh(c + half * l + lift * n, c - half * l + lift * n,
                            np.vstack([asphalt, asphalt]))
    lines = []
    for off in (half - 0.25, -(half - 0.25)):
        lines.append(_strip_mesh(c + (off + 0.075) * l + (lift + 0.01) * n,
                                 c + (off - 0.075) * l + (lift + 0.01) * n, np.array([235.0, 235.0, 228.0])))
    road.markings = concatenate(lines)
    # ground: a grid whose height follows the nearest road point, falling 6 % away from the road
    gx = np.arange(-120.0, 1320.0 + 1e-9, 20.0)
    gy = np.arange(-140.0, 200.0 + 1e-9, 20.0)
    GX, GY = np.meshgrid(gx, gy, indexing="ij")
    d, idx = _kd_tree(path.xy).query(np.c_[GX.ravel(), GY.ravel()])
    GZ = path.z[idx] - 0.15 - 0.06 * np.maximum(d - half - 2.0, 0.0)
    GZ = np.maximum(GZ, -0.15 - 0.02 * d).reshape(GX.shape)
    nx, ny = GX.shape
    V = np.c_[GX.ravel(), GY.ravel(), GZ.ravel()]
    ii = np.arange(nx * ny).reshape(nx, ny)
    a_, b_, c_, d_ = ii[:-1, :-1].ravel(), ii[1:, :-1].ravel(), ii[1:, 1:].ravel(), ii[:-1, 1:].ravel()
    F = np.vstack([np.c_[a_, b_, c_], np.c_[a_, c_, d_]])
    g = rng.beta(1.6, 4.0, size=len(a_))[:, None]
    tile = (np.array([88.0, 128, 56]) * (1 - g) + np.array([128.0, 120, 70]) * g) * rng.uniform(0.86, 1.1, (len(a_), 1))
    road.ground = ColouredMesh(V, F, np.vstack([tile, tile]).clip(0, 255).astype(np.uint8))
    return road


def _hilly_clutter(road: HillyRoad, seed: int) -> tuple[ColouredMesh, ColouredMesh]:
    """Seeded trees and buildings beside the hilly road (>= 9 m from the centre line)."""
    from .scene import _building, _tree
    rng = np.random.default_rng([int(seed), 12])
    p = road.path
    kd = _kd_tree(p.xy)
    gz_tree = _kd_tree(road.ground.vertices[:, :2])
    trees, houses = [], []
    taken: list[tuple[float, float, float]] = []
    for kind, count, dist in (("tree", 160, (9.0, 60.0)), ("house", 18, (22.0, 80.0))):
        tries = 0
        while (len(trees) if kind == "tree" else len(houses)) < count and tries < count * 20:
            tries += 1
            s = rng.uniform(0.0, p.length)
            side = rng.choice([-1.0, 1.0])
            off = rng.uniform(*dist)
            i = int(min(s / p.ds, len(p.s) - 1))
            h = p.heading[i]
            x = p.xy[i, 0] - side * off * math.sin(h)
            y = p.xy[i, 1] + side * off * math.cos(h)
            r = 3.5 if kind == "tree" else 8.5
            if kd.query([x, y])[0] < r + ROAD_WIDTH / 2 + 2.0:
                continue
            if any((x - a) ** 2 + (y - b) ** 2 < (r + c) ** 2 for a, b, c in taken):
                continue
            taken.append((x, y, r))
            zg = road.ground.vertices[gz_tree.query([x, y])[1], 2]
            m = (_tree(rng) if kind == "tree" else _building(rng)).copy()
            T = np.eye(4)
            yaw = rng.uniform(0, 2 * np.pi) if kind == "tree" else h
            T[:2, :2] = [[math.cos(yaw), -math.sin(yaw)], [math.sin(yaw), math.cos(yaw)]]
            T[:3, 3] = [x, y, zg - 0.3]
            m.apply_transform(T)
            (trees if kind == "tree" else houses).append(m)
    return concatenate(trees), concatenate(houses)


def _on_road(traj: CarTrajectory, road: HillyRoad) -> CarTrajectory:
    """Lift a planar run onto the 3D road: z on the surface, yaw/pitch/roll from the
    road's surface frame (the car's x axis is its heading projected on the road plane)."""
    p = road.path
    _, idx = _kd_tree(p.xy).query(np.c_[traj.x, traj.y])
    # refine s by projecting on the local tangent
    s = p.s[idx] + np.sum((np.c_[traj.x, traj.y] - p.xy[idx]) * np.c_[np.cos(p.heading[idx]),
                                                                        np.sin(p.heading[idx])], axis=1)
    s = np.clip(s, 0.0, p.length)
    c, t, l, n = road.surface_frame(s)
    lat = np.sum((np.c_[traj.x, traj.y] - c[:, :2]) * l[:, :2], axis=1) / np.maximum(
        np.sum(l[:, :2] ** 2, axis=1), 1e-12)
    z = c[:, 2] + lat * l[:, 2] + 0.02
    d = np.stack([np.cos(traj.yaw), np.sin(traj.yaw), np.zeros_like(traj.yaw)], axis=-1)
    xb = d - np.sum(d * n, axis=-1, keepdims=True) * n
    xb /= np.linalg.norm(xb, axis=-1, keepdims=True)
    yb = np.cross(n, xb)
    pitch = -np.arcsin(np.clip(xb[:, 2], -1, 1))
    roll = np.arctan2(yb[:, 2], n[:, 2])
    yaw = np.unwrap(np.arctan2(xb[:, 1], xb[:, 0]))
    traj.z, traj.pitch, traj.roll, traj.yaw = z, pitch, roll, yaw
    return traj


#: Octavia RS engine for the speed-up (147 kW), otherwise the same car
SPEED_CHANGE_CAR = CarParams(max_power=147e3)


@lru_cache(maxsize=8)
def _speed_change_run(params: SpeedChangeParams) -> CarTrajectory:
    road = hilly_road(params.hill_height, 0)
    s0 = float(np.interp(0.0, road.path.xy[:, 0], road.path.s))
    from dataclasses import replace
    traj = _car.simulate(replace(SPEED_CHANGE_CAR, mu=params.mu), EspParams(), DriverParams(),
                         params.profile(), path=road.path, duration=params.duration, start_s=s0)
    return _on_road(traj, road)


@lru_cache(maxsize=4)
def _speed_change_world(hill_height: float, seed: int, color: tuple[int, int, int] = BLUE) -> World:
    from .scene import DEFAULT_SUN, add_car
    road = hilly_road(hill_height, 0)
    world = World(Sky(sun_direction=DEFAULT_SUN))
    world.add("ground", road.ground, kind="ground", closed=False)
    world.add("road", road.mesh, kind="road", closed=False)
    world.add("lane_markings", road.markings, kind="marking", closed=False)
    trees, houses = _hilly_clutter(road, seed)
    world.add("trees", trees, kind="tree", closed=False)
    world.add("buildings", houses, kind="building", closed=False)
    add_car(world, "car", color)
    world.meta.update({"scenario": "speed_change", "seed": int(seed), "hill_height": hill_height,
                       "road_width": ROAD_WIDTH})
    return world


def speed_change(params: SpeedChangeParams = SpeedChangeParams()) -> Scenario:
    """The hilly road with the sharp speed-up (blue car "car", ESP on, dry road)."""
    color = params.car_color if params.car_color is not None and params.car_model is None else BLUE
    world = _dress_followed(_speed_change_world(float(params.hill_height), int(params.seed), tuple(color)).copy(),
                            params)
    traj = _speed_change_run(params)
    sc = Scenario("speed_change", params, world, {"car": traj}, params.duration, "car",
                  road=hilly_road(params.hill_height, 0).path)
    sc.world_at(0.0)
    return sc


# ----------------------------------------------------------------------------- registry
SCENARIOS: dict[str, tuple[type, Callable[[Any], Scenario]]] = {
    "object_tracking": (ObjectTrackingParams, object_tracking),
    "two_cars": (TwoCarsParams, two_cars),
    "speed_change": (SpeedChangeParams, speed_change),
}


def scenario_names() -> list[str]:
    """The names :func:`get_scenario` knows."""
    return list(SCENARIOS)


def get_scenario(name: str, **params: Any) -> Scenario:
    """Build scenario ``name`` with its parameters (fields of its params dataclass)."""
    if name not in SCENARIOS:
        raise ValueError(f"unknown scenario {name!r}; allowed: {', '.join(SCENARIOS)}")
    cls, build = SCENARIOS[name]
    allowed = [f.name for f in fields(cls)]
    bad = [k for k in params if k not in allowed]
    if bad:
        raise ValueError(f"unknown parameter(s) {', '.join(map(repr, bad))} for scenario {name!r}; "
                         f"allowed: {', '.join(allowed)}")
    return build(cls(**params))
