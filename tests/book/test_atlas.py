"""The site atlas: study matrix, page titling and the site-report template's parameters."""

from __future__ import annotations

from pathlib import Path

import nbformat
import pytest

from ctlib.book import atlas, studies
from ctlib.energy import sites
from ctlib.errors import DataFileError

ROOT = Path(__file__).resolve().parents[2]


def test_atlas_matrix_lists_every_bundled_site():
    spec = studies.load_study_file(ROOT / atlas.ATLAS_STUDY)
    assert (ROOT / spec["notebook"]).exists()
    assert not spec["notebook"].startswith("notebooks/")  # not a chapter of the book
    listed = [s["parameters"]["site"] for s in spec["studies"]]
    assert set(sites.site_ids()) <= set(listed)


def test_template_has_site_parameters():
    import jupytext

    nb = jupytext.read(ROOT / "studies/site_report.py")
    params = [c for c in nb.cells if "parameters" in c.metadata.get("tags", [])]
    assert len(params) == 1
    for name in ("site", "tmy_file", "pv_area_m2", "battery_kwh", "overrides"):
        assert f"{name} =" in params[0].source


def _fake_report(path: Path, site_id: str, name: str, glue: bool = True) -> Path:
    nb = nbformat.v4.new_notebook()
    nb.cells.append(nbformat.v4.new_markdown_cell("# Site report\n\nText."))
    code = nbformat.v4.new_code_cell("glue")
    if glue:
        for key, value in (("site_id", site_id), ("site_name", name)):
            code.outputs.append(
                nbformat.v4.new_output(
                    "display_data",
                    data={studies.GLUE_PREFIX + "text/plain": repr(value)},
                    metadata={"scrapbook": {"name": key}},
                )
            )
    nb.cells.append(code)
    nbformat.write(nb, path)
    return path


def test_title_page_names_the_site(tmp_path):
    src = _fake_report(tmp_path / "in.ipynb", "Konya_TR", "Konya, TR")
    out = atlas.title_page(src, tmp_path / "out.ipynb")
    first = nbformat.read(out, as_version=4).cells[0].source
    assert first.startswith("(atlas-konya-tr)=\n# Konya, TR\n\nText.")


def test_title_page_rejects_other_notebooks(tmp_path):
    src = _fake_report(tmp_path / "in.ipynb", "x", "y", glue=False)
    with pytest.raises(DataFileError, match="not a site report"):
        atlas.title_page(src, tmp_path / "out.ipynb")


@pytest.mark.slow
def test_site_report_runs_on_a_typical_year_file(tmp_path):
    """A user's own site: the template executed on an EPW file the test writes."""
    from weather_files import write_epw

    from ctlib.energy import weather

    epw = tmp_path / "my_farm.epw"
    write_epw(epw, weather.site_weather("Beauce_FR"))
    out = studies.execute(
        ROOT / "studies/site_report.py",
        tmp_path,
        {"site": "My farm", "tmy_file": str(epw), "check_reference": False},
        name="my_farm",
    )
    values = studies.glued_values(out)
    assert values["site_name"] == "My farm"
    assert "my_farm.epw" in values["source"]
    # same hours as the synthetic Beauce year, so the same grid hours
    assert values["grid_hours"] == 1650 and values["min_grid_hours"] == 889
    page = nbformat.read(atlas.title_page(out, tmp_path / "page.ipynb"), as_version=4)
    assert page.cells[0].source.startswith("(atlas-my-farm)=")
    hidden = [c for c in page.cells if "remove-cell" in c.metadata.get("tags", [])]
    assert {"parameters", "injected-parameters"} <= {t for c in hidden for t in c.metadata.tags}


# --- the atlas never deletes what it did not write (issue 14) -------------------------------

# A stand-in for the site report: it glues what the atlas reads (site_id, site_name) and fails
# on request. It imports no model, so each page costs a kernel start, not the library's import;
# it glues with myst-nb directly, as ``report.glue_many`` does. The real template is executed by
# test_site_report_runs_on_a_typical_year_file.
FAKE_REPORT = """\
# %% [markdown]
# # Site report

# %% tags=["parameters"]
site = "x"
fail = False

# %%
from myst_nb import glue

if fail:
    raise RuntimeError("site report failed on purpose")
glue("site_id", site, display=False)
glue("site_name", site.upper(), display=False)
"""


def _atlas_matrix(tmp_path, sites, failing=()):
    nb = tmp_path / "fake_report.py"
    nb.write_text(FAKE_REPORT)
    lines = [f"notebook: {nb}", "studies:"]
    for s in sites:
        fail = ", fail: true" if s in failing else ""
        lines.append(f"  - name: {s}\n    parameters: {{site: {s}{fail}}}")
    path = tmp_path / "atlas.yaml"
    path.write_text("\n".join(lines) + "\n")
    return path


@pytest.mark.slow
def test_foreign_file_survives_a_run_and_a_failed_run(tmp_path, one_worker_scheduler):
    out, work = tmp_path / "generated", tmp_path / "work"
    out.mkdir()
    (out / "my_notes.md").write_text("my own page")
    pages = atlas.build_atlas(
        _atlas_matrix(tmp_path, ["A", "B"]), out, work, scheduler=one_worker_scheduler
    )
    assert [p.name for p in pages] == ["A.ipynb", "B.ipynb"]
    assert (out / "my_notes.md").read_text() == "my own page"
    manifest = studies.read_manifest(out)
    assert manifest["tool"] == atlas.TOOL and manifest["pages"] == ["A.ipynb", "B.ipynb"]
    before = {p.name: p.read_bytes() for p in out.iterdir()}
    # a failed run (site B breaks) changes nothing in --out
    with pytest.raises(studies.StudyRunError, match="1 of 2 studies failed"):
        atlas.build_atlas(
            _atlas_matrix(tmp_path, ["A", "B"], failing=["B"]),
            out,
            work,
            scheduler=one_worker_scheduler,
        )
    assert {p.name: p.read_bytes() for p in out.iterdir()} == before
    assert not [p for p in tmp_path.iterdir() if ".staging-" in p.name]
    # a rerun into its own output needs no --force (make atlas); a removed site's page goes,
    # the foreign file stays
    atlas.build_atlas(_atlas_matrix(tmp_path, ["A"]), out, work, scheduler=one_worker_scheduler)
    assert sorted(p.name for p in out.iterdir()) == ["A.ipynb", "my_notes.md", "run.json"]
    first = nbformat.read(out / "A.ipynb", as_version=4).cells[0].source
    assert first.startswith("(atlas-a)=\n# A")


def test_page_name_taken_by_a_foreign_file_refused(tmp_path):
    out = tmp_path / "generated"
    out.mkdir()
    (out / "A.ipynb").write_text("{}")
    with pytest.raises(DataFileError, match=r"'A.ipynb' exists and was not written by the atlas"):
        atlas.build_atlas(_atlas_matrix(tmp_path, ["A"]), out, tmp_path / "work")
    assert (out / "A.ipynb").read_text() == "{}"
    assert not (tmp_path / "work").exists()


def test_atlas_cli_failure_is_one_line(tmp_path):
    import subprocess
    import sys

    bad = tmp_path / "atlas.yaml"
    bad.write_text("notebook: nope.py\nstudies:\n  - name: ../x\n")
    run = subprocess.run(
        [sys.executable, "-m", "ctlib", "atlas", str(bad), "--out", str(tmp_path / "o")],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert run.returncode == 1 and "Traceback" not in run.stderr
    assert run.stderr.startswith("ctlib atlas: error: ")
    assert "not a safe file name" in run.stderr and run.stderr.count("\n") == 1


def test_pages_of_an_older_atlas_run_are_recognised(tmp_path):
    """Before manifests existed the atlas left bare pages; they are its own by their content."""
    page = atlas.title_page(_fake_report(tmp_path / "in.ipynb", "A", "A"), tmp_path / "A.ipynb")
    assert not atlas._is_atlas_page(page)  # not executed by papermill: not an atlas page
    nb = nbformat.read(page, as_version=4)
    nb.metadata["papermill"] = {"parameters": {}}
    nbformat.write(nb, page)
    assert atlas._is_atlas_page(page)
    (tmp_path / "notes.ipynb").write_text("{}")
    assert not atlas._is_atlas_page(tmp_path / "notes.ipynb")


def test_runs_of_the_atlas_before_its_move_stay_its_own(tmp_path):
    """A run.json written under the atlas's earlier tool id is recognised; another tool's is not."""
    import json

    from ctlib.book import atlas as book_atlas

    for tool, ours in (("ctlib.energy.atlas", True), ("ctlib.book.atlas", True), ("other", False)):
        folder = tmp_path / tool
        folder.mkdir()
        (folder / "run.json").write_text(json.dumps({"tool": tool}))
        assert book_atlas._owned(folder, book_atlas.ATLAS_TOOL_IDS) is ours
