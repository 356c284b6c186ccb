"""S3 at the study's scale (ctlib.verification.s3_soil_tool): validation cases, the D-39 gates
on the reduced bed, the artefact's trends, and bad input."""

from __future__ import annotations

import dataclasses
import json
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from ctlib.errors import ParameterError
from ctlib.verification import s3_soil_tool as s3
from ctlib.verification.s3_soil_tool import engine, study, sweep

ARTEFACT = Path(__file__).resolve().parents[2] / "data" / "dem3d"


# Validation case 1: a sphere's Hertz impact on a wall.


def test_elastic_contact_time_matches_hertz():
    cfg = s3.Config()
    t_c = study.hertz_contact_time_s(cfg, 4e-3, 0.5)
    fine = study.wall_impact(cfg, 4e-3, 0.5, restitution=1.0, dt_s=t_c / 200)
    assert fine["contact_time_s"] == pytest.approx(t_c, rel=0.01)
    assert fine["restitution"] == pytest.approx(1.0, abs=0.005)
    # At the spec's time step (about 16 steps per contact) the duration is resolved to a step.
    coarse = study.wall_impact(cfg, 4e-3, 0.5, restitution=1.0)
    assert coarse["contact_time_s"] == pytest.approx(t_c, abs=1.5 * cfg.time_step_s())


def test_dimensionless_hertz_duration():
    # Elastic: tau = 2 (5/4)^{2/5} * int_0^1 du / sqrt(1 - u^{5/2}) = 3.2181.
    assert engine.contact_solution(0.0) == pytest.approx((1.0, 3.2181), abs=2e-4)


@pytest.mark.parametrize("asked", [0.3, 0.5, 0.8])
@pytest.mark.parametrize("speed", [0.1, 0.5, 1.0])
def test_effective_restitution_equals_the_asked_value(asked, speed):
    cfg = s3.Config()
    res = study.wall_impact(cfg, 4e-3, speed, restitution=asked)
    assert res["restitution"] == pytest.approx(asked, abs=0.02)
    assert res["contact_time_s"] == pytest.approx(
        res["damped_contact_time_s"], abs=1.5 * cfg.time_step_s()
    )


def test_damping_calibration_round_trips_and_is_monotone():
    c = [engine.damping_for_restitution(e) for e in (0.2, 0.3, 0.6, 0.9)]
    assert np.all(np.diff(c) < 0)
    assert engine.restitution_for_damping(c[1]) == pytest.approx(0.3, abs=1e-8)
    # The textbook formula 2 sqrt(5/6) ln e / sqrt(ln^2 e + pi^2) under-damps this clipped law.
    ln_e = np.log(0.3)
    textbook = -2 * np.sqrt(5 / 6) * ln_e / np.sqrt(ln_e**2 + np.pi**2)
    assert engine.restitution_for_damping(textbook) > 0.32


def test_time_step_is_a_fifth_of_rayleigh():
    assert s3.Config().time_step_s() == pytest.approx(2.79e-5, rel=0.01)


# Validation case 2 and the gates, on the reduced bed.


@pytest.fixture(scope="module")
def reduced():
    return s3.run(s3.Config.reduced())


def test_reduced_bed_packs_near_the_spec_density(reduced):
    bed = reduced.bed
    assert 700 < bed.n_particles < 1200
    # The small bin has relatively more wall and rough surface than the spec's: its core
    # packs as the spec's bed does (0.613, +-3 %), the whole bin slightly looser.
    assert bed.core_solid_fraction() == pytest.approx(0.613, rel=0.04)
    assert 1450 < bed.bulk_density_kg_per_m3 < 1700
    assert np.all(bed.pos_m[:, 2] <= reduced.config.bed_depth_m + 1e-3)


def test_reduced_gates(reduced):
    gates = study.trends(reduced.frame(), reduced.config)
    assert gates == {
        "rises_with_depth": True,
        "rises_with_width": True,
        "rises_with_friction": True,
        "above_cohesionless_wedge": True,
        "narrow_disturbs_less": True,
    }


def test_reduced_summary_and_frame(reduced):
    frame = reduced.frame()
    assert len(frame) == len(s3.cases(reduced.config)) == 6
    assert {"dem_draft_n", "wedge_draft_n", "dem_disturbed_area_m2"} <= set(frame.columns)
    summary = reduced.summary()
    assert summary["seed"] == s3.DEFAULT_SEED
    assert summary["dem_area_ratio"] > 1.0
    assert 0.0 < summary["dem_draft_ratio"] < 1.0


def test_deterministic_for_a_seed(reduced):
    cfg = reduced.config
    again = study._cut.__wrapped__(cfg, s3.DEFAULT_SEED, 0.015, 0.02, cfg.friction)
    first = next(r for r in reduced.runs if r.width_m == 0.015 and r.depth_m == 0.02)
    assert again.draft_n == first.draft_n
    assert again.disturbed_area_m2 == first.disturbed_area_m2


def test_reduced_agrees_with_the_artefact_trends(reduced):
    manifest = ARTEFACT / "manifest.json"
    if not manifest.exists():
        pytest.skip("no artefact in data/dem3d")
    meta = json.loads(manifest.read_text())
    if not meta["complete"]:
        pytest.skip(f"artefact holds {meta['runs_done']} of {meta['runs_planned']} passes")
    runs = pd.read_csv(ARTEFACT / "runs.csv")
    full = study.trends(runs, s3.Config())
    small = study.trends(reduced.frame(), reduced.config)
    assert full == small
    assert meta["config_sha256_16"] == s3.Config().digest()


# The sweep CLI.


def test_sweep_refuses_to_overwrite(tmp_path, capsys):
    (tmp_path / "manifest.json").write_text("{}")
    assert sweep.main(["--out", str(tmp_path), "--reduced"]) == 2
    assert "--force" in capsys.readouterr().err
    assert (tmp_path / "manifest.json").read_text() == "{}"


def test_sweep_artefact_says_what_it_holds(reduced, tmp_path):
    cfg, bed, runs = reduced.config, reduced.bed, list(reduced.runs)
    sweep._write(tmp_path, cfg, reduced.seed, bed, runs[:2], len(runs), 1.0)
    meta = json.loads((tmp_path / "manifest.json").read_text())
    assert (meta["complete"], meta["runs_done"], meta["runs_planned"]) == (False, 2, 6)
    assert "summary" not in meta
    assert len(pd.read_csv(tmp_path / "runs.csv")) == 2
    sweep._write(tmp_path, cfg, reduced.seed, bed, runs, len(runs), 1.0)
    meta = json.loads((tmp_path / "manifest.json").read_text())
    assert meta["complete"] and meta["seed"] == s3.DEFAULT_SEED
    assert meta["config_sha256_16"] == cfg.digest() != s3.Config().digest()
    assert meta["summary"]["rises_with_depth"] is True
    assert meta["engine_version"].startswith("numba ")
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted(sweep.FILES)
    assert all((tmp_path / f).stat().st_mode & 0o044 for f in sweep.FILES)
    frame = pd.read_csv(tmp_path / "runs.csv")
    assert frame["dem_draft_n"].to_numpy() == pytest.approx(
        reduced.frame()["dem_draft_n"], rel=1e-5
    )


# Bad input.


@pytest.mark.parametrize(
    ("field", "value"),
    [
        ("bin_length_m", -0.3),
        ("radius_max_m", 1e-3),
        ("restitution", 1.5),
        ("friction", float("nan")),
        ("widths_m", (0.015, 0.5)),
        ("depths_m", (0.2,)),
        ("travel_m", 0.5),
        ("dt_factor", 0.9),
    ],
)
def test_config_rejects_bad_values(field, value):
    with pytest.raises(ParameterError, match=field):
        dataclasses.replace(s3.Config(), **{field: value})


def test_bad_calls():
    with pytest.raises(ParameterError, match="seed"):
        s3.pack_bed(s3.Config.reduced(), seed=-1)
    with pytest.raises(ParameterError, match="config"):
        s3.run(config={"bin_length_m": 0.3})
    with pytest.raises(ParameterError, match="depth_m"):
        s3.cut(0.03, 0.09, config=s3.Config.reduced())
    with pytest.raises(ParameterError, match="speed_m_per_s"):
        study.wall_impact(speed_m_per_s=0.0)


# Gravity: the book's one constant, in the configuration and in the stored artefact.


def test_gravity_is_the_books_constant_and_the_artefacts():
    from ctlib.constants import GRAVITY_M_S2

    cfg = s3.Config()
    assert cfg.gravity_m_per_s2 == GRAVITY_M_S2
    manifest = ARTEFACT / "manifest.json"
    if manifest.exists():
        meta = json.loads(manifest.read_text())
        assert meta["config"]["gravity_m_per_s2"] == GRAVITY_M_S2
        assert meta["config_sha256_16"] == cfg.digest()


def test_another_gravity_changes_the_digest_and_is_validated():
    assert s3.Config(gravity_m_per_s2=9.81).digest() != s3.Config().digest()
    with pytest.raises(ParameterError, match="gravity_m_per_s2"):
        s3.Config(gravity_m_per_s2=-1.0)


def test_the_engine_runs_at_the_configured_gravity():
    cfg = s3.Config.reduced()
    pos = np.array([[0.05, 0.03, 0.02]])
    rad = np.array([4e-3])
    st = engine.State(pos, rad, 2650.0, (0.14, 0.075, 0.1), cfg.material(0.5), 1e-5, 1e-3, 5.0)
    assert st.gravity == 5.0
    st.run(100, 100)
    # free fall for 1 ms at 5 m/s²: v = g t
    assert st.vel[0, 2] == pytest.approx(-5.0 * 100 * 1e-5, rel=1e-6)
