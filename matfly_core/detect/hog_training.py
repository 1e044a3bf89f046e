"""Training the HOG family (:mod:`.hog_pyramid`) on a dataset folder of renders.

The recipe (:data:`HOG_TRAINING`), seeded throughout:

1. **Positives**: the default cascade's (:data:`.default.TRAINING`): the truth boxes of
   views within 60 degrees of end-on and at least 45 degrees from the top, padded to the
   window's aspect, each also mirrored.
2. **Negatives**: random windows of the car-free renders (positions and sizes drawn
   log-uniformly from the smallest box the pyramid searches to the whole image), and, with
   ``real_negatives``, as many again from the user's car-free photographs.
3. **A linear SVM** (:mod:`.linear_svm`) on the HOG features, then ``hard_rounds`` rounds
   of **hard negatives**: the detector slides over ``hard_images`` car-free renders (and
   every real negative) with NMS, every box scoring above the margin ``-1`` (inside the
   SVM's margin: a false box or nearly one) is a new negative, the ``hard_per_image``
   strongest of an image, and the SVM is trained again on everything. With
   ``hard_positive_frames`` the detector also slides over that many of the positives'
   frames, and its boxes there that overlap the car's true box by IoU below
   ``hard_positive_iou`` are negatives too: a box on part of the car, round it at twice its
   size, or on the road beside it (windows a car-free render does not hold).
4. **The operating point**: the detector's strongest margin on each of ``holdout_images``
   car-free renders that no step above saw; the bias is shifted so that at most
   ``false_frames`` of them keep a box (the target's 5 % of car-free frames), and never
   below the SVM's own margin 0. The real material never sets it.
"""
from __future__ import annotations

import time
from dataclasses import asdict
from pathlib import Path

import numpy as np

from .hog_pyramid import HOG_FOLLOWING, HogGeometry, PyramidParams, hog_for, pyramid_windows
from .nms import iou_matrix, non_max_suppression

__all__ = ["HOG_TRAINING", "train_hog_family", "real_negative_images", "boxes_beside", "random_windows", "split_car_free",
           "IMAGE_SUFFIXES"]

#: image files read as real negatives
IMAGE_SUFFIXES = (".png", ".jpg", ".jpeg", ".bmp", ".pgm", ".ppm")

#: the HOG family's recipe (see the module doc): C of the squared-hinge SVM 0.01 (1 and 0.1
#: were tried on the renders' held-out frames: more false boxes), 6,000 random negative
#: windows, 2 hard rounds over 600 renders, 10 per image, the operating point on 300
#: held-out car-free renders at 5 %
HOG_TRAINING = dict(max_offset_deg=60.0, min_beta=45.0, mirror=True, fit="pad", C=0.01, random_neg=6000,
                    hard_rounds=2, hard_images=600, hard_per_image=10, hard_margin=-1.0, holdout_images=300,
                    false_frames=0.05, seed=0, hard_positive_frames=0, hard_positive_iou=0.3)


def real_negative_images(folder: str | Path) -> list[tuple[str, np.ndarray]]:
    """The car-free photographs of a folder (``IMAGE_SUFFIXES``), grey, by sorted name;
    ValueError naming a missing folder, an empty one or an unreadable image."""
    from ..common.io import read_image
    folder = Path(folder)
    if not folder.is_dir():
        raise ValueError(f"real negatives folder {str(folder)!r} does not exist")
    files = sorted(p for p in folder.iterdir() if p.suffix.lower() in IMAGE_SUFFIXES)
    if not files:
        raise ValueError(f"real negatives folder {str(folder)!r} holds no image ({', '.join(IMAGE_SUFFIXES)})")
    return [(p.name, read_image(p, "gray")) for p in files]


def split_car_free(negs, settings: dict, rng: np.random.Generator) -> tuple[np.ndarray, list]:
    """The car-free renders ``negs`` split by a permutation drawn from ``rng``: (the indices of
    the ``settings["holdout_images"]`` held out for the operating point, at most a third of
    them; the training images the negatives are taken from, ``4 * settings["hard_images"]``
    of the others)."""
    order = rng.permutation(len(negs))
    n_hold = min(int(settings["holdout_images"]), len(negs) // 3)
    hold, train_idx = order[:n_hold], order[n_hold:]
    return hold, [negs[int(i)] for i in train_idx[:max(int(settings["hard_images"]), 1) * 4]]


def random_windows(images, n: int, window: tuple[int, int], min_width: int, rng) -> list[np.ndarray]:
    """``n`` windows of ``images`` (grey), each resized to ``window`` (W, H) px: an image
    drawn at random, a size drawn log-uniformly from ``min_width`` px wide (the smallest car
    a pyramid searches) to the whole image, a place drawn uniformly."""
    import cv2
    W, H = window
    out = []
    s_min = min_width / W
    while len(out) < n:
        img = images[int(rng.integers(len(images)))]
        Hi, Wi = img.shape
        s_max = min(Wi / W, Hi / H)
        if s_max < s_min:
            raise ValueError(f"negative image {Wi}x{Hi} smaller than the smallest window searched")
        s = float(np.exp(rng.uniform(np.log(s_min), np.log(s_max))))
        w, h = min(Wi, max(2, int(round(W * s)))), min(Hi, max(2, int(round(H * s))))
        x, y = int(rng.integers(0, Wi - w + 1)), int(rng.integers(0, Hi - h + 1))
        out.append(cv2.resize(img[y:y + h, x:x + w], (W, H),
                              interpolation=cv2.INTER_AREA if w >= W else cv2.INTER_LINEAR))
    return out


def _features(hog, samples) -> np.ndarray:
    if len(samples) == 0:
        return np.zeros((0, hog.getDescriptorSize()), np.float32)
    return np.stack([hog.compute(np.ascontiguousarray(s)).ravel() for s in samples]).astype(np.float32)


def boxes_beside(boxes, scores, car, max_iou: float, nms_iou: float, k: int) -> list[tuple]:
    """The ``k`` strongest of ``boxes`` (n, 4) px, thinned by NMS at ``nms_iou``, among those
    whose IoU with ``car`` (x, y, w, h px) is below ``max_iou``."""
    boxes, scores = np.asarray(boxes, float).reshape(-1, 4), np.asarray(scores, float).ravel()
    beside = iou_matrix(boxes, np.asarray([car], float))[:, 0] < max_iou
    boxes, scores = boxes[beside], scores[beside]
    return [tuple(int(v) for v in boxes[i]) for i in non_max_suppression(boxes, scores, nms_iou, max_keep=k)]


def _hard_windows(hog, img: np.ndarray, geometry: HogGeometry, pyramid: PyramidParams, margin: float,
                  k: int, car=None, max_iou: float = 0.0) -> list[np.ndarray]:
    """The windows of the ``k`` strongest boxes above ``margin`` after NMS; with ``car``
    (x, y, w, h px) only those whose IoU with it is below ``max_iou`` (:func:`boxes_beside`)."""
    from .data import crop_to_window
    boxes, scores = pyramid_windows(hog, img, pyramid, threshold=margin)
    if car is None:
        keep = [tuple(boxes[i]) for i in non_max_suppression(boxes, scores, pyramid.nms_iou, max_keep=k)]
    else:
        keep = boxes_beside(boxes, scores, car, max_iou, pyramid.nms_iou, k)
    return [crop_to_window(img, b, geometry.window, "stretch") for b in keep]


def _strongest(hog, img: np.ndarray, pyramid: PyramidParams) -> float:
    _, scores = pyramid_windows(hog, img, pyramid, threshold=-2.0)
    return float(scores.max()) if len(scores) else -2.0


def train_hog_family(root: str | Path, settings: dict | None = None, real_negatives: str | Path | None = None,
                     geometry: HogGeometry = HOG_FOLLOWING, pyramid: PyramidParams = PyramidParams(),
                     log=print):
    """Train the HOG family on the renders of ``root`` (:data:`HOG_TRAINING`, ``settings``
    overriding some of it), with ``real_negatives`` (a folder of car-free photographs) as
    more negatives. Returns ((cv2.HOGDescriptor, w, b), report dict); the bias holds the
    operating point."""
    from ..common.io import read_image
    from .data import NegativeImages, load_positives
    from .default import following_positives
    from .linear_svm import svm_decision, train_linear_svm
    t = dict(HOG_TRAINING, **(settings or {}))
    unknown = set(t) - set(HOG_TRAINING)
    if unknown:
        raise ValueError(f"unknown HOG training settings {sorted(unknown)}; allowed: {', '.join(HOG_TRAINING)}")
    log = log or (lambda *a: None)
    root = Path(root)
    t0 = time.perf_counter()
    keep = following_positives(root, t["max_offset_deg"])
    pos = load_positives(root, "truth", geometry.window, t["fit"], t["min_beta"], keep, mirror=t["mirror"])
    negs = NegativeImages(root)
    real = real_negative_images(real_negatives) if real_negatives is not None else []
    rng = np.random.default_rng(int(t["seed"]))
    hold, neg_imgs = split_car_free(negs, t, rng)
    n_hold = len(hold)
    log(f"[train] hog: {len(pos.samples)} positives, {len(negs)} car-free renders ({n_hold} held out for the "
        f"operating point), {len(real)} real negatives, window {geometry.window[0]}x{geometry.window[1]}")
    hog = hog_for(geometry)
    neg = random_windows(neg_imgs, int(t["random_neg"]), geometry.window, pyramid.min_width, rng)
    if real:
        neg += random_windows([im for _, im in real], int(t["random_neg"]), geometry.window, pyramid.min_width, rng)
    # the positives' own frames (not their mirror images) scanned for boxes beside the car
    frames_beside = [int(i) for i in rng.permutation([i for i, p in enumerate(pos.paths) if "#" not in p])] \
        if t["hard_positive_frames"] else []
    Xp, Xn = _features(hog, pos.samples), _features(hog, neg)
    X = np.concatenate([Xp, Xn])
    y = np.concatenate([np.ones(len(Xp)), -np.ones(len(Xn))])
    w, b = train_linear_svm(X, y, t["C"])
    report = {"n_pos": len(Xp), "n_neg_random": len(Xn), "n_real_negative_images": len(real), "hard": [],
              "settings": t, "geometry": {"window": list(geometry.window), "cell": geometry.cell,
                                          "bins": geometry.bins}, "pyramid": asdict(pyramid)}
    for r in range(int(t["hard_rounds"])):
        hog.setSVMDetector(np.concatenate([w, [b]]).astype(np.float32))
        scan = [neg_imgs[int(i)] for i in rng.permutation(len(neg_imgs))[:int(t["hard_images"])]]
        scan += [im for _, im in real]
        hard = []
        for img in scan:
            hard += _hard_windows(hog, img, geometry, pyramid, float(t["hard_margin"]), int(t["hard_per_image"]))
        for i in frames_beside[:int(t["hard_positive_frames"])]:
            img = read_image(root / pos.paths[i], "gray")
            hard += _hard_windows(hog, img, geometry, pyramid, float(t["hard_margin"]), int(t["hard_per_image"]),
                                  car=pos.boxes[i], max_iou=float(t["hard_positive_iou"]))
        report["hard"].append(len(hard))
        log(f"[train] hog: hard-negative round {r}: {len(hard)} windows from {len(scan)} images")
        if not hard:
            break
        Xh = _features(hog, hard)
        X = np.concatenate([X, Xh])
        y = np.concatenate([y, -np.ones(len(Xh))])
        w, b = train_linear_svm(X, y, t["C"])
    hog.setSVMDetector(np.concatenate([w, [b]]).astype(np.float32))
    train_scores = svm_decision(X, w, b)
    report["train_accuracy_pos"] = float((train_scores[y > 0] > 0).mean())
    report["train_accuracy_neg"] = float((train_scores[y < 0] < 0).mean())
    strongest = np.array([_strongest(hog, negs[int(i)], pyramid) for i in hold])
    q = float(np.quantile(strongest, 1 - float(t["false_frames"]))) if len(strongest) else 0.0
    shift = max(0.0, q)
    b_op = float(b) - shift
    report["operating_point"] = {"margin": shift, "holdout_images": int(n_hold),
                                 "holdout_with_a_box_at_margin_0": float((strongest > 0).mean()) if n_hold else None,
                                 "holdout_with_a_box": float((strongest > shift).mean()) if n_hold else None}
    log(f"[train] hog: operating margin {shift:.3f} (held-out car-free renders with a box: "
        f"{report['operating_point']['holdout_with_a_box']})")
    report["t_train"] = time.perf_counter() - t0
    return (hog, w.astype(np.float32), b_op), report
