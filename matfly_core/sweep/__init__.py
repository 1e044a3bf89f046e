"""Studies of many flights: a grid of configurations flown on Dask distributed.

    from matfly_core import sweep
    grid = sweep.Grid.parse("scenario=object_tracking,two_cars seed=0..9 vision=cascade,ground_truth")
    outcome = sweep.run_sweep(grid, "runs/study")        # resumable: a rerun flies only what is missing
    rows = sweep.read_results("runs/study")              # one dict per run
    sweep.write_report("runs/study")                     # runs/study/report/report.html and PNGs

Command line: ``python -m matfly_core sweep --grid "..." --out DIR`` and
``python -m matfly_core sweep-report DIR``. Modules: ``values`` (a key's values), ``grid``
(keys, runs), ``runid`` (a run's identity), ``worker`` (one flight as one task),
``study`` (the folder and its results), ``runner`` (Dask), ``plugins`` (a vision,
reference generator or controller of your own: ``vision=mine:MyVision``), ``binomial``
(confidence intervals of a success rate), ``report`` (plots and report.html), ``cli``.
"""
from ..common.binomial import binomial_interval, clopper_pearson_interval, wilson_interval
from .grid import Grid, Run, known_keys
from ..plugins import BlockSpec
from .runid import run_id
from .report import SUCCESS, Rate, format_rates, success_rates, write_report
from .runner import SweepOutcome, dask_client, run_sweep
from .study import read_results, read_study

__all__ = ["Grid", "Run", "known_keys", "BlockSpec", "run_id", "run_sweep", "SweepOutcome", "dask_client",
           "read_results", "read_study", "wilson_interval", "clopper_pearson_interval",
           "binomial_interval", "SUCCESS", "Rate", "success_rates", "format_rates", "write_report"]
