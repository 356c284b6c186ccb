"""Smoke tests of the soil-draft chapter's figures (ctlib.figures.soil)."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt

from ctlib import params, soil
from ctlib.figures import soil as figures_soil


def _has_unit(text: str) -> bool:
    return "[" in text and "]" in text


def test_draft_violins_labelled():
    fig = figures_soil.draft_violins(soil.sample_drafts("violin", n=200), params.reference())
    ax = fig.axes[0]
    assert _has_unit(ax.get_xlabel())
    assert len(ax.get_yticklabels()) == 10
    plt.close(fig)


def test_speed_curves_labelled():
    fig = figures_soil.speed_curves(params.reference(), (2.42, 4.11))
    ax = fig.axes[0]
    assert _has_unit(ax.get_xlabel()) and _has_unit(ax.get_ylabel())
    assert len(ax.get_lines()) >= 5
    plt.close(fig)
