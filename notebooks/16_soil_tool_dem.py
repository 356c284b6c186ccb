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
# (ch-soil-tool-dem)=
# # Soil–tool DEM of the co-designed implements (S3)
#
# The screening model takes its draft forces from the ASABE D497 regressions of the
# {ref}`draft chapter <ch-soil>`. Two questions are left open by a regression: does the
# force of a small co-designed tine behave the way soil mechanics says it should, and is a
# shallow, narrow pass really gentler on the soil than a deep, wide one? This chapter
# answers both with two independent idealisations of a tine in tilled soil: a small
# discrete-element model (DEM) in which the soil is a bed of grains, and the classical
# analytic wedge of soil-cutting theory. Neither is a substitute for a soil bin; what we
# look for is whether their *trends* agree and whether they bracket the D497 number.

# %% tags=["parameters"]
# Study knobs (papermill): DEM constants overriding ctlib.verification.s3_soil_tool.dem2d.DemConfig, and the bed seed;
# paper checks run only with the defaults.
overrides = {}
seed = 20260413
check_reference = True

# %% tags=["hide-input"]
from dataclasses import replace

import numpy as np
import pandas as pd

from ctlib import audit, params, plotting
from ctlib.audit import dem as audit_dem
from ctlib.book import report
from ctlib.verification.s3_soil_tool import dem2d as dem
from ctlib.verification.s3_soil_tool import wedge

plotting.apply_style()
pd.set_option("display.max_colwidth", None)
check_reference = check_reference and not overrides and seed == dem.DEFAULT_SEED
cfg = replace(dem.DemConfig(), **overrides)

bed = dem.pack_bed(cfg, seed)
sweep = dem.lab_sweep(cfg, seed)
tilth = dem.tilth_comparison(sweep, cfg.friction)
gates = dem.trends(sweep, cfg.friction)
runs = {d: dem.cut(d, None, cfg, seed) for d in dem.LAB_DEPTHS_M}

D497_N = params.reference().draft_n  # co-designed D497 reference draft (sec:codesigned-ref)
W_FIELD = wedge.FIELD_TINE_WIDTH_M
C_FIELD = wedge.FIELD_COHESION_PA
depth_field_m = np.linspace(0.0, 0.45, 91)
field_lower_n = wedge.draft_n(depth_field_m, W_FIELD)
field_cohesive_n = wedge.draft_n(depth_field_m, W_FIELD, cohesion_pa=C_FIELD)
DEPTH_40_M = 0.40  # the paper's field-depth extrapolation of the wedge
wedge_40_n = float(wedge.draft_n(DEPTH_40_M, W_FIELD, cohesion_pa=C_FIELD))
wedge_40_lower_n = float(wedge.draft_n(DEPTH_40_M, W_FIELD))
crossing_m = float(np.interp(D497_N, field_cohesive_n, depth_field_m))

base = sweep[np.isclose(sweep["friction"], cfg.friction)].reset_index(drop=True)
over_lower = base["dem_draft_n"] / base["wedge_draft_n"]
over_field = base["dem_draft_n"] / base["wedge_field_draft_n"]
MID_W_M, MID_D_M = dem.LAB_WIDTHS_M[1], dem.LAB_DEPTHS_M[1]  # the 3 x 4 cm tool
mid = sweep[np.isclose(sweep["depth_m"], MID_D_M) & np.isclose(sweep["width_m"], MID_W_M)]
mid = mid.set_index("friction")["dem_draft_n"].sort_index()
sn = base[np.isclose(base["width_m"], 0.015) & np.isclose(base["depth_m"], 0.02)].iloc[0]
dw = base[np.isclose(base["width_m"], 0.045) & np.isclose(base["depth_m"], 0.06)].iloc[0]
PAPER = {"particles": 8000, "area_ratio": 13.0, "draft_ratio": 0.5, "wedge_40_kn": 2.3}

report.glue_many(
    {
        "n_particles": bed.n_particles,
        "paper_particles": PAPER["particles"],
        "bulk_density": bed.bulk_density_kg_per_m3,
        "solid_fraction": bed.solid_fraction,
        "grain_density": cfg.particle_density_kg_per_m3,
        "bin_length_cm": 100 * cfg.bin_length_m,
        "bed_depth_cm": 100 * cfg.bed_depth_m,
        "r_min_mm": 1e3 * cfg.radius_min_m,
        "r_max_mm": 1e3 * cfg.radius_max_m,
        "stiffness_kpa": cfg.stiffness_n_per_m2 / 1e3,
        "restitution": cfg.restitution,
        "friction": cfg.friction,
        "mu_lo": dem.FRICTIONS[0],
        "mu_hi": dem.FRICTIONS[-1],
        "wall_friction": cfg.wall_friction,
        "tool_delta": cfg.tool_friction_deg,
        "dt_us": 1e6 * cfg.time_step_s(),
        "n_steps": runs[0.04].n_steps,
        "speed": cfg.tool_speed_m_per_s,
        "travel_cm": 100 * cfg.travel_m,
        "draft_sn_n": sn["dem_draft_n"],
        "draft_dw_n": dw["dem_draft_n"],
        "draft_mid_n": mid.loc[cfg.friction],
        "draft_mu_lo_n": mid.iloc[0],
        "draft_mu_hi_n": mid.iloc[-1],
        "wedge_sn_n": sn["wedge_draft_n"],
        "wedge_dw_n": dw["wedge_draft_n"],
        "wedge_field_sn_n": sn["wedge_field_draft_n"],
        "wedge_field_dw_n": dw["wedge_field_draft_n"],
        "over_lower_min": over_lower.min(),
        "over_lower_max": over_lower.max(),
        "over_field_min": over_field.min(),
        "over_field_max": over_field.max(),
        "cohesion_kpa": C_FIELD / 1e3,
        "field_width_cm": 100 * W_FIELD,
        "wedge_40_kn": wedge_40_n / 1e3,
        "wedge_40_lower_kn": wedge_40_lower_n / 1e3,
        "paper_wedge_40_kn": PAPER["wedge_40_kn"],
        "depth_40_cm": 100 * DEPTH_40_M,
        "paper_bulk_density": audit.ledger_number("s3_bulk_density"),
        "sn_width_cm": 100 * sn["width_m"],
        "sn_depth_cm": 100 * sn["depth_m"],
        "dw_width_cm": 100 * dw["width_m"],
        "dw_depth_cm": 100 * dw["depth_m"],
        "mid_width_cm": 100 * MID_W_M,
        "mid_depth_cm": 100 * MID_D_M,
        "scale": dw["width_m"] / sn["width_m"],
        "scale_sq": (dw["width_m"] / sn["width_m"]) ** 2,
        "scale_cube": (dw["width_m"] / sn["width_m"]) ** 3,
        "d497_kn": D497_N / 1e3,
        "crossing_cm": 100 * crossing_m,
        "dem_area_ratio": tilth["dem_area_ratio"],
        "wedge_area_ratio": tilth["wedge_area_ratio"],
        "paper_area_ratio": PAPER["area_ratio"],
        "dem_draft_ratio": tilth["dem_draft_ratio"],
        "wedge_draft_ratio": tilth["wedge_draft_ratio"],
        "paper_draft_ratio": PAPER["draft_ratio"],
        "dem_per_area_ratio": tilth["dem_per_area_ratio"],
        "wedge_per_area_ratio": tilth["wedge_per_area_ratio"],
        "h_sn_cm": 100 * runs[0.02].disturbed_depth_m,
        "h_dw_cm": 100 * runs[0.06].disturbed_depth_m,
        "n_gates_ok": sum(gates.values()),
        "n_tools": len(base),
        "n_below_field": int((over_field < 1).sum()),
        "below_field_widths": " and ".join(
            f"{100 * w:.1f} cm" for w in sorted(set(base.loc[over_field < 1, "width_m"]))
        )
        or "none",
        "n_gates": len(gates),
    }
)

# %% [markdown]
# ## Two idealisations of a tine
#
# **The wedge.** A tine of width $w$ and rake $\alpha$ working at depth $d$ shears off a
# wedge of soil along a plane at angle $\beta$ below the surface, plus a crescent on each
# side. Balancing the weight of the wedge, the cohesion $c$ on the failure surfaces and the
# friction on the plane and on the tool (McKyes; Godwin and Spoor for the crescents) gives
# the tool force
#
# $$ P = w\left(\gamma d^2 N_\gamma + c\, d\, N_c\right), \qquad H = P \sin(\alpha + \delta), $$
#
# where the dimensionless factors $N_\gamma$, $N_c$ depend on $\alpha$, $\beta$, the soil
# friction angle $\phi$, the soil–metal angle $\delta$ and the crescent angle $\rho$ (both
# grow with $r/w$, the forward reach of the wedge over the tool width, so narrow tools pay
# relatively more for their sides). The soil fails on the cheapest plane, so $P$ is
# minimised over $\beta$. We use $\phi = 30°$, $\delta = 20°$, $\alpha = \rho = 45°$ and the
# bed's unit weight; with $c = 0$ the wedge is a **lower bound**, and a **field cohesion** of
# {glue:text}`cohesion_kpa:.2f` kPa is the value at which the {glue:text}`field_width_cm:.0f` cm
# field tine needs the paper's {glue:text}`paper_wedge_40_kn:.1f` kN at
# {glue:text}`depth_40_cm:.0f` cm (decision D-39). The transverse section the
# wedge disturbs is the tool's own $w d$ plus the two crescents.
#
# **The DEM.** The paper used a 3-D soft-sphere model with about
# {glue:text}`paper_particles:,.0f` grains. No lightweight Python DEM exists, so `ctlib.verification.s3_soil_tool.dem2d` is
# our own minimal one, and it is two-dimensional: a vertical slice along the direction of
# travel, one metre thick, holding {glue:text}`n_particles` disks of radius
# {glue:text}`r_min_mm:.1f`–{glue:text}`r_max_mm:.1f` mm in a bin
# {glue:text}`bin_length_cm:.0f` cm long and {glue:text}`bed_depth_cm:.0f` cm deep. The disks
# are dropped under gravity from a jittered grid without friction (which packs them
# densely), levelled, and then given their working friction. A disk packing is denser than a
# sphere packing, so the grain density ({glue:text}`grain_density:,.0f` kg/m³) is chosen to
# give the field bulk density; the packed bed reaches {glue:text}`bulk_density:,.0f` kg/m³
# at a solid fraction of {glue:text}`solid_fraction:.3f`.
#
# Grains touch through a linear spring and dashpot (restitution
# {glue:text}`restitution:.1f`, stiffness {glue:text}`stiffness_kpa:,.0f` kN/m per metre,
# soft enough for a time step of {glue:text}`dt_us:.0f` µs) and a tangential spring capped
# by Coulomb friction $\mu_p$ = {glue:text}`friction:.1f`, with no cohesion. Rotation of the
# disks is not integrated, a crude but common stand-in for the rolling resistance of angular
# grains. Walls carry friction {glue:text}`wall_friction:.1f`, the blade a soil–metal angle of
# {glue:text}`tool_delta:.0f`°. The tool is a blunt vertical blade reaching the working depth,
# pulled {glue:text}`travel_cm:.0f` cm at {glue:text}`speed:.1f` m/s
# ({glue:text}`n_steps:,` steps); its draft is the mean horizontal force over the second half
# of the travel. A grain counts as *disturbed* when it has moved more than one mean
# diameter; the disturbed bulk area in the steady window divided by the window length is the
# disturbed depth, and a tool of width $w$ disturbs $w$ times that section.
#
# Because the slice is two-dimensional, every force comes out per metre of tool width, and a
# tool of width $w$ draws $F' w$: the DEM is in *plane strain*. It has no side crescents and,
# more importantly, nowhere for the soil to escape sideways, so the soil the blade collects
# piles up in front of it for the whole pass. The five passes of the chapter (three depths,
# two more friction values) take a few seconds; `benchmarks/bench_dem.py` times them and
# repeats the sweep with the spec's slower 0.1 m/s pass over 15 cm in a 30-cm bin.

# %% [markdown]
# ## Draft at lab scale and at field depth

# %% tags=["hide-input"]
show = sweep.assign(
    tool=[
        f"{100 * w:.1f} × {100 * d:.0f} cm"
        for w, d in zip(sweep["width_m"], sweep["depth_m"], strict=True)
    ],
    dem=[
        f"{m:.1f} ± {s:.1f}"
        for m, s in zip(sweep["dem_draft_n"], sweep["dem_draft_std_n"], strict=True)
    ],
    area_dem=1e4 * sweep["dem_disturbed_area_m2"],
    area_wedge=1e4 * sweep["wedge_disturbed_area_m2"],
)
table = report.format_table(
    show[
        [
            "tool",
            "friction",
            "dem",
            "wedge_draft_n",
            "wedge_field_draft_n",
            "area_dem",
            "area_wedge",
        ]
    ],
    {
        "friction": "{:.1f}",
        "wedge_draft_n": "{:.2f}",
        "wedge_field_draft_n": "{:.2f}",
        "area_dem": "{:.1f}",
        "area_wedge": "{:.1f}",
    },
).rename(
    columns={
        "tool": "Tool (w × d)",
        "friction": "μp",
        "dem": "DEM draft [N]",
        "wedge_draft_n": "Wedge c = 0 [N]",
        "wedge_field_draft_n": "Wedge field c [N]",
        "area_dem": "DEM disturbed [cm²]",
        "area_wedge": "Wedge disturbed [cm²]",
    }
)
table

# %% [markdown]
# The DEM column gives the mean draft ± the standard deviation of the force signal: with a
# few hundred grains the blade force jumps as grains lock and slip, and the mean is the
# robust quantity.

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Soil-tool DEM against the analytic wedge. (a) Lab scale: DEM draft of each tool (colour = width, marker = grain friction) above the cohesionless wedge (solid) and the field-cohesion wedge (dashed). (b) The 5-cm field tine to 45 cm: the wedge bounds, the DEM at its lab depths scaled to that width, and the D497 co-designed reference; the star is the 2.3 kN at 40 cm the field cohesion is set to.", "name": "fig-dem-f26"}}
WIDTH_COLORS = dict(
    zip(
        dem.LAB_WIDTHS_M,
        (plotting.COLORS["main_unit"], plotting.COLORS["pv"], plotting.COLORS["electric"]),
        strict=True,
    )
)
MU_MARKERS = {0.3: "v", 0.5: "o", 0.7: "^"}
fig, (ax_a, ax_b) = plotting.figure("row", ncols=2)
depth_lab_m = np.linspace(0.005, 0.065, 40)
for w, col in WIDTH_COLORS.items():
    ax_a.plot(100 * depth_lab_m, wedge.draft_n(depth_lab_m, w), color=col, lw=1.2)
    ax_a.plot(
        100 * depth_lab_m,
        wedge.draft_n(depth_lab_m, w, cohesion_pa=C_FIELD),
        color=col,
        lw=1.2,
        ls="--",
    )
for _, row in sweep.iterrows():
    ax_a.errorbar(
        100 * row["depth_m"],
        row["dem_draft_n"],
        yerr=row["dem_draft_std_n"],
        marker=MU_MARKERS.get(round(row["friction"], 1), "s"),
        color=WIDTH_COLORS[row["width_m"]],
        ms=7,
        capsize=2,
        ls="none",
    )
for w, col in WIDTH_COLORS.items():
    ax_a.plot([], [], color=col, marker="s", ls="none", label=f"w = {100 * w:.1f} cm")
for mu, mk in MU_MARKERS.items():
    ax_a.plot([], [], color="0.3", marker=mk, ls="none", label=f"DEM, μp = {mu:.1f}")
ax_a.plot([], [], color="0.3", lw=1.2, label="wedge, c = 0")
ax_a.plot([], [], color="0.3", lw=1.2, ls="--", label="wedge, field c")
ax_a.set_yscale("log")
plotting.label(ax_a, "Working depth [cm]", "Draft [N]", "(a) lab scale")
ax_a.legend(fontsize=7.5, ncols=2)

ax_b.plot(
    100 * depth_field_m, field_lower_n / 1e3, color=plotting.COLORS["tractor"], label="wedge, c = 0"
)
ax_b.plot(
    100 * depth_field_m,
    field_cohesive_n / 1e3,
    color=plotting.COLORS["tractor"],
    ls="--",
    label=f"wedge, c = {C_FIELD / 1e3:.2f} kPa",
)
ax_b.plot(
    [100 * d for d in runs],
    [r.draft_n(W_FIELD) / 1e3 for r in runs.values()],
    "o",
    color=plotting.COLORS["main_unit"],
    label=f"DEM (plane strain, w = {100 * W_FIELD:.0f} cm)",
)
ax_b.axhline(D497_N / 1e3, color=plotting.COLORS["limit"], ls=":", label="D497 co-designed P50")
plotting.mark_reference(ax_b, 40.0, wedge_40_n / 1e3, f"{wedge_40_n / 1e3:.2f} kN")
ax_b.set_yscale("log")
ax_b.set_ylim(1e-3, 10)
plotting.label(ax_b, "Working depth [cm]", "Draft [kN]", "(b) field tine")
_ = ax_b.legend(fontsize=7.5, loc="lower right")

# %% [markdown]
# At lab scale every DEM point lies above its cohesionless wedge, by a factor of
# {glue:text}`over_lower_min:.1f`–{glue:text}`over_lower_max:.1f`. Against the
# field-cohesion wedge the ratio spans {glue:text}`over_field_min:.2f`–{glue:text}`over_field_max:.2f`:
# {glue:text}`n_below_field` of the {glue:text}`n_tools` tools fall below it (width
# {glue:text}`below_field_widths`): narrow tools are where the wedge's side crescents add the
# most, and the plane-strain DEM has none. The draft rises with depth (from {glue:text}`draft_sn_n:.1f` N for the
# {glue:text}`sn_width_cm:.1f` × {glue:text}`sn_depth_cm:.0f` cm tool to
# {glue:text}`draft_dw_n:.1f` N for the {glue:text}`dw_width_cm:.1f` ×
# {glue:text}`dw_depth_cm:.0f` cm tool) and with grain
# friction ({glue:text}`draft_mu_lo_n:.1f`, {glue:text}`draft_mid_n:.1f` and
# {glue:text}`draft_mu_hi_n:.1f` N for μp = {glue:text}`mu_lo:.1f`, {glue:text}`friction:.1f`,
# {glue:text}`mu_hi:.1f` on the {glue:text}`mid_width_cm:.0f` × {glue:text}`mid_depth_cm:.0f` cm
# tool). Width enters the DEM only as the
# plane-strain factor, so its trend is by construction; in the wedge it is a real result
# because of the crescents. {glue:text}`n_gates_ok` of the {glue:text}`n_gates` trend gates
# of decision D-39 hold.
#
# Scaled to field depth, the cohesionless wedge gives the {glue:text}`field_width_cm:.0f`-cm
# tine only {glue:text}`wedge_40_lower_kn:.2f` kN at {glue:text}`depth_40_cm:.0f` cm; the field cohesion lifts that to
# {glue:text}`wedge_40_kn:.2f` kN, and that curve crosses the D497 co-designed reference of
# {glue:text}`d497_kn:.1f` kN at {glue:text}`crossing_cm:.0f` cm.

# %% [markdown]
# ## Shallow-narrow against deep-wide

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Tilth of shallow-narrow and deep-wide passes (grain friction 0.5). (c) Transverse soil section disturbed against the tool's own section w d, DEM and wedge; the shallow-narrow 1.5 x 2 cm and deep-wide 4.5 x 6 cm tools are ringed. (d) Draft per unit disturbed section: in both models the small tool pays less per square metre loosened, not more.", "name": "fig-dem-f27"}}
fig, (ax_c, ax_d) = plotting.figure("row", ncols=2)
section_cm2 = 1e4 * base["width_m"] * base["depth_m"]
for model, col, mk in (
    ("dem", plotting.COLORS["main_unit"], "o"),
    ("wedge", plotting.COLORS["tractor"], "s"),
):
    area = base[f"{model}_disturbed_area_m2"]
    ax_c.plot(section_cm2, 1e4 * area, mk, color=col, label="DEM" if model == "dem" else "wedge")
    ax_d.plot(
        section_cm2,
        base[f"{model}_draft_n"] / area / 1e3,
        mk,
        color=col,
        label="DEM" if model == "dem" else "wedge",
    )
for tool, name in ((sn, "shallow-narrow"), (dw, "deep-wide")):
    x = 1e4 * tool["width_m"] * tool["depth_m"]
    for ax, y in (
        (ax_c, 1e4 * tool["dem_disturbed_area_m2"]),
        (ax_d, tool["dem_draft_n"] / tool["dem_disturbed_area_m2"] / 1e3),
    ):
        ax.plot([x], [y], "o", mfc="none", mec=plotting.COLORS["reference"], ms=14)
        plotting.annotate_value(ax, x, y, name)
ax_c.plot(
    section_cm2.sort_values(),
    section_cm2.sort_values(),
    color=plotting.COLORS["limit"],
    ls=":",
    label="tool section w d",
)
plotting.label(ax_c, "Tool section w d [cm²]", "Disturbed section [cm²]", "(c) disturbed soil")
ax_c.legend()
plotting.label(
    ax_d, "Tool section w d [cm²]", "Draft per disturbed section [kPa]", "(d) cost of loosening"
)
ax_d.set_yscale("log")
_ = ax_d.legend()

# %% [markdown]
# The deep-wide tool disturbs {glue:text}`dem_area_ratio:.1f` times the section of the
# shallow-narrow one in the DEM ({glue:text}`wedge_area_ratio:.1f` times in the wedge) and
# the shallow-narrow tool needs {glue:text}`dem_draft_ratio:.3f` of its draft
# ({glue:text}`wedge_draft_ratio:.3f` in the wedge). The two tools are geometrically
# similar, three times apart in every dimension, so the areas must scale roughly as
# {glue:text}`scale:.0f`² = {glue:text}`scale_sq:.0f` and the drafts as {glue:text}`scale:.0f`³
# = {glue:text}`scale_cube:.0f`. Where the DEM's area ratio departs from that, it is through
# the grains disturbed below the tip, which the wedge does not have: the shallow tool disturbs
# {glue:text}`h_sn_cm:.1f` cm for {glue:text}`sn_depth_cm:.0f` cm of working depth, the deep one
# {glue:text}`h_dw_cm:.1f` cm for {glue:text}`dw_depth_cm:.0f` cm. Per square metre of soil loosened the small tool is the *cheaper* one: the
# ratio of draft per disturbed section is {glue:text}`dem_per_area_ratio:.2f` (DEM) and
# {glue:text}`wedge_per_area_ratio:.2f` (wedge).
#
# ## What it means
#
# Both idealisations agree on the trends that matter for co-design: a smaller tool working
# shallower loosens much less soil and needs far less draft, and the draft rises with depth
# and with grain friction. The blunt plane-strain DEM blade sits above the cohesionless wedge
# at every size, so the two models bound the force from both sides, and with a field
# cohesion the wedge reaches the size of the D497 number at subsoiling depth. The
# absolute DEM draft is not a field prediction: the slice lets no soil escape sideways and
# the grains are far coarser than soil aggregates relative to a {glue:text}`sn_depth_cm:.0f`-cm
# tool.
#
# ## Comparison with the paper

# %% tags=["hide-input"]
comparison = pd.DataFrame(
    {
        "Quantity": [
            "DEM grains",
            "Bed bulk density [kg/m³]",
            "Field-cohesion wedge at 40 cm [kN]",
            "Disturbed section, deep-wide / shallow-narrow",
            "Draft, shallow-narrow / deep-wide",
            "Draft per disturbed section, narrow / wide",
        ],
        "Paper": ["≈8000 (3-D)", "1625", "≈2.3", "≈13", "≈0.5", "> 1"],
        "Ours (DEM)": [
            f"{bed.n_particles} (2-D)",
            f"{bed.bulk_density_kg_per_m3:,.0f}",
            "–",
            f"{tilth['dem_area_ratio']:.1f}",
            f"{tilth['dem_draft_ratio']:.3f}",
            f"{tilth['dem_per_area_ratio']:.2f}",
        ],
        "Ours (wedge)": [
            "–",
            "input",
            f"{wedge_40_n / 1e3:.2f}",
            f"{tilth['wedge_area_ratio']:.1f}",
            f"{tilth['wedge_draft_ratio']:.3f}",
            f"{tilth['wedge_per_area_ratio']:.2f}",
        ],
    }
)
comparison

# %% [markdown]
# * **Bed and wedge.** The bulk density of the paper is reproduced
#   ({glue:text}`bulk_density:,.0f` against {glue:text}`paper_bulk_density:.0f` kg/m³) and so is
#   the {glue:text}`paper_wedge_40_kn:.1f` kN at {glue:text}`depth_40_cm:.0f` cm
#   ({glue:text}`wedge_40_kn:.2f` kN), the latter by construction: the paper does not give its
#   cohesion, and {glue:text}`cohesion_kpa:.2f` kPa is the value that yields it. Our DEM is a
#   2-D slice of {glue:text}`n_particles` grains, not the paper's 3-D bed of
#   {glue:text}`paper_particles:,.0f`.
# * **Trends.** The paper's trends (draft up with depth, width and friction; DEM above the
#   cohesionless wedge) are reproduced; they are what decision D-39 gates on.
# * **Tilth ratios (D-39).** The paper's "about {glue:text}`paper_area_ratio:.0f` times less
#   soil at about half the draft"
#   is not reproduced: for tools three times apart in every dimension the disturbed section
#   grows about ninefold and the draft about {glue:text}`scale_cube:.0f`-fold in any model in which force scales with
#   soil weight, which is what both of ours do ({glue:text}`dem_area_ratio:.1f`× at
#   {glue:text}`dem_draft_ratio:.3f` in the DEM). The paper's ratios would need tools that
#   are not geometrically similar, or cohesion dominating weight, and it gives neither the
#   geometry nor the cohesion it used.
# * **Draft per unit loosened soil.** The paper finds the narrow tool dearer per unit of soil
#   loosened; both our models find it cheaper (ratio {glue:text}`dem_per_area_ratio:.2f`).
#   Its practical conclusion survives either way: the shallow-narrow pass is worth it because
#   only a small loosened zone is needed, not because loosening is cheap per square metre.
# * **The bracket and D497.** Like the paper we find the blunt DEM blade above and the
#   cohesionless slender wedge below. The paper's phrase that the
#   {glue:text}`depth_40_cm:.0f`-cm wedge is "consistent with" the D497 P50 of
#   {glue:text}`d497_kn:.1f` kN compares a subsoiling depth with the 15-cm reference
#   operation (D-39); the field-cohesion curve meets {glue:text}`d497_kn:.1f` kN at {glue:text}`crossing_cm:.0f` cm,
#   which says the two are of the same order, not that they describe the same pass.
#
# Every claim of the chapter is listed in the {ref}`audit <ch-audit>`.

# %% tags=["hide-input"]
report.headline(
    {
        "n_particles": bed.n_particles,
        "bulk_density_kg_per_m3": bed.bulk_density_kg_per_m3,
        "dem_draft_sn_n": sn["dem_draft_n"],
        "dem_draft_mid_n": mid.loc[cfg.friction],
        "dem_draft_dw_n": dw["dem_draft_n"],
        "wedge_lower_sn_n": sn["wedge_draft_n"],
        "wedge_lower_dw_n": dw["wedge_draft_n"],
        "wedge_field_40cm_kn": wedge_40_n / 1e3,
        "crossing_depth_cm": 100 * crossing_m,
        "dem_area_ratio": tilth["dem_area_ratio"],
        "dem_draft_ratio": tilth["dem_draft_ratio"],
        "dem_per_area_ratio": tilth["dem_per_area_ratio"],
        "wedge_area_ratio": tilth["wedge_area_ratio"],
        "wedge_draft_ratio": tilth["wedge_draft_ratio"],
        "n_trend_gates_ok": sum(gates.values()),
    }
)

# %% tags=["remove-cell"]
# Reference-value checks against the paper (skipped when a study changes any setting).
if check_reference:
    assert all(gates.values()), f"D-39 trend gates failed: {gates}"
    from ctlib.audit import assert_reproduced

    assert_reproduced(audit_dem.claim_checks())
