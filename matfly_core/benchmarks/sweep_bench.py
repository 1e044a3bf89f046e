"""Sweep bench: flights on Dask distributed against a plain loop of the same flights.

``python -m matfly_core bench sweep [--quick]``. 16 flights (object_tracking, cascade vision,
seeds 0..15, 12 s of flight each, about 1 s of wall clock; quick: 8 flights of 4 s), each
way in fresh processes (cold block caches, the same set-up: imports, malloc, OpenCV
threads, done before any clock starts; a cluster's start is reported apart).

- **Overhead of Dask**, paired: a plain-loop process (``sweep.worker.run_flight`` on one
  task after another, the same code and block cache as a sweep's worker, without Dask) and
  a ``LocalCluster`` of 1 worker process fly the same flights in turn, flight by flight
  (which of the two goes first alternates). The loop's time is the flight's own, measured
  in its process; Dask's runs from the submit to the result in this process (scheduling,
  transfer and the worker's own threads included). Pairing each flight keeps the two sums
  under the same load: the machine may be shared, and two runs a minute apart on a busy
  machine differ by tens of %. Target: under 5 % (what a distributed engine may add to a
  flight of a few seconds before a second core pays it back twice over). Also per task (ms).
- **Speed-up**: the 16 flights on a LocalCluster of 1 worker, then of 2, three rounds
  interleaved, the fastest run of each counting (other jobs only ever slow a run down):
  T_1 / T_2, target at least 1.8x on a 2-core machine (the ideal is 2x: flights are
  independent); and how busy Dask kept the 2 workers (their tasks' own wall times over twice
  the run's): on a machine whose other jobs take a core, the speed-up falls while the
  workers stay busy. The 1-worker run also gives the scheduling gap (its wall time minus its
  tasks' own, per task), and the paired run the latency per task (submit to result, minus
  the flight's own time in the worker).
"""
from __future__ import annotations

import multiprocessing as mp
import os
import time
from concurrent.futures import ProcessPoolExecutor

from . import Row


def _tasks(n: int, duration: float) -> list:
    from ..loop.sim import FlightConfig
    from ..sweep.runid import run_id
    from ..sweep.worker import FlightTask
    cfgs = [FlightConfig(vision="cascade", duration=duration, seed=i) for i in range(n)]
    return [FlightTask(run_id(c), c) for c in cfgs]


def _timed_flight(task) -> tuple[float, dict]:
    """In the plain-loop process: one flight, timed there."""
    from ..sweep.worker import run_flight, setup_process
    setup_process()
    t0 = time.perf_counter()
    row = run_flight(task)
    return time.perf_counter() - t0, row


def _set_up() -> bool:
    from ..sweep.worker import setup_process
    setup_process()
    return True


def _paired(tasks: list) -> tuple[float, float, list[dict], list[dict], float]:
    """(loop s, Dask s, loop rows, Dask rows, cluster start s), flight by flight."""
    from ..sweep.runner import dask_client
    from ..sweep.worker import run_flight, setup_process
    loop_s = dask_s = 0.0
    loop_rows, dask_rows = [], []
    with ProcessPoolExecutor(1, mp_context=mp.get_context("spawn")) as pool:
        pool.submit(_set_up).result()
        t_start = time.perf_counter()
        with dask_client(None, 1, dashboard_port=None) as client:
            client.run(setup_process)
            startup = time.perf_counter() - t_start
            for i, task in enumerate(tasks):
                for way in ((0, 1) if i % 2 == 0 else (1, 0)):
                    if way == 0:
                        dt, row = pool.submit(_timed_flight, task).result()
                        loop_s += dt
                        loop_rows.append(row)
                    else:
                        t0 = time.perf_counter()
                        row = client.submit(run_flight, task, key=f"bench-paired-{i}", pure=False).result()
                        dask_s += time.perf_counter() - t0
                        dask_rows.append(row)
    return loop_s, dask_s, loop_rows, dask_rows, startup


def _cluster(tasks: list, n_workers: int) -> tuple[float, list[dict], float]:
    """(wall s from the first submit to the last result, rows, cluster start s)."""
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
        return time.perf_counter() - t0, rows, startup


def run(quick: bool = False) -> list[Row]:
    n, duration, rounds = (8, 4.0, 1) if quick else (16, 12.0, 3)
    tasks = _tasks(n, duration)
    case = f"{n}_flights_cascade_{duration:g}s"
    load0 = os.getloadavg()[0]
    loop_s, dask_s, loop_rows, dask_rows, start_p = _paired(tasks)
    ones, twos = [], []
    for _ in range(rounds):
        ones.append(_cluster(tasks, 1))
        twos.append(_cluster(tasks, 2))
    t1, rows1, start1 = min(ones, key=lambda r: r[0])
    t2, rows2, start2 = min(twos, key=lambda r: r[0])
    statuses = sorted({r["status"] for r in loop_rows + dask_rows + rows1 + rows2})
    same = all(a["max_tilt_deg"] == b["max_tilt_deg"] == c["max_tilt_deg"] == d["max_tilt_deg"]
               for a, b, c, d in zip(loop_rows, dask_rows, rows1, rows2))
    overhead = (dask_s - loop_s) / loop_s
    in_worker = sum(r["wall_s"] for r in dask_rows)
    gap1 = (t1 - sum(r["wall_s"] for r in rows1)) / n
    speedup = t1 / t2
    busy2 = sum(r["wall_s"] for r in rows2) / (2 * t2)
    common = {"flights": n, "flight_s": duration, "statuses": statuses, "same_results": same,
              "load_average_1min": [load0, os.getloadavg()[0]]}
    return [
        Row("sweep", case, "plain loop, paired", loop_s, "s", extra={**common, "per_flight_s": loop_s / n}),
        Row("sweep", case, "1 worker, paired", dask_s, "s", "plain loop", loop_s, loop_s / dask_s,
            extra={"cluster_start_s": start_p}),
        Row("sweep", case, "Dask overhead vs plain loop", 100 * overhead, "%", target="< 5 %", ok=overhead < 0.05,
            extra={"per_task_ms": 1000 * (dask_s - loop_s) / n,
                   "flights_in_worker_s": in_worker,
                   "latency_ms_per_task": 1000 * (dask_s - in_worker) / n}),
        Row("sweep", case, "1 worker wall", t1, "s",
            extra={"cluster_start_s": start1, "runs_s": [r[0] for r in ones],
                   "scheduling_gap_ms_per_task": 1000 * gap1}),
        Row("sweep", case, "2 workers wall", t2, "s", "1 worker", t1, speedup, ">= 1.8x speed-up (ideal 2x)",
            speedup >= 1.8, extra={"cluster_start_s": start2, "runs_s": [r[0] for r in twos]}),
        Row("sweep", case, "2 workers busy", 100 * busy2, "%",
            extra={"note": "the tasks' own wall times over 2 x the run's: how much of the time Dask kept both "
                           "workers flying (the speed-up is that times 2 only when both cores are free)"}),
    ]
