"""``ctlib evaluate [name=value ...]``: the screening model from the command line.

Prints the parameters that differ from the reference (derived entries marked as such), every
output of :func:`ctlib.screening.evaluate` with its unit, and at the end a block of the raised
feasibility flags with their reasons. A payback that never comes is printed as ``inf``.

``--weather FILE`` takes the harvest from a typical-year file instead of the flat screening
constants: ``solar_hours_h`` and ``wind_power_w`` are set so that the screening model's daily
harvest equals the file's mean over the operating season (``op_days_per_year`` days from the
start of the file's sunniest window of that length, or from ``--season-start``;
:func:`ctlib.farm.screening_harvest`). Explicit ``solar_hours_h=`` / ``wind_power_w=``
overrides are refused with it.
"""

from __future__ import annotations

import argparse
import math
from collections.abc import Sequence

from ctlib import params, screening
from ctlib.errors import ParameterError


def _format(value: float | bool | str, unit: str) -> str:
    if isinstance(value, bool | str):
        return str(value)
    if math.isinf(value):
        text = "inf" if value > 0 else "-inf"
    else:
        text = f"{value:.6g}"
    return text if unit == "-" else f"{text} {unit}"


def _with_weather(
    p: params.ReferenceParams,
    path: str,
    start_day: int | None,
    pv_model: str,
    overrides: dict[str, float],
) -> params.ReferenceParams:
    """``p`` with the screening harvest of a typical-year file's season (prints what it did)."""
    from ctlib import farm

    clash = sorted({"solar_hours_h", "wind_power_w"} & set(overrides))
    if clash:
        raise ParameterError(f"{', '.join(clash)}: set from --weather; do not override them too")
    weather, site = farm.read_site(path)
    days = float(p.op_days_per_year)
    if not days.is_integer() or days > farm.DAYS_PER_YEAR:
        raise ParameterError(
            f"op_days_per_year: value {days:g} must be a whole number of days 1…365 with --weather"
        )
    season = farm.season_window(weather, int(days), float(p.op_window_h), start_day)
    harvest = farm.screening_harvest(weather, season, p, pv_model)
    print(
        f"weather: {site.name} ({site.format_label}, {site.file_name}); season days "
        f"{season.start_day}-{season.end_day} ({season.days} days, {season.placed}); "
        f"pv model {pv_model}"
    )
    print(
        f"  harvest of its season: solar_hours_h = {harvest['solar_hours_h']:.4g} h/day, "
        f"wind_power_w = {harvest['wind_power_w']:.4g} W for wind_hours_h = "
        f"{float(p.wind_hours_h):g} h/day"
    )
    print()
    return p.replace(**harvest)


def main(argv: Sequence[str]) -> int:
    """Run ``ctlib evaluate`` on the command-line arguments ``argv``; return the exit code."""
    parser = argparse.ArgumentParser(
        prog="ctlib evaluate",
        usage="ctlib evaluate [-h] [options] [name=value ...]",
        description="Evaluate the screening model at the reference design, with overrides "
        "such as span_m=75 draft_n=2500. Derived entries (capex_eur, eta_effective) follow "
        "their inputs; pin one with --pin NAME to set it directly.",
    )
    parser.add_argument("overrides", nargs="*", metavar="name=value")
    parser.add_argument(
        "--mode",
        choices=("energy", "min"),
        default="energy",
        help="throughput mode (default: energy, as the paper)",
    )
    parser.add_argument(
        "--pin",
        action="append",
        default=[],
        metavar="NAME",
        help="pin a derived entry at the value given (repeatable)",
    )
    parser.add_argument(
        "--weather",
        default=None,
        metavar="FILE",
        help="typical-year file (EPW, PVGIS TMY, TMY3, TMY2): harvest of its operating season "
        "instead of the flat solar_hours_h / wind_power_w",
    )
    parser.add_argument(
        "--season-start",
        type=int,
        default=None,
        metavar="DAY",
        help="with --weather: first day of the season (default: the sunniest window)",
    )
    parser.add_argument(
        "--pv-model", choices=("paper", "pvlib"), default="paper", help="with --weather: PV model"
    )
    args = parser.parse_args(argv)
    overrides = {}
    for item in args.overrides:
        name, sep, value = item.partition("=")
        if not sep:
            parser.error(f"expected name=value, got {item!r}")
        try:
            overrides[name] = float(value)
        except ValueError:
            parser.error(f"{name}: {value!r} is not a number")
    try:
        p = params.reference(pin=tuple(args.pin), **overrides)
        if args.weather is not None:
            p = _with_weather(p, args.weather, args.season_start, args.pv_model, overrides)
        result = screening.evaluate(p, throughput_mode=args.mode)
    except ParameterError as exc:
        parser.error(str(exc))
    table = params.specs()
    changed = p.overrides()
    if changed:
        print("parameters (changed from the reference)")
        for key, value in changed.items():
            role = table[key].role
            note = "" if role == "input" else (" (pinned)" if key in p.pinned else " (derived)")
            print(f"  {key:26s} {_format(float(value), table[key].unit)}{note}")
        print()
    print("results")
    scalar = result.scalar()
    for key, value in scalar.items():
        if key.startswith("flag_"):
            continue
        line = f"  {key:26s} {_format(value, screening.UNITS[key])}"
        if key == "simple_payback_months" and math.isinf(float(value)):
            line += " (never pays back)"
        print(line)
    print()
    reasons = result.flag_reasons()
    print(f"feasibility flags: {len(reasons)} raised")
    for name, reason in reasons.items():
        print(f"  {name:14s} {reason}")
    return 0
