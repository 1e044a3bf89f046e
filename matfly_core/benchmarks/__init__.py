"""Speed benchmarks: ``python -m matfly_core bench [SUITE ...]`` (``make bench``).

A suite is a module in this package with ``run(quick: bool) -> list[Row]``. The runner
prints one table and writes ``bench.json`` (atomically) in the output folder. Targets are
checked and reported here, never as timed unit tests.
"""
from __future__ import annotations

import argparse
import importlib
import os
import platform
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path

from ..common.io import atomic_write_text, check_output_dir, json_text, write_marker

#: suite name -> module, in run order
SUITES = {
    "render": "matfly_core.benchmarks.render_bench",
    "car": "matfly_core.benchmarks.car_bench",
    "drone": "matfly_core.benchmarks.drone_bench",
    "dataset": "matfly_core.benchmarks.dataset_bench",
    "train": "matfly_core.benchmarks.train_bench",
    "fly": "matfly_core.benchmarks.fly_bench",
    "env": "matfly_core.benchmarks.env_bench",
    "sweep": "matfly_core.benchmarks.sweep_bench",
    "cli": "matfly_core.benchmarks.cli_bench",
}


@dataclass
class Row:
    """One measured figure.

    value: our measurement; peer/peer_value: the named peer measured in the same run;
    ratio: how many times better we are than the peer (>1 = better);
    target: the figure to meet, as text (each suite's doc gives its reason: a peer's figure,
    the flight's real-time budget, the paper's number); ok: whether it is met (None when no
    target).
    """

    suite: str
    case: str
    metric: str
    value: float
    unit: str
    peer: str | None = None
    peer_value: float | None = None
    ratio: float | None = None
    target: str | None = None
    ok: bool | None = None
    extra: dict = field(default_factory=dict)


def _fmt(v) -> str:
    if v is None:
        return "-"
    if isinstance(v, bool):
        return "yes" if v else "NO"
    if isinstance(v, float):
        return f"{v:.4g}"
    return str(v)


def format_table(rows: list[Row]) -> str:
    head = ["suite", "case", "metric", "value", "unit", "peer", "peer value", "ratio", "target", "ok"]
    body = [[r.suite, r.case, r.metric, _fmt(r.value), r.unit, _fmt(r.peer), _fmt(r.peer_value),
             _fmt(r.ratio), _fmt(r.target), _fmt(r.ok)] for r in rows]
    widths = [max(len(h), *(len(b[i]) for b in body)) if body else len(h) for i, h in enumerate(head)]
    line = lambda cells: "  ".join(c.ljust(w) for c, w in zip(cells, widths))  # noqa: E731
    return "\n".join([line(head), line(["-" * w for w in widths])] + [line(b) for b in body])


def run_suites(names: list[str], quick: bool = False) -> list[Row]:
    rows: list[Row] = []
    for name in names:                     # every name checked before any suite runs
        if name not in SUITES:
            raise ValueError(f"unknown bench suite {name!r}; allowed: {', '.join(SUITES)}")
    for name in names:
        try:
            module = importlib.import_module(SUITES[name])
        except ModuleNotFoundError as exc:
            if exc.name == SUITES[name]:
                print(f"[bench] suite {name!r} is not written yet, skipped")
                continue
            raise
        t0 = time.perf_counter()
        rows.extend(module.run(quick=quick))
        print(f"[bench] {name}: {time.perf_counter() - t0:.1f} s")
    return rows


def _cmd(args: argparse.Namespace) -> int:
    names = args.suites or list(SUITES)
    check_output_dir(args.out, "bench", force=args.force, what="bench folder",
                     adopt=lambda p: (p / "bench.json").is_file(), force_option="--force to write beside them")
    rows = run_suites(names, quick=args.quick)
    print(format_table(rows))
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    write_marker(out, "bench")
    doc = {
        "machine": {"python": platform.python_version(), "cpu_count": os.cpu_count(),
                    "platform": platform.platform()},
        "when": time.strftime("%Y-%m-%dT%H:%M:%S%z"),
        "rows": [asdict(r) for r in rows],
    }
    atomic_write_text(out / "bench.json", json_text(doc, indent=2))
    print(f"[bench] written {out / 'bench.json'}")
    return 0
