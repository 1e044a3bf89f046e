"""The notebook runner under grading and the website: its kernel channels never sit on a
message that has arrived, and a cell that runs too long stops the run at once with the
notebook and the cell named.

The channel tests build the race that stalled runs of slider cells, deterministically: the
client waits for a reply on its shell socket; the reply reaches the socket; before the
event loop looks again, the client sends on the same socket (as nbclient's stand-in for an
``Output`` widget does), and that send consumes the socket's edge-triggered wake-up. The
independent witness is jupyter_client's own channel in the same scenario: it only gets the
reply when its poll times out, so the scenario does lose the wake-up.
"""
from __future__ import annotations

import asyncio
import time
from pathlib import Path

import nbformat
import pytest
import zmq
import zmq.asyncio
from jupyter_client.channels import AsyncZMQSocketChannel
from jupyter_client import session as jc_messages

from matfly_core.teaching.kernel_client import RECHECK_S, NotebookKernelClient, WakeSafeChannel, kernel_manager
from matfly_core.teaching.notebooks import execute_notebook

WAIT_S = 3.0            # the client's own limit for the reply (s)


async def _reply_wait(channel_class, send_while_waiting, address: str) -> tuple[str, float]:
    """(type of the message the client got, seconds it took after the reply had arrived)."""
    ctx = zmq.asyncio.Context()
    kernel_side = ctx.socket(zmq.ROUTER)
    kernel_side.bind(address)
    kernel = zmq.Socket.shadow(kernel_side.underlying)            # the kernel, blocking
    client_socket = ctx.socket(zmq.DEALER)
    client_socket.connect(address)
    packer = jc_messages.Session(key=b"matfly")
    channel = channel_class(client_socket, packer)
    try:
        channel.send(packer.msg("execute_request", {"code": "1"}))
        ident = kernel.recv_multipart()[0]
        waiting = asyncio.ensure_future(channel.get_msg(timeout=WAIT_S))
        await asyncio.sleep(0.05)                                  # the wait is set up: nothing to read yet
        kernel.send_multipart([ident] + packer.serialize(packer.msg("execute_reply", {"status": "ok"})))
        time.sleep(0.01)                                           # past libzmq's command throttle (~1 ms)
        send_while_waiting(channel, packer)                        # no await: the loop has not looked yet
        t0 = time.monotonic()
        msg = await waiting
        return msg["msg_type"], time.monotonic() - t0
    finally:
        kernel_side.close(linger=0)
        client_socket.close(linger=0)
        ctx.term()


def _widget_update(channel, packer) -> None:
    """What nbclient's Output-widget stand-in sends: a comm_msg through the channel."""
    channel.send(packer.msg("comm_msg", {"comm_id": "output", "data": {"method": "update", "state": {}}}))


def _raw_send(channel, packer) -> None:
    """A send on the socket that goes around the channel (the packer sends on the socket itself)."""
    packer.send(channel.socket, packer.msg("comm_msg", {"comm_id": "output", "data": {}}))


def test_the_scenario_loses_the_wake_up_with_jupyter_clients_own_channel():
    kind, seconds = asyncio.run(_reply_wait(AsyncZMQSocketChannel, _widget_update, "inproc://stock"))
    assert kind == "execute_reply"
    assert seconds > WAIT_S - 0.5, f"the stock channel got the reply after {seconds:.2f} s: the race did not happen"


def test_a_send_through_the_channel_while_it_waits_does_not_delay_the_reply():
    kind, seconds = asyncio.run(_reply_wait(WakeSafeChannel, _widget_update, "inproc://send"))
    assert kind == "execute_reply"
    assert seconds < 0.5, f"the reply waited {seconds:.2f} s in the socket"        # well under RECHECK_S too


def test_a_wake_up_lost_elsewhere_delays_a_message_by_one_recheck_at_most():
    kind, seconds = asyncio.run(_reply_wait(WakeSafeChannel, _raw_send, "inproc://raw"))
    assert kind == "execute_reply"
    assert seconds < RECHECK_S + 0.5 < WAIT_S - 0.5, f"the reply waited {seconds:.2f} s in the socket"


def test_get_msg_times_out_when_nothing_comes():
    async def wait() -> float:
        ctx = zmq.asyncio.Context()
        sock = ctx.socket(zmq.DEALER)
        sock.connect("inproc://nobody")
        channel = WakeSafeChannel(sock, jc_messages.Session(key=b"matfly"))
        t0 = time.monotonic()
        try:
            with pytest.raises(Exception) as err:
                await channel.get_msg(timeout=1.5)
            assert err.type.__name__ == "Empty"
            with pytest.raises(Exception):
                await channel.get_msg(timeout=0)                   # a look, no wait
            return time.monotonic() - t0
        finally:
            sock.close(linger=0)
            ctx.term()
    assert 1.4 < asyncio.run(wait()) < 2.5


def test_the_runners_kernels_speak_through_the_wake_safe_channels(tmp_path):
    client = kernel_manager(str(tmp_path)).client()
    assert isinstance(client, NotebookKernelClient)
    for name in ("shell", "iopub", "stdin", "control"):
        assert issubclass(getattr(client, f"{name}_channel_class"), WakeSafeChannel), name


def test_a_cell_over_the_limit_stops_the_run_naming_the_notebook_and_the_cell(tmp_path):
    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_markdown_cell("# waits"), nbformat.v4.new_code_cell("x = 1"),
                nbformat.v4.new_code_cell("import time\ntime.sleep(60)  # longer than the limit"),
                nbformat.v4.new_code_cell("y = 2")]
    t0 = time.monotonic()
    run = execute_notebook(nb, tmp_path, timeout_s=3, name="07_waits.ipynb")
    elapsed = time.monotonic() - t0
    assert run.stopped is not None
    cell = nb.cells[2]
    assert run.stopped.startswith(f"07_waits.ipynb: cell 2 (id {cell.id}: 'import time')"), run.stopped
    assert "still running after 3 s, the limit per cell in test mode" in run.stopped
    assert run.nb.cells[3].execution_count is None                 # nothing ran after it
    assert elapsed < 30, f"the run took {elapsed:.0f} s to stop"


def test_a_bad_limit_is_refused(tmp_path):
    with pytest.raises(ValueError, match="positive number of seconds, got 0"):
        execute_notebook(nbformat.v4.new_notebook(), Path(tmp_path), timeout_s=0)
