"""Smoke tests of ctlib.figures.cable_safety: the figure builds with labelled axes."""

from __future__ import annotations

import matplotlib.pyplot as plt

from ctlib.figures import cable_safety as fig_cs
from ctlib.verification import s2_cable


def test_safety_panels_axes_labelled_with_units():
    fig = fig_cs.safety_panels(s2_cable.run())
    try:
        assert len(fig.axes) == 4  # three panels and the twin radius axis
        for ax in fig.axes:
            assert "[" in ax.get_ylabel(), ax.get_ylabel()
        assert all("[" in ax.get_xlabel() or ax.get_xlabel() == "Month" for ax in fig.axes[:3])
    finally:
        plt.close(fig)
