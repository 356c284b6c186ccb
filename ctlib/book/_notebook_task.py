"""One study's notebook run as a Dask task (used by :func:`ctlib.book.studies.run_studies`).

The task runs on a worker, which may be another machine: it receives the notebook itself (not
a path), executes it with papermill in a child process in a private temporary folder, and
returns the executed notebook's text. The submitting process writes it into the run folder
(atomically), so the workers need no shared file system and never write into the run folder.

The child process (``python -m ctlib.book._notebook_task``) owns the Jupyter kernel, so a run
that is stopped (the run's stop :class:`distributed.Event` is set, the scheduler vanishes, or
the worker dies) ends the child and the child stops its kernel: nothing keeps running.
"""

from __future__ import annotations

import contextlib
import json
import os
import signal
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path
from typing import Any

__all__ = ["run_study_task"]

#: Exit status of the child: the notebook ran, a cell failed, it was stopped by a signal.
EXIT_COMPLETE, EXIT_FAILED = 0, 1
_POLL_S = 0.25


def _utc() -> str:
    from ctlib.book.studies import _now

    return _now()


def run_study_task(
    nb_text: str,
    parameters: dict[str, Any],
    cwd: str,
    stop_event: str,
    topic: str,
    index: int,
) -> dict[str, Any]:
    """Execute one notebook on this worker; return its status and the executed notebook.

    Parameters
    ----------
    nb_text : str
        The notebook (nbformat JSON) with its kernel metadata.
    parameters : dict
        Values injected by papermill after the ``parameters`` cell.
    cwd : str
        Working folder of the kernel if it exists on this worker (else a temporary folder).
    stop_event : str
        Name of the run's :class:`distributed.Event`; when set, the run stops.
    topic : str
        Event topic on which the task announces that it started.
    index : int
        Position of the study in the run's plan.

    Returns
    -------
    dict
        ``index``, ``status`` (``complete``, ``failed`` or ``interrupted``), ``notebook`` (the
        executed notebook's text, or the failed one's, or None), ``error`` (one line or None),
        ``worker``, ``host``, ``ctlib_version``, ``started_utc``, ``ended_utc``.
    """
    import socket

    from distributed import Event, get_worker

    import ctlib

    worker = get_worker()
    out: dict[str, Any] = {
        "index": index,
        "status": "interrupted",
        "notebook": None,
        "error": None,
        "worker": worker.address,
        "host": socket.gethostname(),
        "ctlib_version": ctlib.__version__,
        "started_utc": _utc(),
        "ended_utc": None,
    }
    event = Event(stop_event)
    if event.is_set():  # the run was stopped before this task started
        out["ended_utc"] = _utc()
        return out
    worker.log_event(topic, {"index": index, "worker": worker.address, "utc": out["started_utc"]})
    with tempfile.TemporaryDirectory(prefix="ctlib-study-") as tmp:
        src, final, err = Path(tmp, "in.ipynb"), Path(tmp, "out.ipynb"), Path(tmp, "error.txt")
        src.write_text(nb_text, encoding="utf-8")
        run_cwd = cwd if os.path.isdir(cwd) else tmp
        command = [sys.executable, "-m", "ctlib.book._notebook_task", str(src), str(final)]
        command += [json.dumps(parameters), run_cwd, str(err)]
        proc = subprocess.Popen(command, stdin=subprocess.DEVNULL)
        stopped = False
        while proc.poll() is None:
            try:
                stopped = bool(event.wait(timeout=_POLL_S))
            except Exception:  # the scheduler is gone: nobody will collect the result
                stopped = True
            if stopped:
                proc.terminate()
                try:
                    proc.wait(timeout=15)
                except subprocess.TimeoutExpired:
                    proc.kill()
                    proc.wait()
        code = proc.returncode
        out["ended_utc"] = _utc()
        if stopped:
            return out
        if code == EXIT_COMPLETE and final.exists():
            out.update(status="complete", notebook=final.read_text(encoding="utf-8"))
            return out
        failed = final.with_name("out.failed.ipynb")
        message = err.read_text(encoding="utf-8").strip() if err.exists() else ""
        out.update(
            status="failed",
            notebook=failed.read_text(encoding="utf-8") if failed.exists() else None,
            error=message or f"the notebook process ended with status {code}",
        )
        return out


def _watch_parent(parent: int) -> None:
    """Stop this process (and so its kernel) when its parent, the worker, is gone."""
    while os.getppid() == parent:
        time.sleep(0.5)
    os.kill(os.getpid(), signal.SIGTERM)


def main(argv: list[str]) -> int:
    """The child: execute ``argv = [in, out, parameters_json, cwd, error_file]``."""
    import nbformat

    from ctlib.book.studies import RunInterrupted, _execute_nb, _one_line, _stop_kernels

    src, final, params_json, cwd, err = argv
    received: list[int] = []

    def on_signal(signum: int, frame: Any) -> None:
        if not received:
            received.append(signum)
            _stop_kernels()
        raise RunInterrupted(signum)

    for sig in (signal.SIGINT, signal.SIGTERM):
        signal.signal(sig, on_signal)
    threading.Thread(target=_watch_parent, args=(os.getppid(),), daemon=True).start()
    nb = nbformat.read(src, as_version=4)
    try:
        _execute_nb(
            nb,
            Path(final),
            json.loads(params_json),
            cwd,
            stopped=lambda: received[0] if received else None,
        )
    except KeyboardInterrupt:
        return 128 + (received[0] if received else signal.SIGINT)
    except Exception as exc:
        with contextlib.suppress(OSError):
            Path(err).write_text(_one_line(exc) + "\n", encoding="utf-8")
        return EXIT_FAILED
    return EXIT_COMPLETE


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
