"""Smoke tests of the chapter-16 figures: two panels each, axes labelled with units, drawn from
the stored 3-D sweep with the 2-D slice beside it."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import pytest

from ctlib.audit import dem as audit_dem
from ctlib.figures import soil_tool
from ctlib.verification.s3_soil_tool import artefact, lab2d


@pytest.fixture(scope="module")
def inputs() -> tuple[artefact.Artefact, lab2d.Result]:
    # the chapter's 2-D slice, as the book computes it (shared through ctlib.cache)
    return artefact.load(), audit_dem.reference_slice()


@pytest.mark.parametrize("name", ["draft_lab_and_field", "tilth"])
def test_figure_axes_are_labelled_with_units(inputs, name):
    fig = getattr(soil_tool, name)(*inputs)
    try:
        axes = fig.get_axes()
        assert len(axes) == 2
        for ax in axes:
            assert "[" in ax.get_xlabel() and "]" in ax.get_xlabel()
            assert "[" in ax.get_ylabel() and "]" in ax.get_ylabel()
            assert ax.get_legend() is not None
    finally:
        plt.close(fig)


def test_lab_panel_shows_every_stored_pass(inputs):
    art, slice2d = inputs
    fig = soil_tool.draft_lab_and_field(art, slice2d)
    try:
        ax_a = fig.get_axes()[0]
        # one error-bar container per stored pass of the 3-D sweep
        assert len(ax_a.containers) == len(art.frame())
    finally:
        plt.close(fig)
