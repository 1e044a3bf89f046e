"""OpenCV's worker threads for a stretch of code (``with opencv_threads(1): ...``).

A flight on its own lets OpenCV split its cascade scans and image operations over both cores
of a 2-core machine. With its outputs on, the second core is the writers' (the recordings,
the video's encoder, the drawing after the flight): OpenCV's second thread then competes with
them, and each parallel call waits for its slowest part. OpenCV's results do not depend on
its thread count (a flight's boxes, decisions and states are the same with 1 and 2 threads:
``tests/test_recordings.py``), so this is a choice of speed only.
"""
from __future__ import annotations

import contextlib
from typing import Iterator

__all__ = ["opencv_threads"]


@contextlib.contextmanager
def opencv_threads(n: int) -> Iterator[None]:
    """Run the block with OpenCV using ``n`` threads (>= 1); the number before is restored."""
    import cv2
    if not isinstance(n, int) or isinstance(n, bool) or n < 1:
        raise ValueError(f"OpenCV's thread count must be an integer >= 1, not {n!r}")
    before = cv2.getNumThreads()
    cv2.setNumThreads(n)
    try:
        yield
    finally:
        cv2.setNumThreads(before)
