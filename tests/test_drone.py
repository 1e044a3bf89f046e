"""Tests of matfly_core.vehicle.drone: the quad-rotor model, mixer and integrator.

Independent references used: the analytic hover speed and free fall; a Newton-Euler
rigid body written here from scratch (scipy's Rotation for the attitude, each rotor's
force and position summed with cross products, Euler rates from a numerical Jacobian
of the rotation matrix); scipy's solve_ivp (DOP853, tight tolerances) for the RK4
convergence order.
"""
from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.spatial.transform import Rotation

from matfly_core.vehicle.drone import QuadParams, Quadrotor, hover_state

P = QuadParams()
Q = Quadrotor(P)


# --------------------------------------------------------------- independent model
def newton_euler(state, w, p: QuadParams = P):
    """Rigid body from first principles, written without the module's formulas."""
    state = np.asarray(state, float)
    pos, vel, eta, omega = state[0:3], state[3:6], state[6:9], state[9:12]
    phi, theta, psi = eta

    def R_of(e):
        return Rotation.from_euler("ZYX", [e[2], e[1], e[0]]).as_matrix()

    R = R_of(eta)
    arms = np.array([[p.l, 0, 0], [0, -p.l, 0], [-p.l, 0, 0], [0, p.l, 0]])  # 1 front, 2 right, 3 back, 4 left
    spin = np.array([+1, -1, +1, -1])        # +1: spins about +z (counter-clockwise from above)
    forces = np.array([[0.0, 0.0, p.b * wi ** 2] for wi in w])   # body frame
    thrust_world = R @ forces.sum(axis=0)
    acc = thrust_world / p.m - np.array([0, 0, p.g])
    torque = sum(np.cross(r, f) for r, f in zip(arms, forces))
    torque = torque + np.array([0.0, 0.0, -(spin * p.d * np.asarray(w) ** 2).sum()])  # drag reaction
    I = np.diag([p.Ixx, p.Iyy, p.Izz])
    h_rot = np.array([0.0, 0.0, p.Jr * (spin * np.asarray(w)).sum()])  # rotors' angular momentum
    omega_dot = np.linalg.solve(I, torque - np.cross(omega, I @ omega + h_rot))
    # Euler rates: solve dR/deta . eta_dot = R [omega]x by least squares
    Wx = np.array([[0, -omega[2], omega[1]], [omega[2], 0, -omega[0]], [-omega[1], omega[0], 0]])
    target = (R @ Wx).ravel()
    J = np.empty((9, 3))
    for i in range(3):
        d = np.zeros(3)
        d[i] = 1e-6
        J[:, i] = ((R_of(eta + d) - R_of(eta - d)) / 2e-6).ravel()
    eta_dot = np.linalg.lstsq(J, target, rcond=None)[0]
    return np.concatenate([vel, acc, eta_dot, omega_dot])


def random_state(rng):
    s = np.empty(12)
    s[0:3] = rng.uniform(-10, 10, 3)
    s[3:6] = rng.uniform(-5, 5, 3)
    s[6:8] = rng.uniform(-1.2, 1.2, 2)
    s[8] = rng.uniform(-math.pi, math.pi)
    s[9:12] = rng.uniform(-3, 3, 3)
    return s


# ------------------------------------------------------------------------- tests
def test_hover_speed_analytic():
    assert Q.hover_speed() == pytest.approx(math.sqrt(0.65 * 9.81 / (4 * 3.13e-5)), rel=1e-12)
    assert Q.hover_speed() == pytest.approx(225.68, abs=0.01)
    u_T = Q.mix(Q.hover_rotor_speeds())[0]
    assert u_T == pytest.approx(P.m * P.g, rel=1e-12)


def test_paper_table_cannot_fly():
    pt = QuadParams.paper_table()
    assert (pt.b, pt.d, pt.Izz) == (7.5e-7, 3.13e-5, 1.3e-3)
    assert pt.hover_speed == pytest.approx(1457.9, abs=0.1)
    assert pt.thrust_to_weight < 1.0        # at 500 rad/s the motors cannot lift it
    assert P.thrust_to_weight > 4.0


def test_hover_drift_under_1mm_in_10s():
    s0 = hover_state(3.0, -2.0, 4.0, yaw=0.7)
    t, S = Q.simulate_open_loop(s0, Q.hover_rotor_speeds(), 10.0, dt=1e-3)
    assert t[-1] == pytest.approx(10.0)
    assert np.abs(S[:, 0:3] - s0[0:3]).max() < 1e-3
    assert np.abs(S[-1] - s0).max() < 1e-6


def test_derivative_matches_independent_newton_euler():
    rng = np.random.default_rng(7)
    for _ in range(25):
        s = random_state(rng)
        w = rng.uniform(0, 480, 4)
        ref = newton_euler(s, w)
        np.testing.assert_allclose(Q.derivative(s, w), ref, rtol=1e-6, atol=1e-6)
        np.testing.assert_allclose(Q.derivative_numpy(s, w), Q.derivative(s, w), rtol=1e-12, atol=1e-12)


def test_unrolled_rk4_equals_generic_rk4():
    rng = np.random.default_rng(3)
    for _ in range(10):
        s = random_state(rng).tolist()
        inputs = Q._inputs(*rng.uniform(0, 480, 4))
        fast = Q._rk4_full(s, inputs, 0.01)
        generic = Q._rk4(s, inputs, 0.01, Q._deriv)
        np.testing.assert_allclose(fast, generic, rtol=1e-13, atol=1e-13)


def test_rk4_is_fourth_order():
    s0 = np.array([0, 0, 4, 1.0, -0.5, 0.2, 0.2, -0.15, 0.3, 1.0, -0.8, 0.5])
    w = np.array([240.0, 215.0, 230.0, 222.0])
    T = 1.0
    ref = solve_ivp(lambda t, y: newton_euler(y, w), (0, T), s0, method="DOP853",
                    rtol=1e-12, atol=1e-12).y[:, -1]
    dts = [0.05, 0.025, 0.0125]
    errs = []
    for dt in dts:
        s = s0.copy()
        for _ in range(int(round(T / dt))):
            s = Q.step(s, w, dt)
        errs.append(np.abs(s - ref).max())
    slopes = np.diff(np.log(errs)) / np.diff(np.log(dts))
    assert np.all((slopes > 3.6) & (slopes < 4.4)), (errs, slopes)


def test_free_fall_is_exact():
    s0 = hover_state(z=50.0)
    t, S = Q.simulate_open_loop(s0, np.zeros(4), 2.0, dt=1e-2)
    np.testing.assert_allclose(S[:, 2], 50.0 - 0.5 * P.g * t ** 2, atol=1e-9)
    np.testing.assert_allclose(S[:, 5], -P.g * t, atol=1e-9)


def test_torque_signs_in_our_frame():
    h = Q.hover_speed()
    s = hover_state()
    d = Q.derivative(s, [h, h, h, h + 5])         # rotor 4 (left, +y) faster: roll right-hand about +x
    assert d[9] > 0 and abs(d[10]) < 1e-12
    d = Q.derivative(s, [h, h, h + 5, h])         # rotor 3 (back) faster: positive pitch (nose down)
    assert d[10] > 0
    tilted = s.copy()
    tilted[7] = 0.1                               # positive pitch accelerates forward (+x)
    assert Q.derivative(tilted, [h] * 4)[3] > 0
    rolled = s.copy()
    rolled[6] = 0.1                               # positive roll accelerates to the right (-y)
    assert Q.derivative(rolled, [h] * 4)[4] < 0
    d = Q.derivative(s, [h, h + 5, h, h + 5])     # rotors 2, 4 faster: positive yaw torque
    assert d[11] > 0


def test_small_angle_model_matches_near_hover_and_differs_far():
    h = Q.hover_speed()
    w = [h + 1, h + 1, h - 1, h - 1]             # Omega_r = 0: no gyroscopic term
    s = hover_state()
    s[9:12] = (1e-4, -2e-4, 1e-4)
    np.testing.assert_allclose(Q.derivative_small_angle(s, w), Q.derivative(s, w), atol=1e-5)
    s2 = hover_state()
    s2[6:12] = (0.6, 0.5, 0.0, 2.0, 1.5, 1.0)
    assert np.abs(Q.derivative_small_angle(s2, w) - Q.derivative(s2, w)).max() > 0.5


def test_mixer_inverse_roundtrip_and_clipping():
    rng = np.random.default_rng(11)
    for _ in range(20):
        w = rng.uniform(150, 300, 4)
        out = Q.unmix(*Q.mix(w))
        assert not out.saturated
        np.testing.assert_allclose(out.rotor_speeds, w, rtol=1e-12)
    hover = Q.unmix(P.m * P.g, 0.0, 0.0, 0.0)
    assert not hover.saturated
    np.testing.assert_allclose(hover.rotor_speeds, Q.hover_speed(), rtol=1e-12)
    big = Q.unmix(100.0, 0.0, 0.0, 0.0)             # more than the motors can give
    assert big.saturated and np.all(big.rotor_speeds <= P.omega_max + 1e-9)
    neg = Q.unmix(1.0, 2.0, 0.0, 0.0)               # asks for a negative Omega_2^2
    assert neg.saturated and neg.omega_sq[1] < 0 and np.all(neg.rotor_speeds >= 0.0)


def test_motor_lag():
    q = Quadrotor(P.with_(motor_tau=0.05))
    w = [0.0] * 4
    for _ in range(50):
        w = q.motor_step(w, [100.0] * 4, 1e-3)
    assert w[0] == pytest.approx(100.0 * (1 - math.exp(-1.0)), rel=1e-9)
    assert Q.motor_step([1.0] * 4, [2.0] * 4, 1e-3) == [2.0] * 4


@pytest.mark.parametrize("field,value", [("m", 0.0), ("m", -1.0), ("Ixx", 0.0), ("Izz", -1e-3),
                                         ("l", float("nan")), ("omega_max", -1.0)])
def test_bad_params(field, value):
    with pytest.raises(ValueError, match=field):
        QuadParams(**{field: value})


def test_bad_inputs():
    s, w = hover_state(), Q.hover_rotor_speeds()
    for dt in (0.0, -1e-3, float("nan"), float("inf")):
        with pytest.raises(ValueError, match="dt"):
            Q.step(s, w, dt)
    with pytest.raises(ValueError, match="rotor_speeds"):
        Q.step(s, w[:3], 1e-3)
    with pytest.raises(ValueError, match="rotor_speeds"):
        Q.derivative(s, np.ones((2, 2)))
    bad = s.copy()
    bad[4] = np.nan
    with pytest.raises(ValueError, match="vy"):
        Q.step(bad, w, 1e-3)
    with pytest.raises(ValueError, match="12"):
        Q.derivative(s[:11], w)
    with pytest.raises(ValueError, match="model"):
        Q.step(s, w, 1e-3, model="nope")
    with pytest.raises(ValueError, match="finite"):
        Q.unmix(float("nan"), 0, 0, 0)


def test_body_pose_in_plain_floats_is_the_rotation_matrix_bit_for_bit():
    """body_pose's plain-float rotation against euler_zyx_to_matrix (numpy), entry for entry."""
    from matfly_core.common.frames import euler_zyx_to_matrix
    from matfly_core.vehicle.drone import body_pose
    rng = np.random.default_rng(1)
    for _ in range(300):
        s = rng.uniform(-3.0, 3.0, 12).tolist()
        T = np.eye(4)
        T[:3, :3], T[:3, 3] = euler_zyx_to_matrix(s[6], s[7], s[8]), s[:3]
        np.testing.assert_array_equal(body_pose(s), T)
    with pytest.raises(ValueError, match="pitch"):
        body_pose([0.0] * 7 + [math.inf] + [0.0] * 4)


class _PlainOnly:
    """Stands in for the compiled step's loader: never loaded, so the plain-float code runs."""

    @staticmethod
    def get(wait: bool = False, required: bool = False):
        return None


def _random_steps(rng: np.random.Generator, n: int):
    """``n`` random (state as 12 floats, mixer inputs, step size [s]): tilted up to 1.3 rad,
    thrust 0-40 N, torques and the rotors' net speed from normal draws."""
    for _ in range(n):
        s = rng.normal(0.0, 3.0, 12)
        s[6:9] = rng.uniform(-1.3, 1.3, 3)
        inputs = (float(rng.uniform(0, 40)), *rng.normal(0.0, 1.0, 3).tolist(), float(rng.normal(0, 200)))
        yield s.tolist(), inputs, float(rng.choice([1e-4, 1e-3, 1e-2]))


def test_the_compiled_rk4_step_gives_the_plain_float_steps_bits(monkeypatch):
    """The reference is the plain-float ``_rk4_full`` itself: on random states, commands and
    step sizes the compiled copy (``rk4_kernels.rk4_full``) must return the same floats."""
    kernels = pytest.importorskip("matfly_core.vehicle.rk4_kernels")
    import matfly_core.vehicle.drone as drone_module
    monkeypatch.setattr(drone_module, "_COMPILED_STEP", _PlainOnly())
    q = Quadrotor()
    for s, inputs, h in _random_steps(np.random.default_rng(3), 3000):
        plain = q._rk4_full(s, inputs, h)
        assert list(kernels.rk4_full(*s, *q._constants(inputs), h)) == plain


def test_the_rk4_step_built_ahead_of_time_gives_the_plain_float_steps_bits(monkeypatch):
    """The same comparison for the module built ahead of time from the same source
    (:mod:`matfly_core.common.ahead_of_time`; skipped where it is not built)."""
    from loops_tools import built_loops
    import matfly_core.vehicle.drone as drone_module
    built = built_loops()
    monkeypatch.setattr(drone_module, "_COMPILED_STEP", _PlainOnly())
    q = Quadrotor()
    for s, inputs, h in _random_steps(np.random.default_rng(4), 3000):
        assert list(built.rk4_full(*s, *q._constants(inputs), h)) == q._rk4_full(s, inputs, h)


def test_a_flight_with_the_compiled_step_equals_one_with_the_plain_step(monkeypatch):
    from matfly_core.loop.sim import FlightConfig, default_blocks, fly
    from matfly_core.vehicle import drone as drone_module
    cfg = FlightConfig(vision="ground_truth", duration=2.0, width=64, height=48)
    blocks = default_blocks(cfg)
    assert blocks.vehicle.warm_up() is (drone_module._COMPILED_STEP.get() is not None)
    compiled = fly(cfg, blocks)
    monkeypatch.setattr(drone_module, "_COMPILED_STEP", _PlainOnly())
    plain = fly(cfg, default_blocks(cfg))
    np.testing.assert_array_equal(compiled.log.drone_state, plain.log.drone_state)
    assert len(plain.log.drone_state) == 41
