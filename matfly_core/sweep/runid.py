"""A run's identity: a hash of its full resolved configuration.

The run id is the SHA-256 (first 16 hex digits) of the canonical JSON of
``{"flight": FlightConfig.as_dict(), "scenario": ..., "blocks": ...}``: the configuration, the
scenario's parameters as the flight builds them (every field of the scenario's params
dataclass, defaults included, the seed and duration taken from the flight configuration as
``sim.default_blocks`` does) and the spec texts of the run's plug-in blocks
(:mod:`matfly_core.plugins`, e.g. ``{"vision": "mine:NoisyVision"}``; a run that flies
the book's blocks has no "blocks" entry) and, for ``vision="cascade"``, the SHA-256 of the
cascade file it loads (``detector``, or the shipped default: a retrained or updated cascade
is a new run, so a study resumed after it never mixes the two). Canonical: keys sorted, no spaces, floats in
Python's shortest round-trip form, tuples as lists, dataclasses as their fields plus their
class name. So the same configuration has the same id in every process, on every machine and
in every later run, and any change of any field - a new default included - gives a new id;
``record`` (the recordings a run writes: they change no result) is left out.
"""
from __future__ import annotations

import dataclasses
import functools
import hashlib
import json
import math
import os
from pathlib import Path, PurePath
from typing import Any, Mapping

__all__ = ["run_id", "resolved_scenario_params", "canonical_json", "cascade_sha256"]


def resolved_scenario_params(config: Any) -> Any:
    """The scenario's params dataclass as ``fly`` builds it for ``config`` (its
    ``scenario_params``, the seed and, when set, the duration of the flight; every other
    field at its default). ValueError for a parameter the scenario does not have or a bad
    value."""
    from dataclasses import fields

    from ..scenario.scenarios import SCENARIOS
    if config.scenario not in SCENARIOS:
        raise ValueError(f"unknown scenario {config.scenario!r}; allowed: {', '.join(SCENARIOS)}")
    cls = SCENARIOS[config.scenario][0]
    params = dict(config.scenario_params)
    params.setdefault("seed", config.seed)
    if config.duration is not None:
        params.setdefault("duration", float(config.duration))
    allowed = [f.name for f in fields(cls)]
    bad = [k for k in params if k not in allowed]
    if bad:
        raise ValueError(f"unknown parameter(s) {', '.join(map(repr, bad))} for scenario "
                         f"{config.scenario!r}; allowed: {', '.join(allowed)}")
    return cls(**params)


def _canonical(obj: Any) -> Any:
    if dataclasses.is_dataclass(obj) and not isinstance(obj, type):
        d = {f.name: _canonical(getattr(obj, f.name)) for f in dataclasses.fields(obj)}
        d["__class__"] = type(obj).__name__
        return d
    if isinstance(obj, dict):
        return {str(k): _canonical(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_canonical(v) for v in obj]
    if isinstance(obj, (frozenset, set)):
        return sorted((_canonical(v) for v in obj), key=lambda v: json.dumps(v, sort_keys=True))
    if isinstance(obj, PurePath):
        return str(obj)
    if hasattr(obj, "item") and callable(obj.item):          # numpy scalars
        return _canonical(obj.item())
    if isinstance(obj, float) and not math.isfinite(obj):
        return repr(obj)
    if obj is None or isinstance(obj, (str, int, float, bool)):
        return obj
    return f"{type(obj).__module__}.{type(obj).__qualname__}:{obj!r}"


def canonical_json(obj: Any) -> str:
    """``obj`` as canonical JSON text (see the module doc)."""
    return json.dumps(_canonical(obj), sort_keys=True, separators=(",", ":"), ensure_ascii=True)


@functools.lru_cache(maxsize=64)
def _file_sha256(path: str, mtime_ns: int, size: int) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def cascade_sha256(detector: str | os.PathLike | None) -> str:
    """SHA-256 (hex) of the cascade XML ``detector`` (None: the shipped default,
    :data:`matfly_core.vision.DEFAULT_CASCADE`). ValueError when the file is missing."""
    from ..vision import DEFAULT_CASCADE
    path = Path(detector) if detector is not None else DEFAULT_CASCADE
    if not path.is_file():
        raise ValueError(f"cascade file {str(path)!r} not found (detector= must name an OpenCV cascade XML)")
    st = path.stat()
    return _file_sha256(str(path.resolve()), st.st_mtime_ns, st.st_size)


def run_id(config: Any, blocks: Mapping[str, str] | None = None) -> str:
    """The run id of a :class:`~matfly_core.loop.sim.FlightConfig` flown with the plug-in
    ``blocks`` (kind -> spec text; None or empty: the book's blocks): 16 hex digits."""
    flight = config.as_dict()
    flight.pop("record", None)              # what the run writes, not what it flies
    doc: dict[str, Any] = {"flight": flight, "scenario": resolved_scenario_params(config)}
    if config.vision == "cascade" and not (blocks or {}).get("vision"):
        doc["detector_sha256"] = cascade_sha256(config.detector)
    if blocks:
        doc["blocks"] = dict(blocks)
    return hashlib.sha256(canonical_json(doc).encode("ascii")).hexdigest()[:16]
