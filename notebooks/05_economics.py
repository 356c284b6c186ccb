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

# %% tags=["parameters"]
# papermill overrides these; the paper's values are checked only when nothing is overridden.
overrides = {}
check_reference = True

# %% tags=["hide-input"]
import numpy as np
import pandas as pd

from ctlib import audit, economics, lca, params, plotting, screening
from ctlib.audit import economics as audit_economics
from ctlib.book import report

plotting.apply_style()
p = economics.reference_with_itemised_capex(**overrides)
check_reference = check_reference and not p.overrides()

cf = economics.annual_cash_flow(p)
npv_rep = float(economics.npv_replacement_eur(p))
npv_add = float(economics.npv_additive_eur(p))
npv_add_consistent = float(economics.npv_additive_eur(p, keeps_diesel_maintenance=False))
payback = float(economics.discounted_payback_yr(p))
payback_r0 = float(
    economics.payback_yr(
        economics.capex_at_risk_eur(p), cf.net_saving_eur_per_yr, 0.0, p.horizon_yr
    )
)
breakeven_add = float(economics.breakeven_farm_area_ha_per_yr(p))
breakeven_add_consistent = float(
    economics.breakeven_farm_area_ha_per_yr(p, additive_keeps_diesel_maintenance=False)
)
battery_pv = float(economics.battery_replacement_pv_eur(p))
af = float(economics.annuity_factor(p.discount_rate, p.horizon_yr))
crf = float(economics.capital_recovery_factor(p.discount_rate, p.horizon_yr))
capex_items = float(economics.capex_from_items_eur(p))
delta = float(economics.capex_at_risk_eur(p))

cables = economics.cable_replacement_lines()
cable_cases = {}
for name, eur in cables.items():
    q = p.replace(cable_replacement_eur_per_yr=eur)
    cable_cases[name] = {
        "saving": float(economics.annual_cash_flow(q).net_saving_eur_per_yr),
        "npv": float(economics.npv_replacement_eur(q)),
        "payback": float(economics.discounted_payback_yr(q)),
    }

farm = economics.farm_size_table(p)
tor = economics.tornado(p)
flips = tor.index[tor["crosses_zero"]].tolist()

# Farm size from which the discounted payback drops below one year (decision D-34).
area_payback_1yr = float(economics.farm_area_for_payback_ha_per_yr(p, 1.0))

inv = lca.inventory()
inv_ct = inv[inv["vehicle"] == "cabletract"].set_index("item")
inv_ev = inv[inv["vehicle"] == "electric_tractor"].set_index("item")
half_pack_kwh = inv_ev.loc["traction battery", "quantity"] / 2
unit_capacity_ha = float(
    screening.evaluate(p).decares_per_day_offgrid * p.op_days_per_year * economics.HA_PER_DECARE
)
co2 = lca.life_cycle_co2(p)
co2_pack = lca.life_cycle_co2(p, include_replacement_pack=True)["cabletract"]
lca_f = lca.factors()
co2_steel = lca.life_cycle_co2(
    p, quantities={"cabletract": {"structural steel": lca_f["steel_module_mass_kg"]}}
)["cabletract"]
co2_ev52 = lca.life_cycle_co2(p, ev_grid_kwh_per_ha=lca_f["ev_grid_kwh_per_ha_manufacturer"])[
    "electric_tractor"
]
co2_half = lca.life_cycle_co2(
    p, quantities={"electric_tractor": {"traction battery": float(half_pack_kwh)}}
)["electric_tractor"]
ct, dt, ev = co2["cabletract"], co2["diesel_tractor"], co2["electric_tractor"]

n_economic = sum(1 for s in params.specs().values() if s.group == "economic")
report.glue_many(
    {
        "n_economic": n_economic,
        "capex_eur": p.capex_eur,
        "capex_items_eur": capex_items,
        "main_unit_eur": p.main_unit_eur,
        "anchor_eur": p.anchor_eur,
        "anchor_share_pct": 100 * p.anchor_eur / p.main_unit_eur,
        "install_share_pct": 100 * p.install_eur / (capex_items - p.install_eur),
        "battery_pack_eur": float(economics.battery_pack_eur(p)),
        "tractor_eur": p.diesel_tractor_eur,
        "delta_eur": delta,
        "farm_area": p.farm_area_ha_per_yr,
        "diesel_l_per_ha": 10 * p.diesel_l_per_decare,
        "diesel_price": p.diesel_price_eur_l,
        "ct_maint_pct": 100 * p.cabletract_maintenance_frac,
        "diesel_maint_pct": 100 * p.diesel_maintenance_frac,
        "rate_pct": 100 * p.discount_rate,
        "horizon_yr": p.horizon_yr,
        "battery_year": p.battery_replacement_year,
        "fuel_eur": float(cf.fuel_avoided_eur_per_yr),
        "diesel_maint_eur": float(cf.diesel_maintenance_avoided_eur_per_yr),
        "ct_maint_eur": -float(cf.cabletract_maintenance_eur_per_yr),
        "saving_eur": float(cf.net_saving_eur_per_yr),
        "saving_no_maint_eur": float(cf.net_saving_eur_per_yr)
        - float(cf.diesel_maintenance_avoided_eur_per_yr),
        "af": af,
        "crf": crf,
        "battery_pv_eur": battery_pv,
        "npv_rep_eur": npv_rep,
        "npv_add_eur": npv_add,
        "npv_add_consistent_eur": npv_add_consistent,
        "payback_yr": payback,
        "payback_r0_yr": payback_r0,
        "breakeven_add_ha": breakeven_add,
        "breakeven_add_consistent_ha": breakeven_add_consistent,
        "dyneema_eur": cables["dyneema"],
        "steel_eur": cables["steel"],
        "dyneema_saving_eur": cable_cases["dyneema"]["saving"],
        "dyneema_npv_eur": cable_cases["dyneema"]["npv"],
        "dyneema_payback_yr": cable_cases["dyneema"]["payback"],
        "steel_npv_eur": cable_cases["steel"]["npv"],
        "steel_payback_yr": cable_cases["steel"]["payback"],
        "dyneema_npv_drop_eur": npv_rep - cable_cases["dyneema"]["npv"],
        "lcoe_ct": float(economics.lcoe_eur_per_ha(p)),
        "lcoe_diesel": float(economics.diesel_lcoe_eur_per_ha(p)),
        "npv_1ha_8": farm.loc[1.0, "npv_8pct_eur"],
        "npv_100ha_8": farm.loc[100.0, "npv_8pct_eur"],
        "npv_min_cell": float(farm.filter(like="npv_").to_numpy().min()),
        "n_positive": int((farm.filter(like="npv_").to_numpy() > 0).sum()),
        "payback_1ha": farm.loc[1.0, "payback_yr"],
        "payback_10ha": farm.loc[10.0, "payback_yr"],
        "payback_50ha": farm.loc[50.0, "payback_yr"],
        "payback_100ha": farm.loc[100.0, "payback_yr"],
        "area_payback_1yr": area_payback_1yr,
        "n_drivers": len(tor),
        "n_chosen_drivers": int((tor["tag"] == "chosen").sum()),
        "tractor_lo_keur": tor.loc["tractor_price", "lower"] / 1e3,
        "tractor_hi_keur": tor.loc["tractor_price", "upper"] / 1e3,
        "tractor_cheaper_eur": p.diesel_tractor_eur - tor.loc["tractor_price", "lower"],
        "second_battery_yr": 2 * p.battery_replacement_year,
        "unit_capacity_ha": unit_capacity_ha,
        "n_bom_items": len(inv_ct),
        "chassis_kg": inv.loc[inv["item"] == "chassis (excluding engine)", "kg_co2e_per_unit"].iloc[
            0
        ],
        "ev_pack_kwh": inv_ev.loc["traction battery", "quantity"],
        "half_pack_kwh": half_pack_kwh,
        "bom_steel_kg": inv_ct.loc["structural steel", "quantity"],
        "n_flips": len(flips),
        "tor_tractor_lo": tor.loc["tractor_price", "npv_lower_eur"],
        "tor_tractor_hi": tor.loc["tractor_price", "npv_upper_eur"],
        "tor_farm_lo": tor.loc["farm_area", "npv_lower_eur"],
        "tor_farm_hi": tor.loc["farm_area", "npv_upper_eur"],
        "tor_ctm_lo": tor.loc["cabletract_maintenance", "npv_min_eur"],
        "tor_dm_lo": tor.loc["diesel_maintenance", "npv_min_eur"],
        "tor_mu_lo": tor.loc["main_unit_capex", "npv_min_eur"],
        "tor_dprice_lo": tor.loc["diesel_price", "npv_min_eur"],
        "tor_dprice_hi": tor.loc["diesel_price", "npv_max_eur"],
        "tor_dvol_lo": tor.loc["diesel_volume", "npv_min_eur"],
        "tor_dvol_hi": tor.loc["diesel_volume", "npv_max_eur"],
        "tor_byear_swing": tor.loc["battery_year", "swing_eur"],
        "ct_embodied_kg": float(ct.embodied_kg),
        "ct_co2": float(ct.total_kg_per_ha_yr),
        "dt_embodied": float(dt.embodied_kg_per_ha_yr),
        "dt_fuel": float(dt.operational_kg_per_ha_yr),
        "dt_co2": float(dt.total_kg_per_ha_yr),
        "ev_embodied": float(ev.embodied_kg_per_ha_yr),
        "ev_grid": float(ev.operational_kg_per_ha_yr),
        "ev_co2": float(ev.total_kg_per_ha_yr),
        "ratio_diesel": float(dt.total_kg_per_ha_yr / ct.total_kg_per_ha_yr),
        "ratio_ev": float(ev.total_kg_per_ha_yr / ct.total_kg_per_ha_yr),
        "diesel_kg_per_l": lca_f["diesel_kg_co2e_per_l"],
        "grid_kg_per_kwh": lca_f["grid_kg_co2e_per_kwh"],
        "ev_grid_kwh": lca_f["ev_grid_kwh_per_ha"],
        "ev_grid_kwh_52": lca_f["ev_grid_kwh_per_ha_manufacturer"],
        "co2_pack": float(co2_pack.total_kg_per_ha_yr),
        "co2_steel": float(co2_steel.total_kg_per_ha_yr),
        "steel_kg": lca_f["steel_module_mass_kg"],
        "co2_ev52": float(co2_ev52.total_kg_per_ha_yr),
        "ev_halfpack_cut": float(ev.embodied_kg_per_ha_yr - co2_half.embodied_kg_per_ha_yr),
        "ratio_ev_halfpack": float(co2_half.total_kg_per_ha_yr / ct.total_kg_per_ha_yr),
        "paper_n_economic": audit.ledger_number("eco_econ_param_count"),
        "paper_n_economic_printed": audit.ledger_number("eco_econ_param_count", index=1),
        "paper_install_pct": audit.ledger_number("eco_capex_install", index=1),
        "paper_ev_grid": audit.ledger_number("lca_ev_grid"),
        "paper_dyneema_npv": audit.ledger_number("cf_npv_with_cable"),
        "paper_breakeven_add": audit.ledger_number("C4_additive_breakeven"),
        "paper_payback_1yr_ha": audit.ledger_number("dis_farm_min", index=2),
        "paper_small_payback_lo": abs(audit.ledger_number("dis_small_farm_payback")),
        "paper_small_payback_hi": abs(audit.ledger_number("dis_small_farm_payback", index=1)),
    }
)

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
econ = p.to_frame(group="economic")
econ_table = pd.DataFrame(
    {
        "symbol": econ["symbol"],
        "value": [f"{v:,.10g}" for v in econ["value"]],
        "unit": econ["unit"],
        "tag": econ["tag"],
        "meaning": econ["description"],
        "source": econ["source"],
    },
    index=econ.index.rename("parameter"),
)
econ_table

# %% [markdown]
# ## The cash-flow model
#
# The comparison is a stream of money that stays the same every year. Per year the CableTract
# saves the diesel the tractor would have burned and the tractor's maintenance, and costs its
# own maintenance, any grid electricity and (optionally) a new cable now and then:
#
# $$S = L_\text{ha}\,A\,p_d + f_D\,C_D - f_{CT}\,C_{CT} - p_\text{grid}\,E_\text{grid} - c_\text{cable},$$
#
# with $L_\text{ha}$ = {glue:text}`diesel_l_per_ha:.0f` L/ha, $A$ = {glue:text}`farm_area:.0f`
# ha/yr, $p_d$ = {glue:text}`diesel_price:.2f` EUR/L, $f_D$ = {glue:text}`diesel_maint_pct:.0f` %
# of the tractor price $C_D$ and $f_{CT}$ = {glue:text}`ct_maint_pct:.0f` % of the CableTract
# capex $C_{CT}$. What is put at risk on day one depends on the buyer. A farmer who replaces a
# tractor he would have bought anyway risks only the difference,
# $\Delta = C_{CT} - C_D$ (the *replacement frame*); a farmer who buys the CableTract on top
# of his fleet risks $\Delta = C_{CT}$ (the *additive frame*). Over a horizon of $H$ =
# {glue:text}`horizon_yr:.0f` years at a discount rate $r$ = {glue:text}`rate_pct:.0f` %, with one
# new battery pack $C_\text{bat}$ in year $Y_b$ = {glue:text}`battery_year:.0f`,
#
# $$\mathrm{NPV} = -\Delta + S\,\mathrm{AF}(r,H) - \frac{C_\text{bat}}{(1+r)^{Y_b}},\qquad
# \mathrm{AF}(r,H) = \sum_{t=1}^{H}(1+r)^{-t} = \frac{1-(1+r)^{-H}}{r},$$
#
# and AF = {glue:text}`af:.6f` at the reference. The discounted payback is the first year $n$
# whose cumulative discounted saving covers $\Delta$, interpolated linearly inside that year,
# $n-1+\bigl(\Delta - S\,\mathrm{AF}(r,n-1)\bigr)/\bigl(S\,(1+r)^{-n}\bigr)$; with $r = 0$ it
# collapses to the simple ratio $\Delta/S$, which the tests pin. As an extra not reported in
# the paper (decision D-52) we give the levelised cost per hectare,
# $\bigl((C_{CT} + \mathrm{PV}(C_\text{bat}))\,\mathrm{CRF} + f_{CT}C_{CT} + p_\text{grid}E_\text{grid}\bigr)/A$,
# with the capital recovery factor $\mathrm{CRF} = 1/\mathrm{AF}$ = {glue:text}`crf:.6f`.
#
# ## The reference year
#
# At {glue:text}`farm_area:.0f` ha a year the diesel not burned is worth only
# {glue:text}`fuel_eur:,.0f` EUR. The large line is the {glue:text}`diesel_maint_eur:,.0f` EUR of
# tractor maintenance that disappears with the tractor; the CableTract's own maintenance takes
# {glue:text}`ct_maint_eur:,.1f` EUR of it back, and the off-grid reference buys no
# electricity. The net saving is **{glue:text}`saving_eur:,.1f` EUR a year**. Discounted over the
# horizon it is worth {glue:text}`npv_rep_eur:,.0f` EUR more than the
# {glue:text}`delta_eur:,.0f` EUR increment plus the {glue:text}`battery_pv_eur:,.1f` EUR present
# value of the year-{glue:text}`battery_year:.0f` battery. The increment is repaid in
# **{glue:text}`payback_yr:.2f` years** ({glue:text}`payback_r0_yr:.2f` years without
# discounting).

# %% tags=["hide-input"]
rows = {
    f"Diesel fuel avoided ({p.diesel_l_per_decare * 10:g} L/ha x {p.farm_area_ha_per_yr:g} ha x "
    f"{p.diesel_price_eur_l:.2f} EUR/L)": float(cf.fuel_avoided_eur_per_yr),
    f"Diesel maintenance avoided ({100 * p.diesel_maintenance_frac:g} % x "
    f"{p.diesel_tractor_eur:,.0f} EUR)": float(cf.diesel_maintenance_avoided_eur_per_yr),
    f"CableTract maintenance ({100 * p.cabletract_maintenance_frac:g} % x "
    f"{p.capex_eur:,.0f} EUR)": float(cf.cabletract_maintenance_eur_per_yr),
    "Residual grid electricity (off-grid reference)": float(cf.grid_eur_per_yr),
    "Net annual saving": float(cf.net_saving_eur_per_yr),
    f"Capex difference ({p.capex_eur:,.0f} - {p.diesel_tractor_eur:,.0f})": -delta,
    f"Battery replacement in year {p.battery_replacement_year:g}, present value": -battery_pv,
    f"NPV vs diesel at {100 * p.discount_rate:g} %, {p.horizon_yr:g} yr (replacement frame)": (
        npv_rep
    ),
    "Additive frame NPV (full capex at risk, no tractor retired)": npv_add,
}
cash_table = pd.DataFrame(
    {"EUR": [f"{v:+,.1f}" for v in rows.values()]},
    index=pd.Index(list(rows), name="item (per year unless noted)"),
)
extra = pd.DataFrame(
    {
        "EUR": [
            f"{payback:.3f} yr",
            *(
                f"saving {c['saving']:+,.1f}, NPV {c['npv']:+,.1f}, payback {c['payback']:.3f} yr"
                for c in cable_cases.values()
            ),
        ]
    },
    index=pd.Index(
        [
            f"Discounted payback on the {delta:,.0f} EUR increment",
            *(f"with the {k.capitalize()} cable line (-{v:g} EUR/yr)" for k, v in cables.items()),
        ]
    ),
)
pd.concat([cash_table, extra])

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
years = np.arange(int(p.horizon_yr) + 1)
fig, ax = plotting.figure()
ax.plot(
    years,
    economics.cumulative_discounted_position_eur(p),
    marker="o",
    ms=4,
    color=plotting.COLORS["cabletract"],
    label="reference (no cable line)",
)
ax.plot(
    years,
    economics.cumulative_discounted_position_eur(
        p.replace(cable_replacement_eur_per_yr=cables["dyneema"])
    ),
    marker="o",
    ms=3,
    ls="--",
    color=plotting.COLORS["dyneema"],
    alpha=0.6,
    label=f"with the Dyneema line (-{cables['dyneema']:g} EUR/yr)",
)
ax.axhline(0, color=plotting.COLORS["limit"], ls=":", lw=1)
plotting.mark_reference(ax, payback, 0.0, f"payback {payback:.2f} yr")
plotting.annotate_value(ax, years[-1], npv_rep, f"NPV {npv_rep:+,.0f} EUR", xytext=(-95, -4))
plotting.label(ax, "Year", "Cumulative discounted position [EUR]")
_ = ax.legend(loc="lower right")
# %% [markdown]
# ## NPV and farm size
#
# Only the fuel line grows with the area, at {glue:text}`diesel_l_per_ha:.0f` L/ha, so the NPV is a
# straight line in the farm size for each discount rate. The table and the figure evaluate it
# at the paper's six sizes and three rates in one call. All {glue:text}`n_positive` cells are
# positive; the smallest, {glue:text}`npv_min_cell:,.0f` EUR, is the smallest farm at the highest
# rate. The payback
# at {glue:text}`rate_pct:.0f` % shortens from {glue:text}`payback_1ha:.2f` years at 1 ha/yr to
# {glue:text}`payback_100ha:.2f` years at 100 ha/yr and falls below one year from
# {glue:text}`area_payback_1yr:.1f` ha/yr. The last two columns are the levelised cost per
# hectare of the CableTract and of the diesel tractor, which the paper does not report: at the
# reference {glue:text}`lcoe_ct:.1f` against {glue:text}`lcoe_diesel:.1f` EUR/ha.

# %% tags=["hide-input"]
farm_table = pd.DataFrame(
    {
        **{f"NPV @ {100 * r:g} % [EUR]": farm[f"npv_{100 * r:g}pct_eur"] for r in economics.RATES},
        f"payback @ {100 * p.discount_rate:g} % [yr]": farm["payback_yr"],
        "LCOE CableTract [EUR/ha] (not in paper)": farm["lcoe_eur_per_ha"],
        "LCOE diesel [EUR/ha] (not in paper)": farm["diesel_lcoe_eur_per_ha"],
    }
)
farm_table.index = pd.Index([f"{a:g}" for a in farm.index], name="farm size [ha/yr]")
report.format_table(
    farm_table,
    {c: ("{:+,.0f}" if c.startswith("NPV") else "{:.2f}" if "payback" in c else "{:,.1f}")
     for c in farm_table.columns},
)  # fmt: skip

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Replacement-frame NPV against annual farm area at three discount rates (log axis). Every point of the sweep is above the zero line; labels give the discounted payback at the reference rate. The star is the reference farm.", "name": "fig-economics-npv-farmsize"}}
areas_line = np.geomspace(1, 100, 200)
fig, ax = plotting.figure()
for r in economics.RATES:
    line = economics.npv_replacement_eur(p.replace(farm_area_ha_per_yr=areas_line, discount_rate=r))
    color = economics.RATE_COLORS[r]
    ax.plot(areas_line, line, color=color, lw=1.2)
    ax.plot(
        farm.index,
        farm[f"npv_{100 * r:g}pct_eur"],
        "o",
        color=color,
        label=f"r = {100 * r:g} %",
    )
for area, row in farm.iterrows():
    plotting.annotate_value(
        ax, area, row["npv_8pct_eur"], f"{row['payback_yr']:.2f} yr", xytext=(-10, 8)
    )
ax.axhline(0, color=plotting.COLORS["limit"], ls=":", lw=1)
plotting.mark_reference(ax, p.farm_area_ha_per_yr, npv_rep, "")
ax.set_xscale("log")
plotting.label(ax, "Annual farm area [ha/yr]", "NPV vs diesel, replacement frame [EUR]")
_ = ax.legend(loc="upper left")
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
areas_add = np.geomspace(1, 1000, 200)
fig, ax = plotting.figure()
for keeps, ls, text in ((True, "-", "keeps tractor maintenance (paper, D-23)"),
                        (False, "--", "no maintenance saving (consistent)")):  # fmt: skip
    q = p.replace(farm_area_ha_per_yr=areas_add)
    ax.plot(
        areas_add,
        economics.npv_additive_eur(q, keeps_diesel_maintenance=keeps) / 1e3,
        color=plotting.COLORS["cabletract"],
        ls=ls,
        label=text,
    )
    a_star = float(
        economics.breakeven_farm_area_ha_per_yr(p, additive_keeps_diesel_maintenance=keeps)
    )
    ax.plot([a_star], [0.0], "D", color=plotting.COLORS["reference"], ms=6)
    plotting.annotate_value(
        ax, a_star, 0.0, f"{a_star:.0f} ha/yr", xytext=(-62, 6) if keeps else (6, -14)
    )
ax.axhline(0, color=plotting.COLORS["limit"], ls=":", lw=1)
ax.axvline(unit_capacity_ha, color=plotting.COLORS["limit"], ls="--", lw=1)
plotting.annotate_value(
    ax, unit_capacity_ha, 60, "single-unit capacity", rotation=90, xytext=(-12, 0)
)
plotting.mark_reference(ax, p.farm_area_ha_per_yr, npv_add / 1e3, "")
ax.set_xscale("log")
plotting.label(ax, "Annual farm area [ha/yr]", "NPV vs diesel, additive frame [kEUR]")
_ = ax.legend(loc="upper left")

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
# {glue:text}`tor_tractor_lo:,.0f` EUR, at {glue:text}`tractor_hi_keur:.0f` kEUR
# {glue:text}`tor_tractor_hi:,.0f` EUR. Farm size comes second and never turns the
# sign ({glue:text}`tor_farm_lo:,.0f` to {glue:text}`tor_farm_hi:,.0f` EUR). Exactly
# {glue:text}`n_flips` drivers can take the NPV below zero at their adverse bound: the tractor
# price, the two maintenance fractions (down to {glue:text}`tor_ctm_lo:,.0f` and
# {glue:text}`tor_dm_lo:,.0f` EUR) and the Main Unit price ({glue:text}`tor_mu_lo:,.0f` EUR). Diesel
# price and volume stay positive ({glue:text}`tor_dprice_lo:,.0f` to {glue:text}`tor_dprice_hi:,.0f`
# and {glue:text}`tor_dvol_lo:,.0f` to {glue:text}`tor_dvol_hi:,.0f` EUR), and the battery
# replacement year barely matters ({glue:text}`tor_byear_swing:,.0f` EUR).


# %% tags=["hide-input"] mystnb={"figure": {"caption": "One-at-a-time sensitivity of the replacement-frame NPV at the reference farm size, rate and horizon. Each bar runs from the NPV at one bound of a driver to the NPV at the other (bound values at the bar ends; green raises, orange lowers the NPV). Dashed: the baseline; dotted: NPV = 0. Sorted by swing.", "name": "fig-economics-tornado"}}
def bound_text(value: float, unit: str) -> str:
    """Short label of a driver bound in the unit a reader expects."""
    if unit == "EUR":
        return f"{value / 1e3:g} kEUR"
    if unit == "1/yr":
        return f"{100 * value:g} %"
    if unit == "L/dec":
        return f"{10 * value:g} L/ha"
    return f"{value:g} {unit}"


base = tor.attrs["baseline_npv_eur"]
fig, ax = plotting.figure("wide", figsize=(9.0, 5.4))
for i, (_, row) in enumerate(tor.iterrows()):
    for bound, npv_value in ((row["lower"], row["npv_lower_eur"]),
                             (row["upper"], row["npv_upper_eur"])):  # fmt: skip
        good = npv_value >= base
        color = plotting.COLORS["cabletract"] if good else plotting.COLORS["tractor"]
        ax.barh(i, (npv_value - base) / 1e3, left=base / 1e3, color=color, height=0.62)
        ax.annotate(
            bound_text(bound, row["unit"]),
            (npv_value / 1e3, i),
            xytext=(4 if good else -4, 0),
            textcoords="offset points",
            ha="left" if good else "right",
            va="center",
            fontsize=8,
        )
ax.set_yticks(range(len(tor)), tor["label"])
ax.invert_yaxis()
ax.axvline(base / 1e3, color=plotting.COLORS["reference"], ls="--", lw=1)
ax.axvline(0, color=plotting.COLORS["limit"], ls=":", lw=1.2)
ax.set_xlim((tor["npv_min_eur"].min() - 3500) / 1e3, (tor["npv_max_eur"].max() + 3500) / 1e3)
ax.grid(axis="y", visible=False)
_ = plotting.label(ax, "NPV vs diesel, replacement frame [kEUR]", "")
# %% tags=["hide-input"]
tor_table = pd.DataFrame(
    {
        "bounds": [
            f"{bound_text(lo, u)} / {bound_text(hi, u)}"
            for lo, hi, u in zip(tor["lower"], tor["upper"], tor["unit"], strict=True)
        ],
        "tag": tor["tag"].to_numpy(),
        "NPV at lower [EUR]": [f"{v:+,.0f}" for v in tor["npv_lower_eur"]],
        "NPV at upper [EUR]": [f"{v:+,.0f}" for v in tor["npv_upper_eur"]],
        "swing [EUR]": [f"{v:,.0f}" for v in tor["swing_eur"]],
        "can turn negative": ["yes" if v else "no" for v in tor["crosses_zero"]],
    },
    index=pd.Index(tor["label"].tolist(), name="driver"),
)
tor_table

# %% [markdown]
# ## Life-cycle CO₂
#
# Each machine's footprint per hectare worked is its manufacturing emissions spread over the
# {glue:text}`horizon_yr:.0f`-year life and the {glue:text}`farm_area:.0f` ha a year, plus what it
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
# {glue:text}`ev_grid_kwh:.0f` kWh/ha from a grid at {glue:text}`grid_kg_per_kwh:.3f`
# kg CO₂e/kWh. The totals are {glue:text}`ct_co2:.1f`, {glue:text}`dt_co2:.1f` and
# {glue:text}`ev_co2:.1f` kg CO₂e per hectare-year: the diesel tractor emits
# {glue:text}`ratio_diesel:.2f` times and the electric one {glue:text}`ratio_ev:.2f` times as much
# as the CableTract.

# %% tags=["hide-input"]
lca_table = lca.life_cycle_table(p)
report.format_table(
    lca_table.rename(
        columns={
            "embodied_kg_per_ha_yr": "embodied [kg/ha-yr]",
            "operational_kg_per_ha_yr": "fuel/grid [kg/ha-yr]",
            "total_kg_per_ha_yr": "total [kg/ha-yr]",
            "embodied_kg": "embodied over life [kg CO2e]",
        }
    ),
    {
        "embodied [kg/ha-yr]": "{:.2f}",
        "fuel/grid [kg/ha-yr]": "{:.2f}",
        "total [kg/ha-yr]": "{:.1f}",
        "embodied over life [kg CO2e]": "{:,.0f}",
    },
)

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Life-cycle CO2 per hectare-year at the reference area and horizon, split into manufacture (embodied) and operation (diesel or grid). The CableTract's footprint is all embodied; the diesel tractor's is almost all fuel.", "name": "fig-economics-lca"}}
labels = [lca.VEHICLE_LABELS[v].replace(" (", "\n(") for v in lca.VEHICLES]
emb = [float(co2[v].embodied_kg_per_ha_yr) for v in lca.VEHICLES]
ope = [float(co2[v].operational_kg_per_ha_yr) for v in lca.VEHICLES]
fig, ax = plotting.figure()
x = np.arange(len(labels))
ax.bar(x, emb, color=plotting.COLORS["embodied"], label="embodied (manufacture)")
ax.bar(x, ope, bottom=emb, color=plotting.COLORS["operational"], label="fuel / grid")
for xi, total in zip(x, np.add(emb, ope), strict=True):
    ax.annotate(f"{total:.1f}", (xi, total), xytext=(0, 3), textcoords="offset points",
                ha="center", fontsize=9)  # fmt: skip
ax.set_xticks(x, labels)
ax.set_ylim(0, 1.15 * max(np.add(emb, ope)))
ax.grid(axis="x", visible=False)
plotting.label(ax, "", "Life-cycle CO$_2$ [kg CO$_2$e/(ha yr)]")
_ = ax.legend(loc="upper left")
# %% [markdown]
# The advantage over diesel comes from operation and does not depend on a cleaner grid. The
# advantage over the electric tractor is of a different kind: it comes from manufacture, mostly
# of that tractor's battery, which accounts for {glue:text}`ev_embodied:.1f` of its
# {glue:text}`ev_co2:.1f` kg. Halving the pack to {glue:text}`half_pack_kwh:.0f` kWh would cut
# {glue:text}`ev_halfpack_cut:.1f` kg/ha-yr and bring the ratio down to
# {glue:text}`ratio_ev_halfpack:.2f`. Three further assumptions deserve the reader's attention
# (decisions D-29 and D-30):
#
# * the {glue:text}`ev_grid_kwh:.0f` kWh/ha of the electric tractor is what the paper's {glue:text}`paper_ev_grid:.1f`
#   kg/ha-yr implies; the
#   manufacturer's {glue:text}`ev_grid_kwh_52:.0f` kWh/ha of the competitor table would raise its
#   total to {glue:text}`co2_ev52:.1f` kg;
# * the CableTract inventory does not count the battery replaced in year
#   {glue:text}`battery_year:.0f`; counting it gives
#   {glue:text}`co2_pack:.1f` kg;
# * the inventory's {glue:text}`bom_steel_kg:.0f` kg of structural steel is far below the mass of
#   the Main Unit and the
#   Anchor; with {glue:text}`steel_kg:,.0f` kg of steel the CableTract would reach
#   {glue:text}`co2_steel:.1f` kg, more than the electric tractor. The steel mass is the
#   load-bearing unknown of this comparison.
#
# ## What it means
#
# For a farmer who would otherwise buy a used tractor, the CableTract costs about the same and
# then saves money every year at every farm size we tried, mostly through the tractor's
# maintenance; the payback on the small increment lies between {glue:text}`payback_100ha:.2f` and
# {glue:text}`payback_1ha:.2f` years. That conclusion rests on the purchase-price parity: a tractor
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
# forms; they reproduce every printed number of the paper (tab:cashflow, tab:npv-farmsize to
# the euro, tab:lca to the printed digit). The tornado reproduces the four values the paper
# states and its count of sign-changing drivers, with {glue:text}`n_chosen_drivers` bounds of our
# own. Where the paper
# only approximates, we print the exact value: the NPV with the Dyneema line is
# {glue:text}`dyneema_npv_eur:,.0f` EUR (paper "about {glue:text}`paper_dyneema_npv:+.0f`"), the additive break-even
# {glue:text}`breakeven_add_ha:.1f` ha/yr (paper "about {glue:text}`paper_breakeven_add:.0f`"). Two of the paper's statements
# differ from its own table and we follow the table (decision D-34): the payback drops below one
# year from {glue:text}`area_payback_1yr:.1f` ha/yr, not at {glue:text}`paper_payback_1yr_ha:.0f` ha, and lies between
# {glue:text}`payback_10ha:.2f` and {glue:text}`payback_1ha:.2f` years below 10 ha, not {glue:text}`paper_small_payback_lo:.1f` to
# {glue:text}`paper_small_payback_hi:.1f`.
# The battery is replaced in year {glue:text}`battery_year:.0f` as the paper assumes, although the
# paper's own cycle-life argument points to a later year (decision D-28). Every claim of the chapter is checked in the
# {ref}`audit <ch-audit>`; the selection below sets ours beside the paper's.

# %% tags=["hide-input"]
checks = {c.claim_id: c for c in audit_economics.claim_checks()}
selected = [
    "cf_net_saving",
    "cf_battery_pv",
    "cf_npv",
    "cf_payback",
    "cf_additive",
    "cf_npv_with_cable",
    "npv_1ha_r8",
    "npv_100ha_r8",
    "npv_100ha_payback",
    "tor_tractor_30k",
    "tor_tractor_45k",
    "tor_n_drivers",
    "lca_ct_total",
    "lca_diesel_total",
    "lca_ev_total",
    "lca_ratio_ev",
]
ledger = audit.ledger()["quantity"]
comparison = pd.DataFrame(
    {
        "quantity": [ledger[i] for i in selected],
        "paper": [f"{checks[i].paper:,.6g}" for i in selected],
        "ours": [f"{checks[i].ours:,.6g}" for i in selected],
        "tolerance": [checks[i].tolerance_text for i in selected],
        "status": [checks[i].status for i in selected],
    },
    index=pd.Index(selected, name="claim"),
)
comparison

# %% [markdown]
# ## Away from the reference
#
# The cash-flow model for farm sizes, rates and Main Unit prices other than the reference's. These rows exist for the regression baseline: a formula error that vanishes at the
# reference point still changes them.

# %% tags=["hide-input"]
off_in = pd.DataFrame(
    {
        "farm_area_ha_per_yr": [5.0, 60.0, 200.0],
        "discount_rate": [0.03, 0.12, 0.05],
        "main_unit_eur": [12000.0, 25000.0, 17800.0],
    }
)
off_p = params.reference(**{k: off_in[k].to_numpy() for k in off_in})
report.off_reference_table(
    off_in,
    pd.DataFrame(
        {
            "capex_eur": off_p.capex_eur,
            "npv_replacement_eur": economics.npv_replacement_eur(off_p),
            "npv_additive_eur": economics.npv_additive_eur(off_p),
            "payback_yr": economics.discounted_payback_yr(off_p),
        }
    ),
)

# %% tags=["hide-input"]
report.headline(
    {
        "net_saving_eur_per_yr": cf.net_saving_eur_per_yr,
        "npv_replacement_eur": npv_rep,
        "payback_yr": payback,
        "npv_additive_eur": npv_add,
        "breakeven_additive_ha_per_yr": breakeven_add,
        "battery_replacement_pv_eur": battery_pv,
        "npv_dyneema_eur": cable_cases["dyneema"]["npv"],
        "npv_1ha_8pct_eur": farm.loc[1.0, "npv_8pct_eur"],
        "npv_100ha_8pct_eur": farm.loc[100.0, "npv_8pct_eur"],
        "lcoe_eur_per_ha": economics.lcoe_eur_per_ha(p),
        "tornado_top_swing_eur": tor["swing_eur"].iloc[0],
        "co2_cabletract_kg_per_ha_yr": ct.total_kg_per_ha_yr,
        "co2_diesel_kg_per_ha_yr": dt.total_kg_per_ha_yr,
        "co2_electric_kg_per_ha_yr": ev.total_kg_per_ha_yr,
    }
)

# %% tags=["remove-cell"]
# Reference-value checks against the paper (skipped when a study overrides parameters).
if check_reference:
    from ctlib.audit import assert_reproduced

    assert_reproduced(audit_economics.claim_checks())
