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
- the same flight with the default tracker (:data:`matfly_core.vision.trackers.DEFAULT_TRACKER`)
  when it is not CAMShift, with MedianFlow (the tracker that completed every noisy
  flight of the first choice study, README "Choosing the flight's tracker") and with
  tracking by detection in a window on every frame (``window``, the default ``window_k2``
  scans every 2nd; README "Tracking by detection in a window"): wall time paired
  against the CAMShift flight of the same run (peer), target at least 8x faster than real
  time (33 s / 8 = 4.1 s: the CAMShift flight's 8.2x on the idle machine, which a tracker
  that replaces it must keep);
- the same flight with ground-truth vision (no detector, no CAMShift), for comparison.
- every output on, paired: the flight written with every output (log, summary, onboard.mp4,
  replay.html, trajectory.png and the recordings ``rerun`` + ``rosbag``, written beside the
  loop by :mod:`matfly_core.loop.recordings`: the recordings and the video in one writer
  process, the plot and the replay in a process started with the flight,
  :mod:`matfly_core.loop.after_flight`) against the same flight with none, flown
  alternately in this run (the median of each); target <= 1.25x (the outputs may cost a
  quarter of the flight, so a study or a chapter keeps them on). Also the recordings
  alone (video, replay and plot off), the same two as CPU time of this process and its
  children (every thread, ffmpeg, the writer and drawing processes: it tells the outputs'
  cost when the machine is shared, where wall time does not),
  and each recorder's CPU time per frame in the writer (its start and close included).
- the whole ``fly`` command with every output (a fresh process: imports, set-up, flight,
  files) at 400 x 300 and at 800 x 600 (the paper's frame size); targets 5x real time at
  400 x 300 (6.6 s for the 33 s flight) and 2x at 800 x 600 (16.5 s), so that a flight with
  its recordings is quicker than watching it; and at 400 x 300 the seconds from the command's
  start to its first frame rendered (the flight's ``summary["first_frame_after_process_start_s"]``:
  imports, the scenario and the detector), target 1.5 s (a command that starts at once).
Quick mode flies 8 s instead of 33 s.
"""
from __future__ import annotations

import json
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from . import Row
from ..loop.flight_log import BLOCK_NAMES
from ..common.bytecode import modules_without_bytecode
from ..loop.sim import FlightConfig, default_blocks, fly, write_flight
from ..vision.trackers import DEFAULT_TRACKER, PAPER_TRACKER
from ..vision import DEFAULT_CASCADE

#: the command's start to its first frame [s]
FIRST_FRAME_S = 1.5


def _flight(vision: str, duration: float, tracker: str = "camshift") -> tuple[dict, float, float, float]:
    """(summary, wall s, CPU s, setup s): the scenario (car run, world) and the blocks are
    built first and timed apart (they are cached and shared by every flight of a process)."""
    cfg = FlightConfig(vision=vision, duration=duration, width=400, height=300, tracker=tracker)
    t0 = time.perf_counter()
    blocks = default_blocks(cfg)
    blocks.renderer.warm_up()                 # the rasteriser's compiled loops, loaded once a process
    getattr(blocks.vehicle, "warm_up", lambda: None)()    # and the drone's compiled RK4 step
    setup = time.perf_counter() - t0
    c0, w0 = time.process_time(), time.perf_counter()
    res = fly(cfg, blocks)
    return res.summary, time.perf_counter() - w0, time.process_time() - c0, setup


def run(quick: bool = False) -> list[Row]:
    try:
        from ..rendering.render import tune_malloc
        tune_malloc()
    except ImportError:  # pragma: no cover
        pass
    duration = 8.0 if quick else 33.0
    rows: list[Row] = []
    modes = [("cascade", t) for t in dict.fromkeys([PAPER_TRACKER, DEFAULT_TRACKER, "medianflow", "window"])]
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
    rows += outputs_rows(modes[0][0], duration)
    rows += command_rows(modes[0][0], duration)
    return rows


def _cpu_with_children() -> float:
    """CPU time [s] of this process (every thread) and of its children that have ended."""
    import resource
    me, kids = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
    return me.ru_utime + me.ru_stime + kids.ru_utime + kids.ru_stime


def _timed_write(cfg: FlightConfig, folder: Path, every: bool) -> tuple[float, dict]:
    """(wall s, summary) of ``write_flight`` of ``cfg`` into ``folder``: with every output
    (``every``) or with the recordings only."""
    from ..loop.recordings import FORMATS
    t0 = time.perf_counter()
    res = write_flight(cfg.with_(record=FORMATS), folder, video=every, replay=every, plot=every)
    return time.perf_counter() - t0, res.summary


def outputs_rows(vision: str, duration: float, pairs: int = 2) -> list[Row]:
    """The paired rows: the flight with none of its outputs (``fly``) against the same
    flight written with every output, and with the recordings only, flown in turns."""
    cfg = FlightConfig(vision=vision, duration=duration, width=400, height=300)
    blocks = default_blocks(cfg)                     # the scenario and detector cached for all
    blocks.renderer.warm_up()
    getattr(blocks.vehicle, "warm_up", lambda: None)()
    none, every, recs = [], [], []
    cpu_none, cpu_every, cpu_recs = [], [], []    # CPU time of this process and its children [s]
    cpu: dict = {}
    with tempfile.TemporaryDirectory(prefix="matfly-bench-") as tmp:
        for i in range(pairs):
            t0, c0 = time.perf_counter(), _cpu_with_children()
            fly(cfg, default_blocks(cfg, blocks))
            none.append(time.perf_counter() - t0)
            cpu_none.append(_cpu_with_children() - c0)
            c0 = _cpu_with_children()
            w, s = _timed_write(cfg, Path(tmp) / f"every{i}", every=True)
            every.append(w)
            cpu_every.append(_cpu_with_children() - c0)
            c0 = _cpu_with_children()
            w, s = _timed_write(cfg, Path(tmp) / f"rec{i}", every=False)
            recs.append(w)
            cpu_recs.append(_cpu_with_children() - c0)
            cpu = s.get("recordings_cpu_s", {})
            frames = s["frames"]
    base = statistics.median(none)
    case = f"object_tracking_{vision}_{duration:g}s_400x300"
    rows = []
    for what, walls in (("every output", every), ("recordings only", recs)):
        w = statistics.median(walls)
        rows.append(Row("fly", case, f"{what} / none", w / base, "x", "no outputs", 1.0, None,
                        "<= 1.25x" if what == "every output" else None,
                        (w / base <= 1.25) if what == "every output" else None,
                        {"wall_s": w, "none_wall_s": base, "walls": walls, "none_walls": none}))
    c_base = statistics.median(cpu_none)
    for what, cpus in (("every output", cpu_every), ("recordings only", cpu_recs)):
        c = statistics.median(cpus)
        rows.append(Row("fly", case, f"CPU time, {what} / none", c / c_base, "x",
                        "no outputs", 1.0, extra={"cpu_s": c, "none_cpu_s": c_base, "cpus": cpus,
                                                  "none_cpus": cpu_none, "note": "this process (every thread) and its children (ffmpeg, the writers, the drawing)"}))
    for name, c in cpu.items():
        rows.append(Row("fly", case, f"{name} writer CPU per frame", 1000 * c / max(frames, 1), "ms",
                        extra={"cpu_s": c, "frames": frames}))
    return rows


def command_rows(vision: str, duration: float) -> list[Row]:
    """The whole ``fly`` command with every output, in a fresh process, at 400 x 300 and 800 x 600."""
    rows = []
    for (w, h), factor in (((400, 300), 5.0), ((800, 600), 2.0)):
        with tempfile.TemporaryDirectory(prefix="matfly-bench-") as tmp:
            cmd = [sys.executable, "-m", "matfly_core", "fly", "--vision", vision, "--duration", f"{duration:g}",
                   "--width", str(w), "--height", str(h), "--record", "rerun,rosbag", "--quiet",
                   "--out", str(Path(tmp) / "f")]
            t0 = time.perf_counter()
            r = subprocess.run(cmd, capture_output=True, text=True)
            wall = time.perf_counter() - t0
            sizes = {p.name: p.stat().st_size for p in (Path(tmp) / "f").iterdir() if p.is_file()} \
                if r.returncode == 0 else {}
            bag = Path(tmp) / "f" / "rosbag"
            if bag.is_dir():
                sizes["rosbag/"] = sum(p.stat().st_size for p in bag.iterdir())
            summary = Path(tmp) / "f" / "summary.json"
            first = json.loads(summary.read_text()).get("first_frame_after_process_start_s") \
                if summary.is_file() else None
        target = duration / factor
        rows.append(Row("fly", f"fly command {w}x{h} {vision} {duration:g}s, every output", "wall time", wall, "s",
                        "real time", duration, duration / wall, f"< {target:.3g} s ({factor:g}x real time)",
                        r.returncode == 0 and wall < target,
                        {"returncode": r.returncode, "bytes": sizes,
                         "mb_per_flight_minute": {k: v / 1e6 * 60.0 / duration for k, v in sizes.items()},
                         "stderr": r.stderr[-500:] if r.returncode else ""}))
        if (w, h) == (400, 300) and first is not None:
            # the command's start to its first frame rendered: imports, the scenario, the detector
            rows.append(Row("fly", f"fly command {w}x{h} {vision}, every output", "first frame", first, "s",
                            None, None, None, f"< {FIRST_FRAME_S:g} s (a command that starts at once)",
                            first < FIRST_FRAME_S, {"clock": "the process's start, /proc (10 ms ticks)",
                                                    "modules_without_bytecode": len(modules_without_bytecode())}))
    return rows
