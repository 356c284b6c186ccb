"""Table numbers: separators, no scientific notation, float noise shown as 0."""

from __future__ import annotations

import re

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from ctlib import formatting
from ctlib.formatting import deviation_pct_text, number_format, number_text, tolerance_text


@pytest.mark.parametrize(
    ("value", "text"),
    [
        (85000.0, "85,000"),
        (-31424.790854, "-31,425"),
        (35870, "35,870"),
        (1_000_000.0, "1,000,000"),
        (999.96, "1,000"),
        (124.4, "124.4"),
        (3.85, "3.85"),
        (0.518, "0.518"),
        (6.536e-4, "0.0006536"),
        (3e-6, "0.000003"),
        (0.0, "0"),
        (-0.0, "0"),
        (5.0, "5"),
    ],
)
def test_number_text(value, text):
    assert number_text(value) == text


def test_number_text_passes_through_missing_and_words():
    assert number_text(None) == "" and number_text(float("nan")) == ""
    assert number_text("input") == "input" and number_text(True) == "True"
    assert number_text(float("inf")) == "inf"


@given(st.floats(allow_nan=False, allow_infinity=False, min_value=-1e12, max_value=1e12))
def test_never_scientific_and_rounds_back(value):
    text = number_text(value)
    assert not re.search(r"[eE][+-]?\d", text)
    back = float(text.replace(",", ""))
    if abs(value) >= 999.95:
        assert back == pytest.approx(value, abs=0.5 + 1e-3 * abs(value))
    else:
        assert back == pytest.approx(value, rel=1e-3, abs=1e-300)


def test_deviation_noise_is_zero_and_real_deviations_are_not():
    assert deviation_pct_text(-1.153478e-14, 3.85, 3.85) == "0"
    assert (
        deviation_pct_text(100 * (3.85 * (1 + 2e-9) - 3.85) / 3.85, 3.85 * (1 + 2e-9), 3.85) != "0"
    )
    assert deviation_pct_text(-0.2516844, 17854.95, 17900.0) == "-0.252"
    assert deviation_pct_text(6.6554e-4) == "0.000666"
    assert deviation_pct_text(5e-8) == "0"  # below 100 * NOISE_REL percent without the values
    assert deviation_pct_text(None) == ""
    assert formatting.is_noise(1.0, 1.0 + 0.5e-9) and not formatting.is_noise(1.0, 1.0 + 2e-9)


def test_tolerance_text():
    assert tolerance_text(0.05, None) == "±5 %"
    assert tolerance_text(0.0, None) == "±0 %"
    assert tolerance_text(None, 1.0) == "±1"
    assert tolerance_text(0.1, 0.5) == "±10 % / ±0.5"
    assert tolerance_text(1e-12, None) == "rounding only"
    assert tolerance_text(None, 1e-9) == "rounding only"
    assert tolerance_text(None, None) == ""


def test_number_format_is_a_column_format():
    fmt = number_format(3)
    assert [fmt(v) for v in np.array([3e-6, 144.123, 25_000.0])] == ["0.000003", "144", "25,000"]


def test_audit_claims_table_prints_money_with_separators_and_noise_as_zero():
    import pandas as pd

    from ctlib import audit

    frame = pd.DataFrame(
        {
            "chapter": ["economics", "layout"],
            "claim_id": ["money", "noise"],
            "quantity": ["Capex (EUR)", "Setup time (h)"],
            "paper": [85000.0, 3.85],
            "ours": [85000.0, 3.85 * (1 - 1e-16)],
            "deviation_pct": [0.0, -1.153e-14],
            "tolerance": ["±0 %", "±10 %"],
            "status": ["input", "input"],
            "note": ["", ""],
        }
    )
    table = audit.claims_table(frame, "input", ["paper", "ours", "deviation_pct"])
    assert table.loc["money", "paper"] == "85,000" and table.loc["money", "ours"] == "85,000"
    assert table.loc["noise", "deviation [%]"] == "0"
    assert not table.apply(lambda col: col.str.contains(r"\de[+-]\d")).any().any()
