"""Tests of the physics chapter's summary and tables (ctlib.physics.chapter)."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from ctlib import params, physics
from ctlib.errors import ParameterError
from ctlib.physics import (
    anchor,
    cables,
    catenary,
    chapter,
    drafts,
    drivetrain,
    motor,
    regen,
    tension,
    work,
)

REF = params.reference()


@pytest.fixture(scope="module")
def ref_summary():
    return physics.summary(REF)


def test_summary_equals_direct_calls(ref_summary):
    s = ref_summary
    w = cables.cable().weight_n_per_m
    assert s["eta_base_frac"] == drivetrain.one_way_efficiency("baseline")
    assert s["t50_n"] == catenary.sag_floor_tension_n(w, 50.0, catenary.FIG_F1_SAG_LIMIT_M)
    assert s["t100_n"] == pytest.approx(4 * s["t50_n"], rel=1e-12)  # w L^2 / (8 s)
    assert s["t2cm_kn"] == pytest.approx(catenary.sag_floor_tension_n(w, 50.0, 0.02) / 1e3)
    assert s["thr_f2_n"] == tension.sag_bound_threshold_n(w, 50.0)
    assert s["work_round_kj"] == pytest.approx(float(work.work_split(REF)["total_j"]) / 1e3)
    assert s["n_khand_p50"] == anchor.augers_required(1800.0, 400.0)
    assert s["n_magnum_p90"] == anchor.augers_required(3000.0, 2000.0)
    tab = motor.motor_table(1800.0, 3000.0, 1.5)
    assert s["p_peak_base_kw"] == tab.loc["baseline", "peak_kw"]
    assert s["threshold_grade_pct"] == regen.regen_threshold_grade_pct()
    assert s["regen_flat_j"] == 0.0
    loads, origin = drafts.implement_loads()
    assert s["loads_origin"] == origin
    for name, load in loads.items():
        assert s[f"load_{name}_n"] == load
        assert s[f"n_khand_{name}"] == anchor.augers_required(load, 400.0)
    assert s["n_feasible"] == len(s["feasible_tools"].split(", "))
    assert s["n_invariants_hold"] == s["n_invariants"]
    # python scalars only, so that the prose formats work
    assert not any(isinstance(v, np.generic) for v in s.values())


def test_summary_override_moves_dependent_keys(ref_summary):
    longer = physics.summary(REF.replace(span_m=100.0))
    assert longer["t50_n"] == pytest.approx(ref_summary["t100_n"], rel=1e-12)
    assert longer["stretch_ref_mm"] == pytest.approx(2 * ref_summary["stretch_ref_mm"])
    assert longer["eta_base_frac"] == ref_summary["eta_base_frac"]
    slow = physics.summary(REF, motor_speed_kmh=0.75)
    assert slow["p_cont_base_kw"] == pytest.approx(ref_summary["p_cont_base_kw"] / 2)
    steel = physics.summary(REF, cable_id="steel_6x19_iwrc_8mm")
    assert steel["t50_n"] > ref_summary["t50_n"]


def test_summary_bad_input_raises():
    with pytest.raises(ParameterError, match="cable_id"):
        physics.summary(REF, cable_id="hemp")
    with pytest.raises(ParameterError, match="motor_speed_kmh"):
        physics.summary(REF, motor_speed_kmh=0.0)
    with pytest.raises(ParameterError, match="p"):
        physics.summary(REF.replace(span_m=np.array([50.0, 60.0])))


def test_chapter_tables(ref_summary):
    eta = chapter.drivetrain_frame()
    assert eta.loc["Product", "baseline (low-cost)"] == ref_summary["eta_base_frac"]
    anchors = chapter.anchor_frame(REF)
    assert len(anchors) == ref_summary["n_implements"]
    assert (anchors["400 N on T_anchor"] >= anchors["400 N: P50"]).all()
    motors = chapter.motor_frame(REF)
    assert motors["Peak [kW]"].iloc[0] == ref_summary["p_peak_base_kw"]
    off = chapter.off_reference_frame()
    assert len(off) == len(chapter.OFF_REFERENCE_DESIGNS)
    assert (off["tension_anchor_n"] >= chapter.OFF_REFERENCE_DESIGNS["draft_n"]).all()
    head = chapter.headline(ref_summary)
    assert head["sag_floor_50m_n"] == ref_summary["t50_n"]
    with pytest.raises(ParameterError):
        chapter.headline({"t50_n": 1.0})
    with pytest.raises(ParameterError):
        chapter.off_reference_frame(pd.DataFrame({"span_m": [50.0]}))


def test_fallback_without_soil(monkeypatch):
    monkeypatch.setattr(drafts, "soil_drafts", lambda sampler="violin": None)
    monkeypatch.setattr(drafts, "conventional_p50_n", lambda: None)
    s = physics.summary(REF)
    assert s["loads_origin"].startswith("paper-printed")
    assert s["draft_source"].startswith("the codesigned reference alone")
    assert s["n_implements"] == 1
    assert s["load_cultivator_p50_n"] == drafts.PAPER_LOADS_N["cultivator_p50"]


@pytest.mark.parametrize(
    ("speed", "match"),
    [
        (np.array([]), r"motor_speed_kmh: expected a single number, got an array of shape \(0,\)"),
        (np.ones((2, 3)), r"motor_speed_kmh: expected a single number"),
        ("abc", r"motor_speed_kmh: expected a number"),
        (None, r"motor_speed_kmh: expected a number"),
        (float("nan"), r"motor_speed_kmh: got NaN"),
    ],
)
def test_motor_speed_refused_by_name(speed, match):
    with pytest.raises(ParameterError, match=match):
        physics.summary(REF, motor_speed_kmh=speed)
    with pytest.raises(ParameterError, match=match):
        chapter.motor_frame(REF, motor_speed_kmh=speed)


def test_motor_speed_as_a_numpy_scalar(ref_summary):
    out = physics.summary(REF, motor_speed_kmh=np.array([1.5]))
    assert out["motor_speed_kmh"] == 1.5 and isinstance(out["motor_speed_kmh"], float)
    assert out["p_cont_base_kw"] == ref_summary["p_cont_base_kw"]
