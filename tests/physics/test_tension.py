"""Tests of ctlib.physics.tension: draft-bound vs sag-bound operation (sec:tension-balance)."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ctlib.errors import ParameterError
from ctlib.physics import cables, catenary, tension

W = cables.cable(cables.DESIGN_CABLE).weight_n_per_m
DRAFTS = np.arange(200.0, 4001.0, 200.0)  # fig:f2 sweep (decision D-24)


def test_spec_expected_values_dyneema_50m():
    # spec models §5 (class E)
    tb = tension.tension_balance(DRAFTS, W, 50.0)
    assert tb.sag_bound[DRAFTS <= 800].all()
    assert not tb.sag_bound[DRAFTS >= 1000].any()
    np.testing.assert_allclose(tb.tension_h_anchor_n[DRAFTS <= 800], 994.6, atol=0.05)
    np.testing.assert_allclose(tb.tension_anchor_n[DRAFTS <= 800], 1000.8, atol=0.05)
    at = {d: i for i, d in enumerate(DRAFTS)}
    assert tb.tension_anchor_n[at[1800.0]] == pytest.approx(1803.4, abs=0.05)
    assert tb.clearance_m[at[1800.0]] == pytest.approx(0.727, abs=5e-4)
    assert tb.tension_anchor_n[at[3000.0]] == pytest.approx(3002.1, abs=0.05)
    assert list(tb.regime[:2]) == ["sag-bound", "sag-bound"]
    assert tb.regime[-1] == "draft-bound"


def test_threshold_values_of_both_figures():
    # D-25: fig:f2 inputs -> ≈995 N; fig:f1 inputs (0.8 m, 0.3 m, bare rope) -> ≈282 N
    assert tension.sag_bound_threshold_n(W, 50.0) == pytest.approx(994.59, abs=0.01)
    thr_f1 = tension.sag_bound_threshold_n(W, 50.0, 0.8, 0.3, 0.0)
    assert thr_f1 == pytest.approx(282, rel=0.05)  # tb_regime_sag_bound
    assert thr_f1 == pytest.approx(catenary.sag_floor_tension_n(W, 50.0, exact=True))


def test_switch_at_threshold_and_anchor_continuity():
    thr = tension.sag_bound_threshold_n(W, 50.0)
    tb = tension.tension_balance(thr * np.array([1 - 1e-7, 1 + 1e-7]), W, 50.0)
    assert list(tb.sag_bound) == [True, False]
    assert tb.tension_anchor_n[0] == pytest.approx(tb.tension_anchor_n[1], rel=1e-6)
    assert tb.clearance_m[0] == pytest.approx(tb.clearance_m[1], abs=1e-6)
    # the winch additionally pulls the draft while over-tensioning (spec book-keeping)
    assert tb.tension_h_winch_n[0] == pytest.approx(tb.tension_h_anchor_n[0] + thr * (1 - 1e-7))


def test_sag_bound_clearance_is_min_clearance():
    tb = tension.tension_balance(np.linspace(0, 900, 10), W, 50.0)
    np.testing.assert_allclose(tb.clearance_m, tension.MIN_CLEARANCE_M, atol=1e-9)
    np.testing.assert_allclose(tb.sag_m, 1.4, atol=1e-9)


@settings(max_examples=100, deadline=None)
@given(
    draft=st.floats(0.0, 20000.0),
    span=st.floats(10.0, 150.0),
    carried=st.floats(0.0, 500.0),
)
def test_balance_properties(draft, span, carried):
    tb = tension.tension_balance(draft, W, span, cable_borne_weight_n=carried)
    assert tb.tension_anchor_n >= tb.tension_h_anchor_n
    assert tb.tension_winch_n >= tb.tension_anchor_n * (1 - 1e-12)
    assert tb.tension_h_anchor_n >= max(draft, 1.0) * (1 - 1e-12)
    assert tb.clearance_m >= tension.MIN_CLEARANCE_M - 1e-9
    assert 0 <= tb.end_angle_deg < 90


def test_anchor_tension_monotone_in_draft():
    tb = tension.tension_balance(np.linspace(0, 16000, 801), W, 50.0)
    assert np.all(np.diff(tb.tension_anchor_n) >= -1e-9)
    assert np.all(np.diff(tb.clearance_m) >= -1e-12)


def test_broadcast_over_spans_and_frame():
    tb = tension.tension_balance(DRAFTS[None, :], W, np.array([[50.0], [100.0]]))
    assert tb.tension_anchor_n.shape == (2, len(DRAFTS))
    # the longer span is sag-bound over a wider draft range
    assert tb.sag_bound[1].sum() > tb.sag_bound[0].sum()
    frame = tension.tension_balance(DRAFTS, W, 50.0).to_frame()
    assert list(frame["regime"].unique()) == ["sag-bound", "draft-bound"]
    assert len(frame) == len(DRAFTS)


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"draft_n": -10.0}, "draft_n"),
        ({"span_m": 0.0}, "span_m"),
        ({"weight_n_per_m": -0.1}, "weight_n_per_m"),
        ({"support_height_m": 0.0}, "support_height_m"),
        ({"min_clearance_m": 2.0}, r"min_clearance_m: value 2 m must be below the support height"),
        ({"cable_borne_weight_n": np.nan}, "cable_borne_weight_n"),
    ],
)
def test_bad_inputs_raise(kwargs, match):
    args = {"draft_n": 1800.0, "weight_n_per_m": W, "span_m": 50.0} | kwargs
    with pytest.raises(ParameterError, match=match):
        tension.tension_balance(**args)
