"""``python -m matfly_core fly``: fly a scenario with the closed loop and write the flight's folder.

    python -m matfly_core fly --scenario two_cars --out runs/two_cars      # cascade + CAMShift (default)
    python -m matfly_core fly --vision ground_truth --out runs/gt         # the renderer's true boxes
    python -m matfly_core fly --car-color 240,240,240 --effects noise=6,blur=1 --out runs/white_noisy
    python -m matfly_core fly --car-model my_car.glb --out runs/mine      # any car, scaled to the sedan's length
    python -m matfly_core fly --tracker camshift --out runs/paper         # the paper's CAMShift tracker

The flight is :func:`matfly_core.sim.write_flight` of the scenario's configuration
(:meth:`matfly_core.sim.FlightConfig.for_scenario`); the folder's files are described in
:mod:`matfly_core.flight_outputs`.
"""
from __future__ import annotations

import argparse
import json

from .flight_outputs import json_default
from .io import check_writable
from .reference import ReferenceGains
from .render_effects import Effects
from .sim import FlightConfig, write_flight
from .vision import DEFAULT_CASCADE, VISION_MODES

__all__ = ["register_cli", "config_from_args"]


def _add_args(p: argparse.ArgumentParser) -> None:
    from .scenarios import scenario_names
    p.add_argument("--scenario", default="object_tracking", help=f"one of {', '.join(scenario_names())}")
    p.add_argument("--vision", default="cascade",
                   help=f"{' | '.join(VISION_MODES)} (default cascade: the shipped cascade + CAMShift, "
                        "the paper's system; ground_truth: the renderer's true boxes)")
    from .trackers import DEFAULT_TRACKER, PAPER_TRACKER, tracker_names
    p.add_argument("--tracker", default=DEFAULT_TRACKER, choices=tracker_names(), metavar="NAME",
                   help=f"the tracker of --vision cascade, one of {', '.join(tracker_names())} "
                        f"(default {DEFAULT_TRACKER}; {PAPER_TRACKER} is the paper's)")
    p.add_argument("--detector", default=None,
                   help=f"cascade XML for --vision cascade (default: the shipped {DEFAULT_CASCADE.name})")
    p.add_argument("--duration", type=float, default=None, help="seconds (default: the scenario's, 33)")
    p.add_argument("--seed", type=int, default=0, help="world clutter seed (0)")
    p.add_argument("--width", type=int, default=400, help="onboard image width, px (400)")
    p.add_argument("--height", type=int, default=300, help="onboard image height, px (300)")
    p.add_argument("--gains", default="default", help="reference generator gains: default | paper")
    p.add_argument("--offset", default=None, help="two_cars: second car offset name (ahead, side, same, ahead_left)")
    p.add_argument("--car-color", default=None, metavar="R,G,B|NAME",
                   help="the followed car's body colour, 0-255 each, or white, black, silver, blue, red, yellow "
                        "(default: the scenario's)")
    p.add_argument("--car-model", default=None, metavar="FILE",
                   help="a glTF/GLB/OBJ car drawn as the followed car, scaled to the sedan's 4.70 m "
                        "(its own colours, or --car-color's body paint); coupe.glb and microcar.glb ship with "
                        "the library")
    p.add_argument("--effects", default=None, metavar="KEY=VALUE,...",
                   help="the onboard camera's effects, fresh noise every frame: noise=SIGMA (grey levels), "
                        "blur=SIGMA (px), vignetting=0..1, exposure=GAIN, gamma=EXP, jpeg=QUALITY, seed=N")
    p.add_argument("--out", default=None, help="output folder (default runs/fly/<scenario>)")
    p.add_argument("--no-video", action="store_true", help="skip onboard.mp4")
    p.add_argument("--no-replay", action="store_true", help="skip replay.html")
    p.add_argument("--quiet", action="store_true")


def config_from_args(args: argparse.Namespace) -> FlightConfig:
    """The :class:`~matfly_core.sim.FlightConfig` the ``fly`` arguments ask for (ValueError
    naming a bad one)."""
    if args.gains not in ("default", "paper"):
        raise ValueError(f"--gains must be 'default' or 'paper', got {args.gains!r}")
    gains = None if args.gains == "default" else ReferenceGains.paper()
    if args.detector is not None and args.vision != "cascade":
        raise ValueError(f"--detector is used by --vision cascade only, got --vision {args.vision}")
    color = None
    if args.car_color is not None:
        from .car_bodies import parse_car_color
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
                                     tracker=args.tracker)


def _cmd(args: argparse.Namespace) -> int:
    cfg = config_from_args(args)
    out = check_writable(args.out or f"runs/fly/{cfg.scenario}", "flight folder", replace=True)
    res = write_flight(cfg, out, video=not args.no_video, replay=not args.no_replay,
                       progress=not args.quiet)
    s = res.summary
    keys = ("status", "message", "ended_at_s", "sim_s", "wall_s", "tracked_fraction", "iou_ok_fraction",
            "standoff_rms_m", "standoff_range_m", "ended_on_car")
    print(json.dumps({k: s.get(k) for k in keys}, default=json_default))
    print(f"wrote {out}/")
    return 0


def register_cli(sub) -> None:
    """Add the ``fly`` sub-command."""
    p = sub.add_parser("fly", help="the closed loop: fly a scenario, write log, summary, video, replay",
                       description=__doc__.split("\n\n")[0])
    _add_args(p)
    p.set_defaults(func=_cmd)
