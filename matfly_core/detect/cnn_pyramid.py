"""The convolutional family's detector: a small fully convolutional network, run by OpenCV's
DNN module from an ONNX file, slid over an image pyramid, boxes thinned by NMS.

The network (:data:`CNN_LAYERS`, trained by :mod:`.cnn_training` on renders only) scores a
grey window of (W, H) = 32 x 24 px, the HOG family's window (:data:`.hog_pyramid.HOG_FOLLOWING`).
Its first stage is fixed, not learnt: **local contrast normalisation**, each pixel's difference
from the Gaussian-weighted mean round it (sigma 3 px) divided by the Gaussian-weighted spread of
those differences, floored at :data:`CONTRAST_FLOOR` (the image's edges reflected): it takes
from the window the light, the exposure and the paint's brightness, which differ most between a
render and a photograph, and keeps its shapes. Then three 3 x 3 convolutions (8, 16 and 32 channels, each padded by one pixel, ReLU, 2 x 2 max
pooling) take the window to 4 x 3 cells of 32 channels; a 4 x 3 convolution to 64 channels
(ReLU) and a 1 x 1 convolution to one logit score it. Having no fully connected layer, the
same network run on a whole image gives the score of every window at a stride of
:data:`STRIDE` px in one pass: the map's cell (i, j) is the window whose top-left corner is
(8 j, 8 i). Its input is the grey image scaled to [-0.5, 0.5] (:func:`network_input`).

Detection resizes the grey image by a pyramid of factors (:class:`.hog_pyramid.PyramidParams`:
the first so that a car ``min_width`` px wide fills the window, each next ``1 / scale_step``
of the previous), runs the network on each level (``cv2.dnn``: one forward pass a level), keeps
the windows whose logit is above ``threshold``, maps them back to the image and thins them by
greedy non-maximum suppression (:mod:`.nms`). Every box left is returned, strongest first. The
file's last bias already holds the operating point chosen on car-free renders
(:mod:`.cnn_training`), so the logit 0 is where a window becomes a box.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from .hog_pyramid import PyramidParams, pyramid_levels
from .pyramid_detector import PyramidDetector

#: the family's network trained on the randomised renders (package data, built by ``assets/build_cnn.py``)
CNN_DETECTOR_FILE = "detectors/cnn_following_400x300.onnx"

__all__ = ["CNN_DETECTOR_FILE", "CNN_WINDOW", "STRIDE", "CNN_SHIFTS", "CNN_LAYERS", "CONTRAST_FLOOR", "CONTRAST_SIGMA", "CONTRAST_KERNEL", "gaussian_kernel",
           "network_input", "contrast_normalised", "contrast_input", "window_logits", "load_cnn", "onnx_weights", "cnn_windows",
           "CnnPyramidDetector"]

#: the window (W, H) px a logit scores: the HOG family's 32 x 24 (a car from behind, 1.33:1)
CNN_WINDOW = (32, 24)
#: px between the windows of one pass (three 2 x 2 poolings)
STRIDE = 8
#: the detector's passes a level per axis (:func:`cnn_windows`' ``shifts``: windows 4 px apart);
#: the operating point is set with the same passes (:mod:`.cnn_training`), since more windows
#: a frame give a car-free frame more chances of a box
CNN_SHIFTS = 2
#: the contrast normalisation's floor on the local spread, in the input's units (1 = 255 grey
#: levels): 0.1, 25 grey levels, three times the largest noise the training adds (8 levels), so
#: that a flat patch's sensor noise is not blown up into texture
CONTRAST_FLOOR = 0.1
#: the Gaussian of the contrast normalisation: sigma [px] and kernel size [px]
CONTRAST_SIGMA, CONTRAST_KERNEL = 3.0, 13
#: the layers, in order: ("contrast", sigma px, kernel px, floor) is the fixed normalisation;
#: (kind, in channels, out channels, kernel (h, w), padding) a convolution, each but the last
#: followed by a ReLU; "pool" is 2 x 2 max pooling
CNN_LAYERS = (("contrast", CONTRAST_SIGMA, CONTRAST_KERNEL, CONTRAST_FLOOR),
              ("conv", 1, 8, (3, 3), 1), ("pool",), ("conv", 8, 16, (3, 3), 1), ("pool",),
              ("conv", 16, 32, (3, 3), 1), ("pool",), ("conv", 32, 64, (3, 4), 0), ("conv", 64, 1, (1, 1), 0))


def gaussian_kernel(sigma: float, size: int) -> np.ndarray:
    """The (size, size) Gaussian of ``sigma`` px, summing to 1 (float32)."""
    ax = np.arange(size, dtype=np.float64) - size // 2
    g = np.exp(-ax ** 2 / (2.0 * sigma ** 2))
    g /= g.sum()
    return np.outer(g, g).astype(np.float32)


def contrast_normalised(x: np.ndarray, sigma: float = CONTRAST_SIGMA, size: int = CONTRAST_KERNEL,
                        floor: float = CONTRAST_FLOOR) -> np.ndarray:
    """The network's fixed first stage on ``x`` (H, W) float32 (:func:`network_input`'s
    units), by OpenCV: ``d = x - G * x``, ``d / sqrt(G * d^2 + floor^2)``, ``G`` the Gaussian of
    ``sigma`` px on a ``size`` px kernel, the edges reflected (``BORDER_REFLECT_101``, as the
    training's ``padding_mode="reflect"``). Done here rather than in the ONNX file: OpenCV's
    DNN module runs the 13 x 13 one-channel convolution several times slower than this."""
    import cv2
    g = gaussian_kernel(sigma, size)[size // 2]
    g = (g / g.sum()).astype(np.float32)
    x = np.asarray(x, np.float32)
    d = x - cv2.sepFilter2D(x, cv2.CV_32F, g, g, borderType=cv2.BORDER_REFLECT_101)
    return d / np.sqrt(cv2.sepFilter2D(d * d, cv2.CV_32F, g, g, borderType=cv2.BORDER_REFLECT_101) + floor * floor)


def network_input(gray: np.ndarray) -> np.ndarray:
    """A grey image (H, W) uint8 as the network's input blob (1, 1, H, W) float32 in [-0.5, 0.5]
    (the training's input; the ONNX file's input is :func:`contrast_normalised` of it)."""
    return (np.asarray(gray, np.float32) * (1.0 / 255.0) - 0.5)[None, None]


def load_cnn(path: str | Path):
    """The network of an ONNX file as a ``cv2.dnn.Net``; ValueError naming the file."""
    import cv2
    path = Path(path)
    if not path.is_file():
        raise ValueError(f"CNN model file {str(path)!r} does not exist")
    try:
        net = cv2.dnn.readNetFromONNX(str(path))
    except cv2.error as exc:
        raise ValueError(f"CNN model file {str(path)!r} is not an ONNX network OpenCV reads: "
                         f"{' '.join(str(exc).split())[:200]}") from None
    return net


def _varint(buf: bytes, i: int) -> tuple[int, int]:
    v = shift = 0
    while True:
        b = buf[i]
        i += 1
        v |= (b & 0x7F) << shift
        shift += 7
        if not b & 0x80:
            return v, i


def _fields(buf: bytes):
    """(field number, wire type, value) of a protobuf message: ints for varints, bytes for
    length-delimited fields (fixed 32/64-bit fields as bytes too)."""
    i = 0
    while i < len(buf):
        key, i = _varint(buf, i)
        num, wire = key >> 3, key & 7
        if wire == 0:
            v, i = _varint(buf, i)
        elif wire == 2:
            n, i = _varint(buf, i)
            v, i = buf[i:i + n], i + n
        elif wire in (1, 5):
            n = 8 if wire == 1 else 4
            v, i = buf[i:i + n], i + n
        else:
            raise ValueError(f"protobuf wire type {wire} not supported")
        yield num, wire, v


def onnx_weights(path: str | Path) -> dict[str, np.ndarray]:
    """The float32 tensors stored in an ONNX file (the graph's initializers: each layer's
    weights and biases) by name, read from the file's protobuf wire format (no ``onnx``
    package needed); ValueError naming a file that holds none."""
    data = Path(path).read_bytes()
    graph = b"".join(v for num, wire, v in _fields(data) if num == 7 and wire == 2)   # ModelProto.graph
    out: dict[str, np.ndarray] = {}
    for num, wire, tensor in _fields(graph):
        if num != 5 or wire != 2:                                                     # GraphProto.initializer
            continue
        dims, name, raw, dtype = [], "", b"", 1
        for f, w, v in _fields(tensor):
            if f == 1:                                                                # dims (packed or not)
                if w == 0:
                    dims.append(v)
                else:
                    j = 0
                    while j < len(v):
                        d, j = _varint(v, j)
                        dims.append(d)
            elif f == 2:
                dtype = v
            elif f == 8:
                name = v.decode()
            elif f == 9:
                raw = v
        if dtype != 1:                                                                # TensorProto.FLOAT
            raise ValueError(f"{path}: tensor {name!r} is not float32 (type {dtype})")
        out[name] = np.frombuffer(raw, "<f4").reshape(dims).copy()
    if not out:
        raise ValueError(f"{path}: no weights found (not an ONNX file with initializers)")
    return out


def contrast_input(gray: np.ndarray) -> np.ndarray:
    """What the ONNX file's network takes for a grey image (H, W) uint8: :func:`network_input`
    then :func:`contrast_normalised`, as a (1, 1, H, W) float32 blob."""
    return contrast_normalised(network_input(gray)[0, 0])[None, None]


def _score_map(net, level: np.ndarray) -> np.ndarray:
    net.setInput(contrast_input(level))
    return np.asarray(net.forward(), np.float32)[0, 0]


def window_logits(net, windows) -> np.ndarray:
    """The logit (n,) float64 of each window-sized grey sample (n, H, W) uint8, (H, W) the
    :data:`CNN_WINDOW`'s 24 x 32, each scored alone as in training (the contrast stage's edges
    reflected at the window's own edges), in one batched forward pass of ``net`` (a
    ``cv2.dnn.Net``); ValueError naming a wrong shape or dtype."""
    W, H = CNN_WINDOW
    windows = np.asarray(windows)
    if windows.ndim != 3 or windows.shape[1:] != (H, W):
        raise ValueError(f"windows must be (n, {H}, {W}), got shape {windows.shape}")
    if windows.dtype != np.uint8:
        raise ValueError(f"windows must be uint8, got {windows.dtype}")
    if len(windows) == 0:
        return np.zeros(0)
    net.setInput(np.concatenate([contrast_input(w) for w in windows]))
    return np.asarray(net.forward(), np.float64).reshape(len(windows))


def cnn_windows(net, gray: np.ndarray, params: PyramidParams, threshold: float | None = None,
                score_map=None, shifts: int = 1):
    """Every window of the pyramid whose logit is above ``threshold`` (default
    ``params.threshold``): (boxes (n, 4) float px in ``gray``'s pixels, logits (n,)).
    ``shifts``: passes a level per axis, each on the level shifted by ``STRIDE / shifts`` px
    more, so that the windows lie ``STRIDE / shifts`` px apart (1: one pass, 8 px; 2: four
    passes, 4 px). ``score_map(level) -> (h, w) logits`` runs the network on a level (default:
    ``net``, a ``cv2.dnn.Net``; the trainer passes its own)."""
    W, H = CNN_WINDOW
    if shifts < 1 or STRIDE % shifts:
        raise ValueError(f"shifts must divide the stride {STRIDE}, got {shifts}")
    step = STRIDE // shifts
    thr = params.threshold if threshold is None else float(threshold)
    run = score_map or (lambda level: _score_map(net, level))
    boxes, scores = [], []
    for level, sx, sy in pyramid_levels(gray, CNN_WINDOW, params):
        for oy in range(0, STRIDE, step):
            for ox in range(0, STRIDE, step):
                part = level[oy:, ox:]
                if part.shape[0] < H or part.shape[1] < W:
                    continue
                m = run(np.ascontiguousarray(part))
                ii, jj = np.nonzero(m > thr)
                if len(ii):
                    boxes.append(np.column_stack([(jj * STRIDE + ox) * sx, (ii * STRIDE + oy) * sy,
                                                  np.full(len(ii), W * sx), np.full(len(ii), H * sy)]))
                    scores.append(m[ii, jj].astype(float))
    if not boxes:
        return np.zeros((0, 4)), np.zeros(0)
    return np.concatenate(boxes), np.concatenate(scores)


class CnnPyramidDetector(PyramidDetector):
    """The convolutional family over an image pyramid, NMS: the ``DetectorBlock`` interface
    (``detect(rgb) -> boxes``, ``detect_scored``, ``locate``, ``reset``). ``model``: an ONNX
    file path or a ``cv2.dnn.Net``."""

    def __init__(self, model, params: PyramidParams = PyramidParams(), name: str = "cnn",
                 shifts: int = CNN_SHIFTS) -> None:
        self.net = load_cnn(model) if isinstance(model, (str, Path)) else model
        self.params, self.name, self.shifts = params, name, int(shifts)

    def windows(self, gray: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Every window of the pyramid above the threshold: (boxes (n, 4) px, logits)."""
        return cnn_windows(self.net, gray, self.params, shifts=self.shifts)
