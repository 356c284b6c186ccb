"""Smoke tests of ctlib.figures.depth_control: each figure builds with labelled axes."""

from __future__ import annotations

import matplotlib.pyplot as plt
import pytest

from ctlib.figures import depth_control as fig_dc
from ctlib.verification import s1_depth


@pytest.fixture(scope="module")
def result():
    cfg = s1_depth.Config(
        run_duration_s=(1.0, 1.0, 1.0),
        energy_duration_s=0.02,
        envelope_reserve_n=(1500.0, 3000.0),
        envelope_bandwidth_hz=(2.0, 5.0),
    )
    return s1_depth.run(cfg)


def _data_axes(fig):
    # colour bars carry their label on the colour axis only
    return [ax for ax in fig.axes if ax.get_label() != "<colorbar>"]


@pytest.mark.parametrize("name", ["time_histories", "envelope_map"])
def test_figure_axes_labelled_with_units(result, name):
    fig = getattr(fig_dc, name)(result)
    try:
        axes = _data_axes(fig)
        assert axes
        for ax in axes:
            assert "[" in ax.get_ylabel(), (name, ax.get_ylabel())
        assert any("[" in ax.get_xlabel() for ax in axes)
    finally:
        plt.close(fig)
