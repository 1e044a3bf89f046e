"""Tests of the stepping core (matfly_core.vehicle.stepping): one integrator loop for the flight,
chapter 07's simulate() and chapter 06's open-loop runs.

Independent references: chapter 07's simulate() fed the references a ground-truth flight
produced, frame by frame (two callers of the core that share nothing else: one closes the
loop through the renderer and the reference generator, the other plays the references back);
the motor lag's exact first-order response; hand-built runs that must end in each way.
"""
from __future__ import annotations

import math

import numpy as np
import pytest

from matfly_core.flight_control.controller import FlightController, Reference, simulate
from matfly_core.vehicle.drone import QuadParams, Quadrotor, hover_state
from matfly_core.loop.sim import Blocks, FlightConfig, fly
from matfly_core.vehicle.stepping import RotorSchedule, RunStatus, Stepper

SMALL = dict(width=160, height=120)


def _fly_and_replay(params: QuadParams, duration: float = 3.0):
    """A ground-truth flight with ``params``, and chapter 07's simulate() of the same
    controller gains and vehicle, given the flight's references frame by frame."""
    cfg = FlightConfig(vision="ground_truth", duration=duration, **SMALL)
    refs: list = []
    res = fly(cfg, Blocks(controller=FlightController(params, cfg.flight_gains), vehicle=Quadrotor(params)),
              sinks=[lambda r: refs.append(r.reference.reference)])
    hv = cfg.vision_dt
    log = simulate(FlightController(params, cfg.flight_gains), lambda t: refs[int(t / hv + 1e-9)], duration,
                   state0=res.log["drone_state"][0], quad=Quadrotor(params))
    return res, log


@pytest.mark.parametrize("motor_tau", [0.03, 0.0])
def test_chapter07_simulation_and_a_ground_truth_flight_fly_the_same_trajectory(motor_tau):
    res, log = _fly_and_replay(QuadParams(motor_tau=motor_tau))
    assert res.status == "ok" and log.status == RunStatus.OK
    fine = res.log["drone_state_fine"]
    assert len(fine) == len(log.state) - 1                    # simulate's log adds the final state
    np.testing.assert_allclose(log.state[:-1], fine, rtol=0, atol=1e-9)
    np.testing.assert_allclose(log.t[:-1], res.log["t_fine"], rtol=0, atol=1e-12)


def test_the_motor_lag_reaches_the_flight():
    lagged, _ = _fly_and_replay(QuadParams(motor_tau=0.03), duration=2.0)
    ideal, _ = _fly_and_replay(QuadParams(), duration=2.0)
    assert np.abs(lagged.log["drone_state"][:, 6:8] - ideal.log["drone_state"][:, 6:8]).max() > 1e-4


def test_motor_lag_is_the_exact_first_order_response():
    # rotors at hover asked for 300 rad/s: w(t) = 300 - (300 - w_h) exp(-t / tau), exactly at the steps
    quad = Quadrotor(QuadParams(motor_tau=0.05))
    w_h = quad.hover_speed()
    s = hover_state(z=50.0).tolist()
    for k in range(1, 101):
        s = quad.step(s, [300.0] * 4, 1e-3)
        assert quad.rotor_speeds[0] == pytest.approx(300.0 - (300.0 - w_h) * math.exp(-k * 1e-3 / 0.05), rel=1e-12)
    quad.reset()
    assert quad.rotor_speeds == [w_h] * 4


def test_every_end_has_its_status_and_time():
    P = QuadParams()
    # too heavy to lift: the ground given to the stepper ends it
    heavy = Stepper(FlightController(P), Quadrotor(P.with_(m=5.0)), 1e-3, 5e-3, max_tilt_deg=60.0)
    heavy.reset()
    s, t = hover_state(z=1.0).tolist(), 0.0
    while True:
        run = heavy.advance(s, Reference(0.0, 0.0, 1.0), t, 10, ground_z=0.0)
        s, t = run.state, t + 0.05
        if run.end is not None:
            break
    assert run.end.status == RunStatus.UNSTABLE and run.end.message.startswith("hit the ground")
    assert s[2] < 0.0 and run.end.t < t
    # held rotor speeds that roll the drone over, no tilt limit but the pitch: an open loop
    # run does not end at a roll flip; with a 60 degree limit it does
    roll = RotorSchedule([200.0, 190.0, 200.0, 210.0], lambda w: np.asarray(w, float))
    for limit, ends in ((None, False), (60.0, True)):
        st = Stepper(roll, Quadrotor(P), 1e-3, 1e-3, max_tilt_deg=limit)
        st.reset()
        run = st.advance(hover_state(z=100.0).tolist(), None, 0.0, 1500)
        assert (run.end is not None) == ends, limit
        if ends:
            assert run.end.status == "unstable" and "passed the 60 deg limit" in run.end.message
    assert str(RunStatus.LOST_TARGET) == "lost_target" and RunStatus("ok") is RunStatus.OK


def test_open_loop_runs_through_the_core_stop_at_the_pitch_singularity():
    quad = Quadrotor()
    w = quad.hover_speed()
    t, S = quad.simulate_open_loop(hover_state(z=100.0), [w - 10.0, w, w + 10.0, w], 3.0)   # pitches over
    assert t[-1] < 3.0 and np.all(np.cos(S[:, 7]) > 1e-9) and np.all(np.isfinite(S))
