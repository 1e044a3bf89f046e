"""A writer in a process of its own, for a recorder whose encoding is Python (the ROS 2 bag:
rosbags serialises every message in Python). A thread beside the loop shares the loop's
interpreter lock, so Python work there still takes turns with the loop; a process has its
own and runs on another core. Same interface and failure rules as
:class:`~matfly_core.loop.recordings.background.BackgroundWriter`: ``writer(sample)`` queues
(bounded), ``close()`` writes the rest and closes the recording, a failure stops the flight
with :class:`~matfly_core.loop.recordings.background.RecordingError` naming the writer.

The child is forked before the flight's threads start (spawned where the platform does not
fork; the caller's script is never run again there: :mod:`matfly_core.common.spawned`), ignores Ctrl-C (the loop stops it, so that it closes its file) and stops by itself
when the loop's process is gone. Inside a daemonic process (a Dask worker) no child can be
started: :func:`writer_for` then gives a thread.
"""
from __future__ import annotations

import dataclasses
import multiprocessing
import os
import signal
from typing import Any, Callable

from ...common.spawned import CONTEXT, start_child
from .background import QUEUE_FRAMES, BackgroundWriter, RecordingError
from .stream import JPEG_QUALITY, FrameSample

__all__ = ["ProcessWriter", "writer_for"]

_FIELDS = tuple(f.name for f in dataclasses.fields(FrameSample) if not f.name.startswith("_") and f.name != "image")


def _rebuilt(fields: dict, jpeg: bytes) -> FrameSample:
    """The child's FrameSample: every field, the image as its JPEG bytes only (what the
    recordings write; ``image`` is None)."""
    sample = FrameSample(image=None, **fields)
    sample._jpeg[JPEG_QUALITY] = jpeg
    return sample


class _Shipped:
    """A FrameSample on its way to a child: pickled (by the queue's feeder thread, beside the
    loop) as its fields and its JPEG bytes, encoded there once for every writer (OpenCV's
    encoder releases the interpreter lock), so the raw image never crosses the pipe."""

    def __init__(self, sample: FrameSample) -> None:
        self.sample = sample

    def __reduce__(self) -> tuple:
        s = self.sample
        return _rebuilt, ({f: getattr(s, f) for f in _FIELDS}, s.jpeg())


def _child(make: Callable, args: tuple, samples: Any, report: Any, parent: int) -> None:
    import queue
    import time
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)      # not the parent's clean-up handler (forked)
    c0 = time.process_time()
    error = None
    try:
        recorder = make(*args)
    except BaseException as exc:  # noqa: BLE001
        report.send(("error", type(exc).__name__, str(exc)))
        return
    while True:
        try:
            item = samples.get(timeout=1.0)
        except queue.Empty:
            if os.getppid() != parent:                 # the loop's process is gone: close and stop
                break
            continue
        if item is None:
            break
        if error is None:
            try:
                recorder(item)
            except BaseException as exc:  # noqa: BLE001 - reported to the loop, which stops
                error = exc
                report.send(("error", type(exc).__name__, str(exc)))
    try:
        recorder.close()
    except BaseException as exc:  # noqa: BLE001
        if error is None:
            report.send(("error", type(exc).__name__, str(exc)))
    report.send(("closed", time.process_time() - c0))


class ProcessWriter:
    """``make(*args)`` (a recorder class and its arguments, picklable) run in a child
    process; ``name`` names it in errors; ``path`` is the recording's path."""

    def __init__(self, make: Callable, args: tuple, name: str, path: Any = None, maxsize: int = QUEUE_FRAMES) -> None:
        self.name, self.path = name, path
        self._samples = CONTEXT.Queue(maxsize=maxsize)
        self._report, child_end = CONTEXT.Pipe(duplex=False)
        self.error: tuple | None = None
        self.cpu_s = 0.0
        self._closed = False
        self._proc = start_child(_child, (make, args, self._samples, child_end, os.getpid()), f"matfly-{name}-writer")
        child_end.close()

    def _poll(self) -> None:
        while self._report.poll():
            try:
                msg = self._report.recv()
            except EOFError:
                break
            if msg[0] == "error" and self.error is None:
                self.error = msg[1:]
            elif msg[0] == "closed":
                self.cpu_s = msg[1]

    def _raise(self) -> None:
        kind, text = self.error
        where = f" ({self.path})" if self.path is not None else ""
        raise RecordingError(f"the {self.name} recording{where} failed: {kind}: {' '.join(text.split())}")

    def __call__(self, sample: FrameSample) -> None:
        """Queue ``sample`` for the child (blocks while the queue is full)."""
        self._poll()
        if self.error is not None:
            self._raise()
        if not self._proc.is_alive():
            self.error = ("ProcessError", f"the writer's process ended (exit code {self._proc.exitcode})")
            self._raise()
        self._samples.put(_Shipped(sample))

    def close(self) -> None:
        """Write what is queued, close the recording, wait for the child."""
        if not self._closed:
            self._closed = True
            if self._proc.is_alive():
                self._samples.put(None)
            self._proc.join()
            self._poll()
            self._samples.close()
            if self._proc.exitcode not in (0, None) and self.error is None:
                self.error = ("ProcessError", f"the writer's process ended (exit code {self._proc.exitcode})")
        if self.error is not None:
            self._raise()


def writer_for(name: str, make: Callable, args: tuple, path: Any, in_process: bool) -> Any:
    """A :class:`ProcessWriter` when ``in_process`` and this process may start one (not a
    daemonic process), else a :class:`BackgroundWriter` thread."""
    if in_process and not multiprocessing.current_process().daemon:
        return ProcessWriter(make, args, name, path)
    return BackgroundWriter(make(*args), name)
