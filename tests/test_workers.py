"""Worker processes end with their parent (matfly_core.common.workers.worker_pool).

Independent reference: the kernel's process table (/proc). A parent process starts a pool
whose workers sit in long jobs, then is killed with SIGKILL (no clean-up runs); its
workers must be gone within a few seconds instead of running on, orphaned.
"""
from __future__ import annotations

import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest

pytestmark = pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="needs /proc (Linux)")

PARENT = textwrap.dedent("""
    import os, sys, threading, time
    from matfly_core.common.workers import worker_pool

    STATE = {}

    def init(state):
        STATE.update(state)

    def long_job(i):
        time.sleep(60)                 # far longer than the test waits
        return i

    if __name__ == "__main__":
        if sys.argv[1] == "spawn":     # another thread running: worker_pool spawns
            threading.Thread(target=time.sleep, args=(120,), daemon=True).start()
        with worker_pool(2, init, {"x": 1}) as pool:
            res = pool.map_async(long_job, range(2), chunksize=1)
            time.sleep(1.0 if sys.argv[1] == "fork" else 4.0)    # the workers are up and busy
            print("ready", flush=True)
            res.get()
""")


def _state(pid: int) -> str | None:
    """The process's state letter (R, S, Z, ...), None when there is no such process."""
    try:
        stat = Path(f"/proc/{pid}/stat").read_text()
    except (FileNotFoundError, ProcessLookupError):
        return None
    return stat.rsplit(")", 1)[1].split()[0]


def _children(pid: int) -> list[int]:
    out = []
    for d in os.listdir("/proc"):
        if d.isdigit():
            try:
                fields = Path(f"/proc/{d}/stat").read_text().rsplit(")", 1)[1].split()
            except OSError:
                continue
            if int(fields[1]) == pid:
                out.append(int(d))
    return out


@pytest.mark.parametrize("start", ["fork", "spawn"])
def test_workers_end_when_their_parent_is_killed(start, tmp_path):
    script = tmp_path / "parent.py"
    script.write_text(PARENT)
    parent = subprocess.Popen([sys.executable, str(script), start], stdout=subprocess.PIPE, text=True)
    workers: list[int] = []
    try:
        assert parent.stdout.readline().strip() == "ready"
        workers = [p for p in _children(parent.pid) if _state(p) not in (None, "Z")]
        assert len(workers) >= 2, workers              # the pool's workers (spawn: + its tracker)
        parent.send_signal(signal.SIGKILL)
        parent.wait(timeout=10)
        deadline = time.monotonic() + 5.0
        alive = workers
        while alive and time.monotonic() < deadline:
            time.sleep(0.1)
            alive = [p for p in workers if _state(p) not in (None, "Z")]
        assert not alive, f"workers {alive} outlived their parent"
    finally:                                           # never leave a sleeper behind
        if parent.poll() is None:
            workers += _children(parent.pid)
            parent.kill()
            parent.wait(timeout=10)
        for p in workers:
            if _state(p) not in (None, "Z"):
                os.kill(p, signal.SIGKILL)
