"""The 3D viewer: MeshCat showing the very same meshes and colours the renderer draws.

A :class:`Viewer` sends MeshCat commands (``set_object``, ``set_transform``,
``set_property``, ``set_animation``, ``delete``), encoded exactly as MeshCat's own Python
client encodes them (``meshcat.commands`` lowered, then ``umsgpack``), so the bytes are
what MeshCat's JavaScript viewer expects.

* **live** (default inside a Jupyter kernel, outside test mode): MeshCat's server is
  started (``meshcat.Visualizer()``) and every command goes to it; :meth:`Viewer.show`
  displays it in the notebook.
* **recorder** (scripts, tests, ``MATFLY_TEST_MODE=1``): no server, no subprocess, no
  socket; the commands are only recorded.
* **inline** (``Viewer(inline=True)`` or ``MATFLY_VIEWER=inline``): a recorder inside a
  notebook whose kernel the browser cannot reach (JupyterHub, Binder, Colab): no server,
  no port; :meth:`Viewer.show` embeds the recorded scene and its animation in the cell
  output as a self-contained page (an iframe's ``srcdoc``).

Both modes record, so :meth:`Viewer.static_html` always builds a self-contained page
(MeshCat's ``main.min.js`` inlined plus the recorded commands, as MeshCat's server exports
its static HTML) that opens from disk with no server and no network.

Frames and units: MeshCat is Z-up like our world frame, so poses go in unchanged
(4x4 world-from-object transforms, metres). Paths: world objects live under
``world/<name>``; the drone under ``drone``; a camera frustum under its own name (or
under the object it is attached to).

Lighting is set to our renderer's model: an ambient light of intensity ``sky.ambient``
and one directional light towards ``sky.sun_direction`` of intensity ``1 - ambient``,
so a face of colour ``c`` shows ``c * (ambient + (1 - ambient) * max(0, n . sun))`` in
both (three.js r129 Lambert, linear output, no colour management).
"""
from __future__ import annotations

import base64
import html as _html
import os
from dataclasses import dataclass
from pathlib import Path as _FsPath
from typing import Any, Iterable, Mapping

import numpy as np
import umsgpack
from numpy.typing import ArrayLike

import meshcat.geometry as mg
from meshcat.animation import AnimationClip, js_position, js_quaternion
from meshcat.commands import Delete, SetAnimation, SetObject, SetProperty, SetTransform
from meshcat.path import Path as McPath

from ..common.frames import check_transform, invert_transform
from ..common.io import atomic_write_text
from ..common.widgets import test_mode

__all__ = ["Viewer", "in_jupyter_kernel", "meshcat_js_path", "mesh_geometry",
           "rgb_to_int", "MESHCAT_ROOT", "VIEWER_MODE_ENV", "viewer_mode_from_env"]

#: environment variable choosing the viewer's mode in notebooks: "live" or "inline"
VIEWER_MODE_ENV = "MATFLY_VIEWER"
VIEWER_MODES = ("live", "inline")

#: root of every path this viewer writes (MeshCat's Python client uses the same)
MESHCAT_ROOT = "meshcat"

#: default look of the 3D view (eye, target), metres, world frame
DEFAULT_EYE = (-14.0, -9.0, 7.0)
DEFAULT_TARGET = (0.0, 0.0, 0.8)


def meshcat_js_path() -> _FsPath:
    """Path of MeshCat's bundled JavaScript viewer (``viewer/dist/main.min.js``)."""
    import meshcat
    return _FsPath(meshcat.__file__).resolve().parent / "viewer" / "dist" / "main.min.js"


def in_jupyter_kernel() -> bool:
    """True when this code runs inside a Jupyter (IPython ZMQ) kernel."""
    try:
        from IPython import get_ipython
    except ImportError:  # pragma: no cover - IPython is a dependency of meshcat
        return False
    ip = get_ipython()
    return ip is not None and type(ip).__name__ == "ZMQInteractiveShell"


def viewer_mode_from_env() -> str | None:
    """``MATFLY_VIEWER`` as "live" or "inline" (None when unset or empty); ValueError for
    any other value."""
    value = os.environ.get(VIEWER_MODE_ENV, "").strip().lower()
    if not value:
        return None
    if value not in VIEWER_MODES:
        raise ValueError(f"{VIEWER_MODE_ENV}={value!r} is not a viewer mode; allowed: {', '.join(VIEWER_MODES)}")
    return value


def rgb_to_int(rgb: ArrayLike) -> int:
    """Colour (3 values 0-255) as the integer 0xRRGGBB three.js materials take."""
    c = np.asarray(rgb, dtype=float).reshape(-1)
    if c.shape != (3,) or not np.all(np.isfinite(c)) or np.any(c < 0) or np.any(c > 255):
        raise ValueError(f"colour must be 3 values in 0..255, got {np.asarray(rgb).tolist()!r}")
    r, g, b = (int(round(v)) for v in c)
    return (r << 16) | (g << 8) | b


def _check_points(points: ArrayLike, name: str, min_count: int = 1) -> np.ndarray:
    p = np.asarray(points, dtype=float)
    if p.ndim != 2 or p.shape[1] != 3 or len(p) < min_count:
        raise ValueError(f"{name} must be an (N, 3) array with N >= {min_count}, got shape {p.shape}")
    if not np.all(np.isfinite(p)):
        raise ValueError(f"{name} must be finite (no NaN/inf)")
    return p


def mesh_geometry(vertices: ArrayLike, faces: ArrayLike, face_rgb: ArrayLike) -> mg.TriangularMeshGeometry:
    """MeshCat geometry of a triangle mesh with one colour per face.

    Vertices are unshared (three per face) so that each face keeps its own colour through
    per-vertex colours; the viewer then computes flat per-face normals from them.
    vertices (V, 3) m, faces (F, 3) int, face_rgb (F, 3) 0-255.
    """
    v = np.asarray(vertices, dtype=np.float32)
    f = np.asarray(faces, dtype=np.int64)
    c = np.asarray(face_rgb, dtype=np.float32)
    if f.ndim != 2 or f.shape[1] != 3 or c.shape != (len(f), 3):
        raise ValueError(f"need faces (F, 3) and face colours (F, 3); got {f.shape} and {c.shape}")
    tri = v[f].reshape(-1, 3)                               # (3F, 3)
    col = np.repeat(c / 255.0, 3, axis=0).astype(np.float32)  # (3F, 3) in 0..1
    idx = np.arange(len(tri), dtype=np.uint32).reshape(-1, 3)
    return mg.TriangularMeshGeometry(tri, idx, color=col)


def _pose(T: ArrayLike | None, what: str) -> np.ndarray:
    return np.eye(4) if T is None else check_transform(T, name=what).copy()


@dataclass
class _Entry:
    seq: int
    path: str
    data: bytes


class _Recorder:
    """The scene as a replayable list of encoded MeshCat commands, latest state only.

    A later ``set_object``/``set_transform``/``set_property`` on the same target replaces
    the earlier one; ``delete`` drops everything recorded under its path (and is kept
    itself, to delete MeshCat's own default elements such as the grid). The animation is
    replayed last, after the objects it moves exist.
    """

    def __init__(self) -> None:
        self._entries: dict[tuple, _Entry] = {}
        self._animation: bytes | None = None
        self._seq = 0

    def add(self, cmd: Any) -> bytes:
        low = cmd.lower()
        data = umsgpack.packb(low)
        kind, path = low["type"], low.get("path", "")
        self._seq += 1
        if kind == "set_animation":
            self._animation = data
            return data
        if kind == "delete":
            self._drop_under(path)
            self._entries[("delete", path)] = _Entry(self._seq, path, data)
            return data
        if kind == "set_object":
            obj_path = path + "/<object>"
            for key in [k for k, e in self._entries.items()
                        if k[0] == "set_property" and e.path == obj_path]:
                del self._entries[key]
            key: tuple = ("set_object", path)
        elif kind == "set_transform":
            key = ("set_transform", path)
        elif kind == "set_property":
            key = ("set_property", path, low["property"])
        else:  # pragma: no cover - only the five scene commands are recorded
            raise ValueError(f"cannot record MeshCat command {kind!r}")
        self._entries.pop(key, None)
        self._entries[key] = _Entry(self._seq, path, data)
        return data

    def _drop_under(self, path: str) -> None:
        prefix = path.rstrip("/") + "/"
        for key in [k for k, e in self._entries.items() if e.path == path or e.path.startswith(prefix)]:
            del self._entries[key]
        if self._animation is not None and path in ("", "/"):
            self._animation = None

    def commands(self) -> list[bytes]:
        out = [e.data for e in sorted(self._entries.values(), key=lambda e: e.seq)]
        if self._animation is not None:
            out.append(self._animation)
        return out

    def paths(self) -> set[str]:
        return {e.path for e in self._entries.values()}


_HTML_TEMPLATE = """<!DOCTYPE html>
<html>
<head><meta charset="utf-8"><title>{title}</title>
<style>
body {{ margin: 0; }}
#meshcat-pane {{ width: 100vw; height: 100vh; overflow: hidden; }}
</style>
</head>
<body>
<div id="meshcat-pane"></div>
<script>
{mainminjs}
</script>
<script>
var viewer = new MeshCat.Viewer(document.getElementById("meshcat-pane"));
var matflyCommands = [
{commands}
];
(function () {{
  for (var k = 0; k < matflyCommands.length; k++) {{
    var s = atob(matflyCommands[k]);
    var bytes = new Uint8Array(s.length);
    for (var i = 0; i < s.length; i++) {{ bytes[i] = s.charCodeAt(i); }}
    viewer.handle_command_bytearray(bytes);
  }}
  window.matflyCommandsDone = matflyCommands.length;
}})();
</script>
<script id="embedded-json"></script>
</body>
</html>
"""


class Viewer:
    """MeshCat view of a :class:`~matfly_core.scenario.world.World`, the drone, its camera, paths.

    live: True starts MeshCat's server (``meshcat.Visualizer()``); False records only (no
        server, no subprocess); None (default) is live only inside a Jupyter kernel, not
        in test mode (``MATFLY_TEST_MODE``) and not in inline mode.
    inline: True records only and :meth:`show` embeds the scene in the cell output, for
        kernels the browser cannot reach (JupyterHub, Binder, Colab); None (default)
        follows ``MATFLY_VIEWER`` ("inline" or "live"; unset: live where possible).
    """

    def __init__(self, live: bool | None = None, inline: bool | None = None) -> None:
        if inline is None:
            inline = viewer_mode_from_env() == "inline"
        elif live is True and inline:
            raise ValueError("Viewer(live=True, inline=True): an inline viewer starts no server; choose one")
        self.inline = bool(inline)
        if live is None:
            live = in_jupyter_kernel() and not test_mode() and not self.inline
        self.live = bool(live) and not self.inline
        self._rec = _Recorder()
        self._paths: dict[str, str] = {}      # user name -> MeshCat path (under the root)
        self._poses: dict[str, np.ndarray] = {}  # user name -> world-from-object pose
        self.vis = None
        self.view: tuple[np.ndarray, np.ndarray] | None = None  # (eye, target) of set_view
        if self.live:
            import meshcat
            self.vis = meshcat.Visualizer()
        self._setup_defaults()

    # ------------------------------------------------------------------ plumbing
    def _send(self, cmd: Any) -> None:
        self._rec.add(cmd)
        if self.vis is not None:
            self.vis.window.send(cmd)

    @staticmethod
    def _abs(path: str) -> McPath:
        """A MeshCat path: absolute if ``path`` starts with '/', else under the root."""
        if path.startswith("/"):
            return McPath().append(path)
        return McPath((MESHCAT_ROOT,)).append(path)

    def _path_of(self, name: str) -> str:
        if name in self._paths:
            return self._paths[name]
        known = ", ".join(sorted(self._paths)) or "(none)"
        raise ValueError(f"unknown viewer object {name!r}; the viewer shows: {known}")

    def _register(self, name: str, path: str) -> None:
        if not isinstance(name, str) or not name or name.startswith("/"):
            raise ValueError(f"viewer object name must be a non-empty string not starting with '/', got {name!r}")
        self._paths[name] = path

    def set_object(self, path: str, obj: Any) -> None:
        """Low level: ``set_object`` of a ``meshcat.geometry`` Object at ``path``."""
        self._send(SetObject(obj, path=self._abs(path)))

    def set_transform(self, path: str, T: ArrayLike) -> None:
        """Low level: ``set_transform`` (4x4, parent-from-node) of ``path``."""
        self._send(SetTransform(np.asarray(T, dtype=float), self._abs(path)))

    def set_property(self, path: str, key: str, value: Any) -> None:
        """Low level: ``set_property`` of ``path`` (e.g. "visible", "intensity", "position")."""
        self._send(SetProperty(key, value, self._abs(path)))

    def _setup_defaults(self) -> None:
        # our own ground replaces MeshCat's grid and axes (they would z-fight the ground)
        self.set_property("/Grid", "visible", False)
        self.set_property("/Axes", "visible", False)
        # a view that reaches the end of the road; near 0.1 m keeps the depth buffer sharp
        self.set_property("/Cameras/default/rotated/<object>", "far", 2000.0)
        self.set_property("/Cameras/default/rotated/<object>", "near", 0.1)
        self.set_property("/Cameras/default/rotated/<object>", "fov", 50.0)
        from ..scenario.world import Sky
        self.set_lighting(Sky())
        self.set_view(DEFAULT_EYE, DEFAULT_TARGET)

    # ------------------------------------------------------------------ look
    def set_lighting(self, sky: Any) -> None:
        """Lights and background as our renderer's: ambient ``sky.ambient``, one sun.

        The sun is MeshCat's "FillLight" (a directional light) placed towards
        ``sky.sun_direction``; the point lights near the origin are switched off.
        """
        amb = float(sky.ambient)
        sun = np.asarray(sky.sun_direction, dtype=float)
        self.set_property("/Lights/AmbientLight/<object>", "intensity", amb)
        self.set_property("/Lights/FillLight/<object>", "intensity", 1.0 - amb)
        self.set_property("/Lights/FillLight/<object>", "position", [float(v) for v in 1000.0 * sun])
        for name in ("PointLightNegativeX", "PointLightPositiveX", "SpotLight"):
            self.set_property(f"/Lights/{name}", "visible", False)
        # the bundled main.min.js takes background colours in 0..1 (it scales them by 255)
        self.set_property("/Background", "top_color", [float(v) / 255.0 for v in sky.zenith])
        self.set_property("/Background", "bottom_color", [float(v) / 255.0 for v in sky.horizon])

    def set_view(self, eye: ArrayLike, target: ArrayLike) -> None:
        """Place the 3D view's camera at ``eye`` looking at ``target`` (world, m).

        MeshCat's orbit controls always look at (and turn around) MeshCat's origin, so
        the whole ``/meshcat`` tree (everything this viewer draws) is shifted by
        ``-target`` to bring ``target`` there, and the camera sits at ``eye - target``
        in its Y-up frame ("/Cameras/default/rotated", a +90 degree turn about x: local
        (a, b, c) is world (a, -c, b)). Lights are directional or ambient, so the shift
        changes nothing else in the picture.
        """
        eye = np.asarray(eye, dtype=float).reshape(-1)
        target = np.asarray(target, dtype=float).reshape(-1)
        if eye.shape != (3,) or target.shape != (3,) or not np.all(np.isfinite(np.r_[eye, target])):
            raise ValueError(f"set_view needs finite 3-vectors, got eye={eye.tolist()}, target={target.tolist()}")
        d = eye - target
        if np.linalg.norm(d) < 1e-9:
            raise ValueError(f"set_view needs eye != target, got both at {eye.tolist()}")
        shift = np.eye(4)
        shift[:3, 3] = -target
        self.set_transform(f"/{MESHCAT_ROOT}", shift)
        self.set_transform("/Cameras/default", np.eye(4))
        self.set_property("/Cameras/default/rotated/<object>", "position",
                          [float(d[0]), float(d[2]), float(-d[1])])
        self.view = (eye.copy(), target.copy())

    # ------------------------------------------------------------------ content
    def show_world(self, world: Any) -> None:
        """Every visible object of ``world`` under ``world/<name>``: its own mesh (local
        frame), its face colours, its pose; hidden objects are removed; the lights and
        background follow ``world.sky``."""
        self.set_lighting(world.sky)
        gone = [n for n, p in self._paths.items() if p == f"world/{n}" and n not in world]
        for name in gone:  # objects removed from the world since the last call
            self.delete(name)
        for obj in world.objects:
            path = f"world/{obj.name}"
            if not obj.visible:
                if obj.name in self._paths:
                    self.delete(obj.name)
                continue
            self.add_mesh(obj.name, obj.mesh, obj.pose, colors=obj.colors, path=path)

    def sync_poses(self, world: Any) -> None:
        """Send only the current poses of the world's objects already shown."""
        for obj in world.objects:
            if obj.name in self._paths:
                self.set_pose(obj.name, obj.pose)

    def add_mesh(self, name: str, mesh: Any, pose: ArrayLike | None = None, *,
                 colors: ArrayLike | None = None, path: str | None = None,
                 opacity: float = 1.0) -> None:
        """A coloured triangle mesh (local frame) at ``pose``; colours per face (F, 3) 0-255
        (default: the mesh's own face colours)."""
        from ..scenario.mesh import is_mesh
        from ..scenario.world import face_colors
        if not is_mesh(mesh) or len(mesh.faces) == 0:
            raise ValueError(f"viewer object {name!r} needs a trimesh.Trimesh or ColouredMesh with faces")
        cols = face_colors(mesh) if colors is None else np.asarray(colors)
        geom = mesh_geometry(mesh.vertices, mesh.faces, cols)
        mat = mg.MeshLambertMaterial(vertexColors=True, color=0xFFFFFF, opacity=float(opacity))
        path = path or name
        self._register(name, path)
        self.set_object(path, mg.Mesh(geom, mat))
        self.set_pose(name, pose)

    def set_pose(self, name: str, T: ArrayLike | None) -> None:
        """Move viewer object ``name`` to pose ``T`` (4x4; parent-from-object, which is
        world-from-object for everything not attached to another object)."""
        path = self._path_of(name)
        T = _pose(T, f"pose of {name!r}")
        self._poses[name] = T
        self.set_transform(path, T)

    def set_visible(self, name: str, visible: bool) -> None:
        """Show or hide viewer object ``name``."""
        self.set_property(self._path_of(name), "visible", bool(visible))

    def delete(self, name: str) -> None:
        """Remove viewer object ``name`` (a name this viewer registered, or a '/'-path)."""
        if name.startswith("/"):
            self._send(Delete(self._abs(name)))
            return
        path = self._path_of(name)
        self._send(Delete(self._abs(path)))
        prefix = path + "/"
        for n in [n for n, p in self._paths.items() if p == path or p.startswith(prefix)]:
            del self._paths[n]
            self._poses.pop(n, None)

    @property
    def names(self) -> list[str]:
        """Names of the objects this viewer shows."""
        return list(self._paths)

    def add_drone(self, name: str = "drone", pose: ArrayLike | None = None, arm: float = 0.23) -> None:
        """The quad-rotor (plus configuration, ``arm`` m from centre to rotor) at ``pose``:
        :func:`matfly_core.scenario.scene.make_quadrotor`'s mesh."""
        if not (np.isfinite(arm) and arm > 0):
            raise ValueError(f"drone arm length must be positive (m), got {arm!r}")
        from ..scenario.scene import _quadrotor
        mesh = _quadrotor(arm)
        self.add_mesh(name, mesh, pose, path=name)

    def add_frustum(self, camera: Any, name: str = "camera", length: float = 3.0,
                    color: ArrayLike = (255, 200, 0), attach_to: str | None = None) -> None:
        """The camera's view pyramid as lines: apex at the camera centre, the image
        rectangle at ``length`` m along the optical axis (from ``camera.K``), a small
        triangle over the image's top edge, posed at ``camera.pose``.

        attach_to: the name of a viewer object (e.g. "drone") to hang the frustum under,
            so it follows that object when it moves or is animated; its relative pose is
            fixed from the current poses of both.
        """
        if not (np.isfinite(length) and length > 0):
            raise ValueError(f"frustum length must be positive (m), got {length!r}")
        pts = frustum_segments(camera.K, camera.width, camera.height, length)
        obj = mg.LineSegments(mg.PointsGeometry(pts.T.astype(np.float32)),
                              mg.LineBasicMaterial(color=rgb_to_int(color), linewidth=2.0))
        if attach_to is None:
            path, T = name, camera.pose
        else:
            parent_path = self._path_of(attach_to)
            parent_T = self._poses.get(attach_to, np.eye(4))
            path, T = f"{parent_path}/{name}", invert_transform(parent_T) @ camera.pose
        self._register(name, path)
        self.set_object(path, obj)
        self.set_pose(name, T)

    def add_path(self, name: str, points: ArrayLike, color: ArrayLike = (220, 30, 30),
                 linewidth: float = 2.0) -> None:
        """A polyline through ``points`` (N, 3) world m (N >= 2)."""
        p = _check_points(points, f"path {name!r} points", min_count=2)
        obj = mg.Line(mg.PointsGeometry(p.T.astype(np.float32)),
                      mg.LineBasicMaterial(color=rgb_to_int(color), linewidth=float(linewidth)))
        self._register(name, name)
        self.set_object(name, obj)
        self.set_pose(name, None)

    def add_points(self, name: str, points: ArrayLike, color: ArrayLike = (240, 240, 40),
                   size: float = 0.15) -> None:
        """A point cloud (N, 3) world m; ``color`` one RGB or (N, 3) per point, 0-255;
        ``size`` m."""
        p = _check_points(points, f"points {name!r}")
        c = np.asarray(color, dtype=float)
        if c.shape == (3,):
            c = np.tile(c, (len(p), 1))
        if c.shape != p.shape or np.any(c < 0) or np.any(c > 255):
            raise ValueError(f"points colour must be one RGB or (N, 3) values in 0..255, got shape {c.shape}")
        obj = mg.PointCloud(p.T.astype(np.float32), (c / 255.0).T.astype(np.float32), size=float(size))
        self._register(name, name)
        self.set_object(name, obj)
        self.set_pose(name, None)

    def add_triad(self, name: str, pose: ArrayLike | None = None, scale: float = 1.0) -> None:
        """A coordinate frame: x red, y green, z blue lines of ``scale`` m, at ``pose``."""
        if not (np.isfinite(scale) and scale > 0):
            raise ValueError(f"triad scale must be positive (m), got {scale!r}")
        self._register(name, name)
        self.set_object(name, mg.triad(scale))
        self.set_pose(name, pose)

    # ------------------------------------------------------------------ animation
    def animate(self, times: ArrayLike, poses: Mapping[str, ArrayLike], fps: float = 20.0,
                repetitions: int = 1, play: bool = True) -> None:
        """Record an animation: object ``name`` at ``poses[name][k]`` (4x4) at ``times[k]`` s.

        The keyframes keep the given times (MeshCat scales key frames by 1/fps); the
        viewer interpolates between them. It plays on load (``play``), ``repetitions``
        times. One animation per viewer: a new call replaces the previous one.
        """
        t = np.asarray(times, dtype=float).reshape(-1)
        if len(t) < 1 or not np.all(np.isfinite(t)) or np.any(np.diff(t) <= 0) or t[0] < 0:
            raise ValueError("animation times must be finite, >= 0 and strictly increasing (s)")
        if not (np.isfinite(fps) and fps > 0):
            raise ValueError(f"animation fps must be positive, got {fps!r}")
        if isinstance(repetitions, bool) or int(repetitions) < 1:
            raise ValueError(f"animation repetitions must be a positive integer, got {repetitions!r}")
        if not poses:
            raise ValueError("animate needs at least one object's poses")
        from meshcat.animation import Animation
        anim = Animation(default_framerate=fps)
        for name, P in poses.items():
            path = self._abs(self._path_of(name))
            P = np.asarray(P, dtype=float)
            if P.shape != (len(t), 4, 4):
                raise ValueError(f"poses of {name!r} must have shape ({len(t)}, 4, 4), got {P.shape}")
            clip = AnimationClip(fps=fps)
            for k in range(len(t)):
                T = check_transform(P[k], name=f"pose {k} of {name!r}")
                frame = float(t[k] * fps)
                clip.set_property(frame, "position", "vector3", [float(v) for v in js_position(T)])
                clip.set_property(frame, "quaternion", "quaternion", [float(v) for v in js_quaternion(T)])
            anim.clips[path] = clip
        self._send(SetAnimation(anim, play=bool(play), repetitions=int(repetitions)))

    # ------------------------------------------------------------------ output
    def commands(self) -> list[bytes]:
        """The recorded scene as msgpack-encoded MeshCat commands, in replay order."""
        return self._rec.commands()

    def static_html(self, title: str = "matfly scene") -> str:
        """A self-contained HTML page of the recorded scene (MeshCat's viewer inlined),
        needing no server and no network; the animation, if any, plays on load."""
        js = meshcat_js_path().read_text(encoding="utf-8")
        cmds = ",\n".join(f'"{base64.b64encode(c).decode("ascii")}"' for c in self.commands())
        return _HTML_TEMPLATE.format(title=_html.escape(title), mainminjs=js, commands=cmds)

    def save_html(self, path: str | os.PathLike, title: str = "matfly scene") -> _FsPath:
        """Write :meth:`static_html` to ``path`` atomically; returns the path."""
        path = _FsPath(path)
        atomic_write_text(path, self.static_html(title=title))
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(path, 0o666 & ~umask)  # a page others may read, like any written file
        return path

    def show(self, height: int = 420, beside: np.ndarray | None = None, beside_width: int = 400) -> Any:
        """Display the viewer in a notebook (the live server's page, or, recorder and
        inline, the scene and its animation as it is now, a self-contained page in an
        iframe) and return the IPython HTML object; outside IPython just return it.

        beside: an RGB image (H, W, 3) uint8 (the onboard view, say) shown to the right
            of the 3D view, ``beside_width`` pixels wide.
        """
        from IPython.display import HTML, display
        if self.vis is not None:
            frame = f'<iframe src="{self.vis.url()}" style="width: 100%; height: 100%; border: none"></iframe>'
        else:
            srcdoc = self.static_html().replace("&", "&amp;").replace('"', "&quot;")
            frame = f'<iframe srcdoc="{srcdoc}" style="width: 100%; height: 100%; border: none"></iframe>'
        view = (f'<div style="height: {int(height)}px; flex: 1 1 auto; min-width: 300px; '
                f'overflow: hidden; resize: both">{frame}</div>')
        if beside is not None:
            img = np.asarray(beside)
            if img.ndim != 3 or img.shape[2] != 3 or img.dtype != np.uint8:
                raise ValueError(f"beside must be an (H, W, 3) uint8 image, got {img.shape} {img.dtype}")
            import imageio.v3 as iio
            b64 = base64.b64encode(iio.imwrite("<bytes>", img, extension=".png")).decode("ascii")
            view = (f'<div style="display: flex; gap: 8px; align-items: flex-start">{view}'
                    f'<img src="data:image/png;base64,{b64}" style="width: {int(beside_width)}px; '
                    f'image-rendering: pixelated" alt="onboard view"></div>')
        obj = HTML(view)
        try:
            from IPython import get_ipython
            if get_ipython() is not None:
                display(obj)
        except ImportError:  # pragma: no cover
            pass
        return obj

    def url(self) -> str | None:
        """The live server's web address (None for a recorder)."""
        return self.vis.url() if self.vis is not None else None

    def __repr__(self) -> str:
        mode = "live" if self.live else ("inline" if self.inline else "recorder")
        return f"Viewer({mode}, {len(self._paths)} objects, {len(self.commands())} commands)"


def frustum_segments(K: ArrayLike, width: int, height: int, length: float) -> np.ndarray:
    """Line-segment end points (2S, 3) of a camera's view pyramid in camera coordinates
    (OpenCV axes, m): four edges from the centre, the image rectangle at depth ``length``
    and a small "up" triangle over the top edge (image v = 0)."""
    K = np.asarray(K, dtype=float)
    Kinv = np.linalg.inv(K)
    uv = np.array([[0.0, 0.0], [width, 0.0], [width, height], [0.0, height]])
    corners = (np.c_[uv, np.ones(4)] @ Kinv.T) * length          # (4, 3), z = length
    o = np.zeros(3)
    seg = []
    for c in corners:
        seg += [o, c]
    for i in range(4):
        seg += [corners[i], corners[(i + 1) % 4]]
    top_mid = (np.array([0.5 * width, -0.15 * height, 1.0]) @ Kinv.T) * length
    seg += [corners[0] * 0.7 + corners[1] * 0.3, top_mid, top_mid, corners[0] * 0.3 + corners[1] * 0.7]
    return np.asarray(seg)


# ---------------------------------------------------------------------- headless browser
#: Chromium flags for a headless screenshot with software WebGL (SwiftShader); the
#: variants are tried in turn until one gives a non-blank picture
CHROMIUM_FLAG_SETS: tuple[tuple[str, ...], ...] = (
    ("--enable-unsafe-swiftshader", "--use-angle=swiftshader"),
    ("--enable-unsafe-swiftshader", "--use-angle=swiftshader", "--disable-gpu"),
    ("--enable-unsafe-swiftshader", "--use-gl=angle", "--use-angle=swiftshader-webgl"),
)


def find_chromium() -> str | None:
    """Path of a Chromium/Chrome executable (``$MATFLY_CHROMIUM``, then PATH), or None."""
    import shutil
    env = os.environ.get("MATFLY_CHROMIUM")
    if env and os.path.isfile(env):
        return env
    for name in ("chromium", "chromium-browser", "google-chrome", "google-chrome-stable"):
        found = shutil.which(name)
        if found:
            return found
    return "/usr/bin/chromium" if os.path.isfile("/usr/bin/chromium") else None


def browser_screenshot(html_path: str | os.PathLike, png_path: str | os.PathLike,
                       width: int = 800, height: int = 600, budget_ms: int = 5000,
                       flags: tuple[str, ...] = CHROMIUM_FLAG_SETS[0],
                       chromium: str | None = None, timeout_s: float = 120.0) -> _FsPath:
    """Open ``html_path`` in headless Chromium (fresh profile, no network services) and
    save a ``width`` x ``height`` screenshot to ``png_path`` after ``budget_ms`` of virtual
    time. Raises RuntimeError when Chromium is missing or writes no picture."""
    import subprocess
    import tempfile
    exe = chromium or find_chromium()
    if exe is None:
        raise RuntimeError("Chromium not found (install the 'chromium' package or set MATFLY_CHROMIUM)")
    html_path = _FsPath(html_path).resolve()
    png_path = _FsPath(png_path).resolve()
    png_path.parent.mkdir(parents=True, exist_ok=True)
    if png_path.exists():
        png_path.unlink()
    with tempfile.TemporaryDirectory(prefix="matfly-chromium-") as profile:
        cmd = [exe, "--headless", "--no-sandbox", *flags,
               "--disable-background-networking", "--disable-component-update", "--disable-sync",
               "--disable-default-apps", "--no-first-run", "--no-default-browser-check",
               "--hide-scrollbars", "--mute-audio", f"--user-data-dir={profile}",
               f"--window-size={int(width)},{int(height)}", f"--virtual-time-budget={int(budget_ms)}",
               f"--screenshot={png_path}", html_path.as_uri()]
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout_s)
    if not png_path.is_file():
        raise RuntimeError(f"Chromium wrote no screenshot (exit {proc.returncode}): {proc.stderr[-800:]}")
    return png_path


__all__ += ["find_chromium", "browser_screenshot", "CHROMIUM_FLAG_SETS"]


def plot_frames(ax: Any, frames: Mapping[str, ArrayLike], scale: float = 1.0,
                labels: tuple[str, str, str] = ("x", "y", "z")) -> None:
    """Draw coordinate frames on a matplotlib 3D axis: for each ``name: T`` (4x4 world
    from frame) the frame's x (red), y (green), z (blue) axes, ``scale`` m long, labelled."""
    for name, T in frames.items():
        T = check_transform(T, name=f"frame {name!r}")
        o = T[:3, 3]
        for k, col in enumerate(("tab:red", "tab:green", "tab:blue")):
            a = T[:3, k] * scale
            ax.quiver(*o, *a, color=col, linewidth=2, arrow_length_ratio=0.15)
            ax.text(*(o + 1.12 * a), labels[k], color=col, fontsize=8)
        ax.text(*o, f"  {name}", fontsize=9, color="black")


__all__.append("plot_frames")
