"""Policies that play ``matfly/FollowCar-v0``, and the helper that plays an episode.

* :class:`BookLoopPolicy` - the book's own reference generator on the observation's state
  and box (the vision runs inside the environment): ``reference`` actions. Through the
  environment it flies exactly what :func:`matfly_core.loop.sim.fly` flies.
* :class:`RandomPolicy` - uniform actions from the action space (the floor to beat).
* :class:`ClonedPolicy` (:mod:`matfly_core.envs.cloning`) - a small network trained to imitate
  the book's loop.

:func:`play` runs one episode with any of them (``act(obs) -> action``, ``reset()``).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Callable, Optional

import numpy as np

from ..flight_control.reference import ReferenceGenerator
from .actions import action_from_reference

__all__ = ["BookLoopPolicy", "RandomPolicy", "Episode", "play", "state_and_box"]


def state_and_box(obs: Any) -> tuple[np.ndarray, Optional[np.ndarray]]:
    """The drone's 12 floats and the vision's box (None when not seen) of an ``image`` or
    ``vector`` observation."""
    if isinstance(obs, dict):
        return obs["state"], (obs["box"] if obs["seen"][0] > 0.5 else None)
    return obs[:12], (obs[12:16] if obs[16] > 0.5 else None)


class BookLoopPolicy:
    """The book's reference generator as a policy (``reference`` level, ``image`` or
    ``vector`` observations): the same gains, camera, stand-off and reference area as the
    environment's flight (``env.unwrapped.config``)."""

    def __init__(self, env: Any) -> None:
        u = env.unwrapped
        if u.level != "reference" or u.mode == "state":
            raise ValueError("the book's loop plays the reference level from the camera "
                             f"(image or vector observations), not {u.level!r} / {u.mode!r}")
        cfg, b = u.config, u._blocks_for(u.config.seed)[1]
        self.generator = ReferenceGenerator(b.camera, b.mount, cfg.reference_gains, cfg.standoff,
                                            cfg.area_ref, cfg.vision_dt)
        self.last = None

    def reset(self) -> None:
        self.generator.reset()

    def act(self, obs: Any) -> np.ndarray:
        state, box = state_and_box(obs)
        self.last = self.generator.step(state, box)
        return action_from_reference(self.last.reference)


class RandomPolicy:
    """Uniform random actions of the environment's action space, seeded."""

    def __init__(self, env: Any, seed: int = 0) -> None:
        self.space, self.seed = env.action_space, seed
        self.space.seed(seed)

    def reset(self) -> None:
        pass

    def act(self, obs: Any) -> np.ndarray:
        return self.space.sample()


@dataclass
class Episode:
    """One played episode: its return, steps, how it ended, the flight's summary, and the
    drone's states (N, 12) seen step by step."""

    episode_return: float
    steps: int
    status: str
    summary: dict
    states: np.ndarray
    rewards: list = field(default_factory=list)

    @property
    def completed(self) -> bool:
        """It followed the car to the scenario's end (truncated, not terminated)."""
        return self.status == "ok"


def play(env: Any, policy: Any, seed: Optional[int] = None, options: Optional[dict] = None,
         on_step: Optional[Callable[[Any, np.ndarray], None]] = None) -> Episode:
    """Play one episode of ``env`` with ``policy`` from ``reset(seed=seed)``; ``on_step(obs,
    action)`` is called before every step (e.g. to record demonstrations)."""
    obs, info = env.reset(seed=seed, options=options)
    policy.reset()
    states, rewards = [np.array(_state(obs))], []
    while True:
        a = policy.act(obs)
        if on_step is not None:
            on_step(obs, a)
        obs, r, terminated, truncated, info = env.step(a)
        states.append(np.array(_state(obs)))
        rewards.append(float(r))
        if terminated or truncated:
            return Episode(float(sum(rewards)), len(rewards), info["status"], info["summary"],
                           np.array(states), rewards)


def _state(obs: Any) -> np.ndarray:
    return obs["state"] if isinstance(obs, dict) else obs[:12]
