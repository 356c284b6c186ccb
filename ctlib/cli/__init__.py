"""Command line of ctlib: ``ctlib <command> ...`` (or ``python -m ctlib <command> ...``).

Commands
--------
evaluate    screening model at the reference, with ``name=value`` overrides
layout      coverage planner on a GeoJSON farm (see ``ctlib layout --help``)
studies     papermill runs of study matrices; ``studies execute|baseline`` for notebooks
atlas       execute the site atlas into the book's atlas pages
assess      one farm's report from its weather file and its fields (``ctlib assess --help``)

Each command is a module of this package with a ``main(argv)``; the CLI is the top layer and
imports the models and the book layer, never the reverse. Every failure is one line on stderr
and a non-zero exit status (1 for an error, 130 when interrupted by Ctrl-C, 143 by SIGTERM);
``--debug`` anywhere on the command line shows the traceback instead.
"""

from __future__ import annotations

import argparse
import importlib
import signal
import sys
from collections.abc import Callable, Sequence

#: command -> (module, function taking argv); modules are imported only when used.
COMMANDS: dict[str, tuple[str, str, str]] = {
    "evaluate": ("ctlib.cli.evaluate", "main", "screening model at the reference with overrides"),
    "layout": ("ctlib.cli.layout", "main", "coverage planner and time budget of a GeoJSON farm"),
    "studies": ("ctlib.cli.studies", "main", "papermill runs of study matrices (YAML)"),
    "atlas": ("ctlib.cli.atlas", "main", "execute the site atlas into the book's atlas pages"),
    "assess": ("ctlib.cli.assess", "main", "one farm's report from its weather file and fields"),
}


def one_line(exc: BaseException) -> str:
    """An exception as one line: ctlib's own errors by their message, others with their type."""
    from ctlib.errors import DataFileError, ParameterError

    if getattr(exc, "ename", None) is not None:  # papermill.PapermillExecutionError
        return f"a notebook cell failed: {exc.ename}: {' '.join(str(exc.evalue).split())}"
    text = " ".join(str(exc).split())
    if isinstance(exc, DataFileError | ParameterError) or type(exc).__name__ == "StudyRunError":
        return text
    return f"{type(exc).__name__}: {text}" if text else type(exc).__name__


def run_cli(
    func: Callable[[list[str]], int | None], prog: str, argv: Sequence[str] | None = None
) -> int:
    """Run ``func(argv)``; turn any failure into one line on stderr and an exit status.

    ``--debug`` (removed from ``argv`` before ``func`` sees it) re-raises instead, with the
    traceback. Usage errors of argparse keep their own message and status 2.
    """
    args = list(sys.argv[1:] if argv is None else argv)
    debug = "--debug" in args
    args = [a for a in args if a != "--debug"]
    try:
        return int(func(args) or 0)
    except SystemExit:
        raise
    except KeyboardInterrupt as exc:
        if debug:
            raise
        signum = int(getattr(exc, "signum", signal.SIGINT))
        name = "Ctrl-C" if signum == signal.SIGINT else signal.Signals(signum).name
        print(f"{prog}: interrupted ({name})", file=sys.stderr)
        return 128 + signum
    except Exception as exc:
        if debug:
            raise
        hint = "" if type(exc).__module__.startswith("ctlib") else " (--debug shows where)"
        print(f"{prog}: error: {one_line(exc)}{hint}", file=sys.stderr)
        return 1


def _dispatch(argv: list[str]) -> int:
    if not argv or argv[0] in ("-h", "--help") or argv[0] not in COMMANDS:
        parser = argparse.ArgumentParser(
            prog="ctlib", description="CableTract models (--debug: show tracebacks)"
        )
        parser.add_argument(
            "command",
            choices=sorted(COMMANDS),
            help="; ".join(f"{k}: {v[2]}" for k, v in sorted(COMMANDS.items())),
        )
        parser.parse_args(argv[:1] or ["--help"])
        return 2
    module_name, func, _ = COMMANDS[argv[0]]
    module = importlib.import_module(module_name)
    return int(getattr(module, func)(argv[1:]) or 0)


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of ``ctlib``; returns the exit status."""
    prog = "ctlib"
    args = list(sys.argv[1:] if argv is None else argv)
    if args and args[0] in COMMANDS:
        prog = f"ctlib {args[0]}"
    return run_cli(_dispatch, prog, args)
