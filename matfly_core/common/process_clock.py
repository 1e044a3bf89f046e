"""How long this process has been running [s]: the time from the command to a moment in it.

Linux's own account: the process's start (``/proc/self/stat``, field 22, in clock ticks since
boot) against the time since boot (``/proc/uptime``); its resolution is one clock tick
(10 ms). Elsewhere there is no such account and the answer is None.
"""
from __future__ import annotations

import os
from typing import Optional

__all__ = ["seconds_since_process_start"]


def seconds_since_process_start() -> Optional[float]:
    """Seconds since this process started (interpreter start-up included), or None where the
    system does not say (no ``/proc``)."""
    try:
        with open("/proc/self/stat", "rb") as f:
            stat = f.read()
        with open("/proc/uptime", "rb") as f:
            uptime = float(f.read().split()[0])
        fields = stat[stat.rindex(b")") + 2:].split()   # the fields after the command's name
        start_ticks = int(fields[19])                     # field 22 of the whole line
        return max(0.0, uptime - start_ticks / os.sysconf("SC_CLK_TCK"))
    except (OSError, ValueError, IndexError):
        return None
