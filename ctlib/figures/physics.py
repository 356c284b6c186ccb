"""Figures of the physics chapter (notebooks/02_physics.py).

Each function evaluates the models of :mod:`ctlib.physics` and returns the
:class:`~matplotlib.figure.Figure` the chapter shows.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from ctlib import plotting
from ctlib.params import ReferenceParams
from ctlib.physics import (
    anchor,
    cables,
    catenary,
    chapter,
    drafts,
    drivetrain,
    motor,
    regen,
    tension,
)

__all__ = ["ROPE_COLORS", "SAG_SPANS_M", "anchor_load", "motor_power", "regen_energy", "sag"]

#: Colour of each rope on :func:`sag`.
ROPE_COLORS = {
    "steel_6x19_iwrc_8mm": plotting.COLORS["steel"],
    "dyneema_sk78_8mm_12strand": plotting.COLORS["dyneema"],
    "uhmwpe_spectra_8mm": plotting.COLORS["spectra"],
}
#: Spans of the sag figure (fig:f1). [m]
SAG_SPANS_M = np.array([50.0, 75.0, 100.0])


def sag(p: ReferenceParams, cable_id: str = cables.DESIGN_CABLE) -> Figure:
    """Midspan sag [m] against horizontal tension [kN] for every rope at :data:`SAG_SPANS_M`.

    Exact catenary and parabola, with the sag limit and the design rope's sag floor at the span of
    ``p`` and at the long span marked.
    """
    t_h = np.geomspace(200.0, 25_000.0, 80)
    table = cables.cable_table()
    w = table["weight_n_per_m"].to_numpy()[:, None, None]
    spans = SAG_SPANS_M[None, :, None]
    sag_exact = catenary.sag_exact_m(t_h[None, None, :], w, spans)
    sag_par = catenary.sag_parabolic_m(t_h[None, None, :], w, spans)
    sag_limit_m = catenary.FIG_F1_SAG_LIMIT_M
    w_design = cables.cable(cable_id).weight_n_per_m
    t50 = catenary.sag_floor_tension_n(w_design, p.span_m, sag_limit_m)
    t100 = catenary.sag_floor_tension_n(w_design, chapter.LONG_SPAN_M, sag_limit_m)
    fig, ax = plotting.figure()
    # the design rope is drawn last and thicker: Spectra's curves would otherwise hide it
    draw_order = sorted(range(len(table)), key=lambda k: table.index[k] == cable_id)
    for i in draw_order:
        rid, row = table.index[i], table.iloc[i]
        for j, span in enumerate(SAG_SPANS_M):
            ax.plot(
                t_h / 1e3,
                sag_exact[i, j],
                color=ROPE_COLORS.get(rid, plotting.COLORS["reference"]),
                ls=plotting.LINESTYLES[f"span_{span:.0f}"],
                lw=2.4 if rid == cable_id else 1.3,
                label=f"{row['label']}, {span:.0f} m",
            )
            ax.plot(t_h / 1e3, sag_par[i, j], color=plotting.COLORS["reference"], ls=":", lw=0.7)
    ax.axhline(sag_limit_m, color=plotting.COLORS["limit"], lw=1.2)
    ax.annotate(
        f"sag limit {sag_limit_m:.1f} m",
        (6, sag_limit_m),
        xytext=(0, 4),
        textcoords="offset points",
        color=plotting.COLORS["limit"],
        fontsize=9,
    )
    plotting.mark_reference(ax, t50 / 1e3, sag_limit_m, f"{t50:.0f} N at {p.span_m:.0f} m")
    plotting.mark_reference(ax, t100 / 1e3, sag_limit_m, f"{t100:.0f} N at 100 m")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_ylim(1e-3, 50)
    plotting.label(ax, "Horizontal cable tension $T_h$ [kN]", "Midspan sag $s$ [m]")
    ax.legend(ncol=3, fontsize=7.5, loc="lower left")
    return fig


def anchor_load(p: ReferenceParams, cable_id: str = cables.DESIGN_CABLE) -> Figure:
    """Cable tension at the Anchor and the augers required against the implement draft.

    Left: cable tension at the Anchor [N] against the implement draft [N], with the sag-bound range
    and the nominal capacity of n augers on both references. Right: augers required [-] with the
    working safety factor.
    """
    w = cables.cable(cable_id).weight_n_per_m
    khand_n = anchor.auger_capacity_n(anchor.WORST_CASE)
    magnum_n = anchor.auger_capacity_n(anchor.NOMINAL)
    n9 = anchor.ANCHOR_AUGERS
    p90_n = motor.REFERENCE_P90_DRAFT_N
    thr_f2 = tension.sag_bound_threshold_n(w, p.span_m)
    tb_ref = tension.tension_balance(np.array([p.draft_n, p90_n]), w, p.span_m)
    draft_sweep = np.arange(200.0, 4001.0, 200.0)
    draft_fine = np.linspace(0.0, 4000.0, 801)
    tb = tension.tension_balance(draft_fine, w, p.span_m)
    fig, (ax, ax2) = plotting.figure("row", 1, 2)
    ax.axvspan(0, thr_f2, color=plotting.COLORS["limit"], alpha=0.15, lw=0)
    ax.annotate(
        "sag-bound", (thr_f2 / 2, 4150), ha="center", fontsize=9, color=plotting.COLORS["limit"]
    )
    for n in range(1, n9 + 2):
        ax.axhline(
            n * khand_n,
            color=plotting.COLORS["khand"],
            ls="--",
            lw=1.6 if n == n9 else 0.6,
            alpha=1.0 if n == n9 else 0.6,
        )
    for n in (1, 2):
        ax.axhline(n * magnum_n, color=plotting.COLORS["magnum"], lw=0.9)
    allow_9 = float(anchor.allowable_load_n(n9, khand_n))
    ax.axhline(allow_9, color=plotting.COLORS["khand"], ls=":", lw=1.4)
    ax.annotate(
        f"{n9} × {khand_n:.0f} N = {n9 * khand_n / 1e3:.1f} kN"
        f" (allowable {allow_9 / 1e3:.2f} kN dotted)",
        (1100, n9 * khand_n),
        xytext=(0, 3),
        textcoords="offset points",
        ha="left",
        fontsize=8.5,
        color=plotting.COLORS["khand"],
    )
    ax.plot(
        draft_fine, tb.tension_anchor_n, color=plotting.COLORS["anchor"], lw=2.2, label="Anchor"
    )
    ax.plot(
        draft_sweep,
        tension.tension_balance(draft_sweep, w, p.span_m).tension_anchor_n,
        "o",
        ms=3.5,
        color=plotting.COLORS["anchor"],
    )
    for load in (p.draft_n, p90_n):
        ax.axvline(load, color=plotting.COLORS["reference"], ls=":", lw=1)
    plotting.mark_reference(ax, p.draft_n, tb_ref.tension_anchor_n[0], "P50")
    plotting.mark_reference(ax, p90_n, tb_ref.tension_anchor_n[1], "P90")
    ax.set_xlim(0, 4000)
    ax.set_ylim(0, 4400)
    plotting.label(ax, "Implement draft $F_d$ [N]", "Cable tension at the Anchor [N]")
    ax.plot([], [], color=plotting.COLORS["khand"], ls="--", lw=0.8, label="n × 400 N")
    ax.plot([], [], color=plotting.COLORS["magnum"], lw=0.9, label="n × 2 kN")
    ax.legend(loc="lower right")
    n_khand = anchor.augers_required(tb.tension_anchor_n, khand_n)
    n_magnum = anchor.augers_required(tb.tension_anchor_n, magnum_n)
    ax2.step(
        draft_fine, n_khand, where="post", color=plotting.COLORS["khand"], ls="--", label="400 N"
    )
    ax2.step(draft_fine, n_magnum, where="post", color=plotting.COLORS["magnum"], label="2 kN")
    ax2.axhline(n9, color=plotting.COLORS["limit"], lw=1.2)
    ax2.annotate("installed", (200, n9), xytext=(0, 3), textcoords="offset points", fontsize=9)
    for load in (p.draft_n, p90_n):
        ax2.axvline(load, color=plotting.COLORS["reference"], ls=":", lw=1)
    ax2.set_xlim(0, 4000)
    ax2.set_ylim(0, 13)
    plotting.label(ax2, "Implement draft $F_d$ [N]", "Augers required [-]")
    ax2.legend(title="per-auger capacity", loc="upper left")
    return fig


def motor_power(p: ReferenceParams, motor_speed_kmh: float = motor.MOTOR_SPEED_KMH) -> Figure:
    """Continuous (P50) and peak (P90) motor power [kW] of each implement.

    The implements of :func:`ctlib.physics.chapter.chapter_drafts`, after the codesigned reference,
    on both drivetrain presets, with the ratings of the selected motor.
    """
    cd = chapter.chapter_drafts()
    table = pd.concat([drafts.reference_drafts(), cd.table]) if cd.from_soil else cd.table
    power = motor.implement_motor_power(table, motor_speed_kmh)
    labels = pd.concat([pd.Series({"codesigned reference": "reference (P50/P90)"}), cd.labels])
    order = list(table.index)
    x = np.arange(len(order))
    width = 0.2
    cont_kw, peak_kw = p.motor_continuous_w / 1e3, p.motor_peak_w / 1e3
    fig, ax = plotting.figure("wide")
    for k, preset in enumerate(drivetrain.PRESETS):
        rows = power[power["preset"] == preset].set_index("implement").loc[order]
        color = plotting.COLORS[preset]
        eta_k = rows["eta"].iloc[0]
        ax.bar(
            x + (2 * k - 1.5) * width,
            rows["continuous_kw"],
            width,
            color=color,
            label=f"{preset}, continuous (η {eta_k:.2f})",
        )
        ax.bar(
            x + (2 * k - 0.5) * width,
            rows["peak_kw"],
            width,
            color="white",
            edgecolor=color,
            hatch="///",
            label=f"{preset}, peak (η {eta_k:.2f})",
        )
    for rating_kw, ls, text in ((cont_kw, "-", "continuous"), (peak_kw, "--", "peak")):
        ax.axhline(rating_kw, color=plotting.COLORS["limit"], lw=1.2, ls=ls)
        ax.annotate(
            f"{rating_kw:.1f} kW {text}",
            (len(order) - 0.5, rating_kw),
            xytext=(0, 3),
            textcoords="offset points",
            ha="right",
            fontsize=8.5,
        )
    ax.set_xticks(x)
    ax.set_xticklabels(
        [str(labels[i]).replace("codesigned ", "").replace(" (", "\n(") for i in order],
        rotation=35,
        ha="right",
        fontsize=8,
    )
    ax.grid(axis="x", visible=False)
    ax.axvspan(-0.5, 0.5, color=plotting.COLORS["limit"], alpha=0.12, lw=0)
    plotting.label(ax, "", "Motor power [kW]")
    ax.legend(ncol=2, fontsize=8, loc="upper right")
    return fig


def regen_energy(p: ReferenceParams, credit_kj: float) -> Figure:
    """Energy recovered on one return leg [kJ] against the downhill grade [%] (eq:regen).

    With the threshold grade and ``credit_kj``, what the energy budget's efficiency credit is worth
    per round [kJ] (``credit_kj`` of :func:`ctlib.physics.chapter.summary`).
    """
    threshold_grade = regen.regen_threshold_grade_pct()
    grade = np.linspace(0.0, 15.0, 301)
    e_regen = regen.regen_energy_j(regen.grade_to_slope_rad(grade), p.span_m, p.carriage_mass_kg)
    fig, ax = plotting.figure()
    ax.plot(grade, e_regen / 1e3, color=plotting.COLORS["cabletract"], label="eq:regen")
    ax.axvline(threshold_grade, color=plotting.COLORS["limit"], ls=":", lw=1)
    ax.annotate(
        f"tan θ = μ_r ({threshold_grade:.0f} %)",
        (threshold_grade, 0.2),
        xytext=(4, 0),
        textcoords="offset points",
        fontsize=9,
    )
    ax.axhline(credit_kj, color=plotting.COLORS["reference"], ls="--", lw=1.2)
    ax.annotate(
        f"budget credit {credit_kj:.1f} kJ per round",
        (0.3, credit_kj),
        xytext=(0, -12),
        textcoords="offset points",
        fontsize=9,
    )
    plotting.mark_reference(ax, 0.0, 0.0, "flat field: 0 J")
    ax.set_xlim(-0.3, 15)
    ax.set_ylim(-0.3, 10)
    plotting.label(ax, "Downhill grade of the return leg [%]", "Recovered energy per round [kJ]")
    ax.legend(loc="upper left")
    return fig
