"""Smoke test of the S7 figures (ctlib.figures.pile): four panels, axes labelled with units."""

from __future__ import annotations

import matplotlib.pyplot as plt

from ctlib.figures import pile
from ctlib.verification import s7_pile


def test_capacity_panels_labelled_with_units():
    result = s7_pile.run()
    fig = pile.capacity_panels(result)
    try:
        axes = fig.axes
        assert len(axes) == 4
        for ax in axes:
            assert "[" in ax.get_ylabel() and "]" in ax.get_ylabel()
            assert ax.get_title()
        for ax in (axes[0], axes[1], axes[3]):
            assert "[" in ax.get_xlabel()
        # panel (b): the capacity dots sit at the deflection limit
        dots = [ln for ln in axes[1].lines if ln.get_marker() == "o"]
        assert len(dots) == 4
        assert all(ln.get_xdata()[0] == 25.4 for ln in dots)
    finally:
        plt.close(fig)
