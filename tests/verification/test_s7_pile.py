"""Nonlinear p–y model of the Anchor's helical augers (ctlib.verification.s7_pile.model; paper sec:v-s7, spec §21)."""

from __future__ import annotations

import math
import shutil

import numpy as np
import pandas as pd
import pytest
from hypothesis import given
from hypothesis import strategies as st

from ctlib.errors import DataFileError, ParameterError
from ctlib.physics import anchor
from ctlib.physics.motor import REFERENCE_P90_DRAFT_N
from ctlib.verification.s7_pile import model as pile

CACHED = (pile._soils, pile._single_capacities, pile._nonlinear_eff)


# --- pile and soil constants ------------------------------------------------------------------


def test_reference_shaft_stiffness():
    # spec §21: I = 6.697e-7 m^4, EI = 1.339e5 N m^2 for the 73.0 x 5.51 mm tube.
    assert pile.REFERENCE_PILE.second_moment_m4 == pytest.approx(6.697e-7, rel=5e-4)
    assert pile.REFERENCE_PILE.bending_stiffness_n_m2 == pytest.approx(1.339e5, rel=5e-4)


def test_bundled_soils():
    loose, md = pile.soil("loose"), pile.soil("medium_dense")
    assert (loose.friction_angle_deg, md.friction_angle_deg) == (30.0, 35.0)
    assert loose.subgrade_modulus_n_m3 == pytest.approx(5.4e6)
    assert md.unit_weight_eff_n_m3 == pytest.approx(10.5e3)
    assert set(pile.soil_table().index) == set(pile.SOILS)


# --- p–y curves -------------------------------------------------------------------------------


def test_api_coefficients_grow_with_friction_angle():
    c1, c2, c3 = pile.api_sand_coefficients(np.array([25.0, 30.0, 35.0, 40.0]))
    for c in (c1, c2, c3):
        assert np.all(np.diff(c) > 0)
    assert np.all(c3 > c1)


def test_ultimate_resistance_is_the_smaller_of_wedge_and_flow():
    s = pile.soil("loose")
    c1, c2, c3 = pile.api_sand_coefficients(s.friction_angle_deg)
    z = np.linspace(0, 2, 41)
    d = pile.REFERENCE_PILE.diameter_m
    g = s.unit_weight_eff_n_m3
    pu = pile.ultimate_resistance_n_per_m(z, "loose")
    assert pu[0] == 0.0
    assert np.all(pu <= (c1 * z + c2 * d) * g * z + 1e-9)
    assert np.all(pu <= c3 * d * g * z + 1e-9)
    assert np.all(np.diff(pu) > 0)


def test_py_curve_slope_asymptote_and_symmetry():
    z, d = 0.5, pile.REFERENCE_PILE.diameter_m
    s = pile.soil("medium_dense")
    a = max(3 - 0.8 * z / d, 0.9)
    pu = float(pile.ultimate_resistance_n_per_m(z, s))
    dy = 1e-9
    slope = float(pile.py_curve_n_per_m(dy, z, s)) / dy
    assert slope == pytest.approx(s.subgrade_modulus_n_m3 * z, rel=1e-6)
    assert float(pile.py_curve_n_per_m(5.0, z, s)) == pytest.approx(a * pu, rel=1e-9)
    y = np.linspace(0, 0.05, 50)
    p = pile.py_curve_n_per_m(y, z, s)
    assert np.all(np.diff(p) >= 0)  # saturates to float precision at large y
    assert np.all(np.diff(pile.py_curve_n_per_m(y / 100, z, s)) > 0)
    np.testing.assert_allclose(pile.py_curve_n_per_m(-y, z, s), -p)
    # Broadcasting: deflections x depths.
    assert pile.py_curve_n_per_m(y[:, None], np.array([0.25, 0.5, 1.0]), s).shape == (50, 3)


# --- analytic limit: Hetényi --------------------------------------------------------------------


@pytest.mark.parametrize("fixed", [False, True])
def test_linear_limit_matches_hetenyi(fixed):
    """Claim s7_hetenyi: FD on linear springs vs y0 = H/(2 beta^3 EI) within 0.05 %."""
    check = pile.hetenyi_check(fixed_head=fixed)
    assert check["error_pct"] <= 0.05
    ei = pile.REFERENCE_PILE.bending_stiffness_n_m2
    if not fixed:
        beta = check["beta_per_m"]
        assert check["closed_form_m"] == pytest.approx(1000.0 / (2 * beta**3 * ei), rel=1e-12)


def test_hetenyi_error_falls_with_the_mesh():
    coarse = pile.hetenyi_check(n_elements=300)["error_pct"]
    fine = pile.hetenyi_check(n_elements=1200)["error_pct"]
    assert fine < coarse / 10  # second-order scheme: 4x finer -> ~16x smaller error


def test_linear_solution_scales_with_load():
    a = pile.solve_linear_head_load(500.0, 5e6, 6.0).deflection_m
    b = pile.solve_linear_head_load(1500.0, 5e6, 6.0).deflection_m
    np.testing.assert_allclose(b, 3 * a, rtol=1e-9, atol=1e-15)


# --- nonlinear solver -------------------------------------------------------------------------


@given(
    load=st.floats(100.0, 6000.0),
    soil_id=st.sampled_from(pile.SOILS),
    fixed=st.booleans(),
)
def test_equilibrium(load, soil_id, fixed):
    """Soil reaction balances the head shear; moments balance about the head."""
    sol = pile.solve_head_load(load, soil_id, fixed_head=fixed)
    z, p = sol.depth_m, sol.soil_reaction_n_per_m
    total = np.trapezoid(p, z)
    assert total == pytest.approx(load, rel=2e-3)
    moment_about_head = np.trapezoid(p * z, z)
    if fixed:
        # The restraint supplies the head moment that the soil's lever arm needs.
        assert abs(sol.moment_n_m[0]) == pytest.approx(moment_about_head, rel=2e-2)
    else:
        assert abs(moment_about_head) < 2e-3 * load * pile.REFERENCE_PILE.embedment_m
        assert abs(sol.moment_n_m[0]) < 1e-6 * load
    assert sol.head_deflection_m > 0


def test_load_and_displacement_control_agree():
    cap = pile.head_capacity_n("loose")
    sol = pile.solve_head_load(cap, "loose")
    assert sol.head_deflection_m == pytest.approx(pile.DEFLECTION_LIMIT_M, rel=1e-6)


def test_pushover_monotone_and_softening():
    y0 = np.linspace(0.5e-3, 0.06, 30)
    for s in pile.SOILS:
        for fixed in (False, True):
            h = pile.pushover(y0, s, fixed_head=fixed)
            assert np.all(np.diff(h) > 0)
            secant = h / y0
            assert np.all(np.diff(secant) < 0)  # tanh springs only soften


def test_capacity_ordering():
    caps = {(s, f): pile.head_capacity_n(s, fixed_head=f) for s in pile.SOILS for f in (0, 1)}
    for s in pile.SOILS:
        assert caps[(s, 1)] > caps[(s, 0)]  # rotation restraint stiffens the head
    for f in (0, 1):
        assert caps[("medium_dense", f)] > caps[("loose", f)]
    multipliers = np.array([0.3, 0.4, 0.8, 1.0])
    h = pile.head_capacity_n("loose", p_multiplier=multipliers)
    assert np.all(np.diff(h) > 0)


def test_mesh_convergence():
    """spec §21: y0 (here H at 25.4 mm) changes < 0.1 % from N = 100 to 400."""
    h100 = pile.head_capacity_n("medium_dense", fixed_head=True, n_elements=100)
    h400 = pile.head_capacity_n("medium_dense", fixed_head=True, n_elements=400)
    assert abs(h100 / h400 - 1) < 1e-3


def test_excessive_load_raises_convergence_error():
    with pytest.raises(pile.ConvergenceError, match="H = 1e\\+06 N in loose sand"):
        pile.solve_head_load(1e6, "loose")


# --- paper's values (ledger tolerances) ---------------------------------------------------------


def test_single_pile_capacities_against_the_paper():
    # s7_single_loose_free 4.8 kN +-10 %; s7_single_md_fixed 16.8 kN +-10 %.
    assert pile.head_capacity_n("loose") / 1e3 == pytest.approx(4.8, rel=0.10)
    assert pile.head_capacity_n("medium_dense", fixed_head=True) / 1e3 == pytest.approx(
        16.8, rel=0.10
    )


def test_group_efficiency():
    # s7_group_eff 0.50 +-0.05 (mean of the row p-multipliers).
    assert pile.group_efficiency() == pytest.approx(0.50, abs=0.05)
    assert pile.group_efficiency([1.0, 1.0]) == 1.0
    eff = pile.nonlinear_group_efficiency("loose")
    assert pile.group_efficiency() < eff < 1.0  # nonlinear springs lose less than f_m


def test_working_nominal_against_the_paper():
    # s7_working_nominal 1.6-2.3 kN +-10 % (D-20: free-head capacities x 0.5 / 1.5).
    loose = pile.derived_auger_capacity_n("loose")
    md = pile.derived_auger_capacity_n("medium_dense")
    assert loose / 1e3 == pytest.approx(1.6, rel=0.10)
    assert md / 1e3 == pytest.approx(2.3, rel=0.10)
    assert loose == pytest.approx(pile.head_capacity_n("loose") * 0.5 / 1.5, rel=1e-12)
    # spec §21 class C values under the chosen soil constants
    assert loose == pytest.approx(1626, rel=2e-3)
    assert md == pytest.approx(2262, rel=2e-3)


def test_augers_at_p90():
    # s7_augers_p90 ~3 (ceil(1.15 x 3000 / 1626)); s7_margin 9 / 3 = 3x.
    counts = pile.auger_counts(REFERENCE_P90_DRAFT_N)
    n = int(counts["derived"])
    assert n == math.ceil(1.15 * REFERENCE_P90_DRAFT_N / pile.derived_auger_capacity_n())
    assert n == 3
    assert anchor.ANCHOR_AUGERS / n == pytest.approx(3.0)


def test_auger_counts_monotone_and_ordered():
    loads = np.linspace(0, 8000, 161)
    c = pile.auger_counts(loads)
    for v in c.values():
        assert np.all(np.diff(v) >= 0)
        assert v.min() >= 1
    assert np.all(c["khand"] >= c["derived"])
    assert np.all(c["derived"] >= c["magnum"])


def test_public_call_forms():
    # The S4 chapter calls derived_auger_capacity_n positionally; the keyword works too.
    assert pile.derived_auger_capacity_n(soil="medium_dense") == pile.derived_auger_capacity_n(
        "medium_dense"
    )
    # Deflections and p-multipliers broadcast; a batch equals the single solves.
    h = pile.pushover(np.array([[0.01], [0.02]]), "loose", p_multiplier=np.array([0.5, 1.0]))
    assert h.shape == (2, 2)
    assert h[1, 1] == pytest.approx(float(pile.pushover(0.02, "loose")), rel=1e-9)
    assert isinstance(pile.head_capacity_n("loose"), float)


def test_capacity_table():
    t = pile.capacity_table()
    assert list(t.index) == [(s, h) for s in pile.SOILS for h in ("free", "fixed")]
    np.testing.assert_allclose(t["working_n"], t["single_n"] * 0.5 / 1.5)
    assert t["nonlinear_efficiency"].between(0.55, 0.70).all()


# --- bad input --------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("call", "match"),
    [
        (lambda: pile.soil("clay"), r"soil_id: unknown soil 'clay'"),
        (lambda: pile.derived_auger_capacity_n("dense"), r"soil: unknown soil 'dense'"),
        (lambda: pile.solve_head_load(-5.0, "loose"), r"head_load_n: value -5 N .*\[0, 1e\+07\]"),
        (lambda: pile.pushover(0.0, "loose"), r"head_deflection_m: value 0 .*\(0, 1\]"),
        (lambda: pile.head_capacity_n("loose", p_multiplier=1.2), r"p_multiplier: value 1.2"),
        (lambda: pile.head_capacity_n("loose", n_elements=5), r"n_elements: value 5 .*10, 5000"),
        (lambda: pile.head_capacity_n("loose", n_elements=100.0), r"n_elements: expected an int"),
        (lambda: pile.api_sand_coefficients(60.0), r"friction_angle_deg: value 60"),
        (lambda: pile.py_curve_n_per_m(0.01, -1.0, "loose"), r"depth_m: value -1 m"),
        (lambda: pile.Pile(wall_m=0.05), r"wall_m: value 0.05 m .*\(0, 0.0365\]"),
        (lambda: pile.group_efficiency([0.8, 0.0]), r"row_multipliers: value 0"),
        (lambda: pile.working_capacity_n(4000, 0.5, 0.9), r"safety_factor: value 0.9"),
        (lambda: pile.auger_counts(-1.0), r"load_n: value -1"),
        (lambda: pile.hetenyi_head_deflection_m(1.0, 0.0, 1.0), r"modulus_n_m2: value 0"),
        (lambda: pile.py_curve_n_per_m(np.nan, 0.5, "loose"), r"deflection_m"),
    ],
)
def test_bad_input(call, match):
    with pytest.raises(ParameterError, match=match):
        call()


@pytest.fixture
def data_copy(tmp_path, monkeypatch):
    """A writable copy of data/ that ctlib reads instead of the bundled folder."""
    from ctlib.data import data_dir

    target = tmp_path / "data"
    shutil.copytree(data_dir(), target)
    monkeypatch.setenv("CTLIB_DATA", str(target))
    for f in CACHED:
        f.cache_clear()
    yield target
    monkeypatch.delenv("CTLIB_DATA")
    for f in CACHED:
        f.cache_clear()


def test_bad_soil_file_rejected(data_copy):
    path = data_copy / "pile_soils.csv"
    frame = pd.read_csv(path)
    frame.loc[0, "friction_angle_deg"] = 60
    frame.to_csv(path, index=False)
    with pytest.raises(DataFileError, match=r"loose: friction_angle_deg = 60.*\[20, 45\]"):
        pile.soil("loose")


def test_missing_soil_rejected(data_copy):
    path = data_copy / "pile_soils.csv"
    pd.read_csv(path).iloc[:1].to_csv(path, index=False)
    with pytest.raises(DataFileError, match=r"missing soil\(s\) \['medium_dense'\]"):
        pile.derived_auger_capacity_n("medium_dense")


# --- the study face (Config / run / Result) ---------------------------------------------------

# --- bad input found by the boundary fuzz (issue 13) ------------------------------------------


@pytest.mark.parametrize(
    ("call", "match"),
    [
        (lambda: pile.hetenyi_check(head_load_n=0.0), r"head_load_n: value 0 N .*\(0, 1e\+07\]"),
        (lambda: pile.hetenyi_check(modulus_n_m2=0.0), r"modulus_n_m2: value 0 N/m\^2"),
        (lambda: pile.hetenyi_check(modulus_n_m2="abc"), r"modulus_n_m2: expected a number"),
        (lambda: pile.hetenyi_check(modulus_n_m2=None), r"modulus_n_m2: expected a number"),
        (lambda: pile.hetenyi_check(n_elements=1200.0), r"n_elements: expected an integer"),
        (lambda: pile.soil(np.ones(3)), r"soil_id: unknown soil ndarray; known are"),
        (lambda: pile.soil(None), r"soil_id: unknown soil NoneType"),
        (lambda: pile.py_curve_n_per_m(0.01, 0.5, "loose", np.ones(2)), r"diameter_m: expected a"),
        (lambda: pile.py_curve_n_per_m(0.01, 0.5, "loose", 0.0), r"diameter_m: value 0 m"),
        (lambda: pile.pushover(np.array([]), "loose"), r"head_deflection_m: got an empty array"),
        (
            lambda: pile.pushover(0.01, "loose", p_multiplier=np.array([])),
            r"p_multiplier: got an empty array",
        ),
        (
            lambda: pile.pushover(np.full(2, 0.01), "loose", p_multiplier=np.full(3, 0.5)),
            r"incompatible shapes .*head_deflection_m \(2,\), p_multiplier \(3,\)",
        ),
        (
            lambda: pile.head_capacity_n("loose", deflection_limit_m=np.ones((2, 3))),
            r"deflection_limit_m: expected a single number",
        ),
        (
            lambda: pile.head_capacity_n("loose", deflection_limit_m=2.0),
            r"deflection_limit_m: value 2 m is outside the allowed range \(0, 1\]",
        ),
        (
            lambda: pile.solve_head_load(1800.0, "loose", p_multiplier=np.array([])),
            r"p_multiplier: expected a single number",
        ),
        (
            lambda: pile.solve_head_load(1800.0, "loose", p_multiplier=np.ones((2, 3))),
            r"p_multiplier: expected a single number",
        ),
        (
            lambda: pile.nonlinear_group_efficiency("loose", row_multipliers=np.array([])),
            r"row_multipliers: expected a non-empty 1-D sequence, got shape \(0,\)",
        ),
    ],
)
def test_fuzz_gaps_refused_by_name(call, match):
    with pytest.raises(ParameterError, match=match):
        call()


def test_no_equilibrium_names_the_arguments():
    # a foundation of 1e-3 N/m^2 cannot hold 1.8 kN: the linear solve runs away
    with pytest.raises(pile.ConvergenceError, match=r"modulus_n_m2 = 0.001 N/m\^2"):
        pile.solve_linear_head_load(1800.0, 1e-3, 50.0)
    with pytest.raises(pile.ConvergenceError, match=r"bending_stiffness_n_m2 = 0.001 N m\^2"):
        pile.solve_linear_head_load(1800.0, 5e6, 50.0, bending_stiffness_n_m2=1e-3)
    # a p-multiplier of 1e-3 leaves almost no soil: no equilibrium at 1.8 kN
    with pytest.raises(pile.ConvergenceError, match=r"H = 1800 N .*p_multiplier = 0.001"):
        pile.solve_head_load(1800.0, "loose", p_multiplier=1e-3)


def test_scalar_arrays_still_pass():
    h = pile.head_capacity_n("loose", deflection_limit_m=np.array([pile.DEFLECTION_LIMIT_M]))
    assert h == pile.head_capacity_n("loose")
    sol = pile.solve_head_load(1000.0, "loose", p_multiplier=np.array(1.0))
    assert sol.head_load_n == 1000.0
    assert pile.hetenyi_check(head_load_n=np.float64(1000.0)) == pile.hetenyi_check()


from ctlib.audit import pile as audit_pile  # noqa: E402
from ctlib.verification import s7_pile  # noqa: E402


@pytest.fixture(scope="module")
def study() -> s7_pile.Result:
    return s7_pile.run()


def test_config_defaults_are_the_spec():
    c = s7_pile.Config()
    assert c.pile == pile.REFERENCE_PILE
    assert (c.deflection_limit_m, c.n_elements, c.row_multipliers) == (0.0254, 100, (0.8, 0.4, 0.3))
    assert (c.working_safety_factor, c.auger_safety_factor) == (1.5, 1.15)
    with pytest.raises(AttributeError):
        c.n_elements = 10  # type: ignore[misc]


def test_summary_equals_direct_calls(study):
    s = study.summary()
    assert s["h_loose_free_kn"] == pile.head_capacity_n("loose") / 1e3
    assert s["h_md_fixed_kn"] == pile.head_capacity_n("medium_dense", fixed_head=True) / 1e3
    assert s["derived_loose_kn"] == pytest.approx(pile.derived_auger_capacity_n("loose") / 1e3)
    assert s["derived_md_kn"] == pytest.approx(pile.derived_auger_capacity_n("medium_dense") / 1e3)
    assert s["eta_g_frac"] == pile.group_efficiency() == pytest.approx(0.5)
    assert s["het_free_err_pct"] == pile.hetenyi_check()["error_pct"]
    assert (
        s["n_augers_p90_derived"] == int(pile.auger_counts(REFERENCE_P90_DRAFT_N)["derived"]) == 3
    )
    assert s["margin_ratio"] == 3.0
    table = pile.capacity_table()
    assert s["eta_nl_min_frac"] == pytest.approx(table["nonlinear_efficiency"].min())
    assert s["ei_kn_m2"] == pytest.approx(pile.REFERENCE_PILE.bending_stiffness_n_m2 / 1e3)
    assert s["n_group_rows"] * s["n_group_cols"] == anchor.ANCHOR_AUGERS
    tokens = {"mm", "m", "m2", "deg", "m3", "kn", "n", "ratio", "frac", "pct", "mpa"}
    assert all(k.startswith("n_") or tokens & set(k.split("_")) for k in s)


def test_frames(study):
    frame = study.frame()
    assert frame.shape == (4, 5)
    assert frame.index.names == ["soil", "head"]
    assert frame["H at 25.4 mm [kN]"].iloc[0] == pytest.approx(study.summary()["h_loose_free_kn"])
    het = study.hetenyi_frame()
    assert het.index.name == "1 kN on linear springs"
    assert (het["error [%]"] < 0.05).all()
    assert list(s7_pile.soil_frame().index) == ["loose sand", "medium-dense sand"]


def test_override_moves_dependent_keys(study):
    deeper = s7_pile.run(s7_pile.Config(embedment_m=2.5)).summary()
    base = study.summary()
    assert deeper["embedment_m"] == 2.5
    assert deeper["h_mm"] == pytest.approx(25.0)
    assert deeper["h_loose_free_kn"] != base["h_loose_free_kn"]
    assert deeper["het_free_err_pct"] == base["het_free_err_pct"]  # the linear check keeps its pile
    safer = s7_pile.run(s7_pile.Config(working_safety_factor=3.0)).summary()
    assert safer["derived_loose_kn"] == pytest.approx(base["derived_loose_kn"] / 2)
    assert safer["h_loose_free_kn"] == base["h_loose_free_kn"]


def test_audit_consumes_the_summary(study):
    s = study.summary()
    checks = {c.claim_id: c for c in audit_pile.claim_checks(s)}
    assert checks["s7_single_loose_free"].ours == s["h_loose_free_kn"]
    numbers = audit_pile.paper_numbers(s)
    assert numbers["paper_loose_free_kn"] == 4.8
    assert numbers["dev_loose_pct"] == pytest.approx(100 * (s["h_loose_free_kn"] / 4.8 - 1))
    compare = audit_pile.comparison_frame(s)
    assert compare["paper"].tolist() == ["4.8", "16.8", "0.50", "1.6–2.3", "≤ 0.03", "≈ 3", "≈ 3×"]


@pytest.mark.parametrize(
    ("call", "match"),
    [
        (lambda: s7_pile.Config(embedment_m=0.0), "embedment_m"),
        (lambda: s7_pile.Config(wall_m=0.5), "wall_m"),
        (lambda: s7_pile.Config(deflection_limit_m=-0.01), "deflection_limit_m"),
        (lambda: s7_pile.Config(n_elements=5), "n_elements"),
        (lambda: s7_pile.Config(mesh_check_elements=400.0), "mesh_check_elements"),
        (lambda: s7_pile.Config(row_multipliers=()), "row_multipliers"),
        (lambda: s7_pile.Config(row_multipliers=(0.8, 1.2)), "row_multipliers"),
        (lambda: s7_pile.Config(working_safety_factor=0.5), "working_safety_factor"),
        (lambda: s7_pile.Config(hetenyi_modulus_n_m2=0.0), "hetenyi_modulus_n_m2"),
        (lambda: s7_pile.run(seed=1.5), "seed"),
        (lambda: s7_pile.run(config={"embedment_m": 2.5}), "config"),
    ],
)
def test_study_bad_input(call, match):
    with pytest.raises(ParameterError, match=match):
        call()
