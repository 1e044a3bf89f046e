"""One flight as one task: what a sweep's worker runs, and the blocks it keeps between flights.

:func:`run_flight` flies a :class:`FlightTask` and returns its results row (a dict of plain
values): in memory with ``sim.fly``, or with ``sim.write_flight`` into the task's log folder
(``log.npz`` and ``summary.json``, no video, replay or plot). A flight that raises is a row
with status "error" and the exception as its message; the worker goes on.

Each worker process keeps the expensive blocks between flights (:class:`BlockCache`): the
scenario (world meshes, car runs), the vision block (the cascade detector), the renderer (it
caches each world's arrays) and the plug-in blocks (:mod:`matfly_core.plugins`). A
cached block is used again only for a configuration that agrees on every field the block is
built from (:data:`BLOCK_INPUTS`: a car colour builds a new scenario, not a new detector); a
FlightConfig field this module does not know (a field added later) counts as one every block
is built from, so a new field can make the cache miss, never fly a wrong block. ``fly``
resets every block before it flies (a renderer with camera effects starts its frame count
again, so every flight's k-th frame gets the noise of seed ``effects.seed + k``). Everything else (reference generator, controller, vehicle) is built fresh for every
flight by ``sim.default_blocks``, which also builds the cached blocks on a miss: a sweep flies
exactly what ``fly(config, Blocks(...))`` flies.
"""
from __future__ import annotations

import json
import os
import socket
import time
from collections import OrderedDict
from dataclasses import dataclass, field, fields
from pathlib import Path
from typing import Any, Mapping, Optional

from .runid import canonical_json

__all__ = ["FlightTask", "run_flight", "BlockCache", "START_TOPIC", "setup_process", "METRICS"]

#: the Dask event topic a worker logs each flight's start to (the sweep counts attempts with it)
START_TOPIC = "matfly-flight-start"
#: the figures of a flight's summary that a results row keeps (units: s, -, -, m, -, deg)
METRICS = ("ended_at_s", "tracked_fraction", "iou_ok_fraction", "standoff_rms_m",
           "standoff_within_3m_fraction", "max_tilt_deg")
#: FlightConfig fields each cached block is built from (read in ``sim.default_blocks``)
BLOCK_INPUTS = {
    "scenario": frozenset({"scenario", "scenario_params", "seed", "duration", "car_color", "car_model"}),
    "vision": frozenset({"vision", "detector", "width", "height"}),
    "renderer": frozenset({"effects"}),
}
#: FlightConfig fields known to shape none of the cached blocks (the loop, the reference
#: generator, the controller and the vehicle read them; ``record``: what write_flight writes)
LOOP_ONLY_FIELDS = frozenset({"dt", "control_dt", "vision_dt", "standoff", "start_height", "area_ref",
                              "reference_gains", "flight_gains", "unstable_tilt_deg", "lost_timeout_s",
                              "air_drag_cda", "record"})
_KNOWN_FIELDS = LOOP_ONLY_FIELDS.union(*BLOCK_INPUTS.values())


@dataclass(frozen=True)
class FlightTask:
    """One flight of a sweep: ``run_id``, the :class:`~matfly_core.loop.sim.FlightConfig`,
    ``log_dir`` (the run's folder for ``log.npz`` and ``summary.json``, or None: fly in
    memory), ``sweep`` (a token naming the sweep in the workers' start events) and
    ``blocks`` (the plug-in blocks, kind -> spec text; empty: the book's)."""

    run_id: str
    config: Any
    log_dir: Optional[str] = None
    sweep: str = ""
    blocks: Mapping[str, str] = field(default_factory=dict)


class BlockCache:
    """The blocks a worker keeps between flights, each kind in a small LRU (most recent
    last); ``hits`` and ``misses`` count, per kind, the flights that found or built one."""

    SIZES = {"scenario": 6, "vision": 4, "renderer": 4, "plugins": 8}

    def __init__(self) -> None:
        self._store: dict[str, OrderedDict] = {name: OrderedDict() for name in self.SIZES}
        self.hits = {name: 0 for name in self.SIZES}
        self.misses = {name: 0 for name in self.SIZES}
        self._factories: dict[tuple[str, str], tuple] = {}

    def _get(self, store: str, key: str) -> Any:
        d = self._store[store]
        if key in d:
            d.move_to_end(key)
            self.hits[store] += 1
            return d[key]
        self.misses[store] += 1
        return None

    def _put(self, store: str, key: str, value: Any) -> None:
        d = self._store[store]
        d[key] = value
        d.move_to_end(key)
        while len(d) > self.SIZES[store]:
            d.popitem(last=False)

    def plugin(self, kind: str, text: str, config: Any) -> Any:
        """The plug-in block ``text`` (a spec of :mod:`~matfly_core.plugins`) for a
        flight of ``config``: one per spec, or per spec and configuration when its factory
        takes ``config``; imported, built and checked on a miss (ValueError if it fails)."""
        from ..plugins import BlockSpec, takes_config
        if (kind, text) not in self._factories:
            spec = BlockSpec.parse(kind, text)
            factory = spec.load()
            self._factories[kind, text] = (spec, factory, takes_config(factory))
        spec, factory, per_config = self._factories[kind, text]
        key = canonical_json([kind, text] + ([config.as_dict()] if per_config else []))
        block = self._get("plugins", key)
        if block is None:
            block = spec.build(config, factory)
            self._put("plugins", key, block)
        return block

    @staticmethod
    def key(block: str, config: Any) -> str:
        """The cache key of ``block`` for ``config``: the fields it is built from, and
        every field this module does not know."""
        inputs = BLOCK_INPUTS[block]
        d = config.as_dict()
        return canonical_json({f.name: d[f.name] for f in fields(config)
                               if f.name in inputs or f.name not in _KNOWN_FIELDS})

    def blocks_for(self, config: Any, plugins: Mapping[str, str] | None = None) -> Any:
        """The ``sim.Blocks`` of a flight of ``config`` with the plug-in blocks ``plugins``
        (kind -> spec text): cached scenario, vision, renderer and plug-ins where they fit,
        the rest built fresh."""
        from ..loop.sim import Blocks, default_blocks
        plugins = dict(plugins or {})
        given = {kind: self.plugin(kind, text, config) for kind, text in plugins.items()}
        keys = {name: self.key(name, config) for name in BLOCK_INPUTS if name not in plugins}
        for name, k in keys.items():
            block = self._get(name, k)                   # fly() resets every block
            if block is not None:
                given[name] = block
        blocks = default_blocks(config, Blocks(**given))
        for name, k in keys.items():
            self._put(name, k, getattr(blocks, name))
        return blocks


_CACHE: BlockCache | None = None
_SET_UP = False


def setup_process() -> None:
    """Once per process: glibc keeps freed memory (``render.tune_malloc``: the rasteriser's
    per-frame buffers) and OpenCV runs single-threaded (the workers are the parallelism;
    one worker per core)."""
    global _SET_UP
    if _SET_UP:
        return
    import cv2

    from ..rendering.render import tune_malloc
    from ..loop import sim  # noqa: F401 - the loop's imports, paid here and not in the first flight
    tune_malloc()
    cv2.setNumThreads(1)
    _SET_UP = True


def _worker() -> Any:
    try:
        from distributed import get_worker
        return get_worker()
    except (ImportError, ValueError):
        return None


def worker_name() -> str:
    """The Dask worker's address, or ``host:pid`` outside a Dask worker."""
    w = _worker()
    return str(w.address) if w is not None else f"{socket.gethostname()}:{os.getpid()}"


def _one_line(text: str, limit: int = 500) -> str:
    text = " ".join(str(text).split())
    return text if len(text) <= limit else text[: limit - 3] + "..."


def summary_row(summary: dict) -> dict:
    """A results row from a flight's ``summary.json`` figures."""
    row = {"status": summary["status"], "message": _one_line(summary.get("message", ""))}
    for m in METRICS:
        v = summary.get(m)
        row[m] = None if v is None else float(v)
    row["ended_on_followed_car"] = summary.get("ended_on_car") == summary.get("followed_car")
    row["flight_wall_s"] = float(summary["wall_s"])
    return row


def error_row(exc: BaseException) -> dict:
    """The results row of a flight that raised ``exc``."""
    row = {"status": "error", "message": _one_line(f"{type(exc).__name__}: {exc}")}
    row.update({m: None for m in METRICS})
    row["ended_on_followed_car"] = None
    row["flight_wall_s"] = None
    return row


def _note_blocks(path: Path, summary: dict, blocks: Mapping[str, str]) -> None:
    from ..loop.flight_outputs import json_default
    from ..common.io import atomic_write_text
    summary["blocks"] = dict(blocks)
    atomic_write_text(path, json.dumps(summary, indent=2, default=json_default) + "\n")


def cache() -> BlockCache:
    """This process's block cache."""
    global _CACHE
    if _CACHE is None:
        _CACHE = BlockCache()
    return _CACHE


def run_flight(task: FlightTask) -> dict:
    """Fly ``task`` and return its results row: status, message, the :data:`METRICS`,
    ``ended_on_followed_car``, ``flight_wall_s`` (the loop, s), ``wall_s`` (the whole task
    on the worker: blocks, flight and files; the process's one-off set-up apart, s) and
    ``worker``."""
    setup_process()
    t0 = time.perf_counter()
    w = _worker()
    if w is not None:
        w.log_event(START_TOPIC, {"run_id": task.run_id, "sweep": task.sweep, "worker": str(w.address)})
    from ..loop.sim import fly, write_flight
    try:
        blocks = cache().blocks_for(task.config, task.blocks)
        if task.log_dir is not None:
            res = write_flight(task.config, task.log_dir, blocks=blocks, video=False, replay=False, plot=False)
            if task.blocks:                            # the summary names the plug-ins it flew
                _note_blocks(Path(task.log_dir) / "summary.json", res.summary, task.blocks)
        else:
            res = fly(task.config, blocks)
        row = summary_row(res.summary)
    except Exception as exc:  # noqa: BLE001 - a flight that raises is a row, the sweep goes on
        row = error_row(exc)
    row["wall_s"] = time.perf_counter() - t0
    row["worker"] = str(w.address) if w is not None else worker_name()
    return row
