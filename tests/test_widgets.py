"""matfly_core.common.widgets: the sliders behave the same under test and in Jupyter.

Independent reference: calling the function directly with the sliders' defaults, and
ipywidgets' own ``interactive`` class (the object a student's Jupyter shows).
"""
from __future__ import annotations

import ipywidgets
import pytest

from matfly_core.common.widgets import checkbox, dropdown, int_slider, interact, slider


def summary(gain=1.0, steps=3, on=True, mode="a"):
    return {"gain": gain, "steps": steps, "on": on, "mode": mode, "value": gain * steps if on else 0.0}


def test_interact_is_the_interactive_widget_with_the_first_calls_result():
    controls = dict(gain=slider(0.5, 0.0, 2.0, 0.1), steps=int_slider(4, 1, 10),
                    on=checkbox(True), mode=dropdown("b", ["a", "b"]))
    view = interact(summary, **controls)
    assert isinstance(view, ipywidgets.interactive)
    assert view.result == summary(gain=0.5, steps=4, on=True, mode="b")
    assert view.result["value"] == 2.0              # a dict, subscriptable: chapter 08's use
    view.children[0].value = 1.5                    # a student moves the first slider
    assert view.result == summary(gain=1.5, steps=4, on=True, mode="b")


def test_a_failing_first_call_fails_the_cell():
    def broken(x=1.0):
        raise RuntimeError(f"no flight at x = {x}")

    with pytest.raises(RuntimeError, match="no flight at x = 0.25"):
        interact(broken, x=slider(0.25, 0.0, 1.0))


def test_slider_defaults_are_checked():
    with pytest.raises(ValueError, match="outside"):
        slider(3.0, 0.0, 1.0)
    with pytest.raises(ValueError, match="not among"):
        dropdown("c", ["a", "b"])
