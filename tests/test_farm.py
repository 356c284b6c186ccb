"""ctlib.farm: the site, the season, the verdict and the summary of one farm's assessment."""

from __future__ import annotations

import json

import numpy as np
import pytest
import shapely
from shapely.geometry import box

from ctlib import compaction, economics, farm, fields_io, layout, lca, params, screening
from ctlib.constants import DECARES_PER_HA
from ctlib.data import data_path
from ctlib.energy import analysis, pvchain, wind
from ctlib.errors import DataFileError, ParameterError

WEATHER = data_path("examples/723170TYA.CSV")
FARM = data_path(fields_io.FARM_FILE)


@pytest.fixture(scope="module")
def site():
    return farm.read_site(WEATHER)


@pytest.fixture(scope="module")
def result():
    return farm.assess(WEATHER, FARM)


def test_read_site_header(site):
    weather, info = site
    assert info.name == "GREENSBORO PIEDMONT TRIAD INT, NC"
    assert (info.lat_deg, info.lon_deg, info.elevation_m) == (36.1, -79.95, 273.0)
    assert info.file_format == "tmy3"
    assert weather.ghi_w_m2.shape == (8760,)


def test_bad_weather_file_is_the_readers_one_line(tmp_path):
    bad = tmp_path / "bad.csv"
    bad.write_text("not,a,weather,file\n1,2,3,4\n")
    with pytest.raises(DataFileError, match="not a weather file ctlib recognises"):
        farm.read_site(bad)
    with pytest.raises(DataFileError, match="does not exist"):
        farm.assess(tmp_path / "missing.epw", FARM)


def test_season_default_is_the_brightest_window(site):
    weather, _ = site
    s = farm.season_window(weather, 170, 10.0)
    assert s.placed == "brightest"
    assert s.start_day == analysis.brightest_window(weather, 170)
    assert s.mask().sum() == 170 and s.available_h == 1700.0
    assert s.end_day == s.start_day + 169


def test_season_wraps_over_the_new_year():
    s = farm.Season(350, 30, 8.0)
    mask = s.mask()
    assert mask.sum() == 30 and mask[349:].all() and mask[:14].all() and not mask[14]
    assert s.end_day == 14


@pytest.mark.parametrize(
    ("days", "start", "hours"),
    [(0, 1, 10.0), (366, 1, 10.0), (1.5, 1, 10.0), (10, 0, 10.0), (10, 1, 0.0), (10, 1, 25.0)],
)
def test_season_refuses_bad_values(days, start, hours):
    with pytest.raises(ParameterError):
        farm.Season(start, days, hours)


def test_darkest_window_is_the_smallest_week(site):
    weather, _ = site
    dark = farm.darkest_window(weather, 7)
    sums = np.convolve(weather.daily_ghi_wh_m2, np.ones(7), mode="valid")
    assert sums[dark - 1] == sums.min()
    assert dark != analysis.brightest_window(weather, 7)
    with pytest.raises(ParameterError):
        farm.darkest_window(weather, 0)


def test_season_capacity_analytic():
    s = farm.Season(1, 100, 10.0)
    daily = np.r_[np.full(50, 4.0), np.full(315, 12.0)]
    cap = farm.season_capacity(daily, 10.0, s)
    assert cap["combined_dec"] == pytest.approx(50 * 4.0 + 50 * 10.0)
    assert cap["time_dec"] == pytest.approx(1000.0)
    assert cap["energy_dec"] == pytest.approx(50 * 4.0 + 50 * 12.0)
    assert cap["n_energy_bound_days"] == 50
    v = farm.verdict(700.0, cap)
    assert v["offgrid_feasible"] and v["binding_constraint"] == "energy"
    assert not farm.verdict(701.0, cap)["offgrid_feasible"]
    with pytest.raises(ParameterError):
        farm.season_capacity(daily[:10], 10.0, s)


def test_season_budget_fits_or_not():
    s = farm.Season(1, 10, 8.0)
    assert farm.season_budget(80.0, s)["fits"]
    over = farm.season_budget(81.0, s)
    assert not over["fits"] and over["margin_h"] == pytest.approx(-1.0)


def test_screening_harvest_reproduces_the_season_mean(site):
    weather, _ = site
    p = params.reference()
    s = farm.season_window(weather, 170, 10.0)
    h = farm.screening_harvest(weather, s, p)
    hourly = pvchain.weather_pv_w(weather, float(p.pv_area_m2)) + wind.wind_power_w(
        weather.wind_m_s
    )
    mean_day_wh = hourly[np.repeat(s.mask(), 24)].sum() / 170
    r = screening.evaluate(p.replace(**h)).scalar()
    assert r["harvest_wh_per_day"] == pytest.approx(mean_day_wh, rel=1e-12)


def test_nogrid_sizing_picks_the_cheapest_zero_cell():
    p = params.reference()
    areas, caps = np.array([5.0, 10.0, 20.0]), np.array([2000.0, 8000.0])
    hours = np.array([[50, 0, 0], [10, 0, 0]])
    out = farm.nogrid_sizing(hours, areas, caps, p)
    assert out["nogrid_found"] and (out["pv_area_m2"], out["battery_kwh"]) == (10.0, 2.0)
    assert out["n_nogrid_cells"] == 4
    none = farm.nogrid_sizing(hours + 5, areas, caps, p)
    assert not none["nogrid_found"] and none["grid_h_per_yr"] == 5
    with pytest.raises(ParameterError):
        farm.nogrid_sizing(hours.T, areas, caps, p)


def test_field_hours_add_up_to_the_budget():
    fields = fields_io.farm()
    p = params.reference()
    per_field, budget = layout.farm_summary(fields, params=p)
    for acc in farm.ACCOUNTINGS:
        total = farm.field_hours(per_field, p, acc).sum() + budget.loc[acc, "travel_h"]
        assert total == pytest.approx(budget.loc[acc, "total_h"], rel=1e-12)
    with pytest.raises(ParameterError):
        farm.field_hours(per_field, p, "daily")


def test_strip_lines_one_per_round():
    field = box(0, 0, 100, 100)
    plan = layout.plan(field, 0.0, 50.0, 1.5)
    lines = farm.strip_lines(plan, field)
    assert len(lines.geoms) == plan.n_rounds
    assert lines.length == pytest.approx(plan.n_rounds * 50.0)


def test_summary_equals_direct_library_calls(result):
    s = result.summary()
    fields = fields_io.farm()
    p = params.reference()
    per_field, budget = layout.farm_summary(fields, params=p)
    area_ha = float(per_field["area_ha"].sum())
    assert s["farm_area_ha"] == pytest.approx(area_ha, rel=1e-12)
    assert s["n_rounds"] == int(per_field["rounds"].sum())
    for acc in farm.ACCOUNTINGS:
        assert s[f"{acc}_total_h"] == pytest.approx(budget.loc[acc, "total_h"], rel=1e-12)
    assert s["needed_h"] == s["per_round_total_h"] and s["accounting"] == "per_round"
    assert s["available_h"] == 170 * 10.0
    assert s["season_fits"] is (s["needed_h"] <= s["available_h"])
    pf = p.replace(farm_area_ha_per_yr=area_ha)
    assert s["npv_replacement_eur"] == pytest.approx(float(economics.npv_replacement_eur(pf)))
    assert s["npv_additive_eur"] == pytest.approx(float(economics.npv_additive_eur(pf)))
    assert s["breakeven_additive_ha_per_yr"] == pytest.approx(
        float(economics.breakeven_farm_area_ha_per_yr(pf))
    )
    co2 = lca.life_cycle_co2(pf)
    assert s["co2_diesel_tractor_kg_per_ha_yr"] == pytest.approx(
        float(co2["diesel_tractor"].total_kg_per_ha_yr)
    )
    comp = compaction.field_compaction(fields)
    assert s["tractor_compacted_ha"] == pytest.approx(comp["tractor_m2"].sum() / 1e4)
    weather, _ = farm.read_site(WEATHER)
    year = analysis.simulate_year(weather, 15.0, 9000.0)
    assert s["grid_h_per_yr"] == int(year.grid_hours)
    sweep = analysis.grid_hours_sweep([weather])[0]
    assert s["sweep_min_grid_h_per_yr"] == int(sweep.min())
    e_round = float(screening.evaluate(p).scalar()["energy_wh_per_round"])
    needed_dec = area_ha * DECARES_PER_HA
    assert s["energy_wh_per_decare"] == pytest.approx(s["n_rounds"] * e_round / needed_dec)
    daily = analysis.daily_decares(weather, 15.0, s["energy_wh_per_decare"])
    assert s["daily_p50_dec"] == pytest.approx(float(np.median(daily)))
    json.dumps(s)  # every value is a plain JSON scalar


def test_verdict_follows_the_capacities(result):
    s = result.summary()
    assert s["offgrid_feasible"] is (s["combined_capacity_dec"] >= s["needed_dec"])
    binding = "time" if s["time_capacity_dec"] <= s["energy_capacity_dec"] else "energy"
    assert s["binding_constraint"] == binding
    assert s["verdict_text"].startswith("Yes" if s["offgrid_feasible"] else "No")
    assert s["combined_capacity_dec"] <= min(s["time_capacity_dec"], s["energy_capacity_dec"])


def test_short_season_says_no_and_time_binds():
    s = farm.assess(WEATHER, FARM, season_days=10, hours_per_day=2.0).summary()
    assert s["available_h"] == 20.0 and not s["season_fits"]
    assert s["verdict"] == "no" and s["binding_constraint"] == "time"
    assert "too short" in s["verdict_text"]


def test_an_override_moves_the_dependent_keys(result):
    base = result.summary()
    bigger = farm.assess(WEATHER, FARM, overrides={"pv_area_m2": 25.0}).summary()
    assert bigger["grid_h_per_yr"] < base["grid_h_per_yr"]
    assert bigger["daily_p50_dec"] > base["daily_p50_dec"]
    assert bigger["per_round_total_h"] == base["per_round_total_h"]
    twice = farm.assess(WEATHER, FARM, passes=2, accounting="paper").summary()
    assert twice["needed_h"] == pytest.approx(2 * base["paper_total_h"])
    assert twice["worked_ha_per_yr"] == pytest.approx(2 * base["farm_area_ha"])


@pytest.mark.parametrize(
    "kwargs",
    [
        {"passes": 0},
        {"passes": 1.5},
        {"accounting": "daily"},
        {"season_days": 400},
        {"overrides": {"span_m": -1.0}},
        {"pv_model": "nope"},
    ],
)
def test_bad_arguments_raise(kwargs):
    with pytest.raises(ParameterError):
        farm.assess(WEATHER, FARM, **kwargs)


def test_wgs84_farm_file(tmp_path):
    """A farm in longitude/latitude (what users have) is read and assessed."""
    from pyproj import CRS, Transformer

    to_lonlat = Transformer.from_crs(
        fields_io.local_frame(-79.9, 36.05), CRS.from_epsg(4326), always_xy=True
    )

    def lonlat(xy):
        return np.column_stack(to_lonlat.transform(xy[:, 0] - 500.0, xy[:, 1] - 200.0))

    feats = [
        {
            "type": "Feature",
            "properties": {"id": fid},
            "geometry": shapely.geometry.mapping(shapely.transform(geom, lonlat)),
        }
        for fid, geom in fields_io.farm()["geometry"].items()
    ]
    path = tmp_path / "farm.geojson"
    path.write_text(json.dumps({"type": "FeatureCollection", "features": feats}))
    s = farm.assess(WEATHER, path).summary()
    assert s["farm_area_ha"] == pytest.approx(fields_io.farm()["area_ha"].sum(), rel=1e-6)
    assert s["n_fields"] == 5


def test_parameter_table_lists_the_changes(result):
    table = farm.parameter_table(result)
    assert list(table.index) == ["farm_area_ha_per_yr"]
    assert table.loc["farm_area_ha_per_yr", "unit"] == "ha/yr"
