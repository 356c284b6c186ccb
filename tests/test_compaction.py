"""Compaction: running gear, pressures, compacted fractions and the contact-energy index."""

from __future__ import annotations

import logging

import numpy as np
import pandas as pd
import pytest
import shapely
from hypothesis import given, settings
from hypothesis import strategies as st
from shapely.geometry import box

from ctlib import compaction, fields_io, params
from ctlib.errors import DataFileError, ParameterError


@pytest.fixture(scope="module")
def corpus():
    logging.disable(logging.WARNING)
    try:
        return fields_io.corpus()
    finally:
        logging.disable(logging.NOTSET)


def _frame(*geoms):
    return pd.DataFrame({"geometry": list(geoms)}, index=[f"g{i}" for i in range(len(geoms))])


def test_vehicle_pressures():
    """cmp_tractor_mean_p, cmp_carriage_p (tab:vehicle-pressures)."""
    t = compaction.running_gear("tractor")
    c = compaction.running_gear("carriage")
    assert t.mean_pressure_kpa == pytest.approx(143.33, abs=0.005)
    assert t.max_pressure_kpa == pytest.approx(150.0)
    assert t.total_load_n == pytest.approx(40_000) and t.n_wheels == 4
    assert t.mass_kg == pytest.approx(4079, abs=1)  # "≈4 t"
    assert c.mean_pressure_kpa == pytest.approx(31.25) and c.max_pressure_kpa == 31.25
    assert c.mass_kg == pytest.approx(255, abs=0.5)  # "≈250 kg"
    assert 100 <= t.mean_pressure_kpa <= 250  # Keller & Lamandé band
    assert c.max_pressure_kpa < 50  # clay threshold


def test_ratios_of_running_gear():
    """cmp_pressure_ratio (4.6 ±1 %), cmp_pressure_sq (21 ±2 %), cmp_area_ratio, cmp_index_ratio."""
    t = compaction.running_gear("tractor")
    c = compaction.running_gear("carriage")
    ratio = t.mean_pressure_kpa / c.mean_pressure_kpa
    assert ratio == pytest.approx(4.6, rel=0.01)
    assert ratio**2 == pytest.approx(21, rel=0.02)
    assert t.contact_area_m2 / c.contact_area_m2 == pytest.approx(3.5, rel=0.03)
    assert t.index(4) == pytest.approx(22_933.3, abs=0.05)
    assert c.index(4) == pytest.approx(312.5)
    assert t.index(4) / c.index(4) == pytest.approx(73, rel=0.02)


def test_index_is_sum_of_p2_a():
    # one wheel of 10 kN on 0.1 m² = 100 kPa; index per pass 100² · 0.1 = 1000 kPa² m²
    assert compaction.contact_energy_index([100.0], [0.1], [1], 1) == pytest.approx(1000)
    assert compaction.contact_energy_index([100.0, 50.0], [0.1, 0.2], [2, 1], 4) == pytest.approx(
        4 * (2 * 1000 + 500)
    )
    assert compaction.contact_pressure_kpa(10_000, 0.1) == pytest.approx(100)


def test_tab_compaction_fields(corpus):
    """cmp_field001/011/031_* at the ledger tolerances; models.md §15 values."""
    r = compaction.field_compaction(corpus.loc[["field_001", "field_011", "field_031"]])
    assert r["tractor_pct"].to_numpy() == pytest.approx([50, 50, 50])
    assert r["carriage_pct"].to_numpy() == pytest.approx([0.8, 0.9, 1.4], abs=0.3)
    assert r["carriage_pct"].to_numpy() == pytest.approx([0.800, 0.879, 1.385], abs=5e-4)
    assert r["area_reduction_pct"].to_numpy() == pytest.approx([98, 98, 97], abs=1)
    assert r["area_reduction_pct"].to_numpy() == pytest.approx([98.40, 98.24, 97.23], abs=0.005)
    assert r["index_ratio"].to_numpy() == pytest.approx(73.39, abs=0.005)


def test_c1_thresholds_hold_on_every_field(corpus):
    """C1_thresholds: area reduction >= 90 % and index reduction >= 20x on all 50 fields."""
    r = compaction.field_compaction(corpus)
    assert (r["area_reduction_pct"] >= 90).all()
    assert (r["index_ratio"] >= 20).all()


def test_rectangle_analytic():
    # 50 x 100 m, L = 50: two bands of 50 m x-extent -> 100 m of mid-line x 0.4 m x 4 passes
    r = compaction.field_compaction(_frame(box(0, 0, 50, 100))).iloc[0]
    assert r["carriage_m2"] == pytest.approx(160.0)
    assert r["tractor_m2"] == pytest.approx(5000 * 0.5 * 4)


def test_per_strip_mode_is_roller_over_strip_width():
    r = compaction.field_compaction(_frame(box(0, 0, 50, 100)), carriage_path_mode="per_strip")
    assert r["carriage_pct"].iloc[0] == pytest.approx(100 * 0.4 / 1.5)


def test_caps_and_options():
    r = compaction.field_compaction(
        _frame(box(0, 0, 50, 100)),
        carriage_path_mode="per_strip",
        strip_width_m=0.2,
        tractor_coverage_fraction=1.0,
    ).iloc[0]
    assert r["carriage_pct"] == pytest.approx(100.0)  # capped at the field on every pass
    assert r["tractor_pct"] == pytest.approx(100.0)
    with pytest.raises(ParameterError, match="carriage_path_mode"):
        compaction.field_compaction(_frame(box(0, 0, 1, 1)), carriage_path_mode="wheel")
    with pytest.raises(ParameterError, match="tractor_coverage_fraction"):
        compaction.field_compaction(_frame(box(0, 0, 1, 1)), tractor_coverage_fraction=1.5)
    with pytest.raises(ParameterError, match="passes"):
        compaction.field_compaction(_frame(box(0, 0, 1, 1)), passes=0)


@settings(max_examples=30, deadline=None)
@given(mass=st.floats(50, 2000), passes=st.integers(1, 10))
def test_index_scales_with_square_of_mass_and_passes(mass, passes):
    base = compaction.running_gear("carriage")
    heavy = compaction.running_gear("carriage", total_mass_kg=mass)
    s = heavy.mass_kg / base.mass_kg
    assert heavy.mass_kg == pytest.approx(mass)
    assert heavy.mean_pressure_kpa == pytest.approx(s * base.mean_pressure_kpa)
    assert heavy.index(passes) == pytest.approx(passes * s**2 * base.index_per_pass)


def test_unknown_vehicle_and_bad_inputs():
    with pytest.raises(ParameterError, match="vehicle: got 'truck'"):
        compaction.running_gear("truck")
    with pytest.raises(ParameterError, match="contact_area_m2"):
        compaction.contact_pressure_kpa(1000, 0.0)


def test_bad_wheel_table(tmp_path, monkeypatch):
    bad = tmp_path / "vehicles_compaction.csv"
    bad.write_text(
        "vehicle,wheel_group,count,load_per_wheel_n,contact_area_m2,track_width_m,gauge_m,source\n"
        "tractor,front,2,8000,-0.06,0.3,1.8,x\n"
    )
    monkeypatch.setenv("CTLIB_DATA", str(tmp_path))
    with pytest.raises(DataFileError, match="contact_area_m2 of tractor/front"):
        compaction.wheels()


def test_drawing_paths(corpus):
    geom = corpus.loc["field_011", "geometry"]
    route = compaction.tractor_paths(geom, 1.8)
    # passes at 1.8 m spacing across the 100 m (x) width of the L-shape
    assert len(route.coords) == 2 * int(np.ceil((100 - 0.9) / 1.8))
    mid = compaction.carriage_paths(geom)
    assert shapely.get_num_geometries(mid) == 2  # two 50-m bands; the notch leaves each whole
    assert mid.length == pytest.approx(200.0)


# ------------------------------------------------------------------ the chapter's summary and tables


def test_summary_equals_direct_calls():
    s = compaction.summary()
    tractor, carriage = compaction.running_gear("tractor"), compaction.running_gear("carriage")
    corpus = compaction.field_compaction(fields_io.corpus())
    assert s["tractor_mean_kpa"] == tractor.mean_pressure_kpa
    assert s["pressure_ratio"] == pytest.approx(
        tractor.mean_pressure_kpa / carriage.mean_pressure_kpa, rel=1e-12
    )
    assert s["index_ratio"] == pytest.approx(s["corpus_index_ratio"], rel=1e-12)
    assert s["field_031_area_reduction_pct"] == corpus.loc["field_031", "area_reduction_pct"]
    assert s["red_min_corpus_pct"] == corpus["area_reduction_pct"].min()
    assert s["red_min_field"] == corpus["area_reduction_pct"].idxmin()
    assert s["n_fields"] == 50
    # the index is a property of the running gear: the same on every field
    assert s["corpus_min_index_ratio"] == pytest.approx(s["index_ratio"], rel=1e-12)
    assert s["tractor_mass_t"] == pytest.approx(s["tractor_mass_kg"] / 1e3)


def test_summary_follows_passes_mode_and_mass():
    base = compaction.summary()
    two = compaction.summary(passes=2)
    assert two["tractor_index_kpa2_m2"] == pytest.approx(base["tractor_index_kpa2_m2"] / 2)
    assert two["index_ratio"] == pytest.approx(base["index_ratio"])
    strip = compaction.summary(carriage_path_mode="per_strip")
    assert strip["field_001_carriage_pct"] == pytest.approx(base["strip_carriage_pct"])
    assert strip["red_min_corpus_pct"] < base["red_min_corpus_pct"]
    heavy = compaction.summary(params.reference(carriage_mass_kg=500.0))
    assert heavy["carriage_250_kpa"] > base["carriage_250_kpa"]
    assert heavy["index_ratio_250"] < base["index_ratio_250"]


def test_summary_rejects_bad_input():
    with pytest.raises(ParameterError, match="carriage_path_mode"):
        compaction.summary(carriage_path_mode="diagonal")
    with pytest.raises(ParameterError, match="passes"):
        compaction.summary(passes=0)
    with pytest.raises(ParameterError, match="params"):
        compaction.summary({"span_m": 50.0})  # type: ignore[arg-type]
    with pytest.raises(ParameterError, match="scalar"):
        compaction.summary(params.reference(span_m=np.array([30.0, 50.0])))


def test_chapter_tables():
    gear = compaction.gear_table()
    assert (
        gear.loc["80 hp 4WD tractor", "mean p [kPa]"]
        > gear.loc["CableTract carriage", "mean p [kPa]"]
    )
    ex = compaction.example_fields_table()
    assert list(ex.index) == list(compaction.EXAMPLE_FIELDS)
    acc = compaction.accounting_table()
    assert acc["carriage compacted [%]"].iloc[1] > acc["carriage compacted [%]"].iloc[0]
    assert acc["index reduction [×]"].iloc[0] == acc["index reduction [×]"].iloc[1]
    inputs, outputs = compaction.off_reference_cases()
    assert len(inputs) == len(outputs) == 3
    assert list(outputs.columns) == ["area_m2", "tractor_m2", "carriage_m2", "tractor_pct"]


def test_headline_keys_are_summary_keys():
    assert set(compaction.HEADLINE_KEYS.values()) <= set(compaction.summary())


# --- boundary validation (issue 13: the fuzz gaps of tractor_paths) -----------------------


@pytest.mark.parametrize(
    "bad", [float("nan"), float("inf"), -float("inf"), "abc", None, np.array([]), np.ones((2, 3))]
)
def test_tractor_paths_angle_must_be_one_finite_number(bad) -> None:
    with pytest.raises(ParameterError, match="angle_deg"):
        compaction.tractor_paths(box(0.0, 0.0, 100.0, 60.0), angle_deg=bad)


def test_tractor_paths_angle_range_and_valid_angle() -> None:
    with pytest.raises(ParameterError, match=r"angle_deg: value 400 deg .*\[-360, 360\]"):
        compaction.tractor_paths(box(0.0, 0.0, 100.0, 60.0), angle_deg=400.0)
    route = compaction.tractor_paths(box(0.0, 0.0, 100.0, 60.0), angle_deg=np.float64(90.0))
    assert route.length > 0
