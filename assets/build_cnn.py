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

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

#: the shipped model (inside matfly_core/data/)
SHIPPED = "detectors/cnn_following_400x300.onnx"


def build(data: Path, out: Path, seed: int = 0, workers: int | None = None) -> Path:
    """Acquire (if needed) and train the convolutional family's network; returns the file's path."""
    from matfly_core.detect.cnn_training import save_cnn_model, train_cnn_family
    sys.path.insert(0, str(ROOT / "assets"))
    from build_hog import build_family
    return build_family("build_cnn", lambda d: train_cnn_family(d, {"seed": seed}), save_cnn_model, data, out,
                        workers)


def main(argv: list[str] | None = None) -> int:
    sys.path.insert(0, str(ROOT / "assets"))
    from build_hog import main_for
    return main_for(__doc__, SHIPPED, build, argv)


if __name__ == "__main__":
    raise SystemExit(main())
