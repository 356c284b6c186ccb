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
# (ch-energy)=
# # Energy: sun, wind and a battery on six sites
#
# The screening model of the reference chapter treats the harvest as two flat powers. That
# hides the real difficulty of running a field machine off its own panels: the load comes
# every day, the sun does not. This chapter asks, hour by hour over a whole year, how much
# work the harvest of the reference hardware (a horizontal {glue:text}`area_m2:.0f` m² PV array, a
# {glue:text}`rated_power_w:.0f` W vertical-axis turbine and a {glue:text}`battery_kwh:.0f` kWh
# battery) can carry at six farming sites, how often the grid has to step
# in, and how much bigger the hardware would need to be to avoid that. It also fits the
# single coefficient α that the operating-envelope chapter uses to turn annual irradiation
# into annual harvest.

# %% tags=["parameters"]
# papermill overrides these; the paper's values are checked only when nothing is overridden.
overrides = {}
check_reference = True
pv_model = "paper"  # or "pvlib": the physical chain of the validation chapter (04b)

# %% tags=["hide-input"]
import inspect

import numpy as np
import pandas as pd
from matplotlib.colors import Normalize

from ctlib import audit, params, plotting, screening
from ctlib.audit import energy as audit_energy
from ctlib.book import report
from ctlib.energy import analysis, battery, figures, pv, sites, weather, wind

plotting.apply_style()
p = params.reference(**overrides)
check_reference = check_reference and not p.overrides() and pv_model == "paper"
e_dec_wh = float(screening.evaluate(p).scalar()["energy_wh_per_decare"])
area_m2 = float(p.pv_area_m2)
battery_wh = float(p.battery_wh)

ids = sites.site_ids()
site = {s: sites.load_site(s) for s in ids}
wx = {s: weather.site_weather(s) for s in ids}
names = {s: site[s].name for s in ids}
rows = pd.Index([names[s].split(",")[0] for s in ids], name="site")  # table rows: place names

ghi = {s: wx[s].annual_ghi_kwh_m2 for s in ids}
dev_pct = {s: 100 * (ghi[s] / site[s].published_ghi_kwh_m2 - 1) for s in ids}
clip_pct = {s: 100 * weather.clear_sky_clipping_share(site[s]) for s in ids}
daily = {s: analysis.daily_decares(wx[s], area_m2, e_dec_wh, pv_model=pv_model) for s in ids}
pcts = {s: analysis.percentiles(daily[s]) for s in ids}
start_day = {s: analysis.brightest_window(wx[s]) for s in ids}
week = {
    s: analysis.simulate_window(wx[s], start_day[s], 7, area_m2, battery_wh, pv_model=pv_model)
    for s in ids
}
areas = analysis.SWEEP_AREAS_M2
caps = analysis.SWEEP_BATTERY_WH
sweep = analysis.grid_hours_sweep([wx[s] for s in ids], areas, caps, pv_model=pv_model)
star_runs = {s: analysis.simulate_year(wx[s], area_m2, battery_wh, pv_model=pv_model) for s in ids}
star = {s: int(star_runs[s].grid_hours) for s in ids}
min_grid = {s: int(sweep[k].min()) for k, s in enumerate(ids)}
zero_cells = sweep == 0  # (site, battery, area)
area_zero = float(areas[zero_cells.any(axis=(0, 1))].min()) if zero_cells.any() else np.nan
fit = analysis.harvest_alpha(ids, area_m2, pv_model=pv_model)
konya_plus = int(
    analysis.simulate_year(
        wx["Konya_TR"], area_m2 + audit_energy.MODULE_AREA_M2, battery_wh, pv_model=pv_model
    ).grid_hours
)
_, hour, _ = weather.calendar()
load_day_w = battery.duty_load_w(hour[:24])
annual_load_kwh = 365 * load_day_w.sum() / 1e3
harvest_kwh = {s: analysis.harvest_w(wx[s], area_m2, pv_model).sum() / 1e3 for s in ids}
week_grid_total = sum(int(week[s][0].grid_hours) for s in ids)
week_soc_low_pct = min(100 * week[s][0].soc_low_wh / battery_wh for s in ids)
week_soc_high_pct = max(100 * week[s][0].soc_high_wh / battery_wh for s in ids)
p50 = {s: pcts[s][1] for s in ids}
paper_value = {c.claim_id: c.paper for c in audit_energy.claim_checks()}
duty = inspect.signature(battery.duty_load_w).parameters  # model defaults, for the prose
bat = inspect.signature(battery.dispatch).parameters

report.glue_many(
    {
        "area_m2": area_m2,
        "battery_kwh": battery_wh / 1e3,
        "e_dec_wh": e_dec_wh,
        "n_sites": len(ids),
        "rated_speed": wind.rated_speed_m_s(),
        "rated_power_w": wind.RATED_POWER_W,
        "swept_m2": wind.SWEPT_AREA_M2,
        "power_coeff": wind.POWER_COEFF,
        "air_density": wind.AIR_DENSITY_KG_M3,
        "cut_in": wind.CUT_IN_M_S,
        "cut_out": wind.CUT_OUT_M_S,
        "hours_per_year": f"{weather.HOURS_PER_YEAR:,}".replace(",", " "),
        "other_weeks": weather.HOURS_PER_YEAR // (24 * 7) - 1,
        "diurnal_k": weather.DIURNAL_AMPLITUDE_K,
        "diurnal_peak_h": weather.DIURNAL_PEAK_HOUR,
        "module_eff": pv.MODULE_EFF,
        "soiling": pv.SOILING_FACTOR,
        "inverter_eff": pv.INVERTER_EFF,
        "alpha_ideal": pv.MODULE_EFF * pv.SOILING_FACTOR * pv.INVERTER_EFF,
        "active_kw": duty["active_w"].default / 1e3,
        "idle_w": duty["idle_w"].default,
        "start_hour": float(duty["start_hour"].default),
        "end_hour": float(duty["end_hour"].default),
        "bat_max_kw": max(bat["max_charge_w"].default, bat["max_discharge_w"].default) / 1e3,
        "bat_eta_pct": 100 * bat["eta_charge"].default,
        "soc_min_pct": 100 * bat["soc_min_frac"].default,
        "soc_max_pct": 100 * bat["soc_max_frac"].default,
        "load_day_kwh": load_day_w.sum() / 1e3,
        "annual_load_kwh": annual_load_kwh,
        "dev_max_five": max(abs(dev_pct[s]) for s in ids if s != "Ludhiana_IN"),
        "dev_ludhiana": dev_pct["Ludhiana_IN"],
        "clip_ludhiana": clip_pct["Ludhiana_IN"],
        "kt_year_ludhiana": weather.clearness_scaled_annual_kwh_m2(site["Ludhiana_IN"]),
        "published_ludhiana": site["Ludhiana_IN"].published_ghi_kwh_m2,
        "clip_konya": clip_pct["Konya_TR"],
        "clip_beauce": clip_pct["Beauce_FR"],
        "p50_low": min(p50.values()),
        "p50_high": max(p50.values()),
        "p50_low_site": names[min(p50, key=p50.get)],
        "p50_high_site": names[max(p50, key=p50.get)],
        "p10_beauce": pcts["Beauce_FR"][0],
        "p10_ludhiana": pcts["Ludhiana_IN"][0],
        "week_grid_total": week_grid_total,
        "week_soc_low": week_soc_low_pct,
        "week_soc_high": week_soc_high_pct,
        "start_saopaulo": start_day["SaoPaulo_BR"],
        "star_konya": star["Konya_TR"],
        "star_saopaulo": star["SaoPaulo_BR"],
        "star_min": min(star.values()),
        "star_max": max(star.values()),
        "min_palencia": min_grid["Palencia_ES"],
        "min_beauce": min_grid["Beauce_FR"],
        "min_konya": min_grid["Konya_TR"],
        "min_desmoines": min_grid["DesMoines_US"],
        "konya_plus": konya_plus,
        "module_m2": audit_energy.MODULE_AREA_M2,
        "paper_min_palencia": paper_value["p3_palencia_min_grid"],
        "paper_min_beauce": paper_value["p3_beauce_min_grid"],
        "paper_star_saopaulo": paper_value["p3_saopaulo_grid"],
        "paper_star_konya": paper_value["p3_konya_grid"],
        "paper_alpha": float(audit.ledger().loc["site_alpha_fit", "value"]),
        "harvest_konya_kwh": harvest_kwh["Konya_TR"],
        "harvest_beauce_kwh": harvest_kwh["Beauce_FR"],
        "harvest_max_kwh": max(harvest_kwh.values()),
        "alpha": fit.alpha,
        "alpha_min": min(fit.per_site.values()),
        "alpha_max": max(fit.per_site.values()),
        "area_min": float(areas[0]),
        "area_zero": area_zero,
        "area_max": float(areas[-1]),
        "cap_min_kwh": float(caps[0] / 1e3),
        "cap_max_kwh": float(caps[-1] / 1e3),
    }
)

# %% [markdown]
# ## Six sites
#
# The site library (`data/sites.csv`) holds {glue:text}`n_sites` locations chosen by the
# paper to span the climates a farm might face, from the Anatolian steppe to the Paris basin
# and from the Punjab to the São Paulo plateau. For each we keep its coordinates, the annual
# global horizontal irradiation (GHI) published by a solar-resource database, and twelve
# monthly values each of clearness index, mean wind speed and mean air temperature: that is
# all the hourly model is given. Adding a row adds a site to this chapter and to the
# {ref}`site atlas <ch-atlas>`.
#
# The last two columns of the table compare the published irradiation with that of the
# synthetic year described below. Five sites come within {glue:text}`dev_max_five:.1f` %;
# Ludhiana comes out {glue:text}`dev_ludhiana:.1f` %, as in the paper. The paper puts this down
# to latitude, but São Paulo lies closer to the equator and matches. Two things add up instead:
# the bundled monthly clearness indices of Ludhiana (with its monsoon months) imply only
# {glue:text}`kt_year_ludhiana:,.0f` kWh/m² before any clipping, short of the published
# {glue:text}`published_ludhiana:,.0f`, and the clear-sky cap of the synthesiser removes
# {glue:text}`clip_ludhiana:.1f` % of the clearness-scaled irradiance there, as it does at the
# other clear-sky site, Konya ({glue:text}`clip_konya:.1f` %), against
# {glue:text}`clip_beauce:.1f` % in cloudy Beauce.

# %% tags=["hide-input"]
tab_sites = pd.DataFrame(
    {
        "latitude [°]": [site[s].lat_deg for s in ids],
        "climate": [site[s].climate for s in ids],
        "published GHI [kWh/m²/yr]": [site[s].published_ghi_kwh_m2 for s in ids],
        "source": [site[s].ghi_source for s in ids],
        "synthesised GHI [kWh/m²/yr]": [ghi[s] for s in ids],
        "deviation [%]": [dev_pct[s] for s in ids],
    },
    index=rows,
)
report.format_table(
    tab_sites,
    {
        "latitude [°]": "{:.2f}",
        "published GHI [kWh/m²/yr]": "{:,.0f}",
        "synthesised GHI [kWh/m²/yr]": "{:,.0f}",
        "deviation [%]": "{:+.1f}",
    },
)

# %% [markdown]
# ## An hourly year from twelve numbers a month
#
# The synthesiser (`ctlib.energy.weather.synthesise`) turns the monthly statistics into
# {glue:text}`hours_per_year` hours of a non-leap year. For day $n$ and clock hour $h$ the sun's position follows
# from Cooper's declination and the hour angle at mid-hour in local solar time,
#
# $$\delta = 23.45^\circ \sin\frac{2\pi(284+n)}{365},\qquad
# \cos z = \sin\varphi\sin\delta + \cos\varphi\cos\delta\cos\omega,\quad
# \omega = 15^\circ(h + 0.5 - 12).$$
#
# The top-of-atmosphere irradiance on the ground plane,
# $G_{ET} = 1361\,(1 + 0.033\cos\tfrac{2\pi n}{365})\cos z$, is scaled by the month's clearness
# index $K_t$ and by a random cloud factor $c = 2\,\mathrm{Beta}(4,4)$ (mean 1, between 0 and
# 2), and the result may not exceed the Haurwitz clear-sky irradiance:
#
# $$G = \min\!\left(K_t\, G_{ET}\, c,\; 1098\cos z\, e^{-0.057/\cos z}\right).$$
#
# Wind is drawn hour by hour from a Weibull distribution of shape 2 whose mean is the month's
# mean speed, and the air temperature swings {glue:text}`diurnal_k:.0f` K either side of the
# monthly mean, warmest at {glue:text}`diurnal_peak_h:02.0f`:00. The random draws come from one generator per site, seeded with the CRC-32 of the
# site id, so every run of the book produces the same year (spec decisions D-17, D-18). The
# same hourly model also runs on a real typical-year file, EPW or PVGIS
# (`ctlib.energy.tmy.read_typical_year`).
#
# ## Harvest, load and battery
#
# Both harvesters follow the paper. The array is horizontal; its output is
#
# $$P_{PV} = G\,A\;0.20\,[1 - 0.004\,(T_\text{cell} - 25)]\;0.95\cdot 0.96,
# \qquad T_\text{cell} = T_\text{air} + 25\ \text{K},$$
#
# with soiling and inverter factors of {glue:text}`soiling:.2f` and {glue:text}`inverter_eff:.2f`. The turbine gives
# $P_w = \min(\tfrac12\rho A_s v^3 C_p,\ 600\ \text{W})$ with $A_s$ = {glue:text}`swept_m2:.0f` m²,
# $C_p$ = {glue:text}`power_coeff:.2f` and $\rho$ = {glue:text}`air_density:.3f` kg/m³, between
# {glue:text}`cut_in:.1f` and {glue:text}`cut_out:.0f` m/s; it reaches its nameplate at
# {glue:text}`rated_speed:.1f` m/s.
#
# The load is the duty cycle of the co-designed machine: {glue:text}`active_kw:.0f` kW from
# {glue:text}`start_hour:02.0f`:00 to {glue:text}`end_hour:02.0f`:00 and {glue:text}`idle_w:.0f` W of
# housekeeping at all other hours, {glue:text}`load_day_kwh:.1f` kWh a day. It runs every day
# of the year (decision D-16), {glue:text}`annual_load_kwh:,.0f` kWh in all; at Konya the
# reference hardware harvests {glue:text}`harvest_konya_kwh:,.0f` kWh a year and at Beauce
# {glue:text}`harvest_beauce_kwh:,.0f` kWh, so at no site does the harvest cover the annual
# load, and some grid hours are unavoidable whatever the battery.
#
# Each hour the battery (`ctlib.energy.battery.dispatch`) takes the surplus or covers the
# deficit: at most {glue:text}`bat_max_kw:.0f` kW either way, {glue:text}`bat_eta_pct:.0f` %
# efficient in each direction, its state of charge held between {glue:text}`soc_min_pct:.0f` % and
# {glue:text}`soc_max_pct:.0f` % of capacity, starting the year half full. A surplus that does not
# fit is curtailed, a deficit it cannot cover is imported; an hour with any import is a *grid
# hour*. The dispatch carries all scenarios along at once (sites × PV areas × battery sizes
# as array axes), so the whole sweep of the last figure is one pass through the year.
#
# ## Typical days
#
# The first question ignores the battery: how many decares could each day's harvest alone
# pay for, at the {glue:text}`e_dec_wh:.1f` Wh per decare of the reference? The calendar
# below shows it for every day of the year, and the table its spread. The medians run from
# {glue:text}`p50_low:.1f` decares a day ({glue:text}`p50_low_site`) to
# {glue:text}`p50_high:.1f` ({glue:text}`p50_high_site`). The low tail differs more than the
# median: one day in ten at Beauce covers less than {glue:text}`p10_beauce:.1f` decares,
# while Ludhiana's dry season keeps its tenth percentile at {glue:text}`p10_ludhiana:.1f`.

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Decares a day the harvest of 15 m² of PV and the 600 W turbine alone could pay for, day by day (rows: months, columns: day of the month; blank cells do not exist). Summer bands stand out at the northern sites; São Paulo's year is flatter and peaks in its January summer; Ludhiana dips in the monsoon months.", "name": "fig-energy-calendar"}}
vmax = float(np.ceil(max(d.max() for d in daily.values())))
norm = Normalize(0, vmax)
fig, axes = plotting.figure("grid", 2, 3, sharex=True, sharey=True)
for ax, s in zip(axes.flat, ids, strict=True):
    image = figures.calendar_panel(ax, daily[s], norm, names[s])
for ax in axes[0]:
    ax.set_xlabel("")
for ax in axes[:, 1:].flat:
    ax.set_ylabel("")
_ = fig.colorbar(image, ax=axes, shrink=0.8, label="Daily area on harvest alone [decares/day]")

# %% tags=["hide-input"]
tab_pcts = pd.DataFrame(
    {
        "P10": [pcts[s][0] for s in ids],
        "P50": [pcts[s][1] for s in ids],
        "P90": [pcts[s][2] for s in ids],
        "paper P10/P50/P90": [
            "{:.1f} / {:.1f} / {:.1f}".format(*audit_energy.PAPER_PCTS[s]) for s in ids
        ],
    },
    index=rows.rename("site [decares/day]"),
)
report.format_table(tab_pcts, {"P10": "{:.1f}", "P50": "{:.1f}", "P90": "{:.1f}"})

# %% [markdown]
# ## The best week
#
# Next the battery joins. For each site the simulation runs the seven consecutive days with
# the most irradiation (the window lies inside the calendar year), starting half charged with
# the reference hardware. Northern sites land in June or early July, Ludhiana in May before
# the monsoon, and São Paulo on day {glue:text}`start_saopaulo` of its southern summer. At
# every site the week needs {glue:text}`week_grid_total` grid hours: the state of charge
# stays between {glue:text}`week_soc_low:.0f` % and {glue:text}`week_soc_high:.0f` % of
# capacity, the top of the band being reached most afternoons and the surplus curtailed.

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Each site's brightest week with 15 m² of PV, the turbine and a 9 kWh battery. Stacked areas: PV and wind power; blue steps: battery (positive when discharging); red: grid import, which stays at zero all week everywhere; black (right axis): state of charge within its shaded 10-95 % band.", "name": "fig-energy-best-week"}}
fig, axes = plotting.figure("grid", 2, 3, figsize=(11.0, 7.0))
for k, (ax, s) in enumerate(zip(axes.flat, ids, strict=True)):
    result, flows = week[s]
    right = figures.week_panel(ax, result, flows, battery_wh, start_day[s], names[s])
    ax.set_ylim(-3.0, 3.0)
    if k % 3 != 2:
        right.set_ylabel("")
    if k % 3 != 0:
        ax.set_ylabel("")
    if k < 3:
        ax.set_xlabel("")
handles, labels = figures.week_legend_handles(axes[0, 0], right)
_ = fig.legend(handles, labels, loc="outside lower center", ncol=5)

# %% [markdown]
# ## A whole year of grid backup
#
# The other {glue:text}`other_weeks` weeks decide whether the machine can do without the grid. The maps below
# count the grid hours of a full year for PV areas from {glue:text}`area_min:.0f` to
# {glue:text}`area_max:.0f` m² and batteries from {glue:text}`cap_min_kwh:.0f` to
# {glue:text}`cap_max_kwh:.0f` kWh, at all six sites (the paper shows three).
# At the reference hardware (star) every site needs between {glue:text}`star_min` and
# {glue:text}`star_max` grid hours a year: the winter days are too short for the every-day
# duty. Growing the hardware helps up to a point; the best corner of the map still needs
# {glue:text}`min_palencia` hours at Palencia and {glue:text}`min_beauce` at Beauce, while Konya
# falls to {glue:text}`min_konya` and Des Moines to {glue:text}`min_desmoines`. Only Ludhiana
# and São Paulo reach zero, and only with at least {glue:text}`area_zero:.0f` m² of PV.

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Annual grid hours over PV area and battery size at the six sites (colour on a log(1 + hours) scale shared by all panels). The white star is the reference hardware with its value computed directly; the circle marks the smallest value of the sweep. Beauce never falls below several hundred hours.", "name": "fig-energy-grid-hours"}}
norm = Normalize(0, float(np.log1p(sweep.max())))
fig, axes = plotting.figure("grid", 2, 3, sharex=True, sharey=True)
for k, (ax, s) in enumerate(zip(axes.flat, ids, strict=True)):
    image = figures.grid_hours_panel(
        ax, sweep[k], areas, caps, norm, star[s], (area_m2, battery_wh), names[s]
    )
for ax in axes[0]:
    ax.set_xlabel("")
for ax in axes[:, 1:].flat:
    ax.set_ylabel("")
bar = fig.colorbar(image, ax=axes, shrink=0.8, label="Grid hours per year")
ticks = np.array([0, 10, 100, 1000, 3000])
bar.set_ticks(np.log1p(ticks))
_ = bar.set_ticklabels([f"{t:d}" for t in ticks])

# %% tags=["hide-input"]
tab_grid = pd.DataFrame(
    {
        "synthesised GHI [kWh/m²/yr]": [ghi[s] for s in ids],
        "annual harvest at 15 m² [kWh]": [harvest_kwh[s] for s in ids],
        "grid hours at 15 m², 9 kWh": [star[s] for s in ids],
        "minimum over the sweep [h]": [min_grid[s] for s in ids],
    },
    index=rows,
)
report.format_table(
    tab_grid,
    {
        "synthesised GHI [kWh/m²/yr]": "{:,.0f}",
        "annual harvest at 15 m² [kWh]": "{:,.0f}",
    },
)

# %% [markdown]
# ## The harvest coefficient α
#
# The operating envelope replaces the hourly model by one line, annual PV harvest
# $= \alpha\,A\,\text{GHI}$ (the paper's eq:harvest). Fitted per site as the year's raw PV
# energy of the {glue:text}`area_m2:.0f` m² array divided by $A$ times the synthesised annual GHI (decision D-44),
# α ranges from {glue:text}`alpha_min:.4f` to {glue:text}`alpha_max:.4f`; the median,
# **α = {glue:text}`alpha:.4f`**, is what `ctlib.energy.harvest_alpha()` returns to the envelope
# chapter. It is a little below {glue:text}`module_eff:.2f` · {glue:text}`soiling:.2f` ·
# {glue:text}`inverter_eff:.2f` = {glue:text}`alpha_ideal:.3f` because the cells run warmer
# than 25 °C; Ludhiana's heat gives it the lowest value.

# %% tags=["hide-input"]
tab_alpha = pd.DataFrame(
    {"α [-]": [fit.per_site[s] for s in ids]},
    index=rows,
)
report.format_table(tab_alpha, {"α [-]": "{:.4f}"})

# %% [markdown]
# ## What it means
#
# Three different statements about "off-grid" hide in this chapter, and the book keeps them
# apart (decision D-26). Over a *week of good weather* all six sites run on their own harvest.
# Over a *year on average*, daily medians of {glue:text}`p50_low:.1f` to
# {glue:text}`p50_high:.1f` decares show the harvest is of the right size for the work. But *hour by hour over a year*, none of the six sites runs without
# the grid at the reference hardware, because the duty draws {glue:text}`load_day_kwh:.1f` kWh
# on every winter day too. Only Ludhiana and São Paulo reach zero grid hours anywhere in the
# sweep, and only with {glue:text}`area_zero:.0f` m² of PV or more; Beauce keeps several hundred hours
# whatever is bolted on. A machine that only works the summer season, or that shares its
# battery with the farm grid, changes this picture; the `active_days` argument of
# `ctlib.energy.battery.duty_load_w` lets a study try it.
#
# ## Comparison with the paper
#
# The synthesised irradiation, the percentile table, the zero-import best weeks and the
# envelope minima of Palencia ({glue:text}`min_palencia` h against
# {glue:text}`paper_min_palencia:.0f`) and Beauce ({glue:text}`min_beauce` h against
# {glue:text}`paper_min_beauce:.0f`) reproduce the paper within its tolerances, and so does α
# ({glue:text}`alpha:.4f` against {glue:text}`paper_alpha:.3f`). Two readouts of its fig:f8 do
# not: the paper reads fewer than {glue:text}`paper_star_saopaulo:.0f` grid hours for São Paulo
# and about {glue:text}`paper_star_konya:.0f` for Konya at the reference hardware, where its own model, rebuilt here, gives {glue:text}`star_saopaulo` and
# {glue:text}`star_konya` h (decision D-15). The arithmetic above shows why: no site harvests
# its annual load at {glue:text}`area_m2:.0f` m². For the same reason one more panel module
# ({glue:text}`module_m2:.0f` m²) only takes Konya to {glue:text}`konya_plus` h, not to
# off-grid. The paper also calls São Paulo the best site, while Ludhiana has the highest
# published irradiation. Every claim of the chapter is listed in the {ref}`audit <ch-audit>`.

# %% [markdown]
# ## Away from the reference
#
# A year of hourly dispatch at Konya for PV areas and batteries other than the reference's. These rows exist for the regression baseline: a formula error that vanishes at the
# reference point still changes them.

# %% tags=["hide-input"]
off_in = pd.DataFrame({"pv_area_m2": [8.0, 25.0, 40.0], "battery_wh": [4000.0, 9000.0, 20000.0]})
off_year = analysis.simulate_year(
    wx[ids[0]],
    pv_area_m2=off_in["pv_area_m2"].to_numpy(),
    battery_wh=off_in["battery_wh"].to_numpy(),
    pv_model=pv_model,
)
report.off_reference_table(
    off_in,
    pd.DataFrame(
        {
            "grid_hours": off_year.grid_hours,
            "grid_kwh": off_year.grid_wh / 1e3,
            "curtailed_kwh": off_year.curtailed_wh / 1e3,
        }
    ),
)

# %% tags=["hide-input"]
report.headline(
    {
        **{f"ghi_{s}": ghi[s] for s in ids},
        **{f"p50_{s}": p50[s] for s in ids},
        "grid_hours_star_Konya_TR": star["Konya_TR"],
        "grid_hours_star_SaoPaulo_BR": star["SaoPaulo_BR"],
        "min_grid_Palencia_ES": min_grid["Palencia_ES"],
        "min_grid_Beauce_FR": min_grid["Beauce_FR"],
        "best_week_grid_hours": week_grid_total,
        "alpha": fit.alpha,
    }
)

# %% tags=["remove-cell"]
# Reference-value checks against the paper (skipped when a study overrides parameters).
if check_reference:
    from ctlib.audit import assert_reproduced

    assert_reproduced(audit_energy.claim_checks())
