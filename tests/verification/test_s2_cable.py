"""Tests of ctlib.verification.s2_cable.model (S2: snap-back, fatigue, replacement, aeroelastic checks)."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from ctlib import economics
from ctlib.errors import ParameterError
from ctlib.physics.cables import DESIGN_CABLE, GRAVITY_M_S2, cable, cable_ids
from ctlib.verification.s2_cable import model as cs

STEEL = "steel_6x19_iwrc_8mm"
SPECTRA = "uhmwpe_spectra_8mm"


# --- snap-back ---------------------------------------------------------------------------------


@given(
    t=st.floats(0.0, 1e5),
    ea=st.floats(1e5, 1e8),
    m=st.floats(0.01, 1.0),
    span=st.floats(1.0, 500.0),
)
def test_snap_back_energy_balance(t, ea, m, span):
    """All strain energy of the span becomes kinetic energy of the recoiling rope."""
    v = cs.snap_back_velocity_m_s(t, ea, m)
    assert cs.recoil_kinetic_energy_j(v, m, span) == pytest.approx(
        cs.stored_energy_j(t, ea, span), rel=1e-12, abs=1e-12
    )


def test_snap_back_velocity_is_wave_speed_times_strain():
    rope = cable(DESIGN_CABLE)
    ea, m = rope.axial_stiffness_n, rope.mass_kg_per_m
    t = np.array([500.0, 3000.0, 12000.0])
    v = cs.snap_back_velocity_m_s(t, ea, m)
    assert v == pytest.approx(np.sqrt(ea / m) * t / ea, rel=1e-12)
    assert cs.snap_back_velocity_m_s(0.0, ea, m) == 0.0


def test_snap_back_paper_values():
    table = cs.snap_back_table()
    # claims s2_snap_dyneema (≈25 m/s, ±15 %) and s2_snap_steel (≈5.5 m/s, ±15 %)
    assert table.loc[DESIGN_CABLE, "velocity_m_s"] == pytest.approx(25, rel=0.15)
    assert table.loc[STEEL, "velocity_m_s"] == pytest.approx(5.5, rel=0.15)
    # spec models §23: 24.99 / 5.47 / 24.56 m/s, 718 / 191 / 679 J over 50 m
    assert table["velocity_m_s"].to_numpy() == pytest.approx([5.47, 24.99, 24.56], abs=0.006)
    assert table["energy_j"].to_numpy() == pytest.approx([191, 718, 679], abs=0.6)
    # full-span exclusion for the synthetics, ballistic 3.1 m for steel
    assert table.loc[DESIGN_CABLE, "radius_m"] == 50.0
    assert table.loc[SPECTRA, "radius_m"] == 50.0
    assert table.loc[STEEL, "radius_m"] == pytest.approx(3.05, abs=0.01)
    # the lighter synthetic recoils faster than steel at its working load
    assert table.loc[DESIGN_CABLE, "velocity_m_s"] > 4 * table.loc[STEEL, "velocity_m_s"]


def test_snap_back_curves_monotone_and_capped():
    t = np.linspace(500, 15000, 30)
    curves = cs.snap_back_curves(t)
    assert len(curves) == 3 * t.size
    assert set(curves["cable_id"]) == set(cable_ids())
    for _, g in curves.groupby("cable_id"):
        assert np.all(np.diff(g["velocity_m_s"]) > 0)
        assert np.all(np.diff(g["radius_m"]) >= 0)
        assert np.all(np.diff(g["energy_j"]) > 0)
        assert g["radius_m"].max() <= 50.0
    assert cs.snap_back_curves(t, span_m=10.0)["radius_m"].max() == 10.0


def test_exclusion_radius_limits():
    assert cs.exclusion_radius_m(0.0, 50.0) == 0.0
    assert cs.exclusion_radius_m(10.0, 50.0) == pytest.approx(100 / GRAVITY_M_S2)
    assert cs.exclusion_radius_m(1e3, 50.0) == 50.0


def test_tension_for_energy_inverts_stored_energy():
    ea = cable(STEEL).axial_stiffness_n
    t = cs.tension_for_energy_n(cs.INJURY_THRESHOLD_J, ea, 50.0)
    assert cs.stored_energy_j(t, ea, 50.0) == pytest.approx(cs.INJURY_THRESHOLD_J, rel=1e-12)


@pytest.mark.parametrize(
    ("call", "field"),
    [
        (lambda: cs.snap_back_velocity_m_s(-1.0, 5e6, 0.05), "tension_n"),
        (lambda: cs.snap_back_velocity_m_s(1.0, 0.0, 0.05), "axial_stiffness_n"),
        (lambda: cs.snap_back_velocity_m_s(1.0, 5e6, np.nan), "mass_kg_per_m"),
        (lambda: cs.stored_energy_j(1.0, 5e6, -50.0), "span_m"),
        (lambda: cs.exclusion_radius_m(-1.0, 50.0), "velocity_m_s"),
        (lambda: cs.snap_back_curves(np.ones((2, 2))), "tension_n"),
    ],
)
def test_snap_back_bad_input(call, field):
    with pytest.raises(ParameterError, match=field):
        call()


# --- fatigue and replacement -------------------------------------------------------------------


def test_fatigue_reference_point_and_exponents():
    mbl = cable(DESIGN_CABLE).mbl_n
    assert cs.bending_cycles_to_failure(25.0, 0.05 * mbl, mbl) == pytest.approx(1e9)
    # doubling D/d multiplies life by 2^2.5; doubling the load divides it by 2^3
    assert cs.bending_cycles_to_failure(50.0, 0.05 * mbl, mbl) == pytest.approx(1e9 * 2**2.5)
    assert cs.bending_cycles_to_failure(25.0, 0.1 * mbl, mbl) == pytest.approx(1e9 / 8)


@given(r1=st.floats(2, 100), r2=st.floats(2, 100), s=st.floats(100, 5e4))
def test_fatigue_monotone(r1, r2, s):
    lo, hi = sorted((r1, r2))
    mbl = 6e4
    assert cs.bending_cycles_to_failure(lo, s, mbl) <= cs.bending_cycles_to_failure(hi, s, mbl)
    assert cs.bending_cycles_to_failure(lo, s, mbl) >= cs.bending_cycles_to_failure(lo, 2 * s, mbl)


def test_fatigue_life_paper_value():
    bends = cs.bends_per_year()
    assert bends == pytest.approx(3 * 26300, rel=0.002)  # spec §23: 3 x 26 300
    life = cs.fatigue_life_yr(25.0, cs.FATIGUE_LOAD_N, cable(DESIGN_CABLE).mbl_n, bends)
    assert life == pytest.approx(1.3e4, rel=0.05)  # spec §23
    assert abs(np.log10(life) - 4.0) <= 0.5  # claim s2_fatigue_life, order of magnitude


def test_sheave_ratio_for_life_inverts_life():
    mbl, bends = cable(DESIGN_CABLE).mbl_n, 8e4
    ratio = cs.sheave_ratio_for_life(np.array([8.0, 100.0]), 3000.0, mbl, bends)
    life = cs.fatigue_life_yr(ratio, 3000.0, mbl, bends)
    assert life == pytest.approx([8.0, 100.0], rel=1e-12)
    assert ratio[0] < 5  # fatigue would only govern on an impractically small sheave


def test_fatigue_bad_input():
    with pytest.raises(ParameterError, match="sheave_ratio"):
        cs.bending_cycles_to_failure(0.0, 3000.0, 6e4)
    with pytest.raises(ParameterError, match="bends_per_yr"):
        cs.fatigue_life_yr(25.0, 3000.0, 6e4, -1.0)


def test_replacement_uses_the_economics_line():
    table = cs.replacement_table()
    lines = economics.cable_replacement_lines()
    assert dict(zip(table["line"], table["eur_per_yr"], strict=True)) == lines
    assert table.loc[DESIGN_CABLE, "eur_per_yr"] == 180.0  # claim s2_cost
    assert table.loc[STEEL, "eur_per_yr"] == 60.0
    assert (table["governing"] == "UV/abrasion").all()
    assert (table["interval_yr"] == 8.0).all()  # claim s2_replacement
    # spec §23: 60 m x 1.9 kg/kg every 8 yr -> 3.6 (steel) and 0.7 (Dyneema) kg CO2e/yr
    assert table.loc[STEEL, "kg_co2e_per_yr"] == pytest.approx(3.63, abs=0.01)
    assert table.loc[DESIGN_CABLE, "kg_co2e_per_yr"] == pytest.approx(0.66, abs=0.01)


def test_replacement_governed_by_fatigue_when_sheave_is_tiny():
    table = cs.replacement_table(sheave_ratio=2.0, load_n=12000.0)
    assert (table["governing"] == "bending fatigue").all()
    assert (table["interval_yr"] < table["uv_interval_yr"]).all()


def test_npv_with_cable_line_matches_spec():
    # spec models §11: Dyneema S 555.2 -> NPV 2034.5, payback 1.748; steel 3061.6, 1.423
    dy = cs.npv_with_cable_line("dyneema")
    steel = cs.npv_with_cable_line("steel")
    assert dy["npv_eur"] == pytest.approx(2034.5, abs=0.05)
    assert dy["payback_yr"] == pytest.approx(1.748, abs=5e-4)
    assert steel["npv_eur"] == pytest.approx(3061.6, abs=0.05)
    assert steel["payback_yr"] == pytest.approx(1.423, abs=5e-4)
    with pytest.raises(ParameterError, match="key"):
        cs.npv_with_cable_line("hemp")


def test_line_key_rejects_unknown_rope():
    assert cs.line_key(DESIGN_CABLE) == "dyneema"
    with pytest.raises(ParameterError, match="cable_id"):
        cs.line_key("nylon")


# --- aeroelastic -------------------------------------------------------------------------------


def test_iced_section():
    assert cs.iced_diameter_m(0.008) == pytest.approx(0.028)
    assert cs.iced_mass_kg_per_m() == pytest.approx(0.555, abs=0.001)  # D-41
    assert cs.iced_mass_kg_per_m(ice_thickness_m=0.0) == cable(DESIGN_CABLE).mass_kg_per_m


def test_galloping_band_paper_value():
    lo, hi = cs.galloping_band()
    # spec §23: 0.52-0.86 m/s over 1.5-4 kN; claim s2_galloping (0.4-0.9, ±20 %)
    assert lo == pytest.approx(0.52, abs=0.015)
    assert hi == pytest.approx(0.86, abs=0.01)
    assert hi == pytest.approx(0.9, rel=0.2)
    # below every site-month mean wind
    assert hi < cs.site_month_winds()["wind_m_s"].min()


def test_galloping_scaling():
    t = np.array([1000.0, 4000.0])
    u = cs.galloping_onset_m_s(t)
    assert u[1] / u[0] == pytest.approx(2.0)  # U_c ∝ omega_1 ∝ sqrt(T)
    assert cs.galloping_onset_m_s(2000.0, damping_ratio=0.005) == pytest.approx(
        2 * cs.galloping_onset_m_s(2000.0)
    )


def test_galloping_bad_input():
    with pytest.raises(ParameterError, match="den_hartog_coeff"):
        cs.galloping_onset_m_s(2000.0, den_hartog_coeff=0.5)
    with pytest.raises(ParameterError, match="tension_n"):
        cs.galloping_onset_m_s(-1.0)
    with pytest.raises(ParameterError, match="cable_id"):
        cs.galloping_onset_m_s(2000.0, "hemp")


def test_viv_modes_dense_spectrum():
    winds = np.array([2.0, 6.0])
    assert cs.shedding_frequency_hz(winds, 0.008) == pytest.approx([50.0, 150.0])
    modes = cs.viv_modes(winds)
    assert modes == pytest.approx([25.3, 75.8], abs=0.1)  # spec §23: mode 25-76 of 1.978 Hz
    with pytest.raises(ParameterError, match="wind_m_s"):
        cs.shedding_frequency_hz(-1.0, 0.008)


def test_site_month_winds():
    winds = cs.site_month_winds()
    assert len(winds) == 72
    assert winds.groupby("site_id").size().eq(12).all()
    assert winds["wind_m_s"].between(0, 40).all()


# --- the study (Config, run, Result) -----------------------------------------------------------

from ctlib import params  # noqa: E402
from ctlib.verification import cable_model, s2_cable  # noqa: E402


@pytest.fixture(scope="module")
def study():
    return s2_cable.run()


def test_study_summary_equals_direct_calls(study):
    s = study.summary()
    snap = cs.snap_back_table()
    assert s["v_dy_m_s"] == snap.loc[DESIGN_CABLE, "velocity_m_s"]
    assert s["e_st_j"] == snap.loc[STEEL, "energy_j"]
    wave = cable_model.wave_check(1800.0)
    assert s["wave_err_pct"] == wave.error_pct and s["n_wave_cells"] == wave.n_cells
    assert (s["gal_lo_m_s"], s["gal_hi_m_s"]) == cs.galloping_band()
    assert s["npv_dy_eur"] == cs.npv_with_cable_line("dyneema")["npv_eur"]
    assert s["npv_ref_eur"] == pytest.approx(
        float(economics.npv_replacement_eur(params.reference()))
    )
    assert s["bends_per_yr"] == pytest.approx(float(cs.bends_per_year()))
    assert s["n_site_months"] == 72
    assert study.frame().equals(snap)
    assert study.galloping_tension_n(s["gal_lo_m_s"]) == pytest.approx(1500.0)


def test_study_override_moves_dependent_keys(study):
    s = s2_cable.run(params=params.reference(span_m=100.0, draft_n=3600.0)).summary()
    ref = study.summary()
    assert s["e_dy_j"] == pytest.approx(2 * ref["e_dy_j"])  # T² L / 2EA at the same T
    assert s["wave_c_m_s"] == pytest.approx(np.sqrt(2) * ref["wave_c_m_s"])
    assert s["f1_hz"] == pytest.approx(ref["f1_hz"] * np.sqrt(2) / 2)
    assert s["v_dy_m_s"] == ref["v_dy_m_s"]  # at the rated working load, not the draft


def test_study_figure_grids(study):
    curves = study.snap_back_curves()
    assert len(curves) == 3 * 120
    assert study.fatigue_life_grid_yr().shape == (3, 121)


@pytest.mark.parametrize(
    ("kwargs", "field"),
    [
        ({"comparator_cable_id": "hemp"}, "comparator_cable_id"),
        ({"wave_courant": 1.5}, "wave_courant"),
        ({"wave_dx_m": float("nan")}, "wave_dx_m"),
        ({"sweep_tension_n": (500.0, 100.0, 10)}, "sweep_tension_n"),
        ({"sweep_sheave_ratio": (10.0, 40.0, 1)}, "sweep_sheave_ratio"),
    ],
)
def test_study_config_bad_input(kwargs, field):
    with pytest.raises(ParameterError, match=field):
        s2_cable.Config(**kwargs)


def test_study_run_bad_input():
    with pytest.raises(ParameterError, match="config"):
        s2_cable.run(config=1)  # type: ignore[arg-type]


def test_study_seed_validated():
    with pytest.raises(ParameterError, match="seed"):
        s2_cable.run(seed=1.5)  # type: ignore[arg-type]


# --- boundary validation (issue 13: the fuzz gaps of these functions) ---------------------


@pytest.mark.parametrize("bad", ["abc", np.array([]), np.ones((2, 3, 4)), -50.0, float("nan")])
@pytest.mark.parametrize(
    "call",
    [
        lambda s: cs.galloping_onset_m_s(1800.0, span_m=s),
        lambda s: cs.snap_back_curves([1000.0, 2000.0], span_m=s),
        lambda s: cs.snap_back_table(span_m=s),
        lambda s: cs.viv_modes(5.0, span_m=s),
    ],
)
def test_span_must_be_one_positive_number(call, bad) -> None:
    with pytest.raises(ParameterError, match="span_m"):
        call(bad)


def test_span_as_one_element_array_gives_the_scalar_result() -> None:
    assert cs.viv_modes(5.0, span_m=np.array([40.0])) == cs.viv_modes(5.0, span_m=40.0)


def test_snap_back_curves_refuses_a_text_tension() -> None:
    with pytest.raises(ParameterError, match="tension_n: expected a number"):
        cs.snap_back_curves("abc")


@pytest.mark.parametrize("arg", ["sheave_ratio", "load_n"])
@pytest.mark.parametrize("bad", [np.array([]), np.ones((2, 3, 4)), 0.0])
def test_replacement_table_takes_one_positive_number(arg, bad) -> None:
    with pytest.raises(ParameterError, match=arg):
        cs.replacement_table(**{arg: bad})


def test_galloping_ice_thickness_physical_range() -> None:
    with pytest.raises(ParameterError, match=r"ice_thickness_m: value 1e\+300 m .*\(0, 0\.1\] m"):
        cs.galloping_onset_m_s(1800.0, ice_thickness_m=1e300)
