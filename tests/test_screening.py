"""Tests of the screening model (ctlib.screening.evaluate)."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from ctlib import params, screening
from ctlib.errors import ParameterError

REF = params.reference()


def _row(p):
    return screening.evaluate(p).scalar()


# --- the paper's rows (tab:variants-numbers), within 0.5 % -------------------------------


@pytest.mark.parametrize(
    ("overrides", "expected"),
    [
        # baseline: 11.6 dec/day, 889 Wh/dec, 35 870 EUR, 121.3 months, 249 W
        ({}, (11.6, 889, 35870, 121.3, 249)),
        # unidirectional: one-way efficiency, 300 EUR cheaper controller
        ({"regen_drive_fitted": 0}, (11.5, 921, 35570, 124.6, 291)),
    ],
    ids=["baseline", "unidirectional"],
)
def test_paper_variant_rows_within_half_percent(overrides, expected):
    r = _row(REF.replace(**overrides))
    ours = (
        r["decares_per_day_offgrid"],
        r["energy_wh_per_decare"],
        REF.replace(**overrides).capex_eur,
        r["simple_payback_months"],
        r["surplus_power_w"],
    )
    for value, paper in zip(ours, expected, strict=True):
        assert value == pytest.approx(paper, rel=0.005)


def test_reference_exact_values_of_spec():
    """Closed-form values of spec models §2.2 (class E, rel 1e-6)."""
    r = _row(REF)
    assert r["energy_wh_per_decare"] == pytest.approx(889.461, rel=1e-6)
    assert r["decares_per_day_energy"] == pytest.approx(16.527, rel=1e-4)
    assert r["decares_per_day_offgrid"] == pytest.approx(11.596, rel=1e-4)
    assert r["loaded_speed_kmh"] == pytest.approx(2.177, rel=1e-3)
    assert r["pulling_power_w"] == pytest.approx(2101.0, rel=1e-4)
    assert r["grid_wh_per_day"] == pytest.approx(4386.0, rel=1e-4)
    assert r["fuel_savings_eur_per_year"] == pytest.approx(4720.07, rel=1e-6)
    assert r["simple_payback_months"] == pytest.approx(121.29, rel=1e-4)
    assert r["decares_per_day_time"] == pytest.approx(12.857, rel=1e-4)
    assert r["binding_constraint"] == "energy"
    assert r["time_feasible"] and r["battery_ok"]


def test_cabletract_plus_row():
    """CableTract+ transform (draft x0.707, setup x0.4, width x1.5, capex 81 784)."""
    r = _row(
        REF.replace(
            draft_n=1800 * 0.707,
            setup_time_s=24,
            strip_width_m=2.25,
            capex_eur=81784,
            pin=("capex_eur",),
        )
    )
    assert r["decares_per_day_offgrid"] == pytest.approx(30.226, rel=1e-4)
    assert r["energy_wh_per_decare"] == pytest.approx(467.277, rel=1e-5)
    assert r["simple_payback_months"] == pytest.approx(145.28, rel=1e-4)
    assert r["surplus_power_w"] == pytest.approx(884.0, rel=1e-4)
    # with eq:time's minimum the time limit would bind and break the paper's 30.2 (D-02)
    m = screening.evaluate(
        REF.replace(draft_n=1800 * 0.707, setup_time_s=24, strip_width_m=2.25),
        throughput_mode="min",
    )
    assert float(m.decares_per_day) == pytest.approx(23.28, rel=1e-3)
    assert str(m.binding_constraint) == "time"


def test_work_split_matches_pass_model():
    w = screening.work_split(REF)
    assert float(w["draft_j"]) == 90_000 and float(w["transport_j"]) == 30_000
    assert float(w["reposition_j"]) == pytest.approx(4_400)
    assert float(w["total_j"]) == pytest.approx(124_400)


# --- analytic limits and invariants -----------------------------------------------------


def test_energy_per_decare_closed_form():
    """E_dec = (F_d L + F_i L + F_s W) / (3600 eta) x 1000 / (L w)."""
    rng = np.random.default_rng(1)
    n = 200
    over = {
        "span_m": rng.uniform(20, 200, n),
        "strip_width_m": rng.uniform(0.5, 5, n),
        "draft_n": rng.uniform(100, 8000, n),
        "eta_one_way": rng.uniform(0.3, 0.96, n),
    }
    p = REF.replace(**over)
    e = screening.evaluate(p).energy_wh_per_decare
    work = (p.draft_n + p.transport_load_n) * p.span_m + p.reposition_force_n * p.lateral_travel_m
    np.testing.assert_allclose(
        e, work / 3600 / p.eta_effective * 1000 / (p.span_m * p.strip_width_m), rtol=1e-12
    )


def test_lossless_drivetrain_limit():
    """eta = 1: battery energy equals mechanical work."""
    r = _row(REF.replace(eta_one_way=1.0, regen_drive_fitted=0))
    assert r["energy_wh_per_round"] * 3600 == pytest.approx(r["work_round_j"])


def test_no_night_hours_means_no_grid():
    """If the window fits in the solar hours the battery is not needed: off-grid = energy-limited."""
    r = _row(REF.replace(op_window_h=6))
    assert r["grid_wh_per_day"] == 0
    assert r["decares_per_day_offgrid"] == pytest.approx(r["decares_per_day_energy"])


def test_zero_harvest_gives_zero_area():
    r = _row(REF.replace(pv_area_m2=0, wind_power_w=0))
    assert r["decares_per_day_offgrid"] == 0 and r["decares_per_day_energy"] == 0


def test_time_limited_area_formula():
    p = REF.replace(speed_ref_kmh=2.0, setup_time_s=0.0)
    # no setup: area = v w r_o T_d
    expected = 2.0 / 3.6 * 1.5 * 0.8 * 36000 / 1000
    assert _row(p)["decares_per_day_time"] == pytest.approx(expected)


def test_payback_scales_inversely_with_fuel_savings():
    a = _row(REF)
    b = _row(REF.replace(diesel_price_eur_l=2.80))
    assert b["simple_payback_months"] == pytest.approx(a["simple_payback_months"] / 2)


def test_binding_constraint_switches_to_time_when_setup_is_slow():
    r = _row(REF.replace(setup_time_s=300))
    assert r["binding_constraint"] == "time"


@settings(max_examples=60, deadline=None)
@given(
    draft=st.floats(100, 8000),
    delta=st.floats(1, 2000),
    pv=st.floats(1, 60),
)
def test_more_draft_never_helps(draft, delta, pv):
    lo = _row(REF.replace(draft_n=draft, pv_area_m2=pv))
    hi = _row(REF.replace(draft_n=draft + delta, pv_area_m2=pv))
    assert hi["energy_wh_per_decare"] > lo["energy_wh_per_decare"]
    assert hi["decares_per_day_energy"] < lo["decares_per_day_energy"]
    assert hi["decares_per_day_offgrid"] <= lo["decares_per_day_offgrid"] + 1e-12


@settings(max_examples=60, deadline=None)
@given(pv=st.floats(0, 100), batt=st.floats(0, 50_000), win=st.floats(1, 24))
def test_offgrid_bounded_by_energy_limited(pv, batt, win):
    r = _row(REF.replace(pv_area_m2=pv, battery_wh=batt, op_window_h=win))
    assert 0 <= r["decares_per_day_offgrid"] <= r["decares_per_day_energy"] + 1e-12
    assert np.isfinite(list(v for v in r.values() if isinstance(v, float))).all()


# --- vectorisation ---------------------------------------------------------------------


def test_array_evaluation_equals_pointwise():
    draft = np.array([1200.0, 1800.0, 2500.0])
    width = np.array([[1.0], [1.5], [2.0]])
    res = screening.evaluate(REF.replace(draft_n=draft, strip_width_m=width))
    assert res.decares_per_day_offgrid.shape == (3, 3)
    for i, w in enumerate(width[:, 0]):
        for j, d in enumerate(draft):
            point = _row(REF.replace(draft_n=d, strip_width_m=w))
            assert res.decares_per_day_offgrid[i, j] == pytest.approx(
                point["decares_per_day_offgrid"], rel=1e-12
            )
            assert res.binding_constraint[i, j] == point["binding_constraint"]


def test_result_frame_has_units_in_names():
    frame = screening.evaluate(REF.replace(draft_n=np.array([1500.0, 1800.0]))).to_frame()
    assert len(frame) == 2
    assert {
        "energy_wh_per_decare",
        "decares_per_day_offgrid",
        "surplus_power_w",
        "simple_payback_months",
        "binding_constraint",
    } <= set(frame.columns)


def test_scalar_refuses_arrays():
    res = screening.evaluate(REF.replace(draft_n=np.array([1500.0, 1800.0])))
    with pytest.raises(ParameterError, match="not a single point"):
        res.scalar()


def test_bad_mode_rejected():
    with pytest.raises(ParameterError, match="throughput_mode: got 'fast'"):
        screening.evaluate(REF, throughput_mode="fast")  # type: ignore[arg-type]


def test_cli_evaluate(capsys):
    from ctlib.cli import main

    assert main(["evaluate", "span_m=75"]) == 0
    out = capsys.readouterr().out
    assert "energy_wh_per_decare" in out
    with pytest.raises(SystemExit):
        main(["evaluate", "span_m=-3"])
    assert "span_m: value -3 m is outside" in capsys.readouterr().err


# --- feasibility flags (issue 13) -----------------------------------------------------------


def test_no_flag_at_the_reference():
    r = screening.evaluate(REF)
    assert int(r.n_flags) == 0 and r.flag_reasons() == {}
    assert r.to_frame().loc[0, "flags"] == ""


def test_short_span_raises_speed_power_and_time_flags():
    r = screening.evaluate(REF.replace(span_m=10))
    reasons = r.flag_reasons()
    assert set(reasons) == {"loaded_speed", "travel_speed", "motor_power", "time_budget"}
    assert int(r.n_flags) == 4
    assert "km/h exceeds the carriage's speed window 2.5 km/h" in reasons["loaded_speed"]
    assert "exceeds the motor's peak rating 3000 W" in reasons["motor_power"]


def test_each_flag_fires_on_its_own_condition():
    # heavy draft: the winch-side tension passes the rope's 12 kN rated working load
    assert screening.evaluate(REF.replace(draft_n=13_000)).scalar()["flag_rope_tension"]
    # light draft: the rope is sag-bound (threshold about 1 kN with fig:f2's inputs, D-25)
    light = screening.evaluate(REF.replace(draft_n=500)).scalar()
    assert light["flag_sag"] and light["rope_sag_m"] == pytest.approx(1.4, rel=1e-6)
    # a small battery cannot carry the 5.88 kWh the hours after the solar hours need
    assert screening.evaluate(REF.replace(battery_wh=5000)).scalar()["flag_battery"]
    assert not screening.evaluate(REF.replace(battery_wh=6000)).scalar()["flag_battery"]


def test_flags_in_frame_and_count():
    r = screening.evaluate(REF.replace(span_m=np.array([10.0, 50.0])))
    frame = r.to_frame()
    assert list(frame["flags"]) == ["loaded_speed,travel_speed,motor_power,time_budget", ""]
    assert list(frame["n_flags"]) == [4, 0]
    flag_cols = [c for c in frame if c.startswith("flag_")]
    assert len(flag_cols) == len(screening.FLAGS)
    np.testing.assert_array_equal(frame[flag_cols].sum(axis=1), frame["n_flags"])


def test_cli_prints_units_and_flag_block(capsys):
    from ctlib.cli import main

    assert main(["evaluate", "span_m=10"]) == 0
    out = capsys.readouterr().out
    assert "loaded_speed_kmh           34748.3 km/h" in out
    assert "energy_wh_per_decare       1015.3 Wh/dec" in out
    block = out.split("feasibility flags: 4 raised")[1]
    assert "loaded_speed" in block and "motor_power" in block and "time_budget" in block
    # every numeric result line carries a unit
    results = out.split("results\n")[1].split("\n\n")[0].splitlines()
    for line in results:
        key, value = line.split(maxsplit=1)
        if screening.UNITS[key] != "-":
            assert value.endswith(screening.UNITS[key]), line


def test_cli_never_pays_back_and_derived(capsys):
    from ctlib.cli import main

    assert main(["evaluate", "diesel_l_per_decare=0", "main_unit_eur=20000"]) == 0
    out = capsys.readouterr().out
    assert "simple_payback_months      inf months (never pays back)" in out
    assert "capex_eur                  38070 EUR (derived)" in out
    with pytest.raises(SystemExit):
        main(["evaluate", "capex_eur=30000"])
    assert "capex_eur is derived" in capsys.readouterr().err
    assert main(["evaluate", "capex_eur=30000", "--pin", "capex_eur"]) == 0
    assert "30000 EUR (pinned)" in capsys.readouterr().out


# --- no NaN from legal inputs (issue 13) ----------------------------------------------------


def test_zero_work_gives_explicit_inf_not_nan():
    for extra in ({}, {"setup_time_s": 0.0}, {"diesel_l_per_decare": 0.0}):
        s = _row(REF.replace(draft_n=0, transport_load_n=0, lateral_travel_m=0, **extra))
        assert not any(isinstance(v, float) and np.isnan(v) for v in s.values()), extra
        assert s["decares_per_day_energy"] == np.inf


def test_never_pays_back_is_inf():
    assert _row(REF.replace(pv_area_m2=0, wind_power_w=0))["simple_payback_months"] == np.inf
    assert _row(REF.replace(diesel_l_per_decare=0))["simple_payback_months"] == np.inf
    assert _row(REF.replace(diesel_price_eur_l=0))["simple_payback_months"] == np.inf


def test_not_a_parameter_set_is_refused():
    with pytest.raises(ParameterError, match=r"params: expected a ctlib\.params\.ReferenceParams"):
        screening.evaluate({"span_m": 50})  # type: ignore[arg-type]


_SIGNED = {"surplus_power_w"}  # a balance: negative when the pull draws more than the harvest


def _legal_box():
    strategies = {}
    for name, spec in params.specs().items():
        if spec.role != "input":
            continue
        if spec.kind == "int":
            strategies[name] = st.integers(int(spec.lower), int(spec.upper))
        else:
            strategies[name] = st.floats(spec.lower, spec.upper, allow_nan=False)
    return st.fixed_dictionaries(strategies)


@settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(_legal_box())
def test_every_output_finite_or_inf_over_the_legal_box(values):
    try:
        p = params.reference(**values)
    except ParameterError as exc:  # a derived entry leaves its range: refused, named
        assert "derived value" in str(exc)
        assume(False)
    with np.errstate(invalid="raise"):  # no NaN made on the way
        s = screening.evaluate(p).scalar()
    for key, value in s.items():
        if isinstance(value, bool | str):
            continue
        assert not np.isnan(value), key
        if key in _SIGNED:
            continue
        assert value >= 0.0, (key, value)
        assert value < np.inf or key in _MAY_BE_INF, (key, value)


#: outputs that are an explicit inf at degenerate legal inputs (no work, no savings)
_MAY_BE_INF = {
    "decares_per_day_energy",
    "rounds_per_day",
    "loaded_speed_kmh",
    "travel_speed_kmh",
    "pulling_power_w",
    "decares_per_day_offgrid",
    "decares_per_day",
    "decares_per_year",
    "fuel_savings_eur_per_year",
    "simple_payback_months",
}


def test_power_limited_area_uses_the_effective_efficiency_off_reference():
    """At the reference the speed window caps the motor-limited speed, so a wrong efficiency
    in the power limit would vanish there; at 3000 N it binds: v = P_peak eta_eff / F_d."""
    r = _row(REF.replace(draft_n=3000.0))
    v = 3000.0 * 0.518 / 3000.0  # m/s, below the 2.5 km/h window
    area_m2 = v * 1.5 * 0.8 * 36_000 / (1 + v * 0.8 * 60 / 50)
    assert r["decares_per_day_power"] == pytest.approx(area_m2 / 1000, rel=1e-12)


# --- the chapter's summary and tables (ctlib.screening.summary ...) ----------------------


def test_summary_equals_direct_calls():
    from ctlib import variants

    uni_p = variants.unidirectional(REF)
    s = screening.summary(REF, unidirectional=uni_p)
    r, uni = _row(REF), _row(uni_p)
    split = screening.work_split(REF)
    assert s["decares_per_day_offgrid"] == r["decares_per_day_offgrid"]
    assert s["energy_wh_per_decare"] == r["energy_wh_per_decare"]
    assert s["work_round_kj"] == pytest.approx(float(split["total_j"]) / 1e3, rel=1e-12)
    assert s["battery_need_kwh"] == pytest.approx(r["battery_need_wh_per_day"] / 1e3, rel=1e-12)
    assert s["uni_decares_per_day_offgrid"] == uni["decares_per_day_offgrid"]
    assert s["regen_saving_pct"] == pytest.approx(
        100 * (uni["energy_wh_per_decare"] / r["energy_wh_per_decare"] - 1), rel=1e-12
    )
    shares = [s[f"share_{k}_pct"] for k in ("draft", "transport", "reposition")]
    assert sum(shares) == pytest.approx(100.0, rel=1e-12)
    assert s["n_params"] == len(params.specs())
    assert s["flags"] == "none" and s["n_flags"] == 0


def test_summary_default_is_reference_and_uni_keys_optional():
    s = screening.summary()
    assert s == screening.summary(REF)
    assert "uni_payback_months" not in s and "regen_saving_pct" not in s


def test_summary_override_moves_dependent_keys():
    base = screening.summary(REF)
    longer = screening.summary(REF.replace(span_m=75.0))
    assert longer["span_m"] == 75.0
    assert longer["round_area_m2"] == pytest.approx(1.5 * base["round_area_m2"])
    assert longer["rounds_per_decare"] < base["rounds_per_decare"]
    assert longer["draft_n"] == base["draft_n"]
    heavy = screening.summary(REF.replace(draft_n=3000.0))
    assert heavy["energy_wh_per_decare"] > base["energy_wh_per_decare"]
    assert heavy["share_draft_pct"] > base["share_draft_pct"]


def test_summary_bad_input_raises():
    with pytest.raises(ParameterError, match="p"):
        screening.summary(REF.replace(span_m=np.array([50.0, 60.0])))
    with pytest.raises(ParameterError):
        screening.summary("reference")  # type: ignore[arg-type]


def test_chapter_tables():
    from ctlib import variants

    uni_p = variants.unidirectional(REF)
    rows = screening.variant_rows(REF, uni_p)
    assert rows["capex [EUR]"].tolist() == [REF.capex_eur, uni_p.capex_eur]
    assert rows["throughput [dec/day]"].iloc[0] == _row(REF)["decares_per_day_offgrid"]
    head = screening.headline(REF, uni_p)
    assert head["uni_simple_payback_months"] == _row(uni_p)["simple_payback_months"]
    grid = screening.flag_map(REF)
    assert grid.n_flags.shape == (len(screening.FLAG_MAP_DRAFT_N), len(screening.FLAG_MAP_SPAN_M))
    shares = screening.flag_shares(grid)
    assert list(shares.index) == list(screening.FLAGS)
    assert ((shares["share of the map [%]"] >= 0) & (shares["share of the map [%]"] <= 100)).all()
    designs = ({"span_m": 30.0, "draft_n": 3000.0}, {"span_m": 80.0, "draft_n": 4500.0})
    off = screening.off_reference(REF, designs)
    assert list(off.columns) == list(screening.OFF_REFERENCE_OUTPUTS)
    assert off["energy_wh_per_decare"].iloc[1] == pytest.approx(
        _row(REF.replace(span_m=80.0, draft_n=4500.0))["energy_wh_per_decare"], rel=1e-12
    )
    table = screening.parameter_frame(REF, "economic")
    assert list(table.columns) == ["value", "allowed", "tag", "meaning"]
    with pytest.raises(ParameterError):
        screening.off_reference(REF, ({"span_m": 30.0}, {"draft_n": 10.0}))
    with pytest.raises(ParameterError):
        screening.off_reference(REF, ())
    with pytest.raises(ParameterError):
        screening.flag_map(REF, span_m=np.ones((2, 2)))
