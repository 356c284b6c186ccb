"""Figures of the anchor p–y chapter (verification study S7, chapter 13)."""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from ctlib import plotting
from ctlib.physics import anchor
from ctlib.verification.s7_pile import model
from ctlib.verification.s7_pile.study import SOIL_LABELS, Result

__all__ = ["capacity_panels"]

#: Depths of the p–y curves of panel (a) and their line styles. [m]
PY_DEPTHS_M = (0.25, 0.5, 1.0)
_PY_STYLES = (":", "--", "-")


def capacity_panels(result: Result) -> Figure:
    """fig:f28: p–y curves, head pushover, working capacity, auger counts (four panels).

    (a) API sand p–y curves at three depths in both sands; (b) head load against head
    deflection, free (solid) and fixed (dashed) head, dots at the capacity; (c) the derived
    working capacity per auger against the Khand and Magnum references; (d) augers needed
    against the Anchor load on the three per-auger capacities, the P90 design load marked.

    Parameters
    ----------
    result : ctlib.verification.s7_pile.Result
        A run of the study (its shaft, capacities and auger counts are drawn).

    Returns
    -------
    matplotlib.figure.Figure
    """
    cfg, shaft = result.config, result.config.pile
    limit_mm = 1e3 * cfg.deflection_limit_m
    khand_n = anchor.auger_capacity_n(anchor.WORST_CASE)
    magnum_n = anchor.auger_capacity_n(anchor.NOMINAL)
    derived_n = {s: result.working_n[(s, False)] for s in model.SOILS}
    fig, axes = plotting.figure("grid", 2, 2)
    ax_a, ax_b, ax_c, ax_d = axes.ravel()

    y_mm = np.linspace(0, 20, 201)
    for s in model.SOILS:
        for z, ls in zip(PY_DEPTHS_M, _PY_STYLES, strict=True):
            p = model.py_curve_n_per_m(y_mm[:, None] / 1e3, z, s, shaft.diameter_m)[:, 0]
            ax_a.plot(
                y_mm,
                p / 1e3,
                color=model.SOIL_COLORS[s],
                ls=ls,
                label=f"{SOIL_LABELS[s]}, z = {z:g} m",
            )
    plotting.label(ax_a, "Deflection $y$ [mm]", "Soil reaction $p$ [kN/m]", "(a) p–y curves")
    ax_a.legend(fontsize=7.5, ncol=2)

    y0_mm = np.linspace(0.5, 50, 60)
    for s in model.SOILS:
        for f, ls in ((False, "-"), (True, "--")):
            h = model.pushover(y0_mm / 1e3, s, fixed_head=f, pile=shaft, n_elements=cfg.n_elements)
            head = "fixed" if f else "free"
            ax_b.plot(
                y0_mm, h / 1e3, color=model.SOIL_COLORS[s], ls=ls, label=f"{SOIL_LABELS[s]}, {head}"
            )
            cap_kn = result.single_n[(s, f)] / 1e3
            ax_b.plot(limit_mm, cap_kn, "o", color=model.SOIL_COLORS[s])
            plotting.annotate_value(ax_b, limit_mm, cap_kn, f"{cap_kn:.1f}")
    ax_b.axvline(limit_mm, color=plotting.COLORS["limit"], ls="--", lw=1)
    ax_b.text(
        limit_mm + 1.1,
        1.0,
        f"IBC 2021\n{limit_mm:.1f} mm",
        fontsize=8,
        color=plotting.COLORS["limit"],
    )
    plotting.label(ax_b, "Head deflection $y_0$ [mm]", "Head load $H$ [kN]", "(b) Head pushover")
    ax_b.legend(fontsize=7.5)

    names = ["derived,\nloose", "derived,\nmedium-dense"]
    values = [derived_n["loose"] / 1e3, derived_n["medium_dense"] / 1e3]
    bars = ax_c.bar(
        names,
        values,
        color=[model.SOIL_COLORS["loose"], model.SOIL_COLORS["medium_dense"]],
        width=0.5,
    )
    for b, v in zip(bars, values, strict=True):
        ax_c.text(b.get_x() + b.get_width() / 2, v + 0.05, f"{v:.2f} kN", ha="center", fontsize=9)
    ax_c.axhline(
        magnum_n / 1e3,
        color=plotting.COLORS["magnum"],
        lw=1.4,
        label=f"Magnum nominal {magnum_n / 1e3:.1f} kN",
    )
    ax_c.axhline(
        khand_n / 1e3,
        color=plotting.COLORS["khand"],
        ls="--",
        lw=1.4,
        label=f"Khand worst case {khand_n / 1e3:.1f} kN",
    )
    ax_c.set_ylim(0, 2.8)
    plotting.label(ax_c, "", "Working capacity per auger [kN]", "(c) Derived nominal vs references")
    ax_c.legend(fontsize=7.5, loc="upper left")

    load_n = np.linspace(0, 8000, 801)
    counts = model.auger_counts(load_n, cfg.auger_safety_factor, derived_n=derived_n["loose"])
    styles = {
        "khand": (plotting.COLORS["khand"], "--", f"Khand {khand_n / 1e3:.1f} kN"),
        "magnum": (plotting.COLORS["magnum"], "-", f"Magnum {magnum_n / 1e3:.1f} kN"),
        "derived": (model.SOIL_COLORS["loose"], "-", f"derived {derived_n['loose'] / 1e3:.2f} kN"),
    }
    for key, (color, ls, lab) in styles.items():
        ax_d.step(load_n / 1e3, counts[key], where="post", color=color, ls=ls, label=lab)
    ax_d.axhline(
        anchor.ANCHOR_AUGERS,
        color=plotting.COLORS["limit"],
        lw=1,
        label=f"{anchor.ANCHOR_AUGERS} installed",
    )
    plotting.mark_reference(
        ax_d, cfg.design_load_p90_n / 1e3, float(result.augers_p90["derived"]), "P90"
    )
    ax_d.set_ylim(0, 25)
    plotting.label(
        ax_d,
        "Anchor load $T$ [kN]",
        "Augers required [-]",
        f"(d) Auger count, SF {cfg.auger_safety_factor:.2f}",
    )
    ax_d.legend(fontsize=7.5, loc="upper left")
    return fig
