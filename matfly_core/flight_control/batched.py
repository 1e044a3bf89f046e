"""The flight controller for many drones at once, on columns of states.

:class:`BatchedFlightController` is :class:`~matfly_core.flight_control.controller.FlightController`
(altitude PD, integral backstepping or PID on x and y, the tilt limit, attitude PD, the
mixer inverse with the rotor limits) written on numpy arrays: states (12, N), references
(6, N) (x, y, z [m], yaw [rad], vx, vy [m/s]: the environment's ``reference`` action, the
other feed-forward terms 0), rotor speeds out (4, N). Each column keeps its own integrators;
``reset(mask)`` clears the columns of ``mask``.

The formulas are the scalar controller's, in the same order, so a column agrees with
``FlightController.update`` to rounding (``tests/test_envs_batched.py``). ``inner`` is the
attitude loops alone (the environment's ``attitude`` action level).
"""
from __future__ import annotations

import math
from typing import Optional

import numpy as np

from ..vehicle.drone import QuadParams
from .controller import FlightController, FlightGains, IntegralBacksteppingAxis, attitude_torques

__all__ = ["BatchedFlightController"]


class BatchedFlightController:
    """``update(S, R, dt) -> W``: rotor speeds (4, N) [rad/s] for states S (12, N) and
    references R (6, N), ``dt`` [s] since the last update (the integrators' step)."""

    def __init__(self, n: int, params: QuadParams | None = None, gains: FlightGains | None = None) -> None:
        self.scalar = c = FlightController(params, gains)      # the gains and constants, checked once
        self.params, self.gains, self.n = c.params, c.gains, int(n)
        self.backstepping = isinstance(c.law_x, IntegralBacksteppingAxis)
        self.chi = np.zeros((2, self.n))                        # the x and y integrators
        self.max_tilt = c.max_tilt

    def reset(self, mask: Optional[np.ndarray] = None) -> None:
        """Clear the integrators of the columns of ``mask`` (every column: None)."""
        if mask is None:
            self.chi[:] = 0.0
        else:
            self.chi[:, mask] = 0.0

    def _accel(self, law, i: int, e: np.ndarray, e_dot: np.ndarray, dt: float) -> np.ndarray:
        chi = self.chi[i]
        if self.backstepping:
            ca, cb, lam = law.c_a, law.c_b, law.lam
            e_ib = lam * chi + ca * e + e_dot
            a = (1.0 - ca * ca + lam) * e + (ca + cb) * e_ib - ca * lam * chi + 0.0
        else:
            a = law.kp * e + law.ki * chi + law.kd * e_dot + 0.0
        self.chi[i] = np.minimum(np.maximum(chi + e * dt, -law.limit), law.limit)
        return a

    def update(self, S: np.ndarray, R: np.ndarray, dt: float) -> np.ndarray:
        g = self.gains.attitude
        m, grav, max_thrust = self.scalar._k[:3]
        x, y, z, vx, vy, vz, phi, th, psi = S[:9]
        rx, ry, rz, ryaw, rvx, rvy = R
        cf, ct = np.cos(phi), np.cos(th)
        cp, sp = np.cos(psi), np.sin(psi)
        tilt_c = np.where(cf * ct > 0.5, cf * ct, 0.5)
        u_T = (m * (grav + 0.0) + g.kp_z * (rz - z) + g.kd_z * (0.0 - vz)) / tilt_c
        sat = (u_T < 0.0) | (u_T > max_thrust)
        u_T = np.minimum(np.maximum(u_T, 0.0), max_thrust)
        a_x = self._accel(self.scalar.law_x, 0, rx - x, rvx - vx, dt)
        a_y = self._accel(self.scalar.law_y, 1, ry - y, rvy - vy, dt)
        a_fwd = cp * a_x + sp * a_y
        a_left = -sp * a_x + cp * a_y
        lim = self.max_tilt
        with np.errstate(divide="ignore", invalid="ignore"):
            theta_ref = np.clip(m / u_T * a_fwd, -lim, lim)
            lim_phi = np.sqrt(lim * lim - theta_ref * theta_ref)
            phi_ref = np.minimum(np.maximum(-m / u_T * a_left, -lim_phi), lim_phi)
        thrusting = u_T > 1e-9
        theta_ref = np.where(thrusting, theta_ref, 0.0)
        phi_ref = np.where(thrusting, phi_ref, 0.0)
        e_psi = np.mod(ryaw - psi + math.pi, 2.0 * math.pi) - math.pi
        return self.inner(S, u_T, phi_ref, theta_ref, e_psi, np.zeros(self.n), sat)[0]

    def inner(self, S: np.ndarray, u_T: np.ndarray, phi_ref: np.ndarray, theta_ref: np.ndarray,
              e_psi: np.ndarray, yaw_rate_ref: np.ndarray, sat: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The attitude PD on the roll and pitch references [rad] and the yaw error [rad]
        with the yaw-rate reference [rad/s], then the mixer inverse of the thrust ``u_T``
        [N]: the rotor speeds (4, N) [rad/s] and whether each column saturated."""
        _, _, _, k_t, k_rp, k_y, lo, hi = self.scalar._k
        u_phi, u_theta, u_psi = attitude_torques(self.gains.attitude, S[6], S[7], S[9], S[10], S[11], phi_ref,
                                                 theta_ref, e_psi, yaw_rate_ref, np.cos, np.sin)
        t_, r_, q_, y_ = u_T * k_t, u_phi * k_rp, u_theta * k_rp, u_psi * k_y
        sq = np.stack([t_ - q_ - y_, t_ - r_ + y_, t_ + q_ - y_, t_ + r_ + y_])
        sat = sat | np.any((sq < lo) | (sq > hi), axis=0)
        return np.sqrt(np.minimum(np.maximum(sq, lo), hi)), sat
