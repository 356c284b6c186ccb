"""The compiled 2-D DEM step is bit-identical to the numpy reference (dem2d._step_loop)."""

from __future__ import annotations

from dataclasses import fields, replace

import numpy as np
import pandas as pd
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ctlib.verification.s3_soil_tool import dem2d as dem
from ctlib.verification.s3_soil_tool import lab2d

pytest.importorskip("numba")

# A small, short bed keeps the whole-run comparisons fast (as in test_s3_dem2d).
TINY = dem.DemConfig(
    bin_length_m=0.12, bed_depth_m=0.05, travel_m=0.05, tool_start_m=0.02, settle_s=0.15
)
STATE = ("pos", "vel", "pos_at_build", "pi", "pj", "keys", "xi")


def _random_state(seed: int, n: int, dense: bool) -> dict:
    """Grains scattered in the bin (overlapping each other and the walls when ``dense``)."""
    rng = np.random.default_rng(seed)
    cfg = dem.DemConfig()
    r = rng.uniform(cfg.radius_min_m, cfg.radius_max_m, n)
    if dense:  # a heap: many contacts, grains through the bottom and the two end walls
        x = rng.uniform(-0.002, cfg.bin_length_m + 0.002, n)
        z = rng.uniform(-0.002, 0.06, n)
    else:  # a dilute gas high above the floor: no contact at all
        x = np.linspace(0.02, cfg.bin_length_m - 0.02, n)
        z = 0.2 + 0.03 * (np.arange(n) % 2)
    vel = rng.normal(0.0, 0.3, (n, 2))
    return {"x": x, "z": z, "r": r, "vel": vel, "cfg": cfg}


def _pair(state: dict, friction: float, tool_x: float | None, tip_z: float):
    """Two identical simulations, the reference (kernel off) and the compiled one."""
    sims = []
    for kernel in (None, dem._step_compiled()):
        sim = dem._Sim(state["x"], state["z"], state["r"], state["cfg"], friction)
        sim.vel[:] = state["vel"]
        sim.tool_x = tool_x
        sim.tool_tip_z = tip_z
        sim.kernel = kernel
        sims.append(sim)
    return sims


def _assert_same(ref: dem._Sim, fast: dem._Sim, where: str) -> None:
    for name in STATE:
        a, b = getattr(ref, name), getattr(fast, name)
        assert a.dtype == b.dtype and a.shape == b.shape, f"{name} at {where}"
        np.testing.assert_array_equal(a, b, err_msg=f"{name} at {where}")
    assert ref.tool_x == fast.tool_x


def test_the_kernel_is_compiled_and_used_by_default():
    assert dem._step_compiled() is not None
    sim = dem._Sim(np.array([0.05]), np.array([0.05]), np.array([4e-3]), TINY, 0.5)
    assert sim.kernel is dem._step_compiled()


@pytest.mark.parametrize("seed", range(5))
@pytest.mark.parametrize(
    ("tool", "damping"),
    [("in", 0.0), ("out", 0.0), ("none", 5.0), ("in", 5.0)],
)
def test_random_beds_step_after_step_are_bit_identical(seed, tool, damping):
    """Many steps (contacts open, persist, slip and close; the history carries over the
    rebuilds of the neighbour list), the blade in the bed, beyond it, or absent."""
    state = _random_state(seed, 160, dense=True)
    tool_x = {"in": 0.06, "out": 0.5, "none": None}[tool]
    friction = float(np.random.default_rng(seed).uniform(0.0, 1.0))
    ref, fast = _pair(state, friction, tool_x, tip_z=0.02)
    rebuilds = 0
    tool_seen = 0
    for k in range(400):
        before = ref.pi
        f_ref = ref.step(damping)
        f_fast = fast.step(damping)
        assert f_ref == f_fast, f"tool force at step {k}"
        tool_seen += f_ref != 0.0
        rebuilds += ref.pi is not before
        _assert_same(ref, fast, f"step {k}")
    assert ref.keys.size > 0  # the history was exercised
    assert rebuilds > 0  # so were the rebuilds of the list
    if tool == "in":
        assert tool_seen > 0
    else:
        assert tool_seen == 0


@pytest.mark.parametrize("seed", range(4))
def test_forces_alone_are_bit_identical(seed):
    """``forces`` without the integration: the force array, tool force and the history."""
    state = _random_state(seed, 120, dense=True)
    ref, fast = _pair(state, 0.5, 0.05, tip_z=0.01)
    for k in range(30):
        f_ref, fx_ref = ref.forces(2.0)
        f_fast, fx_fast = fast.forces(2.0)
        np.testing.assert_array_equal(f_ref, f_fast, err_msg=f"forces at call {k}")
        assert fx_ref == fx_fast
        _assert_same(ref, fast, f"call {k}")
        # move the grains so the contacts change between calls (the same move in both)
        for sim in (ref, fast):
            sim.pos += 1e-4 * sim.vel
            sim.tool_x += 2e-4


def test_no_contacts_gives_gravity_alone():
    state = _random_state(3, 30, dense=False)
    state["vel"][:] = 0.0  # the grains fall together and never meet
    ref, fast = _pair(state, 0.5, None, tip_z=0.0)
    for k in range(50):
        assert ref.step() == fast.step() == 0.0
        _assert_same(ref, fast, f"step {k}")
        assert fast.keys.size == 0
    f, fx = fast.forces()
    np.testing.assert_array_equal(f[:, 0], 0.0)
    np.testing.assert_array_equal(f[:, 1], -fast.m * dem.G_M_PER_S2)
    assert fx == 0.0


@settings(max_examples=15)
@given(
    seed=st.integers(0, 2**32 - 1),
    n=st.integers(2, 80),
    friction=st.floats(0.0, 2.0),
    tool_x=st.floats(-0.01, 0.25),
    tip_z=st.floats(0.0, 0.06),
    damping=st.sampled_from([0.0, 5.0]),
)
def test_property_any_small_bed_is_bit_identical(seed, n, friction, tool_x, tip_z, damping):
    state = _random_state(seed, n, dense=True)
    ref, fast = _pair(state, friction, tool_x, tip_z)
    for k in range(60):
        assert ref.step(damping) == fast.step(damping), f"tool force at step {k}"
    _assert_same(ref, fast, "the end")


@pytest.mark.parametrize(("offset", "friction"), [(0.0, 0.5), (0.8, 0.5), (1.5, 1.2)])
def test_collide_pair_is_identical_with_the_kernel_off(monkeypatch, offset, friction):
    fast = dem.collide_pair(0.5, friction=friction, offset=offset)
    monkeypatch.setattr(dem, "_step_compiled", lambda: None)
    ref = dem.collide_pair(0.5, friction=friction, offset=offset)
    for a, b in zip(ref, fast, strict=True):
        np.testing.assert_array_equal(a, b)


def _assert_cut_equal(a: dem.CutResult, b: dem.CutResult) -> None:
    for fld in fields(dem.CutResult):
        np.testing.assert_array_equal(getattr(a, fld.name), getattr(b, fld.name), fld.name)


@pytest.fixture
def fresh_caches():
    """The bed and the passes are cached per process: compute them anew, and leave no run of
    the reference path behind for the other tests."""
    dem._packed.cache_clear()
    dem._cut.cache_clear()
    yield
    dem._packed.cache_clear()
    dem._cut.cache_clear()


def test_pack_and_cut_are_identical_with_the_kernel_off(monkeypatch, fresh_caches):
    cfg = replace(TINY, friction=0.7)
    fast_bed = dem.pack_bed(cfg, 11)
    fast_cut = dem.cut(0.03, None, cfg, 11)
    dem._packed.cache_clear()
    dem._cut.cache_clear()
    monkeypatch.setattr(dem, "_step_compiled", lambda: None)
    ref_bed = dem.pack_bed(cfg, 11)
    ref_cut = dem.cut(0.03, None, cfg, 11)
    for name in ("x_m", "z_m", "radius_m"):
        np.testing.assert_array_equal(getattr(ref_bed, name), getattr(fast_bed, name), name)
    _assert_cut_equal(ref_cut, fast_cut)
    assert np.count_nonzero(ref_cut.force_n_per_m) > 0  # the blade did work


def test_lab2d_run_is_identical_with_the_kernel_off(monkeypatch, fresh_caches):
    # deep enough for the lab depths (to 6 cm), short enough to run twice
    cfg = lab2d.Config(dem=replace(TINY, bin_length_m=0.14, bed_depth_m=0.08))
    fast = lab2d.run(cfg)
    dem._packed.cache_clear()
    dem._cut.cache_clear()
    monkeypatch.setattr(dem, "_step_compiled", lambda: None)
    ref = lab2d.run(cfg)
    pd.testing.assert_frame_equal(ref.sweep, fast.sweep, check_exact=True)
    assert ref.runs.keys() == fast.runs.keys()
    for depth in ref.runs:
        _assert_cut_equal(ref.runs[depth], fast.runs[depth])
    assert ref.summary() == fast.summary()
