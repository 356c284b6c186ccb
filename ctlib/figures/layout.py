"""Figures of the field-geometry chapter (``notebooks/06_layout``).

Shape efficiency by class and span, three strip plans, and the time budget of the five-field farm.

Each function takes the scalar parameter set the chapter uses and returns the
:class:`~matplotlib.figure.Figure`; the numbers come from :mod:`ctlib.layout`.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from matplotlib.figure import Figure

from ctlib import layout, plotting
from ctlib.params import ReferenceParams, reference

__all__ = ["eta_classes", "strip_plans", "time_budget"]


def _p(params: ReferenceParams | None) -> ReferenceParams:
    return reference() if params is None else params


def eta_classes(params: ReferenceParams | None = None) -> Figure:
    """Best-orientation shape efficiency of the corpus by class and against the span.

    By class at the span of ``params`` (box plot with the fields as dots, the screening default
    dashed) and the corpus median against the span (reference span starred).
    """
    span_m = float(_p(params).span_m)
    c = layout.corpus_analysis(span_m)
    classes = c.fields["shape_class"]
    default_eta = layout.SCREENING_DEFAULT_ETA
    fig, (ax, ax2) = plotting.figure("wide", 1, 2, width_ratios=[2.2, 1])
    order = list(layout.SHAPE_CLASSES)
    data = [c.best_eta[(classes == k).to_numpy()] for k in order]
    ax.boxplot(
        data,
        positions=range(len(order)),
        widths=0.55,
        showfliers=False,
        medianprops={"color": plotting.COLORS["reference"]},
    )
    for k, (cls, values) in enumerate(zip(order, data, strict=True)):
        offsets = np.linspace(-0.18, 0.18, len(values))  # deterministic spread instead of jitter
        ax.plot(
            k + offsets, np.sort(values), "o", ms=4.5, color=layout.CLASS_COLORS[cls], alpha=0.85
        )
    ax.axhline(default_eta, color=plotting.COLORS["limit"], ls="--", lw=1)
    ax.annotate(
        f"screening default {default_eta:.2f}",
        (len(order) - 0.5, default_eta),
        xytext=(0, 4),
        textcoords="offset points",
        ha="right",
        fontsize=8.5,
        color=plotting.COLORS["limit"],
    )
    ax.set_xticks(range(len(order)), [k.replace("_", " ") for k in order], rotation=15)
    ax.set_ylim(0.4, 1.03)
    plotting.label(
        ax, "Field class", "Best-orientation η [-]", f"L = {span_m:.0f} m, best of 12 orientations"
    )
    spans = c.grid.spans_m
    ax2.plot(
        spans,
        [c.median_by_span[float(L)] for L in spans],
        "o-",
        color=plotting.COLORS["cabletract"],
    )
    ref = c.median_by_span[span_m]
    plotting.mark_reference(ax2, span_m, ref, f"{ref:.3f}")
    ax2.set_ylim(0.6, 0.9)
    plotting.label(ax2, "Cable span L [m]", "Corpus median η [-]", "Median against span")
    return fig


def strip_plans(
    params: ReferenceParams | None = None, field_ids: Sequence[str] = layout.EXAMPLE_FIELDS
) -> Figure:
    """Strip plans of ``field_ids`` at their best orientation.

    The field and its pieces (one shade per Anchor placement) and the cable lay along the middle of
    each piece.
    """
    p = _p(params)
    span_m = float(p.span_m)
    c = layout.corpus_analysis(span_m)
    fields = c.fields
    fig, axes = plotting.figure("row", 1, len(field_ids))
    for ax, fid in zip(np.atleast_1d(axes), field_ids, strict=True):
        k = fields.index.get_loc(fid)
        geom = fields.loc[fid, "geometry"]
        pl = layout.plan(geom, c.best_angle_deg[k], span_m, p.strip_width_m)
        for j, piece in enumerate(pl.pieces):
            for poly in getattr(piece, "geoms", [piece]):
                x, y = poly.exterior.xy
                ax.fill(x, y, color=layout.PLAN_COLORS["piece"], alpha=0.12 + 0.18 * (j % 2), lw=0)
        for poly in getattr(geom, "geoms", [geom]):
            for ring in [poly.exterior, *poly.interiors]:
                ax.plot(*ring.xy, color=layout.PLAN_COLORS["outline"], lw=1.4)
        for line in pl.cable_lay.geoms:
            ax.plot(*line.xy, color=layout.PLAN_COLORS["cable_lay"], lw=1.3)
        ax.set_aspect("equal")
        plotting.label(
            ax,
            "x [m]",
            "y [m]",
            f"{fid}: θ = {pl.angle_deg:.0f}°, {pl.n_pieces} pieces, η = {pl.eta:.3f}",
        )
    return fig


def time_budget(params: ReferenceParams | None = None) -> Figure:
    """Season time budget of the five-field farm (:func:`ctlib.layout.reference_farm`).

    Operation, setup and inter-field travel, in the paper's accounting and per round.
    """
    farm_fields, budget = layout.reference_farm(params)
    segments = {
        "operation": ("operating_h", plotting.COLORS["draft"]),
        "setup": ("setup_h", plotting.COLORS["reposition"]),
        "inter-field travel": ("travel_h", plotting.COLORS["limit"]),
    }
    rows = {"paper accounting": budget.loc["paper"], "per round": budget.loc["per_round"]}
    fig, ax = plotting.figure("wide")
    for yk, row in enumerate(rows.values()):
        left, small = 0.0, []
        for seg, (col, color) in segments.items():
            value = row[col]
            ax.barh(
                yk, value, left=left, color=color, edgecolor="white", label=seg if yk == 0 else None
            )
            if value > 8:  # label wide segments inside, gather the thin ones after the bar
                ax.text(
                    left + value / 2,
                    yk,
                    f"{value:.1f} h",
                    ha="center",
                    va="center",
                    color="white",
                    fontsize=9,
                )
            else:
                small.append(f"{seg} {value:.2f} h")
            left += value
        ax.annotate(
            ", ".join(small),
            (left, yk),
            xytext=(5, 0),
            textcoords="offset points",
            va="center",
            fontsize=8.5,
        )
    ax.set_yticks(range(len(rows)), list(rows))
    ax.set_xlim(0, 1.35 * max(r["total_h"] for r in rows.values()))
    ax.invert_yaxis()
    ax.grid(axis="y", visible=False)
    plotting.label(
        ax,
        "Time to cover the farm once [h]",
        "",
        f"{farm_fields['area_ha'].sum():.2f} ha in {len(farm_fields)} fields",
    )
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.2), ncol=3)
    return fig
