"""Smoke tests of the physics chapter's figures (ctlib.figures.physics)."""

from __future__ import annotations

import re

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import pytest

from ctlib import params
from ctlib.figures import physics as figures

REF = params.reference()
UNIT = re.compile(r"\[[^\]]+\]")


@pytest.mark.parametrize(
    "make",
    [
        lambda: figures.sag(REF),
        lambda: figures.sag(REF, "steel_6x19_iwrc_8mm"),
        lambda: figures.anchor_load(REF),
        lambda: figures.motor_power(REF),
        lambda: figures.regen_energy(REF, 8.6),
    ],
    ids=["sag", "sag_steel", "anchor_load", "motor_power", "regen_energy"],
)
def test_figure_axes_labelled_with_units(make):
    fig = make()
    try:
        assert fig.axes
        for ax in fig.axes:
            labels = [t for t in (ax.get_xlabel(), ax.get_ylabel()) if t]
            assert labels
            assert all(UNIT.search(t) for t in labels), labels
    finally:
        plt.close(fig)
