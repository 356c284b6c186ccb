"""Tests of ctlib.uncertainty: problems, seeded Monte Carlo, binning and Sobol indices."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ctlib import params, screening, uncertainty
from ctlib.audit import uncertainty as audit_uq
from ctlib.errors import DataFileError, ParameterError

PAPER_TOP_FIVE = set(audit_uq.PAPER_TOP_FIVE)


@pytest.fixture(scope="module")
def mc():
    return uncertainty.monte_carlo()


@pytest.fixture(scope="module")
def sobol_a():
    return uncertainty.sobol_analysis("A")


@pytest.fixture(scope="module")
def sobol_b():
    return uncertainty.sobol_analysis("B", targets=("throughput", "energy"))


# --- the problems ---------------------------------------------------------------------------


def test_problem_a_is_the_papers_twenty_parameters():
    """uq_n_params and the ranges of sec:uq-problem (uq_range_*, uq_setup_range)."""
    pr = uncertainty.problem("A")
    assert pr.num_vars == 20
    assert pr.names[:4] == ["span_m", "strip_width_m", "transport_load_n", "draft_n"]
    bounds = dict(zip(pr.names, zip(pr.lower, pr.upper, strict=True), strict=True))
    assert bounds["eta_effective"] == (0.35, 0.65)
    assert bounds["draft_n"] == (1500, 4500)
    assert bounds["shape_efficiency"] == (0.55, 1.0)
    assert bounds["pv_area_m2"] == (10, 30)
    assert bounds["battery_wh"] == (5000, 25000)
    assert bounds["setup_time_s"] == (30, 180)
    assert pr.components == []
    assert pr.salib()["bounds"][3] == [1500.0, 4500.0]


def test_problem_b_decomposes_the_drivetrain():
    pr = uncertainty.problem("B")
    assert pr.num_vars == 20
    assert "eta_effective" not in pr.names
    assert len(pr.components) == 6
    # The five parameters fixed in B stay at the reference.
    for fixed in ("wind_hours_h", "op_time_ratio", "op_window_h", "op_days_per_year"):
        assert fixed not in pr.names
    comp = pr.table.set_index("name").loc[pr.components]
    # Product of the component bounds spans the lumped lower bound to the premium chain.
    assert np.prod(comp["lower"]) == pytest.approx(0.3546, abs=1e-3)
    assert np.prod(comp["upper"]) == pytest.approx(0.7425, abs=1e-4)


def test_problem_b_maps_components_to_eta_effective():
    """At the baseline presets eta_eff = 0.501421 x 1.036 = 0.5195 and E_dec = 886.9 Wh/dec."""
    pr = uncertainty.problem("B")
    x = np.array([[(lo + hi) / 2 for lo, hi in zip(pr.lower, pr.upper, strict=True)]])
    presets = {
        "eta_motor": 0.85,
        "eta_inverter": 0.92,
        "eta_gearbox": 0.88,
        "eta_drum": 0.88,
        "eta_sheave": 0.90,
        "eta_cable": 0.92,
    }
    ref = params.reference()
    for j, name in enumerate(pr.names):
        x[0, j] = presets[name] if name in presets else getattr(ref, name)
    p = pr.to_params(x)
    assert float(p.eta_effective[0]) == pytest.approx(0.501421 * 1.036, rel=1e-5)
    r = screening.evaluate(p)
    assert float(r.energy_wh_per_decare[0]) == pytest.approx(886.9, abs=0.05)


def test_to_params_broadcasts_and_keeps_unsampled_values():
    pr = uncertainty.problem("A")
    x = pr.sample_uniform(7, seed=1)
    p = pr.to_params(x)
    assert p.shape == (7,)
    assert np.array_equal(p.draft_n, x[:, pr.names.index("draft_n")])
    assert p.lateral_travel_m == 2.0 and p.sales_margin_pct == 33
    base = params.reference(lateral_travel_m=1.5)
    assert pr.to_params(x, base).lateral_travel_m == 1.5


def test_sample_is_seeded_and_in_bounds():
    pr = uncertainty.problem("A")
    a = pr.sample_uniform(50, seed=uncertainty.MC_SEED)
    b = pr.sample_uniform(50, seed=uncertainty.MC_SEED)
    c = pr.sample_uniform(50, seed=uncertainty.MC_SEED + 1)
    assert np.array_equal(a, b)
    assert not np.array_equal(a, c)
    assert (a >= pr.lower).all() and (a <= pr.upper).all()
    g = pr.sample_uniform(50, seed=np.random.default_rng(uncertainty.MC_SEED))
    assert np.array_equal(a, g)
    # Column-by-column draw order of the spec: column 0 is the first 50 draws.
    first = np.random.default_rng(uncertainty.MC_SEED).uniform(30, 100, 50)
    assert np.array_equal(a[:, 0], first)


# --- Monte Carlo -----------------------------------------------------------------------------


def test_mc_percentiles_match_the_spec(mc):
    """Class S (bit-reproducible recipe): P10/P50/P90 = 5.09 / 10.18 / 20.66 dec/day."""
    assert mc.n == 1000  # uq_mc_n
    np.testing.assert_allclose(mc.percentiles("throughput"), [5.09, 10.18, 20.66], atol=0.005)


def test_mc_convergence_uq_mc_convergence():
    """Doubling to n = 2000 shifts P50 < 1 % and P10/P90 < 3 % (must hold)."""
    conv = uncertainty.convergence()
    np.testing.assert_allclose(conv["n_large"], [5.24, 10.19, 20.43], atol=0.005)
    assert abs(conv.loc["P50", "shift_pct"]) < 1.0
    assert abs(conv.loc["P10", "shift_pct"]) < 3.0
    assert abs(conv.loc["P90", "shift_pct"]) < 3.0


def test_mc_envelope_and_reference_star(mc):
    """uq_mc_star and uq_mc_p50_at_ref: the star (11.60) lies below the P50 line (~13.7)."""
    env = mc.envelope()
    assert len(env) == 10 and env["count"].sum() == 1000
    assert env.loc[0, "p50"] == pytest.approx(13.90, abs=0.01)
    assert env.loc[1, "p50"] == pytest.approx(13.46, abs=0.01)
    p50_ref = uncertainty.summary()["p50_at_ref_dec_per_day"]
    assert p50_ref == pytest.approx(13.7, rel=0.05)
    star = float(screening.evaluate(params.reference()).decares_per_day)
    assert star == pytest.approx(11.5, rel=0.03)
    assert env.loc[0, "p10"] < star < p50_ref
    assert (env["p10"] <= env["p50"]).all() and (env["p50"] <= env["p90"]).all()
    # Throughput falls with draft: the heaviest bin's median is below the lightest one's.
    assert env["p50"].iloc[-1] < env["p50"].iloc[0]


def test_mc_time_feasibility_fractions(mc):
    """D-02: 36.3 % of draws imply > 2.5 km/h, 7.0 % exhaust the window with setup."""
    assert mc.speed_exceeded_fraction() == pytest.approx(0.363, abs=1e-9)
    assert mc.window_exhausted_fraction() == pytest.approx(0.070, abs=1e-9)
    assert mc.infeasible_fraction() >= mc.speed_exceeded_fraction()


def test_mc_is_one_vectorised_evaluation(mc):
    """The MC result equals a direct screening call on the stacked parameters."""
    direct = screening.evaluate(mc.problem.to_params(mc.samples))
    assert np.array_equal(direct.decares_per_day, mc.target("throughput"))
    assert mc.result.decares_per_day.shape == (1000,)


def test_mc_min_mode_never_exceeds_energy_mode():
    a = uncertainty.monte_carlo(n=200, seed=3)
    b = uncertainty.monte_carlo(n=200, seed=3, throughput_mode="min")
    assert (b.target("throughput") <= a.target("throughput") + 1e-12).all()


# --- binning ---------------------------------------------------------------------------------


def test_binned_percentiles_right_closed_edges():
    edges = [0.0, 1.0, 2.0]
    x = np.array([0.0, 0.5, 1.0, 1.0, 1.0, 1.5, 1.7, 2.0, 2.0, 2.0])
    y = np.arange(10.0)
    out = uncertainty.binned_percentiles(x, y, edges, min_count=1)
    # 0.0 (lowest edge included), 0.5, 1.0 x 3 (right-closed) fall in the first bin.
    assert out["count"].tolist() == [5, 5]
    assert out.loc[0, "p50"] == pytest.approx(2.0)
    dropped = uncertainty.binned_percentiles(x[:-3], y[:-3], edges, min_count=5)
    assert dropped["lower"].tolist() == [0.0]


@settings(max_examples=40, deadline=None)
@given(
    st.lists(st.floats(1500, 4500), min_size=1, max_size=200),
    st.integers(0, 2**32 - 1),
)
def test_binned_percentiles_properties(xs, seed):
    x = np.array(xs)
    y = np.random.default_rng(seed).normal(size=x.size)
    out = uncertainty.binned_percentiles(x, y, min_count=1)
    assert out["count"].sum() == x.size
    assert (out["p10"] <= out["p50"] + 1e-12).all() and (out["p50"] <= out["p90"] + 1e-12).all()
    assert ((out["center"] > out["lower"]) & (out["center"] < out["upper"])).all()


# --- Sobol -----------------------------------------------------------------------------------


def test_sobol_design_size(sobol_a):
    """uq_sobol_evals: 256 x (2 x 20 + 2) = 10 752 evaluations; uq_sobol_targets: four."""
    assert sobol_a.n_evaluations == 10752
    assert list(sobol_a.indices) == ["throughput", "energy", "payback", "surplus"]
    assert sobol_a.result.decares_per_day.shape == (10752,)


def test_sobol_throughput_ranking_matches_the_paper(sobol_a):
    """uq_sobol_max_ST, uq_sobol_top5_band, uq_sobol_top5_share."""
    ranked = sobol_a.ranked("throughput")
    assert set(ranked.index[:5]) == PAPER_TOP_FIVE
    assert ranked["ST"].iloc[0] == pytest.approx(0.25, abs=0.05)
    assert ranked["ST"].iloc[:5].between(0.13 - 0.05, 0.25 + 0.05).all()
    assert 100 * sobol_a.top_share("throughput") == pytest.approx(80, abs=10)
    # Spec values (class S, SALib 1.6): ST solar hours 0.266, PV area 0.237, draft 0.175.
    assert ranked.loc["solar_hours_h", "ST"] == pytest.approx(0.266, abs=0.002)
    assert ranked.loc["pv_area_m2", "ST"] == pytest.approx(0.237, abs=0.002)
    assert ranked.loc["draft_n", "ST"] == pytest.approx(0.175, abs=0.002)
    assert ranked["S1"].sum() == pytest.approx(0.81, abs=0.01)


def test_sobol_other_targets(sobol_a):
    energy = sobol_a.ranked("energy")
    assert list(energy.index[:4]) == [
        "draft_n",
        "strip_width_m",
        "eta_effective",
        "shape_efficiency",
    ]
    assert sobol_a.ranked("payback").index[0] == "diesel_l_per_decare"
    assert set(sobol_a.ranked("surplus").index[:2]) == {"setup_time_s", "span_m"}


def test_sobol_inert_parameters_have_zero_index(sobol_a):
    """Energy per decare does not depend on harvest, battery or money: ST is exactly 0."""
    energy = sobol_a.indices["energy"]
    for name in ("pv_area_m2", "solar_hours_h", "battery_wh", "capex_eur", "diesel_price_eur_l"):
        assert abs(energy.loc[name, "ST"]) < 1e-12
        assert abs(energy.loc[name, "S1"]) < 1e-12


def test_sobol_confidence_intervals_are_positive(sobol_a):
    frame = sobol_a.frame()
    assert len(frame) == 4 * 20
    live = frame[frame["ST"] > 0.01]
    assert (live["ST_conf"] > 0).all() and (live["S1_conf"] > 0).all()


def test_sobol_top12(sobol_a):
    top = sobol_a.top_parameters(12)
    assert len(top) == 12 and len(set(top)) == 12
    assert PAPER_TOP_FIVE <= set(top)


def test_sobol_problem_b_drivetrain_components_are_minor(sobol_b):
    """D-32: decomposing the drivetrain leaves the top five unchanged; each component
    ST <= 0.01 on throughput and <= 0.02 on energy."""
    assert set(sobol_b.ranked("throughput").index[:5]) == PAPER_TOP_FIVE
    comps = sobol_b.problem.components
    assert (sobol_b.indices["throughput"].loc[comps, "ST"] <= 0.01).all()
    assert (sobol_b.indices["energy"].loc[comps, "ST"] <= 0.02).all()


def test_sobol_seed_determinism():
    a = uncertainty.sobol_analysis(n_base=64, targets=("energy",), num_resamples=20)
    b = uncertainty.sobol_analysis(n_base=64, targets=("energy",), num_resamples=20)
    c = uncertainty.sobol_analysis(n_base=64, seed=1, targets=("energy",), num_resamples=20)
    pd.testing.assert_frame_equal(a.indices["energy"], b.indices["energy"])
    assert not np.allclose(a.indices["energy"]["ST"], c.indices["energy"]["ST"])


# --- bad input -------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("call", "match"),
    [
        (lambda: uncertainty.problem("C"), "problem: got 'C'"),
        (lambda: uncertainty.monte_carlo(n=0), "n: got 0"),
        (lambda: uncertainty.monte_carlo(seed=-1), "seed: got -1"),
        (lambda: uncertainty.monte_carlo(seed=1.5), "seed: got 1.5"),
        (lambda: uncertainty.sobol_analysis(n_base=100), "power of two"),
        (lambda: uncertainty.sobol_analysis(targets=("speed",)), "target: got 'speed'"),
        (lambda: uncertainty.sobol_analysis(conf_level=1.5), "conf_level"),
        (lambda: uncertainty.monte_carlo(n=10).target("speed"), "target: got 'speed'"),
        (lambda: uncertainty.monte_carlo(n=10).column("motor_peak_w"), "not sampled"),
        (lambda: uncertainty.percentiles([]), "non-empty"),
        (lambda: uncertainty.binned_percentiles([1, 2], [1], [0, 3]), "one shape"),
        (lambda: uncertainty.binned_percentiles([1, 2], [1, 2], [3, 0]), "increasing"),
    ],
)
def test_bad_input_raises(call, match):
    with pytest.raises(ParameterError, match=match):
        call()


def test_bad_samples_raise():
    pr = uncertainty.problem("A")
    with pytest.raises(ParameterError, match=r"shape \(n, 20\)"):
        pr.to_params(np.zeros((3, 5)))
    x = pr.sample_uniform(3, seed=0)
    x[1, 3] = 9000.0
    with pytest.raises(ParameterError, match=r"draft_n = 9000 \(row 1\).*\[1500, 4500\]"):
        pr.evaluate(x)
    x[1, 3] = np.nan
    with pytest.raises(ParameterError, match="NaN"):
        pr.evaluate(x)


def test_bad_problem_file_raises(tmp_path, monkeypatch):
    from ctlib.data import data_dir

    for name in ("reference_params.csv", uncertainty.PROBLEM_FILES["A"]):
        (tmp_path / name).write_text((data_dir() / name).read_text())
    table = pd.read_csv(tmp_path / uncertainty.PROBLEM_FILES["A"])
    table.loc[table["name"] == "shape_efficiency", "upper"] = 1.2
    table.to_csv(tmp_path / uncertainty.PROBLEM_FILES["A"], index=False)
    monkeypatch.setenv("CTLIB_DATA", str(tmp_path))
    uncertainty._problem_table.cache_clear()
    try:
        with pytest.raises(DataFileError, match=r"shape_efficiency: bounds \[0.55, 1.2\]"):
            uncertainty.problem("A")
    finally:
        monkeypatch.delenv("CTLIB_DATA")
        uncertainty._problem_table.cache_clear()


def test_problem_b_bounds_follow_the_drivetrain_presets():
    """Spec §16.2: upper = premium preset, lower = baseline x 0.942 (to two decimals)."""
    from ctlib.data import read_table

    presets = read_table("drivetrain_presets.csv").pivot(
        index="component_id", columns="preset", values="efficiency"
    )
    comp = uncertainty.problem("B").table.set_index("name")
    for cid, row in presets.iterrows():
        name = f"eta_{cid}"
        assert comp.loc[name, "upper"] == pytest.approx(row["premium"])
        assert comp.loc[name, "lower"] == pytest.approx(row["baseline"] * 0.942, abs=0.005)


def test_mc_base_sets_the_unsampled_parameters():
    """The unsampled speed limit of the base design is the one the feasibility share uses."""
    strict = uncertainty.monte_carlo(n=300, seed=5, base=params.reference(speed_max_kmh=1.0))
    loose = uncertainty.monte_carlo(n=300, seed=5)
    assert strict.params.speed_max_kmh == 1.0
    assert strict.speed_exceeded_fraction() > loose.speed_exceeded_fraction()
    assert np.array_equal(strict.target("throughput"), loose.target("throughput"))


# --- the chapter's summary -------------------------------------------------------------------


@pytest.fixture(scope="module")
def summary_a():
    return uncertainty.summary()


def test_summary_equals_the_direct_calls(summary_a, mc, sobol_a, sobol_b):
    s = summary_a
    np.testing.assert_array_equal(
        [s["mc_p10_dec_per_day"], s["mc_p50_dec_per_day"], s["mc_p90_dec_per_day"]],
        mc.percentiles("throughput"),
    )
    conv = uncertainty.convergence()
    assert s["shift_p50_pct"] == conv.loc["P50", "shift_pct"]
    assert s["mc_p90_2000_dec_per_day"] == conv.loc["P90", "n_large"]
    assert s["n_mc"] == uncertainty.MC_SAMPLES and s["n_mc_large"] == 2 * uncertainty.MC_SAMPLES
    assert s["n_sobol"] == sobol_a.n_evaluations == 10752
    ranked = sobol_a.ranked("throughput")
    assert s["top_param"] == ranked.index[0]
    assert s["top_st"] == ranked["ST"].iloc[0]
    assert s["top5_params"].split(",") == list(ranked.index[:5])
    assert s["top5_share_pct"] == 100 * sobol_a.top_share("throughput", 5)
    comp = uncertainty.problem("B").components
    assert s["b_comp_st_tp_max"] == sobol_b.indices["throughput"].loc[comp, "ST"].max()
    ref = float(screening.evaluate(params.reference()).decares_per_day)
    assert s["ref_tp_dec_per_day"] == ref
    assert s["ref_below_p50_pct"] == pytest.approx(100 * (1 - ref / s["p50_at_ref_dec_per_day"]))
    assert s["sobol_conf_pct"] == pytest.approx(100 * uncertainty.SOBOL_CONF_LEVEL)
    assert s["draft_bin_n"] == pytest.approx(300.0)
    # the reference's summary is computed once and handed out as a copy
    s["n_mc"] = -1
    assert uncertainty.summary()["n_mc"] == uncertainty.MC_SAMPLES


def test_summary_follows_an_override(summary_a):
    moved = uncertainty.summary(params.reference(solar_hours_h=8.0))
    assert moved["ref_tp_dec_per_day"] != summary_a["ref_tp_dec_per_day"]
    # solar hours are sampled: the Monte Carlo does not see the base value ...
    assert moved["mc_p50_dec_per_day"] == summary_a["mc_p50_dec_per_day"]
    # ... and the convergence check runs at the reference only
    assert np.isnan(moved["shift_p50_pct"])


def test_summary_rejects_bad_input():
    with pytest.raises(ParameterError, match="sobol_problem"):
        uncertainty.summary(sobol_problem="C")
    with pytest.raises(ParameterError, match="p"):
        uncertainty.summary("reference")


def test_problem_table_places_the_reference():
    t = uncertainty.problem_table()
    p = params.reference()
    row = t.loc["draft_n"]
    assert row["reference"] == p.draft_n
    frac = (p.draft_n - row["lower"]) / (row["upper"] - row["lower"])
    assert row["reference at"] == f"{100 * frac:.0f} %"
    b = uncertainty.problem_table(key="B")
    assert (b.loc[uncertainty.problem("B").components, "reference at"] == "–").all()


def test_off_reference_corners_and_headline(summary_a):
    inputs, outputs = uncertainty.off_reference()
    assert list(inputs["corner"]) == ["lower", "upper", "mid"]
    # every input at its lower bound is the least productive corner
    assert outputs["decares_per_day_offgrid"].iloc[0] < outputs["decares_per_day_offgrid"].iloc[1]
    assert set(uncertainty.HEADLINE.values()) <= set(summary_a)
