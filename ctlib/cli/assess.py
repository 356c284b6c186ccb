"""``ctlib assess --weather FILE --fields FILE``: one farm's report from its own files.

Writes ``report.html`` (one self-contained page), ``summary.json``, ``summary.csv`` and the
executed ``report.ipynb`` into ``--out`` (default ``assess-report``), and ``report.pdf`` with
``--pdf`` when xelatex is present. See :mod:`ctlib.book.assess`.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence

from ctlib.errors import ParameterError


def _setting(text: str) -> tuple[str, float]:
    name, sep, value = text.partition("=")
    if not sep or not name:
        raise argparse.ArgumentTypeError(f"--set: expected name=value, got {text!r}")
    try:
        return name.strip(), float(value)
    except ValueError:
        raise argparse.ArgumentTypeError(f"--set {name}: {value!r} is not a number") from None


def main(argv: Sequence[str]) -> int:
    """Entry point of ``ctlib assess``; returns the exit status."""
    from ctlib.farm import ACCOUNTINGS, DEFAULT_ACCOUNTING

    parser = argparse.ArgumentParser(
        prog="ctlib assess",
        description="Assess a farm: a typical-year weather file (EPW, PVGIS TMY, TMY3, TMY2) "
        "and a GeoJSON of its fields in; one HTML report, summary.json and summary.csv out.",
    )
    parser.add_argument("--weather", required=True, metavar="FILE", help="typical-year file")
    parser.add_argument("--fields", required=True, metavar="FILE", help="GeoJSON of the fields")
    parser.add_argument(
        "--set",
        dest="settings",
        action="append",
        type=_setting,
        default=[],
        metavar="name=value",
        help="change a reference parameter, e.g. --set pv_area_m2=20 (repeatable)",
    )
    parser.add_argument(
        "--season-days", type=int, default=None, metavar="N", help="days of the season (170)"
    )
    parser.add_argument(
        "--hours-per-day", type=float, default=None, metavar="H", help="working hours a day (10)"
    )
    parser.add_argument(
        "--season-start",
        type=int,
        default=None,
        metavar="DAY",
        help="first day of the season, 1-365 (default: the start of the sunniest window)",
    )
    parser.add_argument(
        "--passes", type=int, default=1, help="times each field is worked in the season (1)"
    )
    parser.add_argument(
        "--accounting",
        choices=ACCOUNTINGS,
        default=DEFAULT_ACCOUNTING,
        help=f"time accounting of the season budget (default {DEFAULT_ACCOUNTING})",
    )
    parser.add_argument(
        "--pv-model", choices=("paper", "pvlib"), default="paper", help="PV model (paper)"
    )
    parser.add_argument("--crs", default=None, help="coordinate system of the fields file")
    parser.add_argument("--out", default="assess-report", metavar="DIR", help="output folder")
    parser.add_argument("--pdf", action="store_true", help="also write report.pdf (needs xelatex)")
    parser.add_argument(
        "--force",
        action="store_true",
        help="write into a non-empty folder not made by ctlib assess (only its own files change)",
    )
    parser.add_argument("--no-progress", action="store_true", help="no progress bar on stderr")
    args = parser.parse_args(list(argv))
    overrides = dict(args.settings)
    from ctlib.book.assess import run_assess

    try:
        out = run_assess(
            args.weather,
            args.fields,
            args.out,
            overrides=overrides,
            season_days=args.season_days,
            hours_per_day=args.hours_per_day,
            season_start_day=args.season_start,
            passes=args.passes,
            accounting=args.accounting,
            pv_model=args.pv_model,
            crs=args.crs,
            pdf=args.pdf,
            force=args.force,
            progress=not args.no_progress,
        )
    except ParameterError as exc:
        parser.error(str(exc))
    s = out.summary
    print(f"verdict: {s['verdict']} (binding constraint: {s['binding_constraint']})")
    print(f"report:  {out.html}")
    print(f"summary: {out.summary_json}, {out.summary_csv}")
    if out.pdf is not None:
        print(f"pdf:     {out.pdf}")
    sys.stdout.flush()
    return 0
