"""Sweep bench: flights on Dask distributed against a plain loop of the same flights.

``python -m matfly_core bench sweep [--quick]``. 16 flights (object_tracking, cascade vision,
seeds 0..15, 12 s of flight each, about 1 s of wall clock; quick: 8 flights of 4 s) run three
ways, each with cold block caches:

- a plain loop in this process: ``sweep.worker.run_flight`` on each task, one after another
  (the same code and block cache as a sweep's workers, without Dask);
- a ``LocalCluster`` of 1 worker process (one thread), then of 2.

The clusters are started and their workers set up (imports, malloc, OpenCV threads) before
the clock starts (the start is reported apart); the clock runs from the first submit to the
last result. Rows:

- plain loop: wall time (s).
- 1 worker: wall time; the overhead of Dask is (T_1 - T_loop) / T_loop, target under 5 %
  (what a distributed engine may add to a flight of a few seconds before a second core pays
  it back twice over); also per task in ms, and the scheduling gap (T_1 minus the tasks' own
  wall times, per task).
- 2 workers: wall time, the speed-up T_1 / T_2; target at least 1.8x on a 2-core machine
  (the ideal is 2x: flights are independent).
"""
from __future__ import annotations

import time

from . import Row


def _tasks(n: int, duration: float) -> list:
    from ..sim import FlightConfig
    from ..sweep.runid import run_id
    from ..sweep.worker import FlightTask
    cfgs = [FlightConfig(vision="cascade", duration=duration, seed=i) for i in range(n)]
    return [FlightTask(run_id(c), c) for c in cfgs]


def _loop(tasks: list) -> tuple[float, list[dict]]:
    from ..sweep import worker
    worker.setup_process()
    worker._CACHE = worker.BlockCache()           # cold, as a new worker's
    t0 = time.perf_counter()
    rows = [worker.run_flight(t) for t in tasks]
    return time.perf_counter() - t0, rows


def _dask(tasks: list, n_workers: int) -> tuple[float, list[dict], float]:
    from ..sweep.runner import dask_client
    from ..sweep.worker import run_flight, setup_process
    t_start = time.perf_counter()
    with dask_client(None, n_workers, dashboard_port=None) as client:
        client.run(setup_process)
        startup = time.perf_counter() - t_start
        t0 = time.perf_counter()
        futs = [client.submit(run_flight, t, key=f"bench-sweep-{n_workers}-{i}", pure=False)
                for i, t in enumerate(tasks)]
        rows = client.gather(futs)
        wall = time.perf_counter() - t0
    return wall, rows, startup


def run(quick: bool = False) -> list[Row]:
    n, duration = (8, 4.0) if quick else (16, 12.0)
    tasks = _tasks(n, duration)
    case = f"{n}_flights_cascade_{duration:g}s"
    t_loop, rows_loop = _loop(tasks)
    t1, rows1, start1 = _dask(tasks, 1)
    t2, rows2, start2 = _dask(tasks, 2)
    statuses = sorted({r["status"] for r in rows_loop + rows1 + rows2})
    same = all(a["max_tilt_deg"] == b["max_tilt_deg"] == c["max_tilt_deg"]
               for a, b, c in zip(rows_loop, rows1, rows2))
    overhead = (t1 - t_loop) / t_loop
    gap1 = (t1 - sum(r["wall_s"] for r in rows1)) / n
    speedup = t1 / t2
    common = {"flights": n, "flight_s": duration, "statuses": statuses, "same_results": same}
    return [
        Row("sweep", case, "plain loop wall", t_loop, "s",
            extra={**common, "per_flight_s": t_loop / n}),
        Row("sweep", case, "1 worker wall", t1, "s", "plain loop", t_loop, t_loop / t1,
            extra={"cluster_start_s": start1, "scheduling_gap_ms_per_task": 1000 * gap1}),
        Row("sweep", case, "Dask overhead vs plain loop", 100 * overhead, "%", target="< 5 %", ok=overhead < 0.05,
            extra={"per_task_ms": 1000 * (t1 - t_loop) / n}),
        Row("sweep", case, "2 workers wall", t2, "s", "1 worker", t1, speedup, ">= 1.8x speed-up (ideal 2x)",
            speedup >= 1.8, extra={"cluster_start_s": start2, "speedup": speedup}),
    ]
