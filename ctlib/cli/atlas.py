"""``ctlib atlas``: execute the site atlas study into the book's atlas pages."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence

from ctlib.book.atlas import ATLAS_STUDY, build_atlas
from ctlib.cli.studies import add_engine_options


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of ``python -m ctlib atlas``; returns the exit status."""
    parser = argparse.ArgumentParser(prog="python -m ctlib atlas")
    parser.add_argument("study_file", nargs="?", default=ATLAS_STUDY)
    parser.add_argument("--out", default="book/atlas/generated")
    parser.add_argument("--work", default="_build/atlas")
    parser.add_argument(
        "--force",
        action="store_true",
        help="overwrite files in --out / --work that the atlas did not write",
    )
    add_engine_options(parser)
    args = parser.parse_args(sys.argv[1:] if argv is None else argv)
    build_atlas(
        args.study_file,
        args.out,
        args.work,
        force=args.force,
        scheduler=args.scheduler,
        workers=args.workers,
    )
    return 0
