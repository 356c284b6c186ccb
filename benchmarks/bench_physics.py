"""Benchmark of the physics models: the tension-balance solver and the exact sag on 10^6 points.

Run with ``.venv/bin/python benchmarks/bench_physics.py``. The tension balance runs its
vectorised bisection (200 halvings) on every operating point, so it is the slowest physics
call; the rate printed is operating points per second.
"""

from __future__ import annotations

import time

import numpy as np

from ctlib.physics import cables, catenary, tension

N_POINTS = 1_000_000


def _best(func, repeats: int) -> float:
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        func()
        times.append(time.perf_counter() - t0)
    return min(times)


def main(n: int = N_POINTS, repeats: int = 3) -> dict[str, float]:
    rng = np.random.default_rng(20260407)
    draft_n = rng.uniform(0.0, 16_000.0, n)
    span_m = rng.uniform(20.0, 150.0, n)
    w = cables.cable().weight_n_per_m
    t_balance = _best(lambda: tension.tension_balance(draft_n, w, span_m), repeats)
    t_sag = _best(lambda: catenary.sag_exact_m(draft_n + 1.0, w, span_m), repeats)
    out = {
        "points": float(n),
        "tension_balance_s": t_balance,
        "tension_balance_per_s": n / t_balance,
        "sag_exact_s": t_sag,
        "sag_exact_per_s": n / t_sag,
    }
    print(
        f"tension_balance on {n:,} points: {t_balance:.2f} s ({out['tension_balance_per_s']:,.0f}/s); "
        f"sag_exact: {t_sag:.3f} s ({out['sag_exact_per_s']:,.0f}/s) (best of {repeats})"
    )
    return out


if __name__ == "__main__":
    main()
