"""Tests of the notebook helpers (ctlib.book.report)."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from ctlib.book import report


def test_frame_to_markdown_escapes_markup_and_aligns_numbers():
    frame = pd.DataFrame(
        {"value": [1.5, np.nan], "text": ["a|b", "$5 *x*"]},
        index=pd.Index(["r1", "r2"], name="row"),
    )
    lines = report.frame_to_markdown(frame).splitlines()
    assert lines[0] == "| row | value | text |"
    assert lines[1] == "| --- | ---: | --- |"
    assert lines[2] == "| r1 | 1.5 | a\\|b |"
    assert lines[3] == "| r2 |  | \\$5 \\*x\\* |"


def test_frame_to_markdown_multiindex_columns():
    frame = pd.DataFrame([[1, 2]], columns=pd.MultiIndex.from_tuples([("a", "x"), ("a", "y")]))
    assert report.frame_to_markdown(frame).splitlines()[0] == "|  | a / x | a / y |"


def test_format_table_and_headline():
    frame = pd.DataFrame({"eur": [35870.0], "n": [3]})
    out = report.format_table(frame, {"eur": "{:,.0f}"})
    assert out.loc[0, "eur"] == "35,870" and out.loc[0, "n"] == "3"
    head = report.headline({"a": 889.4608894, "b": 11.595766})
    assert head.loc["a", "value"] == 889.5 and head.loc["b", "value"] == 11.6


def test_glued_floats_rounded_to_stated_precision():
    from ctlib.book import report

    assert report.GLUE_SIGNIFICANT_DIGITS == 10
    assert report.round_significant(889.4608894608896) == 889.4608895
    assert report.round_significant(float("inf")) == float("inf")
    assert report.round_significant(0.0) == 0.0


def test_off_reference_table_fixed_precision():
    import pandas as pd

    from ctlib.book import report

    t = report.off_reference_table(
        pd.DataFrame({"span_m": [30.0, 80.0], "name": ["a", "b"]}),
        pd.DataFrame({"area": [1 / 3, 2.0e6], "ok": [True, False]}),
    )
    assert t.loc[1].tolist() == ["30", "a", "0.333333", "True"]
    assert t.loc[2, "area"] == "2e+06"
    with pytest.raises(ValueError, match="2 input rows but 1 output rows"):
        report.off_reference_table(pd.DataFrame({"a": [1, 2]}), pd.DataFrame({"b": [1]}))
