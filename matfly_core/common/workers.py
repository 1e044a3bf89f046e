"""Process pools for the frame-by-frame jobs (acquisition, auto-labelling).

The job's shared state lives in a module-level dict of the calling module (set before the
pool starts, read by the workers). :func:`worker_pool` gives a pool whose workers see it:

* **fork** when this process runs no other thread: cheap, the workers inherit the dict;
* **spawn** otherwise, and the dict is sent to every worker by pickle through ``init``.
  Forking a process that runs other threads - a Jupyter kernel does (its I/O and heartbeat
  threads) - can leave a lock held forever in the child.

OpenCV's own thread pool is shrunk to one thread while the pool runs: a child forked while
OpenCV's worker threads exist inherits a pool whose threads are gone, and its first parallel
OpenCV call (or ``cv2.setNumThreads``) then waits for them forever. The workers are the
parallelism anyway. Both start methods give the same results: every item of these jobs
depends only on its index and the seed.

A worker ends when its parent dies, however it dies (``kill -9``, a crashed kernel): on
Linux the kernel sends it SIGKILL (``prctl(PR_SET_PDEATHSIG)``, set first thing in the
worker), elsewhere a watchdog thread checks the parent's pid once a second. Without it an
orphaned worker renders or labels on until it next writes to the dead parent's pipe.
"""
from __future__ import annotations

import contextlib
import ctypes
import multiprocessing as mp
import os
import signal
import sys
import threading
import time
from typing import Callable, Iterator, Optional

__all__ = ["worker_pool", "end_with_parent"]

_PR_SET_PDEATHSIG = 1          # <linux/prctl.h>


def _watch_parent(parent_pid: int, period_s: float) -> None:
    while os.getppid() == parent_pid:
        time.sleep(period_s)
    os._exit(1)


def end_with_parent(parent_pid: int, period_s: float = 1.0) -> None:
    """Make this process end when process ``parent_pid`` (its parent) dies: Linux's
    parent-death signal (SIGKILL), else a daemon thread polling ``os.getppid()`` every
    ``period_s`` seconds. Ends the process at once if the parent is already gone."""
    if sys.platform.startswith("linux"):
        try:
            libc = ctypes.CDLL(None, use_errno=True)
            ok = libc.prctl(_PR_SET_PDEATHSIG, int(signal.SIGKILL), 0, 0, 0) == 0
        except (OSError, AttributeError):
            ok = False
        if ok:
            if os.getppid() != parent_pid:      # it died before the signal was armed
                os._exit(1)
            return
    threading.Thread(target=_watch_parent, args=(parent_pid, period_s), daemon=True,
                     name="end-with-parent").start()


def _start_worker(parent_pid: int, init: Optional[Callable[[dict], None]], state: Optional[dict]) -> None:
    """Pool initializer: tie the worker to its parent, then (spawn) hand it the state."""
    end_with_parent(parent_pid)
    if init is not None:
        init(state)


@contextlib.contextmanager
def worker_pool(n_workers: int, init: Callable[[dict], None], state: dict) -> Iterator:
    """A ``multiprocessing`` pool of ``n_workers`` processes whose workers see ``state``;
    ``init(state)`` (a module-level function that fills the caller's dict) runs in each
    spawned worker. OpenCV runs single-threaded in this process until the pool closes.
    The workers end when this process dies (:func:`end_with_parent`); use the pool from
    the thread that made it (Linux signals a worker when that thread ends)."""
    import cv2
    prev = cv2.getNumThreads()
    cv2.setNumThreads(1)
    try:
        me = os.getpid()
        if threading.active_count() == 1 and "fork" in mp.get_all_start_methods():
            pool = mp.get_context("fork").Pool(n_workers, initializer=_start_worker, initargs=(me, None, None))
        else:
            pool = mp.get_context("spawn").Pool(n_workers, initializer=_start_worker,
                                                initargs=(me, init, dict(state)))
        with pool:
            yield pool
    finally:
        cv2.setNumThreads(prev)
