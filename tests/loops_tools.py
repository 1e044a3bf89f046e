"""Shared by the tests of the compiled loops: the module built ahead of time, or skip (fail
under ``MATFLY_REQUIRE_AHEAD_OF_TIME=1``, as in CI, where ``make setup`` builds it)."""
from __future__ import annotations

import os

import pytest


def built_loops():
    """:func:`matfly_core.common.ahead_of_time.load`'s module, or skip (or fail, in CI)."""
    from matfly_core.common import ahead_of_time
    module = ahead_of_time.load()
    if module is None:
        why = f"the loops are not built ahead of time here (no matfly_core/{ahead_of_time.module_name()}.*)"
        if os.environ.get("MATFLY_REQUIRE_AHEAD_OF_TIME", "") == "1":
            pytest.fail(f"{why}, but MATFLY_REQUIRE_AHEAD_OF_TIME=1")
        pytest.skip(why)
    return module
