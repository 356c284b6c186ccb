"""The soil-draft chapter's summary and tables (ctlib.soil.chapter)."""

from __future__ import annotations

import numpy as np
import pytest

from ctlib import params, soil
from ctlib.errors import ParameterError


@pytest.fixture(scope="module")
def values() -> dict:
    return soil.summary()


def test_summary_equals_direct_calls(values):
    table = soil.library_table()
    violin = soil.draft_percentiles("violin")
    lib = soil.library_summary(table)
    assert values["median_ratio"] == lib["median_ratio"]
    assert values["median_conv_p50_kn"] == pytest.approx(lib["median_conventional_p50_n"] / 1e3)
    assert values["sweep_p90_kn"] == pytest.approx(violin.loc["narrow_sweep_1p5m", "p90_n"] / 1e3)
    r2, r8 = soil.draft_n("narrow_ripper_1shank", np.array([2.0, 8.0]))
    assert values["ripper_2_kn"] == pytest.approx(r2 / 1e3)
    assert values["ripper_saving_pct"] == pytest.approx(100 * (1 - r2 / r8))
    assert values["n_feasible"] + values["n_restricted"] == values["n_codesigned"] == 10


def test_summary_units_in_keys(values):
    units = ("_n", "_kn", "_pct", "_kmh", "_cm", "_ratio", "_n_per_m", "_h2_per_km2")
    for key in values:
        assert key.startswith("n_") or key.endswith(units), key


def test_summary_paper_point(values):
    # D497.7 closed form of the moldboard example and the linear depth lever
    assert values["moldboard_n_per_m"] == pytest.approx((652 + 5.1 * 8**2) * 15)
    assert values["depth_lever_pct"] == pytest.approx(15.0)
    assert values["speed_lever_linear_pct"] == pytest.approx(100 * (1 - 2 / 7))


def test_summary_overrides_move_dependent_keys(values):
    other = soil.summary(params.reference(draft_n=2000.0), seed=1)
    assert other["ref_draft_n"] == 2000.0
    assert other["median_ratio"] != values["median_ratio"]
    # the deterministic curve points do not depend on the seed
    assert other["ripper_2_kn"] == values["ripper_2_kn"]
    coarse = soil.summary(texture="coarse")
    assert coarse["fi_primary_ratio"] != values["fi_primary_ratio"]


@pytest.mark.parametrize(
    "kwargs", [{"texture": "clay"}, {"texture_mode": "x"}, {"moisture_model": "linear"}]
)
def test_summary_bad_input(kwargs):
    with pytest.raises(ParameterError):
        soil.summary(**kwargs)


def test_tables(values):
    lib = soil.library_view()
    assert lib.index[-1] == "median of the ten"
    assert lib.loc["median of the ten", "ratio"] == f"{values['median_ratio']:.2f}×"
    anchor = soil.anchor_view()
    assert len(anchor) == 10 and set(anchor["zone"]) <= set(soil.ZONES)
    assert list(soil.implement_pairs_view().columns)[:4] == ["operation", "A", "B", "C"]
    designs, drafts = soil.off_reference_designs()
    assert len(designs) == len(drafts) == 3 and (drafts["draft_n"] > 0).all()
    head = soil.headline(values)
    assert head["ripper_2kmh_n"] == pytest.approx(1e3 * values["ripper_2_kn"])
