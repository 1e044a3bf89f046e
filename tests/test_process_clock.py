"""The seconds since the process started (``common.process_clock``), against the parent's own
clock around a child process that sleeps a known time before asking."""
from __future__ import annotations

import os
import subprocess
import sys
import time
from pathlib import Path

import pytest

from matfly_core.common.process_clock import seconds_since_process_start

ROOT = Path(__file__).resolve().parents[1]


@pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="the process clock reads /proc")
def test_a_child_reports_its_age_within_the_parents_clock():
    code = ("import time; time.sleep(0.4)\n"
            "from matfly_core.common.process_clock import seconds_since_process_start as s\n"
            "print(s())\n")
    t0 = time.perf_counter()
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60,
                       env=os.environ | {"PYTHONPATH": str(ROOT)})
    wall = time.perf_counter() - t0
    assert r.returncode == 0, r.stderr
    age = float(r.stdout)
    assert 0.4 <= age <= wall + 0.02          # one 10 ms tick of slack on each clock


def test_this_process_is_older_than_a_moment_ago():
    a = seconds_since_process_start()
    if a is None:
        pytest.skip("no /proc on this system")
    time.sleep(0.05)
    b = seconds_since_process_start()
    assert b >= a + 0.03 and a > 0
