"""Scaffold a new chapter: ``make new-chapter NAME=topic PART=models [LEDGER=pre_,...]``.

Writes, and refuses to overwrite:

- ``ctlib/<topic>.py``: a small working model (the area one round covers) to replace with yours;
- ``tests/test_<topic>.py``: its tests (an analytic value, arrays, bad input);
- ``notebooks/NN_<topic>.py``: a short chapter (parameters cell, one call, one figure through
  ``ctlib.plotting``, glued prose, a summary table), NN being the next free number;
- ``ctlib/audit/<topic>.py`` only when ``LEDGER`` names the ledger prefixes the chapter owns,
  with one check to write per owned row (the audit test fails until each is written);

and files the chapter under its part in ``_toc.yml`` (and the README's part table). A chapter
without paper claims needs no audit module and no reference-check cell.
"""

from __future__ import annotations

import argparse
import csv
import re
import subprocess
import sys
from pathlib import Path

from ctlib.book.studies import write_atomic

ROOT = Path(__file__).resolve().parents[1]
PARTS = {"models": "Model chapters", "verification": "Higher-fidelity verification"}

MODEL = '''\
"""{title}: <one line saying what this model computes>.

Replace this example model with yours. It computes the ground one round of work covers (one
pull along the span over one strip) and how many rounds a hectare needs, from the reference
parameter set, so the chapter has something real to call from the first minute.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ctlib.params import ReferenceParams
from ctlib.validation import check_positive

__all__ = ["round_area_m2", "summary"]

M2_PER_HA = 1.0e4


def round_area_m2(span_m: ArrayLike, strip_width_m: ArrayLike) -> NDArray[np.float64]:
    """Ground covered by one round, ``A = L w``.

    Parameters
    ----------
    span_m : float or array
        Cable span L [m], > 0.
    strip_width_m : float or array
        Strip width w [m], > 0.

    Returns
    -------
    ndarray
        Area of one round [m²], broadcast over the inputs.
    """
    span = check_positive("span_m", span_m)
    width = check_positive("strip_width_m", strip_width_m)
    return np.asarray(span * width, dtype=float)


def summary(p: ReferenceParams) -> dict[str, float]:
    """Every number the chapter quotes, with units in the keys."""
    area = round_area_m2(p.span_m, p.strip_width_m)
    return {{
        "span_m": float(p.span_m),
        "strip_width_m": float(p.strip_width_m),
        "round_area_m2": float(area),
        "rounds_per_ha": float(M2_PER_HA / area),
    }}
'''

TEST = '''\
"""Tests of ctlib.{name}."""

from __future__ import annotations

import numpy as np
import pytest

from ctlib import params
from ctlib.errors import ParameterError
from ctlib.{name} import round_area_m2, summary


def test_round_area_is_span_times_width():
    assert round_area_m2(50.0, 1.5) == pytest.approx(75.0)


def test_summary_follows_an_override():
    wide = summary(params.reference(strip_width_m=3.0))
    base = summary(params.reference())
    assert wide["rounds_per_ha"] == pytest.approx(base["rounds_per_ha"] / 2)


def test_arrays_broadcast():
    out = round_area_m2(np.array([10.0, 20.0]), 2.0)
    np.testing.assert_allclose(out, [20.0, 40.0])


@pytest.mark.parametrize("bad", [0.0, -1.0, float("nan")])
def test_bad_span_is_refused(bad):
    with pytest.raises(ParameterError, match="span_m"):
        round_area_m2(bad, 1.5)
'''

NOTEBOOK = """\
# ---
# jupyter:
#   jupytext:
#     formats: ipynb,py:percent
#     text_representation:
#       extension: .py
#       format_name: percent
#   kernelspec:
#     display_name: Python 3 (ctlib)
#     language: python
#     name: python3
# ---

# %% [markdown]
# (ch-{label})=
# # {title}
#
# <What question this chapter answers, and for whom, in two or three sentences of your own.>

# %% tags=["parameters", "remove-cell"]
# papermill overrides these; the paper's values are checked only when nothing is overridden.
overrides = {{}}
check_reference = True

# %% tags=["hide-input"]
import numpy as np

from ctlib import params, plotting
from ctlib.book import report
from ctlib import {name} as model

p = params.reference(**overrides)
check_reference = check_reference and not p.overrides()
numbers = model.summary(p)
report.glue_many(numbers)

# %% [markdown]
# One round covers {{glue:text}}`round_area_m2:.0f` m² (a {{glue:text}}`span_m:.0f` m span over a
# {{glue:text}}`strip_width_m:.1f` m strip), so a hectare takes
# {{glue:text}}`rounds_per_ha:.0f` rounds. The figure shows how the count falls as the span grows.

# %% tags=["hide-input"] mystnb={{"figure": {{"caption": "Rounds per hectare fall as one over the span: doubling the span halves them.", "name": "fig-{label}-rounds"}}}}
spans_m = np.linspace(20.0, 200.0, 50)
fig, ax = plotting.figure()
ax.plot(spans_m, model.M2_PER_HA / model.round_area_m2(spans_m, p.strip_width_m))
plotting.label(ax, "span [m]", "rounds per hectare [-]")
_ = plotting.mark_reference(ax, float(p.span_m), numbers["rounds_per_ha"])

# %% tags=["hide-input"]
report.headline(numbers)
"""

AUDIT = '''\
"""Claim checks of the chapter {title} (ledger rows {prefixes}).

Write one check per owned row (see DEVELOPING.md, "The claims audit"); tests/audit/test_audit.py
fails until every row has exactly one.
"""

from __future__ import annotations

from ctlib.audit import ClaimCheck

PREFIXES = {prefix_tuple}


def claim_checks() -> list[ClaimCheck]:
    # Owned rows, to check one by one:
{rows}
    return []
'''

CHECK_CELL = """
# %% tags=["remove-cell"]
# Reference-value checks against the paper (skipped when a study overrides parameters).
if check_reference:
    from ctlib.audit import assert_reproduced
    from ctlib.audit import {name} as audit_chapter

    assert_reproduced(audit_chapter.claim_checks())
"""


def _write_new(path: Path, text: str) -> None:
    if path.exists():
        raise SystemExit(f"new-chapter: {path.relative_to(ROOT)} exists; refusing to overwrite")
    write_atomic(path, text)


def next_number() -> int:
    numbers = [int(p.name[:2]) for p in (ROOT / "notebooks").glob("[0-9][0-9]*.py")]
    return max(numbers, default=0) + 1


def add_to_toc(entry: str, caption: str) -> None:
    toc = ROOT / "_toc.yml"
    lines = toc.read_text().splitlines(keepends=True)
    try:
        start = next(i for i, line in enumerate(lines) if line.strip() == f"- caption: {caption}")
    except StopIteration:
        raise SystemExit(f"new-chapter: part {caption!r} not in _toc.yml") from None
    end = next((i for i in range(start + 1, len(lines)) if "- caption:" in lines[i]), len(lines))
    last = max(i for i in range(start, end) if lines[i].strip().startswith("- file:"))
    indent = lines[last][: len(lines[last]) - len(lines[last].lstrip())]
    lines.insert(last + 1, f"{indent}- file: {entry}\n")
    write_atomic(toc, "".join(lines))


def owned_rows(prefixes: tuple[str, ...]) -> list[str]:
    with open(ROOT / "data" / "paper_claims.csv", newline="") as handle:
        return [row["id"] for row in csv.DictReader(handle) if row["id"].startswith(prefixes)]


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description="scaffold a new chapter")
    parser.add_argument("name", help="module name, lower_case (e.g. headland)")
    parser.add_argument("part", choices=sorted(PARTS), help="part of the book")
    parser.add_argument("--ledger", default="", help="comma-separated ledger prefixes owned")
    parser.add_argument("--title", default="", help="chapter title (default from the name)")
    args = parser.parse_args(argv)
    if not re.fullmatch(r"[a-z][a-z0-9_]*", args.name):
        parser.error(f"NAME must be a lower_case module name, not {args.name!r}")
    name = args.name
    title = args.title or name.replace("_", " ").capitalize()
    prefixes = tuple(p for p in args.ledger.split(",") if p)
    rows = owned_rows(prefixes) if prefixes else []
    if prefixes and not rows:
        parser.error(f"no ledger row of data/paper_claims.csv starts with {prefixes}")
    number = next_number()
    notebook = ROOT / "notebooks" / f"{number:02d}_{name}.py"
    label = name.replace("_", "-")
    text = NOTEBOOK.format(name=name, title=title, label=label)
    if rows:
        text += CHECK_CELL.format(name=name)
    _write_new(ROOT / "ctlib" / f"{name}.py", MODEL.format(title=title))
    _write_new(ROOT / "tests" / f"test_{name}.py", TEST.format(name=name))
    _write_new(notebook, text)
    if rows:
        listed = "\n".join(f"    #   {row}" for row in rows)
        _write_new(
            ROOT / "ctlib" / "audit" / f"{name}.py",
            AUDIT.format(
                title=title, prefixes=", ".join(prefixes), prefix_tuple=prefixes, rows=listed
            ),
        )
    add_to_toc(notebook.relative_to(ROOT).with_suffix("").as_posix(), PARTS[args.part])
    subprocess.run([sys.executable, str(ROOT / "scripts" / "toc_parts.py"), "--write"], check=True)
    subprocess.run([sys.executable, str(ROOT / "scripts" / "api_page.py")], check=True)
    print(f"new chapter {notebook.relative_to(ROOT)} in part {PARTS[args.part]!r}; next:")
    for step in (
        f"make unit                                   # tests/test_{name}.py among them",
        f"make nb NB={notebook.relative_to(ROOT)}       # execute it",
        f"make baseline NB={notebook.relative_to(ROOT)} # store its nbval baseline",
        f"make nbval NB={notebook.relative_to(ROOT)}",
        f"make page NB={notebook.relative_to(ROOT)}     # see it as HTML",
    ):
        print("  " + step)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
