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
# Every draft below comes from the ASABE D497.7 draft equation {cite:p}`asabe-d497` evaluated by `ctlib.soil`, sampled
# over speed, depth and soil moisture with a fixed seed.

# %% tags=["parameters", "remove-cell"]
# papermill overrides these; the paper's values are checked only at the defaults.
overrides = {}
check_reference = True
texture = "medium"
texture_mode = "category"
moisture_model = "quadratic"
seed = 0xCAB1E
n_samples = 5000

# %% tags=["hide-input"]
import pandas as pd

import ctlib.figures.soil  # noqa: F401 (loads figures.soil)
from ctlib import figures, params, plotting, soil
from ctlib.audit import soil as audit_soil
from ctlib.book import report

plotting.apply_style()
pd.set_option("display.max_colwidth", None)
p = params.reference(**overrides)
options = {
    "seed": seed,
    "n_samples": n_samples,
    "texture": texture,
    "texture_mode": texture_mode,
    "moisture_model": moisture_model,
}
check_reference = check_reference and not p.overrides() and options == soil.REFERENCE_OPTIONS
values = soil.summary(p, **options) | audit_soil.paper_values(**options)
report.glue_many(values)

# %% [markdown]
# ## The draft model
#
# D497.7 writes the pull an implement needs as a product of a speed polynomial, a size and a soil
# term; we extend it by a moisture factor $F_m$:
#
# $$D = F_i \, F_m(\theta)\,\left(A + B\,v + C\,v^2\right) W\,T .$$ (eq-d497)
#
# Here $v$ is the field speed in km/h, $W$ the implement size in its own unit (metres of width,
# tools, rows or shanks), $T$ the working depth in cm for tools whose draft scales with depth (for
# seeders, hoes, sprayers and mowers $T \equiv 1$), and $(A, B, C)$ the machine coefficients of
# the standard. $F_i$ is a soil-texture factor: the book uses the medium texture,
# {glue:text}`fi_primary_ratio:.2f` for primary tillage and {glue:text}`fi_seeding_ratio:.2f` for seeding. The
# paper samples soil moisture $\theta$ but does not say how it enters the equation; we use the
# original study's factor $F_m = 1 + 0.5\,\big((\theta - 0.20)/0.20\big)^2$, which is
# {glue:text}`fm_min_ratio:.2f` at {glue:text}`theta_ref_pct:.0f` % moisture and {glue:text}`fm_max_ratio:.2f`
# at both ends of the sampled {glue:text}`theta_lo_pct:.0f`–{glue:text}`theta_hi_pct:.0f` % range
# (spec decision D-43). It is small, but it explains why the planter and drill come out at
# {glue:text}`seeding_row_ratio:.3f` of their nominal per-row draft.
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
soil.implement_pairs_view()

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
# {glue:text}`cod_v_lo_kmh:g`–{glue:text}`cod_v_hi_kmh:g` km/h and within {glue:text}`cod_dt_cm:.0f` cm of
# its typical depth, the tractor tool at {glue:text}`conv_v_lo_kmh:g`–{glue:text}`conv_v_hi_kmh:g` km/h
# and within {glue:text}`conv_dt_cm:.0f` cm of its own, soil moisture between
# {glue:text}`theta_lo_pct:.0f` and {glue:text}`theta_hi_pct:.0f` % for both,
# {glue:text}`n_samples` draws each from one seeded generator (decision D-07 explains why these,
# and not the ranges the paper's text states, are the settings behind the paper's table).

# %% tags=["hide-input"]
soil.library_view(**options)

# %% [markdown]
# Across the ten operations the co-designed tool needs a median **{glue:text}`median_ratio:.2f`×**
# the draft of the tool it replaces, {glue:text}`median_reduction_pct:.0f` % less. The spread is
# wide: from {glue:text}`min_ratio:.2f`× for the ripper, which replaces a
# {glue:text}`subsoiler_depth_cm:.0f` cm subsoiler pass, to {glue:text}`max_ratio:.2f`× for the
# sprayer, whose draft is only rolling resistance. The median co-designed P50 is
# {glue:text}`median_cod_p50_n:,.0f` N against {glue:text}`median_conv_p50_kn:.2f` kN for the
# tractor library, a factor of {glue:text}`median_factor_ratio:.2f`. The planter the paper uses as its
# example drops from {glue:text}`planter_conv_kn:.2f` kN to {glue:text}`planter_cod_kn:.2f` kN
# (factor {glue:text}`planter_factor_ratio:.2f`): half the rows, and the planter draft does not depend
# on speed.
#
# ### Three levers, and what they cost agronomically
#
# The equation is linear in $W$ and $T$, so a narrower or shallower tool saves in proportion:
# working at {glue:text}`depth_factor_ratio:.2f` of a depth takes {glue:text}`depth_lever_pct:.0f` % off
# the draft. Speed acts through the $Bv + Cv^2$ part only. Averaged over the two speed windows
# ({glue:text}`slow_lo_kmh:g`–{glue:text}`slow_hi_kmh:g` km/h against
# {glue:text}`fast_lo_kmh:g`–{glue:text}`fast_hi_kmh:g` km/h), that part falls by
# {glue:text}`speed_lever_linear_pct:.0f` % for a tool with a linear term and by
# {glue:text}`speed_lever_quadratic_pct:.0f` % for one with a quadratic term; the paper's "roughly
# {glue:text}`paper_speed_lever_pct:.0f` %" lies just below the linear case. For the heavy tools the
# constant $A$ dominates, so the speed lever alone buys less than these percentages suggest.
#
# Two of the three levers are changes of operating point, not of the tool. A shallow ripper pass
# is not a deep subsoiler pass ({glue:text}`ripper_depth_cm:.0f` cm instead of
# {glue:text}`subsoiler_depth_cm:.0f` cm), which is why the study books one more primary-tillage
# pass a season, and halving the rows of a planter halves both its draft and the area it sows per
# pass. The paper's own verdict for each operation:

# %% tags=["hide-input"]
soil.agronomic_view()

# %% [markdown]
# Two entries do not match the coefficients. The narrow disk is credited with a "lighter frame",
# but its $A$ is that of the tandem disk; its saving is width and
# {glue:text}`disk_depth_cut_cm:.0f` cm of depth. And the chisel's "tool count" and the sweep's
# "width" are the same lever, $W$, in different units.
#
# ## Draft distributions at the cable robot's operating point
#
# For the anchor question the co-designed library is sampled once more, alone, at
# {glue:text}`cod_v_lo_kmh:g`–{glue:text}`cod_v_hi_kmh:g` km/h but with the depth spread to
# ±{glue:text}`violin_dt_cm:.0f` cm around each tool's typical depth (the run behind the paper's draft-distribution figure). The
# distributions are set against the two nine-auger Anchor envelopes of the physics chapter:
# {glue:text}`khand_kn:.1f` kN for loose sand ({glue:text}`khand_n:.0f` N per auger, Khand et al.)
# and {glue:text}`magnum_kn:.0f` kN for medium-dense sand
# ({glue:text}`magnum_n:,.0f` N per auger, Magnum Piering). With the working factor
# {glue:text}`auger_sf_ratio:.2f` on the load the allowable loads are {glue:text}`khand_sf_kn:.2f` kN
# and {glue:text}`magnum_sf_kn:.2f` kN (dotted lines).

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Draft of the ten co-designed implements at 1–2.5 km/h (5000 seeded samples each; violins with P10–P90 bars and the P50 dot). Dashed red: nine Khand augers in loose sand (3.6 kN); solid blue: nine Magnum augers in medium-dense sand (18 kN); dotted: the same envelopes divided by the 1.15 working factor. Green tools need at most nine loose-sand augers at their P50; blue ones, right of the dotted red line, need the firmer soil (shaded band); every tool, even at its P90, stays far left of the Magnum envelope.", "name": "fig-soil-draft-violins"}}
violin = soil.sample_drafts(
    "violin",
    seed=seed,
    n=n_samples,
    texture=texture,
    texture_mode=texture_mode,
    moisture_model=moisture_model,
)
fig = figures.soil.draft_violins(violin, p)

# %% [markdown]
# The heaviest co-designed operation is the narrow sweep, P50 {glue:text}`sweep_p50_kn:.2f` kN and
# P90 {glue:text}`sweep_p90_kn:.2f` kN; even its P90 leaves a margin of
# {glue:text}`sweep_margin_ratio:.2f`× to the medium-dense envelope. The lightest tool that does real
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
soil.anchor_view(**options)

# %% [markdown]
# {glue:text}`n_feasible` of the ten tools can work in loose sand: the mower, sprayer, rotary hoe,
# planter and cultivator comfortably, the ripper only just (its P50 needs
# {glue:text}`n_ripper_augers_exact:.2f` augers, rounded up to {glue:text}`n_ripper_augers`: the whole
# Anchor). The other {glue:text}`n_restricted` (narrow disk, narrow chisel, drill, narrow sweep)
# need the medium-dense reference; on it every co-designed tool fits with room to spare, the sweep
# needing {glue:text}`n_sweep_augers_magnum_p90` augers at its P90. The ripper is feasible in loose sand
# only at its median: at its P90 it would need {glue:text}`n_ripper_augers_p90` Khand augers, so in
# loose sand a stiff patch of a ripper pass overloads the Anchor.
#
# The tractor tools show why the library is needed at all: the conventional chisel plough
# ({glue:text}`conv_chisel_kn:.1f` kN) and sweep plough ({glue:text}`conv_sweep_kn:.1f` kN)
# would need {glue:text}`n_conv_chisel_augers_magnum` and {glue:text}`n_conv_sweep_augers_magnum` Magnum augers at
# their P50: the whole Anchor, even in firm soil, for a median pass.
#
# ## Speed dependence
#
# The three regimes of the equation are visible in three tools at their typical depth and
# {glue:text}`theta_ref_pct:.0f` % moisture: the planter ($B = C = 0$) pulls a constant
# {glue:text}`planter_flat_n:,.0f` N at any speed, the narrow chisel ($C = 0$) grows linearly from
# {glue:text}`chisel_1_n:,.0f` N at {glue:text}`chisel_lo_kmh:g` km/h to
# {glue:text}`chisel_8_n:,.0f` N at {glue:text}`fast_point_kmh:g` km/h, and the narrow ripper
# ($B = 0$, $C > 0$) grows with the square of speed.

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Draft against field speed at the typical depth and 20 % moisture for the three coefficient regimes of D497.7. Green: the cable robot's 1–2.5 km/h window; grey: the tractor's 5–9 km/h. Filled dots: the narrow ripper at 2 and 8 km/h from its coefficients; open circles: the values the paper quotes for the same points, which the coefficients do not give (decision D-08).", "name": "fig-soil-speed"}}
paper_ripper_kn = (values["paper_ripper_2_kn"], values["paper_ripper_8_kn"])
fig = figures.soil.speed_curves(p, paper_ripper_kn, texture=texture, texture_mode=texture_mode)

# %% [markdown]
# Going from {glue:text}`fast_point_kmh:g` to {glue:text}`slow_point_kmh:g` km/h lowers the ripper's draft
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
audit_soil.comparison_table(values)

# %% [markdown]
# Where we differ, and why:
#
# * **Sampler ranges (D-07).** The paper's text samples
#   {glue:text}`stated_v_lo_kmh:g`–{glue:text}`stated_v_hi_kmh:g` km/h and ±{glue:text}`stated_dt_cm:.0f` cm
#   for every tool. Those ranges do not give its table (ripper P50
#   {glue:text}`stated_ripper_n:,.0f` N, sweep {glue:text}`stated_sweep_n:,.0f` N). The table
#   comes from the two-library run described above, and the draft distributions of that figure from the
#   {glue:text}`cod_v_lo_kmh:g`–{glue:text}`cod_v_hi_kmh:g` km/h, ±{glue:text}`violin_dt_cm:.0f` cm run its
#   caption names.
# * **Ripper speed curve (D-08).** The paper quotes {glue:text}`paper_ripper_2_kn:.2f` kN at
#   {glue:text}`slow_point_kmh:g` km/h and {glue:text}`paper_ripper_8_kn:.2f` kN at
#   {glue:text}`fast_point_kmh:g` km/h, a {glue:text}`paper_ripper_saving_pct:.0f` % saving. The ripper's
#   own coefficients ($C/A$ = {glue:text}`ripper_c_over_a_h2_per_km2:.4f`) at its
#   {glue:text}`ripper_depth_cm:.0f` cm depth give {glue:text}`ripper_2_kn:.2f` and
#   {glue:text}`ripper_8_kn:.2f` kN, {glue:text}`ripper_saving_pct:.1f` %;
#   {glue:text}`paper_ripper_saving_pct:.0f` % would need a speed term half as large again. No depth
#   or moisture reproduces both the curve and the ripper's Monte Carlo P50, so we keep the
#   coefficients and report the smaller saving.
# * **Auger counts (D-09, D-10).** The paper quotes five augers for the cultivator; the count
#   formula with its P50 of {glue:text}`cultivator_p50_n:,.0f` N gives
#   {glue:text}`n_cultivator_augers`. It also draws the narrow disk (P50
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
report.off_reference_table(*soil.off_reference_designs())

# %% tags=["remove-cell"]
report.headline(soil.headline(values))

# %% tags=["remove-cell"]
# Reference-value checks against the paper (skipped when a study changes any setting).
if check_reference:
    from ctlib.audit import assert_reproduced

    assert_reproduced(audit_soil.claim_checks())
