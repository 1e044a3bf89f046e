"""The kernel client that runs the notebooks (grading, the website): jupyter_client's
asyncio client with channels that never miss a message already waiting.

Why: libzmq signals a socket's readiness on an edge-triggered file descriptor, and every
send or receive on the socket may consume that edge; whoever does one must then re-read
``ZMQ_EVENTS``. ``zmq.asyncio`` does so for the operations that go through it. But
jupyter_client's message packer (the object that serialises, signs and sends each message)
sends on an asyncio socket through a plain (blocking) shadow of it, outside that bookkeeping - and nbclient sends on the shell channel while it waits
for a cell's reply on the same channel: its stand-in for an ipywidgets ``Output`` widget
returns every output a slider cell draws into it (``comm_msg`` "update"). When the cell's
``execute_reply`` reaches the socket during one of those sends, the edge is gone, the wait
never wakes, and the run stalls with the kernel idle until the cell timeout (upstream:
jupyter/nbclient#312, jupyter/jupyter_client#1059). Measured on a notebook of 150 slider
cells: 6 stalls in 302 cells with the stock channels, the reply waiting in the socket each
time; none in 453 cells with these.

So the channels here

* send through the asyncio socket itself (after an immediate send it re-reads the events
  and wakes a waiting poll), and
* wait in slices of :data:`RECHECK_S` seconds, each slice a fresh poll that reads the
  socket's events first: no lost wake-up, from any cause, delays a message by more than that.
"""
from __future__ import annotations

import logging
import time
import typing as t
from queue import Empty

from jupyter_client.asynchronous import AsyncKernelClient
from jupyter_client.channels import AsyncZMQSocketChannel
from traitlets import Type

__all__ = ["NotebookKernelClient", "WakeSafeChannel", "kernel_manager", "RECHECK_S", "CLIENT_CLASS"]

#: longest a waiting channel goes without re-reading its socket's events (s)
RECHECK_S = 1.0
#: dotted name for ``KernelManager(client_class=...)``
CLIENT_CLASS = f"{__name__}.NotebookKernelClient"

_log = logging.getLogger(__name__)


class _AsyncSocketStream:
    """What the message packer writes to: hands the frames to the asyncio socket, so the
    send goes through pyzmq's event bookkeeping instead of around it."""

    def __init__(self, socket) -> None:
        self.socket = socket

    def send_multipart(self, frames: list, copy: bool = True, **kwargs: t.Any) -> None:
        done = self.socket.send_multipart(frames, copy=copy, **kwargs)   # sent now unless the queue is full
        done.add_done_callback(_report_failed_send)


def _report_failed_send(future) -> None:
    if not future.cancelled() and future.exception() is not None:
        _log.error("a message to the kernel was not sent: %s", future.exception())


class WakeSafeChannel(AsyncZMQSocketChannel):
    """An asyncio kernel channel whose sends go through the asyncio socket and whose waits
    re-read the socket's events at least every :data:`RECHECK_S` seconds. Built as
    jupyter_client builds its channels: ``(socket, packer, loop)``, the packer being the
    client's message serialiser and signer."""

    def __init__(self, socket: t.Any, packer: t.Any, loop: t.Any = None) -> None:
        super().__init__(socket, packer, loop)
        self._packer = packer

    def send(self, msg: dict[str, t.Any]) -> None:
        """Send ``msg`` (a message dict) to the kernel."""
        assert self.socket is not None
        self._packer.send(_AsyncSocketStream(self.socket), msg)

    async def get_msg(self, timeout: float | None = None) -> dict[str, t.Any]:  # type:ignore[override]
        """The next message; ``queue.Empty`` when none arrives within ``timeout`` seconds
        (None: wait for ever)."""
        assert self.socket is not None
        deadline = None if timeout is None else time.monotonic() + timeout
        while True:
            left = RECHECK_S if deadline is None else max(0.0, min(RECHECK_S, deadline - time.monotonic()))
            if await self.socket.poll(int(left * 1000)):      # each poll reads the events first
                return await self._recv()
            if deadline is not None and time.monotonic() >= deadline:
                raise Empty


class NotebookKernelClient(AsyncKernelClient):
    """``AsyncKernelClient`` with :class:`WakeSafeChannel` for shell, IOPub, stdin and control."""

    shell_channel_class = Type(WakeSafeChannel)  # type:ignore[assignment]
    iopub_channel_class = Type(WakeSafeChannel)  # type:ignore[assignment]
    stdin_channel_class = Type(WakeSafeChannel)  # type:ignore[assignment]
    control_channel_class = Type(WakeSafeChannel)  # type:ignore[assignment]


def kernel_manager(socket_dir: str):
    """A kernel manager for one notebook run: a Python 3 kernel whose channels are Unix
    sockets in ``socket_dir`` (a folder of the run's own: no TCP port to share with other
    kernels starting at the same time), spoken to by :class:`NotebookKernelClient`."""
    import os
    from jupyter_client.manager import AsyncKernelManager
    return AsyncKernelManager(kernel_name="python3", transport="ipc", ip=os.path.join(socket_dir, "k"),
                              client_class=CLIENT_CLASS)
