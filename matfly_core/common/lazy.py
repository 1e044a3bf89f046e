"""A package's face whose names are imported on first use (PEP 562), so that importing one
light submodule of the package does not pull in the heavy ones."""
from __future__ import annotations

import importlib
from typing import Any, Callable


def lazy_face(package: str, where: dict[str, str],
              namespace: dict[str, Any]) -> tuple[Callable[[str], Any], Callable[[], list[str]]]:
    """``(__getattr__, __dir__)`` for ``package`` (its ``__name__``): ``where`` maps each public
    name to the submodule that defines it; ``namespace`` is the package's ``globals()``, where
    a name is kept once imported."""
    def __getattr__(name: str) -> Any:
        if name not in where:
            raise AttributeError(f"module {package!r} has no attribute {name!r}")
        value = getattr(importlib.import_module(f".{where[name]}", package), name)
        namespace[name] = value
        return value

    def __dir__() -> list[str]:
        return sorted(set(namespace) | set(where))

    return __getattr__, __dir__
