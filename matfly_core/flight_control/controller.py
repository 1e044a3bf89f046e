"""Flight control: attitude/altitude PD, integral backstepping position control, yaw.

The chain, run at the control rate (paper Fig. 11, in our world frame X road, Y left, Z up)::

    Reference(x, y, z, yaw [, velocities, accelerations])
      -> altitude PD                    -> u_T          (total thrust, N)
      -> integral backstepping on x, y  -> desired world accelerations a_x, a_y
         rotated by yaw into the heading -> theta_ref, phi_ref (paper formulas)
      -> attitude PD on phi, theta, psi -> u_phi, u_theta, u_psi   (N m)
      -> mixer inverse                  -> rotor speeds (clipped, saturation flagged)

Units: every PD gain maps an error to a force or torque, so K_P_phi is in N m/rad,
K_D_phi in N m s/rad, K_P_z in N/m, K_D_z in N s/m. The backstepping constants
c1..c4 are in 1/s, lambda in 1/s^2. The paper's printed set (:meth:`FlightGains.paper`)
is kept as documented; :meth:`FlightGains.default` is the set retuned for this model
(chapter 07 and the field docs say why).

The :class:`Reference` this controller consumes comes from the image-based reference
generator in the loop (:mod:`matfly_core.flight_control.reference`, the outer loop built on this module) or
from :class:`StandoffReference` (ground-truth following).
:func:`simulate` is the small multi-rate loop (dynamics at 1 kHz, control at 200 Hz by
default) used by the chapters and the tests; the full vision loop lives in ``sim``.
"""
from __future__ import annotations

import bisect
import math
from dataclasses import dataclass, field, fields, replace
from typing import Protocol, Sequence, Union

import numpy as np
from numpy.typing import ArrayLike

from ..block_data import ControlOutput, Reference
from ..vehicle.drone import QuadParams, Quadrotor, check_dt, check_state
from ..common.frames import euler_zyx_to_matrix

__all__ = [
    "AttitudeGains", "BacksteppingGains", "PIDGains", "FlightGains", "Reference",
    "IntegralBacksteppingAxis", "PIDAxis", "FlightController", "ControlOutput",
    "FlightLog", "simulate", "StandoffReference", "PathSamples", "synthetic_car_path",
    "settling_time", "backstepping_as_pid", "attitude_torques",
]


def _check_finite_fields(obj, allow_negative: bool = False) -> None:
    for f in fields(obj):
        v = getattr(obj, f.name)
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            raise ValueError(f"{type(obj).__name__}.{f.name} must be a finite number, got {v!r}")
        if not allow_negative and v < 0.0:
            raise ValueError(f"{type(obj).__name__}.{f.name} must be >= 0, got {v!r}")


# ----------------------------------------------------------------------------- gains
@dataclass(frozen=True)
class AttitudeGains:
    """PD gains of the attitude and altitude loops (paper Fig. 11).

    The defaults are the set retuned for :class:`~matfly_core.vehicle.drone.QuadParams`:
    roll/pitch natural frequency 16 rad/s with damping 0.8 (kp = I w^2, kd = 2 zeta w I),
    yaw 3.4 rad/s with damping 1 (the yaw torque of drag is small: about 0.15 N m at
    hover), altitude 3 rad/s critically damped (kp = m w^2, kd = 2 w m).
    """

    kp_phi: float = 2.0
    """roll P [N m/rad]"""
    kd_phi: float = 0.2
    """roll D [N m s/rad]"""
    kp_theta: float = 2.0
    """pitch P [N m/rad]"""
    kd_theta: float = 0.2
    """pitch D [N m s/rad]"""
    kp_psi: float = 0.15
    """yaw P [N m/rad]"""
    kd_psi: float = 0.09
    """yaw D [N m s/rad]"""
    kp_z: float = 5.85
    """altitude P [N/m]"""
    kd_z: float = 3.9
    """altitude D [N s/m]"""

    def __post_init__(self) -> None:
        _check_finite_fields(self)

    @classmethod
    def paper(cls) -> "AttitudeGains":
        """The paper's printed gains (Fig. 11): K_P_phi 8, K_D_phi 4, K_P_theta 12,
        K_D_theta 4, K_P_psi 10, K_D_psi 4, altitude K_P 1000, K_D 200."""
        return cls(8.0, 4.0, 12.0, 4.0, 10.0, 4.0, 1000.0, 200.0)


@dataclass(frozen=True)
class BacksteppingGains:
    """Integral backstepping constants (paper Sec. V-B): c1, c2 and lambda1 on x,
    c3, c4 and lambda2 on y (the paper's lateral axis "z" of its VR frame)."""

    c1: float = 2.0
    """x position error gain [1/s]"""
    c2: float = 0.5
    """x velocity-tracking error gain [1/s]"""
    c3: float = 2.0
    """y position error gain [1/s]"""
    c4: float = 0.5
    """y velocity-tracking error gain [1/s]"""
    lambda1: float = 0.025
    """x integral gain [1/s^2]"""
    lambda2: float = 0.025
    """y integral gain [1/s^2]"""

    def __post_init__(self) -> None:
        _check_finite_fields(self)

    @classmethod
    def paper(cls) -> "BacksteppingGains":
        """lambda = 0.025, c1 = c3 = 2, c2 = c4 = 0.5 (the paper's values, also the default)."""
        return cls()


@dataclass(frozen=True)
class PIDGains:
    """A plain PID position loop (for comparison): a = kp e + ki int(e) + kd de/dt,
    the same on x and y."""

    kp: float = 2.0
    """P [1/s^2]"""
    ki: float = 0.5
    """I [1/s^3]"""
    kd: float = 2.5
    """D [1/s]"""

    def __post_init__(self) -> None:
        _check_finite_fields(self)


@dataclass(frozen=True)
class FlightGains:
    """Everything the flight controller needs: attitude/altitude PD, the position law,
    and the tilt limit on the attitude references."""

    attitude: AttitudeGains = field(default_factory=AttitudeGains)
    position: Union[BacksteppingGains, PIDGains] = field(default_factory=BacksteppingGains)
    max_tilt_deg: float = 25.0
    """limit on |phi_ref| and |theta_ref| [deg]"""
    integral_limit: float = 20.0
    """anti-windup bound on each position-error integral [m s]"""

    def __post_init__(self) -> None:
        if not isinstance(self.attitude, AttitudeGains):
            raise ValueError(f"attitude must be AttitudeGains, got {type(self.attitude).__name__}")
        if not isinstance(self.position, (BacksteppingGains, PIDGains)):
            raise ValueError("position must be BacksteppingGains or PIDGains, got "
                             f"{type(self.position).__name__}")
        for name in ("max_tilt_deg", "integral_limit"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) or v <= 0:
                raise ValueError(f"FlightGains.{name} must be a finite number > 0, got {v!r}")
        if self.max_tilt_deg >= 90.0:
            raise ValueError(f"FlightGains.max_tilt_deg must be < 90, got {self.max_tilt_deg!r}")

    @classmethod
    def default(cls) -> "FlightGains":
        """The book's set: the paper's backstepping constants, PD retuned for the model."""
        return cls()

    @classmethod
    def paper(cls) -> "FlightGains":
        """The paper's printed PD and backstepping gains, read in SI torque/force units."""
        return cls(attitude=AttitudeGains.paper(), position=BacksteppingGains.paper())

    def with_(self, **changes) -> "FlightGains":
        """A copy with fields of this or the nested gains changed, e.g. ``with_(c1=3, kp_z=8)``."""
        att = {k: v for k, v in changes.items() if k in AttitudeGains.__dataclass_fields__}
        pos = {k: v for k, v in changes.items()
               if k in type(self.position).__dataclass_fields__ and k not in att}
        top = {k: v for k, v in changes.items() if k in FlightGains.__dataclass_fields__}
        unknown = set(changes) - set(att) - set(pos) - set(top)
        if unknown:
            raise ValueError(f"unknown gain name(s) {sorted(unknown)}")
        return replace(self, attitude=replace(self.attitude, **att),
                       position=replace(self.position, **pos), **top)


# ------------------------------------------------------------------------- reference
# ---------------------------------------------------------------------- position laws
class IntegralBacksteppingAxis:
    """Integral backstepping on one horizontal axis (Bouabdallah 2007; paper Sec. V-B).

    With e = r - p (reference minus position) and its integral chi:
        e_IB = lambda chi + c_a e + de/dt                  (velocity-tracking error)
        a    = (1 - c_a^2 + lambda) e + (c_a + c_b) e_IB - c_a lambda chi  [+ a_ref]
    the desired acceleration [m/s^2]. The paper's pitch reference is (m / u_T) a.
    """

    def __init__(self, c_a: float, c_b: float, lam: float, integral_limit: float = 20.0) -> None:
        self.c_a, self.c_b, self.lam, self.limit = c_a, c_b, lam, integral_limit
        self.chi = 0.0

    def reset(self) -> None:
        self.chi = 0.0

    def accel(self, e: float, e_dot: float, a_ref: float, dt: float) -> float:
        ca, cb, lam = self.c_a, self.c_b, self.lam
        e_ib = lam * self.chi + ca * e + e_dot
        a = (1.0 - ca * ca + lam) * e + (ca + cb) * e_ib - ca * lam * self.chi + a_ref
        self.chi = min(max(self.chi + e * dt, -self.limit), self.limit)  # forward Euler
        return a


class PIDAxis:
    """A plain PID on one horizontal axis: a = kp e + ki chi + kd de/dt [+ a_ref]."""

    def __init__(self, kp: float, ki: float, kd: float, integral_limit: float = 20.0) -> None:
        self.kp, self.ki, self.kd, self.limit = kp, ki, kd, integral_limit
        self.chi = 0.0

    def reset(self) -> None:
        self.chi = 0.0

    def accel(self, e: float, e_dot: float, a_ref: float, dt: float) -> float:
        a = self.kp * e + self.ki * self.chi + self.kd * e_dot + a_ref
        self.chi = min(max(self.chi + e * dt, -self.limit), self.limit)
        return a


def backstepping_as_pid(c_a: float, c_b: float, lam: float) -> PIDGains:
    """The PID that integral backstepping is on a double integrator:
    expanding e_IB gives kp = 1 + lambda + c_a c_b, ki = c_b lambda, kd = c_a + c_b."""
    return PIDGains(kp=1.0 + lam + c_a * c_b, ki=c_b * lam, kd=c_a + c_b)


# -------------------------------------------------------------------- the controller
def attitude_torques(g: "AttitudeGains", phi, th, p, q, r, phi_ref, theta_ref, e_psi, yaw_rate_ref,
                     cos=math.cos, sin=math.sin) -> tuple:
    """The attitude PD's torques (u_phi, u_theta, u_psi) [N m] for the roll and pitch [rad],
    the body rates p, q, r [rad/s], the roll and pitch references [rad], the yaw error
    ``e_psi`` [rad] and the yaw-rate reference [rad/s]: the Euler-angle rates from the body
    rates (ZYX kinematics), then a PD on each axis. Plain floats with ``math``'s cos and sin,
    or numpy arrays (one drone a column) with ``np.cos`` and ``np.sin``: the same arithmetic."""
    cf, sf = cos(phi), sin(phi)
    ct, st = cos(th), sin(th)
    k = sf * q + cf * r
    dphi = p + k * st / ct
    dth = cf * q - sf * r
    dpsi = k / ct
    return (g.kp_phi * (phi_ref - phi) - g.kd_phi * dphi,
            g.kp_theta * (theta_ref - th) - g.kd_theta * dth,
            g.kp_psi * e_psi + g.kd_psi * (yaw_rate_ref - dpsi))


class FlightController:
    """Position + attitude controller: ``update(state, reference, dt) -> rotor speeds``
    (the loop's controller block, :class:`matfly_core.blocks.ControllerBlock`).

    params: the drone the controller believes in (mass, inertia, mixer);
    gains: :class:`FlightGains` (default: :meth:`FlightGains.default`).
    The integrators live in the object; ``reset()`` clears them. ``last`` is the
    :class:`ControlOutput` of the latest update.
    """

    def __init__(self, params: QuadParams | None = None, gains: FlightGains | None = None) -> None:
        self.params = params if params is not None else QuadParams()
        self.gains = gains if gains is not None else FlightGains.default()
        if not isinstance(self.gains, FlightGains):
            raise ValueError(f"gains must be FlightGains, got {type(self.gains).__name__}")
        pos, lim = self.gains.position, self.gains.integral_limit
        if isinstance(pos, BacksteppingGains):
            self.law_x = IntegralBacksteppingAxis(pos.c1, pos.c2, pos.lambda1, lim)
            self.law_y = IntegralBacksteppingAxis(pos.c3, pos.c4, pos.lambda2, lim)
        else:
            self.law_x = PIDAxis(pos.kp, pos.ki, pos.kd, lim)
            self.law_y = PIDAxis(pos.kp, pos.ki, pos.kd, lim)
        self.max_tilt = math.radians(self.gains.max_tilt_deg)
        self.last: ControlOutput | None = None
        pr = self.params
        # constants of the hot path: mass, gravity, thrust limit, mixer-inverse factors,
        # squared rotor limits
        self._k = (pr.m, pr.g, pr.max_thrust, 1.0 / (4.0 * pr.b), 1.0 / (2.0 * pr.b * pr.l),
                   1.0 / (4.0 * pr.d), pr.omega_min ** 2, pr.omega_max ** 2)

    def reset(self) -> None:
        """Clear the integrators."""
        self.law_x.reset()
        self.law_y.reset()
        self.last = None

    def update(self, state: ArrayLike, reference: Reference, dt: float) -> np.ndarray | list[float]:
        """Rotor speeds (4) [rad/s] for the 12-state ``state`` and ``reference``;
        ``dt`` [s] is the time since the last update (for the integrators).

        ``state`` as a ``list`` of 12 floats is the loop's plain-float path: a list of 4
        floats comes back and the state's values are not checked. Any other ``state`` (an
        array, a tuple) is checked (:func:`~matfly_core.vehicle.drone.check_state`) and a (4,) array
        comes back."""
        if not isinstance(reference, Reference):
            raise ValueError(f"reference must be a Reference, got {type(reference).__name__}")
        h = dt if type(dt) is float and 0.0 < dt < math.inf else check_dt(dt)
        if type(state) is list and len(state) == 12:
            return self._update(state, reference, h)
        return np.array(self._update(check_state(state).tolist(), reference, h))

    def _update(self, s: Sequence[float], ref: Reference, dt: float) -> list[float]:
        """Plain-float update (no checks): returns the 4 rotor speeds; sets ``last``."""
        g = self.gains.attitude
        m, grav, max_thrust, k_t, k_rp, k_y, lo, hi = self._k
        x, y, z, vx, vy, vz, phi, th, psi, pr, qr, rr = s
        cf, sf = math.cos(phi), math.sin(phi)
        ct, st = math.cos(th), math.sin(th)
        cp, sp = math.cos(psi), math.sin(psi)
        # altitude PD with gravity (and feed-forward) compensation, divided by the tilt
        tilt_c = cf * ct if cf * ct > 0.5 else 0.5
        u_T = (m * (grav + ref.az) + g.kp_z * (ref.z - z) + g.kd_z * (ref.vz - vz)) / tilt_c
        sat = False
        if u_T < 0.0:
            u_T, sat = 0.0, True
        elif u_T > max_thrust:
            u_T, sat = max_thrust, True
        # integral backstepping (or PID) on x and y -> desired world accelerations
        a_x = self.law_x.accel(ref.x - x, ref.vx - vx, ref.ax, dt)
        a_y = self.law_y.accel(ref.y - y, ref.vy - vy, ref.ay, dt)
        a_fwd = cp * a_x + sp * a_y            # into the heading frame
        a_left = -sp * a_x + cp * a_y
        lim = self.max_tilt
        if u_T > 1e-9:
            theta_ref = m / u_T * a_fwd        # paper: theta_ref = m/u_T [...]
            phi_ref = -m / u_T * a_left        # paper: phi_ref = -m/u_T [...]
            # tilt limit, the heading axis first (it holds the stand-off distance):
            # |theta_ref| <= lim, then |phi_ref| <= sqrt(lim^2 - theta_ref^2)
            theta_ref = -lim if theta_ref < -lim else (lim if theta_ref > lim else theta_ref)
            lim_phi = math.sqrt(lim * lim - theta_ref * theta_ref)
            phi_ref = -lim_phi if phi_ref < -lim_phi else (lim_phi if phi_ref > lim_phi else phi_ref)
        else:
            theta_ref = phi_ref = 0.0
        e_psi = (ref.yaw - psi + math.pi) % (2.0 * math.pi) - math.pi
        return self._attitude(s, u_T, phi_ref, theta_ref, e_psi, ref.yaw_rate, sat)

    def _attitude(self, s: Sequence[float], u_T: float, phi_ref: float, theta_ref: float,
                  e_psi: float, yaw_rate_ref: float, sat: bool) -> list[float]:
        """The inner loops (plain floats, no checks): attitude PD on the roll and pitch
        references [rad] and the yaw error ``e_psi`` [rad] with the yaw-rate reference
        [rad/s], then the mixer inverse for the thrust ``u_T`` [N]; the 4 rotor speeds
        [rad/s]; sets ``last`` (``sat``: the thrust was already clipped)."""
        _, _, _, k_t, k_rp, k_y, lo, hi = self._k
        u_phi, u_theta, u_psi = attitude_torques(self.gains.attitude, s[6], s[7], s[9], s[10], s[11],
                                                 phi_ref, theta_ref, e_psi, yaw_rate_ref)
        # mixer inverse (chapter 06), each Omega_i^2 clipped to the rotor limits
        t_, r_, q_, y_ = u_T * k_t, u_phi * k_rp, u_theta * k_rp, u_psi * k_y
        w = []
        for sq in (t_ - q_ - y_, t_ - r_ + y_, t_ + q_ - y_, t_ + r_ + y_):
            if sq < lo:
                sq, sat = lo, True
            elif sq > hi:
                sq, sat = hi, True
            w.append(math.sqrt(sq))
        self.last = ControlOutput(u_T, u_phi, u_theta, u_psi, phi_ref, theta_ref, sat)
        return w


# ------------------------------------------------------------------------ simulation
class ReferenceSource(Protocol):
    def __call__(self, t: float) -> Reference: ...


@dataclass
class FlightLog:
    """A flight sampled at the control rate.

    t (N,) [s]; state (N, 12); rotor_speeds (N, 4) commanded [rad/s]; reference (N, 4)
    (x, y, z, yaw); attitude_ref (N, 2) (phi_ref, theta_ref) [rad]; thrust (N,) [N];
    saturated (N,) bool; status: a :class:`~matfly_core.vehicle.stepping.RunStatus` ("ok" |
    "unstable"); t_event: when an unstable run ended [s] (None if ok); message: one line
    for people (what ended it).
    """

    t: np.ndarray
    state: np.ndarray
    rotor_speeds: np.ndarray
    reference: np.ndarray
    attitude_ref: np.ndarray
    thrust: np.ndarray
    saturated: np.ndarray
    status: str = "ok"
    t_event: float | None = None
    message: str = ""
    wall_s: float = 0.0

    @property
    def ok(self) -> bool:
        return self.status == "ok"

    @property
    def position(self) -> np.ndarray:
        return self.state[:, 0:3]

    @property
    def tilt_deg(self) -> np.ndarray:
        """Angle between body z and world Z [deg]."""
        c = np.cos(self.state[:, 6]) * np.cos(self.state[:, 7])
        return np.degrees(np.arccos(np.clip(c, -1.0, 1.0)))

    def poses(self, times: ArrayLike | None = None) -> np.ndarray:
        """(N, 4, 4) world-from-body poses, at the log's samples or interpolated at
        ``times`` [s] (for the viewer's animation)."""
        S = self.state
        if times is not None:
            times = np.asarray(times, float)
            S = np.column_stack([np.interp(times, self.t, S[:, i]) for i in range(12)])
        T = np.zeros((len(S), 4, 4))
        for k, row in enumerate(S):
            T[k, :3, :3] = euler_zyx_to_matrix(row[6], row[7], row[8])
            T[k, :3, 3] = row[0:3]
            T[k, 3, 3] = 1.0
        return T

    def error(self) -> np.ndarray:
        """(N, 3) reference minus position [m]."""
        return self.reference[:, 0:3] - self.state[:, 0:3]


def settling_time(t: ArrayLike, signal: ArrayLike, target: float, start: float,
                  tol: float = 0.02) -> float:
    """First time after which |signal - target| stays within tol |target - start|
    (the 2 % settling time for tol = 0.02) [s]; inf if it never settles."""
    t, v = np.asarray(t, float), np.asarray(signal, float)
    band = tol * abs(target - start)
    outside = np.nonzero(np.abs(v - target) > band)[0]
    if outside.size == 0:
        return float(t[0])
    if outside[-1] == len(v) - 1:
        return math.inf
    return float(t[outside[-1] + 1])


def simulate(controller: FlightController, reference: Reference | ReferenceSource,
             duration: float, state0: ArrayLike | None = None, quad: Quadrotor | None = None,
             dt: float = 1e-3, control_dt: float = 5e-3, model: str = "full") -> FlightLog:
    """Fly ``controller`` for ``duration`` [s] through the stepping core
    (:class:`matfly_core.vehicle.stepping.Stepper`, the same as the flight's loop): dynamics RK4
    every ``dt`` (1 kHz), the controller every ``control_dt`` (200 Hz, a whole multiple of
    dt), the rotor command held in between (the motors lagging by ``quad.params.motor_tau``).

    reference: a fixed :class:`Reference` or a function t -> Reference.
    state0: initial 12-state (default: hover 4 m above the origin).
    quad: the simulated drone (default: one with the controller's parameters; pass
    another to study model errors).
    The flight stops "unstable" (:class:`~matfly_core.vehicle.stepping.RunStatus`) at the first
    non-finite state, a tilt past 90 degrees or a ground hit (z < 0); ``message`` and
    ``t_event`` say which and when, and the log ends with the last finite state.
    """
    import time
    from ..vehicle.stepping import RunStatus, Stepper
    h = check_dt(dt)
    hc = check_dt(control_dt, "control_dt")
    duration = check_dt(duration, "duration")
    n_sub = int(round(hc / h))
    if n_sub < 1 or abs(n_sub * h - hc) > 1e-9 * max(1.0, hc):
        raise ValueError(f"control_dt ({control_dt!r} s) must be a whole multiple of dt ({dt!r} s)")
    quad = quad if quad is not None else Quadrotor(controller.params)
    stepper = Stepper(controller, quad.as_vehicle(model), h, hc, max_tilt_deg=90.0)
    stepper.reset()
    s = check_state(state0 if state0 is not None else [0, 0, 4.0] + [0.0] * 9).tolist()
    ref_fn = reference if callable(reference) else (lambda t, r=reference: r)
    n_ctrl = int(round(duration / hc))
    T, S, W, REF, ATT, U, SAT = [], [], [], [], [], [], []
    end = None
    wall0 = time.perf_counter()
    for k in range(n_ctrl):
        t = k * hc
        ref = ref_fn(t)
        run = stepper.advance(s, ref, t, 1, ground_z=0.0)
        sample, s, end = run.samples[0], run.state, run.end
        last = sample.output
        T.append(t); S.append(sample.state); W.append(sample.command); REF.append((ref.x, ref.y, ref.z, ref.yaw))
        ATT.append((last.phi_ref, last.theta_ref)); U.append(last.u_T); SAT.append(last.saturated)
        if end is not None:
            T.append(end.t); S.append(s); W.append(sample.command); REF.append(REF[-1]); ATT.append(ATT[-1])
            U.append(U[-1]); SAT.append(SAT[-1])
            break
    else:
        T.append(n_ctrl * hc); S.append(s); W.append(W[-1] if W else quad.hover_rotor_speeds().tolist())
        ref = ref_fn(n_ctrl * hc)
        REF.append((ref.x, ref.y, ref.z, ref.yaw)); ATT.append(ATT[-1] if ATT else (0.0, 0.0))
        U.append(U[-1] if U else 0.0); SAT.append(SAT[-1] if SAT else False)
    status, t_event = (RunStatus.OK, None) if end is None else (end.status, end.t)
    return FlightLog(np.array(T), np.array(S), np.array(W), np.array(REF), np.array(ATT),
                     np.array(U), np.array(SAT, dtype=bool), status, t_event,
                     "flight completed" if end is None else end.message, time.perf_counter() - wall0)


# ----------------------------------------------------------- ground-truth stand-off
@dataclass(frozen=True)
class PathSamples:
    """A car path sampled in time: t [s], x, y [m], yaw [rad], speed [m/s] (arrays).
    The same fields as ``matfly_core.scenario.car``'s trajectory, which can be used instead."""

    t: np.ndarray
    x: np.ndarray
    y: np.ndarray
    yaw: np.ndarray
    speed: np.ndarray


def synthetic_car_path(duration: float = 33.0, dt: float = 0.01) -> PathSamples:
    """A stand-in for the ESP-on car: MAT-Fly's speed profile (rest, 3.75 m/s at 5 s,
    13.7 m/s at 15 s, 22.2 m/s from 21 s), speed linear in between, and a 3.5 m lane
    change to the left between x = 160 m and 240 m (cosine ramps 160-188 m up,
    213-240 m down). For tests and for when the car model is not at hand."""
    duration = check_dt(duration, "duration")
    t = np.arange(0.0, duration + 0.5 * dt, check_dt(dt))
    speed = np.interp(t, [0.0, 5.0, 15.0, 21.0, 1e9], [0.0, 3.75, 13.7, 22.2, 22.2])
    x = np.concatenate([[0.0], np.cumsum(0.5 * (speed[1:] + speed[:-1]) * np.diff(t))])

    def ramp(u):
        u = np.clip(u, 0.0, 1.0)
        return 0.5 - 0.5 * np.cos(np.pi * u)

    y = 3.5 * (ramp((x - 160.0) / 28.0) - ramp((x - 213.0) / 27.0))
    dydx = np.gradient(y, x, edge_order=1) if np.all(np.diff(x) > 0) else np.zeros_like(x)
    dydx = np.nan_to_num(dydx)
    return PathSamples(t, x, y, np.arctan(dydx), speed)


class StandoffReference:
    """Ground-truth following: the reference sits ``standoff`` metres behind the car
    along the road (world -X, as in the paper), at the car's lateral position, ``height``
    above the ground (above the car's z if the path has one), heading along the road.

    car: anything with arrays t, x, y (optionally z); velocities and accelerations for
    the feed-forward come from finite differences. feedforward: "acceleration" (velocity
    and acceleration, the default), "velocity", or "none" (positions only: the loop
    then damps the drone's absolute velocity and trails a moving car).
    """

    def __init__(self, car, standoff: float = 15.0, height: float = 4.0, yaw: float = 0.0,
                 feedforward: str = "acceleration") -> None:
        if feedforward not in ("acceleration", "velocity", "none"):
            raise ValueError(f"feedforward must be 'acceleration', 'velocity' or 'none', "
                             f"got {feedforward!r}")
        t = np.asarray(car.t, float)
        if t.ndim != 1 or t.size < 3 or np.any(np.diff(t) <= 0):
            raise ValueError("car.t must be an increasing 1-D array with at least 3 samples")
        for name, v in (("standoff", standoff), ("height", height), ("yaw", yaw)):
            if not math.isfinite(v):
                raise ValueError(f"{name} must be finite, got {v!r}")
        self.car = car
        self.standoff, self.height, self.yaw_ref, self.feedforward = standoff, height, yaw, feedforward
        cz = getattr(car, "z", None)
        cz = np.zeros_like(t) if cz is None else np.asarray(cz, float)
        self.t = t
        self.car_xyz = np.column_stack([np.asarray(car.x, float), np.asarray(car.y, float), cz])
        self.ref_xyz = self.car_xyz + np.array([-standoff, 0.0, height])
        self.vel = np.gradient(self.ref_xyz, t, axis=0)
        self.acc = np.gradient(self.vel, t, axis=0)
        # one row per sample (position, velocity, acceleration) as plain floats: one
        # bisect + one blend per call is ~10x cheaper than nine np.interp calls
        self._tl = t.tolist()
        self._rows = np.column_stack([self.ref_xyz, self.vel, self.acc]).tolist()

    def car_position(self, t: ArrayLike) -> np.ndarray:
        """Car position(s) (.., 3) at time(s) t [m]."""
        t = np.asarray(t, float)
        return np.stack([np.interp(t, self.t, self.car_xyz[:, i]) for i in range(3)], axis=-1)

    def __call__(self, t: float) -> Reference:
        tl, rows = self._tl, self._rows
        i = bisect.bisect_right(tl, t) - 1
        if i < 0:
            r = rows[0]
        elif i >= len(tl) - 1:
            r = rows[-1]
        else:
            w = (t - tl[i]) / (tl[i + 1] - tl[i])
            r = [a + w * (b - a) for a, b in zip(rows[i], rows[i + 1])]
        ff = self.feedforward
        if ff == "none":
            return Reference(r[0], r[1], r[2], self.yaw_ref)
        if ff == "velocity":
            return Reference(r[0], r[1], r[2], self.yaw_ref, r[3], r[4], r[5])
        return Reference(r[0], r[1], r[2], self.yaw_ref, *r[3:9])

    def standoff_error(self, log: FlightLog) -> np.ndarray:
        """(N,) horizontal drone-car distance minus the stand-off [m] along a flight."""
        car = self.car_position(log.t)
        dist = np.hypot(car[:, 0] - log.state[:, 0], car[:, 1] - log.state[:, 1])
        return dist - self.standoff

    def start_state(self) -> np.ndarray:
        """Hover at the reference point of t = 0."""
        s = np.zeros(12)
        s[0:3] = self.ref_xyz[0]
        s[8] = self.yaw_ref
        return s
