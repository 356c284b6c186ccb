"""Smoke tests of the field-geometry chapter's figures: each returns a Figure with labelled axes."""

from __future__ import annotations

import matplotlib.pyplot as plt
import pytest

from ctlib import params
from ctlib.figures import layout as figures


@pytest.mark.parametrize("make", [figures.eta_classes, figures.strip_plans, figures.time_budget])
def test_figure_has_labelled_axes_with_units(make):
    fig = make(params.reference())
    for ax in fig.axes:
        labels = [lab for lab in (ax.get_xlabel(), ax.get_ylabel()) if lab]
        assert labels
        for lab in labels:
            if lab != "Field class":
                assert "[" in lab and "]" in lab, lab
        assert ax.has_data()
    plt.close(fig)


def test_strip_plans_one_panel_per_field():
    fig = figures.strip_plans(params.reference(), field_ids=("field_001", "field_031"))
    assert len(fig.axes) == 2
    assert "field_031" in fig.axes[1].get_title()
    plt.close(fig)
