"""The student edition: every chapter with its solutions replaced, its hidden tests
removed and its outputs cleared, by nbgrader's own preprocessors through nbconvert.

The preprocessors are those of ``nbgrader generate_assignment`` that touch a notebook
(no course database needed): ``CheckCellMetadata``, ``LockCells``, ``ClearSolutions``
(the code between ``### BEGIN SOLUTION`` and ``### END SOLUTION`` becomes
``raise NotImplementedError()``), ``ClearOutput``, ``ClearHiddenTests`` (the lines between
``### BEGIN HIDDEN TESTS`` and ``### END HIDDEN TESTS`` go), ``ClearMarkScheme`` and
``ComputeChecksums`` (so that nbgrader's own autograder can tell an untouched answer).
A chapter without graded cells is copied with its outputs cleared.
"""
from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

import nbformat
from nbformat import NotebookNode

from ..common.io import check_output_dir, staged_dir
from .notebooks import chapter_notebooks, check_cells, is_graded, read_notebook, validate_nbgrader_metadata

__all__ = ["student_notebook", "write_student_edition", "StudentChapter"]


def _exporter(graded: bool):
    from nbconvert.exporters import NotebookExporter
    from nbgrader.preprocessors import (CheckCellMetadata, ClearHiddenTests, ClearMarkScheme,
                                        ClearOutput, ClearSolutions, ComputeChecksums, LockCells)
    steps = ([CheckCellMetadata, LockCells, ClearSolutions, ClearOutput, ClearHiddenTests,
              ClearMarkScheme, ComputeChecksums] if graded else [ClearOutput])
    exporter = NotebookExporter()
    for step in steps:
        exporter.register_preprocessor(step(), enabled=True)
    return exporter


def student_notebook(nb: NotebookNode, name: str = "notebook") -> NotebookNode:
    """The student edition of one notebook (a new notebook; ``nb`` is not changed)."""
    graded = is_graded(nb)
    if graded:
        validate_nbgrader_metadata(nb, name)
    body, _ = _exporter(graded).from_notebook_node(nbformat.from_dict(nb), resources={})
    out = nbformat.reads(body, as_version=4)
    for cell in out.cells:                       # committed-clean, like the book itself
        if cell.cell_type == "code":
            cell.execution_count = None
    return out


@dataclass
class StudentChapter:
    """One chapter of the student edition: its file and how many exercises / points."""
    path: Path
    exercises: int
    points: float


def is_student_edition(folder: Path) -> bool:
    """A student edition written before folders got their marker: chapter notebooks only."""
    entries = list(Path(folder).iterdir())
    return bool(entries) and all(p.is_file() and p.suffix == ".ipynb" and p.name[:2].isdigit() for p in entries)


def check_student_out(book: str | os.PathLike, out: str | os.PathLike, force: bool = False) -> Path:
    """``out`` as a Path if the student edition of ``book`` may be written there
    (:func:`..io.check_output_dir`: never the book, inside it or above it), else ValueError."""
    return check_output_dir(out, "student", force=force, inputs=(book,), what="student edition folder",
                            adopt=is_student_edition)


def write_student_edition(book: str | os.PathLike, out: str | os.PathLike,
                          force: bool = False) -> list[StudentChapter]:
    """Write the student edition of every chapter of ``book`` into the folder ``out``
    (replaced whole when it is new, empty or an earlier student edition, any other but the
    book with ``force``; nothing is left half-written when a chapter fails)."""
    chapters = chapter_notebooks(book)
    out = check_student_out(book, out, force)
    done = []
    with staged_dir(out, "student", force=force, inputs=(book,), adopt=is_student_edition) as tmp:
        for src in chapters:
            nb = read_notebook(src)
            student = student_notebook(nb, name=src.name)
            nbformat.write(student, tmp / src.name)
            cells = check_cells(nb)
            points = sum(float(c.metadata["nbgrader"].get("points", 0)) for _, c in cells)
            done.append(StudentChapter(out / src.name, len(cells), points))
    return done
