"""Training and detection speed of the cascade trainer and of the default detector.

Full run: the default detector's cascade (``train --recipe default``: 28 x 24, 6 stages,
views within 60 deg of end-on, mirrored) on the default dataset (``runs/data/default``, the
randomised paper-size set: 2626 positives, 10504 negative images), in a child process so its
peak memory is its own; then detection time per 400 x 300 flight-like frame (half with a car,
half car-free, :mod:`matfly_core.training.flight_views`) of the cascade alone (``detectMultiScale``
with the default detector's settings), of the whole default detector (blur, cascade, fusion,
GrabCut refinement) and of our numpy detector. Quick run: a toy dataset
(``matfly_core.detect.synthetic``) and a 2-stage cascade, a smoke test of the same path.

Peers and targets: OpenCV's own ``opencv_traincascade`` 3.4 is not in the pip wheels, so its
figure is quoted, not measured here: 3 stages on 700 positives / 1400 negatives took 15.7 min
and 19 GB; training < 10 min and < 8 GB on this 2-core machine is twice the peer's stages in
two thirds of its time and under half its memory. Detection is timed beside OpenCV's shipped
frontal-face cascade on the same frames (a cascade of about the same use of ``cv2``);
the whole default detector < 15 ms per 400 x 300 frame: it runs on a flight's first frame
and on its re-detections, and such a frame, with its 3 ms render, then stays within 1.1 of
the 16.7 ms a frame may take in a flight 3x faster than real time (bench fly). The HOG and
CNN families (``score-real --detector hog`` / ``cnn``, every box) are timed on the same frames,
paired against the whole default detector, with the same 15 ms target: a detector that would
replace it in a flight must keep its budget.
"""
from __future__ import annotations

import json
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from . import Row

DEFAULT_DATA = Path("runs/data/default")


def _train_child(data: Path, out: Path, extra: list[str]) -> tuple[float, float, dict]:
    before = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    t0 = time.perf_counter()
    cmd = [sys.executable, "-m", "matfly_core", "train", str(data), "--feature", "haar", "--out", str(out), *extra]
    r = subprocess.run(cmd, capture_output=True, text=True)
    dt = time.perf_counter() - t0
    if r.returncode != 0:
        raise RuntimeError(f"training failed: {r.stderr[-2000:]}")
    peak_kb = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    rep = json.loads(out.with_suffix(".report.json").read_text())
    rep["log"] = r.stdout[-4000:]
    return dt, max(peak_kb, before) / 1024 / 1024, rep


def _frames(data: Path, n: int) -> list[np.ndarray]:
    """n grey frames: half positives, half negatives, spread over the dataset."""
    import cv2
    out = []
    for sub, k in (("positives", n - n // 2), ("negatives", n // 2)):
        paths = sorted((data / sub).glob("*.png"))
        out += [cv2.imread(str(p), cv2.IMREAD_GRAYSCALE) for p in paths[::max(1, len(paths) // max(k, 1))][:k]]
    return out


def _ms_per_frame(detect, frames: list[np.ndarray], repeats: int) -> float:
    """Best over ``repeats`` passes of the mean wall time per frame, ms (the least disturbed
    pass: on a shared 2-core machine single passes vary by +-10 %)."""
    detect(frames[0])
    best = float("inf")
    for _ in range(repeats):
        t0 = time.perf_counter()
        for f in frames:
            detect(f)
        best = min(best, (time.perf_counter() - t0) / len(frames))
    return 1000 * best


def _view_frames(n: int) -> list[np.ndarray]:
    """n flight-like RGB frames of test seed 7: half with a car (blue, white, noisy), half car-free."""
    from ..training.flight_views import flight_views
    k = max(1, n // 6)
    views = flight_views("blue", k, seed=7) + flight_views("white", k, seed=7) + flight_views("blue_noisy", k, seed=7)
    views += flight_views("blue", n - len(views), seed=7, negatives=True)
    return [v.rgb for v in views]


def run(quick: bool = False) -> list[Row]:
    import cv2
    from ..detect.default import DefaultDetector, DefaultDetectorParams
    from ..detect.detector import CascadeDetector, Cv2CascadeDetector, to_gray
    from ..detect.opencv_xml import load_cascade
    rows: list[Row] = []
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        if quick or not (DEFAULT_DATA / "meta.json").is_file():
            from ..detect.synthetic import write_synthetic_dataset
            data = write_synthetic_dataset(tmp / "toy", 60, 60, size=(400, 300), seed=0, box_width=(60, 200))
            case, extra = "toy 60+60, 2 stages", ["--stages", "2", "--pool", "3000", "--max-neg", "500"]
        else:
            data, case, extra = DEFAULT_DATA, "default dataset, the default detector's recipe", ["--recipe", "default"]
        out = tmp / "haar.xml"
        dt, peak_gb, rep = _train_child(data, out, extra)
        full = not case.startswith("toy")
        peer = "opencv_traincascade 3.4 (quoted: 3 stages, 700+1400 samples)" if full else None
        rows.append(Row("train", case, "training time", dt / 60, "min", peer=peer,
                        peer_value=15.7 if full else None, ratio=15.7 / (dt / 60) if full else None,
                        target="< 10 min" if full else None, ok=(dt < 600) if full else None,
                        extra={"stop_reason": rep.get("stop_reason"), "pool_size": rep.get("pool_size"),
                               "n_features_total": rep.get("n_features_total"),
                               "load_avg_1min": round(os.getloadavg()[0], 2)}))
        rows.append(Row("train", case, "peak memory", peak_gb, "GB", peer=peer,
                        peer_value=19.0 if full else None, ratio=19.0 / max(peak_gb, 1e-9) if full else None,
                        target="< 8 GB" if full else None,
                        ok=(peak_gb < 8) if full else None))
        rows.append(Row("train", case, "feature pool", float(rep.get("pool_size", 0)), "features",
                        extra={"of": rep.get("n_features_total")}))
        for s in rep.get("stages", []):
            rows.append(Row("train", case, f"stage {s['stage']} mining", s["t_mining"], "s",
                            extra={"n_neg": s["n_neg"], "acceptance": s["acceptance"], "scanned": s["scanned"]}))
            rows.append(Row("train", case, f"stage {s['stage']} boosting", s["t_boost"] + s["t_features"], "s",
                            extra={"n_weak": s["n_weak"], "hit_rate": s["hit_rate"], "false_alarm": s["false_alarm"],
                                   "t_features": s["t_features"]}))
        frames = _view_frames(12 if quick else 60)
        grays = [to_gray(f) for f in frames]
        size = f"{frames[0].shape[1]}x{frames[0].shape[0]} frame"
        reps = 2 if quick else 7
        face = Cv2CascadeDetector(Path(cv2.data.haarcascades) / "haarcascade_frontalface_default.xml")
        face_ms = _ms_per_frame(face.detect, grays, reps)
        p = DefaultDetectorParams()
        cascade = Cv2CascadeDetector(out, scale_factor=p.scale_factor, min_neighbors=p.min_neighbors,
                                     min_size=p.min_size)
        peer_txt = "OpenCV's haarcascade_frontalface_default.xml, same frames"
        ms = _ms_per_frame(cascade.detect, grays, reps)
        rows.append(Row("train", size, "detection, the cascade alone (cv2 detectMultiScale)", ms, "ms",
                        peer=peer_txt, peer_value=face_ms, ratio=face_ms / ms,
                        extra={"frames": len(frames), "threads": cv2.getNumThreads(),
                               "scale_factor": p.scale_factor, "min_neighbors": p.min_neighbors}))
        whole = DefaultDetector([out])
        whole_ms = _ms_per_frame(whole.locate, frames, reps)
        rows.append(Row("train", size, "detection, the whole default detector (blur, cascade, fusion, GrabCut)",
                        whole_ms, "ms", peer=peer_txt, peer_value=face_ms, ratio=face_ms / whole_ms,
                        target="< 15 ms" if full else None, ok=(whole_ms < 15) if full else None,
                        extra={"frames": len(frames), "with_car": len(frames) // 2}))
        np_ms = _ms_per_frame(CascadeDetector(load_cascade(out), scale_factor=p.scale_factor,
                                              min_neighbors=p.min_neighbors, min_size=p.min_size).detect,
                              grays[:3], 1)
        rows.append(Row("train", size, "detection, numpy detector (readable)", np_ms, "ms",
                        peer="cv2 detectMultiScale", peer_value=ms, ratio=ms / np_ms))
        # the other families (score-real --detector hog / cnn), every box, on the same frames
        from ..vision.realdata.detectors import detector_by_spec
        for spec, what in (("hog", "the HOG family (HOG + linear SVM, pyramid, NMS)"),
                           ("cnn", "the CNN family (ONNX by cv2.dnn, pyramid, NMS)"),
                           ("hog+cnn", "HOG proposes, the CNN verifies (matfly_core.detect.verified)")):
            fam_ms = _ms_per_frame(detector_by_spec(spec).detect, frames, max(1, reps // 3))
            rows.append(Row("train", size, f"detection, {what}", fam_ms, "ms",
                            peer="the whole default detector, same frames", peer_value=whole_ms,
                            ratio=whole_ms / fam_ms, target="< 15 ms", ok=fam_ms < 15,
                            extra={"frames": len(frames)}))
    return rows
