"""``ctlib studies``: papermill runs of study matrices, and the notebook execute/baseline helpers."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence

from ctlib.book.studies import baseline, execute, run_studies


def add_engine_options(parser: argparse.ArgumentParser) -> None:
    """The ``--workers`` and ``--scheduler`` options of the commands that run on Dask."""
    parser.add_argument(
        "--workers",
        type=int,
        default=None,
        help="worker processes of the embedded Dask cluster (default: one per core)",
    )
    parser.add_argument(
        "--scheduler",
        default=None,
        metavar="ADDRESS",
        help="run on an existing Dask cluster, e.g. tcp://host:8786 (default: "
        "$CTLIB_DASK_SCHEDULER, else an embedded cluster); each worker needs its own ctlib",
    )


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of ``python -m ctlib studies``; returns the exit status."""
    argv = list(sys.argv[1:] if argv is None else argv)
    if argv and argv[0] in ("execute", "baseline"):
        cmd, rest = argv[0], argv[1:]
        parser = argparse.ArgumentParser(prog=f"python -m ctlib studies {cmd}")
        parser.add_argument("notebooks", nargs="+")
        parser.add_argument("--out", default="_build/nb")
        args = parser.parse_args(rest)
        for nb in args.notebooks:
            done = baseline(nb) if cmd == "baseline" else execute(nb, args.out)
            print(f"[{cmd}] {nb} -> {done}", flush=True)
        return 0
    parser = argparse.ArgumentParser(prog="python -m ctlib studies")
    parser.add_argument("files", nargs="+", help="study matrices (YAML)")
    parser.add_argument("--out", default="_build/studies")
    parser.add_argument(
        "--force",
        action="store_true",
        help="rerun into an --out folder that already holds a run (replaces that run's files)",
    )
    add_engine_options(parser)
    args = parser.parse_args(argv)
    run_studies(
        args.files, args.out, force=args.force, scheduler=args.scheduler, workers=args.workers
    )
    return 0
