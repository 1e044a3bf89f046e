"""``make grade`` / ``python -m matfly_core grade``: a planted wrong answer loses exactly
that exercise's points; the grader follows nbgrader's rule on a small notebook; bad input
exits 2 with one line and writes nothing; ``student`` writes the edition whole.

References: the chapter's own points (its nbgrader metadata) for the expected score, and
nbgrader's documented rule (an error output scores 0, a number as the cell's result is
partial credit of that many points, anything else full) for the small notebook.
"""
from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import nbformat
from nbformat.v4 import new_code_cell, new_notebook

from matfly_core.common.io import MARKER, write_marker
from matfly_core.teaching.grading import grade_notebook

ROOT = Path(__file__).resolve().parents[1]
CHAPTER = ROOT / "book" / "06_drone_model.ipynb"


def run_cli(*args: str, cwd: Path = ROOT) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "matfly_core", *args], cwd=cwd,
                          capture_output=True, text=True, timeout=600)


def nbgrader_meta(grade_id: str, solution: bool, grade: bool, points: float | None = None) -> dict:
    m = {"grade": grade, "grade_id": grade_id, "locked": grade, "schema_version": 3,
         "solution": solution, "task": False}
    if points is not None:
        m["points"] = points
    return {"nbgrader": m}


def test_a_planted_wrong_answer_loses_exactly_that_exercises_points(tmp_path):
    nb = nbformat.read(CHAPTER, as_version=4)
    right = "omega_hover = math.sqrt(m_new * params.g / (4 * params.b))"
    answer = next(c for c in nb.cells if right in c.source)
    answer.source = answer.source.replace(right, right.replace("4 * params.b", "2 * params.b"))  # two rotors
    points = {c.metadata["nbgrader"]["grade_id"]: c.metadata["nbgrader"]["points"]
              for c in nb.cells if c.metadata.get("nbgrader", {}).get("grade")}
    planted = tmp_path / "06_planted.ipynb"
    nbformat.write(nb, planted)

    proc = run_cli("grade", str(planted))
    assert proc.returncode == 0, proc.stderr
    report = json.loads((tmp_path / "06_planted.grade.json").read_text())
    assert report["max_score"] == sum(points.values())
    assert report["score"] == sum(points.values()) - points["ch06-ex1-hover-speed-check"]
    by_id = {e["grade_id"]: e for e in report["exercises"]}
    assert set(by_id) == set(points)
    lost = by_id["ch06-ex1-hover-speed-check"]
    assert lost["status"] == "failed" and lost["points"] == 0
    assert "hover speed at 0.80 kg (rad/s): expected" in lost["message"]
    assert all(e["status"] == "passed" for k, e in by_id.items() if k != "ch06-ex1-hover-speed-check")
    assert "ch06-ex1-hover-speed-check" in proc.stdout and f"score {report['score']:g} / " in proc.stdout


def test_grader_follows_nbgraders_rule_on_a_small_notebook(tmp_path):
    nb = new_notebook(cells=[
        new_code_cell("x = 2\n### BEGIN SOLUTION\ny = x + 1\n### END SOLUTION", metadata=nbgrader_meta("a", True, False)),
        new_code_cell("assert y == 3", metadata=nbgrader_meta("pass", False, True, 2)),
        new_code_cell("assert y == 4, 'y is not 4'", metadata=nbgrader_meta("fail", False, True, 3)),
        new_code_cell("0.5", metadata=nbgrader_meta("half", False, True, 4)),
        new_code_cell("import sys; sys.stderr.write('warning')", metadata=nbgrader_meta("stderr", False, True, 1)),
    ])
    path = tmp_path / "small.ipynb"
    nbformat.write(nb, path)
    report = grade_notebook(path)
    got = {e.grade_id: (e.status, e.points) for e in report.exercises}
    assert got == {"pass": ("passed", 2.0), "fail": ("failed", 0.0), "half": ("partial", 0.5),
                   "stderr": ("failed", 0.0)}
    assert report.score == 2.5 and report.max_score == 10.0
    assert next(e for e in report.exercises if e.grade_id == "fail").message == "AssertionError: y is not 4"


def one_error_line(proc: subprocess.CompletedProcess) -> str:
    assert proc.returncode == 2, (proc.returncode, proc.stdout, proc.stderr)
    lines = [line for line in proc.stderr.splitlines() if line.strip()]
    assert len(lines) == 1 and lines[0].startswith("error: "), proc.stderr
    return lines[0]


def test_bad_input_exits_2_with_one_line_and_writes_nothing(tmp_path):
    line = one_error_line(run_cli("grade", str(tmp_path / "missing.ipynb")))
    assert "missing.ipynb" in line and "does not exist" in line

    plain = tmp_path / "plain.ipynb"
    nbformat.write(new_notebook(cells=[new_code_cell("1 + 1")]), plain)
    assert "has no graded cells" in one_error_line(run_cli("grade", str(plain)))
    assert not (tmp_path / "plain.grade.json").exists()

    not_a_folder = tmp_path / "a_file"
    not_a_folder.write_text("x")
    line = one_error_line(run_cli("grade", str(CHAPTER), "--out", str(not_a_folder / "r.json")))
    assert "cannot write the report" in line and "is a file, not a folder" in line

    garbage = tmp_path / "garbage.ipynb"
    garbage.write_text("{not json")
    assert "is not a Jupyter notebook" in one_error_line(run_cli("grade", str(garbage)))

    assert "is a file, not a folder" in one_error_line(run_cli("student", "--out", str(not_a_folder / "s")))
    assert "does not exist" in one_error_line(run_cli("student", "--book", str(tmp_path / "nobook")))
    assert "seconds" in run_cli("grade", str(CHAPTER), "--timeout", "-1").stderr


def test_student_command_writes_every_chapter_and_replaces_the_folder(tmp_path):
    out = tmp_path / "student"
    out.mkdir()
    (out / "notes.txt").write_text("mine")                 # a folder of other files is refused
    proc = run_cli("student", "--out", str(out))
    assert proc.returncode == 2 and "notes.txt" in proc.stderr and "--force" in proc.stderr
    assert sorted(p.name for p in out.iterdir()) == ["notes.txt"]
    (out / "notes.txt").unlink()
    write_marker(out, "student")                           # an earlier student edition ...
    (out / "stale.ipynb").write_text("{}")                 # ... is replaced whole: a rerun never mixes
    proc = run_cli("student", "--out", str(out))
    assert proc.returncode == 0, proc.stderr
    chapters = sorted(p.name for p in (ROOT / "book").glob("[0-9][0-9]_*.ipynb"))
    assert sorted(p.name for p in out.iterdir()) == [MARKER] + chapters
    assert "graded exercises" in proc.stdout
