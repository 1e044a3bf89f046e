"""The compiled rasteriser loops against the numpy path and against numpy's own z-buffer.

The reference is the renderer's numpy path (``Renderer(kernels="numpy")``, checked in
``test_render.py`` against brute-force coverage, exact plane depths and projected vertices)
and ``np.minimum.at``: every frame must be equal to the bit. Both compiled forms are checked:
numba's JIT (:mod:`matfly_core.rendering.raster_kernels`) and the module built ahead of time
from the same functions (:mod:`matfly_core.common.ahead_of_time`, where it is built).
"""
from __future__ import annotations

import numpy as np
import pytest

from matfly_core.common.frames import pose_from_xyz_euler
from matfly_core.rendering.camera import Camera, CameraMount
from matfly_core.rendering.effects import Effects
from matfly_core.rendering.render import Renderer
from matfly_core.scenario.scene import default_world

raster_kernels = pytest.importorskip("matfly_core.rendering.raster_kernels")


class _Loaded:
    """Stands in for the renderer's loader: always the given module."""

    def __init__(self, module) -> None:
        self.module = module

    def get(self, wait: bool = False, required: bool = False):
        return self.module


@pytest.fixture(params=["jit", "ahead_of_time"])
def loops(request, monkeypatch):
    """The renderer's compiled loops, either form: numba's JIT module or the ahead-of-time one
    (skipped where it is not built: ``python -m matfly_core.common.ahead_of_time``)."""
    from loops_tools import built_loops
    from matfly_core.rendering import render as render_module
    module = raster_kernels if request.param == "jit" else built_loops()
    if module is raster_kernels:
        raster_kernels.warm_up()
    monkeypatch.setattr(render_module, "_COMPILED", _Loaded(module))
    return module


def assert_same_frame(a, b) -> None:
    np.testing.assert_array_equal(a.rgb, b.rgb)
    np.testing.assert_array_equal(a.depth.view(np.uint32), b.depth.view(np.uint32))
    np.testing.assert_array_equal(a.ids, b.ids)


def random_cameras(rng: np.random.Generator, n: int, width: int, height: int):
    """Cameras all over the default world: high and low, tilted, rolled, some below the
    near plane's reach of the ground (clipping), some facing the sky."""
    for _ in range(n):
        pose = pose_from_xyz_euler(rng.uniform(-40, 60), rng.uniform(-15, 15), rng.uniform(0.3, 25),
                                   rng.uniform(-0.6, 0.6), rng.uniform(-0.4, 1.4), rng.uniform(-np.pi, np.pi))
        yield Camera(width, height, pose=pose)


@pytest.mark.parametrize("size", [(160, 120), (400, 300), (97, 61)])
def test_compiled_frames_equal_the_numpy_path_to_the_bit(size, loops):
    world = default_world(seed=3)
    numpy_path, compiled = Renderer(kernels="numpy"), Renderer(kernels="compiled")
    for cam in random_cameras(np.random.default_rng(size[0]), 25, *size):
        a, b = numpy_path.render(world, cam), compiled.render(world, cam)
        assert_same_frame(a, b)
        for oid in np.unique(a.ids[a.ids >= 0])[:3]:
            assert a.visible_fraction(int(oid)) == b.visible_fraction(int(oid))


def test_compiled_frames_with_the_ground_look_and_effects_equal_the_numpy_path(loops):
    from matfly_core.rendering.ground_look import GroundLook
    world = default_world(seed=1)
    world.ground_look = GroundLook(contact_shadow=0.6, asphalt_texture=0.1, grass_texture=0.15, texture_seed=1)
    cam = CameraMount().place(Camera(400, 300), pose_from_xyz_euler(-12, 0, 4))
    fx = Effects.parse("noise=6,blur=1")
    assert_same_frame(Renderer(kernels="numpy").render(world, cam, fx), Renderer(kernels="compiled").render(world, cam, fx))


def test_compiled_rasterise_gives_the_numpy_paths_keys_and_spans(loops):
    """The z-buffer keys, and the spans drawn (as a set: the loops draw them triangle by
    triangle), of :func:`render._rasterise` and :func:`raster_kernels.rasterise`, for the whole
    world and for a subset of its faces (hidden objects), on views that clip at the near plane."""
    from matfly_core.rendering import render as render_module
    world = default_world(seed=5)
    g = render_module._build_geometry(world)
    posed = render_module.Renderer._update_poses(world, g, None)
    rng = np.random.default_rng(4)
    subset = np.sort(rng.choice(g.faces.shape[1], g.faces.shape[1] // 2, replace=False))
    for cam in random_cameras(rng, 12, 120, 90):
        for face_idx in (None, subset):
            a = np.empty(120 * 90, np.uint64)
            spans_a = render_module._rasterise(posed.world_vertices, g.faces, face_idx, g.face_closed, cam, a)
            b = np.empty_like(a)
            b.fill(render_module._EMPTY)
            buf = np.empty((1 << 16, 4), np.int64)
            n = loops.rasterise(b, posed.world_vertices, g.faces,
                                         np.zeros(0, np.int64) if face_idx is None else face_idx.astype(np.int64),
                                         face_idx is None, g.face_closed, np.ascontiguousarray(cam.pose[:3, :3]),
                                         np.ascontiguousarray(cam.pose[:3, 3]), float(cam.focal_px), cam.width,
                                         cam.height, float(cam.near), float(cam.far), buf)
            np.testing.assert_array_equal(a, b)
            expect = set() if spans_a is None else set(zip(spans_a.row.tolist(), spans_a.j0.tolist(),
                                                          spans_a.n_px.tolist(), spans_a.face.tolist()))
            assert set(map(tuple, buf[:n].tolist())) == expect


def test_a_span_buffer_too_small_is_grown_and_the_frame_drawn_again(loops):
    world = default_world(seed=0)
    cam = CameraMount().place(Camera(400, 300), pose_from_xyz_euler(-15, 0, 4))
    compiled = Renderer(kernels="compiled")
    compiled._buffers[("spans", 0)] = np.empty((8, 4), np.int64)
    assert_same_frame(compiled.render(world, cam), Renderer(kernels="numpy").render(world, cam))
    assert len(compiled._buffers[("spans", 0)]) > 8


def test_auto_renders_the_same_frames_while_and_after_the_loops_load():
    world = default_world(seed=0)
    cams = list(random_cameras(np.random.default_rng(9), 4, 200, 150))
    auto, numpy_path = Renderer(), Renderer(kernels="numpy")
    for cam in cams:                                  # whichever path drew it
        assert_same_frame(auto.render(world, cam), numpy_path.render(world, cam))
    assert auto.warm_up() is True
    for cam in cams:
        assert_same_frame(auto.render(world, cam), numpy_path.render(world, cam))
    assert numpy_path.warm_up() is False


def test_an_unknown_kernel_choice_names_the_value_and_the_choices():
    with pytest.raises(ValueError, match=r"kernels must be one of 'auto', 'compiled', 'numpy', got 'gpu'"):
        Renderer(kernels="gpu")
