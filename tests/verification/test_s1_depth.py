"""Tests of ctlib.verification.s1_depth.model (S1, paper sec:v-s1, spec models §22)."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ctlib.errors import ParameterError
from ctlib.verification.s1_depth import model as dc

# --- reduced plant ------------------------------------------------------------------------


def test_rest_is_an_equilibrium():
    """Before the disturbance (t < 0.5 s) nothing moves and the wheel carries N0."""
    res = dc.simulate(dc.carriage_plant(), "stone", "pid", duration_s=0.4)
    assert np.all(res.depth_error_m == 0.0)
    assert np.all(res.contact_n == pytest.approx(1600.0))


def test_tractor_stone_s1_tractor_peak_err_and_contact():
    res = dc.simulate(dc.tractor_plant(), "stone", "none", duration_s=2.0)
    assert 1e3 * float(res.peak_error_m) == pytest.approx(0.4, rel=0.25)
    assert float(res.min_contact_n) / 1e3 == pytest.approx(5.7, rel=0.10)
    assert float(res.max_contact_n) / 1e3 == pytest.approx(5.7, rel=0.10)
    assert float(res.liftoff_s) == 0.0


def test_tractor_quasi_static_limit():
    """A slowly applied force on the passive tractor deflects it by F / (k_g + k_h)."""
    res = dc.simulate(dc.tractor_plant(), "ramp", "none", duration_s=6.5)
    assert res.depth_error_m[-1] == pytest.approx(500.0 / (3e5 + 3.5e6), rel=1e-4)
    # during the ramp only the damper's small rate-dependent force adds to the static value
    assert float(res.peak_error_m) == pytest.approx(500.0 / (3e5 + 3.5e6), rel=0.01)


def test_pid_stone_s1_pid_peak_err_and_liftoff():
    res = dc.simulate(dc.carriage_plant(), "stone", "pid", duration_s=2.0)
    assert 1e3 * float(res.peak_error_m) == pytest.approx(5.6, rel=0.25)
    # the gauge wheel unloads briefly: lift-off > 0 but within the paper's bound
    assert 0.0 < float(res.liftoff_s) <= 0.15
    # lift-off happens exactly when the tool rises past the wheel's static compression
    assert float(res.peak_error_m) > 1600.0 / 3e5


@pytest.mark.parametrize("controller", ["pid", "mpc"])
def test_hardpan_steady_state_error_vanishes(controller):
    """Integral action (PID) and the disturbance estimate (MPC) remove the offset of a
    sustained 0.8 kN lift; the actuator ends up carrying it."""
    res = dc.simulate(dc.carriage_plant(), "hardpan", controller, duration_s=5.0)
    assert abs(res.depth_error_m[-1]) < 1e-5
    assert res.actuator_n[-1] == pytest.approx(800.0, rel=1e-3)
    assert float(res.peak_error_m) < dc.DEPTH_TOLERANCE_M


def test_uncontrolled_carriage_hardpan_offset():
    """Without control the carriage settles at F / (k_g + k_c): the controller matters."""
    res = dc.simulate(dc.carriage_plant(), "hardpan", "none", duration_s=3.0)
    assert res.depth_error_m[-1] == pytest.approx(800.0 / (3e5 + 144.0), rel=1e-3)


def test_mpc_stone_no_worse_than_pid_and_within_box():
    pid = dc.simulate(dc.carriage_plant(), "stone", "pid", duration_s=2.0)
    mpc = dc.simulate(dc.carriage_plant(), "stone", "mpc", duration_s=2.0)
    assert float(mpc.peak_error_m) <= float(pid.peak_error_m)
    assert float(mpc.actuator_min_n) >= 0.0
    assert float(mpc.actuator_max_n) <= dc.ACTUATOR_MAX_N
    assert abs(mpc.depth_error_m[-1]) < 1e-5  # stable: back to zero after the stone


def test_mpc_projected_gradient_matches_exact_qp():
    """The spec's FISTA solver (200 iterations, warm start) against the exact BVLS solution."""
    fista = dc.simulate(dc.carriage_plant(), "stone", "mpc", duration_s=1.2)
    exact = dc.simulate(
        dc.carriage_plant(), "stone", "mpc", duration_s=1.2, mpc=dc.MPCSettings(solver="bvls")
    )
    assert float(fista.peak_error_m) == pytest.approx(float(exact.peak_error_m), abs=1e-6)
    assert np.max(np.abs(fista.depth_error_m - exact.depth_error_m)) < 1e-6


def test_actuator_rate_limit_respected():
    res = dc.simulate(dc.carriage_plant(bandwidth_hz=20.0), "stone", "pid", record_every=1)
    rate = np.abs(np.diff(res.actuator_n)) / 1e-4
    assert rate.max() <= dc.ACTUATOR_RATE_N_PER_S * (1 + 1e-9)


def test_vectorised_equals_per_cell():
    n0 = np.array([1250.0, 1750.0])
    bw = np.array([1.0, 5.0, 12.0])
    env = dc.envelope(n0, bw, duration_s=1.2)
    for i, reserve in enumerate(n0):
        for j, f in enumerate(bw):
            one = dc.simulate(dc.carriage_plant(reserve, f), "stone", "pid", duration_s=1.2)
            assert env.peak_error_m[i, j] == pytest.approx(float(one.peak_error_m), rel=1e-12)
            assert env.liftoff_s[i, j] == pytest.approx(float(one.liftoff_s), abs=1e-12)


@pytest.fixture(scope="module")
def reference_envelope():
    """The envelope over the reference grid, computed here (two tests read it)."""
    return dc.envelope()


def test_envelope_reference_grid_s1_reserve_spec(reference_envelope):
    env = reference_envelope
    assert dc.minimum_reserve_n(env, 5.0) / 1e3 == pytest.approx(1.75, rel=0.15)
    assert dc.minimum_reserve_n(env, 3.0) == 1750.0
    assert env.peak_error_m.max() < dc.DEPTH_TOLERANCE_M
    # more reserve never lengthens lift-off
    assert np.all(np.diff(env.liftoff_s, axis=0) <= 1e-12)


@settings(max_examples=8)
@given(
    st.floats(1000.0, 3000.0),
    st.floats(0.5, 20.0),
)
def test_pid_bounded_and_box_property(reserve_n, bandwidth_hz):
    res = dc.simulate(dc.carriage_plant(reserve_n, bandwidth_hz), "stone", "pid", duration_s=1.0)
    assert float(res.peak_error_m) < dc.DEPTH_TOLERANCE_M
    assert 0.0 <= float(res.actuator_min_n) <= float(res.actuator_max_n) <= dc.ACTUATOR_MAX_N
    assert float(res.min_contact_n) >= 0.0


def test_disturbance_shapes():
    t = np.array([0.0, 0.5, 0.575, 0.65, 1.0, 5.5, 9.0])
    stone = dc.disturbance_n("stone", t)
    assert stone[2] == pytest.approx(1500.0)
    assert stone[[0, 4]].tolist() == [0.0, 0.0]
    assert dc.disturbance_n("hardpan", t)[1:].tolist() == [800.0] * 6
    ramp = dc.disturbance_n("ramp", t)
    assert ramp[-2] == pytest.approx(500.0) and ramp[-1] == pytest.approx(500.0)


def test_bad_input():
    with pytest.raises(ParameterError, match="disturbance"):
        dc.simulate(dc.carriage_plant(), "earthquake")
    with pytest.raises(ParameterError, match="controller"):
        dc.simulate(dc.carriage_plant(), "stone", "lqr")  # type: ignore[arg-type]
    with pytest.raises(ParameterError, match="reserve_n"):
        dc.simulate(dc.carriage_plant(reserve_n=-1.0))
    with pytest.raises(ParameterError, match="bandwidth_hz"):
        dc.simulate(dc.carriage_plant(bandwidth_hz=float("nan")))
    with pytest.raises(ParameterError, match="duration_s"):
        dc.simulate(dc.carriage_plant(), duration_s=0.0)
    with pytest.raises(ParameterError, match="MPC runs one cell"):
        dc.simulate(dc.carriage_plant(reserve_n=np.array([1500.0, 1600.0])), controller="mpc")
    with pytest.raises(ParameterError, match="do not broadcast"):
        dc.simulate(dc.carriage_plant(np.ones(3) * 1600, np.ones(2) * 2.0))
    with pytest.raises(ParameterError, match=r"mpc\.solver"):
        dc.simulate(dc.carriage_plant(), controller="mpc", mpc=dc.MPCSettings(solver="osqp"))
    with pytest.raises(ParameterError, match="min_bandwidth_hz"):
        dc.minimum_reserve_n(dc.envelope([1600.0], [2.0], duration_s=1.0), 50.0)


# --- the study (Config, run, Result) ------------------------------------------------------

from ctlib import cache, params  # noqa: E402
from ctlib.verification import cable_model, s1_depth  # noqa: E402

#: A small set-up: short runs, a 2 x 2 envelope, a short energy check.
SMALL = s1_depth.Config(
    run_duration_s=(1.0, 1.0, 1.0),
    energy_duration_s=0.02,
    envelope_reserve_n=(1250.0, 1750.0),
    envelope_bandwidth_hz=(2.0, 5.0),
)


@pytest.fixture(scope="module")
def small():
    # The chapter's study, read as the audit and chapter 14 read it (ctlib.cache.study, the
    # same call): one computation per library version for the book and the tests.
    return cache.study(s1_depth.run, s1_depth.Config(), params.reference())


def test_study_summary_equals_direct_calls(small, reference_envelope):
    assert small.config == s1_depth.Config()
    s = small.summary()
    stiff = cable_model.cable_point_stiffness(tension_h_n=1800.0, gravity=False)
    assert s["k_cable_n_per_m"] == stiff["stiffness_n_per_m"]
    assert s["sag_err_pct"] == cable_model.cable_sag_check(tension_h_n=1800.0)["error_pct"]
    plant = dc.carriage_plant(cable_stiffness_n_per_m=stiff["stiffness_n_per_m"])
    pid = dc.simulate(plant, "stone", "pid", duration_s=small.config.durations_s()["stone"])
    assert s["pid_peak_mm"] == 1e3 * float(pid.peak_error_m)
    assert s["pid_lift_s"] == float(pid.liftoff_s)
    env = reference_envelope  # the default Config's grid is the reference grid
    assert s["n0_5hz_kn"] == dc.minimum_reserve_n(env, 5.0) / 1e3
    assert s["n_env_cells"] == env.peak_error_m.size == 9 * 8 and s["n_runs"] == 9
    assert s["delta0_mm"] == pytest.approx(1e3 * 1600.0 / 3e5)
    assert all(np.isfinite(v) for v in small.headline().values())


def test_study_frame_one_row_per_run(small):
    frame = small.frame()
    assert len(frame) == 9
    assert list(frame.columns) == [
        "peak_error_mm",
        "liftoff_s",
        "min_contact_kn",
        "max_actuator_kn",
    ]
    assert frame.loc[("carriage PID", "stone"), "peak_error_mm"] == small.summary()["pid_peak_mm"]
    checks = small.cable_checks_frame()
    drift = checks.loc["energy drift, free vibration", "ours"]
    assert drift == float(f"{drift:.1g}")  # one significant digit


def test_study_override_moves_dependent_keys(small):
    p = params.reference(draft_n=3600.0)
    cfg = s1_depth.Config(  # short runs: the keys compared here do not depend on them
        run_duration_s=(0.2, 0.2, 0.2),
        energy_duration_s=0.02,
        envelope_reserve_n=(1750.0,),
        envelope_bandwidth_hz=(5.0,),
        reserve_n=2000.0,
    )
    s, ref = s1_depth.run(cfg, p).summary(), small.summary()
    assert s["tension_n"] == 3600.0
    assert s["k_cable_n_per_m"] == pytest.approx(2 * ref["k_cable_n_per_m"], rel=1e-3)
    assert s["delta0_mm"] == pytest.approx(1e3 * 2000.0 / 3e5)
    assert s["span_m"] == ref["span_m"]


@pytest.mark.parametrize(
    ("kwargs", "field"),
    [
        ({"reserve_n": -1.0}, "reserve_n"),
        ({"bandwidth_hz": float("nan")}, "bandwidth_hz"),
        ({"dt_s": 1.0}, "dt_s"),
        ({"run_duration_s": (1.0, 2.0)}, "run_duration_s"),
        ({"envelope_reserve_n": ()}, "envelope_reserve_n"),
        ({"carriage_damping_ratio": "0.25"}, "carriage_damping_ratio"),
    ],
)
def test_study_config_bad_input(kwargs, field):
    with pytest.raises(ParameterError, match=field):
        s1_depth.Config(**kwargs)


def test_study_run_bad_input():
    with pytest.raises(ParameterError, match="config"):
        s1_depth.run(config={"reserve_n": 1600.0})  # type: ignore[arg-type]
    with pytest.raises(ParameterError, match="params"):
        s1_depth.run(SMALL, params={"draft_n": 1800.0})  # type: ignore[arg-type]


def test_study_seed_validated():
    with pytest.raises(ParameterError, match="seed"):
        s1_depth.run(SMALL, seed=-1)


# --- boundary validation (issue 13: the fuzz gaps of envelope) ----------------------------


@pytest.mark.parametrize("bad", [np.array([]), np.ones((2, 3, 4))])
def test_envelope_duration_must_be_one_number(bad) -> None:
    with pytest.raises(ParameterError, match="duration_s: expected a single number"):
        dc.envelope([2000.0], [2.0], duration_s=bad)
