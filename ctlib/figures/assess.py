"""Figures of the farm assessment report (``ctlib assess``; template ``studies/assess_report.py``).

One function per figure, each returning the Figure; the energy panels are those of the book's
energy chapter and site atlas (:mod:`ctlib.figures.energy`).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pandas as pd
import shapely
from matplotlib.collections import LineCollection
from matplotlib.colors import Normalize
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Patch, PathPatch
from matplotlib.path import Path as MplPath
from numpy.typing import ArrayLike

from ctlib import layout, plotting
from ctlib.energy import analysis
from ctlib.energy.battery import DispatchResult
from ctlib.figures import energy as energy_figures

__all__ = [
    "calendar",
    "farm_map",
    "season_budget",
    "season_days",
    "sizing_map",
    "weeks",
]


def _polygon_patch(geom: object, **kwargs: object) -> PathPatch:
    """A shapely (Multi)Polygon as one matplotlib patch, holes included."""
    verts, codes = [], []
    for poly in shapely.get_parts(geom):
        for ring in [poly.exterior, *poly.interiors]:
            xy = np.asarray(ring.coords)
            verts.append(xy)
            codes.append(
                np.r_[MplPath.MOVETO, np.full(len(xy) - 2, MplPath.LINETO), MplPath.CLOSEPOLY]
            )
    return PathPatch(MplPath(np.concatenate(verts), np.concatenate(codes)), **kwargs)


def farm_map(
    fields: pd.DataFrame,
    plans: Sequence[layout.StripPlan],
    hours_h: ArrayLike,
    strips: Sequence[object] | None = None,
    title: str = "",
) -> Figure:
    """Map of the farm: fields, pieces, strips, carriage runs and Anchor setups.

    Each field's pieces (one Anchor setup each, shaded in turn), the worked strips (thin lines), the
    carriage run along each piece (red) and a marker at the start of every Anchor setup; each field
    labelled with its id, shape efficiency and hours.

    Parameters
    ----------
    fields : DataFrame
        Fields in metres (``geometry``), indexed by id.
    plans : sequence of StripPlan
        Best-orientation plan of each field.
    hours_h : array_like
        Hours of each field in the report's accounting. [h]
    strips : sequence of MultiLineString, optional
        Strip lines of each field (:func:`ctlib.farm.strip_lines`).
    """
    geoms = np.asarray(fields["geometry"].to_numpy())
    x0, y0, x1, y1 = shapely.total_bounds(geoms)
    height_in = float(np.clip(8.0 * (y1 - y0) / max(x1 - x0, 1.0) + 2.0, 3.5, 9.0))
    fig, ax = plotting.figure("wide", figsize=(9.0, height_in))
    origin = np.array([x0, y0])
    hours = np.asarray(hours_h, dtype=float)

    def shift(g: object) -> object:
        return shapely.transform(g, lambda c: c - origin)

    shades = (plotting.COLORS["carriage"], "#7FCEB9")
    for k, (fid, plan) in enumerate(zip(fields.index, plans, strict=True)):
        geom = shift(fields["geometry"].iloc[k])
        for i, piece in enumerate(plan.pieces):
            ax.add_patch(
                _polygon_patch(shift(piece), fc=shades[i % 2], ec="none", alpha=0.25, zorder=1)
            )
        ax.add_patch(_polygon_patch(geom, fc="none", ec=plotting.COLORS["carriage"], lw=1.4))
        if strips is not None:
            segs = [np.asarray(g.coords) for g in shapely.get_parts(shift(strips[k]))]
            ax.add_collection(
                LineCollection(segs, colors=plotting.COLORS["limit"], linewidths=0.15, zorder=2)
            )
        lay = [np.asarray(g.coords) for g in shapely.get_parts(shift(plan.cable_lay))]
        ax.add_collection(
            LineCollection(lay, colors=layout.PLAN_COLORS["cable_lay"], linewidths=1.0, zorder=3)
        )
        starts = np.array([seg[0] for seg in lay])
        ax.plot(
            starts[:, 0],
            starts[:, 1],
            ls="none",
            marker="^",
            ms=5,
            color=plotting.COLORS["anchor"],
            mec="black",
            mew=0.4,
            zorder=4,
        )
        c = shapely.centroid(geom)
        ax.annotate(
            f"{fid}\nη {plan.eta:.2f} · {hours[k]:.0f} h",
            (c.x, c.y),
            ha="center",
            va="center",
            fontsize=8,
            zorder=5,
            bbox={"boxstyle": "round,pad=0.2", "fc": "white", "ec": "none", "alpha": 0.8},
        )
    ax.set_aspect("equal")
    ax.autoscale_view()
    plotting.label(ax, "East [m]", "North [m]", title)
    handles = [
        Patch(fc=plotting.COLORS["carriage"], alpha=0.25, label="piece (one Anchor setup)"),
        Line2D([], [], color=layout.PLAN_COLORS["cable_lay"], label="carriage run"),
        Line2D(
            [], [], ls="none", marker="^", color=plotting.COLORS["anchor"], label="Anchor setup"
        ),
    ]
    if strips is not None:
        handles.append(Line2D([], [], color=plotting.COLORS["limit"], lw=0.6, label="strips"))
    fig.legend(handles=handles, loc="outside lower center", ncol=len(handles))
    return fig


def calendar(daily_dec: ArrayLike, season_mask: ArrayLike, title: str = "") -> Figure:
    """Calendar heatmap of the decares a day's harvest pays for.

    Days outside the season are greyed.
    """
    daily = np.asarray(daily_dec, dtype=float)
    fig, ax = plotting.figure()
    image = energy_figures.calendar_panel(
        ax, daily, Normalize(0, float(np.ceil(daily.max()))), title
    )
    outside = np.where(np.asarray(season_mask, dtype=bool), np.nan, 1.0)
    grid = np.ma.masked_invalid(analysis.calendar_grid(outside))
    ax.imshow(grid, aspect="auto", cmap="Greys", vmin=0, vmax=1.5, alpha=0.55)
    fig.colorbar(image, ax=ax, label="Daily area on harvest alone [decares/day]")
    return fig


def weeks(panels: Sequence[tuple[DispatchResult, dict, int, str]], capacity_wh: float) -> Figure:
    """The brightest and darkest weeks of the file, one panel each (fig:f7 panels)."""
    fig, axes = plotting.figure("wide", len(panels), 1, figsize=(9.0, 3.3 * len(panels)))
    axes = np.atleast_1d(axes)
    for ax, (result, flows, start, title) in zip(axes, panels, strict=True):
        right = energy_figures.week_panel(ax, result, flows, capacity_wh, start, title)
    handles, labels = energy_figures.week_legend_handles(axes[-1], right)
    axes[-1].legend(handles, labels, loc="upper center", bbox_to_anchor=(0.5, -0.25), ncol=6)
    return fig


def sizing_map(
    sweep_grid_h: ArrayLike,
    areas_m2: ArrayLike,
    battery_wh: ArrayLike,
    current: tuple[float, float],
    current_grid_h: int,
    nogrid: tuple[float, float] | None = None,
    title: str = "",
) -> Figure:
    """Annual grid hours over PV area × battery (fig:f8 panel).

    The star is the current hardware, the circle the sweep minimum, the square the cheapest
    combination with no grid hour (when there is one).
    """
    hours = np.asarray(sweep_grid_h, dtype=float)
    fig, ax = plotting.figure()
    image = energy_figures.grid_hours_panel(
        ax,
        hours,
        areas_m2,
        battery_wh,
        Normalize(0, float(np.log1p(max(hours.max(), 1.0)))),
        int(current_grid_h),
        current,
        title,
    )
    if nogrid is not None:
        ax.plot(
            [nogrid[0]], [nogrid[1] / 1e3], marker="s", mfc="none", mec="white", ms=11, ls="none"
        )
    bar = fig.colorbar(image, ax=ax, label="Grid hours per year")
    ticks = np.array([0, 10, 100, 1000, 3000])
    bar.set_ticks(np.log1p(ticks))
    bar.set_ticklabels([f"{t:d}" for t in ticks])
    return fig


def season_budget(budget: pd.DataFrame, available_h: float, passes: int = 1) -> Figure:
    """Hours the season's work needs in each accounting against the hours the season offers.

    Operation, setup, road travel, stacked; the season's hours are the dashed line.
    """
    fig, ax = plotting.figure("single", figsize=(6.4, 2.6))
    rows = list(budget.index)
    left = np.zeros(len(rows))
    parts = (("operating_h", "operation", "carriage"), ("setup_h", "setup", "anchor"))
    for col, text, color in (*parts, ("travel_h", "road travel", "main_unit")):
        values = passes * budget[col].to_numpy(dtype=float)
        ax.barh(rows, values, left=left, color=plotting.COLORS[color], label=text)
        left += values
    ax.axvline(available_h, color=plotting.COLORS["reference"], ls="--", lw=1.2)
    ax.annotate(
        f"season {available_h:,.0f} h",
        (available_h, len(rows) - 0.5),
        xytext=(-4, 0),
        textcoords="offset points",
        ha="right",
        fontsize=8.5,
    )
    ax.set_xlim(0, max(float(left.max()), available_h) * 1.05)
    plotting.label(ax, "Hours of the season's work [h]", "Accounting")
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.35), ncol=3)
    return fig


def season_days(
    daily_dec: ArrayLike, time_dec_per_day: float, season_mask: ArrayLike, title: str = ""
) -> Figure:
    """Decares each day allows: the day's harvest against the time limit of a season day.

    The harvest is drawn as bars (coloured in the season), the time limit dashed; the season's work
    is the smaller of the two.
    """
    daily = np.asarray(daily_dec, dtype=float)
    mask = np.asarray(season_mask, dtype=bool)
    day = np.arange(1, daily.size + 1)
    fig, ax = plotting.figure("wide", figsize=(9.0, 3.2))
    # two filled step curves rather than 365 bars (one artist each: fast to draw)
    for where, color, text, alpha in (
        (~mask, plotting.COLORS["limit"], "outside the season", 0.4),
        (mask, plotting.COLORS["pv"], "season day", 1.0),
    ):
        ax.fill_between(
            day, daily, where=where, step="mid", color=color, alpha=alpha, lw=0, label=text
        )
    ax.axhline(
        time_dec_per_day,
        color=plotting.COLORS["reference"],
        ls="--",
        lw=1.2,
        label="time limit of a season day",
    )
    ax.set_xlim(0.5, daily.size + 0.5)
    plotting.label(ax, "Day of year", "Area [decares/day]", title)
    ax.legend(loc="upper right", ncol=3)
    return fig
