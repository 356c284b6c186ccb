"""Tests of ctlib.physics.motor: continuous and peak motor power (sec:motor, tab:motor)."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
from hypothesis import given
from hypothesis import strategies as st

from ctlib.errors import ParameterError
from ctlib.physics import drafts, motor


def test_tab_motor():
    # mot_base_* / mot_prem_* (±1 %) and spec models §6 (class E)
    tab = motor.motor_table()
    np.testing.assert_allclose(tab["continuous_kw"], [1.500, 1.014], atol=5e-4)
    np.testing.assert_allclose(tab["peak_kw"], [2.500, 1.689], atol=5e-4)
    assert tab.loc["premium", "continuous_kw"] == pytest.approx(1.01, rel=0.01)
    assert tab.loc["premium", "peak_kw"] == pytest.approx(1.69, rel=0.01)


def test_tab_motor_with_exact_products():
    tab = motor.motor_table(printed=False)
    np.testing.assert_allclose(tab["continuous_kw"], [1.496, 1.010], atol=5e-4)
    np.testing.assert_allclose(tab["peak_kw"], [2.493, 1.684], atol=5e-4)


@given(f=st.floats(0, 1e4), v=st.floats(0, 10), k=st.floats(0.1, 10))
def test_linear_in_force_and_speed(f, v, k):
    p = motor.motor_power_w(f, v, 0.5)
    assert motor.motor_power_w(k * f, v, 0.5) == pytest.approx(k * p, rel=1e-12, abs=1e-9)
    assert motor.motor_power_w(f, k * v, 0.5) == pytest.approx(k * p, rel=1e-12, abs=1e-9)


def test_lossless_drive_gives_mechanical_power():
    assert motor.motor_power_w(3600.0, 3.6, 1.0) == pytest.approx(3600.0)


def test_implement_power_against_spec():
    # spec models §6: fig:f3 expected values at eta 0.50 (cont / peak, kW)
    frame = drafts.soil_drafts("violin")
    if frame is None:
        pytest.skip("soil chapter not available")
    out = motor.implement_motor_power(frame)
    base = out[out["preset"] == "baseline"].set_index("implement")
    expected = {
        "narrow_ripper_1shank": (2.52, 3.19),
        "narrow_sweep_1p5m": (4.32, 6.09),
        "codesign_sprayer_1m": (0.12, 0.12),
        "codesign_planter_4row": (1.62, 1.69),
    }
    for imp, (cont, peak) in expected.items():
        assert base.loc[imp, "continuous_kw"] == pytest.approx(cont, abs=0.005)
        assert base.loc[imp, "peak_kw"] == pytest.approx(peak, abs=0.005)
    assert len(out) == 2 * len(frame)


def test_implement_power_shape_and_errors():
    d = pd.DataFrame({"p50_n": [1800.0, 3000.0], "p90_n": [3000.0, 4000.0]}, index=["a", "b"])
    out = motor.implement_motor_power(d)
    assert list(out["implement"]) == ["a", "a", "b", "b"]
    assert out.loc[0, "continuous_kw"] == pytest.approx(1.5)
    with pytest.raises(ParameterError, match="p90_n"):
        motor.implement_motor_power(d[["p50_n"]])


@pytest.mark.parametrize(
    ("args", "match"),
    [
        ((-1.0, 1.5, 0.5), "force_n"),
        ((1800.0, -1.5, 0.5), "speed_kmh"),
        ((1800.0, 1.5, 0.0), "efficiency"),
        ((1800.0, 1.5, 1.2), r"efficiency: value 1.2 is outside the allowed range \(0, 1\]"),
        ((np.nan, 1.5, 0.5), "force_n"),
    ],
)
def test_bad_inputs(args, match):
    with pytest.raises(ParameterError, match=match):
        motor.motor_power_w(*args)


@pytest.mark.parametrize("arg", ["continuous_force_n", "peak_force_n", "speed_kmh"])
@pytest.mark.parametrize(
    ("value", "match"),
    [
        (np.array([]), r"expected a single number, got an array of shape \(0,\)"),
        (np.ones((2, 3, 4)), r"expected a single number, got an array of shape \(2, 3, 4\)"),
        (-1.0, r"value -1 .* is outside the allowed range \[0, inf\]"),
    ],
)
def test_motor_table_takes_single_numbers(arg, value, match):
    with pytest.raises(ParameterError, match=rf"^{arg}: {match}"):
        motor.motor_table(**{arg: value})


def test_motor_table_scalar_arrays_pass():
    a = motor.motor_table(np.array([1800.0]), np.float64(3000.0), np.array(1.5))
    pd.testing.assert_frame_equal(a, motor.motor_table())


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"drafts": np.array([1800.0])}, r"drafts: expected a DataFrame .* got ndarray"),
        ({"speed_kmh": np.array([1.0, 2.0])}, r"speed_kmh: expected a single number"),
        ({"speed_kmh": "abc"}, r"speed_kmh: expected a number"),
    ],
)
def test_implement_power_refuses_bad_input_by_name(kwargs, match):
    frame = pd.DataFrame({"p50_n": [1800.0], "p90_n": [3000.0]}, index=["a"])
    with pytest.raises(ParameterError, match=match):
        motor.implement_motor_power(**({"drafts": frame} | kwargs))


def test_implement_power_refuses_nan_drafts_by_column():
    frame = pd.DataFrame({"p50_n": [1800.0], "p90_n": [np.nan]}, index=["a"])
    with pytest.raises(ParameterError, match=r"drafts\['p90_n'\]: got NaN"):
        motor.implement_motor_power(frame)
