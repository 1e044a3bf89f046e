"""The chapters as nbgrader sees them, and running one in a fresh kernel.

A chapter's exercises are nbgrader cells (``cell.metadata.nbgrader``, schema version 3):
an *answer cell* ("autograded answer": ``solution`` true, ``grade`` false) and a *check
cell* ("autograder tests": ``grade`` true, ``points``, ``locked``), each with a unique
``grade_id``. A notebook with check cells is *graded*.
"""
from __future__ import annotations

import math
import os
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Mapping

import nbformat
from nbformat import NotebookNode

__all__ = ["read_notebook", "check_cells", "is_graded", "chapter_notebooks", "kernel_env", "execute_notebook_in_subprocess",
           "execute_notebook", "ExecutionResult", "validate_nbgrader_metadata", "cell_timeout_s", "CELL_TIMEOUT_S",
           "describe_cell"]

TEST_MODE_ENV = "MATFLY_TEST_MODE"


def read_notebook(path: str | os.PathLike) -> NotebookNode:
    """The notebook at ``path`` (nbformat 4); ValueError naming the path when it is missing
    or not a notebook."""
    path = Path(path)
    if not path.is_file():
        raise ValueError(f"notebook {str(path)!r} does not exist (give the path of a chapter's .ipynb file)")
    try:
        return nbformat.read(path, as_version=4)
    except Exception as exc:  # nbformat raises several kinds on a bad file
        raise ValueError(f"{str(path)!r} is not a Jupyter notebook: {str(exc).splitlines()[0] if str(exc) else type(exc).__name__}") from None


def _nbgrader(cell: NotebookNode) -> Mapping:
    return cell.get("metadata", {}).get("nbgrader", {}) or {}


def check_cells(nb: NotebookNode) -> list[tuple[int, NotebookNode]]:
    """(index, cell) of every graded code cell ("autograder tests") in order."""
    return [(i, c) for i, c in enumerate(nb.cells)
            if c.cell_type == "code" and _nbgrader(c).get("grade", False)]


def is_graded(nb: NotebookNode) -> bool:
    """True when the notebook carries at least one nbgrader check cell."""
    return bool(check_cells(nb))


def validate_nbgrader_metadata(nb: NotebookNode, name: str) -> None:
    """nbgrader's own validation of the cells' metadata (unique grade ids, points on
    grade cells, schema); ValueError naming the notebook and the problem."""
    from nbgrader.nbgraderformat import MetadataValidator, ValidationError
    try:
        MetadataValidator().validate_nb(nb)
    except ValidationError as exc:
        raise ValueError(f"{name}: bad nbgrader cell metadata: {exc}") from None


def chapter_notebooks(book: str | os.PathLike) -> list[Path]:
    """The chapters of ``book`` (``NN_name.ipynb``) in reading order."""
    book = Path(book)
    if not book.is_dir():
        raise ValueError(f"book folder {str(book)!r} does not exist")
    found = sorted(p for p in book.glob("[0-9][0-9]_*.ipynb") if p.is_file())
    if not found:
        raise ValueError(f"no chapter notebooks (NN_name.ipynb) in {str(book)!r}")
    return found


def kernel_env(test_mode: bool, extra: Mapping[str, str] | None = None) -> dict[str, str]:
    """The environment of a chapter's kernel: this process's, with ``MATFLY_TEST_MODE=1``
    in test mode and without it in full mode, plus ``extra``."""
    env = dict(os.environ)
    env.pop(TEST_MODE_ENV, None)
    if test_mode:
        env[TEST_MODE_ENV] = "1"
    env["MPLBACKEND"] = "module://matplotlib_inline.backend_inline"   # plots as outputs, as in Jupyter
    if extra:
        env.update(extra)
    return env


def _shut_down(km, kc, now: bool = False) -> None:
    """Stop the kernel of ``km`` (``now``: kill it, for a kernel stuck in a cell) and the
    channels of its client ``kc`` (nbclient leaves both running when it was given the
    kernel manager)."""
    from jupyter_core.utils import run_sync
    try:
        if run_sync(km.is_alive)():
            run_sync(km.shutdown_kernel)(now=now)       # not now: a clean exit, its atexit hooks run
    except Exception:  # the kernel is gone already
        pass
    if kc is not None:
        kc.stop_channels()


#: the longest a cell may run (s) unless told otherwise: test mode runs a chapter's cells in
#: seconds (the longest measured: under 20 s on 2 loaded cores), full mode in minutes at most
CELL_TIMEOUT_S = {"test": 300.0, "full": 1200.0}


def cell_timeout_s(test_mode: bool) -> float:
    """The default per-cell limit (s) in test or full mode (:data:`CELL_TIMEOUT_S`)."""
    return CELL_TIMEOUT_S["test" if test_mode else "full"]


def describe_cell(nb: NotebookNode, index: int) -> str:
    """``cell 17 (id 34b0ce42: 'haar_dets = None')``: a cell as a reader finds it again."""
    cell = nb.cells[index]
    first = next((line.strip() for line in cell.source.splitlines() if line.strip()), "")
    first = first if len(first) <= 60 else first[:57] + "..."
    return f"cell {index} (id {cell.get('id', '?')}: {first!r})"


@dataclass
class ExecutionResult:
    """A run of a notebook: the notebook with its outputs, how long it took (s), and what
    stopped it early (None when every cell ran)."""
    nb: NotebookNode
    seconds: float
    stopped: str | None


def execute_notebook(nb: NotebookNode, cwd: str | os.PathLike, *, test_mode: bool = True,
                     timeout_s: float | None = None, allow_errors: bool = True,
                     env: Mapping[str, str] | None = None, name: str = "the notebook",
                     store_widget_state: bool = False, record_timing: bool = True) -> ExecutionResult:
    """Run every cell of ``nb`` (a copy) top to bottom in a fresh Python kernel started in
    ``cwd``. With ``allow_errors`` a failing cell does not stop the run (a grader needs
    every check cell's verdict); a timeout or a dead kernel does, and is reported in
    ``stopped``, naming the notebook (``name``) and the cell. ``timeout_s`` is per cell
    (None: :func:`cell_timeout_s` of the mode); ``store_widget_state`` keeps the widgets'
    state in the notebook's metadata, ``record_timing`` each cell's start and end times in
    its metadata. The kernel is spoken to through :mod:`.kernel_client`."""
    import tempfile
    from nbclient import NotebookClient
    from nbclient.exceptions import CellExecutionError, CellTimeoutError, DeadKernelError
    from .kernel_client import kernel_manager
    if timeout_s is None:
        timeout_s = cell_timeout_s(test_mode)
    if not timeout_s > 0:
        raise ValueError(f"timeout_s must be a positive number of seconds, got {timeout_s!r}")
    nb = nbformat.from_dict(nb)
    for cell in nb.cells:
        if cell.cell_type == "code":
            cell.outputs, cell.execution_count = [], None
    running: dict[str, int] = {}

    def on_cell_execute(cell, cell_index):
        running["index"] = cell_index

    t0 = time.perf_counter()
    stopped = None
    with tempfile.TemporaryDirectory(prefix="matfly-kernel-") as sockets:
        km = kernel_manager(sockets)
        # nbclient's stand-in for an Output widget (a slider cell's plot goes there) writes into
        # the widget state it keeps, so it keeps it always; the notebook gets it when asked
        client = NotebookClient(nb, km=km, timeout=math.ceil(timeout_s), kernel_name="python3",
                                allow_errors=allow_errors, store_widget_state=True,
                                record_timing=record_timing, on_cell_execute=on_cell_execute,
                                resources={"metadata": {"path": str(cwd)}})

        def where() -> str:
            return describe_cell(nb, running["index"]) if "index" in running else "before the first cell"

        try:
            client.execute(env=kernel_env(test_mode, env))
        except CellTimeoutError:
            stopped = (f"{name}: {where()} was still running after {timeout_s:g} s, the limit per cell "
                       f"in {'test' if test_mode else 'full'} mode")
        except DeadKernelError as exc:
            stopped = f"{name}: the kernel died in {where()}: {exc}"
        except CellExecutionError as exc:
            if allow_errors:
                raise
            error = f"{exc.ename}: {exc.evalue}" if getattr(exc, "ename", None) else " ".join(str(exc).split())[-400:]
            stopped = f"{name}: {where()} failed: {error}"
        finally:
            _shut_down(km, client.kc, now=stopped is not None)
    if not store_widget_state:
        nb.metadata.pop("widgets", None)
    return ExecutionResult(nb, time.perf_counter() - t0, stopped)


def execute_notebook_in_subprocess(nb: NotebookNode, cwd: str | os.PathLike, **kw) -> ExecutionResult:
    """:func:`execute_notebook` in a Python process of its own (for a build that runs many
    notebooks one after the other: nothing of one run's client stays for the next)."""
    import json
    import subprocess
    import sys
    import tempfile
    with tempfile.TemporaryDirectory(prefix="matfly-run-") as tmp:
        src, out = Path(tmp) / "in.ipynb", Path(tmp) / "out.ipynb"
        nbformat.write(nb, src)
        args = json.dumps({"cwd": str(cwd), **kw})
        code = ("import json, sys; from matfly_core.common.imports import skip_unused_imports; "
                "skip_unused_imports(); from matfly_core.teaching.notebooks import _run_file; "
                "_run_file(sys.argv[1], sys.argv[2], json.loads(sys.argv[3]))")
        proc = subprocess.run([sys.executable, "-c", code, str(src), str(out), args],
                              capture_output=True, text=True)
        if proc.returncode != 0 or not out.is_file():
            tail = " ".join((proc.stderr or "").split())[-500:]
            return ExecutionResult(nb, 0.0, f"{kw.get('name', 'the notebook')}: the run's process failed "
                                            f"(exit {proc.returncode}): {tail}")
        done = nbformat.read(out, as_version=4)
        meta = done.metadata.pop("matfly_run")
        return ExecutionResult(done, float(meta["seconds"]), meta["stopped"])


def _run_file(src: str, out: str, params: dict) -> None:
    """Entry point of :func:`execute_notebook_in_subprocess`'s process."""
    params = dict(params)
    cwd = params.pop("cwd")
    run = execute_notebook(nbformat.read(src, as_version=4), cwd, **params)
    run.nb.metadata["matfly_run"] = {"seconds": run.seconds, "stopped": run.stopped}
    nbformat.write(run.nb, out)
