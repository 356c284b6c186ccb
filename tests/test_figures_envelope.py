"""Smoke tests of ctlib.figures.envelope: each figure builds, with labelled axes and units."""

from __future__ import annotations

import matplotlib.pyplot as plt

from ctlib.figures import envelope as envelope_figures


def test_maps_has_two_labelled_panels():
    fig = envelope_figures.maps()
    try:
        main = [ax for ax in fig.axes if ax.get_title()]
        assert len(main) == 2
        for ax in main:
            assert "[ha/yr]" in ax.get_xlabel()
        assert "[kWh/m²/yr]" in main[0].get_ylabel()
        colorbars = [ax.get_ylabel() for ax in fig.axes if ax not in main]
        assert "Annual surplus [MWh/yr]" in colorbars
        assert "Discounted payback [yr]" in colorbars
    finally:
        plt.close(fig)
