"""Tests of the discounted cash-flow model (ctlib.economics): textbook identities, the paper's
values of tab:cashflow, tab:npv-farmsize and sec:tornado, broadcasting and bad input."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ctlib import economics as eco
from ctlib import params
from ctlib.errors import DataFileError, ParameterError

REF = params.reference()


# ------------------------------------------------------------------ textbook primitives


def test_annuity_factor_matches_explicit_sum_and_spec_value():
    assert eco.annuity_factor(0.08, 15) == pytest.approx(8.559479, abs=1e-6)
    r = np.array([0.01, 0.05, 0.12, 0.3])
    explicit = sum((1 + r) ** -t for t in range(1, 16))
    np.testing.assert_allclose(eco.annuity_factor(r, 15), explicit, rtol=1e-12)


def test_annuity_factor_zero_rate_limit_is_horizon():
    assert eco.annuity_factor(0.0, 15) == 15.0
    # continuous through r = 0 (the series branch joins the closed form)
    assert eco.annuity_factor(1e-10, 15) == pytest.approx(15.0, rel=1e-8)
    assert eco.annuity_factor(2e-9, 15) == pytest.approx(eco.annuity_factor(0.0, 15), rel=1e-7)


def test_npv_of_known_annuity():
    # 1000 EUR/yr for 10 years at 6 % after an outlay of 5000 EUR: textbook 2360.09 EUR
    flows = np.r_[-5000.0, np.full(10, 1000.0)]
    assert eco.npv_of_flows_eur(flows, 0.06) == pytest.approx(-5000 + 1000 * 7.360087, abs=0.01)
    assert eco.npv_of_flows_eur(flows, 0.0) == pytest.approx(5000.0)


def test_crf_identity_and_spec_value():
    assert eco.capital_recovery_factor(0.08, 15) == pytest.approx(0.116830, abs=1e-6)
    r = np.linspace(-0.5, 0.5, 21)
    n = 15
    closed = np.where(
        np.abs(r) < 1e-12, 1 / n, r * (1 + r) ** n / np.where(r == 0, 1, (1 + r) ** n - 1)
    )
    np.testing.assert_allclose(eco.capital_recovery_factor(r, n), closed, rtol=1e-10)
    np.testing.assert_allclose(eco.capital_recovery_factor(r, n) * eco.annuity_factor(r, n), 1.0)
    assert eco.capital_recovery_factor(0.0, 20) == pytest.approx(1 / 20)


def test_present_value():
    assert eco.present_value_eur(3420, 0.08, 8) == pytest.approx(1847.72, abs=0.01)
    assert eco.present_value_eur(100, 0.1, 0) == 100


def test_payback_zero_rate_limit_is_simple_ratio():
    """cf_payback_r0_limit: at r = 0 the discounted payback is capex / annual saving."""
    assert eco.payback_yr(870, 735.2, 0.0, 15) == pytest.approx(870 / 735.2, rel=1e-12)
    assert eco.payback_yr(870, 735.2, 0.0, 15) == pytest.approx(1.1834, abs=1e-4)
    # and the discounted payback tends to it as r -> 0
    assert eco.payback_yr(870, 735.2, 1e-7, 15) == pytest.approx(870 / 735.2, rel=1e-6)


@settings(max_examples=60, deadline=None)
@given(
    delta=st.floats(1.0, 1e5),
    saving=st.floats(1.0, 1e4),
    rate=st.floats(0.0, 0.3),
)
def test_payback_brackets_the_zero_crossing(delta, saving, rate):
    pb = float(eco.payback_yr(delta, saving, rate, 30))
    if pb >= 30:
        assert -delta + saving * eco.annuity_factor(rate, 30) < 0 or pb == 30
        return
    n = int(np.floor(pb)) + 1
    before = -delta + (saving * eco.annuity_factor(rate, n - 1) if n > 1 else 0.0)
    after = -delta + saving * eco.annuity_factor(rate, n)
    assert before <= 1e-9 * delta and after >= -1e-9 * delta
    # never shorter than the undiscounted payback
    assert pb >= delta / saving - 1e-9


def test_payback_special_cases():
    assert eco.payback_yr(-100, 50, 0.08, 15) == 0.0
    assert eco.payback_yr(0, 0, 0.08, 15) == 0.0
    assert np.isinf(eco.payback_yr(870, 0, 0.08, 15))
    assert np.isinf(eco.payback_yr(870, -10, 0.08, 15))
    assert eco.payback_yr(1e6, 10, 0.08, 15) == 15  # not repaid within the horizon


def test_payback_broadcasts():
    out = eco.payback_yr(
        np.array([870.0, 1740.0])[:, None], np.array([300.0, 735.2, 1500]), 0.08, 15
    )
    assert out.shape == (2, 3)
    assert np.all(np.diff(out, axis=1) < 0) and np.all(out[1] > out[0])


# ------------------------------------------------------------------ cash flow (tab:cashflow)


def test_capex_from_items():
    """eco_capex_total: 17 800 + 7 500 + 9 x 380 + 15 x 110 + 1 500 + 4 000."""
    assert eco.capex_from_items_eur(REF) == 35870
    assert eco.capex_from_items_eur(REF) == REF.capex_eur
    assert eco.battery_pack_eur(REF) == 3420
    q = REF.replace(battery_eur_per_kwh=np.array([250.0, 500.0]))
    np.testing.assert_allclose(eco.capex_from_items_eur(q), [35870 - 1170, 35870 + 1080])


def test_reference_cash_flow_lines():
    """cf_fuel_avoided, cf_diesel_maint, cf_ct_maint, cf_grid, cf_net_saving."""
    cf = eco.annual_cash_flow(REF)
    assert cf.fuel_avoided_eur_per_yr == pytest.approx(420.0, abs=1e-9)
    assert cf.diesel_maintenance_avoided_eur_per_yr == pytest.approx(1750.0)
    assert cf.cabletract_maintenance_eur_per_yr == pytest.approx(-1434.8)
    assert cf.grid_eur_per_yr == 0.0 and cf.cable_replacement_eur_per_yr == 0.0
    assert cf.net_saving_eur_per_yr == pytest.approx(735.2)
    assert sum(v for k, v in cf.lines().items() if k != "net_saving_eur_per_yr") == pytest.approx(
        735.2
    )


def test_reference_npv_payback_and_battery():
    """cf_npv +3575 (spec 3575.2), cf_payback 1.30, cf_battery_pv -1848, cf_capex_diff -870."""
    assert eco.npv_replacement_eur(REF) == pytest.approx(3575.2, abs=0.05)
    assert eco.discounted_payback_yr(REF) == pytest.approx(1.300, abs=5e-4)
    assert eco.battery_replacement_pv_eur(REF) == pytest.approx(1847.72, abs=0.01)
    assert eco.capex_at_risk_eur(REF) == 870
    assert eco.npv_replacement_eur(REF) == pytest.approx(735.2 * 8.559479 - 870 - 1847.72, abs=0.01)


def test_npv_equals_npv_of_the_yearly_stream():
    for frame in eco.FRAMES:
        flows = eco.cash_flow_by_year_eur(REF, frame=frame)
        assert flows.shape == (16,)
        assert flows[8] == pytest.approx(735.2 - 3420)
        assert eco.npv_of_flows_eur(flows, REF.discount_rate) == pytest.approx(
            eco.npv_eur(REF, frame=frame), abs=1e-8
        )


def test_additive_frame_and_breakeven():
    """cf_additive -31 425 and the ~240 ha/yr break-even (D-23), plus the consistent variant."""
    assert eco.npv_additive_eur(REF) == pytest.approx(-31424.8, abs=0.05)
    assert eco.breakeven_farm_area_ha_per_yr(REF) == pytest.approx(243.53, abs=0.01)
    assert eco.npv_additive_eur(
        REF.replace(farm_area_ha_per_yr=float(eco.breakeven_farm_area_ha_per_yr(REF)))
    ) == pytest.approx(0.0, abs=1e-6)
    assert eco.npv_additive_eur(REF, keeps_diesel_maintenance=False) == pytest.approx(-46404, abs=1)
    assert eco.breakeven_farm_area_ha_per_yr(
        REF, additive_keeps_diesel_maintenance=False
    ) == pytest.approx(347.7, abs=0.1)
    # replacement frame: the NPV at zero area is -870 + 315.2 AF - 1847.7 = -19.8 EUR, so a
    # fraction of a hectare already breaks even; with a dearer tractor it is positive at any size
    npv0 = -870 + 315.2 * eco.annuity_factor(0.08, 15) - 1847.72
    assert eco.breakeven_farm_area_ha_per_yr(REF, frame="replacement") == pytest.approx(
        -npv0 / (16.8 * eco.annuity_factor(0.08, 15)), abs=1e-4
    )
    dear = REF.replace(diesel_tractor_eur=45000)
    assert eco.breakeven_farm_area_ha_per_yr(dear, frame="replacement") == 0.0
    assert np.isinf(eco.breakeven_farm_area_ha_per_yr(REF.replace(diesel_l_per_decare=0.0)))


def test_breakeven_does_not_depend_on_the_area_in_params():
    q = REF.replace(farm_area_ha_per_yr=np.array([1.0, 25.0, 500.0]))
    np.testing.assert_allclose(eco.breakeven_farm_area_ha_per_yr(q), 243.532, atol=1e-3)


@pytest.mark.parametrize(
    ("cable", "saving", "npv", "payback"),
    [("dyneema", 555.2, 2034.5, 1.748), ("steel", 675.2, 3061.6, 1.423)],
)
def test_cable_replacement_line(cable, saving, npv, payback):
    """cf_net_with_cable, cf_npv_with_cable, cf_payback_with_cable (spec models §11)."""
    q = REF.replace(cable_replacement_eur_per_yr=eco.cable_replacement_lines()[cable])
    assert eco.annual_cash_flow(q).net_saving_eur_per_yr == pytest.approx(saving, abs=0.05)
    assert eco.npv_replacement_eur(q) == pytest.approx(npv, abs=0.05)
    assert eco.discounted_payback_yr(q) == pytest.approx(payback, abs=5e-4)


def test_grid_import_reduces_the_saving_linearly():
    grid = np.array([0.0, 100.0, 1000.0])
    cf = eco.annual_cash_flow(REF, grid_kwh_per_yr=grid)
    np.testing.assert_allclose(cf.net_saving_eur_per_yr, 735.2 - 0.18 * grid)
    d = eco.npv_replacement_eur(REF, grid_kwh_per_yr=grid) - eco.npv_replacement_eur(REF)
    np.testing.assert_allclose(d, -0.18 * grid * eco.annuity_factor(0.08, 15))


def test_lcoe():
    """D-52: 233.7 EUR/ha for CableTract, 250.4 for the diesel tractor at 25 ha/yr."""
    assert eco.lcoe_eur_per_ha(REF) == pytest.approx(233.65, abs=0.01)
    assert eco.diesel_lcoe_eur_per_ha(REF) == pytest.approx(250.36, abs=0.01)


# ------------------------------------------------------------------ tab:npv-farmsize

PAPER_FARMSIZE = {  # area: NPV 5 %, 8 %, 12 %, payback 8 % (as printed)
    1: (261, 124, 10, 3.06),
    5: (959, 699, 468, 2.50),
    10: (1831, 1418, 1040, 2.02),
    25: (4446, 3575, 2756, 1.30),
    50: (8806, 7170, 5617, 0.81),
    100: (17525, 14360, 11338, 0.47),
}


def test_npv_farmsize_table_matches_paper_within_1_eur_and_001_yr():
    """npv_*: every cell of tab:npv-farmsize within 1 EUR, payback within 0.01 yr."""
    table = eco.farm_size_table(REF)
    for area, (r5, r8, r12, pb) in PAPER_FARMSIZE.items():
        row = table.loc[float(area)]
        assert row["npv_5pct_eur"] == pytest.approx(r5, abs=1.0)
        assert row["npv_8pct_eur"] == pytest.approx(r8, abs=1.0)
        assert row["npv_12pct_eur"] == pytest.approx(r12, abs=1.0)
        assert row["payback_yr"] == pytest.approx(pb, abs=0.01)
    npv = table[["npv_5pct_eur", "npv_8pct_eur", "npv_12pct_eur"]].to_numpy()
    assert (npv > 0).all()  # npv_all_positive
    assert np.all(np.diff(npv, axis=0) > 0) and np.all(np.diff(npv, axis=1) < 0)
    assert np.all(np.diff(table["payback_yr"]) < 0)


def test_npv_vectorised_matches_scalar_calls():
    areas = np.array([1.0, 25.0, 100.0])
    rates = np.array([0.05, 0.12])
    grid = eco.npv_replacement_eur(
        REF.replace(farm_area_ha_per_yr=areas[:, None], discount_rate=rates[None, :])
    )
    assert grid.shape == (3, 2)
    for i, a in enumerate(areas):
        for j, r in enumerate(rates):
            one = eco.npv_replacement_eur(REF.replace(farm_area_ha_per_yr=a, discount_rate=r))
            assert grid[i, j] == pytest.approx(float(one), rel=1e-12)
    pb = eco.discounted_payback_yr(REF.replace(farm_area_ha_per_yr=areas[:, None]))
    assert pb.shape == (3, 1)


def test_additive_minus_replacement_is_the_tractor_price():
    q = REF.replace(farm_area_ha_per_yr=np.geomspace(1, 1000, 7), discount_rate=0.05)
    diff = eco.npv_replacement_eur(q) - eco.npv_additive_eur(q)
    np.testing.assert_allclose(diff, REF.diesel_tractor_eur)


# ------------------------------------------------------------------ tornado (fig:f14)

SPEC_TORNADO = {  # driver: (NPV at lower bound, NPV at upper bound) from spec models §12
    "tractor_price": (-3564.7, 17854.9),
    "farm_area": (1418.2, 14360.2),
    "cabletract_maintenance": (9715.8, -2565.4),
    "diesel_maintenance": (-2416.4, 9566.8),
    "main_unit_capex": (8354.1, -1203.7),
    "battery_price": (5777.9, 1541.9),
    "anchor_capex": (5588.8, 1561.6),
    "diesel_volume": (2376.9, 5971.9),
    "install_cost": (4917.6, 2232.8),
    "diesel_price": (2034.5, 4602.3),
    "discount_rate": (4446.3, 2756.1),
    "battery_year": (3267.7, 3838.8),
}


def test_tornado_values_order_and_sign_flips():
    tor = eco.tornado()
    assert tor.attrs["baseline_npv_eur"] == pytest.approx(3575.2, abs=0.05)
    assert list(tor.index) == list(SPEC_TORNADO)  # sorted by swing, as in the spec
    for driver, (lo, hi) in SPEC_TORNADO.items():
        assert tor.loc[driver, "npv_lower_eur"] == pytest.approx(lo, abs=0.1), driver
        assert tor.loc[driver, "npv_upper_eur"] == pytest.approx(hi, abs=0.1), driver
    # tor_top_driver, tor_n_drivers: exactly the four drivers the paper names can flip the sign
    assert tor.index[0] == "tractor_price"
    assert set(tor.index[tor["crosses_zero"]]) == {
        "tractor_price",
        "cabletract_maintenance",
        "diesel_maintenance",
        "main_unit_capex",
    }
    assert (tor.loc[["farm_area", "diesel_price", "diesel_volume"], "npv_min_eur"] > 0).all()
    # the paper's rounded statements (tor_tractor_30k/45k, tor_farm_10/100), half a unit of 0.1 kEUR
    assert tor.loc["tractor_price", "npv_lower_eur"] / 1e3 == pytest.approx(-3.6, abs=0.05)
    assert tor.loc["tractor_price", "npv_upper_eur"] / 1e3 == pytest.approx(17.9, abs=0.05)
    assert tor.loc["farm_area", "npv_lower_eur"] / 1e3 == pytest.approx(1.4, abs=0.05)
    assert tor.loc["farm_area", "npv_upper_eur"] / 1e3 == pytest.approx(14.4, abs=0.05)
    # every bar contains the baseline (monotone drivers)
    base = tor.attrs["baseline_npv_eur"]
    assert ((tor["npv_min_eur"] <= base) & (tor["npv_max_eur"] >= base)).all()


def test_tornado_capex_items_move_maintenance_too():
    # +3 560 EUR on the Main Unit costs the capex itself plus 4 % maintenance every year
    tor = eco.tornado()
    expected = -3560 - 0.04 * 3560 * eco.annuity_factor(0.08, 15)
    assert tor.loc["main_unit_capex", "npv_upper_eur"] - tor.attrs["baseline_npv_eur"] == (
        pytest.approx(float(expected), abs=1e-6)
    )


def test_tornado_custom_driver_table_and_validation():
    drivers = eco.tornado_drivers().iloc[:2].copy()
    assert len(eco.tornado(drivers=drivers)) == 2
    bad = drivers.copy()
    bad.loc[bad.index[0], "parameter"] = "no_such_param"
    with pytest.raises(DataFileError, match="no_such_param"):
        eco.tornado(drivers=bad)
    flipped = drivers.copy()
    flipped.loc[flipped.index[0], ["lower", "upper"]] = [45000, 30000]
    with pytest.raises(DataFileError, match="below upper"):
        eco.tornado(drivers=flipped)
    with pytest.raises(ParameterError, match="scalar"):
        eco.tornado(REF.replace(farm_area_ha_per_yr=np.array([1.0, 2.0])))


# ------------------------------------------------------------------ bad input


@pytest.mark.parametrize(
    ("override", "match"),
    [
        ({"diesel_price_eur_l": -1.0}, "diesel_price_eur_l"),
        ({"diesel_tractor_eur": -5.0}, "diesel_tractor_eur"),
        ({"horizon_yr": 0}, "horizon_yr"),
        ({"discount_rate": -0.2}, "discount_rate"),
    ],
)
def test_bad_parameters_rejected(override, match):
    with pytest.raises(ParameterError, match=match):
        eco.npv_replacement_eur(params.reference(**override))


def test_battery_replacement_beyond_horizon_rejected():
    with pytest.raises(
        ParameterError, match=r"battery_replacement_year: value 8 yr.*horizon_yr = 5"
    ):
        eco.npv_replacement_eur(REF.replace(horizon_yr=5))
    with pytest.raises(ParameterError, match="battery_replacement_year"):
        eco.npv_additive_eur(REF.replace(battery_replacement_year=np.array([8, 20])))


@pytest.mark.parametrize("rate", [-1.0, -1.5])
def test_rate_at_or_below_minus_one_rejected(rate):
    with pytest.raises(ParameterError, match=r"rate: value .* outside the allowed range \(-1"):
        eco.annuity_factor(rate, 15)
    with pytest.raises(ParameterError, match="rate"):
        eco.payback_yr(870, 735.2, rate, 15)


@pytest.mark.parametrize("horizon", [0, -3, 2.5])
def test_bad_horizon_rejected(horizon):
    with pytest.raises(ParameterError, match="horizon_yr"):
        eco.annuity_factor(0.08, horizon)


def test_other_bad_inputs():
    with pytest.raises(ParameterError, match="grid_kwh_per_yr"):
        eco.annual_cash_flow(REF, grid_kwh_per_yr=-1.0)
    with pytest.raises(ParameterError, match="frame"):
        eco.npv_eur(REF, frame="lease")  # type: ignore[arg-type]
    with pytest.raises(ParameterError, match="NaN"):
        eco.payback_yr(np.nan, 1.0, 0.08, 15)
    with pytest.raises(ParameterError, match="flows_eur"):
        eco.npv_of_flows_eur(5.0, 0.08)


def test_data_files_have_sources():
    tor = eco.tornado_drivers()
    assert len(tor) == 12 and tor["source"].notna().all()
    assert set(tor["tag"]) <= {"paper", "chosen", "orig"}
    assert eco.cable_replacement_lines() == {"steel": 60.0, "dyneema": 180.0}
    assert isinstance(eco.farm_size_table(), pd.DataFrame)


def test_cumulative_position_runs_from_minus_delta_to_npv():
    pos = eco.cumulative_discounted_position_eur(REF)
    assert pos.shape == (16,)
    assert pos[0] == pytest.approx(-870.0)
    assert pos[-1] == pytest.approx(float(eco.npv_replacement_eur(REF)))
    assert pos[1] < 0 < pos[2]  # payback 1.30 yr lies in year 2
    assert pos[8] < pos[7]  # the battery replacement


@pytest.mark.parametrize(
    "func",
    [
        eco.npv_replacement_eur,
        eco.npv_additive_eur,
        eco.discounted_payback_yr,
        eco.breakeven_farm_area_ha_per_yr,
        eco.lcoe_eur_per_ha,
        lambda q: eco.annual_cash_flow(q).net_saving_eur_per_yr,
    ],
)
def test_model_functions_broadcast_and_stay_finite(func):
    q = REF.replace(
        farm_area_ha_per_yr=np.array([1.0, 25.0, 100.0])[:, None, None],
        discount_rate=np.array([0.05, 0.12])[None, :, None],
        diesel_price_eur_l=np.array([0.8, 1.4, 1.8, 2.2])[None, None, :],
    )
    out = func(q)
    assert np.shape(out) == (3, 2, 4)
    assert np.isfinite(out).all()


def test_reference_with_itemised_capex_follows_the_items():
    assert eco.reference_with_itemised_capex().capex_eur == 35870
    q = eco.reference_with_itemised_capex(main_unit_eur=21360)
    assert q.capex_eur == 35870 + 3560
    assert eco.npv_replacement_eur(q) == pytest.approx(-1203.7, abs=0.05)
    # an explicit capex wins; parameters outside the bill leave it alone
    assert (
        eco.reference_with_itemised_capex(main_unit_eur=21360, capex_eur=30000).capex_eur == 30000
    )
    assert eco.reference_with_itemised_capex(farm_area_ha_per_yr=50).capex_eur == 35870


def test_farm_area_for_payback_inverts_the_payback():
    """D-34: payback below one year from about 37 ha/yr; exact inverse at any target."""
    a1 = float(eco.farm_area_for_payback_ha_per_yr(REF, 1.0))
    assert a1 == pytest.approx((870 * 1.08 - 315.2) / 16.8, rel=1e-12)
    targets = np.array([0.5, 1.0, 1.3, 2.02, 3.06])
    areas = eco.farm_area_for_payback_ha_per_yr(REF, targets)
    back = eco.discounted_payback_yr(REF.replace(farm_area_ha_per_yr=areas))
    np.testing.assert_allclose(back, targets, rtol=1e-9)
    assert np.all(np.diff(areas) < 0)
    assert eco.farm_area_for_payback_ha_per_yr(REF.replace(diesel_tractor_eur=45000), 1.0) == 0.0
    assert eco.farm_area_for_payback_ha_per_yr(REF.replace(discount_rate=0.0), 2.0) == (
        pytest.approx((870 / 2 - 315.2) / 16.8)
    )
    with pytest.raises(ParameterError, match="payback_yr"):
        eco.farm_area_for_payback_ha_per_yr(REF, 20.0)
    with pytest.raises(ParameterError, match="payback_yr"):
        eco.farm_area_for_payback_ha_per_yr(REF, 0.0)


# ------------------------------------------------------------------ the chapter's summary and tables


def test_summary_equals_direct_calls_at_the_reference():
    s = eco.summary()
    assert s["npv_rep_eur"] == pytest.approx(float(eco.npv_replacement_eur(REF)), rel=1e-12)
    assert s["npv_add_eur"] == pytest.approx(float(eco.npv_additive_eur(REF)), rel=1e-12)
    assert s["payback_yr"] == pytest.approx(float(eco.discounted_payback_yr(REF)), rel=1e-12)
    assert s["breakeven_add_ha"] == pytest.approx(
        float(eco.breakeven_farm_area_ha_per_yr(REF)), rel=1e-12
    )
    assert s["saving_eur"] == pytest.approx(
        float(eco.annual_cash_flow(REF).net_saving_eur_per_yr), rel=1e-12
    )
    assert s["delta_eur"] == pytest.approx(float(eco.capex_at_risk_eur(REF)), rel=1e-12)
    farm = eco.farm_size_table(REF)
    assert s["npv_1ha_8pct_eur"] == farm.loc[1.0, "npv_8pct_eur"]
    assert s["payback_100ha_yr"] == farm.loc[100.0, "payback_yr"]
    assert s["n_positive"] == 18
    tor = eco.tornado(REF)
    assert s["n_drivers"] == len(tor)
    assert s["tor_tractor_lo_eur"] == tor.loc["tractor_price", "npv_lower_eur"]
    assert s["tractor_lo_keur"] * 1e3 == pytest.approx(tor.loc["tractor_price", "lower"])
    # percentages and per-hectare quantities are in the unit the prose quotes
    assert s["rate_pct"] == pytest.approx(100 * REF.discount_rate)
    assert s["diesel_l_per_ha"] == pytest.approx(REF.diesel_l_per_decare / 0.1)
    assert s["annuity_factor_yr"] * s["crf_per_yr"] == pytest.approx(1.0)


def test_summary_cable_lines_match_the_cable_study():
    """One NPV over cable lines: the chapter's values are the S2 study's at the reference."""
    from ctlib.verification.s2_cable import model as s2

    s = eco.summary()
    for key in ("steel", "dyneema"):
        ref = s2.npv_with_cable_line(key)
        assert s[f"{key}_eur"] == ref["eur_per_yr"]
        assert s[f"{key}_npv_eur"] == pytest.approx(ref["npv_eur"], rel=1e-12)
        assert s[f"{key}_payback_yr"] == pytest.approx(ref["payback_yr"], rel=1e-12)
    assert s["dyneema_npv_drop_eur"] == pytest.approx(s["npv_rep_eur"] - s["dyneema_npv_eur"])


def test_summary_follows_an_override():
    base = eco.summary()
    big = eco.summary(eco.reference_with_itemised_capex(farm_area_ha_per_yr=50.0))
    assert big["farm_area_ha_per_yr"] == 50.0
    assert big["fuel_eur"] == pytest.approx(2 * base["fuel_eur"])
    assert big["npv_rep_eur"] > base["npv_rep_eur"]
    assert big["capex_eur"] == base["capex_eur"]  # the area does not move the bill
    dear = eco.summary(eco.reference_with_itemised_capex(main_unit_eur=25000.0))
    assert dear["capex_items_eur"] == pytest.approx(base["capex_items_eur"] + 25000.0 - 17800.0)
    assert dear["npv_rep_eur"] < base["npv_rep_eur"]


def test_summary_rejects_arrays_and_non_params():
    with pytest.raises(ParameterError, match="scalar"):
        eco.summary(REF.replace(farm_area_ha_per_yr=np.array([10.0, 20.0])))
    with pytest.raises(ParameterError):
        eco.summary({"farm_area_ha_per_yr": 25.0})  # type: ignore[arg-type]


def test_cash_flow_table_lines_add_up():
    table = eco.cash_flow_table()
    values = [float(v.replace(",", "")) for v in table["EUR"].iloc[:4]]
    assert sum(values) == pytest.approx(
        float(eco.annual_cash_flow(REF).net_saving_eur_per_yr), abs=0.2
    )
    assert len(table) == 9 + 1 + len(eco.cable_replacement_lines())


def test_chapter_tables_have_one_row_per_item():
    assert len(eco.parameter_table()) == sum(
        1 for s in params.specs().values() if s.group == "economic"
    )
    farm = eco.farm_size_report_table()
    assert list(farm.index) == ["1", "5", "10", "25", "50", "100"]
    assert all("[" in c for c in farm.columns)
    assert len(eco.tornado_table()) == len(eco.tornado_drivers())
    inputs, outputs = eco.off_reference_cases()
    assert len(inputs) == len(outputs) == 3
    assert outputs["payback_yr"].ge(0).all()
    assert outputs["npv_replacement_eur"].iloc[0] > 0  # cheap Main Unit: nothing at risk


def test_driver_bound_text_units():
    assert eco.driver_bound_text(30000.0, "EUR") == "30 kEUR"
    assert eco.driver_bound_text(0.05, "1/yr") == "5 %"
    assert eco.driver_bound_text(1.2, "L/dec") == "12 L/ha"
    assert eco.driver_bound_text(8.0, "yr") == "8 yr"


def test_headline_keys_are_summary_keys():
    assert set(eco.HEADLINE_KEYS.values()) <= set(eco.summary())


# --- boundary validation (issue 13: the fuzz gaps of payback_yr and tornado) --------------


def test_payback_horizon_work_limit() -> None:
    with pytest.raises(ParameterError, match=r"horizon_yr: value 1e\+300 yr .*\[1, 1000\]"):
        eco.payback_yr(10000.0, 2000.0, 0.08, 1e300)
    with pytest.raises(ParameterError, match=r"horizon_yr: .* cells exceed the limit"):
        eco.payback_yr(np.full(100_000, 10000.0), 2000.0, 0.08, 1000)
    # the longest horizon still works and agrees with a short one where both pay back
    assert eco.payback_yr(10000.0, 2000.0, 0.08, eco.PAYBACK_MAX_HORIZON_YR) == pytest.approx(
        eco.payback_yr(10000.0, 2000.0, 0.08, 15)
    )


@pytest.mark.parametrize("bad", [np.array([]), np.ones((2, 3, 4))])
def test_tornado_grid_import_is_one_number(bad) -> None:
    with pytest.raises(ParameterError, match="grid_kwh_per_yr: expected a single number"):
        eco.tornado(grid_kwh_per_yr=bad)
