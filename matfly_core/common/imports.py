"""Optional imports that this program's own processes do without.

jsonschema (under nbformat, which reads and writes the chapters) checks the "iri" string
format with the optional ``rfc3987-syntax`` package when it is installed, and that package
builds its grammar when it is imported: about 3 s on the 2-core machine, paid by every
process that reads a notebook (each chapter run of the grader and the site, every
``grade``, ``student`` and ``site`` command). No notebook schema uses that format, and
jsonschema leaves the check out when the import fails, so the processes this program starts
itself mark the package as absent before anything imports jsonschema. A student's kernel
and any other program are left as they are.
"""
from __future__ import annotations

import sys

__all__ = ["SKIPPED", "skip_unused_imports"]

#: the modules marked absent: only checkers jsonschema wraps in ``suppress(ImportError)``
SKIPPED = ("rfc3987_syntax",)


def skip_unused_imports() -> None:
    """Mark :data:`SKIPPED` absent in this process (an ``import`` of one raises ImportError),
    unless one is imported already."""
    for name in SKIPPED:
        sys.modules.setdefault(name, None)
