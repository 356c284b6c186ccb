"""The energy-validation chapter's summary and tables (ctlib.energy.validation_chapter)."""

from __future__ import annotations

import pytest

from ctlib.energy import pv, validation, validation_chapter
from ctlib.errors import ParameterError


@pytest.fixture(scope="module")
def r() -> validation_chapter.ValidationRun:
    return validation_chapter.run()


def test_summary_equals_direct_calls(r):
    v = r.summary()
    res = validation.run()
    assert v["paper_vs_pvwatts_pct_lo"] == pytest.approx(res.ranges()["paper_vs_pvwatts_pct_lo"])
    both = {m: validation.site_results(m) for m in pv.PV_MODELS}
    changes = validation.site_changes(both["paper"], both["pvlib"])
    assert v["alpha_pvlib_ratio"] == pytest.approx(changes["alpha_pvlib"])
    assert v["p50_drop_max_decares_per_day"] == pytest.approx(changes["p50_drop_max"])
    assert v["beauce_min_chain_h"] == both["pvlib"].loc["Beauce_FR", "min_grid_hours_h"]
    assert v["area_m2"] == pytest.approx(15.0)  # 3 kW at 20 % module efficiency


def test_summary_keys_carry_units(r):
    units = ("_pct", "_k", "_h", "_m", "_m2", "_kw", "_ratio", "_decares_per_day", "_lo", "_hi")
    for key in r.summary():
        assert key.startswith("n_") or key.endswith(units) or key == "order_word", key


def test_config_override_moves_dependent_keys(r):
    higher = validation_chapter.summary(validation.Config(hub_height_m=10.0))
    assert higher["hub_m"] == 10.0
    assert higher["hub_loss_pct_hi"] < r.summary()["hub_loss_pct_hi"]  # closer to 10 m
    with pytest.raises(ParameterError):
        validation_chapter.run(validation.Config(hub_height_m=0.1))


def test_frames(r):
    assert list(r.annual_frame().index) == list(validation_chapter.FILE_NAMES.values())
    assert all(c.endswith("[%]") for c in r.decomposition_frame().columns)
    assert "and rotor at 3 m [kWh/yr]" in r.wind_frame().columns
    sites = r.sites_frame()
    assert len(sites) == 12 and list(sites.index.names) == ["site", "PV model"]
    assert sites.index.get_level_values("site").nunique() == 6
    head = r.headline()
    assert head["alpha_pvlib"] == r.both["pvlib"].attrs["alpha_median"]
