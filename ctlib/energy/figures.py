"""Panels of the energy figures (fig:f6–f8), shared by the chapter and the site atlas.

Each function draws one panel on a given axes in the book's style (``ctlib.plotting``);
the notebooks arrange the panels and write the captions.
"""

from __future__ import annotations

import numpy as np
from matplotlib.axes import Axes
from matplotlib.colors import Normalize
from numpy.typing import ArrayLike

from ctlib import plotting
from ctlib.energy.analysis import calendar_grid
from ctlib.energy.battery import DispatchResult

__all__ = [
    "MONTH_LABELS",
    "calendar_panel",
    "grid_hours_panel",
    "week_legend_handles",
    "week_panel",
]

MONTH_LABELS = ("J", "F", "M", "A", "M", "J", "J", "A", "S", "O", "N", "D")


def calendar_panel(ax: Axes, daily: ArrayLike, norm: Normalize, title: str = "") -> object:
    """Calendar heatmap (month rows × day-of-month columns) of a 365-day series (fig:f6).

    Returns the image, for a shared colour bar.
    """
    grid = np.ma.masked_invalid(calendar_grid(daily))  # blank cells are non-days
    image = ax.imshow(grid, aspect="auto", norm=norm, cmap="viridis", interpolation="nearest")
    ax.set_yticks(range(12), MONTH_LABELS)
    ax.set_xticks([0, 9, 19, 29], ["1", "10", "20", "30"])
    ax.grid(False)
    plotting.label(ax, "Day of month", "Month", title)
    return image


def week_panel(
    ax: Axes,
    result: DispatchResult,
    flows: dict,
    capacity_wh: float,
    start_day: int,
    title: str = "",
    soc_band: tuple[float, float] = (0.10, 0.95),
) -> Axes:
    """One site's best week (fig:f7): PV and wind (stacked), battery flow, grid import and,
    on the right axis, the state of charge with its band. Returns the right axis."""
    t_h = flows["hour_of_window"]
    x_day = start_day + t_h / 24.0
    pv_kw = flows["pv_w"] / 1e3
    wind_kw = flows["wind_w"] / 1e3
    ax.stackplot(
        x_day,
        pv_kw,
        wind_kw,
        colors=[plotting.COLORS["pv"], plotting.COLORS["wind"]],
        alpha=0.75,
        labels=["PV", "wind"],
        step="post",
    )
    flow_kw = (result.discharge_wh - result.charge_wh) / 1e3  # + discharging, − charging
    ax.step(x_day, flow_kw, where="post", color=plotting.COLORS["battery"], lw=1.0, label="battery")
    ax.step(
        x_day,
        result.grid_import_wh / 1e3,
        where="post",
        color=plotting.COLORS["grid"],
        lw=1.4,
        label="grid import",
    )
    ax.axhline(0, color=plotting.COLORS["limit"], lw=0.6)
    plotting.label(ax, "Day of year", "Power [kW]", title)
    right = ax.twinx()
    right.plot(
        x_day, 100 * result.soc_wh / capacity_wh, color=plotting.COLORS["soc"], lw=1.2, label="SoC"
    )
    right.axhspan(
        100 * soc_band[0], 100 * soc_band[1], color=plotting.COLORS["limit"], alpha=0.08, lw=0
    )
    right.set_ylim(0, 100)
    right.set_ylabel("State of charge [%]")
    right.grid(False)
    return right


def week_legend_handles(ax: Axes, right: Axes) -> tuple[list, list]:
    """Handles and labels of a ``week_panel`` (both axes), for one figure legend."""
    handles, labels = ax.get_legend_handles_labels()
    h2, l2 = right.get_legend_handles_labels()
    return handles + h2, labels + l2


def grid_hours_panel(
    ax: Axes,
    hours: ArrayLike,
    areas_m2: ArrayLike,
    battery_wh: ArrayLike,
    norm: Normalize,
    star_hours: int,
    star: tuple[float, float] = (15.0, 9000.0),
    title: str = "",
) -> object:
    """Annual grid hours over PV area × battery (fig:f8) on a log(1 + h) colour scale, the
    reference marked with its directly evaluated value and the sweep minimum annotated."""
    h = np.asarray(hours, dtype=float)
    a = np.asarray(areas_m2, dtype=float)
    b_kwh = np.asarray(battery_wh, dtype=float) / 1e3
    image = ax.pcolormesh(a, b_kwh, np.log1p(h), norm=norm, cmap="viridis", shading="nearest")
    ax.grid(False)
    plotting.mark_reference(ax, star[0], star[1] / 1e3, f"{star_hours:d} h", color="white", ms=13)
    i, j = np.unravel_index(np.argmin(h), h.shape)
    ax.plot([a[j]], [b_kwh[i]], marker="o", mfc="none", mec="white", ms=9, ls="none")
    plotting.annotate_value(
        ax, a[j], b_kwh[i], f"min {h[i, j]:.0f} h", color="white", xytext=(-40, -14)
    )
    plotting.label(ax, "PV area [m²]", "Battery [kWh]", title)
    return image
