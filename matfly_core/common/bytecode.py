"""Whether the library's modules have up-to-date bytecode (``__pycache__/*.pyc``).

An editable install has none until something writes it, and with ``PYTHONDONTWRITEBYTECODE``
set Python compiles every module from source at each start and keeps nothing: 0.25 s of the
command line's start on the 2-core machine. ``make setup`` writes it (``python -m compileall
matfly_core``), as pip does for an installed package; the start-up benchmarks report it.
"""
from __future__ import annotations

import importlib.util
from pathlib import Path

__all__ = ["modules_without_bytecode"]


def modules_without_bytecode(package_dir: str | Path | None = None) -> list[str]:
    """The ``.py`` files under ``package_dir`` (default: ``matfly_core``) whose cached bytecode
    is missing or older than the source, as paths relative to it."""
    root = Path(package_dir) if package_dir is not None else Path(__file__).resolve().parents[1]
    if not root.is_dir():
        raise ValueError(f"package folder {str(root)!r} does not exist")
    out = []
    for src in sorted(root.rglob("*.py")):
        pyc = Path(importlib.util.cache_from_source(str(src)))
        if not pyc.is_file() or pyc.stat().st_mtime < src.stat().st_mtime:
            out.append(str(src.relative_to(root)))
    return out
