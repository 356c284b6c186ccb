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
# # Site report
#
# One page of the site atlas: the hourly energy model of the {ref}`energy chapter <ch-energy>`
# run for a single site, either the synthetic year of a row of `data/sites.csv` or a real
# typical-year file (EPW or PVGIS). The study matrix `studies/site_atlas.yaml` lists the sites.

# %% tags=["parameters"]
# papermill sets these (studies/site_atlas.yaml)
site = "Konya_TR"  # a site_id of data/sites.csv, or a free label when tmy_file is given
tmy_file = ""  # optional EPW / PVGIS TMY file (absolute, or relative to the repository root)
pv_area_m2 = 15.0
battery_kwh = 9.0
pv_model = "paper"  # "paper" (the study's one-line model) or "pvlib" (the physical chain, ch. 04b)
overrides = {}
check_reference = True

# %% tags=["hide-input"]
from pathlib import Path

import numpy as np
import pandas as pd
from matplotlib.colors import Normalize

from ctlib import params, plotting, screening
from ctlib.book import report
from ctlib.data import data_dir
from ctlib.energy import analysis, battery, pvchain, sites, tmy, weather, wind
from ctlib.figures import energy as figures

plotting.apply_style()
p = params.reference(**overrides)
e_dec_wh = float(screening.evaluate(p).scalar()["energy_wh_per_decare"])
battery_wh = 1e3 * battery_kwh
known = site in sites.site_ids()
meta = sites.load_site(site) if known else None
if tmy_file:
    path = Path(tmy_file)
    path = path if path.is_absolute() else data_dir().parent / path
    wx = tmy.read_typical_year(path, site_id=site)
    source = f"typical-year file {path.name}"
else:
    wx = weather.site_weather(site)  # raises a clear error for an unknown site id
    source = "synthetic year from the monthly statistics of data/sites.csv"
name = meta.name if meta else site

daily = analysis.daily_decares(wx, pv_area_m2, e_dec_wh, pv_model=pv_model)
p10, p50, p90 = analysis.percentiles(daily)
start = analysis.brightest_window(wx)
week, flows = analysis.simulate_window(wx, start, 7, pv_area_m2, battery_wh, pv_model=pv_model)
areas = analysis.SWEEP_AREAS_M2
caps = analysis.SWEEP_BATTERY_WH
sweep = analysis.grid_hours_sweep([wx], areas, caps, pv_model=pv_model)[0]
year = analysis.simulate_year(wx, pv_area_m2, battery_wh, pv_model=pv_model)
harvest = analysis.harvest_w(wx, pv_area_m2, pv_model)
load = battery.duty_load_w(wx.hour)
published = meta.published_ghi_kwh_m2 if meta else float("nan")

report.glue_many(
    {
        "pv_model_label": {
            "paper": "the study's horizontal one-line model",
            "pvlib": "the pvlib physical chain of chapter 04b",
        }[pv_model],
        "site_id": site,
        "site_name": name,
        "source": source,
        "ghi": wx.annual_ghi_kwh_m2,
        "pv_area_m2": pv_area_m2,
        "battery_kwh": battery_kwh,
        "p10": p10,
        "p50": p50,
        "p90": p90,
        "start_day": start,
        "week_grid_hours": int(week.grid_hours),
        "grid_hours": int(year.grid_hours),
        "grid_kwh": float(year.grid_wh) / 1e3,
        "min_grid_hours": int(sweep.min()),
        "harvest_kwh": harvest.sum() / 1e3,
        "load_kwh": load.sum() / 1e3,
    }
)

# %% [markdown]
# Weather: {glue:text}`source`; PV model: {glue:text}`pv_model_label`. Annual irradiation {glue:text}`ghi:,.0f` kWh/m². With
# {glue:text}`pv_area_m2:.0f` m² of PV, the 600 W turbine and a {glue:text}`battery_kwh:.0f` kWh
# battery, the year harvests {glue:text}`harvest_kwh:,.0f` kWh against a duty load of
# {glue:text}`load_kwh:,.0f` kWh and needs the grid in {glue:text}`grid_hours` hours
# ({glue:text}`grid_kwh:,.0f` kWh); the best hardware of the sweep still needs
# {glue:text}`min_grid_hours` hours. On the harvest alone a median day covers
# {glue:text}`p50:.1f` decares (P10 {glue:text}`p10:.1f`, P90 {glue:text}`p90:.1f`).

# %% tags=["hide-input"]
rows = {
    "latitude [°]": f"{meta.lat_deg:.2f}" if meta else "from file",
    "climate": meta.climate if meta else "-",
    "published GHI [kWh/m²/yr]": f"{published:,.0f}" if meta else "-",
    "GHI of this year [kWh/m²/yr]": f"{wx.annual_ghi_kwh_m2:,.0f}",
    "daily area P10 / P50 / P90 [dec/day]": f"{p10:.1f} / {p50:.1f} / {p90:.1f}",
    "brightest week starts on day": f"{start:d}",
    "grid hours in that week": f"{int(week.grid_hours):d}",
    f"grid hours per year at {pv_area_m2:g} m², {battery_kwh:g} kWh": f"{int(year.grid_hours):d}",
    "fewest grid hours over the sweep": f"{int(sweep.min()):d}",
}
pd.DataFrame({"value": rows.values()}, index=pd.Index(list(rows), name=name))

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Monthly energy: PV and wind harvest against the duty load of the machine. Where the bars fall short of the line the battery cannot carry the month and the grid steps in."}}
months = np.arange(1, 13)
pv_month = np.bincount(wx.month - 1, weights=pvchain.weather_pv_w(wx, pv_area_m2, pv_model))
wind_month = np.bincount(wx.month - 1, weights=wind.wind_power_w(wx.wind_m_s))
load_month = np.bincount(wx.month - 1, weights=load)
fig, ax = plotting.figure()
ax.bar(months, pv_month / 1e3, color=plotting.COLORS["pv"], label="PV")
ax.bar(months, wind_month / 1e3, bottom=pv_month / 1e3, color=plotting.COLORS["wind"], label="wind")
ax.plot(months, load_month / 1e3, color=plotting.COLORS["reference"], marker="o", label="duty load")
ax.set_xticks(months, figures.MONTH_LABELS)
plotting.label(ax, "Month", "Energy [kWh/month]", name)
_ = ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.18), ncol=3)

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Decares a day the harvest alone could pay for, day by day (rows: months; blank cells do not exist)."}}
fig, ax = plotting.figure()
image = figures.calendar_panel(ax, daily, Normalize(0, float(np.ceil(daily.max()))), name)
_ = fig.colorbar(image, ax=ax, label="Daily area on harvest alone [decares/day]")

# %% tags=["hide-input"] mystnb={"figure": {"caption": "The brightest week: PV and wind power (stacked), battery flow (positive when discharging), grid import and the state of charge (right axis) within its band."}}
fig, ax = plotting.figure("wide")
right = figures.week_panel(ax, week, flows, battery_wh, start, name)
handles, labels = figures.week_legend_handles(ax, right)
_ = ax.legend(handles, labels, loc="lower left", ncol=5)

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Annual grid hours over PV area and battery size; the star is the hardware of this report, the circle the sweep's minimum."}}
fig, ax = plotting.figure()
image = figures.grid_hours_panel(
    ax,
    sweep,
    areas,
    caps,
    Normalize(0, float(np.log1p(sweep.max()))),
    int(year.grid_hours),
    (pv_area_m2, battery_wh),
    name,
)
bar = fig.colorbar(image, ax=ax, label="Grid hours per year")
ticks = np.array([0, 10, 100, 1000, 3000])
bar.set_ticks(np.log1p(ticks))
_ = bar.set_ticklabels([f"{t:d}" for t in ticks])
