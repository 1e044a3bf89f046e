"""Export the procedural meshes and the scene figures into the package's data folder.

    .venv/bin/python assets/build_assets.py [--out matfly_core/data]

Writes (atomically, byte-for-byte reproducible) into ``matfly_core/data/``, which ships with
the library (read through :func:`matfly_core.common.resources.data_file`):
- ``models/sedan.glb``      the followed car (default colour), glTF axes (+Y up, +Z forward)
- ``models/quadrotor.glb`` the plus-configuration drone (rotor 1, red, at the front)
- ``models/cone.glb``      one traffic cone
- ``models/coupe.glb``, ``models/microcar.glb``  two cars made outside the book's body
  builder (plain trimesh hulls and cylinders, their own proportions: a 4.38 x 1.83 x 1.30 m
  sports coupe and a 2.70 x 1.66 x 1.55 m city microcar), the detector's test of "a car
  body it never trained on", and examples of a user's own model for ``fly --car-model``
- ``params/scene.json``    the gate table, the road figures, lane centres, car size

The library builds every mesh by code (:mod:`matfly_core.scenario.scene`); these files are for other
tools (Blender, a glTF viewer) and as an example of a model that ``World.load_model`` reads.
"""
from __future__ import annotations

import argparse
import json
import tempfile
from pathlib import Path

import numpy as np
import trimesh

from matfly_core.common.io import atomic_write_bytes, atomic_write_text
from matfly_core.scenario.scene import export_model, make_cone, make_quadrotor, make_sedan, scene_params

#: the package's data folder in this checkout (the scripts write the sources, not an installed copy)
DATA = Path(__file__).resolve().parent.parent / "matfly_core" / "data"


def _part(mesh: trimesh.Trimesh, rgb) -> trimesh.Trimesh:
    mesh.visual = trimesh.visual.ColorVisuals(mesh, face_colors=np.tile([*rgb, 255], (len(mesh.faces), 1)))
    return mesh


def _user_car(length: float, width: float, height: float, body_outline, cabin_outline, wheel_r: float,
              wheelbase: float, paint) -> trimesh.Trimesh:
    """A car from convex hulls: a body from a side outline (x, z) swept across the width, a
    glass cabin from a smaller outline, and cylinder wheels (x forward, y left, z up)."""
    def hull(outline, half_w):
        pts = [(x, sy * half_w * (1.0 if z < 0.6 * height else 0.92), z) for x, z in outline for sy in (-1, 1)]
        return trimesh.convex.convex_hull(np.array(pts))
    body = _part(hull(body_outline, width / 2), paint)
    cabin = _part(hull(cabin_outline, 0.80 * width / 2), (28, 34, 44))
    roof_pts = [(x, y * 0.97, z + 0.01) for x, y, z in np.asarray(cabin.vertices) if z >= height - 0.02]
    parts = [body, cabin]
    if len(roof_pts) >= 4:
        top = np.array(roof_pts)
        slab = np.vstack([top, top - [0, 0, 0.03]])
        parts.append(_part(trimesh.convex.convex_hull(slab), paint))
    for x in (-wheelbase / 2, wheelbase / 2):
        for y in (-1, 1):
            w = trimesh.creation.cylinder(radius=wheel_r, height=0.2, sections=14)
            w.apply_transform(trimesh.transformations.rotation_matrix(np.pi / 2, [1, 0, 0]))
            w.apply_translation((x, y * (width / 2 - 0.1), wheel_r))
            parts.append(_part(w, (20, 20, 22)))
    for y in (-1, 1):       # rear lights
        light = trimesh.creation.box(extents=(0.04, 0.32, 0.10))
        light.apply_translation((-length / 2 + 0.01, y * (width / 2 - 0.25), 0.62 * height))
        parts.append(_part(light, (210, 20, 24)))
    return trimesh.util.concatenate(parts)


def make_coupe(paint=(20, 110, 70)) -> trimesh.Trimesh:
    """A low sports coupe, 4.38 x 1.83 x 1.30 m (Audi TT size), fastback cabin."""
    L, H = 4.38, 1.30
    body = [(-2.19, 0.25), (2.19, 0.22), (2.19, 0.55), (1.6, 0.78), (-1.9, 0.86), (-2.19, 0.75)]
    cabin = [(-1.95, 0.80), (0.95, 0.78), (0.05, H), (-0.75, H), (-1.6, 0.95)]
    return _user_car(L, 1.83, H, body, cabin, 0.33, 2.50, paint)


def make_microcar(paint=(230, 120, 30)) -> trimesh.Trimesh:
    """A city microcar, 2.70 x 1.66 x 1.55 m (Smart fortwo size), one-box cabin."""
    L, H = 2.70, 1.55
    body = [(-1.35, 0.22), (1.35, 0.22), (1.35, 0.70), (1.05, 0.88), (-1.35, 0.92)]
    cabin = [(-1.30, 0.86), (0.95, 0.84), (0.35, H), (-1.22, H)]
    return _user_car(L, 1.66, H, body, cabin, 0.30, 1.87, paint)


def build(out: Path = DATA) -> list[Path]:
    """Write the assets under ``out``; returns the paths written."""
    written = []
    with tempfile.TemporaryDirectory() as tmp:
        for name, mesh in (("sedan", make_sedan()), ("quadrotor", make_quadrotor()), ("cone", make_cone()),
                           ("coupe", make_coupe()), ("microcar", make_microcar())):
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
