"""Tests of the 2-D soft-disk DEM (S3): contact physics, determinism, trends on a tiny bed."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from ctlib import cache
from ctlib.errors import ParameterError
from ctlib.verification.s3_soil_tool import dem2d as dem

# A tiny, short bed keeps the tests fast; the chapter runs the default configuration.
TINY = dem.DemConfig(
    bin_length_m=0.12, bed_depth_m=0.05, travel_m=0.05, tool_start_m=0.02, settle_s=0.15
)
# A smaller one still (about 25 grains, a short settle) for determinism, which does not
# depend on the bed's size.
SPECK = dem.DemConfig(
    bin_length_m=0.08, bed_depth_m=0.04, travel_m=0.02, tool_start_m=0.02, settle_s=0.05
)


def test_head_on_collision_conserves_momentum_and_dissipates() -> None:
    m, before, after = dem.collide_pair(0.5, restitution=0.3)
    p0 = (m[:, None] * before).sum(axis=0)
    p1 = (m[:, None] * after).sum(axis=0)
    np.testing.assert_allclose(p1, p0, atol=1e-12)
    ke0 = 0.5 * (m * (before**2).sum(axis=1)).sum()
    ke1 = 0.5 * (m * (after**2).sum(axis=1)).sum()
    assert ke1 < ke0
    e = (after[1, 0] - after[0, 0]) / 0.5
    # one contact depends on the phase at which it starts within a time step
    assert 0.25 < e < 0.35


@pytest.mark.parametrize("restitution", [0.3, 0.5, 0.8])
def test_effective_restitution_equals_the_asked_value(restitution) -> None:
    """Calibrated damping (issue 13): with the textbook dashpot the no-tension clamp gave about
    0.40 for 0.3 asked. Averaged over contact phases (12 approach speeds), the rebound speed
    ratio is the asked restitution within 0.02."""
    speeds = np.linspace(0.3, 0.7, 12)
    ratios = []
    for v in speeds:
        _, _, after = dem.collide_pair(float(v), restitution=restitution)
        ratios.append((after[1, 0] - after[0, 0]) / v)
    assert np.mean(ratios) == pytest.approx(restitution, abs=0.02)
    assert np.ptp(ratios) < 0.1  # the spread over phases stays small


def test_nearly_elastic_collision_keeps_energy() -> None:
    m, before, after = dem.collide_pair(0.5, restitution=0.999)
    ke0 = 0.5 * (m * (before**2).sum(axis=1)).sum()
    ke1 = 0.5 * (m * (after**2).sum(axis=1)).sum()
    assert ke1 == pytest.approx(ke0, rel=0.01)
    # Equal masses, head-on: velocities exchange.
    assert after[0, 0] == pytest.approx(0.0, abs=0.01)
    assert after[1, 0] == pytest.approx(0.5, rel=0.01)


def test_oblique_collision_momentum_and_friction_loss() -> None:
    m, before, after = dem.collide_pair(0.5, restitution=0.9, friction=0.5, offset=0.8)
    np.testing.assert_allclose(
        (m[:, None] * after).sum(0), (m[:, None] * before).sum(0), atol=1e-12
    )
    ke0 = 0.5 * (m * (before**2).sum(axis=1)).sum()
    ke1 = 0.5 * (m * (after**2).sum(axis=1)).sum()
    assert ke1 < ke0


def test_bed_is_deterministic_and_seed_dependent() -> None:
    a = dem.pack_bed(SPECK, seed=7)
    dem._packed.cache_clear()
    b = dem.pack_bed(SPECK, seed=7)
    assert a is not b
    np.testing.assert_array_equal(a.x_m, b.x_m)
    np.testing.assert_array_equal(a.z_m, b.z_m)
    np.testing.assert_array_equal(a.radius_m, b.radius_m)
    c = dem.pack_bed(SPECK, seed=8)
    assert not np.array_equal(a.radius_m, c.radius_m)


def test_bed_packs_to_field_bulk_density() -> None:
    # s3_bulk_density: paper 1625 kg/m3, ledger tolerance ±3 % (the chapter's bed, ~1.5 s).
    bed = dem.pack_bed()
    assert bed.n_particles > 250
    assert bed.bulk_density_kg_per_m3 == pytest.approx(1625.0, rel=0.03)
    assert (bed.z_m + bed.radius_m <= bed.config.bed_depth_m + 1e-3).all()
    assert (bed.z_m > 0).all()


def test_cut_is_deterministic_and_draft_rises_with_depth_and_friction() -> None:
    shallow = dem.cut(0.015, config=TINY)
    deep = dem.cut(0.03, config=TINY)
    grippy = dem.cut(0.03, friction=0.8, config=TINY)
    # determinism does not depend on the bed's size: recomputed on the smaller bed
    first = dem.cut(0.02, config=SPECK)
    dem._cut.cache_clear()
    again = dem.cut(0.02, config=SPECK)
    assert again is not first
    assert again.draft_n_per_m == first.draft_n_per_m
    assert again.disturbed_depth_m == first.disturbed_depth_m
    np.testing.assert_array_equal(again.force_n_per_m, first.force_n_per_m)
    assert deep.draft_n_per_m > shallow.draft_n_per_m > 0
    assert grippy.draft_n_per_m > deep.draft_n_per_m
    assert deep.disturbed_depth_m > shallow.disturbed_depth_m > 0
    # Plane strain: draft and disturbed section scale with the tool width.
    assert deep.draft_n(0.03) == pytest.approx(2 * deep.draft_n(0.015))


def test_sweep_trends_and_ratios_on_tiny_bed() -> None:
    cfg = replace(TINY, bed_depth_m=0.08, bin_length_m=0.16, travel_m=0.06)
    # through the disk cache (ctlib.cache; its round trip is tests/book/test_cache.py's)
    sweep = cache.cached("s3_soil_tool.dem2d.lab_sweep", lambda: dem.lab_sweep(cfg), config=cfg)
    assert len(sweep) == 11
    gates = dem.trends(sweep)
    assert gates["rises_with_depth"] and gates["rises_with_width"]
    assert gates["above_cohesionless_wedge"] and gates["narrow_disturbs_less"]
    ratios = dem.tilth_comparison(sweep)
    assert ratios["wedge_area_ratio"] == pytest.approx(9.0)
    assert ratios["dem_area_ratio"] > 1.0


@pytest.mark.parametrize(
    ("call", "field"),
    [
        (lambda: dem.cut(0.0, config=TINY), "depth_m"),
        (lambda: dem.cut(0.049, config=TINY), "depth_m"),
        (lambda: dem.cut(0.02, friction=-0.1, config=TINY), "friction"),
        (lambda: dem.pack_bed(TINY, seed=-1), "seed"),
        (lambda: dem.pack_bed(TINY, seed=1.5), "seed"),
        (lambda: dem.DemConfig(restitution=0.0), "restitution"),
        (lambda: dem.DemConfig(travel_m=0.5), "travel_m"),
        (lambda: dem.DemConfig(radius_min_m=6e-3), "radius_max_m"),
        (lambda: dem.collide_pair(-1.0), "speed_m_per_s"),
    ],
)
def test_bad_input(call, field: str) -> None:
    with pytest.raises(ParameterError, match=field):
        call()


# --- boundary validation (issue 13: the fuzz gaps of collide_pair) ------------------------


@pytest.mark.parametrize("arg", ["speed_m_per_s", "restitution", "friction", "offset", "radius_m"])
@pytest.mark.parametrize("bad", [np.array([]), np.ones((2, 3, 4)), "abc", None, float("nan")])
def test_collide_pair_takes_one_number_per_argument(arg, bad) -> None:
    kwargs = {"speed_m_per_s": 0.5, arg: bad}
    with pytest.raises(ParameterError, match=arg):
        dem.collide_pair(**kwargs)


@pytest.mark.parametrize("radius_m", [0.0, 1e-3, 6e-3, -1.0, 1e300])
def test_collide_pair_radius_inside_the_grain_range(radius_m) -> None:
    """A zero radius gave a NaN (zero mass); the DEM's time step is set for its grain range."""
    with pytest.raises(ParameterError, match=r"radius_m: .*\[0\.0035, 0\.005\] m"):
        dem.collide_pair(0.5, radius_m=radius_m)
    with pytest.raises(ParameterError, match="radius_m: got inf"):
        dem.collide_pair(0.5, radius_m=float("inf"))


def test_collide_pair_work_and_speed_limits() -> None:
    with pytest.raises(ParameterError, match=r"speed_m_per_s: value 0\.001 m/s needs \d+ time"):
        dem.collide_pair(1e-3)
    with pytest.raises(ParameterError, match=r"speed_m_per_s: value 3 m/s .*\(0, 2\]"):
        dem.collide_pair(3.0)
    with pytest.raises(ParameterError, match="config: expected a DemConfig"):
        dem.collide_pair(0.5, config={"restitution": 0.3})


def test_collide_pair_wide_offset_and_large_grain_still_collide() -> None:
    """The pair is always in the contact list and the run lasts until the grains touch: before,
    a grain of radius 5 mm, or an offset above ~1.4 radii, passed its neighbour untouched."""
    for kwargs in ({"offset": 1.8}, {"radius_m": 5e-3}):
        m, before, after = dem.collide_pair(0.5, restitution=0.9, **kwargs)
        assert after[1, 0] > 0.05  # the struck grain moves
        np.testing.assert_allclose(
            (m[:, None] * after).sum(0), (m[:, None] * before).sum(0), atol=1e-12
        )
