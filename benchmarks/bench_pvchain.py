"""Benchmark of the physical PV chain against the paper's model in the hourly simulation.

Run with ``.venv/bin/python benchmarks/bench_pvchain.py``. Times, for ``pv_model="paper"``
and ``pv_model="pvlib"``:

* the PV power of one site-year per square metre (the only stage the switch changes);
* ``simulate_year`` for one site at the reference hardware (15 m², 9 kWh);
* ``grid_hours_sweep`` for six sites × 10 batteries × 10 PV areas = 600 scenario-years.

Each is run ``repeats`` times, the two models interleaved, and the median is quoted (with
min and max). The chain's sun
position (and the diffuse IAM integral) is cached per site, so the first ("cold") call of a
site is timed apart, after pvlib has been imported.
"""

from __future__ import annotations

import statistics
import time
from collections.abc import Callable

from ctlib.energy import analysis, pv, pvchain, sites, weather


def _times(func: Callable[[], object], repeats: int) -> list[float]:
    out = []
    for _ in range(repeats):  # a handful of timed repeats
        t0 = time.perf_counter()
        func()
        out.append(time.perf_counter() - t0)
    return out


def _fmt(ts: list[float]) -> str:
    return f"median {statistics.median(ts) * 1e3:8.1f} ms (min {min(ts) * 1e3:.1f}, max {max(ts) * 1e3:.1f})"


def main(repeats: int = 7) -> dict[str, float]:
    ids = sites.site_ids()
    ws = [weather.site_weather(s) for s in ids]
    konya = ws[0]
    import pvlib  # noqa: F401  the import (about a second) is not the chain's cost

    pvchain._site_geometry.cache_clear()
    pvchain._diffuse_iam.cache_clear()
    t0 = time.perf_counter()
    pvchain.pv_chain(konya)
    cold_s = time.perf_counter() - t0
    out: dict[str, float] = {"cold_first_chain_s": cold_s}
    cases = {
        "pv per m2, one site-year": lambda m: pvchain.weather_pv_w(konya, 1.0, m),
        "simulate_year, one site": lambda m: analysis.simulate_year(konya, pv_model=m),
        "grid_hours_sweep, 600 cells": lambda m: analysis.grid_hours_sweep(ws, pv_model=m),
    }
    for name, case in cases.items():
        for model in pv.PV_MODELS:
            case(model)  # warm: geometry cached, imports done
        ts: dict[str, list[float]] = {m: [] for m in pv.PV_MODELS}
        for _ in range(repeats):  # interleaved A/B, so drifting machine load hits both alike
            for model in pv.PV_MODELS:
                ts[model] += _times(lambda case=case, model=model: case(model), 1)
        med = {m: statistics.median(t) for m, t in ts.items()}
        for model in pv.PV_MODELS:
            print(f"{name:30s} {model:6s} {_fmt(ts[model])}")
        ratio = med["pvlib"] / med["paper"]
        extra = med["pvlib"] - med["paper"]
        print(f"{'':30s} pvlib/paper = {ratio:.2f}x, +{extra * 1e3:.1f} ms")
        key = name.split(",")[0].replace(" ", "_")
        out[f"{key}_paper_s"], out[f"{key}_pvlib_s"] = med["paper"], med["pvlib"]
    print(f"first chain call of a site (sun position computed): {cold_s * 1e3:.1f} ms")
    return out


if __name__ == "__main__":
    main()
