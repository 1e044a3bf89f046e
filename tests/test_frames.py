"""frames: ZYX Euler angles and transforms, checked against scipy's Rotation."""
import numpy as np
import pytest
from hypothesis import given, settings, strategies as st
from scipy.spatial.transform import Rotation

from matfly_core.common import frames

angles = st.floats(-np.pi, np.pi, allow_nan=False)
pitches = st.floats(-np.pi / 2 + 1e-3, np.pi / 2 - 1e-3, allow_nan=False)


@settings(max_examples=200, deadline=None)
@given(angles, pitches, angles)
def test_euler_matches_scipy_intrinsic_zyx(roll, pitch, yaw):
    # scipy's intrinsic "ZYX" sequence (yaw, pitch, roll) is R = Rz Ry Rx: an independent reference
    ref = Rotation.from_euler("ZYX", [yaw, pitch, roll]).as_matrix()
    np.testing.assert_allclose(frames.euler_zyx_to_matrix(roll, pitch, yaw), ref, atol=1e-12)
    np.testing.assert_allclose(frames.rot_z(yaw) @ frames.rot_y(pitch) @ frames.rot_x(roll), ref, atol=1e-12)


@settings(max_examples=200, deadline=None)
@given(angles, pitches, angles)
def test_matrix_to_euler_round_trip(roll, pitch, yaw):
    R = frames.euler_zyx_to_matrix(roll, pitch, yaw)
    r2, p2, y2 = frames.matrix_to_euler_zyx(R)
    np.testing.assert_allclose(frames.euler_zyx_to_matrix(r2, p2, y2), R, atol=1e-9)
    # and agrees with scipy's decomposition
    ys, ps, rs = Rotation.from_matrix(R).as_euler("ZYX")
    diff = np.array([r2 - rs, p2 - ps, y2 - ys])
    np.testing.assert_allclose((diff + np.pi) % (2 * np.pi) - np.pi, 0.0, atol=1e-7)  # +-pi are one angle


def test_gimbal_lock_is_defined():
    R = frames.euler_zyx_to_matrix(0.3, np.pi / 2, 0.5)
    r, p, y = frames.matrix_to_euler_zyx(R)
    assert r == 0.0 and p == pytest.approx(np.pi / 2)
    np.testing.assert_allclose(frames.euler_zyx_to_matrix(r, p, y), R, atol=1e-9)


def test_thrust_direction_is_R_ez():
    # a positive pitch tilts the thrust towards +x, a positive roll towards -y (paper eq. 5)
    phi, th, psi = 0.1, 0.2, 0.3
    R = frames.euler_zyx_to_matrix(phi, th, psi)
    cf, sf, ct, st_, cp, sp = np.cos(phi), np.sin(phi), np.cos(th), np.sin(th), np.cos(psi), np.sin(psi)
    np.testing.assert_allclose(R[:, 2], [cf * st_ * cp + sf * sp, cf * st_ * sp - sf * cp, ct * cf], atol=1e-12)


def test_transform_inverse_and_points():
    rng = np.random.default_rng(0)
    R = Rotation.random(random_state=1).as_matrix()
    T = frames.transform(R, [1.0, -2.0, 3.0])
    np.testing.assert_allclose(frames.invert_transform(T) @ T, np.eye(4), atol=1e-12)
    np.testing.assert_allclose(frames.invert_transform(T), np.linalg.inv(T), atol=1e-12)
    p = rng.normal(size=(10, 3))
    np.testing.assert_allclose(frames.transform_points(T, p), (T @ np.c_[p, np.ones(10)].T).T[:, :3], atol=1e-12)
    np.testing.assert_allclose(frames.transform_points(T, p[0]), frames.transform_points(T, p)[0])


def test_camera_axes_in_body():
    # OpenCV camera z (forward) is body x, camera x (right) is body -y, camera y (down) is body -z
    M = frames.R_BODY_FROM_CAMERA
    np.testing.assert_allclose(M @ [0, 0, 1], [1, 0, 0])
    np.testing.assert_allclose(M @ [1, 0, 0], [0, -1, 0])
    np.testing.assert_allclose(M @ [0, 1, 0], [0, 0, -1])
    frames.check_rotation(M)


@pytest.mark.parametrize("bad, msg", [
    (np.full((4, 4), np.nan), "NaN"),
    (np.diag([2.0, 1.0, 1.0, 1.0]), "not a rotation"),
    (np.diag([-1.0, 1.0, 1.0, 1.0]), "not a rotation"),
    (np.eye(3), "4x4"),
])
def test_bad_transform_is_named(bad, msg):
    with pytest.raises(ValueError, match=msg):
        frames.check_transform(bad, name="pose")


def test_bad_angle():
    with pytest.raises(ValueError, match="pitch"):
        frames.euler_zyx_to_matrix(0.0, float("nan"), 0.0)


def test_wrap_angle():
    assert frames.wrap_angle(3 * np.pi) == pytest.approx(-np.pi)
    assert frames.wrap_angle(0.5) == pytest.approx(0.5)
