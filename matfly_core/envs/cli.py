"""``python -m matfly_core learn-follow``: clone the book's loop in ``matfly/FollowCar-v0`` and
score the learned policy against it on seeds it never trained on.

Writes ``OUT/learn.json`` (every setting, the training losses and frames, the wall time, each
policy's completed episodes with the 95 % Wilson interval and mean return, every episode's
status, steps and return) and ``OUT/policy.npz`` (the network's weights and input scaling).
Training seeds are 0 .. TRAIN-1, evaluation seeds 1000 .. 1000+EVAL-1 (disjoint while TRAIN
<= 1000). The folder is replaced whole at the end; an interrupted run leaves the old one.
"""
from __future__ import annotations

import argparse
import time

import numpy as np

from ..common.io import atomic_write_text, atomic_write_with, json_text, staged_dir
from .cloning import CLONE_DEFAULTS, EVAL_SEED0, clone, success_rates

__all__ = ["_cmd", "learn_follow"]


def learn_follow(out: str, train: int, evaluate: int, dagger_rounds: int, epochs: int, width: int, height: int,
                 duration: float | None, force: bool = False) -> dict:
    """Train, score, write ``out`` (see the module doc); returns what learn.json holds."""
    import matfly_core.envs as E
    from .policies import BookLoopPolicy
    if train > EVAL_SEED0:
        raise ValueError(f"--train {train}: at most {EVAL_SEED0} training seeds (the evaluation seeds start there)")
    env = E.make(width=width, height=height, duration=duration)     # bad sizes fail here, before writing
    with staged_dir(out, "learn-follow", force=force) as tmp:
        t0 = time.perf_counter()
        train_seeds = list(range(train))
        eval_seeds = list(range(EVAL_SEED0, EVAL_SEED0 + evaluate))
        report = clone(env, train_seeds, dagger_rounds=dagger_rounds, epochs=epochs)
        print(f"[learn-follow] trained on {report.frames} frames in {report.wall_s:.0f} s, losses {report.losses}")
        rates, episodes = success_rates(env, {"book_loop": BookLoopPolicy(env), "cloned": report.policy}, eval_seeds)
        for r in rates.values():
            print(f"[learn-follow] {r}")
        doc = {
            "settings": {"train_seeds": train_seeds, "eval_seeds": eval_seeds, "dagger_rounds": dagger_rounds,
                         "epochs": epochs, "width": width, "height": height, "duration": duration,
                         "scenario": env.unwrapped.config.scenario, "vision": env.unwrapped.config.vision},
            "training": {"frames": report.frames, "losses": report.losses, "wall_s": report.wall_s},
            "rates": {n: {"completed": r.k, "episodes": r.n, "rate": r.rate, "wilson95": list(r.interval),
                          "mean_return": r.mean_return} for n, r in rates.items()},
            "episodes": {n: [{"seed": s, "status": e.status, "steps": e.steps, "return": e.episode_return}
                             for s, e in zip(eval_seeds, eps)] for n, eps in episodes.items()},
            "wall_s": time.perf_counter() - t0,
        }
        net = report.policy.net
        arrays = {f"W{k}": W for k, W in enumerate(net.W)} | {f"b{k}": b for k, b in enumerate(net.b)}
        atomic_write_with(tmp / "policy.npz", lambda p: np.savez(p, mean=net.mean, std=net.std, **arrays))
        atomic_write_text(tmp / "learn.json", json_text(doc, indent=2))
    print(f"[learn-follow] written {out}/learn.json, {out}/policy.npz")
    return doc


def _cmd(args: argparse.Namespace) -> int:
    learn_follow(args.out, args.train, args.eval, args.dagger_rounds, args.epochs, args.width, args.height,
                 args.duration, force=args.force)
    return 0
