"""A flight's record: what the loop saw in each vision frame, and the log built from it.

:class:`FrameRecord` is one frame of the loop (:func:`matfly_core.loop.sim.fly`): the image, the
vision's observation, the true boxes, the drone's state, the reference. The loop hands it to
every sink it was given (``fly(..., sinks=[...])``: the onboard video, a recording) and to
:class:`LogBuilder`, which turns the frames into a :class:`LoopLog` - the arrays of
``log.npz``, each one's type and unit written once, on its field.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field, fields
from typing import Any, Iterator, Optional, Sequence

import numpy as np

from ..blocks import Observation, ReferenceOutput
from ..common.boxes import iou

__all__ = ["BLOCK_NAMES", "FrameRecord", "LoopLog", "LogBuilder"]

#: the timed parts of a frame, seconds ("truth": the ground-truth bookkeeping of the log -
#: every car's true box and the followed car's visible share - not part of the loop)
BLOCK_NAMES = ("scene", "render", "detect", "track", "reference", "control", "dynamics", "truth")


@dataclass
class FrameRecord:
    """One vision frame of a flight, as the loop saw it (sinks get one per frame).

    k: frame index; t: time [s]; frame: the renderer's frame (``frame.rgb`` the onboard
    image, (H, W, 3) uint8); observation: the vision's :class:`~matfly_core.blocks.Observation`;
    truth_boxes: every car's true box (x, y, w, h) px or None, in ``car_names`` order;
    truth: the followed car's; visible_fraction: its share in view (0..1); state: the
    drone's 12 floats when the frame was taken; reference: the reference generator's
    :class:`~matfly_core.blocks.ReferenceOutput`; car_poses: world-from-car (4, 4) poses [m];
    camera: the onboard :class:`~matfly_core.rendering.camera.Camera` as placed for the frame (``K``
    [px], ``pose`` world-from-camera, OpenCV axes [m]); rotor_command: the 4 rotor speeds
    [rad/s] the controller last commanded (held until the frame), None before the first."""

    k: int
    t: float
    frame: Any
    observation: Observation
    truth_boxes: list
    truth: Optional[tuple]
    visible_fraction: float
    state: list
    reference: ReferenceOutput
    car_poses: list
    camera: Any
    rotor_command: Optional[tuple]


def _column(dtype: type, doc: str) -> Any:
    return field(default=None, metadata={"dtype": dtype, "doc": doc})


@dataclass
class LoopLog:
    """The closed loop's time series (``log.npz``): one row per vision frame (20 Hz), the
    ``*_fine`` ones per controller update (200 Hz). Read as a mapping too
    (``log["t"]``, ``**log``), as the files are."""

    t: np.ndarray = _column(float, "frame time [s]")
    drone_state: np.ndarray = _column(float, "(N, 12) the drone's state when the frame was taken")
    car_position: np.ndarray = _column(float, "(N, 3) the followed car's position [m]")
    car_yaw: np.ndarray = _column(float, "(N,) its yaw [rad]")
    cars_position: np.ndarray = _column(float, "(N, cars, 3) every car's position [m]")
    reference: np.ndarray = _column(float, "(N, 6) x, y, z [m], yaw [rad], vx, vy [m/s]")
    box_estimate: np.ndarray = _column(float, "(N, 4) the vision's box px (NaN: none)")
    box_truth: np.ndarray = _column(float, "(N, 4) the followed car's true box px (NaN: not in view)")
    boxes_truth: np.ndarray = _column(float, "(N, cars, 4) every car's true box px")
    detection: np.ndarray = _column(float, "(N, 4) the fused detector box px on detector frames")
    iou: np.ndarray = _column(float, "(N,) IoU of the estimate with the true box (NaN: no truth)")
    source: np.ndarray = _column(str, "(N,) truth | detector | tracker | none")
    reason: np.ndarray = _column(str, "(N,) the vision's one line")
    flags: np.ndarray = _column(str, "(N,) the selector's criteria that fired, comma-separated")
    e_u: np.ndarray = _column(float, "(N,) distance vector in the image, u [px]")
    e_v: np.ndarray = _column(float, "(N,) distance vector in the image, v [px]")
    range_m: np.ndarray = _column(float, "(N,) estimated slant range [m]")
    target_estimate: np.ndarray = _column(float, "(N, 3) the reference generator's target [m]")
    lost: np.ndarray = _column(bool, "(N,) no box this frame")
    timings: np.ndarray = _column(float, "(N, blocks) seconds per block, columns timing_names")
    visible_fraction: np.ndarray = _column(float, "(N,) share of the followed car in view")
    attitude_ref: np.ndarray = _column(float, "(N, 2) phi_ref, theta_ref of the last update [rad]")
    saturated: np.ndarray = _column(bool, "(N,) a rotor clipped in the frame's updates")
    car_names: np.ndarray = _column(str, "(cars,) the cars, in the order of the columns above")
    timing_names: np.ndarray = _column(str, "(blocks,) the columns of timings")
    t_fine: np.ndarray = _column(float, "(M,) controller update times [s]")
    drone_state_fine: np.ndarray = _column(float, "(M, 12) the state each update saw")

    # a mapping of name -> array, as log.npz reads
    def keys(self) -> list[str]:
        return [f.name for f in fields(self)]

    def __getitem__(self, name: str) -> np.ndarray:
        if name not in self.keys():
            raise KeyError(name)
        return getattr(self, name)

    def __iter__(self) -> Iterator[str]:
        return iter(self.keys())

    def __len__(self) -> int:
        return len(fields(self))

    def __contains__(self, name: object) -> bool:
        return name in self.keys()

    def items(self) -> list[tuple[str, np.ndarray]]:
        return [(k, getattr(self, k)) for k in self.keys()]

    def timing(self, block: str) -> np.ndarray:
        """(N,) the seconds ``block`` (one of ``timing_names``) took in each frame."""
        names = [str(n) for n in self.timing_names]
        if block not in names:
            raise KeyError(f"no timing {block!r}; the log has {', '.join(names)}")
        return self.timings[:, names.index(block)]


_NAN4 = (math.nan,) * 4
_PER_FRAME = [f.name for f in fields(LoopLog)
              if f.name not in ("car_names", "timing_names", "t_fine", "drone_state_fine")]


def _box(b: Optional[Sequence[float]]) -> tuple:
    return _NAN4 if b is None else tuple(float(v) for v in b)


class LogBuilder:
    """Collects a flight's rows: :meth:`add_frame` per frame (a sink), :meth:`add_control`
    once its controller updates ran, :meth:`add_end` for the row where an unstable
    flight ended, :meth:`build` for the :class:`LoopLog`."""

    def __init__(self, car_names: Sequence[str], followed: str) -> None:
        self.car_names, self.i_followed = list(car_names), list(car_names).index(followed)
        self.rows: dict[str, list] = {k: [] for k in _PER_FRAME}
        self.t_fine: list = []
        self.s_fine: list = []

    def add_frame(self, r: FrameRecord) -> None:
        obs, rout, ref, L = r.observation, r.reference, r.reference.reference, self.rows
        Pf = r.car_poses[self.i_followed]
        L["t"].append(r.t)
        L["drone_state"].append(list(r.state))
        L["car_position"].append(Pf[:3, 3].copy())
        L["car_yaw"].append(math.atan2(Pf[1, 0], Pf[0, 0]))
        L["cars_position"].append([P[:3, 3].copy() for P in r.car_poses])
        L["reference"].append((ref.x, ref.y, ref.z, ref.yaw, ref.vx, ref.vy))
        L["box_estimate"].append(_box(obs.box))
        L["box_truth"].append(_box(r.truth))
        L["boxes_truth"].append([_box(b) for b in r.truth_boxes])
        L["detection"].append(_box(obs.detection))
        L["iou"].append(iou(obs.box, r.truth) if (obs.box is not None and r.truth is not None) else
                        (math.nan if r.truth is None else 0.0))
        L["source"].append(obs.source)
        L["reason"].append(obs.reason)
        L["flags"].append(",".join(sorted(obs.flags)))
        L["e_u"].append(rout.e_u)
        L["e_v"].append(rout.e_v)
        L["range_m"].append(rout.range_m)
        L["target_estimate"].append(rout.target)
        L["lost"].append(rout.lost)
        L["visible_fraction"].append(r.visible_fraction)

    def add_control(self, timings: dict, samples: Sequence[Any]) -> None:
        """The frame's block ``timings`` (name -> s) and its controller updates
        (:class:`~matfly_core.vehicle.stepping.ControlSample` s; none in the last frame)."""
        L = self.rows
        L["timings"].append([timings[name] for name in BLOCK_NAMES])
        outs = [s.output for s in samples]
        if samples:
            last = outs[-1]
            L["attitude_ref"].append((last.phi_ref, last.theta_ref) if last is not None else (0.0, 0.0))
            L["saturated"].append(any(o is not None and bool(o.saturated) for o in outs))
        else:
            L["attitude_ref"].append(L["attitude_ref"][-1] if L["attitude_ref"] else (0.0, 0.0))
            L["saturated"].append(False)
        for s in samples:
            self.t_fine.append(s.t)
            self.s_fine.append(s.state)

    def add_end(self, t: float, state: list) -> None:
        """One last row at ``t`` [s] with the final ``state``, so the log ends where the
        flight did (the other columns repeat the last frame)."""
        self.rows["t"].append(t)
        self.rows["drone_state"].append(list(state))
        for key, col in self.rows.items():
            if key not in ("t", "drone_state"):
                col.append(col[-1])

    def build(self) -> LoopLog:
        kinds = {f.name: f.metadata["dtype"] for f in fields(LoopLog)}
        cols = {k: np.asarray(v, dtype=kinds[k]) for k, v in self.rows.items()}
        return LoopLog(**cols, car_names=np.asarray(self.car_names, dtype=str),
                         timing_names=np.asarray(BLOCK_NAMES, dtype=str),
                         t_fine=np.asarray(self.t_fine, float),
                         drone_state_fine=np.asarray(self.s_fine, float).reshape(-1, 12))
