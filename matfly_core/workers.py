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
"""
from __future__ import annotations

import contextlib
import multiprocessing as mp
import threading
from typing import Callable, Iterator

__all__ = ["worker_pool"]


@contextlib.contextmanager
def worker_pool(n_workers: int, init: Callable[[dict], None], state: dict) -> Iterator:
    """A ``multiprocessing`` pool of ``n_workers`` processes whose workers see ``state``;
    ``init(state)`` (a module-level function that fills the caller's dict) runs in each
    spawned worker. OpenCV runs single-threaded in this process until the pool closes."""
    import cv2
    prev = cv2.getNumThreads()
    cv2.setNumThreads(1)
    try:
        if threading.active_count() == 1 and "fork" in mp.get_all_start_methods():
            pool = mp.get_context("fork").Pool(n_workers)
        else:
            pool = mp.get_context("spawn").Pool(n_workers, initializer=init, initargs=(dict(state),))
        with pool:
            yield pool
    finally:
        cv2.setNumThreads(prev)
