"""Smoke tests of ctlib.figures.uncertainty: each figure builds, with labelled axes and units."""

from __future__ import annotations

import matplotlib.pyplot as plt
import pytest

from ctlib import uncertainty
from ctlib.figures import uncertainty as uq_figures


@pytest.fixture(scope="module")
def study():
    return uncertainty.study()


def test_mc_envelope_axes_carry_units(study):
    fig = uq_figures.mc_envelope(study)
    try:
        (ax,) = fig.axes
        assert ax.get_xlabel().endswith("[N]")
        assert ax.get_ylabel().endswith("[decares/day]")
        assert ax.get_xlim() == (1500.0, 4500.0)
    finally:
        plt.close(fig)


def test_sobol_indices_has_one_panel_per_target(study):
    fig = uq_figures.sobol_indices(study)
    try:
        assert len(fig.axes) == len(uncertainty.TARGETS)
        for ax in fig.axes:
            assert ax.get_xlabel() == "Sobol index [-]"
            assert len(ax.get_yticks()) == 12
    finally:
        plt.close(fig)


def test_sobol_problem_b_panels(study):
    fig = uq_figures.sobol_problem_b(study)
    try:
        assert len(fig.axes) == 2
        for ax in fig.axes:
            assert ax.get_xlabel() == "Total-order index $S_T$ [-]"
            assert "[" in ax.get_title()
    finally:
        plt.close(fig)
