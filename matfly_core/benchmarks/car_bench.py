"""Car speed: how long a 33 s double-lane-change run takes against real time.

Target: a 33 s car run in under 1 % of real time (< 0.33 s): a flight simulates its
scenario's cars before it flies, and 0.33 s is 3 % of the flight's budget (bench fly: a 33 s
flight in 11 s, 3x faster than real time). Each run is a
fresh :func:`matfly_core.scenario.car.simulate` (no cache): 3300 steps of 10 ms, the driver and
ESP every step, RK4 over the step. The best of ``repeats`` runs counts (the machine is
shared; the best run is the least disturbed); wall time is the row's value, the CPU
time of this process is in ``extra``. Also the speed-change run on the hilly road
(with the grade term), and the lift of that run onto the 3D road.
"""
from __future__ import annotations

import time

from . import Row
from ..scenario import car

DURATION = 33.0


def _best(fn, repeats: int) -> tuple[float, float]:
    wall, cpu = [], []
    for _ in range(repeats):
        w0, c0 = time.perf_counter(), time.process_time()
        fn()
        wall.append(time.perf_counter() - w0)
        cpu.append(time.process_time() - c0)
    return min(wall), min(cpu)


def run(quick: bool = False) -> list[Row]:
    repeats = 2 if quick else 7
    rows: list[Row] = []
    params = car.CarParams(mu=car.LANE_CHANGE_MU)
    for esp in (True, False):
        wall, cpu = _best(lambda: car.simulate(params, esp, duration=DURATION), repeats)
        share = 100.0 * wall / DURATION
        rows.append(Row("car", f"double lane change, ESP {'on' if esp else 'off'}, 33 s",
                        "wall time / real time", share, "%", target="< 1 %", ok=share < 1.0,
                        extra={"wall_s": wall, "cpu_s": cpu, "cpu_share_percent": 100.0 * cpu / DURATION,
                               "steps": int(DURATION / 0.01), "repeats": repeats}))
    from ..scenario.scenarios import SpeedChangeParams, _on_road, hilly_road
    sp = SpeedChangeParams()
    road = hilly_road(sp.hill_height, 0)
    import numpy as np
    s0 = float(np.interp(0.0, road.path.xy[:, 0], road.path.s))

    def hilly():
        tr = car.simulate(car.CarParams(max_power=147e3), True, profile=sp.profile(), path=road.path,
                          duration=DURATION, start_s=s0)
        _on_road(tr, road)

    wall, cpu = _best(hilly, repeats)
    share = 100.0 * wall / DURATION
    rows.append(Row("car", "speed change on the hilly road, 33 s (incl. 3D lift)",
                    "wall time / real time", share, "%", target="< 1 %", ok=share < 1.0,
                    extra={"wall_s": wall, "cpu_s": cpu}))
    return rows
