"""``ctlib evaluate [name=value ...]``: the screening model from the command line.

Prints the parameters that differ from the reference (derived entries marked as such), every
output of :func:`ctlib.screening.evaluate` with its unit, and at the end a block of the raised
feasibility flags with their reasons. A payback that never comes is printed as ``inf``.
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


def main(argv: Sequence[str]) -> int:
    parser = argparse.ArgumentParser(
        prog="ctlib evaluate",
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
