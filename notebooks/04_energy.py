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

# %% tags=["parameters", "remove-cell"]
# papermill overrides these; the paper's values are checked only when nothing is overridden.
overrides = {}
check_reference = True
pv_model = "paper"  # or "pvlib": the physical chain of the validation chapter (04b)

# %% tags=["hide-input"]
import ctlib.figures.energy  # noqa: F401 (loads figures.energy)
from ctlib import figures, params, plotting
from ctlib.audit import energy as audit_energy
from ctlib.book import report
from ctlib.energy import chapter
from ctlib.figures import interactive

plotting.apply_style()
p = params.reference(**overrides)
check_reference = check_reference and not p.overrides() and pv_model == "paper"
run = chapter.run(p, pv_model=pv_model)
report.glue_many(run.summary() | audit_energy.paper_values())

# %% [markdown]
# ## Six sites
#
# The site library (`data/sites.csv`) holds {glue:text}`n_sites` locations chosen by the
# paper to span the climates a farm might face, from the Anatolian steppe to the Paris basin
# and from the Punjab to the São Paulo plateau. For each we keep its coordinates, the annual
# global horizontal irradiation (GHI) published by a solar-resource database (PVGIS-SARAH2
# {cite:p}`huld2012pvgis,pfeifroth2017sarah2` for the three European sites, the NSRDB
# {cite:p}`sengupta2018nsrdb` for Des Moines, NIWE {cite:p}`niwe-solar` for Ludhiana and
# INMET / SWERA {cite:p}`inmet-normals,swera` for São Paulo, as the paper lists them), and twelve
# monthly values each of clearness index, mean wind speed and mean air temperature: that is
# all the hourly model is given. Adding a row adds a site to this chapter and to the
# {ref}`site atlas <ch-atlas>`.
#
# The last two columns of the table compare the published irradiation with that of the
# synthetic year described below. Five sites come within {glue:text}`dev_max_five_pct:.1f` %;
# Ludhiana comes out {glue:text}`dev_ludhiana_pct:.1f` %, as in the paper. The paper puts this down
# to latitude, but São Paulo lies closer to the equator and matches. Two things add up instead:
# the bundled monthly clearness indices of Ludhiana (with its monsoon months) imply only
# {glue:text}`kt_year_ludhiana_kwh_m2:,.0f` kWh/m² before any clipping, short of the published
# {glue:text}`published_ludhiana_kwh_m2:,.0f`, and the clear-sky cap of the synthesiser removes
# {glue:text}`clip_ludhiana_pct:.1f` % of the clearness-scaled irradiance there, as it does at the
# other clear-sky site, Konya ({glue:text}`clip_konya_pct:.1f` %), against
# {glue:text}`clip_beauce_pct:.1f` % in cloudy Beauce.

# %% tags=["hide-input"]
report.format_table(
    run.sites_frame(),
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
# {glue:text}`n_hours_per_year` hours of a non-leap year. For day $n$ and clock hour $h$ the sun's position follows
# from Cooper's declination and the hour angle at mid-hour in local solar time,
#
# $$
# \begin{aligned}
# \delta &= 23.45^\circ \sin\frac{2\pi(284+n)}{365},\\
# \cos z &= \sin\varphi\sin\delta + \cos\varphi\cos\delta\cos\omega,\\
# \omega &= 15^\circ(h + 0.5 - 12).
# \end{aligned}
# $$ (eq-sun-position)
#
# The top-of-atmosphere irradiance on the ground plane,
# $G_{ET} = 1361\,(1 + 0.033\cos\tfrac{2\pi n}{365})\cos z$, is scaled by the month's clearness
# index $K_t$ and by a random cloud factor $c = 2\,\mathrm{Beta}(4,4)$ (mean 1, between 0 and
# 2), and the result may not exceed the Haurwitz clear-sky irradiance:
#
# $$G = \min\!\left(K_t\, G_{ET}\, c,\; 1098\cos z\, e^{-0.057/\cos z}\right).$$ (eq-ghi-hourly)
#
# Wind is drawn hour by hour from a Weibull distribution of shape 2 whose mean is the month's
# mean speed, and the air temperature swings {glue:text}`diurnal_amplitude_k:.0f` K either side of the
# monthly mean, warmest at {glue:text}`diurnal_peak_h:02.0f`:00. The random draws come from one generator per site, seeded with the CRC-32 of the
# site id, so every run of the book produces the same year (spec decisions D-17, D-18). The
# same hourly model also runs on a real typical-year file, EPW or PVGIS
# (`ctlib.energy.tmy.read_typical_year`).
#
# ## Harvest, load and battery
#
# Both harvesters follow the paper. The array is horizontal; its output is
#
# $$
# \begin{aligned}
# P_{PV} &= G\,A\;0.20\,[1 - 0.004\,(T_\text{cell} - 25)]\;0.95\cdot 0.96,\\
# T_\text{cell} &= T_\text{air} + 25\ \text{K},
# \end{aligned}
# $$ (eq-pv-power)
#
# with soiling and inverter factors of {glue:text}`soiling_ratio:.2f` and {glue:text}`inverter_eff_ratio:.2f`. The turbine gives
# $P_w = \min(\tfrac12\rho A_s v^3 C_p,\ 600\ \text{W})$ with $A_s$ = {glue:text}`swept_m2:.0f` m²,
# $C_p$ = {glue:text}`power_coeff_ratio:.2f` and $\rho$ = {glue:text}`air_density_kg_m3:.3f` kg/m³, between
# {glue:text}`cut_in_m_s:.1f` and {glue:text}`cut_out_m_s:.0f` m/s; it reaches its nameplate at
# {glue:text}`rated_speed_m_s:.1f` m/s.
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
# pay for, at the {glue:text}`energy_wh_per_decare:.1f` Wh per decare of the reference? The calendar
# below shows it for every day of the year, and the table its spread. The medians run from
# {glue:text}`p50_low_decares_per_day:.1f` decares a day ({glue:text}`p50_low_site`) to
# {glue:text}`p50_high_decares_per_day:.1f` ({glue:text}`p50_high_site`). The low tail differs more than the
# median: one day in ten at Beauce covers less than {glue:text}`p10_beauce_decares_per_day:.1f` decares,
# while Ludhiana's dry season keeps its tenth percentile at {glue:text}`p10_ludhiana_decares_per_day:.1f`.

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Decares a day the harvest of 15 m² of PV and the 600 W turbine alone could pay for, day by day (rows: months, columns: day of the month; blank cells do not exist). Summer bands stand out at the northern sites; São Paulo's year is flatter and peaks in its January summer; Ludhiana dips in the monsoon months. In the HTML edition, hover over a day to read its date and value.", "name": "fig-energy-calendar"}}
interactive.calendars(run)

# %% tags=["hide-input"]
audit_energy.percentiles_table(run)

# %% [markdown]
# ## The best week
#
# Next the battery joins. For each site the simulation runs the seven consecutive days with
# the most irradiation (the window lies inside the calendar year), starting half charged with
# the reference hardware. Northern sites land in June or early July, Ludhiana in May before
# the monsoon, and São Paulo on day {glue:text}`start_saopaulo_day` of its southern summer. At
# every site the week needs {glue:text}`week_grid_total_h` grid hours: the state of charge
# stays between {glue:text}`week_soc_low_pct:.0f` % and {glue:text}`week_soc_high_pct:.0f` % of
# capacity, the top of the band being reached most afternoons and the surplus curtailed.

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Each site's brightest week with 15 m² of PV, the turbine and a 9 kWh battery. Stacked areas: PV and wind power; blue steps: battery (positive when discharging); red: grid import, which stays at zero all week everywhere; black (right axis): state of charge within its shaded 10-95 % band.", "name": "fig-energy-best-week"}}
fig = figures.energy.best_weeks(run)

# %% [markdown]
# ## A whole year of grid backup
#
# The other {glue:text}`n_other_weeks` weeks decide whether the machine can do without the grid. The maps below
# count the grid hours of a full year for PV areas from {glue:text}`area_min_m2:.0f` to
# {glue:text}`area_max_m2:.0f` m² and batteries from {glue:text}`cap_min_kwh:.0f` to
# {glue:text}`cap_max_kwh:.0f` kWh, at all six sites (the paper shows three).
# At the reference hardware (star) every site needs between {glue:text}`star_min_h` and
# {glue:text}`star_max_h` grid hours a year: the winter days are too short for the every-day
# duty. Growing the hardware helps up to a point; the best corner of the map still needs
# {glue:text}`min_palencia_h` hours at Palencia and {glue:text}`min_beauce_h` at Beauce, while Konya
# falls to {glue:text}`min_konya_h` and Des Moines to {glue:text}`min_desmoines_h`. Only Ludhiana
# and São Paulo reach zero, and only with at least {glue:text}`area_zero_m2:.0f` m² of PV.

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Annual grid hours over PV area and battery size at the six sites (colour on a log(1 + hours) scale shared by all panels). The white star is the reference hardware with its value computed directly; the circle marks the smallest value of the sweep. Beauce never falls below several hundred hours. In the HTML edition, hover over a cell to read its PV area, battery and grid hours.", "name": "fig-energy-grid-hours"}}
interactive.grid_hours_maps(run)

# %% tags=["hide-input"]
report.format_table(
    run.grid_frame(),
    {
        "synthesised GHI [kWh/m²/yr]": "{:,.0f}",
        "annual harvest at 15 m² [kWh]": "{:,.0f}",
    },
)

# %% [markdown]
# ## The harvest coefficient α
#
# The operating envelope replaces the hourly model by one line, annual PV harvest
# $= \alpha\,A\,\text{GHI}$ (the harvest line {eq}`eq-harvest` of the envelope chapter). Fitted per site as the year's raw PV
# energy of the {glue:text}`area_m2:.0f` m² array divided by $A$ times the synthesised annual GHI (decision D-44),
# α ranges from {glue:text}`alpha_min_ratio:.4f` to {glue:text}`alpha_max_ratio:.4f`; the median,
# **α = {glue:text}`alpha_ratio:.4f`**, is what `ctlib.energy.harvest_alpha()` returns to the envelope
# chapter. It is a little below {glue:text}`module_eff_ratio:.2f` · {glue:text}`soiling_ratio:.2f` ·
# {glue:text}`inverter_eff_ratio:.2f` = {glue:text}`alpha_ideal_ratio:.3f` because the cells run warmer
# than 25 °C; Ludhiana's heat gives it the lowest value.

# %% tags=["hide-input"]
report.format_table(run.alpha_frame(), {"α [-]": "{:.4f}"})

# %% [markdown]
# ## What it means
#
# Three different statements about "off-grid" hide in this chapter, and the book keeps them
# apart (decision D-26). Over a *week of good weather* all six sites run on their own harvest.
# Over a *year on average*, daily medians of {glue:text}`p50_low_decares_per_day:.1f` to
# {glue:text}`p50_high_decares_per_day:.1f` decares show the harvest is of the right size for the work. But *hour by hour over a year*, none of the six sites runs without
# the grid at the reference hardware, because the duty draws {glue:text}`load_day_kwh:.1f` kWh
# on every winter day too. Only Ludhiana and São Paulo reach zero grid hours anywhere in the
# sweep, and only with {glue:text}`area_zero_m2:.0f` m² of PV or more; Beauce keeps several hundred hours
# whatever is bolted on. A machine that only works the summer season, or that shares its
# battery with the farm grid, changes this picture; the `active_days` argument of
# `ctlib.energy.battery.duty_load_w` lets a study try it.
#
# ## Comparison with the paper
#
# The synthesised irradiation, the percentile table, the zero-import best weeks and the
# envelope minima of Palencia ({glue:text}`min_palencia_h` h against
# {glue:text}`paper_min_palencia_h:.0f`) and Beauce ({glue:text}`min_beauce_h` h against
# {glue:text}`paper_min_beauce_h:.0f`) reproduce the paper within its tolerances, and so does α
# ({glue:text}`alpha_ratio:.4f` against {glue:text}`paper_alpha_ratio:.3f`). Two readouts of its harvest-fit figure do
# not: the paper reads fewer than {glue:text}`paper_star_saopaulo_h:.0f` grid hours for São Paulo
# and about {glue:text}`paper_star_konya_h:.0f` for Konya at the reference hardware, where its own model, rebuilt here, gives {glue:text}`star_saopaulo_h` and
# {glue:text}`star_konya_h` h (decision D-15). The arithmetic above shows why: no site harvests
# its annual load at {glue:text}`area_m2:.0f` m². For the same reason one more panel module
# ({glue:text}`module_m2:.0f` m²) only takes Konya to {glue:text}`konya_plus_h` h, not to
# off-grid. The paper also calls São Paulo the best site, while Ludhiana has the highest
# published irradiation. Every claim of the chapter is listed in the {ref}`audit <ch-audit>`.

# %% [markdown]
# ## Away from the reference
#
# A year of hourly dispatch at Konya for PV areas and batteries other than the reference's. These rows exist for the regression baseline: a formula error that vanishes at the
# reference point still changes them.

# %% tags=["hide-input"]
report.off_reference_table(*run.off_reference())

# %% tags=["remove-cell"]
report.headline(run.headline())

# %% tags=["remove-cell"]
# Reference-value checks against the paper (skipped when a study overrides parameters).
if check_reference:
    from ctlib.audit import assert_reproduced

    assert_reproduced(audit_energy.claim_checks())
