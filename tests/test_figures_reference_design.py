"""Smoke tests of the reference-design chapter's figures (ctlib.figures.reference_design)."""

from __future__ import annotations

import re

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pytest

from ctlib import params, screening
from ctlib.figures import reference_design

REF = params.reference()
UNIT = re.compile(r"\[[^\]]+\]")


def _labelled(fig):
    axes = [ax for ax in fig.axes if ax.get_label() != "<colorbar>"]
    assert axes
    for ax in axes:
        xlabel, ylabel = ax.get_xlabel(), ax.get_ylabel()
        assert xlabel or ylabel
        for text in (xlabel, ylabel):
            if text:
                assert UNIT.search(text), text


@pytest.mark.parametrize(
    "make",
    [
        lambda: reference_design.round_energy(REF),
        lambda: reference_design.area_limits(REF),
        lambda: reference_design.flag_map(REF),
        lambda: reference_design.flag_map(REF, screening.flag_map(REF)),
    ],
    ids=["round_energy", "area_limits", "flag_map", "flag_map_given_grid"],
)
def test_figure_axes_labelled_with_units(make):
    fig = make()
    try:
        _labelled(fig)
    finally:
        plt.close(fig)


@pytest.mark.parametrize("bad", [np.zeros((2, 3, 4)), np.array([1800.0]), "text"])
def test_area_limits_refuses_a_draft_sweep_that_is_not_1d(bad):
    from ctlib.errors import ParameterError
    from ctlib.params import reference

    with pytest.raises(ParameterError, match="draft_n"):
        reference_design.area_limits(reference(), bad)
