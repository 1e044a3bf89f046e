"""Build the small car cascade shipped in ``matfly_core/data/cascades/`` (used by ``--vision
cascade`` and ``make demo`` on a fresh clone, so no training happens on first use; it ships
with the library and is found through :func:`matfly_core.resources.data_file`).

    .venv/bin/python assets/build_cascade.py [--data runs/data/default] [--out matfly_core/data/cascades/car_400x300.xml]

1. Training data: the dataset folder ``--data`` if it is complete (``meta.json``), else it
   is acquired there with the default acquisition (``python -m matfly_core acquire``:
   2626 hemisphere positives at 400 x 300, 10504 car-free negatives, seed 0; about 5
   minutes on one core).
2. Training (``matfly_core.detect`` trainer, seeded, so the same data give the same XML):
   Haar, window 48 x 32, truth labels ("corrected"), boxes padded to the window's aspect;
   only flight-like views, beta >= 60 degrees from the zenith (the drone flies 4 m above
   the car at 15 m: beta ~ 77 degrees), all azimuths; 5 stages of hit rate 0.995 and
   false-alarm rate 0.1, 8000 features drawn from the window's, 1500 positives and 3000
   re-mined negatives per stage.
3. Writes the OpenCV XML and ``<name>.report.json`` (per-stage figures, data fingerprint).

The loop needs the detector only on the first frame and after the selector flags the
tracker (CAMShift follows the car otherwise), so a few stages with a modest false-alarm
rate suffice; a false box there is caught by the selector's checks on the next frames.
"""
from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

SETTINGS = dict(feature="haar", stages=5, labels="truth", window=(48, 32), min_hit_rate=0.995,
                max_false_alarm=0.1, seed=0, pool=8000, max_pos=1500, max_neg=3000, fit="pad",
                min_beta=60.0)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--data", default=str(ROOT / "runs" / "data" / "default"), help="dataset folder")
    ap.add_argument("--out", default=str(ROOT / "matfly_core" / "data" / "cascades" / "car_400x300.xml"))
    ap.add_argument("--workers", type=int, default=None, help="acquisition processes")
    args = ap.parse_args(argv)
    from matfly_core.dataset import AcquireParams, acquire, load_meta
    from matfly_core.detect.cli import save_detector, train_detector

    data = Path(args.data)
    if not (data / "meta.json").is_file():
        print(f"[build_cascade] acquiring the default dataset into {data} ...")
        acquire(data, AcquireParams(), workers=args.workers)
    meta = load_meta(data)
    t0 = time.perf_counter()
    cascade, rep = train_detector(data, SETTINGS["feature"], SETTINGS["stages"], SETTINGS["labels"],
                                  SETTINGS["window"], SETTINGS["min_hit_rate"], SETTINGS["max_false_alarm"],
                                  SETTINGS["seed"], SETTINGS["pool"], SETTINGS["max_pos"], SETTINGS["max_neg"],
                                  SETTINGS["fit"], SETTINGS["min_beta"])
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    rep["seconds"] = time.perf_counter() - t0
    rep["settings"] = SETTINGS
    rep["dataset"] = {"folder": str(data), "fingerprint": meta.get("fingerprint"), "params": meta.get("params")}
    save_detector(cascade, "haar", out, rep)
    print(rep.get("summary", ""))
    print(f"[build_cascade] written {out} ({rep['seconds']:.0f} s)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
