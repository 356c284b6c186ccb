"""Figures of the soil-tool DEM chapter (S3, chapter 16): fig:f26 and fig:f27.

Both take the stored 3-D sweep (:class:`ctlib.verification.s3_soil_tool.artefact.Artefact`)
as the main result and the chapter's 2-D slice
(:class:`ctlib.verification.s3_soil_tool.lab2d.Result`) as the secondary comparison (grey,
hollow markers), and return the Figure in the house style of :mod:`ctlib.plotting`.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
from matplotlib.axes import Axes
from matplotlib.figure import Figure

from ctlib import plotting
from ctlib.verification.s3_soil_tool import dem2d, wedge
from ctlib.verification.s3_soil_tool.artefact import Artefact
from ctlib.verification.s3_soil_tool.lab2d import Result

__all__ = ["draft_lab_and_field", "tilth"]

#: Marker of each particle friction in fig:f26(a).
MU_MARKERS = {0.3: "v", 0.5: "o", 0.7: "^"}
#: Colour of the 2-D slice's points (the secondary comparison).
SLICE_COLOR = "0.45"


def _width_colors(widths_m: tuple[float, ...]) -> dict[float, str]:
    cols = (plotting.COLORS["main_unit"], plotting.COLORS["pv"], plotting.COLORS["electric"])
    return {w: cols[k % len(cols)] for k, w in enumerate(sorted(widths_m))}


def _lab_panel(ax: Axes, art: Artefact, cohesion_pa: float) -> None:
    cfg = art.config
    colors = _width_colors(cfg.widths_m)
    depth_m = np.linspace(0.005, max(cfg.depths_m) + 0.005, 40)
    for w, col in colors.items():
        ax.plot(100 * depth_m, wedge.draft_n(depth_m, w), color=col, lw=1.2)
        ax.plot(
            100 * depth_m, wedge.draft_n(depth_m, w, cohesion_pa=cohesion_pa), color=col, ls="--"
        )
    for _, row in art.runs.iterrows():
        ax.errorbar(
            100 * row["depth_m"],
            row["dem_draft_n"],
            yerr=row["dem_draft_std_n"],
            marker=MU_MARKERS.get(round(row["friction"], 1), "s"),
            color=colors[min(colors, key=lambda w: abs(w - row["width_m"]))],
            ms=7,
            capsize=2,
            ls="none",
        )
    for w, col in colors.items():
        ax.plot([], [], color=col, marker="s", ls="none", label=f"w = {100 * w:.1f} cm")
    for mu, mk in MU_MARKERS.items():
        ax.plot([], [], color="0.3", marker=mk, ls="none", label=f"3-D DEM, μp = {mu:.1f}")
    ax.plot([], [], color="0.3", lw=1.2, label="wedge, c = 0")
    ax.plot([], [], color="0.3", lw=1.2, ls="--", label="wedge, field c")
    ax.set_yscale("log")
    plotting.label(ax, "Working depth [cm]", "Draft [N]", "(a) lab scale, 3-D DEM")
    ax.legend(fontsize=7, ncols=2)


def draft_lab_and_field(art: Artefact, slice2d: Result) -> Figure:
    """fig:f26: (a) lab-scale 3-D DEM drafts over the two wedges, (b) the field tine to depth.

    Parameters
    ----------
    art : Artefact
        The stored 3-D sweep (every pass; colour = blade width, marker = particle friction,
        bar = standard deviation of the force signal over the steady half).
    slice2d : Result
        The chapter's 2-D study: the field-tine wedge curves, the D497 reference and the
        slice's plane-strain points scaled to the field tine's width.

    Returns
    -------
    matplotlib.figure.Figure
        Two panels; drafts in N (a, log) and kN (b, log) against working depth in cm.
    """
    cfg2 = slice2d.config
    fig, (ax_a, ax_b) = plotting.figure("row", ncols=2)
    _lab_panel(ax_a, art, cfg2.field_cohesion_pa)

    curves = slice2d.field_curves()
    depth_cm = 100 * curves["depth_m"]
    tractor = plotting.COLORS["tractor"]
    ax_b.plot(depth_cm, curves["lower_draft_n"] / 1e3, color=tractor, label="wedge, c = 0")
    ax_b.plot(
        depth_cm,
        curves["cohesive_draft_n"] / 1e3,
        color=tractor,
        ls="--",
        label=f"wedge, c = {cfg2.field_cohesion_pa / 1e3:.2f} kPa",
    )
    widest = art.base()
    widest = widest[np.isclose(widest["width_m"], max(art.config.widths_m))]
    ax_b.plot(
        100 * widest["depth_m"],
        widest["dem_draft_n"] / 1e3,
        "o",
        color=plotting.COLORS["main_unit"],
        label=f"3-D DEM, w = {100 * max(art.config.widths_m):.1f} cm (lab)",
    )
    w_f = cfg2.field_tine_width_m
    ax_b.plot(
        [100 * d for d in slice2d.runs],
        [r.draft_n(w_f) / 1e3 for r in slice2d.runs.values()],
        "s",
        mfc="none",
        color=SLICE_COLOR,
        label=f"2-D slice, plane strain × {100 * w_f:.0f} cm",
    )
    ax_b.axhline(
        slice2d.d497_draft_n / 1e3,
        color=plotting.COLORS["limit"],
        ls=":",
        label="D497 co-designed P50",
    )
    s = slice2d.summary()
    plotting.mark_reference(ax_b, s["depth_40_cm"], s["wedge_40_kn"], f"{s['wedge_40_kn']:.2f} kN")
    ax_b.set_yscale("log")
    ax_b.set_ylim(1e-4, 10)
    plotting.label(ax_b, "Working depth [cm]", "Draft [kN]", "(b) field tine")
    ax_b.legend(fontsize=7, loc="lower right")
    return fig


def _tool_points(frame: pd.DataFrame) -> tuple[pd.Series, pd.Series, pd.Series, pd.Series]:
    section_cm2 = 1e4 * frame["width_m"] * frame["depth_m"]
    dem_area = frame["dem_disturbed_area_m2"]
    wedge_area = frame["wedge_disturbed_area_m2"]
    return section_cm2, dem_area, wedge_area, frame["dem_draft_n"]


def tilth(art: Artefact, slice2d: Result) -> Figure:
    """fig:f27: (c) disturbed section against the tool's section, (d) draft per section.

    Parameters
    ----------
    art : Artefact
        The stored 3-D sweep; its base-friction tools are plotted, the shallow-narrow
        (smallest width and depth) and deep-wide (largest) ones ringed.
    slice2d : Result
        The chapter's 2-D study (grey hollow squares, the same tools).

    Returns
    -------
    matplotlib.figure.Figure
        Two panels against the tool section w d in cm²: disturbed section [cm²] and draft per
        disturbed section [kPa, log].
    """
    cfg = art.config
    base = art.base()
    fig, (ax_c, ax_d) = plotting.figure("row", ncols=2)
    section, dem_area, wedge_area, dem_draft = _tool_points(base)
    blue, orange = plotting.COLORS["main_unit"], plotting.COLORS["tractor"]
    ax_c.plot(section, 1e4 * dem_area, "o", color=blue, label="3-D DEM")
    ax_c.plot(section, 1e4 * wedge_area, "s", color=orange, label="wedge")
    ax_d.plot(section, dem_draft / dem_area / 1e3, "o", color=blue, label="3-D DEM")
    ax_d.plot(section, base["wedge_draft_n"] / wedge_area / 1e3, "s", color=orange, label="wedge")
    s_sec, s_area, _, s_draft = _tool_points(slice2d.base())
    ax_c.plot(s_sec, 1e4 * s_area, "s", mfc="none", color=SLICE_COLOR, label="2-D slice")
    ax_d.plot(s_sec, s_draft / s_area / 1e3, "s", mfc="none", color=SLICE_COLOR, label="2-D slice")
    for name, (w, d) in {
        "shallow-narrow": (min(cfg.widths_m), min(cfg.depths_m)),
        "deep-wide": (max(cfg.widths_m), max(cfg.depths_m)),
    }.items():
        tool = dem2d.tool_row(base, w, d, cfg.friction)
        x = 1e4 * w * d
        for ax, y in (
            (ax_c, 1e4 * tool["dem_disturbed_area_m2"]),
            (ax_d, tool["dem_draft_n"] / tool["dem_disturbed_area_m2"] / 1e3),
        ):
            ax.plot([x], [y], "o", mfc="none", mec=plotting.COLORS["reference"], ms=14)
            plotting.annotate_value(ax, x, y, name)
    ordered = section.sort_values()
    ax_c.plot(ordered, ordered, color=plotting.COLORS["limit"], ls=":", label="tool section w d")
    plotting.label(ax_c, "Tool section w d [cm²]", "Disturbed section [cm²]", "(c) disturbed soil")
    ax_c.legend(fontsize=8)
    plotting.label(
        ax_d, "Tool section w d [cm²]", "Draft per disturbed section [kPa]", "(d) cost of loosening"
    )
    ax_d.set_yscale("log")
    ax_d.legend(fontsize=8)
    return fig
