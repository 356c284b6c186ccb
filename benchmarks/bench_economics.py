"""Benchmark of the cash-flow model: NPV (both frames) and discounted payback on 10^6 cases.

Run with ``.venv/bin/python benchmarks/bench_economics.py``. A million (farm size, discount
rate, diesel price, tractor price, grid import) cases drawn uniformly are one parameter set of
array fields; the rates printed are cases per second for each vectorised call (parameter
validation included, sampling excluded), and the time of the 12-driver tornado.
"""

from __future__ import annotations

import time

import numpy as np

from ctlib import economics, params

N_CASES = 1_000_000
SEED = 20260407


def main(n: int = N_CASES, repeats: int = 3) -> dict[str, float]:
    rng = np.random.default_rng(SEED)
    draws = {
        "farm_area_ha_per_yr": rng.uniform(1, 1000, n),
        "discount_rate": rng.uniform(0.0, 0.15, n),
        "diesel_price_eur_l": rng.uniform(0.8, 1.8, n),
        "diesel_tractor_eur": rng.uniform(30000, 45000, n),
    }
    grid_kwh = rng.uniform(0, 2000, n)
    best = {"npv_replacement": np.inf, "npv_additive": np.inf, "payback": np.inf}
    for _ in range(repeats):
        t0 = time.perf_counter()
        p = params.reference(**draws)
        npv = economics.npv_replacement_eur(p, grid_kwh_per_yr=grid_kwh)
        t1 = time.perf_counter()
        economics.npv_additive_eur(p, grid_kwh_per_yr=grid_kwh)
        t2 = time.perf_counter()
        economics.discounted_payback_yr(p, grid_kwh_per_yr=grid_kwh)
        t3 = time.perf_counter()
        best["npv_replacement"] = min(best["npv_replacement"], t1 - t0)
        best["npv_additive"] = min(best["npv_additive"], t2 - t1)
        best["payback"] = min(best["payback"], t3 - t2)
    t0 = time.perf_counter()
    economics.tornado()
    tornado_s = time.perf_counter() - t0
    out = {f"{k}_cases_per_s": n / v for k, v in best.items()}
    out["tornado_s"] = tornado_s
    out["share_npv_positive"] = float(np.mean(npv > 0))
    for k, v in best.items():
        print(f"{k:>16}: {v:.3f} s for {n:,} cases -> {n / v:,.0f} cases/s (best of {repeats})")
    print(f"         tornado: {1e3 * tornado_s:.1f} ms (12 drivers x 2 bounds, one call)")
    return out


if __name__ == "__main__":
    main()
