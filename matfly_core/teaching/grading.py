"""Grade a notebook: run it in a fresh kernel and score every check cell by nbgrader's rule.

A check cell ("autograder tests", ``points`` > 0) earns its points when it runs without an
error (nbgrader's ``determine_grade``: an error output, or anything written to stderr,
gives 0; a number as the cell's result is the points earned). A check cell that never ran
(a timeout or a dead kernel stopped the notebook before it) earns 0. The report is printed
as a table and written as JSON beside the notebook (``<name>.grade.json``): ``score``,
``max_score`` and one entry per exercise with its ``grade_id``, ``points``, ``status``
("passed", "partial", "failed", "not run") and ``message`` (the failure in one line).
"""
from __future__ import annotations

import json
import os
from dataclasses import asdict, dataclass, field
from pathlib import Path

from nbformat import NotebookNode

from ..common.io import atomic_write_text, check_output_file
from .notebooks import check_cells, execute_notebook, read_notebook, validate_nbgrader_metadata

__all__ = ["Exercise", "GradeReport", "grade_notebook", "grade_path", "format_report", "write_report",
           "default_report_path"]


@dataclass
class Exercise:
    """The verdict on one check cell."""
    grade_id: str
    points: float       # earned
    max_points: float
    status: str         # "passed", "partial", "failed", "not run"
    message: str        # "" when passed; else the failure in one line
    cell: int           # index of the check cell in the notebook


@dataclass
class GradeReport:
    """A graded notebook: its score out of ``max_score`` and one entry per exercise."""
    notebook: str
    mode: str           # "test" (MATFLY_TEST_MODE=1) or "full"
    score: float
    max_score: float
    seconds: float
    stopped: str | None
    exercises: list[Exercise] = field(default_factory=list)

    def to_json(self) -> dict:
        return asdict(self)


def default_report_path(notebook: str | os.PathLike) -> Path:
    """``<name>.grade.json`` beside the notebook."""
    p = Path(notebook)
    return p.with_name(p.stem + ".grade.json")


def _one_line(text: str, limit: int = 300) -> str:
    import re
    text = re.sub(r"\x1b\[[0-9;]*m", "", text)          # terminal colours of tracebacks
    line = " ".join(text.strip().split())
    return line if len(line) <= limit else line[:limit - 3] + "..."


def _failure(cell: NotebookNode) -> str:
    """The first error (or stderr text) of an executed cell, in one line; "" if none."""
    for out in cell.get("outputs", []):
        if out.output_type == "error":
            return _one_line(f"{out.ename}: {out.evalue}" if str(out.evalue).strip() else out.ename)
        if out.output_type == "stream" and out.name == "stderr":
            return _one_line("wrote to stderr: " + "".join(out.text))
    return ""


def score_cells(nb: NotebookNode) -> list[Exercise]:
    """Score every check cell of an executed notebook (nbgrader's ``determine_grade``);
    an answer cell's failure is added to the message of the check that follows it."""
    from nbgrader.utils import determine_grade, is_solution
    verdicts = []
    answer_errors: list[str] = []
    checks = dict(check_cells(nb))
    for i, cell in enumerate(nb.cells):
        if cell.cell_type != "code":
            continue
        if i not in checks:
            if is_solution(cell):
                err = _failure(cell)
                if err:
                    answer_errors.append(err)
            continue
        meta = cell.metadata["nbgrader"]
        max_points = float(meta.get("points", 0))
        if cell.get("execution_count") is None:
            earned, status, message = 0.0, "not run", "the notebook stopped before this cell"
        else:
            earned, _ = determine_grade(cell)
            earned = 0.0 if earned is None else float(earned)
            message = _failure(cell)
            if earned >= max_points:
                status = "passed"
            elif earned > 0:
                status = "partial"
            else:
                status = "failed"
            if status != "passed" and answer_errors:
                message = f"{message} [answer cell: {answer_errors[-1]}]".strip()
        verdicts.append(Exercise(meta["grade_id"], earned, max_points, status, message, i))
        answer_errors = []
    return verdicts


def grade_notebook(path: str | os.PathLike, *, test_mode: bool = True,
                   timeout_s: float | None = None) -> GradeReport:
    """Run the notebook at ``path`` (in its own folder, test mode unless told otherwise;
    ``timeout_s`` per cell, None: the mode's default) and grade every check cell.
    ValueError for a missing notebook or one without check cells."""
    path = Path(path)
    nb = read_notebook(path)
    if not check_cells(nb):
        raise ValueError(f"{str(path)!r} has no graded cells (nbgrader 'autograder tests' cells with points); "
                         "nothing to grade")
    validate_nbgrader_metadata(nb, path.name)
    # a grader has no browser to show a live 3D view to: the viewer records inline
    run = execute_notebook(nb, path.resolve().parent, test_mode=test_mode, timeout_s=timeout_s, name=path.name,
                           env={"MATFLY_VIEWER": os.environ.get("MATFLY_VIEWER") or "inline"})
    exercises = score_cells(run.nb)
    if run.stopped:
        for ex in exercises:
            if ex.status == "not run":
                ex.message = f"not run: {run.stopped}"
    return GradeReport(str(path), "test" if test_mode else "full",
                       sum(e.points for e in exercises), sum(e.max_points for e in exercises),
                       round(run.seconds, 2), run.stopped, exercises)


def format_report(report: GradeReport) -> str:
    """The report as a table: one row per exercise, then the score."""
    def pts(x: float) -> str:
        return f"{x:g}"
    width = max([len("exercise")] + [len(e.grade_id) for e in report.exercises])
    lines = [f"{report.notebook} ({report.mode} mode, {report.seconds:.0f} s)",
             f"{'exercise':{width}s}  {'points':>9s}  {'status':8s}  message"]
    for e in report.exercises:
        lines.append(f"{e.grade_id:{width}s}  {pts(e.points):>4s} / {pts(e.max_points):<2s}  {e.status:8s}  {e.message}")
    lines.append(f"score {pts(report.score)} / {pts(report.max_score)}")
    if report.stopped:
        lines.append(f"the notebook stopped early: {report.stopped}")
    return "\n".join(lines)


def is_grade_report(path: Path) -> bool:
    """A JSON report ``grade`` wrote (it may be overwritten by the next grading)."""
    try:
        doc = json.loads(Path(path).read_text(encoding="utf-8"))
    except (OSError, ValueError, UnicodeDecodeError):
        return False
    return isinstance(doc, dict) and {"notebook", "exercises", "score"} <= set(doc)


def check_report_path(path: str | os.PathLike, notebook: str | os.PathLike, force: bool = False) -> Path:
    """ValueError when the report cannot be written at ``path`` (checked before a long run):
    the rule of :func:`..io.check_output_file` (never the notebook; an existing file only
    when it is a grade report, or ``force``)."""
    return check_output_file(path, "grade", force=force, inputs=(notebook,), what="report",
                             own=is_grade_report)


def write_report(report: GradeReport, path: str | os.PathLike) -> Path:
    """Write the report as JSON (atomically) to ``path``."""
    path = Path(path)
    atomic_write_text(path, json.dumps(report.to_json(), indent=2) + "\n")
    return path


def grade_path(notebook: str | os.PathLike, out: str | os.PathLike | None = None, *,
               test_mode: bool = True, timeout_s: float | None = None,
               force: bool = False) -> tuple[GradeReport, Path]:
    """Grade ``notebook`` and write its report to ``out`` (default: beside it); the
    output place is checked before the notebook runs (:func:`check_report_path`)."""
    out_path = Path(out) if out is not None else default_report_path(notebook)
    read_notebook(notebook)                     # a missing notebook fails first
    check_report_path(out_path, notebook, force)
    report = grade_notebook(notebook, test_mode=test_mode, timeout_s=timeout_s)
    return report, write_report(report, out_path)
