"""The book's own triangle mesh: vertices, faces and one RGB colour per face, numpy only.

The world's procedural objects (ground, road, cones, clutter, the sedan) are built as
:class:`ColouredMesh`, so that a flight starts without importing trimesh (0.9 s on the 2-core
machine, most of it the scipy.spatial and scipy.optimize it loads). A :class:`~.world.World`
takes these and trimesh meshes alike (a user's model is read through trimesh);
:meth:`ColouredMesh.to_trimesh` gives the same mesh as a ``trimesh.Trimesh`` (per-face
colours, vertices and faces as they are: ``process=False``), and ``World.mesh(name)``
still returns one.
"""
from __future__ import annotations

import sys
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

__all__ = ["ColouredMesh", "is_mesh", "concatenate", "signed_volume"]


def signed_volume(V: np.ndarray, F: np.ndarray) -> float:
    """Signed volume (m^3) of the triangles ``F`` (F, 3) over the vertices ``V`` (V, 3):
    positive for a closed mesh wound outwards."""
    a, b, c = V[F[:, 0]], V[F[:, 1]], V[F[:, 2]]
    return float(np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6.0)


class ColouredMesh:
    """A triangle mesh with a colour per face.

    vertices: (V, 3) float64, metres; faces: (F, 3) int64 vertex indices, counter-clockwise
    seen from outside; colors: (F, 3) uint8 RGB. The arrays are taken as given (copied by
    :meth:`copy`); :meth:`apply_transform` moves the vertices in place, like trimesh's.
    """

    def __init__(self, vertices: ArrayLike, faces: ArrayLike, colors: ArrayLike) -> None:
        V = np.asarray(vertices, dtype=np.float64)
        F = np.asarray(faces, dtype=np.int64)
        C = np.asarray(colors)
        if V.ndim != 2 or V.shape[1] != 3:
            raise ValueError(f"vertices must be (V, 3), got shape {V.shape}")
        if F.ndim != 2 or F.shape[1] != 3:
            raise ValueError(f"faces must be (F, 3), got shape {F.shape}")
        if len(F) and (F.min() < 0 or F.max() >= len(V)):
            raise ValueError(f"faces index vertices 0..{len(V) - 1}, got {int(F.min())}..{int(F.max())}")
        if C.shape != (len(F), 3) or C.dtype != np.uint8:
            raise ValueError(f"colors must be ({len(F)}, 3) uint8, got {C.shape} {C.dtype}")
        self.vertices, self.faces, self.colors = V, F, C

    def copy(self) -> "ColouredMesh":
        """An independent copy."""
        return ColouredMesh(self.vertices.copy(), self.faces.copy(), self.colors.copy())

    def apply_transform(self, T: ArrayLike) -> "ColouredMesh":
        """Move the vertices by the 4x4 homogeneous transform ``T``, in place; returns self.

        The arithmetic of ``trimesh.Trimesh.apply_transform`` (``T`` times the homogeneous
        points; nothing for an identity within 1e-8; faces reversed when ``T`` mirrors), so
        a world built of these meshes has the very vertices its trimesh twin had."""
        T = np.asarray(T, dtype=np.float64)
        if T.shape != (4, 4):
            raise ValueError(f"transform must be 4 x 4, got shape {T.shape}")
        if np.abs(T - np.eye(4)).max() < 1e-8 or len(self.vertices) == 0:
            return self
        stack = np.column_stack((self.vertices, np.ones(len(self.vertices))))
        self.vertices = np.dot(T, stack.T).T[:, :3]
        if np.abs(T[:3, :3] - np.eye(3)).max() > 1e-6 and np.linalg.det(T[:3, :3]) < 0:
            self.faces = np.ascontiguousarray(np.fliplr(self.faces))
        return self

    @property
    def bounds(self) -> np.ndarray:
        """(2, 3): the lowest and highest corner of the axis-aligned box, m."""
        return np.array([self.vertices.min(axis=0), self.vertices.max(axis=0)])

    @property
    def extents(self) -> np.ndarray:
        """(3,): the axis-aligned box's size, m."""
        lo, hi = self.bounds
        return hi - lo

    @property
    def triangles(self) -> np.ndarray:
        """(F, 3, 3): each face's corners."""
        return self.vertices[self.faces]

    @property
    def volume(self) -> float:
        """The signed volume, m^3 (positive for a closed mesh wound outwards)."""
        return signed_volume(self.vertices, self.faces)

    @property
    def is_closed(self) -> bool:
        """Watertight, consistently wound and wound outwards: every edge is shared by exactly
        two faces that run it in opposite directions, and the volume is positive (the
        renderer may then cull back faces)."""
        if len(self.faces) == 0:
            return False
        F = self.faces
        directed = np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]])
        n = np.int64(max(len(self.vertices), 1))
        key = directed[:, 0] * n + directed[:, 1]
        rev = directed[:, 1] * n + directed[:, 0]
        uniq = np.unique(key)
        if len(uniq) != len(key):           # an edge run twice the same way (or by 3+ faces)
            return False
        if not np.isin(rev, uniq, assume_unique=False).all():   # an edge with one face
            return False
        return self.volume > 0

    def to_trimesh(self) -> Any:
        """The same mesh as a ``trimesh.Trimesh`` (imports trimesh)."""
        import trimesh
        m = trimesh.Trimesh(self.vertices.copy(), self.faces.copy(), process=False)
        m.visual = trimesh.visual.ColorVisuals(
            m, face_colors=np.c_[self.colors, np.full(len(self.colors), 255, np.uint8)])
        return m

    def __repr__(self) -> str:
        return f"ColouredMesh({len(self.vertices)} vertices, {len(self.faces)} faces)"


def is_mesh(obj: object) -> bool:
    """Whether ``obj`` is a mesh a world or viewer takes: a :class:`ColouredMesh` or a
    ``trimesh.Trimesh`` (checked without importing trimesh: a Trimesh exists only once
    trimesh was imported)."""
    if isinstance(obj, ColouredMesh):
        return True
    tm = sys.modules.get("trimesh")
    return tm is not None and isinstance(obj, tm.Trimesh)


def concatenate(meshes: list[ColouredMesh]) -> ColouredMesh:
    """One mesh of ``meshes`` in turn (faces re-indexed, colours kept)."""
    if not meshes:
        raise ValueError("concatenate needs at least one mesh")
    offsets = np.cumsum([0] + [len(m.vertices) for m in meshes[:-1]])
    return ColouredMesh(np.vstack([m.vertices for m in meshes]),
                        np.vstack([m.faces + o for m, o in zip(meshes, offsets)]),
                        np.vstack([m.colors for m in meshes]))
