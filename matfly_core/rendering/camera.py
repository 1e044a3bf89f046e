"""The pinhole camera: intrinsics, pose, projection, and the mount on the drone.

Conventions (DESIGN.md): camera axes are OpenCV's (x right, y down, z forward);
image coordinates u right, v down; pixel (row i, column j) covers [j, j+1) x [i, i+1),
its centre is (j + 0.5, i + 0.5); the principal point is (W/2, H/2); square pixels;
the field of view is measured across the *shorter* image side.

Pinhole model, for a point p_c = (x, y, z) in camera coordinates (z > 0):

    u = f x / z + W/2,     v = f y / z + H/2,     f = (min(W, H) / 2) / tan(fov / 2)
"""
from __future__ import annotations

import copy
import dataclasses
import functools
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike

from ..common.frames import R_BODY_FROM_CAMERA, check_transform, invert_transform, rot_y

__all__ = ["Camera", "CameraMount"]


def _check_size(name: str, value: int) -> int:
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value <= 0:
        raise ValueError(f"camera {name} must be a positive integer number of pixels, got {value!r}")
    return int(value)


@dataclass(frozen=True, eq=False)
class Camera:
    """A pinhole camera with a pose.

    width, height: image size in pixels (positive integers).
    fov_deg: field of view across the shorter image side, degrees, in (0, 180).
    pose: 4x4 world-from-camera transform (metres); identity by default.
    near, far: clipping distances along the optical axis, metres.
    """

    width: int = 400
    height: int = 300
    fov_deg: float = 45.0
    pose: np.ndarray = field(default_factory=lambda: np.eye(4))
    near: float = 0.05
    far: float = 5000.0

    def __post_init__(self) -> None:
        _check_size("width", self.width)
        _check_size("height", self.height)
        fov = self.fov_deg
        if not isinstance(fov, (int, float, np.floating, np.integer)) or not np.isfinite(fov) \
                or not (0.0 < float(fov) < 180.0):
            raise ValueError(f"camera fov_deg must be in the open interval (0, 180) degrees, got {fov!r}")
        if not (np.isfinite(self.near) and np.isfinite(self.far) and 0.0 < self.near < self.far):
            raise ValueError(f"camera clipping needs 0 < near < far (finite, metres), "
                             f"got near={self.near!r}, far={self.far!r}")
        T = check_transform(self.pose, name="camera pose")
        object.__setattr__(self, "pose", T.copy())
        object.__setattr__(self, "fov_deg", float(fov))

    # ----------------------------------------------------------------- presets
    @classmethod
    def paper(cls, **kwargs) -> "Camera":
        """MAT-Fly's onboard image: 800 x 600 pixels, 45 degrees (VRML default)."""
        return cls(width=800, height=600, fov_deg=45.0, **kwargs)

    # -------------------------------------------------------------- intrinsics
    @property
    def focal_px(self) -> float:
        """Focal length in pixels (same along u and v: square pixels)."""
        return 0.5 * min(self.width, self.height) / np.tan(np.radians(self.fov_deg) / 2.0)

    @property
    def principal_point(self) -> tuple[float, float]:
        """(cx, cy) = (W/2, H/2) in pixels."""
        return 0.5 * self.width, 0.5 * self.height

    @property
    def K(self) -> np.ndarray:
        """3x3 intrinsic matrix [[f, 0, cx], [0, f, cy], [0, 0, 1]]."""
        f = self.focal_px
        cx, cy = self.principal_point
        return np.array([[f, 0.0, cx], [0.0, f, cy], [0.0, 0.0, 1.0]])

    @property
    def fov_x_deg(self) -> float:
        """Horizontal field of view, degrees."""
        return float(np.degrees(2.0 * np.arctan(0.5 * self.width / self.focal_px)))

    @property
    def fov_y_deg(self) -> float:
        """Vertical field of view, degrees."""
        return float(np.degrees(2.0 * np.arctan(0.5 * self.height / self.focal_px)))

    # -------------------------------------------------------------------- pose
    @property
    def position(self) -> np.ndarray:
        """Camera centre in the world frame (m)."""
        return self.pose[:3, 3].copy()

    @property
    def view(self) -> np.ndarray:
        """4x4 camera-from-world transform (the inverse of ``pose``)."""
        return invert_transform(self.pose)

    def with_pose(self, pose: ArrayLike) -> "Camera":
        """A copy of this camera at a new world-from-camera pose (4x4): only the pose is
        checked again (the rest was checked when this camera was made)."""
        T = check_transform(np.asarray(pose, dtype=float), name="camera pose")
        cam = copy.copy(self)
        object.__setattr__(cam, "pose", T.copy())
        return cam

    def resized(self, width: int, height: int) -> "Camera":
        """A copy with another image size, same field of view and pose."""
        return dataclasses.replace(self, width=width, height=height)

    def look_at(self, eye: ArrayLike, target: ArrayLike, up: ArrayLike = (0.0, 0.0, 1.0)) -> "Camera":
        """A copy placed at ``eye`` looking at ``target`` (world, m), image 'up' towards ``up``.

        When the view direction is parallel to ``up`` (looking straight down, say), the
        world +X axis is used as image 'up' instead, so the pose is always defined.
        """
        eye = np.asarray(eye, dtype=float).reshape(3)
        target = np.asarray(target, dtype=float).reshape(3)
        up = np.asarray(up, dtype=float).reshape(3)
        for name, v in (("eye", eye), ("target", target), ("up", up)):
            if not np.all(np.isfinite(v)):
                raise ValueError(f"look_at {name} must be finite, got {v.tolist()}")
        forward = target - eye
        dist = np.linalg.norm(forward)
        if dist < 1e-9:
            raise ValueError(f"look_at needs eye != target, got both at {eye.tolist()}")
        z = forward / dist
        x = np.cross(z, up)
        if np.linalg.norm(x) < 1e-9 * max(1.0, np.linalg.norm(up)):
            x = np.cross(z, np.array([1.0, 0.0, 0.0]))
            if np.linalg.norm(x) < 1e-9:
                x = np.cross(z, np.array([0.0, 1.0, 0.0]))
        x /= np.linalg.norm(x)
        y = np.cross(z, x)
        T = np.eye(4)
        T[:3, 0], T[:3, 1], T[:3, 2], T[:3, 3] = x, y, z, eye
        return self.with_pose(T)

    # -------------------------------------------------------------- projection
    def to_camera(self, points: ArrayLike) -> np.ndarray:
        """World points (N, 3) in camera coordinates (N, 3), metres."""
        p = np.asarray(points, dtype=float).reshape(-1, 3)
        R = self.pose[:3, :3]
        return (p - self.pose[:3, 3]) @ R

    def project(self, points: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
        """Project world points (N, 3) to pixels.

        Returns ``(uv, depth)``: uv (N, 2) in pixels (continuous image coordinates, so the
        centre of pixel (i, j) is (j + 0.5, i + 0.5)), NaN for points with depth <= 0;
        depth (N,) the distance along the optical axis in metres (negative behind).
        """
        pc = self.to_camera(points)
        z = pc[:, 2]
        f = self.focal_px
        cx, cy = self.principal_point
        with np.errstate(divide="ignore", invalid="ignore"):
            uv = np.stack([f * pc[:, 0] / z + cx, f * pc[:, 1] / z + cy], axis=1)
        uv[z <= 0] = np.nan
        return uv, z

    def pixel_rays(self) -> np.ndarray:
        """Camera-frame directions (H, W, 3) through every pixel centre, with z = 1."""
        f = self.focal_px
        cx, cy = self.principal_point
        u = (np.arange(self.width) + 0.5 - cx) / f
        v = (np.arange(self.height) + 0.5 - cy) / f
        uu, vv = np.meshgrid(u, v)
        return np.stack([uu, vv, np.ones_like(uu)], axis=-1)

    def unproject(self, depth: ArrayLike) -> np.ndarray:
        """World points (H, W, 3) of every pixel centre from a depth image (along the axis, m).

        Pixels with infinite depth (sky) give inf/NaN coordinates.
        """
        depth = np.asarray(depth, dtype=float)
        if depth.shape != (self.height, self.width):
            raise ValueError(f"depth must have shape {(self.height, self.width)}, got {depth.shape}")
        with np.errstate(invalid="ignore"):
            pc = self.pixel_rays() * depth[..., None]
            return pc @ self.pose[:3, :3].T + self.pose[:3, 3]


@dataclass(frozen=True)
class CameraMount:
    """The camera rigidly fixed to the drone ("eye-in-hand", no gimbal).

    tilt_deg: downward tilt of the optical axis from the body x axis, degrees
        (positive looks down; 15 degrees centres a car 15 m ahead and 4 m below).
    offset: camera centre in the body frame (x forward, y left, z up), metres.
    """

    tilt_deg: float = 15.0
    offset: tuple[float, float, float] = (0.08, 0.0, -0.04)

    def __post_init__(self) -> None:
        if not np.isfinite(self.tilt_deg) or not -90.0 <= self.tilt_deg <= 90.0:
            raise ValueError(f"camera mount tilt_deg must be in [-90, 90] degrees, got {self.tilt_deg!r}")
        off = np.asarray(self.offset, dtype=float)
        if off.shape != (3,) or not np.all(np.isfinite(off)):
            raise ValueError(f"camera mount offset must be 3 finite numbers (m), got {self.offset!r}")

    @property
    def T_body_camera(self) -> np.ndarray:
        """4x4 body-from-camera transform (a new array)."""
        return self._T_body_camera.copy()

    @functools.cached_property
    def _T_body_camera(self) -> np.ndarray:
        T = np.eye(4)
        T[:3, :3] = rot_y(np.radians(self.tilt_deg)) @ R_BODY_FROM_CAMERA
        T[:3, 3] = self.offset
        return T

    def camera_pose(self, T_world_body: ArrayLike) -> np.ndarray:
        """World-from-camera pose (4x4) for a drone at world-from-body pose ``T_world_body``."""
        return check_transform(T_world_body, name="drone pose") @ self._T_body_camera

    def place(self, camera: Camera, T_world_body: ArrayLike) -> Camera:
        """``camera`` posed on a drone at ``T_world_body``."""
        return camera.with_pose(self.camera_pose(T_world_body))
