"""Tests of ctlib.physics.anchor: auger counts and the Anchor envelope (sec:anchor, fig:f2)."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
from hypothesis import given
from hypothesis import strategies as st

from ctlib.errors import ParameterError
from ctlib.physics import anchor, drafts

KHAND = anchor.auger_capacity_n(anchor.WORST_CASE)
MAGNUM = anchor.auger_capacity_n(anchor.NOMINAL)


def test_capacity_references():
    assert (KHAND, MAGNUM) == (400.0, 2000.0)  # anc_khand_cap, anc_magnum_cap
    table = anchor.capacity_table()
    assert set(table["role"]) == {"worst case", "nominal"}
    with pytest.raises(ParameterError, match="unknown capacity reference 'clay'"):
        anchor.auger_capacity_n("clay")


def test_reference_counts():
    # anc_ref_*: P50 1.8 kN and P90 3.0 kN need 6 / 9 on Khand and 2 / 2 on Magnum
    assert anchor.augers_required([1800.0, 3000.0], KHAND).tolist() == [6, 9]
    assert anchor.augers_required([1800.0, 3000.0], MAGNUM).tolist() == [2, 2]
    # nine augers exactly at 9 x 400 / 1.15 must not round up to 10
    assert anchor.augers_required(9 * 400 / 1.15, KHAND) == 9


def test_nine_auger_lines():
    # anc_9auger_*: nominal 3.6 / 18 kN; allowable at SF 1.15: 3.13 / 15.65 kN (D-10)
    assert anchor.nominal_capacity_n(9, KHAND) == pytest.approx(3600.0)
    assert anchor.nominal_capacity_n(9, MAGNUM) == pytest.approx(18000.0)
    assert anchor.allowable_load_n(9, KHAND) == pytest.approx(3130.4, abs=0.1)
    assert anchor.allowable_load_n(9, MAGNUM) == pytest.approx(15652.2, abs=0.1)


@pytest.mark.parametrize(
    ("load_n", "khand", "magnum"),
    [
        (3022, 9, 2),
        (3800, 11, 3),
        (1347, 4, 1),
        (1935, 6, 2),
        (3231, 10, 2),
        (4219, 13, 3),
        (4650, 14, 3),
        (5174, 15, 3),
        (7250, 21, 5),
        (8000, 23, 5),
        (788, 3, 1),
        (143, 1, 1),
        (523, 2, 1),
        (14174, 41, 9),
        (15412, 45, 9),
    ],
)
def test_spec_count_table(load_n, khand, magnum):
    # spec models §6 table (class E)
    assert anchor.augers_required(load_n, KHAND) == khand
    assert anchor.augers_required(load_n, MAGNUM) == magnum


@given(load=st.floats(0.0, 50000.0), extra=st.floats(0.0, 5000.0))
def test_counts_monotone_and_formula(load, extra):
    n = int(anchor.augers_required(load, KHAND))
    assert n >= 1
    assert int(anchor.augers_required(load + extra, KHAND)) >= n
    assert n == max(1, int(np.ceil(round(1.15 * load / KHAND, 9))))


def test_counts_stepwise():
    load = np.linspace(0, 20000, 20001)
    n = anchor.augers_required(load, KHAND)
    steps = np.diff(n)
    assert set(np.unique(steps)) <= {0, 1}
    # each step sits at a multiple of c / 1.15
    edges = load[1:][steps == 1]
    k = np.round(edges * 1.15 / KHAND)
    np.testing.assert_allclose(edges, k * KHAND / 1.15, atol=1.0)


def test_zones_follow_d10():
    zones = anchor.anchor_zone([143, 3018.6, 3280.7, 5181.2, 21000])
    assert list(zones) == [
        "loose-sand feasible",
        "loose-sand feasible",
        "medium-dense only",
        "medium-dense only",
        "beyond the Anchor",
    ]


def test_auger_table():
    table = anchor.auger_table(pd.Series({"P50": 1800.0, "P90": 3000.0}))
    assert table["augers_khand_2024"].tolist() == [6, 9]
    assert table["augers_magnum_2024"].tolist() == [2, 2]
    assert (table["zone"] == "loose-sand feasible").all()


def test_bad_inputs():
    with pytest.raises(ParameterError, match="capacity_n"):
        anchor.augers_required(1800.0, -400.0)
    with pytest.raises(ParameterError, match="load_n"):
        anchor.augers_required(-1.0, 400.0)
    with pytest.raises(ParameterError, match="safety_factor"):
        anchor.augers_required(1800.0, 400.0, 0.9)
    with pytest.raises(ParameterError, match="n_augers"):
        anchor.nominal_capacity_n(0, 400.0)


def test_findings_counts_from_the_soil_chapter():
    # The ledger rows that summarise ranges check one end; both ends and every implement here.
    loads, _ = drafts.implement_loads()
    khand = {k: int(anchor.augers_required(v, KHAND)) for k, v in loads.items()}
    magnum = {k: int(anchor.augers_required(v, MAGNUM)) for k, v in loads.items()}
    assert [khand[f"{k}_p50"] for k in ("disk", "chisel", "drill", "sweep")] == [10, 13, 14, 15]
    assert khand["conventional_low"] == 23 and khand["conventional_sweep_p50"] == 45
    assert magnum["conventional_low"] == 5 and magnum["conventional_sweep_p50"] == 9
    assert magnum["conventional_chisel_p50"] == 9
    assert magnum["sweep_p90"] == 5
    light = {k for k in ("cultivator", "planter", "hoe", "sprayer", "mower", "ripper")}
    feasible = {k for k in drafts.CODESIGNED.values() if khand[f"{k}_p50"] <= 9}
    assert feasible == light


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        (
            {"installed_augers": "abc"},
            r"installed_augers: expected an integer in \[1, inf\], got 'abc'",
        ),
        ({"installed_augers": None}, r"installed_augers: expected an integer .* got None"),
        ({"installed_augers": 9.0}, r"installed_augers: expected an integer .* got 9.0"),
        (
            {"installed_augers": 0},
            r"installed_augers: value 0 is outside the allowed range \[1, inf\]",
        ),
        ({"worst_case_n": 0.0}, r"worst_case_n: value 0 N is outside the allowed range"),
        ({"nominal_n": np.ones(3)}, r"nominal_n: expected a single number"),
    ],
)
def test_anchor_zone_refuses_bad_input_by_name(kwargs, match):
    with pytest.raises(ParameterError, match=match):
        anchor.anchor_zone(1800.0, **kwargs)


def test_anchor_zone_installed_count_moves_the_zone():
    # 1800 N needs 6 augers of 400 N (1.15 x 1800 / 400 = 5.2) and 2 of 2 kN
    assert anchor.anchor_zone(1800.0, installed_augers=6) == anchor.ZONES[0]
    assert anchor.anchor_zone(1800.0, installed_augers=np.int64(5)) == anchor.ZONES[1]
    assert anchor.anchor_zone(1800.0, installed_augers=1) == anchor.ZONES[2]


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"loads_n": np.array([1800.0])}, r"loads_n: expected a pandas Series .* got ndarray"),
        ({"loads_n": pd.Series({"a": "x"})}, r"loads_n: expected numeric values"),
        ({"safety_factor": np.array([])}, r"safety_factor: expected a single number, got an array"),
        ({"safety_factor": np.ones((2, 3))}, r"safety_factor: expected a single number"),
        (
            {"safety_factor": 0.5},
            r"safety_factor: value 0.5 is outside the allowed range \[1, inf\]",
        ),
    ],
)
def test_auger_table_refuses_bad_input_by_name(kwargs, match):
    call = {"loads_n": pd.Series({"a": 1800.0, "b": 2500.0})} | kwargs
    with pytest.raises(ParameterError, match=match):
        anchor.auger_table(**call)
