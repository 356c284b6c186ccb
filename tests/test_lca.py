"""Tests of the life-cycle CO2 model (ctlib.lca): tab:lca, its split, the sensitivities of
decisions D-29/D-30, scaling laws and bad input."""

from __future__ import annotations

import numpy as np
import pytest

from ctlib import lca, params
from ctlib.errors import ParameterError

REF = params.reference()


def test_cabletract_bill_of_materials_total():
    """5 461.8 kg CO2e embodied (spec data §7); quantities at the reference match the file."""
    assert lca.embodied_kg_co2e("cabletract") == pytest.approx(5461.8, abs=1e-9)
    inv = lca.inventory()
    ct = inv[inv["vehicle"] == "cabletract"]
    assert len(ct) == 8  # the paper's "eight component intensities"
    assert (ct["quantity"] * ct["kg_co2e_per_unit"]).sum() == pytest.approx(5461.8)
    assert inv["source"].notna().all()


def test_tab_lca_values():
    """lca_ct_*, lca_diesel_*, lca_ev_*: 14.6 / 32.5 / 22.9 with the embodied/operational split."""
    r = lca.life_cycle_co2(REF)
    ct, dt, ev = r["cabletract"], r["diesel_tractor"], r["electric_tractor"]
    assert ct.embodied_kg_per_ha_yr == pytest.approx(14.5648, abs=1e-4)
    assert ct.operational_kg_per_ha_yr == 0.0
    assert dt.embodied_kg_per_ha_yr == pytest.approx(320 / 375)
    assert dt.operational_kg_per_ha_yr == pytest.approx(31.68)
    assert ev.embodied_kg_per_ha_yr == pytest.approx(6320 / 375)
    assert ev.operational_kg_per_ha_yr == pytest.approx(6.05)
    assert [round(float(v.total_kg_per_ha_yr), 1) for v in r.values()] == [14.6, 32.5, 22.9]
    for v in r.values():
        assert v.total_kg_per_ha_yr == pytest.approx(
            v.embodied_kg_per_ha_yr + v.operational_kg_per_ha_yr
        )


def test_ratios_and_half_pack():
    """lca_ratio_ev 1.6x, C4 2.2x against diesel, lca_ev_halfpack 8 kg/ha-yr."""
    r = lca.life_cycle_co2(REF)
    ct = float(r["cabletract"].total_kg_per_ha_yr)
    assert float(r["diesel_tractor"].total_kg_per_ha_yr) / ct == pytest.approx(2.23, abs=0.005)
    assert float(r["electric_tractor"].total_kg_per_ha_yr) / ct == pytest.approx(1.57, abs=0.005)
    half = lca.life_cycle_co2(REF, quantities={"electric_tractor": {"traction battery": 40}})
    cut = (
        r["electric_tractor"].embodied_kg_per_ha_yr - half["electric_tractor"].embodied_kg_per_ha_yr
    )
    assert cut == pytest.approx(8.0)


def test_sensitivities_of_d29_and_d30():
    with_pack = lca.life_cycle_co2(REF, include_replacement_pack=True)["cabletract"]
    assert with_pack.total_kg_per_ha_yr == pytest.approx((5461.8 + 675) / 375)
    assert round(float(with_pack.total_kg_per_ha_yr), 1) == 16.4
    steel = lca.life_cycle_co2(REF, quantities={"cabletract": {"structural steel": 2000}})
    assert steel["cabletract"].total_kg_per_ha_yr == pytest.approx(23.43, abs=0.01)
    ev52 = lca.life_cycle_co2(REF, ev_grid_kwh_per_ha=52)["electric_tractor"]
    assert ev52.total_kg_per_ha_yr == pytest.approx(31.15, abs=0.01)


def test_embodied_term_scales_inversely_with_area_and_horizon():
    areas = np.array([5.0, 25.0, 100.0])
    r = lca.life_cycle_co2(REF.replace(farm_area_ha_per_yr=areas))
    ct = r["cabletract"].embodied_kg_per_ha_yr
    np.testing.assert_allclose(ct * areas, 5461.8 / 15)
    np.testing.assert_allclose(r["diesel_tractor"].operational_kg_per_ha_yr, 31.68)
    long = lca.life_cycle_co2(REF.replace(horizon_yr=30))["cabletract"].embodied_kg_per_ha_yr
    assert long == pytest.approx(14.5648 / 2, rel=1e-9)


def test_design_parameters_set_battery_and_pv_quantities():
    more = lca.embodied_kg_co2e("cabletract", REF.replace(battery_wh=18000, pv_area_m2=30))
    assert more == pytest.approx(5461.8 + 675 + 3600)


def test_grid_import_adds_operational_co2():
    r = lca.life_cycle_co2(REF, cabletract_grid_kwh_per_ha=np.array([0.0, 10.0]))
    np.testing.assert_allclose(r["cabletract"].operational_kg_per_ha_yr, [0.0, 2.75])


def test_table_has_three_vehicles():
    t = lca.life_cycle_table()
    assert list(t.index) == list(lca.VEHICLE_LABELS.values())
    assert t["total_kg_per_ha_yr"].round(1).tolist() == [14.6, 32.5, 22.9]


def test_bad_input():
    with pytest.raises(ParameterError, match="vehicle"):
        lca.embodied_kg_co2e("bicycle")
    with pytest.raises(ParameterError, match="unknown item"):
        lca.embodied_kg_co2e("cabletract", quantities={"gold": 1.0})
    with pytest.raises(ParameterError, match="structural steel"):
        lca.embodied_kg_co2e("cabletract", quantities={"structural steel": -5.0})
    with pytest.raises(ParameterError, match="ev_grid_kwh_per_ha"):
        lca.life_cycle_co2(REF, ev_grid_kwh_per_ha=-1.0)
    with pytest.raises(ParameterError, match="farm_area_ha_per_yr"):
        lca.life_cycle_co2(params.reference(farm_area_ha_per_yr=0.0))


def test_summary_equals_direct_calls():
    s = lca.summary()
    co2 = lca.life_cycle_co2(REF)
    assert s["ct_co2_kg_per_ha_yr"] == pytest.approx(float(co2["cabletract"].total_kg_per_ha_yr))
    assert s["dt_fuel_kg_per_ha_yr"] == pytest.approx(
        float(co2["diesel_tractor"].operational_kg_per_ha_yr)
    )
    assert s["ev_co2_ratio"] == pytest.approx(
        float(co2["electric_tractor"].total_kg_per_ha_yr / co2["cabletract"].total_kg_per_ha_yr)
    )
    assert s["half_pack_kwh"] == s["ev_pack_kwh"] / 2
    assert s["n_bom_items"] == 8
    # the sensitivities move the totals the way decisions D-29/D-30 say
    assert s["co2_pack_kg_per_ha_yr"] > s["ct_co2_kg_per_ha_yr"]
    assert s["co2_steel_kg_per_ha_yr"] > s["ev_co2_kg_per_ha_yr"]
    assert s["co2_ev52_kg_per_ha_yr"] > s["ev_co2_kg_per_ha_yr"]
    assert 0 < s["ev_halfpack_co2_ratio"] < s["ev_co2_ratio"]


def test_summary_follows_an_override_and_rejects_bad_input():
    base = lca.summary()
    long = lca.summary(REF.replace(horizon_yr=30))
    assert long["ct_embodied_kg_per_ha_yr"] == pytest.approx(base["ct_embodied_kg_per_ha_yr"] / 2)
    assert long["dt_fuel_kg_per_ha_yr"] == base["dt_fuel_kg_per_ha_yr"]
    with pytest.raises(ParameterError, match="scalar"):
        lca.summary(REF.replace(horizon_yr=np.array([10, 20])))
    with pytest.raises(ParameterError):
        lca.summary("reference")  # type: ignore[arg-type]
