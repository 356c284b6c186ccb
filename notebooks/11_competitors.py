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
# (ch-competitors)=
# # CableTract among its competitors
#
# Where does the machine sit next to what a farmer can buy today? The paper lines it up with
# six machines from five classes: a full-size battery tractor, a compact battery tractor, a
# solar field robot, a solar spot sprayer, a battery weeding robot and the diesel tractor of
# every other chapter. The competitors' figures are the makers' and the trade press's, bundled
# in `data/competitors.csv` as the paper prints them; the CableTract row is computed here from
# the reference design, so it follows any change of the models.

# %% tags=["parameters", "remove-cell"]
# papermill overrides these; the paper's values are checked only when nothing is overridden.
overrides = {}
check_reference = True

# %% tags=["hide-input"]
from ctlib import competitors, params
from ctlib.audit import competitors as audit_competitors
from ctlib.book import report

p = params.reference(**overrides)
check_reference = check_reference and not p.overrides()
s = competitors.summary(p)
report.glue_many(s | audit_competitors.paper_values())

# %% [markdown]
# ## The table

# %% tags=["hide-input"]
competitors.shown_table(p)

# %% [markdown]
# The CableTract row: {glue:text}`ct_energy_kwh_per_ha:.2f` kWh per hectare is the screening model's
# energy per decare, delivered at the battery terminals; the capex is the itemised
# {glue:text}`ct_capex_eur:,.0f` EUR; the payback, {glue:text}`ct_payback_yr:.2f` years, is the
# discounted payback of the replacement purchase at {glue:text}`farm_area_ha_per_yr:.0f` ha a year from
# the {ref}`economics chapter <ch-economics>`. The power column shows
# {glue:text}`ct_power_kw:.1f` kW, the charge and discharge limit of the battery and so the most
# electrical power the system can handle; the pulling motor itself is rated
# {glue:text}`motor_cont_kw:.1f` kW continuous and {glue:text}`motor_peak_kw:.1f` kW peak
# (spec decision D-31).
#
# ## Reading it fairly
#
# The columns do not measure the same thing in every row. Energy per hectare is delivered
# electricity for the battery machines but primary fuel for the diesel tractor:
# {glue:text}`diesel_l_per_ha:.0f` L/ha at about {glue:text}`diesel_kwh_per_l:.0f` kWh per litre
# is {glue:text}`diesel_fuel_kwh_per_ha:.0f` kWh/ha, of which some {glue:text}`drawbar_pct:.0f` %, about
# {glue:text}`diesel_useful_kwh_per_ha:.0f` kWh/ha, reaches the drawbar. Against that useful work the
# CableTract uses {glue:text}`useful_energy_ratio:.1f` times less energy; against the fuel,
# {glue:text}`fuel_energy_ratio:.0f` times less, but most of that second factor is the loss of any
# combustion engine, not a merit of the cable. The paybacks are also not comparable: the
# competitors' ranges are their makers' own scenarios, CableTract's is our replacement-frame
# figure, which assumes a tractor is retired (the additive frame is far less favourable, see
# the {ref}`envelope <ch-envelope>`).
#
# With those caveats, CableTract occupies a particular cell: light and medium tillage, off-grid
# capable, and a short payback when it replaces a tractor. It is not best on every column:
# the {glue:text}`lowest_name` needs only {glue:text}`lowest_energy_kwh_per_ha:g` kWh/ha because it sprays
# rather than pulls, the Naio weeders cost about as much, and the battery tractors are far more
# powerful and work at tractor speed.
#
# ## Comparison with the paper
#
# The six bundled rows are the paper's table. The computed CableTract row gives
# {glue:text}`ct_energy_kwh_per_ha:.3f` kWh/ha, {glue:text}`ct_capex_eur:,.0f` EUR and
# {glue:text}`ct_payback_yr:.3f` years against the paper's {glue:text}`paper_ct_energy_kwh_per_ha:.2f` kWh/ha,
# {glue:text}`paper_ct_capex_eur` EUR and {glue:text}`paper_ct_payback_yr:.1f` years, and the diesel
# tractor's useful work {glue:text}`diesel_useful_kwh_per_ha:.1f` kWh/ha against its
# ≈{glue:text}`paper_diesel_useful_kwh_per_ha:.0f`.
# Every claim is checked in the {ref}`audit <ch-audit>`.

# %% [markdown]
# ## Away from the reference
#
# CableTract's row of the comparison for designs other than the reference. These rows exist for the regression baseline: a formula error that vanishes at the
# reference point still changes them.

# %% tags=["hide-input"]
report.off_reference_table(*competitors.off_reference())

# %% tags=["remove-cell"]
report.headline({name: s[key] for name, key in competitors.HEADLINE.items()})

# %% tags=["remove-cell"]
# Reference-value checks against the paper (skipped when a study overrides parameters).
if check_reference:
    from ctlib.audit import assert_reproduced

    assert_reproduced(audit_competitors.claim_checks())
