"""The quad-rotor: parameters, rigid-body dynamics, rotor mixer, RK4 integrator.

Conventions (see :mod:`matfly_core.common.frames`): world X along the road, Y left, Z up;
body x forward, y left, z up; attitude R = Rz(psi) Ry(theta) Rx(phi) (world from body);
the thrust acts along R e_z.

State vector (12 floats, SI units)::

    (x, y, z,  vx, vy, vz,  phi, theta, psi,  p, q, r)
     m          m/s          rad               rad/s (body rates)

Plus configuration, rotor numbering of paper eq. (6) in our body frame:
rotor 1 front (+x), 2 right (-y), 3 back (-x), 4 left (+y). Rotors 1 and 3 spin
counter-clockwise seen from above (+z), rotors 2 and 4 clockwise; a rotor's drag
torque on the body is opposite to its spin, which gives the yaw row below.

    u_T     = b (O1^2 + O2^2 + O3^2 + O4^2)                    [N]
    u_phi   = b l (O4^2 - O2^2)                                [N m]  (about +x)
    u_theta = b l (O3^2 - O1^2)                                [N m]  (about +y)
    u_psi   = d (-O1^2 + O2^2 - O3^2 + O4^2)                   [N m]  (about +z)

Sign check: rotor 4 sits at r = (0, l, 0); its force F e_z gives r x F = (l F, 0, 0),
a positive roll torque. Rotor 3 at (-l, 0, 0) gives (0, l F, 0), a positive pitch
torque. A positive pitch tilts R e_z to (sin theta, 0, cos theta): the drone
accelerates forward (+x) with its nose down.

Gyroscopic term: with Omega_r = -O1 + O2 - O3 + O4 (the same signs as the yaw row) the
rotors' angular momentum is h = -J_r Omega_r e_z, and Euler's equation with it,
I dw/dt = -w x (I w + h) + tau, adds (J_r q Omega_r, -J_r p Omega_r, 0) to the torque
(as in Bouabdallah 2005).

Two implementations of the same model live here: plain-float functions using the
``math`` module (the hot loop: for a 12-element state numpy's per-call overhead costs
more than the arithmetic) and a readable numpy/rotation-matrix reference
(:meth:`Quadrotor.derivative_numpy`); the tests check they agree.

Both vehicles here are vehicle blocks of the loop (:class:`matfly_core.blocks.VehicleBlock`,
``step(state, rotor_speeds, dt) -> state``): :class:`Quadrotor` and :class:`DragQuadrotor`
(the same with quadratic air drag on the airframe).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, fields, replace
from typing import Sequence

import numpy as np
from numpy.typing import ArrayLike

from ..common import ahead_of_time
from ..common.compiled import BackgroundModule
from ..common.frames import euler_zyx_pose, euler_zyx_to_matrix
from . import rk4_step

__all__ = ["QuadParams", "Quadrotor", "DragQuadrotor", "MixerOutput", "STATE_NAMES", "hover_state",
           "body_pose"]

#: the compiled RK4 step: built ahead of time (given at once), else :mod:`.rk4_kernels` loaded in the
#: background on the first step
_COMPILED_STEP = BackgroundModule(f"{__package__}.rk4_kernels", ahead_of_time=ahead_of_time.load)

#: names of the 12 state entries, in order
STATE_NAMES = ("x", "y", "z", "vx", "vy", "vz", "phi", "theta", "psi", "p", "q", "r")

_FINITE_POSITIVE = ("m", "l", "b", "d", "Ixx", "Iyy", "Izz")
_INF = math.inf


@dataclass(frozen=True)
class QuadParams:
    """Physical parameters of the plus-configuration quad-rotor (SI units).

    The defaults are the values the original MAT-Fly code flies with (Bouabdallah 2005);
    :meth:`paper_table` gives Table I of the paper as printed, which cannot fly
    (chapter 06 explains why).
    """

    m: float = 0.65
    """mass [kg]"""
    l: float = 0.23
    """arm: rotor hub to centre of mass [m]"""
    b: float = 3.13e-5
    """thrust factor: rotor thrust = b Omega^2 [N s^2 / rad^2]"""
    d: float = 7.5e-7
    """drag factor: rotor drag torque = d Omega^2 [N m s^2 / rad^2]"""
    Ixx: float = 7.5e-3
    """inertia about body x [kg m^2]"""
    Iyy: float = 7.5e-3
    """inertia about body y [kg m^2]"""
    Izz: float = 1.3e-2
    """inertia about body z [kg m^2]"""
    Jr: float = 6.5e-5
    """rotor (propeller + motor rotor) inertia about its axis [kg m^2]"""
    g: float = 9.81
    """gravity [m/s^2]"""
    omega_min: float = 0.0
    """lowest rotor speed the motors can hold [rad/s]"""
    omega_max: float = 500.0
    """highest rotor speed [rad/s]. 500 rad/s (4775 rpm, 2.2 x hover) gives a
    thrust-to-weight ratio of 4.9: enough to tilt 30 degrees and still climb, with
    room for the attitude torques, and still a plausible motor for a 0.65 kg frame."""
    motor_tau: float = 0.0
    """first-order motor time constant [s]; 0 = no lag (the default, as in the paper)"""

    def __post_init__(self) -> None:
        for f in fields(self):
            v = getattr(self, f.name)
            if not isinstance(v, (int, float)) or isinstance(v, bool) or not math.isfinite(v):
                raise ValueError(f"QuadParams.{f.name} must be a finite number, got {v!r}")
        for name in _FINITE_POSITIVE:
            if getattr(self, name) <= 0.0:
                raise ValueError(f"QuadParams.{name} must be > 0, got {getattr(self, name)!r}")
        for name in ("Jr", "g", "omega_min", "motor_tau"):
            if getattr(self, name) < 0.0:
                raise ValueError(f"QuadParams.{name} must be >= 0, got {getattr(self, name)!r}")
        if self.omega_max <= self.omega_min:
            raise ValueError(f"QuadParams.omega_max ({self.omega_max!r} rad/s) must be larger "
                             f"than omega_min ({self.omega_min!r} rad/s)")

    @classmethod
    def paper_table(cls, **overrides: float) -> "QuadParams":
        """Table I of the paper as printed: b_f = 7.5e-7 as the thrust factor,
        b_m = 3.13e-5 as the drag factor, I_z = 1.3e-3 (a slipped decimal)."""
        return replace(cls(b=7.5e-7, d=3.13e-5, Izz=1.3e-3), **overrides)

    def with_(self, **changes: float) -> "QuadParams":
        """A copy with some fields changed (validated again)."""
        return replace(self, **changes)

    @property
    def hover_speed(self) -> float:
        """Rotor speed at which four rotors carry the weight: sqrt(m g / (4 b)) [rad/s]."""
        return math.sqrt(self.m * self.g / (4.0 * self.b))

    @property
    def max_thrust(self) -> float:
        """Total thrust with all rotors at omega_max [N]."""
        return 4.0 * self.b * self.omega_max ** 2

    @property
    def thrust_to_weight(self) -> float:
        """max_thrust / (m g) [-]; below 1 the drone cannot hover."""
        return self.max_thrust / (self.m * self.g) if self.g > 0 else math.inf


@dataclass(frozen=True)
class MixerOutput:
    """Result of the mixer inverse :meth:`Quadrotor.unmix`.

    rotor_speeds: (4,) commanded rotor speeds [rad/s], inside the limits;
    omega_sq: (4,) the unclipped Omega_i^2 the four inputs ask for [rad^2/s^2];
    saturated: True when any Omega_i^2 had to be clipped to the limits.
    """

    rotor_speeds: np.ndarray
    omega_sq: np.ndarray
    saturated: bool


def hover_state(x: float = 0.0, y: float = 0.0, z: float = 4.0, yaw: float = 0.0) -> np.ndarray:
    """A 12-state at rest at (x, y, z) [m] with heading ``yaw`` [rad]."""
    s = np.zeros(12)
    s[0:3] = (x, y, z)
    s[8] = yaw
    return s


def body_pose(state: Sequence[float]) -> np.ndarray:
    """World-from-body pose (4, 4) of a 12-state: rotation Rz(psi) Ry(theta) Rx(phi), the
    position (x, y, z) [m]."""
    x, y, z, phi, th, psi = (float(state[i]) for i in (0, 1, 2, 6, 7, 8))
    if not all(math.isfinite(v) for v in (phi, th, psi)):
        euler_zyx_to_matrix(phi, th, psi)          # raises, naming the angle
    return euler_zyx_pose(x, y, z, phi, th, psi)


def check_state(state: ArrayLike) -> np.ndarray:
    """``state`` as a float (12,) array, or ValueError naming what is wrong."""
    s = np.asarray(state, dtype=float)
    if s.shape != (12,):
        raise ValueError(f"state must have 12 entries {STATE_NAMES}, got shape {s.shape}")
    if not np.all(np.isfinite(s)):
        bad = [n for n, v in zip(STATE_NAMES, s) if not math.isfinite(v)]
        raise ValueError(f"state must be finite, got NaN/inf in {bad}")
    if math.cos(s[7]) <= 0.0:
        raise ValueError(f"pitch theta = {s[7]!r} rad is at or past +-pi/2, where ZYX Euler "
                         f"angles are singular; allowed: |theta| < pi/2")
    return s


def check_rotor_speeds(rotor_speeds: ArrayLike) -> np.ndarray:
    """Rotor speeds as a float (4,) array of finite values >= 0 [rad/s], or ValueError."""
    w = np.asarray(rotor_speeds, dtype=float)
    if w.shape != (4,):
        raise ValueError(f"rotor_speeds must have 4 entries (rotors 1 front, 2 right, 3 back, "
                         f"4 left) in rad/s, got shape {w.shape}")
    if not np.all(np.isfinite(w)) or np.any(w < 0.0):
        raise ValueError(f"rotor_speeds must be finite and >= 0 rad/s, got {w.tolist()}")
    return w


def check_dt(dt: float, name: str = "dt") -> float:
    """``dt`` as a float > 0 [s], or ValueError."""
    try:
        v = float(dt)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a number of seconds > 0, got {dt!r}") from None
    if not math.isfinite(v) or v <= 0.0:
        raise ValueError(f"{name} must be a finite time step > 0 s, got {dt!r}")
    return v


class Quadrotor:
    """The full rigid-body model of paper eqs. (3)-(4), (6) with the corrections.

    ``derivative(state, rotor_speeds)`` returns d(state)/dt; ``step`` advances one
    fixed RK4 step with the rotor speeds held. ``derivative_small_angle`` is paper
    eq. (5): the same translation, but the rotational equations written on the Euler
    angles directly (body rates taken equal to Euler-angle rates, no gyroscopic term).
    """

    def __init__(self, params: QuadParams | None = None) -> None:
        p = params if params is not None else QuadParams()
        if not isinstance(p, QuadParams):
            raise ValueError(f"params must be a QuadParams, got {type(p).__name__}")
        self.params = p
        # constants of the plain-float hot loop
        self._c = (p.m, p.g, p.Ixx, p.Iyy, p.Izz, p.Jr)
        # the last rotor speeds given to step() and their inputs: the loop holds a command
        # for 5 dynamics steps
        self._held: tuple[list, tuple] = ([], ())
        self._stage_constants: tuple = (None, ())
        self.reset()

    def reset(self) -> None:
        """Spin the motors at the hover speed (the rotor speeds they start from when
        ``params.motor_tau`` > 0; without motor lag there is nothing to reset)."""
        self.rotor_speeds = [self.params.hover_speed] * 4

    # ------------------------------------------------------------------ mixer
    def mix(self, rotor_speeds: ArrayLike) -> tuple[float, float, float, float]:
        """(u_T [N], u_phi, u_theta, u_psi [N m]) produced by four rotor speeds [rad/s]."""
        w = check_rotor_speeds(rotor_speeds)
        return self._mix_floats(*(float(v) for v in w))

    def _mix_floats(self, w1: float, w2: float, w3: float, w4: float):
        p = self.params
        s1, s2, s3, s4 = w1 * w1, w2 * w2, w3 * w3, w4 * w4
        bl = p.b * p.l
        return (p.b * (s1 + s2 + s3 + s4), bl * (s4 - s2), bl * (s3 - s1),
                p.d * (-s1 + s2 - s3 + s4))

    def unmix(self, u_T: float, u_phi: float, u_theta: float, u_psi: float) -> MixerOutput:
        """Rotor speeds that produce (u_T, u_phi, u_theta, u_psi), clipped to the limits.

        Omega_i^2 is clipped to [omega_min^2, omega_max^2] (so never negative) and
        ``saturated`` says whether any clipping happened.
        """
        vals = (u_T, u_phi, u_theta, u_psi)
        if not all(math.isfinite(float(v)) for v in vals):
            raise ValueError(f"mixer inputs must be finite, got {vals!r}")
        sq = self._omega_sq(*(float(v) for v in vals))
        w, sat = self._clip(sq)
        return MixerOutput(np.array(w), np.array(sq), sat)

    def _omega_sq(self, u_T: float, u_phi: float, u_theta: float, u_psi: float):
        p = self.params
        t = u_T / (4.0 * p.b)
        r = u_phi / (2.0 * p.b * p.l)
        q = u_theta / (2.0 * p.b * p.l)
        y = u_psi / (4.0 * p.d)
        return (t - q - y, t - r + y, t + q - y, t + r + y)

    def _clip(self, sq):
        lo, hi = self.params.omega_min ** 2, self.params.omega_max ** 2
        sat = False
        out = []
        for v in sq:
            if v < lo:
                v, sat = lo, True
            elif v > hi:
                v, sat = hi, True
            out.append(math.sqrt(v))
        return out, sat

    def hover_speed(self) -> float:
        """sqrt(m g / (4 b)) [rad/s] (225.7 rad/s for the default parameters)."""
        return self.params.hover_speed

    def hover_rotor_speeds(self) -> np.ndarray:
        """(4,) rotor speeds that hold a level hover [rad/s]."""
        return np.full(4, self.hover_speed())

    # ------------------------------------------------------------- dynamics
    def _deriv(self, s, u_T, u_phi, u_theta, u_psi, om_r):
        """Plain-float full model. s: 12 floats; returns a list of 12 floats."""
        m, g, Ixx, Iyy, Izz, Jr = self._c
        phi, th, psi, p, q, r = s[6], s[7], s[8], s[9], s[10], s[11]
        cf, sf = math.cos(phi), math.sin(phi)
        ct, st = math.cos(th), math.sin(th)
        cp, sp = math.cos(psi), math.sin(psi)
        a = u_T / m
        k = sf * q + cf * r
        return [
            s[3], s[4], s[5],
            a * (cf * st * cp + sf * sp),
            a * (cf * st * sp - sf * cp),
            a * cf * ct - g,
            p + k * st / ct,
            cf * q - sf * r,
            k / ct,
            ((Iyy - Izz) * q * r + Jr * q * om_r + u_phi) / Ixx,
            ((Izz - Ixx) * p * r - Jr * p * om_r + u_theta) / Iyy,
            ((Ixx - Iyy) * p * q + u_psi) / Izz,
        ]

    def _deriv_small(self, s, u_T, u_phi, u_theta, u_psi, om_r):
        """Paper eq. (5): Euler-angle rates in s[9:12], no gyroscopic term."""
        m, g, Ixx, Iyy, Izz, _ = self._c
        phi, th, psi, dphi, dth, dpsi = s[6], s[7], s[8], s[9], s[10], s[11]
        cf, sf = math.cos(phi), math.sin(phi)
        ct, st = math.cos(th), math.sin(th)
        cp, sp = math.cos(psi), math.sin(psi)
        a = u_T / m
        return [
            s[3], s[4], s[5],
            a * (cf * st * cp + sf * sp),
            a * (cf * st * sp - sf * cp),
            a * cf * ct - g,
            dphi, dth, dpsi,
            (dth * dpsi * (Iyy - Izz) + u_phi) / Ixx,
            (dphi * dpsi * (Izz - Ixx) + u_theta) / Iyy,
            (dth * dphi * (Ixx - Iyy) + u_psi) / Izz,
        ]

    def _inputs(self, w1, w2, w3, w4):
        u = self._mix_floats(w1, w2, w3, w4)
        return u + (-w1 + w2 - w3 + w4,)

    def _rk4(self, s, inputs, h, f):
        """One RK4 step of the plain-float model ``f`` with the inputs held."""
        k1 = f(s, *inputs)
        h2 = 0.5 * h
        k2 = f([a + h2 * b for a, b in zip(s, k1)], *inputs)
        k3 = f([a + h2 * b for a, b in zip(s, k2)], *inputs)
        k4 = f([a + h * b for a, b in zip(s, k3)], *inputs)
        h6 = h / 6.0
        return [a + h6 * (b1 + 2.0 * b2 + 2.0 * b3 + b4)
                for a, b1, b2, b3, b4 in zip(s, k1, k2, k3, k4)]

    def _constants(self, inputs: tuple) -> tuple:
        """The stage derivative's constants for the held ``inputs`` (thrust, torques, rotors' net speed)."""
        m, g, Ixx, Iyy, Izz, Jr = self._c
        u_T, u_phi, u_theta, u_psi, om_r = inputs
        return (u_T / m, g, (Iyy - Izz) / Ixx, (Izz - Ixx) / Iyy, (Ixx - Iyy) / Izz, Jr * om_r / Ixx, Jr * om_r / Iyy,
                u_phi / Ixx, u_theta / Iyy, u_psi / Izz)

    def _rk4_full(self, s, inputs, h):
        """The RK4 step of the full model, unrolled (:func:`.rk4_step.rk4_full`: the hot loop;
        same result as ``_rk4(s, inputs, h, self._deriv)`` to rounding, checked by the tests).
        Once the compiled step is there (built ahead of time, or :mod:`.rk4_kernels` loaded in
        the background on the first step), the same code runs compiled: the same bits, about 4x faster.
        """
        pre = self._stage_constants
        if pre[0] is not inputs:                  # the loop holds a command for several steps
            pre = self._stage_constants = (inputs, self._constants(inputs))
        compiled = _COMPILED_STEP.get()
        step = rk4_step.rk4_full if compiled is None else compiled.rk4_full
        return list(step(*s, *pre[1], h))

    def warm_up(self) -> bool:
        """Load the compiled RK4 step now (a program that times its flights calls this first:
        until it is loaded the steps run the plain-float step, the same bits about 4x slower);
        True when it is in use (False: no numba)."""
        return _COMPILED_STEP.get(wait=True) is not None

    def derivative(self, state: ArrayLike, rotor_speeds: ArrayLike) -> np.ndarray:
        """d(state)/dt of the full model (12,) for rotor speeds (4,) [rad/s]."""
        s = check_state(state).tolist()
        w = check_rotor_speeds(rotor_speeds).tolist()
        return np.array(self._deriv(s, *self._inputs(*w)))

    def derivative_small_angle(self, state: ArrayLike, rotor_speeds: ArrayLike) -> np.ndarray:
        """Paper eq. (5): d(state)/dt with s[9:12] read as Euler-angle rates."""
        s = check_state(state).tolist()
        w = check_rotor_speeds(rotor_speeds).tolist()
        return np.array(self._deriv_small(s, *self._inputs(*w)))

    def derivative_numpy(self, state: ArrayLike, rotor_speeds: ArrayLike) -> np.ndarray:
        """The full model again, written with numpy matrices (readable reference)."""
        s = check_state(state)
        w = check_rotor_speeds(rotor_speeds)
        p = self.params
        phi, th, psi = s[6:9]
        omega = s[9:12]
        R = euler_zyx_to_matrix(phi, th, psi)
        u_T, u_phi, u_theta, u_psi = self._mix_floats(*w.tolist())
        acc = u_T / p.m * R @ np.array([0.0, 0.0, 1.0]) - np.array([0.0, 0.0, p.g])
        # Euler-angle rates from body rates: eta_dot = W(phi, theta) omega
        W = np.array([[1.0, np.sin(phi) * np.tan(th), np.cos(phi) * np.tan(th)],
                      [0.0, np.cos(phi), -np.sin(phi)],
                      [0.0, np.sin(phi) / np.cos(th), np.cos(phi) / np.cos(th)]])
        I = np.diag([p.Ixx, p.Iyy, p.Izz])
        om_r = -w[0] + w[1] - w[2] + w[3]
        h_rotor = np.array([0.0, 0.0, -p.Jr * om_r])
        tau = np.array([u_phi, u_theta, u_psi])
        omega_dot = np.linalg.solve(I, tau - np.cross(omega, I @ omega + h_rotor))
        return np.concatenate([s[3:6], acc, W @ omega, omega_dot])

    def step(self, state: ArrayLike, rotor_speeds: ArrayLike, dt: float,
             model: str = "full") -> np.ndarray | list[float]:
        """State after one fixed RK4 step of ``dt`` [s] with the rotor speeds [rad/s] held
        (the vehicle block's ``step``).

        model: "full" (default) or "small_angle" (paper eq. 5).
        ``state`` as a ``list`` of 12 floats is the loop's plain-float path: a list comes back,
        and the values are not checked (the loop checks the state after every step). Any
        other ``state`` (an array, a tuple) is checked (:func:`check_state`,
        :func:`check_rotor_speeds`) and a (12,) array comes back.
        """
        if type(state) is list and len(state) == 12:
            if not (type(dt) is float and 0.0 < dt < _INF):
                dt = check_dt(dt)
            if self.params.motor_tau > 0.0:
                inputs = self._inputs(*self._motors(rotor_speeds, dt))
            else:
                held = self._held
                if type(rotor_speeds) is not list or rotor_speeds != held[0]:
                    held = self._hold(rotor_speeds)
                inputs = held[1]
            if model == "full":
                return self._rk4_full(state, inputs, dt)
            return self._rk4(state, inputs, dt, self._model_fn(model))
        h = check_dt(dt)
        s = check_state(state).tolist()
        w = check_rotor_speeds(rotor_speeds).tolist()
        inputs = self._inputs(*(self._motors(w, h) if self.params.motor_tau > 0.0 else w))
        if model == "full":
            return np.array(self._rk4_full(s, inputs, h))
        return np.array(self._rk4(s, inputs, h, self._model_fn(model)))

    def _motors(self, command: Sequence[float], dt: float) -> list[float]:
        """The motors' speeds after ``dt`` [s] of lag towards ``command`` (kept for the next step)."""
        if len(command) != 4:
            check_rotor_speeds(command)                    # raises, naming the rotors
        self.rotor_speeds = self.motor_step(self.rotor_speeds, command, dt)
        return self.rotor_speeds

    def _hold(self, rotor_speeds: Sequence[float]) -> tuple[list, tuple]:
        """Keep ``rotor_speeds`` (4 floats) and their mixer inputs for the next steps."""
        w = [float(v) for v in rotor_speeds]
        if len(w) != 4:
            check_rotor_speeds(w)                          # raises, naming the rotors
        self._held = (w, self._inputs(*w))
        return self._held

    def _model_fn(self, model: str):
        if model == "full":
            return self._deriv
        if model == "small_angle":
            return self._deriv_small
        raise ValueError(f"model must be 'full' or 'small_angle', got {model!r}")

    def as_vehicle(self, model: str = "full") -> "Quadrotor | _ModelVehicle":
        """This quad-rotor as a vehicle block stepping ``model`` ("full": itself;
        "small_angle": paper eq. 5), for the stepping core."""
        return self if model == "full" else _ModelVehicle(self, model)

    def motor_step(self, actual: Sequence[float], command: Sequence[float], dt: float) -> list[float]:
        """Rotor speeds after ``dt`` of first-order lag towards ``command`` (exact for a
        held command); with motor_tau = 0 the command itself."""
        tau = self.params.motor_tau
        if tau <= 0.0:
            return list(command)
        a = 1.0 - math.exp(-dt / tau)
        return [w + a * (c - w) for w, c in zip(actual, command)]

    def simulate_open_loop(self, state0: ArrayLike, rotor_speeds, duration: float,
                           dt: float = 1e-3, model: str = "full") -> tuple[np.ndarray, np.ndarray]:
        """Fly with given rotor speeds: a (4,) array held, or a function t -> (4,), one
        vehicle step of ``dt`` [s] each (through :class:`matfly_core.vehicle.stepping.Stepper`, the
        motors lagging by ``params.motor_tau``).

        Returns (t (N,), states (N, 12)). Stops early (arrays end there) if the state
        stops being finite or the pitch reaches +-90 degrees.
        """
        from .stepping import RotorSchedule, Stepper
        h = check_dt(dt)
        duration = check_dt(duration, "duration")
        s = check_state(state0).tolist()
        vehicle = self.as_vehicle(model)
        stepper = Stepper(RotorSchedule(rotor_speeds, check_rotor_speeds), vehicle, h, h, max_tilt_deg=None)
        stepper.reset()
        n = int(round(duration / h))
        ts, out = [0.0], [s]
        for i in range(n):
            run = stepper.advance(s, None, i * h, 1)
            if run.end is not None:
                break
            s = run.state
            ts.append((i + 1) * h)
            out.append(s)
        return np.array(ts), np.array(out)


class _ModelVehicle:
    """A quad-rotor as a vehicle block that steps one of its models ("full" | "small_angle")."""

    def __init__(self, quad: Quadrotor, model: str) -> None:
        quad._model_fn(model)                              # ValueError for an unknown model
        self.quad, self.model, self.params = quad, model, quad.params

    def reset(self) -> None:
        self.quad.reset()

    def step(self, state, rotor_speeds, dt):
        return self.quad.step(state, rotor_speeds, dt, model=self.model)


class DragQuadrotor:
    """A vehicle block: the quad-rotor with quadratic air drag ``F = -1/2 rho C_d A |v| v``.

    The drag is applied after each RK4 step of the wrapped model as an implicit (always
    stable) velocity update ``v <- v / (1 + k |v| h)``, k = rho C_d A / (2 m): first-order
    operator splitting, exact enough at the 1 kHz step. quad: the :class:`Quadrotor`;
    cda: drag area C_d A [m^2]; rho: air density [kg/m^3]."""

    def __init__(self, quad: Quadrotor, cda: float, rho: float = 1.2) -> None:
        if not (math.isfinite(cda) and cda >= 0 and math.isfinite(rho) and rho > 0):
            raise ValueError(f"cda must be >= 0 m^2 and rho > 0 kg/m^3, got {cda!r}, {rho!r}")
        self.quad, self.params = quad, quad.params
        self.k = 0.5 * rho * cda / quad.params.m

    def reset(self) -> None:
        """Reset the wrapped quad-rotor (its motors)."""
        self.quad.reset()

    def warm_up(self) -> bool:
        """:meth:`Quadrotor.warm_up` of the wrapped quad-rotor."""
        return self.quad.warm_up()

    def step(self, state: ArrayLike, rotor_speeds: ArrayLike, dt: float) -> np.ndarray | list[float]:
        """State after ``dt`` [s]: one :meth:`Quadrotor.step`, then the drag on the velocity
        (a list for a list, an array otherwise, as :meth:`Quadrotor.step`)."""
        n = self.quad.step(state, rotor_speeds, dt)
        vx, vy, vz = n[3], n[4], n[5]
        f = 1.0 / (1.0 + self.k * math.sqrt(vx * vx + vy * vy + vz * vz) * dt)
        n[3], n[4], n[5] = vx * f, vy * f, vz * f
        return n
