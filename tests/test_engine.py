"""The compute engine (ctlib.engine): scheduler resolution, validation, ordered chunk maps."""

from __future__ import annotations

import socket
import time

import pytest

from ctlib import engine
from ctlib.errors import ParameterError


def test_scheduler_comes_from_the_argument_then_the_environment(monkeypatch):
    monkeypatch.delenv(engine.SCHEDULER_ENV, raising=False)
    assert engine.resolve_scheduler() is None
    monkeypatch.setenv(engine.SCHEDULER_ENV, "tcp://10.0.0.1:8786")
    assert engine.resolve_scheduler() == "tcp://10.0.0.1:8786"
    assert engine.resolve_scheduler(" tcp://h:1 ") == "tcp://h:1"
    with pytest.raises(ParameterError, match="scheduler"):
        engine.resolve_scheduler("  ")


@pytest.mark.parametrize("bad", [0, -2, 1.5, "2", True])
def test_bad_workers_refused(bad):
    with pytest.raises(ParameterError, match="workers"):
        engine.check_workers(bad)


def test_scheduler_and_workers_are_exclusive():
    with pytest.raises(ParameterError, match="workers: got 2 with scheduler"):
        with engine.dask_client("tcp://127.0.0.1:1", 2):
            pass


def test_unreachable_scheduler_is_one_clear_error():
    with socket.socket() as s:  # a free port nobody listens on
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    start = time.monotonic()
    with pytest.raises(
        ParameterError, match=f"cannot connect to the Dask scheduler at 'tcp://127.0.0.1:{port}'"
    ):
        with engine.dask_client(f"tcp://127.0.0.1:{port}", timeout_s=2):
            pass
    assert time.monotonic() - start < 30


def test_map_ordered_without_a_client_is_a_plain_loop():
    assert list(engine.map_ordered(pow, [(2, 3), (3, 2), (5, 0)])) == [8, 9, 1]
