"""Atomic writes: a temporary name in the same folder, then a rename (files and whole folders).

Every writer first makes sure it can write (:func:`check_writable`): an output folder that
cannot be written is bad input (ValueError, one line: the CLI prints it and exits 2) found
before any work, and nothing is left on disk.
"""
from __future__ import annotations

import contextlib
import os
import shutil
import tempfile
from pathlib import Path
from typing import Callable, Iterator


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def check_writable(out: str | Path, what: str = "output folder", replace: bool = False) -> Path:
    """``out`` as a Path if this process can write there, else ValueError naming ``out``
    (``what`` it is) and why.

    The nearest existing folder on the way to ``out`` (``out`` itself when it is a folder;
    its parent's when ``replace``: the folder is then replaced whole, which needs its
    parent) must accept a new entry: a probe folder is made there and removed at once, so
    the check leaves nothing behind (permissions alone do not tell: root may write almost
    anywhere, yet not into ``/proc`` or a read-only mount)."""
    out = Path(out)
    where = out.parent if replace else out
    while not where.exists() and where.parent != where:
        where = where.parent
    if not where.is_dir():
        raise ValueError(f"cannot write the {what} {str(out)!r}: {str(where)!r} is not a folder")
    try:
        probe = tempfile.mkdtemp(prefix=".write-probe-", dir=where)
    except OSError as exc:
        raise ValueError(f"cannot write the {what} {str(out)!r}: no new entry can be made in "
                         f"{str(where)!r} ({exc.strerror or exc})") from None
    os.rmdir(probe)
    return out


def atomic_write_bytes(path: str | Path, data: bytes) -> None:
    """Write ``data`` to ``path`` so that readers see the old file or the whole new one."""
    atomic_write_with(path, lambda tmp: Path(tmp).write_bytes(data))


def atomic_write_text(path: str | Path, text: str) -> None:
    """Text (UTF-8) version of :func:`atomic_write_bytes`."""
    atomic_write_bytes(path, text.encode("utf-8"))


def atomic_write_with(path: str | Path, writer: Callable[[str], object], suffix: str | None = None) -> None:
    """Call ``writer(tmp_path)`` to fill a temporary file, then rename it to ``path``.

    suffix: the temporary file's extension (some writers pick the format from it);
    defaults to ``path``'s own.
    """
    path = Path(path)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=suffix if suffix is not None else path.suffix,
                                   dir=path.parent)
    except OSError:
        check_writable(path, "file", replace=True)     # the one-line reason, as ValueError
        raise
    os.close(fd)
    try:
        writer(tmp)
        os.chmod(tmp, 0o666 & ~_umask())  # mkstemp makes 0600; give the usual mode
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def fresh_tmp_dir(out: str | Path) -> Path:
    """An empty temporary folder beside ``out`` (``.NAME.tmp-PID``), to fill and then
    :func:`replace_dir` into place."""
    out = check_writable(out, replace=True)
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = out.parent / f".{out.name}.tmp-{os.getpid()}"
    if tmp.exists():
        shutil.rmtree(tmp)
    tmp.mkdir()
    return tmp


def replace_dir(tmp: str | Path, out: str | Path) -> None:
    """Put folder ``tmp`` in the place of ``out``; the old ``out`` is removed whole, so a
    rerun never mixes old and new results."""
    tmp, out = Path(tmp), Path(out)
    old = None
    if out.exists():
        old = out.parent / f".{out.name}.old-{os.getpid()}"
        if old.exists():
            shutil.rmtree(old)
        os.replace(out, old)
    os.replace(tmp, out)
    if old is not None:
        shutil.rmtree(old, ignore_errors=True)


@contextlib.contextmanager
def staged_dir(out: str | Path) -> Iterator[Path]:
    """A fresh temporary folder beside ``out`` to write into (:func:`fresh_tmp_dir`); when
    the block ends normally it replaces ``out`` whole (:func:`replace_dir`), when it raises
    it is removed and ``out`` is left as it was."""
    tmp = fresh_tmp_dir(out)
    try:
        yield tmp
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    replace_dir(tmp, out)


def read_image(path: str | Path, mode: str = "rgb"):
    """An image file as a numpy array: ``mode`` "rgb" (H, W, 3) or "gray" (H, W), uint8.

    A missing or unreadable file raises ValueError naming it (never a silent ``None``).
    """
    import cv2

    if mode not in ("rgb", "gray"):
        raise ValueError(f"image mode must be 'rgb' or 'gray', got {mode!r}")
    path = Path(path)
    if not path.is_file():
        raise ValueError(f"image {str(path)!r} is missing")
    img = cv2.imread(str(path), cv2.IMREAD_GRAYSCALE if mode == "gray" else cv2.IMREAD_COLOR)
    if img is None:
        raise ValueError(f"image {str(path)!r} cannot be read as an image (corrupt or not a PNG/JPEG)")
    return img if mode == "gray" else cv2.cvtColor(img, cv2.COLOR_BGR2RGB)
