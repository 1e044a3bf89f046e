"""The onboard video (``onboard.mp4``: the frames with the boxes drawn, H.264) written from
the per-frame stream, so that it is drawn and encoded beside the loop like the recordings
(in the writer process of :mod:`matfly_core.loop.recordings.process`)."""
from __future__ import annotations

import time
from pathlib import Path

import numpy as np

from ...blocks import Observation
from .stream import FrameSample

__all__ = ["OnboardVideo", "X264_OPTIONS", "yuv420_frame"]

#: ffmpeg's options for the onboard video: x264's default quality, its ultrafast preset, one thread
X264_OPTIONS = ("-preset", "ultrafast", "-crf", "23", "-threads", "1")


def yuv420_frame(rgb: np.ndarray) -> np.ndarray:
    """``rgb`` (H, W, 3) uint8 as one planar YUV 4:2:0 frame (I420: Y, then U, then V; BT.601
    limited range, what ffmpeg's own conversion to ``yuv420p`` gives), of the even size
    (H + H % 2, W + W % 2): an odd size gains a copy of its last row or column, as 4:2:0 needs
    pairs of pixels. OpenCV's converter takes 0.2 ms at 400 x 300 where ffmpeg's takes 1 ms."""
    import cv2
    H, W = rgb.shape[:2]
    if H % 2 or W % 2:
        rgb = cv2.copyMakeBorder(rgb, 0, H % 2, 0, W % 2, cv2.BORDER_REPLICATE)
    return cv2.cvtColor(np.ascontiguousarray(rgb), cv2.COLOR_RGB2YUV_I420)


class OnboardVideo:
    """``onboard.mp4`` at ``path``, ``fps`` [1/s] the vision rate: each frame drawn by
    :func:`matfly_core.loop.flight_outputs.draw_overlay` (true box, estimate, distance vector,
    time and source), converted to YUV 4:2:0 here (:func:`yuv420_frame`) and encoded by
    imageio's ffmpeg (libx264, yuv420p) at x264's default quality (CRF 23) with its
    "ultrafast" preset on one thread. On the 33 s flight's 661 frames at 400 x 300 ffmpeg then
    spends 0.5 s of CPU, against 1.1-1.3 s when it is handed RGB and converts itself, and
    "ultrafast" spends 1.3 s where "superfast" spends 2.1 s and "veryfast" 3.1 s (for a
    file 1.5 times "superfast"'s): so the encoder keeps beside the loop on the second core of a
    2-core machine with the recordings. ``elapsed``: the time spent drawing, converting and
    encoding [s]."""

    def __init__(self, path: str | Path, fps: float) -> None:
        self.path, self.fps = Path(path), float(fps)
        self._frames = None
        self.elapsed = 0.0

    def _start(self, height: int, width: int) -> None:
        import imageio_ffmpeg
        self._frames = imageio_ffmpeg.write_frames(
            str(self.path), (width, height), pix_fmt_in="yuv420p", pix_fmt_out="yuv420p", fps=self.fps,
            codec="libx264", quality=None, macro_block_size=1, ffmpeg_log_level="error",
            output_params=list(X264_OPTIONS))
        self._frames.send(None)                  # ffmpeg starts

    def __call__(self, s: FrameSample) -> None:
        from ..flight_outputs import draw_overlay
        t0 = time.perf_counter()
        yuv = yuv420_frame(draw_overlay(s.image, Observation(s.box_estimate, s.source), s.box_truth, s.t))
        if self._frames is None:
            self._start(yuv.shape[0] * 2 // 3, yuv.shape[1])
        self._frames.send(yuv)
        self.elapsed += time.perf_counter() - t0

    def close(self) -> None:
        """Finish the file (ffmpeg writes the MP4's index); a video of no frame is not written."""
        if self._frames is not None:
            self._frames.close()
