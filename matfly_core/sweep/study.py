"""A study's folder: ``study.json`` (the grid), ``results.csv`` and ``results.parquet``.

One row per run: ``run_id``, one column per grid key (its label), ``status``, ``message``,
the flight's figures (``sweep.worker.METRICS``), ``ended_on_followed_car``,
``flight_wall_s``, ``wall_s``, ``worker`` and ``attempts`` (how many times a worker started
the flight: more than 1 after a worker died under it).

Writes: the sweep's client is the only writer. Each batch of finished rows is written as
the whole table to a temporary file beside the results, then renamed over them
(``os.replace``), CSV first, then Parquet; a crash leaves the old table or the new one,
never a truncated file. The CSV is what a rerun reads; a Parquet file that does not match
it (a crash between the two renames) is rewritten from it when the folder is opened again. A lock file keeps a second sweep from writing into the same folder.

A folder belongs to one study: a rerun with the same grid resumes it; another grid, a
folder that holds other files but no ``study.json``, or results of runs this grid does not
make (a default of the configuration changed since) are refused before anything is written.
"""
from __future__ import annotations

import contextlib
import csv
import json
import os
import shutil
import time
from pathlib import Path
from typing import Any, Iterator

from ..common.io import MARKER, atomic_write_text, atomic_write_with, check_output_dir, write_marker
from .grid import Grid
from .worker import METRICS

__all__ = ["StudyFolder", "ResultsWriter", "read_results", "read_study", "FORMAT", "RESULT_COLUMNS"]

FORMAT = "matfly-sweep/1"
#: the columns after the grid's keys, with their types
RESULT_COLUMNS: list[tuple[str, str]] = ([("status", "string"), ("message", "string")]
                                         + [(m, "float") for m in METRICS]
                                         + [("ended_on_followed_car", "bool"), ("flight_wall_s", "float"),
                                            ("wall_s", "float"), ("worker", "string"), ("attempts", "int")])


def _label_type(labels: list[Any]) -> str:
    vals = [v for v in labels if v is not None]
    if vals and all(isinstance(v, bool) for v in vals):
        return "bool"
    if vals and all(isinstance(v, int) and not isinstance(v, bool) for v in vals):
        return "int"
    if vals and all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in vals):
        return "float"
    return "string"


def columns_for(grid_labels: dict[str, list[Any]]) -> list[tuple[str, str]]:
    """The results columns (name, type) of a grid: run_id, the keys, the results."""
    fixed = {name for name, _ in RESULT_COLUMNS} | {"run_id"}
    clash = [k for k in grid_labels if k in fixed]
    if clash:
        raise ValueError(f"grid key(s) {', '.join(clash)} clash with result columns")
    return ([("run_id", "string")] + [(k, _label_type(v)) for k, v in grid_labels.items()]
            + RESULT_COLUMNS)


def _cell(value: Any, kind: str) -> str:
    if value is None:
        return ""
    if kind == "bool" or isinstance(value, bool):
        return "true" if value else "false"
    if kind == "float":
        return repr(float(value))
    if kind == "int":
        return str(int(value))
    return str(value)


def _parse(text: str, kind: str) -> Any:
    if text == "":
        return None
    if kind == "bool":
        if text not in ("true", "false"):
            raise ValueError(f"{text!r} is not true/false")
        return text == "true"
    if kind == "int":
        return int(text)
    if kind == "float":
        return float(text)
    return text


def _canonical_grid(labels: dict[str, list[Any]]) -> dict[str, list[str]]:
    return {k: sorted(json.dumps(v) for v in vs) for k, vs in labels.items()}


def _describe(labels: dict[str, list[Any]]) -> str:
    from .grid import compress_labels
    return " ".join(f"{k}={compress_labels(list(v))}" for k, v in labels.items())


def read_study(folder: str | Path) -> dict:
    """The ``study.json`` of a study folder (ValueError when there is none)."""
    p = Path(folder) / "study.json"
    if not p.is_file():
        raise ValueError(f"{str(folder)!r} is not a sweep folder (no study.json)")
    try:
        doc = json.loads(p.read_text(encoding="utf-8"))
    except (json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise ValueError(f"{str(p)!r} is not a study file: {exc}") from None
    if doc.get("format") != FORMAT:
        raise ValueError(f"{str(p)!r} is not a {FORMAT} study file (format {doc.get('format')!r})")
    return doc


def _read_csv(path: Path, columns: list[tuple[str, str]]) -> list[dict]:
    if not path.is_file():
        return []
    kinds = dict(columns)
    with open(path, newline="", encoding="utf-8") as fh:
        reader = csv.reader(fh)
        header = next(reader, None)
        if header != [c for c, _ in columns]:
            raise ValueError(f"{str(path)!r} does not have this study's columns")
        rows = []
        for n, cells in enumerate(reader, start=2):
            if len(cells) != len(header):
                raise ValueError(f"{str(path)!r} line {n}: {len(cells)} cells, expected {len(header)}")
            try:
                rows.append({c: _parse(t, kinds[c]) for c, t in zip(header, cells)})
            except ValueError as exc:
                raise ValueError(f"{str(path)!r} line {n}: {exc}") from None
    return rows


def read_results(folder: str | Path) -> list[dict]:
    """The rows of a study folder's ``results.csv``, typed by its ``study.json``."""
    doc = read_study(folder)
    return _read_csv(Path(folder) / "results.csv", [tuple(c) for c in doc["columns"]])


def _parquet_rows(path: Path) -> int | None:
    if not path.is_file():
        return None
    import pyarrow.parquet as pq
    try:
        return pq.ParquetFile(path).metadata.num_rows
    except Exception:  # noqa: BLE001 - an unreadable file is rewritten
        return None


class ResultsWriter:
    """Appends rows to a study's results (both files rewritten whole, atomically)."""

    def __init__(self, folder: Path, columns: list[tuple[str, str]], rows: list[dict]) -> None:
        self.folder, self.columns = folder, columns
        self.rows = list(rows)
        self.ids = {r["run_id"] for r in self.rows}

    def append(self, new_rows: list[dict]) -> None:
        """Add ``new_rows`` (a run id already present is refused: no row is written twice)."""
        for r in new_rows:
            if r["run_id"] in self.ids:
                raise ValueError(f"run {r['run_id']} is already in the results")
            self.ids.add(r["run_id"])
        self.rows.extend(new_rows)
        self.write()

    def write(self) -> None:
        """Write the table to ``results.csv`` and ``results.parquet``."""
        names = [c for c, _ in self.columns]

        def write_csv(tmp: str) -> None:
            with open(tmp, "w", newline="", encoding="utf-8") as fh:
                w = csv.writer(fh)
                w.writerow(names)
                for r in self.rows:
                    w.writerow([_cell(r.get(c), k) for c, k in self.columns])
                fh.flush()
                os.fsync(fh.fileno())

        atomic_write_with(self.folder / "results.csv", write_csv)
        import pyarrow as pa
        import pyarrow.parquet as pq
        types = {"string": pa.string(), "int": pa.int64(), "float": pa.float64(), "bool": pa.bool_()}
        table = pa.table({c: pa.array([r.get(c) for r in self.rows], type=types[k]) for c, k in self.columns})
        atomic_write_with(self.folder / "results.parquet", lambda tmp: pq.write_table(table, tmp))


def check_study_folder(path: str | Path, inputs=()) -> Path:
    """``path`` as a Path if a sweep may write its study there (:func:`..io.check_output_dir`:
    new, empty or a study's folder; never the current folder or one above it), else
    ValueError. Which study it holds is checked by :meth:`StudyFolder.existing_rows`."""
    return check_output_dir(path, "sweep", inputs=inputs, what="study folder", force_option=None,
                            adopt=lambda p: (p / "study.json").exists()
                            or all(f.name == ".lock" for f in p.iterdir()))


class StudyFolder:
    """The folder ``path`` of the study ``grid``."""

    def __init__(self, path: str | Path, grid: Grid) -> None:
        self.path = Path(path)
        self.labels = grid.labels()
        self.columns = columns_for(self.labels)

    def existing_rows(self, run_ids: set[str]) -> list[dict]:
        """The rows already in the folder (none for a new or empty folder). ValueError when
        the folder holds another study, is not a sweep folder, or holds runs outside
        ``run_ids``."""
        p = self.path
        if not p.exists():
            return []
        if not p.is_dir():
            raise ValueError(f"output {str(p)!r} exists and is not a folder")
        if not (p / "study.json").exists():
            if any(f.name not in (".lock", MARKER) for f in p.iterdir()):
                raise ValueError(f"output folder {str(p)!r} holds files but no study.json (not a sweep folder); "
                                 "choose another --out")
            return []
        doc = read_study(p)
        if _canonical_grid(doc["grid"]) != _canonical_grid(self.labels):
            raise ValueError(f"output folder {str(p)!r} holds another study ({_describe(doc['grid'])}), not "
                             f"this one ({_describe(self.labels)}); choose another --out")
        rows = _read_csv(p / "results.csv", [tuple(c) for c in doc["columns"]])
        foreign = [r["run_id"] for r in rows if r["run_id"] not in run_ids]
        if foreign:
            raise ValueError(f"{str(p / 'results.csv')!r} holds {len(foreign)} run(s) this grid does not make "
                             f"(e.g. {foreign[0]}: a default of the flight configuration changed since they "
                             "ran); choose another --out")
        return rows

    @contextlib.contextmanager
    def writing(self, run_ids: set[str]) -> Iterator[ResultsWriter]:
        """Create the folder, hold its lock, write ``study.json``; yield the writer of the
        results (loaded with the rows already there)."""
        import fcntl
        self.path.mkdir(parents=True, exist_ok=True)
        fh = open(self.path / ".lock", "a+")
        try:
            try:
                fcntl.flock(fh.fileno(), fcntl.LOCK_EX | fcntl.LOCK_NB)
            except OSError:
                raise ValueError(f"another sweep is writing to {str(self.path)!r} (its .lock is held)") from None
            rows = self.existing_rows(run_ids)       # again, under the lock
            write_marker(self.path, "sweep")
            if not (self.path / "study.json").exists():
                doc = {"format": FORMAT, "grid": self.labels, "columns": [list(c) for c in self.columns],
                       "runs": len(run_ids), "created": time.strftime("%Y-%m-%dT%H:%M:%S%z")}
                atomic_write_text(self.path / "study.json", json.dumps(doc, indent=2) + "\n")
            runs_dir = self.path / "runs"
            if runs_dir.is_dir():                    # folders of flights killed while writing
                for stale in runs_dir.glob(".*.tmp-*"):
                    shutil.rmtree(stale, ignore_errors=True)
            writer = ResultsWriter(self.path, self.columns, rows)
            if rows and _parquet_rows(self.path / "results.parquet") != len(rows):
                writer.write()                       # a crash came between the CSV and the Parquet file
            yield writer
        finally:
            fh.close()
