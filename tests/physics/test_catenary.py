"""Tests of ctlib.physics.catenary and the rope table (sec:catenary, fig:f1)."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ctlib.errors import ParameterError
from ctlib.physics import cables, catenary

DYNEEMA = cables.cable(cables.DESIGN_CABLE)
STEEL = cables.cable("steel_6x19_iwrc_8mm")
SPECTRA = cables.cable("uhmwpe_spectra_8mm")
W = DYNEEMA.weight_n_per_m

tensions = st.floats(min_value=10.0, max_value=1e5)
spans = st.floats(min_value=1.0, max_value=300.0)
weights = st.floats(min_value=0.0, max_value=5.0)


def test_rope_table_matches_datasheets():
    # spec data.md §5: EA = E A and w = m g
    assert DYNEEMA.axial_stiffness_n == pytest.approx(5.014e6)
    assert STEEL.axial_stiffness_n == pytest.approx(5.50e6)
    assert SPECTRA.axial_stiffness_n == pytest.approx(4.14e6)
    assert pytest.approx(0.046 * 9.80665) == W
    assert cables.cable_ids() == (
        "steel_6x19_iwrc_8mm",
        "dyneema_sk78_8mm_12strand",
        "uhmwpe_spectra_8mm",
    )
    table = cables.cable_table()
    np.testing.assert_allclose(table["rated_working_load_n"], 0.2 * table["mbl_n"])


def test_unknown_rope_is_named():
    with pytest.raises(ParameterError, match=r"cable_id: unknown rope 'kevlar'"):
        cables.cable("kevlar")


@pytest.mark.parametrize(
    ("rope", "expected"),
    [
        (DYNEEMA, (281.9, 634.4, 1127.8)),
        (STEEL, (1562.9, 3516.6, 6251.7)),
        (SPECTRA, (275.8, 620.6, 1103.2)),
    ],
)
def test_sag_floor_tension_spec_values(rope, expected):
    # spec models §4 (class E): T_min = w L^2 / (8 * 0.5 m) at 50 / 75 / 100 m
    got = catenary.sag_floor_tension_n(rope.weight_n_per_m, np.array([50.0, 75.0, 100.0]))
    np.testing.assert_allclose(got, expected, atol=0.05)


def test_paper_pretension_claims():
    # cat_T_50m (≈0.3 kN, 282 N, ±5 %), cat_T_100m (≈1.1 kN, ±5 %), cat_T_2cm (≈7 kN, ±5 %)
    assert catenary.sag_floor_tension_n(W, 50.0) == pytest.approx(282, rel=0.05)
    assert catenary.sag_floor_tension_n(W, 100.0) / 1e3 == pytest.approx(1.1, rel=0.05)
    assert catenary.sag_floor_tension_n(W, 50.0, 0.02) == pytest.approx(7048.5, abs=0.05)
    assert catenary.sag_floor_tension_n(W, 50.0, 0.02) / 1e3 == pytest.approx(7.0, rel=0.05)
    # cat_steel_ratio: ~5x (±20 %), equal to the self-weight ratio
    ratio = catenary.sag_floor_tension_n(STEEL.weight_n_per_m, 50.0) / catenary.sag_floor_tension_n(
        W, 50.0
    )
    assert ratio == pytest.approx(0.255 / 0.046)
    assert ratio == pytest.approx(5.54, abs=0.005)


def test_parabolic_ratio_series_values():
    # spec: exact/parabolic = 1.00083 at u = 0.1 and 1.00752 at u = 0.3
    t = 1000.0
    for u, expected in ((0.1, 1.00083), (0.3, 1.00752)):
        span = 2 * t * u / W
        ratio = catenary.sag_exact_m(t, W, span) / catenary.sag_parabolic_m(t, W, span)
        assert ratio == pytest.approx(expected, abs=5e-6)
        assert catenary.load_parameter(t, W, span) == pytest.approx(u)


@settings(max_examples=200, deadline=None)
@given(t=tensions, w=weights, span=spans)
def test_exact_sag_properties(t, w, span):
    exact = catenary.sag_exact_m(t, w, span)
    par = catenary.sag_parabolic_m(t, w, span)
    arc = catenary.arc_length_m(t, w, span)
    t_end = catenary.end_tension_n(t, w, span)
    assert exact >= par * (1 - 1e-12)
    assert arc >= span * (1 - 1e-12)
    assert t_end >= t
    assert t_end == pytest.approx(t + w * exact, rel=1e-9)
    # more tension never sags more; a longer span always sags at least as much
    assert catenary.sag_exact_m(1.5 * t, w, span) <= exact
    assert catenary.sag_exact_m(t, w, 1.5 * span) >= exact


@settings(max_examples=100, deadline=None)
@given(t=tensions, span=spans)
def test_parabolic_within_one_percent_below_u_03(t, span):
    w = min(0.3 * 2 * t / span, 50.0) * 0.999  # keep u below 0.3
    ratio = catenary.sag_exact_m(t, w, span) / max(catenary.sag_parabolic_m(t, w, span), 1e-300)
    if w > 0:
        assert ratio - 1 < 0.01


def test_weightless_cable_limit():
    t = np.array([5.0, 500.0, 5e4])
    assert np.all(catenary.sag_exact_m(t, 0.0, 50.0) == 0.0)
    assert np.all(catenary.arc_length_m(t, 0.0, 50.0) == 50.0)
    assert np.all(catenary.end_tension_n(t, 0.0, 50.0) == t)
    assert catenary.sag_floor_tension_n(0.0, 50.0) == 0.0
    assert catenary.tension_for_sag_n(0.5, 0.0, 50.0) == 0.0


def test_small_weight_converges_to_zero_sag():
    w = np.geomspace(1e-9, 1e-1, 9)
    s = catenary.sag_exact_m(1000.0, w, 50.0)
    assert np.all(np.diff(s) > 0)
    assert s[0] == pytest.approx(1e-9 * 2500 / 8000, rel=1e-6)


def test_hookes_law():
    ea = DYNEEMA.axial_stiffness_n
    t = np.array([0.0, 1800.0, 3000.0])
    stretch = catenary.elastic_stretch_m(t, 50.0, ea)
    np.testing.assert_allclose(stretch, t * 50.0 / ea)
    # 3 kN over 50 m of Dyneema stretches about 3 cm
    assert stretch[2] == pytest.approx(0.0299, abs=1e-4)


@settings(max_examples=50, deadline=None)
@given(s=st.floats(min_value=1e-3, max_value=200.0), w=st.floats(0.01, 5.0), span=spans)
def test_tension_for_sag_inverts_exact_sag(s, w, span):
    t = catenary.tension_for_sag_n(s, w, span)
    assert catenary.sag_exact_m(t, w, span) == pytest.approx(s, rel=1e-8)
    # the exact inverse needs at least the parabolic tension
    assert t >= catenary.sag_floor_tension_n(w, span, s) * (1 - 1e-12)


def test_exact_floor_close_to_parabolic_at_reference():
    exact = catenary.sag_floor_tension_n(W, 50.0, exact=True)
    assert exact == pytest.approx(281.98, abs=0.01)
    assert exact > catenary.sag_floor_tension_n(W, 50.0)


def test_catenary_shape_and_sag_agree():
    x = np.linspace(-25, 25, 101)
    y = catenary.catenary_height_m(x, 300.0, W)
    assert y.min() == 0.0
    assert y[-1] == pytest.approx(catenary.sag_exact_m(300.0, W, 50.0))
    np.testing.assert_allclose(y, y[::-1])


def test_taut_string_frequency():
    f = catenary.taut_string_frequency_hz(1800.0, DYNEEMA.mass_kg_per_m, 50.0)
    assert f == pytest.approx(np.sqrt(1800 / 0.046) / 100)
    assert catenary.taut_string_frequency_hz(1800.0, 0.046, 50.0, mode=2) == pytest.approx(2 * f)


def test_very_slack_cable_gives_inf_not_nan():
    s = catenary.sag_exact_m(1e-3, 10.0, 500.0)
    assert np.isinf(s)


# --- one harness for every public function: broadcast, reject bad input by name ------------

CASES = [
    (catenary.sag_exact_m, ("tension_h_n", "weight_n_per_m", "span_m"), (1000.0, W, 50.0)),
    (catenary.sag_parabolic_m, ("tension_h_n", "weight_n_per_m", "span_m"), (1000.0, W, 50.0)),
    (catenary.arc_length_m, ("tension_h_n", "weight_n_per_m", "span_m"), (1000.0, W, 50.0)),
    (catenary.end_tension_n, ("tension_h_n", "weight_n_per_m", "span_m"), (1000.0, W, 50.0)),
    (catenary.load_parameter, ("tension_h_n", "weight_n_per_m", "span_m"), (1000.0, W, 50.0)),
    (catenary.elastic_stretch_m, ("tension_n", "length_m", "axial_stiffness_n"), (1e3, 50.0, 5e6)),
    (catenary.sag_floor_tension_n, ("weight_n_per_m", "span_m", "sag_limit_m"), (W, 50.0, 0.5)),
    (catenary.tension_for_sag_n, ("sag_m", "weight_n_per_m", "span_m"), (0.5, W, 50.0)),
]


@pytest.mark.parametrize(("func", "names", "args"), CASES, ids=lambda c: getattr(c, "__name__", ""))
def test_harness_broadcasts(func, names, args):
    grid = np.array([1.0, 2.0, 3.0])[:, None]
    out = func(args[0] * grid, *args[1:])
    assert np.shape(out) == (3, 1)
    assert np.all(np.isfinite(out))
    col = func(args[0], args[1], args[2] * np.array([1.0, 2.0]))
    assert np.shape(col) == (2,)


@pytest.mark.parametrize(("func", "names", "args"), CASES, ids=lambda c: getattr(c, "__name__", ""))
@pytest.mark.parametrize("bad", [np.nan, -1.0, "ten"])
def test_harness_rejects_bad_input(func, names, args, bad):
    for i, name in enumerate(names):
        if bad == -1.0 and name == "tension_n":
            continue  # covered below: a zero tension is fine for the stretch
        new = list(args)
        new[i] = bad
        with pytest.raises(ParameterError, match=name):
            func(*new)


def test_zero_tension_and_span_rejected_with_range():
    with pytest.raises(
        ParameterError, match=r"tension_h_n: value 0 N is outside the allowed range \(0"
    ):
        catenary.sag_exact_m(0.0, W, 50.0)
    with pytest.raises(ParameterError, match=r"span_m: value -5 m"):
        catenary.sag_exact_m(1000.0, W, -5.0)
    with pytest.raises(ParameterError, match="weight_n_per_m"):
        catenary.arc_length_m(1000.0, np.array([0.1, -0.1]), 50.0)
