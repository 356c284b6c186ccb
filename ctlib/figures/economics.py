"""Figures of the economics chapter (``notebooks/05_economics``).

Cash position, NPV against farm size in both purchase frames, the tornado and the life-cycle CO₂
bars.

Each function takes the scalar parameter set the chapter uses and returns the
:class:`~matplotlib.figure.Figure`; the numbers come from :mod:`ctlib.economics` and
:mod:`ctlib.lca`.
"""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from ctlib import economics, lca, plotting
from ctlib.params import ReferenceParams, reference

__all__ = ["additive_npv", "cumulative_position", "life_cycle_co2", "npv_farm_size", "tornado"]


def _p(params: ReferenceParams | None) -> ReferenceParams:
    return reference() if params is None else params


def cumulative_position(params: ReferenceParams | None = None) -> Figure:
    """Cumulative discounted cash position of the replacement purchase, year by year.

    With and without the Dyneema cable line; the discounted payback starred, the NPV labelled.
    """
    p = _p(params)
    s = economics.summary(p)
    years = np.arange(int(p.horizon_yr) + 1)
    fig, ax = plotting.figure()
    ax.plot(
        years,
        economics.cumulative_discounted_position_eur(p),
        marker="o",
        ms=4,
        color=plotting.COLORS["cabletract"],
        label="reference (no cable line)",
    )
    ax.plot(
        years,
        economics.cumulative_discounted_position_eur(
            p.replace(cable_replacement_eur_per_yr=s["dyneema_eur"])
        ),
        marker="o",
        ms=3,
        ls="--",
        color=plotting.COLORS["dyneema"],
        alpha=0.6,
        label=f"with the Dyneema line (-{s['dyneema_eur']:g} EUR/yr)",
    )
    ax.axhline(0, color=plotting.COLORS["limit"], ls=":", lw=1)
    plotting.mark_reference(ax, s["payback_yr"], 0.0, f"payback {s['payback_yr']:.2f} yr")
    plotting.annotate_value(
        ax, years[-1], s["npv_rep_eur"], f"NPV {s['npv_rep_eur']:+,.0f} EUR", xytext=(-95, -4)
    )
    plotting.label(ax, "Year", "Cumulative discounted position [EUR]")
    ax.legend(loc="lower right")
    return fig


def npv_farm_size(params: ReferenceParams | None = None) -> Figure:
    """Replacement-frame NPV against annual farm area (log axis).

    At the three rates of :data:`ctlib.economics.RATES`: lines, the table's points, payback labels
    at the reference rate and the reference farm starred.
    """
    p = _p(params)
    farm = economics.farm_size_table(p)
    areas = np.geomspace(1, 100, 200)
    fig, ax = plotting.figure()
    for r in economics.RATES:
        line = economics.npv_replacement_eur(p.replace(farm_area_ha_per_yr=areas, discount_rate=r))
        color = economics.RATE_COLORS[r]
        ax.plot(areas, line, color=color, lw=1.2)
        col = f"npv_{100 * r:g}pct_eur"
        ax.plot(farm.index, farm[col], "o", color=color, label=f"r = {100 * r:g} %")
    for area, row in farm.iterrows():
        plotting.annotate_value(
            ax, area, row["npv_8pct_eur"], f"{row['payback_yr']:.2f} yr", xytext=(-10, 8)
        )
    ax.axhline(0, color=plotting.COLORS["limit"], ls=":", lw=1)
    npv_rep = float(economics.npv_replacement_eur(p))
    plotting.mark_reference(ax, float(p.farm_area_ha_per_yr), npv_rep, "")
    ax.set_xscale("log")
    plotting.label(ax, "Annual farm area [ha/yr]", "NPV vs diesel, replacement frame [EUR]")
    ax.legend(loc="upper left")
    return fig


def additive_npv(params: ReferenceParams | None = None) -> Figure:
    """Additive-frame NPV against annual farm area, with and without the maintenance saving.

    The diesel-maintenance saving is decision D-23; break-even areas as diamonds, one unit's
    seasonal capacity dashed, the reference farm starred.
    """
    p = _p(params)
    s = economics.summary(p)
    areas = np.geomspace(1, 1000, 200)
    q = p.replace(farm_area_ha_per_yr=areas)
    fig, ax = plotting.figure()
    cases = (
        (True, "-", "keeps tractor maintenance (paper, D-23)", "breakeven_add_ha"),
        (False, "--", "no maintenance saving (consistent)", "breakeven_add_consistent_ha"),
    )
    for keeps, ls, text, key in cases:
        npv_keur = economics.npv_additive_eur(q, keeps_diesel_maintenance=keeps) / 1e3
        ax.plot(areas, npv_keur, color=plotting.COLORS["cabletract"], ls=ls, label=text)
        a_star = s[key]
        ax.plot([a_star], [0.0], "D", color=plotting.COLORS["reference"], ms=6)
        plotting.annotate_value(
            ax, a_star, 0.0, f"{a_star:.0f} ha/yr", xytext=(-62, 6) if keeps else (6, -14)
        )
    ax.axhline(0, color=plotting.COLORS["limit"], ls=":", lw=1)
    ax.axvline(s["unit_capacity_ha"], color=plotting.COLORS["limit"], ls="--", lw=1)
    plotting.annotate_value(
        ax, s["unit_capacity_ha"], 60, "single-unit capacity", rotation=90, xytext=(-12, 0)
    )
    plotting.mark_reference(ax, s["farm_area_ha_per_yr"], s["npv_add_eur"] / 1e3, "")
    ax.set_xscale("log")
    plotting.label(ax, "Annual farm area [ha/yr]", "NPV vs diesel, additive frame [kEUR]")
    ax.legend(loc="upper left")
    return fig


def tornado(params: ReferenceParams | None = None) -> Figure:
    """One-at-a-time sensitivity of the replacement-frame NPV.

    From :func:`ctlib.economics.tornado`: one bar per driver from the NPV at one bound to the other,
    bound values at the bar ends, green where the NPV rises and orange where it falls, sorted by
    swing.
    """
    tor = economics.tornado(params)
    base = tor.attrs["baseline_npv_eur"]
    fig, ax = plotting.figure("wide", figsize=(9.0, 5.4))
    for i, (_, row) in enumerate(tor.iterrows()):
        for bound, npv_value in (
            (row["lower"], row["npv_lower_eur"]),
            (row["upper"], row["npv_upper_eur"]),
        ):
            good = npv_value >= base
            color = plotting.COLORS["cabletract"] if good else plotting.COLORS["tractor"]
            ax.barh(i, (npv_value - base) / 1e3, left=base / 1e3, color=color, height=0.62)
            ax.annotate(
                economics.driver_bound_text(bound, row["unit"]),
                (npv_value / 1e3, i),
                xytext=(4 if good else -4, 0),
                textcoords="offset points",
                ha="left" if good else "right",
                va="center",
                fontsize=8,
            )
    ax.set_yticks(range(len(tor)), tor["label"])
    ax.invert_yaxis()
    ax.axvline(base / 1e3, color=plotting.COLORS["reference"], ls="--", lw=1)
    ax.axvline(0, color=plotting.COLORS["limit"], ls=":", lw=1.2)
    ax.set_xlim((tor["npv_min_eur"].min() - 3500) / 1e3, (tor["npv_max_eur"].max() + 3500) / 1e3)
    ax.grid(axis="y", visible=False)
    plotting.label(ax, "NPV vs diesel, replacement frame [kEUR]", "")
    return fig


def life_cycle_co2(params: ReferenceParams | None = None) -> Figure:
    """Life-cycle CO₂ per hectare-year of the three vehicles.

    From :func:`ctlib.lca.life_cycle_co2`, stacked into manufacture (embodied) and operation (fuel
    or grid), totals on top.
    """
    co2 = lca.life_cycle_co2(_p(params))
    labels = [lca.VEHICLE_LABELS[v].replace(" (", "\n(") for v in lca.VEHICLES]
    emb = [float(co2[v].embodied_kg_per_ha_yr) for v in lca.VEHICLES]
    ope = [float(co2[v].operational_kg_per_ha_yr) for v in lca.VEHICLES]
    fig, ax = plotting.figure()
    x = np.arange(len(labels))
    ax.bar(x, emb, color=plotting.COLORS["embodied"], label="embodied (manufacture)")
    ax.bar(x, ope, bottom=emb, color=plotting.COLORS["operational"], label="fuel / grid")
    for xi, total in zip(x, np.add(emb, ope), strict=True):
        ax.annotate(
            f"{total:.1f}", (xi, total), xytext=(0, 3), textcoords="offset points",
            ha="center", fontsize=9,
        )  # fmt: skip
    ax.set_xticks(x, labels)
    ax.set_ylim(0, 1.15 * max(np.add(emb, ope)))
    ax.grid(axis="x", visible=False)
    plotting.label(ax, "", "Life-cycle CO$_2$ [kg CO$_2$e/(ha yr)]")
    ax.legend(loc="upper left")
    return fig
