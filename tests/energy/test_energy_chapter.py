"""The energy chapter's run, summary and tables (ctlib.energy.chapter)."""

from __future__ import annotations

import dataclasses
import inspect

import numpy as np
import pytest

from ctlib import params
from ctlib.energy import analysis, battery, chapter, weather
from ctlib.errors import ParameterError


@pytest.fixture(scope="module")
def values() -> dict:
    return chapter.summary()


def test_exposed_defaults_equal_the_model_defaults():
    # the chapter quotes DUTY_DEFAULTS and DISPATCH_DEFAULTS: they must be the models' own
    for config, func in (
        (chapter.DUTY_DEFAULTS, battery.duty_load_w),
        (chapter.DISPATCH_DEFAULTS, battery.dispatch),
    ):
        sig = inspect.signature(func).parameters
        for field in dataclasses.fields(config):
            assert sig[field.name].default == getattr(config, field.name), field.name


def test_summary_equals_direct_calls(values):
    w = weather.site_weather("Konya_TR")
    star = int(analysis.simulate_year(w).grid_hours)
    assert values["star_konya_h"] == values["star_Konya_TR_h"] == star
    daily = analysis.daily_decares(weather.site_weather("Beauce_FR"))
    assert values["p10_beauce_decares_per_day"] == pytest.approx(analysis.percentiles(daily)[0])
    assert values["alpha_ratio"] == pytest.approx(analysis.harvest_alpha().alpha)
    assert values["load_day_kwh"] == pytest.approx(12.9)
    assert values["annual_load_kwh"] == pytest.approx(365 * 12.9)
    assert values["n_hours_per_year"] == "8 760"


def test_summary_invariants(values):
    assert values["star_min_h"] <= values["star_konya_h"] <= values["star_max_h"]
    for sid in ("Konya_TR", "Beauce_FR", "Palencia_ES"):
        assert values[f"min_{sid}_h"] <= values[f"star_{sid}_h"]
        assert (
            values[f"p10_{sid}_decares_per_day"]
            <= values[f"p50_{sid}_decares_per_day"]
            <= values[f"p90_{sid}_decares_per_day"]
        )
    assert values["konya_plus_h"] <= values["star_konya_h"]  # a bigger array never needs more
    assert values["alpha_min_ratio"] <= values["alpha_ratio"] <= values["alpha_max_ratio"]
    assert values["alpha_ratio"] < values["alpha_ideal_ratio"]


def test_override_moves_dependent_keys(values):
    bigger = chapter.summary(params.reference(pv_area_m2=25.0))
    assert bigger["area_m2"] == 25.0
    assert bigger["star_konya_h"] < values["star_konya_h"]
    assert bigger["harvest_konya_kwh"] > values["harvest_konya_kwh"]
    assert bigger["rated_power_w"] == values["rated_power_w"]  # the turbine is not the array


def test_bad_pv_model():
    with pytest.raises(ParameterError):
        chapter.run(pv_model="pvwatts")


def test_frames_and_headline(values):
    r = chapter.run()
    assert list(r.rows) == [r.names[s].split(",")[0] for s in r.ids]
    grid = r.grid_frame()
    assert grid["grid hours at 15 m², 9 kWh"].tolist() == [r.star[s] for s in r.ids]
    assert np.allclose(r.alpha_frame()["α [-]"], [r.fit.per_site[s] for s in r.ids])
    assert len(r.sites_frame()) == values["n_sites"]
    designs, out = r.off_reference()
    assert len(designs) == len(out) == 3
    assert out["grid_hours"].is_monotonic_decreasing  # more PV and battery, fewer grid hours
    assert r.headline()["best_week_grid_hours"] == values["week_grid_total_h"]
