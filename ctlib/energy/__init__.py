"""Energy sub-model: site library, hourly weather, PV, wind, battery and analyses.

Paper sec:energy (sec:sites, sec:synth, sec:pvwindbat, sec:phase3-findings) and eq:harvest;
spec models §8–§10. The modules:

* ``ctlib.energy.sites`` — the climate sites of ``data/sites.csv``;
* ``ctlib.energy.weather`` — the deterministic hourly synthesiser;
* ``ctlib.energy.tmy`` — the same ``Weather`` from a real typical-year file;
* ``ctlib.energy.pv``, ``ctlib.energy.wind`` — harvest (the paper's models);
* ``ctlib.energy.pvchain`` — the physical PV chain (pvlib), chosen with ``pv_model="pvlib"``;
* ``ctlib.energy.validation`` — the paper's PV model against PVWatts v8 and the chain;
* ``ctlib.energy.battery`` — duty load and the vectorised dispatch;
* ``ctlib.energy.analysis`` — fig:f6–f8, tab:phase3-pcts and the harvest fit α;
* ``ctlib.energy.chapter``, ``ctlib.energy.validation_chapter`` — the energy and the
  energy-validation chapters' ``run()``/``summary()`` and tables (their figures are in
  ``ctlib.figures.energy``).

``harvest_alpha()`` is the entry point of the envelope chapter.
"""

from ctlib.energy.analysis import (
    HarvestAlpha,
    brightest_window,
    daily_decares,
    grid_hours_sweep,
    harvest_alpha,
    simulate_window,
    simulate_year,
)
from ctlib.energy.battery import DispatchResult, dispatch, duty_load_w
from ctlib.energy.pv import PV_MODELS, pv_power_w
from ctlib.energy.pvchain import pv_chain, weather_pv_w
from ctlib.energy.sites import Site, load_site, site_ids, site_table
from ctlib.energy.weather import Weather, site_weather, synthesise
from ctlib.energy.wind import wind_power_w

__all__ = [
    "PV_MODELS",
    "DispatchResult",
    "HarvestAlpha",
    "Site",
    "Weather",
    "brightest_window",
    "daily_decares",
    "dispatch",
    "duty_load_w",
    "grid_hours_sweep",
    "harvest_alpha",
    "load_site",
    "pv_chain",
    "pv_power_w",
    "simulate_window",
    "simulate_year",
    "site_ids",
    "site_table",
    "site_weather",
    "synthesise",
    "weather_pv_w",
    "wind_power_w",
]
