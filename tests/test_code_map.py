"""book/code_map.md (scripts/code_map.py): figures and equations point to their functions."""

from __future__ import annotations

import importlib
import importlib.util
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
_spec = importlib.util.spec_from_file_location("code_map", ROOT / "scripts" / "code_map.py")
code_map = importlib.util.module_from_spec(_spec)
sys.modules["code_map"] = code_map
_spec.loader.exec_module(code_map)


def test_committed_page_is_what_the_generator_writes():
    assert (ROOT / "book" / "code_map.md").read_text(encoding="utf-8") == code_map.page(), (
        "run: python scripts/code_map.py"
    )


def test_every_chapter_figure_is_drawn_by_an_existing_library_function():
    rows = [r for r in code_map.figure_rows() if r[1].startswith("notebooks/")]
    assert len(rows) >= 30
    for name, page, funcs in rows:
        assert funcs.startswith("ctlib.figures."), (name, page, funcs)
        for dotted in funcs.split(", "):
            module, func = dotted.rsplit(".", 1)
            assert callable(getattr(importlib.import_module(module), func)), dotted


def test_equation_labels_resolve_to_functions():
    assert ("eq:sag-exact", "ctlib.physics.catenary.sag_exact_m") in code_map.equation_rows()
    for label, dotted in code_map.equation_rows():
        module, name = dotted.rsplit(".", 1)
        assert hasattr(importlib.import_module(module), name), (label, dotted)
