"""Code lines against prose lines in the book's notebooks (issue 12's measure).

Counts non-blank lines: code lines in code cells, prose lines in markdown cells. Prints one row a
notebook, the largest code cell and the number of function or class definitions, and a total.
``--check`` exits with 1 when the book breaks the rule of DEVELOPING.md (code <= prose over the
book, no code cell over 40 lines, no definitions in notebooks).
"""

from __future__ import annotations

import argparse
import re
import sys
from pathlib import Path

import jupytext

ROOT = Path(__file__).resolve().parents[1]
MAX_CELL_LINES = 40
_DEF = re.compile(r"^\s*(def|class|async def)\s", re.M)


def pages() -> list[Path]:
    """Every jupytext page of the book: the chapters and the executable book pages."""
    return sorted((ROOT / "notebooks").glob("[0-9]*.py")) + sorted((ROOT / "book").rglob("*.py"))


def stats(path: Path) -> dict[str, int | str]:
    """Line counts of one jupytext page."""
    nb = jupytext.read(path)
    code = prose = largest = defs = 0
    for cell in nb.cells:
        lines = [ln for ln in cell.source.splitlines() if ln.strip()]
        if cell.cell_type == "code":
            code += len(lines)
            largest = max(largest, len(lines))
            defs += len(_DEF.findall(cell.source))
        elif cell.cell_type == "markdown":
            prose += len(lines)
    return {
        "page": str(path.relative_to(ROOT)),
        "code": code,
        "prose": prose,
        "largest_cell": largest,
        "defs": defs,
    }


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--check", action="store_true", help="exit 1 when the rule is broken")
    args = ap.parse_args(argv)
    rows = [stats(p) for p in pages() if "_ext" not in p.parts and "generated" not in p.parts]
    print(f"{'page':44s} {'code':>5s} {'prose':>5s} {'max cell':>8s} {'defs':>4s}")
    for r in rows:
        print(
            f"{r['page']:44s} {r['code']:5d} {r['prose']:5d} {r['largest_cell']:8d} {r['defs']:4d}"
        )
    code = sum(int(r["code"]) for r in rows)
    prose = sum(int(r["prose"]) for r in rows)
    largest = max(int(r["largest_cell"]) for r in rows)
    defs = sum(int(r["defs"]) for r in rows)
    print(f"{'total':44s} {code:5d} {prose:5d} {largest:8d} {defs:4d}")
    if args.check:
        bad = []
        if code > prose:
            bad.append(f"code lines {code} > prose lines {prose}")
        bad += [
            f"{r['page']}: a code cell of {r['largest_cell']} lines (max {MAX_CELL_LINES})"
            for r in rows
            if int(r["largest_cell"]) > MAX_CELL_LINES
        ]
        bad += [f"{r['page']}: {r['defs']} function/class definitions" for r in rows if r["defs"]]
        for b in bad:
            print("notebook_stats:", b, file=sys.stderr)
        return 1 if bad else 0
    return 0


if __name__ == "__main__":
    sys.exit(main())
