"""A study's folder: one study per folder, results written whole or not at all.

References: the files read back with the csv module and pyarrow (not with the code that
wrote them), and the folder's listing and bytes before and after a refused or failed write.
"""
from __future__ import annotations

import csv
import math

import pyarrow.parquet as pq
import pytest

from matfly_core.sweep import Grid, read_results
from matfly_core.sweep.study import StudyFolder

GRID = Grid.parse("scenario=object_tracking,two_cars seed=0..1 duration=1")


def _row(run, status="ok", **kw):
    row = {"run_id": run.run_id, **run.labels, "status": status, "message": "flight completed",
           "ended_at_s": 1.0, "tracked_fraction": 1.0, "iou_ok_fraction": 0.1 + 0.2, "standoff_rms_m": None,
           "standoff_within_3m_fraction": None, "max_tilt_deg": math.pi, "ended_on_followed_car": True,
           "flight_wall_s": 0.25, "wall_s": 0.3, "worker": "tcp://127.0.0.1:1", "attempts": 1}
    row.update(kw)
    return row


def _snapshot(folder):
    return {p.name: p.read_bytes() for p in sorted(folder.iterdir()) if p.is_file()}


def test_results_round_trip_in_csv_and_parquet(tmp_path):
    runs = GRID.runs()
    ids = {r.run_id for r in runs}
    folder = StudyFolder(tmp_path / "s", GRID)
    rows = [_row(runs[0]), _row(runs[1], status="error", message="ValueError: x, y", max_tilt_deg=None,
                                 ended_on_followed_car=None)]
    with folder.writing(ids) as w:
        w.append(rows[:1])
        w.append(rows[1:])
        with pytest.raises(ValueError, match="already in the results"):
            w.append(rows[:1])
    assert read_results(tmp_path / "s") == rows                       # floats exact, None kept
    with open(tmp_path / "s" / "results.csv", newline="") as fh:
        table = list(csv.DictReader(fh))
    assert [r["run_id"] for r in table] == [runs[0].run_id, runs[1].run_id]
    assert table[0]["max_tilt_deg"] == repr(math.pi) and table[1]["max_tilt_deg"] == ""
    pt = pq.read_table(tmp_path / "s" / "results.parquet").to_pydict()
    assert pt["run_id"] == [runs[0].run_id, runs[1].run_id]
    assert pt["seed"] == [0, 1] and pt["max_tilt_deg"] == [math.pi, None] and pt["status"] == ["ok", "error"]
    assert str(pq.read_schema(tmp_path / "s" / "results.parquet").field("seed").type) == "int64"
    # a reopened folder reads the rows back
    assert [r["run_id"] for r in StudyFolder(tmp_path / "s", GRID).existing_rows(ids)] == [runs[0].run_id,
                                                                                         runs[1].run_id]


def test_another_study_or_a_foreign_folder_is_refused_untouched(tmp_path):
    runs = GRID.runs()
    with StudyFolder(tmp_path / "s", GRID).writing({r.run_id for r in runs}) as w:
        w.append([_row(runs[0])])
    before = _snapshot(tmp_path / "s")
    other = Grid.parse("scenario=object_tracking,two_cars seed=0..2 duration=1")
    with pytest.raises(ValueError, match="holds another study .*seed=0,1.*seed=0..2"):
        StudyFolder(tmp_path / "s", other).existing_rows({r.run_id for r in other.runs()})
    assert _snapshot(tmp_path / "s") == before
    # the same grid whose runs changed (a default of the configuration changed since)
    with pytest.raises(ValueError, match="holds 1 run.* this grid does not make"):
        StudyFolder(tmp_path / "s", GRID).existing_rows({r.run_id for r in runs[1:]})
    (tmp_path / "x").mkdir()
    (tmp_path / "x" / "notes.txt").write_text("mine")
    with pytest.raises(ValueError, match="holds files but no study.json"):
        StudyFolder(tmp_path / "x", GRID).existing_rows(set())
    (tmp_path / "f").write_text("a file")
    with pytest.raises(ValueError, match="is not a folder"):
        StudyFolder(tmp_path / "f", GRID).existing_rows(set())


def test_a_failed_write_leaves_the_old_table_whole(tmp_path, monkeypatch):
    runs = GRID.runs()
    ids = {r.run_id for r in runs}
    folder = StudyFolder(tmp_path / "s", GRID)
    with folder.writing(ids) as w:
        w.append([_row(runs[0])])
        before = _snapshot(tmp_path / "s")

        class Boom(Exception):
            pass

        real_writer = csv.writer

        def dying_writer(fh, *a, **k):               # the CSV writer dies after the header
            inner = real_writer(fh, *a, **k)

            class W:
                def __init__(self):
                    self.n = 0

                def writerow(self, row):
                    self.n += 1
                    if self.n == 2:
                        raise Boom()
                    inner.writerow(row)
            return W()
        monkeypatch.setattr(csv, "writer", dying_writer)
        with pytest.raises(Boom):
            w.append([_row(runs[1])])
        monkeypatch.undo()
    assert _snapshot(tmp_path / "s") == before                # no half file, no temporary file left
    assert [r["run_id"] for r in read_results(tmp_path / "s")] == [runs[0].run_id]


def test_a_stale_parquet_file_is_rewritten_from_the_csv(tmp_path, monkeypatch):
    runs = GRID.runs()
    ids = {r.run_id for r in runs}
    with StudyFolder(tmp_path / "s", GRID).writing(ids) as w:
        w.append([_row(runs[0])])
        monkeypatch.setattr(pq, "write_table", lambda *a, **k: (_ for _ in ()).throw(OSError("disk full")))
        with pytest.raises(OSError):
            w.append([_row(runs[1])])                       # the CSV has 2 rows, the Parquet file 1
        monkeypatch.undo()
    assert pq.read_table(tmp_path / "s" / "results.parquet").num_rows == 1
    with StudyFolder(tmp_path / "s", GRID).writing(ids):
        pass
    assert pq.read_table(tmp_path / "s" / "results.parquet").to_pydict()["run_id"] == [runs[0].run_id,
                                                                                      runs[1].run_id]


def test_one_writer_per_folder(tmp_path):
    ids = {r.run_id for r in GRID.runs()}
    with StudyFolder(tmp_path / "s", GRID).writing(ids):
        with pytest.raises(ValueError, match="another sweep is writing"):
            with StudyFolder(tmp_path / "s", GRID).writing(ids):
                pass
