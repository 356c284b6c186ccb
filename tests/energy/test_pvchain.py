"""Tests of ctlib.energy.pvchain and of the pv_model switch of the hourly analyses."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ctlib.energy import analysis, pv, pvchain, weather, wind
from ctlib.energy.battery import dispatch, duty_load_w
from ctlib.errors import ParameterError

PAPER_SWITCHES = {"temperature_model": "paper", "aoi_model": None, "inverter_model": "paper"}


@pytest.fixture(scope="module")
def konya() -> weather.Weather:
    return weather.site_weather("Konya_TR")


@pytest.fixture(scope="module")
def beauce() -> weather.Weather:
    return weather.site_weather("Beauce_FR")


# ---- the chain --------------------------------------------------------------------------


def test_chain_with_paper_switches_is_the_paper_model(konya):
    """Analytic limit: horizontal, +25 K, no AOI loss, flat inverter = pv_power_w."""
    chain = pvchain.pv_chain(konya, **PAPER_SWITCHES).ac_w_per_m2
    paper = pv.pv_power_w(konya.ghi_w_m2, konya.temp_air_c, 1.0)
    np.testing.assert_allclose(chain, paper, rtol=1e-12, atol=1e-9)


def test_aoi_loss_only_removes_energy(konya):
    out = pvchain.pv_chain(konya)
    assert np.all(out.effective_w_m2 <= out.poa_w_m2 * pv.SOILING_FACTOR + 1e-9)
    # horizontal array: the plane-of-array irradiance is the GHI itself
    np.testing.assert_allclose(out.poa_w_m2, konya.ghi_w_m2, atol=1e-9)


def test_sapm_cell_is_air_temperature_at_night_and_warmer_in_sun(konya):
    out = pvchain.pv_chain(konya)
    night = konya.ghi_w_m2 == 0
    np.testing.assert_allclose(out.temp_cell_c[night], konya.temp_air_c[night])
    sunny = konya.ghi_w_m2 > 1.0
    assert np.all(out.temp_cell_c[sunny] > konya.temp_air_c[sunny])
    # irradiance-weighted cell rise: well below the paper's constant 25 K
    rise = np.average(out.temp_cell_c - konya.temp_air_c, weights=konya.ghi_w_m2)
    assert 5.0 < rise < 25.0


def test_inverter_clips_at_its_nameplate(konya):
    ratio = 1.0
    out = pvchain.pv_chain(konya, dc_ac_ratio=ratio)
    nameplate = 1000.0 * pv.MODULE_EFF / ratio
    assert out.ac_w_per_m2.max() <= nameplate + 1e-9
    assert np.all(out.ac_w_per_m2 <= out.dc_w_per_m2 + 1e-12)
    assert np.all(out.ac_w_per_m2 >= 0.0)


def test_power_is_linear_in_area(konya):
    p = pvchain.weather_pv_power_w(konya, np.array([1.0, 15.0]))
    assert p.shape == (8760, 2)
    np.testing.assert_allclose(p[:, 1], 15.0 * p[:, 0], rtol=1e-14)


def test_synthetic_geometry_matches_the_synthesiser(konya):
    geom = pvchain.weather_geometry(konya)
    assert np.all(geom.zenith_deg[konya.ghi_w_m2 > 0] < 90.0)
    # morning sun in the east, afternoon sun in the west (northern hemisphere)
    up = geom.zenith_deg < 90
    morning = up & (konya.hour < 12)
    afternoon = up & (konya.hour >= 12)
    assert np.all(geom.azimuth_deg[morning] < 180.0)
    assert np.all(geom.azimuth_deg[afternoon] > 180.0)


def test_tilting_towards_the_equator_gains_at_high_latitude(beauce):
    flat = pvchain.pv_chain(beauce).ac_w_per_m2.sum()
    tilted = pvchain.pv_chain(beauce, tilt_deg=35.0, surface_azimuth_deg=180.0).ac_w_per_m2.sum()
    facing_north = pvchain.pv_chain(beauce, tilt_deg=35.0, surface_azimuth_deg=0.0)
    assert tilted > 1.05 * flat
    assert facing_north.ac_w_per_m2.sum() < flat


def test_faiman_and_sapm_are_close(konya):
    sapm = pvchain.pv_chain(konya).ac_w_per_m2.sum()
    faiman = pvchain.pv_chain(konya, temperature_model="faiman").ac_w_per_m2.sum()
    assert abs(faiman / sapm - 1) < 0.03


@settings(max_examples=40, deadline=None)
@given(
    g=st.floats(0.0, 1400.0),
    dg=st.floats(1.0, 300.0),
    t=st.floats(-30.0, 45.0),
    v=st.floats(0.0, 20.0),
    model=st.sampled_from(["sapm", "faiman"]),
)
def test_cell_temperature_rises_with_irradiance(g, dg, t, v, model):
    lo = pvchain.cell_temperature_c(g, t, v, model)
    hi = pvchain.cell_temperature_c(g + dg, t, v, model)
    assert hi > lo
    assert lo >= t - 1e-9


@pytest.mark.parametrize(
    "kwargs",
    [
        {"temperature_model": "noct"},
        {"aoi_model": "ashrae"},
        {"inverter_model": "sandia"},
        {"tilt_deg": 95.0},
        {"surface_azimuth_deg": -10.0},
        {"soiling": 1.2},
        {"dc_ac_ratio": 0.1},
        {"module_eff": 0.0},
    ],
)
def test_bad_chain_options_raise(konya, kwargs):
    with pytest.raises(ParameterError, match=next(iter(kwargs))):
        pvchain.pv_chain(konya, **kwargs)


def test_unknown_synthetic_site_raises(konya):
    stranger = replace(konya, site_id="Atlantis")
    with pytest.raises(ParameterError, match="site_id"):
        pvchain.pv_chain(stranger)


def test_bad_weather_is_refused(konya):
    bad = replace(konya, temp_air_c=np.full(8760, 120.0))
    with pytest.raises(ParameterError, match="temp_air_c"):
        pvchain.pv_chain(bad)


# ---- the switch: pv_model="paper" is the paper's model, bit for bit ---------------------


def _old_harvest_w(w: weather.Weather, area) -> np.ndarray:
    """The hourly harvest exactly as it was computed before the switch existed."""
    area = np.asarray(area, dtype=float)
    pv_per_m2 = pv.pv_power_w(w.ghi_w_m2, w.temp_air_c, 1.0)
    shape = (-1,) + (1,) * area.ndim
    return pv_per_m2.reshape(shape) * area + wind.wind_power_w(w.wind_m_s).reshape(shape)


def _old_net(w: weather.Weather, area) -> np.ndarray:
    area = np.asarray(area, dtype=float)
    demand = duty_load_w(w.hour, w.day_of_year)
    return _old_harvest_w(w, area) - demand.reshape((-1,) + (1,) * area.ndim)


@pytest.mark.parametrize("kwargs", [{}, {"pv_model": "paper"}])
def test_paper_switch_is_bit_identical(konya, kwargs):
    area = analysis.SWEEP_AREAS_M2
    assert np.array_equal(analysis.harvest_w(konya, area, **kwargs), _old_harvest_w(konya, area))
    old_daily = _old_harvest_w(konya, 15.0).reshape(365, 24).sum(axis=1)
    new_daily = analysis.daily_decares(konya, 15.0, 1.0, **kwargs)
    assert np.array_equal(new_daily, old_daily)
    old = dispatch(_old_net(konya, 15.0), 9000.0)
    new = analysis.simulate_year(konya, 15.0, 9000.0, **kwargs)
    assert int(new.grid_hours) == int(old.grid_hours)
    assert np.array_equal(new.soc_low_wh, old.soc_low_wh)


def test_paper_switch_sweep_and_alpha_are_bit_identical():
    ids = ("Konya_TR", "Beauce_FR")
    ws = [weather.site_weather(s) for s in ids]
    area, cap = analysis.SWEEP_AREAS_M2, analysis.SWEEP_BATTERY_WH
    old_net = np.stack([_old_net(w, area) for w in ws], axis=1)[:, :, None, :]
    old = dispatch(old_net, cap[None, :, None]).grid_hours
    assert np.array_equal(analysis.grid_hours_sweep(ws, area, cap, pv_model="paper"), old)
    fit = analysis.harvest_alpha(ids, 15.0, pv_model="paper")
    for s, w in zip(ids, ws, strict=True):
        e = float(pv.pv_power_w(w.ghi_w_m2, w.temp_air_c, 15.0).sum())
        assert fit.per_site[s] == e / (15.0 * w.annual_ghi_kwh_m2 * 1e3)
    assert fit == analysis.harvest_alpha(ids, 15.0)


def test_paper_switch_window_is_bit_identical(konya):
    default, flows = analysis.simulate_window(konya, 170, 7, 15.0, 9000.0)
    paper, flows_p = analysis.simulate_window(konya, 170, 7, 15.0, 9000.0, pv_model="paper")
    assert np.array_equal(flows["pv_w"], flows_p["pv_w"])
    assert int(default.grid_hours) == int(paper.grid_hours)
    assert np.array_equal(default.soc_low_wh, paper.soc_low_wh)
    sl = slice(24 * 169, 24 * 176)
    assert np.array_equal(flows["pv_w"], pv.pv_power_w(konya.ghi_w_m2, konya.temp_air_c, 15.0)[sl])


def test_pvlib_switch_runs_the_chain(konya):
    chain = pvchain.weather_pv_power_w(konya, 15.0)
    harvest = analysis.harvest_w(konya, 15.0, pv_model="pvlib")
    np.testing.assert_allclose(harvest - chain, wind.wind_power_w(konya.wind_m_s), atol=1e-9)
    np.testing.assert_allclose(pvchain.weather_pv_w(konya, 15.0, "pvlib"), chain)
    _, flows = analysis.simulate_window(konya, 170, 7, 15.0, 9000.0, pv_model="pvlib")
    np.testing.assert_allclose(flows["pv_w"], chain[24 * 169 : 24 * 176])
    fit = analysis.harvest_alpha(("Konya_TR",), 15.0, pv_model="pvlib")
    assert fit.alpha == pytest.approx(chain.sum() / (15.0 * konya.annual_ghi_kwh_m2 * 1e3))
    sweep = analysis.grid_hours_sweep([konya], [10.0, 20.0], [9000.0], pv_model="pvlib")
    star = analysis.simulate_year(konya, 20.0, 9000.0, pv_model="pvlib")
    assert int(sweep[0, 0, 1]) == int(star.grid_hours)


@pytest.mark.parametrize("bad", ["PVWatts", "", None, 3])
def test_bad_pv_model_raises(konya, bad):
    with pytest.raises(ParameterError, match="pv_model"):
        analysis.harvest_w(konya, 15.0, pv_model=bad)
    with pytest.raises(ParameterError, match="pv_model"):
        analysis.harvest_alpha(("Konya_TR",), pv_model=bad)


# ---- weather read from typical-year files ------------------------------------------------


@pytest.mark.parametrize("fmt", ["epw", "pvgis_json"])
def test_file_weather_uses_the_files_location(tmp_path, konya, fmt):
    """A year read by ctlib.energy.tmy gets pvlib's sun at the file's location."""
    from weather_files import write_epw, write_pvgis_json

    from ctlib.energy import tmy

    path = tmp_path / ("konya.epw" if fmt == "epw" else "konya.json")
    (write_epw if fmt == "epw" else write_pvgis_json)(path, konya)
    w = tmy.read_typical_year(path)
    geom = pvchain.weather_geometry(w)
    synth = pvchain.weather_geometry(konya)
    # same latitude: equal noon elevations up to the equation of time and the clock offset
    noon = (w.hour == 11) | (w.hour == 12)
    assert np.max(np.abs(geom.zenith_deg[noon] - synth.zenith_deg[noon])) < 8.0
    e_file = pvchain.pv_chain(w).ac_w_per_m2.sum()
    e_synth = pvchain.pv_chain(konya).ac_w_per_m2.sum()
    assert e_file == pytest.approx(e_synth, rel=0.03)


def test_file_weather_whose_file_is_gone_raises(konya):
    from ctlib.errors import DataFileError

    gone = replace(konya, source="/nonexistent/konya.epw")
    with pytest.raises(DataFileError, match="does not exist"):
        pvchain.pv_chain(gone)


@pytest.mark.parametrize("bad", [np.zeros((2, 3)), np.array([])])
def test_synthetic_geometry_refuses_an_array_latitude(bad):
    from ctlib.energy import pvchain
    from ctlib.errors import ParameterError

    with pytest.raises(ParameterError, match="lat_deg"):
        pvchain.synthetic_geometry(bad, np.arange(1, 4), np.arange(3))
