# ---
# jupyter:
#   jupytext:
#     formats: ipynb,py:percent
#     text_representation:
#       extension: .py
#       format_name: percent
#   kernelspec:
#     display_name: Python 3 (ctlib)
#     language: python
#     name: python3
# ---

# %% [markdown]
# (ch-layout)=
# # Field geometry and coverage planning
#
# A tractor can drive around a pond or into the corner of an L-shaped field; the cable cannot.
# The Main Unit and the Anchor hold one straight span across a band of the field, step together
# along it while the carriage works strip after strip, and have to be set up again wherever the
# band is interrupted. The shape of a field is therefore not a small correction of the area a
# CableTract can work in a day; every extra fragment of a band costs one more Anchor placement.
# Screening studies usually fold this into one constant, a "shape efficiency" of {glue:text}`default_eta:.2f`. This
# chapter replaces the constant by a planner that cuts each field into Anchor placements, runs
# it over a corpus of {glue:text}`n_fields` deliberately awkward fields, and asks two questions: what shape
# efficiency does the corpus really give, and is a multi-field day dominated by pulling the
# implement or by moving the modules?

# %% tags=["parameters"]
# papermill overrides these; the paper's values are checked only when nothing is overridden.
overrides = {}
check_reference = True

# %% tags=["hide-input"]
import json
import logging

import numpy as np
import pandas as pd

from ctlib import audit, fields_io, layout, params, plotting, screening
from ctlib.audit import layout as audit_layout
from ctlib.book import report
from ctlib.data import data_path

# the five corpus repairs are tabulated below rather than printed as log lines
logging.getLogger("ctlib.fields_io").addHandler(logging.NullHandler())
logging.getLogger("ctlib.fields_io").propagate = False

plotting.apply_style()
pd.set_option("display.max_colwidth", None)
p = params.reference(**overrides)
check_reference = check_reference and not p.overrides()
span_m = float(p.span_m)
fields = fields_io.corpus()
classes = fields["shape_class"]
spans_m = np.array([30.0, 50.0, 75.0, 100.0])
grid = layout.eta_grid(fields, layout.ANGLES_DEG, np.union1d(spans_m, [span_m]))
span_idx = int(np.flatnonzero(grid.spans_m == span_m)[0])
best_eta = grid.best("eta")[:, span_idx]
best_angle = grid.best("angle_deg")[:, span_idx]
best_pieces = grid.best("pieces")[:, span_idx]
eta_fixed = grid.eta[:, 0, span_idx]
stats = layout.class_statistics(best_eta, classes)
stats_fixed = layout.class_statistics(eta_fixed, classes)
median_eta = float(np.median(best_eta))
median_by_span = {
    float(L): float(np.median(grid.best("eta")[:, i])) for i, L in enumerate(grid.spans_m)
}
loss_pts = 100 * (stats["median"] - stats_fixed["median"])
default_eta = audit_layout.SCREENING_DEFAULT_ETA
tp = {
    eta: float(screening.evaluate(p.replace(shape_efficiency=eta)).decares_per_day_offgrid)
    for eta in (1.0, default_eta, median_eta)
}
farm = fields_io.farm()
farm_fields, budget = layout.farm_summary(farm, params=p)
paper_b, round_b = budget.loc["paper"], budget.loc["per_round"]
repairs = pd.DataFrame(fields.attrs["repairs"]).set_index("id")
report.glue_many(
    {
        "n_fields": len(fields),
        "nominal_ha": fields["nominal_area_ha"].sum(),
        "valid_ha": fields["area_ha"].sum(),
        "mean_ha": fields["nominal_area_ha"].mean(),
        "n_repaired": len(repairs),
        "n_holes_drawn": sum(
            len(f["geometry"]["coordinates"]) - 1
            for f in json.loads(data_path(fields_io.CORPUS_FILE).read_text())["features"]
        ),
        "n_holes_kept": int(sum(len(getattr(g, "interiors", [])) for g in fields["geometry"])),
        "span_m": span_m,
        "n_angles": len(layout.ANGLES_DEG),
        "median_eta": median_eta,
        "median_rect": stats.loc["rectangle", "median"],
        "median_L": stats.loc["L_shape", "median"],
        "median_real": stats.loc["real_shape", "median"],
        "median_convex": stats.loc["irregular_convex", "median"],
        "median_concave": stats.loc["irregular_concave", "median"],
        "L_penalty_pts": 100 * (1 - stats.loc["L_shape", "median"]),
        "convex_concave_pts": 100
        * (stats.loc["irregular_convex", "median"] - stats.loc["irregular_concave", "median"]),
        "loss_convex": loss_pts["irregular_convex"],
        "loss_concave": loss_pts["irregular_concave"],
        "loss_real": loss_pts["real_shape"],
        "median_L30": median_by_span[30.0],
        "median_L100": median_by_span[100.0],
        "span_lo_m": spans_m[0],
        "span_hi_m": spans_m[-1],
        "angle_first_deg": layout.ANGLES_DEG[0],
        "angle_last_deg": layout.ANGLES_DEG[-1],
        "angle_step_deg": layout.ANGLES_DEG[1] - layout.ANGLES_DEG[0],
        "paper_median_eta": audit.ledger_number("lay_eta_corpus_median"),
        "paper_fixed_loss_lo": abs(audit.ledger_number("lay_fixed_orientation_loss")),
        "paper_fixed_loss_hi": abs(audit.ledger_number("lay_fixed_orientation_loss", index=1)),
        "paper_tp_loss_pct": audit.ledger_number("lay_eta_gap", index=1),
        "paper_op_h": audit.ledger_number("lay_tb_operating"),
        "paper_setup_h": audit.ledger_number("lay_tb_setup"),
        "paper_travel_h": audit.ledger_number("lay_tb_travel"),
        "default_eta": default_eta,
        "eta_gap": default_eta - median_eta,
        "tp_one": tp[1.0],
        "tp_default": tp[default_eta],
        "tp_median": tp[median_eta],
        "tp_loss_pct": 100 * (1 - tp[median_eta] / tp[default_eta]),
        "tp_loss_dec": tp[default_eta] - tp[median_eta],
        "farm_ha": farm_fields["area_ha"].sum(),
        "farm_pieces": int(farm_fields["pieces"].sum()),
        "farm_rounds": int(farm_fields["rounds"].sum()),
        "tour_m": budget.attrs["tour_m"],
        "op_h": paper_b["operating_h"],
        "setup_h": paper_b["setup_h"],
        "travel_h": paper_b["travel_h"],
        "total_h": paper_b["total_h"],
        "setup_share_pct": 100 * paper_b["setup_share"],
        "op_to_setup": paper_b["operating_to_setup"],
        "op_to_travel": paper_b["operating_to_travel"],
        "zero_setup_gain_pct": 100
        * (paper_b["total_h"] / (paper_b["total_h"] - paper_b["setup_h"]) - 1),
        "round_op_h": round_b["operating_h"],
        "round_setup_h": round_b["setup_h"],
        "round_total_h": round_b["total_h"],
        "round_setup_share_pct": 100 * round_b["setup_share"],
        "round_op_to_setup": round_b["operating_to_setup"],
        "strip_width_m": p.strip_width_m,
        "speed_ref_kmh": p.speed_ref_kmh,
        "setup_time_s": p.setup_time_s,
        "op_time_ratio": p.op_time_ratio,
        "paper_swath_m": layout.PAPER_BUDGET["swath_m"],
        "paper_speed_kmh": layout.PAPER_BUDGET["work_speed_m_per_h"] / 1e3,
        "paper_setup_field_h": layout.PAPER_BUDGET["setup_h_per_field"],
        "paper_setup_piece_min": 60 * layout.PAPER_BUDGET["setup_h_per_piece"],
        "transit_kmh": layout.PAPER_BUDGET["transit_speed_m_per_h"] / 1e3,
        "orig_tour_h": 508 / layout.PAPER_BUDGET["transit_speed_m_per_h"],
    }
)

# %% [markdown]
# ## The field corpus
#
# The corpus holds {glue:text}`n_fields` fields in a local metric frame, generated by
# `scripts/make_corpus.py` from a fixed recipe and seed (spec decision D-45), with
# {glue:text}`nominal_ha:.2f` ha in all and {glue:text}`mean_ha:.2f` ha per field. It is meant
# to be hard, not representative: apart from ten rectangles it consists of fields with a cut
# corner, random near-convex polygons, star-shaped polygons with deep notches, some of them
# around round obstacles such as a pond or a tree island, and five outlines modelled on real
# parcels. Run the script again and it writes the identical file (a test checks this).

# %% tags=["hide-input"]
rect_bounds = np.array([g.bounds for g in fields.loc[classes == "rectangle", "geometry"]])
rect_aspect = (rect_bounds[:, 3] - rect_bounds[:, 1]) / (rect_bounds[:, 2] - rect_bounds[:, 0])
descriptions = {
    "rectangle": f"axis-aligned, aspect 1:{rect_aspect.min():.0f} to 1:{rect_aspect.max():.0f}",
    "L_shape": "rectangle with one corner removed",
    "irregular_convex": "random star-shaped n-gon, n = 6-11, nearly convex",
    "irregular_concave": "notched star-shaped n-gon, n = 8-15; 10 with 1-2 round obstacles",
    "real_shape": "river-edge strip, road frontage, pentagon, quarter circle, two-lobe peanut",
}
by_class = fields.groupby("shape_class")["area_ha"]
corpus_table = pd.DataFrame(
    {
        "n": by_class.size(),
        "description": pd.Series(descriptions),
        "area range [ha]": by_class.min().map("{:.2f}".format)
        + "–"
        + by_class.max().map("{:.2f}".format),
        "total [ha]": by_class.sum().map("{:.2f}".format),
    }
).loc[list(layout.SHAPE_CLASSES)]
corpus_table.index.name = "class"
corpus_table

# %% [markdown]
# Five of the concave fields come out of the recipe with an obstacle that crosses the field
# boundary, which makes the polygon invalid. The reader repairs them as the original study
# did (`buffer(0)`, which here gives exactly the outline minus the obstacles) and logs a
# warning for each; {glue:text}`n_holes_kept` of the {glue:text}`n_holes_drawn` drawn
# obstacles survive as holes and the valid corpus covers {glue:text}`valid_ha:.2f` ha. A field
# whose repair would drop part of its area (a figure-eight outline, say) is kept whole with
# `make_valid` instead, and degenerate polygons are rejected with an error naming the field.

# %% tags=["hide-input"]
report.format_table(
    repairs[["reason", "method", "rings_area_m2", "area_after_m2"]].rename(
        columns={"rings_area_m2": "ring areas [m²]", "area_after_m2": "repaired area [m²]"}
    ),
    {"ring areas [m²]": "{:,.0f}", "repaired area [m²]": "{:,.0f}"},
)

# %% [markdown]
# ## The strip planner
#
# For a sweep orientation $\theta$ and a span $L$ the planner rotates the field by
# $-\theta$, so that the bands run along $x$, and stacks $n = \lceil h/L \rceil$ bands of
# height $L$ over the field's height $h$. Each band is intersected with the field, and every
# connected part of that intersection is a *piece*: one Anchor placement, with the Main Unit
# and the Anchor travelling along the piece's whole $x$-extent $\ell_i$, worked or not. The
# shape efficiency is the share of that billed area the crop actually occupies (eq:eta-shape):
#
# $$\eta(\theta, L) = \min\left(\frac{A}{\sum_i L\,\ell_i},\ 1\right).$$
#
# The planner tries {glue:text}`n_angles` orientations, {glue:text}`angle_first_deg:.0f`° to
# {glue:text}`angle_last_deg:.0f`° in steps of {glue:text}`angle_step_deg:.0f`°, and keeps
# the best, as an installer would line the modules up with the field's best edge. Each piece
# then takes $\lceil \ell_i / w \rceil$ rounds of the $w$ = {glue:text}`strip_width_m:.1f` m
# strip. A rectangle whose side is a multiple of the span is cut without loss; an obstacle
# that splits a band creates two pieces and two setups. All fields, orientations and spans
# are decomposed in one vectorised shapely pass (`ctlib.layout.eta_grid`).
#
# ## Shape efficiency of the corpus
#
# At the reference span of {glue:text}`span_m:.0f` m the corpus median of the best-orientation
# efficiency is **{glue:text}`median_eta:.3f`**. The classes are far apart: rectangles are
# lossless ({glue:text}`median_rect:.3f`), one cut corner costs about
# {glue:text}`L_penalty_pts:.1f` points (L-shapes {glue:text}`median_L:.3f`), the real outlines
# reach {glue:text}`median_real:.3f`, and the two random classes sit lowest, near-convex
# {glue:text}`median_convex:.3f` and concave {glue:text}`median_concave:.3f`. That the notched
# fields with obstacles lose only {glue:text}`convex_concave_pts:.1f` points more than the
# near-convex ones says that the main loss is the lack of any straight edge to align the
# bands with; the obstacles add little on top.

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Best-orientation shape efficiency of the 50 corpus fields by class at the reference span (left; box = quartiles, line = median, dots = fields) and the corpus median against the span (right). Rectangles are lossless; longer spans waste more on every irregular field. The star marks the reference span.", "name": "fig-layout-eta-classes"}}
fig, (ax, ax2) = plotting.figure("wide", 1, 2, width_ratios=[2.2, 1])
order = list(layout.SHAPE_CLASSES)
data = [best_eta[(classes == c).to_numpy()] for c in order]
ax.boxplot(
    data,
    positions=range(len(order)),
    widths=0.55,
    showfliers=False,
    medianprops={"color": plotting.COLORS["reference"]},
)
for k, (c, values) in enumerate(zip(order, data, strict=True)):
    offsets = np.linspace(-0.18, 0.18, len(values))  # deterministic spread instead of jitter
    ax.plot(k + offsets, np.sort(values), "o", ms=4.5, color=layout.CLASS_COLORS[c], alpha=0.85)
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
ax.set_xticks(range(len(order)), [c.replace("_", " ") for c in order], rotation=15)
ax.set_ylim(0.4, 1.03)
plotting.label(
    ax, "Field class", "Best-orientation η [-]", f"L = {span_m:.0f} m, best of 12 orientations"
)
ax2.plot(
    grid.spans_m,
    [median_by_span[float(L)] for L in grid.spans_m],
    "o-",
    color=plotting.COLORS["cabletract"],
)
plotting.mark_reference(ax2, span_m, median_by_span[span_m], f"{median_by_span[span_m]:.3f}")
ax2.set_ylim(0.6, 0.9)
_ = plotting.label(ax2, "Cable span L [m]", "Corpus median η [-]", "Median against span")
# %% [markdown]
# The table gives the class statistics beside the paper's tab:eta-classes; percentiles are
# numpy's linear interpolation. The last column is the median a planner without the
# orientation sweep (θ = 0 only) would report: {glue:text}`loss_convex:.1f`,
# {glue:text}`loss_concave:.1f` and {glue:text}`loss_real:.1f` points lower on the near-convex,
# concave and real classes.

# %% tags=["hide-input"]
paper_eta = pd.DataFrame(
    {c: {"median": v[1], "p10": v[2], "p90": v[3]} for c, v in audit_layout.PAPER_ETA.items()}
).T
eta_table = pd.DataFrame(
    {
        "n": stats["n"],
        "median": stats["median"],
        "P10": stats["p10"],
        "P90": stats["p90"],
        "paper median / P10 / P90": [
            "{:.3f} / {:.3f} / {:.3f}".format(*paper_eta.loc[c, ["median", "p10", "p90"]])
            for c in stats.index
        ],
        "median at θ = 0": stats_fixed["median"],
    }
)
report.format_table(
    eta_table,
    {
        "n": "{:d}",
        "median": "{:.3f}",
        "P10": "{:.3f}",
        "P90": "{:.3f}",
        "median at θ = 0": "{:.3f}",
    },
)

# %% [markdown]
# ### What the 0.85 shortcut hides
#
# The screening model of the {ref}`reference chapter <ch-reference>` applies a shape efficiency
# as a multiplier on the area worked per round. It reproduces the paper's headline with
# {glue:text}`tp_one:.2f` decares a day at an efficiency of 1 (spec decision D-54). At the usual
# default of {glue:text}`default_eta:.2f` the same model gives {glue:text}`tp_default:.2f`
# decares a day; at the corpus median it gives {glue:text}`tp_median:.2f`, which is
# {glue:text}`tp_loss_pct:.1f` % or {glue:text}`tp_loss_dec:.2f` decares a day less. The gap
# of {glue:text}`eta_gap:.3f` in efficiency is first-order for throughput, and it depends on
# the span: shorter spans fit irregular fields better (corpus median
# {glue:text}`median_L30:.3f` at {glue:text}`span_lo_m:.0f` m, {glue:text}`median_L100:.3f` at
# {glue:text}`span_hi_m:.0f` m), at the price of
# more rounds per decare.
#
# ## Three strip plans
#
# The plans below show where the efficiency goes. On the rectangle the bands tile the field
# exactly. On the L-shape the band that meets the missing corner still pays for its full
# length. On the concave field no orientation finds a straight edge, the bands overhang the
# notches, and where a notch reaches across a band it splits the band into two pieces, each a
# separate Anchor placement.

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Strip plans at the best orientation and L = 50 m for a rectangle (field_001), an L-shape (field_011) and an irregular concave field (field_031). Green: field and its pieces (one shade per Anchor placement); red: the cable lay along the middle of each piece. The title gives the orientation, the piece count and η.", "name": "fig-layout-strip-plans"}}
example_ids = ["field_001", "field_011", "field_031"]
fig, axes = plotting.figure("row", 1, 3)
for ax, fid in zip(axes, example_ids, strict=True):
    k = fields.index.get_loc(fid)
    pl = layout.plan(fields.loc[fid, "geometry"], best_angle[k], span_m, p.strip_width_m)
    for j, piece in enumerate(pl.pieces):
        for poly in getattr(piece, "geoms", [piece]):
            x, y = poly.exterior.xy
            ax.fill(x, y, color=layout.PLAN_COLORS["piece"], alpha=0.12 + 0.18 * (j % 2), lw=0)
    geom = fields.loc[fid, "geometry"]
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

# %% [markdown]
# ## Time budget of a five-field farm
#
# The paper's time budget covers a farm made of the five largest corpus fields,
# {glue:text}`farm_ha:.2f` ha in all, planned at their best orientations
# ({glue:text}`farm_pieces` Anchor placements). The farm's layout is not given in the paper;
# we place the fields along a farm road with a closed tour of {glue:text}`tour_m:.0f` m
# (`data/fields/farm_5field.geojson`, decision D-13). Two accountings are compared
# (decision D-12):
#
# * **paper accounting**, which reproduces the paper's figures: the field area is worked at a
#   {glue:text}`paper_swath_m:.1f` m swath and {glue:text}`paper_speed_kmh:.0f` km/h, divided
#   by the field's η; setup is {glue:text}`paper_setup_field_h:.1f` h per field plus
#   {glue:text}`paper_setup_piece_min:.0f` min per Anchor placement;
# * **per-round accounting** with the screening model's own numbers: every one of the
#   {glue:text}`farm_rounds` rounds pulls the carriage over the span at
#   {glue:text}`speed_ref_kmh:.1f` km/h with an operating share of {glue:text}`op_time_ratio:.1f`
#   and costs a {glue:text}`setup_time_s:.0f` s setup.
#
# Travel between the fields is the tour at {glue:text}`transit_kmh:.0f` km/h in both.

# %% tags=["hide-input"]
report.format_table(
    farm_fields[["shape_class", "area_ha", "best_angle_deg", "eta", "pieces", "rounds"]],
    {
        "area_ha": "{:.2f}",
        "best_angle_deg": "{:.0f}",
        "eta": "{:.3f}",
        "pieces": "{:d}",
        "rounds": "{:,d}",
    },
)

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Season time budget to cover the five-field, 21-ha farm once: operation, setup and travel between fields, in the paper's accounting (top) and charged per round with the screening model's speed and setup time (bottom). Operation dominates in both; the setup share is about three times larger per round.", "name": "fig-layout-time-budget"}}
segments = {
    "operation": ("operating_h", plotting.COLORS["draft"]),
    "setup": ("setup_h", plotting.COLORS["reposition"]),
    "inter-field travel": ("travel_h", plotting.COLORS["limit"]),
}
rows = {"paper accounting": paper_b, "per round": round_b}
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
    ax, "Time to cover the farm once [h]", "", f"{farm_fields['area_ha'].sum():.2f} ha in 5 fields"
)
_ = ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.2), ncol=3)
# %% [markdown]
# In the paper's accounting the farm takes {glue:text}`op_h:.1f` h of operation,
# {glue:text}`setup_h:.2f` h of setup and {glue:text}`travel_h:.2f` h on the road. Setup is
# {glue:text}`setup_share_pct:.1f` % of the total; operation exceeds setup
# {glue:text}`op_to_setup:.1f` times and travel {glue:text}`op_to_travel:.0f` times. So the
# paper's conclusion holds on its own terms: a system with zero setup time would gain only
# {glue:text}`zero_setup_gain_pct:.1f` % more area in the same hours, while anything that
# speeds up the pulling pays back almost one for one.
#
# Charged round by round, the picture shifts. The {glue:text}`farm_rounds` rounds need
# {glue:text}`round_op_h:.0f` h of operation and {glue:text}`round_setup_h:.0f` h of setup,
# so setup is {glue:text}`round_setup_share_pct:.0f` % of the time and operation only
# {glue:text}`round_op_to_setup:.1f` times the setup. The architecture is still
# operation-bound, but less clearly than the paper states: the paper's budget implicitly
# assumes a faster, wider pass and far fewer setups than the reference design has. Both
# budgets are season totals for covering the farm once (about {glue:text}`total_h:.0f` h in
# the paper's accounting), not a daily budget.
#
# ## Comparison with the paper
#
# Every class statistic of tab:eta-classes is reproduced to the printed digit, because the
# corpus is regenerated with the original recipe and seed. The corpus median
# ({glue:text}`median_eta:.3f` against {glue:text}`paper_median_eta:.2f`), the one-corner penalty, the small extra loss of
# the concave class and the {glue:text}`paper_fixed_loss_lo:.0f`–{glue:text}`paper_fixed_loss_hi:.0f` point loss of a fixed orientation all agree. The paper's
# "≈{glue:text}`paper_tp_loss_pct:.0f` % less throughput" at the corpus median is {glue:text}`tp_loss_pct:.1f` % here.
#
# The operating ({glue:text}`op_h:.2f` h against {glue:text}`paper_op_h:.1f`) and setup time
# ({glue:text}`setup_h:.2f` h against {glue:text}`paper_setup_h:.2f`) are reproduced only with the paper's coarse
# accounting, which is not the reference design's pass model; the per-round figures are given
# beside them. The inter-field travel of {glue:text}`paper_travel_h:.2f` h cannot be derived from the paper at all: the
# farm's layout is not stated, and the original study's fields all share one origin, which
# gives a tour of about {glue:text}`orig_tour_h:.3f` h. Our {glue:text}`travel_h:.2f` h comes
# from a road layout chosen to match the paper's number; whatever the layout, travel stays
# two orders of magnitude below operation. All claims are listed in the
# {ref}`audit <ch-audit>`; the compaction side of the same plans is the subject of the
# {ref}`next chapter <ch-compaction>`.
#
# ## Your own farm
#
# The planner runs on any GeoJSON file of field polygons, in projected metres or in WGS84
# longitude/latitude (projected to a local equal-area frame):
#
# ```
# python -m ctlib layout my_farm.geojson --span 50 --legs 300,250,400
# ```
#
# prints η, the best orientation, the Anchor placements and the rounds of each field and the
# time budget in both accountings; from Python, `fields_io.read_fields(path)` followed by
# `layout.farm_summary(fields)` returns the same two tables.

# %% [markdown]
# ## Away from the reference
#
# The strip-layout efficiency of the corpus at spans other than the design's. These rows exist for the regression baseline: a formula error that vanishes at the
# reference point still changes them.

# %% tags=["hide-input"]
off_in = pd.DataFrame({"span_m": [20.0, 80.0, 150.0]})
off_grid = layout.eta_grid(fields, layout.ANGLES_DEG, off_in["span_m"].to_numpy())
off_best = np.nanmax(np.asarray(off_grid.eta), axis=1)
report.off_reference_table(
    off_in,
    pd.DataFrame(
        {
            "eta_median": np.nanmedian(off_best, axis=0),
            "eta_min": np.nanmin(off_best, axis=0),
        }
    ),
)

# %% tags=["hide-input"]
report.headline(
    {
        "corpus_nominal_ha": fields["nominal_area_ha"].sum(),
        "corpus_valid_ha": fields["area_ha"].sum(),
        "median_eta_L50": median_eta,
        "median_eta_L30": median_by_span[30.0],
        "median_eta_L75": median_by_span[75.0],
        "median_eta_L100": median_by_span[100.0],
        "median_eta_L_shape": stats.loc["L_shape", "median"],
        "median_eta_real_shape": stats.loc["real_shape", "median"],
        "median_eta_convex": stats.loc["irregular_convex", "median"],
        "median_eta_concave": stats.loc["irregular_concave", "median"],
        "throughput_at_default_eta": tp[default_eta],
        "throughput_at_median_eta": tp[median_eta],
        "farm_operating_h": paper_b["operating_h"],
        "farm_setup_h": paper_b["setup_h"],
        "farm_travel_h": paper_b["travel_h"],
        "farm_setup_share": paper_b["setup_share"],
        "farm_per_round_operating_h": round_b["operating_h"],
        "farm_per_round_setup_h": round_b["setup_h"],
    }
)

# %% tags=["remove-cell"]
# Reference-value checks against the paper (skipped when a study overrides parameters).
if check_reference:
    from ctlib.audit import assert_reproduced

    assert_reproduced(audit_layout.claim_checks())
