"""Tests of ctlib.competitors: the bundled rows and the computed CableTract row."""

from __future__ import annotations

import inspect

import pandas as pd
import pytest

from ctlib import competitors, economics, energy, params, screening
from ctlib.data import data_dir
from ctlib.errors import DataFileError, ParameterError

#: tab:competitor as printed (form, powertrain, kW, kWh/ha, capex, payback, off-grid), by claim id.
PAPER_ROWS = {
    "comp_monarch": ("Monarch MK-V", "4WD tractor", "battery EV", 55, 52, 85000, "5-7", "no"),
    "comp_farmdroid": (
        "Farmdroid FD-20",
        "autonomous robot",
        "onboard PV",
        0.4,
        1.5,
        75000,
        "4-6",
        "yes",
    ),
    "comp_kubota": ("Kubota LXe-261", "compact tractor", "battery EV", 18, 30, 52000, "6-8", "no"),
    "comp_ecorobotix": (
        "EcoRobotix ARA",
        "spot sprayer",
        "onboard PV + battery",
        0.6,
        0.4,
        65000,
        "4-6",
        "yes",
    ),
    "comp_naio": (
        "Naio Oz / Orio",
        "autonomous weeder",
        "battery",
        2.5,
        5,
        38000,
        "3-5",
        "partial",
    ),
    "comp_diesel": (
        "Conventional 80 hp diesel",
        "tractor",
        "diesel ICE",
        60,
        120,
        35000,
        "ref.",
        "no",
    ),
}


@pytest.fixture(scope="module")
def table():
    return competitors.table()


@pytest.mark.parametrize("claim_id", list(PAPER_ROWS))
def test_static_rows_are_the_papers(table, claim_id):
    vehicle, form, powertrain, kw, energy_ha, capex, payback, off_grid = PAPER_ROWS[claim_id]
    row = table.loc[vehicle]
    assert (row["form_factor"], row["powertrain"]) == (form, powertrain)
    assert (row["kw"], row["energy_kwh_per_ha"], row["capex_eur"]) == (kw, energy_ha, capex)
    assert (row["payback_yr"], row["off_grid"]) == (payback, off_grid)


def test_cabletract_row_comp_cabletract(table):
    """Computed: 5.0 kW; 8.89 kWh/ha; 35 870 EUR; 1.3 yr; off-grid yes."""
    row = table.loc[competitors.CABLETRACT]
    assert row["kw"] == 5.0
    assert row["energy_kwh_per_ha"] == pytest.approx(8.89, abs=0.005)
    assert row["capex_eur"] == 35870
    assert row["payback_yr"] == pytest.approx(1.3, abs=0.05)
    assert row["off_grid"] == "yes"
    assert list(table.columns[:7]) == list(competitors.PAPER_ORDER)
    assert list(table.index) == [competitors.CABLETRACT] + [r[0] for r in PAPER_ROWS.values()]


def test_cabletract_row_follows_the_models():
    """The row is recomputed: a heavier draft raises energy/ha, a larger farm shortens payback."""
    p = params.reference(draft_n=3600.0, farm_area_ha_per_yr=100.0)
    row = competitors.cabletract_row(p)
    assert row["energy_kwh_per_ha"] == pytest.approx(
        float(screening.evaluate(p).energy_wh_per_decare) / 100.0
    )
    assert row["payback_yr"] == pytest.approx(float(economics.discounted_payback_yr(p)))
    assert row["payback_yr"] < competitors.cabletract_row()["payback_yr"]


def test_cabletract_power_is_the_battery_limit_d31():
    default = inspect.signature(energy.dispatch).parameters["max_discharge_w"].default
    assert competitors.CABLETRACT_POWER_KW == pytest.approx(default / 1000.0)
    row = competitors.cabletract_row()
    assert (row["motor_continuous_kw"], row["motor_peak_kw"]) == (2.0, 3.0)


def test_diesel_energy_comp_diesel_useful():
    """12 L/ha at 10 kWh/L is the printed 120 kWh/ha; 30 % of it at the drawbar is ~36."""
    assert competitors.diesel_fuel_kwh_per_ha() == pytest.approx(120.0)
    assert competitors.diesel_useful_kwh_per_ha() == pytest.approx(36.0, rel=0.05)
    assert competitors.diesel_useful_kwh_per_ha(drawbar_share=0.35) == pytest.approx(42.0)
    with pytest.raises(ParameterError, match="drawbar_share"):
        competitors.diesel_useful_kwh_per_ha(drawbar_share=1.5)


def test_ratio_to_diesel_on_useful_basis():
    """sec:r-c2: about 4x less energy than the diesel's useful work."""
    ratio = (
        competitors.diesel_useful_kwh_per_ha() / competitors.cabletract_row()["energy_kwh_per_ha"]
    )
    assert 3.5 < ratio < 4.5


@pytest.mark.parametrize(
    ("column", "value", "match"),
    [
        ("off_grid", "maybe", "off_grid must be"),
        ("capex_eur", "-5", "capex_eur must be a non-negative number"),
        ("kw", "", "kw must be a non-negative number"),
    ],
)
def test_bad_data_file_raises(tmp_path, monkeypatch, column, value, match):
    frame = pd.read_csv(data_dir() / competitors.COMPETITOR_FILE, dtype=str)
    frame.loc[frame["vehicle"] == "Monarch MK-V", column] = value
    frame.to_csv(tmp_path / competitors.COMPETITOR_FILE, index=False)
    monkeypatch.setenv("CTLIB_DATA", str(tmp_path))
    competitors._static.cache_clear()
    try:
        with pytest.raises(DataFileError, match=match):
            competitors.static_rows()
    finally:
        monkeypatch.delenv("CTLIB_DATA")
        competitors._static.cache_clear()


def test_summary_equals_the_direct_calls():
    s = competitors.summary()
    ct = competitors.cabletract_row()
    assert s["ct_energy_kwh_per_ha"] == ct["energy_kwh_per_ha"]
    assert s["ct_capex_eur"] == ct["capex_eur"]
    assert s["ct_payback_yr"] == ct["payback_yr"]
    assert s["ct_power_kw"] == competitors.CABLETRACT_POWER_KW
    assert s["diesel_useful_kwh_per_ha"] == competitors.diesel_useful_kwh_per_ha()
    assert s["diesel_fuel_kwh_per_ha"] == pytest.approx(120.0)
    assert s["useful_energy_ratio"] == pytest.approx(
        competitors.diesel_useful_kwh_per_ha() / ct["energy_kwh_per_ha"]
    )
    assert s["lowest_name"] == "EcoRobotix ARA"
    assert s["n_rows"] == len(competitors.table())
    # every float key carries a unit or is a ratio/count
    for key in s:
        assert key.split("_")[-1] in {"ha", "eur", "yr", "kw", "l", "pct", "ratio", "name", "rows"}


def test_summary_follows_an_override():
    ref = competitors.summary()
    moved = competitors.summary(params.reference(draft_n=2500.0))
    assert moved["ct_energy_kwh_per_ha"] > ref["ct_energy_kwh_per_ha"]
    assert moved["useful_energy_ratio"] < ref["useful_energy_ratio"]
    assert moved["diesel_fuel_kwh_per_ha"] == ref["diesel_fuel_kwh_per_ha"]


def test_summary_rejects_a_bad_parameter_set():
    with pytest.raises(ParameterError, match="p"):
        competitors.summary({"draft_n": 1800.0})


def test_shown_table_formats_the_cabletract_row():
    shown = competitors.shown_table()
    row = shown.loc[competitors.CABLETRACT]
    assert row["energy [kWh/ha]"] == f"{competitors.cabletract_row()['energy_kwh_per_ha']:.2f}"
    assert row["capex [EUR]"] == "35,870"
    assert list(shown.index) == list(competitors.table().index)


def test_off_reference_rows_are_the_designs():
    inputs, outputs = competitors.off_reference()
    assert len(inputs) == len(outputs) == 3
    first = competitors.cabletract_row(params.reference(**inputs.iloc[0].to_dict()))
    assert outputs.iloc[0]["energy_kwh_per_ha"] == first["energy_kwh_per_ha"]


def test_headline_keys_are_summary_keys():
    assert set(competitors.HEADLINE.values()) <= set(competitors.summary())


def test_paper_values_come_from_the_ledger():
    from ctlib.audit import competitors as audit_competitors
    from ctlib.audit import ledger_value

    v = audit_competitors.paper_values()
    assert v["paper_ct_energy_kwh_per_ha"] == ledger_value("comp_cabletract")
    assert v["paper_ct_capex_eur"] == "35 870"
