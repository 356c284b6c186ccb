"""Command line of ctlib: ``python -m ctlib <command> ...`` (or the ``ctlib`` console script).

Commands
--------
evaluate    screening model at the reference, with ``name=value`` overrides
layout      coverage planner on a GeoJSON farm (see ``ctlib layout --help``)
"""

from __future__ import annotations

import argparse
import importlib
import sys
from collections.abc import Sequence

#: command -> (module, function taking argv); modules are imported only when used.
COMMANDS: dict[str, tuple[str, str, str]] = {
    "evaluate": ("ctlib.cli_evaluate", "main", "screening model at the reference with overrides"),
    "layout": ("ctlib.layout_cli", "main", "coverage planner and time budget of a GeoJSON farm"),
}


def main(argv: Sequence[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    if not argv or argv[0] in ("-h", "--help") or argv[0] not in COMMANDS:
        parser = argparse.ArgumentParser(prog="ctlib", description="CableTract models")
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


if __name__ == "__main__":
    raise SystemExit(main())
