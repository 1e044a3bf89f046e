"""The exercises can fail: every check cell fails on the student edition and passes on the
teacher's notebook (the book as committed), chapter by chapter, for every chapter that
carries nbgrader check cells; the student edition has no solution and no hidden test left.

Independent references: the teacher's notebook itself (its solutions must earn every
point) and nbgrader's own preprocessors and grading rule (``determine_grade``); a check
that passed on an empty answer would show up here as a point earned by the student
edition.
"""
from __future__ import annotations

from pathlib import Path

import nbformat
import pytest

from matfly_core.teaching.grading import grade_notebook
from matfly_core.teaching.notebooks import chapter_notebooks, check_cells, is_graded
from matfly_core.teaching.student import student_notebook

ROOT = Path(__file__).resolve().parents[1]
GRADED = [p for p in chapter_notebooks(ROOT / "book") if is_graded(nbformat.read(p, as_version=4))]


def test_the_book_has_graded_chapters_with_three_exercises_or_more():
    assert len(GRADED) >= 5, [p.name for p in GRADED]
    for p in GRADED:
        cells = check_cells(nbformat.read(p, as_version=4))
        assert len(cells) >= 3, f"{p.name}: {len(cells)} graded exercises"
        assert all(c.metadata["nbgrader"]["locked"] and c.metadata["nbgrader"]["points"] > 0 for _, c in cells)


@pytest.mark.parametrize("chapter", GRADED, ids=lambda p: p.stem)
def test_student_edition_has_no_solution_no_hidden_test_no_output(chapter):
    teacher = nbformat.read(chapter, as_version=4)
    student = student_notebook(teacher, chapter.name)
    text = nbformat.writes(student)
    for marker in ("BEGIN SOLUTION", "END SOLUTION", "BEGIN HIDDEN TESTS", "END HIDDEN TESTS"):
        assert marker not in text, f"{chapter.name}: {marker!r} left in the student edition"
    assert [c.get("id") for c in student.cells] == [c.get("id") for c in teacher.cells]
    for t, s in zip(teacher.cells, student.cells):
        if s.cell_type == "code":
            assert s.outputs == [] and s.execution_count is None
        meta = t.metadata.get("nbgrader", {})
        if meta.get("solution"):
            assert "raise NotImplementedError()" in s.source
        elif meta.get("grade") and "BEGIN HIDDEN TESTS" not in t.source:
            assert s.source == t.source                   # a visible check is handed out as is


@pytest.mark.parametrize("chapter", GRADED, ids=lambda p: p.stem)
def test_every_check_fails_on_the_student_edition_and_passes_on_the_teachers(chapter, tmp_path):
    teacher = grade_notebook(chapter)
    assert teacher.stopped is None
    bad = [(e.grade_id, e.message) for e in teacher.exercises if e.status != "passed"]
    assert not bad, f"{chapter.name}: the teacher's solutions fail: {bad}"
    assert teacher.score == teacher.max_score > 0

    student_path = tmp_path / chapter.name
    nbformat.write(student_notebook(nbformat.read(chapter, as_version=4), chapter.name), student_path)
    student = grade_notebook(student_path)
    assert [e.grade_id for e in student.exercises] == [e.grade_id for e in teacher.exercises]
    passed = [e.grade_id for e in student.exercises if e.status != "failed" or e.points != 0]
    assert not passed, f"{chapter.name}: these checks pass with no answer written: {passed}"
    assert student.score == 0 and student.max_score == teacher.max_score
    assert all(e.message for e in student.exercises)
