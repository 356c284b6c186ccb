"""Bundled physics data files: validation at the boundary, and the soil-chapter fallback."""

from __future__ import annotations

import shutil

import pandas as pd
import pytest

from ctlib.audit import physics as audit_physics
from ctlib.errors import DataFileError
from ctlib.physics import anchor, cables, drafts, drivetrain

CACHED = (drivetrain._table, cables._table, anchor._capacity_table)


@pytest.fixture
def data_copy(tmp_path, monkeypatch):
    """A writable copy of data/ that ctlib reads instead of the bundled folder."""
    from ctlib.data import data_dir

    target = tmp_path / "data"
    shutil.copytree(data_dir(), target)
    monkeypatch.setenv("CTLIB_DATA", str(target))
    for f in CACHED:
        f.cache_clear()
    yield target
    monkeypatch.delenv("CTLIB_DATA")
    for f in CACHED:
        f.cache_clear()


def _edit(path, column, row, value):
    frame = pd.read_csv(path)
    frame.loc[row, column] = value
    frame.to_csv(path, index=False)


def test_efficiency_above_one_rejected(data_copy):
    _edit(data_copy / "drivetrain_presets.csv", "efficiency", 0, 1.2)
    with pytest.raises(DataFileError, match=r"baseline/motor: efficiency 1.2 outside .*\(0, 1\]"):
        drivetrain.one_way_efficiency("baseline")


def test_missing_component_rejected(data_copy):
    path = data_copy / "drivetrain_presets.csv"
    pd.read_csv(path).iloc[1:].to_csv(path, index=False)
    with pytest.raises(DataFileError, match="preset 'baseline' has components"):
        drivetrain.component_efficiencies("baseline")


def test_negative_rope_mass_rejected(data_copy):
    _edit(data_copy / "cable_properties.csv", "mass_kg_per_m", 1, -0.046)
    with pytest.raises(DataFileError, match="dyneema_sk78_8mm_12strand: mass_kg_per_m"):
        cables.cable()


def test_zero_capacity_rejected(data_copy):
    _edit(data_copy / "anchor_capacity.csv", "capacity_n", 0, 0)
    with pytest.raises(DataFileError, match="khand_2024: capacity_n"):
        anchor.auger_capacity_n("khand_2024")


def test_paper_loads_fallback(monkeypatch):
    # without the soil chapter the anchor findings are counted on the paper's printed loads
    monkeypatch.setattr(drafts, "soil_drafts", lambda sampler="violin": None)
    monkeypatch.setattr(drafts, "conventional_p50_n", lambda: None)
    loads, origin = drafts.implement_loads()
    assert origin.startswith("paper-printed")
    assert loads == drafts.PAPER_LOADS_N
    checks = {c.claim_id: c for c in audit_physics.claim_checks()}
    # on the printed 1.4 kN and 3.8 kN the paper's counts come back exactly
    assert checks["anc_khand_cultivator"].status == "reproduced"
    assert checks["anc_ripper_p90"].status == "reproduced"
    assert all(c.within_tolerance for c in checks.values() if c.status == "reproduced")


def test_reference_drafts():
    ref = drafts.reference_drafts()
    assert ref.loc["codesigned reference"].tolist() == [1800.0, 3000.0]


def test_soil_drafts_when_available():
    if not drafts.soil_available():
        pytest.skip("soil chapter not installed")
    frame = drafts.soil_drafts("violin")
    assert {"p50_n", "p90_n"} <= set(frame.columns)
    assert (frame["p90_n"] >= frame["p50_n"]).all()
    median, origin = drafts.conventional_median_p50_n()
    assert origin == "soil chapter library sampler"
    assert median == pytest.approx(6152.3, abs=0.5)  # spec models §7.2
