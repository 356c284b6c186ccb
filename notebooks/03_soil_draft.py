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
# (ch-soil)=
# # Soil draft and the co-designed implement library
#
# The carriage can only pull what the cable, the winch and above all the Anchor can hold. A
# tractor implement is sized for the hitch of a heavy tractor at tractor speeds, so hitching one
# to the cable would ask for forces the Anchor cannot resist. The study therefore redesigns each
# implement for the cable robot: narrower, slower, a little shallower and, for a few light tools,
# on a lighter frame. This chapter asks three questions. How much draft does each co-designed tool
# need compared with the tractor tool it replaces? Where does the saving come from? And which
# tools can a nine-auger Anchor hold in loose sand, which only in firmer soil?
#
# Every draft below comes from the ASABE D497.7 draft equation evaluated by `ctlib.soil`, sampled
# over speed, depth and soil moisture with a fixed seed.

# %% tags=["parameters"]
# papermill overrides these; the paper's values are checked only at the defaults.
overrides = {}
check_reference = True
texture = "medium"
texture_mode = "category"
moisture_model = "quadratic"
seed = 0xCAB1E
n_samples = 5000

# %% tags=["hide-input"]
import numpy as np
import pandas as pd
from matplotlib.patches import Patch

from ctlib import params, plotting, soil
from ctlib.audit import soil as audit_soil
from ctlib.book import report
from ctlib.physics import AUGER_SAFETY_FACTOR, augers_required

plotting.apply_style()
pd.set_option("display.max_colwidth", None)
p = params.reference(**overrides)
options = {
    "n": n_samples,
    "texture": texture,
    "texture_mode": texture_mode,
    "moisture_model": moisture_model,
}
check_reference = (
    check_reference
    and not p.overrides()
    and (texture, texture_mode, moisture_model, seed, n_samples)
    == ("medium", "category", "quadratic", soil.DRAFT_SEED, soil.DEFAULT_SAMPLES)
)

cod = soil.codesigned()
conv = soil.conventional()
library = soil.library_table(seed, **options)
summary = soil.library_summary(library)
violin_samples = soil.sample_drafts("violin", seed=seed, **options)
violin = violin_samples.percentiles("codesigned")
stated = soil.draft_percentiles("stated", seed, **options)
zones = soil.anchor_feasibility(violin)
conv_magnum = pd.Series(
    augers_required(library["conventional_p50_n"].to_numpy(), soil.CAPACITIES_N["magnum"]),
    index=library.index,
)

RIPPER, CHISEL, SWEEP = "narrow_ripper_1shank", "narrow_chisel_4tool", "narrow_sweep_1p5m"
PLANTER, HOE, DISK = "codesign_planter_4row", "codesign_rotary_hoe_2m", "narrow_disk_1p5m"
CULTIVATOR, DRILL = "narrow_cultivator_6tool", "codesign_drill_12row"
khand_n = soil.CAPACITIES_N["khand"]
magnum_n = soil.CAPACITIES_N["magnum"]
sf = AUGER_SAFETY_FACTOR
env = {
    "khand": soil.envelope_n(khand_n),
    "magnum": soil.envelope_n(magnum_n),
    "khand_sf": soil.envelope_n(khand_n, safety_factor=sf),
    "magnum_sf": soil.envelope_n(magnum_n, safety_factor=sf),
}

speed_kmh = np.linspace(0.5, 12, 60)
SPEED_POINTS_KMH = (2.0, 8.0)  # the paper's slow and fast comparison points (fig:f5)
LEVER_SLOW_KMH, LEVER_FAST_KMH = (1.5, 2.5), (5.0, 9.0)  # speed windows of the speed lever
DEPTH_FACTOR = 0.85  # the depth lever of sec:codesign
MOLDBOARD_SPEED_KMH, MOLDBOARD_DEPTH_CM = 8.0, 15.0  # the D497.7 worked example
boxes = soil.SAMPLERS
cod_v_lo = boxes["library"]["codesigned"].speed_kmh[0]
cod_window = boxes["library"]["codesigned"].speed_kmh
conv_window = boxes["library"]["conventional"].speed_kmh
# Paper values quoted in the comparison that are not rows of the claims ledger.
PAPER_QUOTES = {
    "sweep_p50_kn": 5.2,
    "ripper_p90_kn": 3.8,
    "cultivator_augers": 5,
    "kheiralla": "±10 %",
}
curves = {
    i: soil.draft_n(i, speed_kmh, texture=texture, texture_mode=texture_mode)
    for i in (PLANTER, CHISEL, RIPPER)
}
ripper_2, ripper_8 = soil.draft_n(
    RIPPER, np.array(SPEED_POINTS_KMH), texture=texture, texture_mode=texture_mode
)
chisel_1, chisel_8 = soil.draft_n(
    CHISEL, np.array([cod_v_lo, SPEED_POINTS_KMH[1]]), texture=texture, texture_mode=texture_mode
)
planter_flat = float(curves[PLANTER][0])
speed_tools = [i for i in cod.index if cod.loc[i, "b"] > 0 or cod.loc[i, "c"] > 0]
speed_lever = pd.Series(
    {i: soil.speed_term_reduction(i, LEVER_SLOW_KMH, LEVER_FAST_KMH) for i in speed_tools}
)
depth_lever = 1 - soil.draft_n(SWEEP, 2.0, DEPTH_FACTOR * 10.0) / soil.draft_n(SWEEP, 2.0, 10.0)

moldboard = soil.implement("moldboard_plow")
moldboard_n_per_m = float(
    soil.draft_n("moldboard_plow", MOLDBOARD_SPEED_KMH, MOLDBOARD_DEPTH_CM, texture="fine")
    / moldboard["width_count"]
)
ripper_conv = conv.loc[cod.loc[RIPPER, "partner"]]
feasible = list(zones.index[zones["zone"] == soil.ZONES[0]])
restricted = list(zones.index[zones["zone"] == soil.ZONES[1]])
label = cod["label"]
paper = {c.claim_id: c.paper for c in audit_soil.claim_checks()}
p50_dev_n = [
    abs(library.loc[i, col] - ref)
    for i, (conv_ref, cod_ref, _) in audit_soil.PAPER_LIBRARY.items()
    for col, ref in (("conventional_p50_n", conv_ref), ("p50_n", cod_ref))
]

report.glue_many(
    {
        "n_samples": n_samples,
        "n_codesigned": len(cod),
        "n_conventional": len(conv),
        "median_ratio": summary["median_ratio"],
        "median_reduction_pct": summary["median_reduction_pct"],
        "median_cod_p50_n": summary["median_codesigned_p50_n"],
        "median_conv_p50_kn": summary["median_conventional_p50_n"] / 1e3,
        "median_factor": summary["median_factor"],
        "ratio_min": library["ratio"].min(),
        "ratio_max": library["ratio"].max(),
        "ratio_ripper": library.loc[RIPPER, "ratio"],
        "ratio_sprayer": library.loc["codesign_sprayer_1m", "ratio"],
        "planter_conv_kn": library.loc[PLANTER, "conventional_p50_n"] / 1e3,
        "planter_cod_kn": library.loc[PLANTER, "p50_n"] / 1e3,
        "planter_factor": library.loc[PLANTER, "conventional_p50_n"]
        / library.loc[PLANTER, "p50_n"],
        "fm_min": float(soil.moisture_factor(0.20)),
        "fm_max": float(soil.moisture_factor(0.28)),
        "fi_primary": soil.texture_factor(RIPPER, texture, texture_mode),
        "fi_seeding": soil.texture_factor(PLANTER, texture, texture_mode),
        "seeding_row_factor": library.loc[PLANTER, "p50_n"]
        / (cod.loc[PLANTER, "a"] * cod.loc[PLANTER, "width_count"]),
        "ripper_depth_cm": cod.loc[RIPPER, "typical_depth_cm"],
        "subsoiler_depth_cm": ripper_conv["typical_depth_cm"],
        "speed_lever_linear_pct": 100 * speed_lever.min(),
        "speed_lever_quadratic_pct": 100 * speed_lever.max(),
        "speed_lever_median_pct": 100 * speed_lever.median(),
        "moldboard_n_per_m": moldboard_n_per_m,
        "sweep_p50_kn": violin.loc[SWEEP, "p50_n"] / 1e3,
        "sweep_p90_kn": violin.loc[SWEEP, "p90_n"] / 1e3,
        "ripper_p50_violin_kn": violin.loc[RIPPER, "p50_n"] / 1e3,
        "ripper_p90_violin_kn": violin.loc[RIPPER, "p90_n"] / 1e3,
        "hoe_p50_kn": violin.loc[HOE, "p50_n"] / 1e3,
        "disk_p50_kn": violin.loc[DISK, "p50_n"] / 1e3,
        "cultivator_p50_n": violin.loc[CULTIVATOR, "p50_n"],
        "cultivator_augers": zones.loc[CULTIVATOR, "augers_khand_p50"],
        "ripper_augers": zones.loc[RIPPER, "augers_khand_p50"],
        "ripper_augers_exact": sf * violin.loc[RIPPER, "p50_n"] / khand_n,
        "sweep_magnum_p90": zones.loc[SWEEP, "augers_magnum_p90"],
        "sweep_margin": env["magnum"] / violin.loc[SWEEP, "p90_n"],
        "n_feasible": len(feasible),
        "n_restricted": len(restricted),
        "khand_n": khand_n,
        "magnum_n": magnum_n,
        "khand_kn": env["khand"] / 1e3,
        "magnum_kn": env["magnum"] / 1e3,
        "khand_sf_kn": env["khand_sf"] / 1e3,
        "magnum_sf_kn": env["magnum_sf"] / 1e3,
        "auger_sf": sf,
        "conv_chisel_kn": library.loc[CHISEL, "conventional_p50_n"] / 1e3,
        "conv_sweep_kn": library.loc[SWEEP, "conventional_p50_n"] / 1e3,
        "conv_chisel_magnum": conv_magnum[CHISEL],
        "conv_sweep_magnum": conv_magnum[SWEEP],
        "ripper_augers_p90": zones.loc[RIPPER, "augers_khand_p90"],
        "ripper_2_kn": ripper_2 / 1e3,
        "ripper_8_kn": ripper_8 / 1e3,
        "ripper_saving_pct": 100 * (1 - ripper_2 / ripper_8),
        "chisel_1_n": chisel_1,
        "chisel_8_n": chisel_8,
        "planter_flat_n": planter_flat,
        "ripper_c_over_a": cod.loc[RIPPER, "c"] / cod.loc[RIPPER, "a"],
        "stated_ripper_n": stated.loc[RIPPER, "p50_n"],
        "stated_sweep_n": stated.loc[SWEEP, "p50_n"],
        "ref_draft_n": p.draft_n,
        "theta_ref_pct": 100 * soil.REFERENCE_THETA,
        "theta_lo_pct": 100 * boxes["library"]["codesigned"].theta[0],
        "theta_hi_pct": 100 * boxes["library"]["codesigned"].theta[1],
        "cod_v_lo": cod_v_lo,
        "cod_v_hi": boxes["library"]["codesigned"].speed_kmh[1],
        "cod_dt": boxes["library"]["codesigned"].depth_halfwidth_cm,
        "conv_v_lo": boxes["library"]["conventional"].speed_kmh[0],
        "conv_v_hi": boxes["library"]["conventional"].speed_kmh[1],
        "conv_dt": boxes["library"]["conventional"].depth_halfwidth_cm,
        "violin_dt": boxes["violin"]["codesigned"].depth_halfwidth_cm,
        "stated_v_lo": boxes["stated"]["codesigned"].speed_kmh[0],
        "stated_v_hi": boxes["stated"]["codesigned"].speed_kmh[1],
        "stated_dt": boxes["stated"]["codesigned"].depth_halfwidth_cm,
        "mb_speed_kmh": MOLDBOARD_SPEED_KMH,
        "mb_depth_cm": MOLDBOARD_DEPTH_CM,
        "depth_factor": DEPTH_FACTOR,
        "depth_lever_pct": 100 * float(depth_lever),
        "slow_lo": LEVER_SLOW_KMH[0],
        "slow_hi": LEVER_SLOW_KMH[1],
        "fast_lo": LEVER_FAST_KMH[0],
        "fast_hi": LEVER_FAST_KMH[1],
        "slow_point": SPEED_POINTS_KMH[0],
        "fast_point": SPEED_POINTS_KMH[1],
        "chisel_lo_kmh": cod_v_lo,
        "disk_depth_cut_cm": conv.loc[cod.loc[DISK, "partner"], "typical_depth_cm"]
        - cod.loc[DISK, "typical_depth_cm"],
        "paper_speed_lever": paper["lib_speed_lever"],
        "paper_ripper_2": paper["drf_ripper_2kmh"],
        "paper_ripper_8": paper["drf_ripper_8kmh"],
        "paper_ripper_saving": paper["drf_ripper_speed_saving"],
        "n_p50": len(p50_dev_n),
        "max_p50_dev_n": max(p50_dev_n),
        "speed_max_kmh": p.speed_max_kmh,
    }
)

# %% [markdown]
# ## The draft model
#
# D497.7 writes the pull an implement needs as a product of a speed polynomial, a size and a soil
# term (the paper's eq:d497, extended by a moisture factor):
#
# $$D = F_i \, F_m(\theta)\,\left(A + B\,v + C\,v^2\right) W\,T .$$
#
# Here $v$ is the field speed in km/h, $W$ the implement size in its own unit (metres of width,
# tools, rows or shanks), $T$ the working depth in cm for tools whose draft scales with depth (for
# seeders, hoes, sprayers and mowers $T \equiv 1$), and $(A, B, C)$ the machine coefficients of
# the standard. $F_i$ is a soil-texture factor: the book uses the medium texture,
# {glue:text}`fi_primary:.2f` for primary tillage and {glue:text}`fi_seeding:.2f` for seeding. The
# paper samples soil moisture $\theta$ but does not say how it enters the equation; we use the
# original study's factor $F_m = 1 + 0.5\,\big((\theta - 0.20)/0.20\big)^2$, which is
# {glue:text}`fm_min:.2f` at {glue:text}`theta_ref_pct:.0f` % moisture and {glue:text}`fm_max:.2f`
# at both ends of the sampled {glue:text}`theta_lo_pct:.0f`–{glue:text}`theta_hi_pct:.0f` % range
# (spec decision D-43). It is small, but it explains why the planter and drill come out at
# {glue:text}`seeding_row_factor:.3f` of their nominal per-row draft.
#
# As a check of the implementation, the moldboard plough of the standard at
# {glue:text}`mb_speed_kmh:.0f` km/h and {glue:text}`mb_depth_cm:.0f` cm in fine soil gives
# {glue:text}`moldboard_n_per_m:,.0f` N per metre of width, the closed form
# $1.0 \times (652 + 5.1 \cdot 8^2) \times 15$ of the D497.7 coefficients.
#
# ### Two libraries
#
# The {glue:text}`n_conventional` conventional implements carry the standard's coefficients
# (with the two departures of the original study that the paper's numbers need: a quadratic
# instead of a linear speed term for the sweep plough, and primary-tillage coefficients for the
# tandem disk; decision D-42). Each of the {glue:text}`n_codesigned` co-designed tools derives
# from one of them:

# %% tags=["hide-input"]
lib_view = cod[
    ["label", "operation", "a", "b", "c", "width_count", "width_unit", "typical_depth_cm"]
].copy()
lib_view["partner"] = conv.loc[cod["partner"], "label"].to_numpy()
lib_view["partner A"] = conv.loc[cod["partner"], "a"].to_numpy()
lib_view["partner width"] = [
    f"{w:g} {u}"
    for w, u in zip(
        conv.loc[cod["partner"], "width_count"], conv.loc[cod["partner"], "width_unit"], strict=True
    )
]
lib_view["partner T*"] = conv.loc[cod["partner"], "typical_depth_cm"].to_numpy()
lib_view["width"] = [
    f"{w:g} {u}" for w, u in zip(cod["width_count"], cod["width_unit"], strict=True)
]
lib_view = lib_view.set_index("label")[
    [
        "operation",
        "a",
        "b",
        "c",
        "width",
        "typical_depth_cm",
        "partner",
        "partner A",
        "partner width",
        "partner T*",
    ]
]
lib_view.index.name = "co-designed implement"


def depth_fmt(x):
    return "–" if pd.isna(x) else f"{x:g}"


report.format_table(
    lib_view.rename(
        columns={
            "a": "A",
            "b": "B",
            "c": "C",
            "typical_depth_cm": "T* [cm]",
            "partner T*": "partner T* [cm]",
        }
    ),
    {
        "A": "{:g}",
        "B": "{:g}",
        "C": "{:g}",
        "partner A": "{:g}",
        "T* [cm]": depth_fmt,
        "partner T* [cm]": depth_fmt,
    },
)

# %% [markdown]
# The table shows where the saving can come from. The five depth-working tools keep their parent's
# coefficients exactly: the saving is a matter of size (fewer tools, a narrower frame), speed and
# depth. The planter and drill keep their row units and lose half of them. Only the rotary hoe,
# the sprayer and the mower get a smaller constant term $A$, from a frame that no longer has to
# survive tractor hitch loads.
#
# ## The co-designed library against the tractor library
#
# Each pair is compared at its own operating point. The co-designed tool is sampled at
# {glue:text}`cod_v_lo:g`–{glue:text}`cod_v_hi:g` km/h and within {glue:text}`cod_dt:.0f` cm of
# its typical depth, the tractor tool at {glue:text}`conv_v_lo:g`–{glue:text}`conv_v_hi:g` km/h
# and within {glue:text}`conv_dt:.0f` cm of its own, soil moisture between
# {glue:text}`theta_lo_pct:.0f` and {glue:text}`theta_hi_pct:.0f` % for both,
# {glue:text}`n_samples` draws each from one seeded generator (decision D-07 explains why these,
# and not the ranges the paper's text states, are the settings behind the paper's table).

# %% tags=["hide-input"]
lib_table = library[
    [
        "operation",
        "conventional",
        "conventional_p50_n",
        "codesigned",
        "p10_n",
        "p50_n",
        "p90_n",
        "ratio",
    ]
].rename(
    columns={
        "conventional": "conventional implement",
        "conventional_p50_n": "conv. P50 [N]",
        "codesigned": "co-designed implement",
        "p10_n": "codes. P10 [N]",
        "p50_n": "codes. P50 [N]",
        "p90_n": "codes. P90 [N]",
        "ratio": "ratio",
    }
)
lib_fmt = report.format_table(
    lib_table,
    {
        "conv. P50 [N]": "{:,.0f}",
        "codes. P10 [N]": "{:,.0f}",
        "codes. P50 [N]": "{:,.0f}",
        "codes. P90 [N]": "{:,.0f}",
        "ratio": "{:.2f}×",
    },
)
lib_fmt.loc["median of the ten"] = [
    "",
    "",
    f"{summary['median_conventional_p50_n']:,.0f}",
    "",
    "",
    f"{summary['median_codesigned_p50_n']:,.0f}",
    "",
    f"{summary['median_ratio']:.2f}×",
]
lib_fmt.index = pd.Index([*library["operation"], "median of the ten"], name="operation")
lib_fmt.drop(columns="operation")

# %% [markdown]
# Across the ten operations the co-designed tool needs a median **{glue:text}`median_ratio:.2f`×**
# the draft of the tool it replaces, {glue:text}`median_reduction_pct:.0f` % less. The spread is
# wide: from {glue:text}`ratio_min:.2f`× for the ripper, which replaces a
# {glue:text}`subsoiler_depth_cm:.0f` cm subsoiler pass, to {glue:text}`ratio_max:.2f`× for the
# sprayer, whose draft is only rolling resistance. The median co-designed P50 is
# {glue:text}`median_cod_p50_n:,.0f` N against {glue:text}`median_conv_p50_kn:.2f` kN for the
# tractor library, a factor of {glue:text}`median_factor:.2f`. The planter the paper uses as its
# example drops from {glue:text}`planter_conv_kn:.2f` kN to {glue:text}`planter_cod_kn:.2f` kN
# (factor {glue:text}`planter_factor:.2f`): half the rows, and the planter draft does not depend
# on speed.
#
# ### Three levers, and what they cost agronomically
#
# The equation is linear in $W$ and $T$, so a narrower or shallower tool saves in proportion:
# working at {glue:text}`depth_factor:.2f` of a depth takes {glue:text}`depth_lever_pct:.0f` % off
# the draft. Speed acts through the $Bv + Cv^2$ part only. Averaged over the two speed windows
# ({glue:text}`slow_lo:g`–{glue:text}`slow_hi:g` km/h against
# {glue:text}`fast_lo:g`–{glue:text}`fast_hi:g` km/h), that part falls by
# {glue:text}`speed_lever_linear_pct:.0f` % for a tool with a linear term and by
# {glue:text}`speed_lever_quadratic_pct:.0f` % for one with a quadratic term; the paper's "roughly
# {glue:text}`paper_speed_lever:.0f` %" lies just below the linear case. For the heavy tools the
# constant $A$ dominates, so the speed lever alone buys less than these percentages suggest.
#
# Two of the three levers are changes of operating point, not of the tool. A shallow ripper pass
# is not a deep subsoiler pass ({glue:text}`ripper_depth_cm:.0f` cm instead of
# {glue:text}`subsoiler_depth_cm:.0f` cm), which is why the study books one more primary-tillage
# pass a season, and halving the rows of a planter halves both its draft and the area it sows per
# pass. The paper's own verdict for each operation:

# %% tags=["hide-input"]
agro = soil.agronomic_table()
agro.index = pd.Index(agro["operation"], name="operation (conventional → co-designed)")
agro[["reduction_source", "equivalence"]].rename(
    columns={
        "reduction_source": "source of the draft reduction",
        "equivalence": "agronomic equivalence",
    }
)

# %% [markdown]
# Two entries do not match the coefficients. The narrow disk is credited with a "lighter frame",
# but its $A$ is that of the tandem disk; its saving is width and
# {glue:text}`disk_depth_cut_cm:.0f` cm of depth. And the chisel's "tool count" and the sweep's
# "width" are the same lever, $W$, in different units.
#
# ## Draft distributions at the cable robot's operating point
#
# For the anchor question the co-designed library is sampled once more, alone, at
# {glue:text}`cod_v_lo:g`–{glue:text}`cod_v_hi:g` km/h but with the depth spread to
# ±{glue:text}`violin_dt:.0f` cm around each tool's typical depth (the paper's fig:f4 run). The
# distributions are set against the two nine-auger Anchor envelopes of the physics chapter:
# {glue:text}`khand_kn:.1f` kN for loose sand ({glue:text}`khand_n:.0f` N per auger, Khand et al.)
# and {glue:text}`magnum_kn:.0f` kN for medium-dense sand
# ({glue:text}`magnum_n:,.0f` N per auger, Magnum Piering). With the working factor
# {glue:text}`auger_sf:.2f` on the load the allowable loads are {glue:text}`khand_sf_kn:.2f` kN
# and {glue:text}`magnum_sf_kn:.2f` kN (dotted lines).

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Draft of the ten co-designed implements at 1–2.5 km/h (5000 seeded samples each; violins with P10–P90 bars and the P50 dot). Dashed red: nine Khand augers in loose sand (3.6 kN); solid blue: nine Magnum augers in medium-dense sand (18 kN); dotted: the same envelopes divided by the 1.15 working factor. Green tools need at most nine loose-sand augers at their P50; blue ones, right of the dotted red line, need the firmer soil (shaded band); every tool, even at its P90, stays far left of the Magnum envelope.", "name": "fig-soil-draft-violins"}}
order = list(violin.sort_values("p50_n").index)
pos = np.arange(len(order))
fig, ax = plotting.figure("wide", figsize=(9.0, 5.2))
ax.axvspan(
    env["khand"] / 1e3,
    env["magnum"] / 1e3,
    color=plotting.COLORS["pv"],
    alpha=0.15,
    lw=0,
    label="loose-sand-restricted zone",
)
parts = ax.violinplot(
    [violin_samples.draft(i) / 1e3 for i in order],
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
    pos, violin.loc[order, "p10_n"] / 1e3, violin.loc[order, "p90_n"] / 1e3, color="black", lw=1.2
)
ax.plot(violin.loc[order, "p50_n"] / 1e3, pos, "o", color="black", ms=4, label="P50 (bar: P10–P90)")
for y, imp in zip(pos, order, strict=True):
    plotting.annotate_value(
        ax,
        violin_samples.draft(imp).max() / 1e3,
        y,
        f"{violin.loc[imp, 'p50_n'] / 1e3:.2f} kN",
        xytext=(6, -3),
        bbox={"fc": "white", "ec": "none", "alpha": 0.7, "pad": 0.5},
    )
ax.axvline(
    env["khand"] / 1e3,
    color=plotting.COLORS["khand"],
    ls="--",
    label=f"9 × {khand_n:.0f} N (Khand, loose sand)",
)
ax.axvline(
    env["magnum"] / 1e3,
    color=plotting.COLORS["magnum"],
    ls="-",
    label=f"9 × {magnum_n:,.0f} N (Magnum, medium-dense)",
)
ax.axvline(env["khand_sf"] / 1e3, color=plotting.COLORS["khand"], ls=":")
ax.axvline(
    env["magnum_sf"] / 1e3,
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
_ = ax.legend(handles=zone_keys + handles, loc="lower right")
# %% [markdown]
# The heaviest co-designed operation is the narrow sweep, P50 {glue:text}`sweep_p50_kn:.2f` kN and
# P90 {glue:text}`sweep_p90_kn:.2f` kN; even its P90 leaves a margin of
# {glue:text}`sweep_margin:.2f`× to the medium-dense envelope. The lightest tool that does real
# work in the soil is the rotary hoe at {glue:text}`hoe_p50_kn:.2f` kN.
#
# ## Which tools the Anchor holds
#
# The Anchor has nine augers. The number an implement needs is the physics chapter's
# $n = \max(1, \lceil 1.15\,D / c\rceil)$ with the draft $D$ as the load and $c$ the per-auger
# capacity; counting augers rather than comparing a draft with a line makes the working factor
# visible. A tool is *loose-sand feasible* when nine Khand augers hold its P50
# (decision D-10):

# %% tags=["hide-input"]
anchor_view = pd.DataFrame(
    {
        "P50 [N]": violin["p50_n"],
        "P90 [N]": violin["p90_n"],
        "augers, loose sand (P50 / P90)": [
            f"{a} / {b}"
            for a, b in zip(zones["augers_khand_p50"], zones["augers_khand_p90"], strict=True)
        ],
        "augers, medium-dense (P50 / P90)": [
            f"{a} / {b}"
            for a, b in zip(zones["augers_magnum_p50"], zones["augers_magnum_p90"], strict=True)
        ],
        "zone": zones["zone"],
    }
).loc[order]
anchor_view.index = pd.Index([label[i] for i in order], name="co-designed implement")
report.format_table(anchor_view, {"P50 [N]": "{:,.0f}", "P90 [N]": "{:,.0f}"})

# %% [markdown]
# {glue:text}`n_feasible` of the ten tools can work in loose sand: the mower, sprayer, rotary hoe,
# planter and cultivator comfortably, the ripper only just (its P50 needs
# {glue:text}`ripper_augers_exact:.2f` augers, rounded up to {glue:text}`ripper_augers`: the whole
# Anchor). The other {glue:text}`n_restricted` (narrow disk, narrow chisel, drill, narrow sweep)
# need the medium-dense reference; on it every co-designed tool fits with room to spare, the sweep
# needing {glue:text}`sweep_magnum_p90` augers at its P90. The ripper is feasible in loose sand
# only at its median: at its P90 it would need {glue:text}`ripper_augers_p90` Khand augers, so in
# loose sand a stiff patch of a ripper pass overloads the Anchor.
#
# The tractor tools show why the library is needed at all: the conventional chisel plough
# ({glue:text}`conv_chisel_kn:.1f` kN) and sweep plough ({glue:text}`conv_sweep_kn:.1f` kN)
# would need {glue:text}`conv_chisel_magnum` and {glue:text}`conv_sweep_magnum` Magnum augers at
# their P50: the whole Anchor, even in firm soil, for a median pass.
#
# ## Speed dependence
#
# The three regimes of the equation are visible in three tools at their typical depth and
# {glue:text}`theta_ref_pct:.0f` % moisture: the planter ($B = C = 0$) pulls a constant
# {glue:text}`planter_flat_n:,.0f` N at any speed, the narrow chisel ($C = 0$) grows linearly from
# {glue:text}`chisel_1_n:,.0f` N at {glue:text}`chisel_lo_kmh:g` km/h to
# {glue:text}`chisel_8_n:,.0f` N at {glue:text}`fast_point:g` km/h, and the narrow ripper
# ($B = 0$, $C > 0$) grows with the square of speed.

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Draft against field speed at the typical depth and 20 % moisture for the three coefficient regimes of D497.7. Green: the cable robot's 1–2.5 km/h window; grey: the tractor's 5–9 km/h. Filled dots: the narrow ripper at 2 and 8 km/h from its coefficients; open circles: the values the paper quotes for the same points, which the coefficients do not give (decision D-08).", "name": "fig-soil-speed"}}
fig, ax = plotting.figure()
ax.axvspan(
    *cod_window,
    color=plotting.COLORS["cabletract"],
    alpha=0.15,
    lw=0,
    label=f"cable robot {cod_window[0]:g}–{cod_window[1]:g} km/h",
)
ax.axvspan(
    *conv_window,
    color=plotting.COLORS["limit"],
    alpha=0.15,
    lw=0,
    label=f"tractor {conv_window[0]:g}–{conv_window[1]:g} km/h",
)
styles = {
    PLANTER: (plotting.COLORS["pv"], "planter 4-row (flat)"),
    CHISEL: (plotting.COLORS["main_unit"], "narrow chisel 4-tool (linear)"),
    RIPPER: (plotting.COLORS["electric"], "narrow ripper 1-shank (quadratic)"),
}
for imp, (color, name) in styles.items():
    ax.plot(speed_kmh, curves[imp] / 1e3, color=color, label=name)
ax.plot(SPEED_POINTS_KMH, [ripper_2 / 1e3, ripper_8 / 1e3], "o", color=plotting.COLORS["electric"])
ax.plot(
    SPEED_POINTS_KMH,
    [paper["drf_ripper_2kmh"], paper["drf_ripper_8kmh"]],
    "o",
    mfc="none",
    color=plotting.COLORS["reference"],
    label="paper's ripper values",
)
plotting.annotate_value(
    ax, SPEED_POINTS_KMH[1], ripper_8 / 1e3, f"{ripper_8 / 1e3:.2f} kN", xytext=(6, -10)
)
plotting.annotate_value(
    ax, SPEED_POINTS_KMH[0], ripper_2 / 1e3, f"{ripper_2 / 1e3:.2f} kN", xytext=(-10, 8)
)
plotting.mark_reference(ax, p.speed_ref_kmh, p.draft_n / 1e3, "reference")
ax.set_xlim(0, 12.2)
ax.set_ylim(0, None)
plotting.label(ax, "Field speed $v$ [km/h]", "Draft [kN]")
_ = ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=2)
# %% [markdown]
# Going from {glue:text}`fast_point:g` to {glue:text}`slow_point:g` km/h lowers the ripper's draft
# from {glue:text}`ripper_8_kn:.2f` kN to {glue:text}`ripper_2_kn:.2f` kN,
# {glue:text}`ripper_saving_pct:.1f` % less, and at a fixed width the energy per decare falls by
# the same fraction. The star is the screening model's reference, {glue:text}`ref_draft_n:,.0f` N
# at its nominal speed. Slow work is thus a genuine saving, but for a tool dominated by its
# constant term it is a modest one; the bigger levers are width and depth.
#
# ## What it means
#
# Re-sizing the implements for the cable strip cuts the draft by about
# {glue:text}`median_reduction_pct:.0f` % in the median, mostly because the tools are narrower,
# shallower and slower rather than intrinsically lighter. That is enough for half the operation
# calendar to run on a nine-auger Anchor in the worst soil considered, and for all of it in
# medium-dense soil. The price is agronomic and logistic: deep loosening becomes two shallow
# passes, and the farm needs the whole implement set, since tractor tools cannot be hitched to the
# cable.
#
# ## Comparison with the paper
#
# All {glue:text}`n_p50` P50s of the paper's library table are reproduced (the largest difference
# from a printed value is {glue:text}`max_p50_dev_n:.2f` N, rounding), as are the ratios, the
# median ratio and the medians. The table below sets our values beside the paper's where the
# chapter departs from it or where a choice had to be made.

# %% tags=["hide-input"]
cmp = pd.DataFrame(
    [
        [
            "median ratio co-designed / conventional [-]",
            summary["median_ratio"],
            paper["lib_median_ratio"],
            "reproduced",
        ],
        [
            "median co-designed P50 [N]",
            summary["median_codesigned_p50_n"],
            paper["lib_codes_median_p50"],
            "reproduced",
        ],
        [
            "narrow sweep P50 / P90 [kN] (fig:f4 run)",
            f"{violin.loc[SWEEP, 'p50_n'] / 1e3:.2f} / {violin.loc[SWEEP, 'p90_n'] / 1e3:.2f}",
            f"{PAPER_QUOTES['sweep_p50_kn']:g} / {paper['drf_sweep_p50_p90']:g}",
            "reproduced",
        ],
        [
            "ripper P90 [kN] (fig:f4 run)",
            violin.loc[RIPPER, "p90_n"] / 1e3,
            PAPER_QUOTES["ripper_p90_kn"],
            "reproduced",
        ],
        [
            "cultivator augers, loose sand [-]",
            zones.loc[CULTIVATOR, "augers_khand_p50"],
            PAPER_QUOTES["cultivator_augers"],
            "count formula (D-09)",
        ],
        [
            f"ripper draft {SPEED_POINTS_KMH[0]:g} → {SPEED_POINTS_KMH[1]:g} km/h [kN]",
            f"{ripper_2 / 1e3:.2f} → {ripper_8 / 1e3:.2f}",
            f"{paper['drf_ripper_2kmh']:.2f} → {paper['drf_ripper_8kmh']:.2f}",
            "diverges (D-08)",
        ],
        [
            f"ripper saving {SPEED_POINTS_KMH[1]:g} → {SPEED_POINTS_KMH[0]:g} km/h [%]",
            100 * (1 - ripper_2 / ripper_8),
            paper["drf_ripper_speed_saving"],
            "diverges (D-08)",
        ],
        [
            "speed lever, speed-dependent term [%]",
            f"{100 * speed_lever.min():.0f}–{100 * speed_lever.max():.0f}",
            f"≈{paper['lib_speed_lever']:g}",
            "reproduced (median within ±15 pp)",
        ],
        [
            "P50 with the stated sampler, ripper / sweep [N]",
            f"{stated.loc[RIPPER, 'p50_n']:,.0f} / {stated.loc[SWEEP, 'p50_n']:,.0f}",
            f"{paper['lib_subsoiler_codes_p50']:,.0f} / {paper['lib_sweep_codes_p50']:,.0f}",
            "not used (D-07)",
        ],
        [
            "agreement with Kheiralla et al. field data",
            "–",
            PAPER_QUOTES["kheiralla"],
            "not reproduced (D-48)",
        ],
    ],
    columns=["quantity", "ours", "paper", "status"],
).set_index("quantity")
cmp["ours"] = [f"{v:,.4g}" if isinstance(v, float) else str(v) for v in cmp["ours"]]
cmp["paper"] = [f"{v:,.4g}" if isinstance(v, float) else str(v) for v in cmp["paper"]]
cmp

# %% [markdown]
# Where we differ, and why:
#
# * **Sampler ranges (D-07).** The paper's text samples
#   {glue:text}`stated_v_lo:g`–{glue:text}`stated_v_hi:g` km/h and ±{glue:text}`stated_dt:.0f` cm
#   for every tool. Those ranges do not give its table (ripper P50
#   {glue:text}`stated_ripper_n:,.0f` N, sweep {glue:text}`stated_sweep_n:,.0f` N). The table
#   comes from the two-library run described above, and the fig:f4 distributions from the
#   {glue:text}`cod_v_lo:g`–{glue:text}`cod_v_hi:g` km/h, ±{glue:text}`violin_dt:.0f` cm run its
#   caption names.
# * **Ripper speed curve (D-08).** The paper quotes {glue:text}`paper_ripper_2:.2f` kN at
#   {glue:text}`slow_point:g` km/h and {glue:text}`paper_ripper_8:.2f` kN at
#   {glue:text}`fast_point:g` km/h, a {glue:text}`paper_ripper_saving:.0f` % saving. The ripper's
#   own coefficients ($C/A$ = {glue:text}`ripper_c_over_a:.4f`) at its
#   {glue:text}`ripper_depth_cm:.0f` cm depth give {glue:text}`ripper_2_kn:.2f` and
#   {glue:text}`ripper_8_kn:.2f` kN, {glue:text}`ripper_saving_pct:.1f` %;
#   {glue:text}`paper_ripper_saving:.0f` % would need a speed term half as large again. No depth
#   or moisture reproduces both the curve and the ripper's Monte Carlo P50, so we keep the
#   coefficients and report the smaller saving.
# * **Auger counts (D-09, D-10).** The paper quotes five augers for the cultivator; the count
#   formula with its P50 of {glue:text}`cultivator_p50_n:,.0f` N gives
#   {glue:text}`cultivator_augers`. It also draws the narrow disk (P50
#   {glue:text}`disk_p50_kn:.2f` kN) left of the {glue:text}`khand_kn:.1f` kN line yet calls it
#   restricted: it is, once the working factor lowers the allowable load to
#   {glue:text}`khand_sf_kn:.2f` kN. Counting augers resolves both.
# * **Validation (D-48).** The moldboard check is against the closed form of the standard's
#   coefficients; the field data of Kheiralla et al. are not bundled, so that agreement is not
#   reproduced here.
#
# Every claim of the chapter is listed in the {ref}`audit <ch-audit>`.

# %% [markdown]
# ## Away from the reference
#
# The draft model at speeds, depths and moisture away from the co-designed operating points. These rows exist for the regression baseline: a formula error that vanishes at the
# reference point still changes them.

# %% tags=["hide-input"]
off_in = pd.DataFrame(
    {
        "implement": ["narrow_chisel_4tool", "codesign_planter_4row", "codesign_mower_1p5m"],
        "speed_kmh": [3.0, 6.0, 9.0],
        "theta": [0.12, 0.25, 0.32],
    }
)
report.off_reference_table(
    off_in,
    pd.DataFrame(
        {
            "draft_n": [
                float(soil.draft_n(i, s, theta=t)) for i, s, t in off_in.itertuples(index=False)
            ]
        }
    ),
)

# %% tags=["hide-input"]
report.headline(
    {
        "median_ratio": summary["median_ratio"],
        "median_codesigned_p50_n": summary["median_codesigned_p50_n"],
        "median_conventional_p50_n": summary["median_conventional_p50_n"],
        "ripper_p50_n": library.loc[RIPPER, "p50_n"],
        "subsoiler_p50_n": library.loc[RIPPER, "conventional_p50_n"],
        "sweep_p50_n": library.loc[SWEEP, "p50_n"],
        "sweep_plow_p50_n": library.loc[SWEEP, "conventional_p50_n"],
        "sweep_p90_violin_n": violin.loc[SWEEP, "p90_n"],
        "hoe_p50_violin_n": violin.loc[HOE, "p50_n"],
        "ripper_2kmh_n": ripper_2,
        "ripper_8kmh_n": ripper_8,
        "ripper_speed_saving_pct": 100 * (1 - ripper_2 / ripper_8),
        "n_loose_sand_feasible": len(feasible),
        "moldboard_n_per_m": moldboard_n_per_m,
    }
)

# %% tags=["remove-cell"]
# Reference-value checks against the paper (skipped when a study changes any setting).
if check_reference:
    from ctlib.audit import assert_reproduced

    assert_reproduced(audit_soil.claim_checks())
