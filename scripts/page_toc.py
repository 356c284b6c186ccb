"""Write the table of contents and configuration of a one-chapter build (``make page NB=...``).

The chapter becomes the root of a book built from the repository root with the book's own
``_config.yml`` (static files, bibliography, extensions and execution settings as in the full
build). References into other chapters cannot resolve in a one-chapter book, so that one class
of warning (``ref.*``, MyST's missing cross-references) is silenced here; ``make book`` checks
every reference. Usage::

    python scripts/page_toc.py notebooks/02_physics.py _build/page
"""

from __future__ import annotations

import sys
from pathlib import Path

import yaml

from ctlib.book.studies import write_atomic

ROOT = Path(__file__).resolve().parents[1]
BIBLIOGRAPHY = "book/bibliography"
CROSS_CHAPTER = ["ref.ref", "ref.doc", "ref.numref", "ref.eq", "myst.xref_missing"]


def main(argv: list[str]) -> int:
    if len(argv) != 2:
        print("usage: page_toc.py CHAPTER.py OUT_DIR", file=sys.stderr)
        return 2
    chapter, out = Path(argv[0]), Path(argv[1])
    if not chapter.is_file():
        print(f"page: {chapter} does not exist", file=sys.stderr)
        return 2
    out.mkdir(parents=True, exist_ok=True)
    # the bibliography page comes along, so that the chapter's {cite} keys resolve (and a key
    # missing from book/references.bib is still reported)
    toc = f"format: jb-book\nroot: {chapter.with_suffix('').as_posix()}\n"
    write_atomic(out / "_toc.yml", toc + f"chapters:\n- file: {BIBLIOGRAPHY}\n")
    config = yaml.safe_load((ROOT / "_config.yml").read_text())
    sphinx = config.setdefault("sphinx", {})
    # paths of the configuration are relative to the repository: make them absolute
    sphinx["local_extensions"] = {
        name: str(ROOT / rel) for name, rel in sphinx.get("local_extensions", {}).items()
    }
    settings = sphinx.setdefault("config", {})
    for key in ("html_static_path", "latex_additional_files"):
        settings[key] = [str(ROOT / rel) for rel in settings.get(key, [])]
    config["bibtex_bibfiles"] = [str(ROOT / rel) for rel in config.get("bibtex_bibfiles", [])]
    settings["suppress_warnings"] = [*settings.get("suppress_warnings", []), *CROSS_CHAPTER]
    write_atomic(out / "_config.yml", yaml.safe_dump(config, sort_keys=False))
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
