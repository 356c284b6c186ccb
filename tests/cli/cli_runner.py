"""Run ``ctlib ARGS`` in the test process and report it as a real process would."""

from __future__ import annotations

import io
import logging
import subprocess
import warnings

import pytest

from ctlib.cli import main


def ctlib_here(capsys: pytest.CaptureFixture[str], *args: str) -> subprocess.CompletedProcess:
    """``ctlib ARGS`` run by ``main`` in this process, reported as ``subprocess.run`` reports a real ``python -m ctlib``.

    The exit status is ``main``'s return value or its ``SystemExit`` code (argparse's usage
    errors). What a real process would add to its stderr is added here too: every warning
    Python's default filters show, and every log record of level WARNING or above (pytest
    captures both in this process, so they would otherwise go unseen).
    """
    capsys.readouterr()  # drop what the test printed before
    logged = io.StringIO()
    handler = logging.StreamHandler(logged)
    handler.setLevel(logging.WARNING)
    root = logging.getLogger()
    before = list(root.handlers)
    root.addHandler(handler)
    try:
        with warnings.catch_warnings(record=True) as caught:
            warnings.resetwarnings()
            warnings.simplefilter("always")  # then the filters of a plain interpreter
            for category in (
                DeprecationWarning,
                PendingDeprecationWarning,
                ImportWarning,
                ResourceWarning,
            ):
                warnings.simplefilter("ignore", category)
            try:
                status = main(list(args))
            except SystemExit as exc:
                status = exc.code
    finally:
        for added in set(root.handlers) - set(before):  # ours, and any a command configured
            root.removeHandler(added)
    out, err = capsys.readouterr()
    err += "".join(f"{w.filename}:{w.lineno}: {w.category.__name__}: {w.message}\n" for w in caught)
    err += logged.getvalue()
    return subprocess.CompletedProcess(["ctlib", *args], status, out, err)
