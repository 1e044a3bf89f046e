"""The processes the program starts itself do without jsonschema's optional IRI checker
(``matfly_core.common.imports``): compared against a plain interpreter, which imports it."""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PROBE = ("import sys, nbformat; nb = nbformat.read(sys.argv[1], as_version=4); nbformat.validate(nb); "
         "print(repr(sys.modules.get('rfc3987_syntax', 'not imported')))")


def _probe(prefix: str) -> str:
    out = subprocess.run([sys.executable, "-c", prefix + PROBE, str(ROOT / "book" / "00_world.ipynb")],
                         capture_output=True, text=True, check=True, cwd=ROOT)
    return out.stdout.strip()


def test_the_command_line_and_the_chapter_runner_skip_the_iri_checker_and_still_validate():
    assert _probe("import matfly_core.__main__; ") == "None"          # the command line's process
    runner = "from matfly_core.common.imports import skip_unused_imports; skip_unused_imports(); "
    assert _probe(runner) == "None"                                   # the chapter runner's process
    plain = _probe("")
    assert plain != "None"                # elsewhere nothing changes: jsonschema imports it when installed


def test_an_iri_checker_imported_before_is_left_alone():
    code = ("import sys, types; sys.modules['rfc3987_syntax'] = types.ModuleType('rfc3987_syntax'); "
            "from matfly_core.common.imports import skip_unused_imports; skip_unused_imports(); "
            "print(sys.modules['rfc3987_syntax'] is not None)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, cwd=ROOT)
    assert out.stdout.strip() == "True"
