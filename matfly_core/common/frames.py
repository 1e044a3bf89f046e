"""Rotations and homogeneous transforms, in the book's conventions.

World frame: X along the road, Y to the left, Z up (metres).
Body frame: x forward, y left, z up.
Attitude: ZYX Euler angles (yaw psi, pitch theta, roll phi), in radians, with

    R = Rz(psi) @ Ry(theta) @ Rx(phi)        (world from body)

so that ``R @ e_z`` is the thrust direction of paper eq. (4).
Camera frame: OpenCV (x right, y down, z forward).

A homogeneous transform ``T`` (4 x 4) named ``T_a_b`` maps coordinates in frame b
to coordinates in frame a: ``p_a = T_a_b @ p_b``.
"""
from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike

__all__ = [
    "rot_x", "rot_y", "rot_z", "euler_zyx_to_matrix", "euler_zyx_matrices", "euler_zyx_pose", "zyx_rows",
    "matrix_to_euler_zyx",
    "transform", "invert_transform", "transform_points", "check_rotation",
    "check_transform", "R_BODY_FROM_CAMERA", "wrap_angle",
]

#: Rotation taking OpenCV camera axes (x right, y down, z forward) to body axes
#: (x forward, y left, z up) for a camera looking straight along body x.
#: Columns are the camera axes written in the body frame.
R_BODY_FROM_CAMERA = np.array([[0.0, 0.0, 1.0],
                               [-1.0, 0.0, 0.0],
                               [0.0, -1.0, 0.0]])


def rot_x(angle: float) -> np.ndarray:
    """Rotation about x by ``angle`` (rad)."""
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def rot_y(angle: float) -> np.ndarray:
    """Rotation about y by ``angle`` (rad)."""
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def rot_z(angle: float) -> np.ndarray:
    """Rotation about z by ``angle`` (rad)."""
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def euler_zyx_to_matrix(roll: float, pitch: float, yaw: float) -> np.ndarray:
    """World-from-body rotation R = Rz(yaw) Ry(pitch) Rx(roll); angles in rad."""
    for name, v in (("roll", roll), ("pitch", pitch), ("yaw", yaw)):
        if not np.isfinite(v):
            raise ValueError(f"{name} must be a finite angle in radians, got {v!r}")
    return np.array(zyx_rows(np.cos(roll), np.sin(roll), np.cos(pitch), np.sin(pitch), np.cos(yaw), np.sin(yaw)))


def zyx_rows(cf, sf, ct, st, cp, sp) -> tuple:
    """The three rows of Rz(yaw) Ry(pitch) Rx(roll) from the cosines and sines of roll (cf,
    sf), pitch (ct, st) and yaw (cp, sp): plain floats, or numpy arrays for many rotations
    at once (each entry then an array), with the same arithmetic either way."""
    return ((cp * ct, cp * st * sf - sp * cf, cp * st * cf + sp * sf),
            (sp * ct, sp * st * sf + cp * cf, sp * st * cf - cp * sf),
            (-st, ct * sf, ct * cf))


def euler_zyx_matrices(roll: ArrayLike, pitch: ArrayLike, yaw: ArrayLike) -> np.ndarray:
    """The rotations (N, 3, 3) of N ZYX Euler angle triples [rad], given as three arrays of
    N: :func:`zyx_rows` on the arrays, the same numbers as :func:`euler_zyx_to_matrix` of
    each triple."""
    roll, pitch, yaw = (np.asarray(a, float) for a in (roll, pitch, yaw))
    rows = zyx_rows(np.cos(roll), np.sin(roll), np.cos(pitch), np.sin(pitch), np.cos(yaw), np.sin(yaw))
    return np.moveaxis(np.array(rows), -1, 0)


def euler_zyx_pose(x: float, y: float, z: float, roll: float, pitch: float, yaw: float) -> np.ndarray:
    """World-from-body pose (4, 4) of a position [m] and ZYX Euler angles [rad] given as
    finite plain floats (the loop's drone and car poses, a frame each): the same numbers as
    :func:`euler_zyx_to_matrix`, without numpy's per-call cost."""
    cos, sin = math.cos, math.sin
    r0, r1, r2 = zyx_rows(cos(roll), sin(roll), cos(pitch), sin(pitch), cos(yaw), sin(yaw))
    return np.array([(*r0, x), (*r1, y), (*r2, z), (0.0, 0.0, 0.0, 1.0)])


def matrix_to_euler_zyx(R: ArrayLike) -> tuple[float, float, float]:
    """(roll, pitch, yaw) in rad of a rotation matrix, pitch in [-pi/2, pi/2].

    At the gimbal lock (|pitch| = pi/2) roll is set to 0 and yaw carries the rest.
    """
    R = check_rotation(R)
    sy = -R[2, 0]
    pitch = float(np.arcsin(np.clip(sy, -1.0, 1.0)))
    if abs(sy) < 1.0 - 1e-12:
        roll = float(np.arctan2(R[2, 1], R[2, 2]))
        yaw = float(np.arctan2(R[1, 0], R[0, 0]))
    else:  # gimbal lock: only yaw - sign*roll is defined
        roll = 0.0
        yaw = float(np.arctan2(-R[0, 1], R[1, 1]))
    return roll, pitch, yaw


def wrap_angle(angle: float) -> float:
    """Angle wrapped to [-pi, pi) (rad)."""
    return float((angle + np.pi) % (2.0 * np.pi) - np.pi)


def _orthonormality(r: list) -> tuple[float, float]:
    """max |R R^T - I| and det R of a 3x3 matrix given as nested lists (plain floats: the
    loop checks three poses a frame, and numpy's matmul and det cost more than the sums)."""
    (a, b, c), (d, e, f), (g, h, i) = r
    err = 0.0
    for j in range(3):
        x0, x1, x2 = r[j]
        for k in range(j, 3):
            y0, y1, y2 = r[k]
            dev = abs(x0 * y0 + x1 * y1 + x2 * y2 - (1.0 if j == k else 0.0))
            if dev > err:
                err = dev
    det = a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g)
    return err, det


def _check_rotation_rows(r: list, name: str, tol: float) -> None:
    """ValueError unless the 3x3 matrix ``r`` (nested lists of floats) is a rotation."""
    if not all(math.isfinite(v) for row in r for v in row):
        raise ValueError(f"{name} must be finite, got {r} (contains NaN or inf)")
    err, det = _orthonormality(r)
    if err > tol or abs(det - 1.0) > tol:
        raise ValueError(
            f"{name} is not a rotation matrix (|R R^T - I| = {err:.3g}, det = {det:.6g}); "
            f"allowed: orthonormal with det = +1 within {tol:g}")


def check_rotation(R: ArrayLike, name: str = "rotation", tol: float = 1e-6) -> np.ndarray:
    """Return ``R`` as a float 3x3 array, or raise ValueError if it is not a rotation."""
    R = np.asarray(R, dtype=float)
    if R.shape != (3, 3):
        raise ValueError(f"{name} must be a 3x3 matrix, got shape {R.shape}")
    _check_rotation_rows(R.tolist(), name, tol)
    return R


def check_transform(T: ArrayLike, name: str = "pose", tol: float = 1e-6) -> np.ndarray:
    """Return ``T`` as a float 4x4 rigid transform, or raise ValueError naming the fault."""
    T = np.asarray(T, dtype=float)
    if T.shape != (4, 4):
        raise ValueError(f"{name} must be a 4x4 homogeneous transform, got shape {T.shape}")
    rows = T.tolist()
    if not all(math.isfinite(v) for row in rows for v in row):
        raise ValueError(f"{name} must be finite, got a matrix containing NaN or inf: {rows}")
    b0, b1, b2, b3 = rows[3]
    if max(abs(b0), abs(b1), abs(b2), abs(b3 - 1.0)) > tol:
        raise ValueError(f"{name} bottom row must be [0, 0, 0, 1], got {rows[3]}")
    _check_rotation_rows([rows[0][:3], rows[1][:3], rows[2][:3]], f"{name} rotation block", tol)
    return T


def transform(R: ArrayLike | None = None, t: ArrayLike | None = None) -> np.ndarray:
    """4x4 homogeneous transform from a rotation R (3x3) and a translation t (3,) in m."""
    T = np.eye(4)
    if R is not None:
        T[:3, :3] = check_rotation(R)
    if t is not None:
        t = np.asarray(t, dtype=float).reshape(-1)
        if t.shape != (3,) or not np.all(np.isfinite(t)):
            raise ValueError(f"translation must be 3 finite numbers, got {t.tolist()}")
        T[:3, 3] = t
    return T


def invert_transform(T: ArrayLike) -> np.ndarray:
    """Inverse of a rigid transform, using R^T (exact for rotations)."""
    T = np.asarray(T, dtype=float)
    out = np.eye(4)
    R = T[:3, :3]
    out[:3, :3] = R.T
    out[:3, 3] = -R.T @ T[:3, 3]
    return out


def transform_points(T: ArrayLike, points: ArrayLike) -> np.ndarray:
    """Apply a 4x4 transform to points of shape (N, 3) (or (3,)); returns the same shape."""
    T = np.asarray(T, dtype=float)
    p = np.asarray(points, dtype=float)
    single = p.ndim == 1
    p2 = p.reshape(-1, 3)
    out = p2 @ T[:3, :3].T + T[:3, 3]
    return out[0] if single else out


def pose_from_xyz_euler(x: float, y: float, z: float, roll: float = 0.0,
                        pitch: float = 0.0, yaw: float = 0.0) -> np.ndarray:
    """World-from-body pose (4x4) from a position (m) and ZYX Euler angles (rad)."""
    return transform(euler_zyx_to_matrix(roll, pitch, yaw), [x, y, z])


__all__.append("pose_from_xyz_euler")
