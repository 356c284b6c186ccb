"""Figures of the soil-draft chapter (notebooks/03_soil_draft.py): fig:f4 and fig:f5."""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure
from matplotlib.patches import Patch

from ctlib import plotting, soil
from ctlib.params import ReferenceParams
from ctlib.physics import AUGER_SAFETY_FACTOR

__all__ = ["draft_violins", "speed_curves"]

_PLANTER, _CHISEL, _RIPPER = "codesign_planter_4row", "narrow_chisel_4tool", "narrow_ripper_1shank"


def draft_violins(samples: soil.DraftSamples, p: ReferenceParams) -> Figure:
    """Draft distributions of the co-designed tools against the nine-auger Anchor (fig:f4).

    Parameters
    ----------
    samples : DraftSamples
        The ``"violin"`` run of :func:`ctlib.soil.sampler.sample_drafts`. [N]
    p : ReferenceParams
        Reference parameters (the reference draft ``draft_n`` is drawn as a line). [N]

    Returns
    -------
    Figure
        One violin per tool (sorted by P50) with its P10–P90 bar and P50 dot; the Khand and
        Magnum envelopes, nominal and divided by the working factor. Draft in kN.
    """
    pct = samples.percentiles("codesigned")
    zones = soil.anchor_feasibility(pct)
    feasible = set(zones.index[zones["zone"] == soil.ZONES[0]])
    label = soil.codesigned()["label"]
    order = soil.violin_order(pct)
    pos = np.arange(len(order))
    khand_n, magnum_n = soil.CAPACITIES_N["khand"], soil.CAPACITIES_N["magnum"]
    sf = AUGER_SAFETY_FACTOR
    env_kn = {
        "khand": soil.envelope_n(khand_n) / 1e3,
        "magnum": soil.envelope_n(magnum_n) / 1e3,
        "khand_sf": soil.envelope_n(khand_n, safety_factor=sf) / 1e3,
        "magnum_sf": soil.envelope_n(magnum_n, safety_factor=sf) / 1e3,
    }
    fig, ax = plotting.figure("wide", figsize=(9.0, 5.2))
    ax.axvspan(
        env_kn["khand"],
        env_kn["magnum"],
        color=plotting.COLORS["pv"],
        alpha=0.15,
        lw=0,
        label="loose-sand-restricted zone",
    )
    parts = ax.violinplot(
        [samples.draft(i) / 1e3 for i in order],
        positions=pos,
        orientation="horizontal",
        widths=0.8,
        showextrema=False,
    )
    for body, imp in zip(parts["bodies"], order, strict=True):
        c = plotting.COLORS["codesigned"] if imp in feasible else plotting.COLORS["magnum"]
        body.set_facecolor(c)
        body.set_edgecolor(c)
        body.set_alpha(0.45)
    ax.hlines(
        pos, pct.loc[order, "p10_n"] / 1e3, pct.loc[order, "p90_n"] / 1e3, color="black", lw=1.2
    )
    ax.plot(
        pct.loc[order, "p50_n"] / 1e3, pos, "o", color="black", ms=4, label="P50 (bar: P10–P90)"
    )
    for y, imp in zip(pos, order, strict=True):
        plotting.annotate_value(
            ax,
            samples.draft(imp).max() / 1e3,
            y,
            f"{pct.loc[imp, 'p50_n'] / 1e3:.2f} kN",
            xytext=(6, -3),
            bbox={"fc": "white", "ec": "none", "alpha": 0.7, "pad": 0.5},
        )
    ax.axvline(
        env_kn["khand"],
        color=plotting.COLORS["khand"],
        ls="--",
        label=f"9 × {khand_n:.0f} N (Khand, loose sand)",
    )
    ax.axvline(
        env_kn["magnum"],
        color=plotting.COLORS["magnum"],
        ls="-",
        label=f"9 × {magnum_n:,.0f} N (Magnum, medium-dense)",
    )
    ax.axvline(env_kn["khand_sf"], color=plotting.COLORS["khand"], ls=":")
    ax.axvline(
        env_kn["magnum_sf"],
        color=plotting.COLORS["magnum"],
        ls=":",
        label=f"allowable with SF {sf:.2f}",
    )
    ax.axvline(
        p.draft_n / 1e3,
        color=plotting.COLORS["reference"],
        ls="-.",
        lw=1.0,
        label=f"reference draft {p.draft_n / 1e3:.1f} kN",
    )
    ax.set_yticks(pos, [label[i] for i in order])
    ax.set_xlim(0, 19.5)
    ax.grid(axis="y", visible=False)
    plotting.label(ax, "Draft [kN]", "")
    zone_keys = [
        Patch(color=plotting.COLORS["codesigned"], alpha=0.45, label="loose-sand feasible (P50)"),
        Patch(color=plotting.COLORS["magnum"], alpha=0.45, label="medium-dense only (P50)"),
    ]
    handles, _labels = ax.get_legend_handles_labels()
    ax.legend(handles=zone_keys + handles, loc="lower right")
    return fig


def speed_curves(
    p: ReferenceParams,
    paper_ripper_kn: tuple[float, float],
    *,
    texture: str = "medium",
    texture_mode: str = "category",
) -> Figure:
    """Draft against field speed for the three coefficient regimes of D497.7 (fig:f5).

    Parameters
    ----------
    p : ReferenceParams
        Reference parameters (the reference point ``speed_ref_kmh``, ``draft_n`` is starred).
    paper_ripper_kn : tuple of float
        The paper's ripper draft at the two comparison speeds (open circles). [kN]
    texture, texture_mode : str
        Soil texture and texture-factor mode of the curves.

    Returns
    -------
    Figure
        Planter (flat), narrow chisel (linear) and narrow ripper (quadratic) over 0.5–12 km/h,
        the robot's and the tractor's speed windows shaded. Draft in kN.
    """
    speed_kmh = np.linspace(0.5, 12, 60)
    points = soil.SPEED_POINTS_KMH
    kw = {"texture": texture, "texture_mode": texture_mode}
    ripper_kn = soil.draft_n(_RIPPER, np.array(points), **kw) / 1e3
    cod_window = soil.SAMPLERS["library"]["codesigned"].speed_kmh
    conv_window = soil.SAMPLERS["library"]["conventional"].speed_kmh
    fig, ax = plotting.figure()
    for window, color, who in (
        (cod_window, plotting.COLORS["cabletract"], "cable robot"),
        (conv_window, plotting.COLORS["limit"], "tractor"),
    ):
        ax.axvspan(
            *window, color=color, alpha=0.15, lw=0, label=f"{who} {window[0]:g}–{window[1]:g} km/h"
        )
    styles = {
        _PLANTER: (plotting.COLORS["pv"], "planter 4-row (flat)"),
        _CHISEL: (plotting.COLORS["main_unit"], "narrow chisel 4-tool (linear)"),
        _RIPPER: (plotting.COLORS["electric"], "narrow ripper 1-shank (quadratic)"),
    }
    for imp, (color, name) in styles.items():
        ax.plot(speed_kmh, soil.draft_n(imp, speed_kmh, **kw) / 1e3, color=color, label=name)
    ax.plot(points, list(ripper_kn), "o", color=plotting.COLORS["electric"])
    ax.plot(
        points,
        list(paper_ripper_kn),
        "o",
        mfc="none",
        color=plotting.COLORS["reference"],
        label="paper's ripper values",
    )
    plotting.annotate_value(ax, points[1], ripper_kn[1], f"{ripper_kn[1]:.2f} kN", xytext=(6, -10))
    plotting.annotate_value(ax, points[0], ripper_kn[0], f"{ripper_kn[0]:.2f} kN", xytext=(-10, 8))
    plotting.mark_reference(ax, p.speed_ref_kmh, p.draft_n / 1e3, "reference")
    ax.set_xlim(0, 12.2)
    ax.set_ylim(0, None)
    plotting.label(ax, "Field speed $v$ [km/h]", "Draft [kN]")
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=2)
    return fig
