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

from ..io import staged_dir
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


def write_student_edition(book: str | os.PathLike, out: str | os.PathLike) -> list[StudentChapter]:
    """Write the student edition of every chapter of ``book`` into the folder ``out``
    (replaced whole; nothing is left half-written when a chapter fails)."""
    chapters = chapter_notebooks(book)
    out = Path(out)
    _check_writable_dir(out)
    done = []
    with staged_dir(out) as tmp:
        for src in chapters:
            nb = read_notebook(src)
            student = student_notebook(nb, name=src.name)
            nbformat.write(student, tmp / src.name)
            cells = check_cells(nb)
            points = sum(float(c.metadata["nbgrader"].get("points", 0)) for _, c in cells)
            done.append(StudentChapter(out / src.name, len(cells), points))
    return done


def _check_writable_dir(out: Path) -> None:
    """ValueError when the folder ``out`` cannot be created or replaced."""
    parent = out.parent
    probe = parent
    while not probe.exists():
        probe = probe.parent
    if not probe.is_dir():
        raise ValueError(f"cannot write {str(out)!r}: {str(probe)!r} is a file, not a folder")
    if out.exists() and not out.is_dir():
        raise ValueError(f"cannot write the folder {str(out)!r}: a file of that name is in the way")
    if not os.access(probe, os.W_OK):
        raise ValueError(f"cannot write {str(out)!r}: no permission to write in {str(probe)!r}")
