"""Drone bench: plain-float model vs numpy, and a 33 s closed-loop flight vs real time.

``python -m matfly_core bench drone [--quick]``. Rows:
- derivative: one full-model derivative, plain floats (math module) vs the numpy
  reference ``Quadrotor.derivative_numpy`` (peer), in microseconds per call;
- rk4_step: one RK4 step, the unrolled plain-float step used by ``simulate`` vs an RK4
  built on the numpy derivative (peer);
- flight_33s (control 200 Hz / 1 kHz): dynamics at 1 kHz + flight controller tracking the
  stand-off reference of a car path, 33 s of flight; target < 3.3 s wall (10x real time):
  the drone and its controller may take at most 30 % of the whole flight's 11 s budget
  (bench fly), the rest is the camera's and the vision's.
Each figure is the best of a few repetitions (one in quick mode).
"""
from __future__ import annotations

import time

import numpy as np

from . import Row
from ..flight_control.controller import FlightController, StandoffReference, simulate, synthetic_car_path
from ..vehicle.drone import Quadrotor


def _best(fn, reps: int) -> float:
    best = float("inf")
    for _ in range(reps):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


def _numpy_rk4(q: Quadrotor, s: np.ndarray, w: np.ndarray, h: float) -> np.ndarray:
    k1 = q.derivative_numpy(s, w)
    k2 = q.derivative_numpy(s + 0.5 * h * k1, w)
    k3 = q.derivative_numpy(s + 0.5 * h * k2, w)
    k4 = q.derivative_numpy(s + h * k3, w)
    return s + h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)


def run(quick: bool = False) -> list[Row]:
    reps = 1 if quick else 3
    q = Quadrotor()
    rng = np.random.default_rng(0)
    s = np.array([0, 0, 4, 1.0, -0.5, 0.2, 0.1, -0.1, 0.3, 0.5, -0.4, 0.2])
    w = rng.uniform(200, 250, 4)
    sl, inputs = s.tolist(), q._inputs(*w.tolist())
    n = 2000 if quick else 10000
    rows: list[Row] = []

    t_f = _best(lambda: [q._deriv(sl, *inputs) for _ in range(n)], reps) / n * 1e6
    t_n = _best(lambda: [q.derivative_numpy(s, w) for _ in range(n // 10)], reps) / (n // 10) * 1e6
    rows.append(Row("drone", "derivative", "time per call", t_f, "us", "numpy reference", t_n,
                    t_n / t_f, None, None, {"n": n}))

    def floats_rk4():
        x = sl
        for _ in range(n):
            x = q._rk4_full(x, inputs, 1e-3)

    def numpy_rk4():
        x = s
        for _ in range(n // 10):
            x = _numpy_rk4(q, x, w, 1e-3)

    t_f = _best(floats_rk4, reps) / n * 1e6
    t_n = _best(numpy_rk4, reps) / (n // 10) * 1e6
    rows.append(Row("drone", "rk4_step", "time per step", t_f, "us", "numpy RK4", t_n, t_n / t_f,
                    None, None, {"n": n}))

    car = synthetic_car_path(33.0)
    ref = StandoffReference(car)
    for label, cdt in (("control 200 Hz", 5e-3), ("control 1 kHz", 1e-3)):
        logs = []

        def fly():
            logs.append(simulate(FlightController(), ref, 33.0, state0=ref.start_state(),
                                 dt=1e-3, control_dt=cdt))

        wall = _best(fly, reps)
        err = ref.standoff_error(logs[-1])
        rms = float(np.sqrt(np.mean(err[logs[-1].t > 3.0] ** 2)))
        rows.append(Row("drone", f"flight_33s ({label})", "wall time", wall, "s", None, None, None,
                        "< 3.3 s (10x real time)", wall < 3.3,
                        {"realtime_factor": 33.0 / wall, "status": logs[-1].status,
                         "standoff_rms_m": rms}))
    return rows
