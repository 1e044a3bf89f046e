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
from .runner import check_grid_size, run_sweep
from .study import StudyFolder, check_study_folder

__all__: list[str] = []          # the commands themselves: _sweep, _report (matfly_core.commands)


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
    check_grid_size(grid, args.max_runs)
    check_study_folder(args.out, inputs=(args.spec,))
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
        outcome = run_sweep(grid, args.out, scheduler=args.scheduler, n_workers=args.workers, max_runs=args.max_runs,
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
