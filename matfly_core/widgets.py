"""ipywidgets helpers for the chapters' sliders, and the notebooks' test-mode switch.

Under test (``MATFLY_TEST_MODE=1``, set by ``make test``) long cells shorten themselves
with :func:`test_mode` / :func:`pick`, and :func:`interact` degrades to one plain call
of the function with the sliders' default values, so nbval never blocks on a widget.
"""
from __future__ import annotations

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
    """Call ``func`` with sliders for its keyword arguments.

    In Jupyter (not test mode): ipywidgets ``interactive`` with the given controls,
    displayed. In test mode: ``func(**defaults)`` once, and its result returned, so the
    cell still runs and can be checked.
    """
    defaults = {k: c.default for k, c in controls.items()}
    if test_mode():
        return func(**defaults)
    import ipywidgets as w
    from IPython.display import display
    ui = w.interactive(func, **{k: c.widget() for k, c in controls.items()})
    display(ui)
    return ui
