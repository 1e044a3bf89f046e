"""``Viewer(inline=True)`` / ``MATFLY_VIEWER=inline``: no server, and ``show()`` embeds the
recorded scene and its animation in the output as a self-contained page.

Reference: the viewer's own recorded commands (msgpack, base64) must appear in the embedded
page unchanged, the animation's among them; no MeshCat server is started (no ``vis``).
"""
from __future__ import annotations

import base64
import html

import numpy as np
import pytest

from matfly_core.common.frames import pose_from_xyz_euler
from matfly_core.rendering.viewer import VIEWER_MODE_ENV, Viewer, viewer_mode_from_env


def test_inline_viewer_embeds_scene_and_animation_without_a_server(monkeypatch):
    monkeypatch.delenv(VIEWER_MODE_ENV, raising=False)
    v = Viewer(inline=True)
    assert v.inline and not v.live and v.vis is None and v.url() is None
    v.add_drone(pose=pose_from_xyz_euler(0.0, 0.0, 4.0))
    t = np.array([0.0, 0.5, 1.0])
    v.animate(t, {"drone": np.stack([pose_from_xyz_euler(2.0 * k, 0.0, 4.0) for k in t])})
    shown = v.show()
    page = html.unescape(shown.data.split('srcdoc="', 1)[1].split('" style=', 1)[0])
    assert "<iframe src=" not in shown.data                 # no server page
    assert "MeshCat.Viewer" in page and "main.min.js" not in page.split("<script>", 1)[0]
    for cmd in v.commands():                                 # every recorded command, animation last
        assert base64.b64encode(cmd).decode("ascii") in page
    assert b"set_animation" in v.commands()[-1]
    assert repr(v).startswith("Viewer(inline")


def test_mode_from_the_environment(monkeypatch):
    monkeypatch.setenv(VIEWER_MODE_ENV, "inline")
    assert viewer_mode_from_env() == "inline" and Viewer().inline
    monkeypatch.setenv(VIEWER_MODE_ENV, "live")
    assert viewer_mode_from_env() == "live" and not Viewer().inline
    monkeypatch.setenv(VIEWER_MODE_ENV, "remote")
    with pytest.raises(ValueError, match="MATFLY_VIEWER='remote' is not a viewer mode; allowed: live, inline"):
        Viewer()
    monkeypatch.delenv(VIEWER_MODE_ENV)
    with pytest.raises(ValueError, match="choose one"):
        Viewer(live=True, inline=True)
