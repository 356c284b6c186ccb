"""Tests of ctlib.physics.regen: return-leg regeneration and carriage kinetic energy."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from ctlib.errors import ParameterError
from ctlib.physics import regen

grades = st.floats(-50.0, 100.0)


def test_flat_ground_recovers_nothing():
    assert regen.regen_energy_j(0.0, 50.0) == 0.0  # reg_flat_zero


def test_threshold_grade():
    # reg_grade_threshold: positive only above ~6 % grade; exactly 100 mu_r in grade
    assert regen.regen_threshold_grade_pct() == pytest.approx(6.0)
    g = np.linspace(0, 15, 15001)
    e = regen.regen_energy_j(regen.grade_to_slope_rad(g), 50.0)
    first = g[np.argmax(e > 0)]
    assert 6.0 <= first <= 6.0011  # first grid point above the threshold


@given(grade=grades, d=st.floats(0, 1000), mu=st.floats(0, 0.3))
def test_nonnegative_and_linear_in_distance(grade, d, mu):
    theta = regen.grade_to_slope_rad(grade)
    e = regen.regen_energy_j(theta, d, rolling_resistance=mu)
    assert e >= 0
    assert regen.regen_energy_j(theta, 2 * d, rolling_resistance=mu) == pytest.approx(
        2 * e, rel=1e-12, abs=1e-9
    )


@given(grade=grades, d=st.floats(0, 1000))
def test_energy_conservation(grade, d):
    b = regen.return_leg_balance(regen.grade_to_slope_rad(grade), d)
    lhs = b["potential_j"] + b["deficit_j"]
    rhs = b["rolling_j"] + b["recovered_j"] + b["conversion_loss_j"]
    assert lhs == pytest.approx(rhs, rel=1e-12, abs=1e-9)


def test_value_at_ten_percent():
    # 250 kg, 50 m, 10 % grade: 0.55 * m g d (sin - 0.06 cos)
    theta = np.arctan(0.1)
    expected = 0.55 * 250 * 9.80665 * 50 * (np.sin(theta) - 0.06 * np.cos(theta))
    assert regen.regen_energy_j(theta, 50.0) == pytest.approx(expected)
    assert expected == pytest.approx(2683.4, abs=0.1)


def test_carriage_kinetic_energy():
    # eta_carriage_KE: ~40 J (38.6) at 2 km/h for the 250 kg carriage
    assert regen.kinetic_energy_j(250.0, 2.0) == pytest.approx(38.58, abs=0.01)
    assert regen.kinetic_energy_j(250.0, 2.0) == pytest.approx(40, rel=0.05)


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"slope_rad": 2.0}, "slope_rad"),
        ({"distance_m": -1.0}, "distance_m"),
        ({"mass_kg": 0.0}, "mass_kg"),
        ({"regen_efficiency": 1.5}, "regen_efficiency"),
        ({"rolling_resistance": -0.01}, "rolling_resistance"),
    ],
)
def test_bad_inputs(kwargs, match):
    args = {"slope_rad": 0.1, "distance_m": 50.0} | kwargs
    with pytest.raises(ParameterError, match=match):
        regen.regen_energy_j(**args)


@given(grade=st.floats(6.5, 60.0), d=st.floats(1.0, 500.0))
def test_slope_for_regen_inverts_eq_regen(grade, d):
    theta = regen.grade_to_slope_rad(grade)
    e = regen.regen_energy_j(theta, d)
    assert regen.slope_for_regen_rad(e, d) == pytest.approx(theta, rel=1e-9)


def test_slope_for_regen_limits():
    # zero energy maps to the threshold slope atan(mu_r)
    assert regen.slope_for_regen_rad(0.0, 50.0) == pytest.approx(np.arctan(0.06))
    with pytest.raises(ParameterError, match="energy_j"):
        regen.slope_for_regen_rad(1e9, 50.0)


def test_credit_energy_of_the_reference_round():
    # 124.4 kJ of work per round: 0.50 -> 0.518 saves 8.6 kJ of battery energy
    e = regen.credit_energy_j(124.4e3, 0.50, 0.518)
    assert e == pytest.approx(124.4e3 * (2 - 1 / 0.518))
    assert regen.credit_energy_j(1e3, 0.5, 0.5) == 0.0
