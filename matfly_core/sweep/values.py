"""Values of a study's grid: ``--grid`` text or TOML values, parsed into what a field takes.

A key's parser turns one raw value - a piece of ``--grid`` text between commas, or one
TOML value - into one or more :class:`Value` (a range ``a..b`` gives many). A value has a
``label``, what the results table shows (a JSON scalar: text, number, bool), and a
``value``, what goes into the :class:`~matfly_core.loop.sim.FlightConfig` or the scenario's
parameters. Most keys are parsed by their field's type annotation (:func:`parser_for_type`:
bool, int, float, str, None, tuples, unions of these, dataclasses); a key may have a parser
of its own (:data:`KEY_PARSERS`), e.g. the gain sets by name. A parser raises
:class:`GridValueError` with the reason when a value does not fit.

Text syntax (one item)::

    12   3.5   true   none   cascade   'a text, with a comma'
    0..9            integers 0, 1, ..., 9 (both ends included)
    0..1:0.25       0, 0.25, 0.5, 0.75, 1 (a step, for integers or floats)
    [0.5, 0, -2.5]  a tuple (e.g. a two_cars offset in Matlab-VR axes, metres)
    {"kp_x": 0.4}   a dataclass's fields (JSON), e.g. reference gains
    paper           a dataclass's named set (a class method without arguments)
    mine:MyVision   a plug-in block (keys vision, reference, controller: ``sweep.plugins``)
    mine:MyVision(drop_every=3)   ... with keyword arguments (Python literals)
"""
from __future__ import annotations

import dataclasses
import json
import math
import re
import types
import typing
from dataclasses import dataclass
from typing import Any, Callable, Union

__all__ = ["Value", "GridValueError", "UNSET", "Derived", "parser_for_type", "split_items",
           "KEY_PARSERS", "Parser"]

#: a label: what a results-table cell shows for a value
Label = Union[str, int, float, bool, None]


class GridValueError(ValueError):
    """A value that does not fit its key (the message says why and what is allowed)."""


class _Unset:
    """The value that leaves a field at the book's default for the scenario."""

    def __repr__(self) -> str:
        return "UNSET"


#: leave the field at its default (``FlightConfig.for_scenario``'s)
UNSET = _Unset()


@dataclass(frozen=True)
class Derived:
    """A value computed from the rest of the run's configuration: ``make(config)``
    returns the field's value given the configuration without it (e.g. the paper's
    flight gains with the scenario's own tilt limit)."""

    name: str
    make: Callable[[Any], Any]


@dataclass(frozen=True)
class Value:
    """One value of a grid key: ``label`` (shown in the results) and ``value`` (given to
    the configuration; :data:`UNSET` or a :class:`Derived` are resolved per run)."""

    label: Label
    value: Any


#: a key's parser: one raw value (text or a TOML value) -> its values
Parser = Callable[[Any], "list[Value]"]

_INT_RE = re.compile(r"^[+-]?\d+$")
_NUM = r"[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?"
_RANGE_RE = re.compile(rf"^({_NUM})\.\.({_NUM})(?::({_NUM}))?$")
_OPEN, _CLOSE = "[({", "])}"
_TRUE, _FALSE = ("true", "yes", "on", "1"), ("false", "no", "off", "0")
_NONE = ("none", "null")


def split_items(text: str, sep: str = ",") -> list[str]:
    """Split ``text`` at ``sep`` outside brackets and quotes (``"a,[1,2],'b,c'"`` -> 3
    items; ``sep`` None: at white space)."""
    items, cur, depth, quote = [], [], 0, None
    for ch in text:
        if quote:
            cur.append(ch)
            if ch == quote:
                quote = None
            continue
        if ch in "'\"":
            quote = ch
        elif ch in _OPEN:
            depth += 1
        elif ch in _CLOSE:
            depth -= 1
            if depth < 0:
                raise GridValueError(f"unbalanced {ch!r} in {text!r}")
        is_sep = ch.isspace() if sep is None else ch == sep
        if is_sep and depth == 0:
            items.append("".join(cur))
            cur = []
            continue
        cur.append(ch)
    if quote or depth:
        raise GridValueError(f"unclosed {'quote' if quote else 'bracket'} in {text!r}")
    items.append("".join(cur))
    return [i.strip() for i in items if sep is not None or i.strip()]


def _unquote(text: str) -> str | None:
    if len(text) >= 2 and text[0] == text[-1] and text[0] in "'\"":
        return text[1:-1]
    return None


#: values one range may give (the grid's size has its own limit, ``sweep --max-runs``)
MAX_RANGE_VALUES = 100_000


def _frange(a: float, b: float, step: float) -> list[float]:
    if not (math.isfinite(a) and math.isfinite(b) and math.isfinite(step)) or step <= 0:
        raise GridValueError(f"a range's ends and step must be finite and the step > 0, got {a}..{b}:{step}")
    if b < a:
        raise GridValueError(f"empty range {a:g}..{b:g} (the end is below the start)")
    n = int(math.floor((b - a) / step + 1e-9))
    if n + 1 > MAX_RANGE_VALUES:
        raise GridValueError(f"range {a:g}..{b:g}:{step:g} has {n + 1} values (at most {MAX_RANGE_VALUES})")
    # 12 significant digits: 0..0.3:0.1 gives 0.3, not 0.30000000000000004
    return [float(f"{a + i * step:.12g}") for i in range(n + 1)]


def _range(text: str, integer: bool) -> list[Value] | None:
    """``a..b[:step]`` as values, or None when ``text`` is not a range."""
    m = _RANGE_RE.match(text)
    if m is None:
        if ".." in text:
            raise GridValueError(f"{text!r} is not a range a..b or a..b:step of numbers")
        return None
    a, b, step = m.group(1), m.group(2), m.group(3)
    if integer:
        if not all(_INT_RE.match(s) for s in (a, b) + ((step,) if step else ())):
            raise GridValueError(f"range {text!r} of an integer key must have integer ends and step")
        lo, hi, st = int(a), int(b), int(step) if step else 1
        if st <= 0:
            raise GridValueError(f"range {text!r}: the step must be > 0")
        if hi < lo:
            raise GridValueError(f"empty range {text!r} (the end is below the start)")
        n = len(range(lo, hi + 1, st))
        if n > MAX_RANGE_VALUES:
            raise GridValueError(f"range {text!r} has {n} values (at most {MAX_RANGE_VALUES})")
        return [Value(v, v) for v in range(lo, hi + 1, st)]
    vals = _frange(float(a), float(b), float(step) if step else 1.0)
    return [Value(v, v) for v in vals]


# ----------------------------------------------------------------------------- scalar parsers
def _bare(text: str) -> str:
    """``text`` stripped, and unquoted when quoted."""
    text = text.strip()
    inner = _unquote(text)
    return text if inner is None else inner.strip()


def _parse_bool(raw: Any) -> list[Value]:
    if isinstance(raw, bool):
        return [Value(raw, raw)]
    if isinstance(raw, str) and _bare(raw).lower() in _TRUE + _FALSE:
        v = _bare(raw).lower() in _TRUE
        return [Value(v, v)]
    raise GridValueError(f"{raw!r} is not a boolean (allowed: true, false)")


def _parse_int(raw: Any) -> list[Value]:
    if isinstance(raw, bool):
        raise GridValueError(f"{raw!r} is not an integer")
    if isinstance(raw, int):
        return [Value(raw, raw)]
    if isinstance(raw, str):
        text = _bare(raw)
        r = _range(text, integer=True)
        if r is not None:
            return r
        if _INT_RE.match(text):
            return [Value(int(text), int(text))]
    raise GridValueError(f"{raw!r} is not an integer (nor a range a..b)")


def _parse_float(raw: Any) -> list[Value]:
    if isinstance(raw, bool):
        raise GridValueError(f"{raw!r} is not a number")
    if isinstance(raw, (int, float)):
        return [Value(float(raw), float(raw))]
    if isinstance(raw, str):
        text = _bare(raw)
        r = _range(text, integer=False)
        if r is not None:
            return r
        try:
            v = float(text)
        except ValueError:
            pass
        else:
            return [Value(v, v)]
    raise GridValueError(f"{raw!r} is not a number (nor a range a..b:step)")


def _parse_str(raw: Any) -> list[Value]:
    if isinstance(raw, str):
        text = _unquote(raw.strip())
        text = raw.strip() if text is None else text
        if not text:
            raise GridValueError("an empty text value")
        return [Value(text, text)]
    raise GridValueError(f"{raw!r} is not a text value")


def _parse_none(raw: Any) -> list[Value]:
    if raw is None or (isinstance(raw, str) and raw.strip().lower() in _NONE):
        return [Value("none", None)]
    raise GridValueError(f"{raw!r} is not none")


def _tuple_parser(args: tuple) -> Parser:
    """``tuple[X, ...]`` or ``tuple[X, Y, Z]`` from ``[a, b, c]`` / ``(a, b, c)`` / a TOML array."""
    variadic = len(args) == 2 and args[1] is Ellipsis
    item_types = [args[0]] if variadic else list(args)

    def parse(raw: Any) -> list[Value]:
        items = raw
        if isinstance(raw, str):
            text = raw.strip()
            if len(text) < 2 or text[0] not in "[(" or text[-1] not in "])":
                raise GridValueError(f"{raw!r} is not a tuple [a, b, ...]")
            items = [s for s in split_items(text[1:-1]) if s] if text[1:-1].strip() else []
        if not isinstance(items, (list, tuple)):
            raise GridValueError(f"{raw!r} is not a tuple [a, b, ...]")
        if not variadic and len(items) != len(item_types):
            raise GridValueError(f"{raw!r} must have {len(item_types)} items, has {len(items)}")
        out = []
        for i, item in enumerate(items):
            vals = parser_for_type(item_types[0] if variadic else item_types[i])(item)
            if len(vals) != 1:
                raise GridValueError(f"a range inside the tuple {raw!r}")
            out.append(vals[0].value)
        value = tuple(out)
        return [Value(json.dumps(list(value)), value)]
    return parse


def _dataclass_parser(cls: type, names: dict[str, Any] | None = None) -> Parser:
    """A dataclass from a name (``names``, else a class method without arguments that
    returns an instance, e.g. ``paper``) or a JSON object / TOML table of its fields."""
    named = dict(names or {})
    for attr in dir(cls):
        if attr.startswith("_") or attr in named:
            continue
        f = _named_constructor(cls, attr)
        if f is not None:
            named[attr] = f
    allowed = ", ".join(sorted(named)) + (", or " if named else "") + "a JSON object of its fields"

    def build(fields_: dict, raw: Any) -> Any:
        try:
            return cls(**fields_)
        except (TypeError, ValueError) as exc:
            raise GridValueError(f"{raw!r} does not make a {cls.__name__}: {exc}") from None

    def parse(raw: Any) -> list[Value]:
        if isinstance(raw, dict):
            return [Value(json.dumps(raw, sort_keys=True), build(raw, raw))]
        if isinstance(raw, str):
            text = raw.strip()
            if text in named:
                v = named[text]
                return [Value(text, v() if callable(v) and not isinstance(v, (Derived, _Unset)) else v)]
            if text.startswith("{"):
                try:
                    obj = json.loads(text)
                except json.JSONDecodeError as exc:
                    raise GridValueError(f"{raw!r} is not a JSON object: {exc.msg}") from None
                if isinstance(obj, dict):
                    return [Value(json.dumps(obj, sort_keys=True), build(obj, raw))]
        raise GridValueError(f"{raw!r} is not a {cls.__name__} (allowed: {allowed})")
    return parse


def _named_constructor(cls: type, name: str) -> Callable[[], Any] | None:
    """``cls.name`` when it is a class method callable without arguments that returns a
    ``cls`` (a named parameter set such as ``ReferenceGains.paper``), else None."""
    import inspect
    raw = inspect.getattr_static(cls, name, None)
    if not isinstance(raw, classmethod):
        return None
    fn = getattr(cls, name)
    try:
        sig = inspect.signature(fn)
    except (TypeError, ValueError):
        return None
    if any(p.default is inspect.Parameter.empty and p.kind in (p.POSITIONAL_ONLY, p.POSITIONAL_OR_KEYWORD,
                                                               p.KEYWORD_ONLY)
           for p in sig.parameters.values()):
        return None
    ret = sig.return_annotation
    if ret is not inspect.Signature.empty and ret not in (cls, cls.__name__, f'"{cls.__name__}"',
                                                          f"'{cls.__name__}'"):
        return None
    return fn


def _any_parser(raw: Any) -> list[Value]:
    """A field without a usable annotation: JSON scalars as such, other text as text."""
    if isinstance(raw, str):
        text = raw.strip()
        if text.lower() in _NONE:
            return [Value("none", None)]
        try:
            v = json.loads(text)
        except json.JSONDecodeError:
            return _parse_str(raw)
        if isinstance(v, (int, float, bool)):
            return [Value(v, v)]
        return _parse_str(raw)
    if isinstance(raw, (int, float, bool)):
        return [Value(raw, raw)]
    raise GridValueError(f"{raw!r} is not a value this key takes")


def parser_for_type(tp: Any) -> Parser:
    """The parser of a field annotated ``tp`` (bool, int, float, str, None, tuples,
    unions and Optionals of these, dataclasses; anything else: JSON scalars or text)."""
    if tp is bool:
        return _parse_bool
    if tp is int:
        return _parse_int
    if tp is float:
        return _parse_float
    if tp is str:
        return _parse_str
    if tp is type(None):
        return _parse_none
    origin = typing.get_origin(tp)
    args = typing.get_args(tp)
    if origin is tuple and args:
        return _tuple_parser(args)
    if origin in (Union, types.UnionType):
        # structured and numeric members first, text last (so "[1, 2]" is a tuple, "3" a number)
        order = {type(None): 0, bool: 1, int: 2, float: 3, str: 9}
        members = sorted(args, key=lambda a: order.get(a, 5))
        parsers = [(m, parser_for_type(m)) for m in members]

        def parse_union(raw: Any) -> list[Value]:
            errors = []
            for m, p in parsers:
                try:
                    return p(raw)
                except GridValueError as exc:
                    if m is not type(None):          # "x is not none" says nothing useful
                        errors.append(str(exc))
            raise GridValueError("; ".join(errors) + (" (or none)" if type(None) in args else ""))
        return parse_union
    if isinstance(tp, type) and dataclasses.is_dataclass(tp):
        return _dataclass_parser(tp)
    return _any_parser


# ----------------------------------------------------------------------------- keys of their own
def _reference_gains_parser() -> Parser:
    from ..flight_control.reference import ReferenceGains
    # "default": None, i.e. the book's set for the run's vision mode (sim.default_reference_gains)
    return _dataclass_parser(ReferenceGains, {"default": None})


def _flight_gains_parser() -> Parser:
    from ..flight_control.controller import FlightGains

    def paper_with_tilt(cfg: Any) -> Any:
        # the paper's PD and backstepping constants, the run's own tilt limit (the camera's
        # envelope, sim.loop_flight_gains / FlightConfig.for_scenario): only the gains change
        return FlightGains.paper().with_(max_tilt_deg=cfg.flight_gains.max_tilt_deg)
    return _dataclass_parser(FlightGains, {"default": UNSET, "paper": Derived("paper", paper_with_tilt)})


def _car_color_parser() -> Parser:
    from ..scenario.car_bodies import parse_car_color

    def parse(raw: Any) -> list[Value]:
        if isinstance(raw, str) and raw.strip().lower() in _NONE:
            return [Value("none", None)]
        if isinstance(raw, (list, tuple)):
            raw = ",".join(str(v) for v in raw)
        raw = _unquote(str(raw).strip()) or str(raw).strip()
        try:
            rgb = parse_car_color(raw)
        except ValueError as exc:
            raise GridValueError(str(exc)) from None
        text = str(raw).strip()
        return [Value(text.lower() if text.isalpha() else "{},{},{}".format(*rgb), rgb)]
    return parse


def _effects_parser() -> Parser:
    from ..rendering.effects import Effects

    def parse(raw: Any) -> list[Value]:
        text = _unquote(str(raw).strip()) or str(raw).strip()
        if text.lower() in _NONE or text == "":
            return [Value("none", None)]
        try:
            return [Value(text, Effects.parse(text))]
        except ValueError as exc:
            raise GridValueError(str(exc)) from None
    return parse


def block_parser(kind: str) -> Parser:
    """A block key's parser (``sweep.plugins``): a built-in name (the vision modes; the
    book's block as ``default``) or a plug-in spec ``module:Factory(key=value,...)``, whose
    value is its :class:`~matfly_core.plugins.BlockSpec` (imported and checked later,
    before anything runs)."""
    from ..plugins import BlockSpec, built_in_names
    names = built_in_names(kind)

    def parse(raw: Any) -> list[Value]:
        if not isinstance(raw, str):
            raise GridValueError(f"{raw!r} is not a {kind} block (allowed: {', '.join(names)}, or a block "
                                 "of your own as module:Class[(key=value,...)])")
        text = _bare(raw)
        if text in names:
            return [Value(text, UNSET if text == "default" else text)]
        try:
            spec = BlockSpec.parse(kind, text)
        except ValueError as exc:
            raise GridValueError(str(exc)) from None
        return [Value(spec.text, spec)]
    return parse


def _record_parser() -> Parser:
    from ..loop.recordings import FORMATS, check_formats

    def parse(raw: Any) -> list[Value]:
        if raw is None or (isinstance(raw, str) and _bare(raw).lower() in _NONE):
            return [Value("none", ())]
        if not isinstance(raw, str):
            raise GridValueError(f"record takes format names joined by '+' ({', '.join(FORMATS)}), got {raw!r}")
        text = _bare(raw)
        try:
            formats = check_formats(text.replace("+", ","))
        except ValueError as exc:
            raise GridValueError(f"{exc} (join several with '+': rerun+rosbag)") from None
        return [Value("+".join(formats), formats)]
    return parse


def _scenario_parser() -> Parser:
    from ..scenario.scenarios import SCENARIOS

    def parse(raw: Any) -> list[Value]:
        text = _bare(str(raw))
        if text not in SCENARIOS:
            raise GridValueError(f"unknown scenario {text!r}; allowed: {', '.join(SCENARIOS)}")
        return [Value(text, text)]
    return parse


#: keys with a parser of their own (else the field's annotation decides): key -> factory.
#: The block keys (vision, reference, controller: ``sweep.plugins``) take a user's block as
#: "package.module:Class".
KEY_PARSERS: dict[str, Callable[[], Parser]] = {
    "scenario": _scenario_parser,
    "reference_gains": _reference_gains_parser,
    "flight_gains": _flight_gains_parser,
    "car_color": _car_color_parser,
    "effects": _effects_parser,
    "record": _record_parser,
    "vision": lambda: block_parser("vision"),
    "reference": lambda: block_parser("reference"),
    "controller": lambda: block_parser("controller"),
}
