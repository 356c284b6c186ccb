"""Tests of ctlib.verification.cable_model, the one cable model of S1 and S2."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ctlib.errors import ParameterError
from ctlib.physics.cables import DESIGN_CABLE, cable
from ctlib.verification import cable_model as cm

# --- cable checks -------------------------------------------------------------------------


def test_sag_matches_catenary_s1_sag_check():
    out = cm.cable_sag_check()
    assert abs(out["error_pct"]) < 0.1  # s1_sag_check: < 0.1 %
    assert out["sag_lumped_m"] == pytest.approx(0.0783, abs=5e-4)


def test_taut_frequency_discrete_string_limit_s1_freq_check():
    out = cm.cable_frequency_check()
    n = cm.CABLE_SEGMENTS
    x = np.pi / (2 * n)
    # the lumped taut string's first mode is exactly (N/pi) sin(pi/2N) f1
    assert out["error_pct"] == pytest.approx(100 * (np.sin(x) / x - 1), abs=1e-5)
    assert abs(out["error_pct"]) <= 0.05
    assert out["f_string_hz"] == pytest.approx(1.978, abs=1e-3)
    # gravity raises the in-plane symmetric mode (Irvine); lambda² ≈ 0.44
    assert out["f_sagged_hz"] > out["f_lumped_hz"]
    assert out["irvine_lambda2"] == pytest.approx(0.44, abs=0.01)


def test_point_stiffness_is_4t_over_l_s1_cable_stiffness():
    out = cm.cable_point_stiffness(gravity=False)
    assert out["stiffness_n_per_m"] == pytest.approx(144.0, rel=0.02)
    assert out["string_n_per_m"] == pytest.approx(4 * 1800 / 50)


def test_point_stiffness_scales_with_tension():
    lo = cm.cable_point_stiffness(tension_h_n=900.0, gravity=False)["stiffness_n_per_m"]
    hi = cm.cable_point_stiffness(tension_h_n=3600.0, gravity=False)["stiffness_n_per_m"]
    assert hi / lo == pytest.approx(4.0, rel=1e-3)


def test_energy_drift_below_gate_s1_energy_check():
    out = cm.cable_energy_check()
    assert out["dt_s"] < out["axial_cfl_s"]  # explicit scheme inside its stability limit
    assert 0 <= out["drift_pct"] <= 0.01


def test_cable_bad_input():
    with pytest.raises(ParameterError, match="n_segments"):
        cm.cable_equilibrium(n_segments=7)
    with pytest.raises(ParameterError, match="tension_h_n"):
        cm.cable_equilibrium(-5.0)
    with pytest.raises(ParameterError, match="ea_n"):
        cm.cable_equilibrium(ea_n=float("nan"))


@pytest.mark.parametrize("tension_h_n", [282.0, 350.0, 470.0])
def test_cable_equilibrium_at_low_tension_of_fig_f1(tension_h_n):
    """Fig. f1's range starts at 282 N on the 50 m design rope; the solver used to meet a
    singular stiffness below about 470 N (slack middle segments of the first guess)."""
    eq = cm.cable_equilibrium(tension_h_n)
    assert eq.tension_h_n == pytest.approx(tension_h_n, rel=1e-8)
    check = cm.cable_sag_check(tension_h_n=tension_h_n)
    assert abs(check["error_pct"]) < 0.05  # lumped chain vs exact catenary


# --- finite-difference wave --------------------------------------------------------------------


def test_wave_check_paper_value():
    check = cm.wave_check()
    assert check.analytic_m_s == pytest.approx(197.8, abs=0.05)  # spec §23 at 1800 N
    assert check.error_pct <= 0.05  # claim s2_wave_check (≤ 0.05 %)


def test_wave_check_exact_at_unit_courant():
    """The leapfrog scheme is exact on the characteristic grid (Courant number 1)."""
    assert cm.wave_check(courant=1.0).error_pct < 1e-9


def test_wave_check_second_order():
    coarse = cm.wave_check(dx_m=0.1, pulse_width_m=1.0).error_pct
    fine = cm.wave_check(dx_m=0.05, pulse_width_m=1.0).error_pct
    assert 3.5 < coarse / fine < 4.5


def test_wave_check_bad_input():
    with pytest.raises(ParameterError, match="courant"):
        cm.wave_check(courant=1.2)
    with pytest.raises(ParameterError, match="pulse_width_m"):
        cm.wave_check(pulse_width_m=0.1)
    with pytest.raises(ParameterError, match="tension_n"):
        cm.wave_check(tension_n=0.0)


# --- one rope for both studies ---------------------------------------------------------------


def test_cable_is_the_design_rope():
    rope = cable(DESIGN_CABLE)
    assert cm.CABLE_EA_N == rope.axial_stiffness_n
    assert cm.CABLE_MASS_KG_PER_M == rope.mass_kg_per_m


@settings(max_examples=30)
@given(st.floats(10.0, 1e5), st.floats(1e3, 1e9), st.floats(1e-3, 10.0))
def test_wave_speeds(tension_n, ea_n, mu):
    assert cm.transverse_wave_speed_m_s(tension_n, mu) == pytest.approx(np.sqrt(tension_n / mu))
    assert cm.axial_wave_speed_m_s(ea_n, mu) == pytest.approx(np.sqrt(ea_n / mu))


def test_wave_speeds_bad_input():
    with pytest.raises(ParameterError, match="tension_n"):
        cm.transverse_wave_speed_m_s(-1.0, 0.046)
    with pytest.raises(ParameterError, match="mass_kg_per_m"):
        cm.axial_wave_speed_m_s(5e6, 0.0)


def test_frequency_is_transverse_speed_over_twice_span():
    """The string frequency of the chain check and the wave speed of the wave check are the
    same physics: f1 = c / 2L."""
    f = cm.cable_frequency_check()["f_string_hz"]
    c = cm.transverse_wave_speed_m_s(cm.CABLE_TENSION_N, cm.CABLE_MASS_KG_PER_M)
    assert f == pytest.approx(c / (2 * cm.CABLE_SPAN_M), rel=1e-12)
    assert cm.wave_check().analytic_m_s == pytest.approx(c, rel=1e-15)


# --- boundary validation (issue 13: the silent NaNs of the fuzz) --------------------------


def test_wave_check_probes_at_least_one_cell_apart() -> None:
    """Probes closer than one cell sat on the same node and timed a NaN speed."""
    with pytest.raises(ParameterError, match=r"distance_m: value 0\.001 m .*\[0\.05, inf\]"):
        cm.wave_check(distance_m=1e-3)
    one_cell = cm.wave_check(distance_m=0.05)
    assert np.isfinite(one_cell.measured_m_s)
    assert one_cell.error_pct < 0.1


def test_point_stiffness_load_within_the_model_range() -> None:
    """1e300 N gave a NaN stiffness; a load that stretches the rope by more than 50 % is outside
    the lumped-mass model (the limit cable_equilibrium puts on the tension)."""
    with pytest.raises(ParameterError, match=r"load_n: value 1e\+300 N .*\(0, 1e\+07\] N"):
        cm.cable_point_stiffness(1e300)
    with pytest.raises(ParameterError, match=r"load_n: value 5e\+06 N stretches the rope by 63 %"):
        cm.cable_point_stiffness(5e6)
    big = cm.cable_point_stiffness(3e6)["stiffness_n_per_m"]
    assert np.isfinite(big) and big > cm.cable_point_stiffness(1e3)["stiffness_n_per_m"]


def test_wave_check_messages_name_the_argument_at_fault():
    with pytest.raises(ParameterError, match=r"pulse_width_m: value 1 m is below 4 dx_m"):
        cm.wave_check(dx_m=1e300)
    with pytest.raises(ParameterError, match="shorter distance_m"):
        cm.wave_check(distance_m=1e300)
