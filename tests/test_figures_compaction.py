"""Smoke tests of the compaction chapter's figure: a Figure with labelled axes."""

from __future__ import annotations

import matplotlib.pyplot as plt

from ctlib import params
from ctlib.figures import compaction as figures


def test_traffic_maps_have_labelled_axes_with_units():
    fig = figures.traffic_maps(params.reference())
    assert len(fig.axes) == 3
    for ax in fig.axes:
        assert ax.get_xlabel() == "x [m]" and ax.get_ylabel() == "y [m]"
        assert ax.has_data()
        assert "%" in ax.get_title()
    plt.close(fig)


def test_traffic_maps_follow_the_accounting():
    fig = figures.traffic_maps(
        params.reference(), carriage_path_mode="per_strip", field_ids=["field_001"]
    )
    assert len(fig.axes) == 1
    assert "carriage 26.67 %" in fig.axes[0].get_title()
    plt.close(fig)
