"""Training the convolutional family (:mod:`.cnn_pyramid`) on a dataset folder of renders,
with PyTorch (``pip install -r environment-train.txt``; detection needs only OpenCV).

The recipe (:data:`CNN_TRAINING`), seeded throughout, on the HOG family's data
(:mod:`.hog_training`) so that the two families differ by the model alone:

1. **Positives**: the truth boxes of the following views (within 60 degrees of end-on, at
   least 45 degrees from the top), padded to the 32 x 24 window, each also mirrored.
2. **Negatives**: random windows of the car-free renders (sizes log-uniform from the smallest
   car searched to the whole image), and, with ``real_negatives`` (a folder of the user's car-free
   photographs, :func:`.hog_training.real_negative_images`), as many again from those.
3. **Augmentation**, drawn anew for every window in every epoch (the camera's look randomised
   once more, on top of the renders' own randomisation): contrast x0.6-1.4 about the window's
   mean, brightness +-25 grey levels, a Gaussian blur of sigma 0-1.2 px on half the windows,
   Gaussian noise of sigma 0-8 grey levels; the positives also shifted by up to +-2 px and
   scaled by 0.9-1.1 (the pyramid's step and stride put a car up to that far off a window).
4. **Training**: the logistic loss (BCE on the logit), Adam (learning rate 2e-3, batches of
   256, positives drawn as a quarter of each batch), ``epochs`` epochs; then ``hard_rounds``
   rounds of **hard negatives**: the network slides over ``hard_images`` car-free renders, the
   ``hard_per_image`` strongest windows of each with a logit above ``hard_margin`` (after NMS)
   become negatives (every real negative is slid over too, every round), and it trains
   ``hard_epochs`` more epochs on everything.
5. **The operating point**: the network's strongest logit on each of ``holdout_images``
   car-free renders that no step above saw, over the windows the detector scores (its
   :data:`.cnn_pyramid.CNN_SHIFTS` passes a level per axis); the last bias is lowered so that at most
   ``false_frames`` of them keep a box (the target's 5 % of car-free frames), never raised.
   The real material never sets it.
6. **Export**: the learnt layers as ONNX (opset 13), the input's height and width free, which
   OpenCV's DNN module reads (``cv2.dnn.readNetFromONNX``); the fixed contrast stage is run by
   OpenCV before it (:func:`.cnn_pyramid.contrast_normalised`); written atomically.

Determinism: one CPU thread, ``torch.use_deterministic_algorithms``, a seeded numpy generator
for the data and torch's generator for the weights: the same data and seed give the same file.
"""
from __future__ import annotations

import time
from pathlib import Path

import numpy as np

from .cnn_pyramid import CNN_LAYERS, CNN_SHIFTS, CNN_WINDOW, cnn_windows, network_input
from .hog_pyramid import PyramidParams
from .nms import non_max_suppression

__all__ = ["CNN_TRAINING", "train_cnn_family", "save_cnn_model", "load_into_network", "learnt_layers", "build_network",
           "augment", "require_torch"]

#: the convolutional family's recipe (see the module doc)
CNN_TRAINING = dict(max_offset_deg=60.0, min_beta=45.0, mirror=True, fit="pad", random_neg=12000, epochs=12,
                    hard_rounds=2, hard_images=600, hard_per_image=10, hard_margin=-1.0, hard_epochs=6,
                    holdout_images=300, false_frames=0.05, batch=256, positive_share=0.25, learning_rate=2e-3,
                    seed=0)


def require_torch():
    """The ``torch`` module; ImportError saying how to install the training environment."""
    try:
        import torch
    except ImportError:
        raise ImportError("training the CNN family needs PyTorch: pip install -r environment-train.txt") from None
    return torch


def _contrast_module(torch, sigma: float, size: int, floor: float):
    """The fixed local contrast normalisation of :mod:`.cnn_pyramid` as a torch module."""
    from .cnn_pyramid import gaussian_kernel
    nn = torch.nn

    class LocalContrast(nn.Module):
        def __init__(self) -> None:
            super().__init__()
            self.blur = nn.Conv2d(1, 1, size, padding=size // 2, padding_mode="reflect", bias=False)
            with torch.no_grad():
                self.blur.weight[:] = torch.from_numpy(gaussian_kernel(sigma, size))[None, None]
            self.blur.weight.requires_grad_(False)
            self.floor2 = float(floor) ** 2

        def forward(self, x):
            d = x - self.blur(x)
            return d / torch.sqrt(self.blur(d * d) + self.floor2)

    return LocalContrast()


def build_network():
    """The network of :data:`.cnn_pyramid.CNN_LAYERS` as a ``torch.nn.Sequential``."""
    torch = require_torch()
    nn = torch.nn
    layers = []
    convs = [spec for spec in CNN_LAYERS if spec[0] == "conv"]
    for spec in CNN_LAYERS:
        if spec[0] == "pool":
            layers.append(nn.MaxPool2d(2))
            continue
        if spec[0] == "contrast":
            layers.append(_contrast_module(torch, *spec[1:]))
            continue
        _, c_in, c_out, k, pad = spec
        layers.append(nn.Conv2d(c_in, c_out, k, padding=pad))
        if spec is not convs[-1]:
            layers.append(nn.ReLU())
    return nn.Sequential(*layers)


def augment(windows: np.ndarray, rng: np.random.Generator, positive: bool) -> np.ndarray:
    """``windows`` (n, H, W) uint8 with the recipe's look drawn anew (module doc, step 3), as
    float32 grey levels 0-255."""
    import cv2
    n, H, W = windows.shape
    out = np.empty((n, H, W), np.float32)
    for i in range(n):
        w = windows[i].astype(np.float32)
        if positive:
            s = rng.uniform(0.9, 1.1)
            dx, dy = rng.uniform(-2, 2, size=2)
            M = np.float32([[s, 0, (1 - s) * W / 2 + dx], [0, s, (1 - s) * H / 2 + dy]])
            w = cv2.warpAffine(w, M, (W, H), flags=cv2.INTER_LINEAR, borderMode=cv2.BORDER_REPLICATE)
        if rng.random() < 0.5:
            w = cv2.GaussianBlur(w, (0, 0), rng.uniform(0.3, 1.2))
        m = w.mean()
        w = (w - m) * rng.uniform(0.6, 1.4) + m + rng.uniform(-25, 25)
        w = w + rng.normal(0.0, rng.uniform(0.0, 8.0), size=w.shape)
        out[i] = np.clip(w, 0, 255)
    return out


def _blob(levels_0_255: np.ndarray) -> np.ndarray:
    return (levels_0_255[:, None] * (1.0 / 255.0) - 0.5).astype(np.float32)


def _fit(torch, net, pos: np.ndarray, neg: np.ndarray, epochs: int, t: dict, rng: np.random.Generator, log) -> float:
    """Train ``net`` for ``epochs`` on the windows; the last epoch's mean loss."""
    opt = torch.optim.Adam(net.parameters(), lr=float(t["learning_rate"]))
    loss_fn = torch.nn.BCEWithLogitsLoss()
    batch = int(t["batch"])
    n_pos = max(1, int(round(batch * float(t["positive_share"]))))
    steps = max(1, len(neg) // (batch - n_pos))
    net.train()
    mean = 0.0
    for epoch in range(int(epochs)):
        order = rng.permutation(len(neg))
        total = 0.0
        for s in range(steps):
            ni = order[s * (batch - n_pos):(s + 1) * (batch - n_pos)]
            pi = rng.integers(0, len(pos), size=n_pos)
            x = np.concatenate([augment(pos[pi], rng, True), augment(neg[ni], rng, False)])
            y = np.concatenate([np.ones(len(pi)), np.zeros(len(ni))]).astype(np.float32)
            logits = net(torch.from_numpy(_blob(x)))[:, 0, 0, 0]
            loss = loss_fn(logits, torch.from_numpy(y))
            opt.zero_grad()
            loss.backward()
            opt.step()
            total += loss.item()
        mean = total / steps
        log(f"[train] cnn: epoch {epoch + 1}/{epochs}, loss {mean:.4f}")
    net.eval()
    return mean


def _torch_map(torch, net):
    def run(level: np.ndarray) -> np.ndarray:
        with torch.no_grad():
            return net(torch.from_numpy(network_input(level)))[0, 0].numpy()
    return run


def _hard_windows(img: np.ndarray, run, pyramid: PyramidParams, margin: float, k: int) -> list[np.ndarray]:
    """The windows (resized to the network's) of the ``k`` strongest boxes of ``img`` with a
    logit above ``margin``, thinned by NMS; ``run`` scores a pyramid level."""
    from .data import crop_to_window
    boxes, scores = cnn_windows(None, img, pyramid, threshold=margin, score_map=run)
    return [crop_to_window(img, tuple(boxes[k_]), CNN_WINDOW, "stretch")
            for k_ in non_max_suppression(boxes, scores, pyramid.nms_iou, max_keep=k)]


def train_cnn_family(root: str | Path, settings: dict | None = None, pyramid: PyramidParams = PyramidParams(),
                     log=print, real_negatives: str | Path | None = None):
    """Train the convolutional family on the renders of ``root`` (:data:`CNN_TRAINING`,
    ``settings`` overriding some of it), with ``real_negatives`` (a folder of car-free
    photographs) as more negatives. Returns (torch network, report dict); the last bias holds
    the operating point, which the real negatives never set."""
    torch = require_torch()
    from .data import NegativeImages, load_positives
    from .default import following_positives
    from .hog_training import random_windows, real_negative_images, split_car_free
    t = dict(CNN_TRAINING, **(settings or {}))
    unknown = set(t) - set(CNN_TRAINING)
    if unknown:
        raise ValueError(f"unknown CNN training settings {sorted(unknown)}; allowed: {', '.join(CNN_TRAINING)}")
    log = log or (lambda *a: None)
    torch.set_num_threads(1)
    torch.use_deterministic_algorithms(True)
    torch.manual_seed(int(t["seed"]))
    rng = np.random.default_rng(int(t["seed"]))
    root = Path(root)
    t0 = time.perf_counter()
    keep = following_positives(root, t["max_offset_deg"])
    pos_set = load_positives(root, "truth", CNN_WINDOW, t["fit"], t["min_beta"], keep, mirror=t["mirror"])
    pos = np.stack(pos_set.samples).astype(np.uint8)
    negs = NegativeImages(root)
    real = [im for _, im in real_negative_images(real_negatives)] if real_negatives is not None else []
    hold, neg_imgs = split_car_free(negs, t, rng)
    n_hold = len(hold)
    log(f"[train] cnn: {len(pos)} positives, {len(negs)} car-free renders ({n_hold} held out for the operating "
        f"point), {len(real)} real negatives, window {CNN_WINDOW[0]}x{CNN_WINDOW[1]}")
    neg = random_windows(neg_imgs, int(t["random_neg"]), CNN_WINDOW, pyramid.min_width, rng)
    if real:
        neg += random_windows(real, int(t["random_neg"]), CNN_WINDOW, pyramid.min_width, rng)
    neg = np.stack(neg).astype(np.uint8)
    net = build_network()
    report = {"n_pos": int(len(pos)), "n_neg_random": int(len(neg)), "n_real_negative_images": len(real),
              "hard": [], "hard_real": [], "settings": t,
              "window": list(CNN_WINDOW), "layers": [list(map(str, s)) for s in CNN_LAYERS],
              "parameters": int(sum(p.numel() for p in net.parameters()))}
    report["loss"] = [_fit(torch, net, pos, neg, int(t["epochs"]), t, rng, log)]
    run = _torch_map(torch, net)
    margin, per_image = float(t["hard_margin"]), int(t["hard_per_image"])
    for r in range(int(t["hard_rounds"])):
        hard = []
        for i in rng.permutation(len(neg_imgs))[:int(t["hard_images"])]:
            hard += _hard_windows(neg_imgs[int(i)], run, pyramid, margin, per_image)
        n_render = len(hard)
        for img in real:
            hard += _hard_windows(img, run, pyramid, margin, per_image)
        report["hard"].append(len(hard))
        report["hard_real"].append(len(hard) - n_render)
        log(f"[train] cnn: hard-negative round {r}: {len(hard)} windows ({len(hard) - n_render} of them from the "
            f"real negatives)")
        if not hard:
            break
        neg = np.concatenate([neg, np.stack(hard).astype(np.uint8)])
        report["loss"].append(_fit(torch, net, pos, neg, int(t["hard_epochs"]), t, rng, log))
    strongest = []
    for i in hold:
        _, scores = cnn_windows(None, negs[int(i)], pyramid, threshold=-1e9, score_map=run, shifts=CNN_SHIFTS)
        strongest.append(float(scores.max()) if len(scores) else -1e9)
    strongest = np.asarray(strongest)
    shift = max(0.0, float(np.quantile(strongest, 1 - float(t["false_frames"])))) if len(strongest) else 0.0
    with torch.no_grad():
        net[-1].bias -= shift
    report["operating_point"] = {"logit": shift, "holdout_images": int(n_hold), "shifts": CNN_SHIFTS,
                                 "holdout": [int(i) for i in hold],
                                 "holdout_with_a_box_at_logit_0": float((strongest > 0).mean()) if n_hold else None,
                                 "holdout_with_a_box": float((strongest > shift).mean()) if n_hold else None}
    with torch.no_grad():
        p = torch.sigmoid(net(torch.from_numpy(_blob(pos.astype(np.float32))))[:, 0, 0, 0]).numpy()
        q = torch.sigmoid(net(torch.from_numpy(_blob(neg.astype(np.float32))))[:, 0, 0, 0]).numpy()
    report["train_accuracy_pos"] = float((p > 0.5).mean())
    report["train_accuracy_neg"] = float((q < 0.5).mean())
    log(f"[train] cnn: operating logit {shift:.3f} (held-out car-free renders with a box: "
        f"{report['operating_point']['holdout_with_a_box']}); train accuracy {report['train_accuracy_pos']:.3f} / "
        f"{report['train_accuracy_neg']:.3f}")
    report["t_train"] = time.perf_counter() - t0
    return net, report


def learnt_layers(net):
    """``net`` without its fixed contrast stage (the layers the ONNX file holds)."""
    torch = require_torch()
    first = net[0]
    return torch.nn.Sequential(*list(net)[1:]) if hasattr(first, "floor2") else net


def save_cnn_model(net, path: str | Path) -> Path:
    """Write ``net``'s learnt layers (its fixed contrast stage is
    :func:`.cnn_pyramid.contrast_normalised`, run by OpenCV before the file's network) as ONNX
    (opset 13, the input's height and width free) at ``path``, atomically."""
    torch = require_torch()
    from ..common.io import atomic_write_with
    W, H = CNN_WINDOW
    path = Path(path)
    net.eval()
    body = learnt_layers(net)

    def write(tmp: str) -> None:
        torch.onnx.export(body, torch.zeros(1, 1, H, W), tmp, input_names=["contrast"], output_names=["logit"],
                          dynamic_axes={"contrast": {2: "height", 3: "width"}, "logit": {2: "rows", 3: "cols"}},
                          opset_version=13, dynamo=False)
    atomic_write_with(path, write, suffix=".onnx")
    return path


def load_into_network(path: str | Path):
    """The torch network of :func:`build_network` with the weights of an ONNX file
    :func:`save_cnn_model` wrote (or one that still holds the contrast stage)."""
    torch = require_torch()
    from .cnn_pyramid import onnx_weights
    net = build_network()
    weights = {k: v for k, v in onnx_weights(path).items() if ".blur." not in k}
    convs = [m for m in net if isinstance(m, torch.nn.Conv2d)]
    names = sorted({k.split(".")[0] for k in weights}, key=int)
    if len(names) != len(convs):
        raise ValueError(f"{path}: {len(names)} layers of weights for a network of {len(convs)} convolutions")
    with torch.no_grad():
        for m, n in zip(convs, names):
            m.weight[:] = torch.from_numpy(weights[f"{n}.weight"])
            m.bias[:] = torch.from_numpy(weights[f"{n}.bias"])
    return net.eval()
