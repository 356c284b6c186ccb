"""Smoke tests of ctlib.figures.variants: each figure builds, with labelled panels and units."""

from __future__ import annotations

import matplotlib.pyplot as plt

from ctlib.figures import variants as variants_figures


def test_bars_has_one_panel_per_measure_with_units():
    fig = variants_figures.bars()
    try:
        assert len(fig.axes) == len(variants_figures.METRICS)
        for ax in fig.axes:
            assert "[" in ax.get_title() and "]" in ax.get_title()
            assert len(ax.patches) == 3
    finally:
        plt.close(fig)


def test_plus_plan_quotes_the_cable_tension_in_newton():
    fig = variants_figures.plus_plan()
    try:
        (ax,) = fig.axes
        texts = [t.get_text() for t in ax.texts]
        assert any(t.endswith(" N") and "1273" in t for t in texts)
        assert not ax.axison
    finally:
        plt.close(fig)
