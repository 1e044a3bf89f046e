"""Many quad-rotors stepped at once: the full model's RK4 step on columns of states.

:class:`BatchedQuadrotor` is :class:`~matfly_core.vehicle.drone.Quadrotor`'s ``step`` (the
unrolled RK4 of the full model, ``_rk4_full``) written on numpy arrays: the state is a
(12, N) array, one column a drone, the rotor speeds a (4, N) array. Each numpy operation
then works on N drones for the price of one, which is what makes the state-only
environment fast (:mod:`matfly_core.envs.batched`): the scalar step costs about 25 us a
drone in Python, the batched one about the same for a whole batch.

The formulas are the scalar model's, term for term and in the same order, so a column
agrees with the scalar step to rounding (checked by ``tests/test_envs_batched.py`` against
:meth:`Quadrotor.step` and :class:`~matfly_core.vehicle.drone.DragQuadrotor`). Air drag
(``cda`` > 0) is :class:`DragQuadrotor`'s implicit velocity update after each step.
Motor lag (``QuadParams.motor_tau`` > 0) is not batched: ValueError.
"""
from __future__ import annotations

import math

import numpy as np

from .drone import QuadParams

__all__ = ["BatchedQuadrotor"]


class BatchedQuadrotor:
    """``step(S, W, dt)``: the states (12, N) after one RK4 step of ``dt`` [s] with the rotor
    speeds W (4, N) [rad/s] held; params: the airframe; cda: drag area C_d A [m^2] (0: no
    drag); rho: air density [kg/m^3]."""

    def __init__(self, params: QuadParams | None = None, cda: float = 0.0, rho: float = 1.2) -> None:
        self.params = p = params if params is not None else QuadParams()
        if p.motor_tau > 0.0:
            raise ValueError(f"the batched quad-rotor has no motor lag: QuadParams.motor_tau must be 0, "
                             f"got {p.motor_tau!r} s")
        if not (math.isfinite(cda) and cda >= 0 and math.isfinite(rho) and rho > 0):
            raise ValueError(f"cda must be >= 0 m^2 and rho > 0 kg/m^3, got {cda!r}, {rho!r}")
        self.k_drag = 0.5 * rho * cda / p.m

    def inputs(self, W: np.ndarray) -> tuple:
        """The mixer of the rotor speeds W (4, N) [rad/s]: thrust [N], the three torques
        [N m] and the rotors' net speed [rad/s] (each (N,))."""
        p = self.params
        w1, w2, w3, w4 = W
        s1, s2, s3, s4 = w1 * w1, w2 * w2, w3 * w3, w4 * w4
        bl = p.b * p.l
        return (p.b * (s1 + s2 + s3 + s4), bl * (s4 - s2), bl * (s3 - s1), p.d * (-s1 + s2 - s3 + s4),
                -w1 + w2 - w3 + w4)

    def step(self, S: np.ndarray, W: np.ndarray, dt: float, inputs: tuple | None = None,
             checked: bool = True) -> np.ndarray:
        """States (12, N) one step of ``dt`` [s] later (``inputs``: :meth:`inputs` of W, when
        the caller holds W for several steps; ``checked`` False: the caller's loop has
        checked the shapes and silenced numpy's floating-point warnings)."""
        if checked:
            S, W = np.asarray(S, float), np.asarray(W, float)
            if S.ndim != 2 or S.shape[0] != 12 or W.shape != (4, S.shape[1]):
                raise ValueError(f"states must be (12, N) and rotor speeds (4, N), got {S.shape} and {W.shape}")
            with np.errstate(all="ignore"):
                return self._step(S, W, dt, inputs)
        return self._step(S, W, dt, inputs)

    def _step(self, S: np.ndarray, W: np.ndarray, dt: float, inputs: tuple | None) -> np.ndarray:
        p = self.params
        m, g, Ixx, Iyy, Izz, Jr = p.m, p.g, p.Ixx, p.Iyy, p.Izz, p.Jr
        u_T, u_phi, u_theta, u_psi, om_r = self.inputs(W) if inputs is None else inputs
        a = u_T / m
        cos, sin = np.cos, np.sin
        kx, ky, kz = (Iyy - Izz) / Ixx, (Izz - Ixx) / Iyy, (Ixx - Iyy) / Izz
        jx, jy = Jr * om_r / Ixx, Jr * om_r / Iyy
        bx, by, bz = u_phi / Ixx, u_theta / Iyy, u_psi / Izz

        def f(E, q0, q1, q2):
            (cf, ct, cp), (sf, st, sp) = cos(E), sin(E)       # E: the three Euler angles (3, N)
            k = sf * q1 + cf * q2
            cst = cf * st                                     # the scalar model's cf * st, once
            return (a * (cst * cp + sf * sp), a * (cst * sp - sf * cp), a * cf * ct - g,
                    q0 + k * st / ct, cf * q1 - sf * q2, k / ct,
                    kx * q1 * q2 + jx * q1 + bx, ky * q0 * q2 - jy * q0 + by, kz * q0 * q1 + bz)

        h, h2 = dt, 0.5 * dt
        R = S[6:12]                                   # the rotational state: Euler angles, body rates
        A = np.array(f(R[:3], *R[3:]))                # (9, N): accelerations, Euler rates, body-rate rates
        Rb = R + h2 * A[3:]
        B = np.array(f(Rb[:3], *Rb[3:]))
        Rc = R + h2 * B[3:]
        C = np.array(f(Rc[:3], *Rc[3:]))
        Rd = R + h * C[3:]
        D = np.array(f(Rd[:3], *Rd[3:]))
        h6, hh6 = h / 6.0, h * h / 6.0
        out = np.empty_like(S)
        out[0:3] = S[0:3] + h * S[3:6] + hh6 * (A[0:3] + B[0:3] + C[0:3])
        out[3:12] = S[3:12] + h6 * (A + 2.0 * (B + C) + D)
        if self.k_drag > 0.0:
            v = out[3:6]
            out[3:6] = v * (1.0 / (1.0 + self.k_drag * np.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) * dt))
        return out
