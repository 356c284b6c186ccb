"""Where large studies run: a Dask cluster (embedded or remote), or a plain loop in-process.

One engine serves the notebook studies (:mod:`ctlib.book.studies`, :mod:`ctlib.book.atlas`) and
the chunked large studies (:mod:`ctlib.large_study`):

* ``scheduler`` an address (``tcp://host:8786``), or the environment variable
  :data:`SCHEDULER_ENV`: the work is sent to that existing Dask cluster;
* otherwise an *embedded* :class:`distributed.LocalCluster` is started for the run and closed
  after it: ``workers`` processes (default: one per core), one thread each, listening on
  127.0.0.1 only, no dashboard.

A worker on another machine imports ctlib from its *own* installation (``pip install
"ctlib[book]"`` of the same version there): the tasks ship the function's name and its
arguments, never the library's code. :func:`worker_versions` reports what every worker runs.

The results never depend on the engine: every task is a pure function of its arguments
(an explicit seed, a chunk index, a notebook and its parameters), and the caller combines the
task results in task order, never in completion order.
"""

from __future__ import annotations

import contextlib
import logging
import os
from collections.abc import Callable, Iterable, Iterator, Sequence
from dataclasses import asdict, dataclass
from typing import Any

from ctlib.errors import ParameterError

__all__ = [
    "SCHEDULER_ENV",
    "EngineInfo",
    "check_workers",
    "dask_client",
    "default_workers",
    "map_ordered",
    "resolve_scheduler",
    "worker_versions",
]

#: Environment variable naming the scheduler address when ``--scheduler`` is not given.
SCHEDULER_ENV = "CTLIB_DASK_SCHEDULER"


@dataclass(frozen=True)
class EngineInfo:
    """What ran a study (recorded in the run's manifest).

    Attributes
    ----------
    kind : str
        ``"embedded"`` (a LocalCluster started for the run), ``"scheduler"`` (an existing
        cluster) or ``"local-loop"`` (no Dask: chunks one after another in this process).
    scheduler : str or None
        Scheduler address (``None`` for the local loop).
    n_workers, n_threads : int
        Workers connected when the run started and their threads in total.
    dask_version, distributed_version : str or None
        Versions on the submitting machine.
    """

    kind: str
    scheduler: str | None
    n_workers: int
    n_threads: int
    dask_version: str | None = None
    distributed_version: str | None = None

    def as_dict(self) -> dict[str, Any]:
        """The fields as a plain dict (JSON-ready)."""
        return asdict(self)


LOCAL_LOOP = EngineInfo("local-loop", None, 1, 1)


def default_workers() -> int:
    """Worker processes of an embedded cluster by default: the machine's cores."""
    return max(1, os.cpu_count() or 1)


def check_workers(workers: Any) -> int | None:
    """``workers`` (``None`` or an int >= 1), or ParameterError naming it."""
    if workers is None:
        return None
    if isinstance(workers, bool) or not isinstance(workers, int) or workers < 1:
        raise ParameterError(f"workers: got {workers!r}; an integer >= 1 is required")
    return int(workers)


def resolve_scheduler(scheduler: str | None = None) -> str | None:
    """The scheduler address: ``scheduler`` if given, else ``$CTLIB_DASK_SCHEDULER``, else None.

    Raises
    ------
    ParameterError
        An address that is not a non-empty string.
    """
    if scheduler is None:
        scheduler = os.environ.get(SCHEDULER_ENV) or None
        where = SCHEDULER_ENV
    else:
        where = "scheduler"
    if scheduler is None:
        return None
    if not isinstance(scheduler, str) or not scheduler.strip():
        raise ParameterError(
            f"{where}: got {scheduler!r}; expected a Dask scheduler address like tcp://host:8786"
        )
    return scheduler.strip()


def _distributed() -> Any:
    try:
        import distributed
    except ImportError:  # pragma: no cover - distributed is a dependency of ctlib[book]
        raise ParameterError(
            "scheduler/workers: running on Dask needs the 'distributed' package "
            '(pip install "ctlib[book]")'
        ) from None
    return distributed


@contextlib.contextmanager
def dask_client(
    scheduler: str | None = None,
    workers: int | None = None,
    *,
    use_env: bool = True,
    timeout_s: float = 30.0,
) -> Iterator[tuple[Any, EngineInfo]]:
    """A Dask client on ``scheduler``, or on an embedded LocalCluster of ``workers`` processes.

    Parameters
    ----------
    scheduler : str, optional
        Address of an existing scheduler (default: ``$CTLIB_DASK_SCHEDULER``; if neither, an
        embedded cluster is started). ``workers`` must then be None: the cluster has its own.
    workers : int, optional
        Worker processes of the embedded cluster (default :func:`default_workers`), one
        thread each.
    use_env : bool
        Whether ``$CTLIB_DASK_SCHEDULER`` stands in for a missing ``scheduler``.
    timeout_s : float
        How long to try to reach an existing scheduler. [s]

    Yields
    ------
    (distributed.Client, EngineInfo)
        The client (closed on exit, with the embedded cluster) and what it runs on.

    Raises
    ------
    ParameterError
        Bad ``workers``; both ``scheduler`` and ``workers``; a scheduler that cannot be
        reached within ``timeout_s`` (the message names the address).
    """
    workers = check_workers(workers)
    address = resolve_scheduler(scheduler) if (use_env or scheduler is not None) else None
    if address is not None and workers is not None:
        raise ParameterError(
            f"workers: got {workers} with scheduler {address}; an existing cluster has its own "
            "workers (drop --workers, or drop --scheduler for an embedded cluster)"
        )
    distributed = _distributed()
    import dask

    cluster = None
    if address is None:
        cluster = distributed.LocalCluster(
            n_workers=workers or default_workers(),
            threads_per_worker=1,
            processes=True,
            host="127.0.0.1",
            dashboard_address="127.0.0.1:0",  # the HTTP endpoints on localhost only
            silence_logs=logging.ERROR,
        )
        client = distributed.Client(cluster)
        kind, address = "embedded", cluster.scheduler_address
    else:
        try:
            client = distributed.Client(address, timeout=f"{float(timeout_s)}s")
        except (OSError, TimeoutError, ValueError) as exc:
            raise ParameterError(
                f"scheduler: cannot connect to the Dask scheduler at {address!r} "
                f"({type(exc).__name__}: {str(exc).strip().splitlines()[0] if str(exc) else ''})"
            ) from None
        kind = "scheduler"
    try:
        found = client.scheduler_info(n_workers=-1).get("workers", {})
        info = EngineInfo(
            kind,
            address,
            len(found),
            sum(int(w.get("nthreads", 1)) for w in found.values()),
            dask.__version__,
            distributed.__version__,
        )
        yield client, info
    finally:
        with contextlib.suppress(Exception):
            client.close(timeout=10)
        if cluster is not None:
            with contextlib.suppress(Exception):
                cluster.close(timeout=10)


def _versions() -> dict[str, Any]:
    """The ctlib version, Python and host of the process this runs in (a worker)."""
    import platform
    import socket

    import ctlib

    return {
        "host": socket.gethostname(),
        "ctlib_version": ctlib.__version__,
        "ctlib_file": ctlib.__file__,
        "python": platform.python_version(),
    }


def worker_versions(client: Any) -> dict[str, dict[str, Any]]:
    """The ctlib version, file, Python and host of every worker, keyed by worker address.

    Raises
    ------
    ParameterError
        A worker cannot import ctlib (it needs its own installation of the same version).
    """
    try:
        return dict(client.run(_versions))
    except Exception as exc:  # a worker without ctlib fails to unpickle the function
        raise ParameterError(
            "scheduler: a Dask worker cannot run ctlib (each worker imports ctlib from its own "
            f'installation: pip install "ctlib[book]" there): {type(exc).__name__}: {exc}'
        ) from None


def map_ordered(
    fn: Callable[..., Any],
    tasks: Sequence[tuple[Any, ...]],
    client: Any = None,
    *,
    max_in_flight: int | None = None,
    key_prefix: str = "ctlib-chunk",
) -> Iterable[Any]:
    """``fn(*task)`` for every task, yielded in task order, computed locally or on Dask.

    Without a client the tasks run one after another in this process. With a client at most
    ``max_in_flight`` tasks (default: twice the cluster's threads) are submitted at a time, so
    the results waiting to be combined stay bounded whatever the number of tasks.

    Parameters
    ----------
    fn : callable
        A module-level function (workers import it by name).
    tasks : sequence of tuple
        The positional arguments of each call.
    client : distributed.Client, optional
        Where to run (None: in-process loop).
    max_in_flight : int, optional
        Submitted, not yet yielded tasks at most.
    key_prefix : str
        Prefix of the Dask task keys.
    """
    if client is None:
        for task in tasks:
            yield fn(*task)
        return
    import uuid

    distributed = _distributed()
    if max_in_flight is None:
        threads = sum(
            int(w.get("nthreads", 1))
            for w in client.scheduler_info(n_workers=-1)["workers"].values()
        )
        max_in_flight = max(2, 2 * threads)
    token = uuid.uuid4().hex[:12]
    pending: dict[Any, int] = {}
    done: dict[int, Any] = {}
    queue = distributed.as_completed()
    submitted, following = 0, 0

    def submit_next() -> None:
        nonlocal submitted
        future = client.submit(
            fn, *tasks[submitted], key=f"{key_prefix}-{token}-{submitted}", pure=False
        )
        pending[future] = submitted
        queue.add(future)
        submitted += 1

    try:
        while submitted < len(tasks) and submitted < max_in_flight:
            submit_next()
        for future in queue:
            index = pending.pop(future)
            done[index] = future.result()
            future.release()
            while following in done:
                yield done.pop(following)
                following += 1
            # keep the window: in flight + waiting to be yielded <= max_in_flight
            while submitted < len(tasks) and (submitted - following) < max_in_flight:
                submit_next()
    finally:
        if pending:
            client.cancel(list(pending))
