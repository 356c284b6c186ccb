"""Tests of ctlib.physics.drivetrain: the six-component chain and the regen credit."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from ctlib import params
from ctlib.errors import ParameterError
from ctlib.physics import drivetrain


def test_presets_as_in_the_paper():
    base = drivetrain.component_efficiencies("baseline")
    prem = drivetrain.component_efficiencies("premium")
    assert tuple(base.index) == drivetrain.COMPONENTS
    assert base.tolist() == [0.85, 0.92, 0.88, 0.88, 0.90, 0.92]
    assert prem.tolist() == [0.93, 0.96, 0.95, 0.95, 0.95, 0.97]
    assert (prem > base).all()


def test_chain_products_equal_the_lumped_values():
    # eta_product_base / _prem: 0.50 / 0.74 within ±0.005; spec exact 0.5014 / 0.7425
    assert drivetrain.one_way_efficiency("baseline") == pytest.approx(0.5014, abs=5e-5)
    assert drivetrain.one_way_efficiency("premium") == pytest.approx(0.7425, abs=5e-5)
    assert drivetrain.one_way_efficiency("baseline") == pytest.approx(0.50, abs=0.005)
    assert drivetrain.one_way_efficiency("premium") == pytest.approx(0.74, abs=0.005)
    assert drivetrain.one_way_efficiency("baseline", printed=True) == 0.50
    assert drivetrain.one_way_efficiency("premium", printed=True) == 0.74


def test_effective_efficiency_reproduces_parameter_set():
    p = params.reference()
    eff = drivetrain.effective_efficiency(p.eta_one_way, p.regen_credit_factor)
    assert eff == pytest.approx(p.eta_effective)  # 0.518 (D-03)
    # decomposed mode: exact product x 1.036 = 0.5195 (spec models §3)
    decomposed = drivetrain.effective_efficiency(drivetrain.one_way_efficiency("baseline"))
    assert decomposed == pytest.approx(0.5195, abs=5e-5)
    assert 100 * (eff / p.eta_one_way - 1) == pytest.approx(3.5, abs=0.2)  # eta_regen_credit


@given(eta=st.floats(0.01, 0.95), k=st.floats(1.0, 1.05))
def test_effective_not_below_one_way(eta, k):
    assert drivetrain.effective_efficiency(eta, k) >= eta


def test_chain_vectorised_over_samples():
    rng = np.random.default_rng(1)
    samples = rng.uniform(0.8, 1.0, size=(1000, 6))
    out = drivetrain.chain_efficiency(samples)
    assert out.shape == (1000,)
    np.testing.assert_allclose(out, np.prod(samples, axis=1))
    assert drivetrain.chain_efficiency(np.ones(6)) == 1.0


def test_decomposition_table():
    table = drivetrain.decomposition_table()
    assert list(table.columns) == ["baseline", "premium", "source"]
    assert table.index[-1] == "Product"
    assert table.loc["Product", "baseline"] == pytest.approx(0.5014209024)
    assert table.loc["PMSM motor", "source"] == "ASABE EP496"


@pytest.mark.parametrize(
    ("call", "match"),
    [
        (lambda: drivetrain.chain_efficiency([0.9, 1.1]), r"efficiencies: value 1.1 .*\(0, 1\]"),
        (lambda: drivetrain.chain_efficiency([0.9, 0.0]), "efficiencies"),
        (lambda: drivetrain.chain_efficiency(0.9), "got a scalar"),
        (lambda: drivetrain.effective_efficiency(1.2), "eta_one_way"),
        (lambda: drivetrain.effective_efficiency(0.5, 0.9), "regen_credit_factor"),
        (lambda: drivetrain.effective_efficiency(0.99, 1.036), "above 1"),
        (lambda: drivetrain.component_efficiencies("luxury"), "unknown drivetrain preset"),
    ],
)
def test_bad_inputs(call, match):
    with pytest.raises(ParameterError, match=match):
        call()


@pytest.mark.parametrize(
    ("axis", "match"),
    [
        (1, r"axis: value 1 is outside the allowed range \[-1, 0\]"),
        (-2, r"axis: value -2 is outside the allowed range \[-1, 0\]"),
        (0.0, r"axis: expected an integer in \[-1, 0\], got 0.0"),
        (float("nan"), r"axis: expected an integer in \[-1, 0\], got nan"),
        ("abc", r"axis: expected an integer in \[-1, 0\], got 'abc'"),
        (np.ones((2, 3)), r"axis: expected an integer .* got an array of shape \(2, 3\)"),
    ],
)
def test_chain_axis_refused_by_name(axis, match):
    with pytest.raises(ParameterError, match=match):
        drivetrain.chain_efficiency([0.9, 0.9, 0.8], axis=axis)


def test_chain_axis_selects_the_component_axis():
    eff = np.array([[0.9, 0.8], [0.5, 0.5], [1.0, 0.9]])
    assert drivetrain.chain_efficiency(eff, axis=0) == pytest.approx([0.45, 0.36])
    assert drivetrain.chain_efficiency(eff, axis=np.int64(-1)) == pytest.approx([0.72, 0.25, 0.9])
