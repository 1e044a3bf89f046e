"""Plug-in blocks: a vision, reference generator or flight controller of your own in a sweep.

The grid's block keys and the values each one takes::

    vision=cascade | ground_truth | module:Class        the book's vision modes, or yours
    reference=default | module:Class                    the book's ReferenceGenerator, or yours
    controller=default | module:Class                   the book's FlightController, or yours
    module:Class(key=value,...)                         ... with keyword arguments

``module`` is an importable module (``mine``, ``mypkg.blocks``), ``Class`` a class - or any
callable - in it (``NoisyVision``, ``Outer.Inner``); each keyword value is a Python literal
(``3``, ``2.5``, ``'text'``, ``True``, ``None``, ``[1, 2]``). A spec's text, written
canonically (keyword arguments sorted by name, no spaces), is the results table's label and
part of the run id (:func:`~matfly_core.sweep.runid.run_id`), so "mine vs the book's" are
different runs. The run id knows the spec's text, not the code behind it: after changing the
class, sweep into another folder (or give the class a new name or argument).

The factory contract: ``Class(**kwargs)`` - plus ``config=`` the flight's
:class:`~matfly_core.loop.sim.FlightConfig` when ``Class`` has a parameter named ``config`` -
returns a block with the interface of its kind in :mod:`matfly_core.blocks`
(:class:`~matfly_core.blocks.VisionBlock`, :class:`~matfly_core.blocks.ReferenceBlock`,
:class:`~matfly_core.blocks.ControllerBlock`). A worker builds one block per spec (per spec
and configuration when ``Class`` takes ``config``) and flies it in every flight it gets: the
loop calls its ``reset()`` before each one. A run with a vision of your own keeps the
configuration's ``vision`` field at its default ("ground_truth"), so ``gains=default`` is the
tight-box set (range from the box height); give ``gains=`` for another.

Where the module must be: the client imports it and builds one block of each spec before
anything runs (a bad spec is a ValueError naming it and why), and every worker imports it
when the sweep starts. So it must be importable on the workers too: installed in their
environment, or its folder on their ``PYTHONPATH``. The workers of the local cluster start
with the client's ``sys.path`` and current folder: a ``mine.py`` in the folder the command
runs in is found. A class defined in a notebook or a script's ``__main__`` is not: put it
in a file.
"""
from __future__ import annotations

import ast
import importlib
import inspect
import re
from dataclasses import dataclass
from typing import Any, Callable, Mapping

__all__ = ["BlockSpec", "BLOCK_KEYS", "built_in_names", "check_plugins", "import_errors", "takes_config"]

#: the block keys of a grid: key -> the kind of block (``matfly_core.blocks.BLOCK_KINDS``)
BLOCK_KEYS = {"vision": "vision", "reference": "reference", "controller": "controller"}

_MODULE_RE = re.compile(r"^[A-Za-z_]\w*(\.[A-Za-z_]\w*)*$")
_SYNTAX = "module:Class[(key=value,...)]"


def built_in_names(kind: str) -> tuple[str, ...]:
    """The built-in values of a block key: the vision modes, or ``default`` (the book's block)."""
    if kind == "vision":
        from .block_data import VISION_MODES
        return tuple(VISION_MODES)
    return ("default",)


def _dotted(node: ast.AST) -> str | None:
    """``a.b.c`` of a Name / Attribute chain, else None."""
    if isinstance(node, ast.Name):
        return node.id
    if isinstance(node, ast.Attribute):
        head = _dotted(node.value)
        return None if head is None else f"{head}.{node.attr}"
    return None


def takes_config(factory: Callable) -> bool:
    """True when ``factory`` has a parameter named ``config`` (it gets the flight's FlightConfig)."""
    try:
        return "config" in inspect.signature(factory).parameters
    except (TypeError, ValueError):      # a builtin without a signature
        return False


@dataclass(frozen=True)
class BlockSpec:
    """A plug-in block: ``kind`` ("vision" | "reference" | "controller"), ``module``,
    ``factory`` (an attribute path in it) and ``kwargs`` ((name, literal) pairs, sorted)."""

    kind: str
    module: str
    factory: str
    kwargs: tuple = ()

    @classmethod
    def parse(cls, kind: str, text: str) -> "BlockSpec":
        """The spec ``module:Class[(key=value,...)]`` of a ``kind`` block; ValueError
        saying what is wrong and what is allowed (nothing is imported here)."""
        if kind not in BLOCK_KEYS.values():
            raise ValueError(f"unknown plug-in block kind {kind!r}; allowed: {', '.join(BLOCK_KEYS.values())}")
        allowed = f"allowed: {', '.join(built_in_names(kind))}, or a block of your own as {_SYNTAX}"
        text = str(text).strip()
        module, colon, rest = text.partition(":")
        module, rest = module.strip(), rest.strip()
        if not colon:
            what = "vision mode" if kind == "vision" else f"{kind} block"
            raise ValueError(f"unknown {what} {text!r}; {allowed}")
        if not _MODULE_RE.match(module) or not rest:
            raise ValueError(f"{text!r} is not a block of your own as {_SYNTAX} (e.g. mine:MyVision)")
        try:
            node = ast.parse(rest, mode="eval").body
        except SyntaxError:
            raise ValueError(f"{rest!r} is not Class or Class(key=value,...)") from None
        kwargs: dict[str, Any] = {}
        if isinstance(node, ast.Call):
            if node.args or any(k.arg is None for k in node.keywords):
                raise ValueError("give the arguments by name: Class(key=value,...)")
            for k in node.keywords:
                if k.arg == "config":
                    raise ValueError("'config' is not an argument to give: a Class with a config parameter gets "
                                     "the flight's FlightConfig")
                try:
                    kwargs[k.arg] = ast.literal_eval(k.value)
                except (ValueError, SyntaxError, TypeError):
                    raise ValueError(f"the value of {k.arg!r} is not a Python literal "
                                     "(a number, 'text', True, None, a list...)") from None
            node = node.func
        factory = _dotted(node)
        if factory is None:
            raise ValueError(f"{rest!r} is not Class or Class(key=value,...)")
        if module == "__main__":
            raise ValueError("the workers cannot import __main__ (a notebook, a script); put the block in a "
                             f"module file, e.g. mine.py, and name it mine:{factory}")
        return cls(kind, module, factory, tuple(sorted(kwargs.items())))

    @property
    def text(self) -> str:
        """The canonical spec: ``module:Class`` or ``module:Class(a=1,b='x')``."""
        args = ",".join(f"{k}={v!r}" for k, v in self.kwargs)
        return f"{self.module}:{self.factory}" + (f"({args})" if self.kwargs else "")

    def _where(self) -> str:
        return f"{self.kind} {self.text!r}"

    def load(self) -> Callable:
        """Import the module and return the factory (ValueError naming what failed)."""
        importlib.invalidate_caches()          # a module file written since the last import
        try:
            mod = importlib.import_module(self.module)
        except ModuleNotFoundError as exc:
            if exc.name is not None and (self.module == exc.name or self.module.startswith(exc.name + ".")):
                raise ValueError(f"{self._where()}: cannot import module {exc.name!r} (not found); the module "
                                 "must be importable: installed, on PYTHONPATH, or in the current folder") from None
            raise ValueError(f"{self._where()}: importing module {self.module!r} failed: "
                             f"{_one_line(exc)}") from None
        except Exception as exc:  # noqa: BLE001 - the user's module raised while importing
            raise ValueError(f"{self._where()}: importing module {self.module!r} failed: "
                             f"{_one_line(exc)}") from None
        obj: Any = mod
        for i, part in enumerate(self.factory.split(".")):
            if not hasattr(obj, part):
                owner = ".".join([self.module] + self.factory.split(".")[:i])
                where = getattr(mod, "__file__", None) if i == 0 else None
                raise ValueError(f"{self._where()}: {owner}{f' ({where})' if where else ''} has no "
                                 f"attribute {part!r}")
            obj = getattr(obj, part)
        if not callable(obj):
            raise ValueError(f"{self._where()}: {self.module}.{self.factory} is not a class or a function that "
                             f"makes the {self.kind} block (it is of type {type(obj).__name__})")
        return obj

    def build(self, config: Any = None, factory: Callable | None = None) -> Any:
        """A block of this spec for ``config`` (given to a factory that takes ``config``),
        checked against its interface (ValueError naming what failed or what it lacks)."""
        from .blocks import check_block
        factory = self.load() if factory is None else factory
        kwargs = dict(self.kwargs)
        if takes_config(factory):
            kwargs["config"] = config
        try:
            block = factory(**kwargs)
        except Exception as exc:  # noqa: BLE001 - the user's constructor raised
            call = self.text.split(":", 1)[1]
            raise ValueError(f"{self._where()}: {self.module}.{call} raised {_one_line(exc)}") from None
        try:
            check_block(block, self.kind)
        except ValueError as exc:
            raise ValueError(f"{self._where()}: {exc}") from None
        return block


def _one_line(exc: BaseException, limit: int = 300) -> str:
    text = " ".join(f"{type(exc).__name__}: {exc}".split())
    return text if len(text) <= limit else text[: limit - 3] + "..."


def check_plugins(runs: list) -> None:
    """Build one block of every plug-in spec of ``runs`` (``sweep.grid.Run``; a factory that
    takes ``config`` with the first run's) and check it; ValueError for the first bad one."""
    seen: set[tuple[str, str]] = set()
    for r in runs:
        for kind, text in getattr(r, "blocks", {}).items():
            if (kind, text) in seen:
                continue
            seen.add((kind, text))
            BlockSpec.parse(kind, text).build(r.config)


def import_errors(specs: Mapping[str, str] | list) -> list[str]:
    """What a process cannot import of the plug-in specs ``[(kind, text), ...]``: one line
    each (empty when it imports them all). Run on each worker when a sweep starts."""
    out = []
    for kind, text in (specs.items() if isinstance(specs, Mapping) else specs):
        try:
            BlockSpec.parse(kind, text).load()
        except ValueError as exc:
            out.append(str(exc))
    return out
