"""Figures of the co-design robustness chapter (verification study S4, chapter 12)."""

from __future__ import annotations

from matplotlib.figure import Figure

from ctlib import plotting
from ctlib.physics import anchor
from ctlib.verification.s4_codesign import model
from ctlib.verification.s4_codesign.study import Result

__all__ = ["sweep_panels"]


def sweep_panels(result: Result) -> Figure:
    """fig:f22: the S4 sweep in four panels against the achieved reference draft [kN].

    (a) energy per decare, (b) off-grid daily area, (c) required augers on every capacity
    reference with the installed count dashed, (d) replacement-frame NPV off-grid and
    grid-backed. The reference is starred and the marked shortfall point dotted in each panel.

    Parameters
    ----------
    result : ctlib.verification.s4_codesign.Result
        A run of the study (its dense sweep is drawn).

    Returns
    -------
    matplotlib.figure.Figure
    """
    dense = result.dense()
    rows = result.rows()
    ref, mark = rows["ref"], rows["mark"]
    fig, axes = plotting.figure("grid", 2, 2, sharex=True)
    x_kn = dense.draft_n / 1e3
    mark_kn = result.mark_draft_n / 1e3
    ax_e, ax_t, ax_n, ax_v = axes.ravel()

    ax_e.plot(x_kn, dense.energy_wh_per_decare, color=plotting.COLORS["cabletract"])
    plotting.label(ax_e, "", "Energy per decare [Wh/dec]", "(a) Energy intensity")
    ax_t.plot(x_kn, dense.decares_per_day_offgrid, color=plotting.COLORS["cabletract"])
    plotting.label(ax_t, "", "Off-grid throughput [dec/day]", "(b) Off-grid daily area")
    for name, counts in dense.augers.items():
        ax_n.step(
            x_kn,
            counts,
            where="post",
            color=model.CAPACITY_COLORS[name],
            ls=":" if name == "s7_medium_dense" else "-",
            label=f"{model.CAPACITY_LABELS[name]}, {dense.capacities_n[name]:.0f} N",
        )
    ax_n.axhline(anchor.ANCHOR_AUGERS, color=plotting.COLORS["limit"], ls="--", lw=1.0)
    ax_n.annotate(
        f"{anchor.ANCHOR_AUGERS} augers installed",
        (x_kn[0], anchor.ANCHOR_AUGERS),
        xytext=(2, 3),
        textcoords="offset points",
        fontsize=8.5,
        color=plotting.COLORS["limit"],
    )
    plotting.label(
        ax_n, "Achieved reference draft [kN]", "Required augers [-]", "(c) Anchor augers"
    )
    ax_n.legend(loc="upper left", bbox_to_anchor=(0.0, 0.93), fontsize=8)
    ax_v.plot(
        x_kn,
        dense.npv_offgrid_eur,
        color=plotting.COLORS["cabletract"],
        label="off-grid (no grid energy)",
    )
    ax_v.plot(
        x_kn,
        dense.npv_grid_backed_eur,
        color=plotting.COLORS["grid"],
        ls="--",
        label="grid-backed: extra energy bought",
    )
    ax_v.set_ylim(0, 1.2 * dense.npv_offgrid_eur.max())
    plotting.label(
        ax_v,
        "Achieved reference draft [kN]",
        "Replacement-frame NPV [EUR]",
        f"(d) NPV at {result.params.farm_area_ha_per_yr:.0f} ha/yr",
    )
    ax_v.legend(loc="lower left")
    series = {
        ax_e: "energy_wh_per_decare",
        ax_t: "decares_per_day_offgrid",
        ax_n: "augers_khand_2024",
        ax_v: "npv_offgrid_eur",
    }
    for ax, key in series.items():
        ax.axvline(mark_kn, color=plotting.COLORS["reference"], ls=":", lw=0.9)
        ax.plot([mark_kn], [mark[key]], "o", color=plotting.COLORS["reference"], ms=5)
        plotting.mark_reference(ax, x_kn[0], ref[key], "" if ax is ax_n else "reference")
    ax_e.annotate(
        f"{result.config.shortfall_fraction:.2f}x point",
        (mark_kn, mark["energy_wh_per_decare"]),
        xytext=(6, -14),
        textcoords="offset points",
        fontsize=8.5,
    )
    return fig
