"""ctlib.figures.interactive: explorable figures with both MIME types, offline, stable ids."""

from __future__ import annotations

import base64
import importlib.util
import re
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pytest

from ctlib import cache, envelope, uncertainty
from ctlib.energy import chapter
from ctlib.errors import ParameterError
from ctlib.figures import interactive

ROOT = Path(__file__).resolve().parents[1]
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"

#: units each figure's hover text and axis titles must name
HOVER_UNITS = {
    "fig-envelope-maps": ("ha/yr", "kWh/m²/yr", "MWh/yr", "yr", "EUR"),
    "fig-energy-grid-hours": ("m²", "kWh", "h/yr"),
    "fig-energy-calendar": ("decares/day",),
    "fig-uq-sobol": ("[-]", "[dec/day]"),
}


# The two chapter results the figures draw, through the disk cache (ctlib.cache: keyed on the
# library, the data and the environment, so a rerun of unchanged code reads them back).
@pytest.fixture(scope="module")
def energy_run():
    return cache.cached("ctlib.energy.chapter.run", chapter.run)


@pytest.fixture(scope="module")
def study():
    return cache.cached("ctlib.uncertainty.study", uncertainty.study)


@pytest.fixture(scope="module")
def figures(energy_run, study):
    return {
        f.name: f
        for f in (
            interactive.envelope_maps(),
            interactive.grid_hours_maps(energy_run),
            interactive.calendars(energy_run),
            interactive.sobol_indices(study),
        )
    }


def test_the_four_figures_carry_their_book_names(figures):
    assert set(figures) == set(HOVER_UNITS)


@pytest.mark.parametrize("name", sorted(HOVER_UNITS))
def test_bundle_has_html_and_png(figures, name):
    bundle = figures[name]._repr_mimebundle_()
    assert {"text/html", "image/png", "text/plain"} <= set(bundle)
    png = base64.b64decode(bundle["image/png"])
    assert png.startswith(PNG_SIGNATURE)
    assert len(png) > 10_000  # a real figure, not an empty canvas
    html = bundle["text/html"]
    assert f'id="{name}-plot"' in html
    assert "Plotly.newPlot" in html


@pytest.mark.parametrize("name", sorted(HOVER_UNITS))
def test_html_loads_no_script_from_anywhere(figures, name):
    html = figures[name].html()
    assert not re.search(r"<script[^>]*\bsrc\s*=", html, flags=re.IGNORECASE)
    assert "http://" not in html and "https://" not in html
    assert "cdn" not in html.lower()


@pytest.mark.parametrize("name", sorted(HOVER_UNITS))
def test_hover_text_names_the_units(figures, name):
    plot = figures[name].plot
    hovers = [t.hovertemplate for t in plot.data if t.hovertemplate]
    assert len(hovers) == len(plot.data)  # every trace explains itself on hover
    text = " ".join(hovers)
    for unit in HOVER_UNITS[name]:
        assert unit in text, (name, unit)


@pytest.mark.parametrize("name", sorted(HOVER_UNITS))
def test_axis_titles_carry_units(figures, name):
    layout = figures[name].plot.layout
    titles = [
        layout[key].title.text
        for key in layout
        if re.fullmatch(r"[xy]axis\d*", key) and layout[key].title.text
    ]
    assert titles
    for title in titles:
        assert re.search(r"\[[^\]]+\]", title) or title in ("Month", "Day of month"), title


@pytest.mark.parametrize("name", sorted(HOVER_UNITS))
def test_static_figure_is_closed(figures, name):
    """The inline backend must not show the matplotlib twin a second time."""
    assert not plt.fignum_exists(figures[name].static.number)


def test_div_id_and_html_are_the_same_on_every_call(figures, energy_run, study):
    """A second call gives the div id and the HTML of the first (the module's figures)."""
    pairs = [
        (figures["fig-envelope-maps"], interactive.envelope_maps()),
        (figures["fig-energy-calendar"], interactive.calendars(energy_run)),
        (figures["fig-energy-grid-hours"], interactive.grid_hours_maps(energy_run)),
        (figures["fig-uq-sobol"], interactive.sobol_indices(study)),
    ]
    for a, b in pairs:
        assert a is not b
        assert a.div_id == b.div_id == f"{a.name}-plot"
        assert a.html() == b.html()


def test_div_id_follows_the_name():
    f = interactive.envelope_maps(name="fig-other")
    assert f.div_id == "fig-other-plot"
    assert 'id="fig-other-plot"' in f.html()


@pytest.mark.parametrize("name", ["", "Fig-caps", "fig one", "1fig", 'fig"><script>', None])
def test_bad_name_is_refused(name):
    with pytest.raises(ParameterError, match="name"):
        interactive.envelope_maps(name=name)


@pytest.mark.parametrize("k", [0, 10_000, 2.5])
def test_bad_k_is_refused(study, k):
    with pytest.raises(ParameterError, match="k"):
        interactive.sobol_indices(study, k=k)


def test_sobol_panels_show_k_inputs(study):
    f = interactive.sobol_indices(study, k=5)
    bars = [t for t in f.plot.data if t.type == "bar"]
    assert len(bars) == 2 * len(uncertainty.TARGETS)
    assert all(len(t.y) == 5 for t in bars)


def test_breakeven_line_matches_the_closed_form(figures):
    """The drawn break-even (area where harvest = demand, per GHI row) inverts eq:harvest."""
    env = envelope.sweep()
    line = next(t for t in figures["fig-envelope-maps"].plot.data if t.name == "break-even")
    area = np.array(line.x, dtype=float)
    expected = (env.harvest_kwh[:, 0] - env.idle_kwh_per_yr) / env.energy_kwh_per_ha
    inside = (expected > env.area_ha_per_yr[0]) & (expected < env.area_ha_per_yr[-1])
    assert inside.sum() > 10
    # interpolation in log(area) between cell centres: within 1 % of the linear inverse
    np.testing.assert_allclose(area[inside], expected[inside], rtol=0.01)
    assert np.isnan(area[~inside]).all()


def test_calendar_blank_cells_are_the_non_days(figures, energy_run):
    heat = [t for t in figures["fig-energy-calendar"].plot.data if t.type == "heatmap"]
    assert len(heat) == len(energy_run.ids)
    z = np.array(heat[0].z, dtype=float)
    assert z.shape == (12, 31)
    assert np.isnan(z).sum() == 12 * 31 - 365


def test_the_wheel_ships_the_plotly_js_the_book_serves():
    spec = importlib.util.spec_from_file_location(
        "offline_plotly", ROOT / "book" / "_ext" / "offline_plotly.py"
    )
    ext = importlib.util.module_from_spec(spec)
    sys.modules["offline_plotly"] = ext
    spec.loader.exec_module(ext)
    from plotly.offline import get_plotlyjs_version

    js = ext._bundled_js()
    assert js.stat().st_size > 1_000_000
    assert get_plotlyjs_version() in js.read_text(encoding="utf-8")[:500]
