"""A writer beside the flight loop: a thread fed by a bounded queue, around any recorder.

The loop hands each :class:`~matfly_core.loop.recordings.stream.FrameSample` to
:class:`BackgroundWriter` (``writer(sample)``: a queue put, microseconds) and flies on;
the thread encodes and writes. The queue is bounded (:func:`queue_frames`), so a writer
slower than the loop slows the loop down instead of filling the memory. A writer that
fails stops the flight: the next ``writer(sample)`` (or ``close()``) raises
:class:`RecordingError`, one line naming the writer and its error; what it had written is
closed and stays readable.
"""
from __future__ import annotations

import queue
import threading
import time
from typing import Any, Iterable

__all__ = ["BackgroundWriter", "RecordingError", "close_all", "QUEUE_FRAMES", "QUEUE_BYTES", "queue_frames"]

#: frames a queue holds where the frame size is not known, and at least
QUEUE_FRAMES = 48
#: the memory the frames waiting for a writer may take [bytes]: 93 frames at 400 x 300 (4.6 s of
#: flight at 20 Hz), so that a writer still loading its libraries (Rerun, rosbags, ffmpeg:
#: about a second) holds the loop up less. 128 MiB made the 33 s flight's whole ``fly``
#: command no quicker (1.01x, paired by farm-bench, 6 runs each) for 95 MiB more memory.
QUEUE_BYTES = 32 * 2**20


def queue_frames(frame_shape: tuple) -> int:
    """The frames a writer's queue holds for images of ``frame_shape`` (H, W, 3):
    :data:`QUEUE_BYTES` of them, at least :data:`QUEUE_FRAMES` and at most 1000."""
    frame_bytes = max(1, int(frame_shape[0]) * int(frame_shape[1]) * 3)
    return int(min(1000, max(QUEUE_FRAMES, QUEUE_BYTES // frame_bytes)))

_STOP = object()


class RecordingError(OSError):
    """A recording's writer failed (the message names the writer and its error; an OSError,
    so the command line prints it as one line)."""


class BackgroundWriter:
    """Run ``recorder`` (``recorder(sample)`` per frame, ``recorder.close()`` once) in a
    thread of its own; ``name`` names it in errors ("rerun", "rosbag", ...)."""

    def __init__(self, recorder: Any, name: str, maxsize: int = QUEUE_FRAMES) -> None:
        self.recorder, self.name = recorder, name
        self.path = getattr(recorder, "path", None)
        self._queue: queue.Queue = queue.Queue(maxsize=maxsize)
        self.error: BaseException | None = None
        self.names = (name,)
        self.cpu_s: dict = {}            # {name: CPU time of the writer's thread [s]}, known once closed
        self._closed = False
        self._thread = threading.Thread(target=self._run, name=f"matfly-{name}-writer", daemon=True)
        self._thread.start()

    def _fail(self, exc: BaseException) -> None:
        if self.error is None:
            self.error = exc

    def _run(self) -> None:
        c0 = time.thread_time()
        while True:
            item = self._queue.get()
            if item is _STOP:
                break
            if self.error is None:
                try:
                    self.recorder(item)
                except BaseException as exc:  # noqa: BLE001 - reported to the loop, which stops
                    self._fail(exc)
        try:
            self.recorder.close()
        except BaseException as exc:  # noqa: BLE001
            self._fail(exc)
        self.cpu_s = {self.name: time.thread_time() - c0}

    @property
    def elapsed_s(self) -> dict:
        """{name: the recorder's own ``elapsed`` [s] or None}."""
        return {self.name: getattr(self.recorder, "elapsed", None)}

    def _raise(self) -> None:
        exc = self.error
        where = f" ({self.path})" if self.path is not None else ""
        raise RecordingError(f"the {self.name} recording{where} failed: {type(exc).__name__}: "
                             f"{' '.join(str(exc).split())}") from exc

    def __call__(self, sample: Any) -> None:
        """Queue ``sample`` (blocks while the queue is full); RecordingError once the
        writer has failed."""
        if self.error is not None:
            self._raise()
        self._queue.put(sample)

    def close(self) -> None:
        """Write what is queued, close the recording, wait for the thread; RecordingError
        if the writer failed on the way. Closing twice is a no-op."""
        if not self._closed:
            self._closed = True
            self._queue.put(_STOP)
            self._thread.join()
        if self.error is not None:
            self._raise()


def close_all(recorders: Iterable[Any]) -> None:
    """Close every recorder (each one, even when another fails), then raise the first
    failure."""
    first: BaseException | None = None
    for r in recorders:
        try:
            r.close()
        except BaseException as exc:  # noqa: BLE001
            first = first or exc
    if first is not None:
        raise first
