"""Tests for the image-based reference generator (matfly_core.flight_control.reference).

Independent references: the pinhole projection of ``Camera.project`` (a second code path
from world points to pixels: the generator goes back from pixels to rays), the analytic
forward-Euler PI sums of the paper's loops, and the 1 / range law of a pinhole image size.
"""
from __future__ import annotations

import math

import numpy as np
import pytest

from matfly_core.rendering.camera import Camera, CameraMount
from matfly_core.common.frames import pose_from_xyz_euler
from matfly_core.flight_control.reference import F_PAPER_PX, ReferenceGains, ReferenceGenerator

CAM = Camera(width=400, height=300)
MOUNT = CameraMount()


def state(x=0.0, y=0.0, z=4.0, roll=0.0, pitch=0.0, yaw=0.0):
    s = np.zeros(12)
    s[0:3] = (x, y, z)
    s[6:9] = (roll, pitch, yaw)
    return s


def box_of(point, s, half_size_m=0.9):
    """A square box around the projection of a world point, its side the projection of
    2 x half_size_m at the point's depth (a ball-like target), pixels."""
    T = pose_from_xyz_euler(s[0], s[1], s[2], s[6], s[7], s[8])
    cam = MOUNT.place(CAM, T)
    uv, depth = cam.project(np.asarray(point, float)[None])
    side = 2 * half_size_m * CAM.focal_px / depth[0]
    u, v = uv[0]
    return (u - side / 2, v - side / 2, side, side)


def test_paper_gains_are_the_printed_ones_and_frozen():
    g = ReferenceGains.paper()
    assert (g.kp_psi, g.ki_psi, g.kp_theta, g.ki_theta) == (1e-5, 1e-3, 1e-5, 1e-3)
    assert (g.kp_x, g.ki_x, g.kp_y, g.ki_y) == (1e-6, 6e-6, 1e-2, 1e-2)
    assert (g.kp_z, g.ki_z, g.kd_z) == (15.0, 57.5, 3.75)
    assert g.x_error == "area" and not g.derotate and not g.feedforward
    with pytest.raises(Exception):
        g.kp_x = 1.0  # frozen


@pytest.mark.parametrize("bad", [dict(kp_x=math.nan), dict(ki_psi=math.inf), dict(x_error="volume"),
                                 dict(range_cue="width"), dict(ground_z_m=math.nan), dict(ff_alpha=0.0), dict(max_offset_m=0.0)])
def test_bad_gains_raise(bad):
    with pytest.raises(ValueError):
        ReferenceGains(**bad)


def test_unknown_gain_name_in_with_():
    with pytest.raises(ValueError, match="unknown"):
        ReferenceGains().with_(kp_w=1.0)


def test_paper_yaw_loop_is_forward_euler_pi():
    """psi_r = psi_0 + K_P e_u + K_I sum(e_u dt): after n frames with the same box, with raw
    pixels scaled to the 800 x 600 focal (derotate off)."""
    g = ReferenceGains.paper()
    gen = ReferenceGenerator(CAM, MOUNT, g)
    box = (100, 120, 40, 40)                       # centre u = 120 -> e_u = 80 px at 400 x 300
    e = 80.0 * F_PAPER_PX / CAM.focal_px
    s = state()
    for n in range(1, 6):
        out = gen.step(s, box)
        assert out.e_u == pytest.approx(80.0)
        assert out.reference.yaw == pytest.approx(1e-5 * e + 1e-3 * n * e * 0.05, rel=1e-12)


def test_signs_left_means_turn_left_above_means_climb_small_means_go_forward():
    gen = ReferenceGenerator(CAM, MOUNT)
    s = state()
    W, H = CAM.width, CAM.height
    c = (W / 2 - 20, H / 2 - 20, 40, 40)
    out0 = gen.step(s, c)                          # calibrates the reference size
    gen2 = ReferenceGenerator(CAM, MOUNT)
    gen2.step(s, c)
    left_up_small = (W / 2 - 15 - 60, H / 2 - 15 - 40, 30, 30)
    out = None
    for _ in range(10):
        out = gen2.step(s, left_up_small)
    assert out.e_u > 0 and out.e_v > 0
    assert out.reference.yaw > s[8]                # target left: turn left (+yaw, Z up)
    assert out.reference.z > out0.reference.z      # target above centre: climb
    fwd = out.reference.x - s[0]
    assert fwd > 0                                 # target smaller (farther): go forward


def test_range_from_size_and_target_estimate_match_the_pinhole_projection():
    """Calibrated at 15 m, the range of a target seen from elsewhere follows the 1/range
    law of the pinhole image, and the target estimate lands on the true point."""
    target0 = np.array([15.0, 0.0, 0.7])
    s0 = state(0, 0, 4.0)
    gen = ReferenceGenerator(CAM, MOUNT, ReferenceGains(range_cue="area"))
    gen.step(s0, box_of(target0, s0))
    # the drone 5 m closer, 2 m to the side, yawed towards it, pitched 8 deg and rolled 5
    s1 = state(5.0, 2.0, 4.5, roll=math.radians(5), pitch=math.radians(8),
               yaw=math.atan2(-2.0, 10.0))
    gen.target_xy = None                            # re-acquire (no filter memory)
    out = gen.step(s1, box_of(target0, s1))
    C = np.array([5.0, 2.0, 4.5])
    true_range = np.linalg.norm(target0 - C)
    assert out.range_m == pytest.approx(true_range, rel=0.03)
    assert out.target[0] == pytest.approx(target0[0], abs=0.4)
    assert out.target[1] == pytest.approx(target0[1], abs=0.4)


def ground_box_of(contact, s, height_px_scale=1.0):
    """A box whose bottom edge's middle is the projection of the ground point ``contact``
    (the wheels on the road, z = 0) and whose top is the projection of the point 1.4 m
    above it, its height scaled by ``height_px_scale`` about the bottom (a box too tall)."""
    T = pose_from_xyz_euler(s[0], s[1], s[2], s[6], s[7], s[8])
    cam = MOUNT.place(CAM, T)
    pts = np.array([contact, np.asarray(contact) + [0.0, 0.0, 1.4]], float)
    uv, _ = cam.project(pts)
    (ub, vb), (_, vt) = uv
    h = (vb - vt) * height_px_scale
    return (ub - h / 2, vb - h, h, h)


def test_ground_range_follows_the_ground_distance_of_the_box_bottom():
    """The "ground" cue: calibrated on a first box 15 m ahead (d_ref), the horizontal range
    it reads elsewhere is the true horizontal distance to the wheels' ground point (from
    ``Camera.project``, a second path from world to pixels) plus the first box's offset,
    whatever the drone's attitude and height; a box 30 % too tall (its bottom edge kept)
    reads the same range, where the height cue reads it 30 % short."""
    contact0 = np.array([15.0, 0.0, 0.0])
    s0 = state(0, 0, 4.0)
    gen = ReferenceGenerator(CAM, MOUNT, ReferenceGains(range_cue="ground"))
    out0 = gen.step(s0, ground_box_of(contact0, s0))
    C0 = gen._ray(list(s0), 0.0, 0.0)[0]
    d0 = math.hypot(*(contact0[:2] - C0[:2]))
    offset = 15.0 - d0
    for s1, contact in ((state(4.0, 1.5, 5.0, roll=math.radians(4), pitch=math.radians(7), yaw=0.1),
                         np.array([22.0, 0.5, 0.0])),
                        (state(2.0, -1.0, 3.2, pitch=math.radians(-5)), np.array([14.0, -2.0, 0.0]))):
        gen.target_xy = None                              # re-acquire (no filter memory, no gate)
        out = gen.step(s1, ground_box_of(contact, s1))
        C = gen._ray(list(s1), 0.0, 0.0)[0]
        elev = math.atan2(out.target[2] - C[2], math.hypot(*(np.asarray(out.target[:2]) - C[:2])))
        horizontal = out.range_m * math.cos(elev)
        assert horizontal == pytest.approx(math.hypot(*(contact[:2] - C[:2])) + offset, abs=0.02)
        gen.target_xy = None
        tall = gen.step(s1, ground_box_of(contact, s1, 1.3))
        assert tall.range_m == pytest.approx(out.range_m, rel=0.02)
    height = ReferenceGenerator(CAM, MOUNT, ReferenceGains(range_cue="height"))
    height.step(s0, ground_box_of(contact0, s0))
    height.target_xy = None
    assert height.step(s0, ground_box_of(contact0, s0, 1.3)).range_m == pytest.approx(out0.range_m / 1.3, rel=0.02)


def test_derotation_removes_the_drone_attitude_from_the_image_errors():
    """The same target seen from a level and a pitched/rolled drone: the raw e_v differs by
    about f tan(pitch), the level-virtual-camera errors agree."""
    target = np.array([15.0, 1.0, 0.7])
    level, tilted = state(), state(roll=math.radians(6), pitch=math.radians(10))
    a = ReferenceGenerator(CAM, MOUNT).step(level, box_of(target, level))
    b = ReferenceGenerator(CAM, MOUNT).step(tilted, box_of(target, tilted))
    assert abs(a.e_v - b.e_v) > 0.5 * CAM.focal_px * math.tan(math.radians(10))
    assert b.e_u_virtual == pytest.approx(a.e_u_virtual, abs=1.0)
    assert b.e_v_virtual == pytest.approx(a.e_v_virtual, abs=1.0)


def test_lost_target_coasts_on_the_last_velocity_then_holds():
    g = ReferenceGains(coast_s=0.2)
    gen = ReferenceGenerator(CAM, MOUNT, g)
    s = state()
    tgt = np.array([15.0, 0.0, 0.7])
    for k in range(40):                             # a target moving at 2 m/s along X
        p = tgt + [0.1 * k, 0, 0]
        sk = state(x=0.1 * k)
        out = gen.step(sk, box_of(p, sk))
    assert not out.lost
    vx = out.reference.vx
    assert vx == pytest.approx(2.0, abs=0.3)
    x0 = out.reference.x
    outs = [gen.step(s, None) for _ in range(8)]
    assert all(o.lost for o in outs)
    assert outs[0].reference.x == pytest.approx(x0 + vx * 0.05)
    assert outs[-1].lost_for == pytest.approx(0.4)
    assert outs[-1].reference.x == outs[-2].reference.x    # held after coast_s
    assert outs[-1].reference.vx == 0.0


def test_bad_state_and_constructor_input():
    gen = ReferenceGenerator(CAM, MOUNT)
    with pytest.raises(ValueError):
        gen.step([0.0] * 11 + [math.nan], (1, 1, 5, 5))
    with pytest.raises(ValueError):
        ReferenceGenerator(CAM, MOUNT, d_ref=-1.0)
    with pytest.raises(ValueError):
        ReferenceGenerator(CAM, MOUNT, area_ref=math.nan)
