"""S3 at the study's scale (ctlib.verification.s3_soil_tool): validation cases, the D-39 gates
on the reduced bed, the artefact's trends, and bad input."""

from __future__ import annotations

import dataclasses
import json
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from ctlib import cache
from ctlib.errors import ParameterError
from ctlib.verification import s3_soil_tool as s3
from ctlib.verification.s3_soil_tool import engine, study, sweep

ARTEFACT = Path(__file__).resolve().parents[2] / "data" / "dem3d"

#: A tiny bed (about 70 spheres, six short passes) for what does not depend on the bed's size:
#: determinism, what cut_bed computes, the sweep's --jobs.
TINY = dataclasses.replace(
    s3.Config.reduced(),
    bin_length_m=0.07,
    bin_width_m=0.04,
    bed_depth_m=0.03,
    widths_m=(0.01, 0.02),
    depths_m=(0.01, 0.02),
    travel_m=0.02,
    tool_start_m=0.02,
    deposition_s=0.05,
    rest_s=0.02,
)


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
    # Through the disk cache (ctlib.cache, keyed on the library, the data and the config; its
    # round trip is tests/book/test_cache.py's): a second run of the tests reads it.
    cfg, seed = s3.Config.reduced(), s3.DEFAULT_SEED
    return cache.cached(
        "s3_soil_tool.study.run-reduced", lambda: s3.run(cfg, seed), config=(cfg, seed)
    )


@pytest.fixture(scope="module")
def tiny():
    return s3.run(TINY)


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


def test_deterministic_for_a_seed(tiny):
    # The bed's size does not matter: the tiny bed, packed and cut again past the caches.
    cfg = tiny.config
    bed = study._packed.__wrapped__(cfg, s3.DEFAULT_SEED)
    np.testing.assert_array_equal(bed.pos_m, tiny.bed.pos_m)
    np.testing.assert_array_equal(bed.radius_m, tiny.bed.radius_m)
    again = study._cut.__wrapped__(cfg, s3.DEFAULT_SEED, 0.01, 0.02, cfg.friction)
    first = next(r for r in tiny.runs if r.width_m == 0.01 and r.depth_m == 0.02)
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


# The second core: the sweep's passes in a process pool (--jobs).


def test_sweep_jobs_2_gives_the_serial_artefact(tiny, tmp_path):
    # On the tiny bed (the sameness does not depend on the bed's size): --jobs 1 takes the
    # passes of the tiny fixture from the in-process cache (computed serially); --jobs 2
    # recomputes them in two spawned worker processes from the same bed.
    one, two = tmp_path / "one", tmp_path / "two"
    assert sweep.main(["--out", str(one), "--jobs", "1"], config=TINY) == 0
    assert sweep.main(["--out", str(two), "--jobs", "2"], config=TINY) == 0
    timing = ["wall_time_s"]
    a = pd.read_csv(one / "runs.csv").drop(columns=timing)
    b = pd.read_csv(two / "runs.csv").drop(columns=timing)
    pd.testing.assert_frame_equal(a, b, check_exact=True)
    cases = s3.cases(tiny.config)
    assert len(cases) == 6
    np.testing.assert_allclose(b[["width_m", "depth_m", "friction"]].to_numpy(), np.array(cases))
    meta = [json.loads((d / "manifest.json").read_text()) for d in (one, two)]
    assert [m["jobs"] for m in meta] == [1, 2]
    assert all(m["complete"] for m in meta)
    for m in meta:
        m["summary"].pop("wall_time_s")
    assert meta[0]["summary"] == meta[1]["summary"]
    assert meta[0]["config_sha256_16"] == meta[1]["config_sha256_16"] == TINY.digest()
    bed = [pd.read_csv(d / "bed.csv").drop(columns="pack_wall_time_s") for d in (one, two)]
    pd.testing.assert_frame_equal(*bed)


@pytest.mark.parametrize("jobs", ["0", "-1", "999"])
def test_sweep_rejects_a_bad_jobs_count(tmp_path, capsys, jobs):
    assert sweep.main(["--out", str(tmp_path / "x"), "--reduced", "--jobs", jobs]) == 2
    assert "--jobs" in capsys.readouterr().err
    assert not (tmp_path / "x").exists()


def test_sweep_refuses_a_config_that_is_not_one(tmp_path):
    with pytest.raises(ParameterError, match="config"):
        sweep.main(["--out", str(tmp_path / "x")], config={"bin_length_m": 0.07})
    assert not (tmp_path / "x").exists()


def test_cut_bed_is_what_cut_computes(tiny):
    first = tiny.runs[-1]  # the tiny bed: what cut_bed computes does not depend on its size
    again = study.cut_bed(tiny.bed, first.width_m, first.depth_m, first.friction)
    assert again.draft_n == first.draft_n
    assert again.disturbed_area_m2 == first.disturbed_area_m2
    np.testing.assert_array_equal(again.force_n, first.force_n)


# The artefact reader (ctlib.verification.s3_soil_tool.artefact).


def test_artefact_round_trips_a_written_sweep(reduced, tmp_path):
    from ctlib.verification.s3_soil_tool import artefact

    runs = list(reduced.runs)
    sweep._write(tmp_path, reduced.config, reduced.seed, reduced.bed, runs, len(runs), 12.0)
    art = artefact.load(tmp_path)
    assert art.config == reduced.config and art.seed == reduced.seed and art.complete
    s, direct = art.summary(), reduced.summary()
    for key in ("dem_area_ratio", "dem_draft_ratio", "dem_per_area_ratio", "wedge_area_ratio"):
        assert s[key] == pytest.approx(direct[key], rel=1e-5), key
    assert s["n_particles"] == reduced.bed.n_particles
    assert s["bulk_density_kg_per_m3"] == pytest.approx(reduced.bed.bulk_density_kg_per_m3, 1e-5)
    assert s["n_gates_ok"] == sum(study.trends(reduced.frame(), reduced.config).values())
    assert s["wall_time_min"] == pytest.approx(12.0 / 60)
    assert s["config_hash_status"] == "differs from"  # the reduced bed is not Config()
    sn = next(r for r in runs if r.width_m == 0.015 and r.depth_m == 0.02 and r.friction == 0.5)
    assert s["draft_sn_n"] == pytest.approx(sn.draft_n, rel=1e-5)
    assert s["area_sn_cm2"] == pytest.approx(1e4 * sn.disturbed_area_m2, rel=1e-5)
    assert s["n_runs"] == len(runs) and s["n_friction_runs"] == 2
    assert len(art.shown_table()) == len(runs)
    assert set(art.headline()) <= set(s)


def test_artefact_refuses_an_incomplete_or_broken_sweep(reduced, tmp_path):
    from ctlib.errors import DataFileError
    from ctlib.verification.s3_soil_tool import artefact

    runs = list(reduced.runs)
    sweep._write(tmp_path, reduced.config, reduced.seed, reduced.bed, runs[:2], len(runs), 1.0)
    with pytest.raises(DataFileError, match="2 of 6 passes"):
        artefact.load(tmp_path)
    partial = artefact.load(tmp_path, require_complete=False)
    assert not partial.complete and len(partial.frame()) == 2
    with pytest.raises(DataFileError, match="make dem"):
        partial.summary()
    manifest = tmp_path / "manifest.json"
    meta = json.loads(manifest.read_text())
    meta["config"]["no_such_field_m"] = 1.0
    manifest.write_text(json.dumps(meta))
    with pytest.raises(DataFileError, match="no_such_field_m"):
        artefact.load(tmp_path, require_complete=False)
    del meta["config"]["no_such_field_m"]
    meta["config"]["bin_length_m"] = -1.0
    manifest.write_text(json.dumps(meta))
    with pytest.raises(DataFileError, match="bin_length_m"):
        artefact.load(tmp_path, require_complete=False)
    manifest.write_text("{not json")
    with pytest.raises(DataFileError, match="JSON"):
        artefact.load(tmp_path)
    manifest.write_text(json.dumps({"complete": True}))
    with pytest.raises(DataFileError, match="lacks"):
        artefact.load(tmp_path)
    (tmp_path / "bed.csv").unlink()
    with pytest.raises(DataFileError, match=r"bed\.csv"):
        artefact.load(tmp_path)


def test_artefact_runs_table_needs_its_columns(reduced, tmp_path):
    from ctlib.errors import DataFileError
    from ctlib.verification.s3_soil_tool import artefact

    runs = list(reduced.runs)
    sweep._write(tmp_path, reduced.config, reduced.seed, reduced.bed, runs, len(runs), 1.0)
    table = pd.read_csv(tmp_path / "runs.csv").drop(columns="dem_draft_n")
    table.to_csv(tmp_path / "runs.csv", index=False)
    with pytest.raises(DataFileError, match="dem_draft_n"):
        artefact.load(tmp_path)


def test_the_bundled_artefact_reads_back_consistently():
    """The stored sweep: its summary is its own tables, whatever numbers it holds."""
    from ctlib.verification.s3_soil_tool import artefact

    if not (ARTEFACT / "manifest.json").exists():
        pytest.skip("no artefact in data/dem3d")
    meta = json.loads((ARTEFACT / "manifest.json").read_text())
    if not meta["complete"]:
        pytest.skip(f"artefact holds {meta['runs_done']} of {meta['runs_planned']} passes")
    art = artefact.load()
    s = art.summary()
    bed = pd.read_csv(ARTEFACT / "bed.csv").iloc[0]
    runs = pd.read_csv(ARTEFACT / "runs.csv")
    assert s["n_particles"] == bed["n_particles"]
    assert s["bulk_density_kg_per_m3"] == bed["bulk_density_kg_per_m3"]
    assert s["n_runs"] == len(runs) == len(s3.cases(art.config))
    assert s["seed"] == meta["seed"] == s3.DEFAULT_SEED
    assert s["wall_time_min"] == pytest.approx(meta["wall_time_s"] / 60)
    default = s3.Config().digest()
    assert s["config_hash_status"] == (
        "equals" if meta["config_sha256_16"] == default else "differs from"
    )
    assert s["n_gates_ok"] == sum(study.trends(runs, art.config).values())
    assert s["draft_dw_n"] == runs["dem_draft_n"].max()
    # the reconstructed configuration is the one the manifest hashed (before or after the
    # gravity field entered the digest)
    assert (
        art.config.digest() == meta["config_sha256_16"] or "gravity_m_per_s2" not in meta["config"]
    )


def test_design_count_of_spheres_is_the_mean_sphere_volume_fill():
    from ctlib.verification.s3_soil_tool import artefact

    cfg = s3.Config()
    rng = np.random.default_rng(7)
    r = rng.uniform(cfg.radius_min_m, cfg.radius_max_m, 2_000_000)
    mean_vol = np.mean(4 / 3 * np.pi * r**3)
    volume = cfg.bin_length_m * cfg.bin_width_m * cfg.bed_depth_m
    expected = cfg.solid_fraction_target * volume / mean_vol
    assert artefact._target_count(cfg) == pytest.approx(expected, rel=1e-3)


def test_engine_comparison_reads_the_prototype_table():
    from ctlib.data import read_table
    from ctlib.verification.s3_soil_tool import artefact

    table = artefact.engine_comparison()
    raw = read_table(artefact.PROTOTYPES_FILE)
    assert len(table) == len(raw) == 2
    ratios = artefact.engine_summary()
    assert ratios["kernel_over_kratos_wall_ratio"] == pytest.approx(
        raw["rain_particle_steps_per_wall_s"].iloc[1]
        / raw["rain_particle_steps_per_wall_s"].iloc[0]
    )
    assert ratios["kernel_over_kratos_cpu_ratio"] > 1


def test_validation_summary_is_its_frame():
    from ctlib.verification.s3_soil_tool import artefact

    cfg = s3.Config()
    frame = artefact.validation_frame(cfg)
    summary = artefact.validation_summary(cfg)
    assert len(frame) == len(artefact.IMPACT_CASES)
    assert (frame["restitution_error"].abs() < 0.02).all()
    assert summary["impact_spec_max_restitution_error"] == pytest.approx(
        frame["restitution_error"].abs().max()
    )
    fine = frame[frame["dt_us"] < frame["dt_us"].max()]
    assert (fine["contact_time_error_pct"].abs() < 1.0).all()
    assert summary["impact_radius_mm"] == 1e3 * artefact.IMPACT_RADIUS_M


def test_chapter_summary_joins_the_3d_artefact_and_the_2d_slice():
    from ctlib.verification.s3_soil_tool import artefact, lab2d

    if not (ARTEFACT / "manifest.json").exists():
        pytest.skip("no artefact in data/dem3d")
    art = artefact.load()
    # the book's call (the audit and chapter 16): one computation per library version
    slice2d = cache.study(lab2d.run, lab2d.Config.with_dem(), seed=lab2d.DEFAULT_SEED)
    out = artefact.chapter_summary(art, slice2d)
    s2 = slice2d.summary()
    assert out["slice2d_n_particles"] == s2["n_particles"]
    assert out["n_particles"] == art.summary()["n_particles"] != s2["n_particles"]
    assert out["wedge_40_kn"] == s2["wedge_40_kn"] and out["crossing_cm"] == s2["crossing_cm"]


def test_a_signal_during_the_kernel_stops_the_run_cleanly():
    # A raising signal handler used to crash the interpreter (segmentation fault) when it
    # fired while the compiled kernel handed back its results; now it is delivered after.
    import signal
    import subprocess
    import sys

    code = (
        "import signal\n"
        "from ctlib.verification.s3_soil_tool import study\n"
        "class Stop(Exception): pass\n"
        "def stop(*_): raise Stop()\n"
        "signal.signal(signal.SIGALRM, stop)\n"
        "signal.setitimer(signal.ITIMER_REAL, 0.5)\n"
        "try:\n"
        "    study.pack_bed(study.Config.reduced(), 7)\n"
        "    print('finished')\n"
        "except Stop:\n"
        "    print('stopped')\n"
    )
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, (proc.returncode, proc.stderr[-500:])
    assert proc.stdout.strip() in {"stopped", "finished"}
    assert signal.getsignal(signal.SIGALRM) is not None
