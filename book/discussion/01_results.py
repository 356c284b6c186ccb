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

# %% tags=["parameters"]
# Study knobs (papermill): parameter overrides; paper checks run only without them.
overrides = {}
check_reference = True

# %% tags=["hide-input"]
import logging

import numpy as np
import pandas as pd

from ctlib import audit, economics, envelope, lca, narrative, params, plotting, variants
from ctlib.audit import compaction as audit_compaction
from ctlib.audit import energy as audit_energy
from ctlib.audit import narrative as audit_narrative
from ctlib.book import report
from ctlib.energy import sites

# The field corpus repairs a few invalid outlines with a logged note (see the layout chapter).
logging.getLogger("ctlib.fields_io").addHandler(logging.NullHandler())
logging.getLogger("ctlib.fields_io").propagate = False
plotting.apply_style()
pd.set_option("display.max_colwidth", None)
p = params.reference(**overrides)
check_reference = check_reference and not p.overrides()
k = narrative.key_numbers()
energy = audit_energy.results()
site_ids = list(energy["ids"])
placed = envelope.site_points(p)
compare = variants.compare(p=p)
report.glue_many(
    {
        **{name: value for name, value in k.items()},
        "carriage_mass_kg": p.carriage_mass_kg,
        "pressure_ratio": audit.computed("cmp_pressure_ratio"),
        "area_ratio": audit.computed("cmp_area_ratio"),
        "pv_area_m2": p.pv_area_m2,
        "battery_kwh": p.battery_wh / 1000,
        "n_sites": len(site_ids),
        "n_week_free": sum(w[1] == 0 for w in energy["week"].values()),
        "n_energy_positive": int(placed["energy_positive"].sum()),
        "star_min_h": min(energy["star"].values()),
        "star_max_h": max(energy["star"].values()),
        "n_star_free": sum(v == 0 for v in energy["star"].values()),
        "beauce_min_h": energy["min_grid"]["Beauce_FR"],
        "palencia_min_h": energy["min_grid"]["Palencia_ES"],
        "n_sweep_free": sum(v == 0 for v in energy["min_grid"].values()),
        "farm_area": p.farm_area_ha_per_yr,
        "discount_pct": 100 * p.discount_rate,
        "capex_eur": p.capex_eur,
        "tractor_eur": p.diesel_tractor_eur,
        "increment_eur": p.capex_eur - p.diesel_tractor_eur,
        "env_cells": audit.computed("env_grid"),
        "env_npv_pct": audit.computed("env_npv_positive_rep"),
        "env_add_pct": audit.computed("env_npv_positive_add"),
        "env_energy_pct": audit.computed("env_energy_positive"),
        "env_payback_max": audit.computed("env_payback_max"),
        "env_payback_median": audit.computed("env_payback_median"),
        "plus_tp_ratio": compare.loc["plus", "throughput_dec_per_day_ratio"],
        "plus_capex_ratio": compare.loc["plus", "capex_eur_ratio"],
        "base_payback_mo": compare.loc["baseline", "simple_payback_months"],
        "plus_payback_mo": compare.loc["plus", "simple_payback_months"],
        "uni_payback_mo": compare.loc["unidirectional", "simple_payback_months"],
        "regen_saving_eur": p.regen_drive_eur,
        "diesel_l_ha": p.diesel_l_per_decare * 10,
    }
)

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
fields = audit_compaction.results()["corpus"].loc[list(audit_compaction.EXAMPLE_FIELDS)]
report.format_table(
    fields[["area_m2", "tractor_pct", "carriage_pct", "area_reduction_pct", "index_ratio"]].rename(
        columns={
            "area_m2": "field area [m²]",
            "tractor_pct": "tractor [%]",
            "carriage_pct": "carriage [%]",
            "area_reduction_pct": "reduction [%]",
            "index_ratio": "index ratio [-]",
        }
    ),
    {
        "field area [m²]": "{:,.0f}",
        "tractor [%]": "{:.0f}",
        "carriage [%]": "{:.2f}",
        "reduction [%]": "{:.1f}",
        "index ratio [-]": "{:.1f}",
    },
)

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
bars = pd.Series(
    {
        "diesel: fuel": k["diesel_fuel_kwh_ha"],
        "diesel: drawbar": k["diesel_useful_kwh_ha"],
        "CableTract, one-way": k["energy_noregen_wh_dec"] / 100,
        "CableTract, regen": k["energy_wh_dec"] / 100,
    }
)
colors = [plotting.COLORS["diesel"]] * 2 + [plotting.COLORS["cabletract"]] * 2
fig, ax = plotting.figure("single")
ax.barh(bars.index, bars.to_numpy(), color=colors, alpha=0.85)
ax.set_xscale("log")
# Bars on a log axis need a common left end; 1 kWh/ha is below every bar.
ax.set_xlim(1.0, 2.0 * bars.max())
for y, v in enumerate(bars.to_numpy()):
    plotting.annotate_value(ax, v, y, f"{v:.1f}", xytext=(4, -3))
ax.invert_yaxis()
_ = plotting.label(ax, "Energy per hectare [kWh/ha]", "")

# %% [markdown]
# ## C3 — off-grid, three different claims
#
# "Off-grid" can mean three things, and the model gives three different answers
# (decision D-26):
#
# 1. **Annual energy balance.** Over a year, does the harvest of the linear envelope fit
#    cover the demand of a {glue:text}`farm_area:.0f` ha farm? Yes at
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
paper_class = {
    "Konya_TR": "achievable",
    "Ludhiana_IN": "achievable",
    "SaoPaulo_BR": "achievable",
    "Palencia_ES": "conditional",
    "DesMoines_US": "conditional",
    "Beauce_FR": "not achievable",
}
c3 = pd.DataFrame(
    {
        "site": [sites.load_site(s).name for s in site_ids],
        "GHI [kWh/m²/yr]": [sites.load_site(s).published_ghi_kwh_m2 for s in site_ids],
        "P50 [dec/day]": [energy["pcts"][s][1] for s in site_ids],
        "energy-positive": ["yes" if placed.loc[s, "energy_positive"] else "no" for s in site_ids],
        "best-week grid [h]": [energy["week"][s][1] for s in site_ids],
        "grid at reference [h/yr]": [energy["star"][s] for s in site_ids],
        "fewest grid [h/yr]": [energy["min_grid"][s] for s in site_ids],
        "paper's class": [paper_class[s] for s in site_ids],
    }
).set_index("site")
report.format_table(
    c3,
    {
        "GHI [kWh/m²/yr]": "{:,.0f}",
        "P50 [dec/day]": "{:.1f}",
        "best-week grid [h]": "{:d}",
        "grid at reference [h/yr]": "{:,.0f}",
        "fewest grid [h/yr]": "{:,.0f}",
    },
)

# %% [markdown]
# ## C4 — economics and life-cycle CO₂
#
# At capex parity ({glue:text}`capex_eur:,.0f` EUR against a {glue:text}`tractor_eur:,.0f` EUR
# used tractor) a buyer who replaces the tractor puts only {glue:text}`increment_eur:,.0f` EUR
# at risk. At {glue:text}`farm_area:.0f` ha/yr and {glue:text}`discount_pct:.0f` % the NPV is
# {glue:text}`npv_ref_eur:,.0f` EUR and the discounted payback {glue:text}`payback_ref_yr:.2f`
# years; it drops under one year from {glue:text}`payback_1yr_area_ha:.0f` ha/yr. A buyer who
# keeps the tractor and finances the whole machine sees {glue:text}`npv_additive_eur:,.0f` EUR
# at {glue:text}`farm_area:.0f` ha, and breaks even only at {glue:text}`additive_breakeven_ha:.0f` ha/yr. Life-cycle
# CO₂ is {glue:text}`lca_ct:.1f` kg/ha·yr against {glue:text}`lca_diesel:.1f` for diesel and
# {glue:text}`lca_ev:.1f` for an electric tractor, a factor {glue:text}`lca_ratio:.2f` below
# diesel with no grid electricity in CableTract's operation. The
# {ref}`economics chapter <ch-economics>` has the cash-flow lines and the tornado.

# %% tags=["hide-input"]
farm = economics.farm_size_table(p)
farm.index.name = "farm size [ha/yr]"
report.format_table(
    farm[["npv_5pct_eur", "npv_8pct_eur", "npv_12pct_eur", "payback_yr"]].rename(
        columns={
            "npv_5pct_eur": "NPV 5 % [EUR]",
            "npv_8pct_eur": "NPV 8 % [EUR]",
            "npv_12pct_eur": "NPV 12 % [EUR]",
            "payback_yr": "payback [yr]",
        }
    ),
    {
        "NPV 5 % [EUR]": "{:,.0f}",
        "NPV 8 % [EUR]": "{:,.0f}",
        "NPV 12 % [EUR]": "{:,.0f}",
        "payback [yr]": "{:.2f}",
    },
)

# %% tags=["hide-input"]
co2 = lca.life_cycle_table(p)
report.format_table(
    co2[["embodied_kg_per_ha_yr", "operational_kg_per_ha_yr", "total_kg_per_ha_yr"]].rename(
        columns={
            "embodied_kg_per_ha_yr": "embodied [kg/ha·yr]",
            "operational_kg_per_ha_yr": "operation [kg/ha·yr]",
            "total_kg_per_ha_yr": "total [kg/ha·yr]",
        }
    ),
    {
        "embodied [kg/ha·yr]": "{:.1f}",
        "operation [kg/ha·yr]": "{:.1f}",
        "total [kg/ha·yr]": "{:.1f}",
    },
)

# %% [markdown]
# ## The operating envelope
#
# Over the {glue:text}`env_cells:,.0f` cells of the GHI × farm-size plane of the
# {ref}`envelope chapter <ch-envelope>`, the replacement-frame NPV is positive in
# {glue:text}`env_npv_pct:.0f` % of cells, with a discounted payback of at most
# {glue:text}`env_payback_max:.2f` years (median {glue:text}`env_payback_median:.2f`). The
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
shown = compare[
    ["name", "throughput_dec_per_day", "energy_wh_per_decare", "capex_eur", "simple_payback_months"]
].copy()
shown["non-dominated"] = np.where(variants.non_dominated(compare), "yes", "no")
report.format_table(
    shown.set_index("name").rename(
        columns={
            "throughput_dec_per_day": "throughput [dec/day]",
            "energy_wh_per_decare": "energy [Wh/dec]",
            "capex_eur": "capex [EUR]",
            "simple_payback_months": "payback [months]",
        }
    ),
    {
        "throughput [dec/day]": "{:.1f}",
        "energy [Wh/dec]": "{:.0f}",
        "capex [EUR]": "{:,.0f}",
        "payback [months]": "{:.1f}",
    },
)

# %% tags=["hide-input"]
report.headline(
    {
        "area_reduction_median_pct": k["area_reduction_median_pct"],
        "index_ratio": k["index_ratio"],
        "energy_wh_per_decare": k["energy_wh_dec"],
        "useful_ratio": k["useful_ratio"],
        "primary_ratio": k["primary_ratio"],
        "offgrid_p50_min": k["offgrid_p50_min"],
        "offgrid_p50_max": k["offgrid_p50_max"],
        "npv_ref_eur": k["npv_ref_eur"],
        "payback_ref_yr": k["payback_ref_yr"],
        "npv_additive_eur": k["npv_additive_eur"],
        "lca_ratio": k["lca_ratio"],
    }
)

# %% tags=["remove-cell"]
# Reference-value checks against the paper (skipped when a study overrides parameters).
if check_reference:
    from ctlib.audit import assert_reproduced

    assert_reproduced(audit_narrative.claim_checks())
