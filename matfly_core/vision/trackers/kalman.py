"""A constant-velocity Kalman filter on a box, written out (checked against ``cv2.KalmanFilter``).

State ``x = (cx, cy, w, h, vcx, vcy, vw, vh)``: the box centre and size in pixels and their
rates in pixels per frame; measurement ``z = (cx, cy, w, h)``, px. One frame of ``dt``
frames (1: the rates are per frame)::

    predict   x <- F x,           P <- F P F^T + Q,      F = [[I, dt I], [0, I]]
    correct   K = P H^T (H P H^T + R)^-1,  x <- x + K (z - H x),  P <- P - K H P,  H = [I 0]

``Q`` is a piecewise-constant white acceleration of standard deviation ``accel_px`` per
frame^2 on each coordinate (blocks ``[[dt^4/4, dt^3/2], [dt^3/2, dt^2]] q^2``), ``R`` a
measurement noise of ``measure_px`` px on each coordinate. :func:`cv2_kalman` builds
OpenCV's filter with the same matrices (the tests run both on the same measurements).
"""
from __future__ import annotations

import cv2
import numpy as np
from numpy.typing import ArrayLike

__all__ = ["BoxKalman", "cv2_kalman", "box_to_measurement", "measurement_to_box"]


def box_to_measurement(box: ArrayLike) -> np.ndarray:
    """``(x, y, w, h)`` px -> ``(cx, cy, w, h)`` px."""
    x, y, w, h = (float(v) for v in np.asarray(box, float).reshape(4))
    return np.array([x + w / 2.0, y + h / 2.0, w, h])


def measurement_to_box(z: ArrayLike) -> tuple[float, float, float, float]:
    """``(cx, cy, w, h)`` px -> ``(x, y, w, h)`` px."""
    cx, cy, w, h = (float(v) for v in np.asarray(z, float).reshape(-1)[:4])
    return (cx - w / 2.0, cy - h / 2.0, w, h)


def _matrices(dt: float, accel_px: float, measure_px: float) -> tuple[np.ndarray, ...]:
    I4 = np.eye(4)
    F = np.block([[I4, dt * I4], [np.zeros((4, 4)), I4]])
    H = np.hstack([I4, np.zeros((4, 4))])
    q = accel_px ** 2
    Q = np.block([[dt ** 4 / 4 * q * I4, dt ** 3 / 2 * q * I4], [dt ** 3 / 2 * q * I4, dt ** 2 * q * I4]])
    R = measure_px ** 2 * I4
    return F, H, Q, R


class BoxKalman:
    """The constant-velocity filter on a box (see the module's equations).

    accel_px: white-acceleration standard deviation, px / frame^2 (default 1.0: the car's
    image moves by up to ~3 px per frame in the lane change and changes speed slowly);
    measure_px: a detection's error, px (default 3.0: the cascade's box edges jitter by a
    few px); velocity_px: the initial velocity's standard deviation, px / frame (default 5).
    """

    def __init__(self, box: ArrayLike, dt: float = 1.0, accel_px: float = 1.0, measure_px: float = 3.0,
                 velocity_px: float = 5.0) -> None:
        for name, v in (("dt", dt), ("accel_px", accel_px), ("measure_px", measure_px),
                        ("velocity_px", velocity_px)):
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not np.isfinite(v) or v <= 0:
                raise ValueError(f"{name} must be a finite number > 0, got {v!r}")
        self.F, self.H, self.Q, self.R = _matrices(float(dt), float(accel_px), float(measure_px))
        self.x = np.concatenate([box_to_measurement(box), np.zeros(4)])
        self.P = np.diag([measure_px ** 2] * 4 + [velocity_px ** 2] * 4).astype(float)

    def predict(self) -> np.ndarray:
        """Advance one step; the predicted state (8,)."""
        self.x = self.F @ self.x
        self.P = self.F @ self.P @ self.F.T + self.Q
        return self.x.copy()

    def correct(self, box: ArrayLike) -> np.ndarray:
        """Take in a measured box ``(x, y, w, h)`` px; the corrected state (8,)."""
        z = box_to_measurement(box)
        S = self.H @ self.P @ self.H.T + self.R
        K = np.linalg.solve(S, self.H @ self.P).T      # P H^T S^-1 (S, P symmetric)
        self.x = self.x + K @ (z - self.H @ self.x)
        self.P = self.P - K @ self.H @ self.P
        return self.x.copy()

    def correct_centre(self, box: ArrayLike) -> np.ndarray:
        """Take in only the centre of a measured box ``(x, y, w, h)`` px (its size not
        trusted): the same update with the first two rows of ``H`` and ``R``; the corrected
        state (8,)."""
        z = box_to_measurement(box)[:2]
        H, R = self.H[:2], self.R[:2, :2]
        S = H @ self.P @ H.T + R
        K = np.linalg.solve(S, H @ self.P).T
        self.x = self.x + K @ (z - H @ self.x)
        self.P = self.P - K @ H @ self.P
        return self.x.copy()

    @property
    def box(self) -> tuple[float, float, float, float]:
        """The state's box ``(x, y, w, h)`` px (float)."""
        return measurement_to_box(self.x)


def cv2_kalman(box: ArrayLike, dt: float = 1.0, accel_px: float = 1.0, measure_px: float = 3.0,
               velocity_px: float = 5.0) -> cv2.KalmanFilter:
    """``cv2.KalmanFilter(8, 4)`` with the matrices and start of :class:`BoxKalman`."""
    F, H, Q, R = _matrices(float(dt), float(accel_px), float(measure_px))
    kf = cv2.KalmanFilter(8, 4, 0, cv2.CV_64F)
    kf.transitionMatrix = F
    kf.measurementMatrix = H
    kf.processNoiseCov = Q
    kf.measurementNoiseCov = R
    kf.statePost = np.concatenate([box_to_measurement(box), np.zeros(4)]).reshape(8, 1)
    kf.errorCovPost = np.diag([measure_px ** 2] * 4 + [velocity_px ** 2] * 4).astype(float)
    return kf
