"""Figures of the uncertainty chapter (``notebooks/08_uncertainty.py``).

Each function takes the chapter's runs, :class:`ctlib.uncertainty.UncertaintyStudy`, so the
Monte Carlo and the Sobol passes are computed once.
"""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from ctlib import plotting, uncertainty
from ctlib.uncertainty import UncertaintyStudy

__all__ = ["ST_GUIDE", "mc_envelope", "sobol_indices", "sobol_problem_b"]

#: Sobol index beyond which the paper says no input goes (a dashed guide line). [-]
ST_GUIDE = 0.25


def mc_envelope(st: UncertaintyStudy) -> Figure:
    """fig:f15: Monte Carlo throughput against the implement draft, with the per-bin band.

    Grey dots are the samples, the band spans P10–P90 of each draft bin and the line is its
    median; the star is the deterministic base design.

    Parameters
    ----------
    st : UncertaintyStudy
        The chapter's runs.

    Returns
    -------
    matplotlib.figure.Figure
        One axis, draft [N] against throughput [decares/day].
    """
    mc, env, p = st.mc, st.envelope, st.params
    ref_tp = st.reference_decares_per_day
    fig, ax = plotting.figure()
    ax.scatter(
        mc.column("draft_n"),
        mc.target("throughput"),
        s=6,
        color=plotting.COLORS["limit"],
        alpha=0.4,
        lw=0,
        label="samples",
    )
    ax.fill_between(
        env["center"],
        env["p10"],
        env["p90"],
        color=plotting.COLORS["cabletract"],
        alpha=0.25,
        lw=0,
        label="P10–P90 per bin",
    )
    ax.plot(env["center"], env["p50"], color=plotting.COLORS["cabletract"], label="P50 per bin")
    plotting.mark_reference(ax, p.draft_n, ref_tp, "", color=plotting.COLORS["cabletract"], ms=16)
    plotting.annotate_value(
        ax,
        p.draft_n,
        ref_tp,
        f"reference\n({p.draft_n:.0f} N, {ref_tp:.2f} dec/day)",
        xytext=(10, -24),
        color=plotting.COLORS["reference"],
    )
    ax.set_ylim(0, np.percentile(mc.target("throughput"), 99))
    ax.set_xlim(uncertainty.DRAFT_BIN_EDGES_N[0], uncertainty.DRAFT_BIN_EDGES_N[-1])
    plotting.label(ax, "Implement draft $F_d$ [N]", "Off-grid throughput [decares/day]")
    ax.legend(loc="upper right")
    return fig


def sobol_indices(st: UncertaintyStudy, k: int = 12) -> Figure:
    """fig:f13: S1 and ST of the ``k`` most influential inputs on the four targets.

    Bars carry bootstrap confidence whiskers; the dashed line marks ST = 0.25.

    Parameters
    ----------
    st : UncertaintyStudy
        The chapter's runs.
    k : int
        Number of inputs shown (largest total-order index over the targets first).

    Returns
    -------
    matplotlib.figure.Figure
        A 2 × 2 grid, one panel per target, Sobol index [-] on x.
    """
    sobol, labels = st.sobol, st.labels
    top = sobol.top_parameters(k)
    y = np.arange(len(top))
    fig, axes = plotting.figure("grid", 2, 2, sharey=True)
    for ax, (key, target) in zip(axes.flat, uncertainty.TARGETS.items(), strict=True):
        idx = sobol.indices[key].loc[top]
        for offset, (column, color, name) in zip(
            (-0.2, 0.2),
            (("S1", "baseline", "$S_1$"), ("ST", "pv", "$S_T$")),
            strict=True,
        ):
            ax.barh(
                y + offset,
                idx[column],
                0.4,
                xerr=idx[f"{column}_conf"],
                color=plotting.COLORS[color],
                error_kw={"lw": 0.8},
                label=name,
            )
        ax.axvline(ST_GUIDE, color=plotting.COLORS["reference"], ls="--", lw=1)
        ax.axvline(0.0, color=plotting.COLORS["reference"], lw=0.6)
        ax.set_yticks(y, [labels[n] for n in top])
        plotting.label(ax, "Sobol index [-]", "", target.label.split(" [")[0])
    axes[0, 0].invert_yaxis()  # the axes share y: invert once, largest index on top
    axes[0, 0].legend(loc="lower right")
    return fig


def sobol_problem_b(st: UncertaintyStudy) -> Figure:
    """Total-order indices of problem B on throughput and energy, components highlighted.

    Parameters
    ----------
    st : UncertaintyStudy
        The chapter's runs.

    Returns
    -------
    matplotlib.figure.Figure
        Two panels, total-order index [-] on x; drivetrain components in orange.
    """
    comp, labels = st.problem_b.components, st.labels
    fig, axes = plotting.figure("wide", 1, 2)
    for ax, key in zip(axes, ("throughput", "energy"), strict=True):
        idx = st.sobol_b.ranked(key)
        colors = [
            plotting.COLORS["pv"] if n in comp else plotting.COLORS["baseline"] for n in idx.index
        ]
        yy = np.arange(len(idx))
        ax.barh(yy, idx["ST"], xerr=idx["ST_conf"], color=colors, error_kw={"lw": 0.8})
        ax.set_yticks(yy, [labels[n] for n in idx.index], fontsize=8)
        ax.invert_yaxis()
        plotting.label(ax, "Total-order index $S_T$ [-]", "", uncertainty.TARGETS[key].label)
    axes[0].axvline(ST_GUIDE, color=plotting.COLORS["reference"], ls="--", lw=1)
    return fig
