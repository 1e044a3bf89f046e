"""OpenCV's cascade XML (the ``opencv_storage/cascade`` format of ``opencv_traincascade``).

Layout written and read here::

    <opencv_storage><cascade>
      <stageType>BOOST</stageType> <featureType>HAAR|LBP</featureType>
      <height>H</height> <width>W</width>
      <stageParams> boostType minHitRate maxFalseAlarm weightTrimRate maxDepth maxWeakCount
      <featureParams> maxCatCount (0 Haar, 256 LBP) featSize (1) [mode BASIC|CORE|ALL]
      <stageNum>N</stageNum>
      <stages> <_> maxWeakCount stageThreshold
                   <weakClassifiers> <_> <internalNodes> left right featureIdx threshold|subset[8]
                                         <leafValues> leaf0 leaf1 ... </_> ... </_> ...
      <features> Haar: <_> <rects> <_> x y w h weight </_>... </rects> <tilted>0|1</tilted> </_>
                 LBP:  <_> <rect> x y w h </rect> </_>
    </cascade></opencv_storage>

``cv2.CascadeClassifier`` reads every number as a double and casts to float32; we write
float32 values with ``%.9g`` (enough digits to give back the same float32), so the model
run by cv2 is bit for bit the one we trained. The old ``opencv-haar-classifier`` format
(``<trees>``, ``<left_val>``) is rejected with a clear error.
"""
from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np

from ..common.io import atomic_write_text
from .haar import HaarFeatures
from .lbp import LBPFeatures
from .model import Cascade, Stage, WeakTree

__all__ = ["cascade_to_xml", "cascade_from_xml", "save_cascade", "load_cascade"]


def _f(v: float) -> str:
    """A float32 as OpenCV-readable text that parses back to the same float32."""
    s = "%.9g" % float(np.float32(v))
    if not any(c in s for c in ".eEn"):
        s += "."
    return s


def cascade_to_xml(c: Cascade) -> str:
    """The cascade as OpenCV XML text (deterministic: same cascade, same bytes)."""
    W, H = c.window
    sp = {"boostType": "GAB", "minHitRate": 0.995, "maxFalseAlarm": 0.5, "weightTrimRate": 0.95,
          "maxDepth": 1, "maxWeakCount": max(c.n_weak or [1])}
    sp.update(c.stage_params)
    fp = {"maxCatCount": 256 if c.feature_type == "LBP" else 0, "featSize": 1}
    if c.feature_type == "HAAR":
        fp["mode"] = "BASIC"
    fp.update(c.feature_params)
    out = ['<?xml version="1.0"?>', "<opencv_storage>", "<cascade>",
           "  <stageType>BOOST</stageType>", f"  <featureType>{c.feature_type}</featureType>",
           f"  <height>{H}</height>", f"  <width>{W}</width>", "  <stageParams>"]
    for k, v in sp.items():  # training settings: doubles, written as such
        out.append(f"    <{k}>{repr(float(v)) if isinstance(v, float) else v}</{k}>")
    out.append("  </stageParams>")
    out.append("  <featureParams>")
    for k, v in fp.items():
        out.append(f"    <{k}>{repr(float(v)) if isinstance(v, float) else v}</{k}>")
    out.append("  </featureParams>")
    out.append(f"  <stageNum>{len(c.stages)}</stageNum>")
    out.append("  <stages>")
    for si, st in enumerate(c.stages):
        out += [f"    <!-- stage {si} -->", "    <_>", f"      <maxWeakCount>{len(st.trees)}</maxWeakCount>",
                f"      <stageThreshold>{_f(st.threshold)}</stageThreshold>", "      <weakClassifiers>"]
        for t in st.trees:
            nodes = []
            for k in range(len(t.feature)):
                nodes += [str(int(t.left[k])), str(int(t.right[k])), str(int(t.feature[k]))]
                if c.feature_type == "LBP":
                    nodes += [str(int(v)) for v in t.subsets[k]]
                else:
                    nodes.append(_f(t.threshold[k]))
            out += ["        <_>", f"          <internalNodes>{' '.join(nodes)}</internalNodes>",
                    f"          <leafValues>{' '.join(_f(v) for v in t.leaves)}</leafValues></_>"]
        out += ["      </weakClassifiers></_>"]
    out.append("  </stages>")
    out.append("  <features>")
    if c.feature_type == "HAAR":
        f = c.features
        for i in range(len(f)):
            out.append("    <_>")
            out.append("      <rects>")
            for r in range(3):
                if f.weights[i, r] != 0:
                    x, y, w, h = (int(v) for v in f.rects[i, r])
                    out.append(f"        <_>{x} {y} {w} {h} {_f(f.weights[i, r])}</_>")
            out.append("      </rects>")
            out.append(f"      <tilted>{int(bool(f.tilted[i]))}</tilted></_>")
    else:
        for x, y, w, h in c.features.rects:
            out.append(f"    <_><rect>{int(x)} {int(y)} {int(w)} {int(h)}</rect></_>")
    out += ["  </features>", "</cascade>", "</opencv_storage>", ""]
    return "\n".join(out)


def save_cascade(c: Cascade, path: str | Path) -> Path:
    """Write the XML atomically (readers never see a partial file)."""
    path = Path(path)
    atomic_write_text(path, cascade_to_xml(c))
    return path


def _nums(el, what: str) -> list[str]:
    if el is None or el.text is None:
        raise ValueError(f"cascade XML: missing {what}")
    return el.text.split()


def _int(el, what: str) -> int:
    v = _nums(el, what)
    try:
        return int(v[0])
    except (ValueError, IndexError):
        raise ValueError(f"cascade XML: {what} must be an integer, got {el.text!r}") from None


def _scalar(text: str):
    for cast in (int, float):
        try:
            return cast(text)
        except ValueError:
            pass
    return text


def cascade_from_xml(text: str, source: str = "<string>") -> Cascade:
    """Parse OpenCV cascade XML (new format, Haar or LBP); ValueError on anything else."""
    try:
        root = ET.fromstring(text)
    except ET.ParseError as exc:
        raise ValueError(f"{source}: not well-formed XML ({exc})") from None
    if root.tag != "opencv_storage" or len(root) == 0:
        raise ValueError(f"{source}: not an OpenCV storage file (root <{root.tag}>)")
    node = root[0]
    if node.get("type_id") == "opencv-haar-classifier" or node.find("stageType") is None:
        raise ValueError(f"{source}: not a new-format OpenCV cascade (old 'opencv-haar-classifier' "
                         "files and other OpenCV storages are not supported)")
    if (node.findtext("stageType") or "").strip() != "BOOST":
        raise ValueError(f"{source}: stageType {node.findtext('stageType')!r} not supported (only BOOST)")
    ftype = (node.findtext("featureType") or "").strip()
    if ftype not in ("HAAR", "LBP"):
        raise ValueError(f"{source}: featureType {ftype!r} not supported; allowed HAAR, LBP")
    W, H = _int(node.find("width"), "width"), _int(node.find("height"), "height")
    if W < 3 or H < 3:
        raise ValueError(f"{source}: window {W}x{H} too small")
    fp_el, sp_el = node.find("featureParams"), node.find("stageParams")
    fparams = {e.tag: _scalar((e.text or "").strip()) for e in (fp_el if fp_el is not None else [])}
    sparams = {e.tag: _scalar((e.text or "").strip()) for e in (sp_el if sp_el is not None else [])}
    ncat = int(fparams.get("maxCatCount", 0))
    if (ftype == "LBP") != (ncat > 0):
        raise ValueError(f"{source}: featureType {ftype} with maxCatCount {ncat} is inconsistent")
    subset_size = (ncat + 31) // 32
    node_step = 3 + (subset_size if ncat > 0 else 1)
    stages_el = node.find("stages")
    if stages_el is None or len(stages_el) == 0:
        raise ValueError(f"{source}: no stages")
    stages = []
    try:
        for si, st in enumerate(stages_el):
            thr = float(_nums(st.find("stageThreshold"), f"stage {si} stageThreshold")[0])
            wc = st.find("weakClassifiers")
            if wc is None or len(wc) == 0:
                raise ValueError(f"{source}: stage {si} has no weak classifiers")
            trees = []
            for wi, w in enumerate(wc):
                nodes = _nums(w.find("internalNodes"), f"stage {si} weak {wi} internalNodes")
                leaves = np.array([float(v) for v in _nums(w.find("leafValues"), "leafValues")], np.float32)
                if len(nodes) % node_step:
                    raise ValueError(f"{source}: stage {si} weak {wi}: {len(nodes)} internalNodes values, "
                                     f"not a multiple of {node_step}")
                k = len(nodes) // node_step
                arr = [nodes[j * node_step:(j + 1) * node_step] for j in range(k)]
                left = np.array([int(a[0]) for a in arr], np.int64)
                right = np.array([int(a[1]) for a in arr], np.int64)
                feat = np.array([int(a[2]) for a in arr], np.int64)
                if ncat > 0:
                    subsets = np.array([[int(v) for v in a[3:]] for a in arr], np.int64).astype(np.int32)
                    thr_n = np.zeros(k, np.float32)
                else:
                    subsets, thr_n = None, np.array([float(a[3]) for a in arr], np.float32)
                children = np.concatenate([left, right])
                if np.any(children >= k) or np.any(-children >= len(leaves)):
                    raise ValueError(f"{source}: stage {si} weak {wi}: child index out of range")
                trees.append(WeakTree(feat, thr_n, left, right, leaves, subsets))
            stages.append(Stage(float(np.float32(thr)), trees))
    except (TypeError, IndexError) as exc:
        raise ValueError(f"{source}: malformed stage data ({exc})") from None
    except ValueError as exc:
        if str(exc).startswith(source):
            raise
        raise ValueError(f"{source}: malformed number in stages ({exc})") from None
    feats_el = node.find("features")
    if feats_el is None or len(feats_el) == 0:
        raise ValueError(f"{source}: no features")
    try:
        if ftype == "HAAR":
            n = len(feats_el)
            rects = np.zeros((n, 3, 4), np.int32)
            weights = np.zeros((n, 3), np.float32)
            tilted = np.zeros(n, bool)
            for i, fe in enumerate(feats_el):
                rs = fe.find("rects")
                if rs is None or not 1 <= len(rs) <= 3:
                    raise ValueError(f"{source}: feature {i} needs 1 to 3 rects")
                for r, re_ in enumerate(rs):
                    v = (re_.text or "").split()
                    if len(v) != 5:
                        raise ValueError(f"{source}: feature {i} rect {r} needs 'x y w h weight'")
                    rects[i, r] = [int(float(t)) for t in v[:4]]
                    weights[i, r] = float(v[4])
                tilted[i] = int(fe.findtext("tilted") or 0) != 0
            features = HaarFeatures(rects, weights, tilted)
        else:
            features = LBPFeatures(np.array([[int(v) for v in _nums(fe.find("rect"), f"feature {i} rect")[:4]]
                                             for i, fe in enumerate(feats_el)], np.int32).reshape(-1, 4))
    except ValueError as exc:
        if str(exc).startswith(source):
            raise
        raise ValueError(f"{source}: malformed feature ({exc})") from None
    bad = np.flatnonzero(~features.fits((W, H)))
    if len(bad):
        raise ValueError(f"{source}: feature {int(bad[0])} does not fit the {W}x{H} window")
    used = np.concatenate([t.feature for s in stages for t in s.trees])
    if used.min() < 0 or used.max() >= len(features):
        raise ValueError(f"{source}: a weak classifier uses feature {int(used.max())} of {len(features)}")
    return Cascade(ftype, (W, H), features, stages, sparams, fparams)


def load_cascade(path: str | Path) -> Cascade:
    """Read a cascade XML file (ours or OpenCV's new-format shipped cascades)."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8", errors="strict")
    except (OSError, UnicodeDecodeError) as exc:
        raise ValueError(f"{path}: cannot read cascade ({exc})") from None
    return cascade_from_xml(text, str(path))
