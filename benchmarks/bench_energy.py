"""Benchmark of the hourly energy model: the fig:f8 sweep for all six sites.

Run with ``.venv/bin/python benchmarks/bench_energy.py``. Six sites × 10 battery sizes × 10
PV areas = 600 full-year scenarios are dispatched together in one pass over the 8 760 hours
(:func:`ctlib.energy.analysis.grid_hours_sweep`). The time printed includes building the
hourly net power of every site; the weather synthesis (cached per process) is timed apart.
Target on the project machine: under 5 s.
"""

from __future__ import annotations

import time

from ctlib.energy import analysis, sites, weather


def main(repeats: int = 3) -> dict[str, float]:
    ids = sites.site_ids()
    t0 = time.perf_counter()
    ws = [weather.synthesise(sites.load_site(s)) for s in ids]
    t_weather = time.perf_counter() - t0
    timings = []
    for _ in range(repeats):
        t1 = time.perf_counter()
        hours = analysis.grid_hours_sweep(ws)
        timings.append(time.perf_counter() - t1)
    best = min(timings)
    cells = hours.size
    out = {
        "sites": float(len(ids)),
        "cells": float(cells),
        "weather_s": t_weather,
        "sweep_best_s": best,
        "cell_years_per_s": cells / best,
        "cell_hours_per_s": cells * weather.HOURS_PER_YEAR / best,
    }
    print(
        f"fig:f8 sweep, {len(ids)} sites x {hours.shape[1]} batteries x {hours.shape[2]} areas "
        f"= {cells} scenario-years over 8760 h: {best:.3f} s (best of {repeats}; weather "
        f"synthesis {t_weather:.3f} s) -> {out['cell_years_per_s']:,.0f} scenario-years/s"
    )
    return out


if __name__ == "__main__":
    main()
