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

# %% tags=["parameters"]
# papermill overrides these; the paper's values are checked only when nothing is overridden.
overrides = {}
check_reference = True

# %% tags=["hide-input"]
import pandas as pd

from ctlib import audit, competitors, params
from ctlib.audit import competitors as audit_competitors
from ctlib.book import report

p = params.reference(**overrides)
check_reference = check_reference and not p.overrides()
table = competitors.table(p)
ct = competitors.cabletract_row(p)
fuel = competitors.diesel_fuel_kwh_per_ha(p)
useful = competitors.diesel_useful_kwh_per_ha(p)
lowest = table["energy_kwh_per_ha"].idxmin()

report.glue_many(
    {
        "ct_energy": ct["energy_kwh_per_ha"],
        "ct_capex": ct["capex_eur"],
        "ct_payback": ct["payback_yr"],
        "ct_kw": ct["kw"],
        "motor_cont_kw": ct["motor_continuous_kw"],
        "motor_peak_kw": ct["motor_peak_kw"],
        "farm_area": p.farm_area_ha_per_yr,
        "diesel_l_per_ha": 10 * p.diesel_l_per_decare,
        "diesel_kwh_per_l": competitors.DIESEL_KWH_PER_L,
        "diesel_fuel": fuel,
        "diesel_useful": useful,
        "drawbar_pct": 100 * competitors.DIESEL_DRAWBAR_SHARE,
        "ratio_useful": useful / ct["energy_kwh_per_ha"],
        "ratio_fuel": fuel / ct["energy_kwh_per_ha"],
        "lowest_name": lowest,
        "lowest_energy": table.loc[lowest, "energy_kwh_per_ha"],
        "n_rows": len(table),
        "paper_ct_energy": audit.ledger_number("comp_cabletract", index=2),
        "paper_ct_capex": f"{audit.ledger_number('comp_cabletract', index=3):,.0f}".replace(
            ",", " "
        ),
        "paper_ct_payback": audit.ledger_number("comp_cabletract", index=4),
        "paper_diesel_useful": audit.ledger_number("comp_diesel_useful"),
    }
)

# %% [markdown]
# ## The table

# %% tags=["hide-input"]
shown = pd.DataFrame(
    {
        "form factor": table["form_factor"],
        "powertrain": table["powertrain"],
        "kW": [
            f"{v:.1f}" if k == competitors.CABLETRACT else f"{v:g}" for k, v in table["kw"].items()
        ],
        "energy [kWh/ha]": [
            f"{v:.2f}" if k == competitors.CABLETRACT else f"{v:g}"
            for k, v in table["energy_kwh_per_ha"].items()
        ],
        "capex [EUR]": [f"{v:,.0f}" for v in table["capex_eur"]],
        "payback [yr]": [v if isinstance(v, str) else f"{v:.2f}" for v in table["payback_yr"]],
        "off grid": table["off_grid"],
    },
    index=table.index,
)
shown

# %% [markdown]
# The CableTract row: {glue:text}`ct_energy:.2f` kWh per hectare is the screening model's
# energy per decare, delivered at the battery terminals; the capex is the itemised
# {glue:text}`ct_capex:,.0f` EUR; the payback, {glue:text}`ct_payback:.2f` years, is the
# discounted payback of the replacement purchase at {glue:text}`farm_area:.0f` ha a year from
# the {ref}`economics chapter <ch-economics>`. The power column shows
# {glue:text}`ct_kw:.1f` kW, the charge and discharge limit of the battery and so the most
# electrical power the system can handle; the pulling motor itself is rated
# {glue:text}`motor_cont_kw:.1f` kW continuous and {glue:text}`motor_peak_kw:.1f` kW peak
# (spec decision D-31).
#
# ## Reading it fairly
#
# The columns do not measure the same thing in every row. Energy per hectare is delivered
# electricity for the battery machines but primary fuel for the diesel tractor:
# {glue:text}`diesel_l_per_ha:.0f` L/ha at about {glue:text}`diesel_kwh_per_l:.0f` kWh per litre
# is {glue:text}`diesel_fuel:.0f` kWh/ha, of which some {glue:text}`drawbar_pct:.0f` %, about
# {glue:text}`diesel_useful:.0f` kWh/ha, reaches the drawbar. Against that useful work the
# CableTract uses {glue:text}`ratio_useful:.1f` times less energy; against the fuel,
# {glue:text}`ratio_fuel:.0f` times less, but most of that second factor is the loss of any
# combustion engine, not a merit of the cable. The paybacks are also not comparable: the
# competitors' ranges are their makers' own scenarios, CableTract's is our replacement-frame
# figure, which assumes a tractor is retired (the additive frame is far less favourable, see
# the {ref}`envelope <ch-envelope>`).
#
# With those caveats, CableTract occupies a particular cell: light and medium tillage, off-grid
# capable, and a short payback when it replaces a tractor. It is not best on every column:
# the {glue:text}`lowest_name` needs only {glue:text}`lowest_energy:g` kWh/ha because it sprays
# rather than pulls, the Naio weeders cost about as much, and the battery tractors are far more
# powerful and work at tractor speed.
#
# ## Comparison with the paper
#
# The six bundled rows are the paper's table. The computed CableTract row gives
# {glue:text}`ct_energy:.3f` kWh/ha, {glue:text}`ct_capex:,.0f` EUR and
# {glue:text}`ct_payback:.3f` years against the paper's {glue:text}`paper_ct_energy:.2f` kWh/ha,
# {glue:text}`paper_ct_capex` EUR and {glue:text}`paper_ct_payback:.1f` years, and the diesel
# tractor's useful work {glue:text}`diesel_useful:.1f` kWh/ha against its
# ≈{glue:text}`paper_diesel_useful:.0f`.
# Every claim is checked in the {ref}`audit <ch-audit>`.

# %% [markdown]
# ## Away from the reference
#
# CableTract's row of the comparison for designs other than the reference. These rows exist for the regression baseline: a formula error that vanishes at the
# reference point still changes them.

# %% tags=["hide-input"]
off_in = pd.DataFrame(
    {
        "span_m": [30.0, 80.0, 120.0],
        "draft_n": [2500.0, 1200.0, 4000.0],
        "battery_wh": [4000.0, 9000.0, 20000.0],
    }
)
off_rows = [competitors.cabletract_row(params.reference(**r)) for r in off_in.to_dict("records")]
report.off_reference_table(
    off_in, pd.DataFrame(off_rows)[["kw", "energy_kwh_per_ha", "capex_eur", "payback_yr"]]
)

# %% tags=["hide-input"]
report.headline(
    {
        "cabletract_energy_kwh_per_ha": ct["energy_kwh_per_ha"],
        "cabletract_capex_eur": ct["capex_eur"],
        "cabletract_payback_yr": ct["payback_yr"],
        "cabletract_power_kw": ct["kw"],
        "diesel_useful_kwh_per_ha": useful,
        "ratio_useful_work": useful / ct["energy_kwh_per_ha"],
    }
)

# %% tags=["remove-cell"]
# Reference-value checks against the paper (skipped when a study overrides parameters).
if check_reference:
    from ctlib.audit import assert_reproduced

    assert_reproduced(audit_competitors.claim_checks())
