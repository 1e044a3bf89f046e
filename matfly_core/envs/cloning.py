"""Behaviour cloning of the book's loop: a small numpy network from image errors to references.

The expert is the book's reference generator (:class:`~matfly_core.envs.policies.BookLoopPolicy`)
playing ``matfly/FollowCar-v0`` at the ``reference`` level. The student sees what a learned
controller would see in one frame and the one before it - no integrators, no target filter:

    features (15): seen; e_u / (W/2), e_v / (H/2), box w / W, box h / H (this frame), their
                   changes since the last frame; the drone's velocity in its heading frame
                   (forward, left, up, m/s / 20), roll and pitch [rad], yaw rate [rad/s]
    outputs  (6):  the reference relative to the drone, in its heading frame: forward and
                   left offsets [m / 10], height offset [m], yaw offset [rad], the feed-forward
                   velocity forward and left [m/s / 20]

so a policy is ``reference = drone + rotate(output)``: the same action space as the expert.
The network is 15 -> 64 -> 64 -> 6 (tanh), trained by Adam on the mean squared error
(:class:`MLP`, seeded: the same data and seed give the same weights). :func:`clone` collects
the expert's episodes, fits, then runs DAgger rounds (Ross et al. 2011): the cloned policy
flies, the expert labels the frames it visits (its generator stepped on the same
observations), the network is refitted on everything - the fine-tuning that keeps a cloned
policy on the states its own mistakes lead to. :func:`success_rates` plays both policies on
seeds never trained on and gives each one's completed share with its Wilson interval.
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from typing import Any, Optional, Sequence

import numpy as np

from ..common.binomial import wilson_interval
from .policies import BookLoopPolicy, Episode, play, state_and_box

__all__ = ["features", "relative_reference", "absolute_reference", "MLP", "ClonedPolicy", "Demonstrations",
           "collect", "clone", "CloneReport", "success_rates", "Rate", "N_FEATURES", "N_OUTPUTS",
           "CLONE_DEFAULTS", "EVAL_SEED0"]

N_FEATURES, N_OUTPUTS = 15, 6
#: the defaults of ``learn-follow`` (and chapter 12's full run): 4 training seeds, 16 unseen
#: evaluation seeds, 2 DAgger rounds, 60 epochs a fit, 64 x 48 images
CLONE_DEFAULTS = {"train": 4, "eval": 16, "dagger_rounds": 2, "epochs": 60, "width": 64, "height": 48}
#: the first evaluation seed (training seeds count up from 0)
EVAL_SEED0 = 1000
#: output scales: offsets [m] / 10, height [m], yaw [rad], velocities [m/s] / 20
_OUT_SCALE = np.array([10.0, 10.0, 1.0, 1.0, 20.0, 20.0])


def _box_terms(box: Optional[np.ndarray], width: int, height: int) -> np.ndarray:
    if box is None:
        return np.zeros(4)
    x, y, w, h = (float(v) for v in box)
    return np.array([(width / 2.0 - (x + w / 2.0)) / (width / 2.0), (height / 2.0 - (y + h / 2.0)) / (height / 2.0),
                     w / width, h / height])


def features(obs: Any, previous: Optional[np.ndarray], width: int, height: int) -> np.ndarray:
    """The 15 features of an observation (see the module doc); ``previous`` the last frame's
    4 box terms (None at the first frame, or when the box was not seen: no change)."""
    s, box = state_and_box(obs)
    b = _box_terms(box, width, height)
    change = np.zeros(4) if (previous is None or box is None) else b - previous
    c, sn = math.cos(s[8]), math.sin(s[8])
    v_fwd, v_left = c * s[3] + sn * s[4], -sn * s[3] + c * s[4]
    return np.concatenate([[0.0 if box is None else 1.0], b, change,
                           [v_fwd / 20.0, v_left / 20.0, s[5] / 20.0, s[6], s[7], s[11]]])


def relative_reference(action: np.ndarray, state: np.ndarray) -> np.ndarray:
    """A reference action (world frame) as the network's 6 outputs (relative, heading frame, scaled)."""
    c, sn = math.cos(state[8]), math.sin(state[8])
    dx, dy = action[0] - state[0], action[1] - state[1]
    yaw = (action[3] - state[8] + math.pi) % (2 * math.pi) - math.pi
    out = np.array([c * dx + sn * dy, -sn * dx + c * dy, action[2] - state[2], yaw,
                    c * action[4] + sn * action[5], -sn * action[4] + c * action[5]])
    return out / _OUT_SCALE


def absolute_reference(output: np.ndarray, state: np.ndarray) -> np.ndarray:
    """The network's 6 outputs back to a reference action (world frame)."""
    o = np.asarray(output, float) * _OUT_SCALE
    c, sn = math.cos(state[8]), math.sin(state[8])
    return np.array([state[0] + c * o[0] - sn * o[1], state[1] + sn * o[0] + c * o[1], state[2] + o[2],
                     state[8] + o[3], c * o[4] - sn * o[5], sn * o[4] + c * o[5]])


class MLP:
    """A small fully connected network (tanh hidden layers, linear output) in numpy,
    trained by Adam on the mean squared error; inputs standardised on the training data."""

    def __init__(self, sizes: Sequence[int] = (N_FEATURES, 64, 64, N_OUTPUTS), seed: int = 0) -> None:
        rng = np.random.default_rng(seed)
        self.sizes = tuple(int(s) for s in sizes)
        self.W = [rng.normal(0.0, 1.0 / math.sqrt(a), (a, b)) for a, b in zip(self.sizes[:-1], self.sizes[1:])]
        self.b = [np.zeros(b) for b in self.sizes[1:]]
        self.mean, self.std = np.zeros(self.sizes[0]), np.ones(self.sizes[0])
        self.seed = seed

    def __call__(self, X: np.ndarray) -> np.ndarray:
        h = (np.atleast_2d(X) - self.mean) / self.std
        for k, (W, b) in enumerate(zip(self.W, self.b)):
            h = h @ W + b
            if k < len(self.W) - 1:
                h = np.tanh(h)
        return h

    def fit(self, X: np.ndarray, Y: np.ndarray, epochs: int = 60, batch: int = 256, lr: float = 3e-3) -> list[float]:
        """Adam on the mean squared error; returns the loss after each epoch."""
        X, Y = np.asarray(X, float), np.asarray(Y, float)
        self.mean, self.std = X.mean(axis=0), X.std(axis=0) + 1e-6
        Xn = (X - self.mean) / self.std
        rng = np.random.default_rng(self.seed)
        params = self.W + self.b
        m = [np.zeros_like(p) for p in params]
        v = [np.zeros_like(p) for p in params]
        step, losses = 0, []
        for _ in range(epochs):
            order = rng.permutation(len(X))
            for i in range(0, len(X), batch):
                idx = order[i:i + batch]
                grads = self._grads(Xn[idx], Y[idx])
                step += 1
                for j, (p, g) in enumerate(zip(params, grads)):
                    m[j] = 0.9 * m[j] + 0.1 * g
                    v[j] = 0.999 * v[j] + 0.001 * g * g
                    p -= lr * (m[j] / (1 - 0.9 ** step)) / (np.sqrt(v[j] / (1 - 0.999 ** step)) + 1e-8)
            losses.append(float(np.mean((self(X) - Y) ** 2)))
        return losses

    def _grads(self, Xn: np.ndarray, Y: np.ndarray) -> list[np.ndarray]:
        acts = [Xn]
        h = Xn
        for k, (W, b) in enumerate(zip(self.W, self.b)):
            h = h @ W + b
            if k < len(self.W) - 1:
                h = np.tanh(h)
            acts.append(h)
        d = 2.0 * (acts[-1] - Y) / len(Y)
        gW, gb = [], []
        for k in range(len(self.W) - 1, -1, -1):
            gW.append(acts[k].T @ d)
            gb.append(d.sum(axis=0))
            if k > 0:
                d = (d @ self.W[k].T) * (1.0 - acts[k] ** 2)
        return gW[::-1] + gb[::-1]


class ClonedPolicy:
    """The network as a policy of the ``reference`` level: features of this frame and the
    last -> the relative reference -> the reference action. Without a box it keeps its last
    relative output (the expert coasts likewise)."""

    def __init__(self, net: MLP, width: int, height: int) -> None:
        self.net, self.width, self.height = net, width, height
        self.reset()

    def reset(self) -> None:
        self.previous: Optional[np.ndarray] = None
        self.last_out: Optional[np.ndarray] = None

    def act(self, obs: Any) -> np.ndarray:
        s, box = state_and_box(obs)
        f = features(obs, self.previous, self.width, self.height)
        if box is not None or self.last_out is None:
            self.last_out = self.net(f)[0]
        self.previous = _box_terms(box, self.width, self.height) if box is not None else self.previous
        return absolute_reference(self.last_out, s)


@dataclass
class Demonstrations:
    """Features X (N, 15) and the expert's outputs Y (N, 6), and the episodes they came from."""

    X: list = field(default_factory=list)
    Y: list = field(default_factory=list)
    episodes: list = field(default_factory=list)

    def arrays(self) -> tuple[np.ndarray, np.ndarray]:
        return np.array(self.X).reshape(-1, N_FEATURES), np.array(self.Y).reshape(-1, N_OUTPUTS)


def collect(env: Any, seeds: Sequence[int], learner: Optional[ClonedPolicy] = None,
            data: Optional[Demonstrations] = None) -> Demonstrations:
    """Play ``seeds`` and record (features, the expert's output) at every frame: the expert
    flies (``learner`` None), or the ``learner`` flies and the expert labels (DAgger)."""
    u = env.unwrapped
    data = data if data is not None else Demonstrations()
    expert = BookLoopPolicy(env)
    W, H = u.config.width, u.config.height
    for seed in seeds:
        prev: list = [None]
        expert.reset()

        def record(obs: Any, action: np.ndarray, prev: list = prev) -> None:
            s, box = state_and_box(obs)
            label = action if learner is None else expert.act(obs)
            data.X.append(features(obs, prev[0], W, H))
            data.Y.append(relative_reference(label, s))
            prev[0] = _box_terms(box, W, H) if box is not None else prev[0]

        data.episodes.append(play(env, expert if learner is None else learner, seed=seed, on_step=record))
    return data


@dataclass
class CloneReport:
    """What :func:`clone` did: the policy, the rounds' training losses, the frames it learned
    from, and the wall time [s]."""

    policy: ClonedPolicy
    losses: list
    frames: int
    wall_s: float
    rounds: int


def clone(env: Any, train_seeds: Sequence[int], dagger_rounds: int = 2, epochs: int = 60, seed: int = 0) -> CloneReport:
    """Behaviour cloning of the book's loop on ``train_seeds``, then ``dagger_rounds`` of DAgger
    on the same seeds (the learner flies, the expert labels)."""
    t0 = time.perf_counter()
    u = env.unwrapped
    data = collect(env, train_seeds)
    net = MLP(seed=seed)
    losses = [net.fit(*data.arrays(), epochs=epochs)[-1]]
    policy = ClonedPolicy(net, u.config.width, u.config.height)
    for _ in range(dagger_rounds):
        collect(env, train_seeds, learner=policy, data=data)
        losses.append(net.fit(*data.arrays(), epochs=epochs)[-1])
    return CloneReport(policy, losses, len(data.X), time.perf_counter() - t0, dagger_rounds)


@dataclass(frozen=True)
class Rate:
    """k of n episodes completed, the share and its 95 % Wilson interval, the mean return."""

    name: str
    k: int
    n: int
    interval: tuple
    mean_return: float

    @property
    def rate(self) -> float:
        return self.k / self.n if self.n else math.nan

    def __str__(self) -> str:
        lo, hi = self.interval
        return (f"{self.name}: {self.k}/{self.n} completed = {self.rate:.0%} (95 % Wilson {lo:.0%}..{hi:.0%}), "
                f"mean return {self.mean_return:.1f}")


def success_rates(env: Any, policies: dict, seeds: Sequence[int]) -> dict:
    """Play every policy on every seed (the same episodes for each); name -> :class:`Rate`
    and the episodes (name -> list of :class:`~matfly_core.envs.policies.Episode`)."""
    out, episodes = {}, {}
    for name, policy in policies.items():
        eps = [play(env, policy, seed=s) for s in seeds]
        k = sum(e.completed for e in eps)
        out[name] = Rate(name, k, len(eps), wilson_interval(k, len(eps)), float(np.mean([e.episode_return for e in eps])))
        episodes[name] = eps
    return out, episodes
