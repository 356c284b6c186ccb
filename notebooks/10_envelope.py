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
# (ch-envelope)=
# # The operating envelope
#
# The economics chapter answers for one reference farm, the energy chapter for six
# climates. A farmer elsewhere wants to know whether the answer carries over to a 2 ha market
# garden under a grey sky or a 600 ha arable estate in the sun. This chapter sweeps the two
# inputs that vary most between farms — the annual solar resource and the area worked per year
# — over a {glue:text}`n_ghi_steps` × {glue:text}`n_area_steps` grid, and asks in each cell two separate questions: does the year's harvest
# cover the year's demand, and does the purchase pay back against a diesel tractor?

# %% tags=["parameters", "remove-cell"]
# papermill overrides these; the paper's values are checked only when nothing is overridden.
overrides = {}
check_reference = True
alpha = 0.169  # linear harvest coefficient of the harvest equation (D-44)
idle_kwh_per_yr = 438.0  # 50 W all year (D-33); 234 kWh counts the off-season only
wind_kwh_per_yr = 0.0  # the harvest equation is PV only (D-33); 876 kWh adds a flat wind yield

# %% tags=["hide-input"]
from ctlib import envelope, params, plotting
from ctlib.audit import envelope as audit_envelope
from ctlib.book import report
from ctlib.figures import interactive

plotting.apply_style()
p = params.reference(**overrides)
choices = {"alpha": alpha, "idle_kwh_per_yr": idle_kwh_per_yr}
reference_choices = (choices | {"wind_kwh_per_yr": wind_kwh_per_yr}) == envelope.REFERENCE_CHOICES
check_reference = check_reference and not p.overrides() and reference_choices
s = envelope.summary(p, wind_kwh_per_yr=wind_kwh_per_yr, **choices)
report.glue_many(s | audit_envelope.paper_values())

# %% [markdown]
# ## The model of a cell
#
# The grid spans annual global horizontal irradiation from {glue:text}`ghi_lo_kwh_m2:.0f` to
# {glue:text}`ghi_hi_kwh_m2:.0f` kWh/m² ({glue:text}`n_ghi_steps` linear steps) and worked area from {glue:text}`area_lo_ha_per_yr:.0f`
# to {glue:text}`area_hi_ha_per_yr:,.0f` ha a year ({glue:text}`n_area_steps` logarithmic steps), {glue:text}`n_cells:,.0f`
# cells. To keep every cell a closed formula, the hourly energy model is replaced by a linear
# fit of its annual PV yield,
#
# $$E_\text{harv} = \alpha\,A_\text{PV}\,\text{GHI}, \qquad \alpha = 0.169,$$ (eq-harvest)
#
# with the {glue:text}`pv_area_m2:.0f` m² array of the reference; the energy chapter's fit, the
# median over its six synthetic site-years of the hourly PV model, gives
# {glue:text}`alpha_fit:.4f` (site range {glue:text}`alpha_fit_lo:.3f`–{glue:text}`alpha_fit_hi:.3f`),
# and the tests keep the two within {glue:text}`alpha_tol:.3f` (spec decision D-44). The harvest thus runs from
# {glue:text}`harvest_lo_kwh_per_yr:,.0f` to {glue:text}`harvest_hi_kwh_per_yr:,.0f` kWh a year. Wind is left out,
# as in {eq}`eq-harvest`. The demand is the screening model's {glue:text}`energy_kwh_per_ha:.2f` kWh
# per hectare times the area, plus an idle load of {glue:text}`idle_w:.0f` W around the clock
# ({glue:text}`idle_kwh_per_yr:.0f` kWh a year, D-33):
#
# $$
# \begin{aligned}
# E_\text{dem} &= e_\text{ha}\,A + E_\text{idle},\\
# E_\text{grid} &= \max(0,\ E_\text{dem} - E_\text{harv}).
# \end{aligned}
# $$ (eq-grid-energy)
#
# The economics are those of the {ref}`economics chapter <ch-economics>`, called with the area
# and the grid import of every cell as arrays: the annual saving is avoided fuel and tractor
# maintenance less CableTract maintenance and grid electricity at
# {glue:text}`grid_price_eur_kwh:.2f` EUR/kWh, discounted at {glue:text}`rate_pct:.0f` % over
# {glue:text}`horizon_yr:.0f` years with one battery replacement. In the replacement frame only the
# {glue:text}`delta_eur:,.0f` EUR difference to a used diesel tractor is at risk; in the
# additive frame the whole machine is.

# %% tags=["hide-input"] mystnb={"figure": {"caption": "The operating envelope. (a) Annual energy balance, harvest minus demand (green: the year's harvest covers the year's work; red: grid energy needed); the black line is the break-even. The six climate sites are placed at 25 ha/yr at their published annual irradiation; the dotted line marks what one unit can cover in a year. (b) Discounted payback of the replacement purchase against a diesel tractor; the red dashed line is the 2-year threshold. Only the smallest farms take longer, and the payback barely depends on the climate. In the HTML edition, hover over a cell to read its area, irradiation, surplus, grid import, payback and NPV, or over a site for its surplus.", "name": "fig-envelope-maps"}}
interactive.envelope_maps(p, wind_kwh_per_yr=wind_kwh_per_yr, **choices)

# %% [markdown]
# ## Two envelopes, not one
#
# **The money side is flat.** In the replacement frame the NPV is positive in
# {glue:text}`npv_pos_rep_pct:.0f` % of the cells. The payback ranges from
# {glue:text}`payback_min_yr:.2f` to {glue:text}`payback_max_yr:.2f` years (median
# {glue:text}`payback_median_yr:.2f`), and {glue:text}`payback_2yr_pct:.1f` % of the cells pay back
# within two years; the others are all farms of at most {glue:text}`slow_area_max_ha_per_yr:.0f` ha a year.
# The worst cell, the smallest farm, still ends {glue:text}`worst_npv_eur:+,.0f` EUR ahead. The
# reason is the tiny capital at risk: a CableTract costs {glue:text}`delta_eur:,.0f` EUR more
# than the tractor it replaces, and the lower maintenance alone ({glue:text}`maint_saving_eur_per_yr:,.0f`
# EUR a year) would repay that in {glue:text}`maint_payback_yr:.1f` years without any fuel saving;
# every litre of diesel avoided comes on top. Panel (b) hardly depends on the climate, because in most
# of the plane the harvest covers the demand and where it does not, the missing energy is cheap
# next to the diesel it displaces.
#
# The additive frame tells a different story. A farmer who keeps the tractor and buys the whole
# machine on top sees a positive NPV in only {glue:text}`npv_pos_add_pct:.1f` % of the cells, all
# above {glue:text}`add_area_min_ha_per_yr:.0f` ha a year. "Positive everywhere" therefore holds only for
# a buyer who retires a diesel tractor.
#
# **The energy side is the real boundary.** {glue:text}`energy_pos_pct:.1f` % of the cells are
# annually energy-positive. The break-even line runs diagonally: at the lowest irradiation the
# harvest covers about {glue:text}`breakeven_lowest_ghi_ha_per_yr:.0f` ha a year, at the highest well
# over the capacity of one unit ({glue:text}`capacity_ha_per_yr:.0f` ha a year at the off-grid
# throughput; to the right of the dotted line the farm needs a fleet, which the per-hectare
# figures scale to). All {glue:text}`n_sites_positive` sites at {glue:text}`site_area_ha_per_yr:.0f` ha a
# year lie well inside the positive region, Beauce with the smallest surplus
# ({glue:text}`beauce_surplus_kwh:+,.0f` kWh) and Ludhiana with the largest
# ({glue:text}`ludhiana_surplus_kwh:+,.0f` kWh).
#
# An annual surplus is a weaker statement than running off grid every hour. The hourly model of
# the {ref}`energy chapter <ch-energy>` shows that even sites with a large annual surplus need
# the grid for some winter hours at the reference battery: the sweep tells where CableTract
# can be sold as an off-grid machine at all, not that it never needs a plug.

# %% tags=["hide-input"]
report.format_table(envelope.site_balance_table(p, **choices), envelope.SITE_TABLE_FORMATS)

# %% [markdown]
# ## Choices that move the numbers
#
# Two inputs of the sweep are not fixed by the paper (spec decision D-33). The idle load is
# charged all year; counting it only outside the working season ({glue:text}`off_season_idle_kwh_per_yr:.0f` kWh) raises the
# energy-positive share to {glue:text}`alt_idle_energy_pos_pct:.2f` %, and adding the wind
# turbine's flat yield ({glue:text}`flat_wind_kwh_per_yr:.0f` kWh a year) on top raises it to
# {glue:text}`alt_wind_energy_pos_pct:.1f` %; with the smaller idle load the site surpluses at
# {glue:text}`site_area_ha_per_yr:.0f` ha
# become {glue:text}`alt_beauce_surplus_kwh:+,.0f` kWh (Beauce) to {glue:text}`alt_ludhiana_surplus_kwh:+,.0f`
# kWh (Ludhiana). Both are available as parameters of this chapter
# (`idle_kwh_per_yr`, `wind_kwh_per_yr`). The money side barely moves: with both changes the
# replacement frame stays positive in {glue:text}`alt_wind_npv_rep_pct:.0f` % of the cells and the
# additive frame in {glue:text}`alt_wind_npv_add_pct:.1f` %, because a few hundred kWh of grid
# energy cost little next to the diesel they displace.
#
# ## Comparison with the paper

# %% tags=["hide-input"]
audit_envelope.comparison_table(s)

# %% [markdown]
# All the paper's envelope statistics are reproduced. Two details of its figure caption deserve
# a remark: it labels panel (a) as a PV and wind balance, while the harvest line its numbers
# need, {eq}`eq-harvest`, has no wind term; and its "most cells within {glue:text}`investor_yr:.0f` years" is, precisely, two cells in
# three. Every claim is checked in the {ref}`audit <ch-audit>`.

# %% [markdown]
# ## Away from the reference
#
# The single-unit capacity and the NPV for designs other than the reference. These rows exist for the regression baseline: a formula error that vanishes at the
# reference point still changes them.

# %% tags=["hide-input"]
report.off_reference_table(*envelope.off_reference())

# %% tags=["remove-cell"]
report.headline({name: s[key] for name, key in envelope.HEADLINE.items()})

# %% tags=["remove-cell"]
# Reference-value checks against the paper (skipped when a study overrides parameters).
if check_reference:
    from ctlib.audit import assert_reproduced

    assert_reproduced(audit_envelope.claim_checks())
