"""Tests for matfly_core.scenario.car: the double lane change with ESP on and off, model checks
against the linear bicycle model (analytic), friction-circle and energy limits, the gate
geometry against a brute-force second implementation, bad input."""
from __future__ import annotations

import numpy as np
import pytest

from matfly_core.scenario import car
from matfly_core.common.frames import check_transform, matrix_to_euler_zyx
from matfly_core.scenario.world import World

STRAIGHT = car.Path(np.c_[np.arange(0.0, 3000.0, 10.0), np.zeros(300)])


@pytest.fixture(scope="module")
def esp_on() -> car.CarTrajectory:
    return car.double_lane_change(True)


@pytest.fixture(scope="module")
def esp_off() -> car.CarTrajectory:
    return car.double_lane_change(False)


# ------------------------------------------------------------------ what it must show
def test_esp_on_passes_every_gate(esp_on):
    # reference: the gate table of matfly-facts.md (via car.GATES) and a 4.7 x 1.8 m footprint
    clear = car.gate_clearance(esp_on)
    assert len(clear) == 3
    assert min(clear) > 0.05, clear
    assert esp_on.lost_time is None
    assert np.max(np.abs(esp_on.lateral_error)) < 1.0


def test_esp_on_peak_offset_in_offset_lane(esp_on):
    # MAT-Fly: peak lateral offset 3.82 m at t = 21.4 s; the offset lane is at 3.5 m
    i = int(np.argmax(esp_on.y))
    assert 3.2 < esp_on.y[i] < 4.0
    assert 20.0 < esp_on.t[i] < 22.0
    g2 = car.GATES[1]
    assert g2.x_from - 10 < esp_on.x[i] < g2.x_to


def test_esp_on_follows_speed_profile(esp_on):
    prof = car.MATFLY_PROFILE
    x15 = esp_on.at(15.0, "x") - car.START_X
    assert abs(x15 - prof.distance(15.0)) < 0.10 * prof.distance(15.0)
    for t in (15.0, 25.0):
        assert abs(esp_on.at(t, "speed") - prof.speed(t)) < 0.10 * prof.speed(t)
    # MAT-Fly passes x = 143 m at 18.4 s and x = 268 m at 24.4 s
    assert abs(np.interp(143.0, esp_on.x, esp_on.t) - 18.4) < 0.5
    assert abs(np.interp(268.0, esp_on.x, esp_on.t) - 24.4) < 0.5


def test_esp_off_loses_path_in_second_half_and_stops(esp_off):
    lost = esp_off.lost_time
    assert lost is not None
    x_lost = esp_off.at(lost, "x")
    assert x_lost > car.GATES[1].x_to, "the car must lose it in the second half (after gate 2)"
    spun = np.max(np.abs(esp_off.slip)) > np.radians(90)
    assert np.max(np.abs(esp_off.lateral_error)) > 2.0 or spun
    assert min(car.gate_clearance(esp_off)) < 0
    # it brakes to a stop past the exit gate (MAT-Fly: x = 313.8 m, 5.0 m aside, t ~ 30 s)
    assert esp_off.speed[-1] < 0.05
    assert car.GATES[2].x_to < esp_off.x[-1] < 360.0
    stopped = (esp_off.t > lost) & (esp_off.speed < 0.05)
    assert stopped.any()
    assert esp_off.t[np.argmax(stopped)] < 32.0


def test_only_the_esp_switch_differs(esp_on, esp_off):
    assert esp_on.params == esp_off.params
    assert np.all(esp_off.esp_moment == 0)
    assert np.max(np.abs(esp_on.esp_moment)) > 100.0  # the ESP did work
    # identical until the ESP first acts
    k = int(np.argmax(np.abs(esp_on.esp_moment) > 0))
    assert k > 0
    assert np.array_equal(esp_on.x[:k], esp_off.x[:k])


def test_deterministic():
    params = car.CarParams(mu=car.LANE_CHANGE_MU)
    a = car.simulate(params, False)
    b = car.simulate(params, False)
    for name in ("t", "x", "y", "yaw", "speed", "steer", "yaw_rate", "slip"):
        assert np.array_equal(getattr(a, name), getattr(b, name)), name


def test_dry_road_esp_off_keeps_control():
    # the contrast comes from the wet road: at mu = 1 the same car and driver do not spin
    tr = car.double_lane_change(False, mu=1.0)
    assert tr.lost_time is None
    assert np.max(np.abs(tr.slip)) < np.radians(8)


def test_integrator_converges():
    # reference: the same run at a 4x finer step (RK4 at 2.5 ms)
    params = car.CarParams(mu=car.LANE_CHANGE_MU)
    coarse = car.simulate(params, True, duration=26.0)
    fine = car.simulate(params, True, duration=26.0, dt=0.0025)
    yi = np.interp(coarse.t, fine.t, fine.y)
    xi = np.interp(coarse.t, fine.t, fine.x)
    assert np.max(np.abs(coarse.y - yi)) < 0.1
    assert np.max(np.abs(coarse.x - xi)) < 0.3


def _sine_with_dwell(t, A=0.10, t0=1.0, f=0.7, dwell=0.5):
    tau = t - t0
    if tau < 0:
        return 0.0
    if tau < 0.75 / f:
        return A * np.sin(2 * np.pi * f * tau)
    if tau < 0.75 / f + dwell:
        return -A
    if tau < 1 / f + dwell:
        return A * np.sin(2 * np.pi * f * (tau - dwell))
    return 0.0


def test_sine_with_dwell_esp_criterion():
    # reference: the UN R140 / FMVSS 126 ESC criterion - yaw rate 1 s after the steering
    # ends below 35 % of its peak, 1.75 s after below 20 % - at 80 km/h on a dry road
    t_end = 1.0 + 1 / 0.7 + 0.5
    prof = car.SpeedProfile([0.0, 1.0], [22.2, 22.2])
    ratios = {}
    for esp in (True, False):
        tr = car.simulate(car.CarParams(mu=1.0), esp, profile=prof, path=STRAIGHT,
                          duration=t_end + 2.0, steer=_sine_with_dwell, initial_speed=22.2)
        peak = np.max(np.abs(tr.yaw_rate))
        ratios[esp] = (abs(tr.at(t_end + 1.0, "yaw_rate")) / peak, abs(tr.at(t_end + 1.75, "yaw_rate")) / peak)
    assert ratios[True][0] < 0.35 and ratios[True][1] < 0.20
    assert ratios[False][0] > 0.35 or ratios[False][1] > 0.20


# ------------------------------------------------------------------ model checks
@pytest.mark.parametrize("speed", [10.0, 20.0, 30.0])
def test_steady_state_yaw_rate_matches_linear_bicycle_model(speed):
    # reference: r = v delta / (L + K_us v^2), K_us = m (b/Cf - a/Cr) / L (Rajamani,
    # Vehicle Dynamics and Control, sec. 3.3; Gillespie ch. 6)
    p = car.CarParams()
    delta = 0.005
    prof = car.SpeedProfile([0.0, 1.0], [speed, speed])
    tr = car.simulate(p, False, profile=prof, path=STRAIGHT, duration=10.0,
                      steer=lambda t: delta, initial_speed=speed)
    r_sim = tr.yaw_rate[-100:].mean()
    v = tr.speed[-100:].mean()
    r_lin = v * delta / (p.wheelbase + p.understeer_gradient * v ** 2)
    assert r_sim == pytest.approx(r_lin, rel=0.01)
    # the understeer gradient recovered from the simulated circle
    K_sim = (delta * v / r_sim - p.wheelbase) / v ** 2
    assert K_sim == pytest.approx(p.understeer_gradient, rel=0.05, abs=2e-5)


def test_understeer_gradient_by_hand():
    p = car.CarParams()
    K = 1400.0 * (1.50 / 100e3 - 1.10 / 110e3) / 2.60
    assert p.understeer_gradient == pytest.approx(K)
    assert p.understeer_gradient > 0  # an understeering front-drive saloon
    assert car.steady_state_yaw_rate(p, 20.0, 0.01) == pytest.approx(20 * 0.01 / (2.6 + K * 400))


def test_magic_formula_shape():
    # reference: Pacejka - slope at 0 = cornering stiffness, peak = mu Fz, odd, sign opposes slip
    Fz, Ca, mu = 6000.0, 100e3, 0.8
    a = np.linspace(-0.5, 0.5, 2001)
    F = car.magic_formula(a, Fz, Ca, mu, C=1.3, E=-0.5)
    slope = (car.magic_formula(1e-6, Fz, Ca, mu) - car.magic_formula(-1e-6, Fz, Ca, mu)) / 2e-6
    assert slope == pytest.approx(-Ca, rel=1e-4)
    assert np.max(np.abs(F)) == pytest.approx(mu * Fz, rel=1e-3)
    assert np.allclose(F, -F[::-1])
    assert np.all(F[a > 0] < 0)


@pytest.mark.parametrize("esp", [True, False])
def test_tyre_forces_within_friction_circle(esp):
    tr = car.double_lane_change(esp)
    for ax in ("front", "rear"):
        F = np.hypot(getattr(tr, f"fx_{ax}"), getattr(tr, f"fy_{ax}"))
        limit = tr.mu * getattr(tr, f"fz_{ax}")
        assert np.all(F <= limit * (1 + 1e-9)), ax
    # the rear axle does reach its limit in the ESP-off spin (the manoeuvre is at the limit)
    if not esp:
        assert np.max(np.hypot(tr.fx_rear, tr.fy_rear) / (tr.mu * tr.fz_rear)) > 0.9


def test_energy_never_grows_without_drive():
    # reference: with no drive force every tyre, brake and drag force is dissipative
    prof = car.SpeedProfile([0.0, 1.0], [0.0, 0.0])  # the speed controller only brakes
    tr = car.simulate(car.CarParams(mu=0.8), False, profile=prof, path=STRAIGHT, duration=8.0,
                      steer=lambda t: 0.15 * np.sin(2 * np.pi * 0.7 * t), initial_speed=25.0)
    assert np.all(tr.drive == 0)
    E = tr.kinetic_energy()
    assert np.all(np.diff(E) <= 1e-9 * E[0])
    assert E[-1] < E[0]


# ------------------------------------------------------------------ geometry and poses
def _brute_clearance(traj, gate, n=41):
    """Second implementation: sample the footprint densely and test the points."""
    u = np.linspace(-0.5, 0.5, n)
    U, V = np.meshgrid(u * traj.params.length, u * traj.params.width)
    U, V = U.ravel(), V.ravel()
    c, s = np.cos(traj.yaw)[:, None], np.sin(traj.yaw)[:, None]
    X = traj.x[:, None] + c * U - s * V
    Y = traj.y[:, None] + s * U + c * V
    inside = (X >= gate.x_from) & (X <= gate.x_to)
    return min(gate.left - np.where(inside, Y, -np.inf).max(),
               np.where(inside, Y, np.inf).min() - gate.right)


@pytest.mark.parametrize("esp", [True, False])
def test_gate_clearance_against_brute_force(esp):
    tr = car.double_lane_change(esp)
    exact = car.gate_clearance(tr)
    for g, e in zip(car.GATES, exact):
        brute = _brute_clearance(tr, g)
        assert brute >= e - 1e-9  # sampling can only miss extremes
        assert brute == pytest.approx(e, abs=0.03)


def test_gates_match_the_facts():
    facts = [(143.408, 158.408, 0.0, 2.72), (188.408, 213.408, 3.5, 2.92), (238.408, 268.408, 0.0, 3.12)]
    for g, f in zip(car.GATES, facts):
        assert (g.x_from, g.x_to, g.centre, g.width) == pytest.approx(f)


def test_pose_and_position(esp_on):
    tr = esp_on
    T = tr.pose(21.0)
    check_transform(T)
    roll, pitch, yaw = matrix_to_euler_zyx(T[:3, :3])
    assert roll == pytest.approx(0, abs=1e-12) and pitch == pytest.approx(0, abs=1e-12)
    assert yaw == pytest.approx(np.interp(21.0, tr.t, tr.yaw))
    assert np.allclose(T[:3, 3], tr.position(21.0))
    assert T[2, 3] == 0.0
    k = 1234  # at a recorded step the pose is the recorded state
    Tk = tr.pose(tr.t[k])
    assert np.allclose(Tk[:3, 3], [tr.x[k], tr.y[k], 0.0])
    P = tr.poses(np.linspace(0, 33, 50))
    assert P.shape == (50, 4, 4)
    w = World()
    import trimesh
    w.add("car", trimesh.creation.box((4.7, 1.8, 1.4)))
    w.set_pose("car", T)  # the world takes it directly
    assert np.allclose(w.pose("car"), T)


def test_speed_profile_distance_and_scaling():
    prof = car.MATFLY_PROFILE
    assert prof.speed(5.0) == 3.75 and prof.speed(15.0) == 13.7 and prof.speed(30.0) == 22.2
    # analytic: trapezoids 0-5 s, 5-15 s
    assert prof.distance(15.0) == pytest.approx(5 * 3.75 / 2 + 10 * (3.75 + 13.7) / 2)
    assert prof.acceleration(10.0) == pytest.approx((13.7 - 3.75) / 10)
    assert prof.scaled_top(20.0).speeds[-1] == pytest.approx(20.0)


# ------------------------------------------------------------------ bad input
@pytest.mark.parametrize("kw, word", [
    (dict(mass=-1400.0), "mass"), (dict(mass=0.0), "mass"),
    (dict(a=0.0, b=0.0), "wheelbase"), (dict(a=-1.5, b=1.5), "wheelbase"),
    (dict(mu=0.0), "mu"), (dict(mu=-0.3), "mu"), (dict(mu=float("nan")), "mu"),
    (dict(yaw_inertia=-5.0), "yaw_inertia"), (dict(shape_rear=2.5), "shape_rear"),
])
def test_bad_car_params(kw, word):
    with pytest.raises(ValueError, match=word):
        car.CarParams(**kw)


@pytest.mark.parametrize("times", [[0.0, 5.0, 5.0], [0.0, 5.0, 3.0], [1.0, 0.0, 2.0]])
def test_speed_profile_must_increase_in_time(times):
    with pytest.raises(ValueError, match="strictly increasing"):
        car.SpeedProfile(times, [0.0, 1.0, 2.0])


def test_bad_speed_profile_and_run_input():
    with pytest.raises(ValueError, match="same non-zero length"):
        car.SpeedProfile([0.0, 1.0], [0.0])
    with pytest.raises(ValueError, match=">= 0"):
        car.SpeedProfile([0.0, 1.0], [0.0, -3.0])
    with pytest.raises(ValueError, match="dt"):
        car.simulate(dt=0.1)
    with pytest.raises(ValueError, match="duration"):
        car.simulate(duration=-1.0)
    with pytest.raises(ValueError, match="lookahead_time"):
        car.DriverParams(lookahead_time=0.0)


def test_a_pose_in_plain_floats_is_the_arrays_pose_bit_for_bit(esp_on):
    """``pose(t)`` (bisection and np.interp's formula in floats) against ``poses([t])[0]``
    (np.interp on arrays): the same numbers, at samples, between them and outside the run."""
    rng = np.random.default_rng(0)
    times = np.concatenate([rng.uniform(-1.0, esp_on.t[-1] + 1.0, 400), esp_on.t[:40], [esp_on.t[-1]]])
    for t in times:
        np.testing.assert_array_equal(esp_on.pose(t), esp_on.poses([t])[0])
    with pytest.raises(ValueError, match="time"):
        esp_on.pose(float("nan"))
