"""The files drawn from a whole flight (``trajectory.png``, ``replay.html``), in a process of
their own started when the flight starts.

Both need the finished log, so they cannot be written while the drone flies; what they cost
is mostly Python (matplotlib draws the figure, MeshCat packs the meshes), which on one
interpreter would take turns with everything else. :class:`AfterFlightFiles` starts a child
(forked before the flight's threads start, :mod:`matfly_core.common.spawned`) as the flight begins: it imports matplotlib and the viewer
on another core while the loop flies, then draws both files from the log it is handed at the
end, while the parent closes the recordings and writes ``log.npz``. A command that flies once
(``fly``) starts it earlier still (:func:`prestart`, before the scenario is loaded), so that its
imports run while the flight is set up. Inside a daemonic process
(a Dask worker), where no child may be started, the same functions run in this process.

A drawing that fails raises :class:`AfterFlightError`, one line naming the file and the error.
"""
from __future__ import annotations

import multiprocessing
import os
import signal
from pathlib import Path
from typing import Any

from ..common.spawned import CONTEXT, start_child

__all__ = ["AfterFlightFiles", "AfterFlightError", "PLOT_FILE", "REPLAY_FILE", "prestart", "discard_prestarted"]

PLOT_FILE = "trajectory.png"
REPLAY_FILE = "replay.html"


class AfterFlightError(OSError):
    """A file drawn after the flight failed (an OSError: the command line prints one line)."""


def _draw(folder: Path, result: Any, scene: Any) -> None:
    """Write the plot (``result`` not None) and the replay (``scene`` not None) into ``folder``."""
    from .flight_outputs import draw_replay, plot_trajectory
    if result is not None:
        _named(PLOT_FILE, plot_trajectory, result, folder / PLOT_FILE)
    if scene is not None:
        _named(REPLAY_FILE, draw_replay, scene, folder / REPLAY_FILE)


def _named(name: str, draw: Any, *args: Any) -> None:
    try:
        draw(*args)
    except Exception as exc:
        raise AfterFlightError(f"{name} could not be drawn: {type(exc).__name__}: {' '.join(str(exc).split())}") \
            from exc


def _child(jobs: Any, parent: int, replay: bool = True) -> None:
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)      # not the parent's clean-up handler (forked)       # the parent stops it
    import matplotlib.figure  # noqa: F401  - warm while the drone flies
    from . import flight_outputs  # noqa: F401
    if replay:                                         # MeshCat: only for the replay
        from ..rendering import viewer  # noqa: F401
    while not jobs.poll(1.0):
        if os.getppid() != parent:                      # the flight's process is gone
            return
    try:
        job = jobs.recv()
    except EOFError:
        return
    if job is None:
        return
    try:
        folder, plot, scene = job
        _draw(Path(folder), plot, scene)
        jobs.send(("ok", ""))
    except AfterFlightError as exc:
        jobs.send(("error", str(exc)))
    except BaseException as exc:  # noqa: BLE001 - reported to the parent
        jobs.send(("error", f"{type(exc).__name__}: {exc}"))


#: the drawing process started ahead of its flight (:func:`prestart`): (process, pipe, plot, replay)
_PRESTARTED: tuple | None = None


def prestart(plot: bool = True, replay: bool = True) -> None:
    """Start the drawing process now, ahead of the flight (a command that flies once: its
    imports then run while the flight is set up); the next :class:`AfterFlightFiles` asking
    for the same files takes it. Nothing where no process may be started or no file is asked
    for. A process no flight takes stops with this one, having drawn nothing."""
    global _PRESTARTED
    if not (plot or replay) or multiprocessing.current_process().daemon:
        return
    _discard(_PRESTARTED)
    pipe, child_end = CONTEXT.Pipe(duplex=True)
    proc = start_child(_child, (child_end, os.getpid(), bool(replay)), "matfly-after-flight")
    child_end.close()
    _PRESTARTED = (proc, pipe, bool(plot), bool(replay))


def _discard(started: tuple | None) -> None:
    if started is not None:
        proc, pipe = started[:2]
        proc.terminate()
        proc.join()
        pipe.close()


def discard_prestarted() -> None:
    """Stop the drawing process :func:`prestart` started if no flight took it (it has drawn nothing)."""
    global _PRESTARTED
    started, _PRESTARTED = _PRESTARTED, None
    _discard(started)


def _take_prestarted(plot: bool, replay: bool) -> tuple | None:
    """(process, pipe) started by :func:`prestart` for the same files; None otherwise (one
    started for other files is stopped)."""
    global _PRESTARTED
    started, _PRESTARTED = _PRESTARTED, None
    if started is None:
        return None
    if started[2:] == (plot, replay) and started[0].is_alive():
        return started[0], started[1]
    _discard(started)
    return None


class AfterFlightFiles:
    """Draw ``trajectory.png`` (``plot``) and ``replay.html`` (``replay``) of a flight into
    ``folder``: :meth:`start` as the flight starts, :meth:`submit` its result when it ends,
    :meth:`wait` for the files; :meth:`cancel` when the flight failed."""

    def __init__(self, folder: str | Path, plot: bool, replay: bool, in_process: bool = True) -> None:
        self.folder, self.plot, self.replay = Path(folder), bool(plot), bool(replay)
        self._proc = self._pipe = None
        self._job: tuple | None = None
        if (self.plot or self.replay) and in_process and not multiprocessing.current_process().daemon:
            taken = _take_prestarted(self.plot, self.replay)
            if taken is not None:
                self._proc, self._pipe = taken
            else:
                self._pipe, child_end = CONTEXT.Pipe(duplex=True)
                self._proc = start_child(_child, (child_end, os.getpid(), self.replay), "matfly-after-flight")
                child_end.close()

    @property
    def drawing(self) -> bool:
        """True while a drawing process of its own runs beside the flight."""
        return self._proc is not None

    @classmethod
    def start(cls, folder: str | Path, plot: bool = True, replay: bool = True) -> "AfterFlightFiles":
        """Start the drawing process for ``folder`` (none when neither file is asked for)."""
        return cls(folder, plot, replay)

    def submit(self, result: Any) -> None:
        """Hand the finished flight ``result`` (a FlightResult) to the drawing: the log,
        config and summary for the plot, the :class:`~.flight_outputs.ReplayScene` for the
        replay (taken here, where the scenario is)."""
        from .flight_outputs import FlightResult, replay_scene
        plot = FlightResult(result.config, result.log, dict(result.summary), None) if self.plot else None
        scene = replay_scene(result) if self.replay else None
        self._job = (plot, scene)
        if self._proc is not None:
            self._pipe.send((str(self.folder),) + self._job)

    def wait(self) -> None:
        """Wait until both files are written; AfterFlightError naming the one that failed."""
        if self._job is None:
            if self.plot or self.replay:
                raise RuntimeError("AfterFlightFiles.wait() before submit()")
            return
        if self._proc is None:
            _draw(self.folder, *self._job)
            return
        try:
            status, text = self._pipe.recv()
        except EOFError:
            status, text = "error", f"the drawing process ended (exit code {self._proc.exitcode})"
        finally:
            self._proc.join()
            self._pipe.close()
            self._proc = None
        if status != "ok":
            raise AfterFlightError(text)

    def cancel(self) -> None:
        """Stop the drawing process without drawing (the flight failed)."""
        if self._proc is not None:
            try:
                self._pipe.send(None)
            except OSError:
                pass
            self._proc.join(timeout=5.0)
            if self._proc.is_alive():
                self._proc.kill()
                self._proc.join()
            self._pipe.close()
            self._proc = None
