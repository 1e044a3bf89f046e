"""Run a study on Dask distributed: one task per flight, results written by the client.

By default the flights run on an embedded ``distributed.LocalCluster``: one worker process
per core, one thread each (the loop is single-threaded Python; processes, not threads, run
flights side by side). With ``scheduler="tcp://HOST:PORT"`` they run on a cluster that is
already running (``dask scheduler`` / ``dask worker`` by hand, dask-jobqueue on Slurm, the
Dask Kubernetes operator: see the README); its workers need ``matfly_core`` installed.

Order of events: the grid is expanded and checked, its plug-in blocks imported, built and
checked on the client (:mod:`~matfly_core.plugins`); the output folder is checked (a
folder of another study is refused); the cluster is reached (an unreachable scheduler is
refused) and every worker imports the plug-ins' modules; only then is anything written.
Runs already in the results are skipped. Each flight is submitted with ``retries`` (a task
that fails for a reason outside the flight is run again) and its key is its run id, so a
flight is never run twice at once; a worker that dies mid-flight has its task rerun on
another worker by the scheduler. Finished rows are written in batches (every ``flush_s``
seconds and at the end, interruptions included). A progress bar counts finished flights;
the Dask dashboard's address is printed.
"""
from __future__ import annotations

import contextlib
import dataclasses
import logging
import os
import re
import time
import uuid
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Iterator

from .grid import Grid, check_resolvable
from ..plugins import import_errors
from .study import StudyFolder, check_study_folder
from .worker import START_TOPIC, FlightTask, run_flight, setup_process

__all__ = ["run_sweep", "SweepOutcome", "dask_client", "default_workers"]

_ADDRESS_RE = re.compile(r"^(tcp|tls|inproc|ucx|ws|wss)://[^\s/]+$")


def default_workers() -> int:
    """One worker per core this process may use."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # pragma: no cover - not Linux
        return os.cpu_count() or 1


@dataclass
class SweepOutcome:
    """What a sweep did: ``total`` runs in the grid, ``skipped`` (already in the results),
    ``ran`` (rows written now), ``errors`` (of those, status "error"), ``unfinished``
    ((run id, why) of flights that got no row: rerun to fly them), ``wall_s`` (the sweep,
    cluster start included), ``flights_wall_s`` (the new rows' ``wall_s`` summed),
    ``reruns`` (flight starts beyond the first: workers that died under a flight),
    ``workers``, ``dashboard``."""

    folder: Path
    total: int
    skipped: int = 0
    ran: int = 0
    errors: int = 0
    unfinished: list = field(default_factory=list)
    wall_s: float = 0.0
    flights_wall_s: float = 0.0
    reruns: int = 0
    workers: int = 0
    dashboard: str | None = None

    @property
    def complete(self) -> bool:
        return not self.unfinished


@contextlib.contextmanager
def dask_client(scheduler: str | None = None, n_workers: int | None = None, connect_timeout: float = 10.0,
                dashboard_port: int | None = 8787) -> Iterator[Any]:
    """A ``distributed.Client``: of a new ``LocalCluster`` (``n_workers`` processes, one
    thread each; default one per core) closed at the end, or of the running cluster at
    ``scheduler``. ``dashboard_port``: the local cluster's dashboard on 127.0.0.1 (0: any
    free port, None: none). ValueError when the scheduler cannot be reached."""
    import distributed
    cluster = None
    if scheduler is None:
        n = default_workers() if n_workers is None else n_workers
        if isinstance(n, bool) or not isinstance(n, int) or n < 1:
            raise ValueError(f"the number of workers must be an integer >= 1, got {n_workers!r}")
        dash = None if dashboard_port is None else f"127.0.0.1:{int(dashboard_port)}"
        import dask
        # without a dashboard the scheduler still serves its health routes over HTTP: on any
        # free port of 127.0.0.1, not on the dashboard's 8787
        quiet_http = {} if dash is not None else {"scheduler_kwargs": {"dashboard_address": "127.0.0.1:0"}}
        # the workers' sampling profiler walks the flight's stack every 10 ms: off (its
        # dashboard page stays empty; the task stream and the progress remain)
        with dask.config.set({"distributed.worker.profile.enabled": False}):
            cluster = distributed.LocalCluster(n_workers=n, threads_per_worker=1, processes=True,
                                               dashboard_address=dash, silence_logs=logging.ERROR, **quiet_http)
        client = distributed.Client(cluster)
    else:
        if n_workers is not None:
            raise ValueError("the number of workers is the cluster's own with a scheduler address; "
                             "drop --workers or --scheduler")
        if not isinstance(scheduler, str) or not _ADDRESS_RE.match(scheduler):
            raise ValueError(f"scheduler address {scheduler!r} is not of the form tcp://HOST:PORT")
        try:
            client = distributed.Client(scheduler, timeout=connect_timeout)
        except (OSError, TimeoutError) as exc:
            raise ValueError(f"cannot reach the Dask scheduler at {scheduler} within {connect_timeout:g} s "
                             f"({' '.join(str(exc).split())})") from None
    try:
        yield client
    finally:
        client.close()
        if cluster is not None:
            cluster.close()


def _warm_up(client: Any, plugins: list[tuple[str, str]] = ()) -> int:
    """Set up every connected worker (imports, malloc, OpenCV threads) and check that it
    imports the plug-in blocks ``[(kind, spec text), ...]``; their number. ValueError when
    a worker lacks matfly_core or a plug-in's module."""
    try:
        client.run(setup_process)
    except ModuleNotFoundError as exc:
        raise ValueError(f"the Dask workers cannot import {exc.name!r}: install matfly_core in the "
                         "workers' environment") from None
    if plugins:
        for address, errors in sorted(client.run(import_errors, list(plugins)).items()):
            if errors:
                raise ValueError(f"the Dask worker {address} cannot load a plug-in block: {errors[0]}")
    return len(client.scheduler_info(n_workers=-1).get("workers", {}))


def _attempts(client: Any, token: str) -> Counter:
    counts: Counter = Counter()
    try:
        events = client.get_events(START_TOPIC)
    except Exception:  # noqa: BLE001 - the counts are a report, not a result
        return counts
    for _t, msg in events:
        if isinstance(msg, dict) and msg.get("sweep") == token:
            counts[msg.get("run_id")] += 1
    return counts


#: the most combinations a grid may have unless raised (``--max-runs``): a 33 s flight takes
#: about 4 s of one core, so 5000 runs are about three hours on a two-core machine
DEFAULT_MAX_RUNS = 5000


def check_grid_size(grid: Grid, max_runs: int = DEFAULT_MAX_RUNS) -> int:
    """The grid's number of combinations; ValueError when it is over ``max_runs`` (checked
    before the runs are expanded)."""
    n = grid.combinations()
    if n > max_runs:
        raise ValueError(f"the grid has {n:,} combinations ({grid.describe()[:200]}), more than --max-runs "
                         f"{max_runs}; allowed: at most {max_runs} (raise --max-runs for a bigger study)")
    return n


def run_sweep(grid: Grid | str, out: str | Path, *, scheduler: str | None = None, n_workers: int | None = None,
              max_runs: int = DEFAULT_MAX_RUNS,
              keep_logs: bool = False, retries: int = 2, connect_timeout: float = 10.0,
              dashboard_port: int | None = 8787, progress: bool = True, flush_s: float = 2.0,
              log: Callable[[str], Any] = print, record: Any = ()) -> SweepOutcome:
    """Fly every run of ``grid`` (a :class:`Grid` or ``--grid`` text) that is not yet in
    the results of folder ``out``, on Dask; returns the :class:`SweepOutcome`.

    keep_logs: each run's ``log.npz`` and ``summary.json`` under ``out/runs/<run id>/``
    (written by the workers: on a cluster ``out`` must be on a file system they share, at
    the same path). record: recordings every run writes there too, beside its log
    (:data:`matfly_core.loop.recordings.FORMATS`, e.g. ``("rosbag",)``; a run whose configuration
    has ``record`` keeps its folder as well; the run id leaves recordings out). Bad input (grid, folder, scheduler) raises ValueError before anything
    is written."""
    t_start = time.perf_counter()
    if isinstance(grid, str):
        grid = Grid.parse(grid)
    if isinstance(retries, bool) or not isinstance(retries, int) or retries < 0:
        raise ValueError(f"retries must be an integer >= 0, got {retries!r}")
    check_grid_size(grid, max_runs)
    check_study_folder(out)
    from ..loop.recordings import check_formats
    record = check_formats(record)
    runs = grid.runs()
    if record:
        runs = [dataclasses.replace(r, config=r.config.with_(record=record)) for r in runs]
    check_resolvable(runs)
    ids = {r.run_id for r in runs}
    folder = StudyFolder(out, grid)
    done = {r["run_id"] for r in folder.existing_rows(ids)}
    todo = [r for r in runs if r.run_id not in done]
    outcome = SweepOutcome(Path(out), total=len(runs), skipped=len(runs) - len(todo))
    if not todo:
        with folder.writing(ids):
            pass
        log(f"sweep: all {len(runs)} runs are in {Path(out) / 'results.csv'}; nothing to fly")
        outcome.wall_s = time.perf_counter() - t_start
        return outcome
    # flights that share a scenario next to each other: each worker builds it once
    todo.sort(key=lambda r: (r.config.scenario, repr(sorted(r.config.scenario_params.items())),
                             r.config.seed, repr(r.config.duration)))
    import distributed
    with dask_client(scheduler, n_workers, connect_timeout, dashboard_port) as client:
        plugins = sorted({(k, t) for r in todo for k, t in r.blocks.items()})
        outcome.workers = _warm_up(client, plugins)
        outcome.dashboard = client.dashboard_link if (scheduler or dashboard_port is not None) else None
        log(f"sweep: {len(runs)} runs, {outcome.skipped} already in the results, {len(todo)} to fly on "
            f"{outcome.workers} worker(s)" + (f"; dashboard {outcome.dashboard}" if outcome.dashboard else ""))
        if outcome.workers == 0:
            log("sweep: no worker is connected yet; the flights start when workers join")
        token = uuid.uuid4().hex[:12]
        runs_dir = Path(out).resolve() / "runs"
        with folder.writing(ids) as writer:
            todo = [r for r in todo if r.run_id not in writer.ids]      # as read under the folder's lock
            outcome.skipped = len(runs) - len(todo)
            by_key: dict[str, Any] = {}
            futures = []
            for r in todo:
                keep = keep_logs or bool(r.config.record)
                task = FlightTask(r.run_id, r.config, str(runs_dir / r.run_id) if keep else None, token,
                                  blocks=r.blocks)
                fut = client.submit(run_flight, task, key=f"matfly-flight-{r.run_id}", retries=retries, pure=False)
                by_key[fut.key] = r
                futures.append(fut)
            pending: list[dict] = []
            last = time.monotonic()

            def flush() -> None:
                nonlocal pending, last
                if pending:
                    counts = _attempts(client, token)
                    for row in pending:
                        row["attempts"] = max(1, counts.get(row["run_id"], 1))
                        outcome.reruns += row["attempts"] - 1
                    writer.append(pending)
                    outcome.ran += len(pending)
                    outcome.errors += sum(row["status"] == "error" for row in pending)
                    outcome.flights_wall_s += sum(row["wall_s"] or 0.0 for row in pending)
                    pending = []
                last = time.monotonic()

            from tqdm.auto import tqdm
            bar = tqdm(total=len(futures), unit="flight", desc="sweep", disable=not progress)
            try:
                for fut in distributed.as_completed(futures):
                    r = by_key[fut.key]
                    try:
                        result = fut.result()
                    except Exception as exc:  # noqa: BLE001 - not flown (e.g. its workers kept dying)
                        outcome.unfinished.append((r.run_id, " ".join(f"{type(exc).__name__}: {exc}".split())))
                    else:
                        pending.append({"run_id": r.run_id, **r.labels, **result})
                    fut.release()
                    bar.update(1)
                    if time.monotonic() - last >= flush_s:
                        flush()
            finally:
                flush()
                bar.close()
    outcome.wall_s = time.perf_counter() - t_start
    log(f"sweep: {outcome.ran} flown in {outcome.wall_s:.1f} s (the flights' own wall times sum to "
        f"{outcome.flights_wall_s:.1f} s), {outcome.errors} error(s), {outcome.reruns} rerun(s) after a worker "
        f"died; results in {Path(out) / 'results.csv'}")
    if outcome.unfinished:
        log(f"sweep: {len(outcome.unfinished)} run(s) not flown ({outcome.unfinished[0][1]}); "
            "run the same sweep again to fly them")
    return outcome
