"""Figures of the energy chapter (notebooks/04_energy.py, fig:f6–f8) and their panels.

The ``*_panel`` functions draw one site's panel on a given axes in the book's style
(``ctlib.plotting``) and are shared with the site atlas; :func:`calendars`, :func:`best_weeks`
and :func:`grid_hours_maps` arrange the six sites of an
:class:`~ctlib.energy.chapter.EnergyRun` into the chapter's figures; :func:`validation_monthly`
and :func:`validation_sites` are the figures of the validation chapter (04b).
"""

from __future__ import annotations

import numpy as np
from matplotlib.axes import Axes
from matplotlib.colors import Normalize
from matplotlib.figure import Figure
from numpy.typing import ArrayLike

from ctlib import plotting
from ctlib.energy import analysis, sites
from ctlib.energy.analysis import calendar_grid
from ctlib.energy.battery import DispatchResult
from ctlib.energy.chapter import EnergyRun
from ctlib.energy.validation_chapter import FILE_NAMES, ValidationRun

__all__ = [
    "MONTH_LABELS",
    "best_weeks",
    "calendar_panel",
    "calendars",
    "grid_hours_maps",
    "grid_hours_panel",
    "validation_monthly",
    "validation_sites",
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
    """One site's best week (fig:f7). Returns the right axis.

    PV and wind (stacked), battery flow, grid import and, on the right axis, the state of charge
    with its band.
    """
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
    """Annual grid hours over PV area × battery (fig:f8) on a log(1 + h) colour scale.

    The reference is marked with its directly evaluated value and the sweep minimum annotated.
    """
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


def _tidy_grid_labels(axes: np.ndarray) -> None:
    """Keep axis labels on the outer panels of a shared 2 × 3 grid only."""
    for ax in axes[0]:
        ax.set_xlabel("")
    for ax in axes[:, 1:].flat:
        ax.set_ylabel("")


def calendars(r: EnergyRun) -> Figure:
    """Decares a day the harvest alone pays for, as a calendar per site (fig:f6).

    Parameters
    ----------
    r : EnergyRun
        The chapter's run (:func:`ctlib.energy.chapter.run`). [dec/day]

    Returns
    -------
    Figure
        2 × 3 calendar panels on one colour scale (0 to the largest day, rounded up).
    """
    vmax = float(np.ceil(max(d.max() for d in r.daily.values())))
    norm = Normalize(0, vmax)
    fig, axes = plotting.figure("grid", 2, 3, sharex=True, sharey=True)
    for ax, s in zip(axes.flat, r.ids, strict=True):
        image = calendar_panel(ax, r.daily[s], norm, r.names[s])
    _tidy_grid_labels(axes)
    fig.colorbar(image, ax=axes, shrink=0.8, label="Daily area on harvest alone [decares/day]")
    return fig


def best_weeks(r: EnergyRun) -> Figure:
    """Each site's brightest week with the reference hardware (fig:f7).

    Parameters
    ----------
    r : EnergyRun
        The chapter's run (:func:`ctlib.energy.chapter.run`).

    Returns
    -------
    Figure
        2 × 3 panels of :func:`week_panel` (power in kW, state of charge in %), one legend.
    """
    fig, axes = plotting.figure("grid", 2, 3, figsize=(11.0, 7.0))
    for k, (ax, s) in enumerate(zip(axes.flat, r.ids, strict=True)):
        result, flows = r.week[s]
        right = week_panel(ax, result, flows, r.battery_wh, r.start_day[s], r.names[s])
        ax.set_ylim(-3.0, 3.0)
        if k % 3 != 2:
            right.set_ylabel("")
        if k % 3 != 0:
            ax.set_ylabel("")
        if k < 3:
            ax.set_xlabel("")
    handles, labels = week_legend_handles(axes[0, 0], right)
    fig.legend(handles, labels, loc="outside lower center", ncol=5)
    return fig


def grid_hours_maps(r: EnergyRun) -> Figure:
    """Annual grid hours over PV area × battery at each site (fig:f8).

    Parameters
    ----------
    r : EnergyRun
        The chapter's run (:func:`ctlib.energy.chapter.run`). [h]

    Returns
    -------
    Figure
        2 × 3 :func:`grid_hours_panel` maps on one log(1 + h) colour scale, the reference
        starred with its directly computed value.
    """
    areas, caps = analysis.SWEEP_AREAS_M2, analysis.SWEEP_BATTERY_WH
    norm = Normalize(0, float(np.log1p(r.sweep.max())))
    fig, axes = plotting.figure("grid", 2, 3, sharex=True, sharey=True)
    for k, (ax, s) in enumerate(zip(axes.flat, r.ids, strict=True)):
        image = grid_hours_panel(
            ax, r.sweep[k], areas, caps, norm, r.star[s], (r.area_m2, r.battery_wh), r.names[s]
        )
    _tidy_grid_labels(axes)
    bar = fig.colorbar(image, ax=axes, shrink=0.8, label="Grid hours per year [h]")
    ticks = np.array([0, 10, 100, 1000, 3000])
    bar.set_ticks(np.log1p(ticks))
    bar.set_ticklabels([f"{t:d}" for t in ticks])
    return fig


def validation_monthly(r: ValidationRun) -> Figure:
    """Monthly AC energy of the paper's model and of the pvlib chain over PVWatts v8.

    Parameters
    ----------
    r : ValidationRun
        The validation chapter's run (:func:`ctlib.energy.validation_chapter.run`).

    Returns
    -------
    Figure
        One panel per typical year: the two ratios [-] by month, 1 marked.
    """
    fig, axes = plotting.figure("row", 1, 3, sharey=True)
    months = np.arange(1, 13)
    mon = r.result.monthly
    for ax, (label, title) in zip(axes, FILE_NAMES.items(), strict=True):
        m = mon.loc[label]
        ax.plot(months, m["paper/pvwatts"], "o-", color=plotting.COLORS["pv"], label="paper")
        ax.plot(months, m["pvlib/pvwatts"], "s--", color=plotting.COLORS["battery"], label="pvlib")
        ax.axhline(1.0, color=plotting.COLORS["limit"], lw=0.8)
        plotting.label(ax, "Month", "Energy / PVWatts v8 [-]", title)
        ax.set_xticks(months[::2])
    for ax in axes[1:]:
        ax.set_ylabel("")
    axes[0].legend(loc="upper center")
    return fig


def validation_sites(r: ValidationRun) -> Figure:
    """Annual grid hours of the six sites under both PV models.

    Parameters
    ----------
    r : ValidationRun
        The validation chapter's run (:func:`ctlib.energy.validation_chapter.run`). [h]

    Returns
    -------
    Figure
        Bars per site and model: at the reference hardware (left) and the sweep's best (right).
    """
    ids = sites.site_ids()
    names = r.names
    fig, axes = plotting.figure("wide", 1, 2)
    x = np.arange(len(ids))
    for ax, col, title in zip(
        axes,
        ["grid_hours_ref_h", "min_grid_hours_h"],
        ["15 m², 9 kWh", "best of the sweep"],
        strict=True,
    ):
        for k, m in enumerate(r.both):
            colors = [plotting.SITE_COLORS[i] for i in ids]
            ax.bar(
                x + (k - 0.5) * 0.4,
                r.both[m][col],
                0.4,
                color=colors,
                alpha=0.45 + 0.55 * k,
                label=m,
            )
        ax.set_xticks(x, [names[i] for i in ids], rotation=30)
        plotting.label(ax, "Site", "Grid hours per year [h]", title)
    axes[0].legend(title="PV model")
    return fig
