"""camera: the pinhole model, checked against OpenCV's cv2.projectPoints and by hand."""
import cv2
import numpy as np
import pytest

from matfly_core.rendering.camera import Camera, CameraMount
from matfly_core.common.frames import euler_zyx_to_matrix, invert_transform, pose_from_xyz_euler


def test_intrinsics_fov_across_shorter_side():
    cam = Camera(400, 300, 45.0)
    f = 150 / np.tan(np.radians(22.5))
    np.testing.assert_allclose(cam.K, [[f, 0, 200], [0, f, 150], [0, 0, 1]])
    assert cam.fov_y_deg == pytest.approx(45.0)
    assert cam.fov_x_deg > 45.0
    portrait = Camera(300, 400, 45.0)
    assert portrait.fov_x_deg == pytest.approx(45.0)
    assert Camera.paper().width == 800 and Camera.paper().height == 600


def test_project_matches_cv2_projectPoints():
    rng = np.random.default_rng(3)
    cam = Camera(400, 300).look_at([-15.0, 2.0, 4.0], [0.0, 0.0, 0.7])
    pts = rng.uniform([-3, -2, 0], [3, 2, 2], size=(50, 3))
    uv, depth = cam.project(pts)
    view = cam.view
    rvec, _ = cv2.Rodrigues(view[:3, :3])
    ref, _ = cv2.projectPoints(pts, rvec, view[:3, 3], cam.K, None)
    np.testing.assert_allclose(uv, ref.reshape(-1, 2), atol=1e-6)
    assert np.all(depth > 0)


def test_look_at_axes_and_centre():
    cam = Camera(400, 300).look_at([-15.0, 0.0, 0.0], [0.0, 0.0, 0.0])
    R = cam.pose[:3, :3]
    np.testing.assert_allclose(R[:, 2], [1, 0, 0], atol=1e-12)   # optical axis along +X
    np.testing.assert_allclose(R[:, 0], [0, -1, 0], atol=1e-12)  # image right = world -Y (Y is left)
    np.testing.assert_allclose(R[:, 1], [0, 0, -1], atol=1e-12)  # image down = world -Z
    uv, d = cam.project([[0.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]])
    np.testing.assert_allclose(uv[0], [200, 150])
    assert uv[1, 0] < 200 and uv[2, 1] < 150  # left of centre, above centre
    assert d[0] == pytest.approx(15.0)
    straight_down = Camera().look_at([0, 0, 15], [0, 0, 0])
    assert np.isfinite(straight_down.pose).all()


def test_behind_camera_is_nan():
    cam = Camera().look_at([0, 0, 0], [1, 0, 0])
    uv, d = cam.project([[-1.0, 0.0, 0.0]])
    assert np.isnan(uv).all() and d[0] < 0


def test_unproject_inverts_project():
    cam = Camera(64, 48).look_at([-10, 3, 5], [0, 0, 0])
    depth = np.full((48, 64), 7.5, dtype=np.float32)
    pts = cam.unproject(depth)
    uv, d = cam.project(pts.reshape(-1, 3))
    jj, ii = np.meshgrid(np.arange(64) + 0.5, np.arange(48) + 0.5)
    np.testing.assert_allclose(uv, np.c_[jj.ravel(), ii.ravel()], atol=1e-6)
    np.testing.assert_allclose(d, 7.5, atol=1e-9)


def test_mount_tilt_looks_down_and_forward():
    mount = CameraMount(tilt_deg=15.0, offset=(0.0, 0.0, 0.0))
    T_body = pose_from_xyz_euler(-15.0, 0.0, 4.0)
    cam = mount.place(Camera(), T_body)
    axis = cam.pose[:3, 2]
    assert axis[0] > 0.95 and axis[2] < 0
    assert np.degrees(np.arcsin(-axis[2])) == pytest.approx(15.0)
    # yawing the drone by 90 degrees turns the optical axis to +Y (left)
    cam2 = mount.place(Camera(), pose_from_xyz_euler(0, 0, 4, yaw=np.pi / 2))
    assert cam2.pose[1, 2] > 0.95
    np.testing.assert_allclose(invert_transform(mount.T_body_camera) @ mount.T_body_camera, np.eye(4), atol=1e-12)


@pytest.mark.parametrize("kwargs, what", [
    (dict(width=0), "width"), (dict(height=-3), "height"), (dict(width=2.5), "width"),
    (dict(fov_deg=0.0), "fov_deg"), (dict(fov_deg=180.0), "fov_deg"), (dict(fov_deg=float("nan")), "fov_deg"),
    (dict(pose=np.full((4, 4), np.nan)), "NaN"),
    (dict(pose=np.diag([1.0, 1.0, 2.0, 1.0])), "not a rotation"),
])
def test_bad_camera_is_named(kwargs, what):
    with pytest.raises(ValueError, match=what):
        Camera(**kwargs)


def test_bad_mount_and_look_at():
    with pytest.raises(ValueError, match="tilt_deg"):
        CameraMount(tilt_deg=120)
    with pytest.raises(ValueError, match="eye != target"):
        Camera().look_at([1, 1, 1], [1, 1, 1])
    with pytest.raises(ValueError, match="rotation"):
        CameraMount().camera_pose(np.diag([1.0, 2.0, 1.0, 1.0]))
    assert euler_zyx_to_matrix(0, 0, 0).shape == (3, 3)
