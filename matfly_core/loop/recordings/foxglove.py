"""The Foxglove layout written beside a flight's bag (``foxglove_layout.json``; in Foxglove:
Layouts -> Import from file): the onboard image with its boxes (the ImageMarker topic on
the CompressedImage, the CameraInfo as calibration), the 3D view following ``base_link``
(TF frames, the cars' poses, the camera frustum), and three plots (stand-off as the drone's
and the car's x, the image errors, the rotor speeds)."""
from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from ...common.io import atomic_write_text

__all__ = ["layout", "write_layout"]


def _plot(title: str, paths: list[str]) -> dict:
    return {"title": title, "paths": [{"value": p, "enabled": True, "timestampMethod": "headerStamp"} for p in paths],
            "showXAxisLabels": True, "showYAxisLabels": True, "showLegend": True, "legendDisplay": "floating",
            "isSynced": True, "xAxisVal": "timestamp"}


def layout(info: Any) -> dict:
    """The layout (a dict in Foxglove's layout JSON) for a flight of ``info``
    (:class:`~matfly_core.loop.recordings.stream.FlightInfo`)."""
    cars = [f"/cars/{n}/pose" for n in info.car_names]
    image = {"imageMode": {"imageTopic": "/camera/image/compressed", "calibrationTopic": "/camera/camera_info",
                           "annotations": {"/camera/image_markers": {"visible": True}}},
             "topics": {}, "transforms": {}, "layers": {}, "scene": {}}
    view3d = {"followMode": "follow-pose", "followTf": "base_link",
              "cameraState": {"distance": 30, "perspective": True, "phi": 60, "thetaOffset": -90,
                              "target": [0, 0, 0], "targetOffset": [0, 0, 0], "targetOrientation": [0, 0, 0, 1],
                              "fovy": 45, "near": 0.5, "far": 5000},
              "topics": {"/camera/camera_info": {"visible": True}, "/control/reference": {"visible": True},
                         **{t: {"visible": True} for t in cars}},
              "transforms": {}, "layers": {"grid": {"visible": True, "layerId": "foxglove.Grid", "frameId": "map"}},
              "scene": {}, "imageMode": {}}
    followed = f"/cars/{info.followed_car}/pose"
    return {
        "configById": {
            "Image!matfly": image,
            "3D!matfly": view3d,
            "Plot!position": _plot("drone x, car x, reference x (m)", [
                "/drone/odometry.pose.pose.position.x", f"{followed}.pose.position.x",
                "/control/reference.pose.position.x"]),
            "Plot!errors": _plot("image error (px)", ["/vision/distance_vector.vector.x",
                                                      "/vision/distance_vector.vector.y"]),
            "Plot!rotors": _plot("rotor speeds (rad/s)", [f"/drone/rotor_speeds.velocity[{i}]" for i in range(4)]),
        },
        "globalVariables": {},
        "userNodes": {},
        "playbackConfig": {"speed": 1.0},
        "layout": {
            "direction": "row",
            "first": {"direction": "column", "first": "Image!matfly", "second": "3D!matfly", "splitPercentage": 50},
            "second": {"direction": "column", "first": "Plot!position",
                       "second": {"direction": "column", "first": "Plot!errors", "second": "Plot!rotors"},
                       "splitPercentage": 34},
            "splitPercentage": 60,
        },
    }


def write_layout(path: str | Path, info: Any) -> Path:
    """Write :func:`layout` of ``info`` to ``path`` (atomically)."""
    atomic_write_text(path, json.dumps(layout(info), indent=2) + "\n")
    return Path(path)
