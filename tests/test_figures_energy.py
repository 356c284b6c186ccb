"""Smoke tests of the energy chapter's figures (ctlib.figures.energy)."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import pytest

from ctlib.energy import chapter
from ctlib.figures import energy as figures_energy


def _has_unit(text: str) -> bool:
    return "[" in text and "]" in text


@pytest.mark.parametrize("name", ["calendars", "best_weeks", "grid_hours_maps"])
def test_figure_axes_labelled_with_units(name):
    fig = getattr(figures_energy, name)(chapter.run())
    panels = [ax for ax in fig.axes if ax.get_title()]
    assert len(panels) == 6
    # outer panels keep their labels, and every label names its unit
    labels = [t for ax in fig.axes for t in (ax.get_xlabel(), ax.get_ylabel()) if t]
    assert labels and all(
        _has_unit(t) or t in ("Month", "Day of month", "Day of year") for t in labels
    )
    assert any(_has_unit(t) for t in labels)
    plt.close(fig)


@pytest.mark.parametrize("name", ["validation_monthly", "validation_sites"])
def test_validation_figures_labelled(name):
    from ctlib.energy import validation_chapter

    fig = getattr(figures_energy, name)(validation_chapter.run())
    ax = fig.axes[0]
    assert _has_unit(ax.get_ylabel())
    assert ax.get_xlabel() in ("Month", "Site")  # categorical axes: no unit
    plt.close(fig)
