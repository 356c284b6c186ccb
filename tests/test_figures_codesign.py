"""Smoke test of the S4 figures (ctlib.figures.codesign): four panels, axes labelled with units."""

from __future__ import annotations

import matplotlib.pyplot as plt
import pytest

from ctlib.figures import codesign
from ctlib.verification import s4_codesign


def test_sweep_panels_labelled_with_units():
    result = s4_codesign.run(s4_codesign.Config(n_dense=50))
    fig = codesign.sweep_panels(result)
    try:
        axes = fig.axes
        assert len(axes) == 4
        for ax in axes:
            assert "[" in ax.get_ylabel() and "]" in ax.get_ylabel()
            assert ax.get_title()
        for ax in axes[2:]:  # shared x axis: labelled on the bottom row
            assert ax.get_xlabel() == "Achieved reference draft [kN]"
        # the energy curve spans the sweep, reference to end point
        x = axes[0].lines[0].get_xdata()
        assert (x[0], x[-1]) == pytest.approx((1.8, 5.25))
    finally:
        plt.close(fig)
