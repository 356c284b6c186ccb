"""Figures of the operating-envelope chapter (``notebooks/10_envelope.py``)."""

from __future__ import annotations

import matplotlib.colors as mcolors
import numpy as np
from matplotlib.figure import Figure

from ctlib import envelope, plotting
from ctlib.params import ReferenceParams

__all__ = ["maps"]


def _edges(centres: np.ndarray, log: bool = False) -> np.ndarray:
    """Cell edges half a mean step either side of evenly spaced centres (log-spaced if ``log``)."""
    x = np.log10(centres) if log else centres
    step = np.diff(x).mean()
    edges = np.concatenate([[x[0] - step / 2], x[:-1] + step / 2, [x[-1] + step / 2]])
    return 10**edges if log else edges


def maps(
    p: ReferenceParams | None = None,
    *,
    alpha: float = envelope.ALPHA,
    idle_kwh_per_yr: float = envelope.IDLE_KWH_PER_YR,
    wind_kwh_per_yr: float = 0.0,
) -> Figure:
    """fig:f21, the two envelope maps over annual GHI × annual worked area.

    Panel (a): the annual surplus [MWh/yr] (diverging colours around zero, the break-even
    contour, the six sites at 25 ha/yr and the single-unit capacity); panel (b): the
    replacement-frame discounted payback [yr] with the investor threshold contour and a box of
    the cell statistics.

    Parameters
    ----------
    p : ReferenceParams, optional
        The design (default: the reference).
    alpha : float
        Harvest coefficient of eq:harvest. [-]
    idle_kwh_per_yr, wind_kwh_per_yr : float
        Idle load and flat wind yield of the sweep (D-33). [kWh/yr]

    Returns
    -------
    matplotlib.figure.Figure
        The figure with its two axes.
    """
    env = envelope.sweep(
        p, alpha=alpha, idle_kwh_per_yr=idle_kwh_per_yr, wind_kwh_per_yr=wind_kwh_per_yr
    )
    s = env.summary()
    sites = envelope.site_points(p, alpha=alpha, idle_kwh_per_yr=idle_kwh_per_yr)
    capacity = envelope.single_unit_capacity_ha_per_yr(p)
    area_edges = _edges(env.area_ha_per_yr, log=True)
    g = env.ghi_kwh_m2
    ghi_edges = _edges(g)

    fig, (ax_a, ax_b) = plotting.figure("wide", 1, 2, sharey=True)
    surplus_mwh = env.surplus_kwh / 1000
    limit = np.abs(surplus_mwh).max()
    mesh = ax_a.pcolormesh(
        area_edges,
        ghi_edges,
        surplus_mwh,
        cmap="RdYlGn",
        norm=mcolors.TwoSlopeNorm(0.0, -limit, limit),
        shading="flat",
    )
    ax_a.contour(
        env.area_ha_per_yr, g, env.surplus_kwh, levels=[0.0], colors="black", linewidths=1.4
    )
    for sid, row in sites.iterrows():
        ax_a.scatter(
            row["area_ha_per_yr"],
            row["ghi_kwh_m2"],
            color=plotting.SITE_COLORS.get(sid, plotting.COLORS["reference"]),
            edgecolor="black",
            s=40,
            zorder=5,
            label=row["name"],
        )
    ax_a.axvline(capacity, color=plotting.COLORS["reference"], ls=":", lw=1)
    ax_a.annotate(
        f"one unit ≈ {capacity:.0f} ha/yr",
        (capacity, g[-1]),
        xytext=(-4, -12),
        textcoords="offset points",
        ha="right",
        fontsize=8,
    )
    fig.colorbar(mesh, ax=ax_a, label="Annual surplus [MWh/yr]")
    ax_a.set_xscale("log")
    plotting.label(
        ax_a, "Annual worked area [ha/yr]", "Annual GHI [kWh/m²/yr]", "(a) energy balance"
    )
    ax_a.legend(loc="lower left", fontsize=7, ncol=2)

    mesh_b = ax_b.pcolormesh(area_edges, ghi_edges, env.payback_yr, shading="flat")
    ax_b.contour(
        env.area_ha_per_yr,
        g,
        env.payback_yr,
        levels=[envelope.INVESTOR_THRESHOLD_YR],
        colors=plotting.COLORS["khand"],
        linestyles="--",
        linewidths=1.4,
    )
    ax_b.set_xscale("log")
    fig.colorbar(mesh_b, ax=ax_b, label="Discounted payback [yr]")
    ax_b.text(
        0.97,
        0.97,
        f"payback {s['payback_min_yr']:.2f}–{s['payback_max_yr']:.2f} yr"
        f"\nNPV > 0 in {s['npv_positive_replacement_pct']:.0f} % of cells"
        f"\nworst-cell NPV {s['worst_npv_replacement_eur']:+,.0f} EUR"
        f"\nadditive frame: NPV > 0 in {s['npv_positive_additive_pct']:.1f} %",
        transform=ax_b.transAxes,
        ha="right",
        va="top",
        fontsize=8,
        bbox={"boxstyle": "round", "facecolor": "white", "alpha": 0.85},
    )
    plotting.label(ax_b, "Annual worked area [ha/yr]", "", "(b) payback, replacement frame")
    ax_b.grid(False)
    ax_a.grid(False)
    return fig
