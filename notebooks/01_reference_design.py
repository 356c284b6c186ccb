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
# (ch-reference)=
# # The reference design and the screening model
#
# Every headline number of the study is computed for one parameter set, the *co-designed
# reference*. This chapter lays that set out, then follows one round of work (a loaded pull
# of the carriage along the cable, the return, and the step of both modules to the next strip)
# through the screening model that turns it into energy per decare, daily area and payback.
# The same function, `ctlib.screening.evaluate`, is what the variants, the Monte Carlo,
# the Sobol study and the envelope call later on, with arrays instead of scalars.

# %% tags=["parameters", "remove-cell"]
# Study knobs (papermill): parameter overrides; paper checks run only without them.
overrides = {}
check_reference = True

# %% tags=["hide-input"]
import pandas as pd

from ctlib import audit, params, plotting, screening, variants
from ctlib.audit import reference as audit_reference
from ctlib.book import report
from ctlib.figures import reference_design as figures

plotting.apply_style()
pd.set_option("display.max_colwidth", None)
p = params.reference(**overrides)
uni_p = variants.unidirectional(p)
check_reference = check_reference and not p.overrides()
report.glue_many(screening.summary(p, unidirectional=uni_p))
# the paper's own values, from the claims ledger (data/paper_claims.csv)
report.glue_many(audit_reference.paper_values())

# %% [markdown]
# ## The parameter set
#
# The {glue:text}`n_params` entries below are read from `data/reference_params.csv`, where each
# carries its unit, the range a user may set it to, a provenance tag and its source. The tag
# says whether the paper states the value (`paper`), whether it is a constant of the original
# study's implementation that the paper's numbers need (`orig`), or whether we chose it
# (`chosen`, with the reason in the source column). Any entry can be overridden by keyword,
# `params.reference(span_m=75)`, and any entry may be a numpy array.


# %% tags=["hide-input"]
screening.parameter_frame(p, "technical")

# %% [markdown]
# The economic entries (the paper's table of economic parameters) sit in the same set; the capex of
# {glue:text}`capex_eur:,.0f` EUR is the sum of the itemised bill below.
#
# Two entries are not free inputs but follow from others (column `role`): the capex is
# recomputed from its bill, and the effective efficiency from the one-way efficiency and the
# recovery credit, whenever an input changes. A user who sets `battery_wh=20000` therefore pays
# for the larger pack, and one who sets `eta_one_way=0.74` gets the lower energy per decare.
# Setting a derived entry directly is refused unless it is pinned on purpose
# (`params.reference(capex_eur=..., pin=("capex_eur",))`), which is what the variant with a
# capex multiplier and the Sobol study, which samples the capex as one uncertain quantity, do.

# %% tags=["hide-input"]
screening.parameter_frame(p, "economic")

# %% [markdown]
# ## One round of work
#
# A round pulls the carriage once along the {glue:text}`span_m:.0f` m span over a
# {glue:text}`strip_width_m:.1f` m strip, so a decare needs {glue:text}`rounds_per_decare:.2f`
# rounds. The mechanical work of a round has three parts:
#
# $$E_\text{round} = (F_d + F_i)\,L + F_s\,W .$$ (eq-round-work)
#
# The draft term pays for cutting the soil, {glue:text}`work_draft_kj:.1f` kJ
# ({glue:text}`share_draft_pct:.1f` %); the transport term charges the carriage and cable drag
# of {glue:text}`transport_load_n:.0f` N over the whole span, {glue:text}`work_transport_kj:.1f` kJ
# ({glue:text}`share_transport_pct:.1f` %); stepping the two stationary modules along the
# headland costs {glue:text}`work_reposition_kj:.1f` kJ ({glue:text}`share_reposition_pct:.1f` %).
# The heavy modules thus take only {glue:text}`share_reposition_pct:.1f` % of the work; the
# {glue:text}`share_infield_pct:.1f` % spent in the field goes into the soil and the light
# carriage. The repositioning term uses a {glue:text}`lateral_travel_m:.1f` m headland travel
# per round, not the {glue:text}`strip_width_m:.1f` m strip width: only that reading reproduces the
# paper's {glue:text}`paper_reposition_kj:.1f` kJ and its
# energy figures (spec decision D-04).
#
# Dividing by the drivetrain efficiency turns work into battery energy. The energy budget uses
# an effective {glue:text}`eta_effective_frac:.3f`, the one-way chain of
# {glue:text}`eta_one_way_frac:.2f` plus a small credit for four-quadrant recovery on the return
# leg, which gives **{glue:text}`energy_wh_per_decare:.1f` Wh per decare**; without the credit
# the same round costs {glue:text}`energy_uni_wh_per_decare:.1f` Wh per decare
# ({glue:text}`regen_saving_pct:.1f` % more). The credit is an assumption of the paper, not a
# derived figure: on flat ground the return leg recovers almost nothing (see the physics
# chapter).

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Where the battery energy of one round goes at the reference. Most of it is either dissipated in the soil (draft) or lost in the drivetrain; stepping the heavy modules along the headland is a thin slice.", "name": "fig-round-energy"}}
fig = figures.round_energy(p)

# %% [markdown]
# ## From energy to daily area
#
# The screening model represents the harvest by flat powers: PV at an effective
# {glue:text}`harvest_power_w:.0f` W (PV and wind together) for the solar hours plus wind for
# the rest of the day, {glue:text}`harvest_kwh_per_day:.1f` kWh a day. Spent entirely on
# pulling, that would work {glue:text}`decares_per_day_energy:.1f` decares (the energy-limited area). But
# the work window is longer than the solar hours: the hours outside them run from the battery,
# and the battery is only recharged by what is left of the harvest while the carriage pulls,
# here a {glue:text}`surplus_w:.0f` W surplus over a {glue:text}`pulling_power_w:.0f` W draw.
# The battery must deliver {glue:text}`battery_need_kwh:.2f` kWh but can only be refilled with
# {glue:text}`battery_charge_kwh:.2f` kWh, so {glue:text}`grid_kwh:.2f` kWh would have to come
# from the grid. Removing that share leaves **{glue:text}`decares_per_day_offgrid:.2f` decares a day off
# grid**, the throughput the paper reports.
#
# The paper defines daily area as the smallest of a time-, an energy- and a power-limited
# area,
#
# $$A_\text{day} = \min\left(A_\text{time},\ A_\text{energy},\ A_\text{power}\right).$$ (eq-daily-area)
#
# The screening model reproduces the paper's numbers only with the energy
# limit (spec decision D-02), so the two other limits are computed and shown beside it rather
# than applied: at the nominal {glue:text}`speed_ref_kmh:.1f` km/h the time budget allows
# {glue:text}`decares_per_day_time:.1f` decares, the motor's peak power {glue:text}`decares_per_day_power:.1f`. At the
# reference the binding constraint is therefore **{glue:text}`binding`**. Filling the window
# with the energy-limited rounds implies a loaded speed of {glue:text}`loaded_speed_kmh:.2f`
# km/h, inside the cable robot's speed window.

# %% tags=["hide-input"] mystnb={"figure": {"caption": "The three daily-area limits of the daily-area equation above as the draft varies, all other parameters at the reference. The off-grid energy limit (solid) is the lowest over the whole co-designed draft range, so it sets the throughput; the star is the reference design.", "name": "fig-area-limits"}}
fig = figures.area_limits(p)

# %% [markdown]
# ## What the machine can do: feasibility flags
#
# The screening model always returns numbers, even for a design the machine could not carry
# out: a short span with many rounds implies a carriage racing along the rope, a small battery
# leaves the hours after sunset unpowered. Every evaluation therefore also carries feasibility
# flags, each with its reason: loaded speed above the {glue:text}`speed_max_kmh:.1f` km/h
# speed window, return speed above the carriage's travel limit, pulling power above the motor's
# peak rating, winch-side rope tension above the design rope's rated working load, a rope that
# the draft alone would let sag below the clearance, a work window used up by setup, a battery
# below the overnight need. The reference raises {glue:text}`n_flags` of them
# ({glue:text}`flags`).
#
# The map below evaluates the same model over spans and drafts around the reference, every
# other parameter unchanged, and shows how many flags each design raises and where each flag's
# region begins.

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Feasibility flags over span and draft, all other parameters at the reference. Shading counts the raised flags; each coloured line is the boundary of the region where one flag is raised. Short spans fail on speed, motor power and the time budget; light drafts are sag-bound; the reference (star) raises none.", "name": "fig-flag-map"}}
grid = screening.flag_map(p)
fig = figures.flag_map(p, grid)

# %% tags=["hide-input"]
report.format_table(screening.flag_shares(grid), {"share of the map [%]": "{:.1f}"})

# %% [markdown]
# ## The reference and the unidirectional rows
#
# The table below is the first two rows of the paper's variant comparison, evaluated here by
# the same call. The unidirectional design drops the
# {glue:text}`regen_drive_eur:,.0f` EUR four-quadrant drive and runs at the one-way efficiency. The
# simple payback divides the capex with a {glue:text}`sales_margin_pct:.0f` % sales margin by the diesel the reference tractor
# would burn on the energy-limited area: {glue:text}`payback_months:.1f` months for the
# reference against {glue:text}`uni_payback_months:.1f` without regeneration. It is a
# deliberately harsh frame (no maintenance saving, no discounting, the whole capex at risk);
# the economics chapter gives the discounted payback of a buyer who replaces a tractor.

# %% tags=["hide-input"]
report.format_table(
    screening.variant_rows(p, uni_p),
    {
        "throughput [dec/day]": "{:.2f}",
        "energy [Wh/dec]": "{:.1f}",
        "capex [EUR]": "{:,.0f}",
        "simple payback [months]": "{:.1f}",
        "surplus [W]": "{:.0f}",
    },
)

# %% [markdown]
# The unidirectional surplus is *higher* ({glue:text}`uni_surplus_w:.0f` W against
# {glue:text}`surplus_w:.0f` W) although it converts harvest into area less well. The surplus
# is the harvest power minus the pulling draw at the implied speed; with fewer energy-limited
# rounds to fit in the same window, the implied speed and hence the draw fall.
#
# ## Comparison with the paper
#
# The paper prints the off-grid throughput in three places with three values ({glue:text}`paper_decares_per_day_table:.1f`,
# {glue:text}`paper_decares_per_day_text:.1f` and {glue:text}`paper_decares_per_day_figure:.1f` decares a day). Being one function, the model gives one value,
# {glue:text}`decares_per_day_offgrid:.2f`, and the book uses it everywhere. Every claim of this chapter is
# checked in the {ref}`audit <ch-audit>`.

# %% [markdown]
# ## Away from the reference
#
# The table evaluates the model at a few fixed designs away from the reference. It is
# there for the regression baseline: a formula error that happens to vanish at the reference
# point (an efficiency that only matters once the motor limit binds, a term that is zero at the
# reference's inputs) changes these rows.

# %% tags=["hide-input"]
designs = report.OFF_REFERENCE_SCREENING
report.off_reference_table(pd.DataFrame(designs), screening.off_reference(p, designs))

# %% tags=["remove-cell"]
report.headline(screening.headline(p, uni_p))

# %% tags=["remove-cell"]
# Reference-value checks against the paper (skipped when a study overrides parameters).
if check_reference:
    audit.assert_reproduced(audit_reference.claim_checks())
