"""The drone's RK4 step of the full model in plain floats: the loop's hot path.

A thousand steps a flight-second, each four evaluations of the rotational model. Positions
and velocities do not feed back into the rotation, so each stage only evaluates the
rotational part; with stage accelerations a1..a4 RK4 reduces to
x' = x + h v + h^2/6 (a1 + a2 + a3),  v' = v + h/6 (a1 + 2 a2 + 2 a3 + a4).

Plain Python (no numba needed): :class:`~matfly_core.vehicle.drone.Quadrotor` runs these
functions as they are until :mod:`.rk4_kernels` has compiled the very same code.
"""
from __future__ import annotations

import math

__all__ = ["stage", "rk4_full"]


def stage(phi, th, psi, p, q, r, a, g, kx, ky, kz, jx, jy, bx, by, bz):
    """The rotational model's derivative at one RK4 stage: the accelerations (3), the Euler
    angles' rates (3) and the body rates' rates (3), for the stage constants ``a .. bz``."""
    cf, sf, ct, st, cp, sp = math.cos(phi), math.sin(phi), math.cos(th), math.sin(th), math.cos(psi), math.sin(psi)
    k = sf * q + cf * r
    cst = cf * st
    return (a * (cst * cp + sf * sp), a * (cst * sp - sf * cp), a * cf * ct - g,
            p + k * st / ct, cf * q - sf * r, k / ct,
            kx * q * r + jx * q + bx, ky * p * r - jy * p + by, kz * p * q + bz)


def rk4_full(x, y, z, vx, vy, vz, e1, e2, e3, w1, w2, w3, a, g, kx, ky, kz, jx, jy, bx, by, bz,
             h):
    """One RK4 step of ``h`` s from the state (position, velocity, ZYX angles, body rates) with
    the stage constants of ``Quadrotor._constants``; the new state as a 12-tuple."""
    h2 = 0.5 * h
    A = stage(e1, e2, e3, w1, w2, w3, a, g, kx, ky, kz, jx, jy, bx, by, bz)
    B = stage(e1 + h2 * A[3], e2 + h2 * A[4], e3 + h2 * A[5],
           w1 + h2 * A[6], w2 + h2 * A[7], w3 + h2 * A[8], a, g, kx, ky, kz, jx, jy, bx, by, bz)
    C = stage(e1 + h2 * B[3], e2 + h2 * B[4], e3 + h2 * B[5],
           w1 + h2 * B[6], w2 + h2 * B[7], w3 + h2 * B[8], a, g, kx, ky, kz, jx, jy, bx, by, bz)
    D = stage(e1 + h * C[3], e2 + h * C[4], e3 + h * C[5],
           w1 + h * C[6], w2 + h * C[7], w3 + h * C[8], a, g, kx, ky, kz, jx, jy, bx, by, bz)
    h6, hh6 = h / 6.0, h * h / 6.0
    return (x + h * vx + hh6 * (A[0] + B[0] + C[0]),
            y + h * vy + hh6 * (A[1] + B[1] + C[1]),
            z + h * vz + hh6 * (A[2] + B[2] + C[2]),
            vx + h6 * (A[0] + 2.0 * (B[0] + C[0]) + D[0]),
            vy + h6 * (A[1] + 2.0 * (B[1] + C[1]) + D[1]),
            vz + h6 * (A[2] + 2.0 * (B[2] + C[2]) + D[2]),
            e1 + h6 * (A[3] + 2.0 * (B[3] + C[3]) + D[3]),
            e2 + h6 * (A[4] + 2.0 * (B[4] + C[4]) + D[4]),
            e3 + h6 * (A[5] + 2.0 * (B[5] + C[5]) + D[5]),
            w1 + h6 * (A[6] + 2.0 * (B[6] + C[6]) + D[6]),
            w2 + h6 * (A[7] + 2.0 * (B[7] + C[7]) + D[7]),
            w3 + h6 * (A[8] + 2.0 * (B[8] + C[8]) + D[8]))
