"""Tests of ctlib.envelope: the GHI x farm-size sweep of fig:f21."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ctlib import economics, energy, envelope, params
from ctlib.errors import ParameterError


@pytest.fixture(scope="module")
def env():
    return envelope.sweep()


def test_grid_env_grid(env):
    """3600 cells: GHI linear 800-2300 on axis 0, area log 1-1000 on axis 1."""
    assert env.shape == (60, 60) and env.surplus_kwh.shape == (60, 60)
    assert env.ghi_kwh_m2[[0, -1]].tolist() == [800.0, 2300.0]
    assert np.allclose(np.diff(env.ghi_kwh_m2), 1500 / 59)
    assert env.area_ha_per_yr[[0, -1]] == pytest.approx([1.0, 1000.0])
    assert np.allclose(np.diff(np.log10(env.area_ha_per_yr)), 3 / 59)
    assert len(env.frame()) == 3600


def test_summary_matches_the_paper(env):
    """env_npv_positive_rep, env_payback_max/median, env_npv_positive_add, env_energy_positive,
    env_worst_cell_npv; spec models §18 (class E) values beside the paper's."""
    s = env.summary()
    assert s["npv_positive_replacement_pct"] == 100.0
    assert s["payback_max_yr"] == pytest.approx(3.06, abs=0.01)
    assert s["payback_max_yr"] == pytest.approx(3.059, abs=5e-4)
    assert s["payback_median_yr"] == pytest.approx(1.12, abs=0.02)
    assert s["payback_median_yr"] == pytest.approx(1.119, abs=5e-4)
    assert s["payback_min_yr"] == pytest.approx(0.057, abs=5e-4)
    assert s["payback_within_threshold_pct"] == pytest.approx(66.7, abs=0.05)
    assert s["npv_positive_additive_pct"] == pytest.approx(22, abs=2)
    assert s["npv_positive_additive_pct"] == pytest.approx(21.47, abs=0.005)
    assert s["energy_positive_pct"] == pytest.approx(85.0, abs=1e-9)
    assert s["worst_npv_replacement_eur"] == pytest.approx(124.0, rel=0.05)
    assert s["worst_npv_replacement_eur"] > 0


def test_worst_cell_is_the_one_hectare_farm(env):
    """The max payback and the worst NPV are those of tab:npv-farmsize at 1 ha/yr."""
    one_ha = params.reference(farm_area_ha_per_yr=1.0)
    assert env.payback_yr.max() == pytest.approx(float(economics.discounted_payback_yr(one_ha)))
    assert env.npv_replacement_eur.min() == pytest.approx(
        float(economics.npv_replacement_eur(one_ha))
    )
    _i, j = np.unravel_index(np.argmax(env.payback_yr), env.shape)
    assert j == 0


def test_slow_payback_cells_are_the_small_farms(env):
    """env_payback_2yr: cells beyond 2 years are exactly the farms below about 10 ha/yr."""
    slow = env.payback_yr > envelope.INVESTOR_THRESHOLD_YR
    slow_areas = np.broadcast_to(env.area_ha_per_yr, env.shape)[slow]
    assert slow_areas.max() < 10.0
    assert slow.sum() < slow.size / 2


def test_energy_balance_invariants(env):
    assert np.allclose(env.surplus_kwh, env.harvest_kwh - env.demand_kwh)
    assert np.allclose(env.grid_kwh, np.maximum(-env.surplus_kwh, 0.0))
    assert ((env.grid_share >= 0) & (env.grid_share < 1)).all()
    # Surplus rises with GHI and falls with area.
    assert (np.diff(env.surplus_kwh, axis=0) > 0).all()
    assert (np.diff(env.surplus_kwh, axis=1) < 0).all()
    assert env.energy_kwh_per_ha == pytest.approx(8.8946, abs=1e-4)
    assert env.idle_kwh_per_yr == pytest.approx(438.0)
    assert env.harvest_kwh[0, 0] == pytest.approx(0.169 * 15 * 800)


def test_frames_differ_by_the_tractor_price(env):
    """Same annual saving in both frames (D-23): NPV_add = NPV_rep - C_diesel."""
    diff = env.npv_replacement_eur - env.npv_additive_eur
    assert np.allclose(diff, params.reference().diesel_tractor_eur)


def test_alpha_agrees_with_the_energy_chapter_d44():
    """site_alpha_fit: |alpha_fit - 0.169| <= 0.005, and the envelope's alpha is the paper's."""
    fit = energy.harvest_alpha()
    assert abs(fit.alpha - envelope.ALPHA) <= 0.005
    assert envelope.ALPHA == 0.169


def test_sites_env_sites_energy_positive():
    """All six sites at 25 ha/yr are energy-positive; lowest Beauce, highest Ludhiana."""
    sites = envelope.site_points()
    assert len(sites) == 6 and sites["energy_positive"].all()
    assert sites["surplus_kwh"].idxmin() == "Beauce_FR"
    assert sites["surplus_kwh"].idxmax() == "Ludhiana_IN"


def test_alternative_choices_d33():
    """D-33: 234 kWh idle gives 85.92 % (and the spec's site surpluses +2423 / +4345 kWh);
    adding 876 kWh/yr of wind to that gives 89.3 %."""
    assert envelope.sweep(idle_kwh_per_yr=234).summary()["energy_positive_pct"] == pytest.approx(
        85.92, abs=0.005
    )
    sites = envelope.site_points(idle_kwh_per_yr=234)
    assert sites.loc["Beauce_FR", "surplus_kwh"] == pytest.approx(2423, abs=0.5)
    assert sites.loc["Ludhiana_IN", "surplus_kwh"] == pytest.approx(4345, abs=0.5)
    windy = envelope.sweep(idle_kwh_per_yr=234, wind_kwh_per_yr=876).summary()
    assert windy["energy_positive_pct"] == pytest.approx(89.3, abs=0.05)


def test_single_unit_capacity():
    """var_single_unit_area / sec:envelope: one unit covers ~197 ha/yr."""
    assert envelope.single_unit_capacity_ha_per_yr() == pytest.approx(197.1, abs=0.05)


def test_custom_axes_and_design():
    p = params.reference(pv_area_m2=30.0)
    r = envelope.sweep(p, ghi_kwh_m2=[1000.0, 2000.0], area_ha_per_yr=[10.0, 100.0, 500.0])
    assert r.shape == (2, 3)
    assert r.harvest_kwh[:, 0] == pytest.approx([0.169 * 30 * 1000, 0.169 * 30 * 2000])


@settings(max_examples=40, deadline=None)
@given(
    st.floats(800, 2300),
    st.floats(1, 1000),
    st.floats(0.10, 0.25),
    st.floats(0, 1000),
)
def test_cell_sign_property(ghi, area, alpha, idle):
    """A cell is energy-positive exactly when alpha A_PV GHI covers e_ha A + idle, and a grid
    import only lowers the NPV."""
    r = envelope.sweep(ghi_kwh_m2=[ghi], area_ha_per_yr=[area], alpha=alpha, idle_kwh_per_yr=idle)
    harvest = alpha * 15 * ghi
    demand = r.energy_kwh_per_ha * area + idle
    assert (r.surplus_kwh[0, 0] >= 0) == (harvest >= demand)
    no_grid = economics.npv_replacement_eur(params.reference(farm_area_ha_per_yr=area))
    assert r.npv_replacement_eur[0, 0] <= float(no_grid) + 1e-9


@pytest.mark.parametrize(
    ("call", "match"),
    [
        (lambda: envelope.sweep(alpha=0.0), "alpha: value 0"),
        (lambda: envelope.sweep(alpha=1.5), "alpha: value 1.5"),
        (lambda: envelope.sweep(ghi_kwh_m2=[-5.0, 100.0]), "ghi_kwh_m2: value -5"),
        (lambda: envelope.sweep(area_ha_per_yr=[0.0]), "area_ha_per_yr: value 0"),
        (lambda: envelope.sweep(idle_kwh_per_yr=-1.0), "idle_kwh_per_yr"),
        (lambda: envelope.sweep(wind_kwh_per_yr=-1.0), "wind_kwh_per_yr"),
        (lambda: envelope.sweep(ghi_kwh_m2=[[1000.0]]), "ghi_kwh_m2: expected a 1-d axis"),
        (
            lambda: envelope.sweep(params.reference(draft_n=np.array([1800.0, 2000.0]))),
            "one design",
        ),
        (lambda: envelope.ghi_axis(n=1), r"^n: value 1 is outside the allowed range \[2, 10000\]"),
        (lambda: envelope.area_axis(lower=10, upper=5), "must exceed"),
    ],
)
def test_bad_input_raises(call, match):
    with pytest.raises(ParameterError, match=match):
        call()


def test_summary_equals_the_direct_calls():
    from ctlib import energy

    s = envelope.summary()
    stats = envelope.sweep().summary()
    sites = envelope.site_points()
    assert s["n_cells"] == stats["cells"] == 3600
    assert s["npv_pos_rep_pct"] == stats["npv_positive_replacement_pct"]
    assert s["payback_max_yr"] == stats["payback_max_yr"]
    assert s["energy_pos_pct"] == stats["energy_positive_pct"]
    assert s["capacity_ha_per_yr"] == envelope.single_unit_capacity_ha_per_yr()
    assert s["alpha_fit"] == energy.harvest_alpha().alpha
    assert s["beauce_surplus_kwh"] == sites.loc["Beauce_FR", "surplus_kwh"]
    assert s["n_sites_positive"] == int(sites["energy_positive"].sum())
    assert s["idle_w"] == pytest.approx(envelope.IDLE_POWER_W)
    assert s["idle_kwh_per_yr"] == envelope.IDLE_KWH_PER_YR == 438.0
    # the break-even area at the lowest GHI covers exactly its demand
    demand = envelope.annual_demand_kwh(
        s["breakeven_lowest_ghi_ha_per_yr"], s["energy_kwh_per_ha"], s["idle_kwh_per_yr"]
    )
    harvest = envelope.annual_harvest_kwh(s["ghi_lo_kwh_m2"], s["pv_area_m2"], s["alpha"])
    assert float(demand) == pytest.approx(float(harvest))
    assert s["maint_payback_yr"] * s["maint_saving_eur_per_yr"] == pytest.approx(s["delta_eur"])


def test_summary_follows_the_choices_and_an_override():
    ref = envelope.summary()
    smaller_idle = envelope.summary(idle_kwh_per_yr=envelope.OFF_SEASON_IDLE_KWH_PER_YR)
    assert smaller_idle["energy_pos_pct"] == ref["alt_idle_energy_pos_pct"]
    assert smaller_idle["energy_pos_pct"] > ref["energy_pos_pct"]
    bigger_pv = envelope.summary(params.reference(pv_area_m2=30.0))
    assert bigger_pv["harvest_hi_kwh_per_yr"] > ref["harvest_hi_kwh_per_yr"]
    assert bigger_pv["n_cells"] == ref["n_cells"]


def test_summary_rejects_bad_input():
    with pytest.raises(ParameterError, match="wind_kwh_per_yr"):
        envelope.summary(wind_kwh_per_yr=-1.0)
    with pytest.raises(ParameterError, match="p"):
        envelope.summary("reference")


def test_site_balance_table_is_sorted_with_units():
    t = envelope.site_balance_table()
    assert list(t.columns) == list(envelope.SITE_TABLE_FORMATS)
    surplus = t["surplus [kWh/yr]"].to_numpy()
    assert (surplus[:-1] >= surplus[1:]).all()
    assert len(t) == len(envelope.site_points())


def test_off_reference_and_headline():
    inputs, outputs = envelope.off_reference()
    assert len(inputs) == len(outputs) == 3
    q = params.reference(**inputs.iloc[1].to_dict())
    assert outputs.iloc[1]["capacity_ha_per_yr"] == envelope.single_unit_capacity_ha_per_yr(q)
    assert set(envelope.HEADLINE.values()) <= set(envelope.summary())


# --- boundary checks: one number where one number is meant (issue 13) ----------------------

NOT_ONE_NUMBER = {
    "empty": np.array([]),
    "mis_shaped": np.ones((2, 3, 4)),
    "two_values": [1.0, 2.0],
    "none": None,
    "text": "abc",
    "nan": float("nan"),
    "inf": float("inf"),
}


@pytest.mark.parametrize("label", NOT_ONE_NUMBER)
@pytest.mark.parametrize("arg", ["lower", "upper"])
@pytest.mark.parametrize("axis", [envelope.ghi_axis, envelope.area_axis])
def test_axis_bounds_must_be_one_number(axis, arg, label):
    with pytest.raises(ParameterError, match=rf"^{arg}: "):
        axis(**{arg: NOT_ONE_NUMBER[label]})


@pytest.mark.parametrize(
    ("axis", "unit"), [(envelope.ghi_axis, "kWh/m2/yr"), (envelope.area_axis, "ha/yr")]
)
@pytest.mark.parametrize("arg", ["lower", "upper"])
def test_axis_bound_out_of_range_names_value_and_range(axis, unit, arg):
    with pytest.raises(ParameterError, match=rf"^{arg}: value -5 {unit} .*\(0, inf\] {unit}"):
        axis(**{arg: -5.0})


@pytest.mark.parametrize("n", [1, 2.0, True, None, "60", np.ones(3), 10**7])
@pytest.mark.parametrize("axis", [envelope.ghi_axis, envelope.area_axis])
def test_axis_count_is_a_bounded_integer(axis, n):
    with pytest.raises(ParameterError, match=r"^n: .*\[2, 10000\]"):
        axis(n=n)


def test_axis_order_names_upper():
    with pytest.raises(ParameterError, match=r"^upper: the ghi axis' upper bound 800"):
        envelope.ghi_axis(lower=900.0, upper=800.0)


def test_axes_unchanged_for_numpy_scalars():
    np.testing.assert_array_equal(envelope.ghi_axis(), np.linspace(800.0, 2300.0, 60))
    np.testing.assert_array_equal(envelope.area_axis(), np.logspace(0.0, 3.0, 60))
    np.testing.assert_array_equal(
        envelope.area_axis(np.int64(60), np.float64(1.0), np.array(1000)), envelope.area_axis()
    )


@pytest.mark.parametrize("label", NOT_ONE_NUMBER)
@pytest.mark.parametrize("arg", ["area_ha_per_yr", "alpha", "idle_kwh_per_yr"])
def test_site_points_settings_must_be_one_number(arg, label):
    with pytest.raises(ParameterError, match=rf"^{arg}: "):
        envelope.site_points(**{arg: NOT_ONE_NUMBER[label]})


@pytest.mark.parametrize(
    ("arg", "value", "allowed"),
    [
        ("area_ha_per_yr", -1.0, r"\[0, inf\] ha/yr"),
        ("alpha", 0.0, r"\(0, 1\]"),
        ("alpha", 1.5, r"\(0, 1\]"),
        ("idle_kwh_per_yr", -2.0, r"\[0, inf\] kWh/yr"),
    ],
)
def test_site_points_out_of_range_names_value_and_range(arg, value, allowed):
    with pytest.raises(ParameterError, match=rf"^{arg}: value {value:g}.*{allowed}"):
        envelope.site_points(**{arg: value})


def test_site_points_unchanged_for_numpy_scalars():
    ref = envelope.site_points()
    got = envelope.site_points(
        area_ha_per_yr=np.array(25), alpha=np.float64(envelope.ALPHA), idle_kwh_per_yr=[438.0]
    )
    pd.testing.assert_frame_equal(got, ref, check_exact=True)


@pytest.mark.parametrize(
    "value", [np.array([]), np.full((2, 3, 4), 0.5), [0.1, 0.2]], ids=["empty", "3-d", "two"]
)
@pytest.mark.parametrize(
    ("call", "arg"),
    [
        (lambda v: envelope.sweep(alpha=v), "alpha"),
        (lambda v: envelope.sweep(idle_kwh_per_yr=v), "idle_kwh_per_yr"),
        (lambda v: envelope.summary(alpha=v), "alpha"),
        (lambda v: envelope.site_balance_table(idle_kwh_per_yr=v), "idle_kwh_per_yr"),
        (lambda v: envelope.energy_positive_ghi_kwh_m2(v), "area_ha_per_yr"),
    ],
)
def test_callers_of_the_cell_model_refuse_arrays(call, arg, value):
    with pytest.raises(ParameterError, match=rf"^{arg}: expected a single number"):
        call(value)


def test_sweep_refuses_an_empty_axis():
    with pytest.raises(ParameterError, match=r"^area_ha_per_yr: expected a 1-d axis"):
        envelope.sweep(area_ha_per_yr=np.array([]))


def test_summary_without_a_paying_farm_says_inf():
    """A huge idle load: no farm of the grid has a positive additive NPV; inf, not a crash."""
    s = envelope.summary(idle_kwh_per_yr=1e9)
    assert s["add_area_min_ha_per_yr"] == np.inf
    assert s["energy_pos_pct"] == 0.0
