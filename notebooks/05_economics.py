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
# (ch-economics)=
# # Economics and life-cycle CO₂
#
# Does a farmer come out ahead by buying a CableTract instead of a used diesel tractor, how
# large must the farm be, which assumption decides the answer, and how much CO₂ does each
# machine cause per hectare worked? This chapter answers with a discounted cash flow over the
# machine's life, a one-at-a-time sensitivity study of its net present value, and a small
# life-cycle inventory. Everything below is computed by `ctlib.economics` and `ctlib.lca`; the
# functions take arrays, so the uncertainty and envelope chapters call the same code over
# thousands of cases.

# %% tags=["parameters", "remove-cell"]
# papermill overrides these; the paper's values are checked only when nothing is overridden.
overrides = {}
check_reference = True

# %% tags=["hide-input"]
from ctlib import economics, lca
from ctlib.audit import economics as audit_economics
from ctlib.book import report
from ctlib.figures import economics as figures

p = economics.reference_with_itemised_capex(**overrides)
check_reference = check_reference and not p.overrides()
s = economics.summary(p)
report.glue_many({**s, **audit_economics.paper_numbers()})

# %% [markdown]
# ## The inputs
#
# The economic part of the reference parameter set has {glue:text}`n_economic` entries, listed
# below with their symbol, unit, provenance tag and source. Together with the battery capacity
# and the PV area of the technical set, they are every input the cash flow uses. The paper
# says its economic set has {glue:text}`paper_n_economic:.0f` entries but prints
# {glue:text}`paper_n_economic_printed:.0f`; we state the count of the file the code
# actually reads (decision D-35). The sales margin of the screening model's simple payback
# and the price of the electric tractor, which enters no NPV, are kept for other chapters.
#
# The bill adds up to {glue:text}`capex_items_eur:,.0f` EUR: the Main Unit
# ({glue:text}`main_unit_eur:,.0f` EUR), the Anchor ({glue:text}`anchor_eur:,.0f` EUR,
# {glue:text}`anchor_share_pct:.1f` % of the Main Unit), a {glue:text}`battery_pack_eur:,.0f` EUR
# battery pack, PV, a small wind turbine and installation (which is
# {glue:text}`install_share_pct:.1f` % of the hardware, where the paper rounds to {glue:text}`paper_install_pct:.0f` %). That is
# within {glue:text}`delta_eur:,.0f` EUR of the {glue:text}`tractor_eur:,.0f` EUR used 80 hp
# tractor it is compared with. The economics therefore do not rest on a cheaper purchase but on
# what happens after it.

# %% tags=["hide-input"]
economics.parameter_table(p)

# %% [markdown]
# ## The cash-flow model
#
# The comparison is a stream of money that stays the same every year. Per year the CableTract
# saves the diesel the tractor would have burned and the tractor's maintenance, and costs its
# own maintenance, any grid electricity and (optionally) a new cable now and then:
#
# $$
# \begin{aligned}
# S &= L_\text{ha}\,A\,p_d + f_D\,C_D\\
#   &\quad - f_{CT}\,C_{CT} - p_\text{grid}\,E_\text{grid} - c_\text{cable},
# \end{aligned}
# $$ (eq-saving)
#
# with $L_\text{ha}$ = {glue:text}`diesel_l_per_ha:.0f` L/ha, $A$ = {glue:text}`farm_area_ha_per_yr:.0f`
# ha/yr, $p_d$ = {glue:text}`diesel_price_eur_per_l:.2f` EUR/L, $f_D$ = {glue:text}`diesel_maint_pct:.0f` %
# of the tractor price $C_D$ and $f_{CT}$ = {glue:text}`ct_maint_pct:.0f` % of the CableTract
# capex $C_{CT}$. What is put at risk on day one depends on the buyer. A farmer who replaces a
# tractor he would have bought anyway risks only the difference,
# $\Delta = C_{CT} - C_D$ (the *replacement frame*); a farmer who buys the CableTract on top
# of his fleet risks $\Delta = C_{CT}$ (the *additive frame*). Over a horizon of $H$ =
# {glue:text}`horizon_yr:.0f` years at a discount rate $r$ = {glue:text}`rate_pct:.0f` %, with one
# new battery pack $C_\text{bat}$ in year $Y_b$ = {glue:text}`battery_replacement_yr:.0f`,
#
# $$
# \begin{aligned}
# \mathrm{NPV} &= -\Delta + S\,\mathrm{AF}(r,H) - \frac{C_\text{bat}}{(1+r)^{Y_b}},\\
# \mathrm{AF}(r,H) &= \sum_{t=1}^{H}(1+r)^{-t} = \frac{1-(1+r)^{-H}}{r},
# \end{aligned}
# $$ (eq-npv)
#
# and AF = {glue:text}`annuity_factor_yr:.6f` at the reference. The discounted payback is the first year $n$
# whose cumulative discounted saving covers $\Delta$, interpolated linearly inside that year,
# $n-1+\bigl(\Delta - S\,\mathrm{AF}(r,n-1)\bigr)/\bigl(S\,(1+r)^{-n}\bigr)$; with $r = 0$ it
# collapses to the simple ratio $\Delta/S$, which the tests pin. As an extra not reported in
# the paper (decision D-52) we give the levelised cost per hectare,
# $\bigl((C_{CT} + \mathrm{PV}(C_\text{bat}))\,\mathrm{CRF} + f_{CT}C_{CT} + p_\text{grid}E_\text{grid}\bigr)/A$,
# with the capital recovery factor $\mathrm{CRF} = 1/\mathrm{AF}$ = {glue:text}`crf_per_yr:.6f`.
#
# ## The reference year
#
# At {glue:text}`farm_area_ha_per_yr:.0f` ha a year the diesel not burned is worth only
# {glue:text}`fuel_eur:,.0f` EUR. The large line is the {glue:text}`diesel_maint_eur:,.0f` EUR of
# tractor maintenance that disappears with the tractor; the CableTract's own maintenance takes
# {glue:text}`ct_maint_eur:,.1f` EUR of it back, and the off-grid reference buys no
# electricity. The net saving is **{glue:text}`saving_eur:,.1f` EUR a year**. Discounted over the
# horizon it is worth {glue:text}`npv_rep_eur:,.0f` EUR more than the
# {glue:text}`delta_eur:,.0f` EUR increment plus the {glue:text}`battery_pv_eur:,.1f` EUR present
# value of the year-{glue:text}`battery_replacement_yr:.0f` battery. The increment is repaid in
# **{glue:text}`payback_yr:.2f` years** ({glue:text}`payback_r0_yr:.2f` years without
# discounting).

# %% tags=["hide-input"]
economics.cash_flow_table(p)

# %% [markdown]
# The positive NPV rests on two things the table makes visible: the avoided tractor
# maintenance, and the near-equal purchase prices. Without the maintenance line the saving
# would turn negative, {glue:text}`saving_no_maint_eur:,.1f` EUR a year.
#
# The cable is the one operating cost the paper's first bill did not carry. The cable study
# annualises its replacement at {glue:text}`steel_eur:.0f` EUR a year for steel
# rope and {glue:text}`dyneema_eur:.0f` EUR a year for the Dyneema the design uses. With the
# Dyneema line the saving falls to {glue:text}`dyneema_saving_eur:,.1f` EUR a year, the NPV by
# {glue:text}`dyneema_npv_drop_eur:,.0f` EUR to {glue:text}`dyneema_npv_eur:,.0f` EUR and the
# payback grows to {glue:text}`dyneema_payback_yr:.2f` years (steel:
# {glue:text}`steel_npv_eur:,.0f` EUR and {glue:text}`steel_payback_yr:.2f` years). None of the
# conclusions below changes; the reference keeps the line at zero to stay comparable with the
# paper.

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Cumulative discounted cash position of the replacement purchase at the reference, with and without the Dyneema cable line. It starts at minus the capex difference, crosses zero at the discounted payback (star), drops once when the battery is replaced and ends at the NPV.", "name": "fig-economics-cumulative"}}
fig = figures.cumulative_position(p)

# %% [markdown]
# ## NPV and farm size
#
# Only the fuel line grows with the area, at {glue:text}`diesel_l_per_ha:.0f` L/ha, so the NPV is a
# straight line in the farm size for each discount rate. The table and the figure evaluate it
# at the paper's six sizes and three rates in one call. All {glue:text}`n_positive` cells are
# positive; the smallest, {glue:text}`npv_min_cell_eur:,.0f` EUR, is the smallest farm at the highest
# rate. The payback
# at {glue:text}`rate_pct:.0f` % shortens from {glue:text}`payback_1ha_yr:.2f` years at 1 ha/yr to
# {glue:text}`payback_100ha_yr:.2f` years at 100 ha/yr and falls below one year from
# {glue:text}`area_payback_1yr_ha_per_yr:.1f` ha/yr. The last two columns are the levelised cost per
# hectare of the CableTract and of the diesel tractor, which the paper does not report: at the
# reference {glue:text}`lcoe_ct_eur_per_ha:.1f` against {glue:text}`lcoe_diesel_eur_per_ha:.1f` EUR/ha.

# %% tags=["hide-input"]
farm_table = economics.farm_size_report_table(p)
report.format_table(
    farm_table,
    {c: ("{:+,.0f}" if c.startswith("NPV") else "{:.2f}" if "payback" in c else "{:,.1f}")
     for c in farm_table.columns},
)  # fmt: skip

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Replacement-frame NPV against annual farm area at three discount rates (log axis). Every point of the sweep is above the zero line; labels give the discounted payback at the reference rate. The star is the reference farm.", "name": "fig-economics-npv-farmsize"}}
fig = figures.npv_farm_size(p)

# %% [markdown]
# ### The additive buyer
#
# A farmer who keeps his tractor and buys the CableTract in addition puts the whole
# {glue:text}`capex_eur:,.0f` EUR at risk. At the reference farm his NPV is
# **{glue:text}`npv_add_eur:,.0f` EUR**, and it reaches zero only at
# **{glue:text}`breakeven_add_ha:.0f` ha/yr**, beyond the {glue:text}`unit_capacity_ha:.0f` ha a
# single unit can work in a season at its off-grid throughput. These two numbers are the paper's, and they are reproduced only by keeping the
# {glue:text}`diesel_maint_eur:,.0f` EUR of tractor maintenance in the saving, although in this
# frame no tractor is retired (decision D-23). Dropping that line, which is the consistent
# reading, gives {glue:text}`npv_add_consistent_eur:,.0f` EUR and a break-even of
# {glue:text}`breakeven_add_consistent_ha:.0f` ha/yr; the figure shows both.

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Additive-frame NPV (full capex at risk, no tractor retired) against annual farm area. Solid: the paper's reading, which keeps the diesel-maintenance saving; dashed: without it. Diamonds mark the break-even areas, the dashed line the area one unit can work in a season, the star the reference farm.", "name": "fig-economics-additive"}}
fig = figures.additive_npv(p)

# %% [markdown]
# ## Which assumption decides the answer
#
# Because the increment at stake is small, the replacement-frame NPV at the reference is small
# too, and it moves with its inputs. The tornado below moves each of {glue:text}`n_drivers`
# economic drivers alone to a low and a high bound, every other input staying at the
# reference, and sorts them by the width of the resulting NPV range. A driver on a capex item
# moves the maintenance with it; the tractor price moves both the increment and the tractor's
# maintenance; the battery price applies to the first and to the replacement pack. The bounds
# of the tractor price, farm size, diesel price and diesel volume are the paper's; the other
# {glue:text}`n_chosen_drivers` are ours (decision D-27), listed with their tags in
# `data/tornado_drivers.csv`. The horizon is deliberately left out: from
# {glue:text}`second_battery_yr:.0f` years on a second battery would be due, and its bar would not
# be monotone.
#
# The used-tractor price leads: at {glue:text}`tractor_lo_keur:.0f` kEUR the NPV is
# {glue:text}`tor_tractor_lo_eur:,.0f` EUR, at {glue:text}`tractor_hi_keur:.0f` kEUR
# {glue:text}`tor_tractor_hi_eur:,.0f` EUR. Farm size comes second and never turns the
# sign ({glue:text}`tor_farm_lo_eur:,.0f` to {glue:text}`tor_farm_hi_eur:,.0f` EUR). Exactly
# {glue:text}`n_flips` drivers can take the NPV below zero at their adverse bound: the tractor
# price, the two maintenance fractions (down to {glue:text}`tor_ctm_lo_eur:,.0f` and
# {glue:text}`tor_dm_lo_eur:,.0f` EUR) and the Main Unit price ({glue:text}`tor_mu_lo_eur:,.0f` EUR). Diesel
# price and volume stay positive ({glue:text}`tor_dprice_lo_eur:,.0f` to {glue:text}`tor_dprice_hi_eur:,.0f`
# and {glue:text}`tor_dvol_lo_eur:,.0f` to {glue:text}`tor_dvol_hi_eur:,.0f` EUR), and the battery
# replacement year barely matters ({glue:text}`tor_byear_swing_eur:,.0f` EUR).

# %% tags=["hide-input"] mystnb={"figure": {"caption": "One-at-a-time sensitivity of the replacement-frame NPV at the reference farm size, rate and horizon. Each bar runs from the NPV at one bound of a driver to the NPV at the other (bound values at the bar ends; green raises, orange lowers the NPV). Dashed: the baseline; dotted: NPV = 0. Sorted by swing.", "name": "fig-economics-tornado"}}
fig = figures.tornado(p)

# %% tags=["hide-input"]
economics.tornado_table(p)

# %% [markdown]
# ## Life-cycle CO₂
#
# Each machine's footprint per hectare worked is its manufacturing emissions spread over the
# {glue:text}`horizon_yr:.0f`-year life and the {glue:text}`farm_area_ha_per_yr:.0f` ha a year, plus what it
# emits in operation:
#
# $$\mathrm{CO_2}_\text{ha} = \frac{\sum_i q_i\,e_i}{H\,A} + L_\text{ha}\,e_\text{diesel} + E_\text{ha}\,e_\text{grid}.$$
#
# The CableTract's bill of materials ({glue:text}`n_bom_items` items, `data/lca_inventory.csv`) holds
# {glue:text}`ct_embodied_kg:,.0f` kg CO₂e, dominated by the PV modules; it buys no fuel and, at
# the off-grid reference, no electricity. The diesel tractor is charged only a chassis figure
# of {glue:text}`chassis_kg:.0f` kg CO₂e (engine excluded, which favours the tractor) but burns
# {glue:text}`diesel_l_per_ha:.0f` L/ha at {glue:text}`diesel_kg_per_l:.2f` kg CO₂e/L. The
# Monarch-class electric tractor carries the same chassis and an {glue:text}`ev_pack_kwh:.0f` kWh
# traction pack and draws
# {glue:text}`ev_grid_kwh_per_ha:.0f` kWh/ha from a grid at {glue:text}`grid_kg_per_kwh:.3f`
# kg CO₂e/kWh. The totals are {glue:text}`ct_co2_kg_per_ha_yr:.1f`, {glue:text}`dt_co2_kg_per_ha_yr:.1f` and
# {glue:text}`ev_co2_kg_per_ha_yr:.1f` kg CO₂e per hectare-year: the diesel tractor emits
# {glue:text}`diesel_co2_ratio:.2f` times and the electric one {glue:text}`ev_co2_ratio:.2f` times as much
# as the CableTract.

# %% tags=["hide-input"]
report.format_table(lca.life_cycle_table(p).rename(columns=lca.TABLE_LABELS), lca.TABLE_FORMATS)

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Life-cycle CO2 per hectare-year at the reference area and horizon, split into manufacture (embodied) and operation (diesel or grid). The CableTract's footprint is all embodied; the diesel tractor's is almost all fuel.", "name": "fig-economics-lca"}}
fig = figures.life_cycle_co2(p)

# %% [markdown]
# The advantage over diesel comes from operation and does not depend on a cleaner grid. The
# advantage over the electric tractor is of a different kind: it comes from manufacture, mostly
# of that tractor's battery, which accounts for {glue:text}`ev_embodied_kg_per_ha_yr:.1f` of its
# {glue:text}`ev_co2_kg_per_ha_yr:.1f` kg. Halving the pack to {glue:text}`half_pack_kwh:.0f` kWh would cut
# {glue:text}`ev_halfpack_cut_kg_per_ha_yr:.1f` kg/ha-yr and bring the ratio down to
# {glue:text}`ev_halfpack_co2_ratio:.2f`. Three further assumptions deserve the reader's attention
# (decisions D-29 and D-30):
#
# * the {glue:text}`ev_grid_kwh_per_ha:.0f` kWh/ha of the electric tractor is what the paper's {glue:text}`paper_ev_grid_kg_per_ha_yr:.1f`
#   kg/ha-yr implies; the
#   manufacturer's {glue:text}`ev_grid_manufacturer_kwh_per_ha:.0f` kWh/ha of the competitor table would raise its
#   total to {glue:text}`co2_ev52_kg_per_ha_yr:.1f` kg;
# * the CableTract inventory does not count the battery replaced in year
#   {glue:text}`battery_replacement_yr:.0f`; counting it gives
#   {glue:text}`co2_pack_kg_per_ha_yr:.1f` kg;
# * the inventory's {glue:text}`bom_steel_kg:.0f` kg of structural steel is far below the mass of
#   the Main Unit and the
#   Anchor; with {glue:text}`steel_kg:,.0f` kg of steel the CableTract would reach
#   {glue:text}`co2_steel_kg_per_ha_yr:.1f` kg, more than the electric tractor. The steel mass is the
#   load-bearing unknown of this comparison.
#
# ## What it means
#
# For a farmer who would otherwise buy a used tractor, the CableTract costs about the same and
# then saves money every year at every farm size we tried, mostly through the tractor's
# maintenance; the payback on the small increment lies between {glue:text}`payback_100ha_yr:.2f` and
# {glue:text}`payback_1ha_yr:.2f` years. That conclusion rests on the purchase-price parity: a tractor
# found {glue:text}`tractor_cheaper_eur:,.0f` EUR cheaper, or
# maintenance shares at the pessimistic end, turns the reference NPV negative. For a farmer
# who keeps his tractor the machine does not pay at any realistic area of a single unit. Per
# hectare worked, the CableTract emits less than half the CO₂ of the diesel tractor under all
# the assumptions above, but whether it beats an electric tractor depends on its own steel
# mass.
#
# ## Comparison with the paper
#
# The cash flow, the farm-size table, the additive frame and the life-cycle table are closed
# forms; they reproduce every printed number of the paper (the cash-flow and farm-size NPV tables to
# the euro, the LCA table to the printed digit). The tornado reproduces the four values the paper
# states and its count of sign-changing drivers, with {glue:text}`n_chosen_drivers` bounds of our
# own. Where the paper
# only approximates, we print the exact value: the NPV with the Dyneema line is
# {glue:text}`dyneema_npv_eur:,.0f` EUR (paper "about {glue:text}`paper_dyneema_npv_eur:+.0f`"), the additive break-even
# {glue:text}`breakeven_add_ha:.1f` ha/yr (paper "about {glue:text}`paper_breakeven_add_ha:.0f`"). Two of the paper's statements
# differ from its own table and we follow the table (decision D-34): the payback drops below one
# year from {glue:text}`area_payback_1yr_ha_per_yr:.1f` ha/yr, not at {glue:text}`paper_payback_1yr_ha:.0f` ha, and lies between
# {glue:text}`payback_10ha_yr:.2f` and {glue:text}`payback_1ha_yr:.2f` years below 10 ha, not {glue:text}`paper_small_payback_lo_yr:.1f` to
# {glue:text}`paper_small_payback_hi_yr:.1f`.
# The battery is replaced in year {glue:text}`battery_replacement_yr:.0f` as the paper assumes, although the
# paper's own cycle-life argument points to a later year (decision D-28). Every claim of the chapter is checked in the
# {ref}`audit <ch-audit>`; the selection below sets ours beside the paper's.

# %% tags=["hide-input"]
audit_economics.comparison_table()

# %% [markdown]
# ## Away from the reference
#
# The cash-flow model for farm sizes, rates and Main Unit prices other than the reference's. These rows exist for the regression baseline: a formula error that vanishes at the
# reference point still changes them.

# %% tags=["hide-input"]
report.off_reference_table(*economics.off_reference_cases())

# %% tags=["remove-cell"]
report.headline({name: s[key] for name, key in economics.HEADLINE_KEYS.items()})

# %% tags=["remove-cell"]
# Reference-value checks against the paper (skipped when a study overrides parameters).
if check_reference:
    from ctlib.audit import assert_reproduced

    assert_reproduced(audit_economics.claim_checks())
