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
# # Farm assessment: {glue:text}`site_name`
#
# Weather file {glue:text}`site_file`, fields file {glue:text}`fields_file`. Every number
# on this page is computed by `ctlib.farm.assess` (the models of the book's chapters) from
# these two files and the parameters listed at the end; `summary.json` beside this page holds
# them all.

# %% tags=["parameters", "remove-cell"]
# papermill sets these (ctlib assess; ctlib.book.assess.run_assess)
weather_file = "../data/examples/723170TYA.CSV"
fields_file = "../data/fields/farm_5field.geojson"
overrides = {}
season_days = None
hours_per_day = None
season_start_day = None
passes = 1
accounting = "per_round"
pv_model = "paper"
crs = None

# %% tags=["remove-input"]
from pathlib import Path

from ctlib import farm, plotting
from ctlib.book import report
from ctlib.figures import assess as figures

plotting.apply_style()
a = farm.assess(
    weather_file,
    fields_file,
    overrides=overrides,
    season_days=season_days,
    hours_per_day=hours_per_day,
    season_start_day=season_start_day,
    passes=passes,
    accounting=accounting,
    pv_model=pv_model,
    crs=crs,
)
s = a.summary()
report.glue_many({**s, "fields_file": Path(fields_file).name})

# %% [markdown]
# ## Verdict
#
# > **Can CableTract do this farm's work off grid this season?**
# >
# > {glue:text}`verdict_text`
# >
# > Feasibility flags of the screening model at this farm and this site
# > ({glue:text}`n_flags` raised): {glue:text}`flags_text`.
#
# The season is {glue:text}`n_season_days` days from day {glue:text}`season_start_day` to day
# {glue:text}`season_end_day` (placed: {glue:text}`season_placed`) of
# {glue:text}`hours_per_day_h:.1f` working hours each; the fields are worked
# {glue:text}`passes` time(s), {glue:text}`worked_ha_per_yr:,.1f` ha in all. "Time" binds
# when the working hours of the season allow fewer decares than the harvest pays for;
# "energy" binds the other way round. The flags are the screening model's checks (carriage
# speed, motor power, rope tension and sag, setup time, battery) for an average season day
# of this file: a flag says the design point cannot be built as specified, it does not
# change the numbers above.

# %% [markdown]
# ## The site
#
# | quantity | value |
# |---|---|
# | station | {glue:text}`site_name` |
# | file format | {glue:text}`site_format` |
# | latitude, longitude | {glue:text}`lat_deg:.3f`°, {glue:text}`lon_deg:.3f`° |
# | elevation | {glue:text}`elevation_m:,.0f` m |
# | annual global horizontal irradiation | {glue:text}`annual_ghi_kwh_m2:,.0f` kWh/m² |
# | air temperature, mean (min to max) | {glue:text}`mean_temp_c:.1f` °C ({glue:text}`min_temp_c:.1f` to {glue:text}`max_temp_c:.1f` °C) |
# | mean wind speed | {glue:text}`mean_wind_m_s:.2f` m/s |
# | screening harvest of the season | {glue:text}`solar_hours_h:.2f` h of sun at full specific power, {glue:text}`wind_power_w:.0f` W of wind for the wind hours |

# %% [markdown]
# ## The hourly year of this hardware
#
# With {glue:text}`pv_area_m2:.0f` m² of PV ({glue:text}`pv_model` PV model), the wind
# turbine and a {glue:text}`battery_kwh:.0f` kWh battery, the book's duty cycle (2 kW for six
# hours every day) needs the grid in {glue:text}`grid_h_per_yr` hours of the year
# ({glue:text}`grid_kwh_per_yr_duty:,.0f` kWh). {glue:text}`n_offgrid_days` days of the year,
# {glue:text}`n_offgrid_days_season` of them in the season, need no grid at all. At this
# farm's {glue:text}`energy_wh_per_decare:,.0f` Wh per decare, the harvest alone pays for
# {glue:text}`daily_p50_dec:.1f` decares on a median day (P10 {glue:text}`daily_p10_dec:.1f`,
# P90 {glue:text}`daily_p90_dec:.1f`).
#
# The brightest week starts on day {glue:text}`brightest_week_start_day`
# ({glue:text}`brightest_week_ghi_kwh_m2:.1f` kWh/m², {glue:text}`brightest_week_dec:.0f`
# decares on its harvest, {glue:text}`brightest_week_grid_h` grid hours); the darkest on day
# {glue:text}`darkest_week_start_day` ({glue:text}`darkest_week_ghi_kwh_m2:.1f` kWh/m²,
# {glue:text}`darkest_week_dec:.0f` decares, {glue:text}`darkest_week_grid_h` grid hours).

# %% tags=["remove-input"]
mask = a.season.mask()
fig = figures.calendar(a.daily_dec, mask, s["site_name"])

# %% [markdown]
# Decares a day's harvest pays for, day by day; the greyed days lie outside the season.

# %% tags=["remove-input"]
p = a.params
panels = [
    (*farm.simulate_week(a, start), start, f"{which} week (from day {start})")
    for which, start in (("Brightest", a.brightest_start_day), ("Darkest", a.darkest_start_day))
]
fig = figures.weeks(panels, float(p.battery_wh))

# %% [markdown]
# The brightest and the darkest week of the file: PV and wind power (stacked), battery flow
# (positive when discharging), grid import and the state of charge on the right axis.

# %% [markdown]
# ## Sizing for this site
#
# Over the sweep of {glue:text}`sweep_pv_area_min_m2:.0f` to
# {glue:text}`sweep_pv_area_max_m2:.0f` m² of PV and {glue:text}`sweep_battery_min_kwh:.0f` to
# {glue:text}`sweep_battery_max_kwh:.0f` kWh of battery, {glue:text}`n_nogrid_cells`
# combinations need no grid hour under the duty cycle. The cheapest combination with the
# fewest grid hours ({glue:text}`nogrid_grid_h_per_yr` h a year) is
# {glue:text}`nogrid_pv_area_m2:.1f` m² with {glue:text}`nogrid_battery_kwh:.1f` kWh
# ({glue:text}`nogrid_hardware_eur:,.0f` EUR of PV and battery); the fewest grid hours of the
# sweep are {glue:text}`sweep_min_grid_h_per_yr`.

# %% tags=["remove-input"]
fig = figures.sizing_map(
    a.sweep_grid_h,
    a.sweep_areas_m2,
    a.sweep_battery_wh,
    (s["pv_area_m2"], float(p.battery_wh)),
    s["grid_h_per_yr"],
    (s["nogrid_pv_area_m2"], 1e3 * s["nogrid_battery_kwh"]) if s["nogrid_found"] else None,
    s["site_name"],
)

# %% [markdown]
# Annual grid hours over PV area and battery size: the star is this report's hardware, the
# circle the sweep's minimum and, where one exists, the square the cheapest combination that
# needs no grid hour.

# %% [markdown]
# ## The farm
#
# {glue:text}`n_fields` fields, {glue:text}`farm_area_ha:,.2f` ha. Each field is cut into
# pieces of one cable span's depth at its best orientation; each piece is one Anchor setup
# ({glue:text}`n_anchor_setups` in all) and is worked in rounds, one strip across the span
# each ({glue:text}`n_rounds:,` rounds). The area-weighted shape efficiency is
# {glue:text}`shape_efficiency_frac:.3f`. The road tour between the fields is
# {glue:text}`tour_m:,.0f` m.

# %% tags=["remove-input"]
strips = [farm.strip_lines(pl, g) for pl, g in zip(a.plans, a.fields["geometry"], strict=True)]
fig = figures.farm_map(a.fields, a.plans, a.per_field[f"hours_{accounting}"], strips, "")

# %% [markdown]
# The fields with their pieces (shaded in turn, one Anchor setup each, marked by a triangle at
# the start of the carriage's run in red) and their strips (grey), each labelled with its
# shape efficiency and its hours in the report's accounting.

# %% tags=["remove-input"]
report.format_table(
    a.fields_frame(),
    {
        "area_ha": "{:.2f}",
        "best_angle_deg": "{:.0f}",
        "eta_frac": "{:.3f}",
        "per_round_h": "{:.1f}",
        "paper_h": "{:.1f}",
    },
)

# %% [markdown]
# **Which accounting.** The hours above are given twice. The per-round accounting (this
# report's default) charges every round across the span at the carriage's nominal speed, with
# the setup time of every round: {glue:text}`per_round_total_h:,.1f` h for one pass over the
# farm ({glue:text}`per_round_operating_h:,.1f` h pulling, {glue:text}`per_round_setup_h:,.1f`
# h of setup, {glue:text}`per_round_travel_h:.2f` h on the road). The paper's accounting
# (decision D-12 of the book) assumes a 2 m swath at 3 km/h and half an hour per field plus
# three minutes per Anchor setup: {glue:text}`paper_total_h:,.1f` h. The per-round figure is
# {glue:text}`per_round_to_paper_ratio:.1f` times larger because it follows the machine's own
# strip width, speed and setup time; the paper's figure is kept only for comparison with the
# book.

# %% [markdown]
# ## The season budget
#
# The season's work needs {glue:text}`needed_h:,.1f` h ({glue:text}`accounting` accounting,
# {glue:text}`passes` pass(es)) of the {glue:text}`available_h:,.0f` h the season offers:
# {glue:text}`season_use_pct:.1f` % of it, a margin of {glue:text}`margin_h:,.0f` h. At that
# pace a season day's hours cover {glue:text}`time_dec_per_day:.1f` decares. Over the season
# time alone would allow {glue:text}`time_capacity_dec:,.0f` decares, the harvest alone
# {glue:text}`energy_capacity_dec:,.0f` decares ({glue:text}`season_harvest_kwh:,.0f` kWh
# harvested against the {glue:text}`energy_needed_kwh:,.0f` kWh the work needs), and both
# together, day by day the smaller, {glue:text}`combined_capacity_dec:,.0f` decares against
# the {glue:text}`needed_dec:,.0f` decares of the work.

# %% tags=["remove-input"]
fig = figures.season_budget(a.budget, s["available_h"], passes)

# %% [markdown]
# Hours of the season's work in the two accountings (operation, setup and road travel) against
# the season's working hours (dashed).

# %% tags=["remove-input"]
fig = figures.season_days(a.daily_dec, s["time_dec_per_day"], mask, s["site_name"])

# %% [markdown]
# Decares each day allows: the day's harvest (bars) against what a season day's working hours
# allow (dashed). Where a bar falls below the line the harvest, not the time, limits that day.

# %% [markdown]
# ## Economics, compaction and CO₂ at this farm
#
# At this farm's {glue:text}`worked_ha_per_yr:,.1f` ha a year (grid import
# {glue:text}`grid_kwh_per_yr:,.0f` kWh a year), over {glue:text}`horizon_yr` years:
#
# | | replacing a tractor | bought on top |
# |---|---|---|
# | net present value | {glue:text}`npv_replacement_eur:,.0f` EUR | {glue:text}`npv_additive_eur:,.0f` EUR |
# | discounted payback | {glue:text}`payback_replacement_yr:.1f` yr (within the horizon: {glue:text}`payback_replacement_within_horizon`) | {glue:text}`payback_additive_yr:.1f` yr (within the horizon: {glue:text}`payback_additive_within_horizon`) |
# | break-even annual area | {glue:text}`breakeven_replacement_ha_per_yr:,.1f` ha | {glue:text}`breakeven_additive_ha_per_yr:,.1f` ha |
#
# A payback equal to the horizon means the money is not back by then. The replacement frame
# puts only the price difference to a tractor at risk; the additive frame the whole machine.
#
# Compaction over a season of four field operations: a tractor would run over
# {glue:text}`tractor_compacted_ha:,.1f` ha, the carriage over
# {glue:text}`carriage_compacted_ha:,.2f` ha, so {glue:text}`compaction_avoided_ha:,.1f` ha
# ({glue:text}`compaction_reduction_pct:.1f` %) are spared; the contact-energy index of the
# tractor is {glue:text}`contact_index_ratio:.0f` times the carriage's.
#
# Life-cycle CO₂ per hectare and year at this farm: CableTract
# {glue:text}`co2_cabletract_kg_per_ha_yr:.1f` kg, diesel tractor
# {glue:text}`co2_diesel_tractor_kg_per_ha_yr:.1f` kg, electric tractor
# {glue:text}`co2_electric_tractor_kg_per_ha_yr:.1f` kg; on this farm's hectares CableTract
# saves {glue:text}`co2_saved_vs_diesel_kg_per_yr:,.0f` kg a year against the diesel tractor
# and {glue:text}`co2_saved_vs_electric_kg_per_yr:,.0f` kg against the electric one.

# %% [markdown]
# ## Parameters
#
# The reference parameters of the book, with these changes:

# %% tags=["remove-input"]
farm.parameter_table(a)
