"""Smoke tests of the chapter-16 figures: two panels each, axes labelled with units."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import pytest

from ctlib.figures import soil_tool
from ctlib.verification.s3_soil_tool import lab2d


@pytest.fixture(scope="module")
def result() -> lab2d.Result:
    return lab2d.run()


@pytest.mark.parametrize("name", ["draft_lab_and_field", "tilth"])
def test_figure_axes_are_labelled_with_units(result, name):
    fig = getattr(soil_tool, name)(result)
    try:
        axes = fig.get_axes()
        assert len(axes) == 2
        for ax in axes:
            assert "[" in ax.get_xlabel() and "]" in ax.get_xlabel()
            assert "[" in ax.get_ylabel() and "]" in ax.get_ylabel()
            assert ax.get_legend() is not None
    finally:
        plt.close(fig)
