"""The cascade as data, and how one is run on windows (OpenCV's arithmetic).

A cascade is a list of stages; a stage is a list of weak trees and a threshold; a window
is accepted when every stage's sum of leaf values is ``>= threshold - 1e-5``. Weak trees
follow OpenCV's layout: node ``k`` has a feature, a float32 threshold (or, for LBP, a
256-bit subset of codes) and children ``left``/``right``; a child ``> 0`` is a node index
of the same tree, a child ``<= 0`` is the leaf ``-child``. A stump is one node with
``left = 0``, ``right = -1``: ``value < threshold`` -> ``leaves[0]``, else ``leaves[1]``
(LBP: code in the subset -> ``leaves[0]``).

Arithmetic as ``cv::CascadeClassifier`` (``predictOrderedStump``): float32 feature values
and thresholds, the stage sum accumulated in float64 in tree order, the stage threshold
``float32(t) - float32(1e-5)``.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .boost import THRESHOLD_EPS

__all__ = ["WeakTree", "Stage", "Cascade", "stump_tree", "run_cascade", "FEATURE_TYPES"]

FEATURE_TYPES = ("HAAR", "LBP")


@dataclass(eq=False)
class WeakTree:
    """One weak classifier (OpenCV tree layout, see the module docstring)."""

    feature: np.ndarray            # (k,) int64 feature index per node
    threshold: np.ndarray          # (k,) float32 (ordered features)
    left: np.ndarray               # (k,) int64
    right: np.ndarray              # (k,) int64
    leaves: np.ndarray             # (n_leaves,) float32
    subsets: np.ndarray | None = None  # (k, 8) int32 (LBP)

    @property
    def is_stump(self) -> bool:
        return len(self.feature) == 1


def stump_tree(feature: int, threshold: float, left: float, right: float,
               subset_words: list[int] | None = None) -> WeakTree:
    """A depth-1 tree."""
    return WeakTree(np.array([feature], np.int64), np.array([threshold], np.float32),
                    np.array([0], np.int64), np.array([-1], np.int64),
                    np.array([left, right], np.float32),
                    None if subset_words is None else np.array([subset_words], np.int64).astype(np.int32))


@dataclass(eq=False)
class Stage:
    threshold: float               # as written in the XML (float32); eps is applied when run
    trees: list[WeakTree]


@dataclass(eq=False)
class Cascade:
    """A boosted cascade: feature type, (W, H) window, features, stages, and the
    ``stageParams`` / ``featureParams`` written to the XML."""

    feature_type: str
    window: tuple[int, int]
    features: object               # haar.HaarFeatures | lbp.LBPFeatures
    stages: list[Stage]
    stage_params: dict = field(default_factory=dict)
    feature_params: dict = field(default_factory=dict)

    def __post_init__(self) -> None:
        if self.feature_type not in FEATURE_TYPES:
            raise ValueError(f"feature type {self.feature_type!r} not supported; allowed: {', '.join(FEATURE_TYPES)}")

    @property
    def n_weak(self) -> list[int]:
        return [len(s.trees) for s in self.stages]

    def used_features(self) -> np.ndarray:
        return np.unique(np.concatenate([t.feature for s in self.stages for t in s.trees])) \
            if self.stages else np.zeros(0, np.int64)


def _tree_leaves(tree: WeakTree, vals: np.ndarray, row: dict, categorical: bool) -> np.ndarray:
    """Leaf value (float32) of one tree on every window; vals rows indexed through ``row``."""
    m = vals.shape[1]

    def go_left(node: int, cols) -> np.ndarray:
        v = vals[row[int(tree.feature[node])]][cols]
        if categorical:
            words = tree.subsets[node].astype(np.int64) & 0xFFFFFFFF
            c = v.astype(np.int64)
            return ((words[c >> 5] >> (c & 31)) & 1) == 1
        return v < tree.threshold[node]

    if tree.is_stump:
        gl = go_left(0, slice(None))
        return np.where(gl, tree.leaves[0], tree.leaves[1])
    idx = np.zeros(m, np.int64)
    out = np.empty(m, np.float32)
    active = np.arange(m)
    while len(active):
        nxt = np.empty(len(active), np.int64)
        for node in np.unique(idx[active]):
            sel = idx[active] == node
            gl = go_left(int(node), active[sel])
            nxt[sel] = np.where(gl, tree.left[node], tree.right[node])
        leaf = nxt <= 0
        out[active[leaf]] = tree.leaves[-nxt[leaf]]
        idx[active[~leaf]] = nxt[~leaf]
        active = active[~leaf]
    return out


def run_cascade(cascade: Cascade, windows, n_stages: int | None = None,
                return_sums: bool = False):
    """Stages passed by every window of ``windows`` (:mod:`.windows`): (m,) int.

    ``n_stages`` (default all) stages are run; a window is accepted when the result equals
    it. Windows failing cv2's contrast test (``windows.ok`` False) get -1, as
    ``runAt`` returns for them. With ``return_sums`` also the last stage sum reached.
    """
    stages = cascade.stages if n_stages is None else cascade.stages[:n_stages]
    categorical = cascade.feature_type == "LBP"
    reached = np.where(windows.ok, 0, -1).astype(np.int64)
    last = np.zeros(windows.n, np.float64)
    alive = np.flatnonzero(windows.ok)
    for si, stage in enumerate(stages):
        if not len(alive):
            break
        feats = np.unique(np.concatenate([t.feature for t in stage.trees]))
        row = {int(f): i for i, f in enumerate(feats)}
        vals = windows.values(feats, alive)
        s = np.zeros(len(alive), np.float64)
        for tree in stage.trees:
            s += _tree_leaves(tree, vals, row, categorical)
        last[alive] = s
        keep = ~(s < np.float64(np.float32(stage.threshold) - THRESHOLD_EPS))
        alive = alive[keep]
        reached[alive] = si + 1
    return (reached, last) if return_sums else reached
