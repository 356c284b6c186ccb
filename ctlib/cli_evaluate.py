"""``ctlib evaluate [name=value ...]``: the screening model from the command line."""

from __future__ import annotations

import argparse
from collections.abc import Sequence

from ctlib import params, screening
from ctlib.errors import ParameterError


def main(argv: Sequence[str]) -> int:
    parser = argparse.ArgumentParser(
        prog="ctlib evaluate",
        description="Evaluate the screening model at the reference design, with overrides "
        "such as span_m=75 draft_n=2500.",
    )
    parser.add_argument("overrides", nargs="*", metavar="name=value")
    parser.add_argument(
        "--mode",
        choices=("energy", "min"),
        default="energy",
        help="throughput mode (default: energy, as the paper)",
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
        result = screening.evaluate(params.reference(**overrides), throughput_mode=args.mode)
    except ParameterError as exc:
        parser.error(str(exc))
    for key, value in result.scalar().items():
        print(f"{key:28s} {value:.6g}" if isinstance(value, float) else f"{key:28s} {value}")
    return 0
