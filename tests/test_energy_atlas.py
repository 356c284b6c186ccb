"""The site atlas: study matrix, page titling and the site-report template's parameters."""

from __future__ import annotations

from pathlib import Path

import nbformat
import pytest

from ctlib import studies
from ctlib.energy import atlas, sites
from ctlib.errors import DataFileError

ROOT = Path(__file__).resolve().parents[1]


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
    from test_energy_tmy import write_epw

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
