"""Where the modules of the flat layout went: old dotted name -> new one (used for one release).

:mod:`matfly_core` installs a finder that serves each old name as the very module of its new
name (the same object; ``pickle``, ``importlib.import_module`` and spawned workers included), with
a ``DeprecationWarning`` that names the new path. A key may be a package: its submodules follow.
"""
from __future__ import annotations

MOVED: dict[str, str] = {
    "matfly_core.sweep.plugins": "matfly_core.plugins",
    "matfly_core.sweep.binomial": "matfly_core.common.binomial",
    "matfly_core.vision.trackers.holding": "matfly_core.sweep.holding",
    "matfly_core.world": "matfly_core.scenario.world",
    "matfly_core.scene": "matfly_core.scenario.scene",
    "matfly_core.car": "matfly_core.scenario.car",
    "matfly_core.car_bodies": "matfly_core.scenario.car_bodies",
    "matfly_core.scenarios": "matfly_core.scenario.scenarios",
    "matfly_core.randomize": "matfly_core.training.randomize",
    "matfly_core.camera": "matfly_core.rendering.camera",
    "matfly_core.render": "matfly_core.rendering.render",
    "matfly_core.render_effects": "matfly_core.rendering.effects",
    "matfly_core.ground_look": "matfly_core.rendering.ground_look",
    "matfly_core.viewer": "matfly_core.rendering.viewer",
    "matfly_core.track": "matfly_core.vision.track",
    "matfly_core.trackers": "matfly_core.vision.trackers",
    "matfly_core.realdata": "matfly_core.vision.realdata",
    "matfly_core.reference": "matfly_core.flight_control.reference",
    "matfly_core.control": "matfly_core.flight_control.controller",
    "matfly_core.drone": "matfly_core.vehicle.drone",
    "matfly_core.stepping": "matfly_core.vehicle.stepping",
    "matfly_core.sim": "matfly_core.loop.sim",
    "matfly_core.flight_log": "matfly_core.loop.flight_log",
    "matfly_core.flight_outputs": "matfly_core.loop.flight_outputs",
    "matfly_core.flight_cli": "matfly_core.loop.flight_cli",
    "matfly_core.demo": "matfly_core.loop.demo",
    "matfly_core.recordings": "matfly_core.loop.recordings",
    "matfly_core.dataset": "matfly_core.training.dataset",
    "matfly_core.labelling": "matfly_core.training.labelling",
    "matfly_core.flight_views": "matfly_core.training.flight_views",
    "matfly_core.exercises": "matfly_core.teaching.exercises",
    "matfly_core.widgets": "matfly_core.common.widgets",
    "matfly_core.track_demo": "matfly_core.teaching.track_demo",
    "matfly_core.frames": "matfly_core.common.frames",
    "matfly_core.io": "matfly_core.common.io",
    "matfly_core.checks": "matfly_core.common.checks",
    "matfly_core.boxes": "matfly_core.common.boxes",
    "matfly_core.resources": "matfly_core.common.resources",
    "matfly_core.workers": "matfly_core.common.workers",
    "matfly_core.limits": "matfly_core.common.limits",
}


def new_name(old: str) -> str | None:
    """The new dotted name of ``old`` (a moved module or a submodule of a moved package), or None."""
    head = old
    while head.count("."):
        if head in MOVED:
            return MOVED[head] + old[len(head):]
        head = head.rpartition(".")[0]
    return None
