"""The command line's argument types, light (argparse only): one-line errors, counts that
are checked instead of clamped, lists of whole numbers."""
from __future__ import annotations

import argparse

__all__ = ["OneLineParser", "int_at_least", "int_list"]


class OneLineParser(argparse.ArgumentParser):
    """An ArgumentParser whose errors are one line, ``error: ...``, naming the command's
    ``--help`` (instead of the usage block)."""

    def error(self, message: str) -> "typing.NoReturn":  # noqa: F821
        text = " ".join(str(message).split())
        self.exit(2, f"error: {text} (see {self.prog} --help)\n")


def int_at_least(low: int, what: str = "a whole number"):
    """An argparse ``type``: an int >= ``low`` (a count out of range is an error, not a clamp)."""
    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected {what} >= {low}, got {text!r}") from None
        if value < low:
            raise argparse.ArgumentTypeError(f"expected {what} >= {low}, got {value}")
        return value
    parse.__name__ = f"int >= {low}"
    return parse


def int_list(text: str, option: str) -> list[int]:
    """Comma-separated whole numbers (``"2,3,4"``); ValueError naming ``option`` and the bad item."""
    items = [s.strip() for s in str(text).split(",") if s.strip()]
    if not items:
        raise ValueError(f"{option} {text!r}: give whole numbers separated by commas, e.g. 2,3,4")
    out = []
    for s in items:
        try:
            out.append(int(s))
        except ValueError:
            raise ValueError(f"{option} {text!r}: {s!r} is not a whole number (give e.g. 2,3,4)") from None
    return out
