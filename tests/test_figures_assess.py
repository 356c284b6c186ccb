"""Smoke tests of ctlib.figures.assess: each figure draws, with labelled axes and units."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pytest

from ctlib import farm, fields_io, layout, params
from ctlib.energy import analysis, weather
from ctlib.figures import assess as figures


@pytest.fixture(autouse=True)
def _close():
    yield
    plt.close("all")


def _labelled(fig):
    """Every axes labelled on both sides; the quantities shown carry units in brackets
    (categorical axes such as months or accountings have none)."""
    labels = []
    for ax in fig.axes:
        x, y = ax.get_xlabel(), ax.get_ylabel()
        assert x or y, ax  # colour bars and twin axes label one side
        labels += [x, y]
    main = fig.axes[0]
    assert main.get_xlabel() and main.get_ylabel()
    assert any("[" in text for text in labels)


def test_farm_map():
    fields = fields_io.farm()
    per_field, _ = layout.farm_summary(fields)
    plans = [
        layout.plan(g, a, 50.0, 1.5)
        for g, a in zip(fields["geometry"], per_field["best_angle_deg"], strict=True)
    ]
    strips = [farm.strip_lines(pl, g) for pl, g in zip(plans, fields["geometry"], strict=True)]
    fig = figures.farm_map(fields, plans, np.arange(5.0), strips)
    _labelled(fig)
    assert fig.axes[0].get_xlabel() == "East [m]"


def test_energy_figures():
    wx = weather.site_weather("Konya_TR")
    daily = analysis.daily_decares(wx)
    mask = farm.Season(100, 170, 10.0).mask()
    _labelled(figures.calendar(daily, mask, "Konya"))
    _labelled(figures.season_days(daily, 8.0, mask, "Konya"))
    week, flows = analysis.simulate_window(wx, 10, 7)
    _labelled(figures.weeks([(week, flows, 10, "a"), (week, flows, 10, "b")], 9000.0))
    hours = np.arange(9).reshape(3, 3)
    areas, caps = np.array([5.0, 10.0, 15.0]), np.array([2000.0, 4000.0, 9000.0])
    _labelled(figures.sizing_map(hours, areas, caps, (15.0, 9000.0), 8, (10.0, 2000.0)))


def test_season_budget():
    _, budget = layout.farm_summary(fields_io.farm(), params=params.reference())
    fig = figures.season_budget(budget, 1700.0)
    _labelled(fig)
    assert fig.axes[0].get_xlabel() == "Hours of the season's work [h]"
