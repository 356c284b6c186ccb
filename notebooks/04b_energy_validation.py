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
# (ch-energy-validation)=
# # Energy check: the paper's PV model against PVWatts and pvlib
#
# The energy chapter rests on a photovoltaic model of one line: the horizontal irradiance
# times the area times a cell efficiency, with the cell held a fixed 25 K above the air, no
# reflection loss at the module glass and an inverter that converts at a constant rate.
# Short models like this are common in feasibility studies, and they can be right about
# the year for the wrong reasons. This chapter asks how far off it is, and whether it
# matters for what the paper concludes about its six sites.
#
# Two independent models serve as the yardstick. The first is NREL's PVWatts v8, the
# reference calculator of the US solar industry {cite:p}`dobos2014pvwatts`, run offline through
# the `nrel-pysam` package {cite:p}`pysam`. The second is a physical chain assembled here from
# pvlib {cite:p}`holmgren2018pvlib`
# (`ctlib.energy.pvchain`), which keeps the paper's module, soiling and nominal inverter
# efficiency but models the three things the paper simplifies. The yardstick weather is not
# synthetic: it is the three measured typical years that ship with pvlib (two TMY3 stations,
# Greensboro in North Carolina and Sand Point on the Alaska Peninsula, and the TMY2 year of
# Miami), so all three models see the same real hours.

# %% tags=["parameters", "remove-cell"]
# papermill overrides these: fields of ctlib.energy.validation.Config.
overrides = {}

# %% tags=["hide-input"]
import ctlib.figures.energy  # noqa: F401 (loads figures.energy)
from ctlib import figures, plotting
from ctlib.book import report
from ctlib.energy import validation, validation_chapter

plotting.apply_style()
run = validation_chapter.run(validation.Config(**overrides))
report.glue_many(run.summary())

# %% [markdown]
# ## Three models on the same hours
#
# All three models simulate a {glue:text}`capacity_kw:.0f` kW horizontal array, which at the
# paper's 20 % module efficiency is the {glue:text}`area_m2:.0f` m² of the reference machine,
# with {glue:text}`soiling_pct:.0f` % soiling and an inverter of {glue:text}`inv_pct:.0f` %
# nominal efficiency. They differ in what happens between the sky and the socket:
#
# - **The paper**: $P = G\,A\,0.20\,[1 - 0.004\,(T_c - 25)]\cdot 0.95\cdot 0.96$ with
#   $T_c = T_a + 25$ K, $G$ the global horizontal irradiance and $T_a$ the air temperature.
# - **PVWatts v8** (fixed open rack, standard module, DC/AC ratio {glue:text}`dc_ac_ratio:.2f`):
#   its own thermal model and glass-cover loss curve, the part-load inverter curve.
# - **Our pvlib chain**: the beam $G - G_d$ reaches the glass at the solar zenith angle and is
#   reduced by the Fresnel–absorption transmittance of a glass cover (`pvlib.iam.physical`),
#   the diffuse part $G_d$ by Marion's hemispherical integral of the same curve; the cell
#   temperature follows the Sandia open-rack model
#   $T_c = T_a + G\,e^{-3.56 - 0.075\,v} + 3\,G/1000$, driven by the hour's irradiance and the
#   file's 10 m wind $v$ (the height that model was fitted at, which is why it is preferred
#   here to the Faiman model, whose coefficients assume wind at the module); the DC power is
#   PVWatts' linear temperature law with the paper's −0.4 %/K; and the inverter follows the
#   PVWatts efficiency curve, clipping at a DC/AC ratio of {glue:text}`dc_ac_ratio:.2f`.
#
# The chain can tilt the array too (Hay–Davies sky model), but every number here is for the
# paper's horizontal one. PVWatts and the chain are independent codes written by different
# people; where they agree, the agreement checks our chain. They do agree: on the annual
# energy the chain lies {glue:text}`pvlib_vs_pvwatts_pct_lo:+.1f` % to {glue:text}`pvlib_vs_pvwatts_pct_hi:+.1f` %
# from PVWatts, inside the {glue:text}`tol_pct:.0f` % that the known differences allow (PVWatts'
# cover passes a little more light than pvlib's Fresnel curve, and its cells run a few
# kelvin cooler than the Sandia model's), and a test keeps it there. The paper's model lands
# {glue:text}`paper_vs_pvwatts_pct_lo:+.1f` % to {glue:text}`paper_vs_pvwatts_pct_hi:+.1f` % from PVWatts.

# %% tags=["hide-input"]
tab_annual = run.annual_frame()
report.format_table(
    tab_annual,
    {c: "{:,.0f}" for c in tab_annual.columns[:4]} | {c: "{:+.1f}" for c in tab_annual.columns[4:]},
)

# %% [markdown]
# ## Two errors that cancel
#
# The paper's annual number is close to PVWatts, but not because each of its
# simplifications is small. Switching one effect at a time from the paper's choice to the
# chain's, starting from the paper's model, shows what each is worth on its own:
#
# - **Cell temperature.** A fixed offset of {glue:text}`cell_offset_k:.0f` K is a rule of thumb
#   for a sunny noon. Weighted by the irradiance that actually produces energy, PVWatts'
#   cells run {glue:text}`rise_pvwatts_k_lo:.1f` to {glue:text}`rise_pvwatts_k_hi:.1f` K above the air
#   ({glue:text}`rise_pvw_gso_k:.1f` K at Greensboro) and the Sandia model's
#   {glue:text}`rise_pvlib_k_lo:.1f` to {glue:text}`rise_pvlib_k_hi:.1f` K. Cooler cells mean
#   {glue:text}`temp_pct_lo:.1f` to {glue:text}`temp_pct_hi:.1f` % more energy than the paper books.
# - **Angle of incidence.** Glass reflects more the flatter the light strikes it, and on a
#   horizontal array the light is flat all morning, all evening and all winter. Ignoring it
#   overstates the year by {glue:text}`aoi_pct_lo:.1f` to {glue:text}`aoi_pct_hi:.1f` %.
# - **Inverter.** At part load an inverter converts worse than its nominal rate; the curve
#   takes another {glue:text}`inverter_pct_lo:.1f` to {glue:text}`inverter_pct_hi:.1f` %, most at the cloudy
#   northern station where it rarely runs near full power.
#
# The three effects add up to the chain's total within {glue:text}`interaction_max_pct:.1f` points (the
# interaction column), and that total is small ({glue:text}`chain_pct_lo:+.1f` to
# {glue:text}`chain_pct_hi:+.1f` %): the too-hot cell and the missing reflection loss very nearly
# cancel.

# %% tags=["hide-input"]
tab_dec = run.decomposition_frame()
report.format_table(tab_dec, {c: "{:+.2f}" for c in tab_dec.columns})

# %% [markdown]
# The cancellation holds for the year, not for the month. The figure below divides each
# model's monthly energy by PVWatts'. The chain follows PVWatts within
# {glue:text}`monthly_pvlib_max_pct:.1f` % in every month at every station, while the paper's model
# swings with the seasons at the high-latitude station: in Sand Point's dark December, when the sun never climbs high and
# the air is cold, it books {glue:text}`sp_dec_paper_pct:+.0f` % (the chain
# {glue:text}`sp_dec_chain_pct:+.0f` %), and in July {glue:text}`sp_jul_paper_pct:+.1f` %. For a machine
# whose battery has to bridge winter days, the winter months are the ones that count.

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Monthly AC energy of the paper's model (orange) and of the pvlib chain (blue) divided by PVWatts v8, for the three typical years and a 3 kW horizontal array. The chain stays near 1 all year; the paper's model sits a few per cent low all year at the two southern stations and swings from slightly low in summer to far too high in winter at Sand Point.", "name": "fig-energy-validation-monthly"}}
fig = figures.energy.validation_monthly(run)

# %% [markdown]
# ## The wind turbine
#
# The turbine model is simpler to check: `windpowerlib` {cite:p}`windpowerlib`, a standard open-source wind-power
# library, computes the same annual energy from the same power curve: the largest
# difference over the three files is {glue:text}`wind_curve_max_pct:.2f` %. Two of the paper's assumptions move
# it more. The paper uses sea-level standard air; with the density each hour's pressure and
# temperature give, the cold Alaskan station yields {glue:text}`wind_rho_sp_pct:+.1f` % and warm
# Miami {glue:text}`wind_rho_mia_pct:+.1f` %. And the paper puts the rotor at the anemometer's
# 10 m. If the rotor of a field robot sits at {glue:text}`hub_m:.0f` m instead (our
# assumption; the paper gives no height), the logarithmic wind profile over crops
# (roughness {glue:text}`z0_m:.1f` m) takes {glue:text}`hub_loss_pct_lo:.0f` to
# {glue:text}`hub_loss_pct_hi:.0f` % of the turbine's energy away: a much larger correction than any
# in the PV model, and one the paper's sites would feel in full.

# %% tags=["hide-input"]
tab_wind = run.wind_frame()
report.format_table(tab_wind, {c: "{:,.1f}" for c in tab_wind.columns})

# %% [markdown]
# ## The six sites under both models
#
# The library carries the choice as a switch: every hourly analysis takes
# `pv_model="paper"` (the default, so every number of the other chapters is unchanged) or
# `pv_model="pvlib"`. Rerunning the energy chapter's readouts on its six synthetic years with
# the chain gives the table below. On the synthetic years the diffuse share is fixed at
# {glue:text}`dhi_share_pct:.0f` % of the global irradiance, so the reflection loss is estimated with that split; the sun
# position is the synthesiser's own. The chain harvests {glue:text}`harvest_loss_lo_pct:.1f` to
# {glue:text}`harvest_loss_hi_pct:.1f` % less in the year, but the grid hours at the reference
# hardware rise by {glue:text}`grid_rise_lo_pct:.0f` to {glue:text}`grid_rise_hi_pct:.0f` %: the energy
# the chain takes away is low-sun energy, in the early and late hours and in winter, exactly
# when the battery runs short. The best corner of the sweep needs
# {glue:text}`sweep_rise_lo_h:.0f` to {glue:text}`sweep_rise_hi_h:.0f` more hours a year (Beauce
# {glue:text}`beauce_min_paper_h:.0f` h becomes {glue:text}`beauce_min_chain_h:.0f` h). The daily
# percentiles move little, by at most {glue:text}`p50_drop_max_decares_per_day:.2f` decares a day at the median
# and {glue:text}`p10_drop_max_decares_per_day:.2f` at the tenth percentile, and the harvest coefficient of the
# envelope drops from {glue:text}`alpha_paper_ratio:.4f` to {glue:text}`alpha_pvlib_ratio:.4f`
# ({glue:text}`alpha_change_pct:+.1f` %).

# %% tags=["hide-input"]
tab_sites = run.sites_frame()
report.format_table(
    tab_sites, {c: "{:.4f}" if "α" in c else "{:.1f}" for c in tab_sites.columns if "grid" not in c}
)

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Annual grid hours of the six sites under the paper's PV model (light) and the pvlib chain (dark): at the reference hardware (left) and at the best cell of the PV x battery sweep (right). The chain adds grid hours everywhere; Ludhiana and São Paulo still reach zero in the sweep.", "name": "fig-energy-validation-sites"}}
fig = figures.energy.validation_sites(run)

# %% [markdown]
# ## Which conclusions hold
#
# Of the {glue:text}`n_claims` statements the energy chapter makes about the sites and checks
# in the table below, {glue:text}`n_holds` hold under both PV models, and the ranking of the
# sites by grid hours at the reference hardware {glue:text}`order_word`. The two sites that
# can run without the grid need {glue:text}`area_zero_pvlib_m2:.0f` m² of PV to do it under
# the chain, against {glue:text}`area_zero_paper_m2:.0f` m² under the paper's model (on the
# sweep's coarse grid). What does change is the size of the grid backup: once the low-sun energy that
# the glass reflects is no longer booked, the reference machine needs up to
# {glue:text}`grid_rise_hi_pct:.0f` % more grid hours than the paper's model says, and the
# harvest coefficient of the envelope comes out slightly lower. Whether the turbine earns its place
# depends far more on its mounting height than on anything in the PV model.
#
# ## Using the physical chain
#
# A study that wants the chain passes one argument. The hourly functions of
# `ctlib.energy.analysis` (`harvest_w`, `daily_decares`, `simulate_year`, `simulate_window`,
# `grid_hours_sweep`, `harvest_alpha`) all accept `pv_model="pvlib"`; for example
# `analysis.simulate_year(weather, 15.0, 9000.0, pv_model="pvlib")` gives the year's grid
# hours with the chain. `ctlib.energy.pvchain.pv_chain` exposes the stages themselves
# (plane-of-array and effective irradiance, cell temperature, DC and AC power per square
# metre) and their switches: the Faiman thermal model, a tilted array facing any azimuth, the
# flat inverter, no reflection loss. This chapter's comparison is
# `ctlib.energy.validation.run()`; its parameters cell takes the fields of
# `validation.Config` (array rating, thermal model, rotor height and roughness).
#
# Sources: PVWatts v8 through NREL's System Advisor Model {cite:p}`pysam` (the core of the
# model is documented in the version 5 manual, {cite:t}`dobos2014pvwatts`); pvlib python
# {cite:p}`holmgren2018pvlib` for the solar position, transposition, cover loss, cell
# temperature {cite:p}`king2004sapm,faiman2008temperature` and inverter curve;
# {cite:t}`marion2017diffuse` for the diffuse cover loss; windpowerlib 0.2.2
# {cite:p}`windpowerlib` for the turbine.

# %% tags=["hide-input"]
run.verdict

# %% tags=["remove-cell"]
report.headline(run.headline())
