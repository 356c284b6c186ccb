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

# %% tags=["parameters"]
# papermill overrides these; the paper's values are checked only when nothing is overridden.
overrides = {}
check_reference = True
alpha = 0.169  # linear harvest coefficient of eq:harvest (D-44)
idle_kwh_per_yr = 438.0  # 50 W all year (D-33); 234 kWh counts the off-season only
wind_kwh_per_yr = 0.0  # eq:harvest is PV only (D-33); 876 kWh adds a flat wind yield

# %% tags=["hide-input"]
import matplotlib.colors as mcolors
import numpy as np
import pandas as pd

from ctlib import economics, energy, envelope, params, plotting
from ctlib.audit import envelope as audit_envelope
from ctlib.book import report

plotting.apply_style()
p = params.reference(**overrides)
check_reference = (
    check_reference
    and not p.overrides()
    and alpha == envelope.ALPHA
    and idle_kwh_per_yr == envelope.IDLE_POWER_W * envelope.HOURS_PER_YEAR / 1000
    and wind_kwh_per_yr == 0.0
)
choices = {"alpha": alpha, "idle_kwh_per_yr": idle_kwh_per_yr}
env = envelope.sweep(p, wind_kwh_per_yr=wind_kwh_per_yr, **choices)
s = env.summary()
sites = envelope.site_points(p, **choices)
fit = energy.harvest_alpha()
capacity = envelope.single_unit_capacity_ha_per_yr(p)
off_season_idle_kwh = 234.0  # idle load outside the working season only (D-33)
flat_wind_kwh = 876.0  # flat yield of the wind turbine (D-33)
alt_idle = envelope.sweep(p, alpha=alpha, idle_kwh_per_yr=off_season_idle_kwh).summary()
alt_wind = envelope.sweep(
    p, alpha=alpha, idle_kwh_per_yr=off_season_idle_kwh, wind_kwh_per_yr=flat_wind_kwh
).summary()
alt_sites = envelope.site_points(p, alpha=alpha, idle_kwh_per_yr=off_season_idle_kwh)
alpha_check = next(c for c in audit_envelope.claim_checks() if c.claim_id == "site_alpha_fit")
cash = economics.annual_cash_flow(p)
delta = float(economics.capex_at_risk_eur(p))
maint_saving = float(
    cash.diesel_maintenance_avoided_eur_per_yr + cash.cabletract_maintenance_eur_per_yr
)
slow = env.payback_yr > envelope.INVESTOR_THRESHOLD_YR
slow_area_max = (
    float(np.broadcast_to(env.area_ha_per_yr, env.shape)[slow].max()) if slow.any() else 0
)
positive_add = env.npv_additive_eur > 0
add_area_min = float(np.broadcast_to(env.area_ha_per_yr, env.shape)[positive_add].min())
breakeven_25 = float(
    (alpha * p.pv_area_m2 * env.ghi_kwh_m2[0] - idle_kwh_per_yr) / env.energy_kwh_per_ha
)

report.glue_many(
    {
        "n_cells": s["cells"],
        "ghi_lo": env.ghi_kwh_m2[0],
        "ghi_hi": env.ghi_kwh_m2[-1],
        "area_lo": env.area_ha_per_yr[0],
        "area_hi": env.area_ha_per_yr[-1],
        "alpha": alpha,
        "alpha_fit": fit.alpha,
        "alpha_fit_lo": min(fit.per_site.values()),
        "alpha_fit_hi": max(fit.per_site.values()),
        "pv_area_m2": p.pv_area_m2,
        "energy_kwh_per_ha": env.energy_kwh_per_ha,
        "idle_kwh": idle_kwh_per_yr,
        "idle_w": idle_kwh_per_yr * 1000 / envelope.HOURS_PER_YEAR,
        "harvest_lo": float(env.harvest_kwh.min()),
        "harvest_hi": float(env.harvest_kwh.max()),
        "grid_price": p.grid_price_eur_kwh,
        "delta_eur": delta,
        "npv_pos_rep": s["npv_positive_replacement_pct"],
        "npv_pos_add": s["npv_positive_additive_pct"],
        "energy_pos": s["energy_positive_pct"],
        "payback_max": s["payback_max_yr"],
        "payback_median": s["payback_median_yr"],
        "payback_min": s["payback_min_yr"],
        "payback_2yr": s["payback_within_threshold_pct"],
        "slow_area_max": slow_area_max,
        "add_area_min": add_area_min,
        "worst_npv": s["worst_npv_replacement_eur"],
        "best_npv": s["best_npv_replacement_eur"],
        "capacity_ha": capacity,
        "breakeven_lowest_ghi_ha": breakeven_25,
        "site_area": envelope.SITE_AREA_HA_PER_YR,
        "beauce_surplus": sites.loc["Beauce_FR", "surplus_kwh"],
        "ludhiana_surplus": sites.loc["Ludhiana_IN", "surplus_kwh"],
        "n_sites_positive": int(sites["energy_positive"].sum()),
        "alt_idle_energy_pos": alt_idle["energy_positive_pct"],
        "alt_wind_energy_pos": alt_wind["energy_positive_pct"],
        "alt_wind_npv_rep": alt_wind["npv_positive_replacement_pct"],
        "alt_wind_npv_add": alt_wind["npv_positive_additive_pct"],
        "alt_beauce_surplus": alt_sites.loc["Beauce_FR", "surplus_kwh"],
        "alt_ludhiana_surplus": alt_sites.loc["Ludhiana_IN", "surplus_kwh"],
        "horizon": p.horizon_yr,
        "rate_pct": 100 * p.discount_rate,
        "diesel_price": p.diesel_price_eur_l,
        "saving_25": float(cash.net_saving_eur_per_yr),
        "maint_saving": maint_saving,
        "maint_years": delta / maint_saving,
        "n_ghi_steps": len(env.ghi_kwh_m2),
        "n_area_steps": len(env.area_ha_per_yr),
        "alpha_tol": alpha_check.abs_tol,
        "off_season_idle_kwh": off_season_idle_kwh,
        "flat_wind_kwh": flat_wind_kwh,
        "investor_yr": envelope.INVESTOR_THRESHOLD_YR,
    }
)

# %% [markdown]
# ## The model of a cell
#
# The grid spans annual global horizontal irradiation from {glue:text}`ghi_lo:.0f` to
# {glue:text}`ghi_hi:.0f` kWh/m² ({glue:text}`n_ghi_steps` linear steps) and worked area from {glue:text}`area_lo:.0f`
# to {glue:text}`area_hi:,.0f` ha a year ({glue:text}`n_area_steps` logarithmic steps), {glue:text}`n_cells:,.0f`
# cells. To keep every cell a closed formula, the hourly energy model is replaced by a linear
# fit of its annual PV yield (eq:harvest),
#
# $$E_\text{harv} = \alpha\,A_\text{PV}\,\text{GHI}, \qquad \alpha = 0.169,$$
#
# with the {glue:text}`pv_area_m2:.0f` m² array of the reference; the energy chapter's fit, the
# median over its six synthetic site-years of the hourly PV model, gives
# {glue:text}`alpha_fit:.4f` (site range {glue:text}`alpha_fit_lo:.3f`–{glue:text}`alpha_fit_hi:.3f`),
# and the tests keep the two within {glue:text}`alpha_tol:.3f` (spec decision D-44). The harvest thus runs from
# {glue:text}`harvest_lo:,.0f` to {glue:text}`harvest_hi:,.0f` kWh a year. Wind is left out,
# as in eq:harvest. The demand is the screening model's {glue:text}`energy_kwh_per_ha:.2f` kWh
# per hectare times the area, plus an idle load of {glue:text}`idle_w:.0f` W around the clock
# ({glue:text}`idle_kwh:.0f` kWh a year, D-33):
#
# $$E_\text{dem} = e_\text{ha}\,A + E_\text{idle}, \qquad
#   E_\text{grid} = \max(0,\ E_\text{dem} - E_\text{harv}).$$
#
# The economics are those of the {ref}`economics chapter <ch-economics>`, called with the area
# and the grid import of every cell as arrays: the annual saving is avoided fuel and tractor
# maintenance less CableTract maintenance and grid electricity at
# {glue:text}`grid_price:.2f` EUR/kWh, discounted at {glue:text}`rate_pct:.0f` % over
# {glue:text}`horizon:.0f` years with one battery replacement. In the replacement frame only the
# {glue:text}`delta_eur:,.0f` EUR difference to a used diesel tractor is at risk; in the
# additive frame the whole machine is.

# %% tags=["hide-input"] mystnb={"figure": {"caption": "The operating envelope. (a) Annual energy balance, harvest minus demand (green: the year's harvest covers the year's work; red: grid energy needed); the black line is the break-even. The six climate sites are placed at 25 ha/yr at their published annual irradiation; the dotted line marks what one unit can cover in a year. (b) Discounted payback of the replacement purchase against a diesel tractor; the red dashed line is the 2-year threshold. Only the smallest farms take longer, and the payback barely depends on the climate.", "name": "fig-envelope-maps"}}
log_a = np.log10(env.area_ha_per_yr)
step = np.diff(log_a).mean()
area_edges = 10 ** np.concatenate(
    [[log_a[0] - step / 2], log_a[:-1] + step / 2, [log_a[-1] + step / 2]]
)
g = env.ghi_kwh_m2
g_step = np.diff(g).mean()
ghi_edges = np.concatenate([[g[0] - g_step / 2], g[:-1] + g_step / 2, [g[-1] + g_step / 2]])

fig, (ax_a, ax_b) = plotting.figure("wide", 1, 2, sharey=True)
limit = np.abs(env.surplus_kwh).max()
mesh = ax_a.pcolormesh(
    area_edges,
    ghi_edges,
    env.surplus_kwh / 1000,
    cmap="RdYlGn",
    norm=mcolors.TwoSlopeNorm(0.0, -limit / 1000, limit / 1000),
    shading="flat",
)
ax_a.contour(env.area_ha_per_yr, g, env.surplus_kwh, levels=[0.0], colors="black", linewidths=1.4)
for sid, row in sites.iterrows():
    ax_a.scatter(
        row["area_ha_per_yr"],
        row["ghi_kwh_m2"],
        color=plotting.SITE_COLORS.get(sid, plotting.COLORS["reference"]),
        edgecolor="black",
        s=40,
        zorder=5,
        label=row["name"],
    )
ax_a.axvline(capacity, color=plotting.COLORS["reference"], ls=":", lw=1)
ax_a.annotate(
    f"one unit ≈ {capacity:.0f} ha/yr",
    (capacity, g[-1]),
    xytext=(-4, -12),
    textcoords="offset points",
    ha="right",
    fontsize=8,
)
fig.colorbar(mesh, ax=ax_a, label="Annual surplus [MWh/yr]")
ax_a.set_xscale("log")
plotting.label(ax_a, "Annual worked area [ha/yr]", "Annual GHI [kWh/m²/yr]", "(a) energy balance")
ax_a.legend(loc="lower left", fontsize=7, ncol=2)

mesh_b = ax_b.pcolormesh(area_edges, ghi_edges, env.payback_yr, shading="flat")
ax_b.contour(
    env.area_ha_per_yr,
    g,
    env.payback_yr,
    levels=[envelope.INVESTOR_THRESHOLD_YR],
    colors=plotting.COLORS["khand"],
    linestyles="--",
    linewidths=1.4,
)
ax_b.set_xscale("log")
fig.colorbar(mesh_b, ax=ax_b, label="Discounted payback [yr]")
ax_b.text(
    0.97,
    0.97,
    f"payback {s['payback_min_yr']:.2f}–{s['payback_max_yr']:.2f} yr"
    f"\nNPV > 0 in {s['npv_positive_replacement_pct']:.0f} % of cells"
    f"\nworst-cell NPV {s['worst_npv_replacement_eur']:+,.0f} EUR"
    f"\nadditive frame: NPV > 0 in {s['npv_positive_additive_pct']:.1f} %",
    transform=ax_b.transAxes,
    ha="right",
    va="top",
    fontsize=8,
    bbox={"boxstyle": "round", "facecolor": "white", "alpha": 0.85},
)
plotting.label(ax_b, "Annual worked area [ha/yr]", "", "(b) payback, replacement frame")
ax_b.grid(False)
_ = ax_a.grid(False)

# %% [markdown]
# ## Two envelopes, not one
#
# **The money side is flat.** In the replacement frame the NPV is positive in
# {glue:text}`npv_pos_rep:.0f` % of the cells. The payback ranges from
# {glue:text}`payback_min:.2f` to {glue:text}`payback_max:.2f` years (median
# {glue:text}`payback_median:.2f`), and {glue:text}`payback_2yr:.1f` % of the cells pay back
# within two years; the others are all farms of at most {glue:text}`slow_area_max:.0f` ha a year.
# The worst cell, the smallest farm, still ends {glue:text}`worst_npv:+,.0f` EUR ahead. The
# reason is the tiny capital at risk: a CableTract costs {glue:text}`delta_eur:,.0f` EUR more
# than the tractor it replaces, and the lower maintenance alone ({glue:text}`maint_saving:,.0f`
# EUR a year) would repay that in {glue:text}`maint_years:.1f` years without any fuel saving;
# every litre of diesel avoided comes on top. Panel (b) hardly depends on the climate, because in most
# of the plane the harvest covers the demand and where it does not, the missing energy is cheap
# next to the diesel it displaces.
#
# The additive frame tells a different story. A farmer who keeps the tractor and buys the whole
# machine on top sees a positive NPV in only {glue:text}`npv_pos_add:.1f` % of the cells, all
# above {glue:text}`add_area_min:.0f` ha a year. "Positive everywhere" therefore holds only for
# a buyer who retires a diesel tractor.
#
# **The energy side is the real boundary.** {glue:text}`energy_pos:.1f` % of the cells are
# annually energy-positive. The break-even line runs diagonally: at the lowest irradiation the
# harvest covers about {glue:text}`breakeven_lowest_ghi_ha:.0f` ha a year, at the highest well
# over the capacity of one unit ({glue:text}`capacity_ha:.0f` ha a year at the off-grid
# throughput; to the right of the dotted line the farm needs a fleet, which the per-hectare
# figures scale to). All {glue:text}`n_sites_positive` sites at {glue:text}`site_area:.0f` ha a
# year lie well inside the positive region, Beauce with the smallest surplus
# ({glue:text}`beauce_surplus:+,.0f` kWh) and Ludhiana with the largest
# ({glue:text}`ludhiana_surplus:+,.0f` kWh).
#
# An annual surplus is a weaker statement than running off grid every hour. The hourly model of
# the {ref}`energy chapter <ch-energy>` shows that even sites with a large annual surplus need
# the grid for some winter hours at the reference battery: the sweep tells where CableTract
# can be sold as an off-grid machine at all, not that it never needs a plug.

# %% tags=["hide-input"]
site_table = sites[["name", "ghi_kwh_m2", "harvest_kwh", "demand_kwh", "surplus_kwh"]].sort_values(
    "surplus_kwh", ascending=False
)
report.format_table(
    site_table.set_index("name"),
    {
        "ghi_kwh_m2": "{:,.0f}",
        "harvest_kwh": "{:,.0f}",
        "demand_kwh": "{:,.0f}",
        "surplus_kwh": "{:+,.0f}",
    },
).rename(
    columns={
        "ghi_kwh_m2": "published GHI [kWh/m²/yr]",
        "harvest_kwh": "harvest [kWh/yr]",
        "demand_kwh": "demand at 25 ha [kWh/yr]",
        "surplus_kwh": "surplus [kWh/yr]",
    }
)

# %% [markdown]
# ## Choices that move the numbers
#
# Two inputs of the sweep are not fixed by the paper (spec decision D-33). The idle load is
# charged all year; counting it only outside the working season ({glue:text}`off_season_idle_kwh:.0f` kWh) raises the
# energy-positive share to {glue:text}`alt_idle_energy_pos:.2f` %, and adding the wind
# turbine's flat yield ({glue:text}`flat_wind_kwh:.0f` kWh a year) on top raises it to
# {glue:text}`alt_wind_energy_pos:.1f` %; with the smaller idle load the site surpluses at
# {glue:text}`site_area:.0f` ha
# become {glue:text}`alt_beauce_surplus:+,.0f` kWh (Beauce) to {glue:text}`alt_ludhiana_surplus:+,.0f`
# kWh (Ludhiana). Both are available as parameters of this chapter
# (`idle_kwh_per_yr`, `wind_kwh_per_yr`). The money side barely moves: with both changes the
# replacement frame stays positive in {glue:text}`alt_wind_npv_rep:.0f` % of the cells and the
# additive frame in {glue:text}`alt_wind_npv_add:.1f` %, because a few hundred kWh of grid
# energy cost little next to the diesel they displace.
#
# ## Comparison with the paper

# %% tags=["hide-input"]
rows = [
    ("cells", "3600", f"{s['cells']:.0f}"),
    ("NPV > 0, replacement frame", "100 %", f"{s['npv_positive_replacement_pct']:.0f} %"),
    ("maximum payback", "3.06 yr", f"{s['payback_max_yr']:.3f} yr"),
    ("median payback", "1.12 yr", f"{s['payback_median_yr']:.3f} yr"),
    ("cells within 2 yr", "most", f"{s['payback_within_threshold_pct']:.1f} %"),
    ("NPV > 0, additive frame", "≈22 %", f"{s['npv_positive_additive_pct']:.2f} %"),
    ("annually energy-positive cells", "≈85 %", f"{s['energy_positive_pct']:.2f} %"),
    ("worst-cell NPV", "positive", f"{s['worst_npv_replacement_eur']:+,.1f} EUR"),
    ("sites energy-positive at 25 ha", "all six", f"{int(sites['energy_positive'].sum())} of 6"),
    ("harvest coefficient α", "0.169", f"{fit.alpha:.4f} (fit), {alpha} (used)"),
]
pd.DataFrame(rows, columns=["quantity", "paper", "ours"]).set_index("quantity")

# %% [markdown]
# All the paper's envelope statistics are reproduced. Two details of its figure caption deserve
# a remark: it labels panel (a) as a PV and wind balance, while eq:harvest, which its numbers
# need, has no wind term; and its "most cells within {glue:text}`investor_yr:.0f` years" is, precisely, two cells in
# three. Every claim is checked in the {ref}`audit <ch-audit>`.

# %% [markdown]
# ## Away from the reference
#
# The single-unit capacity and the NPV for designs other than the reference. These rows exist for the regression baseline: a formula error that vanishes at the
# reference point still changes them.

# %% tags=["hide-input"]
off_in = pd.DataFrame(
    {
        "span_m": [30.0, 80.0, 120.0],
        "draft_n": [2500.0, 1200.0, 4000.0],
        "pv_area_m2": [8.0, 25.0, 40.0],
    }
)
off_p = [params.reference(**row) for row in off_in.to_dict("records")]
report.off_reference_table(
    off_in,
    pd.DataFrame(
        {
            "capacity_ha_per_yr": [envelope.single_unit_capacity_ha_per_yr(q) for q in off_p],
            "npv_replacement_eur": [float(economics.npv_replacement_eur(q)) for q in off_p],
        }
    ),
)

# %% tags=["hide-input"]
report.headline(
    {
        "npv_positive_replacement_pct": s["npv_positive_replacement_pct"],
        "npv_positive_additive_pct": s["npv_positive_additive_pct"],
        "energy_positive_pct": s["energy_positive_pct"],
        "payback_max_yr": s["payback_max_yr"],
        "payback_median_yr": s["payback_median_yr"],
        "payback_min_yr": s["payback_min_yr"],
        "worst_npv_replacement_eur": s["worst_npv_replacement_eur"],
        "alpha_fit": fit.alpha,
        "beauce_surplus_kwh": sites.loc["Beauce_FR", "surplus_kwh"],
        "ludhiana_surplus_kwh": sites.loc["Ludhiana_IN", "surplus_kwh"],
    }
)

# %% tags=["remove-cell"]
# Reference-value checks against the paper (skipped when a study overrides parameters).
if check_reference:
    from ctlib.audit import assert_reproduced

    assert_reproduced(audit_envelope.claim_checks())
