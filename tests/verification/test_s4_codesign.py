"""Tests of the co-design robustness sweep (verification study S4, spec models §20)."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from ctlib import economics, params, screening
from ctlib.audit import codesign_robustness as audit_s4
from ctlib.errors import ParameterError
from ctlib.physics import anchor
from ctlib.verification.s4_codesign import model as cr


@pytest.fixture(scope="module")
def sweep() -> cr.CodesignSweep:
    return cr.run_sweep()


def test_shortfall_definition_d06():
    # D(f) = 5250 - f (5250 - 1800): full co-design at f = 1, none at f = 0, 3180 N at 0.60.
    assert cr.shortfall_draft_n(1.0) == pytest.approx(1800.0)
    assert cr.shortfall_draft_n(0.0) == pytest.approx(5250.0)
    assert cr.shortfall_draft_n(cr.SHORTFALL_FRACTION) == pytest.approx(3180.0)
    # not the alternative reading 0.6 x 5250
    assert cr.shortfall_draft_n(0.6) != pytest.approx(0.6 * 5250.0)


@given(st.floats(0.0, 1.0))
def test_delivered_fraction_inverts_shortfall(f):
    assert cr.delivered_fraction(cr.shortfall_draft_n(f)) == pytest.approx(f, abs=1e-12)


def test_sweep_grid(sweep):
    assert sweep.draft_n.size == cr.N_SWEEP + 1  # 24 points plus the 0.60x point
    assert sweep.draft_n[0] == 1800.0 and sweep.draft_n[-1] == 5250.0
    assert np.all(np.diff(sweep.draft_n) > 0)
    assert 3180.0 in sweep.draft_n


def test_spec_expected_values(sweep):
    # spec models §20 (class E): energy, throughput, augers Khand / Magnum / S7 loose
    expected = {
        1800.0: (889.5, 11.60, 6, 2, 2),
        3180.0: (1382.8, 7.99, 10, 2, 3),
        5250.0: (2122.8, 5.37, 16, 4, 4),
    }
    for d, (e, t, kh, mg, s7) in expected.items():
        row = sweep.at(d)
        assert row["energy_wh_per_decare"] == pytest.approx(e, abs=0.05)
        assert row["decares_per_day_offgrid"] == pytest.approx(t, abs=0.005)
        assert (row["augers_khand_2024"], row["augers_magnum_2024"], row["augers_s7_loose"]) == (
            kh,
            mg,
            s7,
        )


def test_one_evaluate_call_matches_pointwise_screening(sweep):
    # the sweep is a parameter transformation: each point equals a scalar evaluation
    for d in (1800.0, 3180.0, 5250.0):
        r = screening.evaluate(params.reference(draft_n=d)).scalar()
        row = sweep.at(d)
        assert row["energy_wh_per_decare"] == pytest.approx(r["energy_wh_per_decare"], rel=1e-12)
        assert row["decares_per_day_offgrid"] == pytest.approx(
            r["decares_per_day_offgrid"], rel=1e-12
        )


def test_energy_is_affine_in_draft(sweep):
    # eq:pass: energy per decare = (F_d L + F_i L + F_s W) / (eta L w) -> linear in F_d
    slope = np.diff(sweep.energy_wh_per_decare) / np.diff(sweep.draft_n)
    assert np.allclose(slope, slope[0], rtol=1e-9)
    p = params.reference()
    analytic = 1000.0 / (p.eta_effective * p.strip_width_m * 3600.0)  # Wh/dec per N
    assert slope[0] == pytest.approx(analytic, rel=1e-9)


def test_monotone_trends(sweep):
    assert np.all(np.diff(sweep.energy_wh_per_decare) > 0)
    assert np.all(np.diff(sweep.decares_per_day_offgrid) < 0)
    for counts in sweep.augers.values():
        assert np.all(np.diff(counts) >= 0)
    # weaker soil never needs fewer augers
    assert np.all(sweep.augers["khand_2024"] >= sweep.augers["s7_loose"])
    assert np.all(sweep.augers["s7_loose"] >= sweep.augers["s7_medium_dense"])


def test_capacities_from_data_and_s7_chapter():
    caps = cr.default_capacities_n()
    assert caps["khand_2024"] == 400.0 and caps["magnum_2024"] == 2000.0
    # S7-derived working nominal of spec models §21 (decision D-20): 1626 N / 2262 N
    assert caps["s7_loose"] == pytest.approx(1626.0, abs=1.0)
    assert caps["s7_medium_dense"] == pytest.approx(2262.0, abs=1.0)
    assert set(cr.CAPACITY_LABELS) == set(caps)


def test_augers_match_formula(sweep):
    t = sweep.tension_anchor_n
    for name, cap in sweep.capacities_n.items():
        n = np.maximum(1, np.ceil(anchor.AUGER_SAFETY_FACTOR * t / cap - 1e-9))
        assert np.array_equal(sweep.augers[name], n), name
    # draft-bound over the whole sweep: the Anchor's horizontal tension is the draft, and the
    # augers carry the resultant with the vertical half-weight of the rope (D-25)
    assert not sweep.sag_bound.any()
    assert np.allclose(sweep.tension_h_anchor_n, sweep.draft_n)
    assert np.all(sweep.tension_anchor_n > sweep.tension_h_anchor_n)
    # paper: 9 Khand augers at 3.0 kN, 16 at 5.25 kN
    assert cr.run_sweep([3000.0]).augers["khand_2024"][0] == 9


def test_npv_flat_offgrid_and_grid_variant(sweep):
    assert np.ptp(sweep.npv_offgrid_eur) == pytest.approx(0.0, abs=1e-9)
    assert sweep.npv_offgrid_eur[0] == pytest.approx(3575.2, abs=0.05)
    # grid-backed variant: extra energy above 1800 N bought at 0.18 EUR/kWh, 475 EUR at 5250 N
    p = params.reference()
    loss = sweep.npv_offgrid_eur - sweep.npv_grid_backed_eur
    assert loss[0] == pytest.approx(0.0, abs=1e-9)
    assert loss[-1] == pytest.approx(475.0, abs=0.5)
    af = economics.annuity_factor(p.discount_rate, p.horizon_yr)
    assert np.allclose(loss, sweep.extra_grid_kwh_per_yr * p.grid_price_eur_kwh * af)
    assert np.all(sweep.npv_grid_backed_eur > 0)


def test_extra_energy_never_negative():
    s = cr.run_sweep([1000.0, 1800.0, 2500.0])
    assert s.extra_grid_kwh_per_yr[0] == 0.0
    assert np.array_equal(s.npv_grid_backed_eur[:2], s.npv_offgrid_eur[:2])


def test_energy_penalty_ratio(sweep):
    assert cr.energy_penalty_ratio(sweep) == pytest.approx(2122.8 / 889.5, rel=1e-3)


def test_shortfall_point_matches_paper():
    row = cr.shortfall_point()
    assert row["draft_n"] == pytest.approx(3180.0)
    assert row["energy_wh_per_decare"] == pytest.approx(1383, rel=0.01)  # s4_energy_at_060
    assert row["decares_per_day_offgrid"] == pytest.approx(8.0, rel=0.05)  # s4_throughput_at_060


def test_overrides_follow_params():
    # a different reference draft moves the start of the sweep and the shortfall point
    p = params.reference(draft_n=2000.0)
    s = cr.run_sweep(params=p)
    assert s.draft_n[0] == 2000.0
    assert s.at(2000.0 + 0.4 * 3250.0)["delivered_fraction"] == pytest.approx(0.6)


def test_audit_covers_claims():
    ids = {c.claim_id for c in audit_s4.claim_checks()}
    assert {"s4_energy_at_060", "s4_throughput_at_060", "dis_conv_energy"} <= ids
    assert all(c.within_tolerance for c in audit_s4.claim_checks() if c.status == "reproduced")


@pytest.mark.parametrize(
    ("call", "match"),
    [
        (lambda: cr.shortfall_draft_n(1.2), "fraction"),
        (lambda: cr.shortfall_draft_n(0.5, 1800.0, 1500.0), "draft_max_n"),
        (lambda: cr.run_sweep([-5.0]), "draft_n"),
        (lambda: cr.run_sweep([]), "draft_n"),
        (lambda: cr.run_sweep(capacities_n={"bad": 0.0}), "capacities_n"),
        (lambda: cr.run_sweep(params=params.reference(span_m=np.array([50.0, 60.0]))), "params"),
        (lambda: cr.sweep_drafts_n(n_points=1), "n_points"),
        (lambda: cr.run_sweep([1800.0]).at(2000.0), "not a swept draft"),
    ],
)
def test_bad_input(call, match):
    with pytest.raises(ParameterError, match=match):
        call()


def test_augers_counted_on_the_resultant_just_below_a_threshold():
    """3477 N: horizontal 3477 N needs 10 Khand augers (1.15 x 3477 / 400 = 9.996), the
    resultant 3478.8 N (with the rope's 111 N vertical half-weight) needs 11 (D-25)."""
    from ctlib.physics import cables, tension

    s = cr.run_sweep([3477.0])
    vertical = 0.5 * tension.effective_weight_n_per_m(cables.cable().weight_n_per_m, 50, 200) * 50
    resultant = float(np.hypot(3477.0, vertical))
    assert float(s.tension_anchor_n[0]) == pytest.approx(resultant, rel=1e-12)
    assert resultant == pytest.approx(3478.78, abs=0.01)
    assert s.augers["khand_2024"][0] == 11 == int(np.ceil(1.15 * resultant / 400.0))
    assert int(np.ceil(1.15 * 3477.0 / 400.0)) == 10  # what the horizontal tension gave


# --- the study face (Config / run / Result) ---------------------------------------------------

from ctlib.verification import s4_codesign  # noqa: E402


@pytest.fixture(scope="module")
def study() -> s4_codesign.Result:
    return s4_codesign.run()


def test_config_defaults_are_the_spec():
    c = s4_codesign.Config()
    assert (c.draft_max_n, c.shortfall_fraction, c.n_sweep) == (5250.0, 0.60, 24)
    assert (c.plough_lo_n, c.plough_hi_n, c.check_draft_n) == (14e3, 15e3, 3000.0)
    with pytest.raises(AttributeError):
        c.n_sweep = 3  # type: ignore[misc]


def test_summary_equals_direct_calls(study):
    s = study.summary()
    direct = cr.run_sweep(params=params.reference())
    ref, mark, end = direct.at(1800.0), direct.at(3180.0), direct.at(5250.0)
    assert s["n_drafts"] == direct.draft_n.size == 25
    assert s["e_ref_wh_per_decare"] == ref["energy_wh_per_decare"]
    assert s["e_mark_wh_per_decare"] == mark["energy_wh_per_decare"]
    assert s["t_end_decares_per_day"] == end["decares_per_day_offgrid"]
    assert s["n_khand_end"] == end["augers_khand_2024"] == 16
    assert s["e_ratio_end"] == cr.energy_penalty_ratio(direct)
    assert s["npv_end_over_ref_ratio"] == pytest.approx(1.0, abs=1e-12)
    assert s["grid_end_kwh"] == pytest.approx(end["grid_wh_per_day"] / 1e3)
    conv_n = s["conv_median_n"]
    assert s["e_conv_wh_per_decare"] == cr.run_sweep([conv_n]).at(conv_n)["energy_wh_per_decare"]
    assert s["n_khand_3kn"] == cr.run_sweep([3000.0]).at(3000.0)["augers_khand_2024"] == 9
    assert (
        s["n_khand_15kn"] == anchor.augers_required(cr.run_sweep([15e3]).tension_anchor_n, 400.0)[0]
    )
    assert s["khand_non_decreasing"] is True
    # units in the keys: every key names a unit, a count (n_*), a ratio/fraction or a flag
    tokens = {"n", "kn", "pct", "ratio", "frac", "wh", "decares", "ha", "yr", "w", "kwh", "eur"}
    tokens |= {"decreasing"}
    assert all(k.startswith("n_") or tokens & set(k.split("_")) for k in s), [
        k for k in s if not (k.startswith("n_") or tokens & set(k.split("_")))
    ]


def test_frame_and_cases(study):
    frame = study.frame()
    assert len(frame) == 25 and "energy_wh_per_decare" in frame
    cases = study.cases_frame()
    assert list(cases.columns) == list(s4_codesign.study.CASE_COLUMNS.values())
    assert cases["draft [kN]"].tolist() == pytest.approx(
        [1.8, 3.18, 5.25, study.conv_median_n / 1e3]
    )


def test_override_moves_dependent_keys(study):
    moved = s4_codesign.run(params=params.reference(draft_n=2000.0)).summary()
    base = study.summary()
    assert moved["draft_ref_n"] == 2000.0
    assert moved["mark_draft_n"] == pytest.approx(5250.0 - 0.6 * 3250.0)
    assert moved["e_ref_wh_per_decare"] > base["e_ref_wh_per_decare"]
    assert moved["draft_max_n"] == base["draft_max_n"]  # the end point is the config's
    longer = s4_codesign.run(s4_codesign.Config(n_sweep=10, shortfall_fraction=0.5)).summary()
    assert longer["n_drafts"] == 11 and longer["mark_draft_n"] == pytest.approx(3525.0)


def test_audit_consumes_the_summary(study):
    s = study.summary()
    checks = {c.claim_id: c for c in audit_s4.claim_checks(s)}
    assert checks["s4_energy_at_060"].ours == s["e_mark_wh_per_decare"]
    assert checks["s4_auger_trend"].ours == s["n_khand_end"]
    assert audit_s4.paper_numbers()["n_khand_hi_paper"] == 45


@pytest.mark.parametrize(
    ("call", "match"),
    [
        (lambda: s4_codesign.Config(draft_max_n=-1.0), "draft_max_n"),
        (lambda: s4_codesign.Config(shortfall_fraction=1.5), "shortfall_fraction"),
        (lambda: s4_codesign.Config(n_sweep=1), "n_sweep"),
        (lambda: s4_codesign.Config(n_sweep=2.5), "n_sweep"),
        (lambda: s4_codesign.Config(plough_hi_n=10e3), "plough_hi_n"),
        (lambda: s4_codesign.Config(cable_id="no_such_rope"), "cable"),
        (lambda: s4_codesign.run(seed=-1), "seed"),
        (lambda: s4_codesign.run(config={"n_sweep": 3}), "config"),
        (lambda: s4_codesign.run(s4_codesign.Config(draft_max_n=1500.0)), "draft_max_n"),
    ],
)
def test_study_bad_input(call, match):
    with pytest.raises(ParameterError, match=match):
        call()


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"n_points": float("nan")}, r"n_points: expected an integer in \[2, 100000\], got nan"),
        ({"n_points": float("inf")}, r"n_points: expected an integer in \[2, 100000\], got inf"),
        ({"n_points": 24.0}, r"n_points: expected an integer in \[2, 100000\], got 24.0"),
        ({"n_points": 10**9}, r"n_points: value 1000000000 is outside the allowed range"),
        ({"n_points": 1}, r"n_points: value 1 is outside the allowed range \[2, 100000\]"),
        ({"n_points": "abc"}, r"n_points: expected an integer .* got 'abc'"),
        ({"n_points": None}, r"n_points: expected an integer .* got None"),
        ({"n_points": np.ones((2, 3))}, r"n_points: expected an integer .* shape \(2, 3\)"),
        ({"draft_ref_n": np.array([])}, r"draft_ref_n: expected a single number"),
        ({"draft_ref_n": np.ones((2, 3))}, r"draft_ref_n: expected a single number"),
        ({"draft_max_n": np.array([])}, r"draft_max_n: expected a single number"),
        ({"fractions": (0.6, 1.5)}, r"fractions: value 1.5 .* outside the allowed range \[0, 1\]"),
    ],
)
def test_sweep_drafts_refuses_bad_input_by_name(kwargs, match):
    with pytest.raises(ParameterError, match=match):
        cr.sweep_drafts_n(**kwargs)


def test_sweep_drafts_numpy_integer_count():
    d = cr.sweep_drafts_n(n_points=np.int64(3), fractions=())
    assert d.tolist() == [1800.0, 3525.0, 5250.0]


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"fraction": np.array([])}, r"fraction: expected a single number, got an array"),
        ({"fraction": np.ones((2, 3))}, r"fraction: expected a single number"),
        ({"draft_max_n": np.array([])}, r"draft_max_n: expected a single number"),
        ({"fraction": float("nan")}, r"fraction: got NaN"),
    ],
)
def test_shortfall_point_refuses_bad_input_by_name(kwargs, match):
    with pytest.raises(ParameterError, match=match):
        cr.shortfall_point(**kwargs)


def test_cases_table_is_the_cases_frame_transposed_as_text(study):
    cases = study.cases_frame()
    table = study.cases_table()
    assert list(table.columns) == list(cases.index) and len(table.columns) == 4
    assert list(table.index) == list(cases.columns)
    assert table.loc["draft [kN]"].tolist() == [f"{v:.2f}" for v in cases["draft [kN]"]]
    assert table.loc["NPV off-grid [EUR]"].iloc[0] == f"{cases['NPV off-grid [EUR]'].iloc[0]:,.0f}"
    assert all(t.isdigit() for t in table.loc["augers Khand"])
    assert set(s4_codesign.study.CASE_FORMATS) == set(s4_codesign.study.CASE_COLUMNS.values())
