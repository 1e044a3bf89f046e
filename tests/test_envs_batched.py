"""The batched state-only environment against the scalar one it batches.

Each batched part is checked against the scalar code it rewrites, column by column: the
quad-rotor's RK4 step (:class:`Quadrotor`, :class:`DragQuadrotor`), the flight controller
(:class:`FlightController`, backstepping and PID), and the whole environment against N
``FollowCarEnv(observation="state")`` in Gymnasium's own ``SyncVectorEnv`` (its autoreset),
on every action level and on each way an episode ends (the scenario's end, a crash, a lost
car, the hilly road with air drag).
"""
from __future__ import annotations

import dataclasses

import gymnasium
import numpy as np
import pytest

import matfly_core.envs as E
from matfly_core.block_data import Reference
from matfly_core.envs.batched import BatchedFollowCarEnv
from matfly_core.envs.follow_car import FollowCarEnv
from matfly_core.flight_control.batched import BatchedFlightController
from matfly_core.flight_control.controller import FlightController, FlightGains, PIDGains
from matfly_core.vehicle.batched import BatchedQuadrotor
from matfly_core.vehicle.drone import DragQuadrotor, QuadParams, Quadrotor


def _states(rng: np.random.Generator, n: int) -> np.ndarray:
    S = np.zeros((12, n))
    S[0:3] = rng.uniform(-20, 20, (3, n))
    S[3:6] = rng.uniform(-5, 5, (3, n))
    S[6:8] = rng.uniform(-0.4, 0.4, (2, n))
    S[8] = rng.uniform(-3, 3, n)
    S[9:12] = rng.uniform(-2, 2, (3, n))
    return S


@pytest.mark.parametrize("cda", [0.0, 0.0065])
def test_batched_quadrotor_is_the_scalar_step(cda: float) -> None:
    """50 steps of 8 drones: each column is Quadrotor.step (with DragQuadrotor's drag) to rounding."""
    rng = np.random.default_rng(1)
    S, W = _states(rng, 8), rng.uniform(150, 480, (4, 8))
    scalar = [DragQuadrotor(Quadrotor(), cda) if cda else Quadrotor() for _ in range(8)]
    cols = [S[:, i].tolist() for i in range(8)]
    batched = BatchedQuadrotor(QuadParams(), cda)
    for _ in range(50):
        S = batched.step(S, W, 1e-3)
        cols = [q.step(c, W[:, i].tolist(), 1e-3) for i, (q, c) in enumerate(zip(scalar, cols))]
    np.testing.assert_allclose(S, np.array(cols).T, rtol=1e-13, atol=1e-13)


def test_batched_quadrotor_refuses_what_it_does_not_model() -> None:
    with pytest.raises(ValueError, match="motor_tau"):
        BatchedQuadrotor(QuadParams(motor_tau=0.02))
    with pytest.raises(ValueError, match=r"\(12, N\)"):
        BatchedQuadrotor().step(np.zeros((12, 3)), np.zeros((4, 2)), 1e-3)


@pytest.mark.parametrize("gains", [FlightGains.default(), FlightGains.default().with_(max_tilt_deg=15.0),
                                   dataclasses.replace(FlightGains.default(), position=PIDGains(kp=2.0, ki=0.3, kd=2.5))],
                         ids=["backstepping", "tilt-15", "pid"])
def test_batched_controller_is_the_scalar_controller(gains: FlightGains) -> None:
    """20 updates of 6 drones (integrators included): each column is FlightController.update."""
    rng = np.random.default_rng(2)
    n = 6
    R = np.vstack([rng.uniform(-20, 20, (3, n)), rng.uniform(-3, 3, (1, n)), rng.uniform(-5, 5, (2, n))])
    batched = BatchedFlightController(n, QuadParams(), gains)
    scalar = [FlightController(QuadParams(), gains) for _ in range(n)]
    for _ in range(20):
        S = _states(rng, n)
        W = batched.update(S, R, 5e-3)
        expected = [c.update(S[:, i].tolist(), Reference(*R[:, i].tolist()), 5e-3) for i, c in enumerate(scalar)]
        np.testing.assert_allclose(W, np.array(expected).T, rtol=1e-13, atol=1e-12)


def _follower(obs: np.ndarray) -> np.ndarray:
    """15 m behind the car, 4 m above it, its speed fed forward."""
    s, rel, vel = obs[:, :12], obs[:, 12:15], obs[:, 15:18]
    return np.stack([s[:, 0] + rel[:, 0] - 15.0, s[:, 1] + rel[:, 1], s[:, 2] + rel[:, 2] + 4.0,
                     np.zeros(len(obs)), vel[:, 0], vel[:, 1]], axis=1)


def _policy(level: str, n: int, kind: str):
    rng = np.random.default_rng(3)
    if level == "reference" and kind == "follow":
        return _follower
    if level == "reference":                          # hover and turn left: the car leaves the view
        return lambda obs: np.column_stack([obs[:, 0:3], np.full(len(obs), 1.6), np.zeros((len(obs), 2))])
    if level == "rotors":                             # noisy rotors: the drones tumble, one by one
        return lambda obs: 470.0 + rng.normal(0.0, 40.0, (n, 4))
    return lambda obs: np.tile([0.05, 0.25, 0.3, 8.0], (n, 1))


@pytest.mark.parametrize("level,kind,options,steps", [
    ("reference", "follow", {"duration": 3.0}, 130),
    ("reference", "hover", {"duration": 6.0}, 60),
    ("rotors", "noise", {"duration": 3.0}, 120),
    ("attitude", "pitch", {"duration": 3.0}, 70),
    ("reference", "follow", {"scenario": "speed_change", "duration": 2.0}, 45),
], ids=["follow-autoreset", "lost-car", "rotors-crash", "attitude", "hilly-road-drag"])
def test_batched_env_is_the_scalar_env_in_a_sync_vector_env(level: str, kind: str, options: dict,
                                                            steps: int) -> None:
    """Observations, rewards, terminations, truncations and each episode's end: exactly the
    scalar environment's in Gymnasium's SyncVectorEnv (same seeds, same actions)."""
    n = 3
    sync = gymnasium.vector.SyncVectorEnv([lambda: FollowCarEnv(observation="state", action_level=level, **options)
                                           for _ in range(n)])
    batch = BatchedFollowCarEnv(n, action_level=level, **options)
    o1, i1 = sync.reset(seed=11)
    o2, i2 = batch.reset(seed=11)
    np.testing.assert_array_equal(o1, o2)
    assert i1["world_seed"].tolist() == i2["world_seed"].tolist()
    act = _policy(level, n, kind)
    statuses = []
    for _ in range(steps):
        a = act(o1)
        o1, r1, t1, u1, i1 = sync.step(a)
        o2, r2, t2, u2, i2 = batch.step(a)
        np.testing.assert_allclose(o2, o1, rtol=0, atol=1e-9)
        np.testing.assert_allclose(r2, r1, rtol=0, atol=1e-9)
        assert t1.tolist() == t2.tolist() and u1.tolist() == u2.tolist()
        if "status" in i1:
            m = i1["_status"]
            assert i2["_status"].tolist() == m.tolist()
            assert i1["status"][m].tolist() == i2["status"][m].tolist()
            np.testing.assert_allclose(i2["episode_return"][m], i1["episode_return"][m], atol=1e-9)
            np.testing.assert_allclose(i2["t"][m], i1["t"][m], atol=1e-12)
            statuses += i1["status"][m].tolist()
    expected = {"follow": "ok", "hover": "lost_target", "noise": "unstable", "pitch": None}[kind]
    if expected is not None:
        assert expected in statuses, statuses
    sync.close()
    batch.close()


def test_batched_env_through_make_vec_is_seeded_and_bounded() -> None:
    vec = gymnasium.make_vec(E.ENV_ID, num_envs=4, vectorization_mode="vector_entry_point", observation="state",
                             duration=1.0)
    assert isinstance(vec, BatchedFollowCarEnv)
    assert vec.observation_space.shape == (4, 18) and vec.action_space.shape == (4, 6)
    runs = []
    for _ in range(2):
        obs, _ = vec.reset(seed=5)
        trace = [obs]
        for _ in range(25):                           # past the 20-frame episodes: autoreset draws new ones
            obs, r, *_ = vec.step(_follower(obs))
            assert vec.observation_space.contains(obs) and np.all((0.0 <= r) & (r <= 1.0))
            trace.append(obs)
        runs.append(np.array(trace))
    np.testing.assert_array_equal(runs[0], runs[1])
    vec.close()


@pytest.mark.parametrize("kwargs,match", [
    ({"num_envs": 0}, "num_envs"),
    ({"num_envs": 2, "observation": "image"}, "async"),
    ({"num_envs": 2, "render_mode": "rgb_array"}, "does not render"),
    ({"num_envs": 2, "action_level": "thrust"}, "action level"),
])
def test_batched_env_bad_input_names_it(kwargs: dict, match: str) -> None:
    with pytest.raises(ValueError, match=match):
        BatchedFollowCarEnv(**kwargs)


def test_batched_env_steps_only_after_reset() -> None:
    with pytest.raises(RuntimeError, match="reset"):
        BatchedFollowCarEnv(2).step(np.zeros((2, 6)))
