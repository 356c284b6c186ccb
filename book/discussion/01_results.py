# ---
# jupyter:
#   jupytext:
#     formats: py:percent
#     text_representation:
#       extension: .py
#       format_name: percent
#   kernelspec:
#     display_name: Python 3 (ctlib)
#     language: python
#     name: python3
# ---

# %% [markdown]
# (ch-results)=
# # Results against the four claims
#
# The model chapters each answer a part of the study. This page collects their answers per
# claim (C1 to C4), then the operating envelope and the variant comparison, with one key
# table or figure each. Nothing is recomputed here: every value is the one the owning
# chapter computes, and the {ref}`audit <ch-audit>` lists them beside the paper's.

# %% tags=["parameters", "remove-cell"]
# Study knobs (papermill): parameter overrides; paper checks run only without them.
overrides = {}
check_reference = True

# %% tags=["hide-input", "remove-stderr"]
import pandas as pd

from ctlib import narrative, params, plotting
from ctlib.audit import narrative as audit_narrative
from ctlib.book import report
from ctlib.figures import narrative as figures_narrative

plotting.apply_style()
pd.set_option("display.max_colwidth", None)
p = params.reference(**overrides)
check_reference = check_reference and not p.overrides()
s = narrative.summary(p)
report.glue_many(s)

# %% [markdown]
# ## C1 — compaction
#
# Only the {glue:text}`carriage_mass_kg:.0f` kg carriage runs inside the field. On the three
# example fields of the {ref}`compaction chapter <ch-compaction>` the compacted share of the
# field falls by {glue:text}`area_reduction_min_pct:.1f`–{glue:text}`area_reduction_max_pct:.1f` %
# against the tractor. Separately, the contact-energy index of the running gear is
# {glue:text}`index_ratio:.0f` times lower: the carriage presses
# {glue:text}`pressure_ratio:.1f` times less (the index goes with the square of the pressure)
# on {glue:text}`area_ratio:.1f` times less contact area. That index belongs to the running
# gear, not to the field, so it is the same on every field; the two numbers describe
# different things and are not to be multiplied. Both come from static contact pressures; no
# link to soil damage or yield is modelled.

# %% tags=["hide-input"]
report.format_table(narrative.compaction_table(), narrative.TABLE_FORMATS["compaction"])

# %% [markdown]
# ## C2 — energy
#
# The co-designed reference needs {glue:text}`energy_wh_dec:.0f` Wh of delivered electricity
# per decare, {glue:text}`energy_noregen_wh_dec:.0f` Wh/dec without the regenerative drive
# (+{glue:text}`noregen_increase_pct:.1f` %). A diesel tractor burning its {glue:text}`diesel_l_ha:.0f` L/ha releases
# {glue:text}`diesel_fuel_kwh_ha:.0f` kWh/ha of fuel energy, of which about
# {glue:text}`diesel_useful_kwh_ha:.0f` kWh/ha reaches the drawbar. Compared on useful work,
# the cable machine uses {glue:text}`useful_ratio:.1f` times less; on primary fuel,
# {glue:text}`primary_ratio:.1f` times less. The gap between the two ratios, a factor
# {glue:text}`ice_factor:.1f`, is the engine's conversion loss and would favour any electric
# machine; the architecture's own share is the useful-work ratio ({numref}`fig-results-energy`).

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Energy per hectare of the same work: the diesel tractor's fuel energy and the part of it that reaches the drawbar, against CableTract's delivered electricity with and without the regenerative drive. The log scale shows the two ratios of claim C2 as distances.", "name": "fig-results-energy"}}
fig = figures_narrative.energy_per_hectare(s)

# %% [markdown]
# ## C3 — off-grid, three different claims
#
# "Off-grid" can mean three things, and the model gives three different answers
# (decision D-26):
#
# 1. **Annual energy balance.** Over a year, does the harvest of the linear envelope fit
#    cover the demand of a {glue:text}`farm_area_ha_per_yr:.0f` ha farm? Yes at
#    {glue:text}`n_energy_positive:d` of {glue:text}`n_sites:d` sites.
# 2. **Autonomy in the sunniest week.** Starting half charged, does the hourly dispatch run
#    each site's brightest week without the grid? Yes at {glue:text}`n_week_free:d` of
#    {glue:text}`n_sites:d` sites.
# 3. **Hourly autonomy over a whole year** at the reference {glue:text}`pv_area_m2:.0f` m² and
#    {glue:text}`battery_kwh:.0f` kWh, with the duty load every day: grid-free sites,
#    {glue:text}`n_star_free:d`; grid hours range from {glue:text}`star_min_h:.0f` to
#    {glue:text}`star_max_h:.0f` h a year. Enlarging PV and battery within the swept ranges
#    removes the grid at {glue:text}`n_sweep_free:d` sites, while Palencia keeps at least
#    {glue:text}`palencia_min_h:.0f` h and Beauce {glue:text}`beauce_min_h:.0f` h.
#
# On harvested energy alone the median site-day covers {glue:text}`offgrid_p50_min:.1f` to
# {glue:text}`offgrid_p50_max:.1f` decares. The paper's classes (sunny sites off-grid,
# Mediterranean conditional, Beauce not) are shown beside the computed evidence. They follow
# the ranking of the fewest grid hours reachable with larger hardware (last numeric column),
# but at the reference hardware no site, sunny or not, runs a whole year without the grid.

# %% tags=["hide-input"]
c3 = narrative.site_table(p)
c3["paper's class"] = c3.index.map(audit_narrative.paper_site_classes())
report.format_table(c3.set_index("site"), narrative.TABLE_FORMATS["sites"])

# %% [markdown]
# ## C4 — economics and life-cycle CO₂
#
# At capex parity ({glue:text}`capex_eur:,.0f` EUR against a {glue:text}`tractor_eur:,.0f` EUR
# used tractor) a buyer who replaces the tractor puts only {glue:text}`increment_eur:,.0f` EUR
# at risk. At {glue:text}`farm_area_ha_per_yr:.0f` ha/yr and {glue:text}`discount_pct:.0f` % the NPV is
# {glue:text}`npv_ref_eur:,.0f` EUR and the discounted payback {glue:text}`payback_ref_yr:.2f`
# years; it drops under one year from {glue:text}`payback_1yr_area_ha:.0f` ha/yr. A buyer who
# keeps the tractor and finances the whole machine sees {glue:text}`npv_additive_eur:,.0f` EUR
# at {glue:text}`farm_area_ha_per_yr:.0f` ha, and breaks even only at {glue:text}`additive_breakeven_ha:.0f` ha/yr. Life-cycle
# CO₂ is {glue:text}`lca_ct:.1f` kg/ha·yr against {glue:text}`lca_diesel:.1f` for diesel and
# {glue:text}`lca_ev:.1f` for an electric tractor, a factor {glue:text}`lca_ratio:.2f` below
# diesel with no grid electricity in CableTract's operation. The
# {ref}`economics chapter <ch-economics>` has the cash-flow lines and the tornado.

# %% tags=["hide-input"]
report.format_table(narrative.farm_size_table(p), narrative.TABLE_FORMATS["farm_size"])

# %% tags=["hide-input"]
report.format_table(narrative.life_cycle_table(p), narrative.TABLE_FORMATS["life_cycle"])

# %% [markdown]
# ## The operating envelope
#
# Over the {glue:text}`n_env_cells:,.0f` cells of the GHI × farm-size plane of the
# {ref}`envelope chapter <ch-envelope>`, the replacement-frame NPV is positive in
# {glue:text}`env_npv_pct:.0f` % of cells, with a discounted payback of at most
# {glue:text}`env_payback_max_yr:.2f` years (median {glue:text}`env_payback_median_yr:.2f`). The
# annual energy balance is what binds: it holds in {glue:text}`env_energy_pct:.0f` % of cells.
# In the additive frame only {glue:text}`env_add_pct:.0f` % of cells are NPV-positive. The
# envelope is thus set by climate and worked area more than by money, for a buyer who
# replaces a tractor.
#
# ## Variants
#
# CableTract+ (four Main Units, no Anchor) works {glue:text}`plus_tp_ratio:.2f` times the
# baseline's area per day for {glue:text}`plus_capex_ratio:.2f` times its capex, so its simple
# payback grows from {glue:text}`base_payback_mo:.1f` to {glue:text}`plus_payback_mo:.1f`
# months: it buys calendar time, not return. Dropping the regenerative drive saves
# {glue:text}`regen_saving_eur:.0f` EUR, costs {glue:text}`noregen_increase_pct:.1f` % more energy
# and stretches the payback to {glue:text}`uni_payback_mo:.1f` months. None of the three rows
# dominates another on the four objectives (the {ref}`variants chapter <ch-variants>`'s
# non-dominance check, our answer to RQ6).

# %% tags=["hide-input"]
report.format_table(narrative.variant_comparison_table(p), narrative.TABLE_FORMATS["variants"])

# %% tags=["hide-input"]
report.headline(narrative.headline("results", s))

# %% tags=["remove-cell"]
# Reference-value checks against the paper (skipped when a study overrides parameters).
if check_reference:
    from ctlib.audit import assert_reproduced

    assert_reproduced(audit_narrative.claim_checks(s))
