"""Readers of real material: each yields :class:`Sample` s (an RGB frame and its cars).

Three forms, the common ones of real data:

- **crops** (:func:`read_crops`): a folder of images, each one car (a positive) or none (a
  negative). A crop is scaled so that it is :data:`CROP_CAR_WIDTH_PX` (96 px) wide - the
  width of a car about 15 m ahead in the book's 400 x 300 camera - and pasted in the middle
  of a :data:`FRAME_SIZE` frame; the rest of the frame is the crop's edge pixels carried
  outwards and blurred, the crop blended in at its edges (:func:`place_crop`: a hard paste on a flat
  colour would add the crop's square outline, an edge a detector takes for a car). The truth box of a positive is the whole pasted crop (the crops hold the car
  edge to edge); a negative has none.
- **images with boxes** (:func:`read_labelled_images`): photographs with YOLO ``.txt``
  (``class cx cy w h``, fractions of the image) or Pascal VOC ``.xml`` labels, one label
  file per image (an empty ``.txt`` is an image without cars; a VOC object marked
  ``difficult`` is ignored, as VOC scores it).
- **a fixed-camera clip** (:mod:`.clip_truth`): the moving cars found by a background model.

Every reader raises ValueError with one line naming the bad file (missing folder,
unreadable image, label file that does not parse).
"""
from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path
from typing import Iterator, Optional

import numpy as np

from ...common.io import read_image

__all__ = ["Sample", "CROP_CAR_WIDTH_PX", "FRAME_SIZE", "IMAGE_SUFFIXES", "place_crop", "read_crops",
           "FILLS", "scale_samples", "image_files", "read_yolo", "read_voc", "read_labelled_images", "check_folder"]

Box = tuple[int, int, int, int]

#: a crop's width once pasted: a 1.8 m wide car 15 m ahead in the book's camera (px)
CROP_CAR_WIDTH_PX = 96
#: (width, height) of the frame a crop is pasted into: the book's camera (px)
FRAME_SIZE = (400, 300)
#: the image files the readers take (lower case)
IMAGE_SUFFIXES = (".png", ".jpg", ".jpeg", ".bmp", ".pgm", ".ppm", ".tif", ".tiff")


@dataclass
class Sample:
    """One frame of real material: ``rgb`` (H, W, 3) uint8; ``cars``: truth boxes
    (x, y, w, h px) that count; ``ignore``: boxes of cars that neither count as found or
    missed nor make a box on them a false one (too small, cut by the frame edge, outside
    the region scored); ``name``: where it came from (file, or file#frame); ``region``: the
    polygon (x, y) px where the truth holds (a clip's ``--roi``: outside it nobody said where
    the cars are), None for the whole frame."""

    rgb: np.ndarray
    cars: list[Box]
    name: str
    ignore: list[Box] = field(default_factory=list)
    frame_index: Optional[int] = None
    region: Optional[tuple] = None


def check_folder(path: str | Path, what: str) -> Path:
    """``path`` as a Path when it is a folder, else ValueError naming it."""
    p = Path(path)
    if not p.is_dir():
        raise ValueError(f"{what} folder {str(p)!r} does not exist" if not p.exists()
                         else f"{what} {str(p)!r} is not a folder")
    return p


def image_files(folder: str | Path, what: str = "image") -> list[Path]:
    """The image files of ``folder`` (not its sub-folders), sorted by name; ValueError when
    the folder is missing or holds none."""
    p = check_folder(folder, what)
    files = sorted(f for f in p.iterdir() if f.is_file() and f.suffix.lower() in IMAGE_SUFFIXES)
    if not files:
        raise ValueError(f"{what} folder {str(p)!r} holds no image ({', '.join(IMAGE_SUFFIXES)})")
    return files


#: how the rest of a crop's frame is filled (:func:`place_crop`)
FILLS = ("blur", "flat", "reflect")


def place_crop(crop: np.ndarray, car_width_px: int = CROP_CAR_WIDTH_PX,
               frame_size: tuple[int, int] = FRAME_SIZE, fill: str = "blur",
               feather_px: int = 6) -> tuple[np.ndarray, Box]:
    """Paste ``crop`` (RGB) scaled to ``car_width_px`` wide (aspect kept; area resampling
    when shrinking, bilinear when enlarging) in the middle of a ``frame_size`` (W, H) frame.

    fill: what surrounds it. ``"blur"`` (the default): the crop's edge pixels carried out to
    the frame's edges (``BORDER_REPLICATE``) and blurred (Gaussian, sigma 16 px), the sharp
    crop blended in over a ``feather_px`` ramp at its edges - the frame holds the colours
    around the car and no edge or shape the crop did not have. ``"flat"``: the mean colour of the crop's border pixels, pasted
    hard (the crop's square outline is then an edge a detector may take for a car).
    ``"reflect"``: the crop mirrored at its edges (OpenCV ``BORDER_REFLECT_101``; mirrored
    copies of a car surround it). Returns (frame, box of the pasted crop)."""
    import cv2
    if fill not in FILLS:
        raise ValueError(f"fill {fill!r} not allowed; allowed: {', '.join(FILLS)}")
    h0, w0 = crop.shape[:2]
    W, H = frame_size
    w = int(car_width_px)
    h = max(1, int(round(h0 * w / w0)))
    if w > W or h > H:
        raise ValueError(f"a crop of {w0} x {h0} px scaled to {w} px wide does not fit a {W} x {H} frame")
    scaled = cv2.resize(crop, (w, h), interpolation=cv2.INTER_AREA if w < w0 else cv2.INTER_LINEAR)
    x, y = (W - w) // 2, (H - h) // 2
    if fill == "reflect":
        frame = cv2.copyMakeBorder(scaled, y, H - h - y, x, W - w - x, cv2.BORDER_REFLECT_101)
        return frame, (x, y, w, h)
    frame = np.empty((H, W, 3), np.uint8)
    if fill == "flat":
        border = np.concatenate([crop[0], crop[-1], crop[:, 0], crop[:, -1]]).astype(float)
        frame[:] = np.rint(border.mean(axis=0)).astype(np.uint8)
        frame[y:y + h, x:x + w] = scaled
        return frame, (x, y, w, h)
    back = cv2.GaussianBlur(cv2.copyMakeBorder(scaled, y, H - h - y, x, W - w - x, cv2.BORDER_REPLICATE),
                            (0, 0), 16)
    ramp_x = np.clip((np.minimum(np.arange(w), w - 1 - np.arange(w)) + 0.5) / max(feather_px, 1), 0, 1)
    ramp_y = np.clip((np.minimum(np.arange(h), h - 1 - np.arange(h)) + 0.5) / max(feather_px, 1), 0, 1)
    alpha = (ramp_y[:, None] * ramp_x[None, :])[..., None]
    frame[:] = back
    inner = alpha * scaled + (1 - alpha) * back[y:y + h, x:x + w]
    frame[y:y + h, x:x + w] = np.rint(inner).astype(np.uint8)
    return frame, (x, y, w, h)


def read_crops(folder: str | Path, has_car: bool, car_width_px: int = CROP_CAR_WIDTH_PX,
               limit: Optional[int] = None, fill: str = "blur") -> Iterator[Sample]:
    """The crops of ``folder`` as frames (:func:`place_crop`); ``has_car``: positives (the
    pasted crop is the truth box) or negatives (no car). ``limit``: the first so many."""
    files = image_files(folder, "positives" if has_car else "negatives")
    for f in files[:limit]:
        frame, box = place_crop(read_image(f), car_width_px, fill=fill)
        yield Sample(frame, [box] if has_car else [], str(f))


def _scale_box(b: Box, f: float) -> Box:
    x0, y0 = int(round(b[0] * f)), int(round(b[1] * f))
    return (x0, y0, int(round((b[0] + b[2]) * f)) - x0, int(round((b[1] + b[3]) * f)) - y0)


def scale_samples(samples: Iterator[Sample], width_px: Optional[int]) -> Iterator[Sample]:
    """The samples resized to ``width_px`` wide (aspect kept, area resampling when
    shrinking), their boxes with them; None: as they are. The book's detectors are built
    for its 400 x 300 camera: a 1280 px photo scaled to 400 px shows its cars at the size
    the drone's camera would."""
    import cv2
    for s in samples:
        if width_px is None or s.rgb.shape[1] == width_px:
            yield s
            continue
        H, W = s.rgb.shape[:2]
        f = width_px / W
        size = (int(width_px), max(1, int(round(H * f))))
        rgb = cv2.resize(s.rgb, size, interpolation=cv2.INTER_AREA if f < 1 else cv2.INTER_LINEAR)
        region = None if s.region is None else tuple((int(round(x * f)), int(round(y * f))) for x, y in s.region)
        yield Sample(rgb, [_scale_box(b, f) for b in s.cars], s.name, [_scale_box(b, f) for b in s.ignore],
                     s.frame_index, region)


def _label_error(path: Path, why: str) -> ValueError:
    return ValueError(f"label file {str(path)!r} does not parse: {why}")


def read_yolo(path: str | Path, image_size: tuple[int, int], classes: Optional[set] = None) -> list[Box]:
    """The boxes (x, y, w, h px) of a YOLO label file (``class cx cy w h`` per line, the
    centre and size as fractions of the image's (W, H)); ``classes``: the class ids kept
    (None: all)."""
    path = Path(path)
    W, H = image_size
    try:
        text = path.read_text()
    except (OSError, UnicodeDecodeError) as exc:
        raise _label_error(path, str(exc)) from None
    out = []
    for i, line in enumerate(text.splitlines(), 1):
        if not line.strip():
            continue
        parts = line.split()
        try:
            cls, cx, cy, w, h = int(parts[0]), *(float(v) for v in parts[1:5])
        except (ValueError, IndexError):
            raise _label_error(path, f"line {i} is not 'class cx cy w h'") from None
        if len(parts) != 5 or not all(0.0 <= v <= 1.0 for v in (cx, cy, w, h)):
            raise _label_error(path, f"line {i} is not 'class cx cy w h' with fractions in [0, 1]")
        if classes is not None and str(cls) not in classes:
            continue
        x0, y0 = int(round((cx - w / 2) * W)), int(round((cy - h / 2) * H))
        x1, y1 = int(round((cx + w / 2) * W)), int(round((cy + h / 2) * H))
        out.append((x0, y0, x1 - x0, y1 - y0))
    return out


def read_voc(path: str | Path, classes: Optional[set] = None, difficult: bool = False) -> list[Box]:
    """The boxes (x, y, w, h px) of a Pascal VOC annotation (``object/bndbox`` xmin, ymin,
    xmax, ymax); ``classes``: the object names kept (None: all). ``difficult``: the objects
    marked ``<difficult>1</difficult>`` instead of the others (VOC's rule: a difficult
    object is neither a hit nor a miss, and a box on it is not a false one)."""
    path = Path(path)
    try:
        root = ET.parse(path).getroot()
    except (ET.ParseError, OSError) as exc:
        raise _label_error(path, str(exc)) from None
    out = []
    for obj in root.iter("object"):
        name = (obj.findtext("name") or "").strip()
        bb = obj.find("bndbox")
        try:
            x0, y0, x1, y1 = (int(round(float(bb.findtext(k)))) for k in ("xmin", "ymin", "xmax", "ymax"))
        except (TypeError, ValueError, AttributeError):
            raise _label_error(path, f"object {name!r} has no numeric bndbox xmin/ymin/xmax/ymax") from None
        if x1 <= x0 or y1 <= y0:
            raise _label_error(path, f"object {name!r} has an empty bndbox")
        is_difficult = (obj.findtext("difficult") or "0").strip() == "1"
        if (classes is None or name in classes) and is_difficult == difficult:
            out.append((x0, y0, x1 - x0, y1 - y0))
    return out


def _label_file(image: Path, labels: Path, fmt: str) -> Path:
    return labels / (image.stem + (".txt" if fmt == "yolo" else ".xml"))


def read_labelled_images(images: str | Path, labels: str | Path | None = None, fmt: str = "auto",
                         classes: Optional[set] = None, limit: Optional[int] = None) -> Iterator[Sample]:
    """The images of ``images`` with the boxes of their label files in ``labels`` (default:
    the images' folder): ``fmt`` "yolo", "voc" or "auto" (whichever the first image has).
    Every image needs its label file (ValueError naming the missing one)."""
    files = image_files(images, "images")
    lab = check_folder(labels if labels is not None else images, "labels")
    if fmt not in ("auto", "yolo", "voc"):
        raise ValueError(f"label format {fmt!r} not allowed; allowed: auto, yolo, voc")
    if fmt == "auto":
        first = files[0]
        found = [f for f in ("yolo", "voc") if _label_file(first, lab, f).is_file()]
        if not found:
            raise ValueError(f"label file {str(_label_file(first, lab, 'yolo'))!r} (or .xml) is missing "
                             f"for image {str(first)!r}")
        fmt = found[0]
    for f in files[:limit]:
        lf = _label_file(f, lab, fmt)
        if not lf.is_file():
            raise ValueError(f"label file {str(lf)!r} is missing for image {str(f)!r}")
        rgb = read_image(f)
        H, W = rgb.shape[:2]
        if fmt == "yolo":
            yield Sample(rgb, read_yolo(lf, (W, H), classes), str(f))
        else:
            yield Sample(rgb, read_voc(lf, classes), str(f), read_voc(lf, classes, difficult=True))
