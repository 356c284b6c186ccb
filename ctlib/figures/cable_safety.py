"""Figures of the cable-safety chapter (S2, ``notebooks/15_cable_safety.py``)."""

from __future__ import annotations

from matplotlib.figure import Figure

from ctlib import plotting
from ctlib.physics.cables import cable_table
from ctlib.verification import s2_cable

__all__ = ["ROPE_COLORS", "safety_panels"]

#: Rope id -> colour of the book (the physics chapter uses the same three).
ROPE_COLORS = {
    "steel_6x19_iwrc_8mm": plotting.COLORS["steel"],
    "dyneema_sk78_8mm_12strand": plotting.COLORS["dyneema"],
    "uhmwpe_spectra_8mm": plotting.COLORS["spectra"],
}


def safety_panels(result: s2_cable.Result) -> Figure:
    """fig:f25: snap-back, bending fatigue and galloping of the cable.

    (a) snap-back velocity and exclusion radius over tension, (b) bending-fatigue life over the
    sheave ratio against the UV/abrasion interval, (c) the iced galloping band against the monthly
    mean winds of every site.

    Parameters
    ----------
    result : ctlib.verification.s2_cable.Result
        The study at a parameter set.
    """
    ropes, snap, s = cable_table(), result.snap, result.summary()
    fig, (ax_a, ax_b, ax_c) = plotting.figure("row", 1, 3)
    ax_r = ax_a.twinx()
    for rid, g in result.snap_back_curves().groupby("cable_id", sort=False):
        col, lab = ROPE_COLORS[rid], ropes.loc[rid, "label"]
        ax_a.plot(g["tension_n"] / 1e3, g["velocity_m_s"], color=col, label=lab)
        ax_r.plot(g["tension_n"] / 1e3, g["radius_m"], color=col, ls="--", lw=1.1)
        ax_a.plot(
            snap.loc[rid, "working_load_n"] / 1e3,
            snap.loc[rid, "velocity_m_s"],
            marker="*",
            ms=12,
            color=col,
            mec="white",
            ls="none",
        )
        ax_a.axvline(snap.loc[rid, "injury_tension_n"] / 1e3, ymax=0.08, color=col, lw=2.2)
    ax_r.set_ylabel("Exclusion radius R [m] (dashed)")
    ax_r.set_ylim(0, 1.1 * result.span_m)
    ax_r.grid(False)
    plotting.label(ax_a, "Tension T [kN]", "Recoil velocity v [m/s] (solid)", "(a) snap-back")
    ax_a.set_ylim(bottom=0)
    ax_a.legend(loc="upper left")

    ratio = result.config.sheave_ratio_grid()
    for rid, life in zip(ropes.index, result.fatigue_life_grid_yr(), strict=True):
        ax_b.semilogy(ratio, life, color=ROPE_COLORS[rid], label=ropes.loc[rid, "label"])
    ax_b.axhline(s["uv_yr"], color=plotting.COLORS["limit"], lw=1.4)
    ax_b.annotate(
        "UV/abrasion replacement", (10.5, 10.5), fontsize=8.5, color=plotting.COLORS["limit"]
    )
    plotting.mark_reference(ax_b, s["design_sheave_ratio"], s["life_dy_yr"], "design D/d")
    plotting.label(ax_b, "Sheave ratio D/d [-]", "Bending-fatigue life [yr]", "(b) fatigue at 3 kN")
    ax_b.legend(loc="center right")

    ax_c.axhspan(s["gal_lo_m_s"], s["gal_hi_m_s"], color=plotting.COLORS["limit"], alpha=0.3, lw=0)
    ax_c.annotate("iced galloping onset", (1.2, s["gal_hi_m_s"] + 0.08), fontsize=8.5)
    for sid, g in result.winds.groupby("site_id", sort=False):
        ax_c.plot(
            g["month"],
            g["wind_m_s"],
            marker="o",
            ms=3.5,
            color=plotting.SITE_COLORS.get(sid, "k"),
            label=sid,
        )
    ax_c.set_xticks(range(1, 13))
    ax_c.set_ylim(0, 7.0)
    plotting.label(ax_c, "Month", "Mean wind speed [m/s]", "(c) galloping vs site winds")
    ax_c.legend(fontsize=7.5, ncol=3, loc="upper center")
    return fig
