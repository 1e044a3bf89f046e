"""The loop's sink for every writer of a flight folder: the recordings and the onboard video.

``fly(config, blocks, sinks=[sink])`` hands :class:`RecordingSink` each frame's
:class:`~matfly_core.loop.flight_log.FrameRecord`; the sink makes it into one
:class:`~matfly_core.loop.recordings.stream.FrameSample` (:func:`~.stream.sample_from_record`:
the image copied) and queues it to the writers: one process beside the loop for every recorder
(:mod:`.process`, which encodes the JPEG once for all), or a thread a recorder where no process
may be started (:mod:`.background`). Closing it closes
every writer; used as a context manager it closes them however the flight ends, so what they
wrote stays readable up to the last frame.
"""
from __future__ import annotations

import contextlib
from pathlib import Path
from typing import Any, Sequence

from .background import close_all
from .stream import sample_from_record

__all__ = ["RecordingSink"]


class RecordingSink:
    """Hand every frame to ``writers`` (callables taking a FrameSample, with ``close()``)."""

    def __init__(self, writers: Sequence[Any]) -> None:
        self.writers = list(writers)
        # the frame is copied once: by the writer process into its ring, else here for the threads
        self._copy = not all(getattr(w, "copies_image", False) for w in self.writers)

    @classmethod
    def open(cls, config: Any, blocks: Any, folder: str | Path, video: bool = True) -> "RecordingSink":
        """The writers of a flight folder ``folder``: the recordings of ``config.record``
        (:func:`matfly_core.loop.recordings.recorder_specs`) and, with ``video``,
        ``onboard.mp4`` (:class:`~.video.OnboardVideo`), all in one process beside the loop
        (:func:`~.process.writers_for`: threads where no process may be started).
        ``blocks``: the filled-in ``sim.Blocks``."""
        from . import recorder_specs
        from .process import RecorderSpec, writers_for
        from .stream import flight_info
        from .video import OnboardVideo
        folder = Path(folder)
        specs = recorder_specs(config.record, folder, flight_info(config, blocks)) if config.record else []
        if video:
            path = folder / "onboard.mp4"
            specs.append(RecorderSpec("video", OnboardVideo, (path, 1.0 / config.vision_dt), path))
        return cls(writers_for(specs, (int(blocks.camera.height), int(blocks.camera.width), 3)))

    def __call__(self, record: Any) -> None:
        if self.writers:
            sample = sample_from_record(record, copy_image=self._copy)
            for w in self.writers:
                w(sample)

    @property
    def cpu_s(self) -> dict:
        """Each recorder's CPU time [s] by name (known once closed)."""
        return {n: c for w in self.writers for n, c in getattr(w, "cpu_s", {}).items()}

    @property
    def video_s(self) -> float:
        """The time spent drawing and encoding the onboard video [s] (known once closed)."""
        return sum(float(getattr(w, "elapsed_s", {}).get("video") or 0.0) for w in self.writers)

    def close(self) -> None:
        """Close every writer (each one, even when another fails); raise the first failure."""
        close_all(self.writers)

    def __enter__(self) -> "RecordingSink":
        return self

    def __exit__(self, exc_type: Any, exc: Any, tb: Any) -> None:
        if exc_type is None:
            self.close()
        else:
            with contextlib.suppress(Exception):
                self.close()                    # every recording whole up to its last frame
