"""Tests of ctlib.energy: sites, synthesiser, PV, wind, battery dispatch and the analyses."""

from __future__ import annotations

import hashlib
import subprocess
import sys
import zlib

import numpy as np
import pandas as pd
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ctlib import audit
from ctlib.energy import analysis, battery, pv, sites, weather, wind
from ctlib.errors import ParameterError

IDS = sites.site_ids()
LEDGER = audit.ledger()
SPEC_SEEDS = {
    "Konya_TR": 366968873,
    "Palencia_ES": 1436402300,
    "Beauce_FR": 1854206377,
    "DesMoines_US": 77416647,
    "Ludhiana_IN": 169173611,
    "SaoPaulo_BR": 190909148,
}
SHORT = {
    "Konya_TR": "konya",
    "Palencia_ES": "palencia",
    "Beauce_FR": "beauce",
    "DesMoines_US": "desmoines",
    "Ludhiana_IN": "ludhiana",
    "SaoPaulo_BR": "saopaulo",
}


def paper(claim_id: str) -> float:
    return float(str(LEDGER.loc[claim_id, "value"]).lstrip("≈<"))


# --- sites ---------------------------------------------------------------------------------


def test_six_sites_with_spec_seeds():
    assert IDS == tuple(SPEC_SEEDS)
    for sid, seed in SPEC_SEEDS.items():
        assert sites.weather_seed(sid) == seed == zlib.crc32(sid.encode()) % 2**32
        assert sites.load_site(sid).seed == seed


def test_site_rows_are_complete():
    s = sites.load_site("Beauce_FR")
    assert len(s.kt) == len(s.wind_m_s) == len(s.temp_c) == 12
    assert s.lat_deg == pytest.approx(48.37)
    assert s.published_ghi_kwh_m2 == 1136


def test_unknown_site_is_named():
    with pytest.raises(ParameterError, match=r"Atlantis.*known sites"):
        sites.load_site("Atlantis")


def test_bad_site_row_names_column(tmp_path, monkeypatch):
    frame = sites.site_table()
    frame.loc[0, "kt_03"] = 1.7
    frame.to_csv(tmp_path / sites.SITES_FILE, index=False)
    monkeypatch.setenv("CTLIB_DATA", str(tmp_path))
    sites._table.cache_clear()
    sites.load_site.cache_clear()
    try:
        with pytest.raises(Exception, match=r"kt_03.*1\.7.*\[0.0, 1.0\]"):
            sites.load_site(frame.loc[0, "site_id"])
    finally:
        monkeypatch.delenv("CTLIB_DATA")
        sites._table.cache_clear()
        sites.load_site.cache_clear()


# --- synthesiser ---------------------------------------------------------------------------


def test_calendar_is_non_leap_year():
    day, hour, month = weather.calendar()
    assert len(day) == 8760 and day[-1] == 365 and hour[-1] == 23
    assert np.bincount(month)[1:].tolist() == [d * 24 for d in weather.DAYS_PER_MONTH]
    assert day[24 * 59] == 60 and month[24 * 59] == 3  # 1 March is day 60


def test_declination_cooper_limits():
    n = np.arange(1, 366)
    dec = weather.declination_deg(n)
    assert dec.max() == pytest.approx(23.45, abs=0.01)
    assert dec.min() == pytest.approx(-23.45, abs=0.01)
    assert abs(dec[80 - 1]) < 0.5  # near the March equinox


def test_solar_geometry_against_pvlib():
    """Our zenith equals pvlib's analytical zenith with Cooper's declination and the same
    mid-hour solar-time hour angle (no equation of time, D-18)."""
    pvlib = pytest.importorskip("pvlib")
    lat = 37.87
    day, hour, _ = weather.calendar()
    cz = weather.cos_zenith(lat, day, hour)
    dec = pvlib.solarposition.declination_cooper69(day)  # radians
    ha = np.radians(15.0 * (hour + 0.5 - 12))
    zen = pvlib.solarposition.solar_zenith_analytical(np.radians(lat), ha, dec)
    np.testing.assert_allclose(cz, np.cos(zen), atol=1e-9)


def test_haurwitz_matches_pvlib():
    pvlib = pytest.importorskip("pvlib")
    zen = np.linspace(0, 89.0, 200)
    ours = weather.haurwitz_ghi_w_m2(np.cos(np.radians(zen)))
    theirs = pvlib.clearsky.haurwitz(pd.Series(zen))["ghi"].to_numpy()
    # pvlib uses the exponent 0.059 of Haurwitz's paper; the spec (original study) 0.057:
    # same curve up to the factor exp(0.002 / cos z), i.e. +0.2 % overhead
    cz = np.cos(np.radians(zen))
    np.testing.assert_allclose(ours, theirs * np.exp(0.002 / cz), rtol=1e-9)
    assert np.all((ours / theirs - 1)[zen < 60] < 0.005)
    assert weather.haurwitz_ghi_w_m2(-0.2) == 0.0


@pytest.mark.parametrize("sid", IDS)
def test_synthetic_weather_invariants(sid):
    w = weather.site_weather(sid)
    s = sites.load_site(sid)
    cz = weather.cos_zenith(s.lat_deg, w.day_of_year, w.hour)
    assert np.all(w.ghi_w_m2 >= 0)
    assert np.all(w.ghi_w_m2[cz <= 0] == 0)  # no sun, no light
    assert np.all(w.ghi_w_m2 <= weather.haurwitz_ghi_w_m2(cz) + 1e-9)  # clear-sky cap
    assert np.all(w.wind_m_s >= 0)
    # diurnal temperature: monthly mean plus a 5 K sinusoid peaking at 14:00
    t = w.temp_air_c.reshape(365, 24)
    assert np.all(np.argmax(t, axis=1) == 14)
    jan = t[:31].mean()
    assert jan == pytest.approx(s.temp_c[0], abs=1e-9)


@pytest.mark.parametrize("sid", IDS)
def test_synthesised_ghi_against_published(sid):
    """Ledger site_*_synth_ghi: within ±4 % at five sites; Ludhiana ≈ −10 % ± 3 pp (D-18)."""
    w = weather.site_weather(sid)
    s = sites.load_site(sid)
    dev = w.annual_ghi_kwh_m2 / s.published_ghi_kwh_m2 - 1
    if sid == "Ludhiana_IN":
        assert dev == pytest.approx(-0.10, abs=0.03)
    else:
        assert abs(dev) <= 0.04
    spec = {"Konya_TR": 1713, "Palencia_ES": 1484, "Beauce_FR": 1173, "DesMoines_US": 1419}
    spec |= {"Ludhiana_IN": 1698, "SaoPaulo_BR": 1716}
    assert w.annual_ghi_kwh_m2 == pytest.approx(spec[sid], abs=0.5)  # class S: exact recipe


def test_wind_weibull_mean_matches_monthly():
    w = weather.site_weather("DesMoines_US")
    s = sites.load_site("DesMoines_US")
    annual_mean = np.mean(np.asarray(s.wind_m_s)[w.month - 1])
    assert w.wind_m_s.mean() == pytest.approx(annual_mean, rel=0.02)


def test_same_seed_same_series_and_generator_accepted():
    s = sites.load_site("Konya_TR")
    a = weather.synthesise(s)
    b = weather.synthesise(s, seed=np.random.default_rng(s.seed))
    np.testing.assert_array_equal(a.ghi_w_m2, b.ghi_w_m2)
    c = weather.synthesise(s, seed=1)
    assert not np.array_equal(a.ghi_w_m2, c.ghi_w_m2)
    with pytest.raises(ParameterError, match="seed"):
        weather.synthesise(s, seed=-3)


def _digest_in_subprocess() -> str:
    code = (
        "import hashlib; from ctlib.energy import weather as w;"
        "x = w.site_weather('Palencia_ES');"
        "print(hashlib.sha256(x.ghi_w_m2.tobytes() + x.wind_m_s.tobytes()).hexdigest())"
    )
    return subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True
    ).stdout.strip()


def test_weather_identical_across_processes():
    """D-17: the seed does not depend on the process (no salted hash())."""
    x = weather.site_weather("Palencia_ES")
    here = hashlib.sha256(x.ghi_w_m2.tobytes() + x.wind_m_s.tobytes()).hexdigest()
    assert _digest_in_subprocess() == here == _digest_in_subprocess()


# --- PV and wind ---------------------------------------------------------------------------


def test_pv_power_formula_and_temperature():
    # T_air = 0 °C -> T_cell = 25 °C: η = 0.20 exactly
    assert pv.pv_power_w(1000.0, 0.0, 15.0) == pytest.approx(1000 * 15 * 0.2 * 0.95 * 0.96)
    hot = pv.pv_power_w(1000.0, 25.0, 1.0)
    assert hot == pytest.approx(1000 * 0.2 * (1 - 0.004 * 25) * 0.95 * 0.96)
    assert pv.pv_power_w(0.0, 20.0, 15.0) == 0.0
    np.testing.assert_allclose(
        pv.pv_power_w(500.0, 10.0, np.array([1.0, 2.0]))[1] / 2, pv.pv_power_w(500.0, 10.0, 1.0)
    )


def test_pv_rejects_bad_input():
    with pytest.raises(ParameterError, match="ghi_w_m2"):
        pv.pv_power_w(-5.0, 10.0, 15.0)
    with pytest.raises(ParameterError, match="area_m2"):
        pv.pv_power_w(500.0, 10.0, -1.0)


def test_wind_curve():
    assert wind.wind_power_w(2.4) == 0.0
    assert wind.wind_power_w(26.0) == 0.0
    assert wind.wind_power_w(20.0) == 600.0
    v = 6.0
    assert wind.wind_power_w(v) == pytest.approx(0.5 * 1.225 * 2 * v**3 * 0.3)
    # ledger pvw_vawt_rated_speed: ≈ 12 (11.8) m/s ± 3 %
    assert wind.rated_speed_m_s() == pytest.approx(11.8, rel=0.03)
    assert wind.wind_power_w(wind.rated_speed_m_s()) == pytest.approx(600.0)
    with pytest.raises(ParameterError, match="wind_m_s"):
        wind.wind_power_w(-1.0)


@given(st.floats(0, 30), st.floats(0, 30))
def test_wind_power_monotone_below_cut_out(a, b):
    lo, hi = sorted((a, b))
    if hi <= wind.CUT_OUT_M_S:
        assert wind.wind_power_w(lo) <= wind.wind_power_w(hi)


# --- load and battery ----------------------------------------------------------------------


def test_duty_load_daily_energy():
    _, hour, _ = weather.calendar()
    load = battery.duty_load_w(hour[:24])
    assert load.sum() == pytest.approx(12900.0)  # 2 kW x 6 h + 50 W x 18 h
    assert (load[9:15] == 2000).all() and load[15] == 50 and load[8] == 50
    # ledger pvw_daily_energy: ≈ 12 kWh/day delivered at 2 kW over 6 h
    assert load[load == 2000].sum() / 1e3 == pytest.approx(paper("pvw_daily_energy"))


def test_duty_load_operating_season():
    day, hour, _ = weather.calendar()
    days = np.zeros(365, dtype=bool)
    days[100:270] = True
    load = battery.duty_load_w(hour, day, active_days=days)
    assert load.reshape(365, 24).sum(axis=1)[0] == pytest.approx(1200.0)
    assert load.reshape(365, 24).sum(axis=1)[150] == pytest.approx(12900.0)
    with pytest.raises(ParameterError, match="active_days"):
        battery.duty_load_w(hour, day, active_days=days[:10])


def test_dispatch_hand_example():
    """Three hours worked by hand: charge with loss, clip at 95 %, empty to 10 % + grid."""
    net = np.array([1000.0, 9000.0, -9000.0, -9000.0])
    r = battery.dispatch(net, 10_000.0, record=True)
    soc = r.soc_wh
    assert soc[0] == pytest.approx(5000 + 960)
    assert soc[1] == pytest.approx(9500)  # 5000 W limit x 0.96 exceeds the room: fill exactly
    assert r.curtail_wh[1] == pytest.approx(9000 - (9500 - 5960) / 0.96)
    assert soc[2] == pytest.approx(9500 - 5000 / 0.96)  # discharge limit 5 kW
    assert r.grid_import_wh[2] == pytest.approx(4000)
    assert soc[3] == pytest.approx(1000)  # emptied to the band
    assert r.grid_import_wh[3] == pytest.approx(9000 - (9500 - 5000 / 0.96 - 1000) * 0.96)
    assert int(r.grid_hours) == 2


@settings(max_examples=40, deadline=None)
@given(
    st.lists(st.floats(-6000, 6000), min_size=1, max_size=60),
    st.floats(0, 30_000),
)
def test_dispatch_energy_balance_and_band(net_list, cap):
    net = np.array(net_list)
    r = battery.dispatch(net, cap, record=True)
    assert np.all(r.soc_wh >= 0.10 * cap - 1e-6) and np.all(r.soc_wh <= 0.95 * cap + 1e-6)
    assert np.all(r.grid_import_wh >= -1e-9) and np.all(r.curtail_wh >= -1e-9)
    # bus balance each hour: harvest - load = charge - discharge + curtail - grid
    np.testing.assert_allclose(
        net, r.charge_wh - r.discharge_wh + r.curtail_wh - r.grid_import_wh, atol=1e-6
    )
    # storage balance: ΔSoC = η_c·charge − discharge/η_d
    dsoc = r.soc_wh[-1] - 0.5 * cap
    np.testing.assert_allclose(
        dsoc, 0.96 * r.charge_wh.sum() - r.discharge_wh.sum() / 0.96, atol=1e-6
    )


def test_dispatch_vectorised_equals_cell_by_cell():
    w = weather.site_weather("Beauce_FR")
    areas = np.array([5.0, 15.0, 25.0])
    caps = np.array([3000.0, 9000.0])
    grid = analysis.grid_hours_sweep([w], areas, caps)
    assert grid.shape == (1, 2, 3)
    for i, c in enumerate(caps):
        for j, a in enumerate(areas):
            single = analysis.simulate_year(w, a, c)
            assert int(single.grid_hours) == grid[0, i, j]


def test_more_hardware_never_more_grid_hours():
    g = analysis.grid_hours_sweep([weather.site_weather("Konya_TR")])[0]
    assert np.all(np.diff(g, axis=1) <= 0)  # more PV area
    assert np.all(np.diff(g, axis=0) <= 0)  # more battery


def test_dispatch_rejects_bad_band():
    with pytest.raises(ParameterError, match="soc_start_frac"):
        battery.dispatch(np.zeros(3), 1000.0, soc_start_frac=0.05)
    with pytest.raises(ParameterError, match="capacity_wh"):
        battery.dispatch(np.zeros(3), -1.0)
    with pytest.raises(ParameterError, match="incompatible shapes"):
        battery.dispatch(np.zeros((3, 4)), np.ones(5))


# --- analyses: the paper's numbers ----------------------------------------------------------


@pytest.mark.parametrize("sid", IDS)
def test_phase3_percentiles(sid):
    """Ledger p3_<site>_p10/p50/p90 at the ledger tolerance (±15 % P10, ±10 % P50/P90)."""
    d = analysis.daily_decares(weather.site_weather(sid))
    ours = analysis.percentiles(d)
    for q, value, tol in zip(("p10", "p50", "p90"), ours, (0.15, 0.10, 0.10), strict=True):
        assert value == pytest.approx(paper(f"p3_{SHORT[sid]}_{q}"), rel=tol)


@pytest.mark.parametrize("sid", IDS)
def test_best_week_grid_free(sid):
    """Ledger p3_bestweek_zero_grid: zero imports, SoC within the band (D-51)."""
    w = weather.site_weather(sid)
    start = analysis.brightest_window(w)
    expected = {"Konya_TR": 174, "Palencia_ES": 177, "Beauce_FR": 182, "DesMoines_US": 158}
    expected |= {"Ludhiana_IN": 144, "SaoPaulo_BR": 20}
    assert start == expected[sid]
    r, flows = analysis.simulate_window(w, start)
    assert int(r.grid_hours) == 0 and r.grid_wh == 0
    assert r.soc_low_wh >= 900 - 1e-9 and r.soc_high_wh <= 8550 + 1e-9
    assert flows["pv_w"].shape == (168,)


def test_brightest_window_does_not_wrap():
    w = weather.site_weather("SaoPaulo_BR")
    assert 1 <= analysis.brightest_window(w) <= 359
    with pytest.raises(ParameterError, match="start_day"):
        analysis.simulate_window(w, 362)


def test_grid_sweep_minima_and_reference():
    ws = [weather.site_weather(s) for s in IDS]
    g = analysis.grid_hours_sweep(ws)
    minima = dict(zip(IDS, g.min(axis=(1, 2)), strict=True))
    assert minima["Palencia_ES"] == pytest.approx(paper("p3_palencia_min_grid"), rel=0.20)
    assert minima["Beauce_FR"] == pytest.approx(paper("p3_beauce_min_grid"), rel=0.20)
    assert minima["Beauce_FR"] >= 100  # p3_beauce_never_offgrid
    star = {s: int(analysis.simulate_year(w).grid_hours) for s, w in zip(IDS, ws, strict=True)}
    # D-15: the paper's readouts are not reproduced; the model's values are the spec's
    assert star["Konya_TR"] == 1052 and star["SaoPaulo_BR"] == 919
    assert star["SaoPaulo_BR"] > 100


def test_harvest_alpha():
    """Ledger site_alpha_fit (owned by the envelope chapter): |α − 0.169| ≤ 0.005 (D-44)."""
    fit = analysis.harvest_alpha()
    assert abs(fit.alpha - 0.169) <= 0.005
    assert fit.alpha == pytest.approx(0.1695, abs=5e-4)
    assert min(fit.per_site, key=fit.per_site.get) == "Ludhiana_IN"
    assert set(fit.per_site) == set(IDS)


def test_calendar_grid_layout():
    daily = np.arange(365, dtype=float)
    g = analysis.calendar_grid(daily)
    assert g.shape == (12, 31)
    assert g[1, 27] == 31 + 27 and np.isnan(g[1, 28]) and np.isnan(g[3, 30])
    assert np.nansum(g) == daily.sum()
    with pytest.raises(ParameterError, match="365"):
        analysis.calendar_grid(np.ones(10))


def test_weather_check_rejects_short_series():
    w = weather.site_weather("Konya_TR")
    bad = weather.Weather(
        "x",
        w.ghi_w_m2[:10],
        w.dhi_w_m2,
        w.dni_w_m2,
        w.wind_m_s,
        w.temp_air_c,
        w.day_of_year,
        w.hour,
        w.month,
    )
    with pytest.raises(ParameterError, match="8760"):
        analysis.daily_decares(bad)


def test_ludhiana_shortfall_explained():
    """Ludhiana's −10 %: its monthly Kt imply less than published, the cap removes more."""
    s = sites.load_site("Ludhiana_IN")
    implied = weather.clearness_scaled_annual_kwh_m2(s)
    share = weather.clear_sky_clipping_share(s)
    assert implied < s.published_ghi_kwh_m2
    synth = weather.site_weather("Ludhiana_IN").annual_ghi_kwh_m2
    # the cloud factor has mean 1, so synthesised ≈ implied × (1 − clipped share)
    assert synth == pytest.approx(implied * (1 - share), rel=0.01)
    assert share > weather.clear_sky_clipping_share(sites.load_site("Beauce_FR"))


# --- boundary validation (issue 13: the fuzz gaps of harvest_alpha and Haurwitz) ----------


@pytest.mark.parametrize("bad", [0.0, np.array([]), np.ones((2, 3, 4)), -1.0, "abc"])
def test_harvest_alpha_area_is_one_positive_number(bad):
    with pytest.raises(ParameterError, match="pv_area_m2"):
        analysis.harvest_alpha(sites=["Konya_TR"], pv_area_m2=bad)


@pytest.mark.parametrize("bad", ["abc", float("nan"), 1.5, None])
def test_haurwitz_refuses_a_bad_cosine(bad):
    with pytest.raises(ParameterError, match="cos_z"):
        weather.haurwitz_ghi_w_m2(bad)
