"""The compiled loops built ahead of time: one extension module that needs no numba to load.

:mod:`matfly_core.rendering.raster_kernels` and :mod:`matfly_core.vehicle.rk4_kernels` are numba
functions compiled on first use (:class:`~matfly_core.common.compiled.BackgroundModule` loads
them in a thread). Importing numba and loading its cache costs about 1.1 s of CPU, most of it
holding the interpreter lock, so a fresh process's first flight-second runs the numpy path and
shares the interpreter with the loader: a fresh ``fly`` command's flight took 5.2-5.4 s where
the same flight in a warm process takes 3.5 s.

``python -m matfly_core.common.ahead_of_time`` (``make setup`` runs it) compiles the very same
Python functions with numba's ahead-of-time compiler (``numba.pycc``, which uses the C compiler
for its helpers; without one the build says so in one line and the JIT path stays) into ``matfly_core/_loops_<digest>.<ext>``: an extension module that imports in
milliseconds and needs only numpy. ``<digest>`` is the SHA-256 of the sources it was built from
(:data:`SOURCES`), so a module built from other sources is never loaded (:func:`load` looks for
the current digest's name; a checkout without the module, or with an old one, uses numba's JIT
as before). The exports take exactly the types the renderer and the drone pass (:data:`EXPORTS`);
the same code compiled the same way (no fast-math) gives the same bits, which the tests check
against the numpy and plain-float paths.
"""
from __future__ import annotations

import hashlib
import importlib
import importlib.machinery
import os
import shutil
import sys
import tempfile
from pathlib import Path
from types import ModuleType

__all__ = ["SOURCES", "EXPORTS", "module_name", "load", "build", "main"]

_PACKAGE = Path(__file__).resolve().parents[1]

#: the files the loops are compiled from (relative to the package), this one included
SOURCES = ("rendering/raster_kernels.py", "vehicle/rk4_step.py", "vehicle/rk4_kernels.py", "common/ahead_of_time.py")

_F8_23 = ", ".join(["f8"] * 23)
#: name -> (module, function, numba signature): the arrays C-contiguous, as the callers make them
EXPORTS = {
    "rasterise": ("matfly_core.rendering.raster_kernels", "rasterise",
                  "i8(u8[::1], f8[:, ::1], i4[:, ::1], i8[::1], b1, b1[::1], f8[:, ::1], f8[::1], f8, i8, i8, "
                  "f8, f8, i8[:, ::1])"),
    "decode_keys": ("matfly_core.rendering.raster_kernels", "decode_keys",
                    "void(u8[::1], i8, i8, i8, f4[::1], f4[::1], f4[:, ::1], f4, f4, f4, i4[::1], f4[:, ::1], "
                    "i8[:, ::1], i4[:, ::1])"),
    "lookup_rgb": ("matfly_core.rendering.raster_kernels", "lookup_rgb", "void(u1[:, ::1], i8[:, ::1], u1[:, :, ::1])"),
    "rk4_full": ("matfly_core.vehicle.rk4_kernels", "rk4_full", f"UniTuple(f8, 12)({_F8_23})"),
}


def _digest() -> str:
    h = hashlib.sha256()
    for rel in SOURCES:
        h.update(rel.encode() + b"\0" + (_PACKAGE / rel).read_bytes() + b"\0")
    return h.hexdigest()[:16]


def module_name() -> str:
    """The extension module's name for the current sources: ``_loops_<digest>``."""
    return f"_loops_{_digest()}"


def load() -> ModuleType | None:
    """The extension module built from the current sources (``matfly_core._loops_<digest>``),
    or None when there is none (not built here, or built from other sources)."""
    name = f"matfly_core.{module_name()}"
    module = sys.modules.get(name)
    if module is None:
        if not any((_PACKAGE / (module_name() + s)).is_file() for s in importlib.machinery.EXTENSION_SUFFIXES):
            return None
        try:
            module = importlib.import_module(name)
        except ImportError:
            return None
    return module if all(hasattr(module, n) for n in EXPORTS) else None


def build(verbose: bool = False) -> Path:
    """Compile :data:`EXPORTS` into ``matfly_core/_loops_<digest><ext>`` (in a temporary
    folder first, then moved into place: a failed build leaves nothing behind) and remove the
    modules of older digests; the path of the module."""
    from numba.pycc import CC
    name = module_name()
    with tempfile.TemporaryDirectory(prefix="matfly-loops-") as tmp:
        cc = CC(name)
        cc.output_dir = tmp
        cc.verbose = verbose
        for export, (mod, fn, sig) in EXPORTS.items():
            cc.export(export, sig)(getattr(importlib.import_module(mod), fn).py_func)
        cc.compile()
        built = [p for p in Path(tmp).iterdir() if p.name.startswith(name + ".") and p.suffix in (".so", ".pyd")]
        if len(built) != 1:
            raise RuntimeError(f"numba.pycc left {sorted(p.name for p in Path(tmp).iterdir())} in {tmp}, "
                               f"not one {name} module")
        target = _PACKAGE / built[0].name
        staged = target.with_name(target.name + ".part")
        shutil.copyfile(built[0], staged)
        os.chmod(staged, 0o755)
        os.replace(staged, target)
    for old in _PACKAGE.glob("_loops_*"):
        if not old.name.startswith(name + ".") and old.suffix in (".so", ".pyd", ".part"):
            old.unlink()
    return target


def main(argv: list[str] | None = None) -> int:
    """``python -m matfly_core.common.ahead_of_time [--force]``: build the module unless the
    current sources' one is there (``--force``: build it anyway)."""
    import argparse
    p = argparse.ArgumentParser(prog="python -m matfly_core.common.ahead_of_time", description=main.__doc__)
    p.add_argument("--force", action="store_true", help="build even when the current module is there")
    args = p.parse_args(argv)
    if not args.force and load() is not None:
        print(f"up to date: matfly_core/{module_name()}")
        return 0
    try:
        print(f"built {build()}")
    except Exception as exc:                 # no C compiler, no numba.pycc: the JIT path still works
        print(f"error: the loops could not be built ahead of time ({type(exc).__name__}: "
              f"{' '.join(str(exc).split())}); the flights load them with numba's JIT instead", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    from matfly_core.common import ahead_of_time   # the library's module, not this __main__ copy
    raise SystemExit(ahead_of_time.main())
