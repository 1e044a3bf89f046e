"""``python -m matfly_core student | grade | site``: the student edition, grading a
notebook, the book as a website."""
from __future__ import annotations

import argparse
import time
from pathlib import Path

__all__ = ["register_cli"]


def _positive(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number of seconds, got {text!r}") from None
    if not value > 0:
        raise argparse.ArgumentTypeError(f"expected a positive number of seconds, got {text!r}")
    return value


#: ``notebooks.CELL_TIMEOUT_S`` (s per cell), here so that ``--help`` imports no notebook machinery
CELL_TIMEOUT_S = {"test": 300.0, "full": 1200.0}


def _limits() -> str:
    return ", ".join(f"{v:g} in {k} mode" for k, v in CELL_TIMEOUT_S.items())


def register_cli(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("student", help="the student edition of the book: solutions and hidden tests removed")
    p.add_argument("--book", default="book", help="folder of the chapter notebooks (default: book)")
    p.add_argument("--out", default="dist/student",
                   help="output folder (default: dist/student): replaced whole when it is new, empty or an earlier "
                        "student edition; a folder of other files is refused (--force replaces it); never the "
                        "book, a folder inside it or above it, nor the current folder")
    p.add_argument("--force", action="store_true", help="replace --out even when it holds other files")
    p.set_defaults(func=_student)

    p = sub.add_parser("grade", help="run a notebook and score its exercises; writes <name>.grade.json beside it")
    p.add_argument("notebook", help="the notebook to grade (a chapter, or a student's copy of it)")
    p.add_argument("--full", action="store_true", help="run the full-length experiments (default: test mode, MATFLY_TEST_MODE=1)")
    p.add_argument("--out", default=None,
                   help="where to write the JSON report (default: <name>.grade.json beside the notebook); an "
                        "existing file is overwritten only when it is a grade report (--force overwrites any); "
                        "never the notebook itself or a folder")
    p.add_argument("--force", action="store_true", help="overwrite --out even when it is not a grade report")
    p.add_argument("--timeout", type=_positive, default=None,
                   help=f"seconds allowed per cell (default: {_limits()})")
    p.set_defaults(func=_grade)

    p = sub.add_parser("site", help="the executed book as a static website (Sphinx, myst-nb)")
    p.add_argument("--book", default="book", help="folder of the chapter notebooks (default: book)")
    p.add_argument("--out", default="dist/site",
                   help="output folder (default: dist/site): replaced whole when it is new, empty or an earlier "
                        "site; a folder of other files is refused (--force replaces it); never the book, a folder "
                        "inside it or above it, nor the current folder")
    p.add_argument("--cache", default="dist/.site-cache",
                   help="executed-notebook cache, keyed by notebook content (default: dist/.site-cache): new, "
                        "empty or a cache of site; never inside --out or the book")
    p.add_argument("--force", action="store_true",
                   help="replace --out (and write into --cache) even when they hold other files")
    p.add_argument("--test-mode", action="store_true",
                   help="run the chapters in test mode (short runs; MATFLY_TEST_MODE=1) instead of full")
    p.add_argument("--timeout", type=_positive, default=None,
                   help=f"seconds allowed per cell; a longer cell stops the build, naming it (default: {_limits()})")
    p.set_defaults(func=_site)


def _student(args: argparse.Namespace) -> int:
    from .student import write_student_edition
    chapters = write_student_edition(args.book, args.out, force=args.force)
    for c in chapters:
        what = (f"{c.exercises} graded exercises, {c.points:g} points" if c.exercises
                else "no graded exercises (outputs cleared)")
        print(f"{c.path}: {what}")
    graded = [c for c in chapters if c.exercises]
    print(f"student edition: {len(chapters)} chapters in {args.out} "
          f"({len(graded)} graded, {sum(c.exercises for c in graded)} exercises)")
    return 0


def _grade(args: argparse.Namespace) -> int:
    from .grading import format_report, grade_path
    report, path = grade_path(args.notebook, args.out, test_mode=not args.full, timeout_s=args.timeout,
                              force=args.force)
    print(format_report(report))
    print(f"report: {path}")
    return 0


def _site(args: argparse.Namespace) -> int:
    from .site import build_site
    t0 = time.perf_counter()
    result = build_site(args.book, args.out, cache=args.cache, test_mode=args.test_mode,
                        timeout_s=args.timeout, force=args.force, log=lambda line: print(line, flush=True))
    print(f"site: {Path(args.out) / 'index.html'} ({len(result.pages)} pages; {result.executed} chapters run, "
          f"{result.cached} from the cache; {time.perf_counter() - t0:.0f} s)")
    return 0


