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
# (ch-concept)=
# # The machine and its co-designed tools
#
# What does a CableTract look like, how does one round of work go, and why are its tools not
# the ones a tractor pulls? This page describes the machine before any model is run. The
# paper's own drawings were lost (one rendering and three TikZ diagrams), so the four figures
# below are schematics redrawn from their descriptions, with the numbers on them taken from
# the parameter set and the models of later chapters.

# %% tags=["parameters", "remove-cell"]
# Study knobs (papermill): parameter overrides; paper checks run only without them.
overrides = {}
check_reference = True
example_field = "field_001"

# %% tags=["hide-input", "remove-stderr"]
import pandas as pd

from ctlib import audit, narrative, params, plotting, schematics
from ctlib.audit import narrative as audit_narrative
from ctlib.book import report

plotting.apply_style()
pd.set_option("display.max_colwidth", None)
p = params.reference(**overrides)
check_reference = check_reference and not p.overrides()
s = narrative.summary(p)
report.glue_many(s)
report.glue_many({"paper_speed_lever": audit.ledger().loc["lib_speed_lever", "value"] + " %"})

# %% [markdown]
# ## Two modules on the headlands, one carriage in the field
#
# A CableTract is split in two. The **Main Unit** holds everything that needs power: the winch
# and its drum, the motor with inverter and gearbox, the battery, a deployable PV array and a
# small vertical-axis wind turbine. The **Anchor** on the opposite headland is little more
# than a pulley (sheave) held in the ground by helical screw piles. Between them a cable of
# {glue:text}`span_m:.0f` m carries a carriage of {glue:text}`carriage_mass_kg:.0f` kg that
# holds the tool. Only that carriage, and the cable above it, ever enter the worked field
# ({numref}`fig-concept-scene`).

# %% tags=["hide-input"] mystnb={"figure": {"caption": "CableTract at work, schematic and not to scale. (a) Side view: the Main Unit (winch, battery, PV, wind turbine) and the Anchor (a sheave on helical piles) stand on opposite headlands; the cable sags slightly between them and the carriage moves along it. (b) Plan view: the modules stay on the headlands and step sideways after each strip; the field itself sees only the carriage.", "name": "fig-concept-scene"}}
fig = schematics.concept_scene(
    span_m=p.span_m, carriage_mass_kg=p.carriage_mass_kg, strip_width_m=p.strip_width_m
)

# %% [markdown]
# {numref}`fig-concept-modules` lists what each module carries. The Main Unit's energy stack is
# {glue:text}`pv_area_m2:.0f` m² of PV, a {glue:text}`vawt_w:.0f` W turbine and a
# {glue:text}`battery_kwh:.0f` kWh battery. Both modules anchor themselves with augers driven
# in parallel, one small motor per auger: {glue:text}`n_mu_augers:d` on the Main Unit and
# {glue:text}`n_anchor_augers:d` (a square cluster) on the Anchor, which has to resist the whole
# horizontal pull of the cable. Because the Anchor carries no winch, no PV and no main
# battery, it is the cheaper module: {glue:text}`anchor_eur:,.0f` EUR against
# {glue:text}`main_unit_eur:,.0f` EUR, i.e. {glue:text}`anchor_cost_pct:.0f` % of the Main
# Unit's price in the cost model of the {ref}`economics chapter <ch-economics>`.

# %% tags=["hide-input"] mystnb={"figure": {"caption": "The two modules as blocks. The Main Unit (left) holds the whole drivetrain and energy stack and self-anchors with its own augers; the Anchor (right) is a sheave on a cluster of parallel auger drives, with only a small auxiliary pack and a controller. The red arrow is the cable force the Anchor has to hold.", "name": "fig-concept-modules"}}
fig = schematics.module_diagram(
    pv_area_m2=s["pv_area_m2"],
    wind_power_w=s["vawt_w"],
    battery_kwh=s["battery_kwh"],
    mu_augers=s["n_mu_augers"],
    anchor_augers=s["n_anchor_augers"],
)

# %% [markdown]
# ## One round of work
#
# A round starts with the carriage at the Anchor end and its tool in the soil. The winch reels
# the cable in and pulls the carriage toward the Main Unit at walking pace (reference
# {glue:text}`speed_ref_kmh:.1f` km/h, at most {glue:text}`speed_max_kmh:.1f` km/h); the tool's
# draft goes through the cable into the Anchor's piles. At the Main Unit the tool is lifted
# and the carriage goes back empty, which lets the motor brake regeneratively. Then both
# modules move sideways by one strip, {glue:text}`strip_width_m:.1f` m, and re-anchor; the
# model budgets {glue:text}`setup_time_s:.0f` s for that step. One round therefore works
# {glue:text}`round_area_m2:.0f` m² ({numref}`fig-concept-round`).

# %% tags=["hide-input"] mystnb={"figure": {"caption": "One round seen from above. (a) The loaded pull: the winch draws the carriage toward the Main Unit with the tool engaged, and the Anchor reacts the cable tension. (b) The return: tool lifted, carriage back to the Anchor end with regenerative braking, then both modules step one strip width along the headlands.", "name": "fig-concept-round"}}
fig = schematics.operating_round(
    span_m=p.span_m, strip_width_m=p.strip_width_m, speed_kmh=(1.0, p.speed_max_kmh)
)

# %% [markdown]
# ## Why one heavy and one light module
#
# Earlier cable-traction machines, such as the one of patent US 8,763,714 B2, used two
# identical powered machines. Putting all power electronics in one module leaves the second
# one as a passive, anchored pulley; the cost of that choice is that the whole draft is held
# on one side, by the Anchor's piles, which the {ref}`physics chapter <ch-physics>` sizes
# against two soil references.
#
# The gain shows in the soil ({numref}`fig-concept-coverage`). A tractor drives its wheels
# over the field on every operation; with its track width and gauge the compaction model
# counts {glue:text}`tractor_pct:.0f` % of example field `001` as trafficked per season. The
# carriage runs on narrow rollers along the cable lines, and the same model gives
# {glue:text}`carriage_pct:.1f` %. These are the fractions of the
# {ref}`compaction chapter <ch-compaction>` with its band mid-line accounting; a carriage that
# crossed every strip would traffic far more, as that chapter shows.

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Where the wheels go in a season. (a) A tractor follows a snake path over the whole field. (b) CableTract's modules walk only the headlands and the light carriage runs along the cable strips. The titles carry the compacted fractions computed for example field 001 by the compaction model.", "name": "fig-concept-coverage"}}
fig = schematics.coverage_comparison(
    s["tractor_pct"], s["carriage_pct"], carriage_mass_kg=p.carriage_mass_kg
)

# %% [markdown]
# ## The co-designed implement library
#
# A conventional planter or disk harrow is built for a heavy tractor at tractor speed; pulled
# by a cable it would need a far bigger motor, battery and anchor. The study therefore pairs
# the machine with {glue:text}`n_tools:d` tools sized for it, each derived from an entry of the ASABE
# D497.7 draft standard {cite:p}`asabe-d497`. Three levers lower the draft, all visible in the D497 equation
# $D = F_i (A + B v + C v^2) W T$:
#
# * **Width** — strips of {glue:text}`strip_width_m:.1f` m, e.g. a planter with half the rows
#   (its draft falls by a factor {glue:text}`planter_factor_ratio:.1f`);
# * **Speed** — walking pace instead of tractor speed removes
#   {glue:text}`speed_lever_pct:.0f` % of the speed-dependent draft term (the paper says
#   {glue:text}`paper_speed_lever`; the {ref}`draft chapter <ch-soil>` explains the gap);
# * **Depth** — tillage tools run {glue:text}`depth_lever_pct:.0f` % shallower, paid for with
#   an extra pass.
#
# Over the operations the median P50 draft falls from {glue:text}`median_conv_kn:.1f` kN to
# {glue:text}`median_codes_kn:.1f` kN, a median ratio of {glue:text}`median_ratio:.2f`
# ({glue:text}`median_reduction_pct:.0f` % less draft). Two of the levers are operating-point
# choices, not new hardware, and a shallow narrow pass does not do every job a deep wide one
# does; the {ref}`draft chapter <ch-soil>` lists the agronomic status of each pair.

# %% tags=["hide-input"]
report.format_table(narrative.draft_library_table(), narrative.TABLE_FORMATS["draft_library"])

# %% [markdown]
# ## Where it sits among other machines
#
# Pulling a tool across a field on a cable is an old idea, and the study does not claim it.
# What it evaluates is one particular arrangement, which differs from the closest patent in
# three ways: the two modules are unequal (one powered, one passive); the passive one holds
# the pull with screw piles rather than its own weight; and the tools are designed for the
# cable instead of being taken from a tractor's shed.
#
# The machine also competes with other ways of taking the diesel or the weight out of
# fieldwork. Battery-electric tractors drop the fuel but keep the heavy body on the soil and
# usually charge from the grid. Small solar robots for sowing, spraying and weeding are light
# and off-grid, but cannot till. CableTract aims at the gap between them: tillage included,
# off-grid where the climate allows, with only a light carriage on the field. The
# {ref}`competitor chapter <ch-competitors>` puts the machine's computed row beside these
# classes. The claims of the study, and the questions they are broken into, are on the next
# page.

# %% tags=["hide-input"]
report.headline(narrative.headline("concept", s))

# %% tags=["remove-cell"]
# Reference-value checks against the paper (skipped when a study overrides parameters).
if check_reference:
    from ctlib.audit import assert_reproduced

    assert_reproduced(audit_narrative.claim_checks(s))
