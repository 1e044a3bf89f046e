"""The face of ``matfly_core.detect``: every public name resolves to the object of its
submodule (compared with the submodule's own attribute), and a light submodule imports
without the heavy ones (checked in a fresh interpreter's ``sys.modules``)."""
from __future__ import annotations

import importlib
import subprocess
import sys

import pytest

import matfly_core.detect as detect


@pytest.mark.parametrize("name", detect.__all__)
def test_public_names_are_the_submodules_objects(name):
    sub = importlib.import_module(f"matfly_core.detect.{detect._WHERE[name]}")
    assert getattr(detect, name) is getattr(sub, name)


def test_unknown_name_is_an_attribute_error():
    with pytest.raises(AttributeError, match="no_such"):
        detect.no_such        # noqa: B018


def test_light_submodule_does_not_pull_the_rest():
    code = ("import sys, matfly_core.detect.integral; "
            "print(sorted(m for m in sys.modules if m.startswith('matfly_core.detect.')))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert eval(out) == ["matfly_core.detect.integral"]


def test_default_detector_from_the_face_finds_nothing_on_a_blank_frame():
    import numpy as np
    from matfly_core.detect import default_detector
    assert default_detector().detect(np.full((300, 400, 3), 128, np.uint8)) == []
