"""The flight as a Gymnasium environment: ``gymnasium.make("matfly/FollowCar-v0", ...)``.

Importing this package registers the environment (:class:`~matfly_core.envs.follow_car.FollowCarEnv`):
one step = one 20 Hz camera frame of the book's own loop (:class:`matfly_core.loop.sim.FlightRun`),
three action levels (:mod:`~matfly_core.envs.actions`), three observation modes
(:mod:`~matfly_core.envs.observation`), the reward of :mod:`~matfly_core.envs.reward`, the
state-only mode batched in numpy (:mod:`~matfly_core.envs.batched`: ``gymnasium.make_vec(...,
vectorization_mode="vector_entry_point", observation="state")``), and
policies to play it (:mod:`~matfly_core.envs.policies`: the book's loop, random actions, a
behaviour-cloned network).
"""
from __future__ import annotations

import gymnasium

from .actions import ACTION_LEVELS
from .follow_car import ENV_ID, FollowCarEnv
from .observation import OBSERVATION_MODES

__all__ = ["ENV_ID", "FollowCarEnv", "ACTION_LEVELS", "OBSERVATION_MODES", "make"]

if ENV_ID not in gymnasium.registry:
    gymnasium.register(id=ENV_ID, entry_point="matfly_core.envs.follow_car:FollowCarEnv",
                       vector_entry_point="matfly_core.envs.batched:BatchedFollowCarEnv",
                       disable_env_checker=False)


def make(**kwargs) -> gymnasium.Env:
    """``gymnasium.make("matfly/FollowCar-v0", **kwargs)``."""
    return gymnasium.make(ENV_ID, **kwargs)
