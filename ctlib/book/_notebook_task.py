"""The child process of one study's notebook run (``python -m ctlib.book._notebook_task``).

:func:`ctlib.book.studies.run_study_task` (the Dask task) starts it in a private temporary
folder. The child owns the Jupyter kernel: on SIGTERM or SIGINT (the run was stopped) or when
its parent, the worker, is gone, it stops the kernel and exits.
"""

from __future__ import annotations

import contextlib
import json
import os
import signal
import sys
import threading
import time
from pathlib import Path
from typing import Any

#: Exit status of the child: the notebook ran, a cell failed (else 128 + the signal).
EXIT_COMPLETE, EXIT_FAILED = 0, 1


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
