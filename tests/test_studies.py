"""Tests of the notebook/study runner (ctlib.studies)."""

from __future__ import annotations

import textwrap

import pandas as pd
import pytest

from ctlib import studies
from ctlib.errors import DataFileError

NOTEBOOK = textwrap.dedent(
    """\
    # %% tags=["parameters"]
    overrides = {}
    check_reference = True

    # %%
    from ctlib import params, report, screening

    p = params.reference(**overrides)
    r = screening.evaluate(p)
    report.glue_many({"dec_offgrid": r.decares_per_day_offgrid, "checked": check_reference,
                      "label": "ok"})
    """
)


@pytest.fixture
def tiny_notebook(tmp_path):
    path = tmp_path / "tiny.py"
    path.write_text(NOTEBOOK)
    return path


def test_study_file_validation(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("studies: []\n")
    with pytest.raises(DataFileError, match="needs 'notebook' and 'studies'"):
        studies.load_study_file(bad)
    dup = tmp_path / "dup.yaml"
    dup.write_text("notebook: x.py\nstudies:\n  - name: a\n  - name: a\n")
    with pytest.raises(DataFileError, match="unique non-empty 'name'"):
        studies.load_study_file(dup)
    typ = tmp_path / "typ.yaml"
    typ.write_text("notebook: x.py\nstudies:\n  - name: a\n    parameters: [1, 2]\n")
    with pytest.raises(DataFileError, match="'parameters' must be a mapping"):
        studies.load_study_file(typ)


def test_missing_notebook_is_a_clear_error(tmp_path):
    with pytest.raises(DataFileError, match="does not exist"):
        studies.execute(tmp_path / "nope.py", tmp_path)


def test_bundled_study_files_are_valid():
    from pathlib import Path

    files = sorted(Path(__file__).resolve().parents[1].glob("studies/*.yaml"))
    assert files
    for f in files:
        spec = studies.load_study_file(f)
        assert (f.parents[1] / spec["notebook"]).exists()


def test_run_studies_collects_glue_and_disables_reference_checks(tiny_notebook, tmp_path):
    matrix = tmp_path / "matrix.yaml"
    matrix.write_text(
        f"notebook: {tiny_notebook}\nstudies:\n"
        "  - name: ref\n    parameters: {}\n"
        "  - name: wide\n    parameters: {overrides: {strip_width_m: 3.0}}\n"
    )
    frame = studies.run_studies([matrix], tmp_path / "out")
    assert (tmp_path / "out" / "headlines.csv").exists()
    table = frame.pivot(index="study", columns="name", values="value")
    assert float(table.loc["ref", "dec_offgrid"]) == pytest.approx(11.5958, rel=1e-4)
    # doubling the strip width doubles the off-grid area of the screening model
    assert float(table.loc["wide", "dec_offgrid"]) == pytest.approx(2 * 11.5958, rel=1e-4)
    assert table.loc["ref", "checked"] in (True, "True")
    assert table.loc["wide", "checked"] in (False, "False")
    assert table.loc["ref", "label"] == "ok"
    on_disk = pd.read_csv(tmp_path / "out" / "headlines.csv")
    assert list(on_disk.columns) == ["study_file", "study", "notebook", "name", "value"]
