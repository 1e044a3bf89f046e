"""Export the procedural meshes and the scene figures into the package's data folder.

    .venv/bin/python assets/build_assets.py [--out matfly_core/data]

Writes (atomically, byte-for-byte reproducible) into ``matfly_core/data/``, which ships with
the library (read through :func:`matfly_core.resources.data_file`):
- ``models/sedan.glb``      the followed car (default colour), glTF axes (+Y up, +Z forward)
- ``models/quadrotor.glb`` the plus-configuration drone (rotor 1, red, at the front)
- ``models/cone.glb``      one traffic cone
- ``params/scene.json``    the gate table, the road figures, lane centres, car size

The library builds every mesh by code (:mod:`matfly_core.scene`); these files are for other
tools (Blender, a glTF viewer) and as an example of a model that ``World.load_model`` reads.
"""
from __future__ import annotations

import argparse
import json
import tempfile
from pathlib import Path

from matfly_core.io import atomic_write_bytes, atomic_write_text
from matfly_core.scene import export_model, make_cone, make_quadrotor, make_sedan, scene_params

#: the package's data folder in this checkout (the scripts write the sources, not an installed copy)
DATA = Path(__file__).resolve().parent.parent / "matfly_core" / "data"


def build(out: Path = DATA) -> list[Path]:
    """Write the assets under ``out``; returns the paths written."""
    written = []
    with tempfile.TemporaryDirectory() as tmp:
        for name, mesh in (("sedan", make_sedan()), ("quadrotor", make_quadrotor()), ("cone", make_cone())):
            data = export_model(mesh, Path(tmp) / f"{name}.glb").read_bytes()
            path = out / "models" / f"{name}.glb"
            path.parent.mkdir(parents=True, exist_ok=True)
            atomic_write_bytes(path, data)
            written.append(path)
    path = out / "params" / "scene.json"
    path.parent.mkdir(parents=True, exist_ok=True)
    atomic_write_text(path, json.dumps(scene_params(), indent=2) + "\n")
    written.append(path)
    return written


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=DATA, help="folder to write into (default: matfly_core/data/)")
    args = parser.parse_args()
    for p in build(args.out):
        print(f"{p}  {p.stat().st_size} bytes")


if __name__ == "__main__":
    main()
