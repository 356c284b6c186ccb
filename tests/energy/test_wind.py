"""Boundary checks of ctlib.energy.wind: the turbine's parameters are one number each.

The power curve itself is tested in ``test_energy.py`` (``test_wind_curve``).
"""

from __future__ import annotations

import numpy as np
import pytest

from ctlib.energy import wind
from ctlib.errors import ParameterError

NOT_ONE_NUMBER = {
    "empty": np.array([]),
    "mis_shaped": np.ones((2, 3, 4)),
    "two_values": [1.0, 2.0],
    "none": None,
    "text": "abc",
    "nan": float("nan"),
}
TURBINE = ("rated_power_w", "swept_area_m2", "power_coeff", "air_density_kg_m3")


@pytest.mark.parametrize("label", NOT_ONE_NUMBER)
@pytest.mark.parametrize("arg", [*TURBINE, "cut_in_m_s", "cut_out_m_s"])
def test_wind_power_parameters_must_be_one_number(arg, label):
    with pytest.raises(ParameterError, match=rf"^{arg}: "):
        wind.wind_power_w(np.array([3.0, 8.0]), **{arg: NOT_ONE_NUMBER[label]})


@pytest.mark.parametrize("label", NOT_ONE_NUMBER)
@pytest.mark.parametrize("arg", TURBINE)
def test_rated_speed_parameters_must_be_one_number(arg, label):
    with pytest.raises(ParameterError, match=rf"^{arg}: "):
        wind.rated_speed_m_s(**{arg: NOT_ONE_NUMBER[label]})


@pytest.mark.parametrize(
    ("arg", "value", "allowed"),
    [
        ("cut_out_m_s", 0.0, r"\(0, inf\] m/s"),
        ("cut_out_m_s", -3.0, r"\(0, inf\] m/s"),
        ("cut_in_m_s", -1.0, r"\[0, inf\] m/s"),
        ("swept_area_m2", 0.0, r"\(0, inf\] m2"),
        ("air_density_kg_m3", -1.0, r"\(0, inf\] kg/m3"),
        ("power_coeff", 0.7, r"\[0, 0.592593\]"),
    ],
)
def test_wind_power_out_of_range_names_value_and_range(arg, value, allowed):
    with pytest.raises(ParameterError, match=rf"^{arg}: value {value:g}.*{allowed}"):
        wind.wind_power_w(8.0, **{arg: value})


def test_rated_speed_refuses_zero_power_coefficient():
    with pytest.raises(ParameterError, match=r"^power_coeff: value 0 .*\(0, 0.592593\]"):
        wind.rated_speed_m_s(power_coeff=0.0)


def test_cut_in_above_cut_out_names_both():
    with pytest.raises(ParameterError, match=r"^cut_in_m_s, cut_out_m_s: cut-in 2.5 m/s"):
        wind.wind_power_w(8.0, cut_out_m_s=1e-3)
    with pytest.raises(ParameterError, match=r"cut-out 25 m/s"):
        wind.wind_power_w(8.0, cut_in_m_s=30.0)


def test_same_bits_at_valid_input():
    """Validation does not touch the numbers: the curve equals the formula bit for bit."""
    v = np.linspace(0.0, 30.0, 301)
    rho, area, cp = wind.AIR_DENSITY_KG_M3, wind.SWEPT_AREA_M2, wind.POWER_COEFF
    expected = np.where(
        (v >= wind.CUT_IN_M_S) & (v <= wind.CUT_OUT_M_S),
        np.minimum(0.5 * rho * area * v**3 * cp, wind.RATED_POWER_W),
        0.0,
    )
    np.testing.assert_array_equal(wind.wind_power_w(v), expected)
    np.testing.assert_array_equal(
        wind.wind_power_w(v, rated_power_w=np.float64(600.0), cut_out_m_s=np.array(25)), expected
    )
    assert wind.rated_speed_m_s() == (2 * 600.0 / (rho * area * cp)) ** (1 / 3)
    assert wind.rated_speed_m_s(rated_power_w=np.array([600.0])) == wind.rated_speed_m_s()
