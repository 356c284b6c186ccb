"""Tests of the analytic soil-cutting wedge (models.md §24, claim s3_wedge_40cm)."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from ctlib.errors import ParameterError
from ctlib.verification.s3_soil_tool import wedge


def test_zero_depth_gives_zero_draft() -> None:
    assert wedge.draft_n(0.0, 0.05) == 0.0
    assert wedge.draft_n(0.0, 0.05, cohesion_pa=wedge.FIELD_COHESION_PA) == 0.0
    assert wedge.disturbed_area_m2(0.0, 0.05) == 0.0


def test_spec_field_tine_cohesionless_values() -> None:
    # models.md §24 expected (class C): 0.09 / 0.20 / 0.64 / 1.44 kN at 15/20/30/40 cm.
    got_kn = wedge.draft_n([0.15, 0.20, 0.30, 0.40], wedge.FIELD_TINE_WIDTH_M) / 1e3
    np.testing.assert_allclose(got_kn, [0.09, 0.20, 0.64, 1.44], atol=0.005)


def test_field_cohesion_gives_paper_draft_at_40_cm() -> None:
    # s3_wedge_40cm: paper ~2.3 kN, ledger tolerance ±20 %; the spec's cohesion gives 2.30 kN.
    got = float(wedge.draft_n(0.40, 0.05, cohesion_pa=wedge.FIELD_COHESION_PA))
    assert got == pytest.approx(2300.0, rel=0.20)
    assert got == pytest.approx(2300.0, abs=10.0)


def test_field_wedge_crosses_d497_reference_near_36_cm() -> None:
    d = np.linspace(0.30, 0.45, 301)
    h = wedge.draft_n(d, 0.05, cohesion_pa=wedge.FIELD_COHESION_PA)
    crossing = d[np.argmax(h >= 1800.0)]
    assert 0.35 <= crossing <= 0.37


def test_lab_scale_lower_bounds() -> None:
    got = wedge.draft_n([0.02, 0.04, 0.06], [0.015, 0.03, 0.045])
    np.testing.assert_allclose(got, [0.29, 2.35, 7.9], rtol=0.02)


def test_geometric_similarity_scaling() -> None:
    # Cohesionless: draft ~ length^3, disturbed area ~ length^2 for similar tools.
    h = wedge.draft_n([0.02, 0.06], [0.015, 0.045])
    a = wedge.disturbed_area_m2([0.02, 0.06], [0.015, 0.045])
    assert h[1] / h[0] == pytest.approx(27.0, rel=1e-9)
    assert a[1] / a[0] == pytest.approx(9.0, rel=1e-9)


@given(
    d=st.floats(0.01, 0.5),
    w=st.floats(0.01, 0.5),
    phi=st.floats(10.0, 40.0),
    c=st.floats(0.0, 10e3),
)
def test_monotone_in_depth_width_friction_cohesion(
    d: float, w: float, phi: float, c: float
) -> None:
    base = wedge.draft_n(d, w, phi, c)
    assert base > 0
    assert wedge.draft_n(d * 1.2, w, phi, c) > base
    assert wedge.draft_n(d, w * 1.2, phi, c) > base
    assert wedge.draft_n(d, w, phi + 2.0, c) > base
    assert wedge.draft_n(d, w, phi, c + 500.0) > base


def test_broadcasts() -> None:
    out = wedge.draft_n(np.array([0.1, 0.2, 0.3])[:, None], np.array([0.02, 0.05]))
    assert out.shape == (3, 2)
    assert wedge.failure_angle_rad(0.2, [0.02, 0.05]).shape == (2,)


@pytest.mark.parametrize(
    ("kwargs", "field"),
    [
        ({"depth_m": -0.1, "width_m": 0.05}, "depth_m"),
        ({"depth_m": 0.1, "width_m": 0.0}, "width_m"),
        ({"depth_m": 0.1, "width_m": 0.05, "phi_deg": 70.0}, "phi_deg"),
        ({"depth_m": 0.1, "width_m": 0.05, "cohesion_pa": -1.0}, "cohesion_pa"),
        ({"depth_m": np.nan, "width_m": 0.05}, "depth_m"),
    ],
)
def test_bad_input(kwargs: dict, field: str) -> None:
    with pytest.raises(ParameterError, match=field):
        wedge.draft_n(**kwargs)
