"""The scene: named objects (meshes with per-face colours) at poses, a sky and a sun.

A :class:`World` holds every object the drone can see. Each object has a name, an
integer id (its value in the renderer's id image), a mesh in its *local* frame with
one RGB colour per face, and a 4x4 world-from-object pose (metres). Moving an object
is ``world.set_pose(name, T)``; its mesh in world coordinates is ``world.mesh(name)`` (a
``trimesh.Trimesh``). A mesh is a ``trimesh.Trimesh`` or the book's own
:class:`~matfly_core.scenario.mesh.ColouredMesh` (what the procedural world is built of, so
that a world is built, and a flight starts, without importing trimesh).

The object-tracking world of MAT-Fly (road, cone gates, clutter, one car) is built on it by
:func:`matfly_core.scenario.scene.default_world`.
"""
from __future__ import annotations

import copy as _copy
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Union

import numpy as np
from numpy.typing import ArrayLike

from ..common.frames import check_transform
from .mesh import ColouredMesh, is_mesh

if TYPE_CHECKING:
    import trimesh

#: what a world's object may be made of
Mesh = Union["trimesh.Trimesh", ColouredMesh]

__all__ = ["World", "SceneObject", "Sky", "paint", "face_colors"]


def paint(mesh: Mesh, rgb: ArrayLike) -> Mesh:
    """Give every face of ``mesh`` the colour ``rgb`` (3 values, 0-255); returns the mesh."""
    rgb = np.asarray(rgb, dtype=float).reshape(-1)
    if rgb.shape != (3,) or np.any(rgb < 0) or np.any(rgb > 255):
        raise ValueError(f"colour must be 3 values in 0..255, got {rgb.tolist()}")
    if isinstance(mesh, ColouredMesh):
        mesh.colors = np.tile(np.round(rgb).astype(np.uint8), (len(mesh.faces), 1))
        return mesh
    mesh.visual.face_colors = np.append(np.round(rgb), 255).astype(np.uint8)
    return mesh


def face_colors(mesh: Mesh) -> np.ndarray:
    """Per-face RGB colours (F, 3) uint8 of a mesh (a trimesh's texture/vertex colours averaged)."""
    if isinstance(mesh, ColouredMesh):
        return mesh.colors
    import trimesh
    visual = mesh.visual
    if isinstance(visual, trimesh.visual.TextureVisuals):
        try:
            visual = visual.to_color()
        except Exception:  # no texture image: fall back to the material's main colour
            main = getattr(getattr(visual, "material", None), "main_color", None)
            rgb = np.asarray(main if main is not None else (180, 180, 180, 255))[:3]
            return np.tile(rgb.astype(np.uint8), (len(mesh.faces), 1))
    fc = np.asarray(visual.face_colors)
    if fc.shape != (len(mesh.faces), 4):
        return np.full((len(mesh.faces), 3), 180, dtype=np.uint8)
    return fc[:, :3].astype(np.uint8)


def _check_mesh(name: str, mesh: object) -> None:
    """ValueError unless ``mesh`` is a mesh with faces and finite vertices."""
    if not is_mesh(mesh) or len(mesh.faces) == 0:
        raise ValueError(f"object {name!r} needs a trimesh.Trimesh or ColouredMesh with at least one face, "
                         f"got {type(mesh).__name__}")
    if not np.all(np.isfinite(mesh.vertices)):
        raise ValueError(f"object {name!r} has non-finite vertices")


def _is_closed(mesh: Mesh) -> bool:
    """Watertight, consistently wound and of positive volume (back faces may be culled)."""
    if isinstance(mesh, ColouredMesh):
        return mesh.is_closed
    return bool(mesh.is_watertight and mesh.is_winding_consistent and mesh.volume > 0)


@dataclass(frozen=True)
class Sky:
    """Sky gradient (RGB 0-255) from the horizon to the zenith, and the sun.

    sun_direction: unit vector pointing *towards* the sun, world frame.
    ambient: fraction of the face colour lit by ambient light (0-1); the sun adds
        ``(1 - ambient) * max(0, n . sun)``.
    """

    horizon: tuple[int, int, int] = (205, 222, 240)
    zenith: tuple[int, int, int] = (92, 142, 210)
    sun_direction: tuple[float, float, float] = (0.35, 0.45, 0.82)
    ambient: float = 0.45

    def __post_init__(self) -> None:
        d = np.asarray(self.sun_direction, dtype=float)
        n = np.linalg.norm(d)
        if d.shape != (3,) or not np.isfinite(n) or n == 0:
            raise ValueError(f"sun_direction must be a non-zero 3-vector, got {self.sun_direction!r}")
        object.__setattr__(self, "sun_direction", tuple(float(v) for v in d / n))
        if not 0.0 <= self.ambient <= 1.0:
            raise ValueError(f"ambient must be in [0, 1], got {self.ambient!r}")


@dataclass
class SceneObject:
    """One named object of the world.

    mesh: the mesh in the object's local frame (metres): a ``trimesh.Trimesh`` or a
        :class:`~matfly_core.scenario.mesh.ColouredMesh`.
    colors: (F, 3) uint8 RGB colour of each face.
    pose: 4x4 world-from-object transform.
    closed: True when the mesh is closed and consistently wound outwards, so the
        renderer may cull back faces.
    kind: a free-form category ("ground", "road", "cone", "car", "tree", ...).
    """

    name: str
    id: int
    mesh: Mesh
    colors: np.ndarray
    pose: np.ndarray
    closed: bool
    kind: str = "prop"
    visible: bool = True

    @property
    def is_identity_pose(self) -> bool:
        return bool(np.array_equal(self.pose, np.eye(4)))


class World:
    """A collection of named, posed, coloured meshes plus a sky.

    ``revision`` changes whenever geometry is added or removed (renderers cache on it);
    ``pose_revision`` whenever a pose or visibility changes.
    """

    def __init__(self, sky: Sky | None = None) -> None:
        self.sky = sky or Sky()
        self._objects: dict[str, SceneObject] = {}
        self._next_id = 0
        self.revision = 0
        self.pose_revision = 0
        self.meta: dict = {}
        #: the ground's look around cars (shadows, texture; a
        #: :class:`matfly_core.rendering.ground_look.GroundLook`), drawn on the RGB only; None: flat
        self.ground_look = None

    # ---------------------------------------------------------------- building
    def add(self, name: str, mesh: Mesh, pose: ArrayLike | None = None, *,
            kind: str = "prop", closed: bool | None = None,
            color: ArrayLike | None = None) -> int:
        """Add ``mesh`` (local frame) as object ``name``; returns its integer id.

        color: paint every face this RGB colour (else the mesh's own face colours).
        closed: allow back-face culling (default: the mesh is watertight, consistently wound
        and wound outwards).
        """
        if not isinstance(name, str) or not name:
            raise ValueError(f"object name must be a non-empty string, got {name!r}")
        if name in self._objects:
            raise ValueError(f"an object named {name!r} is already in the world")
        _check_mesh(name, mesh)
        if color is not None:
            mesh = paint(mesh.copy(), color)
        T = np.eye(4) if pose is None else check_transform(pose, name=f"pose of {name!r}").copy()
        if closed is None:
            closed = _is_closed(mesh)
        obj = SceneObject(name=name, id=self._next_id, mesh=mesh, colors=face_colors(mesh),
                          pose=T, closed=bool(closed), kind=kind)
        self._objects[name] = obj
        self._next_id += 1
        self.revision += 1
        return obj.id

    def replace(self, name: str, mesh: Mesh, *, closed: bool | None = None) -> None:
        """Give object ``name`` a new mesh (local frame, with its own face colours), keeping
        its id, pose, kind and visibility: a new body or paint for the same car, so that
        the renderer's id image still names it by the same id."""
        old = self._get(name)
        _check_mesh(name, mesh)
        if closed is None:
            closed = _is_closed(mesh)
        self._objects[name] = SceneObject(name=name, id=old.id, mesh=mesh, colors=face_colors(mesh),
                                          pose=old.pose, closed=bool(closed), kind=old.kind,
                                          visible=old.visible)
        self.revision += 1

    def remove(self, name: str) -> None:
        """Take object ``name`` out of the world (ids of the others stay)."""
        self._get(name)
        del self._objects[name]
        self.revision += 1

    def load_model(self, name: str, path: str | Path, pose: ArrayLike | None = None, *,
                   y_up: bool | None = None, length_m: float | None = None,
                   kind: str = "car") -> int:
        """Load a user's glTF/GLB/OBJ/STL/PLY model through trimesh and add it.

        y_up: the file's up axis is +Y (glTF's convention; default True for .gltf/.glb),
            rotated here to the world's +Z up.
        length_m: scale the model so that its longest horizontal side is this long (m).
        The model is moved so that its footprint is centred on the origin and its
        lowest point is at z = 0.
        """
        import trimesh
        path = Path(path)
        if not path.is_file():
            raise ValueError(f"model file {str(path)!r} does not exist")
        try:
            loaded = trimesh.load(path, force="mesh", process=False)
        except Exception as exc:  # noqa: BLE001 - report trimesh's own reason
            raise ValueError(f"cannot read model {str(path)!r} with trimesh: {exc}") from exc
        if not isinstance(loaded, trimesh.Trimesh) or len(loaded.faces) == 0:
            raise ValueError(f"model {str(path)!r} holds no triangles")
        mesh = loaded
        colors = face_colors(mesh)
        if y_up is None:
            y_up = path.suffix.lower() in (".gltf", ".glb")
        if y_up:  # glTF: +Y up, +Z forward -> world: +Z up, +X forward
            R = np.array([[0.0, 0.0, 1.0, 0.0], [1.0, 0.0, 0.0, 0.0],
                          [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 0.0, 1.0]])
            mesh.apply_transform(R)
        lo, hi = mesh.bounds
        if length_m is not None:
            if not (np.isfinite(length_m) and length_m > 0):
                raise ValueError(f"length_m must be a positive length in metres, got {length_m!r}")
            mesh.apply_scale(length_m / max(hi[0] - lo[0], hi[1] - lo[1]))
            lo, hi = mesh.bounds
        mesh.apply_translation([-(lo[0] + hi[0]) / 2, -(lo[1] + hi[1]) / 2, -lo[2]])
        mesh.visual = trimesh.visual.ColorVisuals(mesh, face_colors=np.c_[colors, np.full(len(colors), 255)])
        return self.add(name, mesh, pose, kind=kind, closed=False)

    # ---------------------------------------------------------------- querying
    def _get(self, name: str) -> SceneObject:
        try:
            return self._objects[name]
        except (KeyError, TypeError):
            known = ", ".join(sorted(self._objects)) or "(none)"
            raise ValueError(f"unknown object name {name!r}; the world has: {known}") from None

    def __contains__(self, name: object) -> bool:
        return name in self._objects

    def __len__(self) -> int:
        return len(self._objects)

    @property
    def names(self) -> list[str]:
        """Object names in id order."""
        return list(self._objects)

    @property
    def objects(self) -> list[SceneObject]:
        """All objects in id order (live references: do not edit their arrays)."""
        return list(self._objects.values())

    @property
    def object_ids(self) -> dict[str, int]:
        """Map from object name to its integer id in the renderer's id image."""
        return {n: o.id for n, o in self._objects.items()}

    def object(self, name: str) -> SceneObject:
        """The :class:`SceneObject` called ``name``."""
        return self._get(name)

    def name_of(self, object_id: int) -> str:
        """Name of the object with integer id ``object_id``."""
        for o in self._objects.values():
            if o.id == object_id:
                return o.name
        raise ValueError(f"unknown object id {object_id!r}; ids are {sorted(self.object_ids.values())}")

    def ids_of_kind(self, kind: str) -> list[int]:
        """Ids of every object of a kind ("car", "cone", ...)."""
        return [o.id for o in self._objects.values() if o.kind == kind]

    def pose(self, name: str) -> np.ndarray:
        """World-from-object pose (4x4 copy) of ``name``."""
        return self._get(name).pose.copy()

    def set_pose(self, name: str, T: ArrayLike) -> None:
        """Move object ``name`` to the world-from-object pose ``T`` (4x4, rigid)."""
        obj = self._get(name)
        obj.pose = check_transform(T, name=f"pose of {name!r}").copy()
        self.pose_revision += 1

    def set_visible(self, name: str, visible: bool) -> None:
        """Show or hide object ``name`` (hidden objects are not rendered)."""
        self._get(name).visible = bool(visible)
        self.pose_revision += 1

    def mesh(self, name: str) -> trimesh.Trimesh:
        """The mesh of ``name`` in world coordinates at its current pose (a new
        ``trimesh.Trimesh``, with the object's face colours)."""
        obj = self._get(name)
        m = obj.mesh.to_trimesh() if isinstance(obj.mesh, ColouredMesh) else obj.mesh.copy()
        m.apply_transform(obj.pose)
        return m

    def world_vertices(self, name: str) -> np.ndarray:
        """Vertices (N, 3) of ``name`` in world coordinates at its current pose."""
        obj = self._get(name)
        return np.asarray(obj.mesh.vertices) @ obj.pose[:3, :3].T + obj.pose[:3, 3]

    @property
    def triangle_count(self) -> int:
        """Number of triangles over all visible objects."""
        return int(sum(len(o.mesh.faces) for o in self._objects.values() if o.visible))

    def copy(self) -> "World":
        """An independent copy (meshes shared read-only, poses and flags copied)."""
        w = World(self.sky)
        w._objects = {n: _copy.copy(o) for n, o in self._objects.items()}
        for o in w._objects.values():
            o.pose = o.pose.copy()
        w._next_id, w.revision, w.pose_revision = self._next_id, self.revision, self.pose_revision
        w.meta = _copy.deepcopy(self.meta)
        w.ground_look = self.ground_look
        return w

    def __repr__(self) -> str:
        return f"World({len(self)} objects, {self.triangle_count} triangles)"
