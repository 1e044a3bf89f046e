"""Every sub-command's options, built without importing the work.

``python -m matfly_core --help`` and every ``COMMAND --help`` read only this module (and
the light ``teaching.cli``): a sub-command's ``func`` is a
:func:`lazy` reference that imports its module (numpy, OpenCV, Dask, ...) only when the
command runs. The defaults shown here are the library's own (its dataclasses and
constants); ``tests/test_cli_startup.py`` checks that they are the same values and that
building the parser imports none of the heavy modules.
"""
from __future__ import annotations

import argparse
import importlib
from typing import Callable

from .common.arguments import int_at_least

__all__ = ["register_all", "lazy", "DEMO", "ACQUIRE", "LABEL_METHOD", "LABEL_METHODS", "VIEW_CONDITIONS",
           "SCENARIOS", "VISION_MODES", "DEFAULT_CASCADE_NAME", "DEFAULT_WINDOW_TEXT", "DEFAULT_MAX_FALSE_ALARM",
           "DEFAULT_MIN_BETA", "DEFAULT_FUSION", "DEFAULT_MAX_RUNS", "VARIATIONS", "BENCH_SUITES",
           "CROP_CAR_WIDTH_PX", "CROP_FILLS", "BACKGROUND_MODELS", "TRACKER_NAMES",
           "DEFAULT_TRACKER", "PAPER_TRACKER", "RECORD_FORMATS", "LEARN_FOLLOW"]

#: ``demo.DemoParams``'s defaults
DEMO = {"width": 400, "height": 300, "frames": 72, "fps": 12.0, "seed": 0}
#: ``dataset.AcquireParams``'s defaults
ACQUIRE = {"alpha_steps": 101, "beta_steps": 26, "radius": 15.0, "negatives_ratio": 4, "width": 400,
           "height": 300, "fov_deg": 45.0, "seed": 0, "variation": "randomized"}
#: ``dataset.VARIATIONS``
VARIATIONS = ("randomized", "paper", "realistic", "textured")
#: ``labelling.LabelParams().method`` and ``labelling.METHODS``
LABEL_METHOD = "otsu"
LABEL_METHODS = ("bth", "otsu", "fixed")
#: ``flight_views.CONDITIONS`` (names)
VIEW_CONDITIONS = ("blue", "red", "yellow", "white", "black", "silver", "blue_noisy", "coupe_model",
                   "microcar_model", "randomized")
#: ``scenarios.scenario_names()``, ``vision.VISION_MODES``, ``vision.DEFAULT_CASCADE.name``
SCENARIOS = ("object_tracking", "two_cars", "speed_change")
VISION_MODES = ("ground_truth", "cascade")
DEFAULT_CASCADE_NAME = "car_following_400x300.xml"
#: ``detect.cli``'s DEFAULT_WINDOW_TEXT, DEFAULT_MIN_BETA, DEFAULT_FUSION; ``detect.cascade.DEFAULT_MAX_FALSE_ALARM``
DEFAULT_WINDOW_TEXT = "40x24"
DEFAULT_MAX_FALSE_ALARM = 0.04
DEFAULT_MIN_BETA = 45.0
DEFAULT_FUSION = "strongest"
#: ``sweep.runner.DEFAULT_MAX_RUNS``
DEFAULT_MAX_RUNS = 5000
#: ``realdata.sources.CROP_CAR_WIDTH_PX``, ``FILLS``; ``realdata.clip_truth.BackgroundParams().method``;
#: ``realdata.tracking.TRACKERS`` (names)
CROP_CAR_WIDTH_PX = 96
CROP_FILLS = ("blur", "flat", "reflect")
BACKGROUND_MODELS = ("mog2", "knn")
TRACKER_NAMES = ("camshift", "camshift_hsv", "csrt", "kcf", "mil", "mosse", "medianflow", "detection",
                 "detection_k3", "window", "window_k2")
#: ``trackers.DEFAULT_TRACKER``, ``trackers.PAPER_TRACKER``
DEFAULT_TRACKER = "window_k2"
PAPER_TRACKER = "camshift"
#: ``recordings.FORMATS`` (and the file each one writes: ``recordings.FILE_NAMES``)
RECORD_FORMATS = ("rerun", "rosbag")
#: ``envs.cloning.CLONE_DEFAULTS``
LEARN_FOLLOW = {"train": 4, "eval": 16, "dagger_rounds": 2, "epochs": 60, "width": 64, "height": 48}
#: ``benchmarks.SUITES`` (names, in run order)
BENCH_SUITES = ("render", "car", "drone", "dataset", "train", "fly", "env", "sweep", "cli")


def lazy(module: str, function: str) -> Callable[[argparse.Namespace], int]:
    """A sub-command's ``func`` that imports ``module`` only when it runs, then calls its
    ``function(args)``."""
    def run(args: argparse.Namespace) -> int:
        return getattr(importlib.import_module(module), function)(args)
    run.__qualname__ = f"lazy({module}:{function})"
    run.target = (module, function)          # type: ignore[attr-defined]
    return run


def _demo(subparsers: argparse._SubParsersAction) -> None:
    """Add the ``demo`` sub-command."""
    p = subparsers.add_parser("demo", help="the main job, headless: the object-tracking flight and a world preview in runs/demo/",
                              description="``python -m matfly_core demo``: the headless main job (``make demo``).")
    p.add_argument("--out", default="runs/demo",
                   help="output folder, default runs/demo: replaced whole when it is new, empty or an earlier "
                        "demo's; a folder of other files is refused (--force replaces it); never the current "
                        "folder or one above it")
    p.add_argument("--force", action="store_true", help="replace --out even when it holds other files")
    p.add_argument("--width", type=int_at_least(1), default=DEMO['width'], help="image width, pixels")
    p.add_argument("--height", type=int_at_least(1), default=DEMO['height'], help="image height, pixels")
    p.add_argument("--frames", type=int_at_least(1), default=DEMO['frames'], help="fly-around frames (one circle)")
    p.add_argument("--fps", type=float, default=DEMO['fps'], help="video / animation frame rate")
    p.add_argument("--seed", type=int, default=DEMO['seed'], help="seed of the world's clutter and the flight")
    p.add_argument("--vision", choices=("cascade", "ground_truth"), default="cascade",
                   help="the flight's vision: the shipped detector and the default tracker (default) or true boxes")
    p.add_argument("--duration", type=float, default=None, help="flight length, s (default: the scenario's 33 s)")
    p.add_argument("--preview-only", action="store_true",
                   help="only the world preview (start view, fly-around, 3D scene), no flight")
    p.set_defaults(func=lazy("matfly_core.loop.demo", "_cmd"))


def _acquire(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("acquire", help="render the training dataset (positives on the hemisphere, negatives)")
    p.add_argument("--out", required=True,
                   help="output folder: new, empty, or a dataset (the same parameters: resumed or kept; other "
                        "parameters: refused, --force replaces it); a folder of other files is refused (--force "
                        "writes the dataset beside them); never the current folder or one above it")
    p.add_argument("--alpha-steps", type=int, default=ACQUIRE['alpha_steps'], help="samples of alpha in [0, 2 pi] (101)")
    p.add_argument("--beta-steps", type=int, default=ACQUIRE['beta_steps'], help="samples of beta in [0, pi/2] (26)")
    p.add_argument("--radius", type=float, default=ACQUIRE['radius'], help="hemisphere radius, m (15)")
    p.add_argument("--negatives-ratio", type=int, default=ACQUIRE['negatives_ratio'], help="negatives per positive (4)")
    p.add_argument("--width", type=int, default=ACQUIRE['width'], help="image width, px (400)")
    p.add_argument("--height", type=int, default=ACQUIRE['height'], help="image height, px (300)")
    p.add_argument("--fov", type=float, default=ACQUIRE['fov_deg'], help="field of view across the short side, deg (45)")
    p.add_argument("--seed", type=int, default=ACQUIRE['seed'], help="seed of the world and the negatives (0)")
    p.add_argument("--variation", default=ACQUIRE['variation'], choices=list(VARIATIONS),
                   help="randomized (default: every frame its own paint, body, light, clutter, camera effects), "
                        "paper (one blue sedan, clean frames), realistic (randomized plus shadows and "
                        "textured ground) or textured (randomized plus textured ground only)")
    p.add_argument("--workers", type=int_at_least(1), default=None, help="processes, >= 1 (default: all cores)")
    p.add_argument("--force", action="store_true",
                   help="replace a different dataset in --out (it stays until the new one is complete)")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.set_defaults(func=lazy("matfly_core.training.dataset", "_cmd_acquire"))


def _labelling(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("label", help="auto-label the positives of a dataset (labels_auto.csv)")
    p.add_argument("dir", help="dataset folder (made by `acquire`); labels_auto*.csv in it are replaced (label's "
                               "own files), nothing else is touched")
    p.add_argument("--method", default=LABEL_METHOD, choices=LABEL_METHODS,
                   help=f"threshold (default {LABEL_METHOD}; bth is the paper's)")
    p.add_argument("--reuse-previous", action="store_true",
                   help="give a failed frame the previous frame's box (MAT-Fly's behaviour)")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.set_defaults(func=lazy("matfly_core.training.labelling", "_cmd_label"))
    s = sub.add_parser("score-labels", help="miss rate and IoU of the auto labels against the truth")
    s.add_argument("dir", help="dataset folder; its scores.json (and missing labels_auto*.csv) are written, "
                               "replacing earlier ones of score-labels; nothing else is touched")
    s.add_argument("--methods", default=",".join(LABEL_METHODS), help="comma-separated (default all)")
    s.add_argument("--relabel", action="store_true", help="label again even if the CSV exists")
    s.add_argument("--quiet", action="store_true", help="no progress bar")
    s.set_defaults(func=lazy("matfly_core.training.labelling", "_cmd_score"))


def _training_options(p: argparse.ArgumentParser) -> None:
    p.add_argument("--stages", type=int_at_least(1), default=4, help="cascade stages at most (default 4)")
    p.add_argument("--window", default=DEFAULT_WINDOW_TEXT,
                   help=f"detection window WxH in pixels (default {DEFAULT_WINDOW_TEXT}: see DEFAULT_WINDOW)")
    p.add_argument("--min-hit-rate", type=float, default=0.995, help="per stage (default 0.995)")
    p.add_argument("--max-false-alarm", type=float, default=DEFAULT_MAX_FALSE_ALARM,
                   help=f"per stage; the cascade's budget is this ** stages (default {DEFAULT_MAX_FALSE_ALARM:g})")
    p.add_argument("--first-stage-false-alarm", type=float, default=None,
                   help="let stage 0 pass this share (e.g. 0.25: a short stage 0, faster detection) and the "
                        "later stages share the rest of the budget (default: the even schedule)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--pool", type=int_at_least(1), default=20000, help="Haar/LBP features drawn for training (default 20000)")
    p.add_argument("--max-pos", type=int_at_least(1), default=2000, help="positives per stage (default 2000)")
    p.add_argument("--max-neg", type=int_at_least(1), default=4000, help="negative windows per stage (default 4000)")
    p.add_argument("--min-beta", type=float, default=DEFAULT_MIN_BETA,
                   help="train only on positives at least this many degrees from the top of the hemisphere "
                        f"(default {DEFAULT_MIN_BETA:g}; 0 keeps every view)")


def _detectors(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("train", help="train a Haar/LBP cascade (OpenCV XML) or a HOG detector on a dataset")
    p.add_argument("dir", help="dataset folder (positives/, negatives/, labels_*.csv)")
    p.add_argument("--feature", default="haar", help="haar | lbp | hog (default haar)")
    p.add_argument("--labels", default="truth", choices=["truth", "auto"], help="corrected (truth) or automatic labels")
    p.add_argument("--fit", default="pad", choices=["pad", "stretch"], help="box to window: pad to aspect or stretch")
    p.add_argument("--boost", default="GAB", choices=["GAB", "DAB"], help="Gentle or Discrete AdaBoost")
    p.add_argument("--out", required=True,
                   help="output file (.xml) and its .report.json beside it: an existing file is overwritten only "
                        "when train wrote it (its .report.json is there; --force overwrites any); never a folder, "
                        "nor inside the dataset")
    p.add_argument("--force", action="store_true", help="overwrite --out even when train did not write it")
    p.add_argument("--recipe", default=None, choices=["default", "hog", "cnn"],
                   help="default: the default detector's cascade (matfly_core.detect.default.TRAINING: 28x24, "
                        "views within 60 deg of end-on, mirrored, 6 stages of 0.1); hog: the HOG family "
                        "(matfly_core.detect.hog_training.HOG_TRAINING: HOG 32x24 + a linear SVM, hard negatives, "
                        "an OpenCV HOG file that score-real takes as hog:FILE); cnn: the convolutional family "
                        "(matfly_core.detect.cnn_training.CNN_TRAINING, PyTorch from environment-train.txt: an ONNX "
                        "network that score-real takes as cnn:FILE); the other training options "
                        "but --seed are then not used")
    p.add_argument("--real-negatives", default=None, metavar="DIR",
                   help="with --recipe hog or cnn: a folder of car-free photographs (PNG/JPEG/BMP/PGM) added as negatives, "
                        "hard negatives mined from them too (a separate detector: measure it on other real sources)")
    p.add_argument("--max-offset", type=float, default=None,
                   help="train only on views within this many degrees of end-on (behind or in front; default: all)")
    p.add_argument("--mirror", action="store_true", help="each positive also mirrored left to right")
    p.add_argument("--max-weak", type=int_at_least(1), default=100, help="stumps per stage at most (default 100)")
    _training_options(p)
    p.set_defaults(func=lazy("matfly_core.detect.cli", "_cmd_train"))
    q = sub.add_parser("compare-detectors", help="Haar vs LBP vs HOG (and auto labels) on held-out frames")
    q.add_argument("dir", help="dataset folder")
    q.add_argument("--test", default=None, help="a separate test dataset folder (default: a held-out split)")
    q.add_argument("--holdout", type=float, default=0.2, help="share of frames held out (default 0.2)")
    q.add_argument("--min-beta-eval", type=float, default=60.0, help="flight-like test views: beta >= this (deg)")
    q.add_argument("--fusion", default=DEFAULT_FUSION, choices=["max", "average", "matfly", "strongest"],
                   help=f"one box per frame (default {DEFAULT_FUSION}: see DEFAULT_FUSION)")
    q.add_argument("--runs", default="haar:truth,lbp:truth,hog:truth,haar:auto",
                   help="detectors to train and score, FEATURE:LABELS[:STAGES] comma-separated "
                        "(e.g. haar:truth:10 for a 10-stage cascade beside the --stages one)")
    q.add_argument("--eval-min-size", default=None,
                   help="test positives: car at least this WxH (default: the window)")
    q.add_argument("--out", default="runs/compare",
                   help="folder for the detectors and compare.json (default runs/compare): replaced whole when it "
                        "is new, empty or an earlier comparison's; a folder of other files is refused (--force "
                        "replaces it); never the current folder, one above it, or one holding a dataset")
    q.add_argument("--force", action="store_true", help="replace --out even when it holds other files")
    q.add_argument("--views", type=int_at_least(0), default=100,
                   help="also score each detector on this many flight-like views per condition (0: none; 100)")
    q.add_argument("--views-seed", type=int, default=2, help="seed of the flight-like views (default 2)")
    q.add_argument("--view-conditions", default="blue,red,yellow,white,black,silver,blue_noisy,coupe_model,randomized",
                   help="the conditions of the flight-like views (see matfly_core.training.flight_views.CONDITIONS)")
    q.add_argument("--paper-set", default=None,
                   help="a paper-variation dataset: also train the default detector's cascade on it and on DIR and "
                        "print the reality-gap table (each scored on clean and on randomised views)")
    _training_options(q)
    q.set_defaults(func=lazy("matfly_core.detect.cli", "_cmd_compare"))


def _score_detector(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("score-detector", help="the default detector on flight-like test views: hits per car colour, "
                                              "body, camera noise and view sector, false boxes on car-free views")
    p.add_argument("--detector", default=None, help="cascade XML (default: the shipped one)")
    p.add_argument("--n", type=int, default=200, help="views per condition and seed (default 200)")
    p.add_argument("--negatives", type=int, default=300, help="car-free views per negative condition and seed (300)")
    p.add_argument("--seeds", default="2,3,4", help="view seeds, comma-separated (default 2,3,4)")
    p.add_argument("--conditions", default=",".join(VIEW_CONDITIONS), help=f"default: all ({', '.join(VIEW_CONDITIONS)})")
    p.add_argument("--out", default=None,
                   help="folder for view_scores.json: new, empty or an earlier score-detector's (its file is "
                        "replaced); a folder of other files is refused (--force writes beside them); never the "
                        "current folder or one above it")
    p.add_argument("--force", action="store_true", help="write into --out even when it holds other files")
    p.add_argument("--quiet", action="store_true")
    p.set_defaults(func=lazy("matfly_core.detect.views_eval", "_cmd_score"))


def _score_real(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("score-real", help="score detector blocks on real material: crops, photos with YOLO/VOC "
                                          "boxes, a fixed-camera clip (truth from a background model)")
    p.add_argument("--positives", action="append", metavar="DIR", help="folder of crops, one car each")
    p.add_argument("--negatives", action="append", metavar="DIR", help="folder of car-free crops")
    p.add_argument("--images", action="append", metavar="DIR", help="folder of photos with YOLO .txt / VOC .xml labels")
    p.add_argument("--labels", default=None, metavar="DIR", help="folder of the label files (default: the images')")
    p.add_argument("--label-format", default="auto", choices=["auto", "yolo", "voc"])
    p.add_argument("--classes", default=None, help="YOLO class ids / VOC names that are cars, comma-separated "
                                                    "(default: every object)")
    p.add_argument("--dashcam", action="store_true",
                   help="the shipped dashcam photos (MIT) with the book's boxes (matfly_core.vision.realdata.shipped)")
    p.add_argument("--video", action="append", metavar="FILE", help="a clip from a fixed camera")
    p.add_argument("--background", default=BACKGROUND_MODELS[0], choices=BACKGROUND_MODELS,
                   help="background model of a clip")
    p.add_argument("--roi", default=None, metavar="X0,Y0,X1,Y1[,...]",
                   help="a clip's region scored (px; a rectangle's corners or 3+ polygon corners): cars whose "
                        "centre is outside are ignored")
    p.add_argument("--min-car-px", type=int, default=24, help="a clip's cars narrower than this are ignored (24)")
    p.add_argument("--every", type=int, default=1, help="score every n-th frame of a clip (default 1)")
    p.add_argument("--frame-width", type=int, default=None,
                   help="scale photos and clip frames to this width, px, before detection (e.g. 400: the book's "
                        "camera); the clip's truth is found, and --min-car-px / --roi apply, at its own size")
    p.add_argument("--car-width", type=int, default=CROP_CAR_WIDTH_PX,
                   help=f"width a crop is scaled to, px (default {CROP_CAR_WIDTH_PX}: a car 15 m ahead)")
    p.add_argument("--fill", default=CROP_FILLS[0], choices=CROP_FILLS,
                   help="what surrounds a crop in its frame (default blur; see realdata.sources.place_crop)")
    p.add_argument("--detector", action="append", metavar="SPEC",
                   help="default | default-boxes | paper | paper-boxes | textured | textured-boxes | default:FILE | "
                        "default-boxes:FILE | cascade:FILE | hog | hog:FILE | cnn | cnn:FILE | "
                        "hog+cnn (HOG proposes, the CNN verifies) | hog+cnn:FILE (your CNN verifies) | "
                        "module:Class (repeatable; default: default)")
    p.add_argument("--cascade", action="append", metavar="FILE", help="an OpenCV cascade XML (repeatable)")
    p.add_argument("--track", default=None, action="append", metavar="NAME",
                   help=f"also score a tracker on the clip's cars (repeatable): {', '.join(TRACKER_NAMES)}")
    p.add_argument("--min-iou", type=float, default=0.4, help="IoU of a hit (default 0.4)")
    p.add_argument("--curve", action="store_true",
                   help="also count each ranking detector's operating curve (hog, cnn, hog+cnn and their FILE forms): "
                        "found at stricter thresholds, and the best found within 0.1 and 1 boxes a frame off any car "
                        "and within 5 %% of car-free crops boxed, the threshold chosen on the material itself "
                        "(an upper bound; matfly_core.vision.realdata.curve)")
    p.add_argument("--limit", type=int, default=None, help="at most this many items per source (frames of a clip)")
    p.add_argument("--out", default=None, metavar="DIR",
                   help="folder for score_real.json and the clips' contact sheets: new, empty or an earlier "
                        "score-real's (its files are replaced); a folder of other files is refused (--force "
                        "writes beside them); never the current folder or one above it")
    p.add_argument("--force", action="store_true", help="write into --out even when it holds other files")
    p.add_argument("--quiet", action="store_true")
    p.set_defaults(func=lazy("matfly_core.vision.realdata.cli", "_cmd_score_real"))


def _flight_options(p: argparse.ArgumentParser) -> None:
    p.add_argument("--scenario", default="object_tracking", help=f"one of {', '.join(SCENARIOS)}")
    p.add_argument("--vision", default="cascade",
                   help=f"{' | '.join(VISION_MODES)} (default cascade: the shipped detector and --tracker, "
                        "the paper's system with --tracker camshift; ground_truth: the renderer's true boxes)")
    p.add_argument("--detector", default=None,
                   help=f"cascade XML for --vision cascade (default: the shipped {DEFAULT_CASCADE_NAME})")
    p.add_argument("--tracker", default=DEFAULT_TRACKER, choices=TRACKER_NAMES, metavar="NAME",
                   help=f"the tracker of --vision cascade, one of {', '.join(TRACKER_NAMES)} "
                        f"(default {DEFAULT_TRACKER}; {PAPER_TRACKER} is the paper's)")
    p.add_argument("--duration", type=float, default=None, help="seconds (default: the scenario's, 33)")
    p.add_argument("--seed", type=int, default=0, help="world clutter seed (0)")
    p.add_argument("--width", type=int_at_least(1), default=400, help="onboard image width, px (400)")
    p.add_argument("--height", type=int_at_least(1), default=300, help="onboard image height, px (300)")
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
    p.add_argument("--out", default=None,
                   help="output folder (default runs/fly/<scenario>): replaced whole when it is new, empty or an "
                        "earlier flight's; a folder of other files is refused (--force replaces it); never the "
                        "current folder, one above it, or one holding --detector / --car-model")
    p.add_argument("--force", action="store_true", help="replace --out even when it holds other files")
    p.add_argument("--no-video", action="store_true", help="skip onboard.mp4")
    p.add_argument("--no-replay", action="store_true", help="skip replay.html")
    p.add_argument("--quiet", action="store_true")


def _fly(sub: argparse._SubParsersAction) -> None:
    """Add the ``fly`` sub-command."""
    p = sub.add_parser("fly", help="the closed loop: fly a scenario, write log, summary, video, replay",
                       description="``python -m matfly_core fly``: fly a scenario with the closed loop and write the flight's folder.")
    _flight_options(p)
    p.add_argument("--record", default=None, metavar="FORMAT,...",
                   help=f"recordings written while the drone flies, comma-separated: {', '.join(RECORD_FORMATS)} "
                        "(rerun: flight.rrd; rosbag: a ROS 2 bag, MCAP, with foxglove_layout.json); "
                        "e.g. --record rerun,rosbag")
    p.set_defaults(func=lazy("matfly_core.loop.flight_cli", "_cmd"))


def _sweep(sub: argparse._SubParsersAction) -> None:
    """Add the ``sweep`` and ``sweep-report`` sub-commands."""
    p = sub.add_parser("sweep", help="fly a grid of configurations on Dask (resumable): results.csv/.parquet",
                       description="Fly every configuration of a grid on Dask distributed; a rerun flies only "
                                   "the runs missing from the results.")
    p.add_argument("--grid", default=None,
                   help="the study: \"key=v1,v2 key2=a..b ...\" (keys: FlightConfig fields and scenario "
                        "parameters; gains = reference_gains; vision, reference, controller also take a block of "
                        "your own as module:Class or module:Class(key=value,...))")
    p.add_argument("--spec", default=None, help="the study as a TOML file with a [grid] table")
    p.add_argument("--out", required=True,
                   help="the study's folder (study.json, results.csv, results.parquet): new, empty, or this "
                        "study's (resumed); another study's folder or a folder of other files is refused (give "
                        "another --out); never the current folder or one above it")
    p.add_argument("--max-runs", type=int_at_least(1), default=DEFAULT_MAX_RUNS,
                   help=f"refuse a grid of more combinations than this (default {DEFAULT_MAX_RUNS}: about three "
                        "hours of 33 s flights on two cores); raise it for a bigger study")
    p.add_argument("--scheduler", default=None, help="tcp://HOST:PORT of a running Dask scheduler "
                                                     "(default: a local cluster, one worker per core)")
    p.add_argument("--workers", type=int, default=None, help="workers of the local cluster (default: one per core)")
    p.add_argument("--keep-logs", action="store_true", help="keep each run's log.npz and summary.json in "
                                                            "OUT/runs/<run id>/ (on a cluster: a shared file system)")
    p.add_argument("--record", default=None, metavar="FORMAT,...",
                   help=f"recordings each run keeps in OUT/runs/<run id>/ beside its log, comma-separated: "
                        f"{', '.join(RECORD_FORMATS)} (e.g. --record rosbag)")
    p.add_argument("--retries", type=int, default=2,
                   help="reruns of a task that fails outside its flight (default 2)")
    p.add_argument("--connect-timeout", type=float, default=10.0, help="seconds to reach --scheduler (10)")
    p.add_argument("--dashboard-port", type=int, default=8787,
                   help="the local cluster's dashboard port on 127.0.0.1 (8787; 0: any free port)")
    p.add_argument("--no-dashboard", action="store_true", help="no dashboard for the local cluster")
    p.add_argument("--dry-run", action="store_true", help="list the runs and how many are done; fly nothing")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.set_defaults(func=lazy("matfly_core.sweep.cli", "_sweep"))

    r = sub.add_parser("sweep-report", help="a study's plots and self-contained report.html",
                       description="Box plots of each figure and success rates with binomial confidence "
                                   "intervals against each swept key: DIR/report/.")
    r.add_argument("folder", help="the study's folder (the sweep's --out); the report goes to FOLDER/report/, "
                                  "replaced whole when it is new, empty or an earlier report's (anything else "
                                  "there is refused)")
    r.add_argument("--interval", default="wilson", help="wilson (default) | clopper-pearson")
    r.add_argument("--confidence", type=float, default=0.95, help="confidence of the intervals (0.95)")
    r.set_defaults(func=lazy("matfly_core.sweep.cli", "_report"))


def _bench(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("bench", help="speed benchmarks: a table and bench.json")
    p.add_argument("suites", nargs="*", help=f"suites to run (default all): {', '.join(BENCH_SUITES)}")
    p.add_argument("--out", default="runs/bench",
                   help="folder for bench.json (default runs/bench): new, empty or an earlier bench's (its file "
                        "is replaced); a folder of other files is refused (--force writes beside them); never the "
                        "current folder or one above it")
    p.add_argument("--force", action="store_true", help="write into --out even when it holds other files")
    p.add_argument("--quick", action="store_true", help="fewer repetitions (a smoke run)")
    p.set_defaults(func=lazy("matfly_core.benchmarks", "_cmd"))


def _learn_follow(sub: argparse._SubParsersAction) -> None:
    """Add the ``learn-follow`` sub-command."""
    d = LEARN_FOLLOW
    p = sub.add_parser("learn-follow", help="clone the book's loop in the Gymnasium environment, score it on unseen seeds",
                       description="Behaviour cloning (then DAgger) of the book's loop in matfly/FollowCar-v0, "
                                   "and the learned policy's completed episodes on unseen seeds beside the book's "
                                   "loop, with 95 % Wilson intervals: OUT/learn.json and OUT/policy.npz.")
    p.add_argument("--out", default="runs/learn-follow",
                   help="the folder (default runs/learn-follow): new, empty or an earlier learn-follow's (replaced "
                        "whole); a folder of other files is refused (--force replaces it)")
    p.add_argument("--train", type=int_at_least(1), default=d["train"],
                   help=f"training seeds 0..N-1 (default {d['train']})")
    p.add_argument("--eval", type=int_at_least(1), default=d["eval"],
                   help=f"evaluation seeds 1000..1000+N-1, never trained on (default {d['eval']})")
    p.add_argument("--dagger-rounds", type=int_at_least(0), default=d["dagger_rounds"],
                   help=f"DAgger rounds after the cloning (default {d['dagger_rounds']})")
    p.add_argument("--epochs", type=int_at_least(1), default=d["epochs"], help=f"epochs a fit (default {d['epochs']})")
    p.add_argument("--width", type=int_at_least(64), default=d["width"], help=f"image width px (default {d['width']})")
    p.add_argument("--height", type=int_at_least(48), default=d["height"], help=f"image height px (default {d['height']})")
    p.add_argument("--duration", type=float, default=None, help="episode length s (default: the scenario's 33 s)")
    p.add_argument("--force", action="store_true", help="replace --out even when it holds other files")
    p.set_defaults(func=lazy("matfly_core.envs.cli", "_cmd"))


def register_all(sub: argparse._SubParsersAction) -> None:
    """Add every sub-command, in the order ``--help`` lists them."""
    from .teaching.cli import register_cli as teaching
    for add in (_demo, _acquire, _labelling, _detectors, _score_detector, _score_real, _fly, _sweep, _bench,
                _learn_follow, teaching):
        add(sub)
