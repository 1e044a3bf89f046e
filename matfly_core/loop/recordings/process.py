"""The flight's writers in one process of their own, beside the loop.

The recordings encode their messages in Python (rosbags serialises every message, Rerun's
archetypes are built in Python) and the onboard video pipes every raw frame to ffmpeg: on a
thread of the loop's process that work takes turns with the loop for the interpreter lock and
lands its system calls on the loop's core. :class:`ProcessWriter` runs every recorder of a
flight (:class:`RecorderSpec`: the Rerun file, the bag, the video) in one child process, each
frame handed over once: the raw image through shared memory (:mod:`.frame_ring`; pickled where
the child is spawned), the rest of the frame's sample pickled through a bounded queue. The
child encodes the frame's JPEG once for every recorder, so the loop's process neither encodes
nor copies a frame into a pipe.

Same interface and failure rules as
:class:`~matfly_core.loop.recordings.background.BackgroundWriter`: ``writer(sample)`` queues
(bounded: a slow writer slows the loop instead of filling the memory), ``close()`` writes the
rest and closes every recording, a recorder's failure stops the flight with
:class:`~matfly_core.loop.recordings.background.RecordingError` naming it (the others are still
closed whole).

A command that flies once (``fly``) starts the writer at its very beginning
(:func:`prestart`, before the scenario and the detector are loaded): the child then loads the
recorders' libraries (:data:`WARM_UP`: Rerun alone is 0.7 s of CPU) on the core the loop's
process leaves idle while it sets up, and waits for the flight's recorders.

The child is forked before the flight's threads start (spawned where the platform does not
fork; the caller's script is never run again there: :mod:`matfly_core.common.spawned`), ignores
Ctrl-C (the loop stops it, so that it closes its files) and stops by itself when the loop's
process is gone. Inside a daemonic process (a Dask worker) no child can be started:
:func:`writers_for` then gives a thread a recorder.
"""
from __future__ import annotations

import dataclasses
import multiprocessing
import os
import signal
from typing import Any, Callable, Optional, Sequence

from ...common.spawned import CONTEXT, start_child
from .background import BackgroundWriter, RecordingError, close_all, queue_frames
from .frame_ring import FrameRing
from .stream import FrameSample

__all__ = ["RecorderSpec", "ProcessWriter", "writers_for", "prestart", "discard_prestarted", "WARM_UP"]

_FIELDS = tuple(f.name for f in dataclasses.fields(FrameSample) if not f.name.startswith("_") and f.name != "image")


@dataclasses.dataclass(frozen=True)
class RecorderSpec:
    """A recorder to start in the writer: ``make(*args)`` (picklable; it has
    ``__call__(sample)`` and ``close()``), ``name`` naming it in errors and figures ("rerun",
    "rosbag", "video"), ``path`` the file it writes (named in errors)."""

    name: str
    make: Callable
    args: tuple
    path: Any = None


#: the forked child's frame ring (None in the loop's process and in a spawned child)
_RING: FrameRing | None = None

#: what a writer started ahead of its flight (:func:`prestart`) loads while it waits, by recorder name
WARM_UP = {
    "rerun": ("rerun", "matfly_core.loop.recordings.rerun"),
    "rosbag": ("rosbags.rosbag2", "matfly_core.loop.recordings.rosbag"),
    "video": ("imageio_ffmpeg", "cv2", "matfly_core.loop.flight_outputs", "matfly_core.loop.recordings.video"),
}

#: the writer started ahead of the flight, not yet given its recorders
_PRESTARTED: "ProcessWriter | None" = None


def _rebuilt(fields: dict, slot: Optional[int], image: Any) -> FrameSample:
    """The child's FrameSample: its raw image from the ring's ``slot`` (forked) or as
    pickled (``image``, spawned); its JPEG is encoded there, once, when a recorder asks."""
    return FrameSample(image=_RING.read(slot) if slot is not None else image, **fields)


class _Shipped:
    """A FrameSample on its way to the child: its fields and the ring slot the loop copied
    the image into (without a ring, the image itself)."""

    def __init__(self, sample: FrameSample, slot: Optional[int]) -> None:
        self.sample, self.slot = sample, slot

    def __reduce__(self) -> tuple:
        s = self.sample
        return _rebuilt, ({f: getattr(s, f) for f in _FIELDS}, self.slot, s.image if self.slot is None else None)


def _one_line(exc: BaseException) -> str:
    return " ".join(str(exc).split())


def _warm_up(names: Sequence[str]) -> None:
    """Load what the recorders ``names`` need (:data:`WARM_UP`); a library that fails to load
    is left to the recorder, which names it when it starts."""
    import importlib
    for name in names:
        for module in WARM_UP.get(name, ()):
            try:
                importlib.import_module(module)
            except Exception:  # noqa: BLE001 - reported by the recorder itself
                pass
    if "rosbag" in names:
        try:
            from .rosbag import typestore
            typestore()
        except Exception:  # noqa: BLE001 - as above
            pass


def _next(samples: Any, parent: int) -> Any:
    """The next item of the queue; None once the loop's process is gone."""
    import queue
    while True:
        try:
            return samples.get(timeout=1.0)
        except queue.Empty:
            if os.getppid() != parent:
                return None


def _child(specs: Sequence[RecorderSpec] | None, samples: Any, report: Any, parent: int, ring: FrameRing | None,
           warm: Sequence[str] = ()) -> None:
    import time
    global _RING
    _RING = ring
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)      # not the parent's clean-up handler (forked)
    if specs is None:                                  # started ahead of the flight: load, then wait
        _warm_up(warm)
        specs = _next(samples, parent)
        if specs is None:                              # no flight came
            return
    cpu = {s.name: 0.0 for s in specs}
    recorders: dict = {}
    failed: set = set()

    def run(spec: RecorderSpec, what: Callable) -> None:
        c0 = time.thread_time()
        try:
            what()
        except BaseException as exc:  # noqa: BLE001 - reported to the loop, which stops
            failed.add(spec.name)
            report.send(("error", spec.name, type(exc).__name__, _one_line(exc)))
        cpu[spec.name] += time.thread_time() - c0

    for spec in specs:
        run(spec, lambda spec=spec: recorders.__setitem__(spec.name, spec.make(*spec.args)))
    while True:
        item = _next(samples, parent)
        if item is None:                               # the end, or the loop's process is gone
            break
        for spec in specs:
            if spec.name not in failed:
                run(spec, lambda spec=spec: recorders[spec.name](item))
    for spec in specs:
        if spec.name in recorders:
            run(spec, recorders[spec.name].close)
    report.send(("closed", cpu, {n: getattr(r, "elapsed", None) for n, r in recorders.items()}))


class ProcessWriter:
    """The recorders ``specs`` run in one child process, each frame handed to each in turn.

    ``frame_shape``: the (H, W, 3) shape of the flight's images; they travel through a
    :class:`FrameRing` of ``maxsize + 2`` slots where the child is forked (``copies_image``:
    the image is then copied out of the loop's buffer before ``writer(sample)`` returns);
    ``maxsize`` frames wait at most (default :func:`~.background.queue_frames`). Once
    closed, ``cpu_s`` maps each recorder's name to its CPU time in the child [s] and
    ``elapsed_s`` to its own ``elapsed`` (None where it has none).

    ``specs=None`` with ``names`` starts the child ahead of the flight (:func:`prestart`): it
    loads the libraries of the recorders ``names`` and waits; :meth:`begin` hands it the
    recorders."""

    def __init__(self, specs: Sequence[RecorderSpec] | None, frame_shape: Sequence[int],
                 maxsize: int | None = None, names: Sequence[str] = ()) -> None:
        self.specs = tuple(specs) if specs is not None else None
        if self.specs is not None:
            names = tuple(s.name for s in self.specs)
        self.names = tuple(names)
        if not self.names:
            raise ValueError("a writer process needs at least one recorder")
        self.frame_shape = tuple(int(v) for v in frame_shape)
        maxsize = queue_frames(self.frame_shape) if maxsize is None else int(maxsize)
        self._paths = {s.name: s.path for s in self.specs or ()}
        self._ring = FrameRing(maxsize + 2, frame_shape) if CONTEXT.get_start_method() == "fork" else None
        self.copies_image = self._ring is not None
        self._samples = CONTEXT.Queue(maxsize=maxsize)
        self._report, child_end = CONTEXT.Pipe(duplex=False)
        self.error: tuple | None = None
        self.cpu_s: dict = {}
        self.elapsed_s: dict = {}
        self._closed = False
        self._proc = start_child(_child, (self.specs, self._samples, child_end, os.getpid(), self._ring,
                                          self.names), f"matfly-{'-'.join(self.names)}-writer")
        child_end.close()

    def begin(self, specs: Sequence[RecorderSpec]) -> None:
        """Hand a writer started ahead of its flight its recorders ``specs`` (the ``names``
        it was started with, in any order)."""
        if self.specs is not None:
            raise RuntimeError("this writer has its recorders already")
        specs = tuple(specs)
        if sorted(s.name for s in specs) != sorted(self.names):
            raise ValueError(f"a writer started for {', '.join(self.names)} cannot write "
                             f"{', '.join(s.name for s in specs)}")
        self.specs, self.names = specs, tuple(s.name for s in specs)
        self._paths = {s.name: s.path for s in specs}
        self._samples.put(specs)

    def _poll(self) -> None:
        while self._report.poll():
            try:
                msg = self._report.recv()
            except EOFError:
                break
            if msg[0] == "error" and self.error is None:
                self.error = msg[1:]
            elif msg[0] == "closed":
                self.cpu_s, self.elapsed_s = msg[1], msg[2]

    def _raise(self) -> None:
        name, kind, text = self.error
        path = self._paths.get(name)
        where = f" ({path})" if path is not None else ""
        raise RecordingError(f"the {name} recording{where} failed: {kind}: {text}")

    def _ended(self) -> None:
        self.error = (" and ".join(self.names), "ProcessError",
                      f"the writer's process ended (exit code {self._proc.exitcode})")

    def __call__(self, sample: FrameSample) -> None:
        """Queue ``sample`` for the child (blocks while the queue is full)."""
        if self.specs is None:
            raise RuntimeError("a writer started ahead of its flight needs begin(specs) first")
        self._poll()
        if self.error is not None:
            self._raise()
        if not self._proc.is_alive():
            self._ended()
            self._raise()
        slot = self._ring.write(sample.image) if self._ring is not None else None
        self._samples.put(_Shipped(sample, slot))

    def close(self) -> None:
        """Write what is queued, close every recording, wait for the child."""
        if not self._closed:
            self._closed = True
            if self.specs is None:                     # started ahead, never given its recorders:
                self._proc.terminate()                 # it has written nothing
            elif self._proc.is_alive():
                self._samples.put(None)
            self._proc.join()
            self._poll()
            self._samples.close()
            if self._proc.exitcode not in (0, None) and self.error is None and self.specs is not None:
                self._ended()
        if self.error is not None:
            self._raise()


def prestart(names: Sequence[str], frame_shape: Sequence[int]) -> None:
    """Start the writer process of the recorders ``names`` ("rerun", "rosbag", "video") for
    images of ``frame_shape`` (H, W, 3) now, ahead of the flight: it loads their libraries
    while this process sets the flight up, and the next :func:`writers_for` of the same
    recorders and frame shape takes it. Nothing where no process may be started, or for no
    names. A writer that no flight takes stops with this process, having written nothing."""
    global _PRESTARTED
    names = tuple(names)
    if not names or multiprocessing.current_process().daemon:
        return
    discard_prestarted()
    _PRESTARTED = ProcessWriter(None, frame_shape, names=names)


def discard_prestarted() -> None:
    """Stop the writer :func:`prestart` started if no flight took it (it has written nothing)."""
    global _PRESTARTED
    w, _PRESTARTED = _PRESTARTED, None
    if w is not None:
        w.close()


def _take_prestarted(specs: Sequence[RecorderSpec], frame_shape: Sequence[int]) -> "ProcessWriter | None":
    """The writer :func:`prestart` started, given ``specs``, when it was started for them
    and for ``frame_shape``; None otherwise (a writer started for something else is stopped)."""
    global _PRESTARTED
    w = _PRESTARTED
    if w is None:
        return None
    _PRESTARTED = None
    if (sorted(w.names) == sorted(s.name for s in specs) and w.frame_shape == tuple(int(v) for v in frame_shape)
            and w._proc.is_alive()):
        w.begin(specs)
        return w
    w.close()
    return None


def writers_for(specs: Sequence[RecorderSpec], frame_shape: Sequence[int], in_process: bool = True) -> list:
    """The writers of ``specs``: one :class:`ProcessWriter` for all when ``in_process`` and
    this process may start one (not a daemonic process: the one :func:`prestart` started
    for them, if any), else a :class:`BackgroundWriter` thread a recorder (none for no
    specs)."""
    if not specs:
        return []
    if in_process and not multiprocessing.current_process().daemon:
        return [_take_prestarted(specs, frame_shape) or ProcessWriter(specs, frame_shape)]
    out: list = []
    try:
        for s in specs:
            out.append(BackgroundWriter(s.make(*s.args), s.name, maxsize=queue_frames(frame_shape)))
    except BaseException:
        close_all(out)
        raise
    return out
