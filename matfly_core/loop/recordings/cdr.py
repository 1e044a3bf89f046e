"""ROS 2 messages serialised to CDR by hand: the bytes a bag stores for each message.

A ROS 2 bag holds each message as CDR (OMG's Common Data Representation, the XCDR1 form
``rmw_fastrtps`` and ``rmw_cyclonedds`` send): a 4-byte encapsulation header
(``00 01 00 00``: CDR, little endian), then the fields in the order of the ``.msg`` file, each
primitive aligned to its own size counted from after the header; a string is its byte length
with the closing NUL (uint32), its UTF-8 bytes and the NUL; a sequence is its length (uint32)
and its elements, a fixed-size array its elements only.

:class:`CdrWriter` appends the fields one by one with :mod:`struct`; the message types the
flight's bag uses are written by the functions of :mod:`matfly_core.loop.recordings.rosbag`.
rosbags' own serialiser (``Typestore.serialize_cdr``) builds a dataclass message first and
walks its definition for every message: on the 33 s flight's 8,600 messages that took 0.45 s
of the writer's CPU against 0.1 s here. The tests check these bytes against rosbags' own: a
message read back by rosbags' deserialiser and serialised again by it gives the same bytes.
"""
from __future__ import annotations

import functools
import struct
from typing import Sequence

import numpy as np

__all__ = ["CdrWriter", "ENCAPSULATION"]

#: CDR, little endian, no options (the first four bytes of every message)
ENCAPSULATION = b"\x00\x01\x00\x00"

_I32, _U32, _F32 = struct.Struct("<i"), struct.Struct("<I"), struct.Struct("<f")
_DOUBLES = {n: struct.Struct(f"<{n}d") for n in range(1, 13)}
_FLOATS = {n: struct.Struct(f"<{n}f") for n in range(1, 5)}


_TIME = struct.Struct("<iI")


@functools.lru_cache(maxsize=64)
def _header_bytes(t_ns: int, frame: str) -> bytes:
    b = frame.encode()
    return _TIME.pack(t_ns // 1_000_000_000, t_ns % 1_000_000_000) + _U32.pack(len(b) + 1) + b + b"\x00"


class CdrWriter:
    """One message's CDR bytes, built field by field in the ``.msg`` file's order."""

    __slots__ = ("buf",)

    def __init__(self) -> None:
        self.buf = bytearray(ENCAPSULATION)

    def _align(self, size: int) -> None:
        pad = -(len(self.buf) - 4) % size
        if pad:
            self.buf += b"\x00" * pad

    def int32(self, v: int) -> None:
        self._align(4)
        self.buf += _I32.pack(v)

    def uint32(self, v: int) -> None:
        self._align(4)
        self.buf += _U32.pack(v)

    def uint8(self, v: int) -> None:
        """A uint8 or a bool (one byte, no alignment)."""
        self.buf.append(int(v))

    def float32(self, *values: float) -> None:
        """Consecutive float32 fields (up to 4: a ColorRGBA)."""
        self._align(4)
        self.buf += _FLOATS[len(values)].pack(*values)

    def float64(self, *values: float) -> None:
        """Consecutive float64 fields (up to 12: a Pose is 7, a CameraInfo's P 12)."""
        self._align(8)
        self.buf += _DOUBLES[len(values)].pack(*values)

    def float64_array(self, values: np.ndarray) -> None:
        """A fixed-size float64 array (``float64[36]``): its elements, no length."""
        a = np.ascontiguousarray(values, "<f8")
        if a.size:
            self._align(8)
            self.buf += a.tobytes()

    def float64_sequence(self, values: Sequence[float] | np.ndarray) -> None:
        """A ``float64[]``: its length, then its elements."""
        a = np.ascontiguousarray(values, "<f8").reshape(-1)
        self.uint32(a.size)
        self.float64_array(a)

    def string(self, s: str) -> None:
        b = s.encode()
        self.uint32(len(b) + 1)
        self.buf += b
        self.buf.append(0)

    def string_sequence(self, items: Sequence[str]) -> None:
        self.uint32(len(items))
        for s in items:
            self.string(s)

    def uint8_sequence(self, data: bytes) -> None:
        """A ``uint8[]`` (an image's bytes): its length, then the bytes."""
        self.uint32(len(data))
        self.buf += data

    def time(self, t_ns: int) -> None:
        """A ``builtin_interfaces/Time`` (or Duration) of ``t_ns`` [ns] >= 0: sec, nanosec."""
        self._align(4)
        self.buf += _TIME.pack(t_ns // 1_000_000_000, t_ns % 1_000_000_000)

    def header(self, t_ns: int, frame: str) -> None:
        """A ``std_msgs/Header``: the stamp, then the frame's name (every field of it 4-byte
        aligned, so its bytes are the same wherever it stands: made once a stamp and frame)."""
        self._align(4)
        self.buf += _header_bytes(t_ns, frame)

    def bytes(self) -> bytes:
        return bytes(self.buf)
