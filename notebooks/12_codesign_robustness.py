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
# (ch-codesign-robustness)=
# # Co-design robustness: what if the draft reduction falls short?
#
# Everything the screening model says about CableTract is computed at one reference draft,
# the median pull of the co-designed implement library. That library is itself a model
# result: the implements have not been built, and the paper's claim that they pull far less
# than conventional tools is untested in the field. This chapter asks the obvious
# follow-up question. If the real implements pull more than planned, which conclusions of the
# study still hold, and which ones move?
#
# The check is done by brute force rather than by argument: the reference draft is raised step
# by step up to the conventional level and every step is fed to the same functions that produce
# the headline numbers (verification study S4 of the paper).

# %% tags=["parameters", "remove-cell"]
# Study knobs (papermill): parameter overrides; paper checks run only without them.
overrides = {}
check_reference = True

# %% tags=["hide-input"]
import pandas as pd

from ctlib import params, plotting
from ctlib.audit import codesign_robustness as audit_s4
from ctlib.book import report
from ctlib.figures import codesign as codesign_figures
from ctlib.formatting import number_text
from ctlib.verification import s4_codesign

plotting.apply_style()
pd.set_option("display.max_colwidth", None)
p = params.reference(**overrides)
check_reference = check_reference and not p.overrides()
result = s4_codesign.run(params=p)
summary = result.summary()
report.glue_many({**summary, **audit_s4.paper_numbers()})

# %% [markdown]
# ## The sweep
#
# Call the co-designed reference draft $D_\text{ref}$ = {glue:text}`draft_ref_n:.0f` N and the
# draft of conventional implements $D_\text{max}$ = {glue:text}`draft_max_n:.0f` N, the value
# the paper's S4 section uses for the conventional library. (The library tables of the soil
# chapter put the conventional median somewhat higher, at {glue:text}`conv_median_n:.0f` N;
# following the spec's decision D-06 the sweep ends at the section's own number and the higher
# median is reported as an extra point.) A co-design that delivers a fraction $f$ of the
# promised reduction leaves the carriage pulling
#
# $$D(f) = D_\text{max} - f\,\left(D_\text{max} - D_\text{ref}\right),$$
#
# so $f = 1$ is the design as claimed and $f = 0$ is no co-design at all. The paper marks
# a "{glue:text}`f_mark_frac:.2f`×" case without defining it; reading it as {glue:text}`f_mark_pct:.0f` % of the
# reduction delivered gives $D$ = {glue:text}`mark_draft_n:.0f` N, the only reading that
# reproduces the paper's numbers (the other one, {glue:text}`f_mark_frac:.2f` × $D_\text{max}$ =
# {glue:text}`alt_draft_n:.0f` N, gives {glue:text}`e_alt_wh_per_decare:.0f` Wh/dec and misses them).
#
# The draft is swept over {glue:text}`n_sweep` even steps plus the marked point,
# {glue:text}`n_drafts` designs in all. Each is the reference parameter set with only
# `draft_n` replaced, and all of them go through one call of the screening model, which
# gives the energy per decare of the round's work {eq}`eq-round-work` (reference-design
# chapter) and the off-grid daily area. The same drafts then go
# through three more links of the chain:
#
# * **Anchor load.** The tension balance of the physics chapter decides whether the draft or
#   the sag sets the cable tension. Over this whole range the pull is large enough that the
#   cable is draft-bound, so the Anchor sees the draft itself.
# * **Augers.** The count needed on a given soil is $n = \max(1, \lceil s\,T/c \rceil)$ with
#   safety factor $s$ = {glue:text}`sf_ratio:.2f`, anchor load $T$ and per-auger working capacity
#   $c$: {glue:text}`khand_cap_n:.0f` N for loose sand (Khand, the worst case),
#   {glue:text}`magnum_cap_n:.0f` N for medium-dense sand (Magnum, the nominal case), and the
#   working capacities derived from the nonlinear p–y pile model of verification study S7,
#   {glue:text}`s7_loose_n:.0f` N (loose) and {glue:text}`s7_dense_n:.0f` N (medium-dense).
#   The Anchor as designed carries {glue:text}`n_installed` augers.
# * **Money.** The replacement-frame NPV of the economics chapter at the reference farm of
#   {glue:text}`farm_ha:.0f` ha a year. Off grid, the extra draft costs nothing that the cash
#   flow sees. To put a price on it anyway, a *grid-backed* variant buys the energy the higher
#   draft needs beyond the reference, $\left(E_\text{ha}(D) - E_\text{ha}(D_\text{ref})\right)
#   A$ kWh a year, at {glue:text}`grid_price_eur_per_kwh:.2f` EUR/kWh.

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Co-design shortfall sweep (S4). As the achieved draft rises from the co-designed reference (star) to the conventional draft, (a) energy per decare rises linearly and (b) the off-grid daily area falls, (c) the auger count climbs in steps on every soil reference and the loose-sand count exceeds the installed augers (dashed) just before the marked shortfall point (dotted line), while (d) the off-grid replacement-frame NPV does not move and even the grid-backed variant (dashed) loses only a few hundred euros.", "name": "fig-s4-sweep"}}
fig = codesign_figures.sweep_panels(result)

# %% [markdown]
# ## What the sweep shows
#
# **Energy rises linearly, but by less than the draft.** Energy per decare is a
# straight line in the draft, because the draft enters {eq}`eq-round-work` linearly while the transport
# and repositioning terms stay fixed. At the marked point it rises from
# {glue:text}`e_ref_wh_per_decare:.1f` to {glue:text}`e_mark_wh_per_decare:.1f` Wh/dec (×{glue:text}`e_ratio_mark:.2f`), and
# with no co-design at all it reaches {glue:text}`e_end_wh_per_decare:.1f` Wh/dec,
# ×{glue:text}`e_ratio_end:.2f` the reference. That factor is smaller than the draft ratio
# (×{glue:text}`draft_ratio_end:.2f`) because part of every round's energy moves the carriage
# and the modules and does not depend on the implement.
#
# **Off-grid throughput falls, but less than proportionally.** The daily area drops from
# {glue:text}`t_ref_decares_per_day:.2f` to {glue:text}`t_mark_decares_per_day:.2f` decares at the marked point
# ({glue:text}`t_loss_mark_pct:.0f` % less) and to {glue:text}`t_end_decares_per_day:.2f` at the endpoint
# ({glue:text}`t_loss_end_pct:.0f` % less). Scaling the reference throughput by the energy
# ratio alone would predict {glue:text}`t_naive_mark_decares_per_day:.2f` decares at the marked point; the
# model gives more because the battery-and-grid correction of the screening model depends on
# the pulling power, not only on the energy per decare. A heavier implement makes the
# energy-limited carriage go slower, so the electrical draw while pulling even drops slightly
# (from {glue:text}`pull_ref_w:.0f` to {glue:text}`pull_end_w:.0f` W); more of the harvest is
# left over to refill the battery while the sun shines, and the daily battery shortfall that
# the off-grid area is cut by shrinks from {glue:text}`grid_ref_kwh:.2f` to
# {glue:text}`grid_end_kwh:.2f` kWh. The slower carriage also keeps the motor near its
# {glue:text}`motor_cont_w:.0f` W continuous rating instead of asking for more power.
#
# **The Anchor is the first thing that breaks, and only on loose sand.** On the worst-case
# loose-sand capacity the {glue:text}`n_installed` installed augers hold at most
# {glue:text}`khand_limit_n:.0f` N, which corresponds to {glue:text}`khand_limit_f_pct:.0f` % of
# the promised reduction: the marked point already needs {glue:text}`n_khand_mark` augers there
# and the endpoint {glue:text}`n_khand_end`. On the medium-dense reference the count stays small
# ({glue:text}`n_magnum_end` at the endpoint), and on the S7-derived loose-sand capacity it is
# {glue:text}`n_s7_mark` at the marked point and {glue:text}`n_s7_end` at the endpoint: with the
# p–y capacity the installed group holds up to {glue:text}`s7_limit_kn:.1f` kN, far beyond
# the sweep. Whether the Anchor is a constraint therefore depends more on which capacity
# figure one believes than on the co-design.
#
# **The money does not care.** In the replacement frame the cash flow consists of the diesel
# and tractor maintenance the farm no longer pays, minus CableTract's own maintenance; the draft
# appears nowhere in it, so the NPV is {glue:text}`npv_off_eur:,.1f` EUR at every step. This holds
# as long as the machine can still cover the farm: at the endpoint the off-grid capacity is
# {glue:text}`cap_end_ha:.0f` ha over {glue:text}`op_days_per_yr:.0f` operating days, well above the
# {glue:text}`farm_ha:.0f` ha farm. Buying the extra energy from the grid instead costs
# {glue:text}`extra_kwh_end:.0f` kWh, {glue:text}`grid_eur_end:.1f` EUR a year at the endpoint,
# which over {glue:text}`horizon_yr:.0f` years at {glue:text}`rate_pct:.0f` % (annuity factor
# {glue:text}`af_ratio:.2f`) removes {glue:text}`npv_loss_end_eur:.0f` EUR of NPV
# ({glue:text}`npv_loss_pct:.0f` %), leaving {glue:text}`npv_grid_end_eur:,.0f` EUR.
#
# At the soil chapter's conventional median of {glue:text}`conv_median_kn:.2f` kN the same
# picture continues: {glue:text}`e_conv_wh_per_decare:.0f` Wh/dec (×{glue:text}`e_ratio_conv:.2f`),
# {glue:text}`t_conv_decares_per_day:.2f` decares a day, {glue:text}`cap_conv_ha:.0f` ha a year of
# capacity, {glue:text}`n_khand_conv` loose-sand augers, and a grid-backed NPV of
# {glue:text}`npv_grid_conv_eur:,.0f` EUR.

# %% tags=["hide-input"]
result.cases_table()

# %% [markdown]
# ## What it means
#
# The economic conclusion of the study is robust to a co-design that under-delivers: in the
# replacement frame, and with a machine that still covers the farm, the NPV is set by the
# tractor it replaces, not by how hard its implements pull. What the co-design buys is
# everything physical: the energy bill per decare, the daily area an off-grid unit can work,
# and the number of augers the Anchor needs on weak soil. Those degrade smoothly, with no
# cliff inside the sweep, so a partial shortfall costs throughput rather than feasibility;
# the one hard edge is the loose-sand Anchor, which on the conservative Khand capacity runs
# out of augers at about {glue:text}`khand_limit_f_pct:.0f` % of the promised reduction.
# A prototype programme should therefore measure implement draft early: the business case
# survives a miss, the off-grid and worst-soil claims do not survive it unchanged.

# %% [markdown]
# ## Comparison with the paper
#
# The paper reports the S4 sweep only in words and one four-panel figure. Our values beside
# its numbers:

# %% tags=["hide-input"]
report.format_table(audit_s4.claim_frame(), {"paper": number_text, "ours": number_text})

# %% [markdown]
# * **Energy and throughput at the {glue:text}`f_mark_frac:.2f`× point** ({glue:text}`e_mark_wh_per_decare:.1f` Wh/dec and
#   {glue:text}`t_mark_decares_per_day:.2f` dec/day against the paper's ≈{glue:text}`paper_e_mark_wh_per_decare:.0f` and ≈{glue:text}`paper_t_mark_decares_per_day:.1f`) agree once the
#   shortfall is read as the fraction of the reduction delivered (spec decision D-06); the
#   paper does not say so, and the other reading gives a draft of {glue:text}`alt_draft_n:.0f`
#   N instead of {glue:text}`mark_draft_n:.0f` N.
# * **NPV invariance** is exact in our model, not merely approximate, because nothing in the
#   replacement-frame cash flow depends on the draft. The paper's "essentially invariant"
#   suggests a small residual; the grid-backed variant, which the paper draws dashed, is our
#   reconstruction of where such a residual would come from.
# * **Auger counts**: {glue:text}`n_khand_end` loose-sand augers at the endpoint, as in the
#   paper's panel. For the conventional chisel and sweep ploughs of its discussion ({glue:text}`plough_lo_kn:.0f`–{glue:text}`plough_hi_kn:.0f` kN,
#   {glue:text}`n_khand_lo_paper:.0f`–{glue:text}`n_khand_hi_paper:.0f` augers on loose sand, {glue:text}`n_magnum_paper:.0f` on medium-dense) the same formula gives
#   {glue:text}`n_khand_14kn`–{glue:text}`n_khand_15kn` and {glue:text}`n_magnum_15kn`; at {glue:text}`plough_hi_kn:.0f` kN the
#   off-grid area is down to {glue:text}`t_15kn_decares_per_day:.2f` decares a day, while the grid-backed NPV is
#   still {glue:text}`npv_grid_15kn_eur:,.0f` EUR.
# * **"About {glue:text}`paper_e_factor_ratio:.0f`× more energy" without co-design** (the paper's co-design sensitivity section): the computed
#   factor at the S4 endpoint is ×{glue:text}`e_ratio_end:.2f` and at the library median
#   ×{glue:text}`e_ratio_conv:.2f` (spec decision D-46); the book quotes these rather than the
#   rounded {glue:text}`paper_e_factor_ratio:.0f`×.
# * **NPV stays positive in the degraded scenario**: yes, even when the extra energy is paid
#   for, {glue:text}`npv_grid_end_eur:,.0f` EUR at the endpoint.
#
# The S7-derived per-auger capacities are computed by the p–y pile model of the S7 chapter
# (`ctlib.verification.s7_pile.model.derived_auger_capacity_n`), not copied from the spec. Every claim of this
# chapter is checked in the {ref}`audit <ch-audit>`.

# %% tags=["remove-cell"]
report.headline(result.headline())

# %% tags=["remove-cell"]
# Reference-value checks against the paper (skipped when a study overrides parameters).
if check_reference:
    from ctlib.audit import assert_reproduced

    assert_reproduced(audit_s4.claim_checks(summary))
