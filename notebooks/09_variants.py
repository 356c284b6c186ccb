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
# (ch-variants)=
# # Architectural variants
#
# Is the two-module design — one Main Unit, one Anchor, one cable, a drive that recovers a
# little energy on the return leg — the only reasonable layout, or would a different topology
# change the verdict? The paper compares three configurations: the co-designed baseline,
# *CableTract+* with a Main Unit in each corner of the field, and a cheaper drive without
# recovery. Each variant here is a function that rewrites a few entries of the reference
# parameter set (`ctlib.variants`); all of them are then evaluated together, as one array, by
# the same screening function as everything else. No variant has code of its own, so the rows
# can only differ where the transformation says they do.

# %% tags=["parameters", "remove-cell"]
# papermill overrides these; the paper's values are checked only when nothing is overridden.
overrides = {}
check_reference = True

# %% tags=["hide-input"]
from ctlib import params, plotting, variants
from ctlib.audit import variants as audit_variants
from ctlib.book import report
from ctlib.figures import variants as variants_figures

plotting.apply_style()
p = params.reference(**overrides)
check_reference = check_reference and not p.overrides()
s = variants.summary(p)
report.glue_many(s | audit_variants.paper_values())

# %% [markdown]
# ## The three configurations as parameter changes
#
# **Baseline.** The reference set unchanged, with the four-quadrant drive and its effective
# efficiency {glue:text}`eta_effective:.3f`.
#
# **CableTract+.** Four Main Units sit at the corners of a rectangular field and two of them
# pull the carriage at any moment, so the carriage can be steered over the whole plane and no
# Anchor has to be moved between strips. Three parameters change:
#
# $$F_d \to 0.707\,F_d,\qquad t_s \to (1 - 0.6)\,t_s,\qquad w \to 1.5\,w .$$
#
# Two cables at right angles share the draft, so each carries {glue:text}`load_split_frac:.3f` of
# it ({glue:text}`plus_draft_n:.0f` N instead of {glue:text}`draft_n:.0f` N, a relief of
# {glue:text}`tension_relief_pct:.1f` % per cable). Without the Anchor reset the setup per round
# falls by {glue:text}`setup_reduction_pct:.0f` % ({glue:text}`base_setup_s:.0f` s →
# {glue:text}`plus_setup_s:.0f` s), and servoing in two axes allows a strip of
# {glue:text}`plus_width_m:.2f` m instead of {glue:text}`base_width_m:.1f` m. The capex is
# {glue:text}`capex_multiplier:.2f` times the baseline's, {glue:text}`plus_capex_eur:,.0f` EUR
# (spec decision D-22). Itemised — four Main Units at {glue:text}`main_unit_eur:,.0f` EUR and
# one battery, PV array, wind turbine and installation shared by all — the bill comes to
# {glue:text}`plus_capex_items_eur:,.0f` EUR; the multiplier is used because the paper's payback
# needs it, and the two differ by less than 0.1 %.
#
# **Unidirectional.** The four-quadrant drive is replaced by a one-way drive: the energy budget
# uses the one-way efficiency {glue:text}`eta_one_way:.2f` and the capex drops by the
# {glue:text}`regen_drive_eur:.0f` EUR of the drive premium.

# %% [markdown]
# ## The comparison
#
# All three rows come from one call of the screening model with array-valued parameters. The
# simple payback is the capex with a {glue:text}`sales_margin_pct:.0f` % sales margin divided
# by the diesel the reference tractor would burn on the energy-limited area, without
# discounting or maintenance — a harsher test than the economics chapter's discounted payback,
# applied to all rows alike.

# %% tags=["hide-input"]
variants.shown_table(p)

# %% tags=["hide-input"] mystnb={"figure": {"caption": "The three configurations on five measures (ratios to the baseline above the bars; the baseline is outlined in black). CableTract+ multiplies the daily area and halves the energy per decare, but at more than twice the capex its simple payback is longer; dropping the recovery drive changes little.", "name": "fig-variants-bars"}}
fig = variants_figures.bars(p)

# %% [markdown]
# **CableTract+ buys area, not money.** It works {glue:text}`plus_tp_dec_per_day:.1f` decares a day,
# {glue:text}`plus_tp_ratio:.2f` times the baseline, at {glue:text}`plus_energy_ratio:.2f`
# times the energy per decare: a lighter pull per cable and a wider strip both cut the work
# per decare. But the capex grows {glue:text}`plus_capex_ratio:.2f`× while the fuel saving
# grows only with the area, so the simple payback lengthens from
# {glue:text}`base_payback_months:.1f` to {glue:text}`plus_payback_months:.1f` months
# ({glue:text}`plus_payback_ratio:.2f`×). Against a diesel tractor bought anyway (the
# economics chapter's replacement frame) the contrast is sharper: the capital at risk is
# {glue:text}`plus_delta_capex_eur:,.0f` EUR instead of {glue:text}`base_delta_capex_eur:,.0f` EUR, and
# on the same {glue:text}`farm_area_ha_per_yr:.0f` ha/yr farm the NPV turns from
# {glue:text}`npv_base_eur:+,.0f` EUR to {glue:text}`npv_plus_eur:+,.0f` EUR. The variant makes sense
# only where calendar time is the constraint — a large rectangular field and a short working
# window — and it is impossible where four corner stations cannot be placed.
#
# **Regeneration is a small lever on flat ground.** Without it the energy per decare rises
# from {glue:text}`base_energy_wh_per_decare:.1f` to {glue:text}`uni_energy_wh_per_decare:.1f` Wh
# ({glue:text}`uni_energy_pct:.1f` %), the daily area drops from {glue:text}`base_tp_dec_per_day:.2f` to
# {glue:text}`uni_tp_dec_per_day:.2f` decares and the simple payback grows to
# {glue:text}`uni_payback_months:.1f` months — even though the drive is {glue:text}`regen_drive_eur:.0f`
# EUR cheaper. Since the credit of the four-quadrant drive is itself an assumption (see the
# {ref}`reference chapter <ch-reference>`), the case for it rests on smooth torque control and
# on slopes rather than on this table.
#
# **Why the surplus moves the "wrong" way.** The surplus column is the harvest power minus the
# power drawn while pulling at the loaded speed that fills the work window (spec decision
# D-19). The unidirectional design works fewer rounds in the same window, so its implied speed
# is lower ({glue:text}`uni_speed_kmh:.2f` against {glue:text}`base_speed_kmh:.2f` km/h) and so is its
# draw: its surplus, {glue:text}`uni_surplus_w:.0f` W, is *higher* than the baseline's
# {glue:text}`base_surplus_w:.0f` W although it converts the harvest less well. CableTract+ pulls
# a lighter load and shows {glue:text}`plus_surplus_w:.0f` W. A larger surplus here is not a
# better design; it is unused harvest.
#
# **The time limit is not applied.** As everywhere in the book the throughput is the
# energy-limited off-grid area (spec decision D-02). CableTract+ reaches it at an implied
# {glue:text}`plus_speed_kmh:.2f` km/h, inside the {glue:text}`speed_max_kmh:.1f` km/h window, but
# at the nominal {glue:text}`speed_ref_kmh:.1f` km/h the time budget (the time-limited area of {eq}`eq-daily-area`, reference-design chapter) would allow
# only {glue:text}`plus_tp_min_dec_per_day:.1f` decares a day ({glue:text}`plus_tp_min_ratio:.2f`×). The
# {glue:text}`paper_plus_tp_ratio:.2f`× of the paper therefore assumes that the robot pulls faster than nominal all day.
#
# **None of the three dominates another.** On throughput, energy per decare, capex and simple
# payback, {glue:text}`n_front` of {glue:text}`n_rows` rows are Pareto non-dominated: CableTract+ wins the first
# two and loses the last two, the unidirectional drive is cheaper but worse on the rest. This
# is the whole answer the study gives to its question about Pareto-optimal designs (spec
# decision D-36); no surrogate model or multi-objective search is run.

# %% tags=["hide-input"] mystnb={"figure": {"caption": "CableTract+ in plan view (schematic): a Main Unit at each corner of a rectangular field, two cables pulling the carriage (green), the other two holding it at standby (grey, dashed). Each active cable carries about 0.707 of the draft; the carriage is steered in two axes and no Anchor is needed.", "name": "fig-variants-plus-plan"}}
fig = variants_figures.plus_plan(p)

# %% [markdown]
# ## Variants considered
#
# The paper names seven members of the family. Two setup-side variants are implemented as
# transformations but kept out of the comparison, because setup is a small part of the daily
# time budget (see the layout chapter): a swivelling output pulley (the cable may leave the
# drum at up to ±{glue:text}`pulley_angle_deg:.0f`°, setup ×
# {glue:text}`pulley_setup_factor:.2f`, +{glue:text}`pulley_extra_eur:.0f` EUR) and drone-placed
# alignment markers (setup − {glue:text}`drone_saving_s:.1f` s,
# +{glue:text}`drone_extra_eur:.0f` EUR), both constants of the original study. For
# completeness their screening results are in the last column: they raise the off-grid area by
# {glue:text}`pulley_tp_pct:.1f` % and {glue:text}`drone_tp_pct:.1f` % — through the time
# budget, a shorter setup lowers the implied speed and the pulling draw, leaving more of the
# harvest for the battery. That is more than the paper's argument allows (setup is a tenth of
# the day, so at most about 9 %): in the screening model the setup time acts on the energy
# balance through the implied speed, not only on the clock. The exclusion is kept, as in the
# paper, but it rests on the time budget rather than on these numbers. Two further ideas are
# deferred without a model.

# %% tags=["hide-input"]
variants.status_table(p)

# %% [markdown]
# ## Comparison with the paper
#
# Every cell of the paper's table of variant numbers is reproduced within half a percent, with the ratios to
# their printed precision. Two inconsistencies of the paper are resolved rather than copied.
# Its reconciliation paragraph quotes a {glue:text}`paper_payback_alt_months:.1f`-month baseline payback against the
# table's {glue:text}`paper_base_payback_months:.1f`; only the table's value follows from one formula for all three rows (a {glue:text}`sales_margin_pct:.0f` % sales
# margin), and {glue:text}`paper_payback_alt_months:.1f` would need a 13.7 % margin (spec decision D-05). It also says that
# CableTract+ "roughly doubles" the area per pass while the model multiplies the width by {glue:text}`width_multiplier:.1f`,
# which is what the {glue:text}`paper_plus_energy_wh_per_decare:.0f` Wh per decare requires (D-22). And the paper's remark that the
# unidirectional throughput "barely moves because it is bound by the soil-draft envelope" does
# not describe the model: the throughput moves little because it is energy-limited and the
# energy per decare changes by only {glue:text}`uni_energy_pct:.1f` %. Every claim of the
# chapter is checked in the {ref}`audit <ch-audit>`.

# %% tags=["hide-input"]
audit_variants.comparison_table(p)

# %% [markdown]
# ## Away from the reference
#
# The variant comparison for a base design with another span and draft. These rows exist for the regression baseline: a formula error that vanishes at the
# reference point still changes them.

# %% tags=["hide-input"]
report.off_reference_table(*variants.off_reference())

# %% tags=["remove-cell"]
report.headline({name: s[key] for name, key in variants.HEADLINE.items()})

# %% tags=["remove-cell"]
# Reference-value checks against the paper (skipped when a study overrides parameters).
if check_reference:
    from ctlib.audit import assert_reproduced

    assert_reproduced(audit_variants.claim_checks())
