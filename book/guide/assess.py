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
# (ch-assess)=
# # Assess your own farm
#
# The chapters of this book answer their questions for one reference machine, six climate
# sites and a five-field farm. `ctlib assess` asks the same questions of *your* farm: give it
# a typical-year weather file of your site and the outlines of your fields, and it writes one
# report page that says whether CableTract could do the season's work off grid, what limits
# it, and what the machine would earn and save there. This page was built from the example
# that ships with the repository, with this command:
#
# ```bash
# make assess WEATHER=data/examples/723170TYA.CSV FIELDS=data/fields/farm_5field.geojson
# # the same, without make:
# ctlib assess --weather data/examples/723170TYA.CSV \
#              --fields data/fields/farm_5field.geojson --out _build/assess
# ```
#
# The command writes `report.html` (a single page that opens from the file system, with its
# figures inside it and no link to the network), `summary.json` and `summary.csv` (every
# number of the page), the executed `report.ipynb` and, with `--pdf` where LaTeX is
# installed, `report.pdf`.

# %% tags=["remove-cell"]
from ctlib import farm, fields_io, plotting
from ctlib.book import report
from ctlib.data import data_path
from ctlib.figures import assess as figures

plotting.apply_style()
a = farm.assess(data_path("examples/723170TYA.CSV"), data_path(fields_io.FARM_FILE))
s = a.summary()
report.glue_many({f"assess_{k}": v for k, v in s.items()})

# %% [markdown]
# ## What goes in
#
# * **The weather file**: one typical year of hourly weather, as an EnergyPlus `.epw` file, a
#   PVGIS typical meteorological year (CSV or JSON, as PVGIS downloads it), or an NSRDB TMY3 or
#   TMY2 file. The format is recognised from the file's content. The example is the TMY3 year
#   of {glue:text}`assess_site_name` ({glue:text}`assess_lat_deg:.2f`° N), shipped with pvlib.
# * **The fields file**: a GeoJSON FeatureCollection of the field outlines (polygons, holes for
#   obstacles allowed), in longitude and latitude as GeoJSON expects, or in any projected
#   coordinate system named by a `crs` member (`LOCAL_METRES` for plain metres). The example
#   is the book's five-field farm of the {ref}`layout chapter <ch-layout>`.
#
# A file that cannot be read is refused with one line that names the file, the column or the
# field, and what is wrong, before anything is computed.

# %% [markdown]
# ## What comes out
#
# For the example the answer is **{glue:text}`assess_verdict`**:
# {glue:text}`assess_verdict_text`
#
# The report begins with that verdict, then reads the site from the file (here
# {glue:text}`assess_annual_ghi_kwh_m2:,.0f` kWh/m² a year of global irradiation), runs the
# hourly year of the chosen hardware ({glue:text}`assess_grid_h_per_yr` grid hours a year under
# the book's duty cycle), maps the grid hours over PV area and battery size, plans the fields
# ({glue:text}`assess_n_anchor_setups` Anchor setups, {glue:text}`assess_n_rounds:,` rounds,
# area-weighted shape efficiency {glue:text}`assess_shape_efficiency_frac:.3f`), sets the
# hours the work needs against the season, and ends with the economics, the compaction avoided
# and the life-cycle CO₂ at the farm's own annual area. The farm as the report draws it:

# %% tags=["remove-input"] mystnb={"figure": {"caption": "The example farm as the report draws it: each field cut into pieces one span deep (shaded in turn, one Anchor setup each, a triangle at its start), the carriage's run along each piece in red, the strips in grey, and each field's shape efficiency and hours in the per-round accounting.", "name": "fig-assess-farm"}}
strips = [farm.strip_lines(pl, g) for pl, g in zip(a.plans, a.fields["geometry"], strict=True)]
fig = figures.farm_map(a.fields, a.plans, a.per_field["hours_per_round"], strips)

# %% [markdown]
# ## Which hours
#
# The report budgets time per round: each strip across the span is pulled at the carriage's
# nominal speed and costs its own setup time. For the example farm that is
# {glue:text}`assess_per_round_total_h:,.1f` h, against {glue:text}`assess_paper_total_h:,.1f` h
# in the paper's coarser accounting (a 2 m swath at 3 km/h and a fixed time per field and per
# Anchor setup; decision D-12 of the {ref}`layout chapter <ch-layout>`), which the report
# shows beside it once. Either way the season of {glue:text}`assess_n_season_days` days of
# {glue:text}`assess_hours_per_day_h:.0f` h offers far more: the work takes
# {glue:text}`assess_season_use_pct:.1f` % of it.

# %% tags=["remove-input"] mystnb={"figure": {"caption": "Hours of the example farm's season work in the two accountings (operation, setup, road travel) against the season's working hours (dashed).", "name": "fig-assess-budget"}}
fig = figures.season_budget(a.budget, s["available_h"])

# %% [markdown]
# ## Your own farm
#
# Replace the two files; everything else is optional:
#
# * `--set name=value` changes any reference parameter (`--set pv_area_m2=20 --set
#   battery_wh=12000`, prices, the discount rate, ...); the annual area of the economics is
#   always the farm's own;
# * `--season-days N --hours-per-day H` set the season (default 170 days of 10 h), and
#   `--season-start DAY` its first day (default: the start of the sunniest stretch of that
#   length in the file); `--passes N` works every field N times;
# * `--accounting paper` judges the season by the paper's hours instead;
#   `--pv-model pvlib` uses the physical PV chain of the validation chapter;
# * `--out DIR` chooses the folder (a folder holding files of your own is refused unless you
#   pass `--force`, and even then only the report's files are written).
#
# `ctlib layout FIELDS.geojson` prints the fields' plan and hours alone, with the accounting
# it uses and whether the season holds them, and `ctlib evaluate --weather FILE` runs the
# screening model with the harvest of the file's season instead of its flat six hours of sun.
