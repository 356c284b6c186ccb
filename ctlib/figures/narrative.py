"""Figures of the narrative pages (results): the energy comparison of claim C2."""

from __future__ import annotations

from collections.abc import Mapping

import pandas as pd
from matplotlib.figure import Figure

from ctlib import plotting
from ctlib.constants import DECARES_PER_HA, WH_PER_KWH

__all__ = ["energy_per_hectare"]

#: Wh per decare to kWh per hectare (10 decares per hectare). [(kWh/ha) / (Wh/dec)]
_KWH_HA_PER_WH_DEC = DECARES_PER_HA / WH_PER_KWH


def energy_per_hectare(numbers: Mapping[str, float]) -> Figure:
    """fig-results-energy: diesel fuel and drawbar energy against CableTract's, per hectare.

    Parameters
    ----------
    numbers : mapping
        :func:`ctlib.narrative.summary` (or :func:`~ctlib.narrative.key_numbers`):
        ``diesel_fuel_kwh_ha``, ``diesel_useful_kwh_ha`` [kWh/ha], ``energy_noregen_wh_dec``
        and ``energy_wh_dec`` [Wh/dec].

    Returns
    -------
    matplotlib.figure.Figure
        Horizontal bars on a log axis [kWh/ha], each annotated with its value.
    """
    bars = pd.Series(
        {
            "diesel: fuel": numbers["diesel_fuel_kwh_ha"],
            "diesel: drawbar": numbers["diesel_useful_kwh_ha"],
            "CableTract, one-way": numbers["energy_noregen_wh_dec"] * _KWH_HA_PER_WH_DEC,
            "CableTract, regen": numbers["energy_wh_dec"] * _KWH_HA_PER_WH_DEC,
        }
    )
    colors = [plotting.COLORS["diesel"]] * 2 + [plotting.COLORS["cabletract"]] * 2
    fig, ax = plotting.figure("single")
    ax.barh(bars.index, bars.to_numpy(), color=colors, alpha=0.85)
    ax.set_xscale("log")
    # Bars on a log axis need a common left end; 1 kWh/ha is below every bar.
    ax.set_xlim(1.0, 2.0 * bars.max())
    for y, v in enumerate(bars.to_numpy()):
        plotting.annotate_value(ax, v, y, f"{v:.1f}", xytext=(4, -3))
    ax.invert_yaxis()
    plotting.label(ax, "Energy per hectare [kWh/ha]", "")
    return fig
