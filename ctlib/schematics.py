"""Schematic figures of the concept chapter (paper fig:f0b, f0a, f0c, f0d; decision D-53).

The paper's concept rendering is missing and its three TikZ diagrams do not survive outside
LaTeX, so the book redraws them with matplotlib patches. The drawings are not to scale; every
number printed on them is an argument (span, strip width, speeds, masses, compacted fractions)
so that the concept chapter passes in the values the models compute, e.g. the season's
compacted fractions from :mod:`ctlib.compaction`.

Each function returns a :class:`matplotlib.figure.Figure` drawn in the book's style
(:mod:`ctlib.plotting`); the axes are hidden because a schematic has no scale.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.patches import Circle, FancyArrowPatch, FancyBboxPatch, Polygon, Rectangle

from ctlib import plotting
from ctlib.errors import ParameterError
from ctlib.validation import as_scalar, check_in_range, check_integer, check_positive

__all__ = [
    "FIELD_COLOR",
    "GROUND_COLOR",
    "MAX_AUGERS",
    "concept_scene",
    "coverage_comparison",
    "module_diagram",
    "operating_round",
]

#: Soil of the worked field (bird's-eye views). Not in plotting.COLORS: only schematics use it.
FIELD_COLOR = "#CDB891"
#: Ground line and headland strips.
GROUND_COLOR = "#8C6D46"
_SUBSYSTEM = "#F2F2F2"
#: Most augers a module diagram draws per module (a larger count is refused).
MAX_AUGERS = 100


def _blank(ax: Axes, xlim: tuple[float, float], ylim: tuple[float, float]) -> Axes:
    ax.set_xlim(*xlim)
    ax.set_ylim(*ylim)
    ax.set_aspect("equal")
    ax.axis("off")
    return ax


def _box(ax: Axes, x: float, y: float, w: float, h: float, color: str, **kw: object) -> None:
    ax.add_patch(
        FancyBboxPatch(
            (x, y),
            w,
            h,
            boxstyle="round,pad=0.0,rounding_size=0.08",
            facecolor=color,
            edgecolor="black",
            linewidth=kw.pop("lw", 1.2),
            alpha=kw.pop("alpha", 1.0),
            zorder=kw.pop("zorder", 2),
        )
    )


def _arrow(ax: Axes, start: tuple[float, float], end: tuple[float, float], **kw: object) -> None:
    ax.add_patch(
        FancyArrowPatch(
            start,
            end,
            arrowstyle=kw.pop("style", "-|>"),
            mutation_scale=kw.pop("scale", 12),
            color=kw.pop("color", "black"),
            linewidth=kw.pop("lw", 1.4),
            zorder=kw.pop("zorder", 4),
            **kw,
        )
    )


def _augers(ax: Axes, xs: Sequence[float], y_top: float, depth: float) -> None:
    for x in xs:
        ax.plot([x, x], [y_top, y_top - depth], color=plotting.COLORS["steel"], lw=1.4, zorder=1)
        ax.add_patch(
            Polygon(
                [[x - 0.07, y_top - depth], [x + 0.07, y_top - depth], [x, y_top - depth - 0.15]],
                closed=True,
                color=plotting.COLORS["steel"],
                zorder=1,
            )
        )


def concept_scene(
    span_m: float = 50.0,
    carriage_mass_kg: float = 250.0,
    carriage_position: float = 0.5,
    strip_width_m: float = 1.5,
) -> Figure:
    """Labelled side and plan view of CableTract at work (replaces the paper's fig:f0b).

    Parameters
    ----------
    span_m : float
        Cable span between the Main Unit and the Anchor, printed on the drawing [m].
    carriage_mass_kg : float
        Carriage mass, printed on its label [kg].
    carriage_position : float
        Position of the carriage along the span, 0 at the Main Unit, 1 at the Anchor [-].
    strip_width_m : float
        Width of one worked strip, printed on the plan view [m].

    Returns
    -------
    matplotlib.figure.Figure
        Two panels: (a) side view, (b) plan view.
    """
    span = as_scalar("span_m", check_positive("span_m", span_m, unit="m"))
    mass = as_scalar(
        "carriage_mass_kg", check_positive("carriage_mass_kg", carriage_mass_kg, unit="kg")
    )
    pos = as_scalar(
        "carriage_position", check_in_range("carriage_position", carriage_position, 0.0, 1.0)
    )
    width = as_scalar("strip_width_m", check_positive("strip_width_m", strip_width_m, unit="m"))
    fig, (side, plan) = plotting.figure("tall", 2, 1, figsize=(9.0, 6.6))
    c = plotting.COLORS

    # (a) side view: ground, the two headland modules, the sagging cable, the carriage.
    _blank(side, (-1.0, 13.0), (-1.9, 4.2))
    side.add_patch(Rectangle((-1.0, -0.5), 14.0, 0.5, color=FIELD_COLOR, zorder=0))
    side.plot([-1.0, 13.0], [0.0, 0.0], color=GROUND_COLOR, lw=1.5)
    _box(side, 0.0, 0.25, 1.8, 1.3, c["main_unit"])
    side.add_patch(
        Polygon([[0.1, 1.55], [1.5, 1.55], [1.2, 2.15], [-0.2, 2.15]], color=c["pv"], zorder=3)
    )
    side.plot([1.65, 1.65], [1.55, 2.6], color="black", lw=1.2)
    side.plot([1.45, 1.85], [2.6, 2.6], color=c["wind"], lw=3)
    _box(side, 10.6, 0.25, 1.2, 0.9, c["anchor"])
    for x in (0.3, 1.5, 10.85, 11.55):
        side.add_patch(Circle((x, 0.18), 0.16, color="black", zorder=3))
    _augers(side, [0.6, 1.2], 0.0, 0.55)
    _augers(side, [10.9, 11.2, 11.5], 0.0, 0.75)
    # Parabolic sag between the winch drum and the sheave (schematic amplitude).
    x0, x1, y0 = 1.8, 10.6, 1.05
    xs = np.linspace(x0, x1, 200)
    t = (xs - x0) / (x1 - x0)
    ys = y0 - 0.45 * 4 * t * (1 - t)
    side.plot(xs, ys, color="black", lw=1.3, zorder=3)
    xc = x0 + pos * (x1 - x0)
    yc = y0 - 0.45 * 4 * pos * (1 - pos)
    _box(side, xc - 0.35, 0.15, 0.7, max(yc - 0.15, 0.2), c["carriage"], zorder=4)
    side.plot([xc + 0.2, xc + 0.32], [0.15, -0.25], color="black", lw=2, zorder=4)
    _arrow(side, (xc - 0.5, yc + 0.35), (xc - 1.6, yc + 0.35), color=c["carriage"])
    side.text(0.9, 2.95, "Main Unit", ha="center", fontweight="bold")
    side.text(
        0.9, -1.0, "winch, motor, battery,\nPV and wind turbine", ha="center", va="top", fontsize=8
    )
    side.text(11.2, 1.45, "Anchor", ha="center", fontweight="bold")
    side.text(11.2, -1.0, "sheave on\nhelical piles", ha="center", va="top", fontsize=8)
    side.text(
        xc, yc + 0.65, f"carriage, {mass:.0f} kg", ha="center", fontsize=9, color=c["carriage"]
    )
    side.text((x0 + x1) / 2 + 2.2, 1.25, "tensioned cable", ha="center", fontsize=9)
    side.annotate(
        "",
        xy=(x0, 3.4),
        xytext=(x1, 3.4),
        arrowprops={"arrowstyle": "<->", "color": c["limit"]},
    )
    side.text((x0 + x1) / 2, 3.55, f"span {span:.0f} m", ha="center", fontsize=9)
    side.text(-0.9, 3.9, "(a) side view (not to scale)", fontsize=9.5)

    # (b) plan view: field, headlands, worked strips behind the modules, the cable.
    _blank(plan, (-1.0, 13.0), (-0.8, 5.0))
    plan.add_patch(Rectangle((1.8, 0.0), 8.8, 4.4, color=FIELD_COLOR, zorder=0))
    for x in (0.0, 10.6):
        plan.add_patch(
            Rectangle(
                (x, 0.0), 1.8 if x == 0 else 1.2, 4.4, color=GROUND_COLOR, alpha=0.45, zorder=0
            )
        )
    for k in range(4):
        plan.add_patch(
            Rectangle((1.8, 0.2 + 0.3 * k), 8.8, 0.28, color=c["carriage"], alpha=0.25, zorder=1)
        )
    y_cable = 0.2 + 0.3 * 4 + 0.14
    _box(plan, 0.4, y_cable - 0.35, 1.0, 0.7, c["main_unit"])
    _box(plan, 10.8, y_cable - 0.3, 0.8, 0.6, c["anchor"])
    plan.plot([1.4, 10.8], [y_cable, y_cable], color="black", lw=1.3)
    _box(plan, xc - 0.18, y_cable - 0.2, 0.36, 0.4, c["carriage"], zorder=4)
    _arrow(plan, (0.9, y_cable + 0.55), (0.9, y_cable + 1.25), color=c["main_unit"])
    _arrow(plan, (11.2, y_cable + 0.5), (11.2, y_cable + 1.2), color=c["anchor"])
    plan.text(0.9, 4.6, "headland", ha="center", fontsize=8)
    plan.text(11.2, 4.6, "headland", ha="center", fontsize=8)
    plan.text(6.2, 4.6, "field: only the carriage enters it", ha="center", fontsize=9)
    plan.text(6.2, 0.65, "worked strips", ha="center", fontsize=8)
    plan.text(2.0, y_cable + 1.05, f"modules step one strip ({width:g} m) per round", fontsize=8)
    plan.text(-0.9, -0.6, "(b) plan view", fontsize=9.5)
    return fig


def module_diagram(
    mu_mass_kg: float = 1400.0,
    anchor_mass_kg: float = 600.0,
    pv_area_m2: float = 15.0,
    wind_power_w: float = 600.0,
    battery_kwh: float = 9.0,
    mu_augers: int = 4,
    anchor_augers: int = 9,
) -> Figure:
    """Block diagram of the two modules (the paper's fig:f0a).

    Parameters
    ----------
    mu_mass_kg, anchor_mass_kg : float
        Module masses printed under each block [kg].
    pv_area_m2 : float
        Deployable PV area on the Main Unit [m²].
    wind_power_w : float
        Rated power of the small vertical-axis wind turbine [W].
    battery_kwh : float
        Main battery capacity [kWh].
    mu_augers, anchor_augers : int
        Parallel auger drives of the Main Unit and the Anchor (the Anchor's in a square
        cluster when the count is a square), each in [1, :data:`MAX_AUGERS`].

    Returns
    -------
    matplotlib.figure.Figure
    """
    mu_mass_kg, anchor_mass_kg, pv_area_m2, wind_power_w, battery_kwh = (
        as_scalar(name, check_positive(name, value, unit=unit))
        for name, value, unit in (
            ("mu_mass_kg", mu_mass_kg, "kg"),
            ("anchor_mass_kg", anchor_mass_kg, "kg"),
            ("pv_area_m2", pv_area_m2, "m²"),
            ("wind_power_w", wind_power_w, "W"),
            ("battery_kwh", battery_kwh, "kWh"),
        )
    )
    mu_augers = check_integer("mu_augers", mu_augers, 1, MAX_AUGERS)
    anchor_augers = check_integer("anchor_augers", anchor_augers, 1, MAX_AUGERS)
    c = plotting.COLORS
    fig, ax = plotting.figure("wide", figsize=(10.0, 4.8))
    _blank(ax, (-3.2, 17.0), (-2.6, 5.2))
    ax.add_patch(Rectangle((-3.2, -0.9), 20.2, 0.25, color=GROUND_COLOR, alpha=0.6, zorder=0))

    # Main Unit: body, PV, VAWT, four subsystem blocks, wheels, augers.
    _box(ax, 0.0, 0.0, 5.6, 3.2, c["main_unit"], alpha=0.25)
    ax.add_patch(
        Polygon([[0.4, 3.2], [3.2, 3.2], [2.7, 4.1], [-0.1, 4.1]], color=c["pv"], zorder=3)
    )
    ax.plot([4.6, 4.6], [3.2, 4.3], color="black", lw=1.2)
    ax.plot([4.3, 4.9], [4.4, 4.4], color=c["wind"], lw=3)
    blocks = [
        (3.3, 1.55, "Winch\n+ drum"),
        (3.3, 0.3, "PMSM motor,\ninverter, gearbox"),
        (0.4, 1.55, f"Battery\n{battery_kwh:g} kWh Li-ion"),
        (0.4, 0.3, "Controller,\nGNSS, BMS"),
    ]
    for x, y, text in blocks:
        _box(ax, x, y, 1.9, 1.0, _SUBSYSTEM, zorder=3)
        ax.text(x + 0.95, y + 0.5, text, ha="center", va="center", fontsize=7.5, zorder=4)
    for x in (0.7, 4.9):
        ax.add_patch(Circle((x, -0.35), 0.3, color="black", zorder=3))
    _augers(ax, np.linspace(1.6, 4.0, int(mu_augers)), -0.05, 0.6)
    ax.text(2.8, 4.45, "Main Unit", ha="center", fontweight="bold")
    ax.text(1.3, 3.62, f"PV {pv_area_m2:g} m²", ha="center", fontsize=7.5, zorder=4)
    ax.text(5.0, 4.7, f"VAWT {wind_power_w:g} W", ha="center", fontsize=7.5)
    ax.text(
        2.8,
        -1.7,
        f"{int(mu_augers)} parallel auger drives (self-anchoring)\n≈{mu_mass_kg / 1000:.1f} t",
        ha="center",
        fontsize=8,
    )

    # Cable from the drum to the Anchor's sheave, with the reaction the Anchor resists.
    ax.plot([5.6, 11.0 + 1.7], [2.05, 2.95], color="black", lw=1.6, zorder=2)
    ax.text(8.3, 2.75, "cable", ha="center", fontsize=8, rotation=9)

    # Anchor: sheave, controller, aux pack, wheels, a square cluster of augers.
    ax0 = 11.0
    _box(ax, ax0, 0.0, 3.4, 2.4, c["anchor"], alpha=0.3)
    ax.add_patch(Circle((ax0 + 1.7, 2.95), 0.22, color=c["steel"], zorder=3))
    ax.text(ax0 + 2.05, 3.15, "sheave", fontsize=7.5)
    _box(ax, ax0 + 0.3, 1.3, 1.9, 0.8, _SUBSYSTEM, zorder=3)
    ax.text(ax0 + 1.25, 1.7, "Controller, GNSS", ha="center", va="center", fontsize=7.5, zorder=4)
    _box(ax, ax0 + 0.3, 0.25, 1.9, 0.8, _SUBSYSTEM, zorder=3)
    ax.text(
        ax0 + 1.25,
        0.65,
        f"Aux pack\n({int(anchor_augers)} auger drives)",
        ha="center",
        va="center",
        fontsize=7.5,
        zorder=4,
    )
    for x in (ax0 + 0.5, ax0 + 2.9):
        ax.add_patch(Circle((x, -0.3), 0.25, color="black", zorder=3))
    side = math.isqrt(int(anchor_augers))
    cluster = f"{side}×{side} cluster" if side * side == anchor_augers else "cluster"
    _augers(ax, np.linspace(ax0 + 0.9, ax0 + 2.5, min(int(anchor_augers), 5)), -0.05, 0.7)
    ax.text(ax0 + 1.7, 4.45, "Anchor", ha="center", fontweight="bold")
    ax.text(
        ax0 + 1.7,
        -1.9,
        f"{int(anchor_augers)} parallel auger drives ({cluster})\n≈{anchor_mass_kg:.0f} kg; "
        "no winch, no PV, no main battery",
        ha="center",
        fontsize=8,
    )
    _arrow(ax, (ax0 + 3.7, 1.2), (ax0 + 5.6, 1.2), color=c["khand"], lw=2.0)
    ax.text(ax0 + 4.65, 1.4, "F_cable", ha="center", fontsize=8.5, color=c["khand"])
    return fig


def operating_round(
    span_m: float = 50.0,
    strip_width_m: float = 1.5,
    speed_kmh: tuple[float, float] = (1.0, 2.5),
) -> Figure:
    """One round of work, bird's-eye view, in two panels (the paper's fig:f0c).

    Parameters
    ----------
    span_m : float
        Cable span [m].
    strip_width_m : float
        Strip width, the lateral step of both modules after each round [m].
    speed_kmh : tuple of float
        Range of the loaded carriage speed (low, high) [km/h].

    Returns
    -------
    matplotlib.figure.Figure
        (a) loaded pull toward the Main Unit; (b) return leg and lateral step.
    """
    span = as_scalar("span_m", check_positive("span_m", span_m, unit="m"))
    width = as_scalar("strip_width_m", check_positive("strip_width_m", strip_width_m, unit="m"))
    speeds = check_positive("speed_kmh", speed_kmh, unit="km/h")
    if speeds.shape != (2,):
        raise ParameterError(
            f"speed_kmh: expected a pair (low, high) of speeds in km/h, got shape {speeds.shape}"
        )
    lo, hi = (float(v) for v in speeds)
    if lo > hi:
        raise ParameterError(f"speed_kmh: got ({lo}, {hi}); the low speed must not exceed the high")
    c = plotting.COLORS
    fig, axes = plotting.figure("wide", 2, 1, figsize=(9.0, 5.6))
    titles = ("(a) forward leg: loaded pull", "(b) return leg and step")
    for k, (ax, title) in enumerate(zip(axes, titles, strict=True)):
        _blank(ax, (-1.2, 9.2), (-0.4, 2.9))
        ax.add_patch(Rectangle((0.8, 0.0), 6.4, 2.4, color=FIELD_COLOR, zorder=0))
        ax.add_patch(Rectangle((0.8, 0.9), 6.4, 0.6, color=c["carriage"], alpha=0.25, zorder=1))
        ax.text(-1.1, 2.65, title, fontsize=9.5)
        _box(ax, -0.2, 0.85, 0.9, 0.7, c["main_unit"])
        ax.text(0.25, 1.2, "MU", ha="center", va="center", fontsize=8, color="white", zorder=5)
        _box(ax, 7.3, 0.9, 0.8, 0.6, c["anchor"])
        ax.text(7.7, 1.2, "Anchor", ha="center", va="center", fontsize=7, zorder=5)
        if k == 0:
            ax.plot([0.7, 7.3], [1.2, 1.2], color="black", lw=1.6)
            _box(ax, 4.6, 1.02, 0.35, 0.36, c["carriage"], zorder=4)
            _arrow(ax, (4.5, 1.65), (2.9, 1.65), color=c["carriage"])
            ax.text(
                3.7, 1.8, f"loaded, {lo:g}–{hi:g} km/h, tool in the soil", ha="center", fontsize=8
            )
            ax.text(3.0, 0.95, "tension T", ha="center", fontsize=8)
            _arrow(ax, (8.2, 1.2), (9.0, 1.2), color=c["khand"])
            ax.text(8.6, 1.4, "reaction", ha="center", fontsize=7.5, color=c["khand"])
            ax.annotate(
                "",
                xy=(0.8, 0.25),
                xytext=(7.2, 0.25),
                arrowprops={"arrowstyle": "<->", "color": c["limit"]},
            )
            ax.text(4.0, 0.35, f"span L = {span:g} m", ha="center", fontsize=8)
        else:
            ax.plot([0.7, 7.3], [1.2, 1.2], color="black", lw=1.0, ls="--")
            _box(ax, 2.0, 1.02, 0.35, 0.36, c["carriage"], zorder=4)
            _arrow(ax, (2.5, 1.65), (4.3, 1.65), color=c["carriage"])
            ax.text(3.4, 1.8, "tool lifted, back to the Anchor end", ha="center", fontsize=8)
            ax.text(5.3, 0.95, "regenerative braking", ha="center", fontsize=8)
            _box(ax, -0.2, 1.55 + 0.05, 0.9, 0.7, c["main_unit"], alpha=0.35)
            _box(ax, 7.3, 1.55 + 0.05, 0.8, 0.6, c["anchor"], alpha=0.35)
            _arrow(ax, (-0.5, 1.2), (-0.5, 1.95), color=c["main_unit"])
            _arrow(ax, (8.4, 1.2), (8.4, 1.95), color=c["anchor"])
            ax.text(8.55, 0.6, f"both step w = {width:g} m", ha="center", fontsize=8)
    return fig


def coverage_comparison(
    tractor_fraction_pct: float,
    carriage_fraction_pct: float,
    n_strips: int = 8,
    carriage_mass_kg: float = 250.0,
) -> Figure:
    """Tractor boustrophedon against CableTract strips, bird's-eye (the paper's fig:f0d).

    Parameters
    ----------
    tractor_fraction_pct : float
        Share of the field the tractor's wheels compact in a season [%]; from
        :func:`ctlib.compaction.field_compaction` (decision D-11).
    carriage_fraction_pct : float
        Share the carriage compacts in a season [%], same source.
    n_strips : int
        Passes (tractor) and cable strips (CableTract) drawn.
    carriage_mass_kg : float
        Carriage mass printed on panel (b) [kg].

    Returns
    -------
    matplotlib.figure.Figure
        (a) tractor, (b) CableTract; each title carries its compacted fraction.
    """
    t_pct = as_scalar(
        "tractor_fraction_pct",
        check_in_range("tractor_fraction_pct", tractor_fraction_pct, 0.0, 100.0),
    )
    c_pct = as_scalar(
        "carriage_fraction_pct",
        check_in_range("carriage_fraction_pct", carriage_fraction_pct, 0.0, 100.0),
    )
    n = check_integer("n_strips", n_strips, 2, 40)
    mass = as_scalar(
        "carriage_mass_kg", check_positive("carriage_mass_kg", carriage_mass_kg, unit="kg")
    )
    c = plotting.COLORS
    fig, (left, right) = plotting.figure("row", 1, 2, figsize=(10.0, 4.2))
    width, height = 7.0, 4.2
    ys = np.linspace(0.4, height - 0.4, n)
    dy = ys[1] - ys[0]

    _blank(left, (-0.3, width + 0.3), (-0.9, height + 0.5))
    left.add_patch(Rectangle((0, 0), width, height, color=FIELD_COLOR, zorder=0))
    # Boustrophedon: straight passes joined by half-circle turns at alternating ends.
    for i, y in enumerate(ys):
        left.plot([0.5, width - 0.5], [y, y], color=c["tractor"], lw=2.2, ls="--")
        if i < n - 1:
            theta = np.linspace(-np.pi / 2, np.pi / 2, 30)
            cx = width - 0.5 if i % 2 == 0 else 0.5
            sign = 1 if i % 2 == 0 else -1
            left.plot(
                cx + sign * dy / 2 * np.cos(theta),
                y + dy / 2 + dy / 2 * np.sin(theta),
                color=c["tractor"],
                lw=2.2,
                ls="--",
            )
    left.add_patch(Rectangle((width - 0.9, ys[-1] - 0.15), 0.4, 0.3, color=c["tractor"], zorder=3))
    left.set_title(f"(a) tractor: {t_pct:.0f} % of the field compacted per season")
    left.text(
        width / 2,
        -0.5,
        "the tractor drives over the whole field on every pass",
        ha="center",
        fontsize=8.5,
    )

    _blank(right, (-0.3, width + 0.3), (-0.9, height + 0.5))
    right.add_patch(Rectangle((0, 0), width, height, color=FIELD_COLOR, zorder=0))
    for x in (0.4, width - 0.4):
        right.plot([x, x], [0.3, height - 0.3], color=c["carriage"], lw=3.0)
    for y in ys:
        right.plot([0.4, width - 0.4], [y, y], color=c["carriage"], lw=1.2, alpha=0.6)
    ymid = ys[n // 2]
    _box(right, 0.2, ymid - 0.18, 0.4, 0.36, c["main_unit"], zorder=4)
    _box(right, width - 0.6, ymid - 0.18, 0.4, 0.36, c["anchor"], zorder=4)
    _box(right, width / 2 - 0.13, ymid - 0.12, 0.26, 0.24, c["carriage"], zorder=5)
    right.text(0.4, ymid + 0.3, "MU", ha="center", fontsize=8)
    right.text(width - 0.4, ymid + 0.3, "Anchor", ha="center", fontsize=8)
    right.set_title(f"(b) CableTract: {c_pct:.1f} % compacted per season")
    right.text(
        width / 2,
        -0.5,
        f"modules walk the headlands; only the {mass:.0f} kg carriage crosses",
        ha="center",
        fontsize=8.5,
    )
    return fig
