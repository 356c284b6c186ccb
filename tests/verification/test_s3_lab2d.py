"""The chapter's 2-D S3 study face: Config, run, Result.summary/frame (lab2d)."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from ctlib import cache, params
from ctlib.errors import ParameterError
from ctlib.verification.s3_soil_tool import dem2d, lab2d, wedge

#: A small 2-D bed (about 60 grains, short passes; every lab depth fits) for what does not
#: depend on the bed's size: what run wires together, and the field wedge's knobs.
SMALL_DEM = dem2d.DemConfig(
    bin_length_m=0.08, bed_depth_m=0.08, travel_m=0.02, tool_start_m=0.02, settle_s=0.05
)


@pytest.fixture(scope="module")
def result() -> lab2d.Result:
    # The chapter's study, read as the audit and chapter 16 read it (ctlib.cache.study, the
    # same call): one computation per library version for the book and the tests.
    return cache.study(lab2d.run, lab2d.Config.with_dem(), seed=lab2d.DEFAULT_SEED)


@pytest.fixture(scope="module")
def small() -> lab2d.Result:
    return lab2d.run(lab2d.Config(dem=SMALL_DEM))


def test_summary_equals_the_underlying_calls(result):
    assert result.config == lab2d.Config() and result.seed == dem2d.DEFAULT_SEED
    assert result.bed.config == dem2d.DemConfig()
    s = result.summary()
    tilth = dem2d.tilth_comparison(result.frame())
    assert s["n_particles"] == result.bed.n_particles
    assert s["bulk_density_kg_per_m3"] == result.bed.bulk_density_kg_per_m3
    for key, value in tilth.items():
        assert s[key] == value
    field_n = wedge.draft_n(0.40, wedge.FIELD_TINE_WIDTH_M, cohesion_pa=wedge.FIELD_COHESION_PA)
    assert s["wedge_40_kn"] == pytest.approx(float(field_n) / 1e3, rel=1e-12)
    assert s["d497_kn"] == pytest.approx(params.reference().draft_n / 1e3)
    assert s["n_gates_ok"] == s["n_gates"] == 5
    assert s["scale_cube_ratio"] == pytest.approx(s["scale_ratio"] ** 3)


def test_run_is_the_underlying_calls(small):
    # run wires the bed, the lab sweep and the passes of dem2d (the bed's size does not matter)
    cfg = small.config.dem
    assert small.bed is dem2d.pack_bed(cfg)
    pd.testing.assert_frame_equal(small.frame(), dem2d.lab_sweep(cfg), check_exact=True)
    assert sorted(small.runs) == sorted(dem2d.LAB_DEPTHS_M)
    assert all(small.runs[d] is dem2d.cut(d, config=cfg) for d in dem2d.LAB_DEPTHS_M)
    assert small.seed == lab2d.DEFAULT_SEED == dem2d.DEFAULT_SEED
    assert small.d497_draft_n == params.reference().draft_n
    s = small.summary()
    assert s["n_particles"] == dem2d.pack_bed(cfg).n_particles
    for key, value in dem2d.tilth_comparison(dem2d.lab_sweep(cfg)).items():
        assert s[key] == value


def test_summary_units_and_counts(result):
    s = result.summary()
    assert s["bin_length_cm"] == pytest.approx(100 * dem2d.DemConfig().bin_length_m)
    assert s["dt_us"] == pytest.approx(1e6 * dem2d.DemConfig().time_step_s())
    assert s["n_tools"] == len(result.base()) == 9
    assert isinstance(s["below_field_widths"], str)
    # the cohesive field curve crosses the D497 draft inside the curve's depth range
    assert 0 < s["crossing_cm"] < 100 * result.config.field_curve_max_m


def test_frame_is_the_lab_sweep(result):
    frame = result.frame()
    assert len(frame) == 11
    assert {"dem_draft_n", "wedge_draft_n", "wedge_disturbed_area_m2"} <= set(frame.columns)
    frame.loc[0, "dem_draft_n"] = -1.0  # a copy: the result is not changed
    assert result.frame().loc[0, "dem_draft_n"] > 0


def test_tables_have_units_in_their_columns(result):
    shown = result.shown_table()
    assert len(shown) == 11 and "DEM draft [N]" in shown.columns
    assert list(shown.index.names) == ["Tool (w × d)", "μp"] and shown.index.is_unique
    ours = result.ours_columns()
    assert list(ours.columns) == ["Ours (DEM)", "Ours (wedge)"] and len(ours) == 6


def test_field_depth_moves_the_field_wedge():
    # the field wedge does not depend on the DEM bed's size: the small bed
    base = lab2d.Config(dem=SMALL_DEM)
    shallow = lab2d.Config(dem=SMALL_DEM, field_depth_m=0.30)
    r0, r1 = lab2d.run(base), lab2d.run(shallow)
    assert r1.summary()["wedge_40_kn"] < r0.summary()["wedge_40_kn"]
    assert r1.summary()["depth_40_cm"] == pytest.approx(30.0)
    assert r1.summary()["draft_sn_n"] == r0.summary()["draft_sn_n"]


def test_params_move_the_crossing():
    # the crossing is the field wedge's and the D497 draft's: the small bed
    cfg = lab2d.Config(dem=SMALL_DEM)
    low = lab2d.run(cfg, params=params.reference(draft_n=1500.0)).summary()
    ref = lab2d.run(cfg).summary()
    assert low["crossing_cm"] < ref["crossing_cm"]
    assert low["d497_kn"] == pytest.approx(1.5)


def test_field_curves_are_monotone(result):
    curves = result.field_curves()
    assert np.all(np.diff(curves["cohesive_draft_n"]) >= 0)
    assert np.all(curves["cohesive_draft_n"] >= curves["lower_draft_n"])


def test_with_dem_overrides_and_rejects_unknown_fields():
    cfg = lab2d.Config.with_dem(friction=0.4)
    assert cfg.dem.friction == 0.4
    with pytest.raises(ParameterError, match="no_such_field"):
        lab2d.Config.with_dem(no_such_field=1.0)


@pytest.mark.parametrize(
    ("field", "value"),
    [
        ("field_tine_width_m", 0.0),
        ("field_cohesion_pa", -1.0),
        ("field_depth_m", 0.9),
        ("field_curve_points", 2),
    ],
)
def test_bad_config_raises(field, value):
    with pytest.raises(ParameterError, match=field):
        lab2d.Config(**{field: value})


def test_bad_inputs_raise():
    with pytest.raises(ParameterError, match="config"):
        lab2d.run(config="default")  # type: ignore[arg-type]
    with pytest.raises(ParameterError, match="dem"):
        lab2d.Config(dem=None)  # type: ignore[arg-type]
    with pytest.raises(ParameterError):
        lab2d.run(seed=-1)
