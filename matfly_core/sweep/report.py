"""A study read, not grepped: success rates with confidence intervals and box plots.

:func:`write_report` writes ``DIR/report/`` (replaced whole): for every swept key (a key with
more than one value) ``success_by_<key>.png`` (the success rates of each value, with their
binomial confidence intervals) and ``metrics_by_<key>.png`` (a box plot of each figure of
:data:`REPORT_METRICS` for each value), ``configurations.png`` (each configuration - a
combination of the swept keys but the replicate keys such as ``seed`` - with its rates and
intervals), and ``report.html``, self-contained (the PNGs inside it as data URIs, no
network). ``python -m matfly_core sweep-report DIR``.

A flight is a success by :data:`SUCCESS`: "completed" (it flew its whole duration: status
"ok", neither "lost_target" nor "unstable"), "on_car" (completed, and at the end the box it
followed was on the car it had to follow) and "followed" (on_car, and the drone held its
stand-off: within 15 +- 3 m for 90 % of the flight after its first 3 s). Flights with status "error" (the software
failed, not the configuration) are counted apart and left out of the rates.
"""
from __future__ import annotations

import base64
import html
import io
import json
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Iterable

from ..common.io import atomic_write_text, check_output_dir, staged_dir
from ..common.binomial import binomial_interval
from .study import read_results, read_study

__all__ = ["SUCCESS", "FOLLOWED_SHARE", "REPORT_METRICS", "REPLICATE_KEYS", "Rate", "success_rates", "format_rates",
           "plot_success", "plot_metric", "plot_configurations", "write_report", "swept_keys"]

#: share of the flight after its first 3 s that the stand-off must stay within 15 +- 3 m for
#: "followed": chapter 09's band, with room for the brief excursions of a re-detection
FOLLOWED_SHARE = 0.9


def _completed(r: dict) -> bool:
    return r["status"] == "ok"


def _on_car(r: dict) -> bool:
    return _completed(r) and bool(r.get("ended_on_followed_car"))


def _followed(r: dict) -> bool:
    share = r.get("standoff_within_3m_fraction")
    return _on_car(r) and share is not None and share >= FOLLOWED_SHARE


#: success criteria: name -> (what it means, test of a row); each implies the one before
SUCCESS: dict[str, tuple[str, Callable[[dict], bool]]] = {
    "completed": ("flew its whole duration (status ok: the target never lost for over 2 s, never unstable)",
                  _completed),
    "on_car": ("completed, and at the end the followed box was on the car to follow", _on_car),
    "followed": (f"on_car, and the stand-off within 15 +- 3 m for at least {FOLLOWED_SHARE:.0%} of the flight "
                 "after its first 3 s (a drone trailing far behind a box it still sees has not followed)",
                 _followed),
}
#: the figures shown as box plots: column -> axis label
REPORT_METRICS = {
    "ended_at_s": "flight ended at (s)",
    "tracked_fraction": "frames with a box (-)",
    "iou_ok_fraction": "frames with IoU >= 0.3 (-)",
    "standoff_rms_m": "stand-off RMS error (m)",
    "max_tilt_deg": "max tilt (deg)",
    "wall_s": "wall time on the worker (s)",
}
#: keys whose values are repeats of one configuration, not configurations
REPLICATE_KEYS = ("seed",)
NA = "n/a"


@dataclass(frozen=True)
class Rate:
    """The success rate of a group of flights: ``group`` (key -> label), ``k`` successes in
    ``n`` flights (status "error" left out, counted in ``errors``), ``rate`` = k / n (None
    for n = 0), the interval ``lo``..``hi`` at ``confidence`` by ``method``."""

    group: dict
    criterion: str
    k: int
    n: int
    errors: int
    rate: float | None
    lo: float
    hi: float
    confidence: float
    method: str


def _label_text(v: Any) -> str:
    if v is None:
        return NA
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return f"{v:g}"
    return str(v)


def swept_keys(grid: dict[str, list]) -> list[str]:
    """The keys of a study's grid (``study.json``'s) with more than one value."""
    return [k for k, v in grid.items() if len(v) > 1]


def _groups(rows: list[dict], by: list[str], order: dict[str, list] | None = None) -> list[tuple[dict, list[dict]]]:
    """Rows grouped by the labels of keys ``by``, in the grid's order of values."""
    groups: dict[tuple, list[dict]] = {}
    for r in rows:
        groups.setdefault(tuple(json.dumps(r.get(k)) for k in by), []).append(r)

    def rank(key: tuple) -> tuple:
        out = []
        for k, tag in zip(by, key):
            vals = [json.dumps(v) for v in (order or {}).get(k, [])]
            out.append((vals.index(tag) if tag in vals else len(vals), tag))
        return tuple(out)
    return [(dict(zip(by, (json.loads(t) for t in key))), groups[key]) for key in sorted(groups, key=rank)]


def success_rates(rows: list[dict], by: str | Iterable[str], criterion: str = "completed",
                  confidence: float = 0.95, method: str = "wilson",
                  order: dict[str, list] | None = None) -> list[Rate]:
    """The success rate by ``criterion`` (a name of :data:`SUCCESS`) of each group of
    ``rows`` with the same labels of the keys ``by``, with its confidence interval."""
    if criterion not in SUCCESS:
        raise ValueError(f"unknown success criterion {criterion!r}; allowed: {', '.join(SUCCESS)}")
    by = [by] if isinstance(by, str) else list(by)
    test = SUCCESS[criterion][1]
    out = []
    for group, members in _groups(rows, by, order):
        flown = [r for r in members if r["status"] != "error"]
        k, n = sum(bool(test(r)) for r in flown), len(flown)
        lo, hi = binomial_interval(k, n, confidence, method)
        out.append(Rate(group, criterion, k, n, len(members) - n, k / n if n else None, lo, hi, confidence, method))
    return out


def format_rates(rates: list[Rate]) -> str:
    """A text table of rates (one line per group)."""
    if not rates:
        return "(no flights)"
    keys = list(rates[0].group)
    head = keys + ["k/n", "rate", f"{rates[0].confidence:.0%} interval ({rates[0].method})", "errors"]
    body = [[_label_text(r.group[k]) for k in keys]
            + [f"{r.k}/{r.n}", "-" if r.rate is None else f"{r.rate:.2f}", f"{r.lo:.2f} .. {r.hi:.2f}", str(r.errors)]
            for r in rates]
    widths = [max(len(h), *(len(b[i]) for b in body)) for i, h in enumerate(head)]
    line = lambda cells: "  ".join(c.ljust(w) for c, w in zip(cells, widths))  # noqa: E731
    return "\n".join([line(head), line(["-" * w for w in widths])] + [line(b) for b in body])


# ----------------------------------------------------------------------------- plots
def _figure(w: float, h: float) -> Any:
    from matplotlib.figure import Figure
    return Figure(figsize=(w, h), dpi=100)


def plot_success(ax: Any, rows: list[dict], key: str, confidence: float = 0.95, method: str = "wilson",
                 order: dict[str, list] | None = None) -> None:
    """The success rates (every criterion of :data:`SUCCESS`) of each value of ``key``,
    with their confidence intervals as error bars, on the matplotlib axes ``ax``."""
    crit = list(SUCCESS)
    width = 0.8 / len(crit)
    labels: list[str] = []
    for j, c in enumerate(crit):
        rates = success_rates(rows, key, c, confidence, method, order)
        labels = [_label_text(r.group[key]) for r in rates]
        x = [i - 0.4 + width * (j + 0.5) for i in range(len(rates))]
        y = [r.rate if r.rate is not None else math.nan for r in rates]
        err = [[(r.rate - r.lo) if r.rate is not None else 0 for r in rates],
               [(r.hi - r.rate) if r.rate is not None else 0 for r in rates]]
        ax.bar(x, y, width * 0.9, label=c, alpha=0.75)
        ax.errorbar(x, y, yerr=err, fmt="none", ecolor="k", capsize=3, lw=1)
        for xi, r in zip(x, rates):
            ax.text(xi, 1.02, f"{r.k}/{r.n}", ha="center", va="bottom", fontsize=7)
    ax.set_xticks(range(len(labels)), labels, rotation=20 if max(map(len, labels or [""])) > 10 else 0)
    ax.set_ylim(0, 1.12)
    ax.set_ylabel("success rate")
    ax.set_xlabel(key)
    ax.set_title(f"success by {key} ({confidence:.0%} {method} intervals)", fontsize=10)
    ax.legend(fontsize=7, loc="lower right")


def plot_metric(ax: Any, rows: list[dict], metric: str, key: str, order: dict[str, list] | None = None) -> None:
    """A box plot of ``metric`` for each value of ``key`` (each flight a dot over it)."""
    groups = _groups([r for r in rows if r.get(metric) is not None], [key], order)
    data = [[float(r[metric]) for r in members] for _g, members in groups]
    labels = [_label_text(g[key]) for g, _m in groups]
    if data:
        ax.boxplot(data, tick_labels=labels, showfliers=False)
        for i, d in enumerate(data, start=1):
            jitter = [i + 0.08 * ((j * 0.618) % 1 - 0.5) for j in range(len(d))]
            ax.plot(jitter, d, ".", ms=3, color="tab:blue", alpha=0.6)
    else:
        ax.text(0.5, 0.5, "no values", ha="center", va="center", transform=ax.transAxes)
    ax.set_title(REPORT_METRICS.get(metric, metric), fontsize=9)
    ax.set_xlabel(key, fontsize=8)
    ax.tick_params(labelsize=7)


def plot_configurations(ax: Any, rates_by_criterion: dict[str, list[Rate]]) -> None:
    """Each configuration's success rates and intervals, one row per configuration."""
    names = list(rates_by_criterion)
    first = rates_by_criterion[names[0]]
    ylabels = [(" ".join(_label_text(v) for v in r.group.values()) or "all") + f" ({r.n})" for r in first]
    for j, c in enumerate(names):
        rates = rates_by_criterion[c]
        y = [i + (j - (len(names) - 1) / 2) * 0.25 for i in range(len(rates))]
        x = [r.rate if r.rate is not None else math.nan for r in rates]
        err = [[(r.rate - r.lo) if r.rate is not None else 0 for r in rates],
               [(r.hi - r.rate) if r.rate is not None else 0 for r in rates]]
        ax.errorbar(x, y, xerr=err, fmt="o", ms=4, capsize=2, lw=1, label=c)
    ax.set_yticks(range(len(ylabels)), ylabels, fontsize=7)
    ax.invert_yaxis()
    ax.set_xlim(-0.02, 1.02)
    ax.set_xlabel("success rate")
    ax.grid(axis="x", alpha=0.3)
    ax.legend(fontsize=7, loc="lower left")


def _png(fig: Any, path: Path) -> bytes:
    buf = io.BytesIO()
    fig.savefig(buf, format="png")
    data = buf.getvalue()
    path.write_bytes(data)
    return data


# ----------------------------------------------------------------------------- report
def _table(head: list[str], body: list[list[str]]) -> str:
    th = "".join(f"<th>{html.escape(h)}</th>" for h in head)
    trs = "".join("<tr>" + "".join(f"<td>{html.escape(c)}</td>" for c in row) + "</tr>" for row in body)
    return f"<table><thead><tr>{th}</tr></thead><tbody>{trs}</tbody></table>"


def _is_report(folder: Path) -> bool:
    """A report written before report folders got their marker."""
    return (folder / "report.html").is_file()


def write_report(folder: str | Path, confidence: float = 0.95, method: str = "wilson") -> Path:
    """Write ``folder/report/`` (PNG plots and the self-contained ``report.html``) from the
    study's results; returns the path of ``report.html``. ValueError when ``folder`` is not
    a sweep folder or holds no results yet."""
    import matplotlib
    matplotlib.use("Agg", force=False)
    folder = Path(folder)
    check_output_dir(folder / "report", "sweep-report", what="report folder", adopt=_is_report,
                     force_option=None)
    doc = read_study(folder)
    rows = read_results(folder)
    if not rows:
        raise ValueError(f"{str(folder)!r} holds no results yet (run the sweep first)")
    binomial_interval(0, 1, confidence, method)              # bad confidence / method: fail first
    grid = doc["grid"]
    swept = swept_keys(grid)
    config_keys = [k for k in swept if k not in REPLICATE_KEYS]
    images: list[tuple[str, str, bytes]] = []
    with staged_dir(folder / "report", "sweep-report", adopt=_is_report) as tmp:
        for key in swept:
            fig = _figure(max(5.0, 1.2 * len(grid[key]) + 2), 3.6)
            plot_success(fig.add_subplot(1, 1, 1), rows, key, confidence, method, grid)
            fig.tight_layout()
            images.append((f"success by {key}", f"success_by_{key}.png", _png(fig, tmp / f"success_by_{key}.png")))
            fig = _figure(12, 6.5)
            for i, m in enumerate(REPORT_METRICS, start=1):
                plot_metric(fig.add_subplot(2, 3, i), rows, m, key, grid)
            fig.suptitle(f"each figure by {key}", fontsize=11)
            fig.tight_layout()
            images.append((f"figures by {key}", f"metrics_by_{key}.png", _png(fig, tmp / f"metrics_by_{key}.png")))
        by_crit = {c: success_rates(rows, config_keys, c, confidence, method, grid) for c in SUCCESS}
        n_conf = len(by_crit["completed"])
        fig = _figure(8, max(2.5, 0.32 * n_conf + 1.2))
        plot_configurations(fig.add_subplot(1, 1, 1), by_crit)
        fig.suptitle("each configuration" + (f" (over {', '.join(k for k in swept if k in REPLICATE_KEYS)})"
                                             if any(k in REPLICATE_KEYS for k in swept) else ""), fontsize=10)
        fig.tight_layout()
        images.append(("each configuration", "configurations.png", _png(fig, tmp / "configurations.png")))
        page = _html(folder, doc, rows, config_keys, by_crit, images, confidence, method)
        atomic_write_text(tmp / "report.html", page)
    return folder / "report" / "report.html"


def _html(folder: Path, doc: dict, rows: list[dict], config_keys: list[str], by_crit: dict[str, list[Rate]],
          images: list[tuple[str, str, bytes]], confidence: float, method: str) -> str:
    from .grid import compress_labels
    grid = doc["grid"]
    statuses: dict[str, int] = {}
    for r in rows:
        statuses[r["status"]] = statuses.get(r["status"], 0) + 1
    grid_rows = [[k, compress_labels(list(v))] for k, v in grid.items()]
    head = config_keys + ["flights", "errors"] + [f"{c}: k/n, rate, {confidence:.0%} interval" for c in SUCCESS]
    body = []
    for i, r0 in enumerate(by_crit["completed"]):
        cells = [_label_text(r0.group[k]) for k in config_keys] + [str(r0.n), str(r0.errors)]
        for c in SUCCESS:
            r = by_crit[c][i]
            cells.append(f"{r.k}/{r.n}, " + ("-" if r.rate is None else f"{r.rate:.2f}") + f", {r.lo:.2f}..{r.hi:.2f}")
        body.append(cells)
    errors = [r for r in rows if r["status"] == "error"][:20]
    crit = "".join(f"<li><b>{html.escape(c)}</b>: {html.escape(d)}</li>" for c, (d, _t) in SUCCESS.items())
    figs = "".join(f"<h3>{html.escape(t)}</h3><img alt='{html.escape(t)}' src='data:image/png;base64,"
                   f"{base64.b64encode(data).decode('ascii')}'>" for t, _name, data in images)
    lo1, hi1 = binomial_interval(1, 1, confidence, method)
    note = (f"Each interval is the {confidence:.0%} {method} confidence interval of the success rate, "
            "reading each flight of a configuration as an independent trial with the same unknown chance "
            f"of success. One flight says little: a success gives [{lo1:.2f}, {hi1:.2f}]. Two configurations "
            "differ clearly when their intervals do not overlap; overlapping intervals ask for more flights.")
    err_html = ("<h2>Errors</h2>" + _table(["run_id", "message"], [[r["run_id"], r["message"] or ""] for r in errors])
                if errors else "")
    style = ("body{font-family:sans-serif;max-width:1250px;margin:1em auto;padding:0 1em;color:#222}"
             "table{border-collapse:collapse;margin:.5em 0 1.5em}td,th{border:1px solid #ccc;padding:3px 8px;"
             "font-size:13px;text-align:left}th{background:#f2f2f2}img{max-width:100%;display:block;"
             "margin-bottom:1em}")
    return (f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>sweep report: {html.escape(folder.name)}"
            f"</title><style>{style}</style></head><body><h1>Sweep report: {html.escape(folder.name)}</h1>"
            f"<p>{len(rows)} of {doc.get('runs', len(rows))} runs in the results; status: "
            + html.escape(", ".join(f"{k} {v}" for k, v in sorted(statuses.items()))) + "</p>"
            + "<h2>The grid</h2>" + _table(["key", "values"], grid_rows)
            + f"<h2>Success by configuration</h2><ul>{crit}</ul>" + _table(head, body)
            + f"<p>{html.escape(note)}</p><h2>Plots</h2>{figs}{err_html}</body></html>\n")
