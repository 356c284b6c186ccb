"""Figures of the reference-design chapter (notebooks/01_reference_design.py).

Each function evaluates the screening model (:mod:`ctlib.screening`) and returns the
:class:`~matplotlib.figure.Figure` the chapter shows.
"""

from __future__ import annotations

import matplotlib as mpl
from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from ctlib import plotting, screening
from ctlib.constants import SECONDS_PER_HOUR
from ctlib.errors import ParameterError
from ctlib.params import ReferenceParams
from ctlib.validation import as_float_array

__all__ = ["FLAG_COLORS", "area_limits", "flag_map", "round_energy"]

#: Colour of each feasibility flag's boundary on :func:`flag_map`.
FLAG_COLORS = {
    "loaded_speed": plotting.COLORS["tractor"],
    "travel_speed": plotting.COLORS["pv"],
    "motor_power": plotting.COLORS["main_unit"],
    "rope_tension": plotting.COLORS["khand"],
    "sag": plotting.COLORS["anchor"],
    "time_budget": plotting.COLORS["reposition"],
    "battery": plotting.COLORS["cabletract"],
}


def round_energy(p: ReferenceParams) -> Figure:
    """Stacked bar of the battery energy of one round [kJ].

    The three work terms of eq:pass and the drivetrain losses at the effective efficiency
    ``p.eta_effective``.
    """
    split = screening.work_split(p)
    work_j = float(split["total_j"])
    energy_j = work_j / float(p.eta_effective)
    parts = {
        "draft $F_dL$": (float(split["draft_j"]), plotting.COLORS["draft"]),
        "transport $F_iL$": (float(split["transport_j"]), plotting.COLORS["transport"]),
        "repositioning $F_sW$": (float(split["reposition_j"]), plotting.COLORS["reposition"]),
        "drivetrain losses": (energy_j - work_j, plotting.COLORS["losses"]),
    }
    fig, ax = plotting.figure("wide", figsize=(9.0, 2.6))
    left_kj = 0.0
    for name, (value_j, color) in parts.items():
        value_kj = value_j / 1e3
        ax.barh(0, value_kj, left=left_kj, color=color, edgecolor="white", label=name)
        if value_j / energy_j > 0.05:
            ax.text(
                left_kj + value_kj / 2,
                0,
                f"{value_kj:.1f} kJ\n{100 * value_j / energy_j:.0f} %",
                ha="center",
                va="center",
                color="white",
                fontsize=9,
            )
        left_kj += value_kj
    ax.set_yticks([])
    ax.set_xlim(0, left_kj)
    plotting.label(
        ax,
        "Battery energy per round [kJ]",
        "",
        f"One round: {energy_j / SECONDS_PER_HOUR:.1f} Wh "
        f"drawn from the battery at $\\eta_{{eff}}$ = {float(p.eta_effective):.3f}",
    )
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.35), ncol=4)
    ax.grid(axis="y", visible=False)
    return fig


def area_limits(p: ReferenceParams, draft_n: object = screening.AREA_SWEEP_DRAFT_N) -> Figure:
    """The three daily-area limits [dec/day] (the paper's eq:time) against the implement draft [N].

    All other parameters of ``p`` unchanged, with the reference marked. ``draft_n`` is a 1-d
    sweep of drafts (at least two).
    """
    drafts = as_float_array("draft_n", draft_n)
    if drafts.ndim != 1 or drafts.size < 2:
        raise ParameterError(
            f"draft_n: expected a 1-d sweep of at least 2 drafts [N], got shape {drafts.shape}"
        )
    sweep = screening.evaluate(p.replace(draft_n=draft_n))
    ref = screening.evaluate(p).scalar()
    fig, ax = plotting.figure()
    curves = (
        (sweep.decares_per_day_offgrid, "cabletract", "-", "energy-limited, off-grid"),
        (sweep.decares_per_day_energy, "pv", "--", "energy-limited, grid-backed"),
        (sweep.decares_per_day_time, "limit", ":", f"time-limited at {p.speed_ref_kmh:g} km/h"),
        (sweep.decares_per_day_power, "tractor", "-.", "power-limited (motor peak)"),
    )
    for values, color, ls, label in curves:
        ax.plot(draft_n, values, color=plotting.COLORS[color], ls=ls, label=label)
    plotting.mark_reference(ax, p.draft_n, ref["decares_per_day_offgrid"], "reference")
    ax.set_ylim(0, 40)
    plotting.label(ax, "Implement draft $F_d$ [N]", "Daily area [decares/day]")
    ax.legend(loc="upper right")
    return fig


def flag_map(p: ReferenceParams, grid: screening.ScreeningResult | None = None) -> Figure:
    """Number of raised feasibility flags [-] over span [m] and draft [N].

    Shading, with the boundary of each flag's region; ``grid`` is :func:`ctlib.screening.flag_map`
    of ``p`` (computed when not given).
    """
    grid = screening.flag_map(p) if grid is None else grid
    span_m, draft_n = screening.FLAG_MAP_SPAN_M, screening.FLAG_MAP_DRAFT_N
    fig, ax = plotting.figure()
    n_max = len(screening.FLAGS)
    mesh = ax.pcolormesh(
        span_m,
        draft_n,
        grid.n_flags,
        cmap=mpl.colormaps["Greys"].resampled(n_max + 1),
        vmin=-0.5,
        vmax=n_max + 0.5,
        shading="nearest",
        alpha=0.6,
    )
    fig.colorbar(mesh, ax=ax, ticks=range(n_max + 1), label="raised flags [-]")
    handles = []
    for name in screening.FLAGS:
        raised = getattr(grid, f"flag_{name}").astype(float)
        if raised.min() == raised.max():
            continue  # raised nowhere (or everywhere) on this map: no boundary to draw
        ax.contour(span_m, draft_n, raised, levels=[0.5], colors=[FLAG_COLORS[name]])
        handles.append(Line2D([], [], color=FLAG_COLORS[name], label=name.replace("_", " ")))
    plotting.mark_reference(ax, p.span_m, p.draft_n, "reference")
    plotting.label(ax, "Span $L$ [m]", "Implement draft $F_d$ [N]")
    ax.legend(handles=handles, loc="upper right", title="flag boundary")
    return fig
