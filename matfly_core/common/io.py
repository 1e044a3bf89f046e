"""Atomic writes (a temporary name in the same folder, then a rename, for files and whole
folders) and the one rule for output places.

The rule (:func:`check_output_dir`, :func:`check_output_file`), used by every command and
library writer before any work: a command replaces a folder only when the folder is new,
empty, or holds that command's own earlier output (the marker file :data:`MARKER` it
writes, naming the command and the library's version); otherwise ValueError (one line:
the CLI prints it and exits 2) naming the folder and the way out (``--force`` or another
folder). Never, not even with ``force``, an output that is, contains or lies inside one of
the command's inputs, the current folder or a folder above it, the home folder or ``/``.
A file is overwritten only when it is the command's own kind of file (or ``force``).
Every writer also makes sure it can write there (:func:`check_writable`). A folder is
written into a temporary sibling and renamed into place; the temporary is removed on any
failure, and one left by a killed process (its pid gone) is removed by the next writer.
"""
from __future__ import annotations

import contextlib
import json
import os
import shutil
import tempfile
from pathlib import Path
from typing import Callable, Iterable, Iterator

#: the marker file a command writes into each folder it makes: ``{"command": ..., "version": ...}``
MARKER = ".matfly-output.json"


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
        raise ValueError(f"cannot write the {what} {str(out)!r}: {str(where)!r} is a file, not a folder")
    try:
        probe = tempfile.mkdtemp(prefix=".write-probe-", dir=where)
    except OSError as exc:
        raise ValueError(f"cannot write the {what} {str(out)!r}: no new entry can be made in "
                         f"{str(where)!r} ({exc.strerror or exc})") from None
    os.rmdir(probe)
    return out


def _resolved(p: str | Path) -> Path:
    return Path(os.path.abspath(os.path.expanduser(str(p))))


def _inside(child: Path, parent: Path) -> bool:
    """``child`` is ``parent`` or lies below it (both absolute)."""
    return child == parent or parent in child.parents


def _check_place(out: Path, what: str, inputs: Iterable[str | Path | None]) -> None:
    """ValueError when ``out`` is, contains or lies inside an input, is the current folder
    or a folder above it, the home folder or ``/``."""
    here = _resolved(out)
    real = Path(os.path.realpath(here))
    cwd = Path(os.getcwd())
    if _inside(cwd, here) or _inside(Path(os.path.realpath(cwd)), real):
        where = "the current folder" if here == cwd or real == Path(os.path.realpath(cwd)) else \
            "a folder above the current one"
        raise ValueError(f"the {what} {str(out)!r} is {where}, which holds your files; give a folder of its "
                         f"own, e.g. {str(Path(out) / 'out')!r}")
    if here == Path(here.anchor) or here == _resolved("~"):
        raise ValueError(f"the {what} {str(out)!r} is {'/' if here == Path(here.anchor) else 'the home folder'}; "
                         "give a folder of its own")
    for item in inputs:
        if item is None or str(item) == "":
            continue
        src = _resolved(item)
        src_real = Path(os.path.realpath(src))
        if here == src or real == src_real:
            raise ValueError(f"the {what} {str(out)!r} is the input {str(item)!r}; give another output")
        if _inside(src, here) or _inside(src_real, real):
            raise ValueError(f"the {what} {str(out)!r} contains the input {str(item)!r} (it would be "
                             "replaced); give another output")
        if _inside(here, src) or _inside(real, src_real):
            raise ValueError(f"the {what} {str(out)!r} lies inside the input {str(item)!r}; give an output "
                             "outside it")


def read_marker(folder: str | Path) -> dict | None:
    """The marker of ``folder`` (:data:`MARKER`) as a dict, None when it has none (or an
    unreadable one)."""
    f = Path(folder) / MARKER
    try:
        doc = json.loads(f.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None
    return doc if isinstance(doc, dict) and isinstance(doc.get("command"), str) else None


def write_marker(folder: str | Path, command: str) -> None:
    """Mark ``folder`` as the output of ``command`` (the same bytes every time: no clock)."""
    from .. import __version__
    atomic_write_text(Path(folder) / MARKER,
                      json.dumps({"command": command, "version": __version__,
                                  "note": f"written by python -m matfly_core {command}; "
                                          "a rerun of it may replace this folder"}) + "\n")


def check_output_dir(out: str | Path, command: str, *, force: bool = False,
                     inputs: Iterable[str | Path | None] = (), what: str = "output folder",
                     adopt: Callable[[Path], bool] | None = None,
                     force_option: str | None = "--force to replace it") -> Path:
    """``out`` as a Path if ``command`` may write the folder there (the rule of this module),
    else ValueError naming ``out`` and the way out.

    inputs: the files and folders the command reads (``out`` may not be, contain or lie
    inside one). adopt(folder) -> True when a folder without the marker is still this
    command's earlier output (one written before markers existed). ``force`` allows a
    folder of other files, never an input or the current folder; ``force_option`` says how
    and what it does (None: the command has none, the message names another folder only)."""
    out = Path(out)
    way_out = "give another folder" + (f", or {force_option}" if force_option else "")
    _check_place(out, what, inputs)
    if out.exists() and not out.is_dir():
        raise ValueError(f"the {what} {str(out)!r} is a file; give a folder (the file is left as it is)")
    if out.is_dir() and not force:
        entries = [p.name for p in out.iterdir()]
        if entries:
            mark = read_marker(out)
            if mark is not None and mark["command"] != command:
                raise ValueError(f"the {what} {str(out)!r} holds the output of `{mark['command']}`, not of "
                                 f"`{command}`; {way_out}")
            if mark is None and not (adopt is not None and adopt(out)):
                raise ValueError(f"the {what} {str(out)!r} holds files not written by `{command}` (e.g. "
                                 f"{sorted(entries)[0]!r}); {way_out}")
    check_writable(out, what, replace=True)
    return out


def check_output_file(path: str | Path, command: str, *, force: bool = False,
                      inputs: Iterable[str | Path | None] = (), what: str = "output file",
                      own: Callable[[Path], bool] | None = None) -> Path:
    """``path`` as a Path if ``command`` may write the file there, else ValueError: not a
    folder, not an input nor inside a folder above the current one's, and an existing file
    only when ``own(path)`` says it is this command's kind of output (or ``force``)."""
    path = Path(path)
    _check_place(path, what, inputs)
    if path.is_dir():
        raise ValueError(f"the {what} {str(path)!r} is a folder; give the name of a file (the folder is left "
                         "as it is)")
    if path.exists() and not force and not (own is not None and own(path)):
        raise ValueError(f"the {what} {str(path)!r} exists and was not written by `{command}`; "
                         "give another name, or --force to overwrite it")
    check_writable(path, what, replace=True)
    return path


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
        _remove_dead_temp_files(path)
        fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.tmp-{os.getpid()}-",
                                   suffix=suffix if suffix is not None else path.suffix, dir=path.parent)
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


def _pid_alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def remove_stale_temporaries(out: str | Path) -> list[Path]:
    """Remove the temporaries beside ``out`` (``.NAME.tmp-PID``, ``.NAME.old-PID``) whose
    process is gone (killed mid-write); returns the removed paths."""
    out = _resolved(out)
    removed = []
    if not out.parent.is_dir():
        return removed
    for kind in ("tmp", "old"):
        for p in out.parent.glob(f".{out.name}.{kind}-*"):
            pid = p.name.rsplit("-", 1)[-1]
            if pid.isdigit() and (int(pid) == os.getpid() or not _pid_alive(int(pid))):
                if p.is_dir() and not p.is_symlink():
                    shutil.rmtree(p, ignore_errors=True)
                else:
                    p.unlink(missing_ok=True)
                removed.append(p)
    return removed


def _remove_dead_temp_files(path: Path) -> None:
    """Remove the temporary files of ``path`` (``.NAME.tmp-PID-*``) left by a killed process."""
    for p in path.parent.glob(f".{path.name}.tmp-*-*"):
        pid = p.name[len(path.name) + 6:].split("-", 1)[0]
        if pid.isdigit() and int(pid) != os.getpid() and not _pid_alive(int(pid)) and p.is_file():
            with contextlib.suppress(OSError):
                p.unlink()


def fresh_tmp_dir(out: str | Path) -> Path:
    """An empty temporary folder beside ``out`` (``.NAME.tmp-PID``), to fill and then
    :func:`replace_dir` into place (temporaries of killed writers are removed first)."""
    out = check_writable(out, replace=True)
    if not _resolved(out).name:
        raise ValueError(f"cannot write a folder at {str(out)!r}: give a folder name")
    out.parent.mkdir(parents=True, exist_ok=True)
    remove_stale_temporaries(out)
    tmp = out.parent / f".{out.name}.tmp-{os.getpid()}"
    tmp.mkdir()
    return tmp


def replace_dir(tmp: str | Path, out: str | Path) -> None:
    """Put folder ``tmp`` in the place of ``out``; the old ``out`` is removed whole, so a
    rerun never mixes old and new results."""
    tmp, out = Path(tmp), Path(out)
    old = None
    if out.exists() or out.is_symlink():
        if not out.is_dir() or out.is_symlink():
            raise ValueError(f"cannot put a folder at {str(out)!r}: a file (or link) of that name is in the way")
        old = out.parent / f".{out.name}.old-{os.getpid()}"
        if old.exists():
            shutil.rmtree(old)
        os.replace(out, old)
    os.replace(tmp, out)
    if old is not None:
        shutil.rmtree(old, ignore_errors=True)


@contextlib.contextmanager
def staged_dir(out: str | Path, command: str | None = None, *, force: bool = False,
               inputs: Iterable[str | Path | None] = (),
               adopt: Callable[[Path], bool] | None = None) -> Iterator[Path]:
    """A fresh temporary folder beside ``out`` to write into (:func:`fresh_tmp_dir`); when
    the block ends normally it gets ``command``'s marker and replaces ``out`` whole
    (:func:`replace_dir`), when it raises it is removed and ``out`` is left as it was.
    With ``command``, ``out`` is first checked by :func:`check_output_dir` (``force``,
    ``inputs``, ``adopt``)."""
    if command is not None:
        check_output_dir(out, command, force=force, inputs=inputs, adopt=adopt)
    tmp = fresh_tmp_dir(out)
    try:
        yield tmp
        if command is not None:
            write_marker(tmp, command)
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


def finite_json(obj):
    """``obj`` with every float NaN or infinity replaced by None: JSON has no NaN (a file
    holding one is not valid JSON), so an undefined figure - a rate over no frames - is
    written as ``null``."""
    import math
    if isinstance(obj, float):
        return obj if math.isfinite(obj) else None
    if isinstance(obj, dict):
        return {k: finite_json(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [finite_json(v) for v in obj]
    if type(obj).__module__ == "numpy" and hasattr(obj, "item") and getattr(obj, "ndim", 1) == 0:
        return finite_json(obj.item())
    return obj


def json_text(obj, **kwargs) -> str:
    """``json.dumps`` of :func:`finite_json` ``(obj)`` with ``allow_nan=False``: always valid JSON."""
    default = kwargs.pop("default", None)
    if default is not None:                  # let ``default`` turn objects into plain values first
        obj = json.loads(json.dumps(obj, default=default))
    return json.dumps(finite_json(obj), allow_nan=False, **kwargs)
