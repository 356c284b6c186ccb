"""Tests of ctlib.energy.validation: the paper's PV model against PVWatts v8 and the chain."""

from __future__ import annotations

import numpy as np
import pytest

from ctlib.energy import analysis, pv, pvchain, validation
from ctlib.errors import ParameterError

LABELS = tuple(validation.TMY_FILES)


@pytest.fixture(scope="module")
def result() -> validation.Result:
    return validation.run()


def test_pvwatts_and_our_chain_agree_on_the_three_files(result):
    """The independent check of the chain: annual AC within the stated tolerance."""
    ratio = result.annual["pvlib/pvwatts"]
    assert set(ratio.index) == set(LABELS)
    assert np.all(np.abs(ratio - 1.0) < validation.PVWATTS_AGREEMENT_TOL), ratio.to_dict()


@pytest.mark.parametrize("label", LABELS)
def test_pvwatts_sees_the_same_sun_and_plane(label):
    """Same timing convention: PVWatts' angle of incidence is our zenith at mid-hour."""
    ty = validation.read_pvlib_tmy(label)
    out = validation.pvwatts_ac_w(ty)
    up = (out["aoi_deg"] > 0) & (out["aoi_deg"] < 85) & (ty.weather.ghi_w_m2 > 0)
    assert up.sum() > 3000
    np.testing.assert_allclose(out["aoi_deg"][up], ty.geometry.zenith_deg[up], atol=0.05)
    # horizontal plane: PVWatts' POA is the file's GHI up to its beam/diffuse closure
    assert out["poa_w_m2"].sum() == pytest.approx(ty.weather.ghi_w_m2.sum(), rel=0.01)


def test_the_paper_model_is_the_library_model(result):
    for label in LABELS:
        w = validation.read_pvlib_tmy(label).weather
        e = pv.pv_power_w(w.ghi_w_m2, w.temp_air_c, result.config.area_m2).sum() / 1e3
        assert result.annual.loc[label, "paper_kwh"] == e
    assert result.config.area_m2 == pytest.approx(analysis.REFERENCE_PV_AREA_M2)


def test_the_paper_offset_runs_the_cells_too_hot(result):
    a = result.annual
    assert np.all(a["paper_cell_rise_k"] == pv.CELL_OFFSET_K)
    for model in ("pvlib", "pvwatts"):
        rise = a[f"{model}_cell_rise_k"]
        assert np.all((rise > 3.0) & (rise < 0.7 * pv.CELL_OFFSET_K)), rise.to_dict()


def test_decomposition_signs_and_closure(result):
    d = result.decomposition
    assert np.all(d["cell temperature"] > 0)  # a cooler cell gives more
    assert np.all(d["angle of incidence"] < 0)  # the cover reflects light
    assert np.all(d["inverter"] < 0)  # part-load efficiency below the flat 96 %
    total = d[list(validation.DECOMPOSITION_STEPS)].sum(axis=1) + d["interaction"]
    np.testing.assert_allclose(total, d["all (chain)"], atol=1e-12)
    assert np.all(d["interaction"].abs() < 1.0)
    ratio = result.annual["pvlib_kwh"] / result.annual["paper_kwh"]
    np.testing.assert_allclose(100 * (ratio - 1), d["all (chain)"], rtol=1e-12)


def test_monthly_energy_adds_up_to_the_year(result):
    for model in ("paper", "pvwatts", "pvlib"):
        year = result.monthly[f"{model}_kwh"].groupby(level="file").sum()
        np.testing.assert_allclose(
            year[list(LABELS)], result.annual.loc[list(LABELS), f"{model}_kwh"]
        )


def test_wind_against_windpowerlib(result):
    wd = result.wind
    # same curve, independent implementation: within 0.5 %
    np.testing.assert_allclose(wd["windpowerlib_curve_kwh"], wd["ours_kwh"], rtol=0.005)
    # the logarithmic profile slows the wind below the 10 m anemometer
    assert np.all(wd["windpowerlib_hub_kwh"] < wd["windpowerlib_density_kwh"])
    # air density: the cold Aleutian site gains over ρ = 1.225 kg/m³, warm Miami loses
    assert wd.loc["SandPoint_AK", "windpowerlib_density_kwh"] > wd.loc["SandPoint_AK", "ours_kwh"]
    assert wd.loc["Miami_FL", "windpowerlib_density_kwh"] < wd.loc["Miami_FL", "ours_kwh"]


def test_summary_and_frame(result):
    s = result.summary()
    assert s["max_abs_pvlib_vs_pvwatts_pct"] < 100 * validation.PVWATTS_AGREEMENT_TOL
    assert all(isinstance(v, float) for v in s.values())
    assert all(k.endswith(("_kwh", "_pct", "_k")) for k in s)
    assert all(k.replace("_", "").isalnum() for k in s)
    assert "effect_all_chain_Greensboro_NC_pct" in s
    frame = result.frame()
    frame.iloc[0, 0] = -1.0  # a copy
    assert result.annual.iloc[0, 0] != -1.0


def test_faiman_chain_also_agrees_with_pvwatts():
    r = validation.run(validation.Config(files=("Greensboro_NC",), temperature_model="faiman"))
    assert (
        abs(r.annual.loc["Greensboro_NC", "pvlib/pvwatts"] - 1) < validation.PVWATTS_AGREEMENT_TOL
    )


def test_site_results_paper_is_the_paper_reproduction():
    ids = ("Konya_TR", "Beauce_FR")
    paper = validation.site_results("paper", ids)
    for s in ids:
        w = analysis.site_weather(s)
        assert paper.loc[s, "grid_hours_ref_h"] == int(analysis.simulate_year(w).grid_hours)
        pcts = analysis.percentiles(analysis.daily_decares(w))
        assert paper.loc[s, "p50_dec_per_day"] == pcts[1]
    assert paper.attrs["alpha_median"] == analysis.harvest_alpha(ids).alpha
    chain = validation.site_results("pvlib", ids)
    assert np.all(chain["harvest_kwh"] != paper["harvest_kwh"])
    sweep = analysis.grid_hours_sweep([analysis.site_weather(s) for s in ids], pv_model="pvlib")
    assert list(chain["min_grid_hours_h"]) == [int(sweep[k].min()) for k in range(2)]


@pytest.mark.parametrize(
    "kwargs",
    [
        {"files": ()},
        {"files": ("Paris",)},
        {"capacity_kw": 0.0},
        {"temperature_model": "paper"},
        {"hub_height_m": 0.5},
        {"roughness_m": 5.0},
    ],
)
def test_bad_config_raises(kwargs):
    with pytest.raises(ParameterError, match=next(iter(kwargs))):
        validation.Config(**kwargs)


def test_bad_calls_raise():
    with pytest.raises(ParameterError, match="label"):
        validation.read_pvlib_tmy("Atlantis")
    ty = validation.read_pvlib_tmy("Greensboro_NC")
    with pytest.raises(ParameterError, match="capacity_kw"):
        validation.pvwatts_ac_w(ty, capacity_kw=-1.0)
    with pytest.raises(ParameterError, match="roughness_m"):
        validation.windpowerlib_energy_kwh(ty, hub_height_m=1.0, roughness_m=1.5)
    with pytest.raises(ParameterError, match="pv_model"):
        validation.site_results("pvwatts")


def test_typical_year_is_a_full_checked_year():
    for label in LABELS:
        ty = validation.read_pvlib_tmy(label)
        assert ty.weather.ghi_w_m2.shape == (8760,)
        assert np.all(ty.pressure_pa > 8e4) and np.all(ty.pressure_pa < 1.1e5)
        # the chain accepts the file's geometry
        assert pvchain.pv_chain(ty.weather, ty.geometry).ac_w_per_m2.sum() > 0


def _fake_site_results(offset: float):
    import pandas as pd

    cols = list(validation.SITE_BY_MODEL_COLUMNS)
    data = {c: [offset + 10 * i + j for i in range(3)] for j, c in enumerate(cols)}
    return pd.DataFrame(data, index=pd.Index(["A", "B", "C"], name="site_id"))


def test_site_by_model_is_the_side_by_side_table_in_long_form():
    results = {"paper": _fake_site_results(0.0), "pvlib": _fake_site_results(0.5)}
    long = validation.site_by_model(results)
    wide = validation.site_side_by_side(results)
    assert list(long.index.names) == ["site", "PV model"]
    assert list(long.index) == [(s, m) for s in "ABC" for m in ("paper", "pvlib")]
    assert list(long.columns) == list(validation.SITE_BY_MODEL_COLUMNS.values())
    assert all("[" in c for c in long.columns)  # units in every heading
    for key, heading in validation.SITE_BY_MODEL_COLUMNS.items():
        for model in results:
            side = wide[f"{validation.SIDE_BY_SIDE_COLUMNS[key]} ({model})"]
            assert list(long.xs(model, level="PV model")[heading]) == list(side)
    assert len(long.columns) + long.index.nlevels <= 8  # fits the A4 width


def test_site_by_model_needs_a_model():
    with pytest.raises(ParameterError, match="results"):
        validation.site_by_model({})
