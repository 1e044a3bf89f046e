"""A study as a grid: keys, each with its values; one run per combination.

Keys are every field of :class:`~matfly_core.loop.sim.FlightConfig` (read from the dataclass, so a
new field is a key at once) but ``scenario_params``, and every field of the params dataclass
of the scenarios in the grid (``offset`` of two_cars, ``hill_height`` of speed_change, ...;
read from ``scenarios.SCENARIOS``). A key that is both (``seed``, ``duration``) is the
flight's, which hands it to the scenario. ``gains`` is another name of ``reference_gains``.
A scenario parameter applies to the runs of the scenarios that have it; in the others its
cell is empty, and combinations that then fly the same configuration are one run. The block
keys ``vision``, ``reference`` and ``controller`` also take a block of your own,
``package.module:Class`` (:mod:`matfly_core.plugins`): the run carries the spec
(:attr:`Run.blocks`), its configuration keeps the field's default.

Each run starts from the book's configuration of its scenario
(``FlightConfig.for_scenario``) with the grid's values on top, and is checked - the
flight's configuration and the scenario's parameters - when the grid is expanded, before
anything runs. ::

    grid = Grid.parse("scenario=object_tracking,two_cars seed=0..9 vision=cascade,ground_truth "
                      "gains=default,paper duration=33")
    grid = Grid.from_toml("study.toml")     # [grid] scenario = ["object_tracking"], seed = "0..9", ...
    runs = grid.runs()                      # [Run(run_id, config, labels)], 80 here
"""
from __future__ import annotations

import itertools
import json
import tomllib
import typing
from dataclasses import dataclass, field, fields
from pathlib import Path
from typing import Any, Mapping

from ..plugins import BLOCK_KEYS, BlockSpec, check_plugins
from .runid import run_id
from .values import (KEY_PARSERS, UNSET, Derived, GridValueError, Label, Parser, Value,
                     parser_for_type, split_items)

__all__ = ["Grid", "Run", "KeySpec", "known_keys", "check_resolvable", "compress_labels", "ALIASES"]

#: other names of keys
ALIASES = {"gains": "reference_gains"}
#: fields that are not keys, and why
NOT_KEYS = {"scenario_params": "give the scenario's parameters as keys of their own (e.g. offset=side)"}


@dataclass(frozen=True)
class KeySpec:
    """A grid key: ``target`` "config" (a FlightConfig field), "scenario" (a scenario
    parameter, of the scenarios named in ``scenarios``) or "block" (a block that is not a
    FlightConfig field: reference, controller), and its value parser."""

    name: str
    target: str
    scenarios: tuple[str, ...]
    parse: Parser


@dataclass(frozen=True)
class Run:
    """One flight of a study: its id, configuration, the grid's label of each key (None
    where a scenario parameter does not apply to this run's scenario) and its plug-in
    blocks (kind -> spec text, e.g. ``{"vision": "mine:NoisyVision"}``; empty: the book's)."""

    run_id: str
    config: Any
    labels: dict[str, Label]
    blocks: dict[str, str] = field(default_factory=dict)


def known_keys() -> dict[str, KeySpec]:
    """Every key a grid may have, read from the dataclasses themselves."""
    from ..scenario.scenarios import SCENARIOS
    from ..loop.sim import FlightConfig
    out: dict[str, KeySpec] = {}
    hints = typing.get_type_hints(FlightConfig)
    all_scenarios = tuple(SCENARIOS)
    for f in fields(FlightConfig):
        if f.name in NOT_KEYS:
            continue
        parse = KEY_PARSERS[f.name]() if f.name in KEY_PARSERS else parser_for_type(hints.get(f.name, Any))
        out[f.name] = KeySpec(f.name, "config", all_scenarios, parse)
    for name in BLOCK_KEYS:
        if name not in out:
            out[name] = KeySpec(name, "block", all_scenarios, KEY_PARSERS[name]())
    for name, (cls, _build) in SCENARIOS.items():
        phints = typing.get_type_hints(cls)
        for f in fields(cls):
            if f.name in out and out[f.name].target == "config":
                continue
            if f.name in out:
                spec = out[f.name]
                out[f.name] = KeySpec(spec.name, spec.target, spec.scenarios + (name,), spec.parse)
            else:
                out[f.name] = KeySpec(f.name, "scenario", (name,), parser_for_type(phints.get(f.name, Any)))
    return out


def _allowed_text(specs: dict[str, KeySpec]) -> str:
    cfg = [k for k, s in specs.items() if s.target == "config"]
    sc = [k for k, s in specs.items() if s.target == "scenario"]
    blocks = [k for k, s in specs.items() if s.target == "block"]
    alias = ", ".join(f"{a} (= {b})" for a, b in ALIASES.items())
    return (f"FlightConfig fields {', '.join(cfg)}; blocks {', '.join(blocks)}; scenario parameters "
            f"{', '.join(sc)}; {alias}")


def compress_labels(labels: list[Label]) -> str:
    """Labels as text, consecutive integers as a..b."""
    out, i = [], 0
    while i < len(labels):
        v = labels[i]
        j = i
        if isinstance(v, int) and not isinstance(v, bool):
            while (j + 1 < len(labels) and isinstance(labels[j + 1], int) and not isinstance(labels[j + 1], bool)
                   and labels[j + 1] == labels[j] + 1):
                j += 1
        if j - i >= 2:
            out.append(f"{v}..{labels[j]}")
        else:
            out.extend(_text(labels[k]) for k in range(i, j + 1))
        i = j + 1
    return ",".join(out)


def _text(label: Label) -> str:
    if isinstance(label, bool):
        return "true" if label else "false"
    if isinstance(label, float):
        return f"{label:g}"
    return str(label)


class Grid:
    """Keys and their values (in the order given). Build with :meth:`parse` (``--grid``
    text), :meth:`from_toml` (``--spec``) or :meth:`from_mapping`; bad keys and values raise
    ValueError naming them and what is allowed."""

    def __init__(self, values: Mapping[str, list[Value]]) -> None:
        self.values: dict[str, list[Value]] = dict(values)
        self._specs = known_keys()

    # ------------------------------------------------------------------ building
    @classmethod
    def parse(cls, text: str) -> "Grid":
        """``"key=v1,v2 key2=a..b ..."``: items separated by white space, values by commas
        (brackets and quotes group: ``offset=[0.5,0,-2.5],side``)."""
        if not isinstance(text, str) or not text.strip():
            raise ValueError("the grid is empty; give key=values items, e.g. "
                             "\"scenario=object_tracking,two_cars seed=0..9\"")
        mapping: dict[str, Any] = {}
        try:
            items = split_items(text, None)
        except GridValueError as exc:
            raise ValueError(f"grid {text!r}: {exc}") from None
        for item in items:
            key, eq, vals = item.partition("=")
            key = key.strip()
            if not eq or not key:
                raise ValueError(f"grid item {item!r} is not key=values (e.g. seed=0..9 or vision=cascade,ground_truth)")
            if key in mapping:
                raise ValueError(f"grid key {key!r} is given twice")
            mapping[key] = vals
        return cls.from_mapping(mapping)

    @classmethod
    def from_toml(cls, path: str | Path) -> "Grid":
        """A TOML study file: a ``[grid]`` table of keys, each a value, a text of values
        (``"0..9"``, ``"cascade,ground_truth"``) or an array of values."""
        p = Path(path)
        if not p.is_file():
            raise ValueError(f"study file {str(p)!r} does not exist")
        try:
            doc = tomllib.loads(p.read_text(encoding="utf-8"))
        except (tomllib.TOMLDecodeError, UnicodeDecodeError) as exc:
            raise ValueError(f"study file {str(p)!r} is not valid TOML: {exc}") from None
        extra = [k for k in doc if k != "grid"]
        if "grid" not in doc or not isinstance(doc["grid"], dict):
            raise ValueError(f"study file {str(p)!r} has no [grid] table")
        if extra:
            raise ValueError(f"study file {str(p)!r}: unknown table(s) or key(s) {', '.join(map(repr, extra))}; "
                             "allowed: [grid]")
        return cls.from_mapping(doc["grid"])

    @classmethod
    def from_mapping(cls, mapping: Mapping[str, Any]) -> "Grid":
        """``{key: raw}``: raw is a text (comma-separated values), a list of values, or one
        value (a TOML number, bool, table)."""
        specs = known_keys()
        values: dict[str, list[Value]] = {}
        for key, raw in mapping.items():
            name = ALIASES.get(key, key)
            if name in NOT_KEYS:
                raise ValueError(f"grid key {key!r} is not sweepable: {NOT_KEYS[name]}")
            if name not in specs:
                raise ValueError(f"unknown grid key {key!r}; allowed: {_allowed_text(specs)}")
            if name in values:
                raise ValueError(f"grid key {key!r} is given twice (as {name!r})")
            if isinstance(raw, str):
                try:
                    items: list[Any] = split_items(raw)
                except GridValueError as exc:
                    raise ValueError(f"grid key {key!r}: {exc}") from None
            elif isinstance(raw, list):
                items = list(raw)
            else:
                items = [raw]
            if not items or all(isinstance(i, str) and not i.strip() for i in items):
                raise ValueError(f"grid key {key!r} has no value")
            vals: list[Value] = []
            seen: set[str] = set()
            for item in items:
                if isinstance(item, str) and not item.strip():
                    raise ValueError(f"grid key {key!r} has an empty value in {raw!r}")
                try:
                    parsed = specs[name].parse(item)
                except GridValueError as exc:
                    raise ValueError(f"grid key {key!r}: bad value {item!r}: {exc}") from None
                for v in parsed:
                    tag = json.dumps(v.label)
                    if tag not in seen:
                        seen.add(tag)
                        vals.append(v)
            values[name] = vals
        grid = cls(values)
        grid._check_scenario_keys()
        return grid

    def _check_scenario_keys(self) -> None:
        scenarios = self.scenarios()
        for key in self.values:
            spec = self._specs[key]
            if spec.target == "scenario" and not set(spec.scenarios) & set(scenarios):
                raise ValueError(f"grid key {key!r} is a parameter of scenario(s) {', '.join(spec.scenarios)}, "
                                 f"and this grid flies {', '.join(scenarios)}")

    # ------------------------------------------------------------------ reading
    def scenarios(self) -> list[str]:
        """The scenarios the grid flies (the ``scenario`` key's values, else the default)."""
        from ..loop.sim import FlightConfig
        if "scenario" in self.values:
            return [str(v.value) for v in self.values["scenario"]]
        return [FlightConfig.scenario]

    @property
    def keys(self) -> list[str]:
        return list(self.values)

    def labels(self) -> dict[str, list[Label]]:
        """key -> the labels of its values, in order (what ``study.json`` keeps)."""
        return {k: [v.label for v in vs] for k, vs in self.values.items()}

    def swept_keys(self) -> list[str]:
        """The keys with more than one value."""
        return [k for k, vs in self.values.items() if len(vs) > 1]

    def describe(self) -> str:
        """The grid as ``--grid`` text (consecutive integers as a..b)."""
        return " ".join(f"{k}={compress_labels([v.label for v in vs])}" for k, vs in self.values.items())

    def combinations(self) -> int:
        """The number of combinations (runs before merging identical configurations)."""
        n = 1
        for vs in self.values.values():
            n *= len(vs)
        return n

    def runs(self) -> list[Run]:
        """Every run of the grid, each configuration checked; ValueError names the first
        combination that does not make a valid flight and why."""
        from ..scenario.scenarios import SCENARIOS
        from ..loop.sim import FlightConfig
        keys = list(self.values)
        default_scenario = FlightConfig.scenario
        runs: list[Run] = []
        seen: set[str] = set()
        for combo in itertools.product(*(self.values[k] for k in keys)):
            chosen = dict(zip(keys, combo))
            scenario = str(chosen["scenario"].value) if "scenario" in chosen else default_scenario
            pfields = {f.name for f in fields(SCENARIOS[scenario][0])}
            config_kw: dict[str, Any] = {}
            derived: dict[str, Derived] = {}
            sp: dict[str, Any] = {}
            labels: dict[str, Label] = {}
            blocks: dict[str, str] = {}
            for k, v in chosen.items():
                if isinstance(v.value, BlockSpec):
                    labels[k] = v.label
                    blocks[v.value.kind] = v.value.text
                elif self._specs[k].target == "block":
                    labels[k] = v.label                 # the book's block
                elif self._specs[k].target == "config":
                    labels[k] = v.label
                    if v.value is UNSET or k == "scenario":
                        continue
                    if isinstance(v.value, Derived):
                        derived[k] = v.value
                    else:
                        config_kw[k] = v.value
                elif k in pfields:
                    sp[k] = v.value
                    labels[k] = v.label
                else:
                    labels[k] = None
            try:
                cfg = FlightConfig.for_scenario(scenario, scenario_params=sp, **config_kw)
                if derived:
                    cfg = cfg.with_(**{k: d.make(cfg) for k, d in derived.items()})
                rid = run_id(cfg, blocks)  # builds (checks) the scenario's parameters
            except (ValueError, TypeError) as exc:
                point = " ".join(f"{k}={_text(lab)}" for k, lab in labels.items() if lab is not None)
                raise ValueError(f"grid point {point}: {exc}") from None
            if rid in seen:
                continue
            seen.add(rid)
            runs.append(Run(rid, cfg, labels, blocks))
        return runs


def check_resolvable(runs: list[Run]) -> None:
    """Check what a run names beyond its fields - the detector files of the cascade runs,
    the plug-in blocks (imported, built and checked here) - before anything flies
    (ValueError naming the bad one)."""
    from ..loop.sim import load_cascade_detector
    check_plugins(runs)
    seen = set()
    for r in runs:
        c = r.config
        if c.vision != "cascade" or "vision" in r.blocks:
            continue
        key = (c.detector, c.width, c.height)
        if key in seen:
            continue
        seen.add(key)
        load_cascade_detector(c.detector)
