"""Figures of the architectural-variants chapter (``notebooks/09_variants.py``)."""

from __future__ import annotations

import matplotlib.patches as mpatches
import numpy as np
from matplotlib.figure import Figure

from ctlib import params, plotting, variants
from ctlib.params import ReferenceParams

__all__ = ["METRICS", "bars", "plus_plan"]

#: The capex panel is drawn in kEUR.
_EUR_PER_KEUR = 1000.0

#: The five measures of fig-variants-bars: column of :func:`ctlib.variants.compare` -> panel
#: title with unit.
METRICS = {
    "throughput_dec_per_day": "Throughput\n[dec/day]",
    "energy_wh_per_decare": "Energy per decare\n[Wh/dec]",
    "capex_eur": "Capex\n[kEUR]",
    "simple_payback_months": "Simple payback\n[months]",
    "surplus_w": "Surplus power\n[W]",
}


def bars(p: ReferenceParams | None = None) -> Figure:
    """The three compared configurations on five measures, one panel each.

    Each variant's ratio to the baseline is written above its bar; the baseline is outlined.
    The capex is shown in kEUR.

    Parameters
    ----------
    p : ReferenceParams, optional
        The base design (default: the reference).

    Returns
    -------
    matplotlib.figure.Figure
        One row of five panels.
    """
    table = variants.compare(p=p)
    colors = [plotting.COLORS["baseline"], plotting.COLORS["cabletract"], plotting.COLORS["limit"]]
    short = ["baseline", "CableTract+", "unidirect."]
    fig, axes = plotting.figure("row", 1, len(METRICS))
    for ax, (column, title) in zip(axes, METRICS.items(), strict=True):
        values = table[column] / (_EUR_PER_KEUR if column == "capex_eur" else 1.0)
        drawn = ax.bar(range(3), values, color=colors, width=0.7)
        drawn[0].set_edgecolor(plotting.COLORS["reference"])
        drawn[0].set_linewidth(1.8)
        ratio_col = f"{column}_ratio"
        for i, bar in enumerate(drawn[1:], start=1):
            ax.annotate(
                f"{table[ratio_col].iloc[i]:.2f}×",
                (bar.get_x() + bar.get_width() / 2, bar.get_height()),
                xytext=(0, 3),
                textcoords="offset points",
                ha="center",
                fontsize=8.5,
            )
        ax.set_xticks(range(3), short, rotation=30, ha="right")
        ax.set_ylim(0, 1.15 * values.max())
        ax.grid(axis="x", visible=False)
        plotting.label(ax, "", "", title)
    return fig


def plus_plan(p: ReferenceParams | None = None) -> Figure:
    """CableTract+ in plan view (schematic): four corner Main Units, two pulling cables.

    The pulling cables are labelled with the per-cable tension of the variant,
    ``F_d / sqrt 2`` [N].

    Parameters
    ----------
    p : ReferenceParams, optional
        The base design (default: the reference); only the variant's draft is shown.

    Returns
    -------
    matplotlib.figure.Figure
        The schematic, without axes.
    """
    p_plus = variants.cabletract_plus(params.reference() if p is None else p)
    fig, ax = plotting.figure("single")
    field_w, field_h = 10.0, 6.0
    ax.add_patch(
        mpatches.Rectangle(
            (0, 0), field_w, field_h, color=plotting.COLORS["pv"], alpha=0.15, lw=0, zorder=0
        )
    )
    corners = {
        "NW": (0.0, field_h),
        "NE": (field_w, field_h),
        "SW": (0.0, 0.0),
        "SE": (field_w, 0.0),
    }
    carriage = np.array([5.8, 3.2])
    for name, (x, y) in corners.items():
        active = name in ("NW", "SW")
        ax.plot(
            [x, carriage[0]],
            [y, carriage[1]],
            color=plotting.COLORS["cabletract"] if active else plotting.COLORS["limit"],
            lw=2.4 if active else 1.4,
            ls="-" if active else "--",
            zorder=1,
        )
        ax.add_patch(
            mpatches.FancyBboxPatch(
                (x - 0.45, y - 0.35),
                0.9,
                0.7,
                boxstyle="round,pad=0.05",
                color=plotting.COLORS["main_unit"],
                zorder=3,
            )
        )
        ax.text(x, y, "MU", color="white", ha="center", va="center", fontsize=8, zorder=4)
    ax.add_patch(
        mpatches.Rectangle(
            carriage - [0.2, 0.45], 0.4, 0.9, color=plotting.COLORS["carriage"], zorder=3
        )
    )
    ax.annotate(
        "",
        carriage + np.array([1.2, 0]),
        carriage + np.array([0.25, 0]),
        arrowprops={"arrowstyle": "-|>", "color": plotting.COLORS["tractor"], "lw": 1.6},
    )
    ax.text(
        *(carriage + np.array([1.3, 0])), "$F_d$", color=plotting.COLORS["tractor"], va="center"
    )
    ax.text(
        2.2,
        4.9,
        f"$T \\approx F_d/\\sqrt{{2}}$ = {p_plus.draft_n:.0f} N",
        rotation=-22,
        color=plotting.COLORS["cabletract"],
        fontsize=9,
    )
    ax.annotate(
        "2-D sweep",
        carriage + np.array([-0.3, -0.5]),
        xytext=(2.4, 1.0),
        arrowprops={"arrowstyle": "->", "ls": ":", "color": plotting.COLORS["reference"]},
        fontsize=9,
        style="italic",
    )
    ax.text(field_w / 2, -0.9, "rectangular field, no Anchor", ha="center", fontsize=9)
    ax.legend(
        handles=[
            mpatches.Patch(color=plotting.COLORS["cabletract"], label="pulling cable"),
            mpatches.Patch(color=plotting.COLORS["limit"], label="standby cable"),
            mpatches.Patch(color=plotting.COLORS["main_unit"], label="Main Unit"),
            mpatches.Patch(color=plotting.COLORS["carriage"], label="carriage"),
        ],
        loc="upper center",
        bbox_to_anchor=(0.5, -0.08),
        ncol=4,
    )
    ax.set_xlim(-1.0, field_w + 1.0)
    ax.set_ylim(-1.3, field_h + 0.8)
    ax.set_aspect("equal")
    ax.axis("off")
    return fig
