"""The object-tracking world of MAT-Fly, built procedurally from low-poly meshes.

Everything here is made by code from a handful of closed primitives (boxes, prisms,
lathed solids) with one RGB colour per face, so the numpy renderer stays fast: the whole
default world is about 2,300 triangles. Frames follow DESIGN.md: world X along the road,
Y to the left, Z up, metres.

- :data:`GATES`: the three ISO double-lane-change cone gates (matfly-facts.md, "The scene").
- :data:`ROAD`: the road's extent, lanes and markings.
- :func:`make_sedan`, :func:`make_cone`, :func:`make_quadrotor`, :func:`make_tree`,
  :func:`make_building`: mesh builders (local frames documented on each).
- :func:`add_car`: put a sedan into a world.
- :func:`build_default_world` (also :func:`default_world`): ground, road, lane markings, cones,
  seeded roadside clutter (trees, buildings, guard rails, parked trailer/container/van), sky
  and sun, and the car.
- :func:`export_model`: write a mesh as glTF/GLB (+Y up, as glTF wants) or OBJ (+Z up).
"""
from __future__ import annotations

from dataclasses import asdict, dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike

from ..common.frames import rot_x, rot_z
from .mesh import ColouredMesh, signed_volume
from .world import Sky, World

if TYPE_CHECKING:        # the public builders return trimesh meshes; trimesh is imported when one is made
    import trimesh

__all__ = [
    "Gate", "GATES", "RoadSpec", "ROAD", "SEDAN_SIZE", "CONE_HEIGHT", "CONE_SPACING",
    "make_sedan", "make_cone", "make_quadrotor", "make_tree", "make_building",
    "add_car", "cone_positions", "build_default_world", "default_world", "export_model", "scene_params",
]


# --------------------------------------------------------------------------- figures
@dataclass(frozen=True)
class Gate:
    """One cone gate of the ISO double lane change.

    x_from, x_to: start and end of the gate along the road (world x, m).
    y_centre: lateral position of the gate centre (world y, m; + is to the left).
    width: distance between the two cone rows (m).
    """

    x_from: float
    x_to: float
    y_centre: float
    width: float

    @property
    def length(self) -> float:
        """Gate length along x (m)."""
        return self.x_to - self.x_from

    @property
    def y_left(self) -> float:
        """Left cone row (larger y), m."""
        return self.y_centre + self.width / 2

    @property
    def y_right(self) -> float:
        """Right cone row (smaller y), m."""
        return self.y_centre - self.width / 2

    def contains(self, x: float, y: float) -> bool:
        """True when the point (x, y) (m) lies inside the gate's rectangle."""
        return bool(self.x_from <= x <= self.x_to and self.y_right <= y <= self.y_left)


#: The three gates: entry lane, offset lane (3.5 m to the left), exit lane.
GATES: tuple[Gate, ...] = (
    Gate(143.408, 158.408, 0.0, 2.72),
    Gate(188.408, 213.408, 3.5, 2.92),
    Gate(238.408, 268.408, 0.0, 3.12),
)


@dataclass(frozen=True)
class RoadSpec:
    """The straight two-lane road along +X.

    x_from, x_to: road ends (m). y_right, y_left: road edges (m).
    lane_centres: y of the start lane and of the offset lane (m).
    z: height of the asphalt above the ground (m); marking_z: height of the paint (m).
    line_width: width of the painted lines (m); dash, dash_period: centre-line dash
    length and repeat distance (m); edge_inset: distance of the edge lines' centres from
    the road edges (m).
    """

    x_from: float = -50.0
    x_to: float = 650.0
    y_right: float = -1.9
    y_left: float = 5.6
    lane_centres: tuple[float, float] = (0.0, 3.5)
    z: float = 0.02
    marking_z: float = 0.03
    line_width: float = 0.15
    dash: float = 4.0
    dash_period: float = 14.0
    edge_inset: float = 0.2

    @property
    def width(self) -> float:
        return self.y_left - self.y_right

    @property
    def y_centre(self) -> float:
        return (self.y_left + self.y_right) / 2

    @property
    def centre_line_y(self) -> float:
        """The dashed line between the two lanes (midway between the lane centres)."""
        return float(np.mean(self.lane_centres))


ROAD = RoadSpec()
#: Length, width, height of the sedan (m), Skoda Octavia size.
SEDAN_SIZE = (4.70, 1.80, 1.45)
#: Height (m) of a traffic cone and the largest spacing (m) of the cones along a gate edge.
CONE_HEIGHT = 0.70
CONE_SPACING = 5.0

# Keep-out zones for the clutter (m): distance of anything from the road centre line, a
# clear disc around the parked car (the hemisphere of radius 15 m of frame acquisition),
# and the area where the ESP-off car leaves the road (stops near x = 313.8 m, 5 m aside).
_CLEAR_OF_ROAD = 6.5
_CLEAR_RADIUS_AT_ORIGIN = 24.0
_ESP_OFF_ZONE = (255.0, 340.0, 14.0)  # x_from, x_to, half-width about the road centre

#: Direction towards the sun in the default world (normalised by Sky): behind-left of the
#: drone's start view, so the followed car's rear is lit.
DEFAULT_SUN = (-0.40, 0.35, 0.85)

# Colours (RGB)
_ASPHALT = np.array([62, 62, 66])
_PAINT = (235, 235, 228)
_CONE_ORANGE = (245, 100, 20)
_CONE_WHITE = (240, 240, 240)
_GLASS = (32, 40, 52)
_TYRE = (22, 22, 24)
_RIM = (150, 152, 158)
_HEAD = (235, 232, 205)
_TAIL = (200, 18, 22)
_BLACK = (28, 28, 30)
_PLATE = (225, 225, 220)


# --------------------------------------------------------------------------- primitives
def _stack(rings: list[np.ndarray]) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Closed surface through stacked rings.

    Each ring is (k, 3), all with the same k, ordered counter-clockwise when seen from the
    side of the *last* ring (looking back along the stacking direction); a ring of one
    point is an apex (allowed first or last). Rings with k >= 3 at the ends get flat caps
    (fan triangulation: the ring must be convex). Returns vertices, faces (outward), the
    section of each face (0 = first cap, i = band between ring i-1 and ring i, len(rings) =
    last cap) and the edge index of each face inside its band (0 for caps).
    """
    rings = [np.atleast_2d(np.asarray(r, dtype=float)) for r in rings]
    k = max(len(r) for r in rings)
    starts = np.cumsum([0] + [len(r) for r in rings])
    V = np.vstack(rings)
    faces, section, edge = [], [], []
    first, last = rings[0], rings[-1]
    if len(first) >= 3:  # bottom cap, seen from outside (against the stacking direction)
        for j in range(1, k - 1):
            faces.append((0, j + 1, j)); section.append(0); edge.append(0)
    for i in range(len(rings) - 1):
        a, b = starts[i], starts[i + 1]
        na, nb = len(rings[i]), len(rings[i + 1])
        for j in range(k):
            j1 = (j + 1) % k
            if na == 1:
                faces.append((a, b + j1, b + j))
            elif nb == 1:
                faces.append((a + j, a + j1, b))
            else:
                faces.append((a + j, a + j1, b + j1)); section.append(i + 1); edge.append(j)
                faces.append((a + j, b + j1, b + j))
            section.append(i + 1); edge.append(j)
    if len(last) >= 3:
        s = starts[-2]
        for j in range(1, k - 1):
            faces.append((s, s + j, s + j + 1)); section.append(len(rings)); edge.append(0)
    return V, np.asarray(faces, dtype=np.int64), np.asarray(section), np.asarray(edge)


def _ngon(n: int, r: float, z: float, phase: float = 0.0) -> np.ndarray:
    """Regular n-gon of circumradius r at height z, counter-clockwise from above."""
    a = phase + 2 * np.pi * np.arange(n) / n
    return np.c_[r * np.cos(a), r * np.sin(a), np.full(n, z)]


def _lathe(n: int, profile: list[tuple[float, float]], phase: float = 0.0):
    """Solid of revolution about +z with n sides; profile = [(radius, z), ...] bottom to top
    (radius 0 at an end makes an apex)."""
    rings = [np.array([[0.0, 0.0, z]]) if r == 0 else _ngon(n, r, z, phase) for r, z in profile]
    return _stack(rings)


def _prism(poly: ArrayLike, w0: float, w1: float, axes: ArrayLike = np.eye(3)):
    """Convex polygon poly (k, 2) in the local (u, v) plane, counter-clockwise, extruded
    along w from w0 to w1 (w0 < w1); ``axes`` (3x3 rotation) has the world images of u, v, w
    as columns."""
    poly = np.asarray(poly, dtype=float)
    rings = [np.c_[poly, np.full(len(poly), w)] for w in (w0, w1)]
    V, F, S, E = _stack(rings)
    return V @ np.asarray(axes, dtype=float).T, F, S, E


def _box(lo: ArrayLike, hi: ArrayLike):
    """Axis-aligned box from corner lo to corner hi (m); sections 0 bottom, 1 sides, 2 top;
    side edges 0: -y face, 1: +x, 2: +y, 3: -x."""
    lo, hi = np.asarray(lo, dtype=float), np.asarray(hi, dtype=float)
    rect = [(lo[0], lo[1]), (hi[0], lo[1]), (hi[0], hi[1]), (lo[0], hi[1])]
    return _prism(rect, lo[2], hi[2])


class _Parts:
    """Collects disjoint parts (vertices, faces, per-face colours) into one mesh."""

    def __init__(self) -> None:
        self.V: list[np.ndarray] = []
        self.F: list[np.ndarray] = []
        self.C: list[np.ndarray] = []
        self.n = 0

    def add(self, V: ArrayLike, F: ArrayLike, colors: ArrayLike, T: ArrayLike | None = None,
            closed: bool = True) -> None:
        V = np.asarray(V, dtype=float)
        F = np.asarray(F, dtype=np.int64)
        if T is not None:
            T = np.asarray(T, dtype=float)
            V = V @ T[:3, :3].T + T[:3, 3]
        if closed and signed_volume(V, F) < 0:
            raise AssertionError("a closed part is wound inwards")  # a builder bug
        C = np.asarray(colors, dtype=float)
        if C.ndim == 1:
            C = np.tile(C, (len(F), 1))
        self.V.append(V)
        self.F.append(F + self.n)
        self.C.append(np.clip(np.round(C), 0, 255).astype(np.uint8))
        self.n += len(V)

    def coloured(self) -> ColouredMesh:
        """The parts as one of the book's meshes (no trimesh import)."""
        return ColouredMesh(np.vstack(self.V), np.vstack(self.F), np.vstack(self.C))

    def mesh(self) -> trimesh.Trimesh:
        """The parts as one ``trimesh.Trimesh`` (the same vertices, faces and face colours)."""
        return self.coloured().to_trimesh()


def _pick(sections: np.ndarray, palette: dict[int, tuple], default: tuple) -> np.ndarray:
    """Per-face colours chosen by section number."""
    return np.array([palette.get(int(s), default) for s in sections], dtype=float)


def _T(x: float = 0.0, y: float = 0.0, z: float = 0.0, yaw: float = 0.0) -> np.ndarray:
    T = np.eye(4)
    T[:3, :3] = rot_z(yaw)
    T[:3, 3] = (x, y, z)
    return T


def _check_rgb(color: ArrayLike, what: str) -> np.ndarray:
    c = np.asarray(color, dtype=float).reshape(-1)
    if c.shape != (3,) or not np.all(np.isfinite(c)) or np.any(c < 0) or np.any(c > 255):
        raise ValueError(f"{what} must be 3 RGB values in 0..255, got {color!r}")
    return c


# --------------------------------------------------------------------------- the car
# Side profile of the lower body (x, z), counter-clockwise in the x-z plane (convex).
_BODY_PROFILE = [(-2.28, 0.20), (2.22, 0.20), (2.35, 0.38), (2.33, 0.62), (2.05, 0.77),
                 (0.95, 0.90), (-1.50, 0.96), (-2.25, 0.93), (-2.35, 0.86), (-2.35, 0.36)]
_BODY_HALF_WIDTH = 0.88
_WHEEL_X, _WHEEL_R, _WHEEL_W = 1.34, 0.315, 0.21


def make_sedan(color: ArrayLike = (30, 80, 200)) -> trimesh.Trimesh:
    """A low-poly sedan of Skoda Octavia size (4.70 x 1.80 x 1.45 m), about 300 triangles.

    Local frame: origin at the centre of the footprint on the ground, x forward, y left,
    z up. Parts: lower body and roof in ``color`` (RGB 0-255), dark glass cabin, four
    tyres with grey rims, head lights, tail lights, grille and number plates. Each part is
    a closed, outward-wound solid, so back-face culling is safe on the whole mesh.
    """
    return _sedan(color).to_trimesh()


def _sedan(color: ArrayLike) -> ColouredMesh:
    """:func:`make_sedan` as the book's own mesh."""
    body = _check_rgb(color, "car colour")
    p = _Parts()
    # lower body: the side profile extruded across the car (u = x, v = z, w = -y)
    axes = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])
    V, F, _, _ = _prism(_BODY_PROFILE, -_BODY_HALF_WIDTH, _BODY_HALF_WIDTH, axes)
    p.add(V, F, body)
    # cabin (greenhouse): from the belt line to the roof, glass all round, roof in body colour
    bottom = np.array([[-1.75, -0.80, 0.86], [1.00, -0.80, 0.86], [1.00, 0.80, 0.86], [-1.75, 0.80, 0.86]])
    top = np.array([[-0.95, -0.66, 1.45], [0.12, -0.66, 1.45], [0.12, 0.66, 1.45], [-0.95, 0.66, 1.45]])
    V, F, S, _ = _stack([bottom, top])
    p.add(V, F, _pick(S, {1: _GLASS, 2: tuple(body)}, tuple(body)))
    # tyres: an 8-sided drum along y with a rim disc on the outer face
    for sx in (-1, 1):
        for sy in (-1, 1):
            V, F, S, _ = _lathe(8, [(_WHEEL_R, -_WHEEL_W / 2), (_WHEEL_R, _WHEEL_W / 2),
                                    (0.62 * _WHEEL_R, _WHEEL_W / 2 + 1e-4)], phase=np.pi / 8)
            R = rot_x(-np.pi / 2) if sy > 0 else rot_z(np.pi) @ rot_x(-np.pi / 2)
            T = np.eye(4)
            T[:3, :3] = R
            T[:3, 3] = (sx * _WHEEL_X, sy * (SEDAN_SIZE[1] / 2 - _WHEEL_W / 2 - 1e-4),
                         _WHEEL_R * np.cos(np.pi / 8))  # flat bottom on the ground
            p.add(V, F, _pick(S, {3: _RIM}, _TYRE), T)
    # lights, grille, number plates
    for sy in (-1, 1):
        y0, y1 = sorted((sy * 0.50, sy * 0.78))
        p.add(*_box((2.18, y0, 0.55), (2.345, y1, 0.66))[:2], _HEAD)
        p.add(*_box((-2.355, y0, 0.70), (-2.20, y1, 0.84))[:2], _TAIL)
    p.add(*_box((2.20, -0.42, 0.44), (2.355, 0.42, 0.58))[:2], _BLACK)
    p.add(*_box((2.25, -0.26, 0.27), (2.355, 0.26, 0.39))[:2], _PLATE)
    p.add(*_box((-2.352, -0.26, 0.44), (-2.30, 0.26, 0.56))[:2], _PLATE)
    return p.coloured()


def add_car(world: World, name: str = "car", color: ArrayLike = (30, 80, 200),
            pose: ArrayLike | None = None) -> int:
    """Add a sedan of body colour ``color`` named ``name`` (kind "car") at ``pose``
    (4x4 world-from-car, default: at the origin facing +X); returns its object id."""
    return world.add(name, _sedan(color), pose, kind="car", closed=True)


# --------------------------------------------------------------------------- props
def make_cone(height: float = CONE_HEIGHT) -> trimesh.Trimesh:
    """A traffic cone, 16 triangles: orange, with a white band; three-sided so it stays
    low-poly (a flat face looks back along -x). Local frame: base centre on the ground."""
    return _cone(height).to_trimesh()


def _cone(height: float = CONE_HEIGHT) -> ColouredMesh:
    """:func:`make_cone` as the book's own mesh."""
    if not (np.isfinite(height) and height > 0):
        raise ValueError(f"cone height must be a positive length in metres, got {height!r}")
    r = 0.26 * height
    V, F, S, _ = _lathe(3, [(r, 0.0), (r * 0.5, 0.5 * height), (r * 0.32, 0.68 * height), (0.0, height)])
    p = _Parts()
    p.add(V, F, _pick(S, {2: _CONE_WHITE}, _CONE_ORANGE))
    return p.coloured()


def make_tree(rng: np.random.Generator, conifer: bool | None = None) -> trimesh.Trimesh:
    """A low-poly tree (16 or 18 triangles): a three-sided trunk and a five-sided crown,
    a pointed one (conifer) or a double pyramid (broadleaf), in a green drawn from ``rng``.
    Local frame: trunk foot at the origin."""
    return _tree(rng, conifer).to_trimesh()


def _tree(rng: np.random.Generator, conifer: bool | None = None) -> ColouredMesh:
    """:func:`make_tree` as the book's own mesh (the same draws from ``rng``)."""
    if conifer is None:
        conifer = bool(rng.random() < 0.4)
    p = _Parts()
    trunk_h = rng.uniform(1.4, 2.6)
    V, F, _, _ = _lathe(3, [(0.22, 0.0), (0.18, trunk_h + 0.6)], phase=rng.uniform(0, 2 * np.pi))
    p.add(V, F, (95 + rng.integers(-12, 12), 70 + rng.integers(-10, 10), 45))
    green = np.array([rng.uniform(40, 95), rng.uniform(95, 150), rng.uniform(30, 70)])
    if conifer:
        green *= 0.75
        R, H = rng.uniform(1.6, 2.6), rng.uniform(6.0, 11.0)
        V, F, S, _ = _lathe(5, [(R, trunk_h), (0.0, trunk_h + H)], phase=rng.uniform(0, 2 * np.pi))
    else:
        R, H = rng.uniform(2.0, 3.4), rng.uniform(4.0, 6.5)
        V, F, S, _ = _lathe(5, [(0.0, trunk_h - 0.3), (R, trunk_h + 0.45 * H), (0.0, trunk_h + H)],
                            phase=rng.uniform(0, 2 * np.pi))
    facets = green * rng.uniform(0.88, 1.1, size=(len(F), 1))
    p.add(V, F, facets)
    return p.coloured()


_WALLS = [(228, 220, 200), (238, 236, 230), (200, 196, 188), (176, 92, 70), (232, 214, 150),
          (170, 180, 175)]
_ROOFS = [(140, 50, 40), (80, 80, 86), (110, 75, 55), (60, 64, 72)]


def make_building(rng: np.random.Generator) -> trimesh.Trimesh:
    """A house (gabled, 16 triangles) or a flat-roofed hall (12 triangles) with sizes and
    colours drawn from ``rng``. Local frame: footprint centred on the origin, long side
    along x."""
    return _building(rng).to_trimesh()


def _building(rng: np.random.Generator) -> ColouredMesh:
    """:func:`make_building` as the book's own mesh (the same draws from ``rng``)."""
    wall = np.array(_WALLS[rng.integers(len(_WALLS))], dtype=float)
    roof = _ROOFS[rng.integers(len(_ROOFS))]
    p = _Parts()
    if rng.random() < 0.6:  # house: pentagon (y, z) extruded along x (u = y, v = z, w = x)
        L, W, h = rng.uniform(9, 16), rng.uniform(7, 10), rng.uniform(3.0, 6.0)
        ridge = h + rng.uniform(2.0, 3.5)
        pent = [(-W / 2, 0), (W / 2, 0), (W / 2, h), (0, ridge), (-W / 2, h)]
        axes = np.array([[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])
        V, F, S, E = _prism(pent, -L / 2, L / 2, axes)
        C = np.array([roof if (s == 1 and e in (2, 3)) else wall * (0.93 if s == 1 else 1.0)
                      for s, e in zip(S, E)], dtype=float)
    else:  # hall
        L, W, h = rng.uniform(18, 32), rng.uniform(10, 18), rng.uniform(5, 8)
        V, F, S, _ = _box((-L / 2, -W / 2, 0), (L / 2, W / 2, h))
        C = _pick(S, {2: roof}, tuple(wall))
    p.add(V, F, C)
    return p.coloured()


def make_quadrotor(arm: float = 0.23) -> trimesh.Trimesh:
    """The quad-rotor in plus configuration, for the viewer (about 250 triangles).

    Body frame: x forward, y left, z up, origin at the centre of mass. Two crossed arms of
    half-length ``arm`` (m) along x and y, a rotor disc at each tip; rotor 1 (+x, the front)
    is red so the heading shows, the others dark grey; a small camera under the nose.
    """
    return _quadrotor(arm).to_trimesh()


def _quadrotor(arm: float = 0.23) -> ColouredMesh:
    """:func:`make_quadrotor` as the book's own mesh (what the viewer draws)."""
    if not (np.isfinite(arm) and arm > 0):
        raise ValueError(f"arm must be a positive length in metres, got {arm!r}")
    p = _Parts()
    p.add(*_box((-0.07, -0.07, -0.03), (0.07, 0.07, 0.03))[:2], (60, 62, 70))
    p.add(*_box((-arm, -0.012, -0.008), (arm, 0.012, 0.008))[:2], (40, 40, 44))
    p.add(*_box((-0.012, -arm, -0.012), (0.012, arm, 0.004))[:2], (40, 40, 44))
    rotor_r = 0.45 * arm
    for i, (x, y) in enumerate([(arm, 0), (0, arm), (-arm, 0), (0, -arm)]):
        V, F, _, _ = _lathe(6, [(0.02, 0.0), (0.02, 0.035)])
        p.add(V, F, (30, 30, 32), _T(x, y))
        V, F, _, _ = _lathe(12, [(rotor_r, 0.035), (rotor_r, 0.042)])
        p.add(V, F, (220, 30, 30) if i == 0 else (70, 70, 78), _T(x, y))
    p.add(*_box((0.05, -0.02, -0.06), (0.09, 0.02, -0.025))[:2], (20, 20, 22))
    return p.coloured()


def cone_positions(gates: tuple[Gate, ...] = GATES, spacing: float = CONE_SPACING) -> np.ndarray:
    """(N, 2) x, y (m) of the cones: both edges of every gate, at both ends and evenly
    in between, at most ``spacing`` apart."""
    out = []
    for g in gates:
        n = int(np.ceil(g.length / spacing - 1e-9)) + 1
        xs = np.linspace(g.x_from, g.x_to, n)
        for y in (g.y_right, g.y_left):
            out.extend((x, y) for x in xs)
    return np.asarray(out, dtype=float)


# --------------------------------------------------------------------------- ground, road
_GROUND_X = np.array([-400, -260, -160, -100, -50, 0, 50, 100, 150, 200, 250, 300, 350, 400,
                      450, 500, 550, 600, 650, 720, 820, 1000], dtype=float)
_GROUND_Y = np.array([-400, -190, -85, -36, -12, 16, 40, 89, 194, 400], dtype=float)


def _ground(rng: np.random.Generator) -> ColouredMesh:
    """Grass: a tensor grid of tiles (no T-junctions), each a seeded mix of greens and
    browns; tiles grow away from the road."""
    p = _Parts()
    X, Y = np.meshgrid(_GROUND_X, _GROUND_Y, indexing="ij")
    nx, ny = X.shape
    V = np.c_[X.ravel(), Y.ravel(), np.zeros(X.size)]
    idx = np.arange(X.size).reshape(nx, ny)
    a, b = idx[:-1, :-1].ravel(), idx[1:, :-1].ravel()
    c, d = idx[1:, 1:].ravel(), idx[:-1, 1:].ravel()
    F = np.vstack([np.c_[a, b, c], np.c_[a, c, d]])
    n = len(a)
    grass = np.array([88, 128, 56], dtype=float)
    dry = np.array([128, 120, 70], dtype=float)
    t = rng.beta(1.6, 4.0, size=n)[:, None]
    tile = (grass * (1 - t) + dry * t) * rng.uniform(0.86, 1.1, size=(n, 1))
    C = np.vstack([tile, tile * rng.uniform(0.985, 1.015, size=(n, 1))])
    p.add(V, F, C, closed=False)
    return p.coloured()


def _quads(rects: list[tuple[float, float, float, float]], z: float) -> tuple[np.ndarray, np.ndarray]:
    """Upward-facing rectangles (x0, x1, y0, y1) at height z."""
    V, F = [], []
    for i, (x0, x1, y0, y1) in enumerate(rects):
        V += [(x0, y0, z), (x1, y0, z), (x1, y1, z), (x0, y1, z)]
        F += [(4 * i, 4 * i + 1, 4 * i + 2), (4 * i, 4 * i + 2, 4 * i + 3)]
    return np.asarray(V, dtype=float), np.asarray(F, dtype=np.int64)


def _road(rng: np.random.Generator, road: RoadSpec = ROAD) -> ColouredMesh:
    """Asphalt in 50 m slabs of slightly varying grey."""
    xs = np.arange(road.x_from, road.x_to + 1e-9, 50.0)
    rects = [(x0, x1, road.y_right, road.y_left) for x0, x1 in zip(xs[:-1], xs[1:])]
    V, F = _quads(rects, road.z)
    shade = np.repeat(rng.uniform(0.92, 1.08, size=len(rects)), 2)[:, None]
    p = _Parts()
    p.add(V, F, _ASPHALT * shade, closed=False)
    return p.coloured()


def _lane_markings(road: RoadSpec = ROAD) -> ColouredMesh:
    """Dashed centre line and solid edge lines (100 m strips)."""
    hw = road.line_width / 2
    rects = []
    for x0 in np.arange(road.x_from, road.x_to - road.dash + 1e-9, road.dash_period):
        rects.append((x0, x0 + road.dash, road.centre_line_y - hw, road.centre_line_y + hw))
    xs = np.linspace(road.x_from, road.x_to, 8)
    for y in (road.y_right + road.edge_inset, road.y_left - road.edge_inset):
        rects += [(x0, x1, y - hw, y + hw) for x0, x1 in zip(xs[:-1], xs[1:])]
    V, F = _quads(rects, road.marking_z)
    p = _Parts()
    p.add(V, F, _PAINT, closed=False)
    return p.coloured()


# --------------------------------------------------------------------------- clutter
class _Placer:
    """Rejection sampling of footprint discs that keep off the road, out of the clear disc
    at the origin and the ESP-off zone, and off each other."""

    def __init__(self, rng: np.random.Generator, road: RoadSpec = ROAD) -> None:
        self.rng, self.road = rng, road
        self.taken: list[tuple[float, float, float]] = []

    def free(self, x: float, y: float, r: float) -> bool:
        road = self.road
        if abs(y - road.y_centre) < _CLEAR_OF_ROAD + r:
            return False
        if np.hypot(x, y) < _CLEAR_RADIUS_AT_ORIGIN + r:
            return False
        x0, x1, half = _ESP_OFF_ZONE
        if x0 - r < x < x1 + r and abs(y - road.y_centre) < half + r:
            return False
        return all(np.hypot(x - a, y - b) >= r + s + 1.0 for a, b, s in self.taken)

    def place(self, r: float, x_range: tuple[float, float], off_range: tuple[float, float],
              tries: int = 200) -> tuple[float, float] | None:
        """A free spot at a lateral distance in ``off_range`` from the road centre, either
        side; None if none found."""
        for _ in range(tries):
            x = self.rng.uniform(*x_range)
            off = self.rng.uniform(*off_range) * self.rng.choice((-1.0, 1.0))
            y = self.road.y_centre + off
            if self.free(x, y, r):
                self.taken.append((x, y, r))
                return x, y
        return None

    def reserve(self, x: float, y: float, r: float) -> None:
        self.taken.append((x, y, r))


def _rails(road: RoadSpec = ROAD) -> tuple[ColouredMesh, list[tuple[float, float, float, float]]]:
    """Two guard rails (a beam on three-sided posts): one on the left before the gates, one
    on the right after them. Returns the mesh and the rails' rectangles (x0, x1, y0, y1)."""
    p = _Parts()
    spans = [(30.0, 130.0, road.y_left + 2.6), (370.0, 520.0, road.y_right - 2.6)]
    rects = []
    for x0, x1, y in spans:
        for a, b in zip(np.linspace(x0, x1, 4)[:-1], np.linspace(x0, x1, 4)[1:]):
            p.add(*_box((a, y - 0.06, 0.45), (b, y + 0.06, 0.78))[:2], (185, 188, 192))
        for x in np.linspace(x0, x1, int(round((x1 - x0) / 20.0)) + 1):
            V, F, _, _ = _lathe(3, [(0.09, 0.0), (0.09, 0.72)])
            p.add(V, F, (120, 112, 100), _T(x, y + np.sign(y - road.y_centre) * 0.1))
        rects.append((x0, x1, y - 0.3, y + 0.3))
    return p.coloured(), rects


_VAN_COLOURS = [(236, 236, 232), (185, 40, 34), (222, 182, 40), (150, 152, 158), (60, 118, 72),
                (240, 120, 20)]


def _far_from(color: np.ndarray, palette: list[tuple[int, int, int]], min_dist: float = 110.0):
    ok = [c for c in palette if np.linalg.norm(np.asarray(c, float) - color) >= min_dist]
    return ok or [(236, 236, 232)]


def _parked(placer: _Placer, rng: np.random.Generator, car_color: np.ndarray,
            crng: np.random.Generator) -> ColouredMesh:
    """A trailer, a shipping container and a van parked beside the road (spots from ``rng``),
    none in the followed car's colour (colours from ``crng``, so the car colour never moves
    the clutter)."""
    p = _Parts()
    # van: box body, sloped nose, windscreen, four box wheels  (local: centred, facing +x)
    van_c = _far_from(car_color, _VAN_COLOURS)
    van = np.array(van_c[crng.integers(len(van_c))], dtype=float)
    spot = placer.place(4.0, (-40.0, 600.0), (9.0, 16.0))
    if spot is not None:
        T = _T(spot[0], spot[1], yaw=rng.choice((0.0, np.pi)) + rng.uniform(-0.1, 0.1))
        p.add(*_box((-2.6, -1.0, 0.35), (1.6, 1.0, 2.45))[:2], van, T)
        nose_b = np.array([[1.6, -0.98, 0.35], [2.45, -0.98, 0.35], [2.45, 0.98, 0.35], [1.6, 0.98, 0.35]])
        nose_t = np.array([[1.6, -0.9, 2.2], [1.95, -0.9, 2.2], [1.95, 0.9, 2.2], [1.6, 0.9, 2.2]])
        V, F, S, E = _stack([nose_b, nose_t])
        p.add(V, F, [(_GLASS if (s == 1 and e == 1) else tuple(van)) for s, e in zip(S, E)], T)
        for sx in (-1.7, 1.55):
            for sy in (-1, 1):
                y0, y1 = sorted((sy * 0.72, sy * 1.02))
                p.add(*_box((sx - 0.33, y0, 0.0), (sx + 0.33, y1, 0.66))[:2], _TYRE, T)
    # container: 6.06 x 2.44 x 2.59 m, corrugated look from alternating side shades
    cont_c = _far_from(car_color, [(150, 62, 42), (40, 110, 72), (200, 140, 40), (120, 120, 125)])
    cont = np.array(cont_c[crng.integers(len(cont_c))], dtype=float)
    spot = placer.place(3.5, (-40.0, 620.0), (10.0, 30.0))
    if spot is not None:
        T = _T(spot[0], spot[1], yaw=rng.uniform(-np.pi, np.pi))
        V, F, S, _ = _box((-3.03, -1.22, 0.0), (3.03, 1.22, 2.59))
        p.add(V, F, _pick(S, {2: tuple(cont * 0.85)}, tuple(cont)), T)
    # trailer: flat bed on two wheels with a drawbar
    spot = placer.place(3.2, (-40.0, 620.0), (9.0, 20.0))
    if spot is not None:
        T = _T(spot[0], spot[1], yaw=rng.choice((0.0, np.pi)) + rng.uniform(-0.2, 0.2))
        bed_c = _far_from(car_color, [(150, 150, 140), (92, 96, 104), (205, 170, 60)])
        p.add(*_box((-1.6, -0.85, 0.42), (1.6, 0.85, 0.95))[:2], bed_c[crng.integers(len(bed_c))], T)
        p.add(*_box((1.6, -0.05, 0.45), (2.9, 0.05, 0.55))[:2], (50, 50, 52), T)
        for sy in (-1, 1):
            y0, y1 = sorted((sy * 0.86, sy * 1.06))
            p.add(*_box((-0.33, y0, 0.0), (0.33, y1, 0.66))[:2], _TYRE, T)
    return p.coloured()


def _clutter(rng: np.random.Generator, car_color: np.ndarray, crng: np.random.Generator,
             road: RoadSpec = ROAD,
             n_buildings: int = 6, n_trees: int = 36):
    """Roadside clutter: (trees, buildings, rail, parked) meshes in world coordinates."""
    placer = _Placer(rng, road)
    rail, rail_rects = _rails(road)
    for x0, x1, y0, y1 in rail_rects:  # keep trees and the rest off the rails
        for x in np.arange(x0, x1 + 1e-9, 4.0):
            placer.reserve(x, (y0 + y1) / 2, 0.8)
    b = _Parts()
    for _ in range(n_buildings):
        m = _building(rng)
        ext = np.asarray(m.extents)
        spot = placer.place(0.5 * np.hypot(ext[0], ext[1]), (-160.0, 600.0), (24.0, 80.0))
        if spot is not None:
            yaw = rng.choice((0.0, np.pi / 2)) + rng.uniform(-0.15, 0.15)
            b.add(m.vertices, m.faces, m.colors, _T(spot[0], spot[1], yaw=yaw))
    parked = _parked(placer, rng, car_color, crng)
    t = _Parts()
    for i in range(n_trees):
        m = _tree(rng)
        r = 0.5 * max(m.extents[0], m.extents[1])
        near = i < n_trees // 2  # half of them close to the road, for busy negative images
        spot = placer.place(r, (-150.0, 560.0), (9.0, 24.0) if near else (24.0, 80.0))
        if spot is not None:
            t.add(m.vertices, m.faces, m.colors, _T(spot[0], spot[1]))
    return t.coloured(), b.coloured(), rail, parked


def face_colors_of(mesh) -> np.ndarray:
    """(F, 3) colours of a mesh built here (a :class:`ColouredMesh` or its trimesh)."""
    if isinstance(mesh, ColouredMesh):
        return mesh.colors
    return np.asarray(mesh.visual.face_colors)[:, :3]


# --------------------------------------------------------------------------- the world
def build_default_world(seed: int = 0, car_color: ArrayLike = (30, 80, 200)) -> World:
    """The object-tracking world of MAT-Fly.

    Objects (name: kind): ground (grass tiles, z = 0), road (asphalt, z = 0.02),
    lane_markings (z = 0.03), cones (all gate cones, kind "cone"), trees, buildings,
    rail, parked (kinds "tree", "building", "rail", "parked"), and the sedan "car" (kind
    "car", colour ``car_color``) at the origin facing +X. The clutter is placed from
    ``seed`` (numpy Generator); the same seed gives the same vertices and colours.
    ``world.meta`` holds the seed, the gates, the road and lane centres, and the cones.
    """
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise ValueError(f"seed must be a non-negative integer, got {seed!r}")
    car_rgb = _check_rgb(car_color, "car_color")
    rng = np.random.default_rng(int(seed))
    world = World(Sky(sun_direction=DEFAULT_SUN))
    world.add("ground", _ground(np.random.default_rng([int(seed), 1])), kind="ground", closed=False)
    world.add("road", _road(np.random.default_rng([int(seed), 2])), kind="road", closed=False)
    world.add("lane_markings", _lane_markings(), kind="marking", closed=False)
    cones = _Parts()
    cone = _cone()
    for x, y in cone_positions():
        cones.add(cone.vertices, cone.faces, cone.colors, _T(x, y))
    world.add("cones", cones.coloured(), kind="cone", closed=True)
    trees, buildings, rail, parked = _clutter(rng, car_rgb, np.random.default_rng([int(seed), 3]))
    world.add("trees", trees, kind="tree", closed=True)
    world.add("buildings", buildings, kind="building", closed=True)
    world.add("rail", rail, kind="rail", closed=True)
    world.add("parked", parked, kind="parked", closed=True)
    add_car(world, "car", tuple(car_rgb))
    world.meta.update(scene_params())
    world.meta["seed"] = int(seed)
    world.meta["car_color"] = [int(v) for v in np.round(car_rgb)]
    world.meta["cone_positions"] = cone_positions().tolist()
    return world


def default_world(seed: int = 0, car_color: ArrayLike = (30, 80, 200)) -> World:
    """The object-tracking world: ground, road with lane markings, ISO double-lane-change
    cone gates, seeded roadside clutter, sky and sun, and one car named ``"car"`` parked at
    the origin facing +X (:func:`build_default_world`)."""
    return build_default_world(seed=seed, car_color=car_color)


def scene_params() -> dict:
    """The scene's figures as plain JSON-ready data (gates, road, lanes, car size, cones)."""
    return {
        "gates": [dict(asdict(g), y_left=round(g.y_left, 6), y_right=round(g.y_right, 6),
                        length=round(g.length, 6)) for g in GATES],
        "road": {"x_from": ROAD.x_from, "x_to": ROAD.x_to, "y_right": ROAD.y_right,
                 "y_left": ROAD.y_left, "width": ROAD.width, "z": ROAD.z,
                 "marking_z": ROAD.marking_z, "centre_line_y": ROAD.centre_line_y,
                 "line_width": ROAD.line_width, "dash": ROAD.dash, "dash_period": ROAD.dash_period},
        "lane_centres": list(ROAD.lane_centres),
        "car_size": {"length": SEDAN_SIZE[0], "width": SEDAN_SIZE[1], "height": SEDAN_SIZE[2]},
        "cones": {"height": CONE_HEIGHT, "max_spacing": CONE_SPACING, "count": len(cone_positions())},
        "units": "metres; world X along the road, Y to the left, Z up",
        "source": "ISO 3888 double lane change as in MAT-Fly's vr_octavia_2cars (matfly-facts.md)",
    }


# --------------------------------------------------------------------------- export
#: world (x forward, y left, z up) -> glTF (+Y up, +Z forward, +X left)
_TO_GLTF = np.array([[0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [1.0, 0.0, 0.0, 0.0], [0.0, 0.0, 0.0, 1.0]])


def export_model(mesh, path: str | Path) -> Path:
    """Write ``mesh`` (a trimesh or :class:`ColouredMesh`; world axes, per-face colours) to
    ``path``: .glb/.gltf in glTF's axes (+Y up, +Z forward, which :meth:`World.load_model`
    turns back), .obj/.ply/.stl as is (+Z up). Faces get their own vertices so each face keeps
    its exact colour."""
    import trimesh
    path = Path(path)
    if isinstance(mesh, ColouredMesh):
        mesh = mesh.to_trimesh()
    m = mesh.copy()
    colors = face_colors_of(mesh)
    m.unmerge_vertices()
    m.visual = trimesh.visual.ColorVisuals(m, vertex_colors=np.c_[np.repeat(colors, 3, axis=0),
                                                                  np.full(3 * len(colors), 255, np.uint8)])
    suffix = path.suffix.lower()
    if suffix in (".glb", ".gltf"):
        m.apply_transform(_TO_GLTF)
    elif suffix not in (".obj", ".ply", ".stl"):
        raise ValueError(f"export format {suffix!r} not supported; use .glb, .gltf, .obj, .ply or .stl")
    path.parent.mkdir(parents=True, exist_ok=True)
    data = m.export(file_type=suffix[1:])
    path.write_bytes(data if isinstance(data, bytes) else data.encode())
    return path
