"""A linear support-vector machine in numpy: the L2-regularised squared-hinge primal.

    minimise  0.5 |w|^2 + C sum_i c_i max(0, 1 - y_i (w . x_i + b))^2

(Fan et al., LIBLINEAR, 2008: the "L2-loss" SVM), solved by a trust-region Newton method
(``scipy.optimize``'s trust-ncg with the generalised Hessian, as LIBLINEAR's TRON) from
w = 0, b = 0; the bias b is not regularised (as in LIBSVM and ``cv2.ml.SVM``). The
objective is smooth and strictly convex in w, so the answer is the one optimum, whatever
the solver: no random choice, the same samples give the same bytes. ``c_i`` balances the
classes (each class weighs half). Why not ``cv2.ml.SVM``: its SMO solver took 253 s on
12,000 samples of 1,260 features on this machine; this takes seconds.

Checked against ``cv2.ml.SVM`` (C_SVC, linear): on linearly separable samples with a large
C both reach the hard-margin hyperplane (``tests/test_hog_pyramid.py``).
"""
from __future__ import annotations

import numpy as np

__all__ = ["train_linear_svm", "svm_decision"]


def train_linear_svm(X: np.ndarray, y: np.ndarray, C: float = 0.01, max_iter: int = 2000,
                     balanced: bool = True) -> tuple[np.ndarray, float]:
    """(w, b) of the squared-hinge linear SVM on samples X (n, d) with labels y in {-1, +1}."""
    from scipy.optimize import minimize
    X = np.ascontiguousarray(X, np.float64)
    y = np.asarray(y, np.float64).ravel()
    if X.ndim != 2 or len(X) != len(y):
        raise ValueError(f"X must be (n, d) with one label a row, got X {X.shape}, y {y.shape}")
    if not set(np.unique(y)) <= {-1.0, 1.0} or len(np.unique(y)) != 2:
        raise ValueError("labels must be -1 and +1, both present")
    if not C > 0:
        raise ValueError(f"C must be > 0, got {C}")
    n_pos, n_neg = float((y > 0).sum()), float((y < 0).sum())
    c = np.where(y > 0, len(y) / (2 * n_pos), len(y) / (2 * n_neg)) if balanced else np.ones(len(y))
    d = X.shape[1]

    def f(theta):
        w, b = theta[:d], theta[d]
        m = np.maximum(0.0, 1.0 - y * (X @ w + b))
        g = -2.0 * C * c * m * y
        return 0.5 * w @ w + C * (c * m * m).sum(), np.concatenate([w + X.T @ g, [g.sum()]])

    def hessp(theta, v):           # the generalised Hessian (Mangasarian 2002) times v
        w, b = theta[:d], theta[d]
        a = (1.0 - y * (X @ w + b)) > 0
        Xa, ca = X[a], 2.0 * C * c[a]
        u = ca * (Xa @ v[:d] + v[d])
        return np.concatenate([v[:d] + Xa.T @ u, [u.sum()]])

    r = minimize(f, np.zeros(d + 1), jac=True, hessp=hessp, method="trust-ncg",
                 options={"maxiter": int(max_iter), "gtol": 1e-6})
    return r.x[:d].copy(), float(r.x[d])


def svm_decision(X: np.ndarray, w: np.ndarray, b: float) -> np.ndarray:
    """The SVM's margin w . x + b of each row of X (> 0: the positive class)."""
    return np.asarray(X, np.float64) @ np.asarray(w, np.float64) + float(b)
