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
# (ch-conclusion)=
# # Conclusion
#
# CableTract moves the heavy parts of a field machine to the headlands and sends only a light
# carriage across the field on a cable held by a helical-pile Anchor. Re-implemented as an
# executable book, the study's analytical case holds up in most of its headline numbers, and
# where it does not, the difference is documented in the {ref}`audit <ch-audit>`.

# %% tags=["parameters", "remove-cell"]
# Study knobs (papermill): parameter overrides; paper checks run only without them.
overrides = {}
check_reference = True

# %% tags=["hide-input", "remove-stderr"]
from ctlib import narrative, params
from ctlib.audit import narrative as audit_narrative
from ctlib.book import report

p = params.reference(**overrides)
check_reference = check_reference and not p.overrides()
s = narrative.summary(p)
report.glue_many(s)

# %% [markdown]
# ## What the models give
#
# * The co-designed tools cut the library's median draft by
#   {glue:text}`median_reduction_pct:.0f` %, which is what lets a small motor, a small battery
#   and a {glue:text}`n_anchor_augers:d`-auger Anchor do the work.
# * Energy: {glue:text}`energy_wh_dec:.0f` Wh of electricity per decare
#   ({glue:text}`energy_noregen_wh_dec:.0f` without regenerative braking), a useful-work ratio
#   of {glue:text}`useful_ratio:.1f` and a primary-energy ratio of
#   {glue:text}`primary_ratio:.1f` against a diesel tractor.
# * Compaction: {glue:text}`area_reduction_min_pct:.1f`–{glue:text}`area_reduction_max_pct:.1f` %
#   less compacted area on the example fields and a {glue:text}`index_ratio:.0f`-fold lower
#   contact-energy index.
# * Off-grid: median days of {glue:text}`offgrid_p50_min:.1f`–{glue:text}`offgrid_p50_max:.1f`
#   decares on harvested energy; annual energy balance everywhere, autonomy in the sunniest
#   week everywhere, but year-round hourly autonomy at no site with the reference hardware.
# * Money: replacing a tractor, NPV {glue:text}`npv_ref_eur:,.0f` EUR and a
#   {glue:text}`payback_ref_yr:.2f`-year payback at {glue:text}`farm_area_ha_per_yr:.0f` ha/yr; financing
#   the whole machine without retiring a tractor, {glue:text}`npv_additive_eur:,.0f` EUR, break
#   even at {glue:text}`additive_breakeven_ha:.0f` ha/yr.
# * CO₂: {glue:text}`lca_ct:.1f` kg/ha·yr, {glue:text}`lca_ratio:.2f` times less than diesel.
#
# In short, for a buyer replacing a tractor the limit is the climate and the soil under the
# Anchor, not the money.
#
# ## The next step
#
# The study's own recommendation is a first Main Unit with a {glue:text}`motor_kw:.0f` kW PMSM,
# a {glue:text}`battery_kwh:.0f` kWh pack, a {glue:text}`n_anchor_augers:d`-auger Anchor and the
# narrow ripper as first tool, run for one season on a {glue:text}`farm_area_ha_per_yr:.0f` ha
# rectangular field at a sunny, dry site such as Konya
# ({glue:text}`konya_ghi_kwh_m2:,.0f` kWh/m²) or Palencia ({glue:text}`palencia_ghi_kwh_m2:,.0f` kWh/m²). Our
# models add one caution to that choice: with the reference PV and battery both sites would
# still draw on the grid ({glue:text}`konya_grid_h:,.0f` and {glue:text}`palencia_grid_h:,.0f`
# hours a year), so the trial should log grid energy. The measurements that matter most are
# those no model here can supply: draft under load, tension control, depth held through
# disturbances, Anchor stability and auger wear over a season, the real setup time per round,
# and the harvest actually collected.

# %% tags=["hide-input"]
report.headline(narrative.headline("conclusion", s))

# %% tags=["remove-cell"]
# Reference-value checks against the paper (skipped when a study overrides parameters).
if check_reference:
    from ctlib.audit import assert_reproduced

    assert_reproduced(audit_narrative.claim_checks(s))
