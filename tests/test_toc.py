"""The table of contents assigns every page to its part, and README.md describes it truly."""

from __future__ import annotations

import importlib.util
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
_spec = importlib.util.spec_from_file_location("toc_parts", ROOT / "scripts" / "toc_parts.py")
toc_parts = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(toc_parts)


def _entries() -> list[str]:
    return [entry for _, entries in toc_parts.parts() for entry in entries]


def test_every_chapter_notebook_is_in_exactly_one_part():
    entries = _entries()
    chapters = sorted(p.relative_to(ROOT).with_suffix("").as_posix()
                      for p in (ROOT / "notebooks").glob("[0-9]*.py"))  # fmt: skip
    for chapter in chapters:
        assert entries.count(chapter) == 1, f"{chapter} must appear once in _toc.yml"


def test_every_book_page_is_in_the_toc_and_exists():
    entries = _entries()
    pages = sorted(
        p.relative_to(ROOT).with_suffix("").as_posix()
        for pattern in ("book/*.py", "book/*.md", "book/concept/*.py", "book/discussion/*.py",
                        "book/atlas/*.md", "book/guide/*.py")
        for p in ROOT.glob(pattern)
    )  # fmt: skip
    for page in pages:
        if page == "book/intro":
            continue  # the root
        assert page in entries, f"{page} is not in _toc.yml"
    for entry in entries:
        if "*" not in entry:
            assert any((ROOT / (entry + s)).exists() for s in (".py", ".md")), entry


def test_readme_part_table_matches_the_toc():
    readme = (ROOT / "README.md").read_text()
    assert toc_parts.block() in readme, "run: python scripts/toc_parts.py --write"
