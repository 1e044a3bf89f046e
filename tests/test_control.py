"""Tests of matfly_core.flight_control.controller: PD + integral backstepping flight control, simulate().

Independent references used: the analytic hover speed; the algebraic identity between
integral backstepping and a PID (checked numerically on random error sequences and on
the closed-loop poles of a double integrator vs numpy.roots); chapter 07's step-response
targets (2 % settling < 5 s, tilt < 30 deg, with their reasons there); for tracking, the car
path's ground truth.
"""
from __future__ import annotations

import math

import numpy as np
import pytest

from matfly_core.flight_control.controller import (AttitudeGains, BacksteppingGains, FlightController,
                                 FlightGains, IntegralBacksteppingAxis, PIDAxis, PIDGains,
                                 Reference, StandoffReference, backstepping_as_pid,
                                 settling_time, simulate, synthetic_car_path)
from matfly_core.vehicle.stepping import RunStatus
from matfly_core.vehicle.drone import QuadParams, Quadrotor, hover_state

P = QuadParams()


def test_paper_gains_are_the_printed_ones():
    g = FlightGains.paper()
    a = g.attitude
    assert (a.kp_phi, a.kd_phi, a.kp_theta, a.kd_theta, a.kp_psi, a.kd_psi, a.kp_z, a.kd_z) == \
        (8, 4, 12, 4, 10, 4, 1000, 200)
    b = g.position
    assert (b.c1, b.c2, b.c3, b.c4, b.lambda1, b.lambda2) == (2, 0.5, 2, 0.5, 0.025, 0.025)
    assert FlightGains.default().position == b      # the default keeps the paper's IB constants


@pytest.mark.parametrize("make", [lambda: AttitudeGains(kp_phi=float("nan")),
                                  lambda: BacksteppingGains(c1=float("nan")),
                                  lambda: PIDGains(kd=float("inf")),
                                  lambda: AttitudeGains(kd_z=-1.0),
                                  lambda: FlightGains(max_tilt_deg=95.0),
                                  lambda: FlightGains.default().with_(bogus=1.0)])
def test_bad_gains(make):
    with pytest.raises(ValueError):
        make()


def test_with_changes_nested_gains():
    g = FlightGains.default().with_(c1=3.0, kp_z=8.0, max_tilt_deg=20.0)
    assert (g.position.c1, g.attitude.kp_z, g.max_tilt_deg) == (3.0, 8.0, 20.0)


def test_backstepping_is_a_pid():
    c_a, c_b, lam = 2.0, 0.5, 0.025
    ib = IntegralBacksteppingAxis(c_a, c_b, lam)
    pid_g = backstepping_as_pid(c_a, c_b, lam)
    pid = PIDAxis(pid_g.kp, pid_g.ki, pid_g.kd)
    rng = np.random.default_rng(5)
    for e, ed in rng.normal(size=(200, 2)):
        assert ib.accel(e, ed, 0.0, 0.01) == pytest.approx(pid.accel(e, ed, 0.0, 0.01), abs=1e-12)
    # closed loop on a double integrator: s^3 + (c_a+c_b) s^2 + (1+lam+c_a c_b) s + c_b lam
    poles = np.roots([1.0, pid_g.kd, pid_g.kp, pid_g.ki])
    expected = np.roots([1.0, c_a + c_b, 1 + lam + c_a * c_b, c_b * lam])
    np.testing.assert_allclose(np.sort_complex(poles), np.sort_complex(expected))
    assert np.all(poles.real < 0)


def test_hover_command_is_hover_speed_and_not_saturated():
    c = FlightController(P)
    s = hover_state(1.0, 2.0, 4.0)
    w = c.update(s, Reference.hold(s), 5e-3)
    np.testing.assert_allclose(w, Quadrotor(P).hover_speed(), rtol=1e-12)
    assert not c.last.saturated


@pytest.mark.parametrize("axis", [0, 1, 2])
def test_one_metre_steps(axis):
    start = np.array([0.0, 0.0, 4.0])
    goal = start.copy()
    goal[axis] += 1.0
    c = FlightController(P)
    log = simulate(c, Reference(*goal), 7.0, state0=hover_state(*start))
    assert log.ok, log.message
    ts = settling_time(log.t, log.state[:, axis], goal[axis], start[axis], tol=0.02)
    assert ts < 5.0
    assert log.tilt_deg.max() < 30.0
    assert not log.saturated.any()
    others = [i for i in range(3) if i != axis]
    assert np.abs(log.state[:, others] - start[others]).max() < 0.02   # no cross-coupling


def test_yaw_step_and_xy_step_in_rotated_heading():
    # with the drone turned 90 degrees, an x step must still be flown correctly
    c = FlightController(P)
    log = simulate(c, Reference(1.0, -1.0, 4.0, yaw=math.pi / 2), 8.0, state0=hover_state(z=4.0))
    assert log.ok
    assert abs(log.state[-1, 8] - math.pi / 2) < 0.02
    np.testing.assert_allclose(log.state[-1, 0:3], [1.0, -1.0, 4.0], atol=0.03)


def test_both_control_rates_settle():
    for cdt in (1e-3, 1e-2):
        log = simulate(FlightController(P), Reference(1.0, 0.0, 4.0), 6.0,
                       state0=hover_state(), control_dt=cdt)
        assert log.ok and settling_time(log.t, log.state[:, 0], 1.0, 0.0) < 5.0


def test_integral_action_removes_mass_error():
    # the real drone is 10 % heavier than the controller thinks: the altitude PD alone
    # sags, the backstepping integral keeps x and y where they belong
    heavy = Quadrotor(P.with_(m=0.715))
    log = simulate(FlightController(P), Reference(0.5, 0.5, 4.0), 10.0,
                   state0=hover_state(), quad=heavy)
    assert log.ok
    sag = 4.0 - log.state[-1, 2]
    assert sag == pytest.approx(0.065 * 9.81 / 5.85, rel=0.05)  # PD steady state: dm g / kp_z
    np.testing.assert_allclose(log.state[-1, 0:2], [0.5, 0.5], atol=0.02)


def test_tracking_synthetic_car_at_15m_standoff():
    car = synthetic_car_path()
    ref = StandoffReference(car, standoff=15.0, height=4.0)
    log = simulate(FlightController(P), ref, 33.0, state0=ref.start_state())
    assert log.ok, log.message
    err = ref.standoff_error(log)
    rms = float(np.sqrt(np.mean(err[log.t > 3.0] ** 2)))
    assert rms < 0.5
    assert np.abs(log.state[:, 2] - 4.0).max() < 0.5


def test_tracking_the_esp_on_car():
    """The car model's ESP-on double lane change (ground truth), followed at 15 m."""
    car_mod = pytest.importorskip("matfly_core.scenario.car")
    car = car_mod.double_lane_change(esp=True)
    ref = StandoffReference(car, standoff=15.0, height=4.0)
    log = simulate(FlightController(P), ref, min(33.0, float(car.t[-1])), state0=ref.start_state())
    assert log.ok, log.message
    err = ref.standoff_error(log)
    assert np.sqrt(np.mean(err[log.t > 3.0] ** 2)) < 0.5
    assert log.tilt_deg.max() < 30.0


def test_diverging_flights_end_with_a_status():
    # too heavy to lift: falls and hits the ground
    log = simulate(FlightController(P), Reference(0, 0, 4.0), 10.0, state0=hover_state(z=4.0),
                   quad=Quadrotor(P.with_(m=5.0)))
    assert log.status == RunStatus.UNSTABLE == "unstable" and 0.5 < log.t_event < 2.0
    assert log.message.startswith("hit the ground")
    assert np.all(np.isfinite(log.state)) and log.t[-1] == pytest.approx(log.t_event)
    # attitude loop far too stiff for the real (100x lighter in roll) drone: it flips
    s0 = hover_state(z=20.0)
    s0[6] = 0.05
    log = simulate(FlightController(P), Reference(0, 0, 20.0), 10.0, state0=s0,
                   quad=Quadrotor(P.with_(Ixx=7.5e-5, Iyy=7.5e-5)), control_dt=1e-2)
    assert log.status == RunStatus.UNSTABLE and log.t_event < 10.0
    assert np.all(np.isfinite(log.state)), "the log must end with the last good state"
    assert log.message.endswith(f"at t = {log.t_event:.3f} s")


def test_bad_simulate_inputs():
    c = FlightController(P)
    with pytest.raises(ValueError, match="multiple"):
        simulate(c, Reference(0, 0, 4), 1.0, dt=1e-3, control_dt=2.5e-3)
    with pytest.raises(ValueError, match="duration"):
        simulate(c, Reference(0, 0, 4), 0.0)
    with pytest.raises(ValueError, match="dt"):
        simulate(c, Reference(0, 0, 4), 1.0, dt=float("nan"))
    with pytest.raises(ValueError, match="Reference.x"):
        Reference(float("nan"), 0, 4)
    with pytest.raises(ValueError, match="reference"):
        c.update(hover_state(), (0, 0, 4), 5e-3)
    with pytest.raises(ValueError, match="state"):
        c.update(np.full(12, np.nan), Reference(0, 0, 4), 5e-3)
    with pytest.raises(ValueError, match="feedforward"):
        StandoffReference(synthetic_car_path(5.0), feedforward="yes")


def test_motor_lag_is_flown_and_still_settles():
    # a 30 ms first-order motor lag (a typical small brushless motor) leaves the loop stable
    lagged = Quadrotor(P.with_(motor_tau=0.03))
    log = simulate(FlightController(P), Reference(1.0, 0.0, 4.0), 6.0, state0=hover_state(), quad=lagged)
    ideal = simulate(FlightController(P), Reference(1.0, 0.0, 4.0), 6.0, state0=hover_state())
    assert log.ok and settling_time(log.t, log.state[:, 0], 1.0, 0.0) < 5.0
    assert np.abs(log.state[:, 6:8] - ideal.state[:, 6:8]).max() > 1e-4   # the lag did change the flight


def test_controller_mixer_inverse_matches_quadrotor_unmix():
    # the controller inlines the mixer inverse for speed; it must equal Quadrotor.unmix
    c = FlightController(P)
    q = Quadrotor(P)
    rng = np.random.default_rng(2)
    for _ in range(50):
        s = hover_state(*rng.uniform(-3, 3, 2), 4.0 + rng.uniform(-2, 2))
        s[6:12] = rng.uniform(-0.3, 0.3, 6)
        w = c.update(s, Reference(*rng.uniform(-5, 5, 3), yaw=rng.uniform(-3, 3)), 5e-3)
        out = c.last
        ref_mix = q.unmix(out.u_T, out.u_phi, out.u_theta, out.u_psi)
        np.testing.assert_allclose(w, ref_mix.rotor_speeds, rtol=1e-12)
        assert out.saturated >= ref_mix.saturated
