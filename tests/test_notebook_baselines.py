"""The stored nbval baselines are the executed form of the current py:percent chapters.

nbval re-runs the code stored in each ``notebooks/NN_x.ipynb``; the book executes
``notebooks/NN_x.py``. If a chapter is edited without ``make baseline``, nbval would keep
testing the old code, so the two must hold the same cells.
"""

from __future__ import annotations

from pathlib import Path

import jupytext
import nbformat
import pytest

NOTEBOOKS = sorted((Path(__file__).resolve().parents[1] / "notebooks").glob("[0-9]*.py"))


def _cells(nb) -> list[tuple[str, str]]:
    return [(c.cell_type, c.source.strip()) for c in nb.cells]


def test_there_are_chapters():
    assert len(NOTEBOOKS) >= 11


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_baseline_matches_chapter_source(path):
    baseline = path.with_suffix(".ipynb")
    assert baseline.exists(), f"{baseline.name} missing: run make baseline NB={path}"
    stored = nbformat.read(baseline, as_version=4)
    assert _cells(stored) == _cells(jupytext.read(path)), (
        f"{baseline.name} is stale: run make baseline NB=notebooks/{path.name}"
    )
    executed = [c for c in stored.cells if c.cell_type == "code"]
    assert all(c.get("execution_count") for c in executed if c.source.strip()), (
        f"{baseline.name} has unexecuted cells"
    )
