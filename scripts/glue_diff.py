"""Compare the glued values and displayed tables of the book's notebooks between two states.

``snapshot OUT.json [NOTEBOOK.ipynb ...]`` records, for each executed notebook (default: the
stored nbval baselines ``notebooks/*.ipynb``), every glued value by name and every displayed
table (HTML or plain text, in order). ``diff BEFORE.json AFTER.json`` lists what moved, what
appeared and what disappeared. Used to show that a refactoring left the book's numbers alone.
"""

from __future__ import annotations

import argparse
import json
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
_TABLE_KEYS = ("text/html", "text/latex", "text/markdown")


def _text(value: object) -> str:
    return "".join(value) if isinstance(value, list) else str(value)


def snapshot(paths: list[Path]) -> dict[str, dict[str, object]]:
    """Glue values and tables of each notebook, keyed by notebook stem."""
    out: dict[str, dict[str, object]] = {}
    for path in paths:
        nb = json.loads(path.read_text(encoding="utf-8"))
        glue: dict[str, str] = {}
        tables: list[str] = []
        for cell in nb["cells"]:
            for o in cell.get("outputs", []):
                data = o.get("data", {})
                name = o.get("metadata", {}).get("scrapbook", {}).get("name")
                if name:
                    key = next((k for k in data if k.endswith("text/plain")), None) or next(
                        iter(data), None
                    )
                    glue[name] = _text(data.get(key, "")) if key else ""
                    continue
                for k in _TABLE_KEYS:
                    if k in data and ("<table" in _text(data[k]) or k == "text/latex"):
                        # pandas' HTML carries an element id that changes run to run
                        tables.append(re.sub(r'id="T_[0-9a-f_]+', 'id="T', _text(data[k])))
                        break
        out[f"{path.parent.name}/{path.stem}"] = {"glue": glue, "tables": tables}
    return out


def cached_snapshot(cache: Path) -> dict[str, dict[str, object]]:
    """:func:`snapshot` of every page executed by the book build (its jupyter-cache)."""
    import sqlite3

    with sqlite3.connect(cache / "global.db") as db:
        rows = db.execute("select hashkey, uri from nbcache").fetchall()
    out = {}
    for key, uri in rows:
        base = cache / "executed" / key / "base.ipynb"
        if base.exists():
            (value,) = snapshot([base]).values()
            out[f"{Path(uri).parent.name}/{Path(uri).stem}"] = value
    return out


def diff(before: dict, after: dict) -> list[str]:
    """Human-readable lines of what differs."""
    lines = []
    for stem in sorted(set(before) | set(after)):
        b, a = before.get(stem), after.get(stem)
        if b is None or a is None:
            lines.append(f"{stem}: notebook {'added' if b is None else 'removed'}")
            continue
        for name in sorted(set(b["glue"]) | set(a["glue"])):
            vb, va = b["glue"].get(name), a["glue"].get(name)
            if vb != va:
                lines.append(f"{stem}: glue {name}: {vb!r} -> {va!r}")
        if b["tables"] != a["tables"]:
            nb_, na_ = len(b["tables"]), len(a["tables"])
            moved = sum(x != y for x, y in zip(b["tables"], a["tables"], strict=False))
            lines.append(f"{stem}: tables differ ({nb_} before, {na_} after, {moved} changed)")
    return lines


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    s = sub.add_parser("snapshot")
    s.add_argument("out", type=Path)
    s.add_argument("notebooks", nargs="*", type=Path)
    s.add_argument("--cache", type=Path, help="a jupyter-cache folder (_build/.jupyter_cache)")
    d = sub.add_parser("diff")
    d.add_argument("before", type=Path)
    d.add_argument("after", type=Path)
    args = ap.parse_args(argv)
    if args.cmd == "snapshot":
        if args.cache:
            snap = cached_snapshot(args.cache)
        else:
            snap = snapshot(args.notebooks or sorted((ROOT / "notebooks").glob("[0-9]*.ipynb")))
        args.out.write_text(json.dumps(snap, indent=1, sort_keys=True), "utf-8")
        return 0
    lines = diff(
        json.loads(args.before.read_text("utf-8")), json.loads(args.after.read_text("utf-8"))
    )
    print("\n".join(lines) if lines else "no glued value or table moved")
    return 1 if lines else 0


if __name__ == "__main__":
    sys.exit(main())
