"""Did a flight hold the car? The tracking target, read from a study's rows, with its interval.

A flight *held* the car when it ended "ok" (flew its whole duration), had a box on at least
98 % of its frames (``tracked_fraction``) and kept the stand-off RMS within 2 m (after its
first 3 s; the 15 m stand-off's +-3 m band is what "followed" asks of 90 % of the flight, and
2 m RMS is what a clean camera gives every paint with the paper's CAMShift: 0.9-1.3 m).
:func:`held_rates` gives the share of held flights by groups of a study's keys, with the
binomial interval of :mod:`matfly_core.common.binomial`.

Command line: ``python -m matfly_core.sweep.holding FOLDER [FOLDER ...] [--by KEY,KEY]``
prints the table of one or more study folders (their rows pooled).
"""
from __future__ import annotations

import argparse
import math
import sys
from dataclasses import dataclass
from typing import Iterable, Sequence

__all__ = ["MIN_TRACKED", "MAX_STANDOFF_RMS_M", "held", "HeldRate", "held_rates", "format_held", "main"]

#: least share of frames with a box
MIN_TRACKED = 0.98
#: largest stand-off RMS [m]
MAX_STANDOFF_RMS_M = 2.0


def held(row: dict) -> bool:
    """True when the flight of a study's ``row`` held the car (see the module)."""
    tf, rms = row.get("tracked_fraction"), row.get("standoff_rms_m")
    return (row.get("status") == "ok" and tf is not None and rms is not None
            and not (isinstance(rms, float) and math.isnan(rms))
            and float(tf) >= MIN_TRACKED and float(rms) <= MAX_STANDOFF_RMS_M)


@dataclass(frozen=True)
class HeldRate:
    """k of n flights of a group held the car; ``lo``..``hi`` its interval at ``confidence``."""

    group: dict
    k: int
    n: int
    lo: float
    hi: float
    confidence: float


def held_rates(rows: Iterable[dict], by: Sequence[str] = (), confidence: float = 0.95,
               method: str = "wilson") -> list[HeldRate]:
    """The share of held flights per group of ``rows`` with equal labels of the keys ``by``
    (``by`` empty: one group of every row); flights that ended in "error" are left out."""
    from ..common.binomial import binomial_interval
    groups: dict[tuple, list[dict]] = {}
    for r in rows:
        if r.get("status") == "error":
            continue
        groups.setdefault(tuple(r.get(k) for k in by), []).append(r)
    out = []
    for key, members in groups.items():
        k, n = sum(held(r) for r in members), len(members)
        lo, hi = binomial_interval(k, n, confidence, method)
        out.append(HeldRate(dict(zip(by, key)), k, n, lo, hi, confidence))
    return out


def format_held(rates: list[HeldRate]) -> str:
    """A Markdown table of the rates."""
    if not rates:
        return "(no flights)"
    keys = list(rates[0].group)
    head = keys + ["held k/n", "rate", f"{rates[0].confidence:.0%} interval (Wilson)"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for r in rates:
        cells = [str(r.group[k]) for k in keys] + [f"{r.k}/{r.n}", f"{r.k / r.n:.2f}" if r.n else "-",
                                                   f"{r.lo:.2f}..{r.hi:.2f}"]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m matfly_core.sweep.holding",
                                description="Share of flights that held the car (ok, tracked >= 0.98, "
                                            "stand-off RMS <= 2 m), with its 95 % Wilson interval.")
    p.add_argument("folders", nargs="+", help="study folders (sweep --out)")
    p.add_argument("--by", default="", help="keys to group by, comma separated (default: all rows pooled)")
    args = p.parse_args(argv)
    from .study import read_results
    rows: list[dict] = []
    for f in args.folders:
        try:
            rows += read_results(f)
        except (OSError, ValueError) as exc:
            print(f"python -m matfly_core.sweep.holding: {f}: {exc}", file=sys.stderr)
            return 2
    by = [k for k in args.by.split(",") if k]
    print(format_held(held_rates(rows, by)))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
