"""Raw frames handed to a forked writer process through shared memory, not through a pipe.

The writer process (:mod:`.process`) needs the raw image: the onboard video draws its boxes on
it before H.264 encodes it, and the recordings' JPEG is encoded there. Pickled through a queue,
a 400 x 300 frame is 360 kB copied into the pipe by the loop's process and out of it by the
writer's, and the pipe's system calls land on the loop's core.
:class:`FrameRing` is an anonymous shared mapping of ``slots`` frames, made before the writer
is forked (the child inherits it): the loop copies the frame into the next slot (a memcpy,
30 microseconds) and sends only the slot's number.

A slot is reused after ``slots`` frames. With the writer's queue bounded to ``slots - 2``
frames that is safe: when the loop writes frame k, the queue's bound has let frame k - 1 in,
so the writer has taken frame k - slots + 1 out of the queue and is done with every frame
before it, frame k - slots (the one that used this slot) among them; the writer also copies
each frame out as it takes it.
"""
from __future__ import annotations

import mmap
from typing import Sequence

import numpy as np

__all__ = ["FrameRing"]


class FrameRing:
    """``slots`` uint8 frames of ``shape`` (H, W, 3) in memory shared with forked children."""

    def __init__(self, slots: int, shape: Sequence[int]) -> None:
        if slots < 3:
            raise ValueError(f"a frame ring needs at least 3 slots, not {slots}")
        self.shape = tuple(int(v) for v in shape)
        self.slots = int(slots)
        self._map = mmap.mmap(-1, self.slots * int(np.prod(self.shape)))     # MAP_SHARED | MAP_ANONYMOUS
        self._frames = np.frombuffer(self._map, np.uint8).reshape((self.slots,) + self.shape)
        self._next = 0

    def write(self, image: np.ndarray) -> int:
        """Copy ``image`` into the next slot; its number."""
        if image.shape != self.shape:
            raise ValueError(f"a frame of shape {image.shape} does not fit the ring's {self.shape}")
        slot = self._next % self.slots
        self._frames[slot] = image
        self._next += 1
        return slot

    def read(self, slot: int) -> np.ndarray:
        """A copy of the frame in ``slot`` (the slot is then free for the loop)."""
        return self._frames[slot].copy()
