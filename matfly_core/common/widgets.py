"""The chapters' sliders (ipywidgets) and the notebooks' test-mode switch.

Under test (``MATFLY_TEST_MODE=1``, set by ``make test``) long cells shorten themselves
with :func:`test_mode` / :func:`pick`. :func:`interact` is the same in both modes: it
builds the ipywidgets ``interactive`` widget, which calls the function once with the
sliders' defaults, and returns it (``.result`` holds the last call's value), so nbval runs
the very code a student runs and never waits for a front end.
"""
from __future__ import annotations

import functools
import os
from typing import Any, Callable

__all__ = ["test_mode", "pick", "interact", "slider", "int_slider", "checkbox", "dropdown"]

TEST_MODE_ENV = "MATFLY_TEST_MODE"


def test_mode() -> bool:
    """True when the notebooks run under the test suite (``MATFLY_TEST_MODE`` is 1/true/yes)."""
    return os.environ.get(TEST_MODE_ENV, "").strip().lower() in ("1", "true", "yes", "on")


test_mode.__test__ = False  # not a pytest test


def pick(full: Any, short: Any) -> Any:
    """``full`` normally, ``short`` in test mode (shorter runs, fewer frames...)."""
    return short if test_mode() else full


class _Control:
    """A slider description that works with or without ipywidgets."""

    def __init__(self, kind: str, default: Any, **kw: Any) -> None:
        self.kind, self.default, self.kw = kind, default, kw

    def widget(self):
        import ipywidgets as w
        cls = {"float": w.FloatSlider, "int": w.IntSlider, "bool": w.Checkbox,
               "dropdown": w.Dropdown}[self.kind]
        style = {"description_width": "initial"}
        if self.kind in ("float", "int"):
            return cls(value=self.default, continuous_update=False, style=style, **self.kw)
        return cls(value=self.default, style=style, **self.kw)


def slider(default: float, min: float, max: float, step: float | None = None,
           description: str = "", readout_format: str = ".3g") -> _Control:
    """A float slider (its default is what test mode uses)."""
    if not min <= default <= max:
        raise ValueError(f"slider default {default!r} outside [{min!r}, {max!r}]")
    step = step if step is not None else (max - min) / 100.0
    return _Control("float", float(default), min=min, max=max, step=step,
                    description=description, readout_format=readout_format)


def int_slider(default: int, min: int, max: int, step: int = 1, description: str = "") -> _Control:
    """An integer slider."""
    if not min <= default <= max:
        raise ValueError(f"slider default {default!r} outside [{min!r}, {max!r}]")
    return _Control("int", int(default), min=min, max=max, step=step, description=description)


def checkbox(default: bool, description: str = "") -> _Control:
    """A check box."""
    return _Control("bool", bool(default), description=description)


def dropdown(default: Any, options: list, description: str = "") -> _Control:
    """A drop-down list."""
    if default not in options:
        raise ValueError(f"dropdown default {default!r} not among {options!r}")
    return _Control("dropdown", default, options=options, description=description)


def interact(func: Callable[..., Any], **controls: _Control) -> Any:
    """Sliders for ``func``'s keyword arguments: the ipywidgets ``interactive`` widget,
    displayed, in Jupyter and under test alike.

    Building it calls ``func`` once with the controls' defaults; each move of a slider calls
    it again. ``.result`` holds the last call's value (``interact(f, a=slider(...)).result
    == f(a=default)``). If that first call raises, so does ``interact`` (ipywidgets would
    only print the traceback into the widget), so a failing cell fails under test too.
    """
    import ipywidgets as w
    from IPython.display import display
    first: dict = {}

    @functools.wraps(func)
    def call(**kwargs: Any) -> Any:
        try:
            return func(**kwargs)
        except Exception as exc:
            first.setdefault("error", exc)
            raise

    ui = w.interactive(call, **{k: c.widget() for k, c in controls.items()})
    if "error" in first:
        raise first["error"]
    first["error"] = None                  # later calls belong to the widget
    display(ui)
    return ui
