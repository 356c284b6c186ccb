"""Figures of the soil-tool DEM chapter (S3, chapter 16): fig:f26 and fig:f27.

Each function takes the chapter's :class:`ctlib.verification.s3_soil_tool.lab2d.Result` and
returns the Figure in the house style of :mod:`ctlib.plotting`.
"""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from ctlib import plotting
from ctlib.verification.s3_soil_tool import dem2d, wedge
from ctlib.verification.s3_soil_tool.lab2d import Result

__all__ = ["draft_lab_and_field", "tilth"]

#: Marker of each grain friction in fig:f26(a).
MU_MARKERS = {0.3: "v", 0.5: "o", 0.7: "^"}


def _width_colors() -> dict[float, str]:
    cols = (plotting.COLORS["main_unit"], plotting.COLORS["pv"], plotting.COLORS["electric"])
    return dict(zip(dem2d.LAB_WIDTHS_M, cols, strict=True))


def draft_lab_and_field(result: Result) -> Figure:
    """fig:f26: (a) lab-scale DEM drafts over the two wedges, (b) the field tine to depth.

    Parameters
    ----------
    result : Result
        The chapter's 2-D study.

    Returns
    -------
    matplotlib.figure.Figure
        Two panels; drafts in N (a, log) and kN (b, log) against working depth in cm.
    """
    cfg = result.config
    colors = _width_colors()
    fig, (ax_a, ax_b) = plotting.figure("row", ncols=2)
    depth_lab_m = np.linspace(0.005, 0.065, 40)
    for w, col in colors.items():
        ax_a.plot(100 * depth_lab_m, wedge.draft_n(depth_lab_m, w), color=col, lw=1.2)
        cohesive = wedge.draft_n(depth_lab_m, w, cohesion_pa=cfg.field_cohesion_pa)
        ax_a.plot(100 * depth_lab_m, cohesive, color=col, lw=1.2, ls="--")
    for _, row in result.sweep.iterrows():
        ax_a.errorbar(
            100 * row["depth_m"],
            row["dem_draft_n"],
            yerr=row["dem_draft_std_n"],
            marker=MU_MARKERS.get(round(row["friction"], 1), "s"),
            color=colors[row["width_m"]],
            ms=7,
            capsize=2,
            ls="none",
        )
    for w, col in colors.items():
        ax_a.plot([], [], color=col, marker="s", ls="none", label=f"w = {100 * w:.1f} cm")
    for mu, mk in MU_MARKERS.items():
        ax_a.plot([], [], color="0.3", marker=mk, ls="none", label=f"DEM, μp = {mu:.1f}")
    ax_a.plot([], [], color="0.3", lw=1.2, label="wedge, c = 0")
    ax_a.plot([], [], color="0.3", lw=1.2, ls="--", label="wedge, field c")
    ax_a.set_yscale("log")
    plotting.label(ax_a, "Working depth [cm]", "Draft [N]", "(a) lab scale")
    ax_a.legend(fontsize=7.5, ncols=2)

    curves = result.field_curves()
    depth_cm = 100 * curves["depth_m"]
    tractor = plotting.COLORS["tractor"]
    ax_b.plot(depth_cm, curves["lower_draft_n"] / 1e3, color=tractor, label="wedge, c = 0")
    ax_b.plot(
        depth_cm,
        curves["cohesive_draft_n"] / 1e3,
        color=tractor,
        ls="--",
        label=f"wedge, c = {cfg.field_cohesion_pa / 1e3:.2f} kPa",
    )
    w_f = cfg.field_tine_width_m
    ax_b.plot(
        [100 * d for d in result.runs],
        [r.draft_n(w_f) / 1e3 for r in result.runs.values()],
        "o",
        color=plotting.COLORS["main_unit"],
        label=f"DEM (plane strain, w = {100 * w_f:.0f} cm)",
    )
    ax_b.axhline(
        result.d497_draft_n / 1e3,
        color=plotting.COLORS["limit"],
        ls=":",
        label="D497 co-designed P50",
    )
    s = result.summary()
    plotting.mark_reference(ax_b, s["depth_40_cm"], s["wedge_40_kn"], f"{s['wedge_40_kn']:.2f} kN")
    ax_b.set_yscale("log")
    ax_b.set_ylim(1e-3, 10)
    plotting.label(ax_b, "Working depth [cm]", "Draft [kN]", "(b) field tine")
    ax_b.legend(fontsize=7.5, loc="lower right")
    return fig


def tilth(result: Result) -> Figure:
    """fig:f27: (c) disturbed section against the tool's section, (d) draft per section.

    Parameters
    ----------
    result : Result
        The chapter's 2-D study; the base-friction tools are plotted, the shallow-narrow
        and deep-wide ones ringed.

    Returns
    -------
    matplotlib.figure.Figure
        Two panels against the tool section w d in cm²: disturbed section [cm²] and draft per
        disturbed section [kPa, log].
    """
    base = result.base()
    fig, (ax_c, ax_d) = plotting.figure("row", ncols=2)
    section_cm2 = 1e4 * base["width_m"] * base["depth_m"]
    for model, col, mk in (
        ("dem", plotting.COLORS["main_unit"], "o"),
        ("wedge", plotting.COLORS["tractor"], "s"),
    ):
        area = base[f"{model}_disturbed_area_m2"]
        name = "DEM" if model == "dem" else "wedge"
        ax_c.plot(section_cm2, 1e4 * area, mk, color=col, label=name)
        ax_d.plot(section_cm2, base[f"{model}_draft_n"] / area / 1e3, mk, color=col, label=name)
    sel = {
        "shallow-narrow": dem2d.SHALLOW_NARROW,
        "deep-wide": dem2d.DEEP_WIDE,
    }
    for name, (w, d) in sel.items():
        tool = dem2d.tool_row(base, w, d, result.config.dem.friction)
        x = 1e4 * tool["width_m"] * tool["depth_m"]
        for ax, y in (
            (ax_c, 1e4 * tool["dem_disturbed_area_m2"]),
            (ax_d, tool["dem_draft_n"] / tool["dem_disturbed_area_m2"] / 1e3),
        ):
            ax.plot([x], [y], "o", mfc="none", mec=plotting.COLORS["reference"], ms=14)
            plotting.annotate_value(ax, x, y, name)
    ordered = section_cm2.sort_values()
    ax_c.plot(ordered, ordered, color=plotting.COLORS["limit"], ls=":", label="tool section w d")
    plotting.label(ax_c, "Tool section w d [cm²]", "Disturbed section [cm²]", "(c) disturbed soil")
    ax_c.legend()
    plotting.label(
        ax_d, "Tool section w d [cm²]", "Draft per disturbed section [kPa]", "(d) cost of loosening"
    )
    ax_d.set_yscale("log")
    ax_d.legend()
    return fig
