"""Build the convolutional family's network shipped in ``matfly_core/data/detectors/``
(``score-real --detector cnn``): a small fully convolutional network trained on the randomised
renders only, with PyTorch (``pip install -r environment-train.txt``), run by OpenCV's DNN module.

    .venv/bin/python assets/build_cnn.py                 # cnn_following_400x300.onnx
    .venv/bin/python assets/build_cnn.py --seed 1 --out runs/cnn/seed1.onnx

1. Training data: the randomised dataset ``runs/data/default`` (``--data``), used when it
   is complete and of the default acquisition, else acquired there (the same set as the
   default cascade's and the HOG family's).
2. Training: :data:`matfly_core.detect.cnn_training.CNN_TRAINING` (the HOG family's following
   views, mirrored, and random car-free windows; the look augmented anew every epoch; two rounds
   of hard negatives; the operating point on held-out car-free renders), seeded: the same data
   give the same file.
3. Writes the ONNX file (about 120 KB) and ``<name>.report.json`` beside it (sizes, losses,
   hard-negative rounds, the operating point, the data's fingerprint).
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
SHIPPED = "detectors/cnn_following_400x300.onnx"


def build(data: Path, out: Path, seed: int = 0, workers: int | None = None) -> Path:
    """Acquire (if needed) and train the convolutional family's network; returns the file's path."""
    from matfly_core.common.io import atomic_write_text
    from matfly_core.detect.cnn_training import save_cnn_model, train_cnn_family
    from matfly_core.training.dataset import AcquireParams, acquire, load_meta
    sys.path.insert(0, str(ROOT / "assets"))
    from build_cascade import _same_set
    params = AcquireParams()
    meta = load_meta(data) if (data / "meta.json").is_file() else None
    if meta is None or not _same_set(params, meta):
        print(f"[build_cnn] acquiring the randomised dataset into {data} ...")
        acquire(data, params, workers=workers, force=meta is not None)
        meta = load_meta(data)
    t0 = time.perf_counter()
    net, rep = train_cnn_family(data, {"seed": seed})
    rep["seconds"] = time.perf_counter() - t0
    folder = data.resolve().relative_to(ROOT) if data.resolve().is_relative_to(ROOT) else data
    rep["dataset"] = {"folder": str(folder), "fingerprint": meta.get("fingerprint"), "params": meta.get("params")}
    out.parent.mkdir(parents=True, exist_ok=True)
    save_cnn_model(net, out)
    atomic_write_text(out.with_suffix(".report.json"), json.dumps(rep, indent=1, default=str))
    print(f"[build_cnn] written {out} ({rep['seconds']:.0f} s)")
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--data", default=str(ROOT / "runs/data/default"), help="dataset folder (runs/data/default)")
    ap.add_argument("--out", default=None, help=f"file to write (default: matfly_core/data/{SHIPPED})")
    ap.add_argument("--seed", type=int, default=0, help="training seed (0)")
    ap.add_argument("--workers", type=int, default=None, help="acquisition processes")
    args = ap.parse_args(argv)
    out = Path(args.out) if args.out else ROOT / "matfly_core" / "data" / SHIPPED
    build(Path(args.data), out, args.seed, args.workers)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
