"""Tests of ctlib.variants: transforms, the one-call comparison, the catalogue."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ctlib import params, screening, variants
from ctlib.errors import ParameterError

COLUMNS = (
    "throughput_dec_per_day",
    "energy_wh_per_decare",
    "capex_eur",
    "simple_payback_months",
    "surplus_w",
)
#: tab:variants-numbers of the paper (var_{base,plus,uni}_{throughput,energy,capex,payback,surplus}).
PAPER = {
    "baseline": (11.6, 889, 35870, 121.3, 249),
    "plus": (30.2, 467, 81784, 145.3, 884),
    "unidirectional": (11.5, 921, 35570, 124.6, 291),
}
#: Printed ratios to the baseline (throughput, energy, capex, payback).
PAPER_RATIOS = {"plus": (2.61, 0.53, 2.28, 1.20), "unidirectional": (0.99, 1.04, 0.99, 1.03)}


@pytest.fixture(scope="module")
def table():
    return variants.compare()


@pytest.mark.parametrize("key", list(PAPER))
def test_variant_rows_within_half_a_percent(table, key):
    """Issue acceptance: every cell of tab:variants-numbers within 0.5 %."""
    for column, paper in zip(COLUMNS, PAPER[key], strict=True):
        assert table.loc[key, column] == pytest.approx(paper, rel=0.005), column


@pytest.mark.parametrize("key", list(PAPER_RATIOS))
def test_variant_ratios_to_printed_precision(table, key):
    for column, paper in zip(COLUMNS[:4], PAPER_RATIOS[key], strict=True):
        assert table.loc[key, f"{column}_ratio"] == pytest.approx(paper, abs=0.005), column


def test_spec_values_class_e(table):
    """Spec models.md §2.2 (class E): the spec's values to half a unit of their last digit."""
    expected = {
        "baseline": ("11.596", "889.461", "35870", "121.29", "249.0"),
        "plus": ("30.226", "467.277", "81784", "145.28", "884.0"),
        "unidirectional": ("11.463", "921.481", "35570", "124.60", "290.5"),
    }
    for key, values in expected.items():
        for column, text in zip(COLUMNS, values, strict=True):
            digits = len(text.partition(".")[2])
            half_unit = 0.5 * 10.0**-digits
            assert table.loc[key, column] == pytest.approx(float(text), abs=half_unit), (
                key,
                column,
            )


def test_one_vectorised_call_equals_separate_calls():
    keys = list(variants.TRANSFORMS)
    stacked, r = variants.evaluate_variants(keys)
    assert r.decares_per_day.shape == (len(keys),)
    p = params.reference()
    for i, key in enumerate(keys):  # a test may loop; the library does not
        single = screening.evaluate(variants.TRANSFORMS[key](p))
        assert float(r.decares_per_day[i]) == pytest.approx(float(single.decares_per_day))
        assert float(r.surplus_power_w[i]) == pytest.approx(float(single.surplus_power_w))
    assert stacked.shape == (len(keys),)


def test_identical_variants_still_give_one_row_each():
    _, r = variants.evaluate_variants(["baseline", "baseline"])
    assert r.decares_per_day.shape == (2,)
    assert r.decares_per_day[0] == r.decares_per_day[1]


def test_transforms_touch_only_their_fields():
    p = params.reference()
    assert variants.baseline(p) is p
    assert set(variants.cabletract_plus(p).overrides()) == {
        "draft_n",
        "setup_time_s",
        "strip_width_m",
        "capex_eur",
    }
    plus = variants.cabletract_plus(p)
    assert plus.draft_n == pytest.approx(1800 * 0.707)
    assert plus.setup_time_s == pytest.approx(24.0)
    assert plus.strip_width_m == pytest.approx(2.25)
    assert set(variants.unidirectional(p).overrides()) == {
        "regen_drive_fitted",
        "eta_effective",
        "capex_eur",
    }
    pulley = variants.circular_pulley(p)
    assert (pulley.setup_time_s, pulley.capex_eur) == (pytest.approx(33.0), 36470)
    drone = variants.drone_alignment(p)
    assert (drone.setup_time_s, drone.capex_eur) == (pytest.approx(49.8), 37070)
    assert variants.drone_alignment(p.replace(setup_time_s=5.0)).setup_time_s == 0.0


def test_setup_side_variants_do_not_change_energy_per_decare():
    t = variants.compare(["baseline", "circular_pulley", "drone_alignment"])
    assert np.allclose(t["energy_wh_per_decare"], t["energy_wh_per_decare"].iloc[0])
    assert (t["capex_eur"].iloc[1:] > t["capex_eur"].iloc[0]).all()


def test_min_mode_caps_cabletract_plus_d02():
    """D-02: with the time-limited area applied, CT+ falls to ~23.3 dec/day."""
    t = variants.compare(throughput_mode="min")
    assert t.loc["plus", "throughput_dec_per_day"] == pytest.approx(23.28, abs=0.01)
    assert t.loc["baseline", "throughput_dec_per_day"] == pytest.approx(11.596, abs=0.001)


def test_no_variant_dominates_another(table):
    """D-36 / RQ6: the three compared rows are mutually non-dominated."""
    assert variants.non_dominated(table).all()


def test_non_dominated_detects_a_dominated_row():
    frame = pd.DataFrame(
        {
            "throughput_dec_per_day": [10.0, 9.0, 12.0],
            "energy_wh_per_decare": [900.0, 950.0, 800.0],
            "capex_eur": [100.0, 100.0, 200.0],
            "simple_payback_months": [10.0, 12.0, 9.0],
        },
        index=["a", "b", "c"],
    )
    assert variants.non_dominated(frame).tolist() == [True, False, True]
    with pytest.raises(ParameterError, match="missing objective"):
        variants.non_dominated(frame.drop(columns="capex_eur"))


def test_capex_items_and_deltas():
    """var_plus_capex_items (81 770 vs 81 784), var_plus_delta_capex_replacement, var_uni_capex_saving."""
    assert variants.plus_itemised_capex_eur() == 81770
    assert variants.plus_itemised_capex_eur() == pytest.approx(81784, rel=0.001)
    assert variants.replacement_capex_delta_eur(81784) == 46784
    t = variants.compare()
    assert t.loc["baseline", "capex_eur"] - t.loc["unidirectional", "capex_eur"] == 300
    assert variants.tension_relief_pct() == pytest.approx(29.3)
    assert variants.PLUS_LOAD_SPLIT == pytest.approx(1 / np.sqrt(2), rel=1e-3)


def test_catalogue_is_tab_variants():
    cat = variants.catalogue()
    assert len(cat) == 7
    statuses = pd.Series({k: v.status for k, v in cat.items()})
    assert statuses.value_counts().to_dict() == {
        "compared": 2,
        "excluded": 2,
        "deferred": 2,
        "default": 1,
    }
    assert cat["liquid_hose"].transform is None
    assert cat["plus"].transform is variants.cabletract_plus
    assert tuple(k for k, v in cat.items() if v.status in ("default", "compared")) == (
        variants.COMPARED
    )


@settings(max_examples=50, deadline=None)
@given(
    st.floats(200, 8000),
    st.floats(10, 200),
    st.floats(0.3, 0.9),
)
def test_unidirectional_energy_ratio_is_the_efficiency_ratio(draft_n, span_m, eta):
    """Property: removing the regen credit scales energy per decare by eta_eff / eta_one_way."""
    p = params.reference(draft_n=draft_n, span_m=span_m, eta_one_way=eta)
    t = variants.compare(["baseline", "unidirectional"], p)
    ratio = t.loc["unidirectional", "energy_wh_per_decare_ratio"]
    assert ratio == pytest.approx(p.eta_effective / eta, rel=1e-9)  # = the regen credit


@pytest.mark.parametrize(
    ("call", "match"),
    [
        (lambda: variants.compare(["turbo"]), "variant: got 'turbo'"),
        (lambda: variants.compare(["liquid_hose"]), "deferred"),
        (lambda: variants.compare([]), "at least one"),
        (
            lambda: variants.compare(p=params.reference(draft_n=np.array([1.0, 2.0]))),
            "scalar design",
        ),
        (
            lambda: variants.cabletract_plus(params.reference(), load_split=1.5),
            "load_split: value 1.5",
        ),
        (
            lambda: variants.cabletract_plus(params.reference(), setup_reduction=1.0),
            "setup_reduction",
        ),
        (lambda: variants.drone_alignment(params.reference(), extra_eur=-1), "extra_eur"),
        (lambda: variants.plus_itemised_capex_eur(main_units=0), "main_units"),
    ],
)
def test_bad_input_raises(call, match):
    with pytest.raises(ParameterError, match=match):
        call()


def test_summary_equals_the_direct_calls():
    from ctlib import economics

    s = variants.summary()
    t = variants.compare()
    assert s["plus_tp_dec_per_day"] == t.loc["plus", "throughput_dec_per_day"]
    assert s["uni_energy_wh_per_decare"] == t.loc["unidirectional", "energy_wh_per_decare"]
    assert s["base_payback_months"] == t.loc["baseline", "simple_payback_months"]
    assert s["plus_capex_eur"] == 81784.0
    assert s["plus_capex_items_eur"] == variants.plus_itemised_capex_eur()
    assert s["npv_plus_eur"] == float(
        economics.npv_replacement_eur(variants.cabletract_plus(params.reference()))
    )
    assert s["plus_draft_n"] == pytest.approx(variants.PLUS_LOAD_SPLIT * params.reference().draft_n)
    assert s["uni_capex_saving_eur"] == pytest.approx(params.reference().regen_drive_eur)
    assert s["n_front"] == int(variants.non_dominated(t).sum())
    assert s["n_rows"] == len(variants.COMPARED)
    minimal = variants.compare(throughput_mode="min")
    assert s["plus_tp_min_dec_per_day"] == minimal.loc["plus", "throughput_dec_per_day"]


def test_summary_follows_an_override():
    ref = variants.summary()
    heavy = variants.summary(params.reference(draft_n=2500.0))
    assert heavy["plus_draft_n"] > ref["plus_draft_n"]
    assert heavy["base_energy_wh_per_decare"] > ref["base_energy_wh_per_decare"]
    assert heavy["plus_capex_eur"] == ref["plus_capex_eur"]


def test_summary_rejects_bad_input():
    with pytest.raises(ParameterError):
        variants.summary(params.reference(draft_n=np.array([1800.0, 2000.0])))
    with pytest.raises(ParameterError, match="p"):
        variants.summary("reference")


def test_book_tables():
    shown = variants.shown_table()
    assert list(shown.index) == [variants.catalogue()[k].name for k in variants.COMPARED]
    assert shown.iloc[1]["capex [EUR]"].endswith("(2.28×)")
    status = variants.status_table()
    assert len(status) == len(variants.catalogue())
    assert (status["screening [dec/day]"] == "–").sum() == sum(
        v.transform is None for v in variants.catalogue().values()
    )
    inputs, outputs = variants.off_reference()
    assert list(inputs["variant"]) == list(variants.COMPARED)
    assert len(outputs) == 3
    assert set(variants.HEADLINE.values()) <= set(variants.summary())


# --- boundary validation (issue 13: the fuzz gaps of tension_relief_pct) ------------------


@pytest.mark.parametrize("bad", [np.array([]), np.ones((2, 3, 4)), 1.5, "abc"])
def test_tension_relief_split_is_one_number_in_unit_interval(bad):
    with pytest.raises(ParameterError, match="load_split"):
        variants.tension_relief_pct(bad)
