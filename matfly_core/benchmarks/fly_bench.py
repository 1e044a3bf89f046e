"""Fly bench: the closed loop against real time.

``python -m matfly_core bench fly [--quick]``. The 33 s ``object_tracking`` flight with
cascade vision (the shipped cascade, cv2 detector + CAMShift) at 400 x 300, no output
files (video, replay and plot are written after the flight and timed apart by
``fly``'s ``summary["output_s"]``). Rows:

- flight_33s wall: seconds of wall clock for the whole flight (from the first frame to
  the last, log and summary included; the scenario and blocks are built before and timed
  apart as ``setup_s``); peer: real time (33 s); target < 11 s (3x faster than real
  time: chapter 09's flights take seconds each, and a study of 100 flights about 9 minutes
  on this 2-core machine). Also the process CPU time (``extra``), which is what one core spends whatever
  else runs on the machine.
- one row per block (scene update, render, detect, track, reference, control, dynamics):
  milliseconds per 20 Hz frame (the 200 Hz control and 1 kHz dynamics summed per frame).
- the same flight with the default tracker (:data:`matfly_core.trackers.DEFAULT_TRACKER`)
  when it is not CAMShift, and with MedianFlow (the tracker that completed every noisy
  flight of the choice study, README "Choosing the flight's tracker"): wall time paired
  against the CAMShift flight of the same run (peer), target at least 8x faster than real
  time (33 s / 8 = 4.1 s: the CAMShift flight's 8.2x on the idle machine, which a tracker
  that replaces it must keep);
- the same flight with ground-truth vision (no detector, no CAMShift), for comparison.
Quick mode flies 8 s instead of 33 s.
"""
from __future__ import annotations

import time

from . import Row
from ..flight_outputs import BLOCK_NAMES
from ..sim import FlightConfig, default_blocks, fly
from ..trackers import DEFAULT_TRACKER, PAPER_TRACKER
from ..vision import DEFAULT_CASCADE


def _flight(vision: str, duration: float, tracker: str = "camshift") -> tuple[dict, float, float, float]:
    """(summary, wall s, CPU s, setup s): the scenario (car run, world) and the blocks are
    built first and timed apart (they are cached and shared by every flight of a process)."""
    cfg = FlightConfig(vision=vision, duration=duration, width=400, height=300, tracker=tracker)
    t0 = time.perf_counter()
    blocks = default_blocks(cfg)
    setup = time.perf_counter() - t0
    c0, w0 = time.process_time(), time.perf_counter()
    res = fly(cfg, blocks)
    return res.summary, time.perf_counter() - w0, time.process_time() - c0, setup


def run(quick: bool = False) -> list[Row]:
    try:
        from ..render import tune_malloc
        tune_malloc()
    except ImportError:  # pragma: no cover
        pass
    duration = 8.0 if quick else 33.0
    rows: list[Row] = []
    modes = [("cascade", t) for t in dict.fromkeys([PAPER_TRACKER, DEFAULT_TRACKER, "medianflow"])]
    modes = (modes if DEFAULT_CASCADE.is_file() else []) + [("ground_truth", PAPER_TRACKER)]
    camshift_wall = None
    for vision, tracker in modes:
        s, wall, cpu, setup = _flight(vision, duration, tracker)
        case = f"object_tracking_{vision}_{duration:g}s"
        peer, peer_value, target, met = "real time", duration, None, None
        if vision == "cascade" and tracker == PAPER_TRACKER:
            camshift_wall = wall
            target, met = f"< {duration / 3:.3g} s (3x real time)", wall < duration / 3
        elif vision == "cascade":
            case = f"object_tracking_cascade_{tracker}_{duration:g}s"
            peer, peer_value = "the CAMShift flight, same run", camshift_wall
            target, met = f"< {duration / 8:.3g} s (8x real time)", wall < duration / 8
        rows.append(Row("fly", case, "wall time", wall, "s", peer, peer_value,
                        (peer_value / wall) if peer_value else None, target, met,
                        {"cpu_s": cpu, "setup_s": setup, "tracker": tracker, "x_real_time": duration / wall, "status": s["status"], "iou_ok_fraction": s["iou_ok_fraction"],
                         "standoff_rms_m": s["standoff_rms_m"], "frames": s["frames"],
                         "selector": s["selector"]}))
        for name in BLOCK_NAMES:
            rows.append(Row("fly", case, f"{name} per frame", s["timings_ms_per_frame"][name], "ms",
                            extra={"total_s": s["timings_s"][name]}))
    return rows
