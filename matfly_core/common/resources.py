"""The files shipped inside the package, found with :mod:`importlib.resources`.

``matfly_core/data/`` travels with the library (an editable install, ``pip install .`` and a
wheel alike), so nothing depends on the folder a program runs from::

    cascades/car_following_400x300.xml        the default detector's Haar cascade (randomised set)
    cascades/car_following_paper_400x300.xml  the same recipe on the paper's set (the reality gap)
    cascades/*.report.json                    how each was trained (per-stage figures, settings)
    models/coupe.glb, microcar.glb            two cars made outside the book's body builder
    models/sedan.glb, quadrotor.glb, cone.glb   the procedural meshes as glTF
    params/scene.json                 the gate table, road figures, lane centres, car size
    real/udacity_dashcam/             six dashcam photos and a 38-frame clip (MIT, its LICENSE
                                      beside them) with the book's VOC boxes in labels/

The scripts in the project's ``assets/`` folder rebuild them (``build_cascade.py``,
``build_assets.py``).
"""
from __future__ import annotations

import atexit
import contextlib
from importlib import resources
from pathlib import Path, PurePosixPath

__all__ = ["data_file", "DATA_PACKAGE", "DEFAULT_CASCADE_FILE"]

#: the package whose ``data/`` folder holds the shipped files
DATA_PACKAGE = "matfly_core"
#: the default detector's cascade, inside ``data/`` (the flights' ``vision="cascade"``)
DEFAULT_CASCADE_FILE = "cascades/car_following_400x300.xml"

_extracted = contextlib.ExitStack()        # zipped installs: files copied out once per process
atexit.register(_extracted.close)


def data_file(relative: str) -> Path:
    """The shipped file ``data/<relative>`` (a ``/``-separated path such as
    ``"cascades/car_following_400x300.xml"``) as a path on disk.

    The path is returned whether or not the file exists (a cascade not built yet is
    reported by its user); ``relative`` must stay inside ``data/`` (ValueError otherwise).
    """
    parts = PurePosixPath(relative).parts
    if not parts or PurePosixPath(relative).is_absolute() or ".." in parts:
        raise ValueError(f"shipped data file must be a relative path inside data/, got {relative!r}")
    res = resources.files(DATA_PACKAGE).joinpath("data", *parts)
    if isinstance(res, Path):
        return res
    if not res.is_file():                  # inside a zip: nothing to extract
        return Path(str(res))
    return _extracted.enter_context(resources.as_file(res))
