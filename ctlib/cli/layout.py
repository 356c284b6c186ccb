"""``ctlib layout FARM.geojson``: plan a farm's fields and print their time budget.

Reads field outlines (projected metres, or WGS84 longitude/latitude projected to a local
metric frame), repairs or rejects invalid polygons, finds each field's best sweep orientation
and prints a per-field table (area, best orientation, shape efficiency η, Anchor placements,
rounds) and the season time budget in the paper's and in the per-round accounting, then says
which accounting it judges the season by (``--accounting``, per-round by default) and whether
the fields' hours fit in the season (``--season-days`` × ``--hours-per-day``; by default the
reference's 170 operating days of 10 h).
"""

from __future__ import annotations

import argparse
import logging
import sys
from collections.abc import Sequence
from pathlib import Path

import numpy as np
import pandas as pd

from ctlib import farm, fields_io, layout
from ctlib.book.studies import write_atomic
from ctlib.errors import DataFileError, ParameterError


def _legs(text: str | None) -> list[float] | None:
    if text is None:
        return None
    try:
        return [float(v) for v in text.split(",")]
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"--legs: expected comma-separated metres, got {text!r}"
        ) from None


def main(argv: Sequence[str]) -> int:
    """Entry point of ``python -m ctlib layout``; returns the exit status."""
    parser = argparse.ArgumentParser(
        prog="ctlib layout",
        description="Coverage planner and time budget of the fields of a GeoJSON file.",
    )
    parser.add_argument("farm", help="GeoJSON FeatureCollection of field polygons")
    parser.add_argument(
        "--crs",
        default=None,
        help="coordinate system of the file (EPSG code, or LOCAL_METRES for plain local "
        "metres); default: the file's crs member; a file without one is read as WGS84 "
        "longitude/latitude only if its coordinates are plausibly that, else refused",
    )
    parser.add_argument("--span", type=float, default=None, help="cable span L [m] (default 50)")
    parser.add_argument(
        "--strip-width", type=float, default=None, help="strip width w [m] (default 1.5)"
    )
    parser.add_argument(
        "--legs",
        type=_legs,
        default=None,
        help="closed-tour road legs in metres, depot first and back to the depot "
        "(n+1 values); default: the file's road_legs_m, else nearest-neighbour between fields",
    )
    parser.add_argument(
        "--strict", action="store_true", help="reject invalid polygons instead of repairing them"
    )
    parser.add_argument(
        "--accounting",
        choices=farm.ACCOUNTINGS,
        default=farm.DEFAULT_ACCOUNTING,
        help="accounting the season verdict uses (default per_round; both are printed)",
    )
    parser.add_argument(
        "--season-days", type=int, default=None, metavar="N", help="days of the season (170)"
    )
    parser.add_argument(
        "--hours-per-day", type=float, default=None, metavar="H", help="working hours a day (10)"
    )
    parser.add_argument(
        "--passes", type=int, default=1, help="times each field is worked in the season (1)"
    )
    parser.add_argument("--csv", default=None, help="also write the per-field table to this CSV")
    parser.add_argument("--force", action="store_true", help="let --csv overwrite an existing file")
    args = parser.parse_args(list(argv))
    if args.csv and Path(args.csv).exists() and not args.force:
        print(
            f"ctlib layout: error: --csv {args.csv} exists; pass --force to overwrite it",
            file=sys.stderr,
        )
        return 1
    logging.basicConfig(level=logging.WARNING, format="warning: %(message)s", stream=sys.stderr)
    try:
        p = farm.farm_params(None, args.season_days, args.hours_per_day)
        days = float(p.op_days_per_year)
        season = farm.Season(1, int(days) if days.is_integer() else days, float(p.op_window_h))
        if args.passes < 1:
            raise ParameterError(f"--passes: got {args.passes}; allowed a whole number >= 1")
        fields = fields_io.read_fields(
            args.farm, crs=args.crs, repair="error" if args.strict else "auto"
        )
        per_field, budget = layout.farm_summary(
            fields,
            span_m=args.span,
            strip_width_m=args.strip_width,
            legs_m=args.legs,
            params=p,
        )
    except (DataFileError, ParameterError) as exc:
        print(f"ctlib layout: error: {exc}", file=sys.stderr)
        return 1
    shown = per_field.copy()
    shown["area_ha"] = shown["area_ha"].map("{:.3f}".format)
    shown["best_angle_deg"] = shown["best_angle_deg"].map("{:.0f}".format)
    for col in ("eta", "eta_theta0"):
        shown[col] = shown[col].map("{:.3f}".format)
    with pd.option_context("display.width", 120, "display.max_columns", 20):
        print(f"frame: {fields.attrs['frame']}")
        print(shown.to_string())
        print()
        print(
            f"total {per_field['area_ha'].sum():.2f} ha in {len(per_field)} fields; "
            f"area-weighted eta {np.average(per_field['eta'], weights=per_field['area_ha']):.3f}; "
            f"closed tour {budget.attrs['tour_m']:.0f} m"
        )
        table = budget[["operating_h", "setup_h", "travel_h", "total_h", "setup_share"]].copy()
        table["setup_share"] = 100 * table["setup_share"]
        print(
            table.rename(columns={"setup_share": "setup_share_pct"}).to_string(
                float_format="{:.2f}".format
            )
        )
    print()
    _season_lines(budget, args.accounting, season, args.passes)
    if args.csv:
        write_atomic(args.csv, per_field.to_csv())
    return 0


def _season_lines(budget: pd.DataFrame, accounting: str, season: farm.Season, passes: int) -> None:
    """Print which accounting the verdict uses and whether the season holds the work."""
    other = next(a for a in farm.ACCOUNTINGS if a != accounting)
    why = {
        "per_round": "every round across the span at speed_ref_kmh, setup_time_s per round",
        "paper": "the original study's 2 m swath at 3 km/h, 0.5 h per field + 0.05 h per piece "
        "(decision D-12)",
    }
    default = " (default)" if accounting == farm.DEFAULT_ACCOUNTING else ""
    print(f"accounting: {accounting}{default}: {why[accounting]}")
    ratio = budget.loc[accounting, "total_h"] / budget.loc[other, "total_h"]
    print(f"  the {other} accounting needs {1 / ratio:.2f} x these hours; --accounting {other}")
    b = farm.season_budget(passes * float(budget.loc[accounting, "total_h"]), season)
    verdict = "fits" if b["fits"] else "does NOT fit"
    times = f" ({passes} passes)" if passes > 1 else ""
    print(
        f"season: {b['needed_h']:.1f} h needed{times} of {b['available_h']:.0f} h available "
        f"({season.days} days x {season.hours_per_day:g} h): {verdict} "
        f"({100 * b['use_frac']:.1f} % of the season; margin {b['margin_h']:.1f} h)"
    )
