"""Recordings of a flight in the tools robotics people open: Rerun (``.rrd``) and ROS 2 bags
(MCAP storage, with a Foxglove layout), each written from the same per-frame stream
(:mod:`.stream`, one sample a :class:`~matfly_core.loop.flight_log.FrameRecord` of the loop) by a
writer process beside the loop (:mod:`.process`; threads where no process may be started,
:mod:`.background`) that :class:`RecordingSink` feeds (with the onboard video, :mod:`.video`),
and read back into the flight's arrays by :func:`read`.

In a flight folder (``sim.write_flight`` with ``FlightConfig.record``, ``fly --record``)::

    flight.rrd              "rerun":  open with ``rerun flight.rrd`` (:mod:`.rerun`)
    rosbag/                 "rosbag": metadata.yaml + rosbag_0.mcap (:mod:`.rosbag`)
    foxglove_layout.json              the Foxglove layout for the bag (:mod:`.foxglove`)

The recording libraries are imported only when a recording is asked for.
"""
from __future__ import annotations

from pathlib import Path
from typing import Any, Iterable

__all__ = ["FORMATS", "FILE_NAMES", "check_formats", "recorder_specs", "read", "RecordingError",
           "RecordingSink"]

from .background import RecordingError
from .sink import RecordingSink

#: the recording formats, and the name each one takes in a flight folder
FILE_NAMES = {"rerun": "flight.rrd", "rosbag": "rosbag"}
FORMATS = tuple(FILE_NAMES)


def check_formats(formats: Any) -> tuple:
    """``formats`` (a tuple/list of names, or one comma-separated text) as a tuple of
    unique format names in :data:`FORMATS` order; ValueError naming a bad one and the
    allowed values."""
    if formats is None:
        return ()
    if isinstance(formats, str):
        formats = [f.strip() for f in formats.split(",") if f.strip()]
    try:
        names = list(formats)
    except TypeError:
        raise ValueError(f"record must be a tuple of format names ({', '.join(FORMATS)}), got {formats!r}") from None
    bad = [f for f in names if not isinstance(f, str) or f not in FILE_NAMES]
    if bad:
        raise ValueError(f"unknown recording format {bad[0]!r}; allowed: {', '.join(FORMATS)}")
    return tuple(f for f in FORMATS if f in names)


def recorder_specs(formats: Iterable[str], folder: str | Path, info: Any) -> list:
    """The :class:`~.process.RecorderSpec` of each format of ``formats``, writing into
    ``folder`` (:data:`FILE_NAMES`; the bag's Foxglove layout is written here, beside it).
    ``info``: the flight's :class:`~.stream.FlightInfo`."""
    import dataclasses

    from .process import RecorderSpec
    folder = Path(folder)
    specs = []
    for name in check_formats(tuple(formats)):
        path = folder / FILE_NAMES[name]
        if name == "rerun":
            from .rerun import RerunRecorder
            specs.append(RecorderSpec(name, RerunRecorder, (path, info), path))
        else:
            from .foxglove import write_layout
            from .rosbag import RosbagRecorder
            write_layout(folder / "foxglove_layout.json", info)
            specs.append(RecorderSpec(name, RosbagRecorder, (path, dataclasses.replace(info, world=None)), path))
    return specs


def read(path: str | Path, images: bool = False) -> dict:
    """The flight's arrays from a recording (``.rrd`` file, a bag folder or its ``.mcap``,
    or a flight folder holding one of them): see :func:`.readback.read`."""
    from .readback import read as _read
    return _read(path, images=images)
