"""Build the car cascades shipped in ``matfly_core/data/cascades/`` (used by ``--vision
cascade`` and ``make demo`` on a fresh clone, so no training happens on first use; they ship
with the library and are found through :func:`matfly_core.common.resources.data_file`).

    .venv/bin/python assets/build_cascade.py                      # the two shipped cascades
    .venv/bin/python assets/build_cascade.py --variation paper    # one of them

1. Training data: for each variation a dataset folder (``runs/data/default`` for the
   randomised set, ``runs/data/paper`` for the paper's; ``--data`` to choose), used when it is
   complete (``meta.json``) and of that variation, else acquired there with the default
   acquisition (``python -m matfly_core acquire [--variation paper]``: 2626 hemisphere
   positives at 400 x 300, 10504 car-free negatives, seed 0; about 2 minutes on 2 cores).
2. Training: the default detector's recipe (:data:`matfly_core.detect.default.TRAINING`:
   Haar, 28 x 24, truth labels, views within 60 degrees of end-on, mirrored, 6 stages of hit
   rate 0.995 and false-alarm rate 0.1), seeded, so the same data give the same XML.
3. Writes the OpenCV XML and ``<name>.report.json`` (per-stage figures, data fingerprint):
   ``car_following_400x300.xml`` (randomised set: the default detector's cascade),
   ``car_following_paper_400x300.xml`` (the paper's set, the same recipe: the reality-gap
   comparison of chapter 04). ``--variation realistic`` builds
   ``car_following_realistic_400x300.xml`` (the realistic renders: shadows, under-car
   details, textured ground; a smaller set and 4 stages,
   :data:`matfly_core.detect.default.REALISTIC_ACQUIRE` / ``REALISTIC_TRAINING``; renders
   only). It is not shipped: on the real material it did not beat the default (README,
   "What makes a render look real to the detector"). ``--variation textured`` builds
   ``car_following_textured_400x300.xml``: the default's acquisition and recipe on the
   textured renders (``acquire --variation textured``: grain and patches on asphalt and
   grass, from flat on; renders only), the full-size arm of the same README section.
"""
from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

#: the cascades shipped in the package (built when no --variation is given)
SHIPPED = ("randomized", "paper")
#: variation -> (default dataset folder, cascade file name in matfly_core/data/cascades)
TARGETS = {"randomized": ("runs/data/default", "car_following_400x300.xml"),
           "paper": ("runs/data/paper", "car_following_paper_400x300.xml"),
           "realistic": ("runs/data/realistic", "car_following_realistic_400x300.xml"),
           "textured": ("runs/data/textured", "car_following_textured_400x300.xml")}


def build(variation: str, data: Path, out: Path, workers: int | None = None) -> Path:
    """Acquire (if needed) and train one shipped cascade; returns the XML path."""
    from matfly_core.training.dataset import AcquireParams, acquire, load_meta
    from matfly_core.detect.training import save_detector
    from matfly_core.detect.default import REALISTIC_ACQUIRE, REALISTIC_TRAINING, train_default_cascade
    realistic = variation == "realistic"
    params = AcquireParams(**REALISTIC_ACQUIRE) if realistic else AcquireParams(variation=variation)
    meta = load_meta(data) if (data / "meta.json").is_file() else None
    if meta is None or not _same_set(params, meta):
        print(f"[build_cascade] acquiring the {variation} dataset into {data} ...")
        acquire(data, params, workers=workers, force=meta is not None)
        meta = load_meta(data)
    t0 = time.perf_counter()
    cascade, rep = train_default_cascade(data, REALISTIC_TRAINING if realistic else None)
    rep["seconds"] = time.perf_counter() - t0
    rep["dataset"] = {"folder": str(data), "fingerprint": meta.get("fingerprint"), "params": meta.get("params")}
    out.parent.mkdir(parents=True, exist_ok=True)
    save_detector(cascade, "haar", out, rep)
    print(rep.get("summary", ""))
    print(f"[build_cascade] written {out} ({rep['seconds']:.0f} s)")
    return out


def _same_set(params, meta: dict) -> bool:
    """True when the dataset of ``meta`` is of ``params``' variation and sizes (else acquire again)."""
    p = meta.get("params", {})
    return all(p.get(k) == getattr(params, k) for k in ("variation", "alpha_steps", "beta_steps", "negatives_ratio"))


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--variation", choices=list(TARGETS), default=None,
                    help=f"build only this one (default: the shipped ones, {', '.join(SHIPPED)})")
    ap.add_argument("--data", default=None, help="dataset folder (with --variation)")
    ap.add_argument("--out", default=None, help="XML to write (with --variation)")
    ap.add_argument("--workers", type=int, default=None, help="acquisition processes")
    args = ap.parse_args(argv)
    if (args.data or args.out) and args.variation is None:
        ap.error("--data and --out need --variation")
    cascades = ROOT / "matfly_core" / "data" / "cascades"
    for variation in ([args.variation] if args.variation else list(SHIPPED)):
        folder, name = TARGETS[variation]
        build(variation, Path(args.data or ROOT / folder), Path(args.out or cascades / name), args.workers)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
