"""Build the HOG family's model shipped in ``matfly_core/data/detectors/`` (``score-real
--detector hog``): HOG + a linear SVM trained on the randomised renders only.

    .venv/bin/python assets/build_hog.py                 # hog_following_400x300.yml
    .venv/bin/python assets/build_hog.py --seed 1 --out runs/hog/seed1.yml

1. Training data: the randomised dataset ``runs/data/default`` (``--data``), used when it
   is complete and of the default acquisition, else acquired there (the same set as the
   default cascade's, ``assets/build_cascade.py``).
2. Training: :data:`matfly_core.detect.hog_training.HOG_TRAINING` (the default cascade's
   following views, mirrored; random and hard negatives from car-free renders; the
   operating point on held-out car-free renders), seeded: the same data give the same file.
3. Writes OpenCV's HOG file (``cv2.HOGDescriptor.load`` reads it; about 30 KB) and
   ``<name>.report.json`` beside it (sizes, hard-negative rounds, the operating point,
   the data's fingerprint).
"""
from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

#: the shipped model (inside matfly_core/data/)
SHIPPED = "detectors/hog_following_400x300.yml"


def build_family(tag: str, train, save, data: Path, out: Path, workers: int | None = None) -> Path:
    """Acquire the randomised dataset into ``data`` (if it is missing or of other sizes), then
    ``train(data) -> (model, report)``, ``save(model, out)`` and the report beside it
    (``<name>.report.json``: the training's, its seconds and the data's fingerprint); ``tag``
    names the script in what it prints. Shared by the families' build scripts."""
    from matfly_core.common.io import atomic_write_text
    from matfly_core.training.dataset import AcquireParams, acquire, load_meta
    sys.path.insert(0, str(ROOT / "assets"))
    from build_cascade import _same_set
    params = AcquireParams()
    meta = load_meta(data) if (data / "meta.json").is_file() else None
    if meta is None or not _same_set(params, meta):
        print(f"[{tag}] acquiring the randomised dataset into {data} ...")
        acquire(data, params, workers=workers, force=meta is not None)
        meta = load_meta(data)
    t0 = time.perf_counter()
    model, rep = train(data)
    rep["seconds"] = time.perf_counter() - t0
    folder = data.resolve().relative_to(ROOT) if data.resolve().is_relative_to(ROOT) else data
    rep["dataset"] = {"folder": str(folder), "fingerprint": meta.get("fingerprint"), "params": meta.get("params")}
    out.parent.mkdir(parents=True, exist_ok=True)
    save(model, out)
    atomic_write_text(out.with_suffix(".report.json"), json.dumps(rep, indent=1, default=str))
    print(f"[{tag}] written {out} ({rep['seconds']:.0f} s)")
    return out


def build(data: Path, out: Path, seed: int = 0, workers: int | None = None) -> Path:
    """Acquire (if needed) and train the HOG family's model; returns the file's path."""
    from matfly_core.detect.hog_pyramid import save_hog_model
    from matfly_core.detect.hog_training import train_hog_family
    return build_family("build_hog", lambda d: train_hog_family(d, {"seed": seed}),
                        lambda model, path: save_hog_model(*model, path), data, out, workers)


def main_for(doc: str, shipped: str, build, argv: list[str] | None = None) -> int:
    """The command line of a family's build script: ``--data``, ``--out`` (default the shipped
    file, ``shipped`` inside matfly_core/data/), ``--seed``, ``--workers``; runs ``build``."""
    ap = argparse.ArgumentParser(description=doc.split("\n\n")[0])
    ap.add_argument("--data", default=str(ROOT / "runs/data/default"), help="dataset folder (runs/data/default)")
    ap.add_argument("--out", default=None, help=f"file to write (default: matfly_core/data/{shipped})")
    ap.add_argument("--seed", type=int, default=0, help="training seed (0)")
    ap.add_argument("--workers", type=int, default=None, help="acquisition processes")
    args = ap.parse_args(argv)
    out = Path(args.out) if args.out else ROOT / "matfly_core" / "data" / shipped
    build(Path(args.data), out, args.seed, args.workers)
    return 0


def main(argv: list[str] | None = None) -> int:
    return main_for(__doc__, SHIPPED, build, argv)


if __name__ == "__main__":
    raise SystemExit(main())
