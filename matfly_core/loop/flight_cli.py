"""``python -m matfly_core fly``: fly a scenario with the closed loop and write the flight's folder.

    python -m matfly_core fly --scenario two_cars --out runs/two_cars      # the cascade + the window tracker (default: window_k2)
    python -m matfly_core fly --vision ground_truth --out runs/gt         # the renderer's true boxes
    python -m matfly_core fly --car-color 240,240,240 --effects noise=6,blur=1 --out runs/white_noisy
    python -m matfly_core fly --car-model my_car.glb --out runs/mine      # any car, scaled to the sedan's length
    python -m matfly_core fly --record rerun,rosbag --out runs/rec        # + flight.rrd, a ROS 2 bag (MCAP)
    python -m matfly_core fly --tracker camshift --out runs/paper         # the paper's CAMShift tracker

The flight is :func:`matfly_core.loop.sim.write_flight` of the scenario's configuration
(:meth:`matfly_core.loop.sim.FlightConfig.for_scenario`); the folder's files are described in
:mod:`matfly_core.loop.flight_outputs`.
"""
from __future__ import annotations

import argparse
import json

from .flight_outputs import json_default
from ..common.io import check_output_dir
from ..flight_control.reference import ReferenceGains
from ..rendering.effects import Effects
from .sim import FlightConfig, write_flight

__all__ = ["config_from_args"]


def config_from_args(args: argparse.Namespace) -> FlightConfig:
    """The :class:`~matfly_core.loop.sim.FlightConfig` the ``fly`` arguments ask for (ValueError
    naming a bad one)."""
    if args.gains not in ("default", "paper"):
        raise ValueError(f"--gains must be 'default' or 'paper', got {args.gains!r}")
    gains = None if args.gains == "default" else ReferenceGains.paper()
    if args.detector is not None and args.vision != "cascade":
        raise ValueError(f"--detector is used by --vision cascade only, got --vision {args.vision}")
    color = None
    if args.car_color is not None:
        from ..scenario.car_bodies import parse_car_color
        color = parse_car_color(args.car_color)
    effects = Effects.parse(args.effects) if args.effects is not None else None
    sp = {}
    if args.offset is not None:
        if args.scenario != "two_cars":
            raise ValueError("--offset is a two_cars option")
        sp["offset"] = args.offset
    return FlightConfig.for_scenario(args.scenario, vision=args.vision, detector=args.detector,
                                     duration=args.duration, seed=args.seed, width=args.width,
                                     height=args.height, reference_gains=gains, scenario_params=sp,
                                     car_color=color, car_model=args.car_model, effects=effects,
                                     record=getattr(args, "record", None) or (),
                                     tracker=args.tracker)


def _prestart_children(cfg: FlightConfig, video: bool, replay: bool) -> None:
    """Start the flight's writer and drawing processes before the scenario and the detector
    are loaded (0.3 s on this 2-core machine), so that they load Rerun, rosbags, ffmpeg,
    matplotlib and MeshCat on the core this process leaves idle meanwhile; ``write_flight``
    takes them (:func:`matfly_core.loop.recordings.process.prestart`,
    :func:`matfly_core.loop.after_flight.prestart`)."""
    from .after_flight import prestart as prestart_drawing
    from .recordings.process import prestart as prestart_writer
    prestart_writer(tuple(cfg.record) + (("video",) if video else ()), (cfg.height, cfg.width, 3))
    prestart_drawing(plot=True, replay=replay)


def _stop_unused_children() -> None:
    """Stop the processes :func:`_prestart_children` started that no flight took (the flight
    failed before it started): they have written nothing."""
    from .after_flight import discard_prestarted as discard_drawing
    from .recordings.process import discard_prestarted as discard_writer
    discard_writer()
    discard_drawing()


def _cmd(args: argparse.Namespace) -> int:
    cfg = config_from_args(args)
    from ..common.limits import check_frames_fit
    out = check_output_dir(args.out or f"runs/fly/{cfg.scenario}", "fly", force=args.force, what="flight folder",
                           inputs=(cfg.detector, cfg.car_model))
    check_frames_fit(cfg.width, cfg.height)
    _prestart_children(cfg, video=not args.no_video, replay=not args.no_replay)
    try:
        res = write_flight(cfg, out, video=not args.no_video, replay=not args.no_replay,
                           progress=not args.quiet, force=args.force)
    finally:
        _stop_unused_children()
    s = res.summary
    keys = ("status", "message", "ended_at_s", "sim_s", "wall_s", "tracked_fraction", "iou_ok_fraction",
            "standoff_rms_m", "standoff_range_m", "ended_on_car")
    print(json.dumps({k: s.get(k) for k in keys}, default=json_default))
    print(f"wrote {out}/")
    return 0
