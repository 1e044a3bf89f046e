"""The onboard video (``onboard.mp4``: the frames with the boxes drawn, H.264) written from
the per-frame stream, so that it is drawn and encoded beside the loop like the recordings
(in the writer process of :mod:`matfly_core.loop.recordings.process`)."""
from __future__ import annotations

import time
from pathlib import Path

from ...blocks import Observation
from .stream import FrameSample

__all__ = ["OnboardVideo", "X264_OPTIONS"]

#: ffmpeg's options for the onboard video: x264's default quality, its ultrafast preset, one thread
X264_OPTIONS = ("-preset", "ultrafast", "-crf", "23", "-threads", "1")


class OnboardVideo:
    """``onboard.mp4`` at ``path``, ``fps`` [1/s] the vision rate: each frame drawn by
    :func:`matfly_core.loop.flight_outputs.draw_overlay` (true box, estimate, distance vector,
    time and source) and encoded with imageio's ffmpeg (libx264, yuv420p) at x264's default
    quality (CRF 23) with its "ultrafast" preset on one thread: on the 33 s flight's 661
    frames at 400 x 300, 1.3 s of CPU against "superfast"'s 2.1 s and "veryfast"'s 3.1 s, for a
    file 1.5 times "superfast"'s, so that the encoder keeps beside the loop on the second core
    of a 2-core machine with the recordings. ``elapsed``: the time spent drawing and
    encoding [s]."""

    def __init__(self, path: str | Path, fps: float) -> None:
        import imageio.v2 as imageio
        self.path = Path(path)
        self.writer = imageio.get_writer(self.path, fps=fps, codec="libx264", pixelformat="yuv420p",
                                         macro_block_size=2, quality=None, ffmpeg_log_level="error",
                                         output_params=list(X264_OPTIONS))
        self.elapsed = 0.0

    def __call__(self, s: FrameSample) -> None:
        from ..flight_outputs import draw_overlay
        t0 = time.perf_counter()
        obs = Observation(s.box_estimate, s.source)
        self.writer.append_data(draw_overlay(s.image, obs, s.box_truth, s.t))
        self.elapsed += time.perf_counter() - t0

    def close(self) -> None:
        self.writer.close()
