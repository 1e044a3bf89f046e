"""``python -m matfly_core sweep`` and ``sweep-report``.

    python -m matfly_core sweep --grid "scenario=object_tracking,two_cars seed=0..9 \\
        vision=cascade,ground_truth gains=default,paper duration=33" --out runs/study
    python -m matfly_core sweep --spec study.toml --out runs/study --scheduler tcp://10.0.0.5:8786
    python -m matfly_core sweep --grid "vision=ground_truth,mine:FlakyLink,mine:FlakyLink(every=2)" --out runs/mine
    python -m matfly_core sweep --grid "seed=0..3 duration=10" --record rosbag --out runs/bags   # a bag a run
    python -m matfly_core sweep-report runs/study

Bad input - a grid key or value, a block of your own that does not import or lacks a method
of its interface, an output folder of another study, a scheduler that cannot be reached -
exits 2 with one line ``error: ...`` and writes nothing. A sweep whose flights did not all
finish exits 1 (run it again to fly the rest).
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

from .grid import Grid, check_resolvable
from .report import write_report
from .runner import run_sweep
from .study import StudyFolder

__all__ = ["register_cli"]


def _grid(args: argparse.Namespace) -> Grid:
    if (args.grid is None) == (args.spec is None):
        raise ValueError("give the study as --grid \"key=values ...\" or as --spec FILE.toml (one of them)")
    return Grid.parse(args.grid) if args.grid is not None else Grid.from_toml(args.spec)


def _sweep(args: argparse.Namespace) -> int:
    grid = _grid(args)
    if args.workers is not None and args.workers < 1:
        raise ValueError(f"--workers must be >= 1, got {args.workers}")
    if args.connect_timeout <= 0:
        raise ValueError(f"--connect-timeout must be > 0 s, got {args.connect_timeout:g}")
    if args.dry_run:
        runs = grid.runs()
        check_resolvable(runs)
        ids = {r.run_id for r in runs}
        done = {r["run_id"] for r in StudyFolder(args.out, grid).existing_rows(ids)}
        print(f"{len(runs)} runs ({grid.combinations()} combinations) of {grid.describe()}; "
              f"{len(done & ids)} already in {Path(args.out) / 'results.csv'}")
        for r in runs[:10]:
            print(f"  {r.run_id}  " + " ".join(f"{k}={v}" for k, v in r.labels.items() if v is not None))
        if len(runs) > 10:
            print(f"  ... and {len(runs) - 10} more")
        return 0
    try:
        outcome = run_sweep(grid, args.out, scheduler=args.scheduler, n_workers=args.workers,
                            keep_logs=args.keep_logs, retries=args.retries, connect_timeout=args.connect_timeout,
                            dashboard_port=None if args.no_dashboard else args.dashboard_port,
                            progress=not args.quiet, record=args.record or ())
    except KeyboardInterrupt:
        print(f"interrupted: the finished flights are in {Path(args.out) / 'results.csv'}; "
              "run the same command again to fly the rest", file=sys.stderr)
        return 130
    return 0 if outcome.complete else 1


def _report(args: argparse.Namespace) -> int:
    path = write_report(args.folder, confidence=args.confidence, method=args.interval)
    print(f"wrote {path} and the plots beside it")
    return 0


def register_cli(sub) -> None:
    """Add the ``sweep`` and ``sweep-report`` sub-commands."""
    p = sub.add_parser("sweep", help="fly a grid of configurations on Dask (resumable): results.csv/.parquet",
                       description="Fly every configuration of a grid on Dask distributed; a rerun flies only "
                                   "the runs missing from the results.")
    p.add_argument("--grid", default=None,
                   help="the study: \"key=v1,v2 key2=a..b ...\" (keys: FlightConfig fields and scenario "
                        "parameters; gains = reference_gains; vision, reference, controller also take a block of "
                        "your own as module:Class or module:Class(key=value,...))")
    p.add_argument("--spec", default=None, help="the study as a TOML file with a [grid] table")
    p.add_argument("--out", required=True, help="the study's folder (study.json, results.csv, results.parquet)")
    p.add_argument("--scheduler", default=None, help="tcp://HOST:PORT of a running Dask scheduler "
                                                     "(default: a local cluster, one worker per core)")
    p.add_argument("--workers", type=int, default=None, help="workers of the local cluster (default: one per core)")
    p.add_argument("--keep-logs", action="store_true", help="keep each run's log.npz and summary.json in "
                                                            "OUT/runs/<run id>/ (on a cluster: a shared file system)")
    p.add_argument("--record", default=None, metavar="FORMAT,...",
                   help="recordings each run keeps in out/runs/<run id>/ beside its log: rerun, rosbag "
                        "(e.g. --record rosbag)")
    p.add_argument("--retries", type=int, default=2,
                   help="reruns of a task that fails outside its flight (default 2)")
    p.add_argument("--connect-timeout", type=float, default=10.0, help="seconds to reach --scheduler (10)")
    p.add_argument("--dashboard-port", type=int, default=8787,
                   help="the local cluster's dashboard port on 127.0.0.1 (8787; 0: any free port)")
    p.add_argument("--no-dashboard", action="store_true", help="no dashboard for the local cluster")
    p.add_argument("--dry-run", action="store_true", help="list the runs and how many are done; fly nothing")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.set_defaults(func=_sweep)

    r = sub.add_parser("sweep-report", help="a study's plots and self-contained report.html",
                       description="Box plots of each figure and success rates with binomial confidence "
                                   "intervals against each swept key: DIR/report/.")
    r.add_argument("folder", help="the study's folder (the sweep's --out)")
    r.add_argument("--interval", default="wilson", help="wilson (default) | clopper-pearson")
    r.add_argument("--confidence", type=float, default=0.95, help="confidence of the intervals (0.95)")
    r.set_defaults(func=_report)
