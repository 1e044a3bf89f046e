"""The car: a single-track (bicycle) model with Pacejka tyres, a driver, and ESP.

MAT-Fly drove a Skoda Octavia through an ISO double lane change with Simulink's
vehicle model. This module rebuilds that car from textbook physics, small enough to
read in one sitting and fast enough (plain floats, fixed step) that a 33 s run takes
well under 1 % of real time.

Model (planar, body axes x forward, y left; world axes X along the road, Y left)
------------------------------------------------------------------------------
State ``(X, Y, psi, vx, vy, r)``: position (m), yaw (rad), body-frame velocity (m/s)
and yaw rate (rad/s). The two wheels of an axle are lumped into one (single-track):

    m (vx' - r vy) = Fxf cos(d) - Fyf sin(d) + Fxr - F_aero,x
    m (vy' + r vx) = Fxf sin(d) + Fyf cos(d) + Fyr - F_aero,y
    Iz r'          = a (Fxf sin(d) + Fyf cos(d)) - b Fyr + Mz_esp

Tyres: Pacejka's magic formula per axle, ``Fy0 = -D sin(C atan(B al - E (B al - atan(B al))))``
with peak ``D = mu Fz`` and ``B C D`` = the axle's cornering stiffness (scaled with load),
slip angle ``al = atan(v_lat / |v_long|)`` in the wheel frame. Combined slip: the
longitudinal force (drive, brakes) is capped at ``mu Fz`` and the lateral force is scaled
by ``sqrt(1 - (Fx / mu Fz)^2)`` (friction circle), so ``|F| <= mu Fz`` always. Axle loads
include the longitudinal load transfer ``m ax h / L``; the lateral load transfer
``m ay h / t`` (split by the roll-stiffness share) lowers an axle's peak force by
``k (2 dFz / Fz)^2`` through the tyres' load sensitivity ``k`` - the lighter rear axle
loses more, which is what lets the car oversteer at the limit. Aerodynamic drag
``0.5 rho CdA |v| v`` and rolling resistance ``c_rr Fz`` oppose the motion. Drive is
front-wheel, limited by engine power; service brakes split 70/30 front/rear. Gravity
along a sloping road (3D paths) enters as ``-g sin(grade)`` along the car's x axis.

Integrator: classical RK4 at a fixed 10 ms step (the driver and the ESP run every step:
100 Hz, the loop rate of production ESP units), inputs held over the step. RK4 because the
tyre slip dynamics are fast at low speed (eigenvalues ~ (Cf + Cr) / (m vx) ~ 150 /s at
1 m/s): RK4's stability limit (|lambda dt| < 2.8) covers them at 10 ms, where explicit
Euler would need ~1 ms; below 1 m/s the slip-angle denominator is floored at 1 m/s (the
usual low-speed fix). A 2.5 ms run of the lane change agrees within 2 cm laterally and
0.2 m along the road (tests/test_car.py).

Driver
------
Steering: **pure pursuit** with a speed-scheduled look-ahead (``l_d = max(l_min, T v)``),
steering from the rear axle towards the path point ``l_d`` ahead: the curvature
``kappa = 2 sin(alpha) / l_d``, turned into a road-wheel angle with the steady-state
steering map ``delta = atan((L + K_us v^2) kappa)`` (the driver knows his car's linear
understeer), then a first-order steering lag (the driver's arm and the steering system)
and a steering-rate limit. Why pure pursuit: it is what a human
does (look ahead ~0.5 s, aim there), it has one geometric parameter, and - unlike Stanley
or a yaw-rate feedback law - it does not feed back the car's yaw rate, so it does not
secretly stabilise a car that is oversteering. Stabilising the car is the ESP's job, and
the ESP-on / ESP-off contrast below is only honest if the driver does not do it for them.

Speed: feed-forward of the profile's acceleration and of the resistances, plus PI on the
speed error; positive force -> front drive (power-limited), negative -> brakes.
When the car has lost the path (lateral error above ``lost_error`` or side-slip above
``lost_slip``) the driver gives up: wheels straight, brakes hard until the car stands.

ESP
---
A yaw-rate stability controller: reference ``r_ref = v delta / (L + K_us v^2)`` from the
steady-state linear bicycle model, limited to ``0.85 mu g / v`` (no more yaw rate than the
road can carry). The yaw-rate error beyond a dead band (plus a side-slip term above a
slip threshold) asks for a corrective yaw moment, produced by braking ONE wheel: the
outer front wheel against oversteer, the inner rear wheel against understeer, the brake
force saturated at what that wheel's share of the friction allows, with a 50 ms brake
build-up lag. While it brakes, the engine torque is cut.

Why the ESP-off car loses the path
----------------------------------
At 80 km/h the centre line through the ISO gates needs ~0.67 g. With the manoeuvre's road
friction (``LANE_CHANGE_MU`` = 0.78, a wet road) the last steering reversal (into the exit
lane) drives the rear axle past the peak of its tyre curve; the car oversteers, the
driver's pure pursuit (with its 80 ms lag) cannot catch the growing yaw, and the car spins
out after the exit gate, then brakes to a stop (x ~ 312 m, 4.8 m to the right, t ~ 28 s;
MAT-Fly: 313.8 m, 5.0 m, ~30 s). With ESP the outer front wheel is braked as soon as the yaw
rate overshoots its reference, which keeps the rear axle below saturation. No parameter
differs between the two runs except the ESP switch. The contrast holds for mu = 0.70-0.80;
on dry asphalt the ESP-off car keeps control in this closed-loop test (but spins in the
open-loop sine-with-dwell test of UN R140 / FMVSS 126, see the chapter).
"""
from __future__ import annotations

import bisect
import math
from dataclasses import dataclass, field, fields
from functools import lru_cache
from typing import Iterable, Sequence

import numpy as np
from numpy.typing import ArrayLike

from ..common.frames import euler_zyx_matrices, euler_zyx_pose

__all__ = [
    "G", "CarParams", "DriverParams", "EspParams", "SpeedProfile", "Gate", "GATES",
    "Path", "lane_change_centre_line", "lane_change_path", "CarTrajectory", "simulate",
    "double_lane_change", "gate_clearance", "magic_formula", "LANE_CHANGE_MU",
    "MATFLY_PROFILE", "START_X", "steady_state_yaw_rate",
]

#: gravity (m/s^2)
G = 9.81


def _p(default: float, unit: str, source: str):
    return field(default=default, metadata={"unit": unit, "source": source})


def _check_positive(name: str, value: float, what: str = "") -> None:
    if not (isinstance(value, (int, float, np.floating, np.integer)) and math.isfinite(value)
            and value > 0):
        raise ValueError(f"{name} must be a positive finite number{what}, got {value!r}")


# ----------------------------------------------------------------------------- parameters
@dataclass(frozen=True)
class CarParams:
    """An Octavia-sized front-wheel-drive saloon (SI units; see ``describe()``)."""

    mass: float = _p(1400.0, "kg", "Skoda Octavia II kerb mass ~1300 kg + driver and fuel")
    yaw_inertia: float = _p(2300.0, "kg m^2", "Iz ~ m k^2 with k ~ 1.28 m, typical C-segment value")
    a: float = _p(1.10, "m", "CoG to front axle; 58/42 static load split of a FWD saloon")
    b: float = _p(1.50, "m", "CoG to rear axle; a + b = 2.60 m (Octavia II 2.578, III 2.686 m)")
    track: float = _p(1.50, "m", "Octavia II track 1.541 m front / 1.514 m rear")
    cg_height: float = _p(0.55, "m", "typical saloon CoG height (load transfer)")
    roll_share_front: float = _p(0.5, "-", "front share of the roll stiffness (lateral load transfer)")
    load_sensitivity: float = _p(0.2, "-", "tyre friction drop per unit relative wheel-load change")
    cornering_front: float = _p(100e3, "N/rad", "front axle, effective (tyres + steering compliance)")
    cornering_rear: float = _p(110e3, "N/rad", "rear axle; gives K_us ~ 1.5 deg/g (mild understeer)")
    mu: float = _p(1.0, "-", "tyre-road friction, dry asphalt (LANE_CHANGE_MU for the manoeuvre)")
    shape_front: float = _p(1.3, "-", "Pacejka C, lateral (Pacejka 2012, Tyre and Vehicle Dynamics)")
    shape_rear: float = _p(1.3, "-", "Pacejka C, lateral")
    curvature_front: float = _p(-0.5, "-", "Pacejka E (E < 0: gentler fall past the peak)")
    curvature_rear: float = _p(-0.5, "-", "Pacejka E")
    drag_area: float = _p(0.64, "m^2", "Cd A: Cd 0.30 x frontal area 2.13 m^2 (Octavia II)")
    air_density: float = _p(1.2, "kg/m^3", "ISA sea level")
    rolling_resistance: float = _p(0.012, "-", "c_rr of passenger-car tyres on asphalt")
    max_power: float = _p(110e3, "W", "1.8 TSI engine, 118 kW minus driveline losses")
    max_steer: float = _p(0.60, "rad", "road-wheel lock ~34 deg")
    brake_front_share: float = _p(0.7, "-", "service brake force on the front axle (typical 70/30)")
    length: float = _p(4.7, "m", "footprint length (Octavia II 4.57 m, mirrors/bumpers rounded up)")
    width: float = _p(1.8, "m", "footprint width (Octavia II 1.769 m)")

    def __post_init__(self) -> None:
        _check_positive("mass", self.mass, " (kg)")
        _check_positive("yaw_inertia", self.yaw_inertia, " (kg m^2)")
        if not (math.isfinite(self.a) and math.isfinite(self.b) and self.a + self.b > 0):
            raise ValueError(f"wheelbase a + b must be positive, got a={self.a!r} + b={self.b!r} "
                             f"= {self.a + self.b!r} m")
        for name in ("a", "b"):
            _check_positive(name, getattr(self, name),
                            " (m; the CoG must lie between the axles, wheelbase a + b > 0)")
        if not (math.isfinite(self.mu) and self.mu > 0):
            raise ValueError(f"friction mu must be > 0, got {self.mu!r}")
        for name in ("track", "cg_height", "cornering_front", "cornering_rear", "shape_front",
                     "shape_rear", "drag_area", "air_density", "max_power", "max_steer",
                     "length", "width"):
            _check_positive(name, getattr(self, name))
        for name in ("shape_front", "shape_rear"):
            if getattr(self, name) >= 2.0:
                raise ValueError(f"{name} (Pacejka C) must be in (0, 2), got {getattr(self, name)!r}")
        for name in ("curvature_front", "curvature_rear"):
            if not getattr(self, name) < 1.0:
                raise ValueError(f"{name} (Pacejka E) must be < 1, got {getattr(self, name)!r}")
        if not 0.0 <= self.rolling_resistance < 0.1:
            raise ValueError(f"rolling_resistance must be in [0, 0.1), got {self.rolling_resistance!r}")
        if not 0.0 <= self.roll_share_front <= 1.0:
            raise ValueError(f"roll_share_front must be in [0, 1], got {self.roll_share_front!r}")
        if not 0.0 <= self.load_sensitivity < 1.0:
            raise ValueError(f"load_sensitivity must be in [0, 1), got {self.load_sensitivity!r}")
        if not 0.0 <= self.brake_front_share <= 1.0:
            raise ValueError(f"brake_front_share must be in [0, 1], got {self.brake_front_share!r}")

    @property
    def wheelbase(self) -> float:
        """L = a + b (m)."""
        return self.a + self.b

    @property
    def static_loads(self) -> tuple[float, float]:
        """Static axle loads (Fz_front, Fz_rear) in N."""
        L = self.wheelbase
        return self.mass * G * self.b / L, self.mass * G * self.a / L

    @property
    def understeer_gradient(self) -> float:
        """K_us = m (b / Cf - a / Cr) / L in rad/(m/s^2) (> 0: understeer)."""
        return self.mass * (self.b / self.cornering_front - self.a / self.cornering_rear) / self.wheelbase

    def describe(self) -> list[tuple[str, float, str, str]]:
        """(name, value, unit, source) for every parameter."""
        return [(f.name, getattr(self, f.name), f.metadata["unit"], f.metadata["source"])
                for f in fields(self)]


@dataclass(frozen=True)
class DriverParams:
    """Pure-pursuit steering, PI speed control, and the give-up rule."""

    lookahead_time: float = _p(0.4, "s", "look-ahead distance = time x speed (a test driver's short preview)")
    lookahead_min: float = _p(4.0, "m", "look-ahead floor at low speed")
    steer_lag: float = _p(0.08, "s", "first-order lag: driver's arm + steering system (neuromuscular ~0.1 s)")
    steer_rate_max: float = _p(1.0, "rad/s", "road-wheel rate (~900 deg/s at the hand wheel)")
    speed_kp: float = _p(1.0, "1/s", "speed error -> acceleration gain")
    speed_ki: float = _p(0.2, "1/s^2", "speed error integral gain")
    lost_error: float = _p(2.0, "m", "lateral error at which the driver gives up")
    lost_slip: float = _p(0.30, "rad", "side-slip (~17 deg) at which the driver gives up (a spin)")
    panic_decel: float = _p(0.8, "-", "brake demand after giving up, fraction of mu g")

    def __post_init__(self) -> None:
        for f in fields(self):
            _check_positive(f.name, getattr(self, f.name), f" ({f.metadata['unit']})")


@dataclass(frozen=True)
class EspParams:
    """Yaw-rate stability controller acting by single-wheel braking."""

    enabled: bool = True
    k_yaw: float = _p(40000.0, "N m s/rad", "yaw-rate error -> yaw moment gain")
    k_slip: float = _p(60000.0, "N m/rad", "side-slip excess -> yaw moment gain")
    deadband: float = _p(0.015, "rad/s", "yaw-rate error ignored (sensor noise, normal driving)")
    slip_threshold: float = _p(0.05, "rad", "side-slip above which the slip term acts (~3 deg)")
    ref_limit: float = _p(0.85, "-", "reference yaw rate limited to ref_limit * mu g / v")
    brake_share: float = _p(0.9, "-", "max brake force on one wheel, fraction of its mu Fz")
    brake_lag: float = _p(0.05, "s", "hydraulic brake build-up time constant")

    def __post_init__(self) -> None:
        for f in fields(self):
            if f.name != "enabled":
                _check_positive(f.name, getattr(self, f.name), f" ({f.metadata['unit']})")


@dataclass(frozen=True, init=False)
class SpeedProfile:
    """Piecewise-linear speed (m/s) against time (s), held after the last point."""

    times: tuple[float, ...]
    speeds: tuple[float, ...]

    def __init__(self, times: ArrayLike, speeds: ArrayLike) -> None:
        t = np.asarray(times, dtype=float).reshape(-1)
        v = np.asarray(speeds, dtype=float).reshape(-1)
        if t.shape != v.shape or len(t) < 1:
            raise ValueError(f"times and speeds need the same non-zero length, got {len(t)} and {len(v)}")
        if not (np.all(np.isfinite(t)) and np.all(np.isfinite(v))):
            raise ValueError(f"speed profile must be finite, got times={t.tolist()} speeds={v.tolist()}")
        if np.any(np.diff(t) <= 0):
            i = int(np.argmax(np.diff(t) <= 0))
            raise ValueError(f"speed profile times must be strictly increasing, got {t.tolist()} "
                             f"(t[{i}]={t[i]!r} >= t[{i + 1}]={t[i + 1]!r})")
        if np.any(v < 0):
            raise ValueError(f"speeds must be >= 0 m/s, got {v.tolist()}")
        object.__setattr__(self, "times", tuple(float(x) for x in t))
        object.__setattr__(self, "speeds", tuple(float(x) for x in v))

    def speed(self, t: ArrayLike) -> np.ndarray | float:
        """Profile speed at time(s) t (m/s)."""
        out = np.interp(t, self.times, self.speeds)
        return float(out) if np.ndim(out) == 0 else out

    def acceleration(self, t: float) -> float:
        """Slope of the segment containing t (m/s^2); 0 outside the profile."""
        ts, vs = self.times, self.speeds
        if t < ts[0] or t >= ts[-1]:
            return 0.0
        i = int(np.searchsorted(ts, t, side="right")) - 1
        return (vs[i + 1] - vs[i]) / (ts[i + 1] - ts[i])

    def distance(self, t: ArrayLike) -> np.ndarray | float:
        """Distance (m) covered from time 0 at the profile speed (exact for piecewise linear)."""
        t = np.asarray(t, dtype=float)
        knots = np.array(self.times)
        grid = np.unique(np.concatenate([[0.0], knots[knots > 0], np.atleast_1d(t).ravel()]))
        v = np.interp(grid, self.times, self.speeds)
        cum = np.concatenate([[0.0], np.cumsum(np.diff(grid) * (v[1:] + v[:-1]) / 2)])
        out = np.interp(t, grid, cum)
        return float(out) if np.ndim(out) == 0 else out

    def scaled_top(self, top_speed: float) -> "SpeedProfile":
        """The same profile with its final (top) speed set to ``top_speed`` and the points in
        between scaled so the shape stays."""
        _check_positive("top_speed", top_speed, " (m/s)")
        k = top_speed / max(self.speeds[-1], 1e-9)
        return SpeedProfile(self.times, [v * k for v in self.speeds])


#: MAT-Fly's speed profile (matfly-facts.md): rest, 3.75 m/s at 5 s, 13.7 m/s at 15 s,
#: 22.2 m/s (80 km/h) from 21 s.
MATFLY_PROFILE = SpeedProfile([0.0, 5.0, 15.0, 21.0], [0.0, 3.75, 13.7, 22.2])

#: Start position (m) of the car: chosen so that at MAT-Fly's speed profile it passes
#: x = 143 m at t = 18.4 s and x = 436.9 m at 32 s, as MAT-Fly's car does.
START_X = -8.4

#: Road friction of the double lane change: a wet road. Chosen so that 80 km/h through
#: the ISO gates is at the friction limit: over mu = 0.70 ... 0.80 the ESP-off car spins
#: after the last steering reversal and the ESP-on car passes every gate; 0.78 puts the
#: ESP-off car's stop at x ~ 312 m, ~4.8 m to the side, next to MAT-Fly's 313.8 m / 5.0 m.
#: On dry asphalt (mu = 1) the ESP-off car keeps control (side-slip < 4 deg) but clips
#: the exit gate.
LANE_CHANGE_MU = 0.78


# ----------------------------------------------------------------------------- the gates
@dataclass(frozen=True)
class Gate:
    """A cone gate: x range (m), lateral centre y (m, + = left), width (m)."""

    x_from: float
    x_to: float
    centre: float
    width: float

    @property
    def left(self) -> float:
        return self.centre + self.width / 2

    @property
    def right(self) -> float:
        return self.centre - self.width / 2


#: matfly-facts.md "The scene" (ISO 3888-1 style double lane change).
_FACT_GATES = (Gate(143.408, 158.408, 0.0, 2.72), Gate(188.408, 213.408, 3.5, 2.92),
               Gate(238.408, 268.408, 0.0, 3.12))


def _gates_from_scene() -> tuple[Gate, ...]:
    """The gates of matfly_core.scenario.scene when that module offers them, else the facts' table."""
    try:
        from .scene import GATES as scene_gates  # noqa: PLC0415
    except Exception:  # noqa: BLE001 - scene not written / not importable: use the facts
        return _FACT_GATES
    out = []
    try:
        for g in scene_gates:
            if isinstance(g, dict):
                vals = [g.get(k) for k in ("x_from", "x_to", "centre", "width")]
                if None in vals:
                    vals = [g.get(k) for k in ("x0", "x1", "y", "width")]
            elif isinstance(g, (tuple, list)) and not hasattr(g, "_fields"):
                vals = list(g)[:4]
            else:
                def grab(*names):
                    for n in names:
                        if hasattr(g, n):
                            return getattr(g, n)
                    raise AttributeError(names)
                vals = [grab("x_from", "x0", "start"), grab("x_to", "x1", "end"),
                        grab("centre", "center", "y", "lateral_centre", "y_center", "y_centre"),
                        grab("width")]
            out.append(Gate(*(float(v) for v in vals)))
    except Exception:  # noqa: BLE001 - unknown layout: the facts hold
        return _FACT_GATES
    if len(out) != 3 or any(abs(a.x_from - b.x_from) > 1e-6 or abs(a.width - b.width) > 1e-6
                            for a, b in zip(out, _FACT_GATES)):
        return _FACT_GATES
    return tuple(out)


GATES: tuple[Gate, ...] = _gates_from_scene()


# ----------------------------------------------------------------------------- the path
#: Centre-line design (x in m, y in m): hold, cosine transition, hold, ... The transitions
#: start inside a gate and end inside the next one, using the gates' slack so that the
#: lateral acceleration of the path stays below ~0.7 g at 80 km/h (a straight-line
#: interpolation between gate centres would need ~1 g).
CENTRE_LINE_KNOTS = ((151.0, 0.0), (191.0, 3.5), (207.0, 3.5), (243.0, 0.0))


def lane_change_centre_line(x: ArrayLike, knots: Sequence[tuple[float, float]] = CENTRE_LINE_KNOTS
                            ) -> np.ndarray:
    """Lateral position y(x) (m) of the double-lane-change centre line: constant between
    knots' pairs, half-cosine transitions (continuous slope) from knot to knot."""
    x = np.asarray(x, dtype=float)
    y = np.full_like(x, knots[0][1])
    for (x0, y0), (x1, y1) in zip(knots[:-1], knots[1:]):
        s = np.clip((x - x0) / (x1 - x0), 0.0, 1.0)
        inside = x >= x0
        y = np.where(inside, y0 + (y1 - y0) * 0.5 * (1.0 - np.cos(np.pi * s)), y)
    return y


class Path:
    """A planar path resampled at uniform arc length (s in m), with optional height z(s)
    and cross slope (bank, rad) for 3D roads. Lateral error is + to the left."""

    def __init__(self, xy: ArrayLike, ds: float = 0.5, z: ArrayLike | None = None,
                 bank: ArrayLike | None = None) -> None:
        xy = np.asarray(xy, dtype=float)
        if xy.ndim != 2 or xy.shape[1] != 2 or len(xy) < 2 or not np.all(np.isfinite(xy)):
            raise ValueError(f"path points must be a finite (N>=2, 2) array, got shape {xy.shape}")
        seg = np.hypot(*np.diff(xy, axis=0).T)
        if np.any(seg <= 0):
            raise ValueError("path points must be distinct (zero-length segment found)")
        s_raw = np.concatenate([[0.0], np.cumsum(seg)])
        n = max(int(math.ceil(s_raw[-1] / ds)), 1)
        self.s = np.linspace(0.0, s_raw[-1], n + 1)
        self.ds = float(self.s[1] - self.s[0])
        self.xy = np.c_[np.interp(self.s, s_raw, xy[:, 0]), np.interp(self.s, s_raw, xy[:, 1])]
        self.z = (np.zeros_like(self.s) if z is None
                  else np.interp(self.s, s_raw, np.asarray(z, dtype=float)))
        self.bank = (np.zeros_like(self.s) if bank is None
                     else np.interp(self.s, s_raw, np.asarray(bank, dtype=float)))
        d = np.gradient(self.xy, self.ds, axis=0)
        self.heading = np.unwrap(np.arctan2(d[:, 1], d[:, 0]))
        self.grade = np.gradient(self.z, self.ds)  # dz/ds
        self.length = float(self.s[-1])
        self._x = self.xy[:, 0].tolist()
        self._y = self.xy[:, 1].tolist()
        self._grade = self.grade.tolist()

    def point_at(self, s: float) -> tuple[float, float]:
        """(x, y) at arc length s (clamped to the path)."""
        u = min(max(s / self.ds, 0.0), len(self._x) - 1.000001)
        i = int(u)
        f = u - i
        return (self._x[i] + f * (self._x[i + 1] - self._x[i]),
                self._y[i] + f * (self._y[i + 1] - self._y[i]))

    def project(self, x: float, y: float, hint: int = 0) -> tuple[float, float, int]:
        """(s, lateral error, segment index) of the point nearest to (x, y), searching
        from segment ``hint`` (local search: the car moves < 1 segment per call)."""
        X, Y = self._x, self._y
        n = len(X) - 1
        i = min(max(hint, 0), n - 1)
        direction = 0  # walk one way only (a point near a corner may fall between segments)
        for _ in range(n):  # walk to the segment whose foot point lies inside it
            dx, dy = X[i + 1] - X[i], Y[i + 1] - Y[i]
            u = ((x - X[i]) * dx + (y - Y[i]) * dy) / (dx * dx + dy * dy)
            if u > 1.0 and i < n - 1 and direction >= 0:
                i += 1
                direction = 1
            elif u < 0.0 and i > 0 and direction <= 0:
                i -= 1
                direction = -1
            else:
                break
        px, py = X[i] + u * dx, Y[i] + u * dy
        seg = math.sqrt(dx * dx + dy * dy)
        lat = (dx * (y - py) - dy * (x - px)) / seg
        return (i + u) * self.ds, lat, i

    def grade_at(self, s: float) -> float:
        """dz/ds at arc length s."""
        u = min(max(s / self.ds, 0.0), len(self._x) - 1.000001)
        i = int(u)
        return self._grade[i] + (u - i) * (self._grade[i + 1] - self._grade[i])


@lru_cache(maxsize=4)
def lane_change_path(x_from: float = -60.0, x_to: float = 700.0) -> Path:
    """The double-lane-change centre line as a :class:`Path` (x from ``x_from`` to ``x_to``)."""
    x = np.arange(x_from, x_to + 0.25, 0.25)
    return Path(np.c_[x, lane_change_centre_line(x)], ds=0.5)


# ----------------------------------------------------------------------------- tyres
def magic_formula(alpha: ArrayLike, Fz: ArrayLike, cornering: float, mu: float,
                  C: float = 1.3, E: float = -0.5, Fz0: float | None = None) -> np.ndarray:
    """Lateral tyre force (N) at slip angle(s) alpha (rad), Pacejka's magic formula.

    D = mu Fz, B = cornering / (C D0) (cornering stiffness ``cornering`` N/rad at the
    load Fz0, scaled in proportion to the load). The force opposes the slip: F(alpha) < 0
    for alpha > 0.
    """
    Fz = np.asarray(Fz, dtype=float)
    Fz0 = Fz if Fz0 is None else Fz0
    B = cornering / (C * mu * np.asarray(Fz0, dtype=float))
    ba = B * np.asarray(alpha, dtype=float)
    return -mu * Fz * np.sin(C * np.arctan(ba - E * (ba - np.arctan(ba))))


def steady_state_yaw_rate(params: CarParams, speed: float, steer: float) -> float:
    """Linear bicycle model at steady state: r = v delta / (L + K_us v^2) (rad/s)."""
    return speed * steer / (params.wheelbase + params.understeer_gradient * speed ** 2)


# ----------------------------------------------------------------------------- trajectory
@dataclass
class CarTrajectory:
    """A recorded car run; every array has one value per time step.

    t (s); x, y, z (m, world); yaw, pitch, roll (rad, pose = Rz(yaw) Ry(pitch) Rx(roll));
    speed (m/s, |v|); steer (rad, road wheel); yaw_rate (rad/s); slip (side-slip angle
    atan(vy / vx), rad); lateral_error (m, + left of the path); esp_moment (N m);
    fx_front / fy_front / fz_front and fx_rear / fy_rear / fz_rear (N, tyre forces in the
    wheel frame and axle loads); drive (N, wheel drive force); lost_time (s, when the
    driver gave up, or None).
    """

    t: np.ndarray
    x: np.ndarray
    y: np.ndarray
    yaw: np.ndarray
    speed: np.ndarray
    steer: np.ndarray
    yaw_rate: np.ndarray
    slip: np.ndarray
    lateral_error: np.ndarray
    esp_moment: np.ndarray
    fx_front: np.ndarray
    fy_front: np.ndarray
    fz_front: np.ndarray
    fx_rear: np.ndarray
    fy_rear: np.ndarray
    fz_rear: np.ndarray
    drive: np.ndarray
    vx: np.ndarray
    vy: np.ndarray
    mu: float
    params: CarParams
    esp_enabled: bool
    lost_time: float | None = None
    z: np.ndarray | None = None
    pitch: np.ndarray | None = None
    roll: np.ndarray | None = None

    def __post_init__(self) -> None:
        n = len(self.t)
        for name in ("z", "pitch", "roll"):
            if getattr(self, name) is None:
                setattr(self, name, np.zeros(n))

    @property
    def duration(self) -> float:
        return float(self.t[-1] - self.t[0])

    def _interp(self, arr: np.ndarray, t: ArrayLike) -> np.ndarray:
        return np.interp(t, self.t, arr)

    def position(self, t: ArrayLike) -> np.ndarray:
        """Footprint-centre position (3,) or (N, 3) in metres at time(s) t (clamped)."""
        t_arr = np.asarray(t, dtype=float)
        p = np.stack([self._interp(self.x, t_arr), self._interp(self.y, t_arr),
                      self._interp(self.z, t_arr)], axis=-1)
        return p

    def _unwrapped_yaw(self) -> np.ndarray:
        """``np.unwrap(self.yaw)``, computed once per yaw array (the poses ask for it every frame)."""
        cached = self.__dict__.get("_yaw_unwrapped")
        if cached is None or cached[0] is not self.yaw:
            cached = (self.yaw, np.unwrap(self.yaw))
            self.__dict__["_yaw_unwrapped"] = cached
        return cached[1]

    def poses(self, times: ArrayLike) -> np.ndarray:
        """World-from-car poses (N, 4, 4) at the given times (interpolated, yaw unwrapped)."""
        t = np.atleast_1d(np.asarray(times, dtype=float))
        yaw = self._interp(self._unwrapped_yaw(), t)
        pitch = self._interp(self.pitch, t)
        roll = self._interp(self.roll, t)
        T = np.zeros((len(t), 4, 4))
        T[:, :3, :3] = euler_zyx_matrices(roll, pitch, yaw)
        T[:, :3, 3] = self.position(t)
        T[:, 3, 3] = 1.0
        return T

    def pose(self, t: float) -> np.ndarray:
        """World-from-car pose (4x4) at time t: origin at the footprint centre on the road,
        x forward, z up (what ``World.set_pose`` and the viewer take).

        The same numbers as ``poses([t])[0]``, computed in plain floats (the loop asks for a
        pose every frame, and one ``np.interp`` per channel costs more than the whole
        interpolation): the sample is found by bisection and each channel interpolated with
        ``np.interp``'s own formula, ``slope * (t - t_j) + f_j``."""
        t = float(t)
        cached = self.__dict__.get("_pose_lists")
        if cached is None or cached[0] is not self.yaw or cached[1] is not self.x:
            chans = (self.x, self.y, self.z, self._unwrapped_yaw(), self.pitch, self.roll)
            cached = (self.yaw, self.x, self.t.tolist(), [np.asarray(c, float).tolist() for c in chans])
            self.__dict__["_pose_lists"] = cached
        ts, chans = cached[2], cached[3]
        if t != t:
            raise ValueError(f"time must be a number (s), got {t!r}")
        j = bisect.bisect_right(ts, t) - 1
        if j < 0:
            vals = [c[0] for c in chans]
        elif j >= len(ts) - 1 or ts[j] == t:
            vals = [c[j] for c in chans]
        else:
            t0, t1, vals = ts[j], ts[j + 1], []
            for c in chans:
                slope = (c[j + 1] - c[j]) / (t1 - t0)
                v = slope * (t - t0) + c[j]
                if v != v:                                  # np.interp's fallbacks
                    v = slope * (t - t1) + c[j + 1]
                    if v != v and c[j] == c[j + 1]:
                        v = c[j]
                vals.append(v)
        x, y, z, yaw, pitch, roll = vals
        return euler_zyx_pose(x, y, z, roll, pitch, yaw)

    def footprint(self, t: ArrayLike | None = None) -> np.ndarray:
        """Footprint corners (N, 4, 2) in world x, y (front-left, front-right, rear-right,
        rear-left) at the recorded steps or at times t."""
        if t is None:
            x, y, yaw = self.x, self.y, self.yaw
        else:
            t = np.atleast_1d(np.asarray(t, dtype=float))
            x, y, yaw = self._interp(self.x, t), self._interp(self.y, t), self._interp(np.unwrap(self.yaw), t)
        hl, hw = self.params.length / 2, self.params.width / 2
        local = np.array([[hl, hw], [hl, -hw], [-hl, -hw], [-hl, hw]])
        c, s = np.cos(yaw)[:, None], np.sin(yaw)[:, None]
        X = x[:, None] + c * local[:, 0] - s * local[:, 1]
        Y = y[:, None] + s * local[:, 0] + c * local[:, 1]
        return np.stack([X, Y], axis=-1)

    def kinetic_energy(self) -> np.ndarray:
        """1/2 m (vx^2 + vy^2) + 1/2 Iz r^2 at each step (J)."""
        p = self.params
        return 0.5 * p.mass * (self.vx ** 2 + self.vy ** 2) + 0.5 * p.yaw_inertia * self.yaw_rate ** 2

    def at(self, t: float, name: str) -> float:
        """Value of the array ``name`` at time t (interpolated)."""
        return float(np.interp(t, self.t, getattr(self, name)))

    def summary(self) -> dict:
        """Headline figures of a lane-change run (gate clearance, peak offset, ...)."""
        clear = gate_clearance(self)
        i_peak = int(np.argmax(self.y))
        return {
            "esp": self.esp_enabled, "mu": self.mu,
            "gate_clearance_m": [round(c, 3) for c in clear],
            "passes_gates": bool(min(clear) > 0),
            "peak_offset_m": float(self.y[i_peak]), "peak_offset_t": float(self.t[i_peak]),
            "max_abs_lateral_error_m": float(np.max(np.abs(self.lateral_error))),
            "max_abs_slip_deg": float(np.degrees(np.max(np.abs(self.slip)))),
            "lost_time_s": self.lost_time,
            "end_x_m": float(self.x[-1]), "end_y_m": float(self.y[-1]),
            "end_speed_mps": float(self.speed[-1]),
        }


def gate_clearance(traj: CarTrajectory, gates: Iterable[Gate] | None = None) -> list[float]:
    """Smallest distance (m) between the car's footprint and either edge of each gate while
    the footprint overlaps the gate's x range; negative = the footprint crossed an edge.

    The footprint rectangle is clipped to the gate's x strip exactly: the extreme y of the
    clipped polygon lies at a corner inside the strip or where a side meets x = x_from /
    x_to. A car that never reaches a gate gets -inf.
    """
    gates = GATES if gates is None else tuple(gates)
    corners = traj.footprint()  # (N, 4, 2)
    P0 = corners
    P1 = np.roll(corners, -1, axis=1)
    out = []
    for g in gates:
        cand_y, valid = [], []
        inside = (P0[..., 0] >= g.x_from) & (P0[..., 0] <= g.x_to)
        cand_y.append(P0[..., 1])
        valid.append(inside)
        for xl in (g.x_from, g.x_to):
            dx = P1[..., 0] - P0[..., 0]
            with np.errstate(divide="ignore", invalid="ignore"):
                u = (xl - P0[..., 0]) / dx
            ok = (u >= 0) & (u <= 1) & np.isfinite(u)
            cand_y.append(np.where(ok, P0[..., 1] + u * (P1[..., 1] - P0[..., 1]), 0.0))
            valid.append(ok)
        Yc = np.concatenate(cand_y, axis=1)
        V = np.concatenate(valid, axis=1)
        if not V.any():
            out.append(float("-inf"))
            continue
        ymax = np.where(V, Yc, -np.inf).max()
        ymin = np.where(V, Yc, np.inf).min()
        out.append(float(min(g.left - ymax, ymin - g.right)))
    return out


# ----------------------------------------------------------------------------- simulation
def simulate(params: CarParams = CarParams(), esp: EspParams | bool = True,
             driver: DriverParams = DriverParams(), profile: SpeedProfile = MATFLY_PROFILE,
             path: Path | None = None, duration: float = 33.0, dt: float = 0.01,
             start_s: float | None = None, steer: "callable | None" = None,
             initial_speed: float = 0.0) -> CarTrajectory:
    """Drive the car along ``path`` (default: the double lane change) at ``profile``.

    The car starts at rest on the path at arc length ``start_s`` (default: x = START_X for
    the lane change, else 0), aligned with it. The driver and the ESP run every step
    (``dt`` = 10 ms: 100 Hz, the loop rate of production ESP units), the dynamics are
    integrated with RK4 over the step with the inputs held. Returns a
    :class:`CarTrajectory` with one sample per step. Deterministic (no random input).

    steer: optional open-loop steering ``steer(t) -> road-wheel angle (rad)`` that replaces
        the pure-pursuit driver (for model checks: steady-state circles, sine-with-dwell).
    initial_speed: start already rolling at this speed (m/s) instead of at rest.
    """
    if isinstance(esp, bool):
        esp = EspParams(enabled=esp)
    if not isinstance(params, CarParams):
        raise ValueError(f"params must be a CarParams, got {type(params).__name__}")
    _check_positive("duration", duration, " (s)")
    _check_positive("dt", dt, " (s)")
    if dt > 0.02:
        raise ValueError(f"dt must be <= 0.02 s for the tyre dynamics, got {dt!r}")
    if path is None:
        path = lane_change_path()
        if start_s is None:
            start_s = START_X - float(path.xy[0, 0])
    start_s = 0.0 if start_s is None else float(start_s)
    if not 0.0 <= start_s < path.length:
        raise ValueError(f"start_s must be in [0, {path.length:.1f}) m, got {start_s!r}")

    p = params
    m, Iz, a, b, L, h = p.mass, p.yaw_inertia, p.a, p.b, p.wheelbase, p.cg_height
    im, iIz = 1.0 / m, 1.0 / p.yaw_inertia
    mu = p.mu
    Fzf0, Fzr0 = p.static_loads
    Bf = p.cornering_front / (p.shape_front * mu * Fzf0)
    Br = p.cornering_rear / (p.shape_rear * mu * Fzr0)
    Cf_, Cr_, Ef, Er = p.shape_front, p.shape_rear, p.curvature_front, p.curvature_rear
    k_aero = 0.5 * p.air_density * p.drag_area
    crr = p.rolling_resistance
    half_track = p.track / 2
    K_us = p.understeer_gradient
    V_MIN = 1.0  # m/s, slip-angle denominator floor
    V_SIGN = 0.3  # m/s, smooth sign of brake / rolling forces
    sin, cos, atan, atan2, sqrt, tanh = math.sin, math.cos, math.atan, math.atan2, math.sqrt, math.tanh
    prof_t, prof_v = list(profile.times), list(profile.speeds)
    from bisect import bisect_right

    # inputs held over a step (read by forces() through the closure)
    cd = 1.0; sd = 0.0; fx_drive = 0.0; fzf = Fzf0; fzr = Fzr0; mz_extra = 0.0
    lim_f = mu * Fzf0; lim_r = mu * Fzr0
    brake_f = 0.0; brake_r = 0.0

    def forces(vx, vy, r):
        """Body-frame force/moment sums and the tyre forces (wheel frame) at a state."""
        vyf = vy + a * r
        vlf = vx * cd + vyf * sd
        vtf = vyf * cd - vx * sd
        vtr = vy - b * r
        fxf = fx_drive - (brake_f + crr * fzf) * tanh(vlf / V_SIGN)
        fxr = -(brake_r + crr * fzr) * tanh(vx / V_SIGN)
        if fxf > lim_f:
            fxf = lim_f
        elif fxf < -lim_f:
            fxf = -lim_f
        if fxr < -lim_r:
            fxr = -lim_r
        elif fxr > lim_r:
            fxr = lim_r
        avf = abs(vlf)
        x_f = Bf * atan(vtf / (avf if avf > V_MIN else V_MIN))
        avr = abs(vx)
        x_r = Br * atan(vtr / (avr if avr > V_MIN else V_MIN))
        rf = fxf / lim_f
        rr = fxr / lim_r
        fyf = -lim_f * sin(Cf_ * atan(x_f - Ef * (x_f - atan(x_f)))) * sqrt(1.0 - rf * rf if rf * rf < 1.0 else 0.0)
        fyr = -lim_r * sin(Cr_ * atan(x_r - Er * (x_r - atan(x_r)))) * sqrt(1.0 - rr * rr if rr * rr < 1.0 else 0.0)
        kv = k_aero * sqrt(vx * vx + vy * vy)
        lat_f = fxf * sd + fyf * cd
        return (fxf * cd - fyf * sd + fxr - kv * vx, lat_f + fyr - kv * vy,
                a * lat_f - b * fyr + mz_extra, fxf, fyf, fxr, fyr)

    # initial state: on the path, at rest, aligned
    X, Y = path.point_at(start_s)
    psi = float(np.interp(start_s, path.s, path.heading))
    _check_positive("initial_speed + 1", initial_speed + 1.0, " (initial_speed must be >= 0 m/s)")
    vx, vy, r = float(initial_speed), 0.0, 0.0
    n_steps = int(round(duration / dt))
    delta = 0.0
    esp_brake = 0.0  # actual (lagged) ESP brake force on the chosen wheel (N)
    esp_front, esp_side = True, 1.0
    v_int = 0.0
    ax_f = 0.0  # filtered longitudinal acceleration for the load transfer
    lost_time = None
    stopped = False
    _, lat_err, hint = path.project(X, Y, int(start_s / path.ds))
    grade_on = bool(np.any(path.grade != 0))
    heading_list = path.heading.tolist()
    a_brake = math.exp(-dt / esp.brake_lag)
    a_steer = math.exp(-dt / driver.steer_lag)
    a_ax = min(dt / 0.05, 1.0)
    ay_f = 0.0  # filtered lateral acceleration for the lateral load transfer
    k_ls, share_f = p.load_sensitivity, p.roll_share_front
    lt_gain = m * h / p.track  # total lateral load transfer per m/s^2 (N s^2/m)
    step_max = driver.steer_rate_max * dt
    # parameters as plain locals (attribute look-ups cost in the loop)
    lost_error, lost_slip = driver.lost_error, driver.lost_slip
    la_min, la_time = driver.lookahead_min, driver.lookahead_time
    max_steer, max_power = p.max_steer, p.max_power
    kp_v, ki_v = driver.speed_kp, driver.speed_ki
    esp_on, esp_ref, esp_db, esp_sth = esp.enabled, esp.ref_limit * mu * G, esp.deadband, esp.slip_threshold
    k_yaw, k_slip, esp_share = esp.k_yaw, esp.k_slip, esp.brake_share / 2
    fz_min = 0.05 * m * G
    n_prof = len(prof_t)
    project, point_at = path.project, path.point_at
    pi, two_pi = math.pi, 2.0 * math.pi
    h2 = dt / 2
    h6 = dt / 6
    rec: list[tuple] = []
    ap = rec.append

    for k in range(n_steps + 1):
        t = k * dt
        v = sqrt(vx * vx + vy * vy)
        c, s = cos(psi), sin(psi)
        # --- where are we on the path
        s_c, lat_err, hint = project(X, Y, hint)
        beta = atan2(vy, vx) if v > 0.5 else 0.0
        if lost_time is None and steer is None and (abs(lat_err) > lost_error or abs(beta) > lost_slip):
            lost_time = t
        if k == n_steps:
            fr = forces(vx, vy, r)
            ap((t, X, Y, psi, v, delta, r, beta, lat_err, mz_extra, fr[3], fr[4],
                fzf, fr[5], fr[6], fzr, fx_drive, vx, vy))
            break
        # --- steering: pure pursuit from the rear axle
        if steer is not None:
            delta_cmd = float(steer(t))
        elif lost_time is None:
            xr, yr = X - b * c, Y - b * s
            ld = la_time * v
            if ld < la_min:
                ld = la_min
            gx, gy = point_at(s_c - b + ld)
            dxg, dyg = gx - xr, gy - yr
            alpha = atan2(dyg, dxg) - psi
            alpha = (alpha + pi) % two_pi - pi
            d = sqrt(dxg * dxg + dyg * dyg) + 1e-9
            # pure pursuit curvature 2 sin(alpha) / d, mapped to a steering angle with the
            # steady-state (understeer) steering map delta = (L + K_us v^2) kappa
            delta_cmd = atan((L + K_us * v * v) * 2.0 * sin(alpha) / d)
        else:
            delta_cmd = 0.0
        if delta_cmd > max_steer:
            delta_cmd = max_steer
        elif delta_cmd < -max_steer:
            delta_cmd = -max_steer
        dd = (1 - a_steer) * (delta_cmd - delta)
        delta += step_max if dd > step_max else (-step_max if dd < -step_max else dd)
        cd, sd = cos(delta), sin(delta)
        # --- slope (3D roads): gravity along the car's x axis (m/s^2)
        g_along = 0.0
        if grade_on:
            gr = path.grade_at(s_c)
            u_ = min(max(s_c / path.ds, 0.0), len(heading_list) - 1.000001)
            hd = heading_list[int(u_)]
            g_along = -G * gr / sqrt(1 + gr * gr) * cos(psi - hd)
        # --- axle loads with longitudinal load transfer
        fzf = m * (G * b - ax_f * h) / L
        fzr = m * (G * a + ax_f * h) / L
        if fzf < fz_min:
            fzf = fz_min
        if fzr < fz_min:
            fzr = fz_min
        # lateral load transfer: the outer wheel gains what the inner loses; with load-
        # sensitive friction the axle's peak force drops by k (2 dFz / Fz)^2
        lt = 2.0 * lt_gain * abs(ay_f)
        dq_f = lt * share_f / fzf
        dq_r = lt * (1.0 - share_f) / fzr
        if dq_f > 1.0:
            dq_f = 1.0
        if dq_r > 1.0:
            dq_r = 1.0
        lim_f = mu * fzf * (1.0 - k_ls * dq_f * dq_f)
        lim_r = mu * fzr * (1.0 - k_ls * dq_r * dq_r)
        # --- speed control / panic braking
        fx_drive = brake_f = brake_r = 0.0
        if lost_time is None:
            i = bisect_right(prof_t, t) - 1
            if i < 0:
                v_ref, a_ref = prof_v[0], 0.0
            elif i >= n_prof - 1:
                v_ref, a_ref = prof_v[-1], 0.0
            else:
                a_ref = (prof_v[i + 1] - prof_v[i]) / (prof_t[i + 1] - prof_t[i])
                v_ref = prof_v[i] + a_ref * (t - prof_t[i])
            err = v_ref - v
            v_int += err * dt
            f_res = k_aero * v * v + crr * m * G - m * g_along
            f_cmd = m * a_ref + f_res + m * (kp_v * err + ki_v * v_int)
            if f_cmd >= 0:
                fx_drive = min(f_cmd, max_power / (v if v > 1.0 else 1.0), 0.95 * lim_f)
            else:
                brake_f = -f_cmd * p.brake_front_share
                brake_r = -f_cmd * (1 - p.brake_front_share)
        elif not stopped:
            f_b = driver.panic_decel * mu * m * G
            brake_f = f_b * fzf / (fzf + fzr)
            brake_r = f_b * fzr / (fzf + fzr)
        # --- ESP: yaw-rate (and side-slip) control by braking one wheel
        esp_target = 0.0
        if esp_on and v > 5.0 and not stopped:
            r_ref = v * delta / (L + K_us * v * v)
            r_lim = esp_ref / v
            if r_ref > r_lim:
                r_ref = r_lim
            elif r_ref < -r_lim:
                r_ref = -r_lim
            e = r - r_ref
            e_db = e - esp_db if e > esp_db else (e + esp_db if e < -esp_db else 0.0)
            b_ex = beta - esp_sth if beta > esp_sth else (beta + esp_sth if beta < -esp_sth else 0.0)
            m_cmd = -k_yaw * e_db + k_slip * b_ex
            if m_cmd != 0.0:
                side = 1.0 if m_cmd > 0 else -1.0  # brake the left (+) or the right (-) wheel
                front = (m_cmd * r) <= 0.0  # moment against the yaw (oversteer): front wheel
                esp_target = min(abs(m_cmd) / half_track, esp_share * (lim_f if front else lim_r))
                if front != esp_front or side != esp_side:
                    esp_brake = 0.0  # another wheel: its pressure builds up from zero
                esp_front, esp_side = front, side
                if fx_drive > 0.0:
                    fx_drive = 0.0  # engine intervention
                    v_int -= err * dt  # anti wind-up: no speed integral while the engine is cut
        esp_brake = a_brake * esp_brake + (1 - a_brake) * esp_target
        mz_extra = 0.0
        if esp_brake > 1.0:
            if esp_front:
                mz_extra = esp_side * esp_brake * half_track * cd
                brake_f += esp_brake
            else:
                mz_extra = esp_side * esp_brake * half_track
                brake_r += esp_brake
        # --- RK4 over (psi, vx, vy, r); X, Y follow from psi and the velocities
        FX, FY, MZ, fxf1, fyf1, fxr1, fyr1 = forces(vx, vy, r)
        ap((t, X, Y, psi, v, delta, r, beta, lat_err, mz_extra, fxf1, fyf1,
            fzf, fxr1, fyr1, fzr, fx_drive, vx, vy))
        k1X, k1Y = vx * c - vy * s, vx * s + vy * c
        k1u, k1v, k1r = FX * im + r * vy + g_along, FY * im - r * vx, MZ * iIz
        ax_f += (FX * im - ax_f) * a_ax
        ay_f += (FY * im - ay_f) * a_ax
        p2, u2, w2, r2 = psi + h2 * r, vx + h2 * k1u, vy + h2 * k1v, r + h2 * k1r
        FX, FY, MZ, _, _, _, _ = forces(u2, w2, r2)
        c2, s2 = cos(p2), sin(p2)
        k2X, k2Y = u2 * c2 - w2 * s2, u2 * s2 + w2 * c2
        k2u, k2v, k2r = FX * im + r2 * w2 + g_along, FY * im - r2 * u2, MZ * iIz
        p3, u3, w3, r3 = psi + h2 * r2, vx + h2 * k2u, vy + h2 * k2v, r + h2 * k2r
        FX, FY, MZ, _, _, _, _ = forces(u3, w3, r3)
        c3, s3 = cos(p3), sin(p3)
        k3X, k3Y = u3 * c3 - w3 * s3, u3 * s3 + w3 * c3
        k3u, k3v, k3r = FX * im + r3 * w3 + g_along, FY * im - r3 * u3, MZ * iIz
        p4, u4, w4, r4 = psi + dt * r3, vx + dt * k3u, vy + dt * k3v, r + dt * k3r
        FX, FY, MZ, _, _, _, _ = forces(u4, w4, r4)
        c4, s4 = cos(p4), sin(p4)
        k4X, k4Y = u4 * c4 - w4 * s4, u4 * s4 + w4 * c4
        k4u, k4v, k4r = FX * im + r4 * w4 + g_along, FY * im - r4 * u4, MZ * iIz
        X += h6 * (k1X + 2 * k2X + 2 * k3X + k4X)
        Y += h6 * (k1Y + 2 * k2Y + 2 * k3Y + k4Y)
        psi += h6 * (r + 2 * r2 + 2 * r3 + r4)
        vx += h6 * (k1u + 2 * k2u + 2 * k3u + k4u)
        vy += h6 * (k1v + 2 * k2v + 2 * k3v + k4v)
        r += h6 * (k1r + 2 * k2r + 2 * k3r + k4r)
        if lost_time is not None and not stopped and vx * vx + vy * vy < 0.05 ** 2:
            stopped = True
        if stopped:
            vx = vy = r = 0.0
    names = ["t", "x", "y", "yaw", "speed", "steer", "yaw_rate", "slip", "lateral_error",
             "esp_moment", "fx_front", "fy_front", "fz_front", "fx_rear", "fy_rear", "fz_rear",
             "drive", "vx", "vy"]
    A = np.array(rec, dtype=float)
    cols = {n: A[:, i].copy() for i, n in enumerate(names)}
    return CarTrajectory(**cols, mu=mu, params=p, esp_enabled=esp.enabled, lost_time=lost_time)


@lru_cache(maxsize=32)
def double_lane_change(esp: bool = True, top_speed: float = 22.2, mu: float = LANE_CHANGE_MU,
                       duration: float = 33.0, dt: float = 0.01) -> CarTrajectory:
    """The MAT-Fly manoeuvre: Octavia parameters on a road of friction ``mu``, the speed
    profile scaled to ``top_speed`` (m/s), ESP on or off. Cached (same arguments -> the
    same object; treat it as read-only)."""
    params = CarParams(mu=mu)
    profile = MATFLY_PROFILE if top_speed == MATFLY_PROFILE.speeds[-1] else MATFLY_PROFILE.scaled_top(top_speed)
    return simulate(params, EspParams(enabled=bool(esp)), DriverParams(), profile,
                    duration=duration, dt=dt)
