"""Procedural car bodies of real sizes, for a detector that must find any car.

The followed car of MAT-Fly is one sedan (a Skoda Octavia). A detector trained on it
alone learns that car, not cars. This module builds the body styles most cars on the road
have, each at the size of a real model (manufacturers' figures, rounded to 1 cm):

| body | real car | length x width x height (m) | wheelbase (m) |
|---|---|---|---|
| ``sedan`` | Skoda Octavia (the paper's car, :func:`~.scene.make_sedan`) | 4.70 x 1.80 x 1.45 | 2.68 |
| ``hatchback`` | Volkswagen Golf 8 | 4.28 x 1.79 x 1.46 | 2.62 |
| ``estate`` | Skoda Octavia Combi | 4.69 x 1.83 x 1.47 | 2.69 |
| ``suv`` | Toyota RAV4 (XA50) | 4.60 x 1.86 x 1.69 | 2.69 |
| ``pickup`` | Toyota Hilux double cab | 5.33 x 1.86 x 1.82 | 3.09 |

Each is built from the same closed, outward-wound parts as the sedan (a side-profile
prism for the lower body, a glass greenhouse with the roof in body colour, eight-sided
tyres with rims, lights, grille, number plates), about 300 triangles, in the car's local
frame: origin at the centre of the footprint on the ground, x forward, y left, z up.
A van is left out on purpose: the default world parks one beside the road as clutter,
and the detector's negative frames may hold it.

:func:`make_car` builds any of them in a body colour; :data:`BODIES` lists them.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike

from ..common.frames import rot_x, rot_z
from .world import World
from .scene import (_BLACK, _GLASS, _HEAD, _PLATE, _RIM, _TAIL, _TYRE, _Parts, _box, _check_rgb, _lathe,
                    _pick, _prism, _stack, make_sedan)

if TYPE_CHECKING:       # the bodies are trimesh meshes; trimesh is imported when one is made
    import trimesh

__all__ = ["CarBody", "BODY_SPECS", "BODIES", "make_car", "with_details", "body_size", "paint_body", "find_car_model",
           "load_car_model", "CAR_COLORS", "parse_car_color", "check_car_color"]

#: the book's named car colours, RGB 0-255 (the scenarios' blue, red and yellow; a white,
#: black and silver paint): the test conditions, ``fly --car-color``, sweeps
CAR_COLORS: dict[str, tuple[int, int, int]] = {
    "blue": (30, 80, 200), "red": (200, 30, 30), "yellow": (235, 200, 20),
    "white": (240, 240, 238), "black": (22, 22, 24), "silver": (175, 178, 182),
}


def parse_car_color(text: str) -> tuple[int, int, int]:
    """A colour name of :data:`CAR_COLORS` or ``"R,G,B"`` (whole numbers 0-255) -> (r, g, b);
    ValueError naming the text and what is allowed."""
    t = str(text).strip().lower()
    if t in CAR_COLORS:
        return CAR_COLORS[t]
    parts = t.strip("[]()").replace(" ", "").split(",")
    try:
        rgb = tuple(int(v) for v in parts)
    except ValueError:
        rgb = ()
    if len(rgb) != 3 or not all(0 <= v <= 255 for v in rgb):
        raise ValueError(f"car colour {text!r} must be R,G,B (each a whole number in 0..255) or one of "
                         f"{', '.join(CAR_COLORS)}")
    return rgb


def check_car_color(color: object, name: str = "car_color") -> tuple[int, int, int]:
    """``color`` as a car's body colour (r, g, b), each a whole number in 0..255 (a tuple,
    list or array of 3); ValueError naming ``name`` and the value otherwise."""
    ok = isinstance(color, (tuple, list, np.ndarray)) and len(color) == 3 and all(
        not isinstance(v, (bool, np.bool_)) and isinstance(v, (int, float, np.integer, np.floating))
        and np.isfinite(v) and 0 <= v <= 255 and float(v) == round(float(v)) for v in color)
    if not ok:
        raise ValueError(f"{name} must be 3 whole RGB values in 0..255, got {color!r}")
    return tuple(int(v) for v in color)


@dataclass(frozen=True)
class CarBody:
    """A body style: the real car it takes its size from and the shapes that make it.

    length, width, height: overall size, m. profile: the lower body's side outline (x, z),
    m, convex and counter-clockwise in the x-z plane. half_width: of the lower body, m.
    cabin_bottom / cabin_top: greenhouse rectangles ``(x_rear, x_front, half_width, z)``, m.
    wheel_x: rear and front axle positions, m; wheel_r, wheel_w: tyre radius and width, m.
    bed: pick-up load bed ``(x_rear, x_front, wall_height)``, m, or None.
    source: the real car whose figures these are.
    """

    name: str
    length: float
    width: float
    height: float
    profile: tuple[tuple[float, float], ...]
    half_width: float
    cabin_bottom: tuple[float, float, float, float]
    cabin_top: tuple[float, float, float, float]
    wheel_x: tuple[float, float]
    wheel_r: float
    wheel_w: float
    bed: tuple[float, float, float] | None = None
    source: str = ""


BODY_SPECS: dict[str, CarBody] = {
    "hatchback": CarBody(
        "hatchback", 4.28, 1.79, 1.46,
        profile=((-2.10, 0.21), (2.04, 0.21), (2.14, 0.40), (2.12, 0.62), (1.86, 0.78), (0.80, 0.91),
                 (-1.98, 0.99), (-2.14, 0.92), (-2.14, 0.38)),
        half_width=0.875, cabin_bottom=(-2.06, 0.86, 0.80, 0.88), cabin_top=(-1.88, -0.02, 0.68, 1.46),
        wheel_x=(-1.31, 1.31), wheel_r=0.32, wheel_w=0.21, source="Volkswagen Golf 8"),
    "estate": CarBody(
        "estate", 4.69, 1.83, 1.47,
        profile=((-2.28, 0.20), (2.22, 0.20), (2.345, 0.38), (2.33, 0.62), (2.05, 0.77), (0.95, 0.90),
                 (-2.15, 0.98), (-2.345, 0.90), (-2.345, 0.36)),
        half_width=0.895, cabin_bottom=(-2.25, 1.00, 0.81, 0.86), cabin_top=(-2.10, 0.12, 0.68, 1.47),
        wheel_x=(-1.345, 1.345), wheel_r=0.315, wheel_w=0.21, source="Skoda Octavia Combi"),
    "suv": CarBody(
        "suv", 4.60, 1.86, 1.69,
        profile=((-2.22, 0.30), (2.16, 0.30), (2.30, 0.50), (2.28, 0.80), (2.00, 0.99), (0.95, 1.09),
                 (-1.95, 1.13), (-2.30, 1.07), (-2.30, 0.48)),
        half_width=0.91, cabin_bottom=(-2.18, 0.98, 0.85, 1.05), cabin_top=(-2.00, 0.22, 0.74, 1.69),
        wheel_x=(-1.345, 1.345), wheel_r=0.36, wheel_w=0.24, source="Toyota RAV4 (XA50)"),
    "pickup": CarBody(
        "pickup", 5.33, 1.86, 1.82,
        profile=((-2.665, 0.36), (2.52, 0.36), (2.665, 0.56), (2.645, 0.86), (2.35, 1.03), (1.20, 1.10),
                 (-2.665, 1.10)),
        half_width=0.92, cabin_bottom=(-0.62, 1.20, 0.86, 1.08), cabin_top=(-0.55, 0.35, 0.74, 1.82),
        wheel_x=(-1.545, 1.545), wheel_r=0.38, wheel_w=0.25, bed=(-2.665, -0.66, 0.42),
        source="Toyota Hilux double cab"),
}

#: every body style, the paper's sedan first
BODIES: tuple[str, ...] = ("sedan",) + tuple(BODY_SPECS)


def body_size(body: str) -> tuple[float, float, float]:
    """(length, width, height) of a body style, m."""
    if body == "sedan":
        from .scene import SEDAN_SIZE
        return tuple(SEDAN_SIZE)
    return (_spec(body).length, _spec(body).width, _spec(body).height)


def _spec(body: str) -> CarBody:
    if body not in BODY_SPECS:
        raise ValueError(f"unknown car body {body!r}; allowed: {', '.join(BODIES)}")
    return BODY_SPECS[body]


def _rect(x0: float, x1: float, hw: float, z: float) -> np.ndarray:
    """A horizontal rectangle, counter-clockwise seen from above."""
    return np.array([[x0, -hw, z], [x1, -hw, z], [x1, hw, z], [x0, hw, z]])


def make_car(body: str = "sedan", color: ArrayLike = (30, 80, 200)) -> trimesh.Trimesh:
    """A low-poly car of body style ``body`` (:data:`BODIES`) painted ``color`` (RGB 0-255).

    ``"sedan"`` is :func:`matfly_core.scenario.scene.make_sedan` itself (the paper's car, byte for
    byte). Local frame: footprint centred on the origin, on the ground, x forward, y left,
    z up; every part is a closed outward-wound solid, so back faces may be culled."""
    if body == "sedan":
        return make_sedan(color)
    b = _spec(body)
    paint = _check_rgb(color, "car colour")
    p = _Parts()
    axes = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])   # u = x, v = z, w = -y
    V, F, _, _ = _prism(b.profile, -b.half_width, b.half_width, axes)
    p.add(V, F, paint)
    # greenhouse: glass all round, the roof in body colour
    V, F, S, _ = _stack([_rect(*b.cabin_bottom), _rect(*b.cabin_top)])
    p.add(V, F, _pick(S, {1: _GLASS, 2: tuple(paint)}, tuple(paint)))
    if b.bed is not None:       # pick-up bed: a dark floor inside four body-coloured walls
        x0, x1, wall = b.bed
        z0 = max(z for _, z in b.profile)
        t, hw = 0.06, b.half_width
        p.add(*_box((x0 + t, -hw + t, z0), (x1 - t, hw - t, z0 + 0.02))[:2], _BLACK)
        p.add(*_box((x0, -hw, z0), (x1, -hw + t, z0 + wall))[:2], paint)
        p.add(*_box((x0, hw - t, z0), (x1, hw, z0 + wall))[:2], paint)
        p.add(*_box((x0, -hw + t, z0), (x0 + t, hw - t, z0 + wall))[:2], paint)
        p.add(*_box((x1 - t, -hw + t, z0), (x1, hw - t, z0 + wall))[:2], paint)
    for sx in b.wheel_x:
        for sy in (-1, 1):
            V, F, S, _ = _lathe(8, [(b.wheel_r, -b.wheel_w / 2), (b.wheel_r, b.wheel_w / 2),
                                    (0.62 * b.wheel_r, b.wheel_w / 2 + 1e-4)], phase=np.pi / 8)
            R = rot_x(-np.pi / 2) if sy > 0 else rot_z(np.pi) @ rot_x(-np.pi / 2)
            T = np.eye(4)
            T[:3, :3] = R
            T[:3, 3] = (sx, sy * (b.width / 2 - b.wheel_w / 2 - 1e-4), b.wheel_r * np.cos(np.pi / 8))
            p.add(V, F, _pick(S, {3: _RIM}, _TYRE), T)
    # lights, grille and plates on the front and rear faces of the profile
    xf = max(x for x, _ in b.profile) + 0.005
    xr = min(x for x, _ in b.profile) - 0.005
    zb = min(z for _, z in b.profile)
    for sy in (-1, 1):
        y0, y1 = sorted((sy * 0.50, sy * (b.half_width - 0.10)))
        p.add(*_box((xf - 0.17, y0, zb + 0.35), (xf, y1, zb + 0.46))[:2], _HEAD)
        p.add(*_box((xr, y0, zb + 0.50), (xr + 0.15, y1, zb + 0.64))[:2], _TAIL)
    p.add(*_box((xf - 0.15, -0.42, zb + 0.24), (xf, 0.42, zb + 0.38))[:2], _BLACK)
    p.add(*_box((xf - 0.10, -0.26, zb + 0.07), (xf, 0.26, zb + 0.19))[:2], _PLATE)
    p.add(*_box((xr, -0.26, zb + 0.24), (xr + 0.05, 0.26, zb + 0.36))[:2], _PLATE)
    return p.mesh()


#: colours of the under-car details: the underbody in the shadow and the plastic of the rear bumper
_UNDERBODY = (14, 14, 16)
_BUMPER = (38, 38, 42)


def _outline(body: str) -> tuple[tuple[tuple[float, float], ...], float]:
    """The lower body's side profile (x, z) and half width of a body style, m."""
    if body == "sedan":
        from .scene import _BODY_HALF_WIDTH, _BODY_PROFILE
        return tuple(_BODY_PROFILE), _BODY_HALF_WIDTH
    b = _spec(body)
    return b.profile, b.half_width


def with_details(mesh: trimesh.Trimesh, body: str) -> trimesh.Trimesh:
    """The car ``mesh`` of body style ``body`` with what a photograph of a car shows under
    and behind it: a dark underbody box (from 6 cm above the road to the body's floor,
    inset 30 cm front and back and 15 cm each side: the gap under the car is dark seen
    from behind or at an angle) and the dark plastic of the rear bumper (the lowest 12 cm
    of the rear face, 1 cm proud of it). Both are closed boxes, so culling stays safe."""
    profile, hw = _outline(body)
    xs = [x for x, _ in profile]
    zb = min(z for _, z in profile)
    xr, xf = min(xs), max(xs)
    p = _Parts()
    p.add(*_box((xr + 0.30, -hw + 0.15, 0.06), (xf - 0.30, hw - 0.15, zb + 0.01))[:2], _UNDERBODY)
    p.add(*_box((xr - 0.012, -hw + 0.02, zb), (xr + 0.10, hw - 0.02, zb + 0.12))[:2], _BUMPER)
    extra = p.mesh()
    import trimesh
    fc = np.vstack([np.asarray(mesh.visual.face_colors), np.asarray(extra.visual.face_colors)])
    m = trimesh.Trimesh(np.vstack([mesh.vertices, extra.vertices]),
                        np.vstack([mesh.faces, extra.faces + len(mesh.vertices)]), process=False)
    m.visual = trimesh.visual.ColorVisuals(m, face_colors=fc)
    return m


def paint_body(mesh: trimesh.Trimesh, color: ArrayLike) -> trimesh.Trimesh:
    """A copy of a car mesh whose body colour (the face colour covering the most surface)
    is replaced by ``color`` (RGB 0-255); glass, tyres and lights keep theirs."""
    import trimesh
    c = _check_rgb(color, "car colour")
    m = mesh.copy()
    fc = np.asarray(m.visual.face_colors).copy()
    keys = fc[:, :3].astype(np.int64) @ np.array([65536, 256, 1])
    uniq, inv = np.unique(keys, return_inverse=True)
    area = np.bincount(inv, weights=m.area_faces, minlength=len(uniq))
    fc[inv == int(np.argmax(area)), :3] = np.round(c).astype(np.uint8)
    m.visual = trimesh.visual.ColorVisuals(m, face_colors=fc)
    return m


def find_car_model(path: str):
    """The model file ``path`` as a Path: as given when it exists, else a bare file name
    shipped in ``data/models`` (``coupe.glb``, ``microcar.glb``, ``sedan.glb``). ValueError
    when neither exists."""
    from pathlib import Path
    p = Path(path)
    if p.is_file():
        return p
    if not p.is_absolute() and len(p.parts) == 1:
        from ..common.resources import data_file
        shipped = data_file(f"models/{p.name}")
        if shipped.is_file():
            return shipped
    raise ValueError(f"car model file {str(path)!r} does not exist")


def load_car_model(world: World, name: str, path: str, length_m: float | None = None,
                   color: ArrayLike | None = None) -> int:
    """Put a user's car model (glTF/GLB/OBJ/STL/PLY through trimesh) in place of the world's
    object ``name`` (same pose, kind "car"), scaled so its length is ``length_m`` (m; None:
    the file's own size) and, when ``color`` is given, its body repainted
    (:func:`paint_body`). Returns the car's object id. ValueError for a missing or
    unreadable file."""
    p = find_car_model(path)
    pose = world.pose(name) if name in world else None
    if name in world:
        world.remove(name)
    oid = world.load_model(name, p, pose, length_m=length_m, kind="car")
    if color is not None:
        import trimesh
        obj = world.object(name)
        m = obj.mesh.copy()
        m.visual = trimesh.visual.ColorVisuals(m, face_colors=np.c_[obj.colors, np.full(len(obj.colors), 255, np.uint8)])
        world.replace(name, paint_body(m, color), closed=False)
    return oid
