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
# (ch-research-questions)=
# # Claims and research questions
#
# The study defends four claims, C1 to C4, and splits them into seven research questions.
# This page states each in our words, gives the threshold the paper sets itself where it sets
# one, and points to the chapter of the book that answers it. Whether each threshold is met is
# shown in the results chapter and, claim by claim, in the {ref}`audit <ch-audit>`.

# %% tags=["parameters", "remove-cell"]
# Study knobs (papermill): parameter overrides; paper checks run only without them.
overrides = {}
check_reference = True

# %% tags=["hide-input", "remove-stderr"]
import pandas as pd

from ctlib import audit, narrative, params
from ctlib.audit import narrative as audit_narrative
from ctlib.book import report

pd.set_option("display.max_colwidth", None)
p = params.reference(**overrides)
check_reference = check_reference and not p.overrides()
s = narrative.summary(p)
report.glue_many(s)
report.glue_many({"c1_thresholds": audit.ledger().loc["C1_thresholds", "value"]})

# %% [markdown]
# ## The four claims
#
# **C1 Compaction.** On the same field as the reference diesel tractor, CableTract compacts
# much less of the field's area and lowers the contact-energy index (pressure squared times
# contact area, summed over the running gear) many times over (the paper's thresholds:
# {glue:text}`c1_thresholds`), because only the carriage runs inside the field. Answered in the
# {ref}`compaction chapter <ch-compaction>` (computed: {glue:text}`area_reduction_median_pct:.1f` % and
# {glue:text}`index_ratio:.0f`×).
#
# **C2 Energy.** With the co-designed tools and the regenerative default drivetrain, the
# machine needs well under a kilowatt-hour of delivered electricity per decare — several times less
# useful work than a diesel tractor on the same job, and far less primary energy. Answered in
# the {ref}`reference-design chapter <ch-reference>` (computed:
# {glue:text}`energy_wh_dec:.0f` Wh/dec), with the tools in the {ref}`draft chapter <ch-soil>`
# and the drivetrain in the {ref}`physics chapter <ch-physics>`.
#
# **C3 Off-grid.** With {glue:text}`pv_area_m2:.0f` m² of PV and a
# {glue:text}`battery_kwh:.0f` kWh battery, off-grid work is possible in sunny climates,
# conditional in Mediterranean ones and out of reach in the north of France, under a duty of
# {glue:text}`duty_h:d` working hours a day. The claim is conditional on climate by construction.
# Answered in the {ref}`energy chapter <ch-energy>` and the
# {ref}`envelope chapter <ch-envelope>`; the results chapter separates the three different
# things "off-grid" can mean.
#
# **C4 Economics and CO₂.** Replacing a used diesel tractor, CableTract has a positive NPV at
# every farm size from {glue:text}`farm_min_ha_per_yr:.0f` to {glue:text}`farm_max_ha_per_yr:.0f` ha a year and at
# discount rates of {glue:text}`rates`, pays back fast, and emits well under the life-cycle CO₂ per hectare of the diesel machine without
# counting on a cleaner grid. Answered in the {ref}`economics chapter <ch-economics>`
# (computed at {glue:text}`farm_area_ha_per_yr:.0f` ha/yr and {glue:text}`discount_pct:.0f` %:
# {glue:text}`npv_ref_eur:,.0f` EUR; CO₂ ratio {glue:text}`lca_ratio:.2f`), with its
# uncertainty in the {ref}`uncertainty chapter <ch-uncertainty>`.
#
# ## The seven research questions

# %% tags=["hide-input"]
narrative.research_questions()

# %% [markdown]
# The links: RQ1 {ref}`compaction <ch-compaction>`; RQ2 {ref}`reference design <ch-reference>`
# and {ref}`physics <ch-physics>`; RQ3 {ref}`energy <ch-energy>`; RQ4
# {ref}`draft <ch-soil>` and {ref}`physics <ch-physics>`; RQ5 {ref}`layout <ch-layout>`; RQ6
# {ref}`variants <ch-variants>`, where the paper's four-objective Pareto question is answered
# by a non-dominance check on the three compared variants rather than by an optimiser
# (decision D-36); RQ7 {ref}`envelope <ch-envelope>`.

# %% tags=["hide-input"]
report.headline(narrative.headline("research_questions", s))

# %% tags=["remove-cell"]
# Reference-value checks against the paper (skipped when a study overrides parameters).
if check_reference:
    from ctlib.audit import assert_reproduced

    assert_reproduced(audit_narrative.claim_checks(s))
