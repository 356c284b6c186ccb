"""Smoke tests of the economics chapter's figures: each returns a Figure with labelled axes."""

from __future__ import annotations

import matplotlib.pyplot as plt
import pytest

from ctlib import params
from ctlib.figures import economics as figures

UNIT = ("[", "]")


@pytest.mark.parametrize(
    "make",
    [
        figures.cumulative_position,
        figures.npv_farm_size,
        figures.additive_npv,
        figures.tornado,
        figures.life_cycle_co2,
    ],
)
def test_figure_has_labelled_axes_with_units(make):
    fig = make(params.reference())
    ax = fig.axes[0]
    labels = [ax.get_xlabel(), ax.get_ylabel()]
    assert any(label for label in labels)
    for label in labels:
        if label and label != "Year":
            assert all(u in label for u in UNIT), label
    assert ax.has_data()
    plt.close(fig)


def test_figures_follow_the_parameters():
    fig = figures.npv_farm_size(params.reference(discount_rate=0.05))
    assert len(fig.axes[0].lines) >= 6
    plt.close(fig)
