"""Sweeps on real Dask clusters: a LocalCluster of 2 worker processes, and a scheduler and
two workers started with the ``dask`` command line and reached with ``--scheduler``, one of
them killed (SIGKILL) in the middle of a flight.

References: every flight flown again in this process with a plain ``sim.fly(config)``
(fresh blocks, no cache, no Dask) gives the same figures as the sweep's row; the results
read back with the csv module; the scheduler's own record of which worker started which
flight; the process table (psutil) for processes that outlive a sweep.
"""
from __future__ import annotations

import csv
import json
import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import psutil
import pytest

from matfly_core.cli import main
from matfly_core.loop.sim import fly
from matfly_core.sweep import Grid, read_results, run_sweep
from matfly_core.sweep.report import write_report
from matfly_core.sweep.study import StudyFolder
from matfly_core.sweep.worker import START_TOPIC

ROOT = Path(__file__).resolve().parents[1]
FIGURES = ("ended_at_s", "tracked_fraction", "iou_ok_fraction", "max_tilt_deg")


def _alive_children() -> list:
    """This process's live descendants, but multiprocessing's resource tracker (one per
    process that spawned children, it ends with its parent)."""
    out = []
    for p in psutil.Process().children(recursive=True):
        try:
            if p.status() != psutil.STATUS_ZOMBIE and "resource_tracker" not in " ".join(p.cmdline()):
                out.append(p)
        except psutil.NoSuchProcess:
            pass
    return out


def _no_process_outlives(before: set[int], timeout: float = 20.0) -> None:
    deadline = time.monotonic() + timeout
    while True:
        left = [p for p in _alive_children() if p.pid not in before]
        if not left or time.monotonic() > deadline:
            break
        time.sleep(0.2)
    assert not left, f"processes outlived the sweep: {[(p.pid, p.name()) for p in left]}"


def _csv_rows(path: Path) -> list[dict]:
    with open(path, newline="") as fh:
        return list(csv.DictReader(fh))


def test_local_cluster_sweep_error_row_resume_and_report(tmp_path):
    before = {p.pid for p in _alive_children()}
    grid = Grid.parse("scenario=object_tracking,two_cars vision=cascade,ground_truth seed=0..1 duration=1.5")
    runs = grid.runs()
    ids = {r.run_id for r in runs}
    out = tmp_path / "study"
    # a run whose log folder cannot be written: its flight raises in the worker
    with StudyFolder(out, grid).writing(ids):
        pass
    blocked = runs[5]
    (out / "runs").mkdir()
    (out / "runs" / blocked.run_id).write_text("a file where the run's folder goes")

    o = run_sweep(grid, out, n_workers=2, keep_logs=True, dashboard_port=0, progress=False, flush_s=0.0)
    _no_process_outlives(before)
    assert (o.total, o.ran, o.errors, o.unfinished, o.workers) == (8, 8, 1, [], 2)
    rows = read_results(out)
    assert sorted(r["run_id"] for r in rows) == sorted(ids)               # every run exactly once
    by_id = {r["run_id"]: r for r in rows}
    err = by_id[blocked.run_id]
    assert err["status"] == "error" and "is a file" in err["message"]
    assert err["max_tilt_deg"] is None and err["attempts"] == 1
    assert len({r["worker"] for r in rows}) == 2                          # both worker processes flew
    for r in runs:
        if r is blocked:
            continue
        row = by_id[r.run_id]
        ref = fly(r.config).summary                                      # a plain flight, no cache, no Dask
        assert row["status"] == ref["status"] == "ok"
        assert all(row[k] == ref[k] for k in FIGURES), r.labels
        assert row["ended_on_followed_car"] is True
        logged = json.loads((out / "runs" / r.run_id / "summary.json").read_text())
        assert logged["max_tilt_deg"] == row["max_tilt_deg"] and (out / "runs" / r.run_id / "log.npz").is_file()
        assert {k: row[k] for k in r.labels} == r.labels

    # a crash after the first batch: only 3 rows made it; the rerun flies the other 5
    (out / "runs" / blocked.run_id).unlink()
    table = _csv_rows(out / "results.csv")
    kept = [t for t in table if t["run_id"] != blocked.run_id][:3]
    with open(out / "results.csv", "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(table[0]))
        w.writeheader()
        w.writerows(kept)
    o2 = run_sweep(grid, out, n_workers=2, dashboard_port=None, progress=False)
    _no_process_outlives(before)
    assert (o2.skipped, o2.ran, o2.errors) == (3, 5, 0)
    table2 = _csv_rows(out / "results.csv")
    assert sorted(t["run_id"] for t in table2) == sorted(ids)
    assert table2[:3] == kept                                                # untouched, not flown again
    assert {t["run_id"]: t["status"] for t in table2}[blocked.run_id] == "ok"
    o3 = run_sweep(grid, out, progress=False)                               # all done: no cluster at all
    assert (o3.skipped, o3.ran, o3.workers) == (8, 0, 0)

    # the report: every swept key, its images inside the page, the counts of the table
    page = write_report(out)
    html = page.read_text()
    swept = ["scenario", "vision", "seed"]
    for k in swept:
        assert (page.parent / f"success_by_{k}.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
        assert (page.parent / f"metrics_by_{k}.png").is_file()
    assert html.count("src='data:image/png;base64,") == 2 * len(swept) + 1
    assert "http://" not in html and "https://" not in html
    for sc in ("object_tracking", "two_cars"):
        for v in ("cascade", "ground_truth"):
            n = sum(t["scenario"] == sc and t["vision"] == v for t in table2)
            k = sum(t["scenario"] == sc and t["vision"] == v and t["status"] == "ok" for t in table2)
            assert f"<td>{sc}</td><td>{v}</td><td>{n}</td><td>0</td><td>{k}/{n}, " in html


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def test_cli_cluster_a_killed_worker_reruns_only_its_flight(tmp_path):
    import distributed
    dask = str(Path(sys.executable).with_name("dask"))
    sched_file = tmp_path / "scheduler.json"
    out = tmp_path / "study"
    grid_text = "vision=ground_truth seed=0..5 duration=10"
    procs: dict[str, subprocess.Popen] = {}

    def start(name: str, args: list[str]) -> None:
        log = open(tmp_path / f"{name}.log", "w")
        procs[name] = subprocess.Popen(args, stdout=log, stderr=subprocess.STDOUT, process_group=0,
                                       cwd=tmp_path)

    client = None
    family: list[int] = []
    try:
        start("scheduler", [dask, "scheduler", "--host", "127.0.0.1", "--port", "0", "--no-dashboard",
                            "--scheduler-file", str(sched_file)])
        deadline = time.monotonic() + 90
        while not sched_file.is_file() and time.monotonic() < deadline:
            time.sleep(0.1)
        address = json.loads(sched_file.read_text())["address"]
        for i in range(2):
            start(f"w{i}", [dask, "worker", address, "--name", f"w{i}", "--nworkers", "1", "--nthreads", "1",
                            "--no-dashboard", "--host", "127.0.0.1"])
        client = distributed.Client(address, timeout=60)
        client.wait_for_workers(2, timeout=90)
        family = [p.pid for p in psutil.Process(procs["w0"].pid).children(recursive=True)]
        victim = next(a for a, w in client.scheduler_info(n_workers=-1)["workers"].items() if w["name"] == "w0")
        start("sweep", [sys.executable, "-m", "matfly_core", "sweep", "--grid", grid_text, "--out", str(out),
                        "--scheduler", address, "--quiet"])
        # wait until a flight has started on the victim and is still running there, then kill it
        deadline = time.monotonic() + 120
        hit: list[str] = []
        while not hit and time.monotonic() < deadline and procs["sweep"].poll() is None:
            started = {m["run_id"] for _t, m in client.get_events(START_TOPIC) if m.get("worker") == victim}
            running = set(client.processing().get(victim, ()))
            hit = [rid for rid in started if f"matfly-flight-{rid}" in running]
            time.sleep(0.05)
        assert hit, "no flight ran on the victim"
        os.killpg(procs["w0"].pid, signal.SIGKILL)
        assert procs["sweep"].wait(timeout=240) == 0, (tmp_path / "sweep.log").read_text()[-2000:]
        events = [m for _t, m in client.get_events(START_TOPIC)]
    finally:
        if client is not None:
            client.close()
        for p in procs.values():
            if p.poll() is None:
                try:
                    os.killpg(p.pid, signal.SIGKILL)
                except ProcessLookupError:
                    pass
            p.wait(timeout=30)
    for pid in [p.pid for p in procs.values()] + family:
        assert not psutil.pid_exists(pid) or psutil.Process(pid).status() == psutil.STATUS_ZOMBIE, pid

    rows = read_results(out)
    grid_ids = {r.run_id for r in Grid.parse(grid_text).runs()}
    assert sorted(r["run_id"] for r in rows) == sorted(grid_ids)            # every run exactly once
    assert all(r["status"] == "ok" for r in rows)
    started_on_victim = {m["run_id"] for m in events if m["worker"] == victim}
    finished_on_victim = {r["run_id"] for r in rows if r["worker"] == victim}
    killed = started_on_victim - finished_on_victim
    assert set(hit) <= killed and len(killed) == 1
    # only the killed worker's flight was flown twice, and it ended on the other worker
    assert {r["run_id"] for r in rows if r["attempts"] > 1} == killed
    assert all(r["attempts"] == 2 and r["worker"] != victim for r in rows if r["run_id"] in killed)


@pytest.mark.parametrize("args, words", [
    (["--grid", "sonar=1"], ["unknown grid key 'sonar'", "allowed"]),
    (["--grid", "vision=sonar seed=0..2"], ["grid key 'vision'", "unknown vision mode 'sonar'"]),
    (["--grid", "seed=5..2"], ["empty range '5..2'"]),
    (["--grid", "seed=0", "--scheduler", "tcp://127.0.0.1:{port}", "--connect-timeout", "1"],
     ["cannot reach the Dask scheduler at tcp://127.0.0.1:"]),
    (["--grid", "seed=0", "--scheduler", "localhost"], ["'localhost' is not of the form tcp://HOST:PORT"]),
    (["--grid", "seed=0", "--spec", "study.toml"], ["one of them"]),
    (["--spec", "missing.toml"], ["study file 'missing.toml' does not exist"]),
])
def test_bad_input_exits_2_with_one_line_and_writes_nothing(tmp_path, capsys, monkeypatch, args, words):
    monkeypatch.chdir(tmp_path)
    port = _free_port()
    out = tmp_path / "out"
    rc = main(["sweep", *[a.format(port=port) for a in args], "--out", str(out), "--quiet"])
    lines = capsys.readouterr().err.strip().splitlines()
    assert rc == 2 and len(lines) == 1 and lines[0].startswith("error: "), lines
    for w in words:
        assert w in lines[0], (w, lines[0])
    assert not out.exists()


def test_a_folder_of_another_study_exits_2_untouched(tmp_path, capsys):
    grid = Grid.parse("seed=0..1 duration=1")
    with StudyFolder(tmp_path / "s", grid).writing({r.run_id for r in grid.runs()}):
        pass
    before = sorted((p.name, p.read_bytes()) for p in (tmp_path / "s").iterdir())
    r = subprocess.run([sys.executable, "-m", "matfly_core", "sweep", "--grid", "seed=0..2 duration=1",
                        "--out", str(tmp_path / "s")], capture_output=True, text=True, cwd=ROOT, timeout=120)
    assert r.returncode == 2 and r.stderr.count("\n") == 1 and r.stderr.startswith("error: "), r.stderr
    assert "holds another study (seed=0,1 duration=1), not this one (seed=0..2 duration=1)" in r.stderr
    assert sorted((p.name, p.read_bytes()) for p in (tmp_path / "s").iterdir()) == before
