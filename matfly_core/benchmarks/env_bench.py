"""Env bench: ``matfly/FollowCar-v0`` steps per second against PyFlyt's QuadX environments.

``python -m matfly_core bench env [--quick]``. One step is 0.05 s of flight (a 20 Hz camera
frame: the render, the vision, 10 controller updates, 50 vehicle steps). Only ``step()`` is
timed, on both sides (resets are not: PyFlyt rebuilds its pybullet world on each). Rows:

- camera observations at 64 x 48 and 400 x 300 (``image`` mode, ``reference`` actions from
  the book's own loop, computed outside the timing), 1 process; peer: PyFlyt 0.29.0's QuadX
  (``QuadX-Hover-v4`` with its drone camera on at the same size, ``agent_hz`` 20, so that one
  of its steps is one camera frame too, zero setpoints), measured in this run. Targets: 3x
  the peer at 64 x 48 and 10x at 400 x 300 (as measured here by a new user of both:
  PyFlyt's 44 and 6.8 frames/s; the course's flights want many episodes per minute).
- state-only (``state`` mode, no rendering: the car's box projected), 1 process, a
  ground-truth follower's ``reference`` actions: one environment (``state_1proc``), and
  :data:`BATCH` of them stepped as one numpy batch (``state_batched_1proc``,
  :class:`matfly_core.envs.batched.BatchedFollowCarEnv`, every environment's steps
  counted); peer: PyFlyt's state-only ``QuadX-Hover-v4`` as ``gymnasium.make`` gives it
  (40 Hz), random actions (PyFlyt steps one drone at a time: its own vector env would step
  each the same). Target 5x (PyFlyt's 231 steps/s as measured by the same new user), on
  the batch: one scalar environment spends its step on 60 Python-level controller and
  vehicle updates, which no rewrite in Python brings near 5x.
- each of our three with 2 processes (``gymnasium.make_vec(..., vectorization_mode="async")``,
  steps of both environments counted), against the same with 1 process: the 2-core speed-up.

The machine's load average (``os.getloadavg``) before and after each row is in ``extra``.
Without PyFlyt installed (``make bench`` installs it) the peer rows are skipped, said so.
Quick mode measures 2 s per row instead of 8.
"""
from __future__ import annotations

import contextlib
import io
import os
import time
from typing import Any, Callable

import numpy as np

from . import Row

#: the peer's figures as a new user of both measured them on this machine (frames or steps per second)
PEER_REPORTED = {"camera_64x48": 44.0, "camera_400x300": 6.8, "state": 231.0}
TARGET_RATIO = {"camera_64x48": 3.0, "camera_400x300": 10.0, "state": 5.0}
CASES = (("camera_64x48", "image", 64, 48), ("camera_400x300", "image", 400, 300), ("state", "state", 64, 48))
#: drones in the batched state-only row (a usual count of parallel environments for PPO)
BATCH = 64


def _load() -> list:
    return [round(v, 2) for v in os.getloadavg()]


def _follower(obs: np.ndarray) -> np.ndarray:
    """A ground-truth follower for the state mode: 15 m behind the car, 4 m above it."""
    s, rel, vel = obs[:12], obs[12:15], obs[15:18]
    return np.array([s[0] + rel[0] - 15.0, s[1] + rel[1], s[2] + rel[2] + 4.0, 0.0, vel[0], vel[1]])


def _ours_single(mode: str, width: int, height: int, seconds: float) -> float:
    """Steps per second of one environment (step() timed only)."""
    import matfly_core.envs as E
    from matfly_core.envs.policies import BookLoopPolicy
    env = E.make(observation=mode, width=width, height=height, randomize=False)
    policy = BookLoopPolicy(env) if mode != "state" else None
    act: Callable[[Any], np.ndarray] = policy.act if policy else _follower
    obs, _ = env.reset(seed=0)
    if policy:
        policy.reset()
    for _ in range(3):                          # warm-up: caches, first frames
        obs, *_ = env.step(act(obs))
    steps, busy = 0, 0.0
    while busy < seconds:
        a = act(obs)
        t0 = time.perf_counter()
        obs, r, term, trunc, _ = env.step(a)
        busy += time.perf_counter() - t0
        steps += 1
        if term or trunc:
            obs, _ = env.reset(seed=steps)
            if policy:
                policy.reset()
    env.close()
    return steps / busy


def _batch_follower(obs: np.ndarray) -> np.ndarray:
    return np.array([_follower(row) for row in obs])


def _ours_batched(seconds: float, n: int = BATCH) -> float:
    """Steps per second of ``n`` state-only environments stepped as one batch (step() timed
    only, autoresets included; every environment's steps counted)."""
    from matfly_core.envs.batched import BatchedFollowCarEnv
    env = BatchedFollowCarEnv(n, randomize=False)
    obs, _ = env.reset(seed=0)
    for _ in range(3):
        obs, *_ = env.step(_batch_follower(obs))
    steps, busy = 0, 0.0
    while busy < seconds:
        a = _batch_follower(obs)
        t0 = time.perf_counter()
        obs, *_ = env.step(a)
        busy += time.perf_counter() - t0
        steps += n
    env.close()
    return steps / busy


def _ours_vector(mode: str, width: int, height: int, seconds: float, n: int = 2) -> float:
    """Steps per second of ``n`` async environments together (every env's steps counted)."""
    import gymnasium
    import matfly_core.envs as E
    vec = gymnasium.make_vec(E.ENV_ID, num_envs=n, vectorization_mode="async", observation=mode,
                             width=width, height=height, action_level="reference")
    try:
        obs, _ = vec.reset(seed=list(range(n)))
        hold = lambda o: np.array([_hold(row) for row in (o["state"] if isinstance(o, dict) else o[:, :12])])  # noqa: E731
        act = (lambda o: np.array([_follower(row) for row in o])) if mode == "state" else hold
        for _ in range(3):
            obs, *_ = vec.step(act(obs))
        steps, t0 = 0, time.perf_counter()
        while time.perf_counter() - t0 < seconds:
            obs, *_ = vec.step(act(obs))         # autoreset: an ended env starts again
            steps += n
        return steps / (time.perf_counter() - t0)
    finally:
        vec.close()


def _hold(state: np.ndarray) -> np.ndarray:
    """Hold position and heading (camera modes of the vector rows: the image is rendered
    and the vision runs whatever the action)."""
    return np.array([state[0], state[1], state[2], state[8], 0.0, 0.0])


def _peer_camera(width: int, height: int, seconds: float) -> float:
    from PyFlyt.gym_envs.quadx_envs.quadx_base_env import QuadXBaseEnv
    from PyFlyt.gym_envs.quadx_envs.quadx_hover_env import QuadXHoverEnv

    class CameraHover(QuadXHoverEnv):
        """QuadX-Hover with its drone camera at the asked size, one camera frame a step."""

        def reset(self, *, seed=None, options=None):
            QuadXBaseEnv.begin_reset(self, seed, options or {}, {"camera_resolution": (height, width)})
            QuadXBaseEnv.end_reset(self, seed, options or {})
            return self.state, self.info

    env = CameraHover(render_mode="rgb_array", render_resolution=(height, width), agent_hz=20)
    return _peer_loop(env, seconds, lambda e: np.zeros(e.action_space.shape),
                      check=lambda e: np.asarray(e.env.drones[0].rgbaImg).shape[:2] == (height, width))


def _peer_state(seconds: float) -> float:
    import gymnasium
    import PyFlyt.gym_envs  # noqa: F401  (registers PyFlyt/...)
    env = gymnasium.make("PyFlyt/QuadX-Hover-v4")
    env.action_space.seed(0)
    return _peer_loop(env, seconds, lambda e: e.action_space.sample())


def _peer_loop(env: Any, seconds: float, action: Callable[[Any], np.ndarray],
               check: Callable[[Any], bool] | None = None) -> float:
    with contextlib.redirect_stdout(io.StringIO()):
        env.reset(seed=0)
    if check is not None and not check(env.unwrapped):
        raise RuntimeError("the peer's camera is not at the asked size")
    steps, busy = 0, 0.0
    while busy < seconds:
        a = action(env)
        t0 = time.perf_counter()
        _, _, term, trunc, _ = env.step(a)
        busy += time.perf_counter() - t0
        steps += 1
        if term or trunc:
            with contextlib.redirect_stdout(io.StringIO()):
                env.reset(seed=steps)
    env.close()
    return steps / busy


def _has_peer() -> bool:
    try:
        import PyFlyt  # noqa: F401
        return True
    except ImportError:
        return False


def run(quick: bool = False) -> list[Row]:
    try:
        from ..rendering.render import tune_malloc
        tune_malloc()
    except ImportError:  # pragma: no cover
        pass
    seconds = 2.0 if quick else 8.0
    peer_ok = _has_peer()
    if not peer_ok:
        print("[bench] env: PyFlyt is not installed (make bench installs it): the peer rows are skipped")
    rows: list[Row] = []
    for case, mode, w, h in CASES + (("state_batched", "state", 64, 48),):
        load0 = _load()
        ours = _ours_batched(seconds) if case == "state_batched" else _ours_single(mode, w, h, seconds)
        peer = None
        if peer_ok:
            peer = _peer_camera(w, h, seconds) if mode == "image" else _peer_state(seconds)
        load1 = _load()
        ratio = None if peer is None else ours / peer
        target = TARGET_RATIO.get(case if case != "state_batched" else "state")
        if case == "state":
            target = None                      # the state-only target is the batch's (module doc)
        rows.append(Row("env", f"{case}_1proc", "steps/s", ours, "steps/s",
                        "PyFlyt 0.29.0 QuadX" + (" camera, 20 frames/s" if mode == "image" else " hover, state"),
                        peer, ratio, None if target is None else f">= {target:g}x peer",
                        None if ratio is None or target is None else ratio >= target,
                        extra={"load_before": load0, "load_after": load1,
                               "peer_reported": PEER_REPORTED[case if case != "state_batched" else "state"],
                               "observation": mode, "size": [w, h],
                               "environments": BATCH if case == "state_batched" else 1}))
        print(f"[bench] env {case}: {ours:.1f} steps/s, peer {peer if peer is None else round(peer, 1)}, "
              f"load average {load0} -> {load1}")
    for case, mode, w, h in CASES:
        single = next(r.value for r in rows if r.case == f"{case}_1proc")
        load0 = _load()
        two = _ours_vector(mode, w, h, seconds)
        rows.append(Row("env", f"{case}_2proc", "steps/s", two, "steps/s", "ours, 1 process", single,
                        two / single, None, None,
                        extra={"load_before": load0, "load_after": _load(), "vectorization_mode": "async"}))
        print(f"[bench] env {case} 2 processes: {two:.1f} steps/s (1 process {single:.1f})")
    return rows
