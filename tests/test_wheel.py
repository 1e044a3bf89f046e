"""The library works when installed the ordinary way: built as a wheel, installed into a fresh
virtual environment, run from a folder outside the checkout.

Independent reference: a fresh interpreter's own import system (``matfly_core.__file__`` must
be the installed copy, not this checkout) and the flight's files on disk. The wheel is built
from a copy of the sources (the checkout gets no build/ folder) with this environment's
setuptools, offline (``--no-build-isolation``); the fresh environment borrows the heavy
dependencies (numpy, OpenCV, ...) from this one through a ``.pth`` line, whose folders come
after its own site-packages, so the installed matfly_core is the one found.
"""
from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import sysconfig
import venv
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
pytestmark = pytest.mark.slow


def _run(cmd, cwd, timeout=300):
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PYTHONHOME")}
    r = subprocess.run([str(c) for c in cmd], cwd=cwd, env=env, capture_output=True, text=True,
                       timeout=timeout)
    assert r.returncode == 0, f"{' '.join(map(str, cmd))}\n{r.stdout[-2000:]}\n{r.stderr[-3000:]}"
    return r


@pytest.fixture(scope="module")
def installed(tmp_path_factory):
    """(python of a fresh venv with the wheel installed, a work folder outside the checkout)."""
    tmp = tmp_path_factory.mktemp("wheel")
    src = tmp / "src"
    src.mkdir()
    for name in ("pyproject.toml", "README.md"):
        shutil.copy2(ROOT / name, src / name)
    shutil.copytree(ROOT / "matfly_core", src / "matfly_core",
                    ignore=shutil.ignore_patterns("__pycache__", "*.pyc", "*.egg-info"))
    dist = tmp / "dist"
    _run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation", "--no-index",
          "-q", "-w", dist, src], cwd=tmp)
    wheels = list(dist.glob("matfly_core-*.whl"))
    assert len(wheels) == 1, wheels
    env_dir = tmp / "venv"
    venv.EnvBuilder(with_pip=False).create(env_dir)
    python = env_dir / "bin" / "python"
    purelib = Path(_run([python, "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
                        cwd=tmp).stdout.strip())
    deps = {sysconfig.get_paths()["purelib"], sysconfig.get_paths()["platlib"]}
    (purelib / "borrowed_dependencies.pth").write_text("".join(f"{d}\n" for d in sorted(deps)))
    _run([sys.executable, "-m", "pip", "--python", python, "install", "--no-deps", "--no-index", "-q",
          wheels[0]], cwd=tmp)
    work = tmp / "elsewhere"
    work.mkdir()
    return python, work, env_dir


def test_the_wheel_ships_the_data_and_is_the_copy_imported(installed):
    python, work, env_dir = installed
    out = _run([python, "-c", "import matfly_core, matfly_core.vision as v, matfly_core.common.resources as r; "
                "print(matfly_core.__file__); print(v.DEFAULT_CASCADE); "
                "print(r.data_file('models/sedan.glb').stat().st_size)"], cwd=work).stdout.split()
    module, cascade, glb_size = Path(out[0]), Path(out[1]), int(out[2])
    assert env_dir in module.parents, f"matfly_core imported from {module}, not the installed wheel"
    assert ROOT not in module.parents
    assert env_dir in cascade.parents and cascade.is_file()
    assert glb_size == (ROOT / "matfly_core" / "data" / "models" / "sedan.glb").stat().st_size


def test_a_cascade_flight_from_outside_the_checkout(installed):
    python, work, _ = installed
    out = work / "flight"
    _run([python, "-m", "matfly_core", "fly", "--vision", "cascade", "--duration", "1", "--out", out,
          "--no-video", "--no-replay", "--quiet"], cwd=work)
    summary = json.loads((out / "summary.json").read_text())
    assert summary["vision"] == "cascade" and summary["status"] == "ok"
    assert summary["ended_at_s"] == pytest.approx(1.0)
    assert summary["selector"]["detector"] >= 1            # the shipped cascade found the car
    assert sorted(p.name for p in out.iterdir()) == [".matfly-output.json", "log.npz", "summary.json", "trajectory.png"]
