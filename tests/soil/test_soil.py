"""Tests of the D497.7 draft model and the co-designed library (ctlib.soil)."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ctlib import soil
from ctlib.audit import soil as audit_soil
from ctlib.errors import DataFileError, ParameterError

COD = list(soil.codesigned().index)
RIPPER, CHISEL, SWEEP = "narrow_ripper_1shank", "narrow_chisel_4tool", "narrow_sweep_1p5m"
PLANTER, HOE = "codesign_planter_4row", "codesign_rotary_hoe_2m"

# Spec models.md §7.2 / §7.3: the bit-exact recipe's P10/P50/P90 and conventional P50 (N).
SPEC_LIBRARY = {
    "narrow_ripper_1shank": (2545.7, 3022.2, 3511.0, 10981.0),
    "narrow_chisel_4tool": (3372.2, 4219.4, 5060.4, 14174.3),
    "narrow_disk_1p5m": (2271.6, 3231.4, 4226.5, 8428.2),
    "narrow_cultivator_6tool": (949.8, 1346.8, 1766.0, 3175.4),
    "narrow_sweep_1p5m": (3934.9, 5173.8, 6423.0, 15411.5),
    "codesign_planter_4row": (1901.4, 1935.2, 2022.2, 3876.3),
    "codesign_drill_12row": (4563.9, 4650.3, 4854.9, 9302.4),
    "codesign_rotary_hoe_2m": (773.4, 788.3, 822.9, 2251.5),
    "codesign_sprayer_1m": (140.1, 142.9, 149.1, 203.9),
    "codesign_mower_1p5m": (513.3, 523.2, 546.4, 1452.1),
}
SPEC_VIOLIN = {
    "narrow_ripper_1shank": (2226.7, 3018.6, 3828.5),
    "narrow_chisel_4tool": (2789.2, 4209.6, 5633.0),
    "narrow_disk_1p5m": (1640.3, 3280.7, 4856.8),
    "narrow_cultivator_6tool": (678.1, 1367.7, 2049.2),
    "narrow_sweep_1p5m": (3121.9, 5181.2, 7307.0),
    "codesign_planter_4row": (1901.6, 1938.6, 2023.2),
    "codesign_drill_12row": (4563.9, 4654.9, 4856.0),
    "codesign_rotary_hoe_2m": (773.5, 789.0, 823.9),
    "codesign_sprayer_1m": (140.1, 142.7, 149.0),
    "codesign_mower_1p5m": (513.4, 522.8, 546.1),
}


# --- data ------------------------------------------------------------------------------------


def test_library_sizes_and_order():
    assert len(soil.conventional()) == 12
    assert COD[0] == RIPPER and COD[-1] == "codesign_mower_1p5m" and len(COD) == 10
    assert set(soil.pairs()["partner"]) <= set(soil.conventional().index)


def test_codesigned_tillage_keeps_partner_coefficients():
    """data.md §1: the five depth tools keep (A, B, C); only hoe, sprayer, mower lower A."""
    cod, conv = soil.codesigned(), soil.conventional()
    for cid, row in cod.iterrows():
        parent = conv.loc[row["partner"]]
        same = np.allclose(
            row[["a", "b", "c"]].astype(float), parent[["a", "b", "c"]].astype(float)
        )
        assert same == (row["category"] not in ("weeding", "spraying", "mowing")), cid
        assert row["depth_dependent"] == parent["depth_dependent"]
    cut = 1 - cod["a"] / conv.loc[cod["partner"], "a"].to_numpy()
    assert cut[HOE] == pytest.approx(0.30) and cut["codesign_mower_1p5m"] == pytest.approx(0.28)


def test_regimes_of_fig_f5():
    """drf_regimes: planter flat, narrow chisel linear, narrow ripper quadratic."""
    p, c, r = (soil.implement(i) for i in (PLANTER, CHISEL, RIPPER))
    assert p["b"] == p["c"] == 0
    assert c["b"] > 0 and c["c"] == 0
    assert r["c"] > 0


def test_agronomic_table_covers_library():
    tab = soil.agronomic_table()
    assert set(tab.index) == set(COD)
    assert tab.loc["codesign_planter_4row", "reduction_source"].startswith("row count")


def test_texture_factors():
    assert soil.texture_factor(RIPPER) == 0.85
    assert soil.texture_factor("narrow_disk_1p5m") == 0.78
    assert soil.texture_factor(PLANTER, "fine") == 1.0
    # D497 per-implement factors: a co-designed tool inherits its partner's
    assert soil.texture_factor(RIPPER, "medium", "d497") == 0.70
    assert soil.texture_factor(CHISEL, "coarse", "d497") == 0.65


def test_corrupt_data_file_is_rejected(tmp_path, monkeypatch):
    from ctlib.soil import library

    bad = soil.conventional().reset_index()
    bad.loc[0, "a"] = -5
    bad.to_csv(tmp_path / library.CONVENTIONAL_FILE, index=False)
    monkeypatch.setenv("CTLIB_DATA", str(tmp_path))
    library._conventional.cache_clear()
    try:
        with pytest.raises(DataFileError, match="a of 'moldboard_plow' must be a number >= 0"):
            library._conventional()
    finally:
        monkeypatch.delenv("CTLIB_DATA")
        library._conventional.cache_clear()


# --- the draft equation ----------------------------------------------------------------------


def test_moldboard_canonical_check():
    """drf_moldboard_check: 8 km/h, 15 cm, fine soil, θ = 0.20 -> 14 676 N per metre (<1 %)."""
    width = soil.implement("moldboard_plow")["width_count"]
    per_m = soil.draft_n("moldboard_plow", 8.0, 15.0, texture="fine") / width
    assert per_m == pytest.approx(14676.0, rel=0.01)
    assert per_m == pytest.approx(1.0 * (652 + 5.1 * 64) * 15, rel=1e-12)


def test_moisture_factor_values():
    f = soil.moisture_factor(np.array([0.12, 0.20, 0.28]))
    np.testing.assert_allclose(f, [1.08, 1.0, 1.08])
    assert np.all(soil.moisture_factor([0.1, 0.5], model="none") == 1.0)


@given(
    v=st.floats(0, 40),
    t=st.floats(0.5, 100),
    theta=st.floats(0, 1),
    k=st.floats(0.1, 10),
)
@settings(max_examples=60, deadline=None)
def test_draft_equation_properties(v, t, theta, k):
    """Linear in W and T; non-decreasing in v; F_m >= 1."""
    base = soil.d497_draft_n(226, 0, 1.8, 1, v, t, 0.85, soil.moisture_factor(theta))
    assert np.isfinite(base) and base > 0
    assert soil.d497_draft_n(226, 0, 1.8, k, v, t, 0.85) == pytest.approx(
        k * soil.d497_draft_n(226, 0, 1.8, 1, v, t, 0.85)
    )
    assert soil.d497_draft_n(226, 0, 1.8, 1, v, min(t * 0.5, 100), 0.85) == pytest.approx(
        0.5 * soil.d497_draft_n(226, 0, 1.8, 1, v, t, 0.85)
    )
    assert soil.d497_draft_n(91, 5.4, 0, 4, min(v + 1, 40), t) >= soil.d497_draft_n(
        91, 5.4, 0, 4, v, t
    )
    assert soil.moisture_factor(theta) >= 1.0


def test_draft_broadcasts():
    v = np.linspace(0.5, 12, 60)
    d = soil.draft_n(CHISEL, v[:, None], np.array([8.0, 12.0]))
    assert d.shape == (60, 2)
    assert np.all(np.diff(d, axis=0) > 0)
    flat = soil.draft_n(PLANTER, v)
    assert np.ptp(flat) == 0


def test_speed_curve_ripper_d08():
    """fig:f5 / D-08: 2973.3 N at 2 km/h -> 4350.3 N at 8 km/h, a 31.7 % drop (paper 41 %)."""
    d2, d8 = soil.draft_n(RIPPER, np.array([2.0, 8.0]))
    assert d2 == pytest.approx(2973.3, abs=0.05)
    assert d8 == pytest.approx(4350.3, abs=0.05)
    assert 100 * (1 - d2 / d8) == pytest.approx(31.65, abs=0.01)
    # chisel: 3933 N at 1 km/h -> 5475 N at 8 km/h (spec §7.4)
    c1, c8 = soil.draft_n(CHISEL, np.array([1.0, 8.0]))
    assert round(c1) == 3933 and round(c8) == 5475
    assert soil.draft_n(PLANTER, 5.0) == pytest.approx(1900.0)


def test_depth_lever_is_linear():
    """lib_depth_lever: 0.85 x depth -> 15 % less draft."""
    ratio = soil.draft_n(SWEEP, 2.0, 8.5) / soil.draft_n(SWEEP, 2.0, 10.0)
    assert ratio == pytest.approx(0.85, rel=1e-12)


def test_speed_lever():
    """lib_speed_lever: linear tools 1 - 2/7, quadratic ≈ 91.9 %, median within 60 ± 15 pp."""
    assert soil.speed_term_reduction(CHISEL) == pytest.approx(1 - 2 / 7)
    quad = 1 - (2.5**3 - 1.5**3) / 3 / ((9**3 - 5**3) / 12)
    assert soil.speed_term_reduction(RIPPER) == pytest.approx(quad)
    with pytest.raises(ParameterError, match="B = C = 0"):
        soil.speed_term_reduction(PLANTER)


# --- the samplers ----------------------------------------------------------------------------


def test_library_sampler_bit_exact():
    """tab:codesigned-library reproduced to the spec's 0.1 N (lib_*_p50 rows)."""
    tab = soil.library_table()
    for cid, (p10, p50, p90, conv) in SPEC_LIBRARY.items():
        row = tab.loc[cid]
        np.testing.assert_allclose(
            row[["p10_n", "p50_n", "p90_n", "conventional_p50_n"]].astype(float),
            [p10, p50, p90, conv],
            atol=0.051,
            err_msg=cid,
        )


@pytest.mark.parametrize("cod_id", list(audit_soil.PAPER_LIBRARY))
def test_library_p50_against_paper(cod_id):
    """Issue acceptance: every P50 within ±2 % of the paper (ledger ±5 %), ratios ±0.02."""
    conv, cod, ratio = audit_soil.PAPER_LIBRARY[cod_id]
    row = soil.library_table().loc[cod_id]
    assert row["p50_n"] == pytest.approx(cod, rel=0.01)
    assert row["conventional_p50_n"] == pytest.approx(conv, rel=0.01)
    assert row["ratio"] == pytest.approx(ratio, abs=0.02)


def test_library_summary():
    """lib_median_ratio 0.37 (≈63 %), medians 2479 / 6152 N, factor ≈ 2.5."""
    s = soil.library_summary()
    assert s["median_ratio"] == pytest.approx(0.3719, abs=1e-4)
    assert s["median_reduction_pct"] == pytest.approx(63, abs=1)
    assert s["median_codesigned_p50_n"] == pytest.approx(2478.7, abs=0.1)
    assert s["median_conventional_p50_n"] == pytest.approx(6152.3, abs=0.1)
    assert s["median_factor"] == pytest.approx(2.48, abs=0.01)


def test_violin_sampler_bit_exact():
    pct = soil.draft_percentiles()
    assert list(pct.columns) == ["p10_n", "p50_n", "p90_n"]
    assert list(pct.index) == COD
    for cid, expected in SPEC_VIOLIN.items():
        np.testing.assert_allclose(pct.loc[cid].to_numpy(), expected, atol=0.051, err_msg=cid)
    # drf_sweep_p50_p90 (5.2 / 7.25 kN, ±5 %), drf_hoe_p50 (0.79 kN), ripper P90 ≈ 3.8 kN
    assert pct.loc[SWEEP, "p50_n"] == pytest.approx(5200, rel=0.05)
    assert pct.loc[SWEEP, "p90_n"] == pytest.approx(7250, rel=0.05)
    assert pct.loc[HOE, "p50_n"] == pytest.approx(790, rel=0.05)
    assert pct.loc[RIPPER, "p90_n"] == pytest.approx(3800, rel=0.05)


def test_stated_sampler_remark():
    """D-07: the paper's stated ranges give ripper 3104, chisel 4377, sweep 5267 N P50."""
    pct = soil.draft_percentiles("stated")
    np.testing.assert_allclose(
        pct.loc[[RIPPER, CHISEL, SWEEP], "p50_n"], [3104, 4377, 5267], atol=1
    )


def test_samples_ranges_and_draw_order():
    s = soil.sample_drafts("library", seed=1, n=500)
    assert s.implement[:2] == (RIPPER, "subsoiler_single_shank")
    assert s.library[:2] == ("codesigned", "conventional")
    cod, conv = s.rows("codesigned"), s.rows("conventional")
    assert s.speed_kmh[cod].min() >= 1.0 and s.speed_kmh[cod].max() <= 2.5
    assert s.speed_kmh[conv].min() >= 5.0 and s.speed_kmh[conv].max() <= 9.0
    assert s.theta.min() >= 0.12 and s.theta.max() <= 0.28
    r = s.implement.index(RIPPER)
    assert s.depth_cm[r].min() >= 12.0 and s.depth_cm[r].max() <= 18.0
    # a non-depth tool draws no depth (NaN marks "not sampled"), so its draft has no NaN
    p = s.implement.index(PLANTER)
    assert np.isnan(s.depth_cm[p]).all() and np.isfinite(s.draft_n).all()
    with pytest.raises(ValueError):
        s.draft_n[0, 0] = 0.0  # read-only


def test_depth_floor_at_one_cm():
    shallow = {"codesigned": soil.SamplingRange((1.0, 2.5), 20.0)}
    s = soil.sample_drafts(shallow, seed=3, n=2000)
    r = s.implement.index(RIPPER)
    assert s.depth_cm[r].min() >= 1.0 and s.depth_cm[r].max() <= 35.0


def test_sampler_deterministic_and_seed_sensitive():
    a = soil.sample_drafts("violin", seed=7, n=100)
    b = soil.sample_drafts("violin", seed=7, n=100)
    c = soil.sample_drafts("violin", seed=8, n=100)
    np.testing.assert_array_equal(a.draft_n, b.draft_n)
    assert not np.array_equal(a.draft_n, c.draft_n)
    g = soil.sample_drafts("violin", seed=np.random.default_rng(7), n=100)
    np.testing.assert_array_equal(a.draft_n, g.draft_n)
    # the cached reference run equals a fresh one
    fresh = soil.sample_drafts("violin").percentiles("codesigned")
    pd.testing.assert_frame_equal(fresh, soil.draft_percentiles())


# --- anchor feasibility ----------------------------------------------------------------------


def test_anchor_zones_d10():
    """drf_f4_zones: 6 loose-sand feasible (ripper at exactly 9), 4 restricted, all fit Magnum."""
    z = soil.anchor_feasibility(soil.draft_percentiles())
    restricted = set(z.index[z["zone"] == "medium-dense only"])
    assert restricted == {CHISEL, "narrow_disk_1p5m", SWEEP, "codesign_drill_12row"}
    assert z.loc[RIPPER, "augers_khand_p50"] == 9
    assert z.loc["narrow_cultivator_6tool", "augers_khand_p50"] == 4  # paper 5 (D-09)
    assert z["p90_within_magnum"].all()
    assert z.loc[SWEEP, "augers_magnum_p90"] == 5


def test_anchor_counts_match_spec_table():
    """models.md §6 table from the library P50s: disk 10, chisel 13, drill 14, sweep 15."""
    z = soil.anchor_feasibility(soil.library_table())
    assert z.loc[
        ["narrow_disk_1p5m", CHISEL, "codesign_drill_12row", SWEEP], "augers_khand_p50"
    ].tolist() == [10, 13, 14, 15]
    assert z.loc[
        [HOE, "codesign_sprayer_1m", "codesign_mower_1p5m"], "augers_khand_p50"
    ].tolist() == [3, 1, 2]


def test_envelopes():
    assert soil.envelope_n(400) == 3600
    assert soil.envelope_n(2000) == 18000
    assert soil.envelope_n(400, safety_factor=1.15) == pytest.approx(3130.4, abs=0.1)
    assert soil.envelope_n(2000, safety_factor=1.15) == pytest.approx(15652.2, abs=0.1)


# --- bad input -------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("call", "message"),
    [
        (lambda: soil.draft_n("tractor_plough", 2.0), "unknown implement 'tractor_plough'"),
        (lambda: soil.draft_n(RIPPER, -1.0), r"speed_kmh: value -1 km/h is outside"),
        (lambda: soil.draft_n(RIPPER, 2.0, -3.0), r"depth_cm: value -3 cm is outside"),
        (lambda: soil.draft_n(RIPPER, 2.0, theta=1.2), r"theta: value 1.2 is outside .*\[0, 1\]"),
        (lambda: soil.draft_n(RIPPER, np.array([2.0, np.nan])), "speed_kmh: got NaN"),
        (lambda: soil.draft_n(PLANTER, 2.0, 5.0), "not depth-dependent"),
        (lambda: soil.draft_n(RIPPER, 2.0, texture="loam"), "texture: got 'loam'"),
        (lambda: soil.draft_n(RIPPER, 2.0, texture_mode="x"), "texture_mode: got 'x'"),
        (lambda: soil.draft_n(RIPPER, 2.0, moisture_model="x"), "moisture_model: got 'x'"),
        (lambda: soil.moisture_factor(-0.1), r"theta: value -0.1 is outside"),
        (lambda: soil.draft_percentiles("uniform"), "sampler: got 'uniform'"),
        (lambda: soil.sample_drafts(n=1), "n: expected an integer"),
        (lambda: soil.sample_drafts(seed=-4), "seed: got .*; a non-negative integer"),
        (lambda: soil.sample_drafts(seed=1.5), "seed: got .*; a non-negative integer"),
        (lambda: soil.SamplingRange((2.5, 1.0), 3.0), "speed_kmh: upper bound 1 must exceed"),
        (lambda: soil.SamplingRange((1.0, 2.5), 3.0, (0.1, 1.5)), r"theta: value 1.5"),
        (lambda: soil.SamplingRange((-1.0, 2.5), 3.0), r"speed_kmh: value -1"),
        (lambda: soil.sample_drafts({"hybrid": None}), "sampler: keys must be among"),
        (lambda: soil.implements("tractor"), "library: got 'tractor'"),
        (lambda: soil.envelope_n(-400), "capacity_n: value -400"),
        (
            lambda: soil.anchor_feasibility(pd.DataFrame({"p50_n": [1.0]})),
            r"missing column\(s\) \['p90_n'\]",
        ),
    ],
)
def test_bad_input_raises(call, message):
    with pytest.raises(ParameterError, match=message):
        call()


def test_audit_covers_ledger():
    from ctlib import audit

    checks = audit_soil.claim_checks()
    assert {c.claim_id for c in checks} == set(audit.owned_ids(audit_soil))
    for c in checks:
        if c.status == "reproduced":
            assert c.within_tolerance, c.claim_id
        if c.status == "diverges":
            assert not c.within_tolerance, c.claim_id
            assert c.ours == pytest.approx(c.expected, rel=c.expected_rel_tol), c.claim_id


def test_alternatives_move_drafts_the_right_way():
    """D-42/D-43 alternatives: no moisture factor and coarser soil both lower every P50."""
    ref = soil.draft_percentiles("library")
    dry = soil.draft_percentiles("library", moisture_model="none")
    coarse = soil.draft_percentiles("library", texture="coarse")
    d497 = soil.draft_percentiles("library", texture_mode="d497")
    assert (dry["p50_n"] < ref["p50_n"]).all()
    assert (coarse["p50_n"] <= ref["p50_n"]).all()
    # D497's per-implement medium factor of the ripper (0.70) is below the category's 0.85
    assert d497.loc[RIPPER, "p50_n"] == pytest.approx(ref.loc[RIPPER, "p50_n"] * 0.70 / 0.85)


# --- boundary validation (issue 13: the fuzz gaps of envelope_n) --------------------------


@pytest.mark.parametrize("bad", [np.array([]), np.ones((2, 3, 4)), 0.0, "abc"])
def test_envelope_capacity_is_one_positive_number(bad):
    with pytest.raises(ParameterError, match="capacity_n"):
        soil.envelope_n(bad)
