"""Tests for matfly_core.scenario.scenarios: the three named scenarios, the VR-offset translation,
the hilly road (heights vs the spline design, the car on the road surface), bad input."""
from __future__ import annotations

import numpy as np
import pytest

from matfly_core.scenario import car, scenarios as S
from matfly_core.common.frames import check_transform, matrix_to_euler_zyx


@pytest.fixture(scope="module")
def tracking():
    return S.get_scenario("object_tracking")


@pytest.fixture(scope="module")
def hilly():
    return S.get_scenario("speed_change")


def test_names_and_unknown_name():
    assert S.scenario_names() == ["object_tracking", "two_cars", "speed_change"]
    with pytest.raises(ValueError, match="unknown scenario 'nope'.*object_tracking, two_cars, speed_change"):
        S.get_scenario("nope")
    with pytest.raises(ValueError, match="unknown parameter.*'speed'.*allowed"):
        S.get_scenario("object_tracking", speed=3)


def test_object_tracking(tracking):
    sc = tracking
    assert sc.duration == 33.0 and sc.followed_car == "car"
    assert list(sc.cars) == ["car"]
    assert sc.cars["car"].esp_enabled
    assert sc.world.object("car").kind == "car"
    # the body is blue: the car mesh has faces of exactly that colour
    cols = {tuple(int(v) for v in c) for c in np.unique(sc.world.object("car").colors, axis=0)}
    assert S.BLUE in cols and S.RED not in cols
    w = sc.world_at(21.0)
    assert w is sc.world
    assert np.allclose(w.pose("car"), sc.cars["car"].pose(21.0))
    check_transform(w.pose("car"))
    assert min(car.gate_clearance(sc.cars["car"])) > 0


def test_vr_offsets_in_world_axes():
    # VR [x, y_up, z] with z to the right -> world (x, -z, y_up)
    assert np.allclose(S.vr_to_world([5, 0, 0]), [5, 0, 0])
    assert np.allclose(S.vr_to_world([0, 0, 2]), [0, -2, 0])
    assert np.allclose(S.vr_to_world([0.5, 0, -2.5]), [0.5, 2.5, 0])
    assert np.allclose(S.vr_to_world([0, 1, 0]), [0, 0, 1])
    with pytest.raises(ValueError, match="VR offset"):
        S.vr_to_world([1, 2])


@pytest.mark.parametrize("offset, expect", [("same", (0, 0)), ("ahead", (5, 0)), ("side", (0, -2)),
                                            ("ahead_left", (0.5, 2.5)), ((1.0, 0.0, 1.0), (1, -1))])
def test_two_cars_offsets(offset, expect):
    sc = S.get_scenario("two_cars", offset=offset)
    assert set(sc.cars) == {"car", "car2"} and sc.followed_car == "car"
    assert sc.cars["car"].esp_enabled and not sc.cars["car2"].esp_enabled
    # before the ESP acts (t = 10 s) both runs are identical, so the poses differ by the offset
    d = sc.car_pose("car2", 10.0)[:3, 3] - sc.car_pose("car", 10.0)[:3, 3]
    assert np.allclose(d, [expect[0], expect[1], 0.0])
    w = sc.world_at(30.0)
    # the ESP-off car has left the path by 30 s; the ESP-on one has not
    assert abs(w.pose("car2")[1, 3] - expect[1]) > 2.0
    assert abs(w.pose("car")[1, 3]) < 0.5
    with pytest.raises(ValueError, match="unknown car"):
        sc.car_pose("car3", 1.0)


def test_two_cars_bad_offset():
    with pytest.raises(ValueError, match="unknown offset 'beside'.*same, ahead, side"):
        S.get_scenario("two_cars", offset="beside")


def test_speed_change_speeds_up_half_way(hilly):
    tr = hilly.cars["car"]
    assert hilly.duration == 33.0
    v = lambda t: tr.at(t, "speed")  # noqa: E731
    assert abs(v(25.0) - 20.0) < 1.0
    assert v(33.0) > 33.0 and v(33.0) < 37.5  # towards 37 m/s
    accel = np.gradient(tr.speed, tr.t)
    late = tr.t > 15.0  # after the cruise is reached
    assert np.max(np.abs(accel[late & (tr.t < 25.5)])) < 0.5
    assert tr.t[late][np.argmax(accel[late] > 2.0)] == pytest.approx(26.0, abs=0.5)  # the sharp speed-up
    assert tr.lost_time is None
    assert np.max(np.abs(tr.lateral_error)) < 0.5  # it follows the curves


def test_speed_change_road_is_hilly_and_the_car_on_it(hilly):
    road = S.hilly_road()
    z = road.path.z
    assert 8.0 < z.max() - z.min() < 9.5  # MAT-Fly: height changes up to 8.7 m
    tr = hilly.cars["car"]
    assert tr.z.max() - tr.z.min() > 6.0
    # reference: the design formula z(s) = H/2 (1 - cos(2 pi s / 420)) along the path
    s0 = float(np.interp(0.0, road.path.xy[:, 0], road.path.s))
    ds = road.path.s - s0
    ok = ds > 0
    assert np.allclose(z[ok], 8.7 / 2 * (1 - np.cos(2 * np.pi * ds[ok] / 420.0)), atol=0.02)
    # the car sits on the road surface (independent lookup from the mesh vertices)
    verts = road.mesh.vertices
    from scipy.spatial import cKDTree
    _, i = cKDTree(verts[:, :2]).query(np.c_[tr.x, tr.y], k=4)
    assert np.max(np.abs(verts[i, 2].mean(axis=1) - tr.z)) < 0.3
    # pose: pitch follows the grade, roll the bank (both small, both non-zero somewhere)
    assert 0.03 < np.max(np.abs(tr.pitch)) < 0.1
    assert 0.01 < np.max(np.abs(tr.roll)) < 0.06
    T = hilly.car_pose("car", 30.0)
    check_transform(T)
    roll, pitch, yaw = matrix_to_euler_zyx(T[:3, :3])
    assert pitch == pytest.approx(tr.at(30.0, "pitch"), abs=1e-6)
    # climbing at 30 s (z rises) means nose up, i.e. negative pitch in Rz Ry Rx
    assert tr.at(30.5, "z") > tr.at(29.5, "z") and pitch < 0


def test_animation_and_world_at(hilly):
    t, poses = hilly.animation(rate=5.0)
    assert t[0] == 0 and t[-1] == pytest.approx(33.0)
    assert poses["car"].shape == (len(t), 4, 4)
    w = hilly.world_at(12.3)
    assert np.allclose(w.pose("car"), hilly.car_pose("car", 12.3))
    with pytest.raises(ValueError, match="finite"):
        hilly.world_at(float("nan"))


def test_params_are_frozen_and_checked():
    p = S.ObjectTrackingParams()
    with pytest.raises(Exception):
        p.seed = 3  # frozen
    with pytest.raises(ValueError, match="seed"):
        S.ObjectTrackingParams(seed=-1)
    with pytest.raises(ValueError, match="mu"):
        S.get_scenario("object_tracking", mu=0.0)
    with pytest.raises(ValueError, match="duration"):
        S.SpeedChangeParams(duration=0.0)
    with pytest.raises(ValueError, match="hill_height"):
        S.SpeedChangeParams(hill_height=-2.0)


def test_cached_runs_are_deterministic():
    a = S.get_scenario("two_cars", offset="same")
    b = S.get_scenario("two_cars", offset="same")
    assert a.cars["car2"] is b.cars["car2"]  # cached
    assert a.world is not b.world  # each scenario poses its own world
    fresh = car.simulate(car.CarParams(mu=car.LANE_CHANGE_MU), False)
    assert np.array_equal(fresh.y, a.cars["car2"].y)
